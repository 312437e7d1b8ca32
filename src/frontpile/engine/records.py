"""What the loops record: one row per event, the force profiles at the snapshot grid, and the online
count of Phase-4 stick-slip peaks (so a run can stop after a given number of peaks)."""

from __future__ import annotations

import math

from .jit import njit
from .layout import (
    C_PROM,
    EF_FA,
    EF_FB,
    EF_FR,
    EF_SLOPE,
    EF_U,
    EI_KIND,
    EI_NATT,
    EI_SITE,
    EI_SPRING,
    I_NEV,
    I_PEAKS,
    I_SLIP,
    I_SNAP,
    S_PK,
    S_TR,
    S_UP4,
    S_UPK,
    SN_ATT,
    SN_FX,
    SN_FY,
    SN_SITE,
    SNAP_DETACHED,
)


@njit(cache=True)
def record(evf, evi, sti, u, kind, i, j, Fb, Fa, slope, FR, n):
    """Append one event row (u, kind, spring i, site j, F before / after, slope, reaction, n attached)."""
    e = sti[I_NEV]
    evf[e, EF_U] = u
    evf[e, EF_FB] = Fb
    evf[e, EF_FA] = Fa
    evf[e, EF_SLOPE] = slope
    evf[e, EF_FR] = FR
    evi[e, EI_KIND] = kind
    evi[e, EI_SPRING] = i
    evi[e, EI_SITE] = j
    evi[e, EI_NATT] = n
    sti[I_NEV] = e + 1


@njit(cache=True)
def snapshots(u_to, snap_u, snap, sti, att, site, X, wa, wb, d, k, inclusive):
    """Take every snapshot of the grid before u_to (up to and including it if ``inclusive``)."""
    while sti[I_SNAP] < snap_u.shape[0] and (snap_u[sti[I_SNAP]] < u_to or (inclusive and snap_u[sti[I_SNAP]] <= u_to)):
        s = sti[I_SNAP]
        us = snap_u[s]
        for i in range(att.shape[0]):
            if att[i]:
                snap[s, i, SN_FX] = -k * (X[i] - site[i] * d + wa[i, 0] + wb[i, 0] * us)  # force on the body
                snap[s, i, SN_FY] = -k * (wa[i, 1] + wb[i, 1] * us)
                snap[s, i, SN_ATT] = 1.0
                snap[s, i, SN_SITE] = site[i]
            else:
                snap[s, i, SN_FX] = 0.0
                snap[s, i, SN_FY] = 0.0
                snap[s, i, SN_ATT] = 0.0
                snap[s, i, SN_SITE] = SNAP_DETACHED
        sti[I_SNAP] = s + 1


@njit(cache=True)
def peak_sample(stv, sti, cst, u, F):
    """One sample of F for the online peak count (hysteresis of height prom both ways)."""
    prom = cst[C_PROM]
    if sti[I_SLIP] == 0:  # sticking: track the running maximum
        if F > stv[S_PK]:
            stv[S_PK] = F
            stv[S_UPK] = u
        if F < stv[S_PK] - prom:  # a slip of at least prom: the maximum was a peak
            if not math.isnan(stv[S_UP4]) and stv[S_UPK] >= stv[S_UP4]:
                sti[I_PEAKS] += 1
            sti[I_SLIP] = 1
            stv[S_TR] = F
    else:  # slipping: track the trough; a rise of prom starts the next stick
        if F < stv[S_TR]:
            stv[S_TR] = F
        if F > stv[S_TR] + prom:
            sti[I_SLIP] = 0
            stv[S_PK] = F
            stv[S_UPK] = u


@njit(cache=True)
def peak_watch(stv, sti, cst, u, Fb, Fa):
    """Online count of Phase-4 stick-slip peaks: a maximum followed by a drop >= prom, and two
    peaks separated by a rise >= prom (so one avalanche, however many breaks, is one slip)."""
    peak_sample(stv, sti, cst, u, Fb)
    peak_sample(stv, sti, cst, u, Fa)
