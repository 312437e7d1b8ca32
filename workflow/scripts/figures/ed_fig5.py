"""ED Fig. 5: kymographs of the interface force (x against u, colour f / f_b) with the friction
curve below, for each k_on0 of the scene (low rate first)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
import numpy as np  # noqa: E402
from figlib import Figure  # noqa: E402

F = Figure(snakemake)  # noqa: F821
scene = F.scenes[0]
summ = F.summary(scene).sort_values("k_on0")
prof = F.batches("profiles", scene)
traj = F.batches("trajectories", scene)
n = max(len(summ), 1)
fig, axes = F.panels(2, n, sharex="col", gridspec_kw={"height_ratios": [2, 1]})
letters = []
for j, (_, row) in enumerate(summ.iterrows()):
    top, bottom = axes[0][j], axes[1][j]
    k = prof[(prof["point"] == row["point"]) & (prof["label"] == "kymograph")]
    if len(k):
        k = k[k["traj"] == k["traj"].min()]
        piv = k.assign(f=np.where(k["attached"], k["f_pN"], 0.0) / row["f_b"]).pivot_table(
            index="x_nm", columns="u_nm", values="f")
        mesh = top.pcolormesh(piv.columns / row["L"], piv.index / row["L"], piv.to_numpy(), cmap="magma",
                              vmin=0, vmax=1, shading="nearest", rasterized=True)
        fig.colorbar(mesh, ax=top, label=r"$f / f_b$", shrink=0.8)
    else:
        F.empty(top)
    top.set_ylabel("x / L")
    top.set_title(f"$k_{{on}}^0 d/V$ = {row['k_on0'] * row['d'] / row['V']:g}", fontsize="small")
    c = traj[traj["point"] == row["point"]]
    bottom.plot(c["u_nm"] / row["L"], c["F_pN"] / row["F0T_pN"], lw=0.7, color="C0")
    bottom.set_xlabel("u / L")
    bottom.set_ylabel(r"$F / F_{0T}$")
# the paper's lettering: (a) kymograph, (b) force at the low rate; (c), (d) at the high rate
order = [ax for j in range(n) for ax in (axes[0][j], axes[1][j])]
F.label(order)
F.save()
