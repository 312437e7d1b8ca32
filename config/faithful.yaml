# The paper's own trajectory counts everywhere: 100 trajectories for every F_s / F_S point,
# including the longest interfaces (L = 1000 d, thin and thick) and the Bell scenes, which the
# default paper run (config/config.yaml) samples with 30 and 10 to stay near 30 minutes on 2 cores.
# Overlaid on config/config.yaml, into the same results/ tree:
#   snakemake --profile profiles/default --configfile config/faithful.yaml
# After `make paper` this runs only the extra batches (batch sizes are unchanged) and then redraws
# the figures and the paper check. Per-trajectory costs (2026-12-14, 2 jobs at a time on the
# 2-core machine; `wall_s` of results/data/stats averaged per scene): L = 1000 d thin 15.2 s, thick 15.2 s; Bell L = 150-500 d 7.7 s on average, Bell
# L = 150 d (bell_E) 0.16 s. The extra 70 + 70 + 270 + 1080 trajectories are about 4400 core
# seconds. Measured right after `make paper` on the idle 2-core machine (2026-12-14, a clean
# clone): 199 jobs in 42:22.
scenes:
  thin_L_long:
    trajectories: 100
  thick_L_long:
    trajectories: 100
  bell_E:
    trajectories: 100
  bell_L:
    trajectories: 100
