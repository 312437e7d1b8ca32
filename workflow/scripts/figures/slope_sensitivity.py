"""Slope sensitivity: F_S(L) and F_s(L) under the modelling choices docs/model.md leaves open.

One row of panels per strip height H in the data, two columns: (left) F_S / F_0T, the pooled
mean of the Phase-4 peaks (docs/model.md's shear-off force), (right) the mean over trajectories of the
largest Phase-4 peak F_s / F_0T, both against L / d, with bootstrap CIs, one linear fit per series
and the paper's slope drawn through the first series' smallest L.  The series and their fits are
frontpile.analysis.size_effect (series_groups, slope_table); the fitted slopes go to <figure>.csv
(registry `table: true`).

Registry options (config `figures.<name>.options`):
    series: {label: [scene, ...]}  scenes pooled into one series (default: one series per scene).
        A model parameter that varies inside a series (other than L, e.g. dU) splits it further.
    paper_slope: [check, ...]  paper checks (config paper_check) whose value is the paper's slope of
        F / F_0T against L / d; the strip H is that of the check's scenes.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
import numpy as np  # noqa: E402
from figlib import Figure  # noqa: E402

from frontpile.analysis import SLOPE_STATISTICS, series_groups, slope_table  # noqa: E402

LABELS = {"F_S": r"$F_S / F_{0T}$ (mean Phase-4 peak)", "F_s": r"$F_s / F_{0T}$ (mean largest Phase-4 peak)"}

F = Figure(snakemake)  # noqa: F821
opts = F.spec.get("options", {}) or {}
series = opts.get("series") or {sc: [sc] for sc in F.scenes}
summ = F.summary()
paper = {float(H): float(e["paper"]) for e in snakemake.params.paper.values()  # noqa: F821
         for H in summ.loc[summ["scene"].isin(e["scenes"]), "H"].unique()}
parts = series_groups(summ, series)
table = slope_table(parts, paper)
Hs = sorted({H for H, _, _ in parts})
fig, axes = F.panels(max(len(Hs), 1), 2)
if not parts:
    for ax in axes.ravel():
        F.empty(ax)
for i, H in enumerate(Hs):
    mine = [(n, g) for h, n, g in parts if h == H]
    colors = F.colors(len(mine))
    for j, (stat, (col, lo, hi)) in enumerate(SLOPE_STATISTICS.items()):
        ax = axes[i, j]
        for k, (name, g) in enumerate(mine):
            g = g[np.isfinite(g[col])]
            if g.empty:
                continue
            x, f0 = g["L"] / g["d"], g["F0T_pN"]
            err = np.vstack([(g[col] - g[lo]) / f0, (g[hi] - g[col]) / f0])
            fit = table[(table["H_nm"] == H) & (table["series"] == name) & (table["statistic"] == stat)]
            lab = name
            if len(fit):
                xx = np.linspace(x.min(), x.max(), 20)
                ax.plot(xx, fit["intercept"].iloc[0] + fit["slope"].iloc[0] * xx, color=colors[k], lw=0.8)
                lab = f"{name}: {fit['slope'].iloc[0]:.4f}"
            ax.errorbar(x, g[col] / f0, yerr=np.nan_to_num(err), marker="o", ms=3, capsize=2, lw=0,
                        elinewidth=0.8, color=colors[k], label=lab)
        g0 = mine[0][1] if mine else None
        if float(H) in paper and g0 is not None and np.isfinite(g0[col]).any():
            g0 = g0[np.isfinite(g0[col])]
            x0, y0 = float(g0["L"].iloc[0] / g0["d"].iloc[0]), float(g0[col].iloc[0] / g0["F0T_pN"].iloc[0])
            xx = np.linspace(x0, float((g0["L"] / g0["d"]).max()), 20)
            ax.plot(xx, y0 + paper[float(H)] * (xx - x0), color="0.3", ls="--", lw=0.9,
                    label=f"paper's slope {paper[float(H)]:g}")
        ax.set_title(f"H = {H / float(mine[0][1]['d'].iloc[0]):g} d", fontsize="small")
        ax.set_xlabel(r"$L / d$")
        ax.set_ylabel(LABELS[stat], fontsize="x-small")
        ax.legend(fontsize="xx-small", frameon=False, title="series: slope", title_fontsize="xx-small")
F.label(axes)
F.log.info("\n%s", table.to_string())
F.save_table(table)
F.save()
