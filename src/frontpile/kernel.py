"""Compiled event loops (numba): the ``exact`` and ``stepped`` engines on the condensed operator.

State.  With the attached set fixed, the free interface displacements solve
``K_A u_b = r0 + r1 u`` with ``K_A = Sc + k sum_A C_i^T C_i``, so ``u_b(u) = z0 + z1 u`` is affine in
the grip displacement ``u`` and so is every spring extension and node position.  ``P = K_A^-1`` is
kept as a dense base ``P0`` plus a list of rank-1 Sherman-Morrison terms (``P = P0 - sum_s gam_s x_s
x_s^T``); a break (``sigma = -k``) or an attachment (``sigma = +k``) of spring ``i`` appends one term
per displacement component, costing O(n m) for ``m`` stored terms.  When the list is full the terms
are folded into ``P0`` by symmetric rank-k updates (BLAS dsyrk); every ``refactor_every`` events ``P0`` is
rebuilt from scratch (``inv(K_A)``) and the updated solution is compared with a fresh solve (the
largest relative difference is reported as the drift).

Units: nm, pN, s.  Rates are per second; hazards in u are rates / V.

Only ``np.random.random()`` is drawn (numba's generator is numpy's legacy MT19937, so the pure-Python
``naive`` engine with ``RandomState(seed)`` sees the same stream as ``stepped``).
"""

from __future__ import annotations

import math

import llvmlite.binding as _llvm
import numpy as np
from numba import njit, types
from numba.extending import get_cython_function_address

# BLAS dsyrk (symmetric rank-k update, half the flops of a general product and about 3x faster than
# numba's np.dot here) from scipy's bundled BLAS. numba exposes no syrk, so the symbol is registered
# with LLVM under a fixed name and called as an external function; the compiled code refers to it by
# that name, so numba's on-disk cache stays valid across processes.
_llvm.add_symbol("frontpile_dsyrk", get_cython_function_address("scipy.linalg.cython_blas", "dsyrk"))
_vp = types.voidptr
_dsyrk = types.ExternalFunction("frontpile_dsyrk", types.void(_vp, _vp, _vp, _vp, _vp, _vp, _vp, _vp, _vp, _vp))
# LAPACK dpotrf / dpotri (Cholesky factorisation and the inverse from it, n^3 flops in all, 2.5x
# faster than inv() at n = 2002), registered the same way; used for the initial inverse (the
# rebuilds keep LU-based inv(): on the stiffest stress-grid case, k = 300 pN/nm, the Cholesky
# inverse left the force balance at 1.06e-9, just outside its 1e-9 bound)
_llvm.add_symbol("frontpile_dpotrf", get_cython_function_address("scipy.linalg.cython_lapack", "dpotrf"))
_llvm.add_symbol("frontpile_dpotri", get_cython_function_address("scipy.linalg.cython_lapack", "dpotri"))
_dpotrf = types.ExternalFunction("frontpile_dpotrf", types.void(_vp, _vp, _vp, _vp, _vp))
_dpotri = types.ExternalFunction("frontpile_dpotri", types.void(_vp, _vp, _vp, _vp, _vp))

from .engine.layout import (C_D, C_DT, C_ECUT, C_FB, C_K, C_KBT, C_KOFF, C_KON, C_PROM, C_SCN, C_TOL, C_V,  # noqa: F401
                            DETACHED, EV_ATTACH, EV_BREAK, F_CHECK, F_DUMODE, F_LAW, F_MAXPEAKS, F_OFF, F_REFACT,
                            F_ROLLER, I_M, I_NATT, I_NBROKEN, I_NCHK, I_NEV, I_NORIG, I_NREF, I_PEAKS, I_SINCE, I_SLIP,
                            I_SNAP, I_WHY, S_DRIFT, S_ERR, S_PK, S_TR, S_U, S_UP4, S_UPK, ST_DONE, ST_FULL, ST_PEAKS,
                            ST_POOL, ST_SINGULAR, WHY_ILLCOND, WHY_ROLLER)

# an update's error bound eps / den^2 is accumulated; past this the solution is refined at once
ERR_REFACTOR = 1e-11
# every flg[F_CHECK] events (frontpile.simulate.default_check_every: fewer checks on large interfaces,
# where each check's two passes over the dense Sc weigh more) the relative backward error of the
# updated solution is measured; above RES_TOL the solution gets up to REFINE_STEPS steps of iterative
# refinement, and if it is still above, the inverse is rebuilt
RES_TOL = 1e-13
REFINE_STEPS = 3


# ----------------------------------------------------------------------------- linear algebra
@njit(cache=True)
def sparse_dot(ci, cv, v):
    s = 0.0
    for a in range(ci.shape[0]):
        j = ci[a]
        if j >= 0:
            s += cv[a] * v[j]
    return s


@njit(cache=True)
def has_entries(ci):
    for a in range(ci.shape[0]):
        if ci[a] >= 0:
            return True
    return False


