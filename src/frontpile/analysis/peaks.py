"""Stick-slip peaks of an exact friction curve, per-trajectory statistics and the shear-off force.

Stick-slip peaks, :func:`find_peaks_F`
    1. Consecutive samples that are exact duplicates (same ``u`` and same ``F``, e.g. an event that
       did not change the force) are merged into one.
    2. ``scipy.signal.find_peaks(F, prominence=prominence)`` (its rules, in
       :mod:`frontpile.analysis.prominence`) runs on the *samples* (never on a
       resampled grid, which would clip the vertical jumps).  Because both sides of every jump are
       samples, a maximum at the upper sample of a jump (the top of a stick before a vertical slip,
       or the top of an upward jump) is an ordinary local maximum of the sample sequence and its
       prominence is exact (minima of a piecewise-linear curve are attained at samples).
    3. Plateaus (a maximum held over a finite ``u`` range) are one peak; its ``u_peak`` is the
       *left* edge, the first ``u`` at which the peak force is reached.
    4. The first and the last sample are never peaks (a peak must be followed by a slip).
    5. A peak counts only if it is *followed by a slip*: ``drop >= prominence``, where ``drop`` is
       ``F_peak`` minus the minimum of ``F`` between this peak and the next counted peak (or the end
       of the record).  For candidates of ``find_peaks`` with the same threshold this is implied by
       the prominence (the right base of a peak lies below it by at least the prominence), so the
       check is a guard; it is applied until no peak fails it.
    6. ``stick_length`` is ``u_peak`` minus the ``u`` of the preceding minimum, the minimum of ``F``
       between the previous counted peak and this one, taken at the *last* ``u`` where it is
       attained (loading resumes there; e.g. the end of a zero-force plateau).  For the first peak
       it is measured from the start of the record ``u[0]`` (``u = 0`` for a full trajectory).
    7. ``recurrence`` is the ``u`` distance to the previous counted peak (NaN for the first); it is
       computed over all counted peaks, not only Phase-4 ones.
    8. ``phase4`` is ``u_peak >= u_phase4`` (all False when ``u_phase4`` is NaN).

Default prominence, :func:`default_prominence`
    ``0.1 * F0T``: a tenth of Kendall's force ``F0T = f_b sqrt(E H b / (k d))``, i.e. a slip must
    release at least the force of about ``0.1 * l / d`` fully loaded springs of a Kendall front.

Per trajectory, :func:`trajectory_stats`
    ``F_s`` (the paper's ``F_P``/``F_s``) is the largest Phase-4 peak (NaN if none),
    ``F_S_traj`` the mean of the Phase-4 peaks of that trajectory, ``F_max`` the largest sample of
    the whole record, ``F_mean`` the exact curve average over Phase 4 (``u_4 <= u <= u_end``; NaN
    when Phase 4 is not reached or empty), ``F_mean_all`` the exact average over the whole record.

Shear-off force, :func:`shear_off`
    Only Phase-4 peaks are used.  ``F_S`` is the pooled mean of all Phase-4 peak forces of all
    trajectories that have at least one Phase-4 peak (the paper: the mean of the peak forces in
    Phase 4 over 100 trajectories, each with at least one stick-slip); trajectories without one are
    excluded and counted in ``n_traj_excluded`` (trajectories without any peak do not appear in a
    peaks table; the caller knows how many it ran).  ``F_s_mean`` is the mean over trajectories of
    the per-trajectory ``F_s``.  Both get a bootstrap confidence interval from
    ``scipy.stats.bootstrap`` (BCa by default) that resamples *trajectories*, not peaks (peaks of
    one trajectory are correlated): for ``F_S`` the statistic is the ratio
    ``sum of peak forces / number of peaks`` over the resampled trajectories.  With fewer than two
    trajectories the interval is NaN; when the statistic is constant under resampling the interval
    collapses to the estimate; if BCa degenerates the percentile interval is used.

"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from .bootstrap import bootstrap_ci
from .phase4 import _curve, mean_over_u

__all__ = [
    "PEAK_COLUMNS",
    "default_prominence",
    "find_peaks_F",
    "trajectory_stats",
    "phase4_peak_summary",
    "shear_off",
]

#: Columns of the table returned by :func:`find_peaks_F` (in this order).
PEAK_COLUMNS = ("u_peak", "F_peak", "drop", "stick_length", "recurrence", "phase4", "prominence")


def default_prominence(F0T: float) -> float:
    """Default peak prominence / minimal slip: ``0.1 * F0T`` (Kendall's force).

    >>> default_prominence(130.0)
    13.0
    """
    return 0.1 * float(F0T)


def _empty_peaks() -> pd.DataFrame:
    return pd.DataFrame(
        {
            "u_peak": pd.Series(dtype=float),
            "F_peak": pd.Series(dtype=float),
            "drop": pd.Series(dtype=float),
            "stick_length": pd.Series(dtype=float),
            "recurrence": pd.Series(dtype=float),
            "phase4": pd.Series(dtype=bool),
            "prominence": pd.Series(dtype=float),
        }
    )


def _drops(F: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """F[idx] minus the minimum of F from each peak to the next one (or the end)."""
    return F[idx] - np.minimum.reduceat(F, idx)


def find_peaks_F(u, F, prominence, u_phase4=np.nan) -> pd.DataFrame:
    """Stick-slip peaks of an exact piecewise-linear friction curve.

    Parameters
    ----------
    u : array_like of float
        Non-decreasing displacements (nm); a jump is two samples at one ``u``.
    F : array_like of float
        Friction force (pN) at the samples.
    prominence : float
        Minimal prominence of a peak and minimal slip (``drop``) after it, > 0.  See
        :func:`default_prominence`.
    u_phase4 : float, optional
        Onset of Phase 4 (:func:`phase4_onset`); NaN (default) marks no peak as Phase 4.

    Returns
    -------
    pandas.DataFrame
        One row per counted peak, in order of ``u``, with columns :data:`PEAK_COLUMNS`:
        ``u_peak``, ``F_peak``, ``drop``, ``stick_length``, ``recurrence``, ``phase4`` and the
        ``prominence`` as ``scipy.signal.find_peaks`` defines it.  The rules are in the module docstring.

    Examples
    --------
    >>> t = find_peaks_F([0, 1, 1, 2, 2, 3], [0, 10, 2, 8, 0, 1], prominence=1.0, u_phase4=1.5)
    >>> t[["u_peak", "F_peak", "drop", "phase4"]].values.tolist()
    [[1.0, 10.0, 8.0, False], [2.0, 8.0, 8.0, True]]
    """
    u, F = _curve(u, F)
    prominence = float(prominence)
    if not (np.isfinite(prominence) and prominence > 0):
        raise ValueError(f"prominence must be a positive number, got {prominence}")
    keep = np.ones(u.size, dtype=bool)
    keep[1:] = (np.diff(u) != 0) | (np.diff(F) != 0)
    u, F = u[keep], F[keep]

    from .prominence import prominent_peaks  # numba; loaded when a curve is first analysed

    idx, prom = prominent_peaks(F, prominence)  # a plateau's left edge: the first u at its maximum
    while idx.size:
        ok = _drops(F, idx) >= prominence
        if ok.all():
            break
        idx, prom = idx[ok], prom[ok]
    if idx.size == 0:
        return _empty_peaks()

    u_peak = u[idx]
    stick = np.empty(idx.size)
    stick[0] = u_peak[0] - u[0]
    for k in range(1, idx.size):
        window = F[idx[k - 1] : idx[k] + 1]
        last_min = idx[k - 1] + window.size - 1 - int(np.argmin(window[::-1]))
        stick[k] = u_peak[k] - u[last_min]
    recurrence = np.concatenate([[np.nan], np.diff(u_peak)])
    return pd.DataFrame(
        {
            "u_peak": u_peak,
            "F_peak": F[idx],
            "drop": _drops(F, idx),
            "stick_length": stick,
            "recurrence": recurrence,
            "phase4": u_peak >= float(u_phase4),
            "prominence": prom,
        }
    )


def trajectory_stats(u, F, prominence, u_phase4) -> dict:
    """Per-trajectory summary of a friction curve.

    Parameters
    ----------
    u, F : array_like of float
        The exact piecewise-linear curve (see :func:`find_peaks_F`).
    prominence : float
        Peak threshold (see :func:`default_prominence`).
    u_phase4 : float
        Onset of Phase 4, NaN if not reached.

    Returns
    -------
    dict
        ``F_s`` largest Phase-4 peak (NaN if none); ``F_S_traj`` mean Phase-4 peak (NaN if none);
        ``n_peaks_phase4``; ``n_peaks`` all counted peaks; ``F_max`` largest sample;
        ``F_mean`` exact average over Phase 4 (``u_phase4 <= u <= u[-1]``; NaN if not reached or
        empty); ``F_mean_all`` exact average over the record; ``u_phase4``; ``u_end``.
    """
    u, F = _curve(u, F)
    u4 = float(u_phase4)
    peaks = find_peaks_F(u, F, prominence, u4)
    p4 = peaks.loc[peaks["phase4"], "F_peak"].to_numpy()
    in_range = np.isfinite(u4) and u4 < u[-1]
    return {
        "F_s": float(p4.max()) if p4.size else float("nan"),
        "F_S_traj": float(p4.mean()) if p4.size else float("nan"),
        "n_peaks_phase4": int(p4.size),
        "n_peaks": int(len(peaks)),
        "F_max": float(F.max()),
        "F_mean": mean_over_u(u, F, max(u4, u[0]), u[-1]) if in_range else float("nan"),
        "F_mean_all": mean_over_u(u, F),
        "u_phase4": u4,
        "u_end": float(u[-1]),
    }



def _as_list(by) -> list:
    if by is None:
        return []
    if isinstance(by, str):
        return [by]
    return list(by)


def phase4_peak_summary(peaks: pd.DataFrame, by=None, traj: str = "traj") -> pd.DataFrame:
    """Per-trajectory Phase-4 summary of a peaks table.

    Parameters
    ----------
    peaks : pandas.DataFrame
        Peaks of many trajectories: columns ``F_peak``, ``phase4`` and ``traj`` (plus ``by``).
    by : str or list of str, optional
        Parameter columns identifying a sweep point (e.g. ``["L", "k_on0"]``).
    traj : str
        Trajectory id column.

    Returns
    -------
    pandas.DataFrame
        One row per trajectory with at least one Phase-4 peak: the ``by`` and ``traj`` columns,
        ``F_s`` (largest Phase-4 peak), ``F_S_traj`` (mean), ``F_sum`` (sum) and ``n_peaks_phase4``.
    """
    keys = _as_list(by) + [traj]
    missing = [c for c in keys + ["F_peak", "phase4"] if c not in peaks.columns]
    if missing:
        raise KeyError(f"peaks table lacks columns {missing}")
    p4 = peaks.loc[peaks["phase4"].astype(bool)]
    g = p4.groupby(keys, sort=True, observed=True)["F_peak"]
    out = g.agg(F_s="max", F_S_traj="mean", F_sum="sum", n_peaks_phase4="size").reset_index()
    out["n_peaks_phase4"] = out["n_peaks_phase4"].astype(int)
    return out



def _pooled_mean(sums, counts, axis=-1):
    return np.sum(sums, axis=axis) / np.sum(counts, axis=axis)


def _shear_off_one(group: pd.DataFrame, traj: str, confidence_level, n_resamples, method, rng) -> dict:
    summary = phase4_peak_summary(group, traj=traj)
    n_all = int(group[traj].nunique())
    sums = summary["F_sum"].to_numpy(float)
    counts = summary["n_peaks_phase4"].to_numpy(float)
    fs = summary["F_s"].to_numpy(float)
    means = summary["F_S_traj"].to_numpy(float)
    n = len(summary)
    F_S = float(sums.sum() / counts.sum()) if n else float("nan")
    F_s_mean = float(fs.mean()) if n else float("nan")
    F_S_lo, F_S_hi = bootstrap_ci((sums, counts), _pooled_mean, F_S, n > 0 and np.ptp(means) == 0,
                         confidence_level, n_resamples, method, rng)
    F_s_lo, F_s_hi = bootstrap_ci((fs,), np.mean, F_s_mean, n > 0 and np.ptp(fs) == 0,
                         confidence_level, n_resamples, method, rng)
    return {
        "F_S": F_S,
        "F_S_lo": F_S_lo,
        "F_S_hi": F_S_hi,
        "F_s_mean": F_s_mean,
        "F_s_lo": F_s_lo,
        "F_s_hi": F_s_hi,
        "n_traj": n,
        "n_traj_excluded": n_all - n,
        "n_peaks": int(counts.sum()),
        "confidence_level": float(confidence_level),
    }


def shear_off(
    peaks: pd.DataFrame,
    by: str | Sequence[str] | None = None,
    *,
    traj: str = "traj",
    confidence_level: float = 0.95,
    n_resamples: int = 9999,
    method: str = "BCa",
    rng=None,
):
    """Shear-off force ``F_S`` and mean largest peak ``F_s`` with trajectory-bootstrap CIs.

    Parameters
    ----------
    peaks : pandas.DataFrame
        Concatenated :func:`find_peaks_F` tables with a trajectory id column ``traj``
        (and the ``by`` columns).
    by : str or list of str, optional
        Group columns (sweep parameters); None treats the whole table as one sample.
    traj : str
        Trajectory id column.
    confidence_level : float
        Of the bootstrap intervals (default 0.95).
    n_resamples : int
        Bootstrap resamples (default 9999).
    method : {'BCa', 'percentile', 'basic'}
        ``scipy.stats.bootstrap`` method.
    rng : int or numpy.random.Generator, optional
        Seed / generator for reproducible intervals.

    Returns
    -------
    pandas.Series or pandas.DataFrame
        With ``by=None`` a Series, otherwise one row per group (the ``by`` columns first), with
        ``F_S``, ``F_S_lo``, ``F_S_hi`` (pooled mean of Phase-4 peaks and CI), ``F_s_mean``,
        ``F_s_lo``, ``F_s_hi`` (mean over trajectories of the largest Phase-4 peak and CI),
        ``n_traj`` (trajectories used), ``n_traj_excluded`` (in the table but without a Phase-4
        peak), ``n_peaks`` and ``confidence_level``.  Per-trajectory values:
        :func:`phase4_peak_summary`.
    """
    rng = np.random.default_rng(rng)
    cols = _as_list(by)
    if not cols:
        return pd.Series(_shear_off_one(peaks, traj, confidence_level, n_resamples, method, rng))
    rows = []
    for key, group in peaks.groupby(cols, sort=True, observed=True):
        key = key if isinstance(key, tuple) else (key,)
        row = dict(zip(cols, key))
        row.update(_shear_off_one(group, traj, confidence_level, n_resamples, method, rng))
        rows.append(row)
    return pd.DataFrame(rows)

