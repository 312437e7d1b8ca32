"""The banded factor store: K_A^-1 applied through a band Cholesky factor plus Sherman-Morrison terms.

The banded path (``flg[F_SOLVER] == SOLVER_BANDED``, operator from :mod:`frontpile.band_operator`)
keeps the same groups as the dense store (:mod:`frontpile.engine.inverse`), with other contents:
``opr[0]`` is the lower band of the free-DOF stiffness ``K_ff`` (n x (w + 1)) instead of the dense
condensed ``Sc``, and ``inv[0]`` the lower band Cholesky factor ``L`` of ``K_A`` at the last rebuild
(``band[j, t] = L[j + t, j]``) instead of the dense inverse.  Then

    P = K_A^-1 = L^-T L^-1 - sum_s gam_s x_s x_s^T,

one rank-1 term per displacement component of each break or attachment since the rebuild, exactly as
the dense store keeps them.  Applying P to a spring's coupling vector is one forward substitution from
the vector's first entry and one back substitution, both components together (O(n w)), plus the
terms (O(n m)).  When the term list is full the factor is rebuilt from scratch (``n w^2 / 2`` flops,
no fold: a factor cannot absorb terms cheaply), which is also what the periodic drift measurement and
the residual check's last resort do.  Nothing is truncated: every solve is exact to round-off.

Nothing here reads an entry of the inverse, so the attachment energies dU = relaxed / total (which
need the compliance block C_i P C_i^T) are not available on this path (:mod:`frontpile.simulate`
refuses them).
"""

from __future__ import annotations

import math

import numpy as np

from .band_lapack import pbtrf
from .inverse import (
    ERR_REFACTOR,
    REFINE_STEPS,
    RES_TOL,
    add_spring_terms,
    backward_error,
    has_entries,
    sparse_dot,
    zero_where_unloaded,
)
from .jit import njit
from .layout import C_SCN, F_CHECK, F_REFACT, I_M, I_NCHK, I_NREF, I_SINCE, I_WHY, S_DRIFT, S_ERR, WHY_ILLCOND


@njit(cache=True)
def band_cholesky(A):
    """Lower band Cholesky factor of the band A (n x (w + 1)) in place; False if not positive definite.

    The plain column algorithm, the reference for LAPACK's blocked dpbtrf (:func:`pbtrf`, ~3x faster),
    which the store uses."""
    n, w1 = A.shape
    w = w1 - 1
    for j in range(n):
        ajj = A[j, 0]
        if not ajj > 0.0:
            return False
        ajj = math.sqrt(ajj)
        A[j, 0] = ajj
        kn = min(w, n - 1 - j)
        inv = 1.0 / ajj
        for t in range(1, kn + 1):
            A[j, t] *= inv
        for c in range(1, kn + 1):
            vc = A[j, c]
            if vc != 0.0:
                row = A[j + c]
                for t in range(c, kn + 1):
                    row[t - c] -= A[j, t] * vc
    return True


@njit(cache=True, fastmath=True)
def band_solve(Lf, Y, j0):
    """Y <- (L L^T)^-1 Y for both rows of Y (2, n) (rows zero before index j0), in place.

    Both rows share each pass over the factor (memory-bound: ~1.6x faster than one row at a time);
    fastmath lets the back substitution's dot products vectorise (a different summation order, the
    same round-off level)."""
    n, w1 = Lf.shape
    w = w1 - 1
    y0 = Y[0]
    y1 = Y[1]
    for j in range(j0, n):  # forward: L y = b, column by column (axpy)
        dj = 1.0 / Lf[j, 0]
        a = y0[j] * dj
        b = y1[j] * dj
        y0[j] = a
        y1[j] = b
        kn = min(w, n - 1 - j)
        row = Lf[j]
        for t in range(1, kn + 1):
            y0[j + t] -= row[t] * a
            y1[j + t] -= row[t] * b
    for j in range(n - 1, -1, -1):  # backward: L^T x = y (dot products)
        kn = min(w, n - 1 - j)
        row = Lf[j]
        s0 = y0[j]
        s1 = y1[j]
        for t in range(1, kn + 1):
            s0 -= row[t] * y0[j + t]
            s1 -= row[t] * y1[j + t]
        dj = 1.0 / row[0]
        y0[j] = s0 * dj
        y1[j] = s1 * dj


@njit(cache=True)
def band_system(band, cidx, cval, att, k):
    """The band of K_A = K_ff + k sum_A C_i^T C_i."""
    A = band.copy()
    for i in range(att.shape[0]):
        if att[i]:
            for c in range(2):
                ci = cidx[i, c]
                cv = cval[i, c]
                for a in range(ci.shape[0]):
                    if ci[a] < 0:
                        continue
                    for b in range(ci.shape[0]):
                        if ci[b] >= ci[a]:
                            A[ci[a], ci[b] - ci[a]] += k * cv[a] * cv[b]
    return A


@njit(cache=True)
def band_apply_K(band, cidx, cval, att, k, Z):
    """K_A z for each row z of Z."""
    n, w1 = band.shape
    V = np.zeros_like(Z)
    for c in range(Z.shape[0]):
        z = Z[c]
        v = V[c]
        for j in range(n):
            kn = min(w1 - 1, n - 1 - j)
            s = band[j, 0] * z[j]
            zj = z[j]
            for t in range(1, kn + 1):
                a = band[j, t]
                s += a * z[j + t]
                v[j + t] += a * zj
            v[j] += s
    add_spring_terms(cidx, cval, att, k, Z, V)
    return V


