"""Layered (doubling) condensation of the strip onto its bottom edge.

The structured mesh of the strip ``[0, L] x [0, H]`` is a stack of element rows joined along
horizontal node lines.  With the grip displacement ``u`` treated as one extra retained DOF shared by
all rows (prescribed right-edge DOFs ``v_p = g u``), the strain energy of a block of rows is a
quadratic form in (its bottom-line free DOFs, its top-line free DOFs, u)::

    A = [[A_bb, A_bt, a_bu],
         [A_tb, A_tt, a_tu],
         [a_ub, a_ut, a_uu]]          (a "two-sided" block, size 2 n + 1)

and once its top line is traction-free (eliminated), a form in (bottom, u) only (a "one-sided" block,
size n + 1).  One element row gives the first two-sided block (its own little mesh; Q8/Q9 mid-row
nodes are eliminated with a banded Cholesky factorisation).  Two blocks stacked share a line, which
is eliminated (dense Cholesky; ``u`` is summed, never eliminated), so a block of ``2^k`` identical
rows costs ``k`` doublings.  The strip is assembled from the top: the top row with its free top line
eliminated, then blocks of rows stacked beneath it one-sidedly.  Consecutive rows of equal height
(mesh grading, :func:`frontpile.fe.row_heights`) form a group; each group's rows come from the
doublings of its single-row block, with the number of doublings chosen to minimise the flop count.

Every factorised block is the stiffness of a set of lines with the line beneath held fixed, so it is
symmetric positive definite for either grip (a Cholesky failure raises ``LinAlgError``); only the
final bottom-edge operator is semi-definite for the roller grip (u_y translation).

The result, on the free bottom DOFs ``b`` (grip prescribed with u = 0 except through ``u``)::

    S  = K_bb - K_bi K_ii^-1 K_ib
    rb = -(K_bp - K_bi K_ii^-1 K_ip) g
    tu = g^T (K_pp - K_pi K_ii^-1 K_ip) g

is exactly that of :func:`frontpile.operator.schur_complement` with ``b`` all free bottom DOFs.
Cost: about ``(6.3 log2(ny) + 2.3 popcount) n^3`` flops for ``n`` free DOFs per line, independent of
the total number of DOFs otherwise.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
from scipy.linalg import blas, lapack

__all__ = ["layered_condensation", "condense_to", "line_free_dofs"]

_FILL_BLOCK = 1024


# ----------------------------------------------------------------------------- dense kernels
def _symmetrise_from_lower(C: np.ndarray) -> np.ndarray:
    """Copy the lower triangle of square C onto its upper triangle, in place (blockwise)."""
    r = C.shape[0]
    for j0 in range(0, r, _FILL_BLOCK):
        j1 = min(r, j0 + _FILL_BLOCK)
        D = C[j0:j1, j0:j1]
        D[...] = np.tril(D) + np.tril(D, -1).T
        if j1 < r:
            C[j0:j1, j1:] = C[j1:, j0:j1].T
    return C


def _eliminate(Mrr: np.ndarray, Msr: np.ndarray, Mss: np.ndarray, what: str) -> np.ndarray:
    """``Mrr - Msr^T Mss^-1 Msr`` (dense, symmetric), computed as Mrr - W^T W with W = L^-1 Msr.

    All three arguments are overwritten.  ``Mrr`` (r, r) and ``Msr`` (s, r) should be Fortran-ordered
    (no copies); only the lower triangle of ``Mrr`` and of the symmetric ``Mss`` is read.
    """
    if Mss.shape[0] == 0:
        return _symmetrise_from_lower(Mrr)
    # Mss is symmetric: its transpose is the same matrix, Fortran-ordered if Mss is C-ordered.
    A = Mss.T if Mss.flags.c_contiguous else Mss
    Lc, info = lapack.dpotrf(A, lower=1, clean=0, overwrite_a=1)
    if info != 0:
        raise np.linalg.LinAlgError(
            f"layered condensation: the {what} block is not positive definite (dpotrf info = {info})"
        )
    W, info = lapack.dtrtrs(Lc, Msr, lower=1, overwrite_b=1)
    if info != 0:
        raise np.linalg.LinAlgError(f"layered condensation: triangular solve failed ({what}, info = {info})")
    C = blas.dsyrk(-1.0, W, beta=1.0, c=Mrr, trans=1, lower=1, overwrite_c=1)
    return _symmetrise_from_lower(C)


def _double(A: np.ndarray, n: int) -> np.ndarray:
    """Two-sided block of two copies of A stacked (the shared line eliminated)."""
    b, t, u = slice(0, n), slice(n, 2 * n), 2 * n
    r = 2 * n + 1
    Mss = A[t, t] + A[b, b]  # lower copy's top + upper copy's bottom
    Msr = np.empty((n, r), order="F")
    Msr[:, b] = A[t, b]  # shared line (= lower copy's top) with the lower copy's bottom
    Msr[:, t] = A[b, t]  # shared line (= upper copy's bottom) with the upper copy's top
    Msr[:, u] = A[t, u] + A[b, u]
    Mrr = np.zeros((r, r), order="F")
    Mrr[b, b] = A[b, b]
    Mrr[t, t] = A[t, t]
    Mrr[u, b] = A[u, b]
    Mrr[u, t] = A[u, t]
    Mrr[u, u] = 2.0 * A[u, u]
    del A
    return _eliminate(Mrr, Msr, Mss, "shared-line (doubling)")


def _stack_under(A: np.ndarray, F: np.ndarray | None, n: int) -> np.ndarray:
    """One-sided block of the two-sided block A with the one-sided block F on top (F None: free top)."""
    b, t, u = slice(0, n), slice(n, 2 * n), 2 * n
    Mss = A[t, t].copy()
    Msr = np.empty((n, n + 1), order="F")
    Msr[:, :n] = A[t, b]
    Msr[:, n] = A[t, u]
    Mrr = np.empty((n + 1, n + 1), order="F")
    Mrr[:n, :n] = A[b, b]
    Mrr[n, :n] = A[u, b]
    Mrr[:n, n] = A[b, u]
    Mrr[n, n] = A[u, u]
    if F is not None:
        Mss += F[:n, :n]
        Msr[:, n] += F[:n, n]
        Mrr[n, n] += F[n, n]
    return _eliminate(Mrr, Msr, Mss, "top-line" if F is None else "joining-line")


# ----------------------------------------------------------------------------- one element row
def line_free_dofs(line_nodes: np.ndarray, grip: str) -> np.ndarray:
    """DOFs ``2 node + c`` of a node line sorted by x, minus the grip DOFs of its last (right) node."""
    dofs = (2 * np.asarray(line_nodes, np.int64)[:, None] + np.arange(2)).ravel()
    if grip == "clamped":
        return dofs[:-2]
    return np.delete(dofs, len(dofs) - 2)  # roller: only u_x of the right node is prescribed


def _sorted_by_x(mesh, nodes):
    nodes = np.asarray(nodes, np.int64)
    return nodes[np.argsort(mesh.nodes[nodes, 0], kind="stable")]


def _banded_solve(Kmm: sp.spmatrix, R: np.ndarray) -> np.ndarray:
    """Kmm^-1 R for a sparse SPD Kmm of small bandwidth (banded Cholesky; raises if not SPD)."""
    C = Kmm.tocoo()
    bw = int(np.abs(C.row - C.col).max()) if C.nnz else 0
    m = Kmm.shape[0]
    ab = np.zeros((bw + 1, m))
    up = C.col >= C.row
    ab[bw + C.row[up] - C.col[up], C.col[up]] = C.data[up]  # upper banded storage
    cb = sla.cholesky_banded(ab, lower=False, check_finite=False)  # LinAlgError if not SPD
    return sla.cho_solve_banded((cb, False), R, check_finite=False)


def _row_block(L, h, d, refine, element, E, nu, plane, grip):
    """Two-sided block (bottom line, top line, u) of one element row of height h, and n."""
    from .fe import assemble_stiffness, structured_mesh

    h0 = d / refine
    m = structured_mesh(L, h0, d, refine=refine, element=element)
    nodes = m.nodes.copy()
    nodes[:, 1] *= h / h0
    m = dataclasses.replace(m, nodes=nodes, row_heights=np.array([h]))
    K = assemble_stiffness(m, E, nu, plane=plane).tocsr()

    bot = line_free_dofs(_sorted_by_x(m, m.bottom), grip)
    top = line_free_dofs(_sorted_by_x(m, m.top), grip)
    n = len(bot)
    assert len(top) == n
    px = 2 * np.asarray(m.right, np.int64)
    is_line = np.zeros(m.n_nodes, bool)
    is_line[m.bottom] = True
    is_line[m.top] = True
    mid = line_free_dofs(_sorted_by_x(m, np.flatnonzero(~is_line)), grip) if (~is_line).any() else np.zeros(0, np.int64)

    r = np.concatenate([bot, top])
    Kr = K[r]
    A = np.empty((2 * n + 1, 2 * n + 1), order="F")
    A[: 2 * n, : 2 * n] = Kr[:, r].toarray()
    kru = np.asarray(Kr[:, px].sum(axis=1)).ravel()
    A[: 2 * n, 2 * n] = kru
    A[2 * n, : 2 * n] = kru
    A[2 * n, 2 * n] = float(K[px][:, px].sum())
    if len(mid):
        Km = K[mid]
        Kmr = Km[:, r]
        R = np.empty((len(mid), 2 * n + 1), order="F")
        R[:, : 2 * n] = Kmr.toarray()
        R[:, 2 * n] = np.asarray(Km[:, px].sum(axis=1)).ravel()
        X = _banded_solve(Km[:, mid], R)  # mid-row line with both lines fixed: SPD
        A -= R.T @ X
        A = 0.5 * (A + A.T)
    return np.asfortranarray(A), n


# ----------------------------------------------------------------------------- stacking plan
_COST_DOUBLE, _COST_STACK = 6.33, 2.33  # flops / n^3 of a doubling and of a one-sided stack


def _plan(m: int) -> tuple[int, int]:
    """Doublings k and one-sided stacks for m identical rows, blocks of 2^j rows (j <= k): min flops."""
    best = None
    for k in range(max(1, m.bit_length())):
        stacks = (m >> k) + bin(m & ((1 << k) - 1)).count("1")
        cost = k * _COST_DOUBLE + stacks * _COST_STACK
        if best is None or cost < best[0] - 1e-12:
            best = (cost, k, stacks)
    return best[1], best[2]


def _add_group(F, A1, n, m):
    """Stack m identical rows (two-sided single-row block A1) under the one-sided block F (None: free top)."""
    if m <= 0:
        return F
    k, _ = _plan(m)
    A = A1
    for j in range(k + 1):
        if j == k:
            for _ in range(m >> k):
                F = _stack_under(A, F, n)
            break
        if (m >> j) & 1:
            F = _stack_under(A, F, n)
        A = _double(A, n)
    return F


def _groups(h: np.ndarray, rtol: float = 1e-9):
    """Consecutive equal-height rows: list of (height, count), bottom first."""
    out = []
    for x in h:
        if out and abs(x - out[-1][0]) <= rtol * max(abs(x), abs(out[-1][0])):
            out[-1][1] += 1
        else:
            out.append([float(x), 1])
    return [(hh, c) for hh, c in out]


# ----------------------------------------------------------------------------- public API
def layered_condensation(L, H, d, refine=1, element="Q4", grading=1.0, E=5.0, nu=0.3, plane="stress", grip="clamped"):
    """Condense the strip onto its free bottom-edge DOFs by layered (doubling) elimination.

    Returns ``(dofs, S, rb, tu)``: the global DOF indices (numbering of
    ``structured_mesh(L, H, d, refine=refine, element=element, grading=grading)``) of the free
    bottom-edge DOFs in increasing order, the dense symmetric Schur complement ``S`` on them, the load
    ``rb`` on them per unit grip displacement and the grip self-stiffness ``tu`` with them held fixed;
    the same as :func:`frontpile.operator.schur_complement` with ``b`` = those DOFs.
    """
    from .fe import row_heights, structured_mesh

    if grip not in ("clamped", "roller"):
        raise ValueError(f"grip must be 'clamped' or 'roller', got {grip!r}")
    heights = row_heights(H, d, refine, grading)
    F = None
    n = None
    for h, count in reversed(_groups(heights)):  # from the top
        A1, n = _row_block(L, h, d, refine, element, E, nu, plane, grip)
        if F is None:  # top row: eliminate its free top line
            F = _stack_under(A1, None, n)
            count -= 1
        F = _add_group(F, A1, n, count)
        del A1
    mesh = structured_mesh(L, H, d, refine=refine, element=element, grading=grading)
    dofs = line_free_dofs(_sorted_by_x(mesh, mesh.bottom), grip)
    assert len(dofs) == n
    order = np.argsort(dofs, kind="stable")
    S = np.ascontiguousarray(F[:n, :n])
    rb = -np.array(F[:n, n])
    tu = float(F[n, n])
    if not np.array_equal(order, np.arange(n)):
        dofs, S, rb = dofs[order], S[np.ix_(order, order)], rb[order]
    return dofs, S, rb, tu


def condense_to(dofs, S, rb, tu, keep):
    """Condense ``(S, rb, tu)`` on ``dofs`` further onto the subset ``keep`` (global DOF indices).

    The others are eliminated (free, unloaded): ``S_kk - S_ko S_oo^-1 S_ok``, with rb and tu updated
    consistently.  Returns ``(keep_sorted, S', rb', tu')``.  ``S_oo`` must be SPD (true whenever the
    kept set includes at least one u_y DOF, or for the clamped grip).
    """
    dofs = np.asarray(dofs)
    keep = np.unique(np.asarray(keep, np.int64))
    pos = np.searchsorted(dofs, keep)
    if np.any(pos >= len(dofs)) or np.any(dofs[np.minimum(pos, len(dofs) - 1)] != keep):
        raise ValueError("condense_to: keep must be a subset of dofs")
    is_k = np.zeros(len(dofs), bool)
    is_k[pos] = True
    k, o = np.flatnonzero(is_k), np.flatnonzero(~is_k)
    if len(o) == 0:
        return keep, S.copy(), rb.copy(), float(tu)
    nk = len(k)
    # form on (k, u): [[S_kk, -rb_k], [-rb_k^T, tu]]; eliminate o.
    Mrr = np.empty((nk + 1, nk + 1), order="F")
    Mrr[:nk, :nk] = S[np.ix_(k, k)]
    Mrr[:nk, nk] = -rb[k]
    Mrr[nk, :nk] = -rb[k]
    Mrr[nk, nk] = tu
    Msr = np.empty((len(o), nk + 1), order="F")
    Msr[:, :nk] = S[np.ix_(o, k)]
    Msr[:, nk] = -rb[o]
    Mss = np.asfortranarray(S[np.ix_(o, o)])
    M = _eliminate(Mrr, Msr, Mss, "eliminated-interface")
    return keep, np.ascontiguousarray(M[:nk, :nk]), -np.array(M[:nk, nk]), float(M[nk, nk])
