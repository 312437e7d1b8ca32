"""The paper checks' rules: one function per ``kind`` of :data:`frontpile.checks.REGISTRY`, each adding rows
to a :class:`~frontpile.checks.Context` (the registry, selection and evaluation: ``frontpile.checks``)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from .. import analysis
from .core import Context, NotEvaluable, _need, _need_defects, _need_k0, _need_kdv, _need_window, _window_text, register


# ------------------------------------------------------------------------------------ the rules
def _ratio_holds(ours, paper, tol) -> bool:
    return abs(ours / paper - 1) <= tol


@register("kendall", _need_k0)
def kendall(c: Context):
    z = c.scene().query("k_on0 == 0").iloc[0]
    c.add("Kendall F_0T = f_b sqrt(E H b/(k d)), thin (pN)", z["F0T_pN"], rule=f"|ours / paper - 1| <= {c.tol:g}",
          holds=_ratio_holds(z["F0T_pN"], c.paper, c.tol),
          note=f"closed form {analysis.kendall_force(z['f_b'], z['E'], z['H'], z['k'], z['d']):.2f} pN with b = 1 nm")


@register("peak_no_reattachment", _need_k0)
def peak_no_reattachment(c: Context):
    z = c.scene().query("k_on0 == 0").iloc[0]
    c.add("peak friction without re-attachment, thin L = 150 d (pN)", z["F_max"],
          rule=f"|ours / paper - 1| <= {c.tol:g}", holds=_ratio_holds(z["F_max"], c.paper, c.tol),
          note=f"ours / F_0T = {z['F_max'] / z['F0T_pN']:.3f}; Q4, element size d, node coupling")


@register("mesh_refinement", _need(2, "refine"))
def mesh_refinement(c: Context):
    s = c.scene().sort_values(["coupling", "refine"])
    parts, holds, worst = [], True, 0.0
    for coupling, g in s.groupby("coupling"):
        vals = g.set_index("refine")["F_max"]
        parts.append(f"{coupling}: " + ", ".join(f"r={r}: {v:.1f}" for r, v in vals.items()))
        change = vals.iloc[-1] / vals.iloc[0] - 1
        if coupling == "node":
            worst = change
        holds &= abs(change) <= c.tol
    c.add("peak without re-attachment: change from r = 1 to the finest r (node coupling)", worst,
          rule=f"|F(r_max) / F(r=1) - 1| <= {c.tol:g} for every coupling", holds=bool(holds),
          note="; ".join(parts) + " pN")


@register("exceeds_kendall", _need_kdv)
def exceeds_kendall(c: Context):
    s = c.scene()
    kdv = c.spec.get("kon_dv", 0.6)
    r = s[np.isclose(s["k_on0"] * s["d"] / s["V"], kdv)].iloc[0]
    ours, lo, hi = (r["F_s_mean"] / r["F0T_pN"] - 1, r["F_s_lo"] / r["F0T_pN"] - 1, r["F_s_hi"] / r["F0T_pN"] - 1)
    c.add(f"largest Phase-4 peak over Kendall, F_s / F_0T - 1, thin, k_on0 d/V = {kdv:g}", ours, lo, hi,
          rule=f"lower CI bound > {float(c.paper):g} - {c.tol:g}", holds=bool(lo > float(c.paper) - c.tol),
          note=f"{int(r['n_traj_phase4'])} trajectories")


@register("saturation", _need(3, "k_on0", lambda p: p["k_on0"] > 0, " above 0"))
def saturation(c: Context):
    s = c.scene().query("k_on0 > 0").sort_values("k_on0")
    y, lo, hi = s["F_s_mean"].to_numpy(), s["F_s_lo"].to_numpy(), s["F_s_hi"].to_numpy()
    rho = _spearman(s["k_on0"], y)
    grows = lo[-1] > hi[0]
    frac = (y[-1] - y[-2]) / (y[-1] - y[0])
    vals = ", ".join(f"{k:g}: {v / f:.2f}" for k, v, f in zip(s["k_on0"] * s["d"] / s["V"], y, s["F0T_pN"]))
    c.add("F_s grows with k_on0 and saturates: share of the rise in the last grid step", frac,
          rule=f"F_s(max k) CI above F_s(min k) CI, and last-step share <= {c.tol:g}",
          holds=bool(grows and frac <= c.tol), note=f"Spearman rho = {rho:.2f}; F_s/F_0T at k_on0 d/V = {vals}")


def _fitted_slope(c: Context, column: str):
    """(rows in the entry's window, the window fit, its interval, every row with a finite ``column``)."""
    s = c.scene()
    s = s[np.isfinite(s[column])].sort_values("L")
    w = s[analysis.in_window(s["L"] / s["d"], c.spec.get("window_d"))]
    if (w["L"] / w["d"]).nunique() < 2:
        raise NotEvaluable(f"fewer than two L with a finite {column} in the window {_window_text(c.spec.get('window_d'))}")
    fit = analysis.fit_window(w["L"], w[column], w["F0T_pN"], w["d"])
    # two points fit exactly: no standard error, no interval
    ci = analysis.normal_interval(fit["slope"], fit["stderr"], c.confidence_level) if fit["n"] > 2 else (np.nan,) * 2
    return w, fit, ci, s


def _sizes(x) -> str:
    return ", ".join(f"{v:g}" for v in x)


def _other_windows(s: pd.DataFrame, column: str, fit: dict) -> str:
    """The slope over the windows ending where the rule's ends (>= 3 sizes), and over every size run."""
    table = analysis.window_slopes(s["L"], s[column], s["F0T_pN"], s["d"], min_sizes=3)
    ending = table[np.isclose(table["last_d"], fit["last_d"]) & ~np.isclose(table["first_d"], fit["first_d"])]
    widest = table[np.isclose(table["first_d"], table["first_d"].min()) & np.isclose(table["last_d"],
                                                                                     table["last_d"].max())]
    parts = [f"{r.first_d:g}-{r.last_d:g} d: {r.slope:.4g} ± {r.stderr:.2g}"
             for r in pd.concat([ending, widest]).drop_duplicates(["first_d", "last_d"]).itertuples()
             if not (np.isclose(r.first_d, fit["first_d"]) and np.isclose(r.last_d, fit["last_d"]))]
    return "; other windows (slope ± standard error): " + ("; ".join(parts) if parts else "none of 3 sizes or more")


def _slope_note(fit, w, s, column, paper) -> str:
    return (f"window {fit['first_d']:g}-{fit['last_d']:g} d (L/d = {_sizes(fit['sizes'])}); "
            f"front size 1/slope = {fit['front_size_d']:.0f} d (paper {1 / paper:.0f} d); r = {fit['r']:.3f}; "
            f"intercept {fit['intercept']:.2f}; trajectories {', '.join(str(int(n)) for n in w['n_traj_phase4'])}"
            + _other_windows(s, column, fit))


@register("slope", _need_window)
def slope(c: Context):
    """The slope of F_S / F_0T against L / d over the entry's window (``context: true``: a context row)."""
    w, fit, (lo, hi), s = _fitted_slope(c, "F_S")
    paper = float(c.paper)
    within = _ratio_holds(fit["slope"], paper, c.tol)
    if c.spec.get("context"):
        rule = (f"context, not a stated number: the window {_window_text(c.spec.get('window_d'))}; ours / paper = "
                f"{fit['slope'] / paper:.2f}, {'inside' if within else 'outside'} +-{c.tol:g}")
        holds = "context"
    else:
        rule, holds = f"|ours / paper - 1| <= {c.tol:g} (window rule {_window_text(c.spec.get('window_d'))})", within
    c.add(f"{'context: ' if c.spec.get('context') else ''}slope of F_S / F_0T against L / d, k_on0 d/V = 0.6, "
          f"L/d = {fit['first_d']:g}-{fit['last_d']:g}",
          fit["slope"], lo, hi, rule=rule, holds=holds, note=_slope_note(fit, w, s, "F_S", paper))


@register("front_size", _need_window)
def front_size(c: Context):
    """The paper's front size, 1 / slope of the window rule (follows from the slope: not independent)."""
    w, fit, (lo, hi), s = _fitted_slope(c, "F_S")
    paper = float(c.paper)
    size = fit["front_size_d"]
    size_lo = 1 / hi if hi > 0 else np.nan  # NaN bounds (two sizes, or a slope interval reaching 0): none
    size_hi = 1 / lo if lo > 0 else np.nan
    c.add(f"front size 1 / slope of F_S / F_0T against L / d (d), L/d = {fit['first_d']:g}-{fit['last_d']:g}",
          size, size_lo, size_hi,
          rule=(f"|ours / paper - 1| <= {c.tol:g}; follows from {c.spec.get('slope_from', 'the slope')} "
                f"(same fit), not an independent check"),
          holds=bool(size > 0 and _ratio_holds(size, paper, c.tol)),
          note=(f"slope {fit['slope']:.4g} ({lo:.4g} to {hi:.4g}) over L/d = {_sizes(fit['sizes'])}; "
                f"interval 1 / the slope's interval"))


@register("slope_largest_peak", _need_window)
def slope_largest_peak(c: Context):
    """Context, not a stated number: the paper's slope against another reading of 'the average of
    the peak forces in Phase 4', the mean over trajectories of each one's largest Phase-4 peak."""
    w, fit, (lo, hi), s = _fitted_slope(c, "F_s_mean")
    ratio = fit["slope"] / float(c.paper)
    c.add("context: slope of F_s / F_0T (mean largest Phase-4 peak) against L / d, k_on0 d/V = 0.6, "
          f"L/d = {fit['first_d']:g}-{fit['last_d']:g}",
          fit["slope"], lo, hi,
          rule=(f"context, not a stated number: the paper's slope read as one of the mean largest peak; "
                f"ours / paper = {ratio:.2f}, {'inside' if abs(ratio - 1) <= c.tol else 'outside'} +-{c.tol:g}"),
          holds="context",
          note=(f"r = {fit['r']:.3f}; F_s/F_0T = "
                + ", ".join(f"{v:.2f} at {L / d:g} d" for v, L, d in zip(s["F_s_mean"] / s["F0T_pN"], s["L"], s["d"]))
                + _other_windows(s, "F_s_mean", fit)))


@register("slope_local", _need_window)
def slope_local(c: Context):
    """Context: the local slope of F_S / F_0T against L / d between neighbouring sizes."""
    s = c.scene()
    s = s[np.isfinite(s["F_S"])].sort_values("L")
    s = s[analysis.in_window(s["L"] / s["d"], c.spec.get("window_d"))]
    local = analysis.window_slopes(s["L"], s["F_S"], s["F0T_pN"], s["d"], min_sizes=2).query("n_sizes == 2")
    if local.empty:
        raise NotEvaluable("fewer than two L with a finite F_S")
    paper = float(c.paper)
    first, last = local.iloc[0], local.iloc[-1]
    c.add(f"context: local slope of F_S / F_0T against L / d between neighbours, first pair "
          f"{first['first_d']:g}-{first['last_d']:g} d", float(first["slope"]),
          rule=(f"context, not a stated number: ours / paper = {first['slope'] / paper:.2f} at the smallest sizes, "
                f"{last['slope'] / paper:.2f} at the largest ({last['first_d']:g}-{last['last_d']:g} d)"),
          holds="context",
          note="local slopes: " + "; ".join(f"{r.first_d:g}-{r.last_d:g} d: {r.slope:.4g}" for r in local.itertuples()))


def _closed_form_note(z, lam, paper) -> str:
    d = z["d"]
    ell = analysis.shear_lag_length(z["E"], z["H"], d, z["k"])
    if z["H"] >= ell:
        return f" (H / l = {z['H'] / ell:.2f}: not a thin strip, no shear-lag closed form)"
    note = (f"; closed-form shear-lag length sqrt(E H b d / k) = F_0T d / f_b = {ell / d:.1f} d "
            f"(H / l = {z['H'] / ell:.2f}; the FE tail approaches it as H / l -> 0)")
    if np.isfinite(lam):
        note += f"; a front {paper:g} d long would reach down to f_b exp(-{paper:g} d / decay) = " \
                f"{np.exp(-paper * d / lam):.1g} f_b"
    return note


@register("front_size_static", _need_k0)
def front_size_static(c: Context):
    """Context: the extent of the single static front without re-attachment (ED Figs. 1 and 2)."""
    z = c.scene().query("k_on0 == 0").iloc[0]
    fr = c.fronts
    f = fr[(fr["scene"] == z["scene"]) & (fr["point"] == z["point"]) & (fr["label"] == "profile")]
    if f.empty:
        raise NotEvaluable(f"no stored profile at point {z['point']} of scene {z['scene']}")
    f = f.sort_values("u_nm").iloc[0]
    paper, d = float(c.paper), z["d"]
    size = f["front_length_max_nm"] / d
    lam = f.get("front_decay_nm", np.nan)
    within = _ratio_holds(size, paper, c.tol)
    c.add("context: size of the single front without re-attachment (d)", size,
          rule=(f"context, not a stated number (the paper's front size is 1 / slope): ours / paper = "
                f"{size / paper:.2f}, {'inside' if within else 'outside'} +-{c.tol:g}"), holds="context",
          note=(f"at u/L = {f['u_over_L']:.3g}, {int(f['n_fronts'])} front(s); extent where f >= 0.05 f_b "
                f"({f.get('front_length_max_1pc_nm', np.nan) / d:.0f} d where f >= 0.01 f_b); tail decay length "
                f"{lam / d:.1f} d{_closed_form_note(z, lam, paper)}"))


def _spearman(x, y) -> float:
    """Spearman's rank correlation (scipy.stats, imported here: the plan imports this module)."""
    from scipy import stats

    return float(stats.spearmanr(x, y).statistic)


@register("velocity", _need(2, "V"))
def velocity(c: Context):
    s = c.scene().sort_values("V")
    rho = _spearman(s["V"], s["F_S"])
    sep = s["F_S_lo"].iloc[0] > s["F_S_hi"].iloc[-1]
    c.add("F_S against V: Spearman rank correlation", rho,
          rule="rho < 0 and CI of F_S at the smallest V above that at the largest", holds=bool(rho < -c.tol and sep),
          note="F_S/F_0T at V = " + ", ".join(f"{v:g}: {f / t:.2f}" for v, f, t in zip(s["V"], s["F_S"], s["F0T_pN"])))


@register("defects", _need_defects)
def defects(c: Context):
    worst, parts = -np.inf, []
    for name, g in c.scene().groupby("scene"):
        clean = g[(g["defect_fraction"] == 0) & (g["defects"].astype(str).str.strip() == "")]
        if clean.empty or len(clean) == len(g):
            raise NotEvaluable(f"scene {name} lacks a defect-free point or one with defects")
        ref = float(clean["F_max"].iloc[0])
        others = g.drop(clean.index)
        worst = max(worst, float((others["F_max"] / ref).max()) - 1)
        parts.append(f"{name}: defect-free {ref:.1f} pN, samples {', '.join(f'{v:.1f}' for v in others['F_max'])}")
    c.add("max over defect samples of F_max / F_max(defect-free) - 1, k_on0 = 0", worst,
          rule=f"ours <= {c.tol:g}", holds=worst <= c.tol, note="; ".join(parts))


@register("fronts_grow_with_L", _need(2, "L"))
def fronts_grow_with_L(c: Context):
    s = c.scene()
    s = s[s["k_on0"] == s["k_on0"].max()].sort_values("L")
    if s["L"].nunique() < 2:
        raise NotEvaluable("fewer than two L at the highest k_on0")
    n0, n1 = s["fronts_mean"].iloc[0], s["fronts_mean"].iloc[-1]
    c.add("mean number of fronts at the largest L minus at the smallest L (highest k_on0)", n1 - n0,
          rule=f"difference > {c.tol:g}", holds=bool((n1 - n0) > c.tol),
          note=", ".join(f"L = {L / d:g} d: {n:.2f}" for L, d, n in zip(s["L"], s["d"], s["fronts_mean"])))