@njit(cache=True)
def subtract_terms(Xs, gam, m, ci, cv, x):
    """x -= sum_s gam_s (c . x_s) x_s for the sparse c (the stored terms applied after the base)."""
    n = x.shape[0]
    for s in range(m):
        coef = gam[s] * sparse_dot(ci, cv, Xs[s])
        if coef != 0.0:
            xs = Xs[s]
            for t in range(n):
                x[t] -= coef * xs[t]


@njit(cache=True)
def refine_band(Lf, Xs, gam, sti, z, res):
    """One step of iterative refinement of both rows of z given the residual res = r - K_A z."""
    m = sti[I_M]
    dz = res.copy()
    band_solve(Lf, dz, np.int64(0))
    for c in range(2):
        for s in range(m):
            coef = gam[s] * np.dot(Xs[s], res[c])
            dz[c] -= coef * Xs[s]
        z[c] += dz[c]


@njit(cache=True)
def refactor_band(opr, att, k, inv, stv, sti, u, measure=True):
    """Rebuild the factor of K_A from scratch and the solution from it (one refinement step); measure
    the drift of the updated solution as the dense store's refactor does.  False if not SPD."""
    band, rb, tu, cidx, cval, cp, X = opr
    Lf, Xs, gam, z, r, xbuf = inv
    A = band_system(band, cidx, cval, att, k)
    if not pbtrf(A):
        sti[I_WHY] = WHY_ILLCOND
        return False
    Lf[:, :] = A
    sti[I_M] = 0
    zn = r.copy()
    band_solve(Lf, zn, np.int64(0))
    refine_band(Lf, Xs, gam, sti, zn, r - band_apply_K(band, cidx, cval, att, k, zn))
    e0 = 0.0
    s0 = 0.0
    e1 = 0.0
    s1 = 0.0
    for t in range(zn.shape[1]):
        e0 = max(e0, abs(zn[0, t] + zn[1, t] * u - z[0, t] - z[1, t] * u))
        s0 = max(s0, abs(zn[0, t] + zn[1, t] * u))
        e1 = max(e1, abs(zn[1, t] - z[1, t]))
        s1 = max(s1, abs(zn[1, t]))
    dr = max(e0 / s0 if s0 > 0 else 0.0, e1 / s1 if s1 > 0 else 0.0)
    if measure:
        sti[I_NCHK] += 1
        if dr > stv[S_DRIFT]:
            stv[S_DRIFT] = dr
    z[:, :] = zn
    sti[I_NREF] += 1
    sti[I_SINCE] = 0
    stv[S_ERR] = 0.0
    return True


@njit(cache=True)
def change_spring_band(i, sigma, Dx, att, opr, inv, stv, sti):
    """Attach (sigma = +k) or detach (sigma = -k) spring i (before its bookkeeping changes ``att``);
    the banded twin of :func:`frontpile.engine.inverse.change_spring`.  False if singular."""
    band, rb, tu, cidx, cval, cp, X = opr
    Lf, Xs, gam, z, r, xbuf = inv
    if sti[I_M] + 2 > Xs.shape[0]:
        since = sti[I_SINCE]  # a rebuild for room (the dense store folds): not a drift checkpoint
        if not refactor_band(opr, att, abs(sigma), inv, stv, sti, 0.0, np.bool_(False)):
            return False
        sti[I_NREF] -= 1
        sti[I_SINCE] = since
    n = z.shape[1]
    j0 = n
    for c in range(2):  # base solves of both components in one pass over the factor
        ci = cidx[i, c]
        cv = cval[i, c]
        for t in range(n):
            xbuf[c, t] = 0.0
        for a in range(ci.shape[0]):
            if ci[a] >= 0:
                xbuf[c, ci[a]] += cv[a]
                j0 = min(j0, ci[a])
    if j0 < n:
        band_solve(Lf, xbuf, j0)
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
        subtract_terms(Xs, gam, m, ci, cv, x)
        cx = sparse_dot(ci, cv, x)
        den = 1.0 + sigma * cx
        if not den > 1e-13:
            sti[I_WHY] = WHY_ILLCOND
            return False
        stv[S_ERR] += 2.2e-16 / (den * den)
        g = sigma / den
        cz0 = sparse_dot(ci, cv, z[0])
        cz1 = sparse_dot(ci, cv, z[1])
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
    if done_x:  # right-hand side change (x only): dr = -sigma c_x (Dx + cp_x u)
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


@njit(cache=True)
def keep_accurate_band(opr, att, k, inv, cst, flg, stv, sti, u):
    """The banded twin of :func:`frontpile.engine.inverse.keep_accurate` (same schedule and tolerances)."""
    band, rb, tu, cidx, cval, cp, X = opr
    Lf, Xs, gam, z, r, xbuf = inv
    if sti[I_SINCE] >= flg[F_REFACT]:
        refactor_band(opr, att, k, inv, stv, sti, u, np.bool_(True))
    elif stv[S_ERR] > ERR_REFACTOR or sti[I_SINCE] % flg[F_CHECK] == 0:
        res = r - band_apply_K(band, cidx, cval, att, k, z)
        stv[S_ERR] = 0.0
        if backward_error(res, z, r, cst[C_SCN]) > RES_TOL:
            if zero_where_unloaded(z, r, u):  # as in keep_accurate: z0 = 0 is exact, refine row 1
                res = r - band_apply_K(band, cidx, cval, att, k, z)
            ok = False
            for _ in range(REFINE_STEPS):
                refine_band(Lf, Xs, gam, sti, z, res)
                res = r - band_apply_K(band, cidx, cval, att, k, z)
                if backward_error(res, z, r, cst[C_SCN]) <= RES_TOL:
                    ok = True
                    break
            if not ok:
                refactor_band(opr, att, k, inv, stv, sti, u, np.bool_(False))
