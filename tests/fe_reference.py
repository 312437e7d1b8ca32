"""Slow, obviously correct finite-element reference: textbook formulas, one element at a time.

Independent of frontpile.fe except for the mesh it is handed: the shape functions are the classical
closed forms (Q8 in the Zienkiewicz form), their derivatives come from the complex step
dN/dxi = Im N(xi + i h) / h (exact to round-off for polynomials), the Gauss points are typed in,
and D is written in the Kirchhoff form E/(1 - nu^2) [...].
"""

from __future__ import annotations

import math

import numpy as np

CORNERS = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
MIDSIDES = [(0, -1), (1, 0), (0, 1), (-1, 0)]
GAUSS = {
    2: ([-1 / math.sqrt(3), 1 / math.sqrt(3)], [1.0, 1.0]),
    3: ([-math.sqrt(0.6), 0.0, math.sqrt(0.6)], [5 / 9, 8 / 9, 5 / 9]),
}


def shape(element, xi, eta):
    """List of shape-function values at one (possibly complex) point."""
    if element == "Q4":
        return [(1 + xi * a) * (1 + eta * b) / 4 for a, b in CORNERS]
    if element == "Q8":
        out = [(1 + xi * a) * (1 + eta * b) * (xi * a + eta * b - 1) / 4 for a, b in CORNERS]
        for a, b in MIDSIDES:
            out.append((1 - xi**2) * (1 + eta * b) / 2 if a == 0 else (1 + xi * a) * (1 - eta**2) / 2)
        return out

    def lag(s, a):
        return {-1: s * (s - 1) / 2, 0: 1 - s * s, 1: s * (s + 1) / 2}[a]

    return [lag(xi, a) * lag(eta, b) for a, b in CORNERS + MIDSIDES + [(0, 0)]]


def shape_gradient(element, xi, eta, h=1e-30):
    """dN/dxi, dN/deta by the complex step."""
    dxi = [v.imag / h for v in shape(element, complex(xi, h), eta)]
    deta = [v.imag / h for v in shape(element, xi, complex(eta, h))]
    return dxi, deta


def elasticity(E, nu, plane):
    if plane == "stress":
        return E / (1 - nu**2) * np.array([[1, nu, 0], [nu, 1, 0], [0, 0, (1 - nu) / 2]])
    return E / ((1 + nu) * (1 - 2 * nu)) * np.array([[1 - nu, nu, 0], [nu, 1 - nu, 0], [0, 0, (1 - 2 * nu) / 2]])


def element_stiffness(element, xy, D, thickness):
    """Ke (2 nen, 2 nen) of one element with node coordinates xy (nen, 2)."""
    n = 2 if element == "Q4" else 3
    pts, wts = GAUSS[n]
    nen = len(xy)
    Ke = np.zeros((2 * nen, 2 * nen))
    for xi, wi in zip(pts, wts):
        for eta, wj in zip(pts, wts):
            dxi, deta = shape_gradient(element, xi, eta)
            dx_dxi = sum(dxi[a] * xy[a][0] for a in range(nen))
            dx_deta = sum(deta[a] * xy[a][0] for a in range(nen))
            dy_dxi = sum(dxi[a] * xy[a][1] for a in range(nen))
            dy_deta = sum(deta[a] * xy[a][1] for a in range(nen))
            det = dx_dxi * dy_deta - dx_deta * dy_dxi
            B = np.zeros((3, 2 * nen))
            for a in range(nen):
                # chain rule with the inverse Jacobian written out
                dNdx = (dy_deta * dxi[a] - dy_dxi * deta[a]) / det
                dNdy = (-dx_deta * dxi[a] + dx_dxi * deta[a]) / det
                B[0, 2 * a] = dNdx
                B[1, 2 * a + 1] = dNdy
                B[2, 2 * a] = dNdy
                B[2, 2 * a + 1] = dNdx
            Ke += B.T @ D @ B * det * wi * wj * thickness
    return Ke


def stiffness(mesh, E, nu, plane="stress", thickness=1.0):
    """Dense global stiffness by a loop over elements."""
    D = elasticity(E, nu, plane)
    K = np.zeros((mesh.n_dof, mesh.n_dof))
    for conn in mesh.elements:
        Ke = element_stiffness(mesh.element, mesh.nodes[conn], D, thickness)
        dofs = [2 * a + c for a in conn for c in (0, 1)]
        for i, gi in enumerate(dofs):
            for j, gj in enumerate(dofs):
                K[gi, gj] += Ke[i, j]
    return K
