# The paper's own trajectory counts everywhere: 100 trajectories for every F_s / F_S point,
# including the longest interfaces (L = 1000 d, thin and thick) and the Bell scenes, which the
# default paper run (config/config.yaml) samples with 30 (L = 1000 d), 10 (bell_L) and 50 (bell_E) to
# stay near 30 minutes on 2 cores.
# Overlaid on config/config.yaml, into the same results/ tree:
#   snakemake --profile profiles/default --configfile config/faithful.yaml
# After `make paper` this runs only the extra batches (batch sizes are unchanged) and then redraws
# the figures and the paper check. What it costs: the `wall_s` column of results/data/stats gives
# each trajectory's core-seconds per scene (docs/findings.md's run block sums them for a run).
scenes:
  thin_L_long:
    trajectories: 100
  thick_L_long:
    trajectories: 100
  bell_E:
    trajectories: 100
  bell_L:
    trajectories: 100
