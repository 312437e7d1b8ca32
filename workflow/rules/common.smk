# What every rule shares: the checked config, the plan (scenes -> points -> batches, geometries),
# path builders, input functions and wildcard constraints.
import fnmatch
import sys
from pathlib import Path

from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

WORKFLOW_DIR = Path(workflow.basedir) / "workflow"
sys.path.insert(0, str(WORKFLOW_DIR / "scripts"))

from plan import (  # noqa: E402  (workflow/scripts/plan.py)
    TABLES,
    ConfigError,
    make_plan,
    operator_memory_mb,
    operator_runtime_minutes,
    runtime_minutes,
    simulate_memory_mb,
)
from frontpile.provenance import provenance  # noqa: E402


# ------------------------------------------------------------------ config: schema, then meaning
# The schema (with its defaults) catches misspelt keys, wrong types, negative moduli and empty
# grids; make_plan validates every point with frontpile.make_params and checks that every scene a
# figure or a check names exists.  Both run while the workflow is parsed, before any job.
validate(config, schema="../schemas/config.schema.yaml")
PLAN = make_plan(config, WORKFLOW_DIR)
# Where the run's code came from (commit, lock hash, version), for the report's front page. Set after
# validation and read by no rule's params, so a new commit or lock reruns nothing.
config["provenance"] = provenance()
R = config["outdir"].rstrip("/")
SCENES = config["scenes"]
FIGURES = PLAN.figures  # the registry, each figure's optional_scenes resolved against this config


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


def figure_outputs(name):
    """{format: path} of a registry figure: PNG, PDF and, with `table: true`, the CSV it draws."""
    exts = ("png", "pdf", "csv") if FIGURES[name].get("table") else ("png", "pdf")
    return {ext: f"{R}/figures/{name}.{ext}" for ext in exts}


def figure_files(name):
    return list(figure_outputs(name).values())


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
        # banded points only: a dense point's spec stays the former one, so nothing of it reruns
        **({"solver": p.solver} if p.solver != "dense" else {}),
    }


def simulate_runtime(wildcards, attempt):
    """Minutes of a batch: the engine's cost model (frontpile.solver.job_runtime_minutes) x the attempt."""
    return runtime_minutes(point_of(wildcards), wildcards.trajs, attempt)


def simulate_mem_mb(wildcards):
    """Memory of a batch on its point's store (frontpile.solver.predicted_memory_mb, measured peaks)."""
    return simulate_memory_mb(point_of(wildcards))


# ------------------------------------------------------------- fault injection (tests only)
# config `debug: {fail_once: "<scene>/<point>/<trajs>"}` (an fnmatch pattern over the simulate
# jobs' wildcards, e.g. "thin_kon/k_on0~3/0-5") makes the matching simulate job(s) fail on their
# first attempt; with --retries >= 1 the second attempt succeeds. tests/slurm/test_slurm.py uses it
# to check that a failure on the cluster is reported and retried. Off by default (null): then the
# rule gets neither the extra param nor the extra resource, so normal runs are not affected.
FAIL_ONCE = (config.get("debug") or {}).get("fail_once")


def simulate_job_id(wildcards):
    return f"{wildcards.scene}/{wildcards.point}/{wildcards.trajs}"


def fail_once_params():
    """Extra simulate params: fail_once = True for the job(s) the pattern names (else nothing)."""
    if not FAIL_ONCE:
        return {}
    return {"fail_once": lambda wc: fnmatch.fnmatchcase(simulate_job_id(wc), FAIL_ONCE)}


def fail_once_resources():
    """Extra simulate resource: the attempt number (1, then 2 on the first retry), for the script."""
    if not FAIL_ONCE:
        return {}
    return {"attempt_no": lambda wc, attempt: attempt}


if FAIL_ONCE and not any(
    fnmatch.fnmatchcase(f"{s}/{pid}/{b}", FAIL_ONCE) for (s, pid), p in PLAN.points.items() for b in p.batches
):
    raise ConfigError(f"config: debug.fail_once: {FAIL_ONCE!r} matches no simulate job "
                     "(pattern over <scene>/<point>/<trajs>, e.g. thin_kon/k_on0~3/0-5)")


def operator_runtime(wildcards, attempt):
    """Minutes of an operator build (frontpile.solver.operator_runtime_minutes) x the attempt."""
    return operator_runtime_minutes(PLAN.geometries[wildcards.geometry], attempt)


def operator_mem_mb(wildcards):
    """Memory of an operator build, dense or banded (frontpile.solver.predicted_memory_mb)."""
    return operator_memory_mb(PLAN.geometries[wildcards.geometry])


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


# ------------------------------------------------------------ cluster runs: groups on one core
# The SLURM plugin runs the jobs of a group one after another (profiles/slurm, `cores`), so a
# group must be sized for one core: then it asks for 1 CPU and the sum of its jobs' runtimes.
# `snakemake --profile profiles/slurm` also applies profiles/default (snakemake uses a workflow's
# profiles/default implicitly, and it wins over --profile), whose `cores: all` would size groups
# for all of this host's cores, with a --time too short for their jobs. Stop before submitting.
def check_cluster_cores():
    plugin = workflow.executor_plugin
    name = getattr(plugin, "name", "") or ""
    cores = workflow.global_resources.get("_cores")
    cores = getattr(cores, "value", cores)  # a snakemake Resource in 9.x, a plain int before
    if name.endswith("slurm") and cores not in (None, 1):
        raise WorkflowError(
            f"--executor slurm with cores={cores}: the SLURM plugin runs a group's jobs one after "
            "another, so groups must be sized for one core. Run with "
            "`--profile profiles/slurm --workflow-profile none` (profiles/default, the local "
            "profile, sets cores: all and is applied implicitly) or pass --cores 1."
        )


onstart:
    check_cluster_cores()
