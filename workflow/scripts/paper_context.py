"""Rule `paper_context`: the slope and static-front rows of config `paper_check` -> CSV + Markdown.

One row per check (frontpile.checks): the paper's value and tolerance (config `paper_check`), ours
with its interval at config analysis.confidence_level, the rule applied and whether it holds.
Checks skipped while the config was read are listed with the reason; a check that crashes fails
the job.
"""

import pandas as pd

from frontpile import checks
from frontpile.io import job_logging, read_scene_table
from frontpile.io import write_text_atomic as write_text

log = job_logging(snakemake)  # noqa: F821
par, out = snakemake.params, snakemake.output  # noqa: F821
summary = read_scene_table(snakemake.input.summary)  # noqa: F821
fronts = read_scene_table(snakemake.input.fronts)  # noqa: F821
rows = checks.evaluate(par.checks, par.run, summary, fronts, par.confidence_level)
rows += checks.skipped_rows(par.checks, par.skipped)
order = list(par.checks)
rows.sort(key=lambda r: order.index(r["check"]))
table = pd.DataFrame(rows, columns=list(checks.COLUMNS))
write_text(table.to_csv(index=False), out.csv)
md = checks.to_markdown(rows, par.confidence_level)
write_text(md, out.md)
log.info("\n%s", md)
