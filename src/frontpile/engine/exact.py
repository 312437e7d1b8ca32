"""The ``exact`` engine: the event-driven loop in continuous grip displacement u (resumable).

Between events the state is affine in u (:mod:`frontpile.engine.state_of_u`), so each pass of the loop
is a few named steps:

1. :func:`next_break`: the u of the next deterministic break (threshold laws: the first attached
   spring to reach f_b), and the rates of change that bound the window;
2. :func:`horizon`: the end u_h of the window [u, u_h) over which the stochastic rates are bounded
   (no further than the next deterministic break, u_stop, one site spacing, the attachment horizon
   and the breaking law's rate horizon);
3. :func:`attachment_pool`: every (detached spring, open site) pair within the energy cut-off, with a
   bound of its attachment rate over the window (the smallest dU on it);
4. :func:`break_pool`: every attached spring with a bound of its breaking rate (laws with a rate);
5. :func:`thinning`: draw the next candidate event of the pooled bound and accept it at its true rate
   at that u (Lewis-Shedler thinning); if none is accepted before u_h the window ends in the
   deterministic break (if that is where it ends) or in nothing, and the next window starts.

An accepted event goes through :func:`frontpile.engine.events.apply_event`.  The arguments are the
groups of :class:`frontpile.engine.pack.EngineState`; the loop returns a status code (``ST_*``).
"""

from __future__ import annotations

import math

import numpy as np

from .events import apply_event
from .jit import njit
from .kinetics import (
    at_threshold,
    attach_gate2,
    attach_rate,
    break_rate,
    break_root,
    has_break_rate,
    pending_avalanche,
    rate_horizon,
)
from .layout import (
    C_D,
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
    I_NWIN,
    I_PEAKS,
    PF_BOUND,
    PF_CUM,
    PF_Q00,
    PF_Q01,
    PF_Q11,
    PI_KIND,
    PI_NOPEN,
    PI_SITE,
    PI_SPRING,
    S_U,
    ST_DONE,
    ST_FULL,
    ST_PEAKS,
    ST_POOL,
    ST_SINGULAR,
)
from .records import snapshots
from .state_of_u import affine, energy_matrix, ext2, extension, site_x


@njit(cache=True)
def next_break(law, u, rho, att, exists, site, X, wa, wb, d):
    """The next deterministic break after u: (u_brk, spring or -1, largest |dx/du| of a detached
    spring, largest squared |de/du| of an attached one)."""
    u_brk = np.inf
    i_brk = -1
    vmax = 0.0
    emax = 0.0
    for i in range(att.shape[0]):
        if att[i]:
            ecx, ecy = extension(i, site[i], X, wa, wb, d, u)
            ebx = wb[i, 0]
            eby = wb[i, 1]
            a = ebx * ebx + eby * eby
            if a > emax:
                emax = a
            s = break_root(law, ecx, ecy, ebx, eby, a, rho)
            if u + s < u_brk:
                u_brk = u + s
                i_brk = i
        elif exists[i]:
            v = abs(wb[i, 0])
            if v > vmax:
                vmax = v
    return u_brk, i_brk, vmax, emax


@njit(cache=True)
def horizon(law, u, u_brk, u_stop, d, kon, sig0, vmax, rho, emax):
    """End of the window: attachment moves a detached spring by at most sqrt(kBT / k), the law's
    rate horizon, one site spacing; no further than the next deterministic break or u_stop."""
    dh = d
    if kon > 0 and vmax > 0:
        dh = min(dh, sig0 / vmax)
    if emax > 0:
        dh = min(dh, rate_horizon(law, rho, emax))
    return min(u_brk, u_stop, u + dh)


@njit(cache=True, inline="always")
def reach(q00, q01, q11, Ecut):
    """lambda_min(Q) and the largest |g| with 1/2 g^T Q g <= E_cut, sqrt(2 E_cut / lambda_min)."""
    lmin = max(0.5 * (q00 + q11) - math.sqrt(0.25 * (q00 - q11) ** 2 + q01**2), 1e-300)
    return lmin, math.sqrt(2.0 * Ecut / lmin)


