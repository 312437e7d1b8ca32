"""The size law over the whole range the run holds: F_S(L) and F_s(L), threshold against Bell breaking.

(a) F_S / F_0T (filled) and F_s / F_0T (open) against L / d, log-x, with bootstrap CIs, one colour
per series (scenes pooled, e.g. thin_L + thin_L_long + thin_L_extended where they exist); the
paper's slope is drawn as a line segment over the window rule's range, through our F_S at the
window's mean size.  (b) The local slope of F / F_0T against L / d between neighbouring sizes,
against L / d (at the pair's geometric mean), with the paper's slope as a segment over the window.
The fits are frontpile.analysis.size_effect (fit_window, window_slopes); <figure>.csv holds, per
series and statistic, the fit over the window rule, over the whole range and between neighbours.

Registry options (config `figures.<name>.options`):
    series: {label: [scene, ...]}  scenes pooled into one series (absent scenes are skipped).
    paper_slope: [check]  the paper check whose value and window_d are drawn (over the first series).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from figlib import Figure, log_axis  # noqa: E402

from frontpile.analysis import SLOPE_STATISTICS, fit_window, in_window, window_slopes  # noqa: E402

F = Figure(snakemake)  # noqa: F821
opts = F.spec.get("options", {}) or {}
series = opts.get("series") or {sc: [sc] for sc in F.scenes}
summ = F.summary()
paper = list(snakemake.params.paper.values())  # noqa: F821
paper_slope = float(paper[0]["paper"]) if paper else np.nan
window = paper[0].get("window_d") if paper else None

rows = []
fig, axes = F.panels(1, 2)
a, b = axes[0]
colors = F.colors(len(series))
xs_all = []
for k, (label, scenes) in enumerate(series.items()):
    g = summ[summ["scene"].isin(scenes)].sort_values("L")
    if g.empty:
        continue
    x = g["L"] / g["d"]
    xs_all += list(x)
    for stat, (col, lo, hi) in SLOPE_STATISTICS.items():
        g1 = g[np.isfinite(g[col])]
        if g1.empty:
            continue
        x1, f0 = g1["L"] / g1["d"], g1["F0T_pN"]
        err = np.vstack([(g1[col] - g1[lo]) / f0, (g1[hi] - g1[col]) / f0])
        a.errorbar(x1, g1[col] / f0, yerr=np.nan_to_num(err), marker="o", ms=3.5, capsize=2, lw=0.8,
                   elinewidth=0.8, color=colors[k], mfc=colors[k] if stat == "F_S" else "white",
                   ls="-" if stat == "F_S" else ":", label=f"{label}, {stat}")
        fits = []
        if x1.nunique() >= 2:
            fits.append(("whole range", fit_window(g1["L"], g1[col], f0, g1["d"])))
        if window is not None and x1[in_window(x1, window)].nunique() >= 2:
            fits.append(("window rule", fit_window(g1["L"], g1[col], f0, g1["d"], window)))
        local = window_slopes(g1["L"], g1[col], f0, g1["d"], min_sizes=2).query("n_sizes == 2")
        for _, r in local.iterrows():
            rows.append({"series": label, "statistic": stat, "window": "neighbours", "first_d": r["first_d"],
                         "last_d": r["last_d"], "slope": r["slope"], "stderr": np.nan, "r": r["r"],
                         "L_d": f"{r['first_d']:g} {r['last_d']:g}", "trajectories": ""})
        for kind, fit in fits:
            used = g1[in_window(x1, (fit["first_d"], fit["last_d"]))]
            rows.append({"series": label, "statistic": stat, "window": kind, "first_d": fit["first_d"],
                         "last_d": fit["last_d"], "slope": fit["slope"], "stderr": fit["stderr"], "r": fit["r"],
                         "L_d": " ".join(f"{v:g}" for v in used["L"] / used["d"]),
                         "trajectories": " ".join(str(int(n)) for n in used["n_run"])})
        if len(local):
            xm = np.sqrt(local["first_d"] * local["last_d"])
            b.plot(xm, local["slope"], marker="o", ms=3.5, color=colors[k], mfc=colors[k] if stat == "F_S" else "white",
                   ls="-" if stat == "F_S" else ":", lw=0.8, label=f"{label}, {stat}")

first = next((scenes for scenes in series.values() if summ["scene"].isin(scenes).any()), None)
if np.isfinite(paper_slope) and window is not None and first is not None:
    g = summ[summ["scene"].isin(first) & np.isfinite(summ["F_S"])]
    x = g["L"] / g["d"]
    w = g[in_window(x, window)]
    if len(w):
        xw = (w["L"] / w["d"]).to_numpy()
        x0, y0 = float(xw.mean()), float((w["F_S"] / w["F0T_pN"]).mean())
        xx = np.linspace(xw.min(), xw.max(), 40)
        lab = f"paper's slope {paper_slope:g}, L/d = {xw.min():g}-{xw.max():g}"
        a.plot(xx, y0 + paper_slope * (xx - x0), color="0.2", ls="--", lw=1.0, label=lab)
        b.plot([xw.min(), xw.max()], [paper_slope, paper_slope], color="0.2", ls="--", lw=1.0, label=lab)

table = pd.DataFrame(rows, columns=["series", "statistic", "window", "first_d", "last_d", "slope", "stderr", "r",
                                    "L_d", "trajectories"])
if len(summ):
    H_d = float((summ["H"] / summ["d"]).iloc[0])
    table.insert(0, "H_d", H_d)
    table["paper_slope"] = paper_slope
    table["ours_over_paper"] = table["slope"] / paper_slope
for ax in (a, b):
    if xs_all:
        log_axis(ax, xs_all)
        ax.set_xlabel(r"$L / d$")
        ax.legend(fontsize="xx-small", frameon=False)
    else:
        F.empty(ax)
a.set_ylabel(r"$F / F_{0T}$ (filled: $F_S$, open: $F_s$)", fontsize="x-small")
b.set_ylabel(r"local slope of $F / F_{0T}$ against $L / d$", fontsize="x-small")
b.axhline(0, color="0.6", lw=0.5)
F.label([a, b])
F.log.info("\n%s", table.to_string())
F.save_table(table)
F.save()
