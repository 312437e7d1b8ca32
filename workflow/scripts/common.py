"""What the workflow's scripts that keep their first form import as ``common``: ``simulate.py``,
``build_operator.py`` and the bench's measuring scripts (``bench/``), left as they are so that the
jobs of an existing results tree do not run again (Snakemake re-runs every job older than its rule's
script).  Every other script imports the package: :mod:`frontpile.io` (the writers, the Hive readers,
a job's log, :func:`~frontpile.io.table_metadata`).
"""

from __future__ import annotations

from frontpile.io import job_logging as setup_logging  # noqa: F401
from frontpile.io import read_scene_table, read_tables  # noqa: F401
from frontpile.io import table_metadata as provenance  # noqa: F401
from frontpile.io import write_parquet_atomic as write_parquet  # noqa: F401
from frontpile.io import write_text_atomic as write_text  # noqa: F401
