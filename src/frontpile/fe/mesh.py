"""Structured quadrilateral meshes of the strip [0, L] x [0, H], graded away from the interface y = 0."""

from __future__ import annotations

import dataclasses
import numbers

import numpy as np

from .elements import EDGE_NODES, EDGES, check_element

__all__ = ["Mesh", "structured_mesh", "row_heights"]


@dataclasses.dataclass(frozen=True, eq=False)
class Mesh:
    """A quadrilateral mesh; arrays are read-only.

    Attributes
    ----------
    nodes : (n_nodes, 2) float64
        Coordinates. Node indices increase fastest in y (column by column along x), which keeps
        the bandwidth of the stiffness matrix about 2 (nodes per column) + 2.
    elements : (n_el, nen) int64
        Connectivity: corners counterclockwise from bottom-left, then (Q8, Q9) midsides of the
        bottom, right, top, left edges, then (Q9) the centre. Element ``i * ny + j`` is in
        column i, row j.
    element : {"Q4", "Q8", "Q9"}
    bottom, top, left, right : int64 arrays
        Nodes on each edge, sorted by x (bottom, top) or by y (left, right).
    shape : (nx, ny)
        Element columns and rows.
    row_heights : (ny,) float64
        Element-row heights, bottom first.

    DOF ``2 * node + comp`` is displacement component comp (0 = x, 1 = y) of node.
    """

    nodes: np.ndarray
    elements: np.ndarray
    element: str
    bottom: np.ndarray
    top: np.ndarray
    left: np.ndarray
    right: np.ndarray
    shape: tuple
    row_heights: np.ndarray

    def __post_init__(self):
        for name, dtype in [("nodes", np.float64), ("elements", np.int64), ("row_heights", np.float64)] + [
            (e, np.int64) for e in EDGES
        ]:
            a = np.array(getattr(self, name), dtype=dtype)
            a.setflags(write=False)
            object.__setattr__(self, name, a)

    @property
    def n_nodes(self) -> int:
        return len(self.nodes)

    @property
    def n_elements(self) -> int:
        return len(self.elements)

    @property
    def n_dof(self) -> int:
        return 2 * len(self.nodes)

    def edge_nodes(self, edge: str) -> np.ndarray:
        """Node indices on ``edge`` ("bottom", "right", "top" or "left"), sorted along it."""
        return getattr(self, _check_edge(edge))

    def edge_elements(self, edge: str):
        """Elements along ``edge`` (sorted along it) and the local node indices of that edge."""
        nx, ny = self.shape
        i, j = {
            "bottom": (np.arange(nx), 0),
            "top": (np.arange(nx), ny - 1),
            "left": (0, np.arange(ny)),
            "right": (nx - 1, np.arange(ny)),
        }[_check_edge(edge)]
        return np.asarray(i * ny + j, dtype=np.int64), EDGE_NODES[self.element][edge]


def _check_edge(edge):
    if edge not in EDGES:
        raise ValueError(f"edge must be one of {', '.join(EDGES)}, got {edge!r}")
    return edge


def _n_multiples(a, b, name, what):
    """a / b as an int if a is a positive integer multiple of b (relative tolerance 1e-9)."""
    q = a / b
    if not (round(q) >= 1 and abs(q - round(q)) <= 1e-9 * max(1.0, q)):
        raise ValueError(f"{name} must be a positive multiple of {what} = {b:g}, got {a:g}")
    return int(round(q))


