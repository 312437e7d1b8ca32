"""Linear elasticity on a :class:`~frontpile.fe.mesh.Mesh`: D, stiffness, loads, and error norms.

Every function works on all elements at once (einsum over elements and Gauss points); element
matrices are scattered with one ``coo_matrix((data, (rows, cols))).tocsr()`` per block of elements.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from .elements import edge_shape_functions, full_order, gauss_rule, gauss_rule_1d, shape_functions

if TYPE_CHECKING:
    import scipy.sparse as sp

__all__ = [
    "lame_parameters",
    "elasticity_matrix",
    "assemble_stiffness",
    "edge_traction_load",
    "body_force_load",
    "interpolate",
    "evaluate",
    "QuadratureField",
    "l2_error",
    "energy_error",
]

_BLOCK = 2**22  # element-matrix entries per assembly block (bounds memory on large meshes)


def lame_parameters(E: float, nu: float, plane: str = "stress"):
    """2-D Lame parameters (lam, mu): sigma = lam tr(eps) I + 2 mu eps in the plane.

    Plane strain: lam = E nu / ((1 + nu)(1 - 2 nu)); plane stress: lam = E nu / (1 - nu^2).
    Both: mu = E / (2 (1 + nu)).
    """
    if not E > 0:
        raise ValueError(f"E must be positive, got {E!r}")
    if not -1.0 < nu < 0.5:
        raise ValueError(f"nu must lie in (-1, 0.5), got {nu!r}")
    if plane == "stress":
        lam = E * nu / (1 - nu**2)
    elif plane == "strain":
        lam = E * nu / ((1 + nu) * (1 - 2 * nu))
    else:
        raise ValueError(f"plane must be 'stress' or 'strain', got {plane!r}")
    return lam, E / (2 * (1 + nu))


def elasticity_matrix(E: float, nu: float, plane: str = "stress") -> np.ndarray:
    """Voigt elasticity matrix D (3, 3): [s_xx, s_yy, s_xy] = D [e_xx, e_yy, g_xy], g_xy = 2 e_xy.

    Examples
    --------
    >>> elasticity_matrix(1.0, 0.0)
    array([[1. , 0. , 0. ],
           [0. , 1. , 0. ],
           [0. , 0. , 0.5]])
    """
    lam, mu = lame_parameters(E, nu, plane)
    return np.array([[lam + 2 * mu, lam, 0.0], [lam, lam + 2 * mu, 0.0], [0.0, 0.0, mu]])


def _values(fn, x, n):
    """Stack ``fn(x[..., 0], x[..., 1])`` (a tuple of n components, or an array (..., n)) to (..., n)."""
    v = fn(x[..., 0], x[..., 1])
    if isinstance(v, np.ndarray) and v.shape == x.shape[:-1] + (n,):
        return v.astype(float)
    return np.stack([np.broadcast_to(np.asarray(c, dtype=float), x.shape[:-1]) for c in v], axis=-1)


def _dofs(conn):
    """Element DOFs (ne, 2 nen), ordered node-major: [2 a, 2 a + 1, ...]."""
    return (2 * conn[:, :, None] + np.arange(2)).reshape(len(conn), -1)


def _geometry(X, element, n_quad):
    """Isoparametric map at the Gauss points of elements with node coordinates X (ne, nen, 2).

    Returns N (nq, nen), dN/dx (ne, nq, nen, 2), x (ne, nq, 2) and dx = w det J (ne, nq).
    """
    xi, w = gauss_rule(n_quad)
    N, dN = shape_functions(element, xi)
    J = np.einsum("eai,qak->eqik", X, dN, optimize=True)  # dx_i / dxi_k
    det = J[..., 0, 0] * J[..., 1, 1] - J[..., 0, 1] * J[..., 1, 0]
    if not (det > 0).all():
        raise ValueError("mesh: an element has a non-positive Jacobian (inverted or degenerate)")
    inv = np.stack([J[..., 1, 1], -J[..., 0, 1], -J[..., 1, 0], J[..., 0, 0]], -1).reshape(J.shape)
    inv /= det[..., None, None]  # dxi_k / dx_i
    dNdx = np.einsum("qak,eqki->eqai", dN, inv, optimize=True)
    return N, dNdx, np.einsum("qa,eai->eqi", N, X, optimize=True), det * w


def _strain_displacement(dNdx):
    """B (ne, nq, 3, 2 nen): Voigt strain [e_xx, e_yy, g_xy] = B u_e."""
    ne, nq, nen, _ = dNdx.shape
    B = np.zeros((ne, nq, 3, nen, 2))
    B[..., 0, :, 0] = dNdx[..., 0]
    B[..., 1, :, 1] = dNdx[..., 1]
    B[..., 2, :, 0] = dNdx[..., 1]
    B[..., 2, :, 1] = dNdx[..., 0]
    return B.reshape(ne, nq, 3, 2 * nen)


def assemble_stiffness(mesh, E: float, nu: float, plane: str = "stress", thickness: float = 1.0) -> sp.csr_matrix:
    """Global stiffness K = sum_e int B^T D B t dA (full Gauss quadrature: 2x2 Q4, 3x3 Q8/Q9).

    Returns an exactly symmetric ``csr_matrix`` (n_dof, n_dof), singular with the three 2-D rigid
    body modes until boundary conditions are applied. Element matrices Ke = sum_q B_q^T D B_q w_q
    det J_q t are one batched matmul over all elements of a block.

    Examples
    --------
    >>> from frontpile.fe import structured_mesh
    >>> K = assemble_stiffness(structured_mesh(2.0, 1.0, 1.0), E=1.0, nu=0.3)
    >>> K.shape, float(abs(K - K.T).max())
    ((12, 12), 0.0)
    """
    D = elasticity_matrix(E, nu, plane)
    if not thickness > 0:
        raise ValueError(f"thickness must be positive, got {thickness!r}")
    n = 2 * mesh.elements.shape[1]
    block = max(1, _BLOCK // n**2)
    import scipy.sparse as sp  # here, not at import: a job that loads an operator never assembles

    K = sp.csr_matrix((mesh.n_dof, mesh.n_dof))
    for start in range(0, mesh.n_elements, block):
        conn = mesh.elements[start : start + block]
        _, dNdx, _, dx = _geometry(mesh.nodes[conn], mesh.element, full_order(mesh.element))
        B = _strain_displacement(dNdx)  # (ne, nq, 3, n)
        DB = np.einsum("kl,eqlj->eqkj", D, B, optimize=True) * (thickness * dx)[..., None, None]
        Ke = np.matmul(B.reshape(len(B), -1, n).transpose(0, 2, 1), DB.reshape(len(B), -1, n))
        dofs = _dofs(conn)
        rows, cols = np.repeat(dofs, n, axis=1), np.tile(dofs, (1, n))
        K += sp.coo_matrix((Ke.ravel(), (rows.ravel(), cols.ravel())), shape=K.shape).tocsr()
    return ((K + K.T) * 0.5).tocsr()


def edge_traction_load(mesh, edge: str, traction_fn, thickness: float = 1.0, n_quad: int | None = None) -> np.ndarray:
    """Consistent nodal forces f_a = int_edge N_a t ds * thickness for a traction t(x, y) on ``edge``.

    ``traction_fn(x, y)`` returns (t_x, t_y) (force per area). Uses n_quad-point Gauss rules on
    every element edge (default: full order + 1) with the element's 1-D edge shape functions.
    Returns a vector (n_dof,).
    """
    els, local = mesh.edge_elements(edge)
    X = mesh.nodes[mesh.elements[els][:, list(local)]]  # (ne, k, 2)
    s, w = gauss_rule_1d(n_quad or full_order(mesh.element) + 1)
    N, dN = edge_shape_functions(len(local), s)
    x = np.einsum("qa,eai->eqi", N, X)
    ds = np.linalg.norm(np.einsum("qa,eai->eqi", dN, X), axis=-1) * w
    fe = np.einsum("qa,eqi,eq->eai", N, _values(traction_fn, x, 2), thickness * ds)
    return np.bincount(_dofs(mesh.elements[els][:, list(local)]).ravel(), fe.ravel(), minlength=mesh.n_dof)


def body_force_load(mesh, b_fn, thickness: float = 1.0, n_quad: int | None = None) -> np.ndarray:
    """Consistent nodal forces f_a = int N_a b dA * thickness for a body force b(x, y) = (b_x, b_y)."""
    N, _, x, dx = _geometry(mesh.nodes[mesh.elements], mesh.element, n_quad or full_order(mesh.element) + 1)
    fe = np.einsum("qa,eqi,eq->eai", N, _values(b_fn, x, 2), thickness * dx)
    return np.bincount(_dofs(mesh.elements).ravel(), fe.ravel(), minlength=mesh.n_dof)


def interpolate(mesh, u_fn) -> np.ndarray:
    """Nodal interpolant (n_dof,) of a displacement field ``u_fn(x, y) -> (u_x, u_y)``."""
    return _values(u_fn, mesh.nodes, 2).ravel()


class QuadratureField(NamedTuple):
    """A FE displacement evaluated at the Gauss points of every element."""

    x: np.ndarray  #: (ne, nq, 2) point coordinates
    u: np.ndarray  #: (ne, nq, 2) displacement
    strain: np.ndarray  #: (ne, nq, 3) Voigt strain [e_xx, e_yy, g_xy]
    dx: np.ndarray  #: (ne, nq) quadrature weight times det J


def evaluate(mesh, u: np.ndarray, n_quad: int | None = None) -> QuadratureField:
    """Displacement and strain of the nodal vector ``u`` at n_quad x n_quad Gauss points per element.

    Default n_quad = full order + 2, which integrates the squared error of smooth fields well.
    """
    N, dNdx, x, dx = _geometry(mesh.nodes[mesh.elements], mesh.element, n_quad or full_order(mesh.element) + 2)
    ue = np.asarray(u, dtype=float)[_dofs(mesh.elements)]  # (ne, 2 nen)
    uq = np.einsum("qa,eai->eqi", N, ue.reshape(len(ue), -1, 2))
    return QuadratureField(x, uq, np.einsum("eqkj,ej->eqk", _strain_displacement(dNdx), ue), dx)


def l2_error(mesh, u: np.ndarray, u_fn, n_quad: int | None = None) -> float:
    """|| u_h - u ||_L2 = sqrt(int |u_h - u|^2 dA) for the exact field ``u_fn(x, y) -> (u_x, u_y)``.

    With ``u = 0`` this is the L2 norm of the exact field.
    """
    f = evaluate(mesh, u, n_quad)
    return float(np.sqrt(np.einsum("eqi,eq->", (f.u - _values(u_fn, f.x, 2)) ** 2, f.dx)))


def energy_error(mesh, u: np.ndarray, strain_fn, D: np.ndarray, n_quad: int | None = None) -> float:
    """Energy-norm error sqrt(int (e_h - e)^T D (e_h - e) dA) for the exact Voigt strain
    ``strain_fn(x, y) -> (e_xx, e_yy, g_xy)`` (engineering shear strain)."""
    f = evaluate(mesh, u, n_quad)
    e = f.strain - _values(strain_fn, f.x, 3)
    return float(np.sqrt(np.einsum("eqk,kl,eql,eq->", e, D, e, f.dx, optimize=True)))