@njit(cache=True)
def apply_P(P0, Xs, gam, m, ci, cv, out):
    """out = P c for a sparse c (indices ci, values cv), P = P0 - sum_s gam_s x_s x_s^T."""
    n = P0.shape[0]
    for t in range(n):
        out[t] = 0.0
    for a in range(ci.shape[0]):
        j = ci[a]
        if j >= 0:
            w = cv[a]
            row = P0[j]
            for t in range(n):
                out[t] += w * row[t]
    for s in range(m):
        coef = gam[s] * sparse_dot(ci, cv, Xs[s])
        if coef != 0.0:
            xs = Xs[s]
            for t in range(n):
                out[t] -= coef * xs[t]


@njit(cache=True)
def syrk_upper(P, W, m, alpha):
    """P += alpha W[:m]^T W[:m] on the upper triangle of the C-ordered square P (BLAS dsyrk; the
    strict lower triangle is left as it was)."""
    ch = np.empty(2, np.uint8)
    ch[0] = 76  # 'L': BLAS sees P^T (Fortran order), whose lower triangle is P's upper one
    ch[1] = 78  # 'N': W^T as Fortran (n x m), lda = row length of W
    iv = np.empty(4, np.int32)
    iv[0] = P.shape[0]
    iv[1] = m
    iv[2] = W.shape[1]
    iv[3] = P.shape[0]
    dv = np.empty(2, np.float64)
    dv[0] = alpha
    dv[1] = 1.0
    _dsyrk(ch[0:].ctypes, ch[1:].ctypes, iv[0:].ctypes, iv[1:].ctypes, dv[0:].ctypes, W.ctypes,
           iv[2:].ctypes, dv[1:].ctypes, P.ctypes, iv[3:].ctypes)


@njit(cache=True)
def mirror_upper(P):
    """Copy the upper triangle of P onto the lower one (blocked transpose)."""
    n = P.shape[0]
    B = 128  # measured: 4 ms against 7 ms for B = 64 at n = 2002
    for j0 in range(0, n, B):
        for i0 in range(j0, n, B):
            for j in range(j0, min(j0 + B, n)):
                for i in range(max(i0, j + 1), min(i0 + B, n)):
                    P[i, j] = P[j, i]


@njit(cache=True)
def spd_inverse(A):
    """Overwrite the symmetric positive definite C-ordered A with its inverse (LAPACK Cholesky
    dpotrf + dpotri on one triangle, then mirrored). Returns False, with A destroyed, if the
    factorisation finds A not positive definite."""
    ch = np.empty(1, np.uint8)
    ch[0] = 76  # 'L' of the Fortran view (A^T = A), i.e. the upper triangle of the C array
    iv = np.empty(3, np.int32)
    iv[0] = A.shape[0]
    iv[1] = A.shape[0]
    iv[2] = 0
    _dpotrf(ch.ctypes, iv[0:].ctypes, A.ctypes, iv[1:].ctypes, iv[2:].ctypes)
    if iv[2] != 0:
        return False
    _dpotri(ch.ctypes, iv[0:].ctypes, A.ctypes, iv[1:].ctypes, iv[2:].ctypes)
    if iv[2] != 0:
        return False
    mirror_upper(A)
    return True


@njit(cache=True)
def fold(P0, Xs, gam, sti):
    """Fold the stored rank-1 terms into P0: P0 -= sum_s gam_s x_s x_s^T, as two symmetric rank-k
    updates (terms with gam > 0 and with gam < 0, each scaled by sqrt|gam|), then mirrored."""
    m = sti[I_M]
    if m == 0:
        return
    n = P0.shape[0]
    W = np.empty((m, n))
    for sign in (1.0, -1.0):
        q = 0
        for s in range(m):
            g = gam[s] * sign
            if g > 0.0:
                c = math.sqrt(g)
                xs = Xs[s]
                w = W[q]
                for t in range(n):
                    w[t] = c * xs[t]
                q += 1
        if q > 0:
            syrk_upper(P0, W, q, -sign)
    mirror_upper(P0)
    sti[I_M] = 0


@njit(cache=True)
def system_matrix(Sc, cidx, cval, att, k):
    K = Sc.copy()
    for i in range(att.shape[0]):
        if att[i]:
            for c in range(2):
                ci = cidx[i, c]
                cv = cval[i, c]
                for a in range(ci.shape[0]):
                    if ci[a] < 0:
                        continue
                    for b in range(ci.shape[0]):
                        if ci[b] >= 0:
                            K[ci[a], ci[b]] += k * cv[a] * cv[b]
    return K


