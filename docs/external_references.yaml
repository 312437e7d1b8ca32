# Readings checked outside this project and quoted in docs/findings.md (block findings:external), labelled
# as external references: they were not computed by frontpile and no test reproduces them. Source: the
# project's long-interface study, which reports both checks.
- name: independent fixed-step simulator
  setup: "thin strip (H = 10 d), k_on0 d/V = 0.6, Phase-4 peaks up to u = L"
  quantity: "F_S (pN)"
  values: {150: 275, 300: 341}
  compare_scene: thin_L   # frontpile's values at the same L are read from this scene of the run
  reading: "an independent simulator with a fixed time step reproduces frontpile's F_S, so the concavity of F_S(L) is the model's, not the code's"
- name: one FE solve per time step
  setup: "the paper's Methods read as one FE solve per time step, every spring at f_b detaching together, no re-equilibration within the step; dt = 0.01 s and 0.05 s"
  quantity: "local slope of F_S / F_0T against L / d over 150-300 d"
  values: {"frontpile's event-driven engine": 0.0034, "one solve per step": 0.0042, "spread of the latter over dt": 0.0007}
  reading: "this reading of the Methods moves the local slope only a little, far from the paper's thin slope: not the explanation either"
