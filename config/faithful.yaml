# The paper's own trajectory counts everywhere: 100 trajectories for every F_s / F_S point,
# including the longest interfaces (L = 1000 d, thin and thick) and the Bell scenes, which the
# default paper run (config/config.yaml) samples with 30 and 10 to stay near 30 minutes on 2 cores.
# Overlaid on config/config.yaml, into the same results/ tree:
#   snakemake --profile profiles/default --configfile config/faithful.yaml
# After `make paper` this runs only the extra batches (batch sizes are unchanged) and then redraws
# the figures and the paper check. Per-trajectory costs in the default run of 2026-12-13 (2 jobs
# at a time on the 2-core machine): L = 1000 d thin 20.4 s, thick 18.5 s; Bell L = 150-500 d 7.9 s
# on average, Bell L = 150 d (bell_E) 0.2 s. The extra 70 + 70 + 270 + 1080 trajectories are about
# 5200 core seconds. Measured after `make paper` on the idle 2-core machine (2026-12-14): 199 jobs
# in 44:22.
scenes:
  thin_L_long:
    trajectories: 100
  thick_L_long:
    trajectories: 100
  bell_E:
    trajectories: 100
  bell_L:
    trajectories: 100
