"""The banded operator: the strip's full stiffness on its free DOFs, in band storage, built in O(N).

The dense path (:mod:`frontpile.operators.condensed`) condenses the bulk onto the interface once per geometry;
the condensed ``Sc`` is dense, so memory grows as n_b^2 and the build as n_b^2.4.  The banded path
keeps every free DOF instead: the structured mesh numbers its nodes column by column along x
(:func:`frontpile.fe.structured_mesh`), so ``K_ff`` (the stiffness with the grip DOFs removed) is a
band matrix of half-bandwidth ``w`` about 2 (H / h + 1) DOFs, and so is
``K_A = K_ff + k sum_A C_i^T C_i`` (``w`` is widened to every spring's coupling span).  Its Cholesky
factor takes n w memory and n w^2 / 2 flops (:mod:`frontpile.engine.store.banded`).

Band storage, lower: ``band[j, t] = K[j + t, j]`` for t = 0..w (row j of the array is column j of the
lower triangle; entries past the end are zero), C order, so a column of the factor is contiguous.

The fields mirror :class:`frontpile.operators.condensed.Operator` with ``b`` = every free DOF (``system``
and ``n_unknowns`` name the matrix and the size the engine's store takes from either), so the engine's
spring bookkeeping (``cidx``, ``cval``, ``cp``, ``rhs``) and the grip reaction
``F = tu u - rb . u_f + ...`` are the same code: ``rb = -K_fp g`` is replaced by the exactly equal
``K_ff t`` (``t`` = 1 on the free x DOFs; a rigid x-translation loads nothing) and ``tu = rb . t``,
each a correctly rounded sum (``math.fsum``), as the dense path does with ``Sc``.
"""

from __future__ import annotations

import dataclasses
import math
import time
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ..params import Params, geometry_key
from .condensed import Operator
from .coupling import build_mesh, coupling_arrays, coupling_rows, prescribed_dofs

if TYPE_CHECKING:  # scipy.sparse is imported where a band operator is built, not by every job that loads one
    import scipy.sparse as sp

__all__ = ["BandOperator", "build_band_operator", "load_band_operator", "band_width", "band_from_sparse"]

#: format of a saved band operator (``store = "banded"`` in the file tells it from a dense one)
BAND_FORMAT_VERSION = 1
#: field -> its key in the file (the band and the free DOFs are stored under the dense file's keys
#: ``Sc`` and ``b_dofs``, so a file is read the same way whatever the field names)
_FILE_KEYS = {"band": "Sc", "rb": "rb", "cidx": "cidx", "cval": "cval", "cp": "cp", "X": "X", "free_dofs": "b_dofs"}


@dataclasses.dataclass
class BandOperator:
    """The free-DOF stiffness in lower band storage and the spring coupling (see the module doc)."""

    #: the store this operator is built for (:mod:`frontpile.engine.store.banded`); the one place it is read from
    store: ClassVar[str] = "banded"
    key: str
    band: np.ndarray  # (n_f, w + 1) lower band of K_ff
    rb: np.ndarray  # (n_f,) load per unit grip displacement, K_ff t
    tu: float  # grip self-stiffness t . K_ff t
    cidx: np.ndarray  # (N, 2, nc) int64 index into the free DOFs, -1 = unused
    cval: np.ndarray  # (N, 2, nc)
    cp: np.ndarray  # (N, 2) prescribed part of the spring displacement per unit u
    X: np.ndarray  # (N,) spring positions
    free_dofs: np.ndarray  # global DOF of each free DOF
    n_dof: int
    setup_s: float = 0.0

    @property
    def n_f(self) -> int:
        """Free DOFs (the unknowns of the system)."""
        return self.band.shape[0]

    @property
    def w(self) -> int:
        """Half-bandwidth of the stored band."""
        return self.band.shape[1] - 1

    @property
    def system(self) -> np.ndarray:
        """The matrix the engine's store works on (``opr[0]``): here the band of K_ff."""
        return self.band

    @property
    def n_unknowns(self) -> int:
        """Unknowns of the engine's system: here every free DOF."""
        return self.band.shape[0]

    rhs = Operator.rhs  # the same right-hand side with b = the free DOFs

    def save(self, path) -> None:
        """Write the band operator to ``path`` (``.npz``) atomically (:func:`frontpile.io.atomic_path`);
        it holds the band (n_f x (w + 1)), never a dense n x n matrix."""
        from ..io import atomic_path

        with atomic_path(path, suffix=".npz") as tmp:
            np.savez(tmp, store="banded", format_version=BAND_FORMAT_VERSION, key=self.key, tu=self.tu,
                     n_dof=self.n_dof, setup_s=self.setup_s, **{key: getattr(self, f) for f, key in _FILE_KEYS.items()})


