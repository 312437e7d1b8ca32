"""The inverse store: P = K_A^-1 kept as a dense base plus rank-1 Sherman-Morrison terms.

With the attached set fixed, the free interface displacements solve ``K_A u_b = r0 + r1 u`` with
``K_A = Sc + k sum_A C_i^T C_i``, so ``u_b(u) = z0 + z1 u`` is affine in the grip displacement ``u``.
``P = K_A^-1`` is kept as a dense base ``P0`` plus a list of rank-1 terms (``P = P0 - sum_s gam_s x_s
x_s^T``); a break (``sigma = -k``) or an attachment (``sigma = +k``) of spring ``i`` appends one term
per displacement component (:func:`change_spring`), costing O(n m) for ``m`` stored terms.  When the
list is full the terms are folded into ``P0`` by symmetric rank-k updates (:func:`fold`, BLAS dsyrk).
:func:`keep_accurate` runs after every update: every ``flg[F_REFACT]`` events ``P0`` is rebuilt from
scratch (:func:`refactor`, a Cholesky inverse of K_A) and the updated solution compared with a fresh solve (the
largest relative difference is the reported drift); every ``flg[F_CHECK]`` events, or when the
accumulated error bound passes ``ERR_REFACTOR``, the backward error of the updated solution is
measured and the solution refined (:func:`refine`) or, if that fails, the inverse rebuilt.

The groups ``opr`` and ``inv`` are the tuples of :class:`frontpile.engine.pack.EngineState`:
``opr = (Sc, rb, tu, cidx, cval, cp, X)``, ``inv = (P0, Xs, gam, z, r, xbuf)``.
"""

from __future__ import annotations

import math

import numpy as np

from .blas import gemm_strips_upper, spd_inverse, symv_upper, syrk_upper
from .jit import njit
from .layout import C_SCN, F_CHECK, F_REFACT, I_M, I_NCHK, I_NFOLD, I_NREF, I_NRES, I_SINCE, I_WHY, S_DRIFT, S_ERR, WHY_ILLCOND

# an update's error bound eps / den^2 is accumulated; past this the solution is checked (and refined)
# at once.  With 1e-11 the force balance reached 1.3e-9 relative on a stress-grid trajectory with stiff
# springs (k = 300 pN/nm, k_on0 = 1e4 /s, the one a first variant of zero_where_unloaded took, 3662554):
# breaks with den ~ 1e-2 carried it there two events before the bound tripped.  The kept check's own
# trajectory passes with either value; at default stiffness the bound stays near 1e-13 between the
# periodic checks, so the tighter value rarely acts
ERR_REFACTOR = 1e-12
# every flg[F_CHECK] events (frontpile.simulate.default_check_every: fewer checks on large interfaces,
# where each check's two passes over the dense Sc weigh more) the relative backward error of the
# updated solution is measured; above RES_TOL the solution gets up to REFINE_STEPS steps of iterative
# refinement, and if it is still above, the inverse is rebuilt
RES_TOL = 1e-13
REFINE_STEPS = 3
# z0 below this fraction of the field z0 + z1 u, where r0 = 0, is round-off (zero_where_unloaded)
ZERO_ROW_TOL = 1e-11
# an inverse of at most GEMM_FOLD_MAX_N rows is folded by dgemm in strips of GEMM_FOLD_STRIP rows,
# both signs in one product per strip; a larger one by one dsyrk per sign.  Timed alone on 48 random
# terms, one thread: the strips took 0.84 of the two dsyrk at n = 300, 0.85 at 400, 0.87 at 600,
# 0.93 at 800 and 1.06 at 998 (strips of 32 or 48 rows were no faster than 24); the engine's fold
# rate against this core's dsyrk is the last column of the bench:breakdown table (docs/benchmarks.md)
GEMM_FOLD_MAX_N = 800
GEMM_FOLD_STRIP = 24


@njit(cache=True)
def sparse_dot(ci, cv, v):
    """c . v for a sparse c (indices ci, -1 for none; values cv)."""
    s = 0.0
    for a in range(ci.shape[0]):
        j = ci[a]
        if j >= 0:
            s += cv[a] * v[j]
    return s


