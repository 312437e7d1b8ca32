"""From simulated trajectories to the paper's quantities: Phase 4, peaks, F_s, F_S, fronts.

Everything here is plain numpy / scipy / pandas and works on the exact output of the simulator:
per trajectory a piecewise-linear friction curve ``F(u)`` sampled at its breakpoints, where every
event contributes two samples at the same ``u`` (the value just before and just after the jump),
plus an event log.  Units: nm, pN.  The definitions below are the ones the README cites.

Definitions and rules
---------------------
Phase 4 (steady sliding), :func:`phase4_onset`
    Phase 4 begins at the first displacement ``u`` at which every spring that was attached at
    ``u = 0`` (the *original* bonds) has broken at least once, i.e.
    ``u_4 = max over original springs i of (min u of the break events of i)``.
    This is order-independent (the event log need not be sorted).  Re-attachments do not matter.
    If some original spring never breaks, Phase 4 is never reached: ``u_4 = NaN``.  With no
    original springs at all, ``u_4 = 0``.  A peak belongs to Phase 4 when ``u_peak >= u_4``
    (so a peak at exactly ``u_4``, e.g. the slip that breaks the last original bond, counts).
    Event kinds are ``'break'`` / ``1`` and ``'attach'`` / ``2`` (strings are matched
    case-insensitively; mixed object arrays are fine).

Curve average, :func:`mean_over_u`
    ``mean_over_u(u, F, u_lo, u_hi) = (1 / (u_hi - u_lo)) * integral_{u_lo}^{u_hi} F(u) du`` for the
    exact piecewise-linear curve: each segment between consecutive samples is linear, vertical
    jumps (two samples at one ``u``) have zero width and contribute nothing, and the segments cut by
    ``u_lo`` or ``u_hi`` are integrated over their overlap with the linearly interpolated end
    values (trapezoid rule, exact for linear pieces).  ``u_lo``/``u_hi`` default to the ends of the
    record and must lie inside it; ``u_hi == u_lo`` (an empty window) gives NaN.

Stick-slip peaks, :func:`find_peaks_F`
    1. Consecutive samples that are exact duplicates (same ``u`` and same ``F``, e.g. an event that
       did not change the force) are merged into one.
    2. ``scipy.signal.find_peaks(F, prominence=prominence)`` runs on the *samples* (never on a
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

Adhesive fronts, :func:`find_fronts` / :func:`count_fronts`
    The load of spring ``i`` is ``g_i = |f_i|`` if attached, 0 if detached.  Positions are sorted
    first.  An adhesive front is a crack-like profile: a tip loaded close to ``f_b`` bordering a
    detached (or unloaded) zone on one side, the *ahead* side, and a loaded tail on the other side
    in which the force decays away from the tip.  Spring ``i`` with direction ``s = +1`` (detached
    zone at larger ``x``) or ``s = -1`` is the tip of a front when all of

    (a) tip: ``i`` is attached and ``g_i >= tip_fraction * f_b`` (default 0.7);
    (b) sharp edge ahead: the neighbour ``i + s`` is detached, or
        ``g_i - g_{i+s} >= drop_fraction * f_b`` (default 0.5), or ``i`` is the last spring on that
        side and ``ends_detached`` (default True: beyond the interface nothing holds);
    (c) continuous behind: the neighbour ``i - s`` is attached and
        ``g_i - g_{i-s} < drop_fraction * f_b`` (this also makes a spring the tip of at most one
        front);
    (d) decaying tail: walk from the tip away from the edge (``i - s, i - 2s, ...``) while the
        springs are attached, stopping before the next spring that satisfies (a) and (b) for the
        same direction (the tip of the next front behind) or at the end of the interface.  Of this
        run, the contiguous part next to the tip with ``g >= tail_fraction * f_b`` (default 0.2)
        must have at least ``min_springs`` springs (default 3, tip excluded), and the run must decay
        by at least ``drop_fraction * f_b`` (``min(g over run) <= g_i - drop_fraction * f_b``):
        forces rise towards ``f_b`` at the tip.

    The reported extent of a front is the tip plus the part of the run next to it in which the load
    stays ``>= extent_fraction * f_b`` (default 0.05) and never exceeds the running minimum by more
    than ``rise_tolerance * f_b`` (default 0.1; the tail may wiggle, the extent ends where the load
    rises again).  Tips of the same direction closer than ``min_separation`` (default 0, off) are
    merged into one front (the larger tip is kept and the extents are joined).

    Consequences: a detached profile, a uniformly loaded profile (no decay) and a profile below
    ``tip_fraction * f_b`` have no fronts; a lone loaded spring is no front; small noise (well below
    ``drop_fraction * f_b``) creates no tips.  Two fronts piled up without a detached gap between
    them are resolved when the load just ahead of the rear tip (the far end of the next front's
    tail) is at least ``drop_fraction * f_b`` below it, i.e. for exponential tails of length ``l``
    when the tips are more than about ``0.7 l + d`` apart; closer tips read as one front with a
    notch.  With a detached gap between them, the front ahead needs only its own tail: at least
    ``min_springs`` springs above ``tail_fraction * f_b`` and a decay by ``drop_fraction * f_b``
    (about ``max(min_springs + 1, 0.7 l / d + 1)`` attached springs for an exponential tail).

Linear size effect, :func:`fit_shear_off_vs_L`
    ``scipy.stats.linregress`` of ``F_S / F0T`` against ``L / d``; ``front_size_d = 1 / slope`` is
    the paper's reading of the slope as the size of one front in units of ``d`` (each front carrying
    ``F0T``, fronts contiguous).  Non-finite points are dropped.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence

import numpy as np
import pandas as pd
from scipy import signal, stats

__all__ = [
    "PEAK_COLUMNS",
    "FRONT_COLUMNS",
    "phase4_onset",
    "mean_over_u",
    "default_prominence",
    "find_peaks_F",
    "trajectory_stats",
    "phase4_peak_summary",
    "shear_off",
    "find_fronts",
    "count_fronts",
    "front_decay_length",
    "shear_lag_length",
    "fit_shear_off_vs_L",
]

#: Columns of the table returned by :func:`find_peaks_F` (in this order).
PEAK_COLUMNS = ("u_peak", "F_peak", "drop", "stick_length", "recurrence", "phase4", "prominence")

#: Columns of the table returned by :func:`find_fronts` (in this order).
FRONT_COLUMNS = (
    "i_tip",
    "x_tip",
    "f_tip",
    "direction",
    "n_tail",
    "i_first",
    "i_last",
    "x_first",
    "x_last",
    "length",
    "n_springs",
    "force_sum",
)

_BREAK, _ATTACH = 1, 2


# --------------------------------------------------------------------------------------------------
# Phase 4
# --------------------------------------------------------------------------------------------------
def _is_break(ev_kind) -> np.ndarray:
    """Boolean mask of break events for kinds given as 'break'/'attach' strings or 1/2 integers."""
    kind = np.asarray(ev_kind)
    if kind.ndim != 1:
        kind = kind.reshape(-1)
    if kind.dtype.kind in "iub":
        return kind == _BREAK
    if kind.dtype.kind == "f":
        return kind == float(_BREAK)
    names = np.array([str(k.decode() if isinstance(k, bytes) else k).strip().lower() for k in kind])
    unknown = ~np.isin(names, ["break", "attach", str(_BREAK), str(_ATTACH)])
    if unknown.any():
        raise ValueError(f"unknown event kind {kind[unknown][0]!r}; expected 'break'/1 or 'attach'/2")
    return (names == "break") | (names == str(_BREAK))


def phase4_onset(ev_u, ev_kind, ev_spring, original) -> float:
    """Displacement at which Phase 4 (steady sliding) begins.

    Parameters
    ----------
    ev_u : array_like of float, shape (n_events,)
        Displacement ``u`` (nm) of each event.
    ev_kind : array_like, shape (n_events,)
        Event kind: ``'break'`` or ``1`` for a break, ``'attach'`` or ``2`` for an attachment.
    ev_spring : array_like of int, shape (n_events,)
        Index of the spring concerned by each event.
    original : array_like of int
        Indices of the springs attached at ``u = 0``.

    Returns
    -------
    float
        The first ``u`` at which every original spring has broken at least once:
        ``max_i min{u : break of i}``.  NaN if some original spring never breaks; 0 if
        ``original`` is empty.

    Examples
    --------
    >>> phase4_onset([1.0, 2.0, 2.5, 3.0], ["break", "attach", "break", "break"], [0, 0, 1, 0], [0, 1])
    2.5
    """
    ev_u = np.asarray(ev_u, dtype=float).reshape(-1)
    ev_spring = np.asarray(ev_spring).reshape(-1)
    original = np.unique(np.asarray(original).reshape(-1))
    is_break = _is_break(ev_kind)
    if not (len(ev_u) == len(ev_spring) == len(is_break)):
        raise ValueError("ev_u, ev_kind and ev_spring must have the same length")
    if original.size == 0:
        return 0.0
    sel = is_break & np.isin(ev_spring, original)
    first = pd.Series(ev_u[sel]).groupby(ev_spring[sel]).min()
    if len(first) < original.size:
        return float("nan")
    return float(first.max())


# --------------------------------------------------------------------------------------------------
# Curves
# --------------------------------------------------------------------------------------------------
def _curve(u, F) -> tuple[np.ndarray, np.ndarray]:
    u = np.asarray(u, dtype=float)
    F = np.asarray(F, dtype=float)
    if u.ndim != 1 or F.shape != u.shape:
        raise ValueError(f"u and F must be 1-D of equal length, got shapes {u.shape} and {F.shape}")
    if u.size == 0:
        raise ValueError("empty curve")
    if not (np.isfinite(u).all() and np.isfinite(F).all()):
        raise ValueError("u and F must be finite")
    if np.any(np.diff(u) < 0):
        raise ValueError("u must be non-decreasing")
    return u, F


def mean_over_u(u, F, u_lo=None, u_hi=None) -> float:
    """Exact average of the piecewise-linear curve ``F(u)`` over ``u_lo <= u <= u_hi``.

    Parameters
    ----------
    u : array_like of float
        Non-decreasing sample positions; a jump is two samples at the same ``u``.
    F : array_like of float
        Values at the samples.
    u_lo, u_hi : float, optional
        Window, inside ``[u[0], u[-1]]``; defaults to the whole record.

    Returns
    -------
    float
        ``integral(F, u_lo..u_hi) / (u_hi - u_lo)``; NaN if the window is empty or ``u_lo`` is NaN.

    Examples
    --------
    >>> mean_over_u([0.0, 1.0, 1.0, 3.0], [0.0, 2.0, 5.0, 1.0])  # (1 + 6) / 3
    2.3333333333333335
    """
    u, F = _curve(u, F)
    lo = u[0] if u_lo is None else float(u_lo)
    hi = u[-1] if u_hi is None else float(u_hi)
    if np.isnan(lo) or np.isnan(hi):
        return float("nan")
    if lo < u[0] or hi > u[-1]:
        raise ValueError(f"window [{lo}, {hi}] outside the record [{u[0]}, {u[-1]}]")
    if hi < lo:
        raise ValueError(f"u_hi = {hi} < u_lo = {lo}")
    if hi == lo:
        return float("nan")
    u0, u1, F0, F1 = u[:-1], u[1:], F[:-1], F[1:]
    du = u1 - u0
    seg = du > 0  # jumps have zero width
    u0, u1, F0, F1, du = u0[seg], u1[seg], F0[seg], F1[seg], du[seg]
    a = np.clip(u0, lo, hi)
    b = np.clip(u1, lo, hi)
    slope = (F1 - F0) / du
    Fa = F0 + slope * (a - u0)
    Fb = F0 + slope * (b - u0)
    return float(np.sum(0.5 * (b - a) * (Fa + Fb)) / (hi - lo))


# --------------------------------------------------------------------------------------------------
# Peaks
# --------------------------------------------------------------------------------------------------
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
        ``prominence`` given by ``scipy.signal.find_peaks``.  The rules are in the module docstring.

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

    idx, props = signal.find_peaks(F, prominence=prominence, plateau_size=1)
    idx = props["left_edges"].astype(int)  # plateau -> first u where the maximum is reached
    prom = props["prominences"]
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


# --------------------------------------------------------------------------------------------------
# Shear-off force over trajectories
# --------------------------------------------------------------------------------------------------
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


def _ci(data: tuple, statistic, estimate: float, constant: bool, confidence_level, n_resamples,
        method, rng) -> tuple[float, float]:
    n = len(data[0])
    if n < 2:
        return float("nan"), float("nan")
    if constant:
        return estimate, estimate
    kwargs = dict(
        paired=len(data) > 1,
        vectorized=True,
        confidence_level=confidence_level,
        n_resamples=n_resamples,
        rng=rng,
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", stats.DegenerateDataWarning)
        res = stats.bootstrap(data, statistic, method=method, **kwargs)
        lo, hi = res.confidence_interval
        if not (np.isfinite(lo) and np.isfinite(hi)) and method.lower() != "percentile":
            res = stats.bootstrap(data, statistic, method="percentile", **kwargs)
            lo, hi = res.confidence_interval
    return float(lo), float(hi)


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
    F_S_lo, F_S_hi = _ci((sums, counts), _pooled_mean, F_S, n > 0 and np.ptp(means) == 0,
                         confidence_level, n_resamples, method, rng)
    F_s_lo, F_s_hi = _ci((fs,), np.mean, F_s_mean, n > 0 and np.ptp(fs) == 0,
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


# --------------------------------------------------------------------------------------------------
# Adhesive fronts
# --------------------------------------------------------------------------------------------------
def find_fronts(
    x,
    f,
    attached=None,
    f_b: float = 10.0,
    *,
    tip_fraction: float = 0.7,
    drop_fraction: float = 0.5,
    tail_fraction: float = 0.2,
    min_springs: int = 3,
    rise_tolerance: float = 0.1,
    extent_fraction: float = 0.05,
    min_separation: float = 0.0,
    ends_detached: bool = True,
) -> pd.DataFrame:
    """Adhesive fronts (crack-like force profiles) in one interface force profile.

    Parameters
    ----------
    x : array_like of float
        Spring positions (any order; sorted internally).
    f : array_like of float
        Force per spring: magnitude or signed (horizontal) force; ``|f|`` is used.
    attached : array_like of bool, optional
        Attached mask; detached springs carry no load.  None: all attached.
    f_b : float
        Breaking force, the scale of every threshold.
    tip_fraction, drop_fraction, tail_fraction, min_springs, rise_tolerance, extent_fraction, \
