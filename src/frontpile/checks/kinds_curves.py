"""Claims rules on F(u) and A(u): phases, contact_area, stick_slip (the catalog,
:data:`frontpile.checks.claims.RULE_KINDS`).  Curves are the stored ones (trajectories table, sampled
at the scene's ``curve_points``); k_on0 = 0 under threshold breaking is one deterministic trajectory,
its readings exact."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from .claims import Measure, NotRun, rule
from .kinds_points import _point_groups, _pooled, _scene
from .samples import samples
from .tables import Group, Tables, boot, deterministic

ZERO = 0.01  # a force below 1 % of the peak reads as zero (round-off and a last spring)


def _curves(t: Tables, args: Mapping) -> pd.DataFrame:
    c = t.rows("trajectories", _scene(args), args.get("where"))
    if c.empty:
        raise NotRun(f"no stored curves in scene {_scene(args)}")
    return c


def _one_curve(t: Tables, args: Mapping) -> pd.DataFrame:
    c = _curves(t, args)
    first = c[(c["point"] == c["point"].iloc[0]) & (c["traj"] == c["traj"].min())]
    return first.sort_values("u_nm")


def _phases_k0(F: np.ndarray) -> tuple[int, float, float]:
    """(phases seen: rise, peak, drop to zero, zero to the end; max F after the drop over the peak; the
    Phase-2 range over the peak: F within 10 % of the peak, first to last)."""
    i = int(np.argmax(F))
    peak = F[i]
    rise = i > 0 and peak > F[0]
    after = np.flatnonzero(F[i:] < ZERO * peak)
    drop = after.size > 0
    j = i + int(after[0]) if drop else len(F)
    rest = F[j:]
    zero = drop and rest.size > 1 and bool((rest < ZERO * peak).all())
    hi = np.flatnonzero(F >= 0.9 * peak)
    plateau = F[hi[0] : hi[-1] + 1]
    return (int(rise) + 1 + int(drop) + int(zero), float(rest.max() / peak) if rest.size else np.nan,
            float((plateau.max() - plateau.min()) / peak))


@rule("phases")
def phases(t: Tables, args: Mapping) -> Measure:
    part = args.get("part", "four")
    if part in ("four", "zero_after", "plateau"):
        c = _one_curve(t, args)
        n, after, spread = _phases_k0(c["F_pN"].to_numpy(float))
        exact = deterministic(c)
        if part == "four":
            return Measure("phases of F(u): rise, peak, drop to zero, zero", n, test="at_least", exact=exact,
                           note="one trajectory" + ("" if exact else " (not deterministic: no interval)"))
        if part == "zero_after":
            return Measure("largest F after the drop over the peak", after, test="at_most", exact=exact)
        return Measure("range of F over Phase 2 (F >= 0.9 F_max) over F_max", spread, test="at_most", exact=exact)
    q = {"fp_below_peak": "fp_over_pre4", "phase2_same": "pre4_over_F_S"}.get(part)
    if q is None:
        raise KeyError(f"phases: unknown part {part!r}")
    g, s = _pooled(t, {}, {**args, "quantity": q, "table": "peaks"})
    v, lo, hi = boot(t, [g], lambda a: a, ("phases", part, _scene(args)))
    name = {"fp_over_pre4": "largest Phase-4 peak over the largest before Phase 4",
            "pre4_over_F_S": "largest peak before Phase 4 over the mean Phase-4 peak"}[q]
    return Measure(name, v, lo, hi, args.get("test", "at_most"), f"{g.n} trajectories")


def _area_range(t: Tables, args: Mapping) -> Measure:
    c = _curves(t, args)
    st = samples(t, _scene(args), args.get("where"), "u_phase4")
    u4 = {(p, tr): u for p, tr, u in zip(st["point"], st["traj"], st["num"])}
    vals = []
    for (p, tr), g in c.groupby(["point", "traj"]):
        g = g[g["u_nm"] >= u4.get((p, tr), np.inf)]
        if len(g) > 2 and g["A_nm"].mean() > 0:
            vals.append(float((g["A_nm"].max() - g["A_nm"].min()) / g["A_nm"].mean()))
    if not vals:
        raise NotRun("no stored curve reaches Phase 4")
    grp = Group(vals)
    v, lo, hi = boot(t, [grp], lambda a: a, ("area_range", _scene(args)))
    return Measure("range of A over Phase 4 over its mean", v, lo, hi, "at_least", f"{grp.n} curves")


@rule("contact_area")
def contact_area(t: Tables, args: Mapping) -> Measure:
    part = args.get("part", "share")
    if part == "drops":
        c = _one_curve(t, args)
        u, A = c["u_nm"].to_numpy(float), c["A_nm"].to_numpy(float)
        at = float(args.get("at_u_over_L", 0.5)) * float(c["L"].iloc[0])
        v = float(np.interp(at, u, A) / A[0])
        return Measure(f"A at u = {args.get('at_u_over_L', 0.5):g} L over A at u = 0", v, test="at_most",
                       exact=deterministic(c))
    if part == "range":
        return _area_range(t, args)
    if part != "share":
        raise KeyError(f"contact_area: unknown part {part!r}")
    _, s = _pooled(t, {}, {**args, "quantity": "A_share", "table": "stats"})
    xs, groups = _point_groups(s, "L")
    over = args.get("over")
    fn = (lambda *a: np.vstack(a).max(axis=0)) if over == "max" else (lambda *a: np.vstack(a).min(axis=0)) \
        if over == "min" else None
    if fn is None:
        groups, fn = [Group(s["num"], s["den"])], (lambda a: a)
    v, lo, hi = boot(t, groups, fn, ("contact_share", _scene(args)), exact=deterministic(s))
    return Measure("attached length over L (Phase 4 mean)" + (f", {over} over points" if over else ""), v, lo, hi,
                   args.get("test", "at_most"), f"{len(xs)} point(s)", deterministic(s))


def _share_groups(t: Tables, args: Mapping, where=None) -> list[Group]:
    scenes = args.get("scenes") or [_scene(args)]
    out = []
    for sc in scenes:
        s = samples(t, sc, where if where is not None else args.get("where"), "stick_slip")
        out += _point_groups(s, "L")[1] if s["point"].nunique() > 1 else [Group(s["num"], s["den"])]
    return out


@rule("stick_slip")
def stick_slip(t: Tables, args: Mapping) -> Measure:
    part = args.get("part", "present")
    if part == "present":
        groups = _share_groups(t, args)
        v, lo, hi = boot(t, groups, lambda *a: np.vstack(a).min(axis=0), ("stick_slip", repr(args)))
        return Measure("share of trajectories with a Phase-4 stick-slip peak, least over points", v, lo, hi,
                       "at_least", f"{len(groups)} point(s)")
    if part == "contrast":
        sa, sb = samples(t, _scene(args), args["a"], "stick_slip"), samples(t, _scene(args), args["b"], "stick_slip")
        a, b = Group(*_cols(sa), deterministic(sa)), Group(*_cols(sb), deterministic(sb))
        v, lo, hi = boot(t, [a, b], lambda x, y: x - y, ("stick_slip_contrast", _scene(args)))
        return Measure("share with a Phase-4 stick-slip peak: a minus b", v, lo, hi, "at_least",
                       f"a {a.value():.2f} ({a.n}), b {b.value():.2f} ({b.n})")
    if part == "drop_share":
        d = samples(t, _scene(args), args.get("where"), "drop", "peaks")
        f = samples(t, _scene(args), args.get("where"), "F_mean")
        v, lo, hi = boot(t, [Group(*_cols(d)), Group(*_cols(f))], lambda x, y: x / y, ("drop_share", _scene(args)))
        return Measure("mean Phase-4 slip over the Phase-4 mean force", v, lo, hi, "at_least")
    if part == "abrupt":
        return _abrupt(t, args)
    raise KeyError(f"stick_slip: unknown part {part!r}")


def _cols(s: pd.DataFrame):
    return s["num"].to_numpy(float), s["den"].to_numpy(float)


def _slip_shares(u: np.ndarray, F: np.ndarray, peaks: np.ndarray, small: float) -> tuple[int, int, int, int]:
    """(sticks with a small drop, sticks, slips of more than one drop, slips) of one sampled curve: a
    slip runs from a Phase-4 peak to the lowest force before the next, a stick from there to the next."""
    dF = np.diff(F)
    sticks = multi = n_stick = n_slip = 0
    prev = None
    bounds = [*peaks, u[-1]]
    for a, b in zip(bounds[:-1], bounds[1:]):
        seg = np.flatnonzero((u >= a) & (u <= b))
        if seg.size < 2:
            continue
        trough = seg[int(np.argmin(F[seg]))]
        slip = np.arange(seg[0], trough)
        n_slip += 1
        multi += int((dF[slip] < 0).sum() > 1) if slip.size else 0
        if prev is not None:
            stick = np.arange(prev, seg[0])
            n_stick += 1
            sticks += int(((dF[stick] < 0) & (-dF[stick] < small)).any()) if stick.size else 0
        prev = trough
    return sticks, n_stick, multi, n_slip


def _curves_with_peaks(t: Tables, args: Mapping):
    """Each stored curve (sorted by u) with its trajectory's Phase-4 peak rows and their sorted u."""
    c = _curves(t, args)
    p = t.rows("peaks", _scene(args), args.get("where"))
    p = p[p["phase4"].astype(bool)]
    for (point, traj), g in c.groupby(["point", "traj"]):
        mine = p[(p["point"] == point) & (p["traj"] == traj)]
        yield g.sort_values("u_nm"), mine, np.sort(mine["u_peak"].to_numpy(float))


