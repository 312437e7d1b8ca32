"""The ``stepped`` engine: the paper's fixed-step scheme (step du = V dt) on the condensed operator.

Each step moves the grip by du and then, at the new u: 1. breaking (laws with a rate: every attached
spring breaks with its step probability, the breaks applied after the draws; threshold laws: the
avalanche of the springs at or above f_b); 2. re-attachment: every detached spring, in random order,
draws whether and where it attaches at the rates of this state (:func:`frontpile.engine.kinetics.attach_rates`),
the attachments applied after the draws (a site taken earlier in the step is skipped).  Only
``np.random.random()`` is drawn (numba's generator is numpy's legacy MT19937, so the pure-Python
``naive`` engine with ``RandomState(seed)`` sees the same stream).
"""

from __future__ import annotations

import math

import numpy as np

from .events import apply_event
from .jit import njit
from .kinetics import at_threshold, attach_gate2, attach_rates, break_rate, has_break_rate, pending_avalanche, step_probability
from .layout import (
    C_D,
    C_DT,
    C_ECUT,
    C_FB,
    C_K,
    C_KBT,
    C_KOFF,
    C_KON,
    C_TOL,
    C_V,
    EV_ATTACH,
    EV_BREAK,
    EV_ROOM_EXTRA,
    EV_ROOM_PER_SPRING,
    F_DUMODE,
    F_LAW,
    F_MAXPEAKS,
    F_OFF,
    F_STORE,
    I_M,
    I_NEV,
    I_PEAKS,
    RATES_START,
    S_U,
    ST_DONE,
    ST_FULL,
    ST_PEAKS,
    ST_SINGULAR,
)
from .records import snapshots
from .state_of_u import affine, ext2


@njit(cache=True)
def seed_rng(seed):
    """Seed numba's generator (the one both compiled loops draw from)."""
    np.random.seed(seed)


@njit(cache=True)
def shuffled_detached(exists, att, perm):
    """The detached existing springs in random order (Fisher-Yates) in perm[:n]; returns n."""
    nd = 0
    for i in range(att.shape[0]):
        if exists[i] and not att[i]:
            perm[nd] = i
            nd += 1
    for a in range(nd - 1, 0, -1):  # Fisher-Yates
        b = int(np.random.random() * (a + 1))
        t = perm[a]
        perm[a] = perm[b]
        perm[b] = t
    return nd


@njit(cache=True)
def draw_site(n, js, rs, dt):
    """Whether a spring with candidate sites js[:n] at rates rs[:n] attaches within dt, and where
    (the site, or a value below -1 if not)."""
    tot = 0.0
    for t in range(n):
        tot += rs[t]
    x1 = np.random.random()
    if n == 0 or x1 >= step_probability(tot, dt):
        return -2, False
    x2 = np.random.random() * tot
    acc = 0.0
    jj = js[n - 1]
    for t in range(n):
        acc += rs[t]
        if x2 < acc:
            jj = js[t]
            break
    return jj, True


@njit(cache=True)
def run_stepped(u_stop, opr, spr, inv, aff, cst, flg, stv, sti, rec, pool):
    """The paper's fixed-step scheme (step du = V dt) on the condensed operator (resumable)."""
    Sc, rb, tu, cidx, cval, cp, X = opr
    exists, att, site, occ, orig, broken = spr
    base, Xs, gam, z, r, xbuf = inv
    wa, wb = aff
    evf, evi, snap_u, snap = rec
    k = cst[C_K]
    d = cst[C_D]
    kBT = cst[C_KBT]
    kon = cst[C_KON]
    koff = cst[C_KOFF]
    Ecut = cst[C_ECUT]
    dt = cst[C_DT]
    du = cst[C_V] * dt
    law = flg[F_LAW]
    thr = at_threshold(law)
    rates = has_break_rate(law, koff)
    mode = flg[F_DUMODE]
    store = flg[F_STORE]
    off = flg[F_OFF]
    N = att.shape[0]
    cap = evf.shape[0]
    js = np.empty(RATES_START, np.int64)
    rs = np.empty(RATES_START)
    perm = np.empty(N, np.int64)
    plan_i = np.empty(N, np.int64)
    plan_j = np.empty(N, np.int64)
    rho2 = (cst[C_FB] / k) ** 2 * (1.0 - cst[C_TOL])
    gmax2 = attach_gate2(law, rho2)
    affine(z, cidx, cval, cp, wa, wb)
    u = stv[S_U]
    while True:
        if sti[I_NEV] + EV_ROOM_PER_SPRING * N + EV_ROOM_EXTRA >= cap:
            return ST_FULL
        if flg[F_MAXPEAKS] > 0 and sti[I_PEAKS] >= flg[F_MAXPEAKS]:
            return ST_PEAKS
        if u >= u_stop * (1 - 1e-15):
            snapshots(u_stop, snap_u, snap, sti, att, site, X, wa, wb, d, k, np.bool_(True))
            stv[S_U] = u_stop
            return ST_DONE
        # one step: nstep counts steps so that u = nstep * du exactly (no drift of u)
        nstep = int(round(u / du)) + 1
        un = min(nstep * du, u_stop)
        snapshots(un, snap_u, snap, sti, att, site, X, wa, wb, d, k, np.bool_(False))
        u = un
        stv[S_U] = u
        # 1. breaking at the new u
        if rates:
            nb = 0
            for i in range(N):
                if att[i]:
                    f = k * math.sqrt(ext2(i, att, site, X, wa, wb, d, u))
                    if np.random.random() < step_probability(break_rate(law, koff, f, cst[C_FB]), dt):
                        plan_i[nb] = i
                        nb += 1
            for b in range(nb):
                if not apply_event(np.int64(EV_BREAK), plan_i[b], np.int64(0), u, opr, spr, inv, aff, cst, flg, stv, sti,
                                   evf, evi):
                    return ST_SINGULAR
        if thr:
            q = pending_avalanche(att, site, X, wa, wb, d, u, rho2)
            if q >= 0:
                if not apply_event(np.int64(EV_BREAK), q, np.int64(0), u, opr, spr, inv, aff, cst, flg, stv, sti, evf, evi):
                    return ST_SINGULAR
        # 2. re-attachment: every detached spring, in random order, at the rates of this state
        if kon > 0:
            nd = shuffled_detached(exists, att, perm)
            na = 0
            m = sti[I_M]
            for a in range(nd):
                i = perm[a]
                n = attach_rates(i, u, mode, k, kBT, kon, Ecut, d, off, X, wa, wb, occ, cidx, cval, store, base, Xs, gam,
                                 m, js, rs, gmax2)
                while n < 0:
                    js = np.empty(2 * js.shape[0], np.int64)
                    rs = np.empty(2 * rs.shape[0])
                    n = attach_rates(i, u, mode, k, kBT, kon, Ecut, d, off, X, wa, wb, occ, cidx, cval, store, base, Xs,
                                     gam, m, js, rs, gmax2)
                jj, hit = draw_site(n, js, rs, dt)
                if not hit:
                    continue
                plan_i[na] = i
                plan_j[na] = jj
                na += 1
            for b in range(na):
                if occ[plan_j[b] + off] >= 0:
                    continue  # the site was taken earlier in this step
                if not apply_event(np.int64(EV_ATTACH), plan_i[b], plan_j[b], u, opr, spr, inv, aff, cst, flg, stv, sti, evf,
                                   evi):
                    return ST_SINGULAR