@njit(cache=True)
def refactor(Sc, cidx, cval, att, k, P0, Xs, gam, z, r, stv, sti, u, measure=True):
    """Rebuild P0 = K_A^-1 from scratch; measure the drift of the updated solution (unless the
    rebuild was asked for by the update-error bound, right after the update it distrusts)."""
    K = system_matrix(Sc, cidx, cval, att, k)
    P = np.linalg.inv(K)
    P0[:, :] = 0.5 * (P + P.T)
    sti[I_M] = 0
    # the fresh solution from the fresh inverse (no stored terms now), with two refinement steps
    zn = np.empty_like(z)
    for c in range(2):
        zn[c] = np.dot(P0, r[c])
    for _ in range(2):
        refine(P0, Xs, gam, sti, zn, r - np.dot(zn, K))
    zn0 = zn[0]
    zn1 = zn[1]
    # drift: error of the updated displacement field u_b(u) = z0 + z1 u at the current u, and of its
    # slope z1, each relative to its own size
    e0 = 0.0
    s0 = 0.0
    e1 = 0.0
    s1 = 0.0
    for t in range(zn0.shape[0]):
        e0 = max(e0, abs(zn0[t] + zn1[t] * u - z[0, t] - z[1, t] * u))
        s0 = max(s0, abs(zn0[t] + zn1[t] * u))
        e1 = max(e1, abs(zn1[t] - z[1, t]))
        s1 = max(s1, abs(zn1[t]))
    dr = max(e0 / s0 if s0 > 0 else 0.0, e1 / s1 if s1 > 0 else 0.0)
    if measure:
        sti[I_NCHK] += 1
        if dr > stv[S_DRIFT]:
            stv[S_DRIFT] = dr
    z[0, :] = zn0
    z[1, :] = zn1
    sti[I_NREF] += 1
    sti[I_SINCE] = 0
    stv[S_ERR] = 0.0


@njit(cache=True)
def apply_K(Sc, cidx, cval, att, k, Z):
    """K_A z for each row z of Z, K_A = Sc + k sum_A C_i^T C_i (one BLAS dgemv per row: measured
    1.5x faster than a two-row dgemm, which first copies Sc into its packed layout)."""
    V = np.empty_like(Z)
    for c in range(Z.shape[0]):
        V[c] = np.dot(Sc, Z[c])
    for i in range(att.shape[0]):
        if att[i]:
            for e in range(2):
                ci = cidx[i, e]
                cv = cval[i, e]
                for c in range(Z.shape[0]):
                    t = k * sparse_dot(ci, cv, Z[c])
                    for a in range(ci.shape[0]):
                        if ci[a] >= 0:
                            V[c, ci[a]] += t * cv[a]
    return V


@njit(cache=True)
def backward_error(res, z, r, scn):
    """Relative backward error max|res| / (|K_A| |z| + |r|), the worst of the rows."""
    worst = 0.0
    for c in range(res.shape[0]):
        num = 0.0
        zn = 0.0
        rn = 0.0
        for t in range(res.shape[1]):
            num = max(num, abs(res[c, t]))
            zn = max(zn, abs(z[c, t]))
            rn = max(rn, abs(r[c, t]))
        den = scn * zn + rn
        if den > 0 and num / den > worst:
            worst = num / den
    return worst


@njit(cache=True)
def refine(P0, Xs, gam, sti, z, res):
    """One step of iterative refinement of z with the current (updated) inverse, given the residual
    res = r - K_A z of both rows."""
    m = sti[I_M]
    for c in range(2):
        dz = np.dot(P0, res[c])
        for s in range(m):
            coef = gam[s] * np.dot(Xs[s], res[c])
            dz -= coef * Xs[s]
        z[c] += dz


@njit(cache=True)
def change_spring(i, sigma, Dx, cidx, cval, cp, P0, Xs, gam, z, r, xbuf, stv, sti):
    """Attach (sigma = +k) or detach (sigma = -k) spring i with horizontal offset Dx = X_i - s_j.

    Updates z (u_b = z0 + z1 u) and the right-hand side r exactly (Sherman-Morrison, one rank-1
    term per component).  Returns False if the system would become singular.
    """
    if sti[I_M] + 2 > Xs.shape[0]:
        fold(P0, Xs, gam, sti)
    den_x = 1.0
    g_y = 0.0
    done_x = False
    done_y = False
    for c in range(2):
        ci = cidx[i, c]
        cv = cval[i, c]
        if not has_entries(ci):
            continue
        x = xbuf[c]
        m = sti[I_M]
        apply_P(P0, Xs, gam, m, ci, cv, x)
        cx = sparse_dot(ci, cv, x)
        den = 1.0 + sigma * cx
        if not den > 1e-13:
            sti[I_WHY] = WHY_ILLCOND
            return False
        stv[S_ERR] += 2.2e-16 / (den * den)
        g = sigma / den
        cz0 = sparse_dot(ci, cv, z[0])
        cz1 = sparse_dot(ci, cv, z[1])
        n = x.shape[0]
        for t in range(n):
            z[0, t] -= g * cz0 * x[t]
            z[1, t] -= g * cz1 * x[t]
        Xs[m, :] = x
        gam[m] = g
        sti[I_M] = m + 1
        if c == 0:
            den_x = den
            done_x = True
        else:
            g_y = g
            done_y = True
    # right-hand side change (x only): dr = -sigma c_x (Dx + cp_x u)
    if done_x:
        cix = cidx[i, 0]
        cvx = cval[i, 0]
        px = xbuf[0] / den_x
        if done_y:
            px -= g_y * sparse_dot(cix, cvx, xbuf[1]) * xbuf[1]
        a0 = -sigma * Dx
        a1 = -sigma * cp[i, 0]
        z[0] += a0 * px
        z[1] += a1 * px
        for a in range(cix.shape[0]):
            j = cix[a]
            if j >= 0:
                r[0, j] += a0 * cvx[a]
                r[1, j] += a1 * cvx[a]
    sti[I_SINCE] += 1
    return True