@rule("incremental_slips")
def incremental_slips(t: Tables, args: Mapping) -> Measure:
    """Small drops within the stick phases and slips of several drops, from the stored (sampled) curves."""
    rows = []
    for g, mine, pk in _curves_with_peaks(t, args):
        if pk.size < 2:
            continue
        small = float(args.get("prominence", 0.1)) * float(mine["F0T_pN"].iloc[0])
        rows.append(_slip_shares(g["u_nm"].to_numpy(float), g["F_pN"].to_numpy(float), pk, small))
    if not rows:
        raise NotRun(f"no stored curve of {_scene(args)} with two Phase-4 peaks")
    r = np.array(rows, dtype=float)
    sticks, slips = Group(r[:, 0], r[:, 1]), Group(r[:, 2], r[:, 3])
    v, lo, hi = boot(t, [sticks, slips], lambda a, b: np.minimum(a, b), ("incremental_slips", _scene(args)))
    return Measure("the lesser of: share of sticks with a small drop, share of slips of several drops", v, lo, hi,
                   "at_least", f"sticks {sticks.value():.2f}, slips {slips.value():.2f} over {sticks.n} curves "
                   "(sampled curves: drops closer than a sample merge)")


def _fall_over_rise(u: np.ndarray, F: np.ndarray, peaks: np.ndarray) -> list[float]:
    """Per Phase-4 peak after the first: the displacement of the fall to the next trough over that of
    the rise from the trough before."""
    out, prev = [], None
    bounds = [*peaks, u[-1]]
    for a, b in zip(bounds[:-1], bounds[1:]):
        seg = np.flatnonzero((u >= a) & (u <= b))
        if seg.size < 2:
            continue
        trough = seg[int(np.argmin(F[seg]))]
        if prev is not None and u[seg[0]] > u[prev]:
            out.append(float((u[trough] - u[seg[0]]) / (u[seg[0]] - u[prev])))
        prev = trough
    return out


def _abrupt(t: Tables, args: Mapping) -> Measure:
    """Median over the stored curves' Phase-4 peaks of the fall's displacement over the rise's."""
    ratios, n_curves = [], 0
    for g, _, pk in _curves_with_peaks(t, args):
        n_curves += 1
        ratios += _fall_over_rise(g["u_nm"].to_numpy(float), g["F_pN"].to_numpy(float), pk)
    if not ratios:
        raise NotRun(f"no stored curve of {_scene(args)} with two Phase-4 peaks")
    r = np.asarray(ratios)
    v, lo, hi = float(np.median(r)), np.nan, np.nan
    if r.size >= 5:  # the cycles are the sample (a statement about each cycle), bootstrapped
        idx = t.rng("abrupt", _scene(args)).integers(0, r.size, size=(t.n_resamples, r.size))
        lo, hi = np.quantile(np.median(r[idx], axis=1), [(1 - t.level) / 2, (1 + t.level) / 2])
    return Measure("median fall over rise displacement of the Phase-4 stick-slip cycles", v, lo, hi, "at_most",
                   f"{r.size} cycles in {n_curves} curve(s), bootstrap over cycles")
