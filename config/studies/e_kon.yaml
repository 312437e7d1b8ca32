# Soft against stiff solids under re-attachment: F_S, F_s, F_max against k_on0, one line per E.
# make study STUDY=config/studies/e_kon.yaml   ->   results/studies/e_kon/
name: e_kon
description: "Peak and shear-off forces against k_on0 for three Young's moduli, thin strip, L = 150 d"
params: {L: 1500, H: 100}
grid:
  k_on0: [0.3, 1, 3, 10]
  E: [2, 5, 10]
trajectories: 10
batch_size: 10
u_max: 1.4
plot: {x: k_on0, hue: E, y: [F_S, F_s, F_max, A_mean]}
