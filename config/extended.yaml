# The size law F_S(L) beyond the paper's L = 1000 d (issue 14): thin strips, k_on0 d/V = 0.6, u up to
# L as in the thin_L scenes. An opt-in overlay, not part of `make paper`; after `make paper`, into the
# same results/ tree:
#   snakemake --profile profiles/default --configfile config/extended.yaml        (make extended)
# It adds the scene thin_L_extended (L = 1000, 2000, 3000, 5000 d, 10 trajectories each) and the figure
# results/figures/size_law.{png,pdf,csv}: the slope of F_S / F_0T against L / d fitted over the paper
# run's 150-1000 d (thin_L, thin_L_long) and over 1000-5000 d (this scene), beside the paper's 0.0073.
#
# Run time, estimated from measured costs (benchmarks/bench_results.md, "Dense against banded store";
# the workflow runs the dense store, the faster per event at every L here, see frontpile.solver):
# a thin trajectory has ~N events to detach and then ~1.2 events per nm of u per 1000 springs
# (3400 events to u = 2000 nm at 1000 d, measured), so to u = L: 5000 d ~3e5 events x ~5 ms (dense,
# marginal, idle machine) ~ 25 min; 3000 d ~1.1e5 x ~1.8 ms ~ 3.3 min; 2000 d ~5e4 x ~0.8 ms ~ 40 s;
# 1000 d ~15 s. 10 trajectories each: ~4.9 core-hours, ~2.5-3 h on the 2-core machine, plus one
# dense operator per geometry (5000 d: ~12 min and 7.7 GB; two such jobs at once need 16 GB).
# Not run yet.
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
