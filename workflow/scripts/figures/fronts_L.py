"""Fronts in Phase 4 against interface size: threshold against Bell breaking (config/extended.yaml).

Three panels against L / d, one line per breaking law (scenes pooled by law): (a) the grip force at the
stored profiles F / F_0T, (b) adhesive fronts per 1000 d of interface, (c) the force one front carries,
over F_0T. F = (fronts per length) x L x (force per front) + the force outside fronts, so (b) and (c)
say which factor makes F_S(L) linear or concave.  The numbers are frontpile.analysis.front_census,
saved as <figure>.csv (registry `table: true`), which docs/findings.md quotes.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from figlib import Figure  # noqa: E402

from frontpile.analysis import front_census  # noqa: E402

F = Figure(snakemake)  # noqa: F821
census = front_census(F.fronts(), F.summary())
fig, axes = F.panels(1, 3)
cols = {"F_over_F0T": r"$F / F_{0T}$ at the profiles", "fronts_per_1000d": "fronts per 1000 d",
        "force_per_front_over_F0T": r"force per front $/ F_{0T}$"}
laws = sorted(census["breaking"].unique()) if len(census) else []
colors = F.colors(len(laws))
for ax, (col, label) in zip(axes[0], cols.items()):
    if census.empty:
        F.empty(ax)
        continue
    for c, law in zip(colors, laws):
        g = census[census["breaking"] == law].groupby("L_d", as_index=False)[col].mean()
        ax.plot(g["L_d"], g[col], marker="o", ms=3, lw=0.9, color=c, label=law)
    ax.set_xlabel(r"$L / d$")
    ax.set_ylabel(label, fontsize="x-small")
    ax.set_ylim(bottom=0)
    ax.legend(fontsize="xx-small", frameon=False, title="breaking", title_fontsize="xx-small")
F.label(axes)
F.log.info("\n%s", census.to_string())
F.save_table(census)
F.save()