@njit(cache=True, inline="always")
def pair_energy(q00, q01, q11, x0, y0, gbx, gby, j, d, Dh):
    """dU(s) = qa s^2 + qb s + qc of a detached spring at (x0, y0) + (gbx, gby) s and site j over
    s in [0, Dh], and its smallest value there: (qa, qb, qc, dU_min)."""
    gx = x0 - site_x(j, d)
    qa = 0.5 * (q00 * gbx * gbx + 2 * q01 * gbx * gby + q11 * gby * gby)
    qb = q00 * gx * gbx + q01 * (gx * gby + y0 * gbx) + q11 * y0 * gby
    qc = 0.5 * (q00 * gx * gx + 2 * q01 * gx * y0 + q11 * y0 * y0)
    s = 0.0
    if qa > 0:
        s = min(max(-qb / (2 * qa), 0.0), Dh)
    elif qb < 0:
        s = Dh
    return qa, qb, qc, qa * s * s + qb * s + qc


@njit(cache=True)
def attachment_pool(u, u_h, opr, spr, inv, aff, cst, flg, sti, pool_f, pool_i):
    """Pool every detached spring with an open site in reach, one row each: the open sites in reach
    and one rate bound for any of them over [u, u_h), from a lower bound of dU (1/2 lambda_min |g|^2
    with |g| no shorter than the nearest open site's distance from the spring's path).  Returns (pool
    size, total bound), size -1 if the pool is full.

    Which open sites are within the energy cut-off, and each pair's own dU, are left to the draw
    (:func:`thinning`), which evaluates only the pair it picks: a row per spring instead of a row
    (and an exponential) per pair, at the price of a looser bound (more candidates rejected)."""
    Sc, rb, tu, cidx, cval, cp, X = opr
    exists, att, site, occ, orig, broken = spr
    base, Xs, gam, z, r, xbuf = inv
    wa, wb = aff
    k = cst[C_K]
    d = cst[C_D]
    kBT = cst[C_KBT]
    kon = cst[C_KON]
    Ecut = cst[C_ECUT]
    mode = flg[F_DUMODE]
    off = flg[F_OFF]
    nsites = occ.shape[0]
    np_ = 0
    tot = 0.0
    m = sti[I_M]
    # Q and the search radius R: the same for every spring under dU = spring (Q = k I), worked out once
    q00, q01, q11 = energy_matrix(np.int64(0), np.int64(0), k, flg[F_STORE], cidx, cval, base, Xs, gam, m)
    lmin, R = reach(q00, q01, q11, Ecut)
    for i in range(att.shape[0]):
        if att[i] or not exists[i]:
            continue
        if mode != 0:
            q00, q01, q11 = energy_matrix(i, mode, k, flg[F_STORE], cidx, cval, base, Xs, gam, m)
            lmin, R = reach(q00, q01, q11, Ecut)
        x0 = X[i] + wa[i, 0] + wb[i, 0] * u
        x1 = X[i] + wa[i, 0] + wb[i, 0] * u_h
        y0 = wa[i, 1] + wb[i, 1] * u
        y1 = wa[i, 1] + wb[i, 1] * u_h
        xlo = min(x0, x1)
        xhi = max(x0, x1)
        j0 = max(int(math.ceil((xlo - R) / d)), -off)
        j1 = min(int(math.floor((xhi + R) / d)), nsites - 1 - off)
        nopen = 0
        jf = 0
        g2 = np.inf  # squared distance of the nearest open site from [xlo, xhi]
        for j in range(j0, j1 + 1):
            if occ[j + off] >= 0:
                continue
            if nopen == 0:
                jf = j
            nopen += 1
            sj = site_x(j, d)
            gx = max(xlo - sj, sj - xhi, 0.0)
            g2 = min(g2, gx * gx)
        if nopen == 0:
            continue
        if y0 * y1 > 0:  # y keeps its sign over the window
            g2 += min(y0 * y0, y1 * y1)
        dU_lo = 0.5 * lmin * g2 * (1.0 - 1e-9)  # (a margin for the round-off of dU's evaluation)
        if dU_lo > Ecut:  # no pair of this spring comes within the cut-off
            continue
        if np_ >= pool_i.shape[0]:
            return -1, tot
        bound = attach_rate(kon, dU_lo, kBT)  # the bound of every pair of this spring
        tot += nopen * bound
        pool_f[np_, PF_CUM] = tot
        pool_f[np_, PF_BOUND] = bound
        pool_f[np_, PF_Q00] = q00
        pool_f[np_, PF_Q01] = q01
        pool_f[np_, PF_Q11] = q11
        pool_i[np_, PI_KIND] = EV_ATTACH
        pool_i[np_, PI_SPRING] = i
        pool_i[np_, PI_SITE] = jf
        pool_i[np_, PI_NOPEN] = nopen
        np_ += 1
    return np_, tot


