"""Phase 4 (steady sliding) and the exact curve average.

Phase 4, :func:`phase4_onset`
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

Units: nm, pN.  Every event contributes two samples at the same ``u`` (just before and just after
the jump) to the exact curve the simulator returns.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

__all__ = ["phase4_onset", "mean_over_u"]

_BREAK, _ATTACH = 1, 2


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
