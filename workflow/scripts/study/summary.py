"""Rule `study_summary`: the per-point rows -> summary.csv / summary.parquet, fronts -> fronts.parquet.

Columns: frontpile.study.summary_table (docs/study.md). Rows are copied, never recomputed, so
adding a point leaves every other row bit-identical.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))  # noqa: F821  (workflow/scripts)
import pandas as pd  # noqa: E402
from common import provenance, setup_logging, write_parquet, write_text  # noqa: E402

from frontpile.study import summary_table  # noqa: E402

log = setup_logging(snakemake)  # noqa: F821
inp, out, par = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
summary = summary_table([pd.read_parquet(f) for f in inp.summary], list(par.varied))
fronts = pd.concat([pd.read_parquet(f) for f in inp.fronts], ignore_index=True)
meta = provenance(study=par.name, varied=list(par.varied))
write_parquet(summary, out.parquet, meta)
write_text(summary.to_csv(index=False), out.csv)  # shortest round-trip floats
write_parquet(fronts, out.fronts, meta)
log.info("study %s: %d points, %d front rows", par.name, len(summary), len(fronts))
