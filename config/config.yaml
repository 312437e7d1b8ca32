# frontpile: the paper's parametric study, one scene per figure (checked by
# workflow/schemas/config.schema.yaml, which also holds every default; the paper's values and the
# check tolerances live only here, under `paper_check`).
#
# Units are the simulator's: nm, pN, s (E in MPa = pN/nm^2). With d = 10 nm and V = 50 nm/s the
# paper's dimensionless re-attachment rate is k_on0 d / V = k_on0 / 5, so
#   k_on0 d/V = 0.01 0.02 0.06 0.2 0.6 1 2   <->   k_on0 = 0.05 0.1 0.3 1 3 5 10 /s
# and L/d = 50 75 100 150 200 300 500 <-> L = 500 750 1000 1500 2000 3000 5000 nm.  "Thin" is H = 10 d = 100 nm,
# "thick" H = 100 d = 1000 nm (the figure captions; the text's H/d = 300 disagrees).
#
# A scene is a grid (Cartesian product of `grid`, plus explicit `points`) over the parameters on
# top of `model` and the scene's `params`; every point runs `trajectories` trajectories in jobs of
# `batch_size` (seeds 0..n-1, so raising the count only adds jobs); `batch_sizes` gives the points
# whose parameters take the listed values another batch size (a point's batches never change).

outdir: results

# The paper's Extended Data Table 1 and the model options (docs/model.md): the default of every point.
# These repeat frontpile.params.PARAMETERS, the source (tests/test_workflow.py fails if they differ).
model:
  L: 1500
  H: 100
  E: 5
  nu: 0.3
  f_b: 10
  k: 0.3
  k_on0: 3
  d: 10
  V: 50
  kBT: 4.14
  plane: stress
  grip: clamped
  coupling: node
  refine: 1
  element: Q4
  breaking: threshold
  dU: spring

engine: exact
solver: auto   # the exact engine's store: auto | dense | banded (a scene may set its own); same results,
               # it picks the operator file and the jobs' memory (docs/simulator.md)

analysis:
  prominence: 0.1        # a stick-slip peak must be followed by a slip of >= 0.1 F0T
  confidence_level: 0.95
  n_resamples: 2000      # bootstrap over trajectories
  bootstrap_seed: 0

