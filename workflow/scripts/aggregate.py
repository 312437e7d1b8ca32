"""Rule `aggregate`: one scene's batch tables -> summary (one row per point) and fronts tables.

summary: swept and all model parameters; trajectories run; F_S (pooled mean of Phase-4 peaks)
and F_s_mean (mean largest Phase-4 peak) with trajectory-bootstrap CIs (frontpile.analysis.
shear_off); means with bootstrap CIs of F_max, F_mean (Phase 4) and A_mean; mean number of
adhesive fronts over the stored profiles.  fronts: one row per stored profile (trajectory and
snapshot) with the number and size of its fronts (frontpile.analysis.find_fronts; the longest
front's extent traced to 0.05 f_b and to 0.01 f_b) and the e-folding length of the largest front's
tail (frontpile.analysis.front_decay_length).
"""

import sys
import warnings
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from common import PARAM_NAMES, provenance, read_tables, setup_logging, write_parquet  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from scipy import stats as sps  # noqa: E402

from frontpile import analysis  # noqa: E402

log = setup_logging(snakemake)  # noqa: F821
inp, out, par = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
cfg = par.analysis
rng = np.random.default_rng(cfg["bootstrap_seed"])
st = read_tables(inp.stats)
pk = read_tables(inp.peaks)
pr = read_tables(inp.profiles)
log.info("scene %s: %d trajectories, %d peaks, %d profile rows", par.scene, len(st), len(pk), len(pr))


def mean_ci(x):
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return np.nan, np.nan, np.nan
    m = float(x.mean())
    if x.size < 2 or np.ptp(x) == 0:
        return m, (np.nan if x.size < 2 else m), (np.nan if x.size < 2 else m)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = sps.bootstrap((x,), np.mean, confidence_level=cfg["confidence_level"], n_resamples=cfg["n_resamples"],
                            method="percentile", rng=rng)
    return m, float(res.confidence_interval.low), float(res.confidence_interval.high)


# ------------------------------------------------------------------------------ fronts
front_rows = []
if len(pr):
    for (point, traj, snap), g in pr.groupby(["point", "traj", "snapshot"], sort=True):
        g = g.sort_values("x_nm")
        f_b = float(g["f_b"].iloc[0])
        xg, fg, ag = g["x_nm"].to_numpy(), g["f_pN"].to_numpy(), g["attached"].to_numpy()
        fr = analysis.find_fronts(xg, fg, ag, f_b)
        fr1 = analysis.find_fronts(xg, fg, ag, f_b, extent_fraction=0.01)
        front_rows.append({
            "point": point, "traj": int(traj), "snapshot": int(snap), "label": str(g["label"].iloc[0]),
            "u_nm": float(g["u_nm"].iloc[0]), "u_over_L": float(g["u_over_L"].iloc[0]),
            "F_pN": float(g["F_pN"].iloc[0]), "n_attached": int(g["attached"].sum()),
            "n_fronts": int(len(fr)), "front_length_mean_nm": float(fr["length"].mean()) if len(fr) else np.nan,
            "front_length_max_nm": float(fr["length"].max()) if len(fr) else np.nan,
            "front_length_max_1pc_nm": float(fr1["length"].max()) if len(fr1) else np.nan,
            "front_decay_nm": analysis.front_decay_length(xg, fg, ag, f_b, lo=0.01, fronts=fr1),
            "front_force_sum_pN": float(fr["force_sum"].sum()) if len(fr) else 0.0,
            "total_force_pN": float(np.where(g["attached"], g["f_pN"], 0.0).sum()),
        })
fronts = pd.DataFrame(front_rows, columns=[
    "point", "traj", "snapshot", "label", "u_nm", "u_over_L", "F_pN", "n_attached", "n_fronts",
    "front_length_mean_nm", "front_length_max_nm", "front_length_max_1pc_nm", "front_decay_nm",
    "front_force_sum_pN", "total_force_pN"])

# ------------------------------------------------------------------------------ summary
rows = []
for point, swept in par.points.items():
    s = st[st["point"] == point]
    if s.empty:
        raise RuntimeError(f"scene {par.scene}: no trajectories of point {point}")
    first = s.iloc[0]
    row = {"point": point, **{f"swept_{k}": v for k, v in swept.items()}}
    row.update({name: first[name] for name in PARAM_NAMES})
    row["F0T_pN"] = float(first["F0T_pN"])
    row["n_run"] = int(len(s))
    p = pk[pk["point"] == point]
    if len(p) and p["phase4"].any():
        so = analysis.shear_off(p, traj="traj", confidence_level=cfg["confidence_level"],
                                n_resamples=cfg["n_resamples"], rng=rng)
        row.update({k: so[k] for k in ("F_S", "F_S_lo", "F_S_hi", "F_s_mean", "F_s_lo", "F_s_hi")})
        row["n_traj_phase4"] = int(so["n_traj"])
        row["n_peaks_phase4"] = int(so["n_peaks"])
    else:
        row.update({k: np.nan for k in ("F_S", "F_S_lo", "F_S_hi", "F_s_mean", "F_s_lo", "F_s_hi")})
        row["n_traj_phase4"] = 0
        row["n_peaks_phase4"] = 0
    for col, name in (("F_max", "F_max"), ("F_mean", "F_mean"), ("A_mean_nm", "A_mean"), ("u_phase4", "u_phase4")):
        m, lo, hi = mean_ci(s[col])
        row[name], row[f"{name}_lo"], row[f"{name}_hi"] = m, lo, hi
    row["F_max_max"] = float(s["F_max"].max())
    row["wall_s"] = float(s["wall_s"].sum())
    row["n_events"] = int(s["n_events"].sum())
    f = fronts[(fronts["point"] == point) & (fronts["label"] == "profile")]
    row["fronts_mean"] = float(f["n_fronts"].mean()) if len(f) else np.nan
    row["front_length_mean_nm"] = float(f["front_length_mean_nm"].mean()) if len(f) else np.nan
    rows.append(row)
summary = pd.DataFrame(rows)
meta = provenance(scene=par.scene, points=par.points, analysis=cfg)
write_parquet(summary, out.summary, meta)
write_parquet(fronts, out.fronts, meta)
log.info("summary:\n%s", summary[[c for c in summary.columns if c.startswith("swept_") or c in
                                  ("n_run", "F_S", "F_s_mean", "F_max", "fronts_mean")]].to_string())
