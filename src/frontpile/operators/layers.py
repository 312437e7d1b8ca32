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
rows costs ``k`` doublings.  A block of identical rows is mirror-symmetric about its mid-height
(y -> -y), so only ``A_bb``, ``A_bt``, ``a_bu``, ``a_uu`` are stored, and in a doubling the shared
line's x and y DOFs decouple (two half-size factorisations, one triangular solve for both sides).

The strip is assembled from the top: the top block with its free top line eliminated, then blocks
stacked beneath it one-sidedly (the line between them eliminated).  Consecutive rows of equal
height (mesh grading, :func:`frontpile.fe.row_heights`) form a group; a group of m rows is made of
blocks of 2^j rows (binary digits of m, plus m >> k blocks of 2^k rows), k chosen to minimise the cost.
Every factorised block is the stiffness of a set of lines with the line beneath held fixed, so it is
symmetric positive definite for either grip (a Cholesky failure raises ``LinAlgError``); only the
final bottom-edge operator is semi-definite for the roller grip (u_y translation).

The result, on the free bottom DOFs ``b`` (grip prescribed with u = 0 except through ``u``)::

    S  = K_bb - K_bi K_ii^-1 K_ib
    rb = -(K_bp - K_bi K_ii^-1 K_ip) g
    tu = g^T (K_pp - K_pi K_ii^-1 K_ip) g

is exactly the direct Schur complement (sparse LU of the interior; the test reference
``tests/references.py``) with ``b`` all free bottom DOFs.
Cost: about ``1.6 n^3`` flops per doubling and ``2.3 n^3`` per one-sided stack, for ``n`` free DOFs
per line; their number grows like log2(rows) (100 uniform rows: 6 doublings + 3 stacks).
Memory: a few dense n x n arrays.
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
    Lc = _cholesky(Mss, what)
    W, info = lapack.dtrtrs(Lc, Msr, lower=1, overwrite_b=1)
    if info != 0:
        raise np.linalg.LinAlgError(f"layered condensation: triangular solve failed ({what}, info = {info})")
    C = blas.dsyrk(-1.0, W, beta=1.0, c=Mrr, trans=1, lower=1, overwrite_c=1)
    return _symmetrise_from_lower(C)


@dataclasses.dataclass
class _Block:
    """A two-sided block of identical rows, mirror-symmetric about its mid-height.

    Line DOFs are ordered x DOFs first (``nx`` of them), then y DOFs.  The mirror y -> -y maps the
    bottom line onto the top line with the y DOFs negated (``P = diag(s)``, s = +1 on x, -1 on y), so
    ``A_tt = P A_bb P``, ``A_tb = P A_bt P`` and ``a_tu = P a_bu``: only bb, bt, bu, uu are stored.
    """

    bb: np.ndarray  # (n, n) symmetric
    bt: np.ndarray  # (n, n), bt.T == P bt P
    bu: np.ndarray  # (n,)
    uu: float
    nx: int
    rows: int = 1

    @property
    def n(self) -> int:
        return len(self.bu)

    @property
    def s(self) -> np.ndarray:
        s = np.ones(self.n)
        s[self.nx :] = -1.0
        return s

    @classmethod
    def from_full(cls, A: np.ndarray, nx: int) -> "_Block":
        """From a full (2n+1) form on (bottom, top, u), enforcing the mirror symmetry (averaging)."""
        n = (A.shape[0] - 1) // 2
        b, t, u = slice(0, n), slice(n, 2 * n), 2 * n
        s = np.ones(n)
        s[nx:] = -1.0
        ss = s[:, None] * s[None, :]
        bb = 0.5 * (A[b, b] + ss * A[t, t])
        bb = 0.5 * (bb + bb.T)
        bt = 0.5 * (A[b, t] + ss * A[t, b])  # then bt.T == P bt P exactly
        bu = 0.5 * (A[b, u] + s * A[t, u])
        return cls(np.asfortranarray(bb), np.asfortranarray(bt), np.array(bu), float(A[u, u]), nx)

    def full(self) -> np.ndarray:
        """The full (2n+1) form (for testing)."""
        n, s = self.n, self.s
        ss = s[:, None] * s[None, :]
        A = np.empty((2 * n + 1, 2 * n + 1))
        A[:n, :n], A[n : 2 * n, n : 2 * n] = self.bb, ss * self.bb
        A[:n, n : 2 * n], A[n : 2 * n, :n] = self.bt, self.bt.T
        A[:n, 2 * n], A[n : 2 * n, 2 * n] = self.bu, s * self.bu
        A[2 * n, :n], A[2 * n, n : 2 * n] = self.bu, s * self.bu
        A[2 * n, 2 * n] = self.uu
        return A


