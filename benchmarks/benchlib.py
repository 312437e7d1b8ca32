"""What the benchmarks share: machine record, two-sample statistics, power-law fits, Richardson
extrapolation, tidy Parquet output.

The statistics are plain numpy (and tested in ``tests/test_bench.py`` on known cases):

- :func:`ks_distance` is the two-sample Kolmogorov-Smirnov distance ``sup_x |F_a(x) - F_b(x)|``
  of the empirical distribution functions (0 for identical samples, 1 for disjoint ones);
  :func:`ks_null_mean` is its mean under the null hypothesis (both samples from one distribution),
  ``sqrt(pi / 2) ln 2 sqrt((n + m) / (n m))`` (asymptotic), the distance pure sampling noise gives.
- :func:`bias_se` is ``mean(b) - mean(a)`` with its standard error
  ``sqrt(var_a / n_a + var_b / n_b)`` (independent samples, unbiased variances).
- :func:`noise` is the standard error of a mean of ``n`` trajectories, ``sd / sqrt(n)``: the
  statistical noise of a figure that averages ``n`` trajectories (the paper: 100).
"""

from __future__ import annotations

import datetime as _dt
import logging
import math
import os
import platform
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

__all__ = [
    "ROOT", "machine", "mean_se", "ks_distance", "ks_null_mean", "ks_critical", "bias_se", "noise",
    "fit_power_law", "richardson", "write_table", "write_block", "tree_label", "log", "timed",
]


_LOG = logging.getLogger("frontpile.bench")


def log(msg: str) -> None:
    """Progress: to the logging module when it is configured (the workflow's job logs), else stderr."""
    if logging.getLogger().handlers:
        _LOG.info(msg)
    else:
        print(msg, file=sys.stderr, flush=True)


def timed(fn, *args, **kw):
    """(fn(*args, **kw), wall seconds, CPU seconds of this process).

    The CPU time (``time.process_time``) of single-threaded work is what it costs on one core; on
    an idle machine it equals the wall time, on a shared one it is far less inflated by the other
    processes (the wall time also counts the time spent waiting for a core).
    """
    import time

    w0, c0 = time.perf_counter(), time.process_time()
    out = fn(*args, **kw)
    return out, time.perf_counter() - w0, time.process_time() - c0


