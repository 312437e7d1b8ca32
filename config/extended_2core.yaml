# The part of config/extended.yaml that one 2-core machine affords (docs/findings.md quotes its run):
# every scene of the extended overlay, with the thin size-law sweep stopped at L = 3000 d. Applied on
# top of extended.yaml (Snakemake merges the two, this file winning):
#   make extended EXTENDED=config/extended_2core.yaml
# Same trajectories, seeds and point paths as the full overlay, so a later full run (on a cluster:
# docs/cluster.md) reuses every trajectory computed here and adds L = 5000 d. One 3000 d trajectory
# (seed 0, to u = L, dense store: auto's choice there) took 69,867 events, 243 s of run and 296 s of
# operator build (once per geometry), 2.8 GB, on a 2-core machine shared with a test run; a 5000 d
# one took 1,300-1,630 s (banded store, about 120,000 events), its ten about 2 hours on two cores
# (config/extended.yaml).
scenes:
  thin_L_extended:
    grid: {L: [10000, 20000, 30000]}
