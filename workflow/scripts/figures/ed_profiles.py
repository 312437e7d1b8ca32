"""ED Figs. 1 and 2: force profiles at the scene's largest stored u/L for each k_on0 > 0, with the
single front without re-attachment (k_on0 = 0, at its smallest stored u/L, in Phase 2) dashed."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from figlib import Figure, profile_panel, select  # noqa: E402

F = Figure(snakemake)  # noqa: F821
scene = F.scenes[0]
summ = select(F.summary(scene), F.spec).sort_values("k_on0")
prof = F.batches("profiles", scene)
fronts = F.fronts(scene)
ref = None
zero = summ[summ["k_on0"] == 0]
if len(zero):
    z = prof[(prof["point"] == zero.iloc[0]["point"]) & (prof["label"] == "profile")]
    if len(z):
        ref = z[z["u_nm"] == z["u_nm"].min()].sort_values("x_nm")
pos = summ[summ["k_on0"] > 0]
fig, axes = F.panels(1, max(len(pos), 1), sharey=True)
for ax, (_, row) in zip(axes[0], pos.iterrows()):
    fr = fronts[(fronts["point"] == row["point"]) & (fronts["label"] == "profile")]
    fr = fr[fr["traj"] == fr["traj"].min()] if len(fr) else fr
    n = int(fr.sort_values("u_nm")["n_fronts"].iloc[-1]) if len(fr) else None
    profile_panel(ax, prof, row, ref=ref, n_fronts=n)
    ax.set_title(f"$k_{{on}}^0 d/V$ = {row['k_on0'] * row['d'] / row['V']:g}", fontsize="small")
    if ref is not None:
        ax.legend(fontsize="x-small", frameon=False, loc="upper right")
if pos.empty:
    F.empty(axes[0][0])
F.label(axes)
F.save()
