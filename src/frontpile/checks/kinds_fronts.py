"""Claims rules on the adhesive fronts and the force profiles: fronts_value, fronts_trend, fronts_compare,
fronts_similar, front_spacing, front_size, general_law, load_spread, strained_share, gaps (the catalog,
:data:`frontpile.checks.claims.RULE_KINDS`).  Fronts are those of
:func:`frontpile.analysis.fronts.find_fronts`; the unit of every interval is the trajectory (its
snapshots are correlated: they are one sample)."""

from __future__ import annotations

from collections.abc import Callable, Mapping

import numpy as np
import pandas as pd

from ..analysis.fronts import find_fronts
from .claims import Measure, NotRun, rule
from .kinds_points import _point_groups, _scene, window_slope
from .samples import samples
from .tables import Group, Tables, boot, deterministic


def _fronts_samples(t: Tables, args: Mapping, side: Mapping | None = None, measure: str | None = None) -> pd.DataFrame:
    side = side or {}
    return samples(t, side.get("scene", _scene(args)), side.get("where", args.get("where")),
                   measure or args.get("measure", "count"), "fronts", args.get("u_over_L"))


def _label(args) -> str:
    return {"count": "fronts per profile", "density": "fronts per 100 d", "force": "force per front / F_0T",
            "force_density": "front force per 100 d / F_0T", "coverage": "fronts' extent over L",
            "single": "share of profiles with one front",
            "growth": "growth of the fronts per profile (largest L over smallest)",
            }.get(args.get("measure", "count"), args.get("measure"))


@rule("fronts_value")
def fronts_value(t: Tables, args: Mapping) -> Measure:
    s = _fronts_samples(t, args)
    g = Group(s["num"], s["den"])
    exact = deterministic(s)
    paper = float(args.get("paper", 1.0)) if args.get("test") == "within" else 1.0
    v, lo, hi = boot(t, [g], lambda a: a / paper, ("fronts_value", _scene(args), args.get("measure")), exact=exact)
    return Measure(_label(args) + (f" over the paper's {paper:g}" if paper != 1.0 else ""), v, lo, hi,
                   args.get("test", "at_least"), f"{g.n} trajectories", exact)


@rule("fronts_trend")
def fronts_trend(t: Tables, args: Mapping) -> Measure:
    s = _fronts_samples(t, args)
    xs, groups = _point_groups(s, "L")
    if len(xs) < 2:
        raise NotRun(f"fronts_trend needs 2 sizes, the run has {len(xs)}")
    ends = [groups[0], groups[-1]]
    v, lo, hi = boot(t, ends, lambda a, b: b / a, ("fronts_trend", _scene(args), repr(args.get("where"))),
                     exact=deterministic(s))
    trend = args.get("trend", "grows")
    return Measure(f"{_label(args)}: at L = {xs[-1]:g} d over L = {xs[0]:g} d", v, lo, hi,
                   "at_least" if trend == "grows" else "within",
                   "means " + ", ".join(f"{x:g} d: {g.value():.3g} ({g.n} traj.)" for x, g in zip(xs, groups)),
                   deterministic(s))


def _growth_compare(t: Tables, args: Mapping) -> Measure:
    """measure growth: (count at the largest L over the smallest) of a, over the same of b."""
    ends = []
    for side in ("a", "b"):
        xs, groups = _point_groups(_fronts_samples(t, args, args[side], "count"), "L")
        if len(xs) < 2:
            raise NotRun(f"fronts_compare growth: side {side} needs 2 sizes, the run has {len(xs)}")
        ends += [groups[0], groups[-1]]
    v, lo, hi = boot(t, ends, lambda a0, a1, b0, b1: (a1 / a0) / (b1 / b0),
                     ("fronts_compare", "growth", repr(args["a"]), repr(args["b"])))
    return Measure(f"{_label(args)}: a over b", v, lo, hi, "at_least",
                   "a " + ", ".join(f"{g.value():.3g} ({g.n} traj.)" for g in ends[:2])
                   + "; b " + ", ".join(f"{g.value():.3g} ({g.n} traj.)" for g in ends[2:]))


@rule("fronts_compare")
def fronts_compare(t: Tables, args: Mapping) -> Measure:
    if args.get("measure") == "growth":
        return _growth_compare(t, args)
    sa, sb = _fronts_samples(t, args, args["a"]), _fronts_samples(t, args, args["b"])
    ga, gb = Group(sa["num"], sa["den"]), Group(sb["num"], sb["den"])
    v, lo, hi = boot(t, [ga, gb], lambda a, b: a / b, ("fronts_compare", repr(args["a"]), repr(args["b"])))
    return Measure(f"{_label(args)}: a over b", v, lo, hi, "within" if args.get("close") else "at_least",
                   f"a {ga.value():.3g} ({ga.n} traj.), b {gb.value():.3g} ({gb.n} traj.)")