@njit(cache=True)
def break_pool(u, u_h, np_, tot, law, X, spr, aff, cst, pool_f, pool_i):
    """Append every attached spring with its breaking-rate bound over [u, u_h) (the rate at the
    window's largest extension).  Returns (pool size, total bound), size -1 if the pool is full."""
    exists, att, site, occ, orig, broken = spr
    wa, wb = aff
    k = cst[C_K]
    d = cst[C_D]
    koff = cst[C_KOFF]
    for i in range(att.shape[0]):
        if att[i]:
            if np_ >= pool_i.shape[0]:
                return -1, tot
            e0 = math.sqrt(ext2(i, att, site, X, wa, wb, d, u))
            e1 = math.sqrt(ext2(i, att, site, X, wa, wb, d, u_h))
            bound = break_rate(law, koff, k * max(e0, e1), cst[C_FB])
            tot += bound
            pool_f[np_, PF_CUM] = tot
            pool_f[np_, PF_BOUND] = bound
            pool_i[np_, PI_KIND] = EV_BREAK
            pool_i[np_, PI_SPRING] = i
            pool_i[np_, PI_SITE] = 0
            pool_i[np_, PI_NOPEN] = 1
            np_ += 1
    return np_, tot


@njit(cache=True)
def thinning(u, u_h, np_, tot, law, rho2, X, spr, aff, cst, flg, pool_f, pool_i):
    """Draw the next event of the pool over [u, u_h): (kind or 0 if none, spring, site, u reached).

    A candidate is a row, drawn by its share of the total bound, and for an attachment one of its
    open sites, uniformly (the same bound holds for each); it is accepted at its true rate at that u
    (zero for a pair whose dU stays above the cut-off over the whole window)."""
    exists, att, site, occ, orig, broken = spr
    wa, wb = aff
    k = cst[C_K]
    d = cst[C_D]
    kBT = cst[C_KBT]
    kon = cst[C_KON]
    koff = cst[C_KOFF]
    Ecut = cst[C_ECUT]
    off = flg[F_OFF]
    gate2 = attach_gate2(law, rho2)
    kind = 0
    ie = -1
    je = 0
    uc = u
    if np_ > 0 and tot > 0:
        lam = tot / cst[C_V]  # per nm
        while True:
            uc += -math.log(1.0 - np.random.random()) / lam
            if uc >= u_h:
                break
            x = np.random.random() * tot
            lo_ = 0
            hi_ = np_ - 1
            while lo_ < hi_:
                mid = (lo_ + hi_) // 2
                if pool_f[mid, PF_CUM] > x:
                    hi_ = mid
                else:
                    lo_ = mid + 1
            p = lo_
            s = uc - u
            ia = pool_i[p, PI_SPRING]
            ja = pool_i[p, PI_SITE]
            if pool_i[p, PI_KIND] == EV_ATTACH:
                # the site: uniform among the row's open sites, from where x fell in the row's share
                c0 = pool_f[p - 1, PF_CUM] if p > 0 else 0.0
                nopen = pool_i[p, PI_NOPEN]
                q = min(max(int((x - c0) / (pool_f[p, PF_CUM] - c0) * nopen), 0), nopen - 1)
                while True:
                    if occ[ja + off] < 0:
                        if q == 0:
                            break
                        q -= 1
                    ja += 1
                x0 = X[ia] + wa[ia, 0] + wb[ia, 0] * u
                y0 = wa[ia, 1] + wb[ia, 1] * u
                qa, qb, qc, dUmin = pair_energy(pool_f[p, PF_Q00], pool_f[p, PF_Q01], pool_f[p, PF_Q11], x0, y0,
                                                wb[ia, 0], wb[ia, 1], ja, d, u_h - u)
                rate = 0.0
                if not dUmin > Ecut:  # pairs beyond the cut-off over the whole window never attach
                    rate = attach_rate(kon, qa * s * s + qb * s + qc, kBT)
                if gate2 < np.inf:  # no attachment to a site beyond the breaking extension
                    gx = X[ia] + wa[ia, 0] + wb[ia, 0] * uc - ja * d
                    gy = wa[ia, 1] + wb[ia, 1] * uc
                    if gx * gx + gy * gy >= gate2:
                        rate = 0.0
            else:
                f = k * math.sqrt(ext2(ia, att, site, X, wa, wb, d, uc))
                rate = break_rate(law, koff, f, cst[C_FB])
            if np.random.random() * pool_f[p, PF_BOUND] < rate:
                kind = pool_i[p, PI_KIND]
                ie = ia
                je = ja
                break
    return kind, ie, je, uc


