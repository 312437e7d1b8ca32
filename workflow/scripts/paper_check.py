"""Rule `paper_check`: MODEL.md's "Numbers the paper states" against ours -> CSV + Markdown.

One row per check: the paper's value, ours with its uncertainty (95 % bootstrap CI over
trajectories, or the standard error of a fit), the tolerance, the rule applied and whether it
holds.  The scenes each check reads and the tolerances come from config `paper_check`.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from common import read_scene_table, read_tables, setup_logging, write_text  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from scipy import stats as sps  # noqa: E402

from frontpile import analysis  # noqa: E402

log = setup_logging(snakemake)  # noqa: F821
checks = snakemake.params.checks  # noqa: F821
summary = read_scene_table(snakemake.input.summary)  # noqa: F821
fronts = read_scene_table(snakemake.input.fronts)  # noqa: F821
rows = []


def scene(name, check):
    s = summary[summary["scene"].isin(checks[check]["scenes"])]
    if s.empty:
        raise RuntimeError(f"paper_check.{check}: no summary rows for scenes {checks[check]['scenes']}")
    return s.copy()


def add(check, quantity, paper, ours, lo=np.nan, hi=np.nan, rule="", holds=None, note=""):
    rows.append({"check": check, "quantity": quantity, "paper": paper, "ours": ours, "ours_lo": lo, "ours_hi": hi,
                 "tolerance": checks[check]["tolerance"], "rule": rule,
                 "holds": "n/a" if holds is None else holds if isinstance(holds, str) else ("yes" if holds else "no"),
                 "scenes": " ".join(checks[check]["scenes"]), "note": note})


def guarded(check):
    def deco(fn):
        if check not in checks:
            return fn
        try:
            fn(check, checks[check]["tolerance"])
        except Exception as e:  # a check whose data is missing (e.g. a coarse scene set) is reported, not fatal
            log.exception("check %s failed", check)
            add(check, "-", np.nan, np.nan, rule="could not be evaluated", holds=None, note=f"{type(e).__name__}: {e}")
        return fn
    return deco


def kdv(s):
    return s["k_on0"] * s["d"] / s["V"]


@guarded("kendall")
def _(check, tol):
    s = scene(check, check)
    z = s[s["k_on0"] == 0].iloc[0]
    add(check, "Kendall F_0T = f_b sqrt(E H b/(k d)), thin (pN)", 130.0, z["F0T_pN"],
        rule=f"|ours / paper - 1| <= {tol:g} (MODEL.md: 129 pN with b = 1 nm)",
        holds=abs(z["F0T_pN"] / 130.0 - 1) <= tol)


@guarded("peak_no_reattachment")
def _(check, tol):
    s = scene(check, check)
    z = s[s["k_on0"] == 0].iloc[0]
    add(check, "peak friction without re-attachment, thin L = 150 d (pN)", 140.0, z["F_max"],
        rule=f"|ours / paper - 1| <= {tol:g}", holds=abs(z["F_max"] / 140.0 - 1) <= tol,
        note=f"ours / F_0T = {z['F_max'] / z['F0T_pN']:.3f}; Q4, element size d, node coupling")


@guarded("mesh_refinement")
def _(check, tol):
    s = scene(check, check).sort_values(["coupling", "refine"])
    parts, holds = [], True
    worst = 0.0
    for coupling, g in s.groupby("coupling"):
        vals = g.set_index("refine")["F_max"]
        parts.append(f"{coupling}: " + ", ".join(f"r={r}: {v:.1f}" for r, v in vals.items()))
        change = vals.iloc[-1] / vals.iloc[0] - 1
        if coupling == "node":
            worst = change
        holds &= abs(change) <= tol
    add(check, "peak without re-attachment: change from r = 1 to the finest r (node coupling)", "a percent or two",
        worst, rule=f"|F(r_max) / F(r=1) - 1| <= {tol:g} for every coupling", holds=bool(holds),
        note="; ".join(parts) + " pN")


@guarded("exceeds_kendall")
def _(check, tol):
    s = scene(check, check)
    s = s[np.isclose(kdv(s), 0.6)]
    r = s.iloc[0]
    ours, lo, hi = (r["F_s_mean"] / r["F0T_pN"] - 1, r["F_s_lo"] / r["F0T_pN"] - 1, r["F_s_hi"] / r["F0T_pN"] - 1)
    add(check, "largest Phase-4 peak over Kendall, F_s / F_0T - 1, thin, k_on0 d/V = 0.6", "> 2 (200 %)",
        ours, lo, hi, rule=f"lower CI bound > 2 - {tol:g}", holds=lo > 2 - tol,
        note=f"{int(r['n_traj_phase4'])} trajectories")


def saturation(check, tol):
    s = scene(check, check)
    s = s[s["k_on0"] > 0].sort_values("k_on0")
    y, lo, hi = s["F_s_mean"].to_numpy(), s["F_s_lo"].to_numpy(), s["F_s_hi"].to_numpy()
    rho = sps.spearmanr(s["k_on0"], y).statistic
    grows = lo[-1] > hi[0]
    frac = (y[-1] - y[-2]) / (y[-1] - y[0])
    vals = ", ".join(f"{k:g}: {v / f:.2f}" for k, v, f in zip(kdv(s), y, s["F0T_pN"]))
    add(check, "F_s grows with k_on0 and saturates: share of the rise in the last grid step", "grows, saturates",
        frac, rule=f"F_s(max k) CI above F_s(min k) CI, and last-step share <= {tol:g}", holds=bool(grows and frac <= tol),
        note=f"Spearman rho = {rho:.2f}; F_s/F_0T at k_on0 d/V = {vals}")


guarded("saturation_thin")(saturation)
guarded("saturation_thick")(saturation)


def fitted_slope(check, column):
    """Rows of the check's scenes with a finite `column`, and the fit of column / F_0T against L / d."""
    s = scene(check, check)
    s = s[np.isfinite(s[column])]
    return s, analysis.fit_shear_off_vs_L(s["L"], s[column], s["F0T_pN"], s["d"])


