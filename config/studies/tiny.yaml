# A study that runs in well under a minute (tests/test_study.py runs the same): 4 points x 3
# trajectories of a short strip (L = 60 d).      make study STUDY=config/studies/tiny.yaml
# k_on0 = 0 points are deterministic (threshold breaking, no re-attachment): one trajectory, so no
# interval (NaN _lo/_hi), and no Phase-4 peak (NaN F_s, F_S).
name: tiny
description: "Spring stiffness against re-attachment on a short thin strip (L = 60 d)"
params: {L: 600, H: 100}
grid:
  k_on0: [0, 3]
  k: [0.3, 0.6]
trajectories: 3
batch_size: 3
u_max: 1.4
