"""The state as a function of the grip displacement u, for a fixed attached set.

Every spring point moves affinely, w_i(u) = wa_i + wb_i u (from u_b = z0 + z1 u); from that follow
the spring extensions (:func:`extension`: the point against its site's position, :func:`site_x`),
the friction force (sum of the attached springs), the grip reaction (from the condensed operator,
an independent check of the force balance), the most loaded spring, and the local compliance that
sets the attachment energy dU of a detached spring.
"""

from __future__ import annotations

from .jit import njit
from .store import compliance_block


@njit(cache=True, inline="always")
def site_x(j, d):
    """x of substrate site j: a flat substrate (y = 0) with a site every d."""
    return j * d


@njit(cache=True, inline="always")
def extension(i, j, X, wa, wb, d, u):
    """Extension (ex, ey) at u of spring i on site j: its point's position minus the site's."""
    return X[i] - site_x(j, d) + wa[i, 0] + wb[i, 0] * u, wa[i, 1] + wb[i, 1] * u


@njit(cache=True)
def affine(z, cidx, cval, cp, wa, wb):
    """Spring-point displacements w_i(u) = wa_i + wb_i u for every spring.

    Node coupling has one entry per component (S = 1): that case has its own loop, without the loop
    over the entries, which ran several times slower for the same sums (the same operations in the
    same order, so the same bits)."""
    N, _, S = cidx.shape
    z0 = z[0]
    z1 = z[1]
    if S == 1:
        for i in range(N):
            for c in range(2):
                j = cidx[i, c, 0]
                s0 = 0.0
                s1 = 0.0
                if j >= 0:
                    v = cval[i, c, 0]
                    s0 += v * z0[j]
                    s1 += v * z1[j]
                wa[i, c] = s0
                wb[i, c] = s1 + cp[i, c]
        return
    for i in range(N):  # each sum in sparse_dot's order, both rows in one pass over the entries
        for c in range(2):
            s0 = 0.0
            s1 = 0.0
            for a in range(S):
                j = cidx[i, c, a]
                if j >= 0:
                    v = cval[i, c, a]
                    s0 += v * z0[j]
                    s1 += v * z1[j]
            wa[i, c] = s0
            wb[i, c] = s1 + cp[i, c]


@njit(cache=True)
def friction(att, site, X, wa, wb, d, k, u):
    """F(u) = k sum_A e_x (force balance), its slope dF/du and the number attached."""
    F = 0.0
    s = 0.0
    n = 0
    for i in range(att.shape[0]):
        if att[i]:
            F += extension(i, site[i], X, wa, wb, d, u)[0]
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
            F += k * cp[i, 0] * extension(i, site[i], X, wa, wb, d, u)[0]
    return F


@njit(cache=True)
def ext2(i, att, site, X, wa, wb, d, u):
    """Squared extension of spring i at u (attached to site[i])."""
    ex, ey = extension(i, site[i], X, wa, wb, d, u)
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
def energy_matrix(i, mode, k, store, cidx, cval, base, Xs, gam, m):
    """Q with dU = 1/2 g^T Q g, as its entries (q00, q01, q11): spring (k I, the default: no work and
    no allocation, it runs for every detached spring at every step), relaxed (energy left in the
    spring), total; the last two from the compliance at spring i that the store coded ``store``
    (``flg[F_STORE]``) keeps in ``base`` (its base), ``Xs``, ``gam`` and ``m``."""
    if mode == 0:
        return k, 0.0, k
    g00, g01, g10, g11 = compliance_block(i, store, cidx, cval, base, Xs, gam, m)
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
