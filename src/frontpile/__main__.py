"""``python -m frontpile``: the ``frontpile`` command line (:func:`frontpile.cli.main`)."""

import sys

from .cli import main

sys.exit(main())
