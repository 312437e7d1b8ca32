$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Configuration of frontpile's paper workflow (config/config.yaml, optionally overlaid by
  config/quick.yaml). Every key is checked here before any job runs; defaults live here too.
  Model parameters use the simulator's names and units (nm, pN, s; E in MPa = pN/nm^2); the list
  must stay equal to frontpile.params.PARAMETERS (tests/test_workflow.py checks it).
type: object
additionalProperties: false
required: [scenes, figures]

$defs:
  # ---------------------------------------------------------------- one value per model parameter
  L: {type: number, exclusiveMinimum: 0, description: "strip length (interface size), nm"}
  H: {type: number, exclusiveMinimum: 0, description: "strip height, nm"}
  d: {type: number, exclusiveMinimum: 0, description: "spring spacing, nm"}
  E: {type: number, exclusiveMinimum: 0, description: "Young's modulus, MPa"}
  nu: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5, description: "Poisson's ratio"}
  k: {type: number, exclusiveMinimum: 0, description: "spring stiffness, pN/nm"}
  f_b: {type: number, exclusiveMinimum: 0, description: "breaking force / Bell force scale, pN"}
  k_on0: {type: number, minimum: 0, description: "re-attachment rate at zero energy, 1/s"}
  k_off0: {type: number, minimum: 0, description: "Bell breaking rate at zero force, 1/s"}
  V: {type: number, exclusiveMinimum: 0, description: "sliding velocity, nm/s"}
  kBT: {type: number, exclusiveMinimum: 0, description: "thermal energy, pN nm"}
  plane: {enum: [stress, strain]}
  grip: {enum: [clamped, roller]}
  coupling: {enum: [node, patch]}
  refine: {type: integer, minimum: 1}
  element: {enum: [Q4, Q8, Q9]}
  grading: {type: number, minimum: 1, maximum: 2}
  breaking: {enum: [threshold, bell]}
  dU: {enum: [spring, relaxed, total]}
  defects: {type: string, description: "missing springs, comma-separated indices"}
  defect_fraction: {type: number, minimum: 0, exclusiveMaximum: 1}
  defect_seed: {type: integer, minimum: 0}
  rate_cutoff: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}

  # a set of fixed parameter values (no defaults: unset ones come from `model`)
  param_values:
    type: object
    additionalProperties: false
    properties:
      L: {$ref: "#/$defs/L"}
      H: {$ref: "#/$defs/H"}
      d: {$ref: "#/$defs/d"}
      E: {$ref: "#/$defs/E"}
      nu: {$ref: "#/$defs/nu"}
      k: {$ref: "#/$defs/k"}
      f_b: {$ref: "#/$defs/f_b"}
      k_on0: {$ref: "#/$defs/k_on0"}
      k_off0: {$ref: "#/$defs/k_off0"}
      V: {$ref: "#/$defs/V"}
      kBT: {$ref: "#/$defs/kBT"}
      plane: {$ref: "#/$defs/plane"}
      grip: {$ref: "#/$defs/grip"}
      coupling: {$ref: "#/$defs/coupling"}
      refine: {$ref: "#/$defs/refine"}
      element: {$ref: "#/$defs/element"}
      grading: {$ref: "#/$defs/grading"}
      breaking: {$ref: "#/$defs/breaking"}
      dU: {$ref: "#/$defs/dU"}
      defects: {$ref: "#/$defs/defects"}
      defect_fraction: {$ref: "#/$defs/defect_fraction"}
      defect_seed: {$ref: "#/$defs/defect_seed"}
      rate_cutoff: {$ref: "#/$defs/rate_cutoff"}

  # a grid: per parameter a non-empty list of values; the scene's points are the product
  grid_values:
    type: object
    additionalProperties: false
    properties:
      L: {type: array, minItems: 1, items: {$ref: "#/$defs/L"}}
      H: {type: array, minItems: 1, items: {$ref: "#/$defs/H"}}
      d: {type: array, minItems: 1, items: {$ref: "#/$defs/d"}}
      E: {type: array, minItems: 1, items: {$ref: "#/$defs/E"}}
      nu: {type: array, minItems: 1, items: {$ref: "#/$defs/nu"}}
      k: {type: array, minItems: 1, items: {$ref: "#/$defs/k"}}
      f_b: {type: array, minItems: 1, items: {$ref: "#/$defs/f_b"}}
      k_on0: {type: array, minItems: 1, items: {$ref: "#/$defs/k_on0"}}
      k_off0: {type: array, minItems: 1, items: {$ref: "#/$defs/k_off0"}}
      V: {type: array, minItems: 1, items: {$ref: "#/$defs/V"}}
      kBT: {type: array, minItems: 1, items: {$ref: "#/$defs/kBT"}}
      plane: {type: array, minItems: 1, items: {$ref: "#/$defs/plane"}}
      grip: {type: array, minItems: 1, items: {$ref: "#/$defs/grip"}}
      coupling: {type: array, minItems: 1, items: {$ref: "#/$defs/coupling"}}
      refine: {type: array, minItems: 1, items: {$ref: "#/$defs/refine"}}
      element: {type: array, minItems: 1, items: {$ref: "#/$defs/element"}}
      grading: {type: array, minItems: 1, items: {$ref: "#/$defs/grading"}}
      breaking: {type: array, minItems: 1, items: {$ref: "#/$defs/breaking"}}
      dU: {type: array, minItems: 1, items: {$ref: "#/$defs/dU"}}
      defects: {type: array, minItems: 1, items: {$ref: "#/$defs/defects"}}
      defect_fraction: {type: array, minItems: 1, items: {$ref: "#/$defs/defect_fraction"}}
      defect_seed: {type: array, minItems: 1, items: {$ref: "#/$defs/defect_seed"}}
      rate_cutoff: {type: array, minItems: 1, items: {$ref: "#/$defs/rate_cutoff"}}

  scene:
    type: object
    additionalProperties: false
    anyOf:
      - {required: [grid]}
      - {required: [points]}
    properties:
      description: {type: string, default: ""}
      params:
        $ref: "#/$defs/param_values"
        default: {}
        description: fixed parameters of every point of the scene (on top of `model`)
      grid:
        $ref: "#/$defs/grid_values"
        minProperties: 1
        description: swept parameters; points are the Cartesian product of the lists
      points:
        type: array
        minItems: 1
        items: {$ref: "#/$defs/param_values"}
        description: explicit points (each on top of `params`), added to the grid's
      trajectories:
        type: integer
        minimum: 1
        default: 1
        description: >
          trajectories per point (seeds 0..n-1). Deterministic points (k_on0 = 0 with threshold
          breaking) always run exactly one.
      batch_size:
        type: integer
        minimum: 1
        default: 25
        description: trajectories per job; batch j holds seeds j*batch_size ... (fixed, so raising
          `trajectories` only adds batches)
      batch_sizes:
        type: array
        default: []
        description: >-
          other batch sizes for some points: each entry lists parameter values ({L: [500, 750]}) and
          the batch_size of the points that take them (the first entry that matches wins; an overlay
          that changes the grid may leave an entry matching nothing)
        items:
          type: object
          required: [batch_size]
          minProperties: 2
          properties:
            batch_size: {type: integer, minimum: 1}
          additionalProperties:
            type: array
            minItems: 1
            items: {type: [number, string]}
      u_max:
        type: number
        exclusiveMinimum: 0
        default: 1.4
        description: grip displacement at which a trajectory ends, in units of L
      solver:
        type: string
        description: >
          the exact engine's store for this scene's points (auto, dense or banded; default: the
          top-level `solver`). Checked by the plan (frontpile.plan), which names the scene.
      stop_after_peaks:
        type: [integer, "null"]
        minimum: 1
        default: null
        description: >
          end a trajectory early once the simulator's online rule has seen this many Phase-4
          slips (it counts every slip step of an avalanche, so it is an upper bound on the
          peaks find_peaks_F counts); null runs to u_max
      min_phase4_peaks:
        type: integer
        minimum: 0
        default: 0
        description: >
          with stop_after_peaks: a trajectory that ends with fewer Phase-4 peaks (find_peaks_F)
          than this is re-run with twice the stop count (same seed, same trajectory, longer),
          up to u_max
      record:
        type: object
        additionalProperties: false
        default: {}
        properties:
          curves:
            type: boolean
            default: false
            description: store F(u), A(u) downsampled to `curve_points` samples per trajectory
          curve_points: {type: integer, minimum: 10, default: 400}
          profiles_at:
            type: array
            items: {type: number, minimum: 0}
            default: []
            description: u/L values at which the interface force profile is stored
          kymograph:
            type: integer
            minimum: 0
            default: 0
            description: number of profiles on a uniform u grid over [0, u_max] (0 = none)

  # ---------------------------------------------------------------- the speed-against-error bench
  mesh_choice:
    type: object
    additionalProperties: false
    properties:
      coupling: {$ref: "#/$defs/coupling"}
      element: {$ref: "#/$defs/element"}
      refine: {$ref: "#/$defs/refine"}
      grading: {$ref: "#/$defs/grading"}
  seeds: {type: integer, minimum: 2}
  dt_list:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: number, exclusiveMinimum: 0}

  check:
    type: object
    additionalProperties: false
    required: [tolerance]
    oneOf:
      - required: [paper]
      - required: [paper_from]
    anyOf:
      - required: [scenes]
      - required: [slope_from]
    properties:
      kind:
        type: string
        description: the rule (a function registered in src/frontpile/checks/rules.py); default the entry's name
      scenes:
        type: array
        minItems: 1
        items: {type: string}
        description: scenes the check reads (a check whose scenes the config lacks is skipped)
      optional_scenes:
        type: array
        default: []
        items: {type: string}
        description: >-
          scenes the check also reads whenever the config has them (an overlay's); absent ones are
          no error and no reason to skip
      slope_from:
        type: string
        description: >-
          a slope check whose scenes, optional_scenes and window_d this one takes where it does not
          set its own (front sizes, the F_s reading of the slope)
      window_d:
        type: array
        minItems: 2
        maxItems: 2
        items: {type: [number, "null"]}
        description: >-
          the fit window of a slope, [first, last] L / d inclusive; null = the scene's smallest /
          largest size (slope rules; the window rule of docs/model.md)
      context:
        type: boolean
        default: false
        description: a context row (holds = context), not a number the paper states
      paper:
        type: [number, string]
        description: the paper's value (in the unit of the check's quantity) or its words for a trend
      paper_from:
        type: string
        description: another check whose `paper` value this one uses
      kon_dv:
        type: number
        exclusiveMinimum: 0
        description: the k_on0 d/V of the point the check reads (exceeds_kendall)
      tolerance:
        type: number
        minimum: 0
        description: relative tolerance (or margin) of the check; its meaning is in the CSV's rule column

  figure:
    type: object
    additionalProperties: false
    required: [script, scenes, title]
    properties:
      script:
        type: string
        pattern: "^[A-Za-z0-9_]+\\.py$"
        description: plotting script in workflow/scripts/figures/
      scenes:
        type: array
        minItems: 1
        items: {type: string}
        description: scenes whose data the figure draws (each must exist under `scenes`)
      optional_scenes:
        type: array
        default: []
        items: {type: string}
        description: >-
          scenes the figure also draws whenever the config has them (an overlay's, e.g.
          config/extended.yaml); each must be a scene of some file in config/ (tests/test_workflow.py)
      title: {type: string}
      select:
        type: object
        default: {}
        description: "draw only the points whose parameters take these values, e.g. {k_on0: [1, 3]}"
        additionalProperties:
          type: array
          minItems: 1
          items: {type: [number, string]}
      caption:
        type: string
        description: caption file in workflow/report/ (default <figure name>.rst)
      table:
        type: boolean
        default: false
        description: the script also writes the numbers it draws as <outdir>/figures/<figure name>.csv
      options:
        type: object
        default: {}
        description: settings of the figure's own script (see the script's docstring)

