# frontpile: one parametric study of your own (docs/study.md), on its own: no paper scene, figure
# or check is planned.  From the repository's root:
#
#   snakemake -s workflow/study.smk --profile profiles/local --config study=config/studies/e_kon.yaml
#   snakemake -s workflow/study.smk --profile profiles/local --config study=config/studies/e_kon.yaml \
#       --report results/studies/e_kon/report.html                        # (`make study` runs both)
#   on SLURM:  --profile profiles/slurm                                   (as the paper, docs/cluster)
#
# The study file sits on top of config/config.yaml (model defaults, engine, analysis, plot style).
# It is validated while this file is parsed (frontpile.study.load_study: one line naming the
# culprit, exit status 1, no job).  Outputs go to <outdir>/studies/<name>/; operators are shared
# with the paper run (<outdir>/operators/, the paper's own operator rule).
import sys
import types
from pathlib import Path

from frontpile import budget
from frontpile.batch import TABLES
from frontpile.io import provenance
from frontpile.plan import runtime_minutes, simulate_memory_mb
from frontpile.study import StudyError, load_study


configfile: "config/config.yaml"


report: "report/study/workflow.rst"


if not config.get("study"):
    sys.stderr.write("workflow/study.smk: name the study file: --config study=path/to/study.yaml\n")
    sys.exit(1)
try:
    STUDY = load_study(config["study"], config.get("model") or {}, Path(workflow.basedir) / "schemas",
                       config.get("engine", "exact"), config.get("solver", "auto"))
    # a point no job may have (memory per job, core-hours: config `limits`, frontpile.budget)
    budget.check_points(STUDY.points, config.get("limits"), lambda pt: f"{config['study']}: point {pt.point}")
except (StudyError, budget.SizeError) as e:  # one line, and no job starts
    sys.stderr.write(f"{e}\n")
    sys.exit(1)

R = str(config.get("outdir", "results")).rstrip("/")
config["provenance"] = provenance()  # the report's front page; read by no rule's params
S = f"{R}/studies/{STUDY.name}"
SPEC = STUDY.spec
PLAN = types.SimpleNamespace(geometries=STUDY.geometries)  # what rules/operators.smk reads
DATA = S + "/data"  # Hive-partitioned, as the paper's (rules/shared.smk: batch_file)


wildcard_constraints:
    point="[^/]+",
    trajs=r"\d+-\d+",
    geometry="[^/]+",


include: "rules/shared.smk"  # batch_file, batch_spec, operator_runtime, operator_mem_mb, check_cluster_cores


def point_batch_files(table, point):
    return [batch_file(table, STUDY.name, point, trajs) for trajs in STUDY.point(point).batches]


def simulate_spec(wildcards):
    """The batch spec of a study job (rules/shared.smk: batch_spec), the study's settings."""
    return batch_spec(STUDY.name, STUDY.point(wildcards.point), wildcards.trajs, SPEC["engine"], SPEC)


include: "rules/operators.smk"  # rule `operator`: <outdir>/operators/<geometry>.npz, shared with the paper


rule study:
    input:
        S + "/summary.csv",
        S + "/summary.parquet",
        S + "/fronts.parquet",
        S + f"/figures/{STUDY.name}.png",
        S + f"/figures/{STUDY.name}.pdf",
    default_target: True


rule study_simulate:
    input:
        operator=lambda wc: f"{R}/operators/{STUDY.point(wc.point).geometry}.npz",
    output:
        **{t: batch_file(t, STUDY.name, "{point}", "{trajs}") for t in TABLES},
    log:
        S + "/logs/simulate/point={point}/trajs={trajs}.log",
    params:
        spec=simulate_spec,
        results=RESULTS_VERSION,
    group:
        "short"
    resources:
        mem_mb=lambda wc: simulate_memory_mb(STUDY.point(wc.point)),
        runtime=lambda wc, attempt: runtime_minutes(STUDY.point(wc.point), wc.trajs, attempt),
        cpus_per_task=1,
    threads: 1
    shell:
        SIMULATE_CMD  # the paper's own job command (rules/shared.smk), re-run by the results version


rule study_point:
    input:
        stats=lambda wc: point_batch_files("stats", wc.point),
        peaks=lambda wc: point_batch_files("peaks", wc.point),
        profiles=lambda wc: point_batch_files("profiles", wc.point),
    output:
        summary=S + "/points/{point}/summary.parquet",
        fronts=S + "/points/{point}/fronts.parquet",
    log:
        S + "/logs/points/{point}.log",
    params:
        scene=STUDY.name,
        swept=lambda wc: STUDY.point(wc.point).swept,
        analysis=config["analysis"],
    group:
        "summaries"
    resources:
        mem_mb=2000,
        runtime=10,
    threads: 1
    script:
        "scripts/study/point.py"


rule study_summary:
    input:
        summary=[f"{S}/points/{p.point}/summary.parquet" for p in STUDY.points],
        fronts=[f"{S}/points/{p.point}/fronts.parquet" for p in STUDY.points],
    output:
        csv=report(S + "/summary.csv", caption="report/study/summary.rst", category="Study",
                   labels={"table": "summary"}),
        parquet=S + "/summary.parquet",
        fronts=S + "/fronts.parquet",
    log:
        S + "/logs/summary.log",
    group:
        "plots"  # the summary and the figure: one submission on a cluster (profiles/slurm)
    params:
        name=STUDY.name,
        varied=STUDY.varied,
    resources:
        mem_mb=1000,
        runtime=5,
    threads: 1
    script:
        "scripts/study/summary.py"


rule study_figure:
    input:
        summary=S + "/summary.parquet",
    output:
        png=report(S + f"/figures/{STUDY.name}.png", caption="report/study/figure.rst", category="Study",
                   labels={"figure": STUDY.name}),
        pdf=S + f"/figures/{STUDY.name}.pdf",
    log:
        S + "/logs/figure.log",
    group:
        "plots"
    params:
        plot=STUDY.plot,
        style=config.get("plot", {}),
        title=SPEC["description"],
    resources:
        mem_mb=2000,
        runtime=5,
    threads: 1
    script:
        "scripts/study/figure.py"


def job_price(job):
    """Cost-model seconds of one job of the study (frontpile.budget.job_seconds)."""
    wc = job.wildcards
    if job.rule.name == "study_simulate":
        return budget.job_seconds("simulate", STUDY.point(wc.point), wc.trajs)
    if job.rule.name == "operator":
        return budget.job_seconds("operator", geometry=STUDY.geometries[wc.geometry])
    return budget.job_seconds(job.rule.name)


CLOCK = {}  # the run's start (frontpile.budget.announce), for the line at its end


# On a cluster, as the paper's workflow: groups sized for one core (rules/shared.smk); then the estimate.
onstart:
    check_cluster_cores()
    CLOCK.update(budget.announce(workflow, job_price))


onsuccess:
    budget.took(CLOCK, True)


onerror:
    budget.took(CLOCK, False)