scenes:
  # ------------------------------------------------------------------ thin solids, H = 10 d
  thin_curves:
    description: "Fig. 1a-b, ED Fig. 1: F(u), A(u) and profiles, thin, L = 150 d"
    params: {L: 1500, H: 100}
    grid: {k_on0: [0, 0.05, 0.3, 3]}           # k_on0 d/V = 0, 0.01, 0.06, 0.6
    trajectories: 1
    record: {curves: true, curve_points: 1500, profiles_at: [0.1, 1.4]}
  thin_kon:
    description: "Fig. 1c: largest Phase-4 peak F_s against k_on0, thin, L = 150 d"
    params: {L: 1500, H: 100}
    grid: {k_on0: [0, 0.05, 0.1, 0.3, 0.5, 1, 2, 3, 5, 10]}   # d/V 0 ... 2
    trajectories: 100
    batch_size: 100
  thin_L:
    description: "Fig. 1d: shear-off force F_S against L, thin, k_on0 d/V = 0.6 (L = 1000 d: config/extended.yaml)"
    params: {H: 100, k_on0: 3}
    grid: {L: [500, 750, 1000, 1500, 2000, 3000, 5000]}   # every trajectory reaches Phase 4 at 50 d too
    trajectories: 100
    batch_size: 50
    batch_sizes:
      - {L: [500, 750, 1000], batch_size: 100}   # milliseconds a trajectory: one job a point
    u_max: 1.0     # F_S of the whole Phase 4 up to u = L; stopping early measures the transient
  thin_profiles_L:
    description: "Fig. 2: force profiles for L = 150, 300, 500 d at k_on0 d/V = 0.06 and 0.6"
    params: {H: 100}
    grid: {L: [1500, 3000, 5000], k_on0: [0.3, 3]}
    trajectories: 1
    u_max: 1.0
    record: {profiles_at: [0.8, 0.9, 1.0]}
  kymograph:
    description: "ED Fig. 5: evolution of the interface forces, thin, L = 300 d"
    params: {L: 3000, H: 100}
    grid: {k_on0: [0.3, 3]}
    trajectories: 1
    u_max: 1.0
    record: {curves: true, curve_points: 2000, kymograph: 200}
  mesh_refinement:
    description: "peak without re-attachment under interface refinement r = 1, 2, 4 (check only)"
    params: {L: 1500, H: 100, k_on0: 0}
    grid: {refine: [1, 2, 4], coupling: [node, patch]}
    trajectories: 1
    u_max: 0.3
  # ----------------------------------------------------------------- thick solids, H = 100 d
  thick_curves:
    description: "Fig. 3a-b, ED Fig. 2: F(u), A(u) and profiles, thick, L = 300 d"
    params: {L: 3000, H: 1000}
    grid: {k_on0: [0, 0.3, 1, 3]}              # k_on0 d/V = 0, 0.06, 0.2, 0.6
    trajectories: 1
    record: {curves: true, curve_points: 1500, profiles_at: [0.03, 0.2667]}
  thick_kon:
    description: "Fig. 3c: largest Phase-4 peak F_s against k_on0, thick, L = 300 d"
    params: {L: 3000, H: 1000}
    grid: {k_on0: [0, 0.1, 0.3, 1, 3, 5, 10]}
    trajectories: 100
    batch_size: 50
    u_max: 0.5     # Phase 4 starts near u = 0.1 L: ~120 d of sliding, like thin's ~165 d
  thick_L:
    description: "Fig. 3d: shear-off force F_S against L, thick, k_on0 d/V = 0.6 (L = 1000 d: config/extended.yaml)"
    params: {H: 1000, k_on0: 3}
    grid: {L: [1000, 1500, 2000, 3000, 5000]}
    trajectories: 100
    batch_size: 50
    batch_sizes:
      - {L: [1000, 1500, 2000], batch_size: 100}
    u_max: 0.5     # Phase 4 starts near 0.1 L and is stationary after it
  thick_profiles_L:
    description: "Fig. 4, ED Fig. 3: force profiles for L = 300, 500, 1000 d, thick"
    params: {H: 1000}
    grid: {L: [3000, 5000, 10000], k_on0: [0.3, 1, 3]}   # k_on0 d/V = 0.06, 0.2, 0.6
    trajectories: 1
    u_max: 0.2667
    record: {profiles_at: [0.2, 0.2333, 0.2667]}
  # ------------------------------------------------------------------------- defects, velocity
  defects_thin:
    description: "ED Fig. 4a: missing springs without re-attachment, thin, L = 300 d"
    params: {L: 3000, H: 100, k_on0: 0}
    points:
      - {defect_fraction: 0}
      - {defect_fraction: 0.1, defect_seed: 1}
      - {defect_fraction: 0.1, defect_seed: 2}
      - {defect_fraction: 0.1, defect_seed: 3}
    trajectories: 1
    u_max: 0.5
    record: {curves: true, curve_points: 1000}
  defects_thick:
    description: "ED Fig. 4b: missing springs without re-attachment, thick, L = 500 d"
    params: {L: 5000, H: 1000, k_on0: 0}
    points:
      - {defect_fraction: 0}
      - {defect_fraction: 0.1, defect_seed: 1}
      - {defect_fraction: 0.1, defect_seed: 2}
      - {defect_fraction: 0.1, defect_seed: 3}
    trajectories: 1
    u_max: 0.3
    record: {curves: true, curve_points: 1000}
  velocity:
    description: "Fig. 5a: sliding velocity, thin, L = 150 d, k_on0 = 3 /s"
    params: {L: 1500, H: 100, k_on0: 3}
    grid: {V: [10, 25, 50, 100, 250]}        # k_on0 d/V = 3, 1.2, 0.6, 0.3, 0.12
    trajectories: 100
    batch_size: 50        # ~0.1 s a trajectory: a job's start-up (~2 s) stays the smaller part
    record: {curves: true, curve_points: 600}
  # ----------------------------------------------------------------- Bell (random) breaking
  bell_E:
    description: "Fig. 5b: Bell breaking, soft vs stiff solids, thin, L = 150 d"
    params: {L: 1500, H: 100, breaking: bell}
    grid: {E: [1, 5, 25], k_on0: [0.3, 3], k_off0: [0.1, 1]}
    trajectories: 100
    batch_size: 50        # as velocity (a job's start-up was most of the cost of 10)
    record: {curves: true, curve_points: 600}
  bell_L:
    description: "Fig. 5c: Bell breaking, F_S against L, k_on0 = 3 /s, k_off0 = 1 /s (thin_L's sizes)"
    params: {H: 100, breaking: bell, k_on0: 3, k_off0: 1}
    grid: {L: [500, 750, 1000, 1500, 2000, 3000, 5000]}
    trajectories: 100
    batch_size: 5
    batch_sizes:
      - {L: [500, 750, 1000], batch_size: 100}   # up to ~0.04 s a trajectory
      - {L: [2000], batch_size: 25}              # ~0.3 s a trajectory
    u_max: 1.0
  bell_profiles:
    description: "Fig. 5d: Bell breaking, force profiles, L = 500 d"
    params: {H: 100, breaking: bell, k_on0: 3, k_off0: 1}
    grid: {L: [5000]}
    trajectories: 1
    u_max: 1.0
    record: {profiles_at: [0.6, 0.8, 1.0]}
  # The claims ledger's scenes (config/claims.yaml): data its rules read that the figures' scenes lack,
  # the cheapest by the cost model (frontpile.operators.cost_model: predicted trajectory seconds in the
  # comments' order of magnitude, every geometry one the scenes above build already).
  thin_fronts_L:
    description: "claims: Fig. 2's profiles over 20 trajectories (intervals of the fronts rows)"
    params: {H: 100}
    grid: {L: [1500, 3000, 5000], k_on0: [0.3, 3]}
    trajectories: 20
    batch_size: 20
    u_max: 1.0
    record: {profiles_at: [0.8, 0.9, 1.0]}
  thick_fronts_L:
    description: "claims: Fig. 4's and ED Fig. 3's profiles over 10 trajectories"
    params: {H: 1000}
    grid: {L: [3000, 5000, 10000], k_on0: [0.3, 1, 3]}
    trajectories: 10
    batch_size: 10
    u_max: 0.2667
    record: {profiles_at: [0.2, 0.2333, 0.2667]}
  static_long_thin:
    description: "claims: the single static front without re-attachment, thin, on an interface long enough for it"
    params: {H: 100, k_on0: 0}
    grid: {L: [5000]}
    u_max: 0.3
    record: {profiles_at: [0.05, 0.1, 0.15, 0.2]}
  static_long_thick:
    description: "claims: the single static front without re-attachment, thick, on an interface long enough for it"
    params: {H: 1000, k_on0: 0}
    grid: {L: [10000]}
    u_max: 0.1
    record: {profiles_at: [0.005, 0.01, 0.02, 0.03, 0.05]}
  thin_profiles_150:
    description: "claims: ED Fig. 1b's Phase-4 profiles over 20 trajectories, thin, L = 150 d, k_on0 d/V = 0.6"
    params: {L: 1500, H: 100}
    grid: {k_on0: [3]}
    trajectories: 20
    batch_size: 20
    record: {profiles_at: [1.0, 1.2, 1.4]}
  defects_thin_profiles:
    description: "claims: ED Fig. 4a's defect samples with Phase-2 profiles, no re-attachment"
    params: {L: 3000, H: 100, k_on0: 0}
    points:
      - {defect_fraction: 0.1, defect_seed: 1}
      - {defect_fraction: 0.1, defect_seed: 2}
      - {defect_fraction: 0.1, defect_seed: 3}
    u_max: 0.5
    record: {profiles_at: [0.05, 0.1, 0.15, 0.2]}
  defects_thick_profiles:
    description: "claims: ED Fig. 4b's defect samples with Phase-2 profiles, no re-attachment"
    params: {L: 5000, H: 1000, k_on0: 0}
    points:
      - {defect_fraction: 0.1, defect_seed: 1}
      - {defect_fraction: 0.1, defect_seed: 2}
      - {defect_fraction: 0.1, defect_seed: 3}
    u_max: 0.3
    record: {profiles_at: [0.01, 0.02, 0.03, 0.05]}
  defects_kon_thin:
    description: "claims: defects with re-attachment (k_on0 d/V = 0.6), thin, L = 300 d, defects_thin's samples"
    params: {L: 3000, H: 100, k_on0: 3}
    points:
      - {defect_fraction: 0}
      - {defect_fraction: 0.1, defect_seed: 1}
      - {defect_fraction: 0.1, defect_seed: 2}
      - {defect_fraction: 0.1, defect_seed: 3}
    trajectories: 20
    batch_size: 20
    u_max: 1.0
    record: {profiles_at: [0.8, 0.9, 1.0]}
  velocity_equiv:
    description: "claims: velocities whose k_on0 d / V equals a thin_kon point's (V = 15, 30, 150, 300 nm/s)"
    params: {L: 1500, H: 100, k_on0: 3}
    grid: {V: [15, 30, 150, 300]}
    trajectories: 100
    batch_size: 50
  velocity_profiles:
    description: "claims: Fig. 5a's velocities with Phase-4 profiles"
    params: {L: 1500, H: 100, k_on0: 3}
    grid: {V: [10, 50, 250]}
    trajectories: 20
    batch_size: 20
    record: {profiles_at: [1.0, 1.2, 1.4]}
  bell_profiles_more:
    description: "claims: Fig. 5d's Bell profiles over 10 trajectories, L = 500 d"
    params: {H: 100, breaking: bell, k_on0: 3, k_off0: 1}
    grid: {L: [5000]}
    trajectories: 10
    batch_size: 5
    u_max: 1.0
    record: {profiles_at: [0.6, 0.8, 1.0]}

