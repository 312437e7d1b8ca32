"""Rule `study_simulate`: one batch spec of a study point -> its four tables (frontpile.batch.run_batch).

The same batch function, seeds and table schemas as the paper's `simulate` rule.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))  # noqa: F821  (workflow/scripts)
from common import provenance, setup_logging, write_parquet  # noqa: E402

from frontpile import make_params  # noqa: E402
from frontpile.batch import TABLES, run_batch  # noqa: E402
from frontpile.operator import load_operator  # noqa: E402

log = setup_logging(snakemake)  # noqa: F821
spec = snakemake.params.spec  # noqa: F821
op = load_operator(snakemake.input.operator, make_params(spec["params"]))  # noqa: F821
tables, meta = run_batch(spec, operator=op, log=log)
meta = provenance(**meta)
for name in TABLES:
    write_parquet(tables[name], getattr(snakemake.output, name), meta)  # noqa: F821
log.info("wrote " + ", ".join(f"{name}: {len(tables[name])} rows" for name in TABLES))
