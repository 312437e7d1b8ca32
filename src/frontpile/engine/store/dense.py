"""The dense store: P = K_A^-1 kept as a dense base P0 plus rank-1 Sherman-Morrison terms.

One of the two stores behind :mod:`frontpile.engine.store` (the other: :mod:`frontpile.engine.store.banded`),
with the same functions: :func:`change_spring`, :func:`refactor`, :func:`apply_K`, :func:`refine`,
:func:`compliance_block`, and on the Python side :func:`initial_solution` and :func:`norm_bound`.
The terms themselves are :mod:`frontpile.engine.store.terms`.  Here the base is the dense inverse ``P0``
(its upper triangle), the operator ``opr[0]`` the dense condensed ``Sc``.  Applying P to a spring's
coupling vector reads rows of P0 (O(n) per entry) and the terms (O(n m)); when the term list is full
the terms are folded into P0 by symmetric rank-k updates (:func:`fold`, BLAS dsyrk or dgemm strips);
a rebuild is a Cholesky inverse of K_A (:func:`refactor`).

The groups ``opr`` and ``inv`` are the tuples of :class:`frontpile.engine.pack.EngineState`:
``opr = (Sc, rb, tu, cidx, cval, cp, X)``, ``inv = (P0, Xs, gam, z, r, xbuf)``.
"""

from __future__ import annotations

import math

import numpy as np

from ..jit import njit
from ..layout import I_M, I_NFOLD, I_SINCE
from .blas import gemm_strips_upper, spd_inverse, symv_upper, syrk_upper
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

# an inverse of at most GEMM_FOLD_MAX_N rows is folded by dgemm in strips of GEMM_FOLD_STRIP rows,
# both signs in one product per strip (faster there); a larger one by one dsyrk per sign (faster
# there): docs/design-notes.md, "The fold's BLAS call"; the engine's fold rate against this core's
# dsyrk is the last column of the bench:breakdown table (docs/benchmarks.md)
GEMM_FOLD_MAX_N = 800
GEMM_FOLD_STRIP = 24


@njit(cache=True)
def add_P0_row(P0, j, w, out):
    """out += w P0[j, :] from the upper triangle of P0 (row j from column j left of the diagonal,
    row j itself from the diagonal on): the same values as the full row of the symmetric P0."""
    n = P0.shape[0]
    for t in range(j):
        out[t] += w * P0[t, j]
    row = P0[j]
    for t in range(j, n):
        out[t] += w * row[t]


@njit(cache=True)
def apply_P(P0, Xs, gam, m, ci, cv, out):
    """out = P c for a sparse c (indices ci, values cv), P = P0 - sum_s gam_s x_s x_s^T (P0 read
    from its upper triangle)."""
    n = P0.shape[0]
    for t in range(n):
        out[t] = 0.0
    for a in range(ci.shape[0]):
        j = ci[a]
        if j >= 0:
            add_P0_row(P0, j, cv[a], out)
    subtract_terms(Xs, gam, np.int64(0), m, ci, cv, out)


@njit(cache=True)
def apply_P2(P0, Xs, gam, m, ci, cv, di, dv, out, out2, cf):
    """out = P c and out2 = P d with the stored terms read once (cf: scratch for their 2 x m
    coefficients): every entry is summed in the same order as by two calls of :func:`apply_P`."""
    n = P0.shape[0]
    for t in range(n):
        out[t] = 0.0
        out2[t] = 0.0
    for a in range(ci.shape[0]):
        j = ci[a]
        if j >= 0:
            add_P0_row(P0, j, cv[a], out)
    for a in range(di.shape[0]):
        j = di[a]
        if j >= 0:
            add_P0_row(P0, j, dv[a], out2)
    for s in range(m):
        xs = Xs[s]
        cf[0, s] = gam[s] * sparse_dot(ci, cv, xs)
        cf[1, s] = gam[s] * sparse_dot(di, dv, xs)
    sub_terms(Xs, cf, m, out, out2)


