"""Claims rules on per-point statistics: value, exceeds, compare, close, monotone, saturates, linear,
slope, defects, rate_equivalence (the catalog, :data:`frontpile.checks.claims.RULE_KINDS`, says what
each reads; intervals by the trajectory bootstrap of :func:`frontpile.checks.tables.boot`)."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from .claims import Measure, NotRun, rule
from .samples import samples
from .tables import Group, Tables, boot, deterministic


def _scene(args: Mapping) -> str:
    return args.get("scene") or (args.get("scenes") or [None])[0]


def _pooled(t: Tables, side: Mapping, args: Mapping, quantity=None) -> tuple[Group, pd.DataFrame]:
    q = side.get("quantity", quantity or args.get("quantity"))
    s = samples(t, side.get("scene", _scene(args)), side.get("where", args.get("where")), q,
                side.get("table", args.get("table")), args.get("u_over_L"), args.get("per_F0T", False))
    return Group(s["num"], s["den"], deterministic(s)), s


def _point_groups(s: pd.DataFrame, x: str) -> tuple[np.ndarray, list[Group]]:
    """Groups by point, ordered by ``x`` (``kdv``: k_on0 d / V; ``L``: L / d)."""
    s = s.copy()
    s["_x"] = (s["k_on0"] * s["d"] / s["V"] if x == "kdv" else s["L"] / s["d"] if x == "L" else s[x]).astype(float)
    xs, groups = [], []
    for _, g in sorted(s.groupby("point", sort=False), key=lambda kv: float(kv[1]["_x"].iloc[0])):
        grp = Group(g["num"], g["den"], deterministic(g))
        if not np.isfinite(grp.value()):
            continue  # no value at this point (F_s without a Phase-4 peak at k_on0 = 0)
        xs.append(float(g["_x"].iloc[0]))
        groups.append(grp)
    return np.array(xs), groups


@rule("value")
def value(t: Tables, args: Mapping) -> Measure:
    g, s = _pooled(t, {}, args)
    paper = float(args["paper"])
    v, lo, hi = boot(t, [g], lambda a: a / paper, ("value", _scene(args)), exact=deterministic(s))
    return Measure(f"{args['quantity']}{' / F_0T' if args.get('per_F0T') else ''} over the paper's {paper:g}",
                   v, lo, hi, "within", f"ours {g.value():.4g} over {g.n} trajectories", deterministic(s))


@rule("exceeds")
def exceeds(t: Tables, args: Mapping) -> Measure:
    g, s = _pooled(t, {}, args)
    v, lo, hi = boot(t, [g], lambda a: a, ("exceeds", _scene(args)), exact=deterministic(s))
    return Measure(f"{args['quantity']}{' / F_0T' if args.get('per_F0T') else ''}", v, lo, hi, "at_least",
                   f"{g.n} trajectories", deterministic(s))


def _sides(t: Tables, args: Mapping):
    """(groups of a, groups of b, pairing labels, exact): one group per pair_by value, or one pooled."""
    a_side, b_side = dict(args["a"]), dict(args["b"])
    if args.get("of") == "soft_over_stiff":
        return _soft_over_stiff(t, args, a_side, b_side)
    ga, sa = _pooled(t, a_side, args)
    gb, sb = _pooled(t, b_side, args)
    pair = args.get("pair_by")
    exact = deterministic(sa) and deterministic(sb)
    if not pair:
        return [[ga]], [[gb]], ["pooled"], exact
    pair = [pair] if isinstance(pair, str) else list(pair)
    ka, kb = _keyed(sa, pair), _keyed(sb, pair)
    keys = [k for k in ka if k in kb]
    if not keys:
        raise NotRun(f"no pairs by {pair} between a and b")
    return [[ka[k]] for k in keys], [[kb[k]] for k in keys], [str(k) for k in keys], exact


def _keyed(s: pd.DataFrame, pair) -> dict:
    s = s.copy()
    if "kdv" in pair:
        s["kdv"] = np.round(s["k_on0"] * s["d"] / s["V"], 9)
    return {k: Group(g["num"], g["den"], deterministic(g)) for k, g in s.groupby(pair, sort=True)}


def _soft_over_stiff(t: Tables, args, a_side, b_side):
    out_a, out_b, labels = [], [], []
    for side in (a_side, b_side):
        for stiffness in ("soft", "stiff"):
            where = {**(side.get("where") or {}), **args[stiffness]}
            _, s = _pooled(t, {**side, "where": where}, args)
            side.setdefault("_s", []).append(_keyed(s, list(args["pair_by"])))
    keys = [k for k in a_side["_s"][0] if all(k in d for d in (*a_side["_s"], *b_side["_s"]))]
    for k in keys:
        out_a.append([a_side["_s"][0][k], a_side["_s"][1][k]])
        out_b.append([b_side["_s"][0][k], b_side["_s"][1][k]])
        labels.append(str(k))
    if not keys:
        raise NotRun("no pairs between the soft and stiff points")
    return out_a, out_b, labels, False


def _ratio_stat(na: int, nb: int, over: str, symmetric: bool, less: bool):
    """combine(*stats of a's and b's groups, pair after pair) -> the pairs' ratio, reduced by ``over``."""
    def combine(*stats):
        ratios = []
        i = 0
        for _ in range(len(stats) // (na + nb)):
            a = stats[i] / stats[i + 1] if na == 2 else stats[i]
            b = stats[i + na] / stats[i + na + 1] if nb == 2 else stats[i + na]
            i += na + nb
            r = b / a if less else a / b
            ratios.append(np.maximum(r, 1 / r) if symmetric else r)
        r = np.vstack(ratios)
        return r.max(axis=0) if over == "max" else r.min(axis=0) if over == "min" else r.mean(axis=0)
    return combine


@rule("compare")
def compare(t: Tables, args: Mapping) -> Measure:
    ga, gb, labels, exact = _sides(t, args)
    flat = [g for pa, pb in zip(ga, gb) for g in (*pa, *pb)]
    over = args.get("over", "min")
    fn = _ratio_stat(len(ga[0]), len(gb[0]), over, bool(args.get("symmetric")), bool(args.get("less")))
    v, lo, hi = boot(t, flat, fn, ("compare", repr(args.get("a")), repr(args.get("b"))), exact=exact)
    q = args.get("quantity") or args["a"].get("quantity")
    what = "b / a" if args.get("less") else "a / b"
    return Measure(f"{q}: {what}{' (or its inverse)' if args.get('symmetric') else ''}"
                   f"{f', {over} over pairs' if len(labels) > 1 else ''}", v, lo, hi, "at_least",
                   f"pairs: {', '.join(labels)}", exact)


@rule("close")
def close(t: Tables, args: Mapping) -> Measure:
    m = compare(t, {**args, "symmetric": False})
    m.test = "within"
    return m


@rule("rate_equivalence")
def rate_equivalence(t: Tables, args: Mapping) -> Measure:
    """a over b paired by k_on0 d / V; the pair farthest from 1 in each resample."""
    ga, gb, labels, exact = _sides(t, {**args, "pair_by": "kdv"})
    flat = [g for pa, pb in zip(ga, gb) for g in (*pa, *pb)]

    def fn(*stats):
        r = np.vstack([stats[i] / stats[i + 1] for i in range(0, len(stats), 2)])
        far = np.argmax(np.abs(r - 1), axis=0)
        return r[far, np.arange(r.shape[1])]
    v, lo, hi = boot(t, flat, fn, ("rate_equivalence", repr(args.get("a"))), exact=exact)
    return Measure(f"{args.get('quantity', 'F_S')}: a / b at equal k_on0 d / V, the pair farthest from 1", v, lo, hi,
                   "within", f"pairs at k_on0 d / V = {', '.join(labels)}", exact)


def _tau(xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    """Kendall's tau-a of ys (points x resamples) against xs, for every resample."""
    i, j = np.triu_indices(len(xs), 1)
    sx = np.sign(xs[j] - xs[i])[:, None]
    return (sx * np.sign(ys[j] - ys[i])).sum(axis=0) / len(i)


@rule("monotone")
def monotone(t: Tables, args: Mapping) -> Measure:
    _, s = _pooled(t, {}, args)
    xs, groups = _point_groups(s, args["x"])
    if len(xs) < 3:
        raise NotRun(f"monotone needs 3 points, the run has {len(xs)}")
    sign = float(args.get("sign", 1))
    v, lo, hi = boot(t, groups, lambda *ys: sign * _tau(xs, np.vstack(ys)), ("monotone", _scene(args), args["x"]),
                     exact=deterministic(s))
    means = ", ".join(f"{x:g}: {g.value():.4g}" for x, g in zip(xs, groups))
    return Measure(f"Kendall tau of {args['quantity']} against {args['x']} (x {sign:+g})", v, lo, hi, "at_least",
                   f"means at {args['x']} = {means}", deterministic(s))


def _rise_per_decade(lk: np.ndarray, ys: np.ndarray, a: float, b: float) -> np.ndarray:
    """(y(b) - y(a)) / (b - a) with y interpolated linearly in log10 k (ys: points x resamples)."""
    ya = np.array([np.interp(a, lk, ys[:, r]) for r in range(ys.shape[1])])
    yb = np.array([np.interp(b, lk, ys[:, r]) for r in range(ys.shape[1])])
    return (yb - ya) / (b - a)


@rule("saturates")
def saturates(t: Tables, args: Mapping) -> Measure:
    _, s = _pooled(t, {}, {**args, "quantity": args.get("quantity", "F_s_mean")})
    s = s[s["k_on0"] > 0]
    xs, groups = _point_groups(s, "k_on0")
    if len(xs) < 3 or xs[-1] / xs[0] < 10:
        raise NotRun("saturates needs 3 rates > 0 spanning a decade")
    lk = np.log10(xs)
    top, bottom = (lk[-1] - 1, lk[-1]), (lk[0], lk[0] + 1)

    def fn(*ys):
        y = np.vstack(ys)
        return _rise_per_decade(lk, y, *top) / _rise_per_decade(lk, y, *bottom)
    v, lo, hi = boot(t, groups, fn, ("saturates", _scene(args)))
    return Measure("rise per decade of k_on0: top decade over bottom decade", v, lo, hi, "at_most",
                   f"k_on0 = {xs[0]:g} to {xs[-1]:g}; means " + ", ".join(f"{g.value():.4g}" for g in groups))


def _slope(xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    """Least-squares slope of ys (points x resamples) against xs."""
    xc = xs - xs.mean()
    return (xc[:, None] * (ys - ys.mean(axis=0))).sum(axis=0) / (xc**2).sum()


def _size_groups(t: Tables, args: Mapping, window):
    s = samples(t, _scene(args), args.get("where"), args.get("quantity", "F_S"))
    s["num"] = s["num"] / s["F0T_pN"]
    xs, groups = _point_groups(s, "L")
    keep = (xs >= window[0] - 1e-9) & (xs <= window[1] + 1e-9)
    finite = np.array([np.isfinite(g.value()) for g in groups])
    keep &= finite
    return xs[keep], [g for g, k in zip(groups, keep) if k]


@rule("linear")
def linear(t: Tables, args: Mapping) -> Measure:
    (a, b), (b2, c) = args["lower"], args["upper"]
    xs, groups = _size_groups(t, args, (a, c))
    lower, upper = (xs >= a) & (xs <= b), (xs >= b2) & (xs <= c)
    if lower.sum() < 2 or upper.sum() < 2:
        raise NotRun(f"linear needs 2 sizes in {a:g}-{b:g} d and in {b2:g}-{c:g} d, the run has "
                     f"{int(lower.sum())} and {int(upper.sum())}")

    def fn(*ys):
        y = np.vstack(ys)
        return _slope(xs[upper], y[upper]) / _slope(xs[lower], y[lower])
    v, lo, hi = boot(t, groups, fn, ("linear", _scene(args)))
    sl = [float(_slope(xs[m], np.array([[g.value()] for g, k in zip(groups, m) if k]))[0]) for m in (lower, upper)]
    return Measure(f"slope of {args.get('quantity', 'F_S')} / F_0T against L / d: upper over lower window", v, lo, hi,
                   "at_least", f"slope {sl[0]:.4g} over {a:g}-{b:g} d, {sl[1]:.4g} over {b2:g}-{c:g} d "
                   f"(sizes {', '.join(f'{x:g}' for x in xs)})")


def window_slope(t: Tables, args: Mapping):
    """(slope, lo, hi, sizes) of quantity / F_0T against L / d over ``args['window']``."""
    window = args["window"]
    xs, groups = _size_groups(t, args, window)
    if len(xs) < 2:
        raise NotRun(f"needs 2 sizes in the window {window[0]:g}-{window[1]:g} d, the run has {len(xs)}")
    v, lo, hi = boot(t, groups, lambda *ys: _slope(xs, np.vstack(ys)), ("slope", _scene(args), *window))
    return v, lo, hi, xs


@rule("slope")
def slope(t: Tables, args: Mapping) -> Measure:
    v, lo, hi, xs = window_slope(t, args)
    p = float(args["paper"])
    return Measure(f"slope of {args.get('quantity', 'F_S')} / F_0T against L / d over the paper's {p:g}",
                   v / p, lo / p, hi / p, "within", f"slope {v:.4g} over L / d = {', '.join(f'{x:g}' for x in xs)}")


@rule("defects")
def defects(t: Tables, args: Mapping) -> Measure:
    groups, parts, exact = [], [], True
    for scene in args.get("scenes") or [args["scene"]]:
        _, clean = _pooled(t, {"scene": scene, "where": args["clean"]}, args)
        _, bad = _pooled(t, {"scene": scene, "where": args["defected"]}, args)
        exact &= deterministic(clean) and deterministic(bad)
        ref = Group(clean["num"], clean["den"], deterministic(clean))
        for _, g in bad.groupby("point"):
            groups += [Group(g["num"], g["den"], deterministic(g)), ref]
            parts.append(f"{scene} {g['point'].iloc[0]}: {groups[-2].value() / ref.value():.3f}")
    over = args.get("over", "max")

    def fn(*st):
        r = np.vstack([st[i] / st[i + 1] for i in range(0, len(st), 2)])
        return r.max(axis=0) if over == "max" else r.min(axis=0)
    v, lo, hi = boot(t, groups, fn, ("defects", repr(args.get("scenes"))), exact=exact)
    return Measure(f"{args.get('quantity', 'F_max')}: defected over defect-free, {over} over samples", v, lo, hi,
                   "at_least" if args.get("above") else "at_most", "; ".join(parts), exact)
