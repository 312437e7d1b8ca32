"""Rule bench_report: the bench's Markdown report from its tables (benchmarks/bench.py)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
import _paths  # noqa: E402,F401
import bench  # noqa: E402  (benchmarks/bench.py)

from frontpile.io import job_logging as setup_logging  # noqa: E402
from frontpile.io import write_text_atomic as write_text  # noqa: E402

setup_logging(snakemake)  # noqa: F821
write_text(bench.report(dict(snakemake.input.items()))["all"], snakemake.output.report)  # noqa: F821