@njit(cache=True)
def sub_terms(Xs, cf, m, out, out2):
    """out -= sum_s cf[0, s] x_s and out2 -= sum_s cf[1, s] x_s, the terms subtracted one by one in
    the order s = 0, 1, ... at every entry (as apply_P's loop does; a zero coefficient subtracts a
    zero), eight terms per pass over out and out2, the last m mod 8 one by one: each pass loads and
    stores them once instead of once per term, which is what the one-term loop is bound by (a pass of
    four for the tail measured within the noise of the single ones: left out)."""
    n = out.shape[0]
    s = 0
    while s + 8 <= m:
        a0, a1, a2, a3 = cf[0, s], cf[0, s + 1], cf[0, s + 2], cf[0, s + 3]
        a4, a5, a6, a7 = cf[0, s + 4], cf[0, s + 5], cf[0, s + 6], cf[0, s + 7]
        b0, b1, b2, b3 = cf[1, s], cf[1, s + 1], cf[1, s + 2], cf[1, s + 3]
        b4, b5, b6, b7 = cf[1, s + 4], cf[1, s + 5], cf[1, s + 6], cf[1, s + 7]
        x0, x1, x2, x3 = Xs[s], Xs[s + 1], Xs[s + 2], Xs[s + 3]
        x4, x5, x6, x7 = Xs[s + 4], Xs[s + 5], Xs[s + 6], Xs[s + 7]
        for t in range(n):
            o = out[t]
            q = out2[t]
            o -= a0 * x0[t]
            q -= b0 * x0[t]
            o -= a1 * x1[t]
            q -= b1 * x1[t]
            o -= a2 * x2[t]
            q -= b2 * x2[t]
            o -= a3 * x3[t]
            q -= b3 * x3[t]
            o -= a4 * x4[t]
            q -= b4 * x4[t]
            o -= a5 * x5[t]
            q -= b5 * x5[t]
            o -= a6 * x6[t]
            q -= b6 * x6[t]
            o -= a7 * x7[t]
            q -= b7 * x7[t]
            out[t] = o
            out2[t] = q
        s += 8
    while s < m:
        a0 = cf[0, s]
        b0 = cf[1, s]
        x0 = Xs[s]
        for t in range(n):
            out[t] -= a0 * x0[t]
            out2[t] -= b0 * x0[t]
        s += 1


@njit(cache=True)
def fold(P0, Xs, gam, sti):
    """Fold the stored rank-1 terms into P0: P0 -= sum_s gam_s x_s x_s^T on P0's upper triangle: up to
    GEMM_FOLD_MAX_N rows as dgemm strips of X^T (G X), both signs at once; above, as two symmetric
    rank-k updates (terms with gam > 0 and with gam < 0, each scaled by sqrt|gam|).

    The strict lower triangle is not mirrored (that copy cost as much as the two updates at n = 2000):
    after a fold only the upper triangle of P0 is current, and every reader takes P0 from it
    (:func:`add_P0_row`, :func:`refine` by dsymv, :func:`frontpile.engine.state_of_u.compliance_block`)."""
    m = sti[I_M]
    if m == 0:
        return
    n = P0.shape[0]
    W = np.empty((m, n))
    if n <= GEMM_FOLD_MAX_N:  # both signs at once: P0 -= X^T (G X), in strips
        for s in range(m):
            g = gam[s]
            xs = Xs[s]
            w = W[s]
            for t in range(n):
                w[t] = g * xs[t]
        gemm_strips_upper(P0, Xs, W, m, GEMM_FOLD_STRIP)
    else:
        for sign in (1.0, -1.0):
            q = np.int64(0)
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
    sti[I_M] = 0
    sti[I_NFOLD] += 1


@njit(cache=True)
def system_matrix(Sc, cidx, cval, att, k):
    """K_A = Sc + k sum_A C_i^T C_i (dense)."""
    K = Sc.copy()
    add_spring_stiffness(K, cidx, cval, att, k, np.bool_(False))
    return K


@njit(cache=True)
def refactor(opr, att, k, inv, stv, sti, u, measure):
    """Rebuild P0 = K_A^-1 from scratch and the solution from it (two refinement steps); measure the
    drift of the updated solution (unless the rebuild was asked for by the update-error bound, right
    after the update it distrusts).  Always True: a K_A that is not positive definite is inverted by LU."""
    Sc, rb, tu, cidx, cval, cp, X = opr
    P0, Xs, gam, z, r, xbuf = inv
    K = system_matrix(Sc, cidx, cval, att, k)
    P0[:, :] = K
    if not spd_inverse(P0):  # Cholesky inverse (n^3 flops); LU (inv, 2 n^3) if K_A is not positive definite
        P = np.linalg.inv(K)
        P0[:, :] = 0.5 * (P + P.T)
    sti[I_M] = 0
    zn = np.empty_like(z)
    for c in range(2):
        zn[c] = np.dot(P0, r[c])
    for _ in range(2):
        refine(P0, Xs, gam, sti, zn, r - np.dot(zn, K))
    accept_rebuild(zn, z, stv, sti, u, measure)
    return True


