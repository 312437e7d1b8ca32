# One job per parameter point and batch of trajectories (seeds first..last), four tidy tables.
# The job is a command (frontpile.jobs, rules/shared.smk: SIMULATE_CMD): Snakemake tracks its text,
# not the code it runs, so the jobs re-run when their spec or the results version changes
# (frontpile.jobs.RESULTS_VERSION), not when the package's code is edited.
#
# group "short": on a cluster (profiles/slurm, `group-components: short=N`) N of these jobs go
# into one submission, so that short batches do not each pay a scheduler round trip. Local runs
# ignore groups.


rule simulate:
    input:
        operator=operator_of_point,
    output:
        trajectories=R + "/data/trajectories/scene={scene}/point={point}/trajs={trajs}.parquet",
        peaks=R + "/data/peaks/scene={scene}/point={point}/trajs={trajs}.parquet",
        profiles=R + "/data/profiles/scene={scene}/point={point}/trajs={trajs}.parquet",
        stats=R + "/data/stats/scene={scene}/point={point}/trajs={trajs}.parquet",
    log:
        R + "/logs/simulate/scene={scene}/point={point}/trajs={trajs}.log",
    params:
        spec=simulate_spec,
        results=RESULTS_VERSION,
        **fail_once_params(),  # only with config debug.fail_once (tests), see common.smk
    group:
        "short"
    resources:
        mem_mb=simulate_mem_mb,  # MB, from the point's store (dense: grows as L^2; banded: as L)
        runtime=simulate_runtime,  # minutes: expected events x cost per event + start-up, x the attempt
        cpus_per_task=1,
        **fail_once_resources(),  # only with config debug.fail_once (tests), see common.smk
    threads: 1
    shell:
        SIMULATE_CMD