def _flip_xy(A: np.ndarray, nx: int, out: np.ndarray | None = None) -> np.ndarray:
    """``P A P`` (the x-y blocks negated); in place if ``out is A``."""
    out = np.array(A, order="F") if out is None else out
    if out is not A:
        out[...] = A
    out[:nx, nx:] *= -1.0
    out[nx:, :nx] *= -1.0
    return out


def _cholesky(M: np.ndarray, what: str) -> np.ndarray:
    A = M.T if M.flags.c_contiguous else M  # symmetric: the transpose is the same matrix
    Lc, info = lapack.dpotrf(A, lower=1, clean=0, overwrite_a=1)
    if info != 0:
        raise np.linalg.LinAlgError(f"layered condensation: the {what} block is not positive definite (dpotrf info = {info})")
    return Lc


def _double(A: _Block) -> _Block:
    """Two copies of A stacked, the shared line eliminated.

    The pair is mirror-symmetric about the shared line, so its stiffness there,
    ``A_bb + P A_bb P``, has no x-y coupling: the x and y DOFs are factorised separately, and the
    couplings to the lower and upper lines are mirror images (one triangular solve serves both).
    """
    nx, n = A.nx, A.n
    X, Y = slice(0, nx), slice(nx, n)
    Lx = _cholesky(2.0 * A.bb[X, X], "shared-line x")
    Ly = _cholesky(2.0 * A.bb[Y, Y], "shared-line y")
    # shared line (rows) with the upper copy's top (columns) is A_bt; with u: (1 + P) a_bu = [2 a_bu_x, 0]
    Wx = np.empty((nx, n + 1), order="F")
    Wx[:, :n] = A.bt[X, :]
    Wx[:, n] = 2.0 * A.bu[X]
    Wx, info = lapack.dtrtrs(Lx, Wx, lower=1, overwrite_b=1)
    Wy, info2 = lapack.dtrtrs(Ly, np.asfortranarray(A.bt[Y, :]), lower=1, overwrite_b=1)
    if info or info2:
        raise np.linalg.LinAlgError("layered condensation: triangular solve failed (doubling)")
    wu = Wx[:, n].copy()
    Gx = _symmetrise_from_lower(blas.dsyrk(1.0, Wx[:, :n], trans=1, lower=1))  # Wx^T Wx
    Gy = _symmetrise_from_lower(blas.dsyrk(1.0, Wy, trans=1, lower=1))
    # lower copy's coupling W_b = P W_t P  =>  new bb = bb - P (Gx + Gy) P, new bt = -P (Gx - Gy)
    bt = np.subtract(Gy, Gx, order="F")
    bt[Y, :] *= -1.0
    Gx += Gy
    del Gy
    bb = np.subtract(A.bb, _flip_xy(Gx, nx, out=Gx), order="F")
    del Gx
    bu = A.bu - A.s * (Wx[:, :n].T @ wu)
    uu = 2.0 * A.uu - float(wu @ wu)
    return _Block(bb, bt, bu, uu, nx, 2 * A.rows)


def _stack_under(A: _Block, F: np.ndarray | None) -> np.ndarray:
    """One-sided block (bottom, u) of block A with the one-sided block F on top (None: free top)."""
    n, nx = A.n, A.nx
    Mss = _flip_xy(A.bb, nx)  # A_tt = P A_bb P
    Msr = np.empty((n, n + 1), order="F")
    _flip_xy(A.bt, nx, out=Msr[:, :n])  # A_tb = P A_bt P: top line (rows) with the bottom line
    Msr[:, n] = A.s * A.bu  # a_tu
    Mrr = np.empty((n + 1, n + 1), order="F")
    Mrr[:n, :n] = A.bb
    Mrr[:n, n] = A.bu
    Mrr[n, :n] = A.bu
    Mrr[n, n] = A.uu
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


def _x_first(dofs: np.ndarray) -> np.ndarray:
    """Permutation putting the x DOFs (even) first, then the y DOFs, each in their original order."""
    return np.concatenate([np.flatnonzero(dofs % 2 == 0), np.flatnonzero(dofs % 2 == 1)])


