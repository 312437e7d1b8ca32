# The F_S(L) slope against the modelling choices docs/model.md leaves open (an opt-in study, not part of
# `make paper`). Overlaid on config/config.yaml, into the same results/ tree, after `make paper`:
#   snakemake --profile profiles/local --configfile config/sensitivity.yaml     (make sensitivity)
# It adds three scenes at the paper's k_on0 d/V = 0.6 and L = 150-1000 d, and the figure
# results/figures/sensitivity.{png,pdf,csv} that sets their slopes beside the paper run's:
#   - thin_L_dU, thick_L_dU: the two other attachment energies of docs/model.md (dU = relaxed: the energy
#     left in the spring after the body relaxes; dU = total: the system's energy change);
#   - thin_L_window: Phase-4 peaks up to u = 1.4 L instead of u = L (the paper's profiles are at 1.4 L).
# Both statistics are fitted: F_S (the mean Phase-4 peak, docs/model.md's definition, the paper check's)
# and the mean largest Phase-4 peak F_s. 20 trajectories per point; see README for the measured time.
scenes:
  thin_L_dU:
    description: "sensitivity: thin F_S(L) with dU = relaxed and dU = total, k_on0 d/V = 0.6"
    params: {H: 100, k_on0: 3}
    grid: {L: [1500, 3000, 5000, 10000], dU: [relaxed, total]}
    trajectories: 20
    batch_size: 5
    u_max: 1.0
  thin_L_window:
    description: "sensitivity: thin F_S(L) over the Phase-4 peaks up to u = 1.4 L"
    params: {H: 100, k_on0: 3}
    grid: {L: [1500, 3000, 5000, 10000]}
    trajectories: 20
    batch_size: 5
    u_max: 1.4
  thick_L_dU:
    description: "sensitivity: thick F_S(L) with dU = relaxed and dU = total, k_on0 d/V = 0.6"
    params: {H: 1000, k_on0: 3}
    grid: {L: [3000, 5000, 10000], dU: [relaxed, total]}
    trajectories: 20
    batch_size: 5
    u_max: 0.5
figures:
  sensitivity:
    title: "F_S(L) slope against the open modelling choices, k_on0 d/V = 0.6"
    script: slope_sensitivity.py
    scenes: [thin_L, thin_L_dU, thin_L_window, thick_L, thick_L_dU]
    optional_scenes: [thin_L_long, thick_L_long]   # config/extended.yaml's 1000 d points, where the run has them
    table: true
    options:
      series:              # label: pooled scenes (the thin window is u <= L, the thick u <= L/2)
        "paper run, dU = spring": [thin_L, thin_L_long, thick_L, thick_L_long]
        "paper run's window": [thin_L_dU, thick_L_dU]
        "dU = spring, u <= 1.4 L": [thin_L_window]
      paper_slope: [slope_thin, slope_thick]   # the paper checks whose value is the paper's slope
