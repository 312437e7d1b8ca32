"""Rule `study_figure`: summary.parquet -> the sweep figure (frontpile.study.plot_study), PNG + PDF."""

import pandas as pd

from frontpile.io import job_logging
from frontpile.study import plot_study

log = job_logging(snakemake)  # noqa: F821
par, out = snakemake.params, snakemake.output  # noqa: F821
summary = pd.read_parquet(snakemake.input.summary)  # noqa: F821
plot_study(summary, dict(par.plot), out.png, out.pdf, style=dict(par.style), title=par.title)
log.info("figure of %d points: x = %s, hue = %s, panels = %s, y = %s", len(summary), par.plot["x"],
         par.plot["hue"], par.plot["panels"], ", ".join(par.plot["y"]))
