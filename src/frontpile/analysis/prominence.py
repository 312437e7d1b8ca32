"""Local maxima of a sample sequence and their topographic prominence, as ``scipy.signal.find_peaks``.

:func:`prominent_peaks` returns what :func:`frontpile.analysis.find_peaks_F` asks of
``scipy.signal.find_peaks(F, prominence=p, plateau_size=1)``: the left edge and the prominence of
every local maximum whose prominence is at least ``p``, by the same rules:

- a local maximum is a sample, or a plateau of equal samples, with a strictly lower sample on each
  side; the first and the last sample never are (nor a plateau that reaches either end);
- its prominence is its height minus the higher of its two bases, a base being the lowest sample
  between the peak and the nearest strictly higher sample on that side (or that end of the record).

It is written here, in numba, because importing ``scipy.signal`` imports ``scipy.stats`` as well,
which cost every ``simulate`` job most of a second of start-up.  ``tests/test_analysis.py`` checks it
against scipy on random sequences full of ties and plateaus.
"""

from __future__ import annotations

import numpy as np

from ..engine.jit import njit

__all__ = ["prominent_peaks"]


@njit(cache=True)
def _prominent_peaks(x, threshold):
    n = x.size
    left = np.empty(n // 2 + 1, np.int64)
    prom = np.empty(n // 2 + 1)
    m = 0
    i = 1
    while i < n - 1:
        if x[i - 1] < x[i]:
            ahead = i + 1
            while ahead < n - 1 and x[ahead] == x[i]:
                ahead += 1
            if x[ahead] < x[i]:
                top = x[i]
                mid = (i + ahead - 1) // 2  # scipy measures a plateau from its midpoint
                lo = top
                j = mid
                while j >= 0 and x[j] <= top:
                    lo = min(lo, x[j])
                    j -= 1
                lo_right = top
                j = mid
                while j < n and x[j] <= top:
                    lo_right = min(lo_right, x[j])
                    j += 1
                p = top - max(lo, lo_right)
                if p >= threshold:
                    left[m] = i
                    prom[m] = p
                    m += 1
                i = ahead
        i += 1
    return left[:m], prom[:m]


def prominent_peaks(x, prominence: float) -> tuple[np.ndarray, np.ndarray]:
    """Left edges (int64) and prominences of the local maxima of ``x`` with prominence >= ``prominence``."""
    x = np.ascontiguousarray(x, dtype=np.float64)
    if x.ndim != 1:
        raise ValueError(f"x must be one-dimensional, got shape {x.shape}")
    if x.size < 3:
        return np.empty(0, np.int64), np.empty(0)
    return _prominent_peaks(x, float(prominence))