def row_heights(H: float, d: float, refine: int = 1, grading: float = 1.0) -> np.ndarray:
    """Heights of the element rows, bottom (interface) first.

    Rule: h_k(g) = min(h0 g^k, d), k = 0, 1, ..., with h0 = d / refine. With grading == 1 or
    refine == 1 all H / h0 rows have height h0. Otherwise the number of rows n is the smallest with
    sum_{k<n} h_k(grading) >= H, and the ratio is lowered to the g* in [1, grading] that solves
    sum_{k<n} h_k(g*) = H exactly (continuous and increasing in g, so g* exists because n h0 <= H).
    Hence the bottom row is h0, heights never decrease, never exceed d, and sum to H; the last row
    absorbs the round-off of the root (~1e-15 H).

    Examples
    --------
    >>> row_heights(20.0, 10.0, refine=4, grading=2.0).round(3)  # g* = 1.488
    array([2.5  , 3.721, 5.538, 8.242])
    """
    h0 = d / refine
    n = _n_multiples(H, h0, "H", "d/refine")
    if grading == 1.0 or refine == 1:
        return np.full(n, h0)

    def heights(g, m):
        return np.minimum(h0 * g ** np.arange(m), d)

    n = int(np.searchsorted(np.cumsum(heights(grading, n)), H * (1 - 1e-12))) + 1
    excess = lambda g: heights(g, n).sum() - H  # noqa: E731
    if excess(grading) <= 1e-12 * H:
        g = grading
    else:  # scipy.optimize is imported only for a graded mesh (its import is a tenth of a job's start-up)
        from scipy.optimize import brentq

        g = brentq(excess, 1.0, grading, xtol=1e-15, rtol=1e-15)
    y = np.cumsum(heights(g, n))
    y[-1] = H
    return np.diff(y, prepend=0.0)


def structured_mesh(L: float, H: float, d: float, refine: int = 1, element: str = "Q4", grading: float = 1.0) -> Mesh:
    """Tensor-product mesh of [0, L] x [0, H] with element width d / refine.

    Parameters
    ----------
    L, H, d : float
        Strip length and height and the spring spacing; L must be a multiple of d and H a multiple
        of d / refine.
    refine : int >= 1
        Elements per spring spacing along x (and the bottom-row height is d / refine).
    element : {"Q4", "Q8", "Q9"}
        Bilinear, serendipity or Lagrange quadrilaterals; Q8/Q9 midside nodes sit at edge midpoints,
        so bottom nodes lie at every multiple of d / (2 refine).
    grading : float in [1, 2]
        Growth ratio of the row heights away from y = 0; see :func:`row_heights` for the rule.

    Examples
    --------
    >>> m = structured_mesh(30.0, 20.0, 10.0, refine=2, element="Q9")
    >>> m.shape, m.n_nodes, m.nodes[m.bottom[:3], 0].tolist()
    ((6, 4), 117, [0.0, 2.5, 5.0])
    """
    check_element(element)
    if not (d > 0):
        raise ValueError(f"d must be positive, got {d!r}")
    if isinstance(refine, bool) or not isinstance(refine, numbers.Integral) or refine < 1:
        raise ValueError(f"refine must be an integer >= 1, got {refine!r}")
    if not (1.0 <= grading <= 2.0):
        raise ValueError(f"grading must lie in [1, 2], got {grading!r}")
    nx = _n_multiples(L, d, "L", "d") * refine
    h = row_heights(H, d, refine, grading)
    ny = len(h)
    p = 1 if element == "Q4" else 2  # lattice points per element side
    xs = np.arange(p * nx + 1) * (d / (refine * p))
    yc = np.concatenate([[0.0], np.cumsum(h)])
    ys = yc if p == 1 else np.insert(yc, np.arange(1, ny + 1), (yc[:-1] + yc[1:]) / 2)
    keep = np.ones((len(xs), len(ys)), dtype=bool)
    if element == "Q8":
        keep[1::2, 1::2] = False  # no centre nodes
    lattice = np.cumsum(keep).reshape(keep.shape) - 1
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    nodes = np.stack([X[keep], Y[keep]], axis=-1)

    I, J = (p * a.ravel() for a in np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij"))
    corners = [(0, 0), (p, 0), (p, p), (0, p)]
    local = corners if p == 1 else corners + [(1, 0), (2, 1), (1, 2), (0, 1)] + [(1, 1)] * (element == "Q9")
    elements = np.stack([lattice[I + di, J + dj] for di, dj in local], axis=1)
    return Mesh(
        nodes=nodes,
        elements=elements,
        element=element,
        bottom=lattice[:, 0],
        top=lattice[:, -1],
        left=lattice[0, :],
        right=lattice[-1, :],
        shape=(nx, ny),
        row_heights=h,
    )
