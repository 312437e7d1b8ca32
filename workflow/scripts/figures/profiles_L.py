"""Figs. 2, 4 and ED Fig. 3: interface force profiles for several L (columns) and k_on0 (rows).

Each panel is trajectory 0 of one point at the largest stored u/L of its scene; the number of
adhesive fronts (frontpile.analysis.find_fronts) is written in the panel.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from figlib import Figure, profile_panel, select  # noqa: E402

F = Figure(snakemake)  # noqa: F821
scene = F.scenes[0]
summ = select(F.summary(scene), F.spec).sort_values(["k_on0", "L"])
prof = F.batches("profiles", scene)
fronts = F.fronts(scene)
kons = sorted(summ["k_on0"].unique())
Ls = sorted(summ["L"].unique())
fig, axes = F.panels(max(len(kons), 1), max(len(Ls), 1), sharey=True)
for i, kon in enumerate(kons):
    for j, L in enumerate(Ls):
        ax = axes[i][j]
        row = summ[(summ["k_on0"] == kon) & (summ["L"] == L)]
        if row.empty:
            F.empty(ax)
            continue
        row = row.iloc[0]
        fr = fronts[(fronts["point"] == row["point"]) & (fronts["label"] == "profile")]
        fr = fr[fr["traj"] == fr["traj"].min()] if len(fr) else fr
        n = int(fr.sort_values("u_nm")["n_fronts"].iloc[-1]) if len(fr) else None
        profile_panel(ax, prof, row, n_fronts=n)
        ax.set_title(f"L = {L / row['d']:g} d, $k_{{on}}^0 d/V$ = {kon * row['d'] / row['V']:g}", fontsize="small")
F.label(axes)
F.save()
