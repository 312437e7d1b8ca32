# The quick scene set: every figure and every check, coarse grids, few trajectories, small
# interfaces (thick solids at L = 100-150 d so that their operators build in seconds). It runs in
# about 2-3 minutes on 2 idle cores; the numbers it gives are not the paper's (too few L and
# trajectories), so some paper checks fail by design.
# Overlaid on config/config.yaml:  snakemake --profile profiles/local --configfile config/quick.yaml
# Its outputs go to results/quick/, so it never disturbs a full reproduction in results/.
outdir: results/quick

analysis:
  n_resamples: 500

plot:
  dpi: 120

scenes:
  thin_curves:
    grid: {k_on0: [0, 0.3, 3]}
  thin_kon:
    grid: {k_on0: [0, 0.3, 3, 10]}
    trajectories: 6
    batch_size: 6
  thin_L:                 # three sizes inside the window rule: the slope checks and figures have a fit
    grid: {L: [500, 1000, 1500]}
    trajectories: 6
    batch_size: 6
  thin_L_long:            # (config/extended.yaml's scene, here a quick one) also exercises stopping early
    description: "quick: a longer thin interface, stopping early (stop_after_peaks, re-run if too few peaks)"
    params: {H: 100, k_on0: 3}
    grid: {L: [3000]}
    trajectories: 3
    batch_size: 3
    u_max: 1.0
    stop_after_peaks: 20
    min_phase4_peaks: 3
  thin_profiles_L:
    grid: {L: [1500, 3000], k_on0: [3]}
  kymograph:
    params: {L: 1500, H: 100}
    record: {kymograph: 60}
  mesh_refinement:
    grid: {refine: [1, 2], coupling: [node]}
  thick_curves:
    params: {L: 1500, H: 1000}
    grid: {k_on0: [0, 3]}
  thick_kon:
    params: {L: 1500, H: 1000}
    grid: {k_on0: [0.3, 3, 10]}
    trajectories: 4
    batch_size: 4
  thick_L:                # the operators of thick_profiles_L; with thick_L_long three sizes for the slopes
    grid: {L: [1000, 1500]}
    trajectories: 4
    batch_size: 4
  thick_L_long:           # (config/extended.yaml's scene, here a quick one)
    description: "quick: a longer thick interface"
    params: {H: 1000, k_on0: 3}
    grid: {L: [2000]}
    trajectories: 3
    batch_size: 3
    u_max: 0.5
  thick_profiles_L:
    grid: {L: [1000, 1500], k_on0: [3]}
  defects_thin:
    params: {L: 1500, H: 100, k_on0: 0}
    points:
      - {defect_fraction: 0}
      - {defect_fraction: 0.1, defect_seed: 1}
  defects_thick:
    params: {L: 1500, H: 1000, k_on0: 0}
    points:
      - {defect_fraction: 0}
      - {defect_fraction: 0.1, defect_seed: 1}
  velocity:
    grid: {V: [25, 250]}
    trajectories: 4
    batch_size: 4
  bell_E:
    grid: {E: [1, 5], k_on0: [3], k_off0: [1]}
    trajectories: 3
    batch_size: 3
  bell_L:
    grid: {L: [1500, 3000]}
    trajectories: 4
    batch_size: 4
    u_max: 0.6
  bell_profiles:
    grid: {L: [1500]}
  # the claims ledger's scenes, small: every rule that reads them runs, on too little data to decide
  thin_fronts_L:
    grid: {L: [1500, 3000], k_on0: [3]}
    trajectories: 2
    batch_size: 2
  thick_fronts_L:
    grid: {L: [1000, 1500], k_on0: [3]}
    trajectories: 2
    batch_size: 2
  static_long_thin:
    grid: {L: [1500]}
  static_long_thick:
    grid: {L: [1500]}
  thin_profiles_150:
    trajectories: 2
    batch_size: 2
  defects_thin_profiles:
    params: {L: 1500, H: 100, k_on0: 0}
    points:
      - {defect_fraction: 0.1, defect_seed: 1}
  defects_thick_profiles:
    params: {L: 1500, H: 1000, k_on0: 0}
    points:
      - {defect_fraction: 0.1, defect_seed: 1}
  defects_kon_thin:
    params: {L: 1500, H: 100, k_on0: 3}
    points:
      - {defect_fraction: 0}
      - {defect_fraction: 0.1, defect_seed: 1}
    trajectories: 2
    batch_size: 2
  velocity_equiv:
    grid: {V: [30]}
    trajectories: 4
    batch_size: 4
  velocity_profiles:
    grid: {V: [50]}
    trajectories: 2
    batch_size: 2
  bell_profiles_more:
    grid: {L: [1500]}
    trajectories: 2
    batch_size: 2

figures:
  fig2:
    select: {k_on0: [3]}
  fig4:
    select: {k_on0: [3]}
  ed_fig1:
    select: {k_on0: [0, 0.3, 3]}
  ed_fig2:
    select: {k_on0: [0, 3]}
  ed_fig3:
    select: {k_on0: [3]}