# ----------------------------------------------------------------------------- geometry of the state
@njit(cache=True)
def affine(z, cidx, cval, cp, wa, wb):
    """Spring-point displacements w_i(u) = wa_i + wb_i u for every spring."""
    N = cidx.shape[0]
    for i in range(N):
        for c in range(2):
            wa[i, c] = sparse_dot(cidx[i, c], cval[i, c], z[0])
            wb[i, c] = sparse_dot(cidx[i, c], cval[i, c], z[1]) + cp[i, c]


@njit(cache=True)
def friction(att, site, X, wa, wb, d, k, u):
    """F(u) = k sum_A e_x (force balance), its slope dF/du and the number attached."""
    F = 0.0
    s = 0.0
    n = 0
    for i in range(att.shape[0]):
        if att[i]:
            F += X[i] - site[i] * d + wa[i, 0] + wb[i, 0] * u
            s += wb[i, 0]
            n += 1
    return k * F, k * s, n


@njit(cache=True)
def reaction(rb, tu, z, att, site, X, wa, wb, cp, d, k, u):
    """Grip reaction from the condensed operator (independent of the spring sum)."""
    F = tu * u
    for t in range(rb.shape[0]):
        F -= rb[t] * (z[0, t] + z[1, t] * u)
    for i in range(att.shape[0]):
        if att[i] and cp[i, 0] != 0.0:
            F += k * cp[i, 0] * (X[i] - site[i] * d + wa[i, 0] + wb[i, 0] * u)
    return F


@njit(cache=True)
def ext2(i, att, site, X, wa, wb, d, u):
    ex = X[i] - site[i] * d + wa[i, 0] + wb[i, 0] * u
    ey = wa[i, 1] + wb[i, 1] * u
    return ex * ex + ey * ey


@njit(cache=True)
def most_loaded(att, site, X, wa, wb, d, u):
    """Index of the most loaded attached spring (-1 if none) and its squared extension."""
    best = -1
    vmax = 0.0
    for q in range(att.shape[0]):
        if att[q]:
            v = ext2(q, att, site, X, wa, wb, d, u)
            if v > vmax:
                vmax = v
                best = q
    return best, vmax


@njit(cache=True)
def compliance_block(i, cidx, cval, P0, Xs, gam, m):
    """2x2 block C_i P C_i^T of the current compliance at spring i, as (g00, g01, g10, g11)."""
    g = np.zeros(4)
    for c in range(2):
        for e in range(2):
            ci, cv = cidx[i, c], cval[i, c]
            di, dv = cidx[i, e], cval[i, e]
            s = 0.0
            for a in range(ci.shape[0]):
                if ci[a] < 0:
                    continue
                for b in range(di.shape[0]):
                    if di[b] >= 0:
                        s += cv[a] * dv[b] * P0[ci[a], di[b]]
            for t in range(m):
                s -= gam[t] * sparse_dot(ci, cv, Xs[t]) * sparse_dot(di, dv, Xs[t])
            g[2 * c + e] = s
    return g[0], g[1], g[2], g[3]


@njit(cache=True)
def energy_matrix(i, mode, k, cidx, cval, P0, Xs, gam, m):
    """Q with dU = 1/2 g^T Q g, as its entries (q00, q01, q11): spring (k I, the default: no work and
    no allocation, it runs for every detached spring at every step), relaxed (energy left in the
    spring), total."""
    if mode == 0:
        return k, 0.0, k
    g00, g01, g10, g11 = compliance_block(i, cidx, cval, P0, Xs, gam, m)
    m00 = 1.0 + k * g00  # M = I + k G, e' = M^-1 g
    m01 = k * g01
    m10 = k * g10
    m11 = 1.0 + k * g11
    det = m00 * m11 - m01 * m10
    i00 = m11 / det
    i01 = -m01 / det
    i10 = -m10 / det
    i11 = m00 / det
    if mode == 2:  # total: k M^-1, symmetrised
        return k * i00, 0.5 * k * (i01 + i10), k * i11
    # relaxed: k M^-T M^-1
    return k * (i00 * i00 + i10 * i10), k * (i00 * i01 + i10 * i11), k * (i01 * i01 + i11 * i11)


# ----------------------------------------------------------------------------- records
@njit(cache=True)
def record(evf, evi, sti, u, kind, i, j, Fb, Fa, slope, FR, n):
    e = sti[I_NEV]
    evf[e, 0] = u
    evf[e, 1] = Fb
    evf[e, 2] = Fa
    evf[e, 3] = slope
    evf[e, 4] = FR
    evi[e, 0] = kind
    evi[e, 1] = i
    evi[e, 2] = j
    evi[e, 3] = n
    sti[I_NEV] = e + 1


@njit(cache=True)
def snapshots(u_to, snap_u, snap, sti, att, site, X, wa, wb, d, k, inclusive):
    while sti[I_SNAP] < snap_u.shape[0] and (snap_u[sti[I_SNAP]] < u_to or (inclusive and snap_u[sti[I_SNAP]] <= u_to)):
        s = sti[I_SNAP]
        us = snap_u[s]
        for i in range(att.shape[0]):
            if att[i]:
                snap[s, i, 0] = -k * (X[i] - site[i] * d + wa[i, 0] + wb[i, 0] * us)  # force on the body
                snap[s, i, 1] = -k * (wa[i, 1] + wb[i, 1] * us)
                snap[s, i, 2] = 1.0
                snap[s, i, 3] = site[i]
            else:
                snap[s, i, 0] = 0.0
                snap[s, i, 1] = 0.0
                snap[s, i, 2] = 0.0
                snap[s, i, 3] = -1.0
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


