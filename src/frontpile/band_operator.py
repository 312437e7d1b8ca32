"""Kept for the workflow's ``scripts/simulate.py`` and ``scripts/build_operator.py`` only: the operators
are :mod:`frontpile.operators`.

Those two scripts are left as they are, so that the jobs of an existing results tree do not run again
(Snakemake re-runs every job older than its rule's script); everything else imports
:mod:`frontpile.operators.band`.
"""

from .operators.band import build_band_operator, load_band_operator  # noqa: F401
