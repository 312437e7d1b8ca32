"""The workflow's plan (scenes -> points -> batches, geometries, paper checks): frontpile.plan.

Kept here so that ``workflow/rules/common.smk`` and the tests import it as ``plan``.
"""

from frontpile.plan import (  # noqa: F401
    TABLES,
    ConfigError,
    Plan,
    Point,
    batches,
    canonical,
    fmt_seconds,
    make_plan,
    operator_memory_mb,
    operator_runtime_minutes,
    runtime_minutes,
    simulate_memory_mb,
)