# ----------------------------------------------------------------------------- shared event step
@njit(cache=True)
def apply_event(kind, i, j, u, Sc, rb, tu, cidx, cval, cp, X, att, site, occ, orig, broken, P0, Xs, gam,
                z, r, xbuf, wa, wb, cst, flg, stv, sti, evf, evi):
    """Apply one break/attachment at u, then (threshold breaking) the avalanche; record each."""
    k = cst[C_K]
    d = cst[C_D]
    off = flg[F_OFF]
    rho2 = (cst[C_FB] / k) ** 2 * (1.0 - cst[C_TOL])
    while True:
        Fb, sb, nb = friction(att, site, X, wa, wb, d, k, u)
        if kind == EV_BREAK:
            if flg[F_ROLLER] == 1 and sti[I_NATT] <= 1:
                sti[I_WHY] = WHY_ROLLER
                return False
            Dx = X[i] - site[i] * d
            ok = change_spring(i, -k, Dx, cidx, cval, cp, P0, Xs, gam, z, r, xbuf, stv, sti)
            if not ok:
                return False
            occ[site[i] + off] = -1
            j = site[i]
            att[i] = False
            site[i] = DETACHED
            if orig[i] and not broken[i]:
                broken[i] = True
                sti[I_NBROKEN] += 1
                if sti[I_NBROKEN] == sti[I_NORIG]:
                    stv[S_UP4] = u
        else:
            Dx = X[i] - j * d
            ok = change_spring(i, k, Dx, cidx, cval, cp, P0, Xs, gam, z, r, xbuf, stv, sti)
            if not ok:
                return False
            att[i] = True
            site[i] = j
            occ[j + off] = i
        if sti[I_SINCE] >= flg[F_REFACT]:
            refactor(Sc, cidx, cval, att, k, P0, Xs, gam, z, r, stv, sti, u)
        elif stv[S_ERR] > ERR_REFACTOR or sti[I_SINCE] % flg[F_CHECK] == 0:
            # iterative refinement keeps the updated solution at round-off (O(n^2)): the residual
            # of both rows costs one pass over Sc; only if it is above RES_TOL is z refined, and
            # only if REFINE_STEPS steps do not bring it under RES_TOL (the stored inverse itself
            # went bad) is the inverse rebuilt (O(n^3))
            res = r - apply_K(Sc, cidx, cval, att, k, z)
            stv[S_ERR] = 0.0
            if backward_error(res, z, r, cst[C_SCN]) > RES_TOL:
                # up to REFINE_STEPS steps (two O(n^2) passes each) before the O(n^3) rebuild
                ok = False
                for _ in range(REFINE_STEPS):
                    refine(P0, Xs, gam, sti, z, res)
                    res = r - apply_K(Sc, cidx, cval, att, k, z)
                    if backward_error(res, z, r, cst[C_SCN]) <= RES_TOL:
                        ok = True
                        break
                if not ok:
                    refactor(Sc, cidx, cval, att, k, P0, Xs, gam, z, r, stv, sti, u, False)
        affine(z, cidx, cval, cp, wa, wb)
        Fa, sa, na = friction(att, site, X, wa, wb, d, k, u)
        FR = reaction(rb, tu, z, att, site, X, wa, wb, cp, d, k, u)
        record(evf, evi, sti, u, kind, i, j, Fb, Fa, sa, FR, na)
        sti[I_NATT] = na
        peak_watch(stv, sti, cst, u, Fb, Fa)
        if flg[F_LAW] == 1:
            return True
        # avalanche: the most loaded spring at or above f_b breaks next, one at a time
        best, vmax = most_loaded(att, site, X, wa, wb, d, u)
        evf[sti[I_NEV] - 1, 5] = k * math.sqrt(vmax)  # largest attached force after this event
        if vmax < rho2:
            return True
        if sti[I_NEV] >= evf.shape[0]:
            return True  # buffer full: the caller resumes; the avalanche continues on re-entry
        kind = EV_BREAK
        i = best


@njit(cache=True)
def pending_avalanche(att, site, X, wa, wb, d, u, rho2):
    """The spring that breaks next at u (most loaded at or above f_b), or -1."""
    best, vmax = most_loaded(att, site, X, wa, wb, d, u)
    return best if vmax >= rho2 else -1