@njit(cache=True)
def run_exact(u_stop, opr, spr, inv, aff, cst, flg, stv, sti, rec, pool):
    """Event-driven loop in continuous u up to u_stop (resumable).  Returns a status code."""
    Sc, rb, tu, cidx, cval, cp, X = opr
    exists, att, site, occ, orig, broken = spr
    base, Xs, gam, z, r, xbuf = inv
    wa, wb = aff
    evf, evi, snap_u, snap = rec
    pool_f, pool_i = pool
    k = cst[C_K]
    d = cst[C_D]
    kon = cst[C_KON]
    law = flg[F_LAW]
    thr = at_threshold(law)
    rates = has_break_rate(law, cst[C_KOFF])
    rho = cst[C_FB] / k
    rho2 = rho * rho * (1.0 - cst[C_TOL])
    N = att.shape[0]
    sig0 = math.sqrt(cst[C_KBT] / k)
    cap = evf.shape[0]
    affine(z, cidx, cval, cp, wa, wb)
    u = stv[S_U]
    settled = False  # True right after an event whose avalanche ran to its end (no spring at f_b at u)
    while True:
        if sti[I_NEV] + EV_ROOM_PER_SPRING * N + EV_ROOM_EXTRA >= cap:
            stv[S_U] = u
            return ST_FULL
        if flg[F_MAXPEAKS] > 0 and sti[I_PEAKS] >= flg[F_MAXPEAKS]:
            return ST_PEAKS
        if thr and not settled:
            q = pending_avalanche(att, site, X, wa, wb, d, u, rho2)
            if q >= 0:  # an avalanche interrupted by a full buffer
                if not apply_event(np.int64(EV_BREAK), q, np.int64(0), u, opr, spr, inv, aff, cst, flg, stv, sti, evf, evi):
                    stv[S_U] = u
                    return ST_SINGULAR
                continue
        if u >= u_stop:
            snapshots(u_stop, snap_u, snap, sti, att, site, X, wa, wb, d, k, np.bool_(True))
            stv[S_U] = u_stop
            return ST_DONE
        u_brk, i_brk, vmax, emax = next_break(law, u, rho, att, exists, site, X, wa, wb, d)
        u_h = horizon(law, u, u_brk, u_stop, d, kon, sig0, vmax, rho, emax)
        sti[I_NWIN] += 1
        np_ = 0
        tot = 0.0
        if kon > 0:
            np_, tot = attachment_pool(u, u_h, opr, spr, inv, aff, cst, flg, sti, pool_f, pool_i)
        if rates and np_ >= 0:
            np_, tot = break_pool(u, u_h, np_, tot, law, X, spr, aff, cst, pool_f, pool_i)
        if np_ < 0:
            stv[S_U] = u
            return ST_POOL
        kind, ie, je, uc = thinning(u, u_h, np_, tot, law, rho2, X, spr, aff, cst, flg, pool_f, pool_i)
        if kind == 0:
            if u_h == u_brk and i_brk >= 0:
                kind = EV_BREAK
                ie = i_brk
                uc = u_brk
            else:
                u = u_h
                settled = False
                continue
        snapshots(uc, snap_u, snap, sti, att, site, X, wa, wb, d, k, np.bool_(False))
        u = uc
        if not apply_event(kind, ie, je, u, opr, spr, inv, aff, cst, flg, stv, sti, evf, evi):
            stv[S_U] = u
            return ST_SINGULAR
        # the avalanche stops at a spring below f_b at u or at a full buffer (then it resumes above)
        settled = sti[I_NEV] < evf.shape[0]
        stv[S_U] = u
