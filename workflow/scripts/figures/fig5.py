"""Fig. 5: (a) sliding velocity: mean F(u) with a percentile band per V, inset F_S against V;
(b) Bell breaking: mean Phase-4 friction against E for each (k_on0, k_off0); (c) Bell breaking:
F_S against L; (d) Bell breaking: a force profile.  Scenes: velocity, bell_E, bell_L, bell_profiles."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
import numpy as np  # noqa: E402
import seaborn as sns  # noqa: E402
from figlib import Figure, log_axis, profile_panel, shear_off_panel  # noqa: E402

F = Figure(snakemake)  # noqa: F821
vel, bellE, bellL, bellP = F.scenes
fig, axes = F.panels(2, 2)
(a, b), (c, d) = axes

# (a) velocity
s = F.summary(vel).sort_values("V")
t = F.batches("trajectories", vel).merge(s[["point", "F0T_pN"]], on="point")
if len(t):
    t["u/L"] = (t["u_nm"] / t["L"]).round(3)
    t["F/F0T"] = t["F_pN"] / t["F0T_pN"]
    t["V (nm/s)"] = t["V"].map(lambda v: f"{v:g}")
    sns.lineplot(data=t, x="u/L", y="F/F0T", hue="V (nm/s)", errorbar=("pi", F.plot["band"]), ax=a, lw=0.8,
                 palette=F.plot["palette"], estimator="mean")
    a.legend(fontsize="xx-small", title="V (nm/s)", title_fontsize="xx-small", frameon=False, loc="upper left")
    ins = a.inset_axes([0.62, 0.62, 0.35, 0.33])
    err = np.vstack([(s["F_S"] - s["F_S_lo"]) / s["F0T_pN"], (s["F_S_hi"] - s["F_S"]) / s["F0T_pN"]])
    ins.errorbar(s["V"], s["F_S"] / s["F0T_pN"], yerr=np.nan_to_num(err), marker="o", ms=3, lw=0.8, capsize=1.5)
    log_axis(ins, s["V"])
    ins.set_xlabel("V (nm/s)", fontsize="xx-small")
    ins.set_ylabel(r"$F_S/F_{0T}$", fontsize="xx-small")
    ins.tick_params(labelsize="xx-small")
a.set_xlabel("u / L")
a.set_ylabel(r"$F / F_{0T}$")

# (b) Bell breaking: softer vs stiffer solids
s = F.summary(bellE).copy()
if len(s):
    s["rates"] = [f"$k_{{on}}^0$={kon:g}, $k_{{off}}^0$={koff:g} /s" for kon, koff in zip(s["k_on0"], s["k_off0"])]
    for color, (name, g) in zip(F.colors(s["rates"].nunique()), s.groupby("rates", sort=True)):
        g = g.sort_values("E")
        err = np.vstack([g["F_mean"] - g["F_mean_lo"], g["F_mean_hi"] - g["F_mean"]])
        b.errorbar(g["E"], g["F_mean"], yerr=np.nan_to_num(err), marker="o", ms=3, capsize=2, lw=1, color=color,
                   label=name)
    log_axis(b, s["E"])
    b.legend(fontsize="xx-small", frameon=False)
b.set_xlabel("E (MPa)")
b.set_ylabel(r"mean $F$ in Phase 4 (pN)")

# (c) Bell breaking: F_S against L
s = F.summary(bellL).sort_values("L")
s = s[np.isfinite(s["F_S"])]
if len(s):
    shear_off_panel(c, s)
    c.legend(fontsize="x-small", frameon=False)
else:
    F.empty(c)
c.set_xlabel("L / d")
c.set_ylabel(r"$F_S / F_{0T}$")
c.set_xlim(left=0)
c.set_ylim(bottom=0)

# (d) Bell breaking: profile
s = F.summary(bellP)
prof = F.batches("profiles", bellP)
fr = F.fronts(bellP)
if len(s) and len(prof):
    row = s.iloc[0]
    f = fr[(fr["point"] == row["point"]) & (fr["label"] == "profile")].sort_values("u_nm")
    profile_panel(d, prof, row, n_fronts=int(f["n_fronts"].iloc[-1]) if len(f) else None)
    d.set_title(f"L = {row['L'] / row['d']:g} d", fontsize="small")
else:
    F.empty(d)
F.label(axes)
F.save()
