"""The store of K_A^-1, one interface: which store a state runs on is read here and nowhere else.

A store is a module with the same functions (the dense inverse, :mod:`frontpile.engine.store.dense`, and
the band factor, :mod:`frontpile.engine.store.banded`; the terms both keep are :mod:`frontpile.engine.store.terms`):

``change_spring(i, sigma, Dx, att, opr, inv, stv, sti)``  a break or attachment, exact; False if singular
``refactor(opr, att, k, inv, stv, sti, u, measure)``     the base rebuilt from scratch; False if it failed
``apply_K(opr[0], cidx, cval, att, k, Z)``               K_A z for the rows of Z
``refine(inv[0], Xs, gam, sti, z, res)``                 one step of iterative refinement
``compliance_block(i, cidx, cval, inv[0], Xs, gam, m)`` C_i P C_i^T
``system_matrix``, ``initial_solution``, ``norm_bound``  the first factorisation's pieces (Python side)
``batch_sizes(op)``                                      the default batch sizes of a run (Python side)

The compiled functions below dispatch on ``flg[F_STORE]`` (inlined where they are called, so the
dispatch adds no call); :func:`keep_accurate`, the schedule of rebuilds and residual checks, is
written once over them.  A new store is one such module in this folder, its entries in
:data:`MODULES` and :data:`CODES`, a branch in each dispatch below, its first base in
:mod:`.initial`, one ``STORE_*`` code in :mod:`frontpile.engine.layout`; outside the engine, its
operator (``operators/``, with the ``store`` it is built for) and its entry in the cost model
(:mod:`frontpile.operators.cost_model`).
"""

from __future__ import annotations

import numpy as np

from ..jit import njit
from ..layout import C_SCN, F_CHECK, F_REFACT, F_STORE, I_NRES, I_SINCE, S_ERR, STORE_BANDED, STORE_DENSE
from . import banded, dense
from .terms import ERR_REFACTOR, REFINE_STEPS, RES_TOL, backward_error, zero_where_unloaded

#: the store modules by their name (an operator's ``store``) and by their layout code
MODULES = {"dense": dense, "banded": banded}
CODES = {"dense": STORE_DENSE, "banded": STORE_BANDED}
NAMES = {code: name for name, code in CODES.items()}


def module(name: str):
    """The store module of a store name ("dense" or "banded")."""
    try:
        return MODULES[name]
    except KeyError:
        raise ValueError(f"store: unknown store {name!r} (known: {', '.join(MODULES)})") from None


@njit(cache=True, inline="always")
def change_spring(i, sigma, Dx, att, opr, inv, flg, stv, sti):
    """Attach (sigma = +k) or detach (sigma = -k) spring i with offset Dx = X_i - s_j, in the state's
    store (before the bookkeeping changes ``att``).  False if K_A would become singular."""
    if flg[F_STORE] == STORE_BANDED:
        return banded.change_spring(i, sigma, Dx, att, opr, inv, stv, sti)
    return dense.change_spring(i, sigma, Dx, att, opr, inv, stv, sti)


@njit(cache=True, inline="always")
def refactor(opr, att, k, inv, flg, stv, sti, u, measure):
    """Rebuild the state's store from scratch; ``measure``: record the drift as a checkpoint."""
    if flg[F_STORE] == STORE_BANDED:
        return banded.refactor(opr, att, k, inv, stv, sti, u, measure)
    return dense.refactor(opr, att, k, inv, stv, sti, u, measure)


@njit(cache=True, inline="always")
def residual(opr, att, k, inv, flg):
    """r - K_A z for both rows of the state's solution."""
    Sc, rb, tu, cidx, cval, cp, X = opr
    base, Xs, gam, z, r, xbuf = inv
    if flg[F_STORE] == STORE_BANDED:
        return r - banded.apply_K(Sc, cidx, cval, att, k, z)
    return r - dense.apply_K(Sc, cidx, cval, att, k, z)


@njit(cache=True, inline="always")
def refine(inv, flg, sti, res):
    """One step of iterative refinement of the state's solution, given its residual ``res``."""
    base, Xs, gam, z, r, xbuf = inv
    if flg[F_STORE] == STORE_BANDED:
        banded.refine(base, Xs, gam, sti, z, res)
    else:
        dense.refine(base, Xs, gam, sti, z, res)


@njit(cache=True, inline="always")
def compliance_block(i, code, cidx, cval, base, Xs, gam, m):
    """2x2 block C_i P C_i^T of the current compliance at spring i (g00, g01, g10, g11), from the
    store coded ``code`` (``flg[F_STORE]``)."""
    if code == STORE_BANDED:
        return banded.compliance_block(i, cidx, cval, base, Xs, gam, m)
    return dense.compliance_block(i, cidx, cval, base, Xs, gam, m)


@njit(cache=True)
def keep_accurate(opr, att, k, inv, cst, flg, stv, sti, u):
    """After an update: rebuild the store every flg[F_REFACT] events; else, every flg[F_CHECK] events
    or when the accumulated error bound passes ERR_REFACTOR, measure the backward error of the updated
    solution and, above RES_TOL, refine it (up to REFINE_STEPS steps, each one application of P and
    one residual) or, if that does not bring it under, rebuild.  False if a rebuild failed."""
    base, Xs, gam, z, r, xbuf = inv
    if sti[I_SINCE] >= flg[F_REFACT]:
        return refactor(opr, att, k, inv, flg, stv, sti, u, np.bool_(True))
    if stv[S_ERR] > ERR_REFACTOR or sti[I_SINCE] % flg[F_CHECK] == 0:
        res = residual(opr, att, k, inv, flg)
        stv[S_ERR] = 0.0
        sti[I_NRES] += 1
        if backward_error(res, z, r, cst[C_SCN]) > RES_TOL:
            if zero_where_unloaded(z, r, u):  # row 0's error was round-off over nothing; z0 = 0 is exact
                res = residual(opr, att, k, inv, flg)
            for _ in range(REFINE_STEPS):
                refine(inv, flg, sti, res)
                res = residual(opr, att, k, inv, flg)
                if backward_error(res, z, r, cst[C_SCN]) <= RES_TOL:
                    return True
            return refactor(opr, att, k, inv, flg, stv, sti, u, np.bool_(False))
    return True
