"""sys.path for the bench scripts: benchmarks/ (the measuring code; not a package)."""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
for p in (HERE.parents[2] / "benchmarks",):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))
