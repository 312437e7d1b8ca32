# The size law F_S(L) beyond the paper's L = 1000 d: thin strips, k_on0 d/V = 0.6, u up to
# L as in the thin_L scenes. An opt-in overlay, not part of `make paper`; after `make paper`, into the
# same results/ tree:
#   snakemake --profile profiles/default --configfile config/extended.yaml        (make extended)
# After `make faithful` as well, keep its trajectory counts: make extended EXTENDED=config/faithful.yaml
# (overlays do not stack by themselves; without it the paper scenes are re-aggregated at config.yaml's counts).
# It adds the scene thin_L_extended (L = 1000, 2000, 3000, 5000 d, 10 trajectories each) and the figure
# results/figures/size_law.{png,pdf,csv}: the slope of F_S / F_0T against L / d fitted over the paper
# run's 150-1000 d (thin_L, thin_L_long) and over 1000-5000 d (this scene), beside the paper's 0.0073.
#
# Run time: the core-seconds per trajectory of each point are the last column of the size-law table
# in docs/findings.md (generated from the run); the events and cost per event of each store at these
# sizes are the crossover table of docs/benchmarks.md. The 5000 d points take most of the overlay;
# config/extended_2core.yaml is the part a 2-core laptop affords.
# The workflow picks the store per point (`solver: auto`, frontpile.solver) and asks for the memory of
# that store: auto picks the dense store at 5000 d too (its lower cost per event in the crossover
# table, and a large operator built once; the solver:model block of docs/benchmarks.md). A results
# tree whose 5000 d trajectories were built from the banded operator file is run again on the dense
# one (`solver: banded` in thin_L_extended would keep them, and move its 1000-3000 d points to the
# banded store as well).
scenes:
  thin_L_extended:
    description: "size law: F_S against L beyond 1000 d, thin, k_on0 d/V = 0.6 (config/extended.yaml)"
    params: {H: 100, k_on0: 3}
    grid: {L: [10000, 20000, 30000, 50000]}
    trajectories: 10
    batch_size: 1
    u_max: 1.0
    record: {profiles_at: [0.5, 0.75, 1.0]}   # Phase-4 profiles: fronts per length (docs/findings.md)
  # Fronts per length and force per front in Phase 4, threshold against Bell breaking, at the paper's
  # sizes: why F_S(L) is concave under threshold breaking and linear under Bell (docs/findings.md).
  thin_L_fronts:
    description: "fronts in Phase 4: threshold breaking, thin, k_on0 d/V = 0.6, profiles at u/L = 0.5, 0.75, 1"
    params: {H: 100, k_on0: 3}
    grid: {L: [1500, 3000, 5000, 10000]}
    trajectories: 5
    batch_size: 1
    u_max: 1.0
    record: {profiles_at: [0.5, 0.75, 1.0]}
  bell_L_fronts:
    description: "fronts in Phase 4: Bell breaking, thin, k_on0 = 3 /s, k_off0 = 1 /s, profiles at u/L = 0.5, 0.75, 1"
    params: {H: 100, breaking: bell, k_on0: 3, k_off0: 1}
    grid: {L: [1500, 3000, 5000]}
    trajectories: 5
    batch_size: 1
    u_max: 1.0
    record: {profiles_at: [0.5, 0.75, 1.0]}
  bell_L_extended:
    description: "Fig. 5c carried on: Bell breaking beyond the paper's 500 d, thin, k_on0 = 3 /s, k_off0 = 1 /s"
    params: {H: 100, breaking: bell, k_on0: 3, k_off0: 1}
    grid: {L: [10000]}
    trajectories: 5
    batch_size: 1
    u_max: 1.0
    record: {profiles_at: [0.5, 0.75, 1.0]}
figures:
  size_law:
    title: "F_S(L) out to L = 5000 d, thin, k_on0 d/V = 0.6: threshold and Bell breaking"
    script: slope_sensitivity.py
    scenes: [thin_L, thin_L_long, thin_L_extended, bell_L, bell_L_extended]
    table: true
    options:
      series:
        "threshold, L = 150-1000 d (paper run)": [thin_L, thin_L_long]
        "threshold, L = 1000-5000 d": [thin_L_extended]
        "Bell, L = 150-1000 d": [bell_L, bell_L_extended]
      paper_slope: [slope_thin]   # the paper check whose value is the paper's thin slope
  fronts_L:
    title: "Phase-4 fronts against L, thin, k_on0 d/V = 0.6: threshold and Bell breaking"
    script: fronts_L.py
    scenes: [thin_L_fronts, thin_L_extended, bell_L_fronts, bell_L_extended]
    table: true
