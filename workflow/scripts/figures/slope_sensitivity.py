"""Slope sensitivity: F_S(L) and F_s(L) under the modelling choices MODEL.md leaves open.

One row of panels per strip height H in the data, two columns: (left) F_S / F_0T, the pooled
mean of the Phase-4 peaks (MODEL.md's shear-off force), (right) the mean over trajectories of the
largest Phase-4 peak F_s / F_0T, both against L / d, with bootstrap CIs, one linear fit
(frontpile.analysis.fit_shear_off_vs_L) per series and the paper's slope drawn through the first
series' smallest L.  The fitted slopes go to <figure>.csv (registry `table: true`).

Registry options (config `figures.<name>.options`):
    series: {label: [scene, ...]}  scenes pooled into one series (default: one series per scene).
        A model parameter that varies inside a series (other than L, e.g. dU) splits it further.
    paper_slope: [{H: nm, slope: ...}]  the paper's slope of F / F_0T against L / d per strip.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from figlib import Figure  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from frontpile import analysis  # noqa: E402

SPLIT = ("dU", "coupling", "element", "refine", "grading", "plane", "grip", "breaking", "k_on0", "V", "E", "k")
STATS = (("F_S", "F_S", "F_S_lo", "F_S_hi", r"$F_S / F_{0T}$ (mean Phase-4 peak)"),
         ("F_s", "F_s_mean", "F_s_lo", "F_s_hi", r"$F_s / F_{0T}$ (mean largest Phase-4 peak)"))

F = Figure(snakemake)  # noqa: F821
opts = F.spec.get("options", {}) or {}
series = opts.get("series") or {sc: [sc] for sc in F.scenes}
unknown = sorted({sc for scs in series.values() for sc in scs} - set(F.scenes))
if unknown:
    raise ValueError(f"figure {F.spec['title']!r}: options.series names scenes {unknown} not in its `scenes`")
paper = {float(e["H"]): float(e["slope"]) for e in opts.get("paper_slope", [])}

summ = F.summary()
parts = []
for label, scs in series.items():
    s = summ[summ["scene"].isin(scs)].copy()
    if s.empty:
        continue
    for H, sh in s.groupby("H"):
        keys = [c for c in SPLIT if c in sh and sh[c].nunique() > 1]
        for vals, g in (sh.groupby(keys) if keys else [((), sh)]):
            vals = vals if isinstance(vals, tuple) else (vals,)
            name = label + "".join(f", {k} = {v:g}" if isinstance(v, float) else f", {k} = {v}"
                                   for k, v in zip(keys, vals))
            parts.append((H, name, g.sort_values("L")))

Hs = sorted({H for H, _, _ in parts})
fig, axes = F.panels(max(len(Hs), 1), 2)
rows = []
if not parts:
    for ax in axes.ravel():
        F.empty(ax)
for i, H in enumerate(Hs):
    mine = [(n, g) for h, n, g in parts if h == H]
    colors = F.colors(len(mine))
    for j, (stat, col, lo, hi, ylabel) in enumerate(STATS):
        ax = axes[i, j]
        for k, (name, g) in enumerate(mine):
            g = g[np.isfinite(g[col])]
            if g.empty:
                continue
            x, f0 = g["L"] / g["d"], g["F0T_pN"]
            err = np.vstack([(g[col] - g[lo]) / f0, (g[hi] - g[col]) / f0])
            lab = name
            if x.nunique() >= 2:
                fit = analysis.fit_shear_off_vs_L(g["L"], g[col], f0, g["d"])
                xx = np.linspace(x.min(), x.max(), 20)
                ax.plot(xx, fit["intercept"] + fit["slope"] * xx, color=colors[k], lw=0.8)
                lab = f"{name}: {fit['slope']:.4f}"
                p = paper.get(float(H), np.nan)
                rows.append({"H_nm": H, "H_d": H / float(g["d"].iloc[0]), "series": name, "statistic": stat,
                             "slope": fit["slope"], "stderr": fit["stderr"], "intercept": fit["intercept"],
                             "r": fit["r"], "n_L": fit["n"], "L_d": " ".join(f"{v:g}" for v in x),
                             "trajectories": " ".join(str(int(n)) for n in g["n_run"]),
                             "paper_slope": p, "ours_over_paper": fit["slope"] / p})
            ax.errorbar(x, g[col] / f0, yerr=np.nan_to_num(err), marker="o", ms=3, capsize=2, lw=0,
                        elinewidth=0.8, color=colors[k], label=lab)
        if float(H) in paper and mine:
            g0 = mine[0][1]
            g0 = g0[np.isfinite(g0[col])]
            if len(g0):
                x0, y0 = float(g0["L"].iloc[0] / g0["d"].iloc[0]), float(g0[col].iloc[0] / g0["F0T_pN"].iloc[0])
                xx = np.linspace(x0, float((g0["L"] / g0["d"]).max()), 20)
                ax.plot(xx, y0 + paper[float(H)] * (xx - x0), color="0.3", ls="--", lw=0.9,
                        label=f"paper's slope {paper[float(H)]:g}")
        d0 = float(mine[0][1]["d"].iloc[0])
        ax.set_title(f"H = {H / d0:g} d", fontsize="small")
        ax.set_xlabel(r"$L / d$")
        ax.set_ylabel(ylabel, fontsize="x-small")
        ax.legend(fontsize="xx-small", frameon=False, title="series: slope", title_fontsize="xx-small")
F.label(axes)
table = pd.DataFrame(rows, columns=["H_nm", "H_d", "series", "statistic", "slope", "stderr", "intercept", "r", "n_L",
                                    "L_d", "trajectories", "paper_slope", "ours_over_paper"])
F.log.info("\n%s", table.to_string())
F.save_table(table)
F.save()