def load_band_operator(path, params: Params | None = None) -> BandOperator:
    """Load a saved band operator; if ``params`` is given, check it belongs to that geometry."""
    with np.load(path, allow_pickle=False) as z:
        if "store" not in z.files or str(z["store"]) != "banded":
            raise ValueError(f"operator file {path}: not a band operator "
                             "(a dense one: frontpile.operators.condensed.load_operator)")
        version = int(z["format_version"])
        if version != BAND_FORMAT_VERSION:
            raise ValueError(f"operator file {path}: band format version {version}, expected {BAND_FORMAT_VERSION}")
        op = BandOperator(key=str(z["key"]), tu=float(z["tu"]), n_dof=int(z["n_dof"]), setup_s=float(z["setup_s"]),
                          **{f: z[key] for f, key in _FILE_KEYS.items()})
    if params is not None and op.key != geometry_key(params):
        raise ValueError(f"operator file {path} was built for another geometry (key {op.key}, "
                         f"expected {geometry_key(params)})")
    return op


def band_width(K: sp.spmatrix, cidx: np.ndarray) -> int:
    """Half-bandwidth of K plus every spring's coupling C_i^T C_i (indices cidx, -1 unused)."""
    C = K.tocoo()
    w = int(np.abs(C.row - C.col).max()) if C.nnz else 0
    for c in range(cidx.shape[1]):
        ci = cidx[:, c, :]
        used = ci >= 0
        hi = np.where(used, ci, -1).max(axis=1)
        lo = np.where(used, ci, np.iinfo(np.int64).max).min(axis=1)
        span = (hi - lo)[used.any(axis=1)]
        if span.size:
            w = max(w, int(span.max()))
    return w


def band_from_sparse(K: sp.spmatrix, w: int) -> np.ndarray:
    """Lower band storage (n, w + 1) of the symmetric K (its lower triangle is read)."""
    import scipy.sparse as sp

    C = sp.tril(K).tocoo()
    band = np.zeros((K.shape[0], w + 1))
    off = C.row - C.col
    if off.size and off.max() > w:
        raise ValueError(f"band_from_sparse: an entry lies {off.max()} off the diagonal, beyond w = {w}")
    np.add.at(band, (C.col, off), C.data)
    return band


def _translation_load(K_ff: sp.csr_matrix, xfree: np.ndarray):
    """(rb, tu) = (K_ff t, t . K_ff t), t = 1 on the free x DOFs, each entry a correctly rounded sum."""
    S = K_ff[:, xfree].tocsr()
    rb = np.array([math.fsum(S.data[S.indptr[a]: S.indptr[a + 1]]) for a in range(S.shape[0])])
    return rb, float(math.fsum(rb[xfree]))


def band_shape(p: Params) -> tuple[int, int, int]:
    """(n_f, interface columns, w) of :func:`build_band_operator`'s system for ``p``, from the mesh and
    the couplings alone (no assembly, no scipy.sparse): the unknowns, the free DOFs the springs touch,
    and the half-bandwidth (every element's DOF span and every spring's coupling span on the free
    DOFs, as :func:`band_width` reads them off the assembled matrix)."""
    mesh = build_mesh(p)
    pres, g = prescribed_dofs(mesh, p.grip)
    _, rows = coupling_rows(mesh, p)
    is_p = np.zeros(mesh.n_dof, bool)
    is_p[pres] = True
    free = np.flatnonzero(~is_p)
    pos_f = -np.ones(mesh.n_dof, np.int64)
    pos_f[free] = np.arange(len(free))
    cidx = coupling_arrays(rows, free, mesh.n_dof, pres, g)[0]
    conn = np.asarray(mesh.elements)
    el = pos_f[np.concatenate([2 * conn, 2 * conn + 1], axis=1)]
    hi = el.max(axis=1)
    lo = np.where(el >= 0, el, np.iinfo(np.int64).max).min(axis=1)
    w = int((hi - lo)[hi >= 0].max()) if (hi >= 0).any() else 0
    for c in range(cidx.shape[1]):
        ci = cidx[:, c, :]
        used = ci >= 0
        span = (np.where(used, ci, -1).max(axis=1) - np.where(used, ci, np.iinfo(np.int64).max).min(axis=1))
        if used.any():
            w = max(w, int(span[used.any(axis=1)].max()))
    return len(free), len({int(j) for j in cidx[cidx >= 0]}), w


def build_band_operator(p: Params) -> BandOperator:
    """Mesh and assemble the strip of ``p`` on its free DOFs in band storage (O(N) time and memory)."""
    from ..fe import assemble_stiffness

    t0 = time.perf_counter()
    mesh = build_mesh(p)
    pres, g = prescribed_dofs(mesh, p.grip)
    X, rows = coupling_rows(mesh, p)
    K = assemble_stiffness(mesh, p.E, p.nu, plane=p.plane).tocsr()
    is_p = np.zeros(mesh.n_dof, bool)
    is_p[pres] = True
    free = np.flatnonzero(~is_p)
    cidx, cval, cp = coupling_arrays(rows, free, mesh.n_dof, pres, g)
    K_ff = K[free][:, free].tocsr()
    w = band_width(K_ff, cidx)
    band = band_from_sparse(K_ff, w)
    rb, tu = _translation_load(K_ff, np.flatnonzero(free % 2 == 0))
    return BandOperator(key=geometry_key(p), band=band, rb=rb, tu=tu, cidx=cidx, cval=cval, cp=cp, X=X,
                        free_dofs=free, n_dof=mesh.n_dof, setup_s=time.perf_counter() - t0)
