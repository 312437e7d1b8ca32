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

The springs' coupling (``cidx``, ``cval``, ``cp``) is :mod:`frontpile.operators.coupling`'s.

The operator depends only on the geometry parameters (:func:`frontpile.params.geometry_key`); it is
saved to and loaded from an ``.npz`` file (:func:`frontpile.operators.cache.get_operator` caches it) so
every k_on0, V and seed of a geometry reuses it.
"""

from __future__ import annotations

import dataclasses
import math
import os
import time
from pathlib import Path
from typing import ClassVar

import numpy as np

from ..params import Params, geometry_key
from .coupling import build_mesh, coupling_arrays, coupling_rows, dof_partition, prescribed_dofs

__all__ = ["Operator", "build_operator", "load_operator", "translation_consistent", "FORMAT_VERSION",
           "default_cache_dir", "cache_file"]

#: 2: rb and tu derived from Sc (translation_consistent); 1: the condensed ones, corrected on load
FORMAT_VERSION = 2


@dataclasses.dataclass
class Operator:
    """The condensed stiffness on the interface DOFs b and the spring coupling: the dense store's operator."""

    #: the store this operator is built for (:mod:`frontpile.engine.store.dense`); the one place it is read from
    store: ClassVar[str] = "dense"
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
        """Interface DOFs."""
        return self.Sc.shape[0]

    @property
    def system(self) -> np.ndarray:
        """The matrix the engine's store works on (``opr[0]``): here the condensed Sc."""
        return self.Sc

    @property
    def n_unknowns(self) -> int:
        """Unknowns of the engine's system (the rows of u_b): here the interface DOFs."""
        return self.Sc.shape[0]

    def rhs(self, att: np.ndarray, site: np.ndarray, k: float, d: float) -> np.ndarray:
        """Right-hand side (2, n) of K_A u_b = r0 + r1 u (n unknowns) for the attached set ``att`` on
        ``site``: r0 = -k sum_A C_x^T (X_i - s_j), r1 = rb - k sum_A C_x^T cp_x."""
        r = np.zeros((2, self.n_unknowns))
        r[1] = self.rb
        ii = np.flatnonzero(att)
        ci, cv = self.cidx[ii, 0], self.cval[ii, 0]
        on = ci >= 0  # entries in (spring, entry) order: np.subtract.at sums them in the same order as a loop
        np.subtract.at(r[0], ci[on], (k * cv * (self.X[ii] - site[ii] * d)[:, None])[on])
        np.subtract.at(r[1], ci[on], (k * cv * self.cp[ii, 0][:, None])[on])
        return r

    def save(self, path) -> None:
        """Write the operator to ``path`` (``.npz``) atomically (:func:`frontpile.io.atomic_path`)."""
        from ..io import atomic_path

        with atomic_path(path, suffix=".npz") as tmp:
            np.savez(
                tmp, format_version=FORMAT_VERSION, key=self.key, Sc=self.Sc, rb=self.rb, tu=self.tu,
                cidx=self.cidx, cval=self.cval, cp=self.cp, X=self.X, b_dofs=self.b_dofs,
                n_dof=self.n_dof, setup_s=self.setup_s,
            )


def load_operator(path, params: Params | None = None) -> Operator:
    """Load a saved operator; if ``params`` is given, check it belongs to that geometry."""
    with np.load(path, allow_pickle=False) as z:
        if "store" in z.files:  # a band operator (frontpile.operators.band.load_band_operator)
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


def build_operator(p: Params, progress=None) -> Operator:
    """Mesh and condense the strip for the geometry of ``p`` (see :mod:`frontpile.operators.layers`)."""
    from threadpoolctl import threadpool_limits

    from .layers import condense_to, layered_condensation

    t0 = time.perf_counter()
    mesh = build_mesh(p)
    pres, g = prescribed_dofs(mesh, p.grip)
    X, rows = coupling_rows(mesh, p)
    b, i = dof_partition(mesh.n_dof, pres, rows)
    # layered (doubling) condensation onto the free bottom DOFs, then onto those the springs touch;
    # equal to the direct Schur complement of the full mesh to ~1e-14 (tests/test_layers.py)
    with threadpool_limits(1):  # the same bytes whatever the BLAS thread count (bit-identical runs)
        dofs, Sc, rb, tu = layered_condensation(p.L, p.H, p.d, p.refine, p.element, p.grading, p.E, p.nu, p.plane,
                                                p.grip)
    if not np.array_equal(b, dofs):
        _, Sc, rb, tu = condense_to(dofs, Sc, rb, tu, b)
    rb, tu = translation_consistent(Sc, b)  # replaces the condensed ones, which differ by ~1e-13
    cidx, cval, cp = coupling_arrays(rows, b, mesh.n_dof, pres, g)
    return Operator(
        key=geometry_key(p), Sc=Sc, rb=rb, tu=tu, cidx=cidx, cval=cval, cp=cp, X=X, b_dofs=b,
        n_dof=mesh.n_dof, setup_s=time.perf_counter() - t0,
    )


def default_cache_dir() -> Path:
    """The operator cache: ``FRONTPILE_CACHE``, default ``~/.cache/frontpile``."""
    return Path(os.environ.get("FRONTPILE_CACHE", Path.home() / ".cache" / "frontpile"))


def cache_file(p: Params) -> Path:
    """Where the operator cache keeps the condensed operator of ``p``'s geometry."""
    return default_cache_dir() / f"operator-{geometry_key(p)}.npz"
