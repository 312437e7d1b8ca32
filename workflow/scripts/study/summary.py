"""Rule `study_summary`: the per-point rows -> summary.csv / summary.parquet, fronts -> fronts.parquet.

Columns: frontpile.study.summary_table (docs/study.md). Rows are copied, never recomputed, so
adding a point leaves every other row bit-identical.
"""

import pandas as pd

from frontpile.io import job_logging
from frontpile.io import table_metadata as provenance
from frontpile.io import write_parquet_atomic as write_parquet
from frontpile.io import write_text_atomic as write_text
from frontpile.study import summary_table

log = job_logging(snakemake)  # noqa: F821
inp, out, par = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
summary = summary_table([pd.read_parquet(f) for f in inp.summary], list(par.varied))
fronts = pd.concat([pd.read_parquet(f) for f in inp.fronts], ignore_index=True)
meta = provenance(study=par.name, varied=list(par.varied))
write_parquet(summary, out.parquet, meta)
write_text(summary.to_csv(index=False), out.csv)  # shortest round-trip floats
write_parquet(fronts, out.fronts, meta)
log.info("study %s: %d points, %d front rows", par.name, len(summary), len(fronts))
