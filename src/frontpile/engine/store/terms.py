"""The Sherman-Morrison bookkeeping both stores of K_A^-1 share.

With the attached set fixed, the free interface displacements solve ``K_A u_b = r0 + r1 u``, so
``u_b(u) = z0 + z1 u`` (the rows of ``z``) is affine in the grip displacement ``u``.  A store keeps
``P = K_A^-1`` as a base it can apply (:mod:`frontpile.engine.store.dense`: a dense inverse;
:mod:`frontpile.engine.store.banded`: a band Cholesky factor) plus a list of rank-1 terms,
``P = base - sum_s gam_s x_s x_s^T``.  A break (``sigma = -k``) or an attachment (``sigma = +k``) of
spring ``i`` appends one term per displacement component: the store applies ``P`` to the component's
coupling vector ``c`` (``x = P c``), and :func:`append_term` does the rest, the same for every store;
:func:`change_rhs` then moves the right-hand side.  When a store rebuilds its base from scratch,
:func:`accept_rebuild` measures how far the updated solution had drifted from the fresh one.

The residual check (the schedule is :func:`frontpile.engine.store.keep_accurate`) uses
:func:`backward_error`, :func:`zero_where_unloaded` and :func:`add_spring_terms`; its tolerances are
the constants below.
"""

from __future__ import annotations

import numpy as np

from ..jit import njit
from ..layout import I_M, I_NCHK, I_NREF, I_SINCE, I_WHY, S_DRIFT, S_ERR, WHY_ILLCOND

# an update's error bound eps / den^2 is accumulated; past this the solution is checked (and refined)
# at once, before breaks with small denominators (stiff springs) carry the force balance off; at
# default stiffness the bound stays below it between the periodic checks, so it rarely acts
# (docs/design-notes.md, "The residual check on round-off")
ERR_REFACTOR = 1e-12
# every flg[F_CHECK] events (frontpile.operators.cache.default_check_every: fewer checks on large interfaces,
# where each check's two passes over the dense Sc weigh more) the relative backward error of the
# updated solution is measured; above RES_TOL the solution gets up to REFINE_STEPS steps of iterative
# refinement, and if it is still above, the base is rebuilt
RES_TOL = 1e-13
REFINE_STEPS = 3
# z0 below this fraction of the field z0 + z1 u, where r0 = 0, is round-off (zero_where_unloaded)
ZERO_ROW_TOL = 1e-11
# a term whose denominator 1 + sigma c.x is at or below this makes K_A singular (the update is refused)
DEN_MIN = 1e-13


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
def subtract_terms(Xs, gam, first, m, ci, cv, x):
    """x -= sum_s gam_s (c . x_s) x_s over the stored terms first <= s < m, one by one, for the sparse
    c: the terms applied after the base."""
    n = x.shape[0]
    for s in range(first, m):
        coef = gam[s] * sparse_dot(ci, cv, Xs[s])
        if coef != 0.0:
            xs = Xs[s]
            for t in range(n):
                x[t] -= coef * xs[t]


@njit(cache=True)
def refine_terms(Xs, gam, m, res, dz):
    """dz[c] -= sum_s gam_s (x_s . res[c]) x_s for both rows: the stored terms' part of a refinement
    step dz = P res, after the store applied its base to res."""
    for c in range(2):
        for s in range(m):
            coef = gam[s] * np.dot(Xs[s], res[c])
            dz[c] -= coef * Xs[s]


@njit(cache=True)
def append_term(ci, cv, x, sigma, z, Xs, gam, stv, sti):
    """Append the term of one component of a spring change, given x = P c (P before the change).

    Updates z by Sherman-Morrison (z <- z - g (c . z) x, g = sigma / (1 + sigma c . x)), stores x and
    g as the next term and adds the update's error bound eps / den^2.  Returns den, or 0.0 (with the
    reason set) if the change would make K_A singular."""
    cx = sparse_dot(ci, cv, x)
    den = 1.0 + sigma * cx
    if not den > DEN_MIN:
        sti[I_WHY] = WHY_ILLCOND
        return 0.0
    stv[S_ERR] += 2.2e-16 / (den * den)
    g = sigma / den
    cz0 = sparse_dot(ci, cv, z[0])
    cz1 = sparse_dot(ci, cv, z[1])
    n = x.shape[0]
    for t in range(n):
        z[0, t] -= g * cz0 * x[t]
        z[1, t] -= g * cz1 * x[t]
    m = sti[I_M]
    Xs[m, :] = x
    gam[m] = g
    sti[I_M] = m + 1
    return den


@njit(cache=True)
def change_rhs(cix, cvx, sigma, Dx, cpx, px, den_x, x1, g_y, done_y, z, r):
    """The right-hand side change of a spring change (x component only): dr = -sigma c_x (Dx + cp_x u),
    and its effect on z through P' c_x = px / den_x - g_y (c_x . x1) x1 (P' after both terms; px = P c_x
    before the change, x1 the y column's term vector, done_y whether there was one)."""
    cy = g_y * sparse_dot(cix, cvx, x1) if done_y else 0.0
    a0 = -sigma * Dx
    a1 = -sigma * cpx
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


@njit(cache=True)
def accept_rebuild(zn, z, stv, sti, u, measure):
    """Take the fresh solution zn of a rebuilt base as z; if ``measure``, record the drift of the
    updated z against it (the largest relative error of the field z0 + z1 u at u, or of its slope z1,
    each against its own size) as a checkpoint.  The stored terms were dropped by the rebuild."""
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


@njit(cache=True)
def add_spring_stiffness(A, cidx, cval, att, k, band):
    """A += k sum_A C_i^T C_i, the attached springs' stiffness: into a dense matrix (``band`` False), or
    into a lower band (``band`` True, the layout of :mod:`frontpile.operators.band`: the entry of rows
    j and j + t at ``A[j, t]``, so only t >= 0 is written)."""
    for i in range(att.shape[0]):
        if att[i]:
            for c in range(2):
                ci = cidx[i, c]
                cv = cval[i, c]
                for a in range(ci.shape[0]):
                    if ci[a] < 0:
                        continue
                    for b in range(ci.shape[0]):
                        if band:
                            if ci[b] >= ci[a]:
                                A[ci[a], ci[b] - ci[a]] += k * cv[a] * cv[b]
                        elif ci[b] >= 0:
                            A[ci[a], ci[b]] += k * cv[a] * cv[b]


@njit(cache=True)
def add_spring_terms(cidx, cval, att, k, Z, V):
    """V += k sum_A C_i^T C_i z for each row z of Z: the attached springs' part of K_A z."""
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
    cannot bring that down: without this the check would rebuild a sound base (docs/design-notes.md,
    "The residual check on round-off").  A larger z0 is not round-off but the error of the updated
    base (stiff springs, tests/test_stability.py), and is left for refinement and, failing that, the
    rebuild."""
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
