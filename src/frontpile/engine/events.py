"""One event applied to the state: a break or an attachment, then (threshold laws) the avalanche.

Both loops call :func:`apply_event`: it updates the spring bookkeeping and the store of K_A^-1
(:func:`frontpile.engine.store.change_spring`), keeps the solution accurate, records the event and
feeds the online peak count.  Under a threshold law every spring at or above f_b after the event
breaks next, the most loaded first, one event each.  The groups ``opr``, ``spr``, ``inv``, ``aff`` are
the tuples of :class:`frontpile.engine.pack.EngineState`.
"""

from __future__ import annotations

import math

from .jit import njit
from .kinetics import at_threshold
from .layout import (
    C_D,
    C_FB,
    C_K,
    C_TOL,
    DETACHED,
    EF_FMAX,
    EV_BREAK,
    F_LAW,
    F_OFF,
    F_ROLLER,
    FREE,
    I_NATT,
    I_NBROKEN,
    I_NEV,
    I_NORIG,
    I_WHY,
    S_UP4,
    WHY_ROLLER,
)
from .records import peak_watch, record
from .state_of_u import affine, friction, most_loaded, reaction, site_x
from .store import change_spring, keep_accurate


@njit(cache=True)
def detach(i, u, spr, d, off, stv, sti):
    """Bookkeeping of a break of spring i at u; returns the site it left."""
    exists, att, site, occ, orig, broken = spr
    j = site[i]
    occ[j + off] = FREE
    att[i] = False
    site[i] = DETACHED
    if orig[i] and not broken[i]:
        broken[i] = True
        sti[I_NBROKEN] += 1
        if sti[I_NBROKEN] == sti[I_NORIG]:
            stv[S_UP4] = u
    return j


@njit(cache=True)
def apply_event(kind, i, j, u, opr, spr, inv, aff, cst, flg, stv, sti, evf, evi):
    """Apply one break/attachment at u, then (threshold breaking) the avalanche; record each."""
    Sc, rb, tu, cidx, cval, cp, X = opr
    exists, att, site, occ, orig, broken = spr
    base, Xs, gam, z, r, xbuf = inv
    wa, wb = aff
    k = cst[C_K]
    d = cst[C_D]
    off = flg[F_OFF]
    rho2 = (cst[C_FB] / k) ** 2 * (1.0 - cst[C_TOL])
    Fb = friction(att, site, X, wa, wb, d, k, u)[0]
    while True:
        if kind == EV_BREAK:
            if flg[F_ROLLER] == 1 and sti[I_NATT] <= 1:
                sti[I_WHY] = WHY_ROLLER
                return False
            Dx = X[i] - site_x(site[i], d)
            if not change_spring(i, -k, Dx, att, opr, inv, flg, stv, sti):
                return False
            j = detach(i, u, spr, d, off, stv, sti)
        else:
            Dx = X[i] - site_x(j, d)
            if not change_spring(i, k, Dx, att, opr, inv, flg, stv, sti):
                return False
            att[i] = True
            site[i] = j
            occ[j + off] = i
        if not keep_accurate(opr, att, k, inv, cst, flg, stv, sti, u):
            return False
        affine(z, cidx, cval, cp, wa, wb)
        Fa, sa, na = friction(att, site, X, wa, wb, d, k, u)
        FR = reaction(rb, tu, z, att, site, X, wa, wb, cp, d, k, u)
        record(evf, evi, sti, u, kind, i, j, Fb, Fa, sa, FR, na)
        sti[I_NATT] = na
        peak_watch(stv, sti, cst, u, Fb, Fa)
        if not at_threshold(flg[F_LAW]):
            return True
        # avalanche: the most loaded spring at or above f_b breaks next, one at a time
        best, vmax = most_loaded(att, site, X, wa, wb, d, u)
        evf[sti[I_NEV] - 1, EF_FMAX] = k * math.sqrt(vmax)  # largest attached force after this event
        if vmax < rho2:
            return True
        if sti[I_NEV] >= evf.shape[0]:
            return True  # buffer full: the caller resumes; the avalanche continues on re-entry
        kind = EV_BREAK
        i = best
        Fb = Fa  # the next break is at the same u, in the state this event left
