"""The banded factor store: K_A^-1 applied through a band Cholesky factor plus Sherman-Morrison terms.

One of the two stores behind :mod:`frontpile.engine.store` (``flg[F_STORE] == STORE_BANDED``,
operator from :mod:`frontpile.operators.band`), with the dense store's functions
(:mod:`frontpile.engine.store.dense`) and its groups, with other contents:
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

Nothing here holds an entry of the inverse: the compliance block C_i P C_i^T that the attachment
energies dU = relaxed / total need is one solve of the spring's two coupling vectors
(:func:`compliance_block`, O(n w) per spring instead of the dense store's O(1) reads).
"""

from __future__ import annotations

import numpy as np

from ..jit import njit
from ..layout import I_M, I_NREF, I_SINCE, I_WHY, WHY_ILLCOND
from .band_lapack import pbtrf
from .terms import (
    accept_rebuild,
    add_spring_stiffness,
    add_spring_terms,
    append_term,
    change_rhs,
    has_entries,
    refine_terms,
    sparse_dot,
    subtract_terms,
)


@njit(cache=True, fastmath=True)
def band_solve(Lf, Y, j0):
    """Y <- (L L^T)^-1 Y for both rows of Y (2, n) (rows zero before index j0), in place.

    Both rows share each pass over the factor (the solve is memory-bound, so two rows cost little more
    than one); fastmath lets the back substitution's dot products vectorise (a different summation order, the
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
def system_matrix(band, cidx, cval, att, k):
    """The band of K_A = K_ff + k sum_A C_i^T C_i."""
    A = band.copy()
    add_spring_stiffness(A, cidx, cval, att, k, np.bool_(True))
    return A


@njit(cache=True)
def apply_K(band, cidx, cval, att, k, Z):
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
def refine(Lf, Xs, gam, sti, z, res):
    """One step of iterative refinement of both rows of z given the residual res = r - K_A z."""
    dz = res.copy()
    band_solve(Lf, dz, np.int64(0))
    refine_terms(Xs, gam, sti[I_M], res, dz)
    z[0] += dz[0]
    z[1] += dz[1]


@njit(cache=True)
def refactor(opr, att, k, inv, stv, sti, u, measure):
    """Rebuild the factor of K_A from scratch and the solution from it (one refinement step); measure
    the drift of the updated solution as the dense store's refactor does.  False if not SPD (the
    factor and the solution are then left as they were)."""
    band, rb, tu, cidx, cval, cp, X = opr
    Lf, Xs, gam, z, r, xbuf = inv
    A = system_matrix(band, cidx, cval, att, k)
    if not pbtrf(A):
        sti[I_WHY] = WHY_ILLCOND
        return False
    Lf[:, :] = A
    sti[I_M] = 0
    zn = r.copy()
    band_solve(Lf, zn, np.int64(0))
    refine(Lf, Xs, gam, sti, zn, r - apply_K(band, cidx, cval, att, k, zn))
    accept_rebuild(zn, z, stv, sti, u, measure)
    return True


@njit(cache=True)
def base_solve(Lf, cidx, cval, i, xbuf):
    """xbuf[c] = (L L^T)^-1 c for both coupling vectors c of spring i, in one pass over the factor."""
    n = xbuf.shape[1]
    j0 = n
    for c in range(2):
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


@njit(cache=True)
def change_spring(i, sigma, Dx, att, opr, inv, stv, sti):
    """Attach (sigma = +k) or detach (sigma = -k) spring i (before its bookkeeping changes ``att``);
    the terms as the dense store's :func:`frontpile.engine.store.dense.change_spring` keeps them, a full
    term list rebuilding the factor first.  False if singular."""
    band, rb, tu, cidx, cval, cp, X = opr
    Lf, Xs, gam, z, r, xbuf = inv
    if sti[I_M] + 2 > Xs.shape[0]:
        since = sti[I_SINCE]  # a rebuild for room (the dense store folds): not a drift checkpoint
        if not refactor(opr, att, abs(sigma), inv, stv, sti, 0.0, np.bool_(False)):
            return False
        sti[I_NREF] -= 1
        sti[I_SINCE] = since
    base_solve(Lf, cidx, cval, i, xbuf)  # base solves of both components in one pass over the factor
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
        subtract_terms(Xs, gam, np.int64(0), m, ci, cv, x)
        den = append_term(ci, cv, x, sigma, z, Xs, gam, stv, sti)
        if den == 0.0:
            return False
        if c == 0:
            den_x = den
            done_x = True
        else:
            g_y = gam[m]
            done_y = True
    if done_x:
        change_rhs(cidx[i, 0], cval[i, 0], sigma, Dx, cp[i, 0], xbuf[0], den_x, xbuf[1], g_y, done_y, z, r)
    sti[I_SINCE] += 1
    return True


@njit(cache=True)
def compliance_block(i, cidx, cval, Lf, Xs, gam, m):
    """2x2 block C_i P C_i^T of the current compliance at spring i, as (g00, g01, g10, g11): both
    coupling vectors solved through the factor, then the terms."""
    xbuf = np.empty((2, Lf.shape[0]))
    base_solve(Lf, cidx, cval, i, xbuf)
    g = np.zeros(4)
    for c in range(2):
        for e in range(2):
            ci, cv = cidx[i, c], cval[i, c]
            di, dv = cidx[i, e], cval[i, e]
            s = sparse_dot(ci, cv, xbuf[e])
            for t in range(m):
                s -= gam[t] * sparse_dot(ci, cv, Xs[t]) * sparse_dot(di, dv, Xs[t])
            g[2 * c + e] = s
    return g[0], g[1], g[2], g[3]


def initial_solution(Lf, r):
    """z = K_A^-1 r for both rows of r, from the first factor (Python side of :func:`frontpile.engine.pack.pack`)."""
    z = r.copy()
    band_solve(Lf, z, 0)
    return z


def norm_bound(band, k):
    """A bound on |K_A|_inf for the backward error: the rows of the band's both triangles plus both
    components of a spring."""
    absb = np.abs(band)
    rows = absb.sum(axis=1)
    for t in range(1, absb.shape[1]):
        rows[t:] += absb[:-t, t]
    return float(rows.max()) + 2 * k


def batch_sizes(op) -> tuple[int, int]:
    """(stored terms before a rebuild, events between residual checks) of a run on ``op`` by default
    (:mod:`frontpile.operators.cache`'s: the rebuild's batch grows with the half-bandwidth; a check,
    one solve through the factor, at the large-interface interval)."""
    from ...operators.cache import LARGE_N, default_band_updates, default_check_every

    return default_band_updates(op.n_unknowns, op.w), default_check_every(LARGE_N)
