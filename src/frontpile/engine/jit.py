"""numba as the compiled modules use it: ``njit``, with numba's optimisation level set here, once.

Every compiled module of frontpile takes ``njit`` from this module, so the setting below is in place
before the first compilation or cache load of any of them (numba reads it when it builds its code
generator and each optimisation pipeline, not when a function is decorated).

LLVM -O2 instead of numba's default -O3, unless the environment sets ``NUMBA_OPT``: the engine runs
at the same speed and every trajectory is bit-identical (without fastmath neither level reorders a
floating-point operation; tests/test_digests.py holds), while the first compilation is shorter
(docs/design-notes.md, "numba's optimisation level").  That compilation is what the first jobs of a
clean clone's workflow run, and much of what the test suite waits for.
"""

from __future__ import annotations

import os

from numba import njit
from numba.core import config as _config

__all__ = ["OPT_LEVEL", "njit"]

#: LLVM optimisation level of the compiled modules (the environment's NUMBA_OPT wins)
OPT_LEVEL = 2

if "NUMBA_OPT" not in os.environ:
    _config.OPT = type(_config.OPT)(OPT_LEVEL)
