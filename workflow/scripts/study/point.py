"""Rule `study_point`: one study point's batch tables -> its summary row and fronts table.

The paper's aggregation (frontpile.analysis.summary_table / fronts_table) on a single point: the
same statistics and the same bootstrap, seeded by (study, point, statistic), so a point's row does
not depend on the study's other points.
"""

from frontpile.analysis import fronts_table, summary_table
from frontpile.io import job_logging, read_tables
from frontpile.io import table_metadata as provenance
from frontpile.io import write_parquet_atomic as write_parquet

log = job_logging(snakemake)  # noqa: F821
inp, out, par = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
st, pk, pr = read_tables(inp.stats), read_tables(inp.peaks), read_tables(inp.profiles)
point = str(st["point"].iloc[0])
log.info("study %s point %s: %d trajectories, %d peaks, %d profile rows", par.scene, point, len(st), len(pk), len(pr))
fronts = fronts_table(pr)
summary = summary_table(par.scene, {point: dict(par.swept)}, st, pk, fronts, par.analysis)
meta = provenance(scene=par.scene, points={point: dict(par.swept)}, analysis=par.analysis)
write_parquet(summary, out.summary, meta)
write_parquet(fronts, out.fronts, meta)
log.info("summary row:\n%s", summary.T.to_string())