# ------------------------------------------------------------------------------ per-profile readings
def _profiles(t: Tables, scene: str, where, u_over_L) -> pd.DataFrame:
    p = t.rows("profiles", scene, where)
    p = p[p["label"].astype(str) == "profile"]
    if u_over_L is not None:
        p = p[(p["u_over_L"] >= u_over_L[0] - 1e-9) & (p["u_over_L"] <= u_over_L[1] + 1e-9)]
    if p.empty:
        raise NotRun(f"no stored profiles of scene {scene} at u/L in {u_over_L}")
    return p


def per_profile(t: Tables, scene: str, where, u_over_L, fn: Callable) -> pd.DataFrame:
    """``fn(x, f, attached, f_b, L)`` -> (num, den) of every stored profile, one row per profile with
    point, traj and the point's parameters (the trajectory is the resampling unit)."""
    p = _profiles(t, scene, where, u_over_L)
    rows = []
    for (point, traj, _snap), g in p.groupby(["point", "traj", "snapshot"], sort=True):
        g = g.sort_values("x_nm")
        num, den = fn(g["x_nm"].to_numpy(float), g["f_pN"].to_numpy(float), g["attached"].to_numpy(bool),
                      float(g["f_b"].iloc[0]), float(g["L"].iloc[0]))
        rows.append({"point": point, "traj": int(traj), "num": num, "den": den,
                     **{c: g[c].iloc[0] for c in ("L", "d", "k_on0", "V", "breaking", "f_b") if c in g.columns}})
    return pd.DataFrame(rows)


def _traj_group(df: pd.DataFrame) -> Group:
    df = df[np.isfinite(df["num"].astype(float)) & np.isfinite(df["den"].astype(float))]
    agg = df.groupby(["point", "traj"])[["num", "den"]].sum()
    return Group(agg["num"], agg["den"])


def _profile_rule(t: Tables, args: Mapping, fn: Callable, name: str, test: str) -> Measure:
    df = per_profile(t, _scene(args), args.get("where"), args.get("u_over_L"), fn)
    g = _traj_group(df)
    exact = deterministic(df.assign(breaking=df.get("breaking", "threshold")))
    v, lo, hi = boot(t, [g], lambda a: a, (name, _scene(args), repr(args.get("where"))), exact=exact)
    return Measure(name, v, lo, hi, args.get("test", test), f"{len(df)} profiles, {g.n} trajectories", exact)


@rule("load_spread")
def load_spread(t: Tables, args: Mapping) -> Measure:
    bins, level = int(args.get("bins", 10)), float(args.get("level", 0.1))

    def fn(x, f, att, f_b, L):
        load = np.where(att, np.abs(f), 0.0)
        idx = np.minimum((x / L * bins).astype(int), bins - 1)
        means = np.bincount(idx, load, bins) / np.maximum(np.bincount(idx, minlength=bins), 1)
        return float((means >= level * f_b).mean()), 1.0
    return _profile_rule(t, args, fn, f"share of the {bins} parts of the interface with a mean load >= {level:g} f_b",
                         "at_least")


@rule("strained_share")
def strained_share(t: Tables, args: Mapping) -> Measure:
    level = float(args.get("level", 0.05))

    def fn(x, f, att, f_b, L):
        return float((att & (np.abs(f) >= level * f_b)).mean()), 1.0
    return _profile_rule(t, args, fn, f"share of the springs with f >= {level:g} f_b", "at_most")


@rule("gaps")
def gaps(t: Tables, args: Mapping) -> Measure:
    n_min = int(args.get("min_run", 3))

    def fn(x, f, att, f_b, L):
        idx = np.flatnonzero(att)
        if idx.size < 2:
            return 0.0, 1.0
        return float((np.diff(idx) - 1 >= n_min).any()), 1.0
    return _profile_rule(t, args, fn, f"share of profiles with an interior run of >= {n_min} detached springs",
                         "at_least")


@rule("fronts_similar")
def fronts_similar(t: Tables, args: Mapping) -> Measure:
    def fn(x, f, att, f_b, L):
        fr = find_fronts(x, f, att, f_b)
        if len(fr) < 2:
            return np.nan, np.nan
        force = fr["force_sum"].to_numpy()
        return float(force.std() / force.mean()), 1.0
    m = _profile_rule(t, args, fn, "coefficient of variation of the force per front (profiles with 2+ fronts)",
                      "at_most")
    m.test = "at_most"
    return m