def ci95(fit):
    return fit["slope"] - 1.96 * fit["stderr"], fit["slope"] + 1.96 * fit["stderr"]


def slope(paper):
    def fn(check, tol):
        s, fit = fitted_slope(check, "F_S")
        add(check, "slope of F_S / F_0T against L / d, k_on0 d/V = 0.6", paper, fit["slope"], *ci95(fit),
            rule=f"|ours / paper - 1| <= {tol:g}", holds=abs(fit["slope"] / paper - 1) <= tol,
            note=(f"front size 1/slope = {fit['front_size_d']:.0f} d (paper {1 / paper:.0f} d); r = {fit['r']:.3f}; "
                  f"intercept {fit['intercept']:.2f}; L/d = {', '.join(f'{v:g}' for v in s['L'] / s['d'])}; "
                  f"trajectories {', '.join(str(int(n)) for n in s['n_traj_phase4'])}"))
    return fn


guarded("slope_thin")(slope(0.0073))
guarded("slope_thick")(slope(0.0037))


def slope_largest_peak(paper):
    """Context, not a stated number: the paper's slope against another reading of 'the average of
    the peak forces in Phase 4', the mean over trajectories of each one's largest Phase-4 peak."""
    def fn(check, tol):
        s, fit = fitted_slope(check, "F_s_mean")
        ratio = fit["slope"] / paper
        add(check, "context: slope of F_s / F_0T (mean largest Phase-4 peak) against L / d, k_on0 d/V = 0.6",
            paper, fit["slope"], *ci95(fit),
            rule=(f"context, not a stated number: the paper's slope read as one of the mean largest peak; "
                  f"ours / paper = {ratio:.2f}, {'inside' if abs(ratio - 1) <= tol else 'outside'} +-{tol:g}"),
            holds="context",
            note=(f"r = {fit['r']:.3f}; F_s/F_0T = "
                  + ", ".join(f"{v:.2f} at {L / d:g} d" for v, L, d in zip(s["F_s_mean"] / s["F0T_pN"], s["L"], s["d"]))))
    return fn


guarded("context_slope_F_s_thin")(slope_largest_peak(0.0073))
guarded("context_slope_F_s_thick")(slope_largest_peak(0.0037))


