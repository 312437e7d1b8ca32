# Speed against error: `snakemake --profile profiles/local bench`.
# Never part of `all`. Four measuring jobs (one per part, each on one core; the time-step and
# engine parts interleave their schemes seed by seed), then the figures and the Markdown report.
# The measuring code lives in benchmarks/ (bench.py and the modules it names; BENCH_PARTS below
# must equal bench.PARTS, tests/test_bench.py checks it); workflow/scripts/bench/ only calls it.
# A smoke run: add `--configfile config/bench_quick.yaml` (outputs in results/bench_quick/).

import sys  # benchmarks/ is not a package: its directory goes on the path

BENCH = config["bench"]
BR = BENCH["outdir"].rstrip("/")
_BENCH_CODE = Path(workflow.basedir) / "benchmarks"  # the measuring code (a copy of the paper
if (_BENCH_CODE / "bench_accuracy.py").exists():  # workflow without it still parses and runs `all`)
    sys.path.insert(0, str(_BENCH_CODE))
    from bench_accuracy import check_config as _check_bench_accuracy  # noqa: E402

    _check_bench_accuracy(BENCH["accuracy"], config["model"])  # stops at parse time, naming the key

BENCH_PARTS = {
    "accuracy": ["accuracy", "accuracy_families"],
    "dt": ["dt_study", "dt_summary", "dt_fits"],
    "engines": ["engines", "engines_summary", "numba"],
    "scaling": ["scaling", "scaling_fits"],
}
BENCH_FIGURES = ["accuracy", "dt_study", "scaling"]
BENCH_RUNTIME = {"accuracy": 30, "dt": 45, "engines": 20, "scaling": 30}  # minutes (full config, SLURM)


def bench_table(stem):
    return f"{BR}/{stem}.parquet"


def bench_tables():
    return {stem: bench_table(stem) for stems in BENCH_PARTS.values() for stem in stems}


def bench_figure_files():
    return {f"{n}_{ext}": f"{BR}/figures/{n}.{ext}" for n in BENCH_FIGURES for ext in ("png", "pdf")}


rule bench:
    input:
        **bench_tables(),
        **bench_figure_files(),
        report=BR + "/bench.md",


def _bench_rule(part, stems):
    rule:
        name:
            f"bench_{part}"
        output:
            **{stem: bench_table(stem) for stem in stems},
        log:
            f"{BR}/logs/{part}.log",
        params:
            part=part,
            bench=BENCH,
            model=config["model"],
        threads: BENCH["job_threads"]
        resources:
            mem_mb=4000,
            runtime=BENCH_RUNTIME[part],
        script:
            "../scripts/bench/run_part.py"


for _part, _stems in BENCH_PARTS.items():
    _bench_rule(_part, _stems)


rule bench_figures:
    input:
        **bench_tables(),
    output:
        **bench_figure_files(),
    log:
        BR + "/logs/figures.log",
    params:
        plot=config["plot"],
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/bench/figures.py"


rule bench_report:
    input:
        **bench_tables(),
    output:
        report=BR + "/bench.md",
    log:
        BR + "/logs/report.log",
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/bench/report.py"
