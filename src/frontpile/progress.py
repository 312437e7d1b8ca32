"""The command line's progress bar (:class:`ProgressBar`) and whether to draw it (:func:`progress_wanted`).

A run shows a :class:`ProgressBar` on stderr: a callable ``bar(done)`` that the simulator calls now
and then with the work done so far (a fraction of ``total``).  It draws nothing during the first
``delay`` seconds, so short runs stay silent, and it redraws at most every ``min_interval`` seconds.
It is shown only if stderr is a terminal or the environment sets ``FRONTPILE_PROGRESS=1``;
``FRONTPILE_PROGRESS=0`` silences it everywhere.
"""

from __future__ import annotations

import os
import sys
import time
from typing import TextIO

__all__ = ["ProgressBar", "progress_wanted"]


def progress_wanted(stream: TextIO | None = None) -> bool:
    """Whether a bar should be drawn on ``stream`` (default stderr): env override, else ``isatty()``."""
    env = os.environ.get("FRONTPILE_PROGRESS", "").strip()
    if env in ("1", "yes", "true", "on"):
        return True
    if env in ("0", "no", "false", "off"):
        return False
    stream = sys.stderr if stream is None else stream
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False


class ProgressBar:
    """Progress callback drawing ``label [#####.....]  42%  3.1 s`` on one stderr line.

    Parameters
    ----------
    total : float
        the value of ``done`` at completion (1.0 for fractions).
    label : str
        text before the bar.
    min_interval : float
        seconds between redraws.
    delay : float
        seconds of silence before the first draw (runs shorter than this show nothing).
    stream : text stream
        where to draw; default ``sys.stderr``.
    enabled : bool or None
        force on/off; None asks :func:`progress_wanted`.
    width : int
        number of bar cells.

    Examples
    --------
    >>> import io
    >>> out = io.StringIO()
    >>> with ProgressBar(label="run", delay=0, min_interval=0, stream=out, enabled=True) as bar:
    ...     bar(0.5)
    >>> "50%" in out.getvalue() and out.getvalue().endswith("\\n")
    True
    """

    def __init__(
        self,
        total: float = 1.0,
        label: str = "frontpile",
        min_interval: float = 0.2,
        delay: float = 2.0,
        stream: TextIO | None = None,
        enabled: bool | None = None,
        width: int = 30,
    ):
        self.total = float(total) if total else 1.0
        self.label = label
        self.min_interval = float(min_interval)
        self.delay = float(delay)
        self.stream = sys.stderr if stream is None else stream
        self.enabled = progress_wanted(self.stream) if enabled is None else bool(enabled)
        self.width = int(width)
        self.start = time.monotonic()
        self._last_draw = -float("inf")
        self._drawn = False
        self._done = 0.0

    def __call__(self, done: float) -> None:
        self._done = done
        if not self.enabled:
            return
        now = time.monotonic()
        if now - self.start < self.delay or now - self._last_draw < self.min_interval:
            return
        self._draw(now)

    def _draw(self, now: float) -> None:
        frac = min(max(self._done / self.total, 0.0), 1.0)
        cells = int(round(frac * self.width))
        bar = "#" * cells + "." * (self.width - cells)
        self.stream.write(f"\r{self.label} [{bar}] {100 * frac:3.0f}%  {now - self.start:6.1f} s")
        self.stream.flush()
        self._last_draw = now
        self._drawn = True

    def close(self) -> None:
        """End the line if anything was drawn (drawing the final state first)."""
        if self._drawn:
            self._draw(time.monotonic())
            self.stream.write("\n")
            self.stream.flush()
            self._drawn = False

    def __enter__(self) -> "ProgressBar":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