@njit(cache=True)
def has_entries(ci):
    """Whether the sparse row with indices ci has any entry."""
    for a in range(ci.shape[0]):
        if ci[a] >= 0:
            return True
    return False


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
    for s in range(m):
        coef = gam[s] * sparse_dot(ci, cv, Xs[s])
        if coef != 0.0:
            xs = Xs[s]
            for t in range(n):
                out[t] -= coef * xs[t]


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
    (:func:`add_P0_row`, :func:`refine` by dsymv, :func:`frontpile.engine.geometry.compliance_block`)."""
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
def refactor(opr, att, k, inv, stv, sti, u, measure=True):
    """Rebuild P0 = K_A^-1 from scratch; measure the drift of the updated solution (unless the
    rebuild was asked for by the update-error bound, right after the update it distrusts)."""
    Sc, rb, tu, cidx, cval, cp, X = opr
    P0, Xs, gam, z, r, xbuf = inv
    K = system_matrix(Sc, cidx, cval, att, k)
    P0[:, :] = K
    if not spd_inverse(P0):  # Cholesky inverse (n^3 flops); LU (inv, 2 n^3) if K_A is not positive definite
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
    """K_A z for each row z of Z, K_A = Sc + k sum_A C_i^T C_i (one BLAS dsymv per row over the upper
    triangle of the symmetric Sc: half the memory of a dgemv, and a two-row dgemm or dsymm first
    copies Sc into its packed layout)."""
    V = np.empty_like(Z)
    symv_upper(Sc, Z, V)
    add_spring_terms(cidx, cval, att, k, Z, V)
    return V


@njit(cache=True)
def add_spring_terms(cidx, cval, att, k, Z, V):
    """V += k sum_A C_i^T C_i z for each row z of Z: the attached springs' part of K_A z (shared by
    the dense and the banded store)."""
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
def zero_where_unloaded(z, r, u):
    """Set z0 = 0, the exact solution of K_A z0 = 0, if r0 is exactly 0 and z0 is no more than
    round-off on the field at u (max |z0| <= ZERO_ROW_TOL max |z0 + z1 u|); returns whether it did.

    r0 collects the attached springs' offsets from their own sites; when the last spring off its own
    site breaks, r0 is back to exactly zero (each entry is added and subtracted by the same spring),
    but z0, updated term by term, keeps the round-off of the offsets it carried.  The residual check
    measures row 0 relative to its own size, which is then round-off over nothing, and refinement
    cannot bring that down: before this, such a check rebuilt a sound inverse, O(n^3), about once per
    trajectory at N = 1001 thin (z0 there: 5e-13 of the field).  A larger z0 is not round-off but
    the error of the updated inverse (stiff springs, tests/test_stability.py: 2e-8 to 1e-6 of the
    field), and is left for refinement and, failing that, the rebuild."""
    for t in range(r.shape[1]):
        if r[0, t] != 0.0:
            return False
    g0 = 0.0
    gf = 0.0
    for t in range(z.shape[1]):
        g0 = max(g0, abs(z[0, t]))
        gf = max(gf, abs(z[0, t] + z[1, t] * u))
    if g0 > ZERO_ROW_TOL * gf:
        return False
    for t in range(z.shape[1]):
        z[0, t] = 0.0
    return True


@njit(cache=True)
def refine(P0, Xs, gam, sti, z, res):
    """One step of iterative refinement of z with the current (updated) inverse, given the residual
    res = r - K_A z of both rows."""
    m = sti[I_M]
    dzs = np.empty_like(res)
    symv_upper(P0, res, dzs)  # the folded inverse times both rows, from its upper triangle
    for c in range(2):
        dz = dzs[c]
        for s in range(m):
            coef = gam[s] * np.dot(Xs[s], res[c])
            dz -= coef * Xs[s]
        z[c] += dz


@njit(cache=True)
def change_spring(i, sigma, Dx, opr, inv, stv, sti):
    """Attach (sigma = +k) or detach (sigma = -k) spring i with horizontal offset Dx = X_i - s_j.

    Updates z (u_b = z0 + z1 u) and the right-hand side r exactly (Sherman-Morrison, one rank-1
    term per component).  Returns False if the system would become singular.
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
            coef = gam[m - 1] * sparse_dot(ci, cv, Xs[m - 1])
            if coef != 0.0:
                xs = Xs[m - 1]
                for t in range(x.shape[0]):
                    x[t] -= coef * xs[t]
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
        # px = P' c_x after both terms, in place of the x column (already stored in Xs): no temporaries
        px = xbuf[0]
        x1 = xbuf[1]
        cy = g_y * sparse_dot(cix, cvx, x1) if done_y else 0.0
        a0 = -sigma * Dx
        a1 = -sigma * cp[i, 0]
        for t in range(px.shape[0]):
            v = px[t] / den_x
            if done_y:
                v -= cy * x1[t]
            z[0, t] += a0 * v
            z[1, t] += a1 * v
        for a in range(cix.shape[0]):
            j = cix[a]
            if j >= 0:
                r[0, j] += a0 * cvx[a]
                r[1, j] += a1 * cvx[a]
    sti[I_SINCE] += 1
    return True


@njit(cache=True)
def keep_accurate(opr, att, k, inv, cst, flg, stv, sti, u):
    """After an update: rebuild the inverse every flg[F_REFACT] events; else, every flg[F_CHECK]
    events or when the error bound asks, measure the backward error and refine (or rebuild)."""
    Sc, rb, tu, cidx, cval, cp, X = opr
    P0, Xs, gam, z, r, xbuf = inv
    if sti[I_SINCE] >= flg[F_REFACT]:
        refactor(opr, att, k, inv, stv, sti, u, np.bool_(True))
    elif stv[S_ERR] > ERR_REFACTOR or sti[I_SINCE] % flg[F_CHECK] == 0:
        # iterative refinement keeps the updated solution at round-off (O(n^2)): the residual
        # of both rows costs one pass over Sc; only if it is above RES_TOL is z refined, and
        # only if REFINE_STEPS steps do not bring it under RES_TOL (the stored inverse itself
        # went bad) is the inverse rebuilt (O(n^3))
        res = r - apply_K(Sc, cidx, cval, att, k, z)
        stv[S_ERR] = 0.0
        sti[I_NRES] += 1
        if backward_error(res, z, r, cst[C_SCN]) > RES_TOL:
            if zero_where_unloaded(z, r, u):  # row 0's error was round-off over nothing; z0 = 0 is exact
                res = r - apply_K(Sc, cidx, cval, att, k, z)
            # up to REFINE_STEPS steps (each one pass over the upper triangle of P0, two over Sc) before
            # the O(n^3) rebuild
            ok = False
            for _ in range(REFINE_STEPS):
                refine(P0, Xs, gam, sti, z, res)
                res = r - apply_K(Sc, cidx, cval, att, k, z)
                if backward_error(res, z, r, cst[C_SCN]) <= RES_TOL:
                    ok = True
                    break
            if not ok:
                refactor(opr, att, k, inv, stv, sti, u, np.bool_(False))