def machine() -> dict:
    """CPU, cores, load average, versions and date (UTC) of a measurement."""
    cpu = ""
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import hashlib
    import subprocess

    import numba
    import scipy

    import frontpile

    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True,
                              timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                               capture_output=True, text=True, timeout=10).stdout.strip()
        commit = (head or "unknown") + ("-dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        commit = "unknown"
    # the compiled engine's source: the engine package (kernel.py before the package existed)
    pkg = Path(frontpile.__file__).parent
    engine = sorted((pkg / "engine").glob("*.py")) or [pkg / "kernel.py"]
    h = hashlib.sha256()
    for f in engine:
        if f.exists():
            h.update(f.read_bytes())
    return {
        "git_commit": commit,
        "kernel_sha256": h.hexdigest()[:12],
        "date": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "cpu": cpu, "cores": os.cpu_count(), "platform": platform.platform(),
        "python": platform.python_version(), "numpy": np.__version__, "scipy": scipy.__version__,
        "numba": numba.__version__, "frontpile": frontpile.__version__,
        "load_avg_at_start": os.getloadavg()[0],
    }


def mean_se(x) -> tuple[float, float]:
    """Mean and its standard error (NaNs dropped; s.e. NaN below two values)."""
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return float("nan"), float("nan")
    return float(x.mean()), float(x.std(ddof=1) / math.sqrt(x.size)) if x.size > 1 else float("nan")


def _finite(x) -> np.ndarray:
    x = np.asarray(x, float).ravel()
    return x[np.isfinite(x)]


def ks_distance(a, b) -> float:
    """Two-sample Kolmogorov-Smirnov distance sup_x |F_a(x) - F_b(x)| (NaNs dropped).

    >>> ks_distance([1, 2, 3], [1, 2, 3]), ks_distance([1, 2], [3, 4]), ks_distance([1, 2], [2, 3])
    (0.0, 1.0, 0.5)
    """
    a, b = np.sort(_finite(a)), np.sort(_finite(b))
    if a.size == 0 or b.size == 0:
        return float("nan")
    x = np.concatenate([a, b])
    Fa = np.searchsorted(a, x, side="right") / a.size
    Fb = np.searchsorted(b, x, side="right") / b.size
    return float(np.max(np.abs(Fa - Fb)))


def ks_null_mean(n: int, m: int) -> float:
    """Mean KS distance of two independent samples (sizes n, m) of one distribution (asymptotic)."""
    return math.sqrt(math.pi / 2) * math.log(2) * math.sqrt((n + m) / (n * m))


def ks_critical(n: int, m: int, alpha: float = 0.05) -> float:
    """KS distance exceeded with probability alpha under the null (asymptotic)."""
    return math.sqrt(-math.log(alpha / 2) / 2) * math.sqrt((n + m) / (n * m))


def bias_se(a, b) -> tuple[float, float]:
    """mean(b) - mean(a) and its standard error sqrt(var_a / n_a + var_b / n_b) (NaNs dropped).

    >>> bias_se([0.0, 2.0], [1.0, 3.0, 5.0])  # 3 - 1, sqrt(2 / 2 + 4 / 3)
    (2.0, 1.5275252316519465)
    """
    a, b = _finite(a), _finite(b)
    if a.size < 2 or b.size < 2:
        return float("nan"), float("nan")
    return float(b.mean() - a.mean()), float(math.sqrt(a.var(ddof=1) / a.size + b.var(ddof=1) / b.size))


def noise(x, n: int = 100) -> float:
    """Standard error of a mean of n trajectories: sd(x) / sqrt(n)."""
    x = _finite(x)
    return float(x.std(ddof=1) / math.sqrt(n)) if x.size > 1 else float("nan")


def fit_power_law(x, y) -> dict:
    """Least-squares fit log y = a + q log x: exponent q, its standard error, prefactor e^a."""
    from scipy import stats

    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = (x > 0) & (y > 0) & np.isfinite(x) & np.isfinite(y)
    if ok.sum() < 2:
        return {"exponent": float("nan"), "exponent_se": float("nan"), "prefactor": float("nan"), "n": int(ok.sum())}
    if ok.sum() == 2:
        q = float(np.diff(np.log(y[ok]))[0] / np.diff(np.log(x[ok]))[0])
        return {"exponent": q, "exponent_se": float("nan"),
                "prefactor": float(np.exp(np.log(y[ok][0]) - q * np.log(x[ok][0]))), "n": 2}
    f = stats.linregress(np.log(x[ok]), np.log(y[ok]))
    return {"exponent": float(f.slope), "exponent_se": float(f.stderr), "prefactor": float(np.exp(f.intercept)),
            "n": int(ok.sum())}


def richardson(F, ratio: float = 2.0) -> tuple[float, float]:
    """Observed order q and extrapolated limit from the last three values of a refinement sequence
    with a constant refinement ratio: q = log(d1 / d2) / log(ratio), limit = F3 + d2 / (ratio^q - 1).

    The limit is NaN when the increments change sign or do not shrink (q < 0.25: no limit to
    extrapolate to, e.g. the logarithmic creep of a point load).

    >>> q, lim = richardson([1.0, 1.5, 1.75]); round(q, 6), round(lim, 6)
    (1.0, 2.0)
    """
    F = [float(x) for x in F][-3:]
    if len(F) < 3:
        return float("nan"), float("nan")
    d1, d2 = F[1] - F[0], F[2] - F[1]
    if d1 == 0 or d2 == 0 or d2 / d1 <= 0:
        return float("nan"), float("nan")
    q = float(math.log(d1 / d2) / math.log(ratio))
    if q < 0.25:
        return q, float("nan")
    return q, float(F[2] + d2 / (ratio**q - 1))


def write_table(df, path, **meta) -> Path:
    """Tidy Parquet, atomically, with the machine record (pass ``machine=`` the one taken when the
    measurement started; default: now), the package version and the caller's metadata."""
    import frontpile
    from frontpile.io import write_parquet_atomic

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    meta = {"machine": meta.pop("machine", None) or machine(), "frontpile_version": frontpile.__version__, **meta}
    return write_parquet_atomic(df, path, meta)


RESULTS_MD = ROOT / "benchmarks" / "bench_results.md"


def write_block(md: str, tag: str, title: str, path: Path = RESULTS_MD) -> None:
    """Put ``md`` into the ``<!-- tag -->`` block of benchmarks/bench_results.md, atomically; a missing
    block is appended under the heading ``## title`` (docs/generate.py copies the sections into
    docs/benchmarks.md by heading)."""
    import re

    path = Path(path)
    text = path.read_text(encoding="utf-8")
    if f"<!-- {tag} -->" not in text:
        text = text.rstrip("\n") + f"\n\n## {title}\n\n<!-- {tag} -->\n<!-- /{tag} -->\n"
    pat = re.compile(rf"(<!-- {re.escape(tag)} -->\n).*?(<!-- /{re.escape(tag)} -->)", re.S)
    text = pat.sub(lambda m: m.group(1) + md.rstrip("\n") + "\n" + m.group(2), text)
    tmp = path.with_suffix(".md.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


def tree_label(src) -> str:
    """How a table names the source tree ``src``: ``commit <short hash>`` of the git checkout holding it
    (``-dirty`` if its tracked files changed), else its path relative to the current directory, else
    its last two path parts; never an absolute path, which would name one machine's folders."""
    import subprocess

    p = Path(src).resolve()
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=p, capture_output=True, text=True,
                              timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=p,
                               capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        head = dirty = ""
    if head:
        return f"commit {head}" + ("-dirty" if dirty else "")
    try:
        return str(p.relative_to(Path.cwd().resolve()))
    except ValueError:
        return "/".join(p.parts[-2:])


class TreeWorker:
    """A Python process running ``script`` on the source tree ``src`` (``PYTHONPATH=<src>``), so that two
    trees can be measured side by side in one run.  ``script`` gets ``arg`` as ``sys.argv[1]``, prints
    one JSON line when ready, then answers each seed read from stdin (one per line) with one JSON line."""

    def __init__(self, src: str, script: str, arg: str):
        import json
        import subprocess

        self.src = src
        env = {**os.environ, "PYTHONPATH": str(Path(src).resolve())}
        self.proc = subprocess.Popen([sys.executable, "-c", script, arg], env=env, stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline()
        if not line or not json.loads(line).get("ready"):
            raise RuntimeError(f"worker on {src} did not start")

    def send(self, seed: int) -> None:
        """Start the trajectory of ``seed`` (then :meth:`receive` its answer): two workers sent a seed
        each before either receives run at the same time."""
        self.proc.stdin.write(f"{seed}\n")
        self.proc.stdin.flush()
        self.seed = seed

    def receive(self) -> dict:
        import json

        line = self.proc.stdout.readline()
        if not line:
            raise RuntimeError(f"worker on {self.src} died at seed {self.seed}")
        return json.loads(line)

    def run(self, seed: int) -> dict:
        self.send(seed)
        return self.receive()

    def close(self) -> None:
        self.proc.stdin.close()
        self.proc.wait(60)
