# The claims ledger: every sentence of the paper (Cao, Yao & Chen, "Closely piling up of multiple
# adhesive fronts in adhesive friction due to re-attachment") that states something about the
# model's behaviour, one entry each, read sentence by sentence through the abstract, the text, the
# figure captions, the Extended Data captions and the Methods. Not the config users edit: the
# workflow reads it beside config/config.yaml, and `make docs` writes docs/claims.md from it and
# the run.
#
# Entry fields (frontpile.checks.claims documents the rule kinds, RULE_KINDS):
#   id        the ledger row's name (the paper check's old row names are kept where a row goes on)
#   quote     a short verbatim quote (ellipses mark cuts)
#   where     Abstract | Introduction (paragraph n) | Results (section title, paragraph n) |
#             Fig. Nx caption | ED Fig. N caption | Methods (paragraph n) | Conclusion
#   kind      number | trend | comparison | shape
#   class     paper (a statement about the model's behaviour) | input (a check of the inputs) |
#             requirement (the model's or the method's own requirement)
#   testable  false: why_not says in one line why no run of this model can test it
#   repeats   the id of the entry whose statement this sentence restates (abstract, introduction,
#             conclusion and captions restate the text); the entry keeps its own reading of its own
#             words, and a tally of statements counts it once
#   rule, args, threshold, reading   the rule kind, its inputs, the number the paper's word becomes
#             and why (written before the rule was run)
#   visible   true: the outcome could be read off tables that existed when the rule was written:
#             a column of the paper run's summary or fronts tables, or a number docs/findings.md
#             shows (the extended run's too); false: it needs a statistic no table held yet or a
#             scene not yet run. Thresholds come from the paper's words (the readings below), not
#             from these outcomes, and none moves after a run.
#   data      paper (make paper produces it) | overlay:config/claims_extra.yaml (an opt-in scene;
#             its rows are "not run" in a plain make paper). args.needs describes the scenes a rule
#             reads beyond the figures' scenes, in config/config.yaml's units (a YAML anchor at the
#             first use, an alias after): the cheapest of them run in make paper (config/config.yaml,
#             priced by the cost model), the rest in the overlay. A rule with args.optional_scenes
#             reads the first of them the run holds instead of its scene (more trajectories for the
#             intervals), its scene otherwise
#
# Units in args: sizes (L, windows) in d; k_on0 in 1/s (the config's; k_on0 d / V = k_on0 / 5 at
# V = 50 nm/s, d = 10 nm); forces in pN unless per_F0T. `where` selects points by parameter values.
#
# How the paper's words become thresholds (one reading for each word, used wherever it stands):
#   "linear"                the slope over the upper part of the size window at least 0.7x the
#                           slope over the lower part (the two parts share the size nearest the
#                           geometric mean of the window's ends); a straight line gives 1, a
#                           logarithmic F_S(L) 0.39 over the thin window (50-300 d), 0.43 over the
#                           thick one (100-500 d)
#   "saturates"             the rise per decade of k_on0 over the top decade at most 0.25x that over
#                           the bottom decade; a logarithmic rise gives 1
#   "increases", "rising trend", "slower ... higher"  Kendall's tau over the grid at least 0.5 (three
#                           quarters of the pairs ordered the stated way): the words name a direction,
#                           and a saturating curve's top points swap under noise
#   "the number of fronts increases with L"  at least 1.5x as many fronts at the largest L as at the
#                           smallest (the paper's sweeps span 3.3x in L; equal counts fail)
#   plain "lower", "reduced", "higher", "can be higher", "exceed"  a ratio beyond 1 (threshold 1.0)
#   "significantly", "notably"  at least 20 % beyond (x1.2 or x0.8): a gap seen at a glance on the
#                           paper's panels, several times the bootstrap half-width of F_S or F_s
#                           at 100 trajectories
#   "much higher", "by a large margin"  at least a factor 2
#   "aligning closely", "indistinguishable", "equivalent"  within 10 % (0.05 for an equivalence the
#                           model is built to hold)
#   "close to", "similar"   within 30 % (the paper's own front sizes rest on a rough assumption)
#   "multiple", "two"       at least 2 fronts; "several" at least 3
#   "a small number / portion"  at most a quarter of the interface's springs
#   "a significant / large portion"  at least half of the interface's springs
#   "substantial adhesive forces along the entire interface"  at least 8 of the interface's 10
#                           tenths carry a mean spring load of 0.1 f_b or more (a load that shows on
#                           a profile drawn up to f_b; "entire" leaves room for one or two tenths
#                           behind the last front)
#   "differs", "depends on", "cannot ... elucidate"  a change of at least 10 % (within 10 % is
#                           "indistinguishable")
#   "can", "may" (a possibility)  holds if it is seen in the stated share of snapshots or points
#
# Rule kinds and parts this registry names beyond frontpile.checks.claims' catalog as it stood when
# the rules were written (each entry's reading states its measure in full; "profile" means a stored
# Phase-4 profile unless the args say otherwise, fronts are frontpile.analysis.fronts' fronts):
#   fronts_value     one point's fronts: measure count (fronts per profile) | force (force a front
#                    carries / F_0T) | single (share of profiles with an attached spring holding
#                    exactly one front) | coverage (summed front extents / L); test as args.test
#   fronts_similar   per profile with >= 2 fronts, the coefficient of variation of their forces; at_most
#   load_spread      share of the interface's tenths (bins) whose mean spring load >= level x f_b; at_least
#   strained_share   share of the interface's springs with f >= level x f_b; test as args.test
#   gaps             share of profiles with an interior run of >= min_run detached springs; at_least
#   general_law      F_S / (fronts per profile x force per front), the worst over L; within
#   stick_slip       present (share of trajectories with a Phase-4 peak; over: min across points) |
#                    contrast (that share at point a minus at b) | abrupt (median fall / rise
#                    displacement of Phase-4 peaks; at_most) | drop_share (mean Phase-4 slip / F_mean)
#   slip_scales      95th over 5th percentile of the Phase-4 force drops; at_least
#   cluster_growth   clusters born <= seed_springs wide that later belong to a front of
#                    >= front_springs, per trajectory; at_least
#   phases parts     zero_after (max F after the drop / F_max; at_most), plateau ((max - min) / F_max
#                    over Phase 2; at_most), phase2_same with b.of F_S and test at_most
#   contact_area parts  share (A_mean / A_0; args.test; over: max across points), range ((max - min) /
#                    mean of A over Phase 4; at_least), drops with at_u_over_L (A there / A(0))
#   fronts_compare measures  growth (count at the largest L / at the smallest), force_density (force in
#                    fronts per length)
#   compare extras   a.quantity / b.quantity (different quantities), pair_by (points paired on these
#                    columns), over: max (the largest paired ratio), symmetric (max(r, 1 / r)), of:
#                    soft_over_stiff (the ratio soft / stiff at each point first); quantity
#                    F_peak_pre4 (largest peak before Phase 4, peaks table), F_mean_per_A_mean
#
# Sentences not classified, because they speak of other work, define the model or name a panel:
# the introduction's background (Amontons' law, Bowden and Tabor, the flaw tolerance theory, the
# authors' earlier results on defects and hierarchical structures), the experiments the paper cites
# (adhesive friction linear in contact area; incremental slips in tapes and blocks), the model's
# definition (springs, Kramers' and Bell's laws, the initial state, A_0 = L x unit width, the
# definitions of F_S, F_s, F_P and A), the parameter lists (captions' H, L and k_on0 d / V, Extended
# Data Table 1, whose values config/config.yaml's `model` repeats) and the captions that only name
# panels (Figs. 1-4, Fig. 6b, Extended Data Figs. 1-5), the common belief the velocity section
# starts from (slower sliding gives contact areas time to grow). Fig. 5's caption states results
# and Fig. 6a's repeats a generality claim; their clauses are entries below. The text's H/d = 300
# for thick solids disagrees with Fig. 3's and 4's captions (H = 100 d); the project follows the
# captions (docs/model.md).
version: 1
claims:
  # =================================================================================== Abstract
  - id: abstract_exceeds_fracture
    quote: "the shear-off force of the interface can significantly exceed predictions made by the fracture theory"
    where: "Abstract"
    kind: comparison
    class: paper
    testable: true
    rule: exceeds
    args:
      scene: thin_L
      where: {L: 150}
      quantity: F_S
      per_F0T: true
    threshold: 1.2
    reading: "fracture theory's prediction is Kendall's F_0T (the text's 'prediction made by the classical Kendall
      model'); 'significantly exceed': at least 20 % above it (the glossary), F_S / F_0T >= 1.2 for the
      shear-off force at the paper's default thin interface (L = 150 d, k_on0 d/V = 0.6)"
    visible: true
    data: paper
  - id: abstract_substantial_forces
    quote: "with substantial adhesive forces distributed across the entire interface"
    where: "Abstract"
    kind: shape
    class: paper
    testable: true
    rule: load_spread
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      u_over_L: [0.8, 1.0]
      bins: 10
      level: 0.1
      needs:
        thin_fronts_L: &thin_fronts_L
          what: Fig. 2's profiles over 20 trajectories (intervals for the fronts rows)
          params: {H: 100}
          grid:
            L: [1500, 3000, 5000]
            k_on0: [0.3, 3]
          trajectories: 20
          u_max: 1.0
          record:
            profiles_at: [0.8, 0.9, 1.0]
    threshold: 0.8
    reading: "'substantial adhesive forces distributed across the entire interface': the interface cut into tenths, a
      tenth carries substantial force when its springs' mean load (detached springs count 0) is at least 0.1
      f_b; the share of tenths that do, mean over the Phase-4 profiles of the thin strip at k_on0 d/V = 0.6
      (Fig. 2d-f), at least 0.8 ('entire', leaving one or two tenths behind the last front); a single static
      front covers a few tenths"
    visible: false
    data: paper
  - id: abstract_multiple_fronts
    quote: "we identify multiple adhesive fronts closely aligning along the interface"
    where: "Abstract"
    kind: shape
    class: paper
    testable: true
    rule: fronts_value
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      u_over_L: [0.8, 1.0]
      measure: count
      test: at_least
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 2
    reading: "'multiple adhesive fronts': at least 2 fronts per Phase-4 profile on average (front counter of
      frontpile.analysis.fronts), thin strip at k_on0 d/V = 0.6 over Fig. 2d-f's sizes pooled, interval over
      trajectories and snapshots; the closeness ('closely aligning') is two_fronts_close's and
      front_spacing_thick's"
    visible: true
    data: paper
  - id: abstract_similar_profiles
    quote: "exhibiting similar force profiles"
    where: "Abstract"
    kind: shape
    class: paper
    testable: true
    rule: fronts_similar
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      u_over_L: [0.8, 1.0]
      measure: force
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 0.3
    reading: "'similar force profiles': in each Phase-4 profile with two or more fronts, the coefficient of variation
      of the force the fronts carry (summed load over each front's extent, f >= 0.05 f_b); mean over profiles
      at most 0.3 ('similar' = within 30 %, the glossary)"
    visible: false
    data: paper
  - id: abstract_fronts_grow
    quote: "the number of these regions seems to generally increase with the interface size"
    where: "Abstract"
    kind: trend
    class: paper
    testable: true
    repeats: fronts_grow_with_L
    rule: fronts_trend
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      measure: count
      u_over_L: [0.8, 1.0]
      trend: grows
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 1.5
    reading: "the same statement as fronts_grow_with_L in other words, read the same way (its reading)"
    visible: true
    data: paper
  - id: abstract_linear
    quote: "resulting in a linear rise in the calculated shear-off force with interface size"
    where: "Abstract"
    kind: trend
    class: paper
    testable: true
    repeats: fs_linear_thin
    rule: linear
    args:
      scene: thin_L
      quantity: F_S
      lower: [50, 100]
      upper: [100, 300]
    threshold: 0.7
    reading: "the same statement as fs_linear_thin in other words, read the same way (its reading)"
    visible: true
    data: paper
  - id: abstract_erase_size_effect
    quote: "the close accumulation of multiple adhesive fronts ... aids each other through random healing so as to erase the size effect of the fracture theory"
    where: "Abstract"
    kind: shape
    class: paper
    testable: false
    why_not: "interpretation (a mechanism: fronts aiding each other); its measurable parts are the linear law (fs_linear_thin) and the fronts' count (fronts_grow_with_L)"
  # ============================================================================== Introduction
  - id: intro_surpasses_fracture
    quote: "the calculated friction can significantly surpass the predictions of the fracture theory"
    where: "Introduction (paragraph 4)"
    kind: comparison
    class: paper
    testable: true
    repeats: abstract_exceeds_fracture
    rule: exceeds
    args:
      scene: thin_L
      where: {L: 150}
      quantity: F_S
      per_F0T: true
    threshold: 1.2
    reading: "the abstract's statement in other words ('significantly surpass'): F_S / F_0T >= 1.2, as
      abstract_exceeds_fracture"
    visible: true
    data: paper
  - id: intro_substantial_forces
    quote: "we observe substantial adhesive forces acting across the entire interface"
    where: "Introduction (paragraph 4)"
    kind: shape
    class: paper
    testable: true
    repeats: abstract_substantial_forces
    rule: load_spread
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      u_over_L: [0.8, 1.0]
      bins: 10
      level: 0.1
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 0.8
    reading: "the same statement as abstract_substantial_forces in other words, read the same way (its reading)"
    visible: false
    data: paper
  - id: intro_multiple_fronts
    quote: "We also identify multiple adhesive fronts accumulating along the interface"
    where: "Introduction (paragraph 4)"
    kind: shape
    class: paper
    testable: true
    repeats: abstract_multiple_fronts
    rule: fronts_value
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      u_over_L: [0.8, 1.0]
      measure: count
      test: at_least
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 2
    reading: "the same statement as abstract_multiple_fronts in other words, read the same way (its reading)"
    visible: true
    data: paper
  - id: intro_similar_profiles
    quote: "exhibiting similar force profiles"
    where: "Introduction (paragraph 4)"
    kind: shape
    class: paper
    testable: true
    repeats: abstract_similar_profiles
    rule: fronts_similar
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      u_over_L: [0.8, 1.0]
      measure: force
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 0.3
    reading: "the same statement as abstract_similar_profiles in other words, read the same way (its reading)"
    visible: false
    data: paper
  - id: intro_fronts_grow
    quote: "The number of these regions generally increases with the size of the interface."
    where: "Introduction (paragraph 4)"
    kind: trend
    class: paper
    testable: true
    repeats: fronts_grow_with_L
    rule: fronts_trend
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      measure: count
      u_over_L: [0.8, 1.0]
      trend: grows
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 1.5
    reading: "the same statement as fronts_grow_with_L in other words, read the same way (its reading)"
    visible: true
    data: paper
  - id: intro_linear
    quote: "These adhesive fronts appear to support each other, leading to a linear growth in the calculated shear-off force with the contact area"
    where: "Introduction (paragraph 4)"
    kind: trend
    class: paper
    testable: true
    repeats: fs_linear_thin
    rule: linear
    args:
      scene: thin_L
      quantity: F_S
      lower: [50, 100]
      upper: [100, 300]
    threshold: 0.7
    reading: "the same statement as fs_linear_thin in other words, read the same way (its reading)"
    visible: true
    data: paper
  - id: intro_breaks_size_limit
    quote: "which apparently breaks the size limit dictated by the fracture theory"
    where: "Introduction (paragraph 4)"
    kind: shape
    class: paper
    testable: false
    why_not: "interpretation against fracture theory's size limit; the measurable part (F_S keeps growing with L, above F_0T) is abstract_exceeds_fracture and fs_linear_thin"
  # ================================================ Results: relatively thin elastic solids (H = 10 d)
  - id: phases_four
    quote: "Without re-attachment ... we observe four distinct phases in the evolution of the frictional force"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
    rule: phases
    args:
      scene: thin_curves
      where: {k_on0: 0}
      part: four
    threshold: 4
    reading: "'four distinct phases' at k_on0 = 0: rise, peak, drop to zero, zero; the number of the phases read off
      the exact F(u) (one deterministic trajectory, no interval); 4 of 4 is the statement"
    visible: false
    data: paper
  - id: phases_sequence
    quote: "In Phase 1, the frictional force steadily increases, reaching a peak value in Phase 2, followed by a decrease to zero in Phase 3, and eventually maintaining at zero in Phase 4."
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
    rule: phases
    args:
      scene: thin_curves
      where: {k_on0: 0}
      part: zero_after
    threshold: 0.01
    reading: "'a decrease to zero in Phase 3 ... maintaining at zero in Phase 4': after the drop the force stays below
      1 % of the peak to the end of the record (an interface with every spring detached carries none; 1 % of
      the 140 pN peak is below one spring's f_b = 10 pN, so it asks that no spring still holds); the rise and
      the peak are phases_four's"
    visible: false
    data: paper
  - id: area_drops_k0
    quote: "The real contact area ... gradually diminishes to zero within a relatively short shear displacement in Fig. 1b."
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
    rule: contact_area
    args:
      scene: thin_curves
      where: {k_on0: 0}
      part: drops
      at_u_over_L: 0.5
    threshold: 0.01
    reading: "'diminishes to zero within a relatively short shear displacement': A at u = 0.5 L over A at u = 0 at
      most 0.01 (zero to within one spring in a hundred); 'relatively short' read as within half the interface
      length, against the u/L = 1.4 that Fig. 1 runs to; 'gradually' (no jump to zero) is not tested"
    visible: false
    data: paper
  - id: kendall
    quote: "The prediction from the Kendall model ... F_0T ... yields a value of 130 pN"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 1)"
    kind: number
    class: input
    testable: true
    rule: value
    args:
      scene: thin_curves
      where: {k_on0: 0}
      quantity: F0T_pN
      paper: 130.0
    threshold: 0.02
    reading: "a closed form of the inputs, f_b sqrt(E H b / (k d)), not a result of a run: it checks that the
      parameters are the paper's; +-2 % covers the paper's rounding to 130 pN"
    visible: true
    data: paper
  - id: peak_no_reattachment
    quote: "the peak value of 140 pN obtained in our numerical simulation"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 1)"
    kind: number
    class: paper
    testable: true
    rule: value
    args:
      scene: thin_curves
      where: {k_on0: 0}
      quantity: F_max
      paper: 140.0
    threshold: 0.05
    reading: "the stated 140 pN (thin, L = 150 d, k_on0 = 0; deterministic, no interval): +-5 %, covering the few
      percent the mesh moves it (mesh_refinement)"
    visible: true
    data: paper
  - id: peak_close_kendall
    quote: "which yields a value of 130 pN, aligning closely with the peak value of 140 pN"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
    rule: value
    args:
      scene: thin_curves
      where: {k_on0: 0}
      quantity: F_max
      per_F0T: true
      paper: 1.0
    threshold: 0.1
    reading: "'aligning closely': the peak without re-attachment over Kendall's F_0T within 10 % of 1 (glossary; the
      paper's own 140 against 130 pN is 8 %)"
    visible: true
    data: paper
  - id: mesh_refinement
    quote: "refining the mesh moves the peak by a percent or two towards a converged value"
    where: "docs/model.md (Numbers the paper states; the model's own requirement, not a sentence of the paper)"
    kind: number
    class: requirement
    testable: true
    rule: close
    args:
      a:
        scene: mesh_refinement
        where: {refine: 4, coupling: node}
      b:
        scene: mesh_refinement
        where: {refine: 1, coupling: node}
      quantity: F_max
      table: summary
    threshold: 0.03
    reading: "the model's own requirement (docs/model.md), not the paper's: refining the interface mesh from r = 1 to
      r = 4 moves the peak without re-attachment by 'a percent or two': within 3 %"
    visible: true
    data: paper
  - id: small_kon_differences
    quote: "For non-zero but relatively small k_on0, Fig. 1a shows notable differences arising in Phase 2 and Phase 4."
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: shape
    class: paper
    testable: false
    why_not: "announces the two sentences that follow (phase2_rises_small_kon, phase4_nonzero_small_kon), which state what the differences are; no claim of its own"
  - id: phase2_rises_small_kon
    quote: "In Phase 2, the frictional force exhibits an increase with shear displacement that surpasses the prediction of Kendall's theory"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: comparison
    class: paper
    testable: true
    rule: compare
    args:
      a:
        scene: thin_kon
        where: {k_on0: 0.05}
      b:
        scene: thin_kon
        where: {k_on0: 0}
      quantity: F_peak_pre4
      table: peaks
    threshold: 1.0
    reading: "'an increase ... that surpasses the prediction of Kendall's theory' in Phase 2 at small k_on0: the
      largest peak before Phase 4 (peaks table, phase4 false) at the smallest rate Fig. 1a draws (k_on0 d/V =
      0.01) over the same at k_on0 = 0, the model's Kendall plateau (its peak already lies above the closed
      form by discretisation, so the closed form would not tell re-attachment apart); plain 'surpasses': ratio
      >= 1"
    visible: false
    data: paper
  - id: phase4_nonzero_small_kon
    quote: "In Phase 4, the frictional force is no longer zero and exhibits fluctuation"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: shape
    class: paper
    testable: true
    rule: stick_slip
    args:
      scene: thin_kon
      where: {k_on0: 0.05}
      part: present
    threshold: 0.9
    reading: "'in Phase 4, the frictional force is no longer zero and exhibits fluctuation' at k_on0 d/V = 0.01: the
      share of trajectories whose Phase 4 holds a stick-slip peak (a rise followed by a slip of at least the
      0.1 F_0T prominence, which needs a nonzero force); 'exhibits' states the rule, not the exception: at
      least 0.9"
    visible: true
    data: paper
  - id: stick_slip_abrupt
    quote: "closely resemble the stick-slip phenomenon, where it generally increases during the \"stick\" phase and subsequently abruptly decreases during the \"slip\" phase"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: shape
    class: paper
    testable: true
    rule: stick_slip
    args:
      scene: thin_curves
      where:
        k_on0: [0.05, 0.3]
      part: abrupt
    threshold: 0.1
    reading: "'generally increases during the stick phase and subsequently abruptly decreases during the slip phase':
      over the Phase-4 peaks of the stored curves at the small rates Fig. 1a draws, the displacement over
      which the force falls from a peak to the next trough over the displacement of the rise before it, median
      at most 0.1 ('abruptly': a fall at least ten times quicker than the rise; the exact engine's slips are
      avalanches at one u, a sampled curve spreads them over a sample)"
    visible: false
    data: paper
  - id: fp_below_phase2
    quote: "the peak frictional force in Phase 4, denoted as F_P, is significantly lower than that in Phase 2"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: comparison
    class: paper
    testable: true
    rule: phases
    args:
      scene: thin_kon
      where: {k_on0: 0.05}
      part: fp_below_peak
    threshold: 0.8
    reading: "'F_P is significantly lower than that in Phase 2': per trajectory the largest Phase-4 peak over the
      largest peak before Phase 4, mean with bootstrap, at most 0.8 ('significantly': 20 % below); at the
      smallest rate Fig. 1a draws (k_on0 d/V = 0.01) for 'relatively small k_on0'"
    visible: false
    data: paper
  - id: area_small_portion
    quote: "a small portion of adhesive springs attach to the substrate with its number fluctuating in Phase 4"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: number
    class: paper
    testable: true
    rule: contact_area
    args:
      scene: thin_kon
      where: {k_on0: 0.05}
      part: share
      quantity: A_mean
      test: at_most
    threshold: 0.25
    reading: "'a small portion of adhesive springs attach ... in Phase 4' at the smallest rate Fig. 1b draws (k_on0
      d/V = 0.01): the mean attached length over u >= 0.5 L (the summary's A_mean) over A_0 = L, at most a
      quarter (glossary's 'small portion'); that its number fluctuates is phase4_nonzero_small_kon's
      stick-slip"
    visible: true
    data: paper
  - id: peaks_grow_with_kon
    quote: "As k_on0 increases, the peak frictional force both in Phase 2 and Phase 4 increases."
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: trend
    class: paper
    testable: true
    rule: monotone
    args:
      scene: thin_kon
      x: k_on0
      quantity: F_peak_pre4
      table: peaks
      sign: 1
      where:
        k_on0: [0, 0.05, 0.1, 0.3]
    threshold: 0.5
    reading: "'As k_on0 increases, the peak frictional force both in Phase 2 and Phase 4 increases': the Phase-4 part
      is fs_grows_kon_thin's; here the Phase-2 peak (largest peak before Phase 4) over the rates where Phase 2
      still stands (k_on0 d/V <= 0.06, Fig. 1a's small rates); Kendall's tau at least 0.5 (the glossary's
      'increases')"
    visible: false
    data: paper
  - id: phase2_indistinct
    quote: "With further increase in k_on0, Phase 2 becomes indistinguishable"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: shape
    class: paper
    testable: true
    rule: phases
    args:
      scene: thin_kon
      where: {k_on0: 3}
      part: phase2_same
      b: {of: F_S}
      test: at_most
    threshold: 1.1
    reading: "'Phase 2 becomes indistinguishable' at large k_on0 (d/V = 0.6): no Phase-2 peak stands out above the
      Phase-4 peaks: the largest peak before Phase 4 over the mean Phase-4 peak F_S of the same trajectories
      at most 1.1 ('indistinguishable' = within 10 %, the glossary); a Phase-2 peak below the Phase-4 peaks is
      not told apart either"
    visible: false
    data: paper
  - id: phase4_fluctuations
    quote: "and the frictional force in Phase 4 displays significant fluctuations"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: shape
    class: paper
    testable: true
    rule: stick_slip
    args:
      scene: thin_kon
      where: {k_on0: 3}
      part: drop_share
    threshold: 0.2
    reading: "'the frictional force in Phase 4 displays significant fluctuations' at k_on0 d/V = 0.6: the mean slip of
      the Phase-4 peaks (peaks table, drop) over the Phase-4 mean force (F_mean), at least 0.2 ('significant':
      20 %, the glossary), interval by bootstrap over trajectories"
    visible: false
    data: paper
  - id: exceeds_kendall_margin
    quote: "during these fluctuations, the peak frictional force can exceed by a large margin the prediction provided by the classical Kendall model"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: comparison
    class: paper
    testable: true
    rule: exceeds
    args:
      scene: thin_kon
      where: {k_on0: 3}
      quantity: F_s_mean
      per_F0T: true
    threshold: 2.0
    reading: "'the peak frictional force can exceed by a large margin the prediction provided by the classical Kendall
      model': the largest Phase-4 peak (mean over trajectories, F_s) over F_0T at k_on0 d/V = 0.6, at least 2
      ('by a large margin' = a factor 2, the glossary's 'much')"
    visible: true
    data: paper
  - id: exceeds_kendall
    quote: "when k_on0 d/V = 0.6, the former can surpass the latter by more than 200%"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: number
    class: paper
    testable: true
    rule: exceeds
    args:
      scene: thin_kon
      where: {k_on0: 3}
      quantity: F_s_mean
      per_F0T: true
    threshold: 3.0
    reading: "'can surpass the latter by more than 200 %': F_s / F_0T > 3 at k_on0 d/V = 0.6, F_s the largest Phase-4
      peak (Fig. 1c's quantity) averaged over trajectories (the old paper-check row's reading of 'can': the
      typical trajectory, not the luckiest)"
    visible: true
    data: paper
  - id: area_large_portion
    quote: "a large portion of springs attach to the substrate, although their number fluctuates"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: number
    class: paper
    testable: true
    rule: contact_area
    args:
      scene: thin_kon
      where: {k_on0: 3}
      part: share
      quantity: A_mean
      test: at_least
    threshold: 0.5
    reading: "'a large portion of springs attach' at k_on0 d/V = 0.6: A_mean over A_0 = L at least half (glossary's
      'large portion'); A_mean is the mean over u >= 0.5 L, in Phase 4 at this rate"
    visible: true
    data: paper
  - id: fs_grows_kon_thin
    quote: "we find that it generally increases with k_on0"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: trend
    class: paper
    testable: true
    rule: monotone
    args: {scene: thin_kon, x: k_on0, quantity: F_s_mean, sign: 1}
    threshold: 0.5
    reading: "'it generally increases with k_on0': the largest Phase-4 peak F_s (Fig. 1c), Kendall's tau of the
      quantity against the grid at least 0.5 (the glossary's 'increases'), over k_on0 > 0"
    visible: true
    data: paper
  - id: saturation_thin
    quote: "until it saturates at a large k_on0"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: trend
    class: paper
    testable: true
    rule: saturates
    args: {scene: thin_kon, quantity: F_s_mean}
    threshold: 0.25
    reading: "'saturates': the rise of F_s per decade of k_on0 over the top decade at most 0.25x the rise per decade
      over the bottom decade (the glossary: a curve whose gain per decade has fallen to a quarter reads as
      levelling off on a log axis; a logarithmic rise gives 1 and fails, a power law gives more). Thin grid:
      bottom decade 0.05-0.5 /s, top decade 1-10 /s"
    visible: true
    data: paper
  - id: single_front_k0_thin
    quote: "When k_on0 = 0, only a single region of crack-like force profile, i.e., the adhesive front, is observed along the interface"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 3)"
    kind: shape
    class: paper
    testable: true
    rule: fronts_value
    args:
      scene: thin_curves
      where: {k_on0: 0}
      optional_scenes: [static_long_thin]
      measure: single
      test: at_least
      needs:
        static_long_thin: &static_long_thin
          what: the single static front without re-attachment on a thin interface long enough for it, L = 500 d
          params: {L: 5000, H: 100, k_on0: 0}
          trajectories: 1
          u_max: 0.3
          record:
            profiles_at: [0.05, 0.1, 0.15, 0.2]
    threshold: 1.0
    reading: "'only a single region of crack-like force profile' at k_on0 = 0: the share of the stored profiles with
      an attached spring that hold exactly one front; 'only a single' = every one (deterministic trajectories)"
    visible: true
    data: paper
  - id: few_strained_k0_thin
    quote: "where only a small number of adhesive springs are strained, while the remaining adhesive springs exert no force"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 3)"
    kind: shape
    class: paper
    testable: true
    rule: strained_share
    args:
      scene: thin_curves
      where: {k_on0: 0}
      u_over_L: [0.1, 0.1]
      level: 0.05
      test: at_most
    threshold: 0.25
    reading: "'only a small number of adhesive springs are strained, while the remaining ... exert no force': the
      share of the interface's springs with f >= 0.05 f_b (the front extent's level, front_size_thin) in the
      Phase-2 profile at k_on0 = 0, at most a quarter (the glossary's 'small number'); the static front's
      length at this interface was visible in the context row"
    visible: true
    data: paper
  - id: two_fronts_close
    quote: "with a large k_on0 value, such as k_on0 d/V = 0.6, two regions of crack-like force profiles, i.e., two adhesive fronts, may emerge in close proximity"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 3)"
    kind: shape
    class: paper
    testable: true
    rule: front_spacing
    args:
      scene: thin_profiles_L
      where: {L: 150, k_on0: 3}
      optional_scenes: [thin_profiles_150]
      u_over_L: [0.8, 1.4]
      static:
        scene: thin_curves
        where: {k_on0: 0}
      extent: 0.05
      needs:
        thin_profiles_150: &thin_profiles_150
          what: ED Fig. 1b's profiles over 20 trajectories, thin, L = 150 d, k_on0 d/V = 0.6
          params: {L: 1500, H: 100}
          grid:
            k_on0: [3]
          trajectories: 20
          record:
            profiles_at: [1.0, 1.2, 1.4]
    threshold: 1.0
    reading: "'two adhesive fronts may emerge in close proximity' (ED Fig. 1b, thin, L = 150 d, k_on0 d/V = 0.6): the
      smallest tip-to-tip gap between neighbouring fronts over the single static front's extent (the dashed
      line they are drawn against), the least over Phase-4 snapshots, at most 1 ('close proximity': closer
      than one front is long; 'may': holds if some snapshot has it)"
    visible: false
    data: paper
  - id: strained_portion_thin
    quote: "Consequently, a significant portion of adhesive springs would experience strain along the interface"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 3)"
    kind: shape
    class: paper
    testable: true
    rule: strained_share
    args:
      scene: thin_curves
      where: {k_on0: 3}
      u_over_L: [1.4, 1.4]
      level: 0.05
      optional_scenes: [thin_profiles_150]
      test: at_least
      needs:
        thin_profiles_150: *thin_profiles_150
    threshold: 0.5
    reading: "'a significant portion of adhesive springs would experience strain' at k_on0 d/V = 0.6 (ED Fig. 1b, u/L
      = 1.4): the share of springs with f >= 0.05 f_b, at least half (the glossary's 'significant portion');
      the overlay adds the trajectories for an interval"
    visible: false
    data: paper
  - id: much_higher_than_kendall
    quote: "resulting in a much higher frictional force than predicted by Kendall's model, despite non-uniform forces within the adhesive springs"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 3)"
    kind: comparison
    class: paper
    testable: true
    rule: exceeds
    args:
      scene: thin_kon
      where: {k_on0: 3}
      quantity: F_mean
      per_F0T: true
    threshold: 2.0
    reading: "'resulting in a much higher frictional force than predicted by Kendall's model': the force the many
      strained springs carry, the Phase-4 mean force F_mean (not only its peaks) over F_0T at k_on0 d/V = 0.6,
      at least 2 ('much': a factor 2)"
    visible: true
    data: paper
  - id: fs_linear_thin
    quote: "In Fig. 1d, we observe that F_S appears to linearly increase with L."
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: trend
    class: paper
    testable: true
    rule: linear
    args:
      scene: thin_L
      quantity: F_S
      lower: [50, 100]
      upper: [100, 300]
    threshold: 0.7
    reading: "'linear' (the glossary): the slope of F_S / F_0T against L / d over the upper part of the window at
      least 0.7x the slope over the lower part, intervals by bootstrap over trajectories at each L; a straight
      line gives 1, a concave law less, the logarithm of L about 0.3-0.5. Window: slope_thin's (50-300 d, the
      window rule of docs/model.md: the smallest size run to the largest thin interface the paper names),
      split at the size nearest its geometric mean (122 d -> 100 d); 0.7: a 30 % change of slope is the slope
      rows' tolerance against the paper's value"
    visible: true
    data: paper
  - id: fronts_grow_with_L
    quote: "These figures reveal that the number of adhesive fronts generally increases with L."
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: trend
    class: paper
    testable: true
    rule: fronts_trend
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      measure: count
      u_over_L: [0.8, 1.0]
      trend: grows
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 1.5
    reading: "'the number of adhesive fronts generally increases with L': the mean fronts per Phase-4 profile at the
      largest L over that at the smallest (3.3x apart), bootstrap over trajectories and snapshots, at least
      1.5 (the glossary: equal counts fail). Thin, k_on0 d/V = 0.6 (Fig. 2d-f), L = 150-500 d; make paper's
      one trajectory a point is rarely enough for an interval, the overlay adds 20"
    visible: true
    data: paper
  - id: fronts_grow_with_L_low_rate
    quote: "These figures [Figs. 2a-f] reveal that the number of adhesive fronts generally increases with L."
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: trend
    class: paper
    testable: true
    rule: fronts_trend
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 0.3}
      measure: count
      u_over_L: [0.8, 1.0]
      trend: grows
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 1.5
    reading: "'the number of adhesive fronts generally increases with L': the mean fronts per Phase-4 profile at the
      largest L over that at the smallest (3.3x apart), bootstrap over trajectories and snapshots, at least
      1.5 (the glossary: equal counts fail). Thin, k_on0 d/V = 0.06 (Fig. 2a-c)"
    visible: true
    data: paper
  - id: fronts_support_linear
    quote: "the adhesive frictional forces generated within these adhesive fronts effectively support each other, leading to a linear increase in the shear off force"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: trend
    class: paper
    testable: false
    why_not: "interpretation (fronts supporting each other) of the linear law, which fs_linear_thin tests; the additive reading (F_S = fronts x force per front) is general_law_product"
  - id: slope_thin
    quote: "The slope of a linear fitting curve in Fig. 1d ... is found to be 0.0073 for k_on0 d/V = 0.6"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: number
    class: paper
    testable: true
    rule: slope
    args:
      scene: thin_L
      optional_scenes: [thin_L_long]
      quantity: F_S
      window: [50, 300]
      paper: 0.0073
    threshold: 0.3
    reading: "the stated slope of F_S / F_0T against L / d at k_on0 d/V = 0.6, fitted over the window rule's 50-300 d
      (docs/model.md; the rule was set after a first look at the sizes below the paper's default,
      docs/findings.md says so); +-30 %, the paper check's tolerance for a number read off a fit"
    visible: true
    data: paper
  - id: assumption_force_per_front_thin
    quote: "If the friction force generated within each adhesive front is assumed to be F_0T"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: number
    class: paper
    testable: true
    rule: fronts_value
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      u_over_L: [0.8, 1.0]
      measure: force
      test: within
      paper: 1.0
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 0.3
    reading: "the paper's assumption behind 1 / slope, 'the friction force generated within each adhesive front is
      assumed to be F_0T': the force a front carries over F_0T within 30 % of 1 ('close to', the accuracy the
      paper claims for the front size this assumption yields); the extended run's census in docs/findings.md
      showed it"
    visible: true
    data: paper
  - id: assumption_no_gap_thin
    quote: "the size of each adhesive front equal and no gap exist between neighboring adhesive fronts for k_on0 d/V = 0.6"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: shape
    class: paper
    testable: true
    rule: fronts_value
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      u_over_L: [0.8, 1.0]
      measure: coverage
      test: at_least
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 0.7
    reading: "the paper's assumption 'no gap exist between neighboring adhesive fronts': the fronts' extents (f >=
      0.05 f_b) summed over the interface length, at least 0.7 (the fronts tile the interface to within the 30
      % of 'close to'); the 'size of each adhesive front equal' half is abstract_similar_profiles' kind of
      test"
    visible: false
    data: paper
  - id: front_size_value_thin
    quote: "the size of each adhesive front is estimated to be 137d"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: number
    class: paper
    testable: false
    why_not: "arithmetic on slope_thin (1 / 0.0073 = 137 d): it holds or fails with that slope and carries no information of its own"
  - id: front_size_thin
    quote: "137d, which is close to the simulated size of the single adhesive front without re-attachment displayed in Extended Data Figure 1"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: comparison
    class: paper
    testable: true
    rule: front_size
    args:
      scene: thin_L
      window: [50, 300]
      static:
        scene: static_long_thin
        where: {k_on0: 0}
      extent: 0.05
      min_margin: 137
      needs:
        static_long_thin: *static_long_thin
    threshold: 0.3
    reading: "'close to the simulated size of the single adhesive front without re-attachment': 1 / slope (the slope
      row's fit) over the single static front's extent, the extent defined here before it is measured on a
      long interface: the tip plus the contiguous tail in which the spring force stays >= 0.05 f_b (the fronts
      table's front_length_max, frontpile.analysis.fronts), read at k_on0 = 0 in Phase 2 on an interface long
      enough that the attached part ahead of the front's end is at least the paper's front size (min_margin),
      so the interface's end does not cut the front short; the snapshot with the largest margin is read;
      'close to' within 30 % (glossary). Thin: the paper check's context row showed the static front at L =
      150 d beside 1 / slope (visible)"
    visible: true
    data: paper
  - id: fronts_density_rate_thin
    quote: "a lower reattachment rate can not only result in a reduced density of adhesive fronts along the interface"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: comparison
    class: paper
    testable: true
    rule: fronts_compare
    args:
      a:
        scene: thin_profiles_L
        where: {k_on0: 3}
      b:
        scene: thin_profiles_L
        where: {k_on0: 0.3}
      optional_scenes: [thin_fronts_L]
      measure: density
      u_over_L: [0.8, 1.0]
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 1.0
    reading: "'a lower reattachment rate can ... result in a reduced density of adhesive fronts' (Figs. 2a-c against
      2d-f): fronts per length at k_on0 d/V = 0.6 over at 0.06, the three sizes pooled, at least 1 (plain
      'reduced')"
    visible: true
    data: paper
  - id: force_per_front_rate_thin
    quote: "but also decrease the frictional force induced within individual adhesive fronts"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: comparison
    class: paper
    testable: true
    rule: fronts_compare
    args:
      a:
        scene: thin_profiles_L
        where: {k_on0: 3}
      b:
        scene: thin_profiles_L
        where: {k_on0: 0.3}
      optional_scenes: [thin_fronts_L]
      measure: force
      u_over_L: [0.8, 1.0]
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 1.0
    reading: "'but also decrease the frictional force induced within individual adhesive fronts': the force a front
      carries (summed load over its extent) over F_0T at k_on0 d/V = 0.6 over at 0.06, sizes pooled, at least
      1 (plain 'decrease')"
    visible: false
    data: paper
  - id: defects_generated
    quote: "Fig. 2 also indicates that adhesive defects would be generally generated even on an initially perfectly adhered interface"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: shape
    class: paper
    testable: true
    rule: gaps
    args:
      scene: thin_profiles_L
      u_over_L: [0.8, 1.0]
      min_run: 3
    threshold: 0.9
    reading: "'adhesive defects would be generally generated even on an initially perfectly adhered interface' (Fig.
      2): the share of Phase-4 profiles holding an interior run of at least 3 detached springs (wider than the
      front counter's max_gap of 2) between attached ones, at least 0.9 ('generally': as a rule)"
    visible: false
    data: paper
  # ============================================== Results: relatively thick elastic solids (H = 100 d)
  - id: plateau_thick_k0
    quote: "The frictional force during Phase 2, denoted as F_0B, slightly varies in Fig. 3a when k_on0 = 0, due to the resulting minor bending"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
    rule: phases
    args:
      scene: thick_curves
      where: {k_on0: 0}
      part: plateau
    threshold: 0.2
    reading: "'F_0B slightly varies' at k_on0 = 0 (Fig. 3a): over Phase 2 (from the first to the last u where F >= 0.9
      F_max) the force's range (max - min) over F_max at most 0.2 ('slightly': less than the glossary's
      'significant' 20 %); 'varies' itself (a nonzero range) is not tested, nor the bending it is attributed
      to"
    visible: false
    data: paper
  - id: phases_four_thick
    quote: "The frictional force during Phase 2, denoted as F_0B, ... in Fig. 3a when k_on0 = 0"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
    rule: phases
    args:
      scene: thick_curves
      where: {k_on0: 0}
      part: four
    threshold: 4
    reading: "the thick text names Phase 2 of Fig. 3a at k_on0 = 0: the phase structure of Fig. 1a (rise, peak, drop
      to zero, zero) carried to thick solids, read as phases_four (4 of 4)"
    visible: false
    data: paper
  - id: single_front_k0_thick
    quote: "In Extended Data Figure 2, only a single adhesive front exists along the interface when k_on0 = 0."
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
    rule: fronts_value
    args:
      scene: thick_curves
      where: {k_on0: 0}
      optional_scenes: [static_long_thick]
      measure: single
      test: at_least
      needs:
        static_long_thick: &static_long_thick
          what: the single static front without re-attachment on a thick interface long enough for it, L = 1000
            d
          params: {L: 10000, H: 1000, k_on0: 0}
          trajectories: 1
          u_max: 0.1
          record:
            profiles_at: [0.005, 0.01, 0.02, 0.03, 0.05]
    threshold: 1.0
    reading: "'only a single adhesive front exists' at k_on0 = 0, thick: as single_front_k0_thin"
    visible: true
    data: paper
  - id: stick_slip_thick
    quote: "For non-zero k_on0, the frictional force in Phase 4 displays the stick-slip phenomenon."
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
    rule: stick_slip
    args:
      scene: thick_kon
      where:
        k_on0: [0.1, 0.3, 1, 3, 5, 10]
      part: present
      over: min
    threshold: 0.9
    reading: "'For non-zero k_on0, the frictional force in Phase 4 displays the stick-slip phenomenon': at every
      nonzero rate of Fig. 3c's grid (the least over points) the share of trajectories with a Phase-4
      stick-slip peak, at least 0.9"
    visible: true
    data: paper
  - id: fs_grows_kon_thick
    quote: "the peak frictional force, F_p, in Phase 4 shows a rising trend with k_on0"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: trend
    class: paper
    testable: true
    rule: monotone
    args: {scene: thick_kon, x: k_on0, quantity: F_s_mean, sign: 1}
    threshold: 0.5
    reading: "'shows a rising trend with k_on0': F_s (Fig. 3c), Kendall's tau of the quantity against the grid at
      least 0.5 (the glossary's 'increases'), over k_on0 > 0"
    visible: true
    data: paper
  - id: saturation_thick
    quote: "until it reaches a saturation point at large k_on0"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: trend
    class: paper
    testable: true
    rule: saturates
    args: {scene: thick_kon, quantity: F_s_mean}
    threshold: 0.25
    reading: "'saturates': the rise of F_s per decade of k_on0 over the top decade at most 0.25x the rise per decade
      over the bottom decade (the glossary: a curve whose gain per decade has fallen to a quarter reads as
      levelling off on a log axis; a logarithmic rise gives 1 and fails, a power law gives more). Thick grid:
      bottom decade 0.1-1 /s, top decade 1-10 /s"
    visible: true
    data: paper
  - id: fs_above_k0_thick
    quote: "which can be notably higher than the case without re-attachment"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
    rule: compare
    args:
      a:
        scene: thick_kon
        where: {k_on0: 10}
        quantity: F_s_mean
      b:
        scene: thick_kon
        where: {k_on0: 0}
        quantity: F_max
      table: summary
    threshold: 1.2
    reading: "'which can be notably higher than the case without re-attachment': F_s at the saturation end of the grid
      (k_on0 = 10 /s) over the peak force without re-attachment (F_0B: F_max at k_on0 = 0, deterministic), at
      least 1.2 ('notably': 20 %)"
    visible: true
    data: paper
  - id: strained_portion_thick
    quote: "a significant proportion of adhesive springs along the interface experience strain for large values of k_on0"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
    rule: strained_share
    args:
      scene: thick_curves
      where: {L: 300, k_on0: 3}
      u_over_L: [0.2667, 0.2667]
      level: 0.05
      optional_scenes: [thick_fronts_L]
      test: at_least
      needs:
        thick_fronts_L: &thick_fronts_L
          what: Fig. 4's and ED Fig. 3's profiles over 10 trajectories
          params: {H: 1000}
          grid:
            L: [3000, 5000, 10000]
            k_on0: [0.3, 1, 3]
          trajectories: 10
          u_max: 0.2667
          record:
            profiles_at: [0.2, 0.2333, 0.2667]
    threshold: 0.5
    reading: "'a significant proportion of adhesive springs ... experience strain for large values of k_on0' (ED Fig.
      2b, thick, L = 300 d, u/L = 0.2667): the share of springs with f >= 0.05 f_b, at least half"
    visible: false
    data: paper
  - id: fs_linear_thick
    quote: "we find that the shear-off force exhibits a linear relationship with L in Fig. 3d"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: trend
    class: paper
    testable: true
    rule: linear
    args:
      scene: thick_L
      quantity: F_S
      lower: [100, 200]
      upper: [200, 500]
    threshold: 0.7
    reading: "'linear' (the glossary): the slope of F_S / F_0T against L / d over the upper part of the window at
      least 0.7x the slope over the lower part, intervals by bootstrap over trajectories at each L; a straight
      line gives 1, a concave law less, the logarithm of L about 0.3-0.5. Window: slope_thick's (100-500 d),
      split at the size nearest its geometric mean (224 d -> 200 d)"
    visible: true
    data: paper
  - id: fronts_grow_with_L_thick
    quote: "Figures. 4a-f and also Extended Data Figure 3 reveal that the number of adhesive fronts generally increases with L"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: trend
    class: paper
    testable: true
    rule: fronts_trend
    args:
      scene: thick_profiles_L
      optional_scenes: [thick_fronts_L]
      where: {k_on0: 3}
      measure: count
      u_over_L: [0.2, 0.2667]
      trend: grows
      needs:
        thick_fronts_L: *thick_fronts_L
    threshold: 1.5
    reading: "'the number of adhesive fronts generally increases with L': the mean fronts per Phase-4 profile at the
      largest L over that at the smallest (3.3x apart), bootstrap over trajectories and snapshots, at least
      1.5 (the glossary: equal counts fail). Thick, k_on0 d/V = 0.6 (Fig. 4d-f), L = 300-1000 d"
    visible: true
    data: paper
  - id: fronts_grow_with_L_thick_mid_rate
    quote: "Figures. 4a-f ... reveal that the number of adhesive fronts generally increases with L"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: trend
    class: paper
    testable: true
    rule: fronts_trend
    args:
      scene: thick_profiles_L
      optional_scenes: [thick_fronts_L]
      where: {k_on0: 1}
      measure: count
      u_over_L: [0.2, 0.2667]
      trend: grows
      needs:
        thick_fronts_L: *thick_fronts_L
    threshold: 1.5
    reading: "'the number of adhesive fronts generally increases with L': the mean fronts per Phase-4 profile at the
      largest L over that at the smallest (3.3x apart), bootstrap over trajectories and snapshots, at least
      1.5 (the glossary: equal counts fail). Thick, k_on0 d/V = 0.2 (Fig. 4a-c)"
    visible: true
    data: paper
  - id: fronts_grow_with_L_thick_low_rate
    quote: "Extended Data Figure 3 reveal[s] that the number of adhesive fronts generally increases with L"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: trend
    class: paper
    testable: true
    rule: fronts_trend
    args:
      scene: thick_profiles_L
      optional_scenes: [thick_fronts_L]
      where: {k_on0: 0.3}
      measure: count
      u_over_L: [0.2, 0.2667]
      trend: grows
      needs:
        thick_fronts_L: *thick_fronts_L
    threshold: 1.5
    reading: "'the number of adhesive fronts generally increases with L': the mean fronts per Phase-4 profile at the
      largest L over that at the smallest (3.3x apart), bootstrap over trajectories and snapshots, at least
      1.5 (the glossary: equal counts fail). Thick, k_on0 d/V = 0.06 (ED Fig. 3)"
    visible: true
    data: paper
  - id: fronts_growth_clearer_high_rate
    quote: "which is much clearer for higher k_on0 d/V"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
    rule: fronts_compare
    args:
      a:
        scene: thick_profiles_L
        where: {k_on0: 3}
      b:
        scene: thick_profiles_L
        where: {k_on0: 0.3}
      optional_scenes: [thick_fronts_L]
      measure: growth
      u_over_L: [0.2, 0.2667]
      needs:
        thick_fronts_L: *thick_fronts_L
    threshold: 2.0
    reading: "'which is much clearer for higher k_on0 d/V': the growth of the count (fronts at 1000 d over fronts at
      300 d) at k_on0 d/V = 0.6 over the same growth at 0.06 (ED Fig. 3), at least 2 ('much': a factor 2)"
    visible: true
    data: paper
  - id: front_spacing_thick
    quote: "the separation between neighboring adhesive fronts can be smaller than the size of an adhesive front"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
    rule: front_spacing
    args:
      scene: thick_profiles_L
      where: {k_on0: 3}
      optional_scenes: [thick_fronts_L]
      u_over_L: [0.2, 0.2667]
      static:
        scene: static_long_thick
        where: {k_on0: 0}
      extent: 0.05
      needs:
        thick_fronts_L: *thick_fronts_L
        static_long_thick: *static_long_thick
    threshold: 1.0
    reading: "'the separation between neighboring adhesive fronts can be smaller than the size of an adhesive front'
      (Fig. 4d-f): the smallest gap between neighbouring fronts over the static front's extent on the long
      thick interface, the least over snapshots, at most 1; 'can': holds if some snapshot has it"
    visible: false
    data: paper
  - id: slope_thick
    quote: "With the slope of a linear fitting curve for k_on0 d/V = 0.6 being 0.0037"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: number
    class: paper
    testable: true
    rule: slope
    args:
      scene: thick_L
      optional_scenes: [thick_L_long]
      quantity: F_S
      window: [100, 500]
      paper: 0.0037
    threshold: 0.3
    reading: "the stated slope at k_on0 d/V = 0.6, thick, over the window rule's 100-500 d; +-30 % as slope_thin"
    visible: true
    data: paper
  - id: front_size_value_thick
    quote: "the size of an adhesive front is estimated to be 270d"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: number
    class: paper
    testable: false
    why_not: "arithmetic on slope_thick (1 / 0.0037 = 270 d): it holds or fails with that slope and carries no information of its own"
  - id: front_size_thick
    quote: "270d, close to the simulated size of the single adhesive front without re-attachment displayed in Extended Data Figure 2"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
    rule: front_size
    args:
      scene: thick_L
      window: [100, 500]
      static:
        scene: static_long_thick
        where: {k_on0: 0}
      extent: 0.05
      min_margin: 270
      needs:
        static_long_thick: *static_long_thick
    threshold: 0.3
    reading: "'close to the simulated size of the single adhesive front without re-attachment': 1 / slope (the slope
      row's fit) over the single static front's extent, the extent defined here before it is measured on a
      long interface: the tip plus the contiguous tail in which the spring force stays >= 0.05 f_b (the fronts
      table's front_length_max, frontpile.analysis.fronts), read at k_on0 = 0 in Phase 2 on an interface long
      enough that the attached part ahead of the front's end is at least the paper's front size (min_margin),
      so the interface's end does not cut the front short; the snapshot with the largest margin is read;
      'close to' within 30 % (glossary). Thick: the context row showed the static front at L = 300 d beside 1
      / slope (visible), but there the extent follows the attached length of the interface: hence the long
      interface"
    visible: true
    data: paper
  - id: thick_like_thin
    quote: "These findings on relatively thick elastic solids align closely with the observations made in relatively thin elastic solids, indicating their general applicability to elastic solids."
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: comparison
    class: paper
    testable: false
    why_not: "a summary of the thick rows against the thin rows (each tested on its own) and a generalisation to elastic solids beyond the two strips the paper runs"
  # ========================================================================= Results: defects
  - id: single_front_defects_k0
    quote: "Without re-attachment/healing ..., there would still exist only a single adhesive front along the interface"
    where: "Results (Effect of adhesive defects, paragraph 1)"
    kind: shape
    class: paper
    testable: true
    rule: fronts_value
    args:
      scenes: [defects_thin_profiles, defects_thick_profiles]
      measure: single
      test: at_least
      needs:
        defects_thin_profiles: &defects_thin_profiles
          what: ED Fig. 4a's defect samples with Phase-2 profiles, no re-attachment
          params: {L: 3000, H: 100, k_on0: 0}
          points:
          - {defect_fraction: 0.1, defect_seed: 1}
          - {defect_fraction: 0.1, defect_seed: 2}
          - {defect_fraction: 0.1, defect_seed: 3}
          trajectories: 1
          u_max: 0.5
          record:
            profiles_at: [0.05, 0.1, 0.15, 0.2]
        defects_thick_profiles: &defects_thick_profiles
          what: ED Fig. 4b's defect samples with Phase-2 profiles, no re-attachment
          params: {L: 5000, H: 1000, k_on0: 0}
          points:
          - {defect_fraction: 0.1, defect_seed: 1}
          - {defect_fraction: 0.1, defect_seed: 2}
          - {defect_fraction: 0.1, defect_seed: 3}
          trajectories: 1
          u_max: 0.3
          record:
            profiles_at: [0.01, 0.02, 0.03, 0.05]
    threshold: 1.0
    reading: "'there would still exist only a single adhesive front' on the defected interface without re-attachment:
      the share of its Phase-2 profiles (with attached springs) that hold exactly one front, every one"
    visible: false
    data: paper
  - id: defects
    quote: "the frictional force for the interface with adhesive defects would not be over that without defects in Extended Data Figure 4"
    where: "Results (Effect of adhesive defects, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
    rule: defects
    args:
      scenes: [defects_thin, defects_thick]
      clean: {defect_fraction: 0}
      defected: {defect_fraction: 0.1}
      quantity: F_max
      table: summary
      over: max
    threshold: 1.0
    reading: "'the frictional force for the interface with adhesive defects would not be over that without defects'
      (k_on0 = 0): the largest defected sample's F_max over the defect-free F_max, at most 1 (deterministic;
      'not over' is each sample, so the largest is read; round-off aside, 1 + 1e-6)"
    visible: true
    data: paper
  - id: defects_kon_multiple_fronts
    quote: "with random healing ..., there would exist multiple regions of adhesive fronts backing up each other along the interface with adhesive defects"
    where: "Results (Effect of adhesive defects, paragraph 1)"
    kind: shape
    class: paper
    testable: true
    rule: fronts_value
    args:
      scene: defects_kon_thin
      where: {defect_fraction: 0.1}
      u_over_L: [0.8, 1.0]
      measure: count
      test: at_least
      needs:
        defects_kon_thin: &defects_kon_thin
          what: defects with re-attachment (k_on0 d/V = 0.6), thin, L = 300 d, the defect samples of defects_thin
          params: {L: 3000, H: 100, k_on0: 3}
          points:
          - {defect_fraction: 0}
          - {defect_fraction: 0.1, defect_seed: 1}
          - {defect_fraction: 0.1, defect_seed: 2}
          - {defect_fraction: 0.1, defect_seed: 3}
          trajectories: 20
          u_max: 1.0
          record:
            profiles_at: [0.8, 0.9, 1.0]
    threshold: 2
    reading: "'there would exist multiple regions of adhesive fronts ... along the interface with adhesive defects'
      with healing: mean fronts per Phase-4 profile over the three defect samples, at least 2 ('multiple');
      'backing up each other' is interpretation"
    visible: false
    data: paper
  - id: defects_kon_much_higher
    quote: "leading to a much higher adhesive frictional force, which is consistent with results above"
    where: "Results (Effect of adhesive defects, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
    rule: compare
    args:
      a:
        scene: defects_kon_thin
        where: {defect_fraction: 0.1}
      b:
        scene: defects_thin
        where: {defect_fraction: 0.1}
      pair_by: [defect_seed]
      quantity: F_max
      table: summary
      needs:
        defects_kon_thin: *defects_kon_thin
    threshold: 2.0
    reading: "'leading to a much higher adhesive frictional force': than the defected interface without healing of the
      sentence before; F_max with re-attachment (k_on0 d/V = 0.6) over F_max without, the same defect samples,
      thin L = 300 d, at least 2 ('much': a factor 2); F_max because without healing only the Phase-2 peak
      exists"
    visible: false
    data: paper
  # ========================================================================= Results: velocity
  - id: velocity_is_rate
    quote: "lower sliding velocities would be equivalent to higher re-attachment/healing rates"
    where: "Results (Effect of sliding velocities, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
    rule: rate_equivalence
    args:
      a:
        scene: velocity_equiv
        where:
          V: [15, 30, 150, 300]
      b:
        scene: thin_kon
        where:
          k_on0: [10, 5, 1, 0.5]
      pair_by: kdv
      quantity: F_S
      needs:
        velocity_equiv: &velocity_equiv
          what: velocities whose k_on0 d / V equals a thin_kon point's (V = 15, 30, 150, 300 <-> k_on0 = 10, 5,
            1, 0.5)
          params: {L: 1500, H: 100, k_on0: 3}
          grid:
            V: [15, 30, 150, 300]
          trajectories: 100
    threshold: 0.05
    reading: "'lower sliding velocities would be equivalent to higher re-attachment/healing rates': F_S at (k_on0 = 3
      /s, V) over F_S at (k_on0 = 3 x 50 / V, V = 50 nm/s), equal k_on0 d / V, the worst of the four pairs
      within 5 % (an equivalence the model is built to hold: time enters only through u = V t and the rates;
      the seeds differ, so the two are independent samples). velocity's V = 50 point is thin_kon's k_on0 = 3
      point itself (the same seeds), which tests nothing: hence the scene velocity_equiv"
    visible: false
    data: paper
  - id: velocity_area
    quote: "upon which a larger number of adhesive elements can heal after detachment"
    where: "Results (Effect of sliding velocities, paragraph 1)"
    kind: trend
    class: paper
    testable: true
    rule: monotone
    args: {scene: velocity, x: V, quantity: A_mean, sign: -1}
    threshold: 0.5
    reading: "'a larger number of adhesive elements can heal after detachment' at lower V: the mean attached length in
      steady sliding (A_mean) falls with V, Kendall's tau at least 0.5 (the glossary's trend)"
    visible: true
    data: paper
  - id: velocity
    quote: "slower sliding velocities would induce higher adhesive frictional forces along an interface, as demonstrated in our analysis shown in Fig. 5a"
    where: "Results (Effect of sliding velocities, paragraph 1)"
    kind: trend
    class: paper
    testable: true
    rule: monotone
    args: {scene: velocity, x: V, quantity: F_S, sign: -1}
    threshold: 0.5
    reading: "'slower sliding velocities would induce higher adhesive frictional forces' (Fig. 5a): F_S falls with V,
      Kendall's tau at least 0.5; by velocity_is_rate the statement is one about k_on0 d / V (its points are
      thin_kon's rates 3 ... 0.12 at k_on0 = 3 /s), so it repeats fs_grows_kon_thin's trend unless that
      equivalence fails"
    visible: true
    data: paper
  - id: velocity_area_not_enough
    quote: "contact area alone cannot fully elucidate the variations in adhesive frictional forces at different sliding velocities"
    where: "Results (Effect of sliding velocities, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
    rule: compare
    args:
      a:
        scene: velocity
        where: {V: 10}
      b:
        scene: velocity
        where: {V: 250}
      quantity: F_mean_per_A_mean
      table: summary
      symmetric: true
    threshold: 1.1
    reading: "'contact area alone cannot fully elucidate the variations in adhesive frictional forces at different
      sliding velocities': the force per attached length (F_mean / A_mean, the same u >= 0.5 L window) at the
      slowest V over the fastest, either way (the larger of the ratio and its inverse), at least 1.1 ('cannot
      elucidate': a change of 10 %; within it force would follow area)"
    visible: true
    data: paper
  - id: velocity_fronts
    quote: "adhesive forces along the interface are also redistributed, leading to the buildup of multiple adhesive fronts that significantly impact adhesive frictional force ... as sliding velocity changes"
    where: "Results (Effect of sliding velocities, paragraph 1)"
    kind: trend
    class: paper
    testable: true
    rule: monotone
    args:
      scene: velocity_profiles
      x: V
      quantity: n_fronts
      table: fronts
      sign: -1
      u_over_L: [1.0, 1.4]
      needs:
        velocity_profiles: &velocity_profiles
          what: Fig. 5a's velocities with Phase-4 profiles
          params: {L: 1500, H: 100, k_on0: 3}
          grid:
            V: [10, 50, 250]
          trajectories: 20
          record:
            profiles_at: [1.0, 1.2, 1.4]
    threshold: 0.5
    reading: "'the buildup of multiple adhesive fronts ... as sliding velocity changes': fronts per Phase-4 profile
      fall with V, Kendall's tau at least 0.5; 'significantly impact adhesive frictional force' is
      interpretation"
    visible: false
    data: paper
  # ================================================================ Results: a general law
  - id: law_backing_up
    quote: "the backing up of multiple adhesive fronts ... contributes to the linear growth in the adhesive frictional force with interface size, significantly aligning with experimental findings"
    where: "Results (A general law of the adhesive friction, paragraph 1)"
    kind: trend
    class: paper
    testable: false
    why_not: "interpretation (a cause of the linear law) and a comparison with experiments outside the model; the law itself is fs_linear_thin, the additive reading general_law_product"
  - id: general_law_product
    quote: "the shear-off force of an adhesive interface can be given by F_s = rho F_A A_0"
    where: "Results (A general law of the adhesive friction, paragraph 1)"
    kind: number
    class: paper
    testable: true
    rule: general_law
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      summary_scene: thin_L
      where: {k_on0: 3}
      u_over_L: [0.8, 1.0]
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 0.3
    reading: "'F_s = rho F_A A_0': F_S over (mean fronts per Phase-4 profile x mean force per front), the worst over
      the sizes, within 30 % ('can be given by' an estimate: the glossary's 'close to'), at k_on0 d/V = 0.6.
      Thin, L = 150-500 d; the extended run's census in docs/findings.md showed the share of the force in
      fronts"
    visible: true
    data: paper
  - id: general_law_product_thick
    quote: "the shear-off force of an adhesive interface can be given by F_s = rho F_A A_0"
    where: "Results (A general law of the adhesive friction, paragraph 1)"
    kind: number
    class: paper
    testable: true
    rule: general_law
    args:
      scene: thick_profiles_L
      optional_scenes: [thick_fronts_L]
      summary_scene: thick_L
      where: {k_on0: 3}
      u_over_L: [0.2, 0.2667]
      needs:
        thick_fronts_L: *thick_fronts_L
    threshold: 0.3
    reading: "'F_s = rho F_A A_0': F_S over (mean fronts per Phase-4 profile x mean force per front), the worst over
      the sizes, within 30 % ('can be given by' an estimate: the glossary's 'close to'), at k_on0 d/V = 0.6.
      Thick, L = 300-500 d (thick_L's sizes with profiles)"
    visible: false
    data: paper
  - id: general_law_density_constant
    quote: "rho is the average area density of the adhesive fronts piling up along the interface"
    where: "Results (A general law of the adhesive friction, paragraph 1)"
    kind: trend
    class: paper
    testable: true
    rule: fronts_trend
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      measure: density
      u_over_L: [0.8, 1.0]
      trend: constant
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 0.3
    reading: "'rho is the average area density of the adhesive fronts': a law linear in A_0 needs a density that does
      not depend on it; fronts per length at the largest L over at the smallest, within 30 % of 1 ('close
      to'); thin, k_on0 d/V = 0.6; the extended run's census in docs/findings.md showed fronts per length
      against L"
    visible: true
    data: paper
  - id: general_law_density_constant_thick
    quote: "rho is the average area density of the adhesive fronts piling up along the interface"
    where: "Results (A general law of the adhesive friction, paragraph 1)"
    kind: trend
    class: paper
    testable: true
    rule: fronts_trend
    args:
      scene: thick_profiles_L
      optional_scenes: [thick_fronts_L]
      where: {k_on0: 3}
      measure: density
      u_over_L: [0.2, 0.2667]
      trend: constant
      needs:
        thick_fronts_L: *thick_fronts_L
    threshold: 0.3
    reading: "as general_law_density_constant, thick, k_on0 d/V = 0.6, L = 300-1000 d: fronts per length at the
      largest L over at the smallest within 30 % of 1"
    visible: false
    data: paper
  - id: general_law_force_constant
    quote: "F_A the average frictional force generated within a single adhesive front"
    where: "Results (A general law of the adhesive friction, paragraph 1)"
    kind: trend
    class: paper
    testable: true
    rule: fronts_trend
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      measure: force
      u_over_L: [0.8, 1.0]
      trend: constant
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 0.3
    reading: "'F_A the average frictional force generated within a single adhesive front': a law linear in A_0 needs a
      force per front that does not depend on it; the force a front carries at the largest L over at the
      smallest, within 30 % of 1 ('close to'); thin, k_on0 d/V = 0.6; the extended run's census in
      docs/findings.md showed the force per front against L"
    visible: true
    data: paper
  - id: general_law_force_constant_thick
    quote: "F_A the average frictional force generated within a single adhesive front"
    where: "Results (A general law of the adhesive friction, paragraph 1)"
    kind: trend
    class: paper
    testable: true
    rule: fronts_trend
    args:
      scene: thick_profiles_L
      optional_scenes: [thick_fronts_L]
      where: {k_on0: 3}
      measure: force
      u_over_L: [0.2, 0.2667]
      trend: constant
      needs:
        thick_fronts_L: *thick_fronts_L
    threshold: 0.3
    reading: "as general_law_force_constant, thick, k_on0 d/V = 0.6, L = 300-1000 d"
    visible: false
    data: paper
  - id: general_law_rate_dependence
    quote: "both of which are expected to depend on the re-attachment/healing rate and the sliding velocities"
    where: "Results (A general law of the adhesive friction, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
    rule: fronts_compare
    args:
      a:
        scene: thin_profiles_L
        where: {k_on0: 3}
      b:
        scene: thin_profiles_L
        where: {k_on0: 0.3}
      optional_scenes: [thin_fronts_L]
      measure: force_density
      u_over_L: [0.8, 1.0]
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 1.1
    reading: "'both of which are expected to depend on the re-attachment/healing rate and the sliding velocities': rho
      F_A (the force in fronts per length) at k_on0 d/V = 0.6 over at 0.06, at least 1.1 ('depends': a change
      of 10 %; the direction is Fig. 2's, a lower rate giving less); the velocity half follows by
      velocity_is_rate"
    visible: false
    data: paper
  - id: area_in_motion
    quote: "the interface size corresponds to the real contact area at rest, which differs from the real contact area in motion"
    where: "Results (A general law of the adhesive friction, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
    rule: contact_area
    args: {scene: thin_L, part: share, quantity: A_mean, over: max, test: at_most}
    threshold: 0.9
    reading: "'the real contact area at rest ... differs from the real contact area in motion': the mean attached
      length in steady sliding (A_mean, u >= 0.5 L) over A_0 = L at every size of thin_L (the largest over
      sizes), at most 0.9 ('differs': at least 10 % below; within 10 % would be indistinguishable)"
    visible: true
    data: paper
  - id: area_evolves
    quote: "The latter continues to evolve during sliding, as revealed in our analysis."
    where: "Results (A general law of the adhesive friction, paragraph 1)"
    kind: shape
    class: paper
    testable: true
    rule: contact_area
    args:
      scene: velocity
      where: {V: 50}
      part: range
    threshold: 0.1
    reading: "'continues to evolve during sliding': over Phase 4 of each curve (velocity's V = 50 nm/s point is thin,
      L = 150 d, k_on0 d/V = 0.6, with 100 stored curves) the range of A, (max - min) over its mean, at least
      0.1 (a change the glossary does not call indistinguishable), mean over trajectories"
    visible: false
    data: paper
  # ============================================================================== Discussions
  - id: stick_slip_from_healing
    quote: "the stick-slip phenomenon arises along the interface due to re-attachment/healing of detached adhesive elements"
    where: "Discussions (paragraph 1)"
    kind: comparison
    class: paper
    testable: true
    rule: stick_slip
    args:
      scene: thin_kon
      part: contrast
      a: {k_on0: 0.05}
      b: {k_on0: 0}
    threshold: 0.9
    reading: "'the stick-slip phenomenon arises ... due to re-attachment/healing': the share of trajectories with a
      Phase-4 stick-slip peak at the smallest rate (k_on0 d/V = 0.01) minus that at k_on0 = 0, at least 0.9
      (present with healing, absent without)"
    visible: true
    data: paper
  - id: energy_stick_release_slip
    quote: "A significant amount of elastic energy is accumulated within the stick phase, which will be released during the slip phase."
    where: "Discussions (paragraph 1)"
    kind: shape
    class: paper
    testable: false
    why_not: "the run records forces, areas and profiles, not the strip's elastic energy, and 'significant' names no reference amount; a new engine output, outside what the tables hold"
  - id: noise_earthquakes
    quote: "Such a dynamic behavior might give rise to various issues in noise generation, earthquakes, etc."
    where: "Discussions (paragraph 1)"
    kind: shape
    class: paper
    testable: false
    why_not: "analogy (noise, earthquakes): a consequence outside the model"
  - id: self_healing_pulse
    quote: "as observed in earthquake rupture, the self-healing pulse of slips was suggested to lead to a large radiated energy of earthquakes"
    where: "Discussions (paragraph 1)"
    kind: shape
    class: paper
    testable: false
    why_not: "analogy to earthquake rupture (radiated energy): a quasi-static model radiates nothing"
  - id: incremental_slips
    quote: "small incremental slips occur during both the stick phase and the slip phase in the frictional adhesion"
    where: "Discussions (paragraph 2)"
    kind: shape
    class: paper
    testable: true
    rule: incremental_slips
    args:
      scene: kymograph
      optional_scenes: [kymograph_exact]
      where:
        k_on0: [0.3, 3]
      prominence: 0.1
      needs:
        kymograph_exact: &kymograph_exact
          what: ED Fig. 5 over 10 trajectories with F(u) sampled densely enough to resolve single slips
          params: {L: 3000, H: 100}
          grid:
            k_on0: [0.3, 3]
          trajectories: 10
          u_max: 1.0
          record: {curves: true, curve_points: 20000, kymograph: 200}
    threshold: 0.5
    reading: "'small incremental slips occur during both the stick phase and the slip phase' (ED Fig. 5): the share of
      stick phases holding a force drop smaller than 0.1 F_0T (the peak finder's prominence) and the share of
      slips made of more than one drop, the smaller of the two at least 0.5 ('occur' as a rule in both phases,
      not once); the kymograph's 2000-point curve may hide drops, the overlay's densely sampled curves resolve
      them"
    visible: false
    data: paper
  - id: slip_scales
    quote: "these small incremental slips can be due to the breaking of individual adhesive bonds, a single adhesive front, or a bunch of adhesive fronts, etc., which are apparently of different time scales and size scales"
    where: "Discussions (paragraph 2)"
    kind: shape
    class: paper
    testable: true
    rule: slip_scales
    args:
      scene: kymograph_exact
      where:
        k_on0: [0.3, 3]
      needs:
        kymograph_exact: *kymograph_exact
    threshold: 10
    reading: "'breaking of individual adhesive bonds, a single adhesive front, or a bunch of adhesive fronts ... of
      different size scales': the Phase-4 force drops (each contiguous slip of the densely sampled curve) span
      at least a factor 10 between their 5th and 95th percentiles ('different scales': an order of magnitude,
      from one bond's ~f_b to a front's ~F_0T); the 'time scales' half is not testable in a quasi-static model
      (every slip takes no time)"
    visible: false
    data: overlay:config/claims_extra.yaml
  - id: sites_grow_into_fronts
    quote: "discrete tiny adhesive sites along the interface can grow into relatively large adhesive fronts and sequentially pile up accompany these incremental slips"
    where: "Discussions (paragraph 2)"
    kind: shape
    class: paper
    testable: true
    rule: cluster_growth
    args:
      scene: kymograph
      optional_scenes: [kymograph_exact]
      where: {k_on0: 3}
      seed_springs: 3
      front_springs: 10
      needs:
        kymograph_exact: *kymograph_exact
    threshold: 1
    reading: "'discrete tiny adhesive sites ... can grow into relatively large adhesive fronts': in the kymograph's
      Phase-4 snapshots, the number a trajectory holds of clusters of re-attached springs born at most 3
      springs wide that later belong to a front of at least 10 springs (>= 0.05 f_b), at least 1 ('can': seen
      in each trajectory)"
    visible: false
    data: paper
  - id: afterslips_aftershocks
    quote: "These insights ... might help elucidate the connections between after slips detected via geodetic techniques and aftershocks"
    where: "Discussions (paragraph 2)"
    kind: shape
    class: paper
    testable: false
    why_not: "analogy (after slips, aftershocks, earthquake prediction): outside the model"
  - id: pretension
    quote: "the random re-attachment/healing of broken adhesive elements at a high healing rate can effectively induce substantial pretension within an elastic solid"
    where: "Discussions (paragraph 3)"
    kind: comparison
    class: paper
    testable: true
    rule: exceeds
    args:
      scene: thin_kon
      where: {k_on0: 3}
      quantity: F_mean
      per_F0T: true
    threshold: 1.0
    reading: "'at a high healing rate can effectively induce substantial pretension within an elastic solid' (Figs.
      2-3): the tension the strip holds in steady sliding, the Phase-4 mean grip force F_mean over F_0T at
      k_on0 d/V = 0.6, at least 1 ('substantial' read as the whole force a single front holds)"
    visible: true
    data: paper
  - id: gecko_spatula
    quote: "which shares significant similarities with the behavior of a spatula pad interacting with surfaces through van der Waals forces"
    where: "Discussions (paragraph 3)"
    kind: shape
    class: paper
    testable: false
    why_not: "analogy to the gecko's spatula pad: outside the model"
  - id: gecko_pretension
    quote: "our current analysis suggests that the establishment of high pretension within a spatula pad is indeed achievable and can be robust"
    where: "Discussions (paragraph 3)"
    kind: shape
    class: paper
    testable: false
    why_not: "a conclusion about gecko spatula pads: outside the model"
  - id: bell_stick_slip
    quote: "the adhesive frictional force still appears to be stick and slip"
    where: "Discussions (paragraph 4)"
    kind: shape
    class: paper
    testable: true
    rule: stick_slip
    args: {scene: bell_E, part: present, over: min}
    threshold: 0.9
    reading: "'the adhesive frictional force still appears to be stick and slip' under Bell breaking (Fig. 5b): at
      every point of bell_E the share of trajectories with a Phase-4 stick-slip peak (slip >= 0.1 F_0T), at
      least 0.9"
    visible: true
    data: paper
  - id: bell_soft_higher
    quote: "the adhesive frictional force of softer solids can be higher than that of stiffer solids"
    where: "Discussions (paragraph 4)"
    kind: comparison
    class: paper
    testable: true
    rule: compare
    args:
      a:
        scene: bell_E
        where: {E: 1}
      b:
        scene: bell_E
        where: {E: 25}
      pair_by: [k_on0, k_off0]
      over: max
      quantity: F_mean
      table: summary
    threshold: 1.0
    reading: "'the adhesive frictional force of softer solids can be higher than that of stiffer solids': the mean
      Phase-4 force (the level of Fig. 5b's curves, in pN, not over F_0T) of the softest solid (E = 1 MPa)
      over the stiffest (25 MPa) at the same rates, the largest over the four rate points, at least 1 ('can be
      higher': at some rates)"
    visible: true
    data: paper
  - id: bell_soft_depends_kon
    quote: "depending on both the re-attachment rate and the breaking rate"
    where: "Discussions (paragraph 4)"
    kind: comparison
    class: paper
    testable: true
    rule: compare
    args:
      a:
        scene: bell_E
        where: {k_on0: 3}
      b:
        scene: bell_E
        where: {k_on0: 0.3}
      pair_by: [k_off0]
      of: soft_over_stiff
      soft: {E: 1}
      stiff: {E: 25}
      over: max
      symmetric: true
      quantity: F_mean
      table: summary
    threshold: 1.1
    reading: "'depending on ... the re-attachment rate': the soft-over-stiff ratio of F_mean (E = 1 over 25 MPa) at
      k_on0 = 3 /s over that at 0.3 /s, same k_off0, either way, the larger over the two k_off0, at least 1.1
      ('depends': a change of 10 %)"
    visible: true
    data: paper
  - id: bell_soft_depends_koff
    quote: "depending on both the re-attachment rate and the breaking rate"
    where: "Discussions (paragraph 4)"
    kind: comparison
    class: paper
    testable: true
    rule: compare
    args:
      a:
        scene: bell_E
        where: {k_off0: 1}
      b:
        scene: bell_E
        where: {k_off0: 0.1}
      pair_by: [k_on0]
      of: soft_over_stiff
      soft: {E: 1}
      stiff: {E: 25}
      over: max
      symmetric: true
      quantity: F_mean
      table: summary
    threshold: 1.1
    reading: "'depending on ... the breaking rate': the soft-over-stiff ratio of F_mean at k_off0 = 1 /s over that at
      0.1 /s, same k_on0, either way, the larger over the two k_on0, at least 1.1"
    visible: true
    data: paper
  - id: fs_linear_bell
    quote: "The shear-off force still linearly increases with the size of the interface in Fig. 5c."
    where: "Discussions (paragraph 4)"
    kind: trend
    class: paper
    testable: true
    rule: linear
    args:
      scene: bell_L
      quantity: F_S
      lower: [50, 100]
      upper: [100, 300]
    threshold: 0.7
    reading: "'linear' (the glossary): the slope of F_S / F_0T against L / d over the upper part of the window at
      least 0.7x the slope over the lower part, intervals by bootstrap over trajectories at each L; a straight
      line gives 1, a concave law less, the logarithm of L about 0.3-0.5. Window: the thin one (50-300 d:
      bell_L runs thin_L's sizes), split at 100 d as fs_linear_thin"
    visible: true
    data: paper
  - id: bell_substantial_forces
    quote: "we also observe substantial adhesive forces along the entire interface in Fig. 5d, which are similar as found above"
    where: "Discussions (paragraph 4)"
    kind: shape
    class: paper
    testable: true
    rule: load_spread
    args:
      scene: bell_profiles
      optional_scenes: [bell_profiles_more]
      u_over_L: [0.6, 1.0]
      bins: 10
      level: 0.1
      needs:
        bell_profiles_more: &bell_profiles_more
          what: Fig. 5d's Bell profiles over 10 trajectories, L = 500 d
          params: {H: 100, breaking: bell, k_on0: 3, k_off0: 1, L: 5000}
          trajectories: 10
          u_max: 1.0
          record:
            profiles_at: [0.6, 0.8, 1.0]
    threshold: 0.8
    reading: "'substantial adhesive forces along the entire interface' under Bell breaking (Fig. 5d, L = 500 d): as
      abstract_substantial_forces, at least 8 of 10 tenths with a mean spring load >= 0.1 f_b; 'similar as
      found above' is that row's comparison"
    visible: false
    data: paper
  # ============================================================================ Fig. 5 caption
  - id: caption5_soft_higher
    quote: "the adhesive frictional force of softer solids can be higher than that of stiffer solids, depending on both the re-attachment rate and the breaking rate (b)"
    where: "Fig. 5b caption"
    kind: comparison
    class: paper
    testable: true
    repeats: bell_soft_higher
    rule: compare
    args:
      a:
        scene: bell_E
        where: {E: 1}
      b:
        scene: bell_E
        where: {E: 25}
      pair_by: [k_on0, k_off0]
      over: max
      quantity: F_mean
      table: summary
    threshold: 1.0
    reading: "the same statement as bell_soft_higher in other words, read the same way (its reading)"
    visible: true
    data: paper
  - id: caption5_linear
    quote: "the shear off force linearly increases with the size of interface (c)"
    where: "Fig. 5c caption"
    kind: trend
    class: paper
    testable: true
    repeats: fs_linear_bell
    rule: linear
    args:
      scene: bell_L
      quantity: F_S
      lower: [50, 100]
      upper: [100, 300]
    threshold: 0.7
    reading: "the same statement as fs_linear_bell in other words, read the same way (its reading)"
    visible: true
    data: paper
  - id: caption5_substantial_forces
    quote: "and substantial adhesive forces can exist along the entire interface"
    where: "Fig. 5d caption"
    kind: shape
    class: paper
    testable: true
    repeats: bell_substantial_forces
    rule: load_spread
    args:
      scene: bell_profiles
      optional_scenes: [bell_profiles_more]
      u_over_L: [0.6, 1.0]
      bins: 10
      level: 0.1
      needs:
        bell_profiles_more: *bell_profiles_more
    threshold: 0.8
    reading: "the same statement as bell_substantial_forces in other words, read the same way (its reading)"
    visible: false
    data: paper
  # =============================================================================== Conclusion
  - id: conclusion_exceeds_fracture
    quote: "We find that the calculated friction force can exceed the predictions of fracture theory."
    where: "Conclusion"
    kind: comparison
    class: paper
    testable: true
    repeats: abstract_exceeds_fracture
    rule: exceeds
    args:
      scene: thin_L
      where: {L: 150}
      quantity: F_S
      per_F0T: true
    threshold: 1.0
    reading: "'can exceed' without 'significantly': a plain excess, F_S / F_0T >= 1.0 (the glossary's plain
      comparison)"
    visible: true
    data: paper
  - id: conclusion_multiple_fronts
    quote: "we have identified multiple adhesive fronts that closely pile up along the interface"
    where: "Conclusion"
    kind: shape
    class: paper
    testable: true
    repeats: abstract_multiple_fronts
    rule: fronts_value
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      u_over_L: [0.8, 1.0]
      measure: count
      test: at_least
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 2
    reading: "the same statement as abstract_multiple_fronts in other words, read the same way (its reading)"
    visible: true
    data: paper
  - id: conclusion_similar_profiles
    quote: "These regions can exhibit similar force profiles"
    where: "Conclusion"
    kind: shape
    class: paper
    testable: true
    repeats: abstract_similar_profiles
    rule: fronts_similar
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      u_over_L: [0.8, 1.0]
      measure: force
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 0.3
    reading: "'can exhibit similar force profiles': as abstract_similar_profiles (the mean over profiles, which 'can'
      does not weaken: a possibility seen in a typical profile)"
    visible: false
    data: paper
  - id: conclusion_fronts_grow
    quote: "their quantity appears to increase with the size of the interface"
    where: "Conclusion"
    kind: trend
    class: paper
    testable: true
    repeats: fronts_grow_with_L
    rule: fronts_trend
    args:
      scene: thin_profiles_L
      optional_scenes: [thin_fronts_L]
      where: {k_on0: 3}
      measure: count
      u_over_L: [0.8, 1.0]
      trend: grows
      needs:
        thin_fronts_L: *thin_fronts_L
    threshold: 1.5
    reading: "the same statement as fronts_grow_with_L in other words, read the same way (its reading)"
    visible: true
    data: paper
  - id: conclusion_linear
    quote: "this increase leads to a linear growth in the calculated shear-off force with the size of the interface"
    where: "Conclusion"
    kind: trend
    class: paper
    testable: true
    repeats: fs_linear_thin
    rule: linear
    args:
      scene: thin_L
      quantity: F_S
      lower: [50, 100]
      upper: [100, 300]
    threshold: 0.7
    reading: "the same statement as fs_linear_thin in other words, read the same way (its reading)"
    visible: true
    data: paper
  - id: conclusion_breaks_size_limit
    quote: "which apparently breaks the size limit dictated by the classical fracture theory"
    where: "Conclusion"
    kind: shape
    class: paper
    testable: false
    why_not: "interpretation against fracture theory's size limit, as intro_breaks_size_limit; the measurable parts are abstract_exceeds_fracture and fs_linear_thin"
  # ================================================================================== Methods
  - id: linear_spring_generality
    quote: "we simplify each adhesive element as a linear spring in our analysis without losing its generality"
    where: "Methods (paragraph 1)"
    kind: shape
    class: paper
    testable: false
    why_not: "a claim of generality over adhesive-element laws: this model has linear springs only, so no run compares another law"
  - id: fig6_generality
    quote: "Without losing generality, each adhesive element is simplified as a linear spring."
    where: "Fig. 6a caption"
    kind: shape
    class: paper
    testable: false
    why_not: "the Methods' generality claim again (linear_spring_generality): this model has linear springs only"
    repeats: linear_spring_generality
  - id: kramers_generality
    quote: "Without losing its generality, k_on is assumed to follow the Kramer's law"
    where: "Methods (paragraph 3)"
    kind: shape
    class: paper
    testable: false
    why_not: "a claim of generality over re-attachment laws: this model has the Kramers rate only (its three energies dU are options of the same law)"
  - id: fe_mc_method
    quote: "The model is simulated with the coupled Finite Element Analysis and the Monte Carlo method."
    where: "Methods (paragraph 4)"
    kind: shape
    class: paper
    testable: false
    why_not: "a claim about the authors' FE + Monte Carlo scheme at fixed time steps, which this model's event-driven engine does not contain (the fixed-step scheme is a baseline compared in the bench's dt study, not a paper claim)"
  - id: fe_each_step
    quote: "the deformation and the force within the model are calculated with Finite Element Analysis at each time step"
    where: "Methods (paragraph 4)"
    kind: shape
    class: paper
    testable: false
    why_not: "about the authors' fixed-step scheme, not the model's behaviour; this engine solves exactly between events"
  - id: mc_next_step
    quote: "the Monte Carlo method will be employed to determine where and when a detached adhesive spring would randomly re-attach/heal to the rigid surface at the next time step"
    where: "Methods (paragraph 4)"
    kind: shape
    class: paper
    testable: false
    why_not: "about the authors' Monte Carlo step, not the model's behaviour; this engine draws attachment times from the exact integrated hazard"
  - id: trajectories_stick_slip
    quote: "we run simulations ... for 100 trajectories and also ensure the occurrence of at least one stick-slip event within each trajectory"
    where: "Methods (paragraph 4)"
    kind: number
    class: requirement
    testable: true
    rule: stick_slip
    args:
      scenes: [thin_L, thick_L]
      part: present
      over: min
    threshold: 1.0
    reading: "the Methods' requirement 'ensure the occurrence of at least one stick-slip event within each trajectory'
      for the thin and thick shear-off forces: in every point of thin_L and thick_L the share of trajectories
      with a Phase-4 peak, 1 (each one); the batch does not force it (min_phase4_peaks is 0)"
    visible: true
    data: paper