def front_size(paper):
    def fn(check, tol):
        s = scene(check, check)
        z = s[s["k_on0"] == 0].iloc[0]
        f = fronts[(fronts["scene"] == z["scene"]) & (fronts["point"] == z["point"]) & (fronts["label"] == "profile")]
        f = f.sort_values("u_nm").iloc[0]
        size = f["front_length_max_nm"] / z["d"]
        d = z["d"]
        ell = analysis.shear_lag_length(z["E"], z["H"], d, z["k"])
        lam = f.get("front_decay_nm", np.nan)
        if z["H"] < ell:  # a thin strip: the membrane (shear-lag) closed form applies, H / l -> 0
            closed = (f"; closed-form shear-lag length sqrt(E H b d / k) = F_0T d / f_b = {ell / d:.1f} d "
                      f"(H / l = {z['H'] / ell:.2f}; the FE tail approaches it as H / l -> 0)")
            if np.isfinite(lam):
                closed += (f"; a front {paper:g} d long would reach down to f_b exp(-{paper:g} d / decay) = "
                           f"{np.exp(-paper * d / lam):.1g} f_b")
        else:
            closed = f" (H / l = {z['H'] / ell:.2f}: not a thin strip, no shear-lag closed form)"
        add(check, "size of the single front without re-attachment (d)", paper, size,
            rule=f"|ours / paper - 1| <= {tol:g} (paper: 'close to' 1/slope)", holds=abs(size / paper - 1) <= tol,
            note=(f"at u/L = {f['u_over_L']:.3g}, {int(f['n_fronts'])} front(s); extent where f >= 0.05 f_b "
                  f"({f.get('front_length_max_1pc_nm', np.nan) / d:.0f} d where f >= 0.01 f_b); tail decay length "
                  f"{lam / d:.1f} d{closed}"))
    return fn


guarded("front_size_thin")(front_size(137.0))
guarded("front_size_thick")(front_size(270.0))


@guarded("velocity")
def _(check, tol):
    s = scene(check, check).sort_values("V")
    rho = sps.spearmanr(s["V"], s["F_S"]).statistic
    sep = s["F_S_lo"].iloc[0] > s["F_S_hi"].iloc[-1]
    add(check, "F_S against V: Spearman rank correlation", "< 0 (slower is higher)", rho,
        rule="rho < 0 and CI of F_S at the smallest V above that at the largest", holds=bool(rho < -tol and sep),
        note="F_S/F_0T at V = " + ", ".join(f"{v:g}: {f / t:.2f}" for v, f, t in zip(s["V"], s["F_S"], s["F0T_pN"])))


@guarded("defects")
def _(check, tol):
    s = scene(check, check)
    worst, parts = -np.inf, []
    for name, g in s.groupby("scene"):
        clean = g[(g["defect_fraction"] == 0) & (g["defects"].astype(str).str.strip() == "")]
        ref = float(clean["F_max"].iloc[0])
        others = g.drop(clean.index)
        ratio = float((others["F_max"] / ref).max()) - 1
        worst = max(worst, ratio)
        parts.append(f"{name}: defect-free {ref:.1f} pN, samples {', '.join(f'{v:.1f}' for v in others['F_max'])}")
    add(check, "max over defect samples of F_max / F_max(defect-free) - 1, k_on0 = 0", "<= 0", worst,
        rule=f"ours <= {tol:g}", holds=worst <= tol, note="; ".join(parts))


@guarded("fronts_grow_with_L")
def _(check, tol):
    s = scene(check, check)
    s = s[s["k_on0"] == s["k_on0"].max()].sort_values("L")
    n0, n1 = s["fronts_mean"].iloc[0], s["fronts_mean"].iloc[-1]
    add(check, "mean number of fronts at the largest L minus at the smallest L (highest k_on0)", "> 0", n1 - n0,
        rule=f"difference > {tol:g}", holds=(n1 - n0) > tol,
        note=", ".join(f"L = {L / d:g} d: {n:.2f}" for L, d, n in zip(s["L"], s["d"], s["fronts_mean"])))


table = pd.DataFrame(rows)
Path(snakemake.output.csv).parent.mkdir(parents=True, exist_ok=True)  # noqa: F821
write_text(table.to_csv(index=False), snakemake.output.csv)  # noqa: F821


def cell(v):
    if isinstance(v, (float, np.floating)):
        return "" if not np.isfinite(v) else f"{v:.4g}"
    return str(v).replace("|", "\\|")


lines = ["| check | quantity | paper | ours (95 % interval) | tolerance | holds |", "|---|---|---|---|---|---|"]
for r in rows:
    ours = cell(r["ours"])
    if np.isfinite(r["ours_lo"]) and np.isfinite(r["ours_hi"]):
        ours += f" ({cell(r['ours_lo'])} to {cell(r['ours_hi'])})"
    lines.append(f"| {r['check']} | {cell(r['quantity'])} | {cell(r['paper'])} | {ours} | {cell(r['tolerance'])} | "
                 f"{r['holds']} |")
notes = [f"- **{r['check']}**: {r['rule']}. {r['note']}".rstrip() for r in rows]
write_text("# Paper check\n\n" + "\n".join(lines) + "\n\nRules and notes:\n\n" + "\n".join(notes) + "\n",
           snakemake.output.md)  # noqa: F821
log.info("\n%s", "\n".join(lines))
