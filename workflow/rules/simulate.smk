# One job per parameter point and batch of trajectories (seeds first..last), four tidy tables.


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
    resources:
        mem_mb=1000,
        runtime=simulate_runtime,
    threads: 1
    script:
        "../scripts/simulate.py"