properties:
  outdir:
    type: string
    default: results
    description: every output of the workflow goes below this directory
  model:
    type: object
    additionalProperties: false
    default: {}
    description: defaults of every point (the paper's Extended Data Table 1 plus the model options)
    properties:
      L: {$ref: "#/$defs/L", default: 1500}
      H: {$ref: "#/$defs/H", default: 100}
      d: {$ref: "#/$defs/d", default: 10}
      E: {$ref: "#/$defs/E", default: 5}
      nu: {$ref: "#/$defs/nu", default: 0.3}
      k: {$ref: "#/$defs/k", default: 0.3}
      f_b: {$ref: "#/$defs/f_b", default: 10}
      k_on0: {$ref: "#/$defs/k_on0", default: 3}
      k_off0: {$ref: "#/$defs/k_off0", default: 1}
      V: {$ref: "#/$defs/V", default: 50}
      kBT: {$ref: "#/$defs/kBT", default: 4.14}
      plane: {$ref: "#/$defs/plane", default: stress}
      grip: {$ref: "#/$defs/grip", default: clamped}
      coupling: {$ref: "#/$defs/coupling", default: node}
      refine: {$ref: "#/$defs/refine", default: 1}
      element: {$ref: "#/$defs/element", default: Q4}
      grading: {$ref: "#/$defs/grading", default: 1}
      breaking: {$ref: "#/$defs/breaking", default: threshold}
      dU: {$ref: "#/$defs/dU", default: spring}
      defects: {$ref: "#/$defs/defects", default: ""}
      defect_fraction: {$ref: "#/$defs/defect_fraction", default: 0}
      defect_seed: {$ref: "#/$defs/defect_seed", default: 0}
      rate_cutoff: {$ref: "#/$defs/rate_cutoff", default: 1.0e-9}
  engine:
    enum: [exact, stepped]
    default: exact
    description: simulator engine of every trajectory (exact = event-driven, no time step)
  solver:
    type: string
    default: auto
    description: >
      the exact engine's store of K_A^-1 (frontpile.operators.cost_model): auto (cost model, per point), dense
      (condensed interface inverse) or banded (band factor of the whole strip, memory linear in L).
      Same trajectories, seeds, point ids and columns; it chooses the operator file and the jobs'
      memory. A scene's `solver` overrides it. Checked by the plan: one line naming the key.
  analysis:
    type: object
    additionalProperties: false
    default: {}
    properties:
      prominence:
        type: number
        exclusiveMinimum: 0
        default: 0.1
        description: minimal slip of a stick-slip peak, in units of Kendall's F0T
      confidence_level: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.95}
      n_resamples: {type: integer, minimum: 10, default: 2000, description: bootstrap resamples}
      bootstrap_seed: {type: integer, minimum: 0, default: 0}
  scenes:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
    additionalProperties: {$ref: "#/$defs/scene"}
  figures:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
    additionalProperties: {$ref: "#/$defs/figure"}
  plot:
    type: object
    additionalProperties: false
    default: {}
    description: style of every figure (changing it reruns only the figure rules)
    properties:
      context: {enum: [paper, notebook, talk, poster], default: paper}
      style: {enum: [white, whitegrid, ticks, darkgrid, dark], default: ticks}
      palette: {type: string, default: viridis}
      font_scale: {type: number, exclusiveMinimum: 0, default: 1.0}
      dpi: {type: integer, minimum: 50, default: 200}
      panel_width: {type: number, exclusiveMinimum: 0, default: 3.2, description: inches}
      panel_height: {type: number, exclusiveMinimum: 0, default: 2.5, description: inches}
      band: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 100, default: 95,
             description: "width (%) of the percentile bands drawn around mean curves"}
  claims:
    type: string
    default: config/claims.yaml
    description: >-
      The claims registry (the paper's statements, each with its rule and threshold; not the config
      users edit): results/paper_check.csv|md report every entry with its verdict on this run.
  paper_check:
    type: object
    default: {}
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
    additionalProperties: {$ref: "#/$defs/check"}
    description: >-
      docs/model.md's "Numbers the paper states": per check its rule (kind), the scenes it reads, the
      paper's value and the tolerance (the values live in config/config.yaml, nowhere else)
  limits:
    type: object
    additionalProperties: false
    default: {}
    description: >
      what one point may cost (frontpile.budget): a point whose predicted memory per job or compute
      exceeds these stops the run while it is parsed, before any job, in one line naming it
    properties:
      job_mem_mb:
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
        description: >
          memory one job may have, MB (the cost model's prediction of the operator build and of a
          batch is compared with it); null = the memory of the machine the workflow is parsed on
          (FRONTPILE_MEM_BYTES overrides it). On a cluster set your nodes' memory per job.
      point_core_hours:
        type: number
        exclusiveMinimum: 0
        default: 20
        description: >
          predicted core-hours of one point (every trajectory and job of it, its operator built once)
          above which it is refused; 20 is ten times the largest point of config/extended.yaml
  debug:
    type: object
    additionalProperties: false
    default: {}
    description: test hooks; leave unset for real runs
    properties:
      fail_once:
        type: [string, "null"]
        minLength: 1
        default: null
        description: >
          fnmatch pattern over "<scene>/<point>/<trajs>" of the simulate jobs (e.g.
          "thin_kon/k_on0~3/0-5"): the matching job(s) fail on their first attempt, so that a
          retry (--retries >= 1) completes them. Used by tests/slurm/test_slurm.py; null = off.
  bench:
    type: object
    additionalProperties: false
    default: {}
    description: >
      the speed-against-error benchmark (target `bench`, workflow/rules/bench.smk); its points are
      on top of `model`
    properties:
      outdir: {type: string, default: results/bench, description: every bench output goes below this directory}
      job_threads:
        type: integer
        minimum: 1
        default: 1
        description: >
          cores each part reserves (it uses one); the machine's core count runs the parts one at a
          time, so no part measures while another runs
      accuracy:
        type: object
        additionalProperties: false
        default: {}
        properties:
          strips:
            type: object
            minProperties: 1
            propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
            additionalProperties:
              type: object
              additionalProperties: false
              required: [L, H]
              properties:
                L: {$ref: "#/$defs/L"}
                H: {$ref: "#/$defs/H"}
            default: {thin: {L: 1500, H: 100}}
          u_max: {type: number, exclusiveMinimum: 0, default: 0.4, description: "trajectory length, x L (past the peak)"}
          default:
            type: object
            additionalProperties: false
            required: [strip, coupling, element, refine]
            properties:
              strip: {type: string}
              coupling: {$ref: "#/$defs/coupling"}
              element: {$ref: "#/$defs/element"}
              refine: {$ref: "#/$defs/refine"}
              grading: {$ref: "#/$defs/grading", default: 1}
            default: {strip: thin, coupling: node, element: Q4, refine: 1, grading: 1}
            description: the paper-faithful mesh, marked in the figures
          reference:
            type: object
            additionalProperties: false
            required: [coupling, element]
            properties:
              coupling: {$ref: "#/$defs/coupling"}
              element: {$ref: "#/$defs/element"}
              grading: {$ref: "#/$defs/grading", default: 1}
            default: {coupling: patch, element: Q9, grading: 1}
            description: >
              the family whose three finest refinements (ratio 2) are Richardson-extrapolated to
              F_ref; it must be one of `families`
          families:
            type: array
            minItems: 1
            items:
              type: object
              additionalProperties: false
              required: [coupling, element, refine]
              properties:
                coupling: {$ref: "#/$defs/coupling"}
                element: {$ref: "#/$defs/element"}
                grading: {$ref: "#/$defs/grading", default: 1}
                refine:
                  type: array
                  minItems: 1
                  uniqueItems: true
                  items: {$ref: "#/$defs/refine"}
                strips: {type: array, minItems: 1, items: {type: string}, description: "default: every strip"}
            default:
              - {coupling: node, element: Q4, refine: [1, 2, 4]}
              - {coupling: patch, element: Q9, refine: [1, 2, 4]}
      dt_study:
        type: object
        additionalProperties: false
        default: {}
        properties:
          params: {$ref: "#/$defs/param_values", default: {L: 1500, H: 100, k_on0: 3}}
          u_max: {type: number, exclusiveMinimum: 0, default: 1.4, description: "x L"}
          reference_seeds: {$ref: "#/$defs/seeds", default: 1000, description: exact engine, trajectories 0..n-1}
          dt: {$ref: "#/$defs/dt_list", default: [0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002]}
          seeds: {$ref: "#/$defs/seeds", default: 300, description: stepped trajectories per dt}
          fit_dt_max: {type: number, exclusiveMinimum: 0, default: 0.05, description: "the linear bias fit uses dt <= this (s)"}
          meshes:
            type: array
            items: {$ref: "#/$defs/mesh_choice"}
            default: []
            description: other meshes run with the exact engine and compared in distribution
          mesh_seeds: {$ref: "#/$defs/seeds", default: 100}
          noise_trajectories: {type: integer, minimum: 2, default: 100, description: "the noise level drawn: s.e. of a mean of this many trajectories"}
      engines:
        type: object
        additionalProperties: false
        default: {}
        properties:
          params: {$ref: "#/$defs/param_values", default: {L: 1500, H: 100, k_on0: 3}}
          u_max: {type: number, exclusiveMinimum: 0, default: 1.4, description: "x L"}
          dt: {type: number, exclusiveMinimum: 0, default: 0.02, description: time step of stepped and naive (s)}
          seeds: {$ref: "#/$defs/seeds", default: 20}
          naive_seeds: {type: integer, minimum: 1, default: 4}
          numba: {type: boolean, default: true, description: also time the loop interpreted (NUMBA_DISABLE_JIT=1)}
      scaling:
        type: object
        additionalProperties: false
        default: {}
        properties:
          L_d: {type: array, minItems: 2, uniqueItems: true, items: {type: integer, minimum: 1}, default: [100, 200, 500, 1000, 2000]}
          H_d: {type: array, minItems: 1, uniqueItems: true, items: {type: integer, minimum: 1}, default: [10, 100]}
          params: {$ref: "#/$defs/param_values", default: {k_on0: 3}}
          stop_after_peaks: {type: integer, minimum: 1, default: 3}
          u_max_d: {type: number, exclusiveMinimum: 0, default: 300, description: "stop after this much sliding (x d; capped at 1.4 L)"}
          trajectories: {type: integer, minimum: 1, default: 2}
          large_N: {type: integer, minimum: 1, default: 700}
          large_trajectories: {type: integer, minimum: 1, default: 1}
