"""sys.path for the bench scripts: workflow/scripts (common.py) and benchmarks/ (the measuring code)."""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
for p in (HERE.parent, HERE.parents[2] / "benchmarks"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))
