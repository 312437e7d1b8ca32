"""Rule `paper_check`: the claims ledger (config `claims`) on this run's tables -> CSV + Markdown.

One row per registry entry (frontpile.checks.ledger.COLUMNS): the rule's measure with its interval at
config analysis.confidence_level, the verdict at the threshold and at 0.5x and 2x it; `not run` where
this config lacks the entry's scenes. A rule that crashes fails the job.
"""

import pandas as pd

from frontpile.checks import ledger
from frontpile.checks.tables import Tables
from frontpile.io import job_logging
from frontpile.io import write_text_atomic as write_text

log = job_logging(snakemake)  # noqa: F821
par, out = snakemake.params, snakemake.output  # noqa: F821
ledger.load_kinds()
entries = ledger.load_registry(snakemake.input.registry)  # noqa: F821
a = par.analysis
tables = Tables(par.results, par.scenes, a["confidence_level"], a["n_resamples"], a["bootstrap_seed"])
rows = ledger.evaluate(entries, tables)
write_text(pd.DataFrame(rows, columns=list(ledger.COLUMNS)).to_csv(index=False), out.csv)
md = ledger.to_markdown(rows, a["confidence_level"])
write_text(md, out.md)
log.info("\n%s", md)
