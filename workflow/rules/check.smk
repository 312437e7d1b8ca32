# The paper check is the claims ledger: every statement of the paper in the registry (config `claims`,
# config/claims.yaml), each with the verdict of its rule on this run's tables (src/frontpile/checks:
# claims.py the rule kinds, ledger.py the tally). Scenes an entry names that this config lacks (an
# overlay's, config/claims_extra.yaml) make its row "not run".
# The context table (paper_context.csv|md) keeps the slope rows of config `paper_check` (the window
# rule's slopes, the local slopes and the static fronts) that the findings and figures quote.

from frontpile.checks import ledger as _ledger


def _claims_registry():
    return str(Path(workflow.basedir) / config["claims"])


CLAIMS = _ledger.load_registry(_claims_registry())
CLAIM_SCENES = sorted(s for s in _ledger.scenes_of(CLAIMS) if s in PLAN.scenes)


def _check_scenes():
    return sorted({s for spec in PLAN.checks.values() for s in spec["scenes"]})


rule paper_check:
    input:
        registry=_claims_registry(),
        summary=[summary_file(s) for s in CLAIM_SCENES],
        fronts=[fronts_file(s) for s in CLAIM_SCENES],
        batches=[f for s in CLAIM_SCENES for t in ("stats", "peaks", "profiles", "trajectories")
                 for f in scene_batch_files(t, s)],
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
        results=R,
        scenes=CLAIM_SCENES,
        analysis=config["analysis"],
    group:
        "plots"  # submitted together with figures on a cluster (see figures.smk)
    resources:
        mem_mb=2000,
        runtime=10,
    threads: 1
    script:
        "../scripts/paper_check.py"


rule paper_context:
    input:
        summary=[summary_file(s) for s in _check_scenes()],
        fronts=[fronts_file(s) for s in _check_scenes()],
        stats=[f for s in _check_scenes() for f in scene_batch_files("stats", s)],
    output:
        csv=R + "/paper_context.csv",
        md=R + "/paper_context.md",
    log:
        R + "/logs/paper_context.log",
    params:
        checks=config["paper_check"],
        run=PLAN.checks,
        skipped=PLAN.checks_skipped,
        confidence_level=config["analysis"]["confidence_level"],
    group:
        "plots"
    resources:
        mem_mb=1000,
        runtime=10,
    threads: 1
    script:
        "../scripts/paper_context.py"
