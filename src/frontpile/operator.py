"""The condensed interface operator: the bulk condensed once per geometry onto the spring DOFs.

The strip is linear and never changes, so its stiffness ``K`` is condensed (Schur complement) onto
the interface DOFs ``b`` that the springs touch, with the grip DOFs ``p`` prescribed
(``u_p = g u``, ``g`` = 1 on the grip's x DOFs) and the interior ``i`` eliminated::

    Sc = K_bb - K_bi K_ii^-1 K_ib          (dense, n_b x n_b)
    rb = -(K_bp - K_bi K_ii^-1 K_ip) g      (load on b per unit grip displacement)
    tu = g^T (K_pp - K_pi K_ii^-1 K_ip) g   (grip stiffness with b held fixed)

so that the free interface displacements solve ``(Sc + k C_A^T C_A) u_b = rb u - k C_A^T (cp u + D)``.

A rigid horizontal translation of the whole strip (``u_b = t u``, ``t`` = 1 on the x DOFs of ``b``)
loads nothing: ``Sc t = rb`` and ``rb . t = tu``.  The condensation's round-off breaks this by ~1e-13
of ``|rb|``, and since the interface slides with the grip (``u_b ~ t u``) that slip grows into a
force-balance error ``(tu - t^T Sc t) u`` (5e-8 pN at u = 1500 nm on a 500 d x 100 d strip).
:func:`translation_consistent` therefore derives ``rb`` and ``tu`` from ``Sc`` (exact sums of the
stored ``Sc``, so applying it twice changes nothing) when the operator is built; files of format
version 1, written before that, get it when they are loaded.

A spring ``i`` acts on ``w_i = C_i u_b + cp_i u``: the displacement of its node (``coupling="node"``) or
the mean displacement of its tributary segment ``[x_i - d/2, x_i + d/2]`` (``coupling="patch"``).
``C`` is stored compactly: ``cidx[i, c, a]`` (index into ``b``, -1 = unused) and ``cval[i, c, a]``
for component ``c`` (0 = x, 1 = y).  The force of a spring acts on the body as ``C_i^T f`` (virtual
work), which for a patch is the force spread uniformly over the segment.

The operator depends only on the geometry parameters (:func:`frontpile.params.geometry_key`); it is
saved to and loaded from an ``.npz`` file so every k_on0, V and seed of a geometry reuses it.
"""

from __future__ import annotations

import dataclasses
import math
import os
import time
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .params import Params, geometry_key

if TYPE_CHECKING:  # scipy.sparse is imported where an operator is built, not by every job that loads one
    import scipy.sparse as sp

__all__ = ["Operator", "build_operator", "load_operator", "get_operator", "coupling_rows", "dof_partition",
           "translation_consistent"]

#: 2: rb and tu derived from Sc (translation_consistent); 1: the condensed ones, corrected on load
FORMAT_VERSION = 2


@dataclasses.dataclass
class Operator:
    key: str
    Sc: np.ndarray  # (n_b, n_b) condensed stiffness
    rb: np.ndarray  # (n_b,) load per unit grip displacement
    tu: float  # grip self-stiffness: reaction F = -rb.u_b + tu u + spring forces on the grip
    cidx: np.ndarray  # (N, 2, nc) int64
    cval: np.ndarray  # (N, 2, nc) float64
    cp: np.ndarray  # (N, 2) prescribed part of the spring displacement per unit u
    X: np.ndarray  # (N,) spring positions
    b_dofs: np.ndarray  # global DOF index of each b entry
    n_dof: int
    setup_s: float = 0.0

    @property
    def n_b(self) -> int:
        return self.Sc.shape[0]

    def rhs(self, att: np.ndarray, site: np.ndarray, k: float, d: float) -> np.ndarray:
        """Right-hand side (2, n_b) of K_A u_b = r0 + r1 u for the attached set ``att`` on ``site``:
        r0 = -k sum_A C_x^T (X_i - s_j), r1 = rb - k sum_A C_x^T cp_x."""
        r = np.zeros((2, self.n_b))
        r[1] = self.rb
        ii = np.flatnonzero(att)
        ci, cv = self.cidx[ii, 0], self.cval[ii, 0]
        on = ci >= 0  # entries in (spring, entry) order: np.subtract.at sums them in the same order as a loop
        np.subtract.at(r[0], ci[on], (k * cv * (self.X[ii] - site[ii] * d)[:, None])[on])
        np.subtract.at(r[1], ci[on], (k * cv * self.cp[ii, 0][:, None])[on])
        return r

    def save(self, path) -> None:
        """Write the operator to ``path`` (``.npz``) atomically (:func:`frontpile.io.atomic_path`)."""
        from .io import atomic_path

        with atomic_path(path, suffix=".npz") as tmp:
            np.savez(
                tmp, format_version=FORMAT_VERSION, key=self.key, Sc=self.Sc, rb=self.rb, tu=self.tu,
                cidx=self.cidx, cval=self.cval, cp=self.cp, X=self.X, b_dofs=self.b_dofs,
                n_dof=self.n_dof, setup_s=self.setup_s,
            )


