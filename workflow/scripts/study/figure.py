"""Rule `study_figure`: summary.parquet -> the sweep figure (frontpile.study.plot_study), PNG + PDF."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))  # noqa: F821  (workflow/scripts)
import pandas as pd  # noqa: E402
from common import setup_logging  # noqa: E402

from frontpile.study import plot_study  # noqa: E402

log = setup_logging(snakemake)  # noqa: F821
par, out = snakemake.params, snakemake.output  # noqa: F821
summary = pd.read_parquet(snakemake.input.summary)  # noqa: F821
plot_study(summary, dict(par.plot), out.png, out.pdf, style=dict(par.style), title=par.title)
log.info("figure of %d points: x = %s, hue = %s, panels = %s, y = %s", len(summary), par.plot["x"],
         par.plot["hue"], par.plot["panels"], ", ".join(par.plot["y"]))
