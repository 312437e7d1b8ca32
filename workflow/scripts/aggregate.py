"""Rule `aggregate`: one scene's batch tables -> summary (one row per point) and fronts tables.

The tables and their columns: frontpile.analysis.summary (summary_table, fronts_table).  Every
interval is the one bootstrap of frontpile.analysis.bootstrap at config analysis.confidence_level,
each row seeded by its own scene and point.
"""

from frontpile.analysis import fronts_table, summary_table
from frontpile.io import job_logging, read_tables
from frontpile.io import table_metadata as provenance
from frontpile.io import write_parquet_atomic as write_parquet

log = job_logging(snakemake)  # noqa: F821
inp, out, par = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
st, pk, pr = read_tables(inp.stats), read_tables(inp.peaks), read_tables(inp.profiles)
log.info("scene %s: %d trajectories, %d peaks, %d profile rows", par.scene, len(st), len(pk), len(pr))
fronts = fronts_table(pr)
summary = summary_table(par.scene, par.points, st, pk, fronts, par.analysis)
# seeds: trajectory i of a point drew frontpile.trajectory.trajectory_seed(parameters, i), a row's bootstrap
# frontpile.analysis.bootstrap.point_seed(analysis.bootstrap_seed, scene, point, statistic)
meta = provenance(scene=par.scene, points=par.points, analysis=par.analysis,
                  seeds="trajectory i: trajectory_seed(parameters, i); bootstrap: "
                        "point_seed(analysis.bootstrap_seed, scene, point, statistic)")
write_parquet(summary, out.summary, meta)
write_parquet(fronts, out.fronts, meta)
log.info("summary:\n%s", summary[[c for c in summary.columns if c.startswith("swept_") or c in
                                  ("n_run", "F_S", "F_s_mean", "F_max", "fronts_mean")]].to_string())