def load_operator(path, params: Params | None = None) -> Operator:
    """Load a saved operator; if ``params`` is given, check it belongs to that geometry."""
    with np.load(path, allow_pickle=False) as z:
        if "store" in z.files:  # a band operator (frontpile.band_operator.load_band_operator)
            raise ValueError(f"operator file {path}: a {z['store']} operator, not a dense (condensed) one")
        version = int(z["format_version"])
        if version not in (1, FORMAT_VERSION):
            raise ValueError(f"operator file {path}: format version {version}, expected {FORMAT_VERSION}")
        op = Operator(
            key=str(z["key"]), Sc=z["Sc"], rb=z["rb"], tu=float(z["tu"]), cidx=z["cidx"], cval=z["cval"],
            cp=z["cp"], X=z["X"], b_dofs=z["b_dofs"], n_dof=int(z["n_dof"]), setup_s=float(z["setup_s"]),
        )
    if params is not None and op.key != geometry_key(params):
        raise ValueError(f"operator file {path} was built for another geometry (key {op.key}, expected {geometry_key(params)})")
    if version == 1:  # written before rb and tu were derived from Sc: made consistent the same way
        op.rb, op.tu = translation_consistent(op.Sc, op.b_dofs)
    return op


def translation_consistent(Sc: np.ndarray, b_dofs: np.ndarray):
    """(rb, tu) that make a rigid x-translation load-free exactly: rb = Sc t, tu = rb . t, with
    t = 1 on the x DOFs (even global index) of b.  Each entry is a correctly rounded sum
    (math.fsum), so the result depends on Sc alone."""
    xcols = np.flatnonzero(np.asarray(b_dofs) % 2 == 0)
    S = np.ascontiguousarray(Sc[:, xcols])
    rb = np.array([math.fsum(row) for row in S])
    tu = math.fsum(rb[xcols])
    return rb, float(tu)


# ----------------------------------------------------------------------------- mesh-level pieces
def build_mesh(p: Params):
    from .fe import structured_mesh

    return structured_mesh(p.L, p.H, p.d, refine=p.refine, element=p.element, grading=p.grading)


def prescribed_dofs(mesh, grip: str):
    """Grip DOFs (global) and their value per unit u: right edge u_x = u; u_y = 0 if clamped."""
    right = np.asarray(mesh.right)
    px = 2 * right
    if grip == "clamped":
        dofs = np.concatenate([px, 2 * right + 1])
        g = np.concatenate([np.ones(len(right)), np.zeros(len(right))])
    else:
        dofs, g = px, np.ones(len(right))
    order = np.argsort(dofs)
    return dofs[order], g[order]


def _edge_shape(element: str, t: np.ndarray) -> np.ndarray:
    """1-D shape functions on a bottom element edge, local coordinate t in [0, 1]."""
    if element == "Q4":
        return np.stack([1 - t, t], axis=-1)
    # quadratic: nodes at t = 0, 1/2, 1
    return np.stack([(1 - t) * (1 - 2 * t), 4 * t * (1 - t), t * (2 * t - 1)], axis=-1)


def coupling_rows(mesh, p: Params):
    """Per spring, the bottom-node weights of its displacement: list of (node_indices, weights).

    node: weight 1 on the node at x_i.  patch: mean of the displacement trace over
    [x_i - d/2, x_i + d/2] clipped to [0, L], by Gauss quadrature on each bottom edge.
    """
    bottom = np.asarray(mesh.bottom)
    xb = mesh.nodes[bottom, 0]
    N = p.n_springs
    X = np.arange(N) * p.d
    rows = []
    if p.coupling == "node":
        for x in X:
            j = int(np.argmin(np.abs(xb - x)))
            if abs(xb[j] - x) > 1e-9 * p.d:
                raise RuntimeError(f"no mesh node at spring position x = {x}")
            rows.append((np.array([bottom[j]]), np.array([1.0])))
        return X, rows
    step = 1 if mesh.element == "Q4" else 2  # bottom nodes per element edge minus one
    edges = [bottom[a : a + step + 1] for a in range(0, len(bottom) - 1, step)]
    gt, gw = np.polynomial.legendre.leggauss(4)
    for x in X:
        lo, hi = max(0.0, x - p.d / 2), min(p.L, x + p.d / 2)
        acc: dict[int, float] = {}
        for e in edges:
            x0, x1 = mesh.nodes[e[0], 0], mesh.nodes[e[-1], 0]
            a, b = max(lo, x0), min(hi, x1)
            if b <= a + 1e-12 * p.d:
                continue
            xs = 0.5 * (a + b) + 0.5 * (b - a) * gt
            ws = 0.5 * (b - a) * gw / (hi - lo)
            Nsh = _edge_shape(mesh.element, (xs - x0) / (x1 - x0))
            for k_, node in enumerate(e):
                acc[int(node)] = acc.get(int(node), 0.0) + float(ws @ Nsh[:, k_])
        nodes = np.array(sorted(acc))
        rows.append((nodes, np.array([acc[n] for n in nodes])))
    return X, rows


