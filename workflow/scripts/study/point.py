"""Rule `study_point`: one study point's batch tables -> its summary row and fronts table.

The paper's aggregation (frontpile.analysis.summary_table / fronts_table) on a single point: the
same statistics and the same bootstrap, seeded by (study, point, statistic), so a point's row does
not depend on the study's other points.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))  # noqa: F821  (workflow/scripts)
from common import provenance, read_tables, setup_logging, write_parquet  # noqa: E402

from frontpile.analysis import fronts_table, summary_table  # noqa: E402

log = setup_logging(snakemake)  # noqa: F821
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