# The figure registry: one rule per entry (workflow/rules/figures.smk), drawn by
# workflow/scripts/figures/<script> from the named scenes, captioned by workflow/report/<name>.rst.
figures:
  fig1:
    title: "Fig. 1: thin solids (H = 10 d)"
    script: friction_panels.py
    scenes: [thin_curves, thin_kon, thin_L]
    options: {paper_slope: [slope_thin]}   # panel d's line: the check's window rule
  fig2:
    title: "Fig. 2: effect of L, thin solids"
    script: profiles_L.py
    scenes: [thin_profiles_L]
    select: {k_on0: [0.3, 3]}
  fig3:
    title: "Fig. 3: thick solids (H = 100 d)"
    script: friction_panels.py
    scenes: [thick_curves, thick_kon, thick_L]
    options: {paper_slope: [slope_thick]}
  fig4:
    title: "Fig. 4: effect of L, thick solids"
    script: profiles_L.py
    scenes: [thick_profiles_L]
    select: {k_on0: [1, 3]}
  fig5:
    title: "Fig. 5: sliding velocity and Bell breaking"
    script: fig5.py
    scenes: [velocity, bell_E, bell_L, bell_profiles]
  ed_fig1:
    title: "Extended Data Fig. 1: force profiles at u/L = 1.4, thin"
    script: ed_profiles.py
    scenes: [thin_curves]
    select: {k_on0: [0, 0.3, 3]}
  ed_fig2:
    title: "Extended Data Fig. 2: force profiles at u/L = 0.2667, thick"
    script: ed_profiles.py
    scenes: [thick_curves]
    select: {k_on0: [0, 0.3, 3]}
  ed_fig3:
    title: "Extended Data Fig. 3: effect of L at k_on0 d/V = 0.06, thick"
    script: profiles_L.py
    scenes: [thick_profiles_L]
    select: {k_on0: [0.3]}
  ed_fig4:
    title: "Extended Data Fig. 4: adhesive defects without re-attachment"
    script: ed_fig4.py
    scenes: [defects_thin, defects_thick]
  ed_fig5:
    title: "Extended Data Fig. 5: evolution of the interface forces (L = 300 d)"
    script: ed_fig5.py
    scenes: [kymograph]
  ed_table1:
    title: "Extended Data Table 1: default parameters"
    script: ed_table1.py
    scenes: [thin_curves]
  # The size law over the whole range the run holds (config/extended.yaml adds L = 1000-5000 d) and
  # the slope by fit window: frontpile.analysis.size_effect, the window rule of paper_check below.
  size_law:
    title: "F_S(L) over the whole range, thin, k_on0 d/V = 0.6: threshold and Bell breaking"
    script: size_law.py
    scenes: [thin_L, bell_L]
    optional_scenes: [thin_L_long, thin_L_extended, bell_L_extended]
    table: true
    options:
      series:
        threshold: [thin_L, thin_L_long, thin_L_extended]
        Bell: [bell_L, bell_L_extended]
      paper_slope: [slope_thin]   # its value and window rule are drawn over the threshold series
  slope_window:
    title: "Slope of F_S / F_0T against L / d by fit window: thin and thick"
    script: slope_window.py
    scenes: [thin_L, thick_L]
    optional_scenes: [thin_L_long, thick_L_long]
    table: true
    options:
      paper_slope: [slope_thin, slope_thick]   # one panel each, the check's scenes, its value marked

