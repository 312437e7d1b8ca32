"""Rule `simulate`: trajectories first..last of one parameter point -> four tidy Parquet tables.

Tables (one row per ...): trajectories (curve sample; only if the scene records curves), peaks
(stick-slip peak, frontpile.analysis.find_peaks_F), profiles (spring per stored snapshot) and
stats (trajectory).  Every row carries the model parameters as columns and every file the
parameters, seeds, engine, package version and git commit as metadata.
"""

import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from common import provenance, setup_logging, with_params, write_parquet  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from frontpile import analysis, make_params  # noqa: E402
from frontpile.operator import load_operator  # noqa: E402
from frontpile.simulate import Record, simulate, trajectory_seed  # noqa: E402

log = setup_logging(snakemake)  # noqa: F821
spec = snakemake.params.spec  # noqa: F821
# Fault injection for the tests (config debug.fail_once, off by default; see rules/common.smk):
# the chosen job fails on its first attempt, so that a retry has to complete it.
if snakemake.params.get("fail_once") and snakemake.resources.get("attempt_no", 1) == 1:  # noqa: F821
    raise RuntimeError(f"frontpile debug.fail_once: forced failure of {spec['scene']}/{spec['point']}/"
                       f"{spec['first']}-{spec['last']} on attempt 1")
out = snakemake.output  # noqa: F821
p = make_params(spec["params"])
op = load_operator(snakemake.input.operator, p)  # noqa: F821
rec = spec["record"]
record = Record(profiles_at=tuple(rec["profiles_at"]), kymograph=int(rec["kymograph"]))
u_max = spec["u_max"] * p.L
prom = spec["prominence"] * p.F0T  # config analysis.prominence is in units of F0T (default 0.1)
log.info("scene %s point %s: trajectories %d..%d, u_max = %g nm, F0T = %.2f pN, prominence %.2f pN",
         spec["scene"], spec["point"], spec["first"], spec["last"], u_max, p.F0T, prom)


def run(i):
    """One trajectory; with min_phase4_peaks, re-run longer (same seed) until it has them."""
    stop = spec["stop_after_peaks"]
    tries = 0
    while True:
        tries += 1
        traj = simulate(p, engine=spec["engine"], seed=i, u_max=u_max, record=record,
                        stop_after_peaks=stop, operator=op, prominence=prom)
        u, F, _ = traj.polyline()
        peaks = analysis.find_peaks_F(u, F, prom, traj.u_phase4)
        n4 = int(peaks["phase4"].sum())
        if stop is None or traj.stop_reason != "peaks" or n4 >= spec["min_phase4_peaks"]:
            return traj, peaks, tries, stop
        log.info("trajectory %d: %d Phase-4 peaks after %d online slips; running again with %d",
                 i, n4, stop, 2 * stop)
        stop *= 2


curves, peak_tables, profiles, stats = [], [], [], []
t0 = time.perf_counter()
for i in range(spec["first"], spec["last"] + 1):
    traj, peaks, tries, stop = run(i)
    u, F, n = traj.polyline()
    st = analysis.trajectory_stats(u, F, prom, traj.u_phase4)
    sm = traj.summary()
    stats.append({
        "traj": i, "rng_seed": trajectory_seed(p, i), **st,
        "n_events": sm["n_events"], "n_breaks": sm["n_breaks"], "n_attachments": sm["n_attachments"],
        "A_mean_nm": sm["A_mean_nm"], "F0T_pN": p.F0T, "stop_reason": traj.stop_reason,
        "stop_after_peaks": -1 if stop is None else int(stop), "runs": tries,
        "wall_s": sm["wall_s"], "drift": sm["drift"], "prominence_pN": prom,
    })
    pk = peaks.copy()
    pk.insert(0, "traj", i)
    pk["F0T_pN"] = p.F0T
    peak_tables.append(pk)
    if rec["curves"]:
        n_pts = int(rec["curve_points"])
        cv = traj.curve() if len(u) <= n_pts else traj.curve(du=traj.u_end / (n_pts - 1))
        cv.insert(0, "traj", i)
        curves.append(cv)
    if len(traj.snap_u):
        pr = traj.profiles()
        pr.insert(0, "traj", i)
        pr["F_pN"] = traj.F_at(pr["u_nm"].to_numpy())[0]
        profiles.append(pr)
    log.info("trajectory %d: %d events, u_end = %.0f nm (%s), %d Phase-4 peaks, F_s = %.1f pN, %.2f s",
             i, sm["n_events"], traj.u_end, traj.stop_reason, st["n_peaks_phase4"], st["F_s"], sm["wall_s"])


def frame(parts, columns):
    if parts:
        return pd.concat(parts, ignore_index=True)
    return pd.DataFrame({c: pd.Series(dtype=t) for c, t in columns.items()})


meta = provenance(
    scene=spec["scene"], point=spec["point"], parameters=json.loads(p.canonical()), engine=spec["engine"],
    trajectories=[spec["first"], spec["last"]],
    seeds={str(i): trajectory_seed(p, i) for i in range(spec["first"], spec["last"] + 1)},
    u_max_nm=u_max, stop_after_peaks=spec["stop_after_peaks"], record=rec, prominence_pN=prom,
)
tables = {
    "trajectories": frame(curves, {"traj": "int64", "u_nm": "float64", "t_s": "float64", "F_pN": "float64",
                                   "A_nm": "float64", "n_attached": "int64"}),
    "peaks": frame(peak_tables, {"traj": "int64", **{c: "float64" for c in analysis.PEAK_COLUMNS}, "F0T_pN": "float64"}),
    "profiles": frame(profiles, {"traj": "int64", "snapshot": "int64", "label": "object", "u_nm": "float64",
                                 "u_over_L": "float64", "spring": "int64", "x_nm": "float64", "fx_pN": "float64",
                                 "fy_pN": "float64", "f_pN": "float64", "attached": "bool", "site": "int64",
                                 "F_pN": "float64"}),
    "stats": pd.DataFrame(stats),
}
if "phase4" in tables["peaks"]:
    tables["peaks"]["phase4"] = tables["peaks"]["phase4"].astype(bool)
for name, df in tables.items():
    write_parquet(with_params(df, p.as_dict()), getattr(out, name), meta)
log.info("wrote %s in %.1f s", ", ".join(f"{k}: {len(v)} rows" for k, v in tables.items()), time.perf_counter() - t0)
