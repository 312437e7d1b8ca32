"""Rule bench_figures: the bench's figures from its tables (benchmarks/bench_plots.py)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
import _paths  # noqa: E402,F401
import bench  # noqa: E402  (benchmarks/bench.py)

from frontpile.io import job_logging as setup_logging  # noqa: E402

setup_logging(snakemake)  # noqa: F821
bench.make_figures(dict(snakemake.input.items()), dict(snakemake.output.items()), snakemake.params.plot)  # noqa: F821
