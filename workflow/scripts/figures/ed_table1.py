"""ED Table 1: the default parameters (config `model`, with units), plus Kendall's force of the
thin and thick solids; drawn as a table figure."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from figlib import Figure  # noqa: E402

from frontpile import make_params  # noqa: E402
from frontpile.params import PARAMETERS  # noqa: E402

F = Figure(snakemake)  # noqa: F821
paper = ["L", "H", "E", "nu", "f_b", "k", "k_on0", "d", "V", "kBT"]
defaults = make_params({})  # the paper's Table 1 as the package states it
rows = [[n, f"{getattr(defaults, n):g}", PARAMETERS[n].unit, PARAMETERS[n].doc] for n in paper]
thin = make_params({"H": 10 * defaults.d})
thick = make_params({"H": 100 * defaults.d})
rows.append(["F0T (thin, H = 10 d)", f"{thin.F0T:.1f}", "pN", "Kendall: f_b sqrt(E H b / (k d)), b = 1 nm"])
rows.append(["F0T (thick, H = 100 d)", f"{thick.F0T:.1f}", "pN", "Kendall, thick"])
rows.append(["k_on0 d / V", f"{defaults.k_on0 * defaults.d / defaults.V:g}", "-", "dimensionless re-attachment rate"])
fig, axes = F.panels(1, 1)
ax = axes[0][0]
ax.axis("off")
fig.set_size_inches(F.plot["panel_width"] * 2.6, F.plot["panel_height"] * 1.6)
table = ax.table(cellText=rows, colLabels=["parameter", "value", "unit", "meaning"], loc="center",
                 cellLoc="left", colLoc="left")
table.auto_set_font_size(False)
table.set_fontsize(7)
table.auto_set_column_width([0, 1, 2, 3])
F.save()
