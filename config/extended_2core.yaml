# The part of config/extended.yaml that one 2-core machine affords in about an hour (docs/findings.md
# quotes this run): every scene of the extended overlay, with the thin size-law sweep stopped at
# L = 2000 d. Applied on top of extended.yaml (Snakemake merges the two, this file winning):
#   make extended EXTENDED=config/extended_2core.yaml
# Same trajectories, seeds and point paths as the full overlay, so a later full run (on a cluster:
# docs/cluster.md) reuses every trajectory computed here and adds L = 3000 and 5000 d. Their cost,
# estimated in config/extended.yaml, is what keeps them off a 2-core machine: two trajectories at
# 3000 d, tried on the loaded machine of the run docs/findings.md quotes, had not finished after
# 23 CPU minutes each and were stopped.
scenes:
  thin_L_extended:
    grid: {L: [10000, 20000]}
