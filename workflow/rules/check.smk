# The paper's numbers (docs/model.md "Numbers the paper states"), checked against ours: the rules are
# src/frontpile/checks/rules.py, the values config `paper_check`. Checks the config cannot feed (a scene it
# lacks, too few points) were set aside while parsing (PLAN.checks_skipped) and are listed as skipped.


def _check_scenes():
    return sorted({s for spec in PLAN.checks.values() for s in spec["scenes"]})


rule paper_check:
    input:
        summary=[summary_file(s) for s in _check_scenes()],
        fronts=[fronts_file(s) for s in _check_scenes()],
        stats=[f for s in _check_scenes() for f in scene_batch_files("stats", s)],
    output:
        csv=report(
            R + "/paper_check.csv",
            caption="../report/paper_check.rst",
            category="Paper check",
            labels={"table": "paper check"},
        ),
        md=R + "/paper_check.md",
    log:
        R + "/logs/paper_check.log",
    params:
        checks=config["paper_check"],
        run=PLAN.checks,
        skipped=PLAN.checks_skipped,
        confidence_level=config["analysis"]["confidence_level"],
    group:
        "plots"  # submitted together with figures on a cluster (see figures.smk)
    resources:
        mem_mb=1000,
        runtime=10,
    threads: 1
    script:
        "../scripts/paper_check.py"
