# The part of config/extended.yaml that one 2-core machine affords in about an hour (docs/findings.md
# quotes this run): every scene of the extended overlay, with the thin size-law sweep stopped at
# L = 2000 d (and L = 3000 d as a scene of its own, below). Applied on top of extended.yaml (Snakemake merges the two, this file winning):
#   make extended EXTENDED=config/extended_2core.yaml
# Same trajectories, seeds and point paths as the full overlay, so a later full run (on a cluster:
# docs/cluster.md) reuses every trajectory computed here and adds L = 3000 and 5000 d. Their cost,
# estimated in config/extended.yaml, is what keeps them off a 2-core machine.
scenes:
  thin_L_extended:
    grid: {L: [10000, 20000]}
  # One point beyond: L = 3000 d with 2 trajectories (half an hour each on the loaded machine of the
  # run docs/findings.md quotes), as its own scene so that the 10 of the full overlay are not implied;
  # a full run recomputes it there.
  thin_L_extended_3000:
    description: "size law at L = 3000 d, 2 trajectories (config/extended_2core.yaml)"
    params: {H: 100, k_on0: 3}
    grid: {L: [30000]}
    trajectories: 2
    batch_size: 1
    u_max: 1.0
    record: {profiles_at: [0.5, 0.75, 1.0]}
figures:
  size_law:
    scenes: [thin_L, thin_L_long, thin_L_extended, thin_L_extended_3000, bell_L, bell_L_extended]
    options:
      series:
        "threshold, L = 1000-5000 d": [thin_L_extended, thin_L_extended_3000]
  fronts_L:
    scenes: [thin_L_fronts, thin_L_extended, thin_L_extended_3000, bell_L_fronts, bell_L_extended]
