# The FE operator of a geometry: built once, shared by every point and batch using it.  A dense
# geometry id gives the condensed operator (frontpile.operators.condensed); an id ending in _solver~banded,
# the band operator of the whole strip (frontpile.operators.band: no dense matrix), for the
# points the plan resolved to the banded store.  Memory and runtime: frontpile.operators.cost_model (predicted_memory_mb,
# operator_runtime_minutes).  A command (frontpile.jobs) like rule simulate: it re-runs when the
# geometry or the results version changes, not when the package's code is edited.


rule operator:
    output:
        operator=R + "/operators/{geometry}.npz",
    log:
        R + "/logs/operators/{geometry}.log",
    params:
        geometry=lambda wc: json.dumps(PLAN.geometries[wc.geometry], sort_keys=True),
        results=RESULTS_VERSION,
    resources:
        mem_mb=operator_mem_mb,
        runtime=operator_runtime,  # minutes, from the condensation's (or band's) measured cost
    threads: 1
    priority: 10  # operators first: every simulation waits for one
    cache: "omit-software"
    shell:
        OPERATOR_CMD
