"""ED Fig. 4: F(u) with missing springs (defects) and without, k_on0 = 0; one panel per scene
(thin, thick). The inset marks the missing springs of each sample."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
import numpy as np  # noqa: E402
from figlib import Figure  # noqa: E402

from frontpile import make_params  # noqa: E402
from frontpile.params import PARAMETERS  # noqa: E402

F = Figure(snakemake)  # noqa: F821
fig, axes = F.panels(1, len(F.scenes))
for ax, scene in zip(axes[0], F.scenes):
    summ = F.summary(scene).sort_values(["defect_fraction", "defect_seed"])
    traj = F.batches("trajectories", scene)
    colors = F.colors(len(summ))
    inset = ax.inset_axes([0.55, 0.62, 0.42, 0.3])
    for k, (color, (_, row)) in enumerate(zip(colors, summ.iterrows())):
        c = traj[traj["point"] == row["point"]]
        clean = row["defect_fraction"] == 0 and not str(row["defects"]).strip()
        label = "no defects" if clean else f"sample {row['defect_seed']}"
        ax.plot(c["u_nm"] / row["L"], c["F_pN"] / row["F0T_pN"], lw=0.9 if not clean else 1.4,
                color="k" if clean else color, label=label, zorder=3 if clean else 2)
        p = make_params({n: row[n] for n in PARAMETERS})
        present = np.ones(p.n_springs)
        present[p.missing_springs()] = 0
        inset.imshow(present[None, :], aspect="auto", cmap="Greys", vmin=0, vmax=1,
                     extent=(0, 1, k, k + 0.8))
    inset.set_ylim(0, len(summ))
    inset.set_xticks([])
    inset.set_yticks([])
    inset.set_title("springs present (black)", fontsize="xx-small")
    r0 = summ.iloc[0]
    ax.set_title(f"L = {r0['L'] / r0['d']:g} d, H = {r0['H'] / r0['d']:g} d", fontsize="small")
    ax.set_xlabel("u / L")
    ax.set_ylabel(r"$F / F_{0T}$")
    ax.legend(fontsize="xx-small", frameon=False, loc="lower left")
F.label(axes)
F.save()
