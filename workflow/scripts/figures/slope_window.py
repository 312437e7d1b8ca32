"""The fitted slope of F_S / F_0T against L / d by fit window: one panel per paper check (thin, thick).

Each cell is one window of consecutive sizes of the check's scenes (at least three sizes): its
first size (rows) and last size (columns); the colour is ours / the paper's slope (diverging
about 1, the paper's value), the text the slope.  The window rule of the check (config
paper_check, window_d) is outlined.  The slopes are frontpile.analysis.window_slopes; they go to
<figure>.csv (registry `table: true`) with the check, the strip height and the paper's slope.

Registry options (config `figures.<name>.options`):
    paper_slope: [check, ...]  paper checks (kind slope); one panel each, over the check's scenes
        (its own and its optional ones that the config has) and marked with its value and window.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
import matplotlib  # noqa: E402
import matplotlib.colors as mcolors  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from figlib import Figure  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from frontpile.analysis import fit_window, window_slopes  # noqa: E402

F = Figure(snakemake)  # noqa: F821
summ = F.summary()
checks = snakemake.params.paper  # noqa: F821
fig, axes = F.panels(1, max(len(checks), 1))
tables = []
for ax, (name, check) in zip(axes[0], checks.items()):
    s = summ[summ["scene"].isin(check["scenes"]) & np.isfinite(summ["F_S"])].sort_values("L")
    paper = float(check["paper"])
    table = window_slopes(s["L"], s["F_S"], s["F0T_pN"], s["d"], min_sizes=3) if len(s) else pd.DataFrame()
    if table.empty:
        F.empty(ax, f"{name}: fewer than 3 sizes")
        continue
    window = check.get("window_d")
    rule = fit_window(s["L"], s["F_S"], s["F0T_pN"], s["d"], window) if window is not None else None
    table["window_rule"] = [rule is not None and np.isclose(r.first_d, rule["first_d"])
                            and np.isclose(r.last_d, rule["last_d"]) for r in table.itertuples()]
    table.insert(0, "check", name)
    table.insert(1, "H_d", float((s["H"] / s["d"]).iloc[0]))
    table["paper_slope"] = paper
    table["ours_over_paper"] = table["slope"] / paper
    tables.append(table)
    sizes = sorted(set(table["first_d"]) | set(table["last_d"]))
    starts = sorted(set(table["first_d"]))
    ends = sorted(set(table["last_d"]))
    grid = np.full((len(starts), len(ends)), np.nan)
    for r in table.itertuples():
        grid[starts.index(r.first_d), ends.index(r.last_d)] = r.ours_over_paper
    spread = np.nanmax(np.abs(grid - 1)) if np.isfinite(grid).any() else 1.0
    norm = mcolors.TwoSlopeNorm(vcenter=1.0, vmin=min(np.nanmin(grid), 1 - 1e-3) if spread else 0.5,
                                vmax=max(np.nanmax(grid), 1 + 1e-3) if spread else 1.5)
    cmap = matplotlib.colormaps["RdBu_r"].copy()
    cmap.set_bad("0.85")  # no window of three sizes there
    im = ax.imshow(np.ma.masked_invalid(grid), cmap=cmap, norm=norm, origin="lower", aspect="auto")
    for r in table.itertuples():
        i, j = starts.index(r.first_d), ends.index(r.last_d)
        dark = abs(norm(r.ours_over_paper) - 0.5) > 0.3
        ax.text(j, i, f"{r.slope:.4f}", ha="center", va="center", fontsize="xx-small", color="w" if dark else "k")
        if r.window_rule:
            ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, lw=1.6, ec="k"))
    ax.set_xticks(range(len(ends)), [f"{v:g}" for v in ends])
    ax.set_yticks(range(len(starts)), [f"{v:g}" for v in starts])
    ax.set_xlabel(r"window's last size $L / d$")
    ax.set_ylabel(r"window's first size $L / d$")
    ax.set_title(f"{name}, H = {table['H_d'].iloc[0]:g} d", fontsize="small")
    cb = fig.colorbar(im, ax=ax, shrink=0.9)
    cb.set_label(f"slope / paper's {paper:g}" + ("" if rule is None else " (outlined: window rule)"),
                 fontsize="xx-small")
    cb.ax.axhline(1.0, color="k", lw=1.2)
    if not sizes:
        F.empty(ax)
if not checks:
    F.empty(axes[0, 0], "no paper_slope check named")
F.label(axes)
table = pd.concat(tables, ignore_index=True) if tables else pd.DataFrame(
    columns=["check", "H_d", "first_d", "last_d", "n_sizes", "n", "slope", "stderr", "intercept", "r", "window_rule",
             "paper_slope", "ours_over_paper"])
F.log.info("\n%s", table.to_string())
F.save_table(table)
F.save()
