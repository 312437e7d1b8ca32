# What every rule shares: the checked config, the plan (scenes -> points -> batches, geometries),
# path builders, input functions and wildcard constraints.
import sys
from pathlib import Path

from snakemake.utils import validate

WORKFLOW_DIR = Path(workflow.basedir) / "workflow"
sys.path.insert(0, str(WORKFLOW_DIR / "scripts"))

from plan import TABLES, make_plan, runtime_minutes  # noqa: E402  (workflow/scripts/plan.py)


# ------------------------------------------------------------------ config: schema, then meaning
# The schema (with its defaults) catches misspelt keys, wrong types, negative moduli and empty
# grids; make_plan validates every point with frontpile.make_params and checks that every scene a
# figure or a check names exists.  Both run while the workflow is parsed, before any job.
validate(config, schema="../schemas/config.schema.yaml")
PLAN = make_plan(config, WORKFLOW_DIR)
R = config["outdir"].rstrip("/")
SCENES = config["scenes"]
FIGURES = config["figures"]


wildcard_constraints:
    scene="[A-Za-z][A-Za-z0-9_]*",
    point="[^/]+",
    trajs=r"\d+-\d+",
    geometry="[^/]+",
    table="|".join(TABLES),
    figure="[a-z][a-z0-9_]*",


# --------------------------------------------------------------------------------- paths
def operator_file(geometry):
    return f"{R}/operators/{geometry}.npz"


def batch_file(table, scene, point, trajs):
    """Hive-partitioned batch table: <table>/scene=<scene>/point=<point>/trajs=<a>-<b>.parquet."""
    return f"{R}/data/{table}/scene={scene}/point={point}/trajs={trajs}.parquet"


def scene_batch_files(table, scene):
    """Every batch file of one table of a scene (all points, all batches)."""
    return [
        batch_file(table, scene, pid, trajs)
        for pid in PLAN.scenes[scene]
        for trajs in PLAN.points[(scene, pid)].batches
    ]


def summary_file(scene):
    return f"{R}/data/summary/scene={scene}/summary.parquet"


def fronts_file(scene):
    return f"{R}/data/fronts/scene={scene}/fronts.parquet"


def figure_files(name):
    return [f"{R}/figures/{name}.png", f"{R}/figures/{name}.pdf"]


def all_figures():
    return [f for name in FIGURES for f in figure_files(name)]


# ------------------------------------------------------------------------ input functions
def point_of(wildcards):
    return PLAN.points[(wildcards.scene, wildcards.point)]


def operator_of_point(wildcards):
    return operator_file(point_of(wildcards).geometry)


def simulate_spec(wildcards):
    """Everything a batch job depends on (and nothing else: a figure setting must not rerun it)."""
    p = point_of(wildcards)
    scene = SCENES[wildcards.scene]
    first, last = (int(x) for x in wildcards.trajs.split("-"))
    return {
        "scene": p.scene,
        "point": p.point,
        "params": p.params,
        "first": first,
        "last": last,
        "engine": config["engine"],
        "u_max": scene["u_max"],
        "stop_after_peaks": scene["stop_after_peaks"],
        "min_phase4_peaks": scene["min_phase4_peaks"],
        "record": scene["record"],
        "prominence": config["analysis"]["prominence"],
    }


def simulate_runtime(wildcards):
    return runtime_minutes(point_of(wildcards), SCENES[wildcards.scene])


def operator_mem_mb(wildcards):
    g = PLAN.geometries[wildcards.geometry]
    nodes = (g["L"] / g["d"] * g["refine"] + 1) * (g["H"] / g["d"] * g["refine"] + 1)
    return int(500 + 0.03 * nodes)


def scene_inputs(scenes, tables=("summary", "fronts")):
    """Named inputs of a figure / check: per table the files of every listed scene."""
    out = {}
    for t in tables:
        files = []
        for s in scenes:
            if t == "summary":
                files.append(summary_file(s))
            elif t == "fronts":
                files.append(fronts_file(s))
            else:
                files.extend(scene_batch_files(t, s))
        out[t] = files
    return out
