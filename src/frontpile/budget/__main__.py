"""``python -m frontpile.budget --probe [--trajectory]``: the calibration probe's raw times, one JSON line
(:func:`frontpile.budget.main`; :func:`frontpile.budget.probe` runs it in a fresh process)."""

import sys

from . import main

sys.exit(main())