# ----------------------------------------------------------------------------- exact engine
@njit(cache=True)
def run_exact(u_stop, Sc, rb, tu, cidx, cval, cp, X, exists, att, site, occ, orig, broken, P0, Xs, gam, z, r,
              xbuf, wa, wb, cst, flg, stv, sti, evf, evi, snap_u, snap, pool_f, pool_i):
    """Event-driven loop in continuous u up to u_stop (resumable).  Returns a status code."""
    k = cst[C_K]
    d = cst[C_D]
    V = cst[C_V]
    kBT = cst[C_KBT]
    kon = cst[C_KON]
    koff = cst[C_KOFF]
    Ecut = cst[C_ECUT]
    bell = flg[F_LAW] == 1
    mode = flg[F_DUMODE]
    off = flg[F_OFF]
    nsites = occ.shape[0]
    rho = cst[C_FB] / k
    rho2 = rho * rho * (1.0 - cst[C_TOL])
    N = att.shape[0]
    sig0 = math.sqrt(kBT / k)
    cap = evf.shape[0]
    affine(z, cidx, cval, cp, wa, wb)
    u = stv[S_U]
    while True:
        if sti[I_NEV] + 4 * N + 8 >= cap:
            stv[S_U] = u
            return ST_FULL
        if flg[F_MAXPEAKS] > 0 and sti[I_PEAKS] >= flg[F_MAXPEAKS]:
            return ST_PEAKS
        if not bell:
            q = pending_avalanche(att, site, X, wa, wb, d, u, rho2)
            if q >= 0:  # an avalanche interrupted by a full buffer
                if not apply_event(EV_BREAK, q, 0, u, Sc, rb, tu, cidx, cval, cp, X, att, site, occ, orig, broken,
                                   P0, Xs, gam, z, r, xbuf, wa, wb, cst, flg, stv, sti, evf, evi):
                    stv[S_U] = u
                    return ST_SINGULAR
                continue
        if u >= u_stop:
            snapshots(u_stop, snap_u, snap, sti, att, site, X, wa, wb, d, k, True)
            stv[S_U] = u_stop
            return ST_DONE
        # next deterministic break
        u_brk = np.inf
        i_brk = -1
        vmax = 0.0
        emax = 0.0
        for i in range(N):
            if att[i]:
                ecx = X[i] - site[i] * d + wa[i, 0] + wb[i, 0] * u
                ecy = wa[i, 1] + wb[i, 1] * u
                ebx = wb[i, 0]
                eby = wb[i, 1]
                a = ebx * ebx + eby * eby
                if a > emax:
                    emax = a
                if not bell and a > 0.0:
                    bp = ecx * ebx + ecy * eby
                    c = ecx * ecx + ecy * ecy - rho * rho
                    s = -c / (bp + math.sqrt(bp * bp - a * c)) if c < 0 else 0.0
                    if u + s < u_brk:
                        u_brk = u + s
                        i_brk = i
            elif exists[i]:
                v = abs(wb[i, 0])
                if v > vmax:
                    vmax = v
        # horizon for the stochastic events
        dh = d
        if kon > 0 and vmax > 0:
            dh = min(dh, sig0 / vmax)
        if bell and emax > 0:
            dh = min(dh, 0.5 * rho / math.sqrt(emax))
        u_h = min(u_brk, u_stop, u + dh)
        np_ = 0
        tot = 0.0
        m = sti[I_M]
        if kon > 0:
            for i in range(N):
                if att[i] or not exists[i]:
                    continue
                q00, q01, q11 = energy_matrix(i, mode, k, cidx, cval, P0, Xs, gam, m)
                lmin = 0.5 * (q00 + q11) - math.sqrt(0.25 * (q00 - q11) ** 2 + q01**2)
                R = math.sqrt(2.0 * Ecut / max(lmin, 1e-300))
                x0 = X[i] + wa[i, 0] + wb[i, 0] * u
                x1 = X[i] + wa[i, 0] + wb[i, 0] * u_h
                y0 = wa[i, 1] + wb[i, 1] * u
                lo = min(x0, x1) - R
                hi = max(x0, x1) + R
                j0 = int(math.ceil(lo / d))
                j1 = int(math.floor(hi / d))
                gbx = wb[i, 0]
                gby = wb[i, 1]
                Dh = u_h - u
                for j in range(j0, j1 + 1):
                    if j + off < 0 or j + off >= nsites or occ[j + off] >= 0:
                        continue
                    gx = x0 - j * d
                    qa = 0.5 * (q00 * gbx * gbx + 2 * q01 * gbx * gby + q11 * gby * gby)
                    qb = q00 * gx * gbx + q01 * (gx * gby + y0 * gbx) + q11 * y0 * gby
                    qc = 0.5 * (q00 * gx * gx + 2 * q01 * gx * y0 + q11 * y0 * y0)
                    s = 0.0
                    if qa > 0:
                        s = min(max(-qb / (2 * qa), 0.0), Dh)
                    elif qb < 0:
                        s = Dh
                    dU = qa * s * s + qb * s + qc
                    if dU > Ecut:
                        continue
                    if np_ >= pool_i.shape[0]:
                        stv[S_U] = u
                        return ST_POOL
                    bound = kon * math.exp(-dU / kBT)
                    tot += bound
                    pool_f[np_, 0] = tot
                    pool_f[np_, 1] = bound
                    pool_f[np_, 2] = qa
                    pool_f[np_, 3] = qb
                    pool_f[np_, 4] = qc
                    pool_i[np_, 0] = EV_ATTACH
                    pool_i[np_, 1] = i
                    pool_i[np_, 2] = j
                    np_ += 1
        if bell and koff > 0:
            for i in range(N):
                if att[i]:
                    if np_ >= pool_i.shape[0]:
                        stv[S_U] = u
                        return ST_POOL
                    e0 = math.sqrt(ext2(i, att, site, X, wa, wb, d, u))
                    e1 = math.sqrt(ext2(i, att, site, X, wa, wb, d, u_h))
                    bound = koff * math.exp(k * max(e0, e1) / cst[C_FB])
                    tot += bound
                    pool_f[np_, 0] = tot
                    pool_f[np_, 1] = bound
                    pool_i[np_, 0] = EV_BREAK
                    pool_i[np_, 1] = i
                    pool_i[np_, 2] = 0
                    np_ += 1
        # thinning over [u, u_h)
        kind = 0
        ie = -1
        je = 0
        uc = u
        if np_ > 0 and tot > 0:
            lam = tot / V  # per nm
            while True:
                uc += -math.log(1.0 - np.random.random()) / lam
                if uc >= u_h:
                    break
                x = np.random.random() * tot
                lo_ = 0
                hi_ = np_ - 1
                while lo_ < hi_:
                    mid = (lo_ + hi_) // 2
                    if pool_f[mid, 0] > x:
                        hi_ = mid
                    else:
                        lo_ = mid + 1
                p = lo_
                s = uc - u
                if pool_i[p, 0] == EV_ATTACH:
                    rate = kon * math.exp(-(pool_f[p, 2] * s * s + pool_f[p, 3] * s + pool_f[p, 4]) / kBT)
                    if not bell:  # no attachment to a site beyond the breaking extension f_b / k
                        ia = pool_i[p, 1]
                        gx = X[ia] + wa[ia, 0] + wb[ia, 0] * uc - pool_i[p, 2] * d
                        gy = wa[ia, 1] + wb[ia, 1] * uc
                        if gx * gx + gy * gy >= rho2:
                            rate = 0.0
                else:
                    rate = koff * math.exp(k * math.sqrt(ext2(pool_i[p, 1], att, site, X, wa, wb, d, uc)) / cst[C_FB])
                if np.random.random() * pool_f[p, 1] < rate:
                    kind = pool_i[p, 0]
                    ie = pool_i[p, 1]
                    je = pool_i[p, 2]
                    break
        if kind == 0:
            if u_h == u_brk and i_brk >= 0:
                kind = EV_BREAK
                ie = i_brk
                uc = u_brk
            else:
                u = u_h
                continue
        snapshots(uc, snap_u, snap, sti, att, site, X, wa, wb, d, k, False)
        u = uc
        if not apply_event(kind, ie, je, u, Sc, rb, tu, cidx, cval, cp, X, att, site, occ, orig, broken, P0, Xs,
                           gam, z, r, xbuf, wa, wb, cst, flg, stv, sti, evf, evi):
            stv[S_U] = u
            return ST_SINGULAR
        stv[S_U] = u


