"""Rule bench_<part>: measure one part of the speed-against-error bench (benchmarks/bench.py)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
import _paths  # noqa: E402,F401
import bench  # noqa: E402  (benchmarks/bench.py)

from frontpile.io import job_logging as setup_logging  # noqa: E402

setup_logging(snakemake)  # noqa: F821
p = snakemake.params  # noqa: F821
bench.run_part(p.part, p.bench, p.model, dict(snakemake.output.items()))  # noqa: F821
