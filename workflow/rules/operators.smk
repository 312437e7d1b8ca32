# The condensed FE operator of a geometry: built once, shared by every point and batch using it.


rule operator:
    output:
        operator=R + "/operators/{geometry}.npz",
    log:
        R + "/logs/operators/{geometry}.log",
    params:
        geometry=lambda wc: PLAN.geometries[wc.geometry],
    resources:
        mem_mb=operator_mem_mb,
        runtime=60,
    threads: 1
    priority: 10  # operators first: every simulation waits for one
    cache: "omit-software"
    script:
        "../scripts/build_operator.py"