def dof_partition(n_dof: int, pres: np.ndarray, rows):
    """Split DOFs into interface b (free DOFs touched by a spring), interior i and prescribed p."""
    touched = set()
    for nodes, _ in rows:
        for n in nodes:
            touched.add(2 * int(n))
            touched.add(2 * int(n) + 1)
    is_p = np.zeros(n_dof, bool)
    is_p[pres] = True
    b = np.array(sorted(d for d in touched if not is_p[d]), dtype=np.int64)
    is_b = np.zeros(n_dof, bool)
    is_b[b] = True
    i = np.flatnonzero(~is_b & ~is_p)
    return b, i


# ----------------------------------------------------------------------------- condensation
def schur_complement(K: sp.csr_matrix, b, i, p, g, block: int = 256):
    """Dense Schur complement of K onto b (interior i eliminated, p prescribed with u_p = g u).

    The direct route (sparse LU of the interior, one solve per interface DOF): the reference that
    the layered condensation used by :func:`build_operator` is tested against.
    """
    import scipy.sparse.linalg as spla

    K = K.tocsc()
    Kbb = K[b][:, b].toarray()
    Kbi = K[b][:, i]
    Kib = K[i][:, b].tocsc()
    Kip_g = K[i][:, p] @ g
    Kbp_g = K[b][:, p] @ g
    Kpp_gg = float(g @ (K[p][:, p] @ g))
    Kpi_g = K[p][:, i].T @ g
    lu = spla.splu(K[i][:, i].tocsc(), permc_spec="MMD_AT_PLUS_A")
    Sc = Kbb.copy()
    nb = len(b)
    for a in range(0, nb, block):
        cols = Kib[:, a : a + block].toarray()
        Sc[:, a : a + block] -= Kbi @ lu.solve(cols)
    y = lu.solve(np.asarray(Kip_g))
    rb = -(np.asarray(Kbp_g) - Kbi @ y)
    tu = Kpp_gg - float(np.asarray(Kpi_g) @ y)
    Sc = 0.5 * (Sc + Sc.T)
    return Sc, np.asarray(rb, float), tu


def build_operator(p: Params, progress=None) -> Operator:
    """Mesh and condense the strip for the geometry of ``p`` (see :mod:`frontpile.layers`)."""
    from .layers import condense_to, layered_condensation

    t0 = time.perf_counter()
    mesh = build_mesh(p)
    pres, g = prescribed_dofs(mesh, p.grip)
    X, rows = coupling_rows(mesh, p)
    b, i = dof_partition(mesh.n_dof, pres, rows)
    # layered (doubling) condensation onto the free bottom DOFs, then onto those the springs touch;
    # equal to schur_complement on the full mesh to ~1e-14 (tests/test_layers.py)
    from threadpoolctl import threadpool_limits

    with threadpool_limits(1):  # the same bytes whatever the BLAS thread count (bit-identical runs)
        dofs, Sc, rb, tu = layered_condensation(p.L, p.H, p.d, p.refine, p.element, p.grading, p.E, p.nu, p.plane,
                                                p.grip)
    if not np.array_equal(b, dofs):
        _, Sc, rb, tu = condense_to(dofs, Sc, rb, tu, b)
    rb, tu = translation_consistent(Sc, b)  # replaces the condensed ones, which differ by ~1e-13
    pos_b = -np.ones(mesh.n_dof, np.int64)
    pos_b[b] = np.arange(len(b))
    gval = np.zeros(mesh.n_dof)
    gval[pres] = g
    nc = max(len(n) for n, _ in rows)
    N = len(rows)
    cidx = -np.ones((N, 2, nc), np.int64)
    cval = np.zeros((N, 2, nc))
    cp = np.zeros((N, 2))
    for s, (nodes, w) in enumerate(rows):
        for c in (0, 1):
            dofs = 2 * nodes + c
            a = 0
            for dof, wt in zip(dofs, w):
                if pos_b[dof] >= 0:
                    cidx[s, c, a], cval[s, c, a] = pos_b[dof], wt
                    a += 1
                else:  # prescribed: contributes wt * g * u
                    cp[s, c] += wt * gval[dof]
    return Operator(
        key=geometry_key(p), Sc=Sc, rb=rb, tu=tu, cidx=cidx, cval=cval, cp=cp, X=X, b_dofs=b,
        n_dof=mesh.n_dof, setup_s=time.perf_counter() - t0,
    )


def default_cache_dir() -> Path:
    return Path(os.environ.get("FRONTPILE_CACHE", Path.home() / ".cache" / "frontpile"))


def get_operator(p: Params, path=None, cache: bool = True) -> Operator:
    """The operator of ``p``'s geometry: from ``path``, from the cache, or built (and cached)."""
    if path is not None:
        return load_operator(path, p)
    f = default_cache_dir() / f"operator-{geometry_key(p)}.npz"
    if cache and f.exists():
        try:
            return load_operator(f, p)
        except Exception:  # a corrupt cache entry is rebuilt, never trusted
            pass
    op = build_operator(p)
    if cache:
        try:
            op.save(f)
        except OSError:
            pass
    return op
