# The size law F_S(L) beyond the paper's interfaces: the 1000 d points of Figs. 1d and 3d
# (thin_L_long, thick_L_long: 100 trajectories each, as every F_S point) and thin strips out to
# L = 5000 d, k_on0 d/V = 0.6, u up to L as in the thin_L scenes. An opt-in overlay, not part of
# `make paper`; after `make paper`, into the same results/ tree:
#   snakemake --profile profiles/local --configfile config/extended.yaml        (make extended)
# The paper run's figure size_law (config/config.yaml) and the widest-window context rows of the
# paper check read these scenes whenever they exist; fig1, fig3 and the checks need none of them.
# It adds the scenes thin_L_long, thick_L_long (L = 1000 d), thin_L_extended (L = 1000, 2000, 3000,
# 5000 d, 10 trajectories each), the fronts scenes and the figure results/figures/fronts_L.*.
#
# Run time: the core-seconds per trajectory of each point are the last column of the size-law table
# in docs/findings.md (generated from the run); the events and cost per event of each store at these
# sizes are the crossover table of docs/benchmarks.md. The 5000 d points take most of the overlay;
# config/extended_2core.yaml is the part a 2-core laptop affords.
# The workflow picks the store per point (`solver: auto`, frontpile.operators.cost_model.choose): the whole
# predicted cost of each job (operator set-up plus expected events times cost per event, for each
# store) decides, and the dense store is refused only where its memory would not fit. Each job's log
# names the store and both predictions; workflow/request_report.py sets the requests against what the
# jobs took (docs/cluster.md).
# A results tree whose trajectories were built from the other store's operator file is run again
# (`solver:` fixed in a scene keeps its points on one store).
scenes:
  thin_L_long:
    description: "Fig. 1d: the longest interface, thin, k_on0 d/V = 0.6 (config/extended.yaml)"
    params: {H: 100, k_on0: 3}
    grid: {L: [10000]}
    trajectories: 100
    batch_size: 5
    u_max: 1.0
  thick_L_long:
    description: "Fig. 3d: the longest interface, thick, k_on0 d/V = 0.6 (config/extended.yaml)"
    params: {H: 1000, k_on0: 3}
    grid: {L: [10000]}
    trajectories: 100
    batch_size: 5
    u_max: 0.5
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
  fronts_L:
    title: "Phase-4 fronts against L, thin, k_on0 d/V = 0.6: threshold and Bell breaking"
    script: fronts_L.py
    scenes: [thin_L_fronts, thin_L_extended, bell_L_fronts, bell_L_extended]
    table: true