def static_extent(t: Tables, static: Mapping, extent: float, min_margin: float | None) -> tuple[float, str]:
    """Length (d) of the single static front: the longest extent (load >= ``extent`` f_b) over the
    static scene's stored profiles whose front ends at least ``min_margin`` d from the interface's far
    end (else NotRun: the interface is too short for the front)."""
    p = _profiles(t, static["scene"], static.get("where"), None)
    best, note = np.nan, ""
    for (_point, _traj, _snap), g in p.groupby(["point", "traj", "snapshot"], sort=True):
        g = g.sort_values("x_nm")
        d, L = float(g["d"].iloc[0]), float(g["L"].iloc[0])
        fr = find_fronts(g["x_nm"], g["f_pN"], g["attached"], float(g["f_b"].iloc[0]), extent_fraction=extent)
        if fr.empty:
            continue
        r = fr.loc[fr["length"].idxmax()]
        margin = (min(r["x_first"], r["x_last"]) if r["direction"] > 0 else L - max(r["x_first"], r["x_last"])) / d
        if min_margin is not None and margin < min_margin:
            continue
        if not np.isfinite(best) or r["length"] / d > best:
            best, note = float(r["length"] / d), f"static front {r['length'] / d:.0f} d at u/L = " \
                f"{g['u_over_L'].iloc[0]:.3g} ({margin:.0f} d from the interface's end)"
    if not np.isfinite(best):
        raise NotRun(f"no static front in {static['scene']} ending {min_margin} d or more from the interface's end")
    return best, note


@rule("front_size")
def front_size(t: Tables, args: Mapping) -> Measure:
    size, note = static_extent(t, args["static"], float(args.get("extent", 0.05)), args.get("min_margin"))
    v, lo, hi, xs = window_slope(t, args)
    inv = (1 / v / size, 1 / hi / size if hi > 0 else np.nan, 1 / lo / size if lo > 0 else np.nan)
    return Measure("front size 1 / slope over the single static front", *inv, "within",
                   f"1 / slope = {1 / v:.0f} d over L / d = {', '.join(f'{x:g}' for x in xs)}; {note}")


@rule("front_spacing")
def front_spacing(t: Tables, args: Mapping) -> Measure:
    static = args["static"]
    size, note = static_extent(t, static, float(args.get("extent", 0.05)), args.get("min_margin"))
    gaps_seen = []

    def fn(x, f, att, f_b, L):
        fr = find_fronts(x, f, att, f_b)
        for _, same in fr.groupby("direction"):
            tips = np.sort(same["x_tip"].to_numpy())
            if tips.size > 1:
                gaps_seen.append(float(np.diff(tips).min()))
        return 0.0, 1.0
    df = per_profile(t, _scene(args), args.get("where"), args.get("u_over_L"), fn)
    if not gaps_seen:
        raise NotRun(f"no profile of {_scene(args)} with two fronts facing the same way ({len(df)} profiles)")
    d = float(df["d"].iloc[0])
    least = min(gaps_seen) / d / size
    return Measure("least tip-to-tip gap between neighbouring fronts over the static front's size", least, least,
                   least, "at_most", f"{len(gaps_seen)} pairs in {len(df)} profiles; {note}", True)


@rule("general_law")
def general_law(t: Tables, args: Mapping) -> Measure:
    """F_S over (fronts per profile x force per front), each size of the fronts scene; the size farthest
    from 1 (F_S from ``summary_scene`` at the same L)."""
    count = samples(t, _scene(args), args.get("where"), "count", "fronts", args.get("u_over_L"))
    force = samples(t, _scene(args), args.get("where"), "force", "fronts", args.get("u_over_L"))
    fs = samples(t, args["summary_scene"], args.get("where"), "F_S")
    groups, sizes = [], []
    for L in sorted(set(count["L"]) & set(fs["L"])):
        for s in (count, force, fs):
            g = s[np.isclose(s["L"], L)]
            num = g["num"] / g["F0T_pN"] if s is fs else g["num"]
            groups.append(Group(num, g["den"]))
        sizes.append(L / float(count["d"].iloc[0]))
    if not sizes:
        raise NotRun("no size in both the fronts scene and the summary scene")

    def fn(*st):
        r = np.vstack([st[i + 2] / (st[i] * st[i + 1]) for i in range(0, len(st), 3)])
        far = np.argmax(np.abs(r - 1), axis=0)
        return r[far, np.arange(r.shape[1])]
    v, lo, hi = boot(t, groups, fn, ("general_law", _scene(args)))
    return Measure("F_S / F_0T over (fronts x force per front / F_0T), the size farthest from 1", v, lo, hi, "within",
                   f"sizes {', '.join(f'{x:g}' for x in sizes)} d")
