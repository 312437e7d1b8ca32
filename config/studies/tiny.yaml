# A study that runs in well under a minute (the test suite runs the same): 4 points x 3 trajectories
# of a short strip (L = 60 d).   make study STUDY=config/studies/tiny.yaml
name: tiny
description: "k against k_on0 on a short thin strip (L = 60 d): a smoke test of the study machinery"
params: {L: 600, H: 100}
grid:
  k_on0: [1, 3]
  k: [0.3, 0.6]
trajectories: 3
u_max: 1.4
