"""Adhesive fronts: crack-like force profiles along the interface.

Adhesive fronts, :func:`find_fronts` / :func:`count_fronts`
    The load of spring ``i`` is ``g_i = |f_i|`` if attached, 0 if detached.  Positions are sorted
    first.  With re-attachment a front's tail is dotted with springs that have just broken or just
    re-attached (no load or little), so the rule reads the profile as its envelope first: a spring's
    load is raised to the lower of the largest loads within ``envelope`` springs on either side
    (default 2: a dip at most that wide is filled; a monotone profile is unchanged), and the
    *neighbour* of a spring on one side is the next attached spring across at most ``max_gap``
    detached ones (default 2); a longer run of detached springs is a detached zone.  With both 0 the
    rule reads the raw profile, spring by spring.  An adhesive front is a crack-like profile: a tip
    loaded close to ``f_b`` bordering a detached (or unloaded) zone on one side, the *ahead* side,
    and a loaded tail on the other side in which the force decays away from the tip.  Spring ``i``
    with direction ``s = +1`` (detached zone at larger ``x``) or ``s = -1`` is the tip of a front
    when all of

    (a) tip: ``i`` is attached and ``g_i >= tip_fraction * f_b`` (default 0.7);
    (b) sharp edge ahead: walking from ``i`` to side ``s`` across runs of at most ``tail_gap``
        detached springs (default 8), the load falls ``drop_fraction * f_b`` (default 0.5) or more
        below ``g_i`` or a detached zone (a longer run) begins before a spring as loaded as ``i`` and
        within ``edge_springs`` + 1 attached springs (default 2: a lone spring left or re-attached at
        the edge below the tip is read past), or the interface ends there and ``ends_detached``
        (default True: beyond the interface nothing holds);
    (c) continuous behind: ``i`` has a neighbour on side ``-s`` and
        ``g_i - g_behind < drop_fraction * f_b`` (this also makes a spring the tip of at most one
        front);
    (d) decaying tail: walk from the tip away from the edge, neighbour after neighbour (across runs
        of at most ``tail_gap`` detached springs), stopping at a longer detached run, before the
        next spring that satisfies (a) and (b) for the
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

    ``n_springs`` counts the attached springs of the extent.

    Consequences: a detached profile, a uniformly loaded profile (no decay) and a profile below
    ``tip_fraction * f_b`` have no fronts; a lone loaded spring is no front; small noise (well below
    ``drop_fraction * f_b``) creates no tips.  Two fronts piled up without a detached gap between
    them are resolved when the load just ahead of the rear tip (the far end of the next front's
    tail) is at least ``drop_fraction * f_b`` below it, i.e. for exponential tails of length ``l``
    when the tips are more than about ``0.7 l + d`` apart and the front ahead rises over more than
    about ``2 envelope`` springs (``l`` of 5 springs and more with the default); closer or steeper
    tips read as one front with a notch.  With a detached gap between them, the front ahead needs only its own tail: at least
    ``min_springs`` springs above ``tail_fraction * f_b`` and a decay by ``drop_fraction * f_b``
    (about ``max(min_springs + 1, 0.7 l / d + 1)`` attached springs for an exponential tail).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

__all__ = ["FRONT_COLUMNS", "MAX_GAP", "TAIL_GAP", "EDGE_SPRINGS", "ENVELOPE", "find_fronts", "count_fronts",
           "front_decay_length"]

#: Default of ``max_gap``: detached springs the continuity behind a tip (rule (c)) looks across.
MAX_GAP = 2
#: Default of ``tail_gap``: detached springs a front's tail walk crosses (rule (d)).  Behind a tip the
#: strip is continuous: at low re-attachment rates (k_on0 d / V = 0.06) springs broken in the tail
#: stay detached for about V / k_on0 = 17 d of sliding, and runs of 4 to 8 detached springs dot a tail
#: a reader sees as one crack-like rise (Fig. 2a-b); a run this long ends the tail.
TAIL_GAP = 8
#: Default of ``edge_springs``: attached springs ahead of a tip, each below it, that rule (b) reads past
#: before the drop (a spring re-attached at the edge of the detached zone, or left there loaded).
EDGE_SPRINGS = 2
#: Default of ``envelope``: the load read at a spring is the largest within this many springs of it.
ENVELOPE = 2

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
    max_gap: int = MAX_GAP,
    envelope: int = ENVELOPE,
    tail_gap: int | None = None,
    edge_springs: int = EDGE_SPRINGS,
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
min_separation, ends_detached, max_gap, envelope, tail_gap, edge_springs
        Thresholds of the rule in the module docstring (defaults 0.7, 0.5, 0.2, 3, 0.1, 0.05, 0,
        True, :data:`MAX_GAP`, :data:`ENVELOPE`, :data:`TAIL_GAP` (0 with ``max_gap`` 0: the raw
        reading), :data:`EDGE_SPRINGS`).  ``min_separation`` is a distance in the units of ``x``;
        ``max_gap``, ``envelope``, ``tail_gap`` and ``edge_springs`` count springs.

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
    x, g, att = _sorted_profile(x, f, attached)
    if not (np.isfinite(f_b) and f_b > 0):
        raise ValueError(f"f_b must be positive, got {f_b}")
    g = np.where(att, g, 0.0)
    n = x.size
    tip_level = tip_fraction * f_b
    drop = drop_fraction * f_b
    tail_level = tail_fraction * f_b
    rise = rise_tolerance * f_b
    extent_level = extent_fraction * f_b

    load, g, before, after = _read_profile(g, att, max_gap, envelope)

    tail_gap = (TAIL_GAP if max_gap > 0 else 0) if tail_gap is None else tail_gap
    if int(tail_gap) != tail_gap or tail_gap < max_gap:
        raise ValueError(f"tail_gap must be a whole number >= max_gap ({max_gap}), got {tail_gap}")

    def _neighbour(i: int, s: int, gap: int = max_gap) -> int:
        """The attached neighbour of i on side s across at most ``gap`` detached springs (-1: none)."""
        j = int(after[i] if s > 0 else before[i])
        return j if j >= 0 and abs(j - i) - 1 <= gap else -1

    def _is_tip(i: int, s: int) -> bool:
        """Rules (a) and (b): loaded spring with a sharp edge on side s."""
        if not (att[i] and g[i] >= tip_level):
            return False
        m = i
        for _ in range(edge_springs + 1):
            a = _neighbour(m, s, tail_gap)
            if a < 0:
                remaining = n - 1 - m if s > 0 else m  # springs between m and the end of the interface
                further = int(after[m] if s > 0 else before[m]) >= 0
                return bool(further or remaining > tail_gap or ends_detached)
            if g[i] - g[a] >= drop:
                return True
            if g[a] >= g[i]:
                return False
            m = a
        return False

    fronts = []
    for i in np.flatnonzero(att & (g >= tip_level)):
        for s in (1, -1):
            b = _neighbour(i, -s)  # behind
            if not _is_tip(i, s) or b < 0 or g[i] - g[b] >= drop:
                continue
            run = []
            m = b
            while m >= 0 and not _is_tip(m, s):
                run.append(m)
                m = _neighbour(m, -s, tail_gap)
            front = _front_of(i, s, run, x, g, drop, tail_level, extent_level, rise, min_springs) if run else None
            if front is not None:
                fronts.append(front)
    fronts.sort(key=lambda r: r["x_tip"])
    if min_separation > 0:
        fronts = _merge_close(fronts, min_separation)
    return _front_table(fronts, x, att, load)


def _front_of(i, s, run, x, g, drop, tail_level, extent_level, rise, min_springs) -> dict | None:
    """The front whose tip is spring i (detached side s) and whose tail is ``run`` (the springs behind
    the tip, nearest first), with its extent (module docstring); None where the tail is too short or
    does not decay (rule (d))."""
    loads = g[run]
    below = np.flatnonzero(loads < tail_level)
    n_tail = int(below[0]) if below.size else len(run)
    if n_tail < min_springs or loads.min() > g[i] - drop:
        return None
    running_min = np.minimum.accumulate(np.concatenate([[g[i]], loads]))[:-1]
    stop = np.flatnonzero((loads < extent_level) | (loads > running_min + rise))
    n_ext = int(stop[0]) if stop.size else len(run)
    members = [i] + run[:n_ext]
    return {"i_tip": int(i), "x_tip": x[i], "f_tip": g[i], "direction": s, "n_tail": n_tail,
            "i_first": int(min(members)), "i_last": int(max(members))}


def _front_table(fronts: list, x, att, load) -> pd.DataFrame:
    """The fronts found as the table :func:`find_fronts` returns (its extent's positions, length,
    springs and summed load added)."""
    if not fronts:
        return _empty_fronts()
    out = pd.DataFrame(fronts)
    out["x_first"] = x[out["i_first"]]
    out["x_last"] = x[out["i_last"]]
    out["length"] = (out["x_last"] - out["x_first"]).abs()
    out["n_springs"] = [int(att[a : b + 1].sum()) for a, b in zip(out["i_first"], out["i_last"])]
    out["force_sum"] = [load[a : b + 1].sum() for a, b in zip(out["i_first"], out["i_last"])]
    return out[list(FRONT_COLUMNS)].reset_index(drop=True)


def _sorted_profile(x, f, attached):
    """(x, |f|, attached) as float, float, bool arrays sorted by x (checked: same length, finite)."""
    x = np.asarray(x, dtype=float).reshape(-1)
    g = np.abs(np.asarray(f, dtype=float).reshape(-1))
    att = np.ones(x.size, bool) if attached is None else np.asarray(attached, bool).reshape(-1)
    if not (x.size == g.size == att.size):
        raise ValueError("x, f and attached must have the same length")
    if not (np.isfinite(x).all() and np.isfinite(g).all()):
        raise ValueError("x and f must be finite")
    order = np.argsort(x, kind="stable")
    return x[order], g[order], att[order]


def _read_profile(g: np.ndarray, att: np.ndarray, max_gap: int, envelope: int):
    """(own loads, loads as the rule reads them, nearest attached spring below / above each index, -1:
    none) of a sorted profile whose detached springs carry 0 (module docstring: the envelope)."""
    for name, v in (("max_gap", max_gap), ("envelope", envelope)):
        if int(v) != v or v < 0:
            raise ValueError(f"{name} must be a whole number >= 0, got {v}")
    n = g.size
    load = g
    if envelope > 0 and n:  # fill dips: a spring reads the lower of the largest loads on its two sides
        padded = np.concatenate([np.zeros(envelope), g, np.zeros(envelope)])
        win = np.lib.stride_tricks.sliding_window_view(padded, envelope)
        left, right = win[:n].max(axis=1), win[envelope + 1 :].max(axis=1)
        g = np.maximum(g, np.minimum(left, right))
    pos = np.arange(n)
    att_pos = np.where(att, pos, -1)
    before = np.concatenate([[-1], np.maximum.accumulate(att_pos)[:-1]]) if n else att_pos
    att_pos_r = np.where(att, pos, n)
    after = np.concatenate([np.minimum.accumulate(att_pos_r[::-1])[::-1][1:], [n]]) if n else att_pos_r
    return load, g, before, np.where(after >= n, -1, after)


def _merge_close(fronts: list[dict], min_separation: float) -> list[dict]:
    """Merge tips of the same direction closer than ``min_separation`` (keep the larger tip)."""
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
    return merged


def _empty_fronts() -> pd.DataFrame:
    cols = {c: pd.Series(dtype=int if c.startswith(("i_", "n_")) or c == "direction" else float)
            for c in FRONT_COLUMNS}
    return pd.DataFrame(cols)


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
    (``find_fronts(x, f, attached, f_b, extent_fraction=lo, **rule)``) is already at hand.  Over its
    springs with load between ``lo * f_b`` and ``hi * f_b``, ``ln |f|`` is fitted linearly against the
    distance from the tip; the result is ``-1 / slope``.  NaN if the profile has no front or fewer
    than three springs in that band.
    A thin strip's shear-lag front is exponential with the length :func:`shear_lag_length`.

    Examples
    --------
    >>> x = 10.0 * np.arange(200)
    >>> f = np.where(x <= 1500, 9.0 * np.exp(-(1500 - x) / 130.0), 0.0)
    >>> round(front_decay_length(x, f, x <= 1500, 10.0), 6)
    130.0
    """
    x, g, att = _sorted_profile(x, f, attached)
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
