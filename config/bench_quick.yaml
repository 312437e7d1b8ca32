# Smoke run of the speed-against-error bench: tiny strips, a few seeds, every part, table and figure
# (about half a minute on 2 cores; the numbers mean nothing). Overlaid on config/config.yaml:
#   snakemake --profile profiles/local bench --configfile config/bench_quick.yaml
# Outputs go to results/bench_quick/, so a smoke run never disturbs the full bench's results/bench/.
bench:
  outdir: results/bench_quick
  job_threads: 1
  accuracy:
    strips:
      thin: {L: 200, H: 50}
    families:
      - {coupling: node, element: Q4, refine: [1, 2, 4]}
      - {coupling: patch, element: Q4, refine: [1, 2, 4]}
      - {coupling: patch, element: Q9, refine: [1, 2, 4]}
      - {coupling: patch, element: Q4, grading: 1.5, refine: [2, 4]}
  dt_study:
    params: {L: 200, H: 50, k_on0: 3}
    reference_seeds: 8
    dt: [0.1, 0.02, 0.01]
    seeds: 6
    fit_dt_max: 0.1
    meshes:
      - {coupling: patch, element: Q4, refine: 1}
    mesh_seeds: 4
  engines:
    params: {L: 200, H: 50, k_on0: 3}
    seeds: 3
    naive_seeds: 2
    numba: false
  scaling:
    L_d: [20, 40, 80]
    H_d: [5]
    trajectories: 1
