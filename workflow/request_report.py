"""Each simulate job's runtime request against its measured job time, over a finished run.

The requests are what the workflow asks a cluster for (``frontpile.plan.runtime_minutes``: the
engine's cost model, frontpile.operators.cost_model, times its safety factor, at least the floor); the measured
time of a job is its log's span (``<outdir>/logs/simulate/...``: from the process start-up the job
logs first to its last line), and ``wall_s`` of ``<outdir>/data/stats`` gives the part spent inside
the trajectories.  The config is ``config/config.yaml`` plus the ``--configfile`` files given plus the
results tree's overlays (``<outdir>/overlays.txt``, frontpile.overlays), as the run had it.

    python workflow/request_report.py                                   # results/, per scene
    python workflow/request_report.py --outdir results/quick --configfile config/quick.yaml
    python workflow/request_report.py --csv requests.csv                # every job, one row each

Prints a table per scene (jobs, trajectories, request, measured, ratio) and a closing line with
the range of request / measured over every job and over the jobs above the floor (``model_s``: the
cost model's job seconds before the safety factor and the floor); exits 1 if a request is below its
measured job time, 2 on bad input.
"""

from __future__ import annotations

import argparse
import datetime as dt
import math
import os
import re
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
_STAMP = re.compile(r"^(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d,\d{3}) ")
_STARTUP = re.compile(r"process start-up ([0-9.]+|nan) s")


def job_seconds_from_log(path: Path) -> float:
    """Measured seconds of a job: its log's first to last time stamp plus the logged process start-up."""
    stamps, startup = [], 0.0
    for line in path.read_text(encoding="utf-8", errors="replace").splitlines():
        m = _STAMP.match(line)
        if m:
            stamps.append(dt.datetime.strptime(m.group(1), "%Y-%m-%d %H:%M:%S,%f"))
        s = _STARTUP.search(line)
        if s and s.group(1) != "nan":
            startup = float(s.group(1))
    if not stamps:
        return math.nan
    return (stamps[-1] - stamps[0]).total_seconds() + startup


def load_config(workdir: Path, configfiles: list[str], outdir: str) -> dict:
    import yaml
    from snakemake.utils import update_config, validate

    from frontpile.overlays import configfiles as tree_files

    cfg: dict = {}
    files = ["config/config.yaml", *tree_files(outdir, configfiles, workdir)]
    for f in files:
        path = workdir / f
        if not path.is_file():
            raise SystemExit(f"request_report: error: config file {f}: no such file")
        update_config(cfg, yaml.safe_load(path.read_text()) or {})
    validate(cfg, str(ROOT / "workflow" / "schemas" / "config.schema.yaml"))
    return cfg


def report(workdir: Path, outdir: str, configfiles: list[str]) -> pd.DataFrame:
    """One row per simulate job of the plan that has a log and a stats table in the tree."""
    from frontpile import make_params
    from frontpile.operators.cost_model import RUNTIME_FLOOR_MIN, job_seconds
    from frontpile.plan import make_plan, runtime_minutes

    cfg = load_config(workdir, configfiles, outdir)
    cfg["outdir"] = outdir  # the tree asked for, whatever the config files name
    cwd = os.getcwd()
    os.chdir(workdir)  # the plan looks for the tree's operator files from the workflow's directory
    try:
        plan = make_plan(cfg, ROOT / "workflow")
    finally:
        os.chdir(cwd)
    R = workdir / cfg["outdir"]
    rows = []
    for (scene, pid), p in plan.points.items():
        for trajs in p.batches:
            log = R / "logs" / "simulate" / f"scene={scene}" / f"point={pid}" / f"trajs={trajs}.log"
            stats = R / "data" / "stats" / f"scene={scene}" / f"point={pid}" / f"trajs={trajs}.parquet"
            if not (log.is_file() and stats.is_file()):
                continue
            wall = pd.read_parquet(stats, columns=["wall_s"])["wall_s"]
            req = runtime_minutes(p, trajs)
            measured = job_seconds_from_log(log)
            q = make_params(p.params)
            rows.append({"scene": scene, "point": pid, "trajs": trajs, "store": p.store, "trajectories": len(wall),
                         "request_min": req, "at_floor": req <= RUNTIME_FLOOR_MIN,
                         "model_s": job_seconds(q, p.store, p.u_max * q.L, len(wall)), "measured_s": measured,
                         "trajectories_s": float(wall.sum()), "ratio": req * 60.0 / measured})
    return pd.DataFrame(rows)


def summary_line(df: pd.DataFrame) -> str:
    if df.empty:
        return "request_report: no finished simulate job in the tree"
    above = df[~df["at_floor"]]
    line = (f"{len(df)} jobs: request / measured {df['ratio'].min():.3g} to {df['ratio'].max():.3g}; "
            f"{(df['ratio'] < 1).sum()} below 1; ")
    if above.empty:
        line += "every request at the floor"
    else:
        line += (f"{len(above)} above the floor: {above['ratio'].min():.3g} to {above['ratio'].max():.3g}")
    return line


def per_scene(df: pd.DataFrame) -> str:
    out = []
    for scene, g in df.groupby("scene", sort=False):
        out.append(f"\n{scene}: {len(g)} jobs")
        out.append(g.drop(columns="scene").to_string(index=False, float_format=lambda x: f"{x:.3g}"))
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--outdir", default="results", help="the results tree (the config's outdir)")
    ap.add_argument("--directory", type=Path, default=ROOT, help="the workflow's working directory")
    ap.add_argument("--configfile", nargs="+", default=[], help="config files on top of config/config.yaml")
    ap.add_argument("--csv", type=Path, help="also write every job's row here")
    a = ap.parse_args(argv)
    from frontpile.overlays import OverlayError

    try:
        df = report(a.directory, a.outdir, a.configfile)
    except OverlayError as e:
        print(f"request_report: error: {e}", file=sys.stderr)
        return 2
    if not df.empty:
        print(per_scene(df))
    if a.csv:
        df.to_csv(a.csv, index=False)
    print(summary_line(df))
    return 1 if (not df.empty and (df["ratio"] < 1).any()) else 0


if __name__ == "__main__":
    sys.exit(main())
