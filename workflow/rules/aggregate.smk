# Per scene: one summary row per point (F_S, F_s with bootstrap CIs, peaks, fronts) and the
# adhesive fronts of every stored profile.
#
# group "summaries": on a cluster (profiles/slurm, `group-components: summaries=N`) N scenes'
# aggregations, seconds each, go into one submission. Local runs ignore groups.


rule aggregate:
    input:
        stats=lambda wc: scene_batch_files("stats", wc.scene),
        peaks=lambda wc: scene_batch_files("peaks", wc.scene),
        profiles=lambda wc: scene_batch_files("profiles", wc.scene),
    output:
        summary=R + "/data/summary/scene={scene}/summary.parquet",
        fronts=R + "/data/fronts/scene={scene}/fronts.parquet",
    log:
        R + "/logs/aggregate/{scene}.log",
    params:
        scene=lambda wc: wc.scene,
        points=lambda wc: {pid: PLAN.points[(wc.scene, pid)].swept for pid in PLAN.scenes[wc.scene]},
        analysis=config["analysis"],
    group:
        "summaries"
    resources:
        mem_mb=2000,
        runtime=10,
    threads: 1
    script:
        "../scripts/aggregate.py"
