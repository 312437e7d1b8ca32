# The part of config/extended.yaml that one 2-core machine affords (docs/findings.md quotes its run):
# every scene of the extended overlay, with the thin size-law sweep stopped at L = 3000 d. Applied on
# top of extended.yaml (Snakemake merges the two, this file winning):
#   make extended EXTENDED=config/extended_2core.yaml
# Same trajectories, seeds and point paths as the full overlay, so a later full run (on a cluster:
# docs/cluster.md) reuses every trajectory computed here and adds L = 5000 d. The run time of each
# point (core-seconds per trajectory) is the last column of the size-law table of docs/findings.md.
scenes:
  thin_L_extended:
    grid: {L: [10000, 20000, 30000]}