plot:
  context: paper
  style: ticks
  palette: viridis
  font_scale: 1.0
  dpi: 200
  panel_width: 3.2
  panel_height: 2.5
  band: 50               # percentile band (%) around mean curves

# docs/model.md "Numbers the paper states": the one place of every paper value (`paper`, in the unit of
# the check's `quantity`, or the paper's words for a trend), its tolerance and the scenes each check
# reads. `kind` names the rule in src/frontpile/checks/rules.py (default: the entry's name); `paper_from`
# reuses another entry's value. Figures (config/sensitivity.yaml) and captions read them from here.
# A check whose scenes this config lacks, or has too few points for, is skipped (listed, with why).
paper_check:
  # The context table (results/paper_context.csv|md): the window rule's slopes, which the figures draw,
  # and the rows that read them another way. The paper's statements themselves, each with a rule that
  # can fail, are the claims ledger (config/claims.yaml -> results/paper_check.csv|md): the checks that
  # stood here before (the inputs' Kendall force, the peak without re-attachment, mesh refinement,
  # F_s over Kendall, saturation, 1 / slope as the front size, velocity, defects, fronts against L) are
  # entries there, with rules that a contrary run fails.
  # The window rule (docs/model.md): the slope of F_S / F_0T against L / d is fitted over the
  # scene's sizes from `window_d[0]` to `window_d[1]` (L / d, inclusive): from the smallest size run
  # up to the largest L the paper names for that strip (thin 300 d: Fig. 3a-c, ED Figs. 4a and 5;
  # thick 500 d: ED Fig. 4b). Each slope's note gives the slope over the other windows too.
  slope_thin: {kind: slope, scenes: [thin_L], optional_scenes: [thin_L_long], window_d: [50, 300],
               paper: 0.0073, tolerance: 0.3}
  slope_thick: {kind: slope, scenes: [thick_L], optional_scenes: [thick_L_long], window_d: [100, 500],
                paper: 0.0037, tolerance: 0.3}
  # Context rows (holds = "context", not stated numbers): the slope of the mean largest Phase-4 peak
  # F_s against L, the paper's slope under that other reading of "the average of the peak forces";
  context_slope_F_s_thin: {kind: slope_largest_peak, slope_from: slope_thin, paper_from: slope_thin,
                           tolerance: 0.3}
  context_slope_F_s_thick: {kind: slope_largest_peak, slope_from: slope_thick, paper_from: slope_thick,
                            tolerance: 0.3}
  # the widest window the run holds from the paper's default size up (150-1000 d when the 1000 d
  # points of config/extended.yaml exist), and the local slope between neighbouring sizes;
  context_slope_wide_thin: {kind: slope, scenes: [thin_L], optional_scenes: [thin_L_long], window_d: [150, null],
                            paper_from: slope_thin, tolerance: 0.3, context: true}
  context_slope_wide_thick: {kind: slope, scenes: [thick_L], optional_scenes: [thick_L_long],
                             window_d: [150, null], paper_from: slope_thick, tolerance: 0.3, context: true}
  context_slope_local_thin: {kind: slope_local, slope_from: slope_thin, window_d: [null, null],
                             paper_from: slope_thin, tolerance: 0.3}
  context_slope_local_thick: {kind: slope_local, slope_from: slope_thick, window_d: [null, null],
                              paper_from: slope_thick, tolerance: 0.3}
  # and the single static front without re-attachment (Extended Data Figs. 1 and 2), measured.
  # (the paper's front sizes, 1 / its slopes, in d)
  context_front_static_thin: {kind: front_size_static, scenes: [thin_curves], paper: 137.0, tolerance: 0.5}
  context_front_static_thick: {kind: front_size_static, scenes: [thick_curves], paper: 270.0, tolerance: 0.5}

