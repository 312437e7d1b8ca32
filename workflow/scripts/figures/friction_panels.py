"""Figs. 1 and 3: (a) F(u), (b) A(u) at several k_on0; (c) F_s against k_on0; (d) F_S against L.

Scenes, in the registry's order: the curves scene, the k_on0 sweep, then one or more L sweeps
(pooled in panel d; a linear fit of F_S / F0T against L / d is drawn when >= 2 lengths exist).

Registry options: paper_slope: [check] (config paper_check): panel d fits over that check's
window rule (its window_d) instead of every size.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from figlib import Figure, curve_panel, kon_dv, log_axis, shear_off_panel  # noqa: E402

F = Figure(snakemake)  # noqa: F821
curves_scene, kon_scene, *L_scenes = F.scenes
fig, axes = F.panels(2, 2)
(a, b), (c, d) = axes

# (a), (b): representative trajectories
summ = F.summary(curves_scene)
traj = F.batches("trajectories", curves_scene)
colors = F.colors(len(summ))
curve_panel(a, traj, summ, "F", colors)
curve_panel(b, traj, summ, "A", colors)
a.axhline(1.0, color="0.4", ls=":", lw=0.8)
a.set_ylabel(r"$F / F_{0T}$")
b.set_ylabel(r"$A / A_0$")
a.legend(title=r"$k_{on}^0 d/V$", fontsize="x-small", title_fontsize="x-small", frameon=False)

# (c): largest Phase-4 peak against k_on0 (mean over trajectories, bootstrap CI)
s = F.summary(kon_scene).copy()
s["kdv"] = kon_dv(s)
s = s.sort_values("kdv")
pos = s[s["kdv"] > 0]
if len(pos):
    y = pos["F_s_mean"] / pos["F0T_pN"]
    err = np.vstack([(pos["F_s_mean"] - pos["F_s_lo"]) / pos["F0T_pN"], (pos["F_s_hi"] - pos["F_s_mean"]) / pos["F0T_pN"]])
    c.errorbar(pos["kdv"], y, yerr=np.nan_to_num(err), marker="o", ms=4, capsize=2, lw=1, label=r"$F_s$ (Phase 4)")
    log_axis(c, pos["kdv"])
zero = s[s["kdv"] == 0]
if len(zero):
    c.axhline(float(zero["F_max"].iloc[0] / zero["F0T_pN"].iloc[0]), color="0.3", ls="--", lw=0.8,
              label=r"peak, $k_{on}^0 = 0$")
c.axhline(1.0, color="0.4", ls=":", lw=0.8, label="Kendall")
c.set_xlabel(r"$k_{on}^0 d / V$")
c.set_ylabel(r"$F_s / F_{0T}$")
n = int(pos["n_run"].max()) if len(pos) else 0
c.legend(fontsize="x-small", frameon=False, title=f"{n} trajectories per point", title_fontsize="x-small")

# (d): shear-off force against L (pooled over the L scenes), linear fit
frames = [F.summary(sc) for sc in L_scenes]
sL = pd.concat(frames, ignore_index=True).sort_values("L") if frames else pd.DataFrame()
sL = sL[np.isfinite(sL["F_S"])] if len(sL) else sL
if len(sL):
    windows = [v.get("window_d") for v in snakemake.params.paper.values()]  # noqa: F821
    shear_off_panel(d, sL, annotate_n=True, window_d=windows[0] if windows else None)
    kdv = float(kon_dv(sL).iloc[0])
    d.legend(fontsize="x-small", frameon=False, title=rf"$k_{{on}}^0 d/V = {kdv:g}$", title_fontsize="x-small")
else:
    F.empty(d)
d.set_xlabel("L / d")
d.set_ylabel(r"$F_S / F_{0T}$")
d.set_xlim(left=0)
d.set_ylim(bottom=0)
F.label(axes)
F.save()
