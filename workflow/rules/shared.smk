# What the paper's workflow (Snakefile, via rules/common.smk) and a user study (workflow/study.smk)
# share: the batch file layout, the batch spec, the operator jobs' requests and the cluster check.
# The including file sets DATA (the root of the Hive-partitioned tables) and PLAN (its geometries)
# first.
import json
import sys

from snakemake.exceptions import WorkflowError

from frontpile.jobs import RESULTS_VERSION
from frontpile.plan import operator_memory_mb, operator_runtime_minutes


def batch_file(table, scene, point, trajs):
    """Hive-partitioned batch table: <table>/scene=<scene>/point=<point>/trajs=<a>-<b>.parquet."""
    return f"{DATA}/{table}/scene={scene}/point={point}/trajs={trajs}.parquet"


def batch_spec(scene, point, trajs, engine, run):
    """The batch spec (frontpile.batch) of ``point``'s trajectories ``trajs`` ("a-b"), as JSON:
    everything a batch job depends on, and nothing else (a figure setting must not rerun it), the
    point's store (the plan's choice) included.  ``run`` holds the scene's (or study's) u_max,
    stop_after_peaks, min_phase4_peaks and record."""
    first, last = (int(x) for x in trajs.split("-"))
    return json.dumps({
        "scene": scene,
        "point": point.point,
        "params": point.params,
        "first": first,
        "last": last,
        "engine": engine,
        "store": point.store,
        "u_max": run["u_max"],
        "stop_after_peaks": run["stop_after_peaks"],
        "min_phase4_peaks": run["min_phase4_peaks"],
        "record": run["record"],
        "prominence": config["analysis"]["prominence"],
    }, sort_keys=True)


# The jobs' commands (frontpile.jobs).  Snakemake's code trigger compares a shell rule's command
# text, not the code it runs: these texts name no path of this machine (PYTHON is filled in when a
# job starts), and the rules' params carry RESULTS_VERSION, which changes with the engine's results.
PYTHON = sys.executable
_TABLE_ARGS = " ".join(f"--{t} {{output.{t}:q}}" for t in ("trajectories", "peaks", "profiles", "stats"))
SIMULATE_CMD = ("{PYTHON} -m frontpile.jobs simulate --spec {params.spec:q} --operator {input.operator:q} "
                + _TABLE_ARGS + " --log {log:q}")
OPERATOR_CMD = "{PYTHON} -m frontpile.jobs operator --geometry {params.geometry:q} --out {output.operator:q} --log {log:q}"


def operator_runtime(wildcards, attempt):
    """Minutes of an operator build (frontpile.operators.cost_model.operator_runtime_minutes) x the attempt."""
    return operator_runtime_minutes(PLAN.geometries[wildcards.geometry], attempt)


def operator_mem_mb(wildcards):
    """Memory of an operator build, dense or banded (frontpile.operators.cost_model.predicted_memory_mb)."""
    return operator_memory_mb(PLAN.geometries[wildcards.geometry])


# ------------------------------------------------------------ cluster runs: groups on one core
# The SLURM plugin runs the jobs of a group one after another (profiles/slurm, `cores`), so a
# group must be sized for one core: then it asks for 1 CPU and the sum of its jobs' runtimes.
# A run that takes the local profile's `cores: all` (profiles/local) or --cores N > 1 with the SLURM
# executor would size groups for N cores, with a --time too short for their jobs. Stop before
# submitting.
def check_cluster_cores():
    plugin = workflow.executor_plugin
    name = getattr(plugin, "name", "") or ""
    cores = workflow.global_resources.get("_cores")
    cores = getattr(cores, "value", cores)  # a snakemake Resource in 9.x, a plain int before
    if name.endswith("slurm") and cores not in (None, 1):
        raise WorkflowError(
            f"--executor slurm with cores={cores}: the SLURM plugin runs a group's jobs one after "
            "another, so groups must be sized for one core. Run with "
            "`--profile profiles/slurm` alone (profiles/local, the local profile, sets cores: all) "
            "or pass --cores 1."
        )