# Speed against error (`snakemake --profile profiles/local bench`; never part of `all`):
# workflow/rules/bench.smk, measuring code in benchmarks/. Every part is one job on one core;
# within a part the compared schemes run interleaved. Points are on top of `model` above.
bench:
  outdir: results/bench
  job_threads: 1         # cores each part reserves (it uses one); 2 (this machine's cores) runs the
                         # parts one at a time, so that no part measures while another runs
  accuracy:              # F_0 (k_on0 = 0) against mesh resolution; cost = operator build + trajectory
    strips:
      thin: {L: 1500, H: 100}              # Fig. 1 (the paper's 140 pN)
    u_max: 0.4           # x L: the peak comes at u ~ 0.1 L
    default: {strip: thin, coupling: node, element: Q4, refine: 1, grading: 1}
    reference: {coupling: patch, element: Q9, grading: 1}   # Richardson on its 3 finest r
    families:
      - {coupling: node, element: Q4, refine: [1, 2, 4, 8]}
      - {coupling: node, element: Q9, refine: [1, 2, 4]}
      - {coupling: patch, element: Q4, refine: [1, 2, 4, 8, 16]}
      - {coupling: patch, element: Q8, refine: [1, 2, 4]}
      - {coupling: patch, element: Q9, refine: [1, 2, 4]}
      - {coupling: patch, element: Q4, grading: 1.5, refine: [2, 4, 8]}    # fewer rows through H
      - {coupling: patch, element: Q9, grading: 1.5, refine: [2, 4]}
  dt_study:              # stepped (each dt) and other meshes against exact, in distribution
    params: {L: 1500, H: 100, k_on0: 3}   # Fig. 1's thin strip, k_on0 d/V = 0.6
    u_max: 1.4
    reference_seeds: 1000                 # exact engine, paper-faithful mesh
    dt: [0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002]
    seeds: 300                            # per dt
    fit_dt_max: 0.05                      # the linear bias fit uses dt <= this
    meshes:                               # exact engine on other meshes (mesh_seeds each)
      - {coupling: patch, element: Q4, refine: 1}
      - {coupling: patch, element: Q9, refine: 1}
      - {coupling: patch, element: Q4, refine: 2}
    mesh_seeds: 100
    noise_trajectories: 100               # the paper's trajectories per point
  engines:               # the three engines side by side on one point
    params: {L: 1500, H: 100, k_on0: 3}
    u_max: 1.4
    dt: 0.02
    seeds: 20
    naive_seeds: 4                        # ~50 s each
  scaling:               # cost against L and H (exact engine, operator from scratch)
    L_d: [100, 200, 500, 1000, 2000]
    H_d: [10, 100]
    params: {k_on0: 3}
    stop_after_peaks: 3
    u_max_d: 300                          # ... or after 300 d of sliding (capped at 1.4 L)
    trajectories: 2
    large_N: 700                          # above this many springs:
    large_trajectories: 1
