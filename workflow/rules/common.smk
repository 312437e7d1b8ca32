# What every rule of the paper's workflow shares: the checked config, the plan (scenes -> points ->
# batches, geometries), path builders, input functions and wildcard constraints; what a user study
# shares with it is in rules/shared.smk.
import fnmatch
from pathlib import Path

from snakemake.utils import validate

from frontpile import budget
from frontpile.io import provenance, table_metadata
from frontpile.plan import TABLES, ConfigError, make_plan, runtime_minutes, simulate_memory_mb

WORKFLOW_DIR = Path(workflow.basedir) / "workflow"


# ------------------------------------------------------------------ config: schema, then meaning
# The schema (with its defaults) catches misspelt keys, wrong types, negative moduli and empty
# grids; make_plan validates every point with frontpile.make_params and checks that every scene a
# figure or a check names exists.  Both run while the workflow is parsed, before any job.
validate(config, schema="../schemas/config.schema.yaml")
PLAN = make_plan(config, WORKFLOW_DIR)
# A point no job may have (memory per job, core-hours: config `limits`, frontpile.budget) stops here.
budget.check_points(PLAN.points.values(), config["limits"])
# Where the run's code came from (commit, "-dirty" if the tree has changes, as the tables have it;
# lock hash, version), for the report's front page. Set after validation and read by no rule's
# params, so a new commit or lock reruns nothing.
config["provenance"] = {**provenance(), "commit": table_metadata()["git_commit"]}
R = config["outdir"].rstrip("/")
DATA = R + "/data"  # the Hive-partitioned tables (rules/shared.smk: batch_file)
SCENES = config["scenes"]
FIGURES = PLAN.figures  # the registry, each figure's optional_scenes resolved against this config


wildcard_constraints:
    scene="[A-Za-z][A-Za-z0-9_]*",
    point="[^/]+",
    trajs=r"\d+-\d+",
    geometry="[^/]+",
    table="|".join(TABLES),
    figure="[a-z][a-z0-9_]*",


include: "shared.smk"  # batch_file, batch_spec, operator_runtime, operator_mem_mb, check_cluster_cores


# --------------------------------------------------------------------------------- paths
def operator_file(geometry):
    return f"{R}/operators/{geometry}.npz"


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
    """The batch spec of a simulate job (rules/shared.smk: batch_spec, JSON), the scene's settings."""
    p = point_of(wildcards)
    return batch_spec(p.scene, p, wildcards.trajs, config["engine"], SCENES[wildcards.scene])


def simulate_runtime(wildcards, attempt):
    """Minutes of a batch: the engine's cost model (frontpile.operators.cost_model.job_runtime_minutes) x the attempt."""
    return runtime_minutes(point_of(wildcards), wildcards.trajs, attempt)


def simulate_mem_mb(wildcards):
    """Memory of a batch on its point's store (frontpile.operators.cost_model.predicted_memory_mb, measured peaks)."""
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
    """Extra simulate params: fail_once = the command's --fail-once for the job(s) the pattern names
    (else an empty string; nothing at all without debug.fail_once)."""
    if not FAIL_ONCE:
        return {}
    return {"fail_once": lambda wc: "--fail-once" if fnmatch.fnmatchcase(simulate_job_id(wc), FAIL_ONCE) else ""}


def fail_once_resources():
    """Extra simulate resource: the attempt number (1, then 2 on the first retry), for the command."""
    if not FAIL_ONCE:
        return {}
    return {"attempt_no": lambda wc, attempt: attempt}


if FAIL_ONCE:  # the simulate command (rules/shared.smk) takes the flag and the attempt
    SIMULATE_CMD += " {params.fail_once} --attempt {resources.attempt_no}"


if FAIL_ONCE and not any(
    fnmatch.fnmatchcase(f"{s}/{pid}/{b}", FAIL_ONCE) for (s, pid), p in PLAN.points.items() for b in p.batches
):
    raise ConfigError(f"config: debug.fail_once: {FAIL_ONCE!r} matches no simulate job "
                     "(pattern over <scene>/<point>/<trajs>, e.g. thin_kon/k_on0~3/0-5)")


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


def job_price(job):
    """Cost-model seconds of one job of this workflow (frontpile.budget.job_seconds)."""
    wc = job.wildcards
    if job.rule.name == "simulate":
        return budget.job_seconds("simulate", point_of(wc), wc.trajs)
    if job.rule.name == "operator":
        return budget.job_seconds("operator", geometry=PLAN.geometries[wc.geometry])
    return budget.job_seconds(job.rule.name)


def register_overlays(outdir):
    """Record in the tree the base config the Makefile names in FRONTPILE_BASE (`make quick`) and
    register the config files of FRONTPILE_REGISTER (a user's own, `make paper CONFIG=...`): here,
    once the workflow is parsed and planned, so a config that stops the run before any job is never
    recorded (and a dry run records nothing)."""
    import os

    from frontpile.overlays import add, set_bases

    bases, files = (os.environ.get(k, "").split() for k in ("FRONTPILE_BASE", "FRONTPILE_REGISTER"))
    if bases:
        set_bases(outdir, bases)
    if files:
        add(outdir, files)


CLOCK = {}  # the run's start (frontpile.budget.announce), for the line at its end


# On a cluster: groups sized for one core (rules/shared.smk).  Then, before the first job: register
# the user's config (register_overlays) and print the estimate.
onstart:
    check_cluster_cores()
    register_overlays(R)
    CLOCK.update(budget.announce(workflow, job_price))


onsuccess:
    budget.took(CLOCK, True)


onerror:
    budget.took(CLOCK, False)
