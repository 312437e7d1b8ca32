# The claims ledger's opt-in scenes: data a rule of config/claims.yaml reads that `make paper` does not
# produce. After `make paper`, into the same results/ tree (only the missing jobs run):
#   snakemake --profile profiles/default --configfile config/claims_extra.yaml
# In a plain `make paper` the rows that need these scenes are "not run".
#
# kymograph_exact: ED Fig. 5 over 10 trajectories with F(u) sampled densely enough to resolve the
# single slips (the incremental-slip rows); the stored curve is still a sampled one.
scenes:
  kymograph_exact:
    description: "claims: ED Fig. 5 over 10 trajectories, F(u) densely sampled, thin, L = 300 d"
    params: {L: 3000, H: 100}
    grid: {k_on0: [0.3, 3]}
    trajectories: 10
    batch_size: 10
    u_max: 1.0
    record: {curves: true, curve_points: 20000, kymograph: 200}