min_separation, ends_detached
        Thresholds of the rule in the module docstring (defaults 0.7, 0.5, 0.2, 3, 0.1, 0.05, 0,
        True).  ``min_separation`` is a distance in the units of ``x``.

    Returns
    -------
    pandas.DataFrame
        One row per front, ordered by ``x_tip``, columns :data:`FRONT_COLUMNS`: tip index (into
        the sorted profile) / position / load, ``direction`` (+1: detached zone at larger ``x``),
        ``n_tail`` (tail springs with load >= ``tail_fraction * f_b``), index and position range of
        the extent, ``length = |x_last - x_first|``, ``n_springs`` and ``force_sum`` (summed load)
        over the extent.

    Examples
    --------
    >>> x = 10.0 * np.arange(100)
    >>> f = np.where(x <= 500, 10.0 * np.exp(-(500 - x) / 100), 0.0)
    >>> find_fronts(x, f, x <= 500, 10.0)[["x_tip", "direction", "n_tail"]].values.tolist()
    [[500.0, 1.0, 16.0]]
    """
    x = np.asarray(x, dtype=float).reshape(-1)
    g = np.abs(np.asarray(f, dtype=float).reshape(-1))
    att = np.ones(x.size, bool) if attached is None else np.asarray(attached, bool).reshape(-1)
    if not (x.size == g.size == att.size):
        raise ValueError("x, f and attached must have the same length")
    if not (np.isfinite(x).all() and np.isfinite(g).all()):
        raise ValueError("x and f must be finite")
    if not (np.isfinite(f_b) and f_b > 0):
        raise ValueError(f"f_b must be positive, got {f_b}")
    order = np.argsort(x, kind="stable")
    x, g, att = x[order], g[order], att[order]
    g = np.where(att, g, 0.0)
    n = x.size
    tip_level = tip_fraction * f_b
    drop = drop_fraction * f_b
    tail_level = tail_fraction * f_b
    rise = rise_tolerance * f_b
    extent_level = extent_fraction * f_b

    def _is_tip(i: int, s: int) -> bool:
        """Rules (a) and (b): loaded spring with a sharp edge on side s."""
        if not (att[i] and g[i] >= tip_level):
            return False
        a = i + s
        if 0 <= a < n:
            return bool((not att[a]) or (g[i] - g[a] >= drop))
        return ends_detached

    fronts = []
    for i in np.flatnonzero(att & (g >= tip_level)):
        for s in (1, -1):
            b = i - s  # behind
            if not _is_tip(i, s) or not (0 <= b < n) or not att[b] or g[i] - g[b] >= drop:
                continue
            run = []
            m = b
            while 0 <= m < n and att[m] and not _is_tip(m, s):
                run.append(m)
                m -= s
            if not run:
                continue
            loads = g[run]
            below = np.flatnonzero(loads < tail_level)
            n_tail = int(below[0]) if below.size else len(run)
            if n_tail < min_springs or loads.min() > g[i] - drop:
                continue
            running_min = np.minimum.accumulate(np.concatenate([[g[i]], loads]))[:-1]
            stop = np.flatnonzero((loads < extent_level) | (loads > running_min + rise))
            n_ext = int(stop[0]) if stop.size else len(run)
            members = [i] + run[:n_ext]
            fronts.append(
                {
                    "i_tip": int(i),
                    "x_tip": x[i],
                    "f_tip": g[i],
                    "direction": s,
                    "n_tail": n_tail,
                    "i_first": int(min(members)),
                    "i_last": int(max(members)),
                }
            )
    fronts.sort(key=lambda r: r["x_tip"])
    if min_separation > 0:
        merged: list[dict] = []
        for fr in fronts:
            prev = next((p for p in reversed(merged) if p["direction"] == fr["direction"]), None)
            if prev is not None and fr["x_tip"] - prev["x_tip"] < min_separation:
                lo, hi = min(prev["i_first"], fr["i_first"]), max(prev["i_last"], fr["i_last"])
                if fr["f_tip"] > prev["f_tip"]:
                    prev.update({k: fr[k] for k in ("i_tip", "x_tip", "f_tip", "n_tail")})
                prev["i_first"], prev["i_last"] = lo, hi
            else:
                merged.append(fr)
        fronts = merged
    if not fronts:
        cols = {c: pd.Series(dtype=int if c.startswith(("i_", "n_")) or c == "direction" else float)
                for c in FRONT_COLUMNS}
        return pd.DataFrame(cols)
    out = pd.DataFrame(fronts)
    out["x_first"] = x[out["i_first"]]
    out["x_last"] = x[out["i_last"]]
    out["length"] = (out["x_last"] - out["x_first"]).abs()
    out["n_springs"] = out["i_last"] - out["i_first"] + 1
    out["force_sum"] = [g[a : b + 1].sum() for a, b in zip(out["i_first"], out["i_last"])]
    return out[list(FRONT_COLUMNS)].reset_index(drop=True)


def count_fronts(x, f, attached=None, f_b: float = 10.0, **rule) -> int:
    """Number of adhesive fronts in a force profile (``len(find_fronts(...))``).

    Parameters
    ----------
    x, f, attached, f_b
        As in :func:`find_fronts`.
    **rule
        Keyword thresholds of :func:`find_fronts`.

    Returns
    -------
    int

    Examples
    --------
    >>> x = np.arange(60.0)
    >>> f = np.where(x <= 40, np.exp(-(40 - x) / 5), 0.0)
    >>> count_fronts(x, f, x <= 40, f_b=1.0), count_fronts(x, 0.5 * np.ones(60), None, f_b=1.0)
    (1, 0)
    """
    return int(len(find_fronts(x, f, attached, f_b, **rule)))


def front_decay_length(x, f, attached=None, f_b: float = 10.0, lo: float = 0.01, hi: float = 0.5, fronts=None,
                       **rule) -> float:
    """e-folding length of the tail of the largest front of a profile (units of ``x``).

    The front is the one of :func:`find_fronts` (``**rule``; its extent traced down to
    ``lo * f_b``) with the largest summed load; pass ``fronts`` if that table of the same arrays
    (``find_fronts(x, f, attached, f_b, extent_fraction=lo, **rule)``) is already at hand.  Over its springs with load between ``lo * f_b``
    and ``hi * f_b``, ``ln |f|`` is fitted linearly against the distance from the tip; the result
    is ``-1 / slope``.  NaN if the profile has no front or fewer than three springs in that band.
    A thin strip's shear-lag front is exponential with the length :func:`shear_lag_length`.

    Examples
    --------
    >>> x = 10.0 * np.arange(200)
    >>> f = np.where(x <= 1500, 9.0 * np.exp(-(1500 - x) / 130.0), 0.0)
    >>> round(front_decay_length(x, f, x <= 1500, 10.0), 6)
    130.0
    """
    x = np.asarray(x, dtype=float).reshape(-1)
    g = np.abs(np.asarray(f, dtype=float).reshape(-1))
    att = np.ones(x.size, bool) if attached is None else np.asarray(attached, bool).reshape(-1)
    order = np.argsort(x, kind="stable")
    x, g, att = x[order], g[order], att[order]
    fr = find_fronts(x, g, att, f_b, **{"extent_fraction": lo, **rule}) if fronts is None else fronts
    if fr.empty:
        return float("nan")
    best = fr.loc[fr["force_sum"].idxmax()]
    a, b = int(best["i_first"]), int(best["i_last"])
    idx = np.arange(a, b + 1)
    band = idx[att[idx] & (g[idx] >= lo * f_b) & (g[idx] <= hi * f_b)]
    if band.size < 3:
        return float("nan")
    slope = np.polyfit(np.abs(x[band] - best["x_tip"]), np.log(g[band]), 1)[0]
    return float(-1.0 / slope) if slope < 0 else float("inf")


def shear_lag_length(E: float, H: float, d: float, k: float, b: float = 1.0) -> float:
    """Shear-lag length ``sqrt(E H b d / k)`` of a thin strip on springs of stiffness k every d.

    A membrane (no shear, no bending) strip of axial stiffness ``E H b`` on a bed of stiffness
    ``k / d`` per length obeys ``E H b u'' = (k / d) u``: a loaded front decays as
    ``exp(-s / l)`` with this ``l``.  Kendall's force is ``F_0T = f_b sqrt(E H b / (k d)) =
    f_b l / d``, about the load of such a front with its tip spring at ``f_b`` (for ``l >> d``).

    Examples
    --------
    >>> round(shear_lag_length(5.0, 100.0, 10.0, 0.3), 2)   # the thin default: 12.9 d
    129.1
    """
    return float(np.sqrt(E * H * b * d / k))


# --------------------------------------------------------------------------------------------------
# Size effect
# --------------------------------------------------------------------------------------------------
def fit_shear_off_vs_L(L, F_S, F0T, d) -> dict:
    """Linear fit of ``F_S / F0T`` against ``L / d`` (``scipy.stats.linregress``).

    Parameters
    ----------
    L : array_like of float
        Interface lengths (nm).
    F_S : array_like of float
        Shear-off forces (pN).
    F0T : float or array_like
        Kendall force(s) used for normalisation (pN).
    d : float or array_like
        Spring spacing(s) (nm).

    Returns
    -------
    dict
        ``slope``, ``intercept``, ``stderr`` (of the slope), ``intercept_stderr``, ``r``,
        ``pvalue``, ``n`` (points used) and ``front_size_d = 1 / slope``.

    Examples
    --------
    >>> fit = fit_shear_off_vs_L([300, 600, 900], [130 * (0.0073 * 30 + 1), 130 * (0.0073 * 60 + 1),
    ...                          130 * (0.0073 * 90 + 1)], 130.0, 10.0)
    >>> round(fit["slope"], 6), round(fit["front_size_d"], 1)
    (0.0073, 137.0)
    """
    L, F_S, F0T, d = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (L, F_S, F0T, d)))
    xs = (L / d).reshape(-1)
    ys = (F_S / F0T).reshape(-1)
    ok = np.isfinite(xs) & np.isfinite(ys)
    xs, ys = xs[ok], ys[ok]
    if np.unique(xs).size < 2:
        raise ValueError("need at least two distinct finite L values to fit")
    res = stats.linregress(xs, ys)
    return {
        "slope": float(res.slope),
        "intercept": float(res.intercept),
        "stderr": float(res.stderr),
        "intercept_stderr": float(res.intercept_stderr),
        "r": float(res.rvalue),
        "pvalue": float(res.pvalue),
        "n": int(xs.size),
        "front_size_d": float(1.0 / res.slope) if res.slope != 0 else float("inf"),
    }
