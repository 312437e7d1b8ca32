# The size law F_S(L) beyond the paper's L = 1000 d (issue 14): thin strips, k_on0 d/V = 0.6, u up to
# L as in the thin_L scenes. An opt-in overlay, not part of `make paper`; after `make paper`, into the
# same results/ tree:
#   snakemake --profile profiles/default --configfile config/extended.yaml        (make extended)
# It adds the scene thin_L_extended (L = 1000, 2000, 3000, 5000 d, 10 trajectories each) and the figure
# results/figures/size_law.{png,pdf,csv}: the slope of F_S / F_0T against L / d fitted over the paper
# run's 150-1000 d (thin_L, thin_L_long) and over 1000-5000 d (this scene), beside the paper's 0.0073.
#
# Run time, estimated (not measured end to end) from the crossover bench (benchmarks/bench_results.md,
# "Dense against banded store": cost per event, CPU ms on the shared 2-core machine: dense 0.51 /
# 1.9 / 54 ms at 1000 / 2000 / 5000 d, banded 5.2 / 14 ms at 2000 / 5000 d) and the paper run's
# 15 s per 1000 d trajectory to u = L (~3e4 events). Events to u = L grow about as N^2 (N springs,
# Phase-4 re-attachment for a time L / V): ~1.2e5 at 2000 d, 2.7e5 at 3000 d, 7.5e5 at 5000 d.
# With the banded store where it is faster (3000 d: ~40 min, 5000 d: ~3 h per trajectory) the 10
# trajectories per point are ~36 core-hours (~18 h on 2 cores: a SLURM run). With the dense store
# alone (what the workflow runs today: its operator rule builds the dense operator and simulate
# follows the operator's kind) 5000 d would be ~11 h per trajectory and 7.7 GB: the workflow needs
# the `solver:` key and banded-aware operator / memory rules first (frontpile.solver).
scenes:
  thin_L_extended:
    description: "size law: F_S against L beyond 1000 d, thin, k_on0 d/V = 0.6 (config/extended.yaml)"
    params: {H: 100, k_on0: 3}
    grid: {L: [10000, 20000, 30000, 50000]}
    trajectories: 10
    batch_size: 1
    u_max: 1.0
figures:
  size_law:
    title: "F_S(L) out to L = 5000 d, thin, k_on0 d/V = 0.6"
    script: slope_sensitivity.py
    scenes: [thin_L, thin_L_long, thin_L_extended]
    table: true
    options:
      series:
        "L = 150-1000 d (paper run)": [thin_L, thin_L_long]
        "L = 1000-5000 d": [thin_L_extended]
      paper_slope: [slope_thin]   # the paper check whose value is the paper's thin slope
