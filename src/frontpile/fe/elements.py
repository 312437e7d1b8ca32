"""Reference quadrilaterals Q4, Q8 and Q9: shape functions and Gauss rules on [-1, 1]^2.

Local node order (every element): the corners counterclockwise from (-1, -1), then (Q8, Q9) the
midside nodes of the bottom, right, top and left edges, then (Q9) the centre.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "ELEMENTS",
    "EDGES",
    "EDGE_NODES",
    "reference_nodes",
    "shape_functions",
    "edge_shape_functions",
    "gauss_rule",
    "gauss_rule_1d",
    "full_order",
]

ELEMENTS = ("Q4", "Q8", "Q9")
EDGES = ("bottom", "right", "top", "left")

_CORNERS = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
_MIDSIDES = [(0, -1), (1, 0), (0, 1), (-1, 0)]

#: local nodes on each edge of the reference element, in the edge's direction (start, [mid,] end)
EDGE_NODES = {
    "Q4": {"bottom": (0, 1), "right": (1, 2), "top": (2, 3), "left": (3, 0)},
    "Q8": {"bottom": (0, 4, 1), "right": (1, 5, 2), "top": (2, 6, 3), "left": (3, 7, 0)},
}
EDGE_NODES["Q9"] = EDGE_NODES["Q8"]


def check_element(element: str) -> str:
    if element not in ELEMENTS:
        raise ValueError(f"element must be one of {', '.join(ELEMENTS)}, got {element!r}")
    return element


def full_order(element: str) -> int:
    """Gauss points per direction integrating the stiffness exactly on parallelograms: 2 or 3."""
    return 2 if check_element(element) == "Q4" else 3


def reference_nodes(element: str) -> np.ndarray:
    """Reference coordinates (nen, 2) of the element's nodes, in local order."""
    pts = {"Q4": _CORNERS, "Q8": _CORNERS + _MIDSIDES, "Q9": _CORNERS + _MIDSIDES + [(0, 0)]}
    return np.array(pts[check_element(element)], dtype=float)


def _lagrange_1d(order: int, s: np.ndarray, nodes: np.ndarray):
    """1-D Lagrange basis of ``order`` 1 or 2 on [-1, 1], evaluated at s for nodes in {-1, 0, 1}.

    Returns l, dl of shape s.shape + nodes.shape.
    """
    s, a = s[..., None], nodes
    if order == 1:
        return (1 + a * s) / 2, a / 2 + 0 * s
    # quadratic: end nodes a = +-1 -> s(s + a)/2, middle node a = 0 -> 1 - s^2
    end = a != 0
    l = np.where(end, s * (s + a) / 2, 1 - s**2)
    dl = np.where(end, s + a / 2, -2 * s)
    return l, dl


def shape_functions(element: str, xi: np.ndarray):
    """Shape functions and their reference gradients at points ``xi`` (nq, 2).

    Returns
    -------
    N : (nq, nen) array
    dN : (nq, nen, 2) array, dN[q, a, k] = dN_a / dxi_k

    Notes
    -----
    Q4 and Q9 are tensor products of 1-D Lagrange bases (linear, quadratic). Q8 (serendipity) is Q9
    with the centre bubble B = N_9 removed: corners N_a - B/4, midsides N_a + B/2.

    Examples
    --------
    >>> N, dN = shape_functions("Q8", np.array([[0.3, -0.2]]))
    >>> bool(abs(N.sum() - 1) < 1e-15), bool(abs(dN.sum(axis=1)).max() < 1e-15)
    (True, True)
    """
    xi = np.atleast_2d(np.asarray(xi, dtype=float))
    order = 1 if check_element(element) == "Q4" else 2
    ref = reference_nodes("Q4" if order == 1 else "Q9")
    lx, dlx = _lagrange_1d(order, xi[:, 0], ref[:, 0])
    ly, dly = _lagrange_1d(order, xi[:, 1], ref[:, 1])
    N = lx * ly
    dN = np.stack([dlx * ly, lx * dly], axis=-1)
    if element == "Q8":
        w = np.r_[-0.25 * np.ones(4), 0.5 * np.ones(4)]
        N = N[:, :8] + w * N[:, 8:9]
        dN = dN[:, :8] + w[:, None] * dN[:, 8:9]
    return N, dN


def edge_shape_functions(n_edge_nodes: int, s: np.ndarray):
    """1-D shape functions (nq, k) and derivatives along an edge with k = 2 or 3 nodes (start, [mid,] end)."""
    nodes = np.array([-1.0, 1.0]) if n_edge_nodes == 2 else np.array([-1.0, 0.0, 1.0])
    return _lagrange_1d(n_edge_nodes - 1, np.asarray(s, dtype=float), nodes)


def gauss_rule_1d(n: int):
    """Gauss-Legendre points (n,) and weights (n,) on [-1, 1]."""
    return np.polynomial.legendre.leggauss(n)


def gauss_rule(n: int):
    """Tensor-product Gauss rule on [-1, 1]^2: points (n*n, 2) and weights (n*n,)."""
    s, w = gauss_rule_1d(n)
    xi = np.stack(np.meshgrid(s, s, indexing="ij"), axis=-1).reshape(-1, 2)
    return xi, np.outer(w, w).ravel()
