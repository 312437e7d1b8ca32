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
#   visible   true: the outcome could be read off tables that existed when the rule was written
#             (the paper run's summaries, curves and profiles, and docs/findings.md)
#   data      paper (make paper produces it) | overlay:config/claims_extra.yaml (a scene make paper
#             does not run; args.needs describes it; its rows are "not run" in a plain make paper)
#
# Units in args: sizes (L, windows) in d; k_on0 in 1/s (the config's; k_on0 d / V = k_on0 / 5 at
# V = 50 nm/s, d = 10 nm); forces in pN unless per_F0T. `where` selects points by parameter values.
#
# How the paper's words become thresholds (one reading for each word, used wherever it stands):
#   "linear"                the slope over the upper part of the size window at least 0.7x the
#                           slope over the lower part (the two parts share the size nearest the
#                           geometric mean of the window's ends); a straight line gives 1, the
#                           logarithm of L over a 10x window about 0.3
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
#                           (2-4 % at 100 trajectories)
#   "much higher", "by a large margin"  at least a factor 2
#   "aligning closely", "indistinguishable", "equivalent"  within 10 % (0.05 for an equivalence the
#                           model is built to hold)
#   "close to", "similar"   within 30 % (the paper's own front sizes rest on a rough assumption)
#   "multiple", "two"       at least 2 fronts; "several" at least 3
#   "a small number / portion"  at most a quarter of the interface's springs
#   "a significant / large portion", "substantial ... along the entire interface"  at least half
#   "can", "may" (a possibility)  holds if it is seen in the stated share of snapshots or points
#
# Sentences not classified, because they speak of other work, define the model or name a panel:
# the introduction's background (Amontons' law, Bowden and Tabor, the flaw tolerance theory, the
# authors' earlier results on defects and hierarchical structures), the experiments the paper cites
# (adhesive friction linear in contact area; incremental slips in tapes and blocks), the model's
# definition (springs, Kramers' and Bell's laws, the initial state, A_0 = L x unit width, the
# definitions of F_S, F_s, F_P and A), the parameter lists (captions' H, L and k_on0 d / V, Extended
# Data Table 1, whose values config/config.yaml's `model` repeats) and the captions that only name
# panels (Figs. 1-4 and 6, Extended Data Figs. 1-5). Fig. 5's caption states results; its clauses
# are entries below. The text's H/d = 300 for thick solids disagrees with Fig. 3's and 4's
# captions (H = 100 d); the project follows the captions (docs/model.md).
version: 1
claims:
  # =================================================================================== Abstract
  - id: abstract_exceeds_fracture
    quote: "the shear-off force of the interface can significantly exceed predictions made by the fracture theory"
    where: "Abstract"
    kind: comparison
    class: paper
    testable: true
  - id: abstract_substantial_forces
    quote: "with substantial adhesive forces distributed across the entire interface"
    where: "Abstract"
    kind: shape
    class: paper
    testable: true
  - id: abstract_multiple_fronts
    quote: "we identify multiple adhesive fronts closely aligning along the interface"
    where: "Abstract"
    kind: shape
    class: paper
    testable: true
  - id: abstract_similar_profiles
    quote: "exhibiting similar force profiles"
    where: "Abstract"
    kind: shape
    class: paper
    testable: true
  - id: abstract_fronts_grow
    quote: "the number of these regions seems to generally increase with the interface size"
    where: "Abstract"
    kind: trend
    class: paper
    testable: true
  - id: abstract_linear
    quote: "resulting in a linear rise in the calculated shear-off force with interface size"
    where: "Abstract"
    kind: trend
    class: paper
    testable: true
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
  - id: intro_substantial_forces
    quote: "we observe substantial adhesive forces acting across the entire interface"
    where: "Introduction (paragraph 4)"
    kind: shape
    class: paper
    testable: true
    repeats: abstract_substantial_forces
  - id: intro_multiple_fronts
    quote: "multiple adhesive fronts accumulating along the interface, exhibiting similar force profiles"
    where: "Introduction (paragraph 4)"
    kind: shape
    class: paper
    testable: true
    repeats: abstract_multiple_fronts
  - id: intro_fronts_grow
    quote: "The number of these regions generally increases with the size of the interface."
    where: "Introduction (paragraph 4)"
    kind: trend
    class: paper
    testable: true
    repeats: abstract_fronts_grow
  - id: intro_linear
    quote: "These adhesive fronts appear to support each other, leading to a linear growth in the calculated shear-off force with the contact area"
    where: "Introduction (paragraph 4)"
    kind: trend
    class: paper
    testable: true
    repeats: abstract_linear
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
  - id: phases_sequence
    quote: "In Phase 1, the frictional force steadily increases, reaching a peak value in Phase 2, followed by a decrease to zero in Phase 3, and eventually maintaining at zero in Phase 4."
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
  - id: area_drops_k0
    quote: "The real contact area ... gradually diminishes to zero within a relatively short shear displacement in Fig. 1b."
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
  - id: kendall
    quote: "The prediction from the Kendall model ... F_0T ... yields a value of 130 pN"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 1)"
    kind: number
    class: input
    testable: true
  - id: peak_no_reattachment
    quote: "the peak value of 140 pN obtained in our numerical simulation"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 1)"
    kind: number
    class: paper
    testable: true
  - id: peak_close_kendall
    quote: "which yields a value of 130 pN, aligning closely with the peak value of 140 pN"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
  - id: mesh_refinement
    quote: "(the model's own requirement: the peak without re-attachment moves by a percent or two under refinement; docs/model.md)"
    where: "Methods (paragraph 4)"
    kind: number
    class: requirement
    testable: true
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
  - id: phase4_nonzero_small_kon
    quote: "In Phase 4, the frictional force is no longer zero and exhibits fluctuation"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: shape
    class: paper
    testable: true
  - id: stick_slip_abrupt
    quote: "closely resemble the stick-slip phenomenon, where it generally increases during the \"stick\" phase and subsequently abruptly decreases during the \"slip\" phase"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: shape
    class: paper
    testable: true
  - id: fp_below_phase2
    quote: "the peak frictional force in Phase 4, denoted as F_P, is significantly lower than that in Phase 2"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: comparison
    class: paper
    testable: true
  - id: area_small_portion
    quote: "a small portion of adhesive springs attach to the substrate with its number fluctuating in Phase 4"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: number
    class: paper
    testable: true
  - id: peaks_grow_with_kon
    quote: "As k_on0 increases, the peak frictional force both in Phase 2 and Phase 4 increases."
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: trend
    class: paper
    testable: true
  - id: phase2_indistinct
    quote: "With further increase in k_on0, Phase 2 becomes indistinguishable"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: shape
    class: paper
    testable: true
  - id: phase4_fluctuations
    quote: "and the frictional force in Phase 4 displays significant fluctuations"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: shape
    class: paper
    testable: true
  - id: exceeds_kendall_margin
    quote: "during these fluctuations, the peak frictional force can exceed by a large margin the prediction provided by the classical Kendall model"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: comparison
    class: paper
    testable: true
  - id: exceeds_kendall
    quote: "when k_on0 d/V = 0.6, the former can surpass the latter by more than 200%"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: number
    class: paper
    testable: true
  - id: area_large_portion
    quote: "a large portion of springs attach to the substrate, although their number fluctuates"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: number
    class: paper
    testable: true
  - id: fs_grows_kon_thin
    quote: "we find that it generally increases with k_on0"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: trend
    class: paper
    testable: true
  - id: saturation_thin
    quote: "until it saturates at a large k_on0"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 2)"
    kind: trend
    class: paper
    testable: true
  - id: single_front_k0_thin
    quote: "When k_on0 = 0, only a single region of crack-like force profile, i.e., the adhesive front, is observed along the interface"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 3)"
    kind: shape
    class: paper
    testable: true
  - id: few_strained_k0_thin
    quote: "where only a small number of adhesive springs are strained, while the remaining adhesive springs exert no force"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 3)"
    kind: shape
    class: paper
    testable: true
  - id: two_fronts_close
    quote: "with a large k_on0 value, such as k_on0 d/V = 0.6, two regions of crack-like force profiles, i.e., two adhesive fronts, may emerge in close proximity"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 3)"
    kind: shape
    class: paper
    testable: true
  - id: strained_portion_thin
    quote: "Consequently, a significant portion of adhesive springs would experience strain along the interface"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 3)"
    kind: shape
    class: paper
    testable: true
  - id: much_higher_than_kendall
    quote: "resulting in a much higher frictional force than predicted by Kendall's model, despite non-uniform forces within the adhesive springs"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 3)"
    kind: comparison
    class: paper
    testable: true
  - id: fs_linear_thin
    quote: "In Fig. 1d, we observe that F_S appears to linearly increase with L."
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: trend
    class: paper
    testable: true
  - id: fronts_grow_with_L
    quote: "These figures reveal that the number of adhesive fronts generally increases with L."
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: trend
    class: paper
    testable: true
  - id: fronts_grow_with_L_low_rate
    quote: "These figures [Figs. 2a-f] reveal that the number of adhesive fronts generally increases with L."
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: trend
    class: paper
    testable: true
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
  - id: assumption_force_per_front_thin
    quote: "If the friction force generated within each adhesive front is assumed to be F_0T"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: number
    class: paper
    testable: true
  - id: assumption_no_gap_thin
    quote: "the size of each adhesive front equal and no gap exist between neighboring adhesive fronts for k_on0 d/V = 0.6"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: shape
    class: paper
    testable: true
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
  - id: fronts_density_rate_thin
    quote: "a lower reattachment rate can not only result in a reduced density of adhesive fronts along the interface"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: comparison
    class: paper
    testable: true
  - id: force_per_front_rate_thin
    quote: "but also decrease the frictional force induced within individual adhesive fronts"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: comparison
    class: paper
    testable: true
  - id: defects_generated
    quote: "Fig. 2 also indicates that adhesive defects would be generally generated even on an initially perfectly adhered interface"
    where: "Results (Adhesive friction of relatively thin elastic solids, paragraph 4)"
    kind: shape
    class: paper
    testable: true
  # ============================================== Results: relatively thick elastic solids (H = 100 d)
  - id: plateau_thick_k0
    quote: "The frictional force during Phase 2, denoted as F_0B, slightly varies in Fig. 3a when k_on0 = 0, due to the resulting minor bending"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
  - id: single_front_k0_thick
    quote: "In Extended Data Figure 2, only a single adhesive front exists along the interface when k_on0 = 0."
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
  - id: stick_slip_thick
    quote: "For non-zero k_on0, the frictional force in Phase 4 displays the stick-slip phenomenon."
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
  - id: fs_grows_kon_thick
    quote: "the peak frictional force, F_p, in Phase 4 shows a rising trend with k_on0"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: trend
    class: paper
    testable: true
  - id: saturation_thick
    quote: "until it reaches a saturation point at large k_on0"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: trend
    class: paper
    testable: true
  - id: fs_above_k0_thick
    quote: "which can be notably higher than the case without re-attachment"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
  - id: strained_portion_thick
    quote: "a significant proportion of adhesive springs along the interface experience strain for large values of k_on0"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
  - id: fs_linear_thick
    quote: "we find that the shear-off force exhibits a linear relationship with L in Fig. 3d"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: trend
    class: paper
    testable: true
  - id: fronts_grow_with_L_thick
    quote: "Figures. 4a-f and also Extended Data Figure 3 reveal that the number of adhesive fronts generally increases with L"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: trend
    class: paper
    testable: true
  - id: fronts_grow_with_L_thick_low_rate
    quote: "Extended Data Figure 3 reveal[s] that the number of adhesive fronts generally increases with L"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: trend
    class: paper
    testable: true
  - id: fronts_growth_clearer_high_rate
    quote: "which is much clearer for higher k_on0 d/V"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
  - id: front_spacing_thick
    quote: "the separation between neighboring adhesive fronts can be smaller than the size of an adhesive front"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: shape
    class: paper
    testable: true
  - id: slope_thick
    quote: "With the slope of a linear fitting curve for k_on0 d/V = 0.6 being 0.0037"
    where: "Results (Adhesive friction of relatively thick elastic solids, paragraph 1)"
    kind: number
    class: paper
    testable: true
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
  - id: defects
    quote: "the frictional force for the interface with adhesive defects would not be over that without defects in Extended Data Figure 4"
    where: "Results (Effect of adhesive defects, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
  - id: defects_kon_multiple_fronts
    quote: "with random healing ..., there would exist multiple regions of adhesive fronts backing up each other along the interface with adhesive defects"
    where: "Results (Effect of adhesive defects, paragraph 1)"
    kind: shape
    class: paper
    testable: true
  - id: defects_kon_much_higher
    quote: "leading to a much higher adhesive frictional force, which is consistent with results above"
    where: "Results (Effect of adhesive defects, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
  # ========================================================================= Results: velocity
  - id: velocity_is_rate
    quote: "lower sliding velocities would be equivalent to higher re-attachment/healing rates"
    where: "Results (Effect of sliding velocities, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
  - id: velocity_area
    quote: "upon which a larger number of adhesive elements can heal after detachment"
    where: "Results (Effect of sliding velocities, paragraph 1)"
    kind: trend
    class: paper
    testable: true
  - id: velocity
    quote: "slower sliding velocities would induce higher adhesive frictional forces along an interface, as demonstrated in our analysis shown in Fig. 5a"
    where: "Results (Effect of sliding velocities, paragraph 1)"
    kind: trend
    class: paper
    testable: true
  - id: velocity_area_not_enough
    quote: "contact area alone cannot fully elucidate the variations in adhesive frictional forces at different sliding velocities"
    where: "Results (Effect of sliding velocities, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
  - id: velocity_fronts
    quote: "adhesive forces along the interface are also redistributed, leading to the buildup of multiple adhesive fronts that significantly impact adhesive frictional force ... as sliding velocity changes"
    where: "Results (Effect of sliding velocities, paragraph 1)"
    kind: trend
    class: paper
    testable: true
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
  - id: general_law_density_constant
    quote: "rho is the average area density of the adhesive fronts piling up along the interface"
    where: "Results (A general law of the adhesive friction, paragraph 1)"
    kind: trend
    class: paper
    testable: true
  - id: general_law_rate_dependence
    quote: "both of which are expected to depend on the re-attachment/healing rate and the sliding velocities"
    where: "Results (A general law of the adhesive friction, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
  - id: area_in_motion
    quote: "the interface size corresponds to the real contact area at rest, which differs from the real contact area in motion"
    where: "Results (A general law of the adhesive friction, paragraph 1)"
    kind: comparison
    class: paper
    testable: true
  - id: area_evolves
    quote: "The latter continues to evolve during sliding, as revealed in our analysis."
    where: "Results (A general law of the adhesive friction, paragraph 1)"
    kind: shape
    class: paper
    testable: true
  # ============================================================================== Discussions
  - id: stick_slip_from_healing
    quote: "the stick-slip phenomenon arises along the interface due to re-attachment/healing of detached adhesive elements"
    where: "Discussions (paragraph 1)"
    kind: comparison
    class: paper
    testable: true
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
  - id: slip_scales
    quote: "these small incremental slips can be due to the breaking of individual adhesive bonds, a single adhesive front, or a bunch of adhesive fronts, etc., which are apparently of different time scales and size scales"
    where: "Discussions (paragraph 2)"
    kind: shape
    class: paper
    testable: true
  - id: sites_grow_into_fronts
    quote: "discrete tiny adhesive sites along the interface can grow into relatively large adhesive fronts and sequentially pile up accompany these incremental slips"
    where: "Discussions (paragraph 2)"
    kind: shape
    class: paper
    testable: true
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
  - id: bell_soft_higher
    quote: "the adhesive frictional force of softer solids can be higher than that of stiffer solids"
    where: "Discussions (paragraph 4)"
    kind: comparison
    class: paper
    testable: true
  - id: bell_soft_depends_kon
    quote: "depending on both the re-attachment rate and the breaking rate"
    where: "Discussions (paragraph 4)"
    kind: comparison
    class: paper
    testable: true
  - id: bell_soft_depends_koff
    quote: "depending on both the re-attachment rate and the breaking rate"
    where: "Discussions (paragraph 4)"
    kind: comparison
    class: paper
    testable: true
  - id: fs_linear_bell
    quote: "The shear-off force still linearly increases with the size of the interface in Fig. 5c."
    where: "Discussions (paragraph 4)"
    kind: trend
    class: paper
    testable: true
  - id: bell_substantial_forces
    quote: "we also observe substantial adhesive forces along the entire interface in Fig. 5d, which are similar as found above"
    where: "Discussions (paragraph 4)"
    kind: shape
    class: paper
    testable: true
  # ============================================================================ Fig. 5 caption
  - id: caption5_soft_higher
    quote: "the adhesive frictional force of softer solids can be higher than that of stiffer solids, depending on both the re-attachment rate and the breaking rate (b)"
    where: "Fig. 5b caption"
    kind: comparison
    class: paper
    testable: true
    repeats: bell_soft_higher
  - id: caption5_linear
    quote: "the shear off force linearly increases with the size of interface (c)"
    where: "Fig. 5c caption"
    kind: trend
    class: paper
    testable: true
    repeats: fs_linear_bell
  - id: caption5_substantial_forces
    quote: "and substantial adhesive forces can exist along the entire interface"
    where: "Fig. 5d caption"
    kind: shape
    class: paper
    testable: true
    repeats: bell_substantial_forces
  # =============================================================================== Conclusion
  - id: conclusion_exceeds_fracture
    quote: "We find that the calculated friction force can exceed the predictions of fracture theory."
    where: "Conclusion"
    kind: comparison
    class: paper
    testable: true
    repeats: abstract_exceeds_fracture
  - id: conclusion_multiple_fronts
    quote: "we have identified multiple adhesive fronts that closely pile up along the interface"
    where: "Conclusion"
    kind: shape
    class: paper
    testable: true
    repeats: abstract_multiple_fronts
  - id: conclusion_similar_profiles
    quote: "These regions can exhibit similar force profiles"
    where: "Conclusion"
    kind: shape
    class: paper
    testable: true
    repeats: abstract_similar_profiles
  - id: conclusion_fronts_grow
    quote: "their quantity appears to increase with the size of the interface"
    where: "Conclusion"
    kind: trend
    class: paper
    testable: true
    repeats: abstract_fronts_grow
  - id: conclusion_linear
    quote: "this increase leads to a linear growth in the calculated shear-off force with the size of the interface"
    where: "Conclusion"
    kind: trend
    class: paper
    testable: true
    repeats: abstract_linear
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