@njit(cache=True)
def apply_K(Sc, cidx, cval, att, k, Z):
    """K_A z for each row z of Z, K_A = Sc + k sum_A C_i^T C_i (one BLAS dsymv per row over the upper
    triangle of the symmetric Sc: half the memory of a dgemv, and a two-row dgemm or dsymm first
    copies Sc into its packed layout)."""
    V = np.empty_like(Z)
    symv_upper(Sc, Z, V)
    add_spring_terms(cidx, cval, att, k, Z, V)
    return V


@njit(cache=True)
def refine(P0, Xs, gam, sti, z, res):
    """One step of iterative refinement of z with the current (updated) inverse, given the residual
    res = r - K_A z of both rows."""
    dzs = np.empty_like(res)
    symv_upper(P0, res, dzs)  # the folded inverse times both rows, from its upper triangle
    refine_terms(Xs, gam, sti[I_M], res, dzs)
    z[0] += dzs[0]
    z[1] += dzs[1]


@njit(cache=True)
def change_spring(i, sigma, Dx, att, opr, inv, stv, sti):
    """Attach (sigma = +k) or detach (sigma = -k) spring i with horizontal offset Dx = X_i - s_j
    (before its bookkeeping changes ``att``).

    Updates z (u_b = z0 + z1 u) and the right-hand side r exactly (Sherman-Morrison, one rank-1
    term per component, :func:`frontpile.engine.store.terms.append_term`); a full term list is folded
    into P0 first.  Returns False if the system would become singular.
    """
    Sc, rb, tu, cidx, cval, cp, X = opr
    P0, Xs, gam, z, r, xbuf = inv
    if sti[I_M] + 2 > Xs.shape[0]:
        fold(P0, Xs, gam, sti)
    den_x = 1.0
    g_y = 0.0
    done_x = False
    done_y = False
    both = has_entries(cidx[i, 0]) and has_entries(cidx[i, 1])
    if both:  # both columns in one pass over the stored terms; the y column gets the x term below
        apply_P2(P0, Xs, gam, sti[I_M], cidx[i, 0], cval[i, 0], cidx[i, 1], cval[i, 1], xbuf[0], xbuf[1],
                 np.empty((2, sti[I_M])))
    for c in range(2):
        ci = cidx[i, c]
        cv = cval[i, c]
        if not has_entries(ci):
            continue
        x = xbuf[c]
        m = sti[I_M]
        if not both:
            apply_P(P0, Xs, gam, m, ci, cv, x)
        elif c == 1:  # the term the x column just added, last, as apply_P would subtract it
            subtract_terms(Xs, gam, m - 1, m, ci, cv, x)
        den = append_term(ci, cv, x, sigma, z, Xs, gam, stv, sti)
        if den == 0.0:
            return False
        if c == 0:
            den_x = den
            done_x = True
        else:
            g_y = gam[m]
            done_y = True
    if done_x:  # P' c_x after both terms from the x column in place (already stored in Xs): no temporaries
        change_rhs(cidx[i, 0], cval[i, 0], sigma, Dx, cp[i, 0], xbuf[0], den_x, xbuf[1], g_y, done_y, z, r)
    sti[I_SINCE] += 1
    return True


@njit(cache=True)
def compliance_block(i, cidx, cval, P0, Xs, gam, m):
    """2x2 block C_i P C_i^T of the current compliance at spring i, as (g00, g01, g10, g11), from
    the entries of P0 (upper triangle) and the terms."""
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
                        s += cv[a] * dv[b] * P0[min(ci[a], di[b]), max(ci[a], di[b])]  # upper triangle
            for t in range(m):
                s -= gam[t] * sparse_dot(ci, cv, Xs[t]) * sparse_dot(di, dv, Xs[t])
            g[2 * c + e] = s
    return g[0], g[1], g[2], g[3]


def initial_solution(P0, r):
    """z = K_A^-1 r for both rows of r, from the first inverse (Python side of :func:`frontpile.engine.pack.pack`)."""
    return np.stack([P0 @ r[0], P0 @ r[1]])


def norm_bound(Sc, k):
    """A bound on |K_A|_inf for the backward error: the rows of Sc plus both components of a spring."""
    return float(np.abs(Sc).sum(axis=1).max()) + 2 * k


def batch_sizes(op) -> tuple[int, int]:
    """(stored terms before a fold, events between residual checks) of a run on ``op`` by default
    (:mod:`frontpile.operators.cache`'s sizes for its interface DOFs)."""
    from ...operators.cache import default_check_every, default_n_updates

    return default_n_updates(op.n_unknowns), default_check_every(op.n_unknowns)
