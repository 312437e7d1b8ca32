"""The state's first factorisation: K_A with every existing spring attached to its own site, inverted
(dense store, :mod:`frontpile.engine.store.dense`; cached per geometry, spring stiffness and defects) or
band-factored (banded store, :mod:`frontpile.engine.store.banded`).
"""

from __future__ import annotations

import numpy as np

from ...params import ModelStateError, Params
from .blas import spd_inverse
from .dense import system_matrix

__all__ = ["initial_base", "initial_inverse", "initial_factor"]

_P_CACHE: dict = {}


def _no_spring(p: Params, exists: np.ndarray):
    if p.grip == "roller" and not exists.any():
        raise ModelStateError("state not solvable: grip=roller with no spring at all (every spring is a defect)")


def initial_inverse(op, p: Params, exists: np.ndarray) -> np.ndarray:
    """The inverse of K_A with every existing spring attached to its own site (cached per geometry)."""
    _no_spring(p, exists)
    key = (op.key, p.k, tuple(np.flatnonzero(~exists).tolist()))
    P = _P_CACHE.get(key)
    if P is None:
        P = system_matrix(op.Sc, op.cidx, op.cval, exists, p.k)
        ok = spd_inverse(P)  # Cholesky inverse in place (LAPACK dpotrf + dpotri)
        if not ok:
            raise ModelStateError(
                "state not solvable: the interface system is singular at u = 0 "
                f"(grip={p.grip}, {int(exists.sum())} springs attached)"
            )
        if len(_P_CACHE) > 4:
            _P_CACHE.clear()
        _P_CACHE[key] = P
    return P.copy()


def initial_factor(op, p: Params, exists: np.ndarray) -> np.ndarray:
    """The band Cholesky factor of K_A with every existing spring on its own site (banded store)."""
    from .band_lapack import pbtrf  # the banded store's modules load when it runs
    from .banded import system_matrix as band_system

    _no_spring(p, exists)
    A = band_system(op.band, op.cidx, op.cval, exists, p.k)
    if not pbtrf(A):
        raise ModelStateError(
            "state not solvable: the strip system is singular at u = 0 "
            f"(grip={p.grip}, {int(exists.sum())} springs attached)"
        )
    return A


def initial_base(op, p: Params, attached: np.ndarray) -> np.ndarray:
    """The first base of the store ``op`` is built for, with the springs ``attached`` on their own sites."""
    return initial_factor(op, p, attached) if op.store == "banded" else initial_inverse(op, p, attached)