def _row_block(L, h, d, refine, element, E, nu, plane, grip) -> _Block:
    """Mirror-symmetric two-sided block (bottom line, top line, u) of one element row of height h."""
    from ..fe import assemble_stiffness, structured_mesh

    h0 = d / refine
    m = structured_mesh(L, h0, d, refine=refine, element=element)
    nodes = m.nodes.copy()
    nodes[:, 1] *= h / h0
    m = dataclasses.replace(m, nodes=nodes, row_heights=np.array([h]))
    K = assemble_stiffness(m, E, nu, plane=plane).tocsr()

    bot = line_free_dofs(_sorted_by_x(m, m.bottom), grip)
    top = line_free_dofs(_sorted_by_x(m, m.top), grip)
    bot, top = bot[_x_first(bot)], top[_x_first(top)]
    n, nx = len(bot), int(np.sum(bot % 2 == 0))
    px = 2 * np.asarray(m.right, np.int64)
    inner = np.ones(m.n_nodes, bool)
    inner[m.bottom] = False
    inner[m.top] = False
    mid = line_free_dofs(_sorted_by_x(m, np.flatnonzero(inner)), grip) if inner.any() else np.zeros(0, np.int64)

    r = np.concatenate([bot, top])
    Kr = K[r]
    A = np.empty((2 * n + 1, 2 * n + 1), order="F")
    A[: 2 * n, : 2 * n] = Kr[:, r].toarray()
    kru = np.asarray(Kr[:, px].sum(axis=1)).ravel()
    A[: 2 * n, 2 * n] = kru
    A[2 * n, : 2 * n] = kru
    A[2 * n, 2 * n] = float(K[px][:, px].sum())
    if len(mid):  # Q8/Q9 mid-row nodes; with both lines fixed their stiffness is SPD and banded
        Km = K[mid]
        R = np.empty((len(mid), 2 * n + 1), order="F")
        R[:, : 2 * n] = Km[:, r].toarray()
        R[:, 2 * n] = np.asarray(Km[:, px].sum(axis=1)).ravel()
        A -= R.T @ _banded_solve(Km[:, mid], R)
    return _Block.from_full(A, nx)


# ----------------------------------------------------------------------------- stacking plan
# Relative costs (in n^3 GEMM-equivalent flops; dsyrk and dpotrf run at about half the GEMM rate) of a
# mirror doubling (two half-size Cholesky factors, triangular solves with n + 1 columns, two
# half-inner-size rank updates) and of a one-sided stack (Cholesky, solve with n + 1 columns, rank update).
_COST_DOUBLE, _COST_STACK = 1.7, 3.7


def _plan(m: int) -> int:
    """Doublings k for m identical rows built from blocks of 2^j rows (j <= k), minimising the cost."""
    best = None
    for k in range(max(1, m.bit_length())):
        stacks = (m >> k) + bin(m & ((1 << k) - 1)).count("1")
        cost = k * _COST_DOUBLE + stacks * _COST_STACK
        if best is None or cost < best[0] - 1e-12:
            best = (cost, k)
    return best[1]


def _add_group(F, A1: _Block, m: int):
    """Stack m identical rows (single-row block A1) under the one-sided block F (None: free top)."""
    if m <= 0:
        return F
    k = _plan(m)
    A = A1
    for j in range(k):
        if (m >> j) & 1:
            F = _stack_under(A, F)
        A = _double(A)
    for _ in range(m >> k):
        F = _stack_under(A, F)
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
    the same as the direct Schur complement (``tests/references.py``) with ``b`` = those DOFs.
    """
    from ..fe import row_heights, structured_mesh

    if grip not in ("clamped", "roller"):
        raise ValueError(f"grip must be 'clamped' or 'roller', got {grip!r}")
    F = None
    for h, count in reversed(_groups(row_heights(H, d, refine, grading))):  # from the top
        F = _add_group(F, _row_block(L, h, d, refine, element, E, nu, plane, grip), count)
    mesh = structured_mesh(L, H, d, refine=refine, element=element, grading=grading)
    dofs = line_free_dofs(_sorted_by_x(mesh, mesh.bottom), grip)
    n = len(dofs)
    if F.shape[0] != n + 1:
        raise AssertionError("layered condensation: line size mismatch with the global mesh")
    dofs = dofs[_x_first(dofs)]  # the internal order of F's rows
    order = np.argsort(dofs, kind="stable")
    dofs = dofs[order]
    S = np.ascontiguousarray(F[np.ix_(order, order)])
    rb = -F[order, n]
    tu = float(F[n, n])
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