# ----------------------------------------------------------------------------- stepped engine
@njit(cache=True)
def attach_rates(i, u, mode, k, kBT, kon, Ecut, d, off, X, wa, wb, occ, cidx, cval, P0, Xs, gam, m, js, rs,
                 gmax2=np.inf):
    """Rates of detached spring i to every open site within the cut-off, at u.  Returns the count."""
    q00, q01, q11 = energy_matrix(i, mode, k, cidx, cval, P0, Xs, gam, m)
    lmin = 0.5 * (q00 + q11) - math.sqrt(0.25 * (q00 - q11) ** 2 + q01**2)
    R = math.sqrt(2.0 * Ecut / max(lmin, 1e-300))
    x = X[i] + wa[i, 0] + wb[i, 0] * u
    y = wa[i, 1] + wb[i, 1] * u
    n = 0
    for j in range(int(math.ceil((x - R) / d)), int(math.floor((x + R) / d)) + 1):
        if j + off < 0 or j + off >= occ.shape[0] or occ[j + off] >= 0:
            continue
        if n >= js.shape[0]:
            return -1  # the caller grows js, rs and asks again
        gx = x - j * d
        if gx * gx + y * y >= gmax2:  # threshold breaking: never attach beyond f_b / k
            continue
        dU = 0.5 * (q00 * gx * gx + 2 * q01 * gx * y + q11 * y * y)
        if dU > Ecut:
            continue
        js[n] = j
        rs[n] = kon * math.exp(-dU / kBT)
        n += 1
    return n


