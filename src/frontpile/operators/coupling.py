"""The mesh of a geometry, its grip, and the springs' coupling to it (shared by both operators).

A spring ``i`` acts on ``w_i = C_i u_b + cp_i u``: the displacement of its node (``coupling="node"``) or
the mean displacement of its tributary segment ``[x_i - d/2, x_i + d/2]`` (``coupling="patch"``),
integrated with the element's own edge shape functions (:func:`frontpile.fe.edge_shape_functions`).
``C`` is stored compactly (:func:`coupling_arrays`): ``cidx[i, c, a]`` (index into the unknowns ``b``,
-1 = unused) and ``cval[i, c, a]`` for component ``c`` (0 = x, 1 = y); the part on prescribed (grip)
DOFs is ``cp[i, c]`` per unit u.  The force of a spring acts on the body as ``C_i^T f`` (virtual
work), which for a patch is the force spread uniformly over the segment.
"""

from __future__ import annotations

import numpy as np

from ..params import Params

__all__ = ["build_mesh", "prescribed_dofs", "coupling_rows", "dof_partition", "coupling_arrays"]


def build_mesh(p: Params):
    from ..fe import structured_mesh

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


def coupling_rows(mesh, p: Params):
    """Per spring, the bottom-node weights of its displacement: list of (node_indices, weights).

    node: weight 1 on the node at x_i.  patch: mean of the displacement trace over
    [x_i - d/2, x_i + d/2] clipped to [0, L], by Gauss quadrature on each bottom edge.
    """
    from ..fe import edge_shape_functions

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
            Nsh, _ = edge_shape_functions(len(e), 2.0 * (xs - x0) / (x1 - x0) - 1.0)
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


def coupling_arrays(rows, unknowns: np.ndarray, n_dof: int, pres: np.ndarray, g: np.ndarray):
    """``cidx``, ``cval``, ``cp`` of the springs' rows (node lists and weights) on the ``unknowns``
    (global DOFs; the interface of the condensed operator, every free DOF of the band one), the
    grip DOFs ``pres`` prescribed to ``g`` per unit u."""
    pos = -np.ones(n_dof, np.int64)
    pos[unknowns] = np.arange(len(unknowns))
    gval = np.zeros(n_dof)
    gval[pres] = g
    nc = max(len(n) for n, _ in rows)
    N = len(rows)
    cidx = -np.ones((N, 2, nc), np.int64)
    cval = np.zeros((N, 2, nc))
    cp = np.zeros((N, 2))
    for s, (nodes, wts) in enumerate(rows):
        for c in (0, 1):
            a = 0
            for dof, wt in zip(2 * nodes + c, wts):
                if pos[dof] >= 0:
                    cidx[s, c, a], cval[s, c, a] = pos[dof], wt
                    a += 1
                else:  # prescribed: contributes wt * g * u
                    cp[s, c] += wt * gval[dof]
    return cidx, cval, cp
