# The paper's numbers (MODEL.md "Numbers the paper states"), checked against ours.


def _check_scenes():
    return sorted({s for spec in config["paper_check"].values() for s in spec["scenes"]})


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
        model=config["model"],
    group:
        "plots"  # submitted together with figures on a cluster (see figures.smk)
    resources:
        mem_mb=1000,
        runtime=10,
    threads: 1
    script:
        "../scripts/paper_check.py"