@njit(cache=True)
def run_stepped(u_stop, Sc, rb, tu, cidx, cval, cp, X, exists, att, site, occ, orig, broken, P0, Xs, gam, z, r,
                xbuf, wa, wb, cst, flg, stv, sti, evf, evi, snap_u, snap, pool_f, pool_i):
    """The paper's fixed-step scheme (step du = V dt) on the condensed operator (resumable)."""
    k = cst[C_K]
    d = cst[C_D]
    kBT = cst[C_KBT]
    kon = cst[C_KON]
    koff = cst[C_KOFF]
    Ecut = cst[C_ECUT]
    dt = cst[C_DT]
    du = cst[C_V] * dt
    bell = flg[F_LAW] == 1
    mode = flg[F_DUMODE]
    off = flg[F_OFF]
    N = att.shape[0]
    cap = evf.shape[0]
    js = np.empty(4096, np.int64)
    rs = np.empty(4096)
    perm = np.empty(N, np.int64)
    plan_i = np.empty(N, np.int64)
    plan_j = np.empty(N, np.int64)
    rho2 = (cst[C_FB] / k) ** 2 * (1.0 - cst[C_TOL])
    gmax2 = np.inf if bell else rho2
    affine(z, cidx, cval, cp, wa, wb)
    u = stv[S_U]
    while True:
        if sti[I_NEV] + 4 * N + 8 >= cap:
            return ST_FULL
        if flg[F_MAXPEAKS] > 0 and sti[I_PEAKS] >= flg[F_MAXPEAKS]:
            return ST_PEAKS
        if u >= u_stop * (1 - 1e-15):
            snapshots(u_stop, snap_u, snap, sti, att, site, X, wa, wb, d, k, True)
            stv[S_U] = u_stop
            return ST_DONE
        # one step: nstep counts steps so that u = nstep * du exactly (no drift of u)
        nstep = int(round(u / du)) + 1
        un = min(nstep * du, u_stop)
        snapshots(un, snap_u, snap, sti, att, site, X, wa, wb, d, k, False)
        u = un
        stv[S_U] = u
        # 1. breaking at the new u
        if bell:
            if koff > 0:
                nb = 0
                for i in range(N):
                    if att[i]:
                        f = k * math.sqrt(ext2(i, att, site, X, wa, wb, d, u))
                        if np.random.random() < 1.0 - math.exp(-koff * math.exp(f / cst[C_FB]) * dt):
                            plan_i[nb] = i
                            nb += 1
                for b in range(nb):
                    if not apply_event(EV_BREAK, plan_i[b], 0, u, Sc, rb, tu, cidx, cval, cp, X, att, site, occ,
                                       orig, broken, P0, Xs, gam, z, r, xbuf, wa, wb, cst, flg, stv, sti, evf, evi):
                        return ST_SINGULAR
        else:
            q = pending_avalanche(att, site, X, wa, wb, d, u, rho2)
            if q >= 0:
                if not apply_event(EV_BREAK, q, 0, u, Sc, rb, tu, cidx, cval, cp, X, att, site, occ, orig, broken,
                                   P0, Xs, gam, z, r, xbuf, wa, wb, cst, flg, stv, sti, evf, evi):
                    return ST_SINGULAR
        # 2. re-attachment: every detached spring, in random order, at the rates of this state
        if kon > 0:
            nd = 0
            for i in range(N):
                if exists[i] and not att[i]:
                    perm[nd] = i
                    nd += 1
            for a in range(nd - 1, 0, -1):  # Fisher-Yates
                b = int(np.random.random() * (a + 1))
                t = perm[a]
                perm[a] = perm[b]
                perm[b] = t
            na = 0
            m = sti[I_M]
            for a in range(nd):
                i = perm[a]
                n = attach_rates(i, u, mode, k, kBT, kon, Ecut, d, off, X, wa, wb, occ, cidx, cval, P0, Xs, gam, m, js,
                                 rs, gmax2)
                while n < 0:
                    js = np.empty(2 * js.shape[0], np.int64)
                    rs = np.empty(2 * rs.shape[0])
                    n = attach_rates(i, u, mode, k, kBT, kon, Ecut, d, off, X, wa, wb, occ, cidx, cval, P0, Xs, gam, m,
                                     js, rs, gmax2)
                tot = 0.0
                for t in range(n):
                    tot += rs[t]
                x1 = np.random.random()
                if n == 0 or x1 >= 1.0 - math.exp(-tot * dt):
                    continue
                x2 = np.random.random() * tot
                acc = 0.0
                jj = js[n - 1]
                for t in range(n):
                    acc += rs[t]
                    if x2 < acc:
                        jj = js[t]
                        break
                plan_i[na] = i
                plan_j[na] = jj
                na += 1
            for b in range(na):
                if occ[plan_j[b] + off] >= 0:
                    continue  # the site was taken earlier in this step
                if not apply_event(EV_ATTACH, plan_i[b], plan_j[b], u, Sc, rb, tu, cidx, cval, cp, X, att, site, occ,
                                   orig, broken, P0, Xs, gam, z, r, xbuf, wa, wb, cst, flg, stv, sti, evf, evi):
                    return ST_SINGULAR


@njit(cache=True)
def seed_rng(seed):
    np.random.seed(seed)


# ----------------------------------------------------------------------------- interpreted mode
# With NUMBA_DISABLE_JIT=1 (the bench's compiled-against-interpreted comparison, debugging) the
# registered BLAS / LAPACK symbols cannot be called from Python; the same operations go through
# numpy / scipy instead.
from numba.core import config as _nb_config  # noqa: E402

if _nb_config.DISABLE_JIT:
    import scipy.linalg.lapack as _lapack

    def syrk_upper(P, W, m, alpha):  # noqa: F811
        iu = np.triu_indices(P.shape[0])
        P[iu] += alpha * (W[:m].T @ W[:m])[iu]

    def spd_inverse(A):  # noqa: F811
        c, info = _lapack.dpotrf(A, lower=False)
        if info != 0:
            return False
        inv, info = _lapack.dpotri(c, lower=False)
        if info != 0:
            return False
        A[:, :] = np.triu(inv) + np.triu(inv, 1).T
        return True
