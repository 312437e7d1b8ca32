"""Tests of the finite-element layer: patch tests, rigid modes, convergence rates, a slow reference."""

import dataclasses

import fe_reference as ref
import numpy as np
import pytest
from scipy.sparse.linalg import spsolve
from scipy.stats import linregress

from frontpile.fe import (
    ELEMENTS,
    assemble_stiffness,
    body_force_load,
    edge_traction_load,
    elasticity_matrix,
    energy_error,
    interpolate,
    l2_error,
    lame_parameters,
    row_heights,
    shape_functions,
    structured_mesh,
)
from frontpile.fe.elements import reference_nodes


# ----------------------------------------------------------------------------- helpers
def solve(K, f, fixed, values):
    """u with u[fixed] = values and (K u - f)[free] = 0."""
    u = np.zeros(K.shape[0])
    u[fixed] = values
    free = np.setdiff1d(np.arange(K.shape[0]), fixed)
    u[free] = spsolve(K[free][:, free].tocsc(), f[free] - K[free][:, fixed] @ values)
    return u


def boundary_nodes(mesh):
    return np.unique(np.concatenate([mesh.bottom, mesh.top, mesh.left, mesh.right]))


def distorted(mesh, amplitude=0.2, seed=0):
    """The mesh with every interior node moved randomly by up to ``amplitude`` node spacings
    (Q8/Q9 midside nodes too, so element edges become curved)."""
    rng = np.random.default_rng(seed)
    p = 1 if mesh.element == "Q4" else 2
    h = min(np.diff(np.unique(mesh.nodes[:, 0])).min(), mesh.row_heights.min() / p)
    inner = np.setdiff1d(np.arange(mesh.n_nodes), boundary_nodes(mesh))
    nodes = mesh.nodes.copy()
    nodes[inner] += amplitude * h * rng.uniform(-1, 1, (len(inner), 2))
    return dataclasses.replace(mesh, nodes=nodes)


def dirichlet(mesh, nodes, u_fn):
    dofs = (2 * nodes[:, None] + np.arange(2)).ravel()
    return dofs, interpolate(mesh, u_fn).reshape(-1, 2)[nodes].ravel()


def traction(stress_fn, normal):
    """t = sigma n for a Voigt stress field ``stress_fn(x, y) -> (s_xx, s_yy, s_xy)``."""

    def t(x, y):
        sxx, syy, sxy = (np.broadcast_to(s, np.shape(x)) for s in stress_fn(x, y))
        return sxx * normal[0] + sxy * normal[1], sxy * normal[0] + syy * normal[1]

    return t


NORMALS = {"bottom": (0, -1), "right": (1, 0), "top": (0, 1), "left": (-1, 0)}


def slope(h, err):
    return linregress(np.log(h), np.log(err)).slope


# ----------------------------------------------------------------------------- elements
@pytest.mark.parametrize("element", ELEMENTS)
def test_shape_functions_are_nodal_and_match_textbook_forms(element):
    xi = reference_nodes(element)
    N, _ = shape_functions(element, xi)
    assert np.allclose(N, np.eye(len(xi)), atol=1e-14)
    pts = np.random.default_rng(1).uniform(-1, 1, (7, 2))
    N, dN = shape_functions(element, pts)
    assert np.allclose(N.sum(axis=1), 1.0) and np.allclose(dN.sum(axis=1), 0.0, atol=1e-14)
    for q, (a, b) in enumerate(pts):
        assert np.allclose(N[q], ref.shape(element, a, b), atol=1e-14)
        assert np.allclose(dN[q].T, ref.shape_gradient(element, a, b), atol=1e-14)


# ----------------------------------------------------------------------------- mesh
@pytest.mark.parametrize("element", ELEMENTS)
def test_mesh_layout_edges_and_numbering(element):
    m = structured_mesh(4.0, 3.0, 1.0, refine=2, element=element, grading=1.5)
    p = 1 if element == "Q4" else 2
    nx, ny = m.shape
    assert m.elements.shape == (nx * ny, len(reference_nodes(element)))
    assert m.nodes.dtype == np.float64 and m.elements.dtype == np.int64 and m.n_dof == 2 * m.n_nodes
    # corners CCW from bottom-left; midsides at edge midpoints; Q9 centre at the centroid
    X = m.nodes[m.elements]
    c = X[:, :4]
    assert np.allclose(c[:, 1, 1], c[:, 0, 1]) and np.allclose(c[:, 2, 0], c[:, 1, 0])
    assert np.allclose(c[:, 3, 1], c[:, 2, 1]) and np.allclose(c[:, 0, 0], c[:, 3, 0])
    assert (c[:, 1, 0] > c[:, 0, 0]).all() and (c[:, 3, 1] > c[:, 0, 1]).all()
    if p == 2:
        assert np.allclose(X[:, 4:8], (c + np.roll(c, -1, axis=1)) / 2)
    if element == "Q9":
        assert np.allclose(X[:, 8], c.mean(axis=1))
    assert len(np.unique(m.elements)) == m.n_nodes  # every node used
    # edges: on the edge, sorted along it, complete
    for edge, axis, value in [("bottom", 1, 0.0), ("top", 1, 3.0), ("left", 0, 0.0), ("right", 0, 4.0)]:
        nodes = m.edge_nodes(edge)
        on = np.flatnonzero(np.isclose(m.nodes[:, axis], value))
        assert np.array_equal(np.sort(nodes), on)
        assert (np.diff(m.nodes[nodes, 1 - axis]) > 0).all()
    # numbering runs up each column first: the left edge is nodes 0, 1, ..., and the bandwidth
    # does not grow with the length of the strip
    assert np.array_equal(m.left, np.arange(p * ny + 1))

    def bandwidth(L):
        K = assemble_stiffness(structured_mesh(L, 3.0, 1.0, refine=2, element=element), 1.0, 0.3).tocoo()
        return np.abs(K.row - K.col).max()

    assert bandwidth(4.0) == bandwidth(8.0) <= 2 * (p + 1) * (p * 6 + 1) + 1


@pytest.mark.parametrize(
    "H, d, refine, grading",
    [(100, 10, 4, 1.5), (100, 10, 4, 2.0), (100, 10, 4, 1.01), (20, 10, 4, 2.0), (10, 10, 4, 2.0),
     (2.5, 10, 4, 2.0), (30, 10, 3, 1.2), (100, 10, 1, 1.7), (40, 10, 4, 1.0)],
)
def test_row_heights_grading(H, d, refine, grading):
    h = row_heights(H, d, refine, grading)
    tol = 1e-12 * d
    assert abs(h[0] - d / refine) <= tol
    assert (np.diff(h) >= -tol).all() and h.max() <= d + tol and abs(h.sum() - H) <= 1e-12 * H
    if grading == 1.0 or refine == 1:
        assert np.allclose(h, d / refine) and len(h) == round(H * refine / d)
    else:  # the ratio actually used is the requested one at most, and uncapped rows share it
        ratio = h[1:] / h[:-1]
        grow = h[1:] < d - tol
        assert (ratio <= grading + 1e-12).all() and (not grow.any() or np.ptp(ratio[grow]) < 1e-9)
    for element in ELEMENTS:
        m = structured_mesh(2 * d, H, d, refine, element, grading)
        p = 1 if element == "Q4" else 2
        y = m.nodes[m.left, 1]
        assert np.allclose(y[::p], np.r_[0, np.cumsum(h)], atol=tol) and y[-1] == H
        x = m.nodes[m.bottom, 0] / (d / (refine * p))
        assert np.allclose(x, np.arange(len(x))) and len(x) == 2 * refine * p + 1


# ----------------------------------------------------------------------------- stiffness
@pytest.mark.parametrize("element", ELEMENTS)
@pytest.mark.parametrize("plane", ["stress", "strain"])
def test_assembly_matches_slow_reference(element, plane):
    m = distorted(structured_mesh(3.0, 2.0, 1.0, refine=2, element=element, grading=1.4), seed=3)
    K = assemble_stiffness(m, E=7.0, nu=0.27, plane=plane, thickness=0.6).toarray()
    K_ref = ref.stiffness(m, E=7.0, nu=0.27, plane=plane, thickness=0.6)
    assert np.abs(K - K_ref).max() <= 1e-12 * np.abs(K_ref).max()
    assert np.allclose(elasticity_matrix(7.0, 0.27, plane), ref.elasticity(7.0, 0.27, plane), rtol=1e-14)


@pytest.mark.parametrize("element", ELEMENTS)
def test_stiffness_symmetric_psd_with_three_rigid_modes(element):
    m = distorted(structured_mesh(3.0, 2.0, 1.0, element=element))
    K = assemble_stiffness(m, E=1.0, nu=0.3)
    assert (K != K.T).nnz == 0
    x, y = m.nodes.T
    rigid = np.stack([np.c_[np.ones_like(x), 0 * x], np.c_[0 * x, np.ones_like(x)], np.c_[-y, x]]).reshape(3, -1).T
    assert np.abs(K @ rigid).max() <= 1e-12 * abs(K).max() * np.abs(rigid).max()
    lam = np.linalg.eigvalsh(K.toarray())
    assert lam.min() >= -1e-12 * lam.max()
    assert np.abs(lam[:3]).max() <= 1e-12 * lam.max() and lam[3] >= 1e-4 * lam.max()


# ----------------------------------------------------------------------------- patch tests
@pytest.mark.parametrize("element", ELEMENTS)
@pytest.mark.parametrize("plane", ["stress", "strain"])
def test_patch_linear_displacement(element, plane):
    m = distorted(structured_mesh(4.0, 3.0, 1.0, refine=2, element=element, grading=1.5))
    G, c = np.array([[0.2, -0.1], [0.3, 0.15]]), np.array([0.1, -0.2])

    def u_exact(x, y):
        return c[0] + G[0, 0] * x + G[0, 1] * y, c[1] + G[1, 0] * x + G[1, 1] * y

    K = assemble_stiffness(m, E=3.0, nu=0.3, plane=plane)
    fixed, values = dirichlet(m, boundary_nodes(m), u_exact)
    u = solve(K, np.zeros(m.n_dof), fixed, values)
    assert np.abs(u - interpolate(m, u_exact)).max() < 1e-10
    assert l2_error(m, u, u_exact) < 1e-10


@pytest.mark.parametrize("element", ELEMENTS)
def test_patch_constant_stress_from_tractions(element):
    m = distorted(structured_mesh(4.0, 3.0, 1.0, refine=2, element=element, grading=1.5), seed=7)
    E, nu, sigma = 2.0, 0.25, np.array([1.0, -0.5, 0.3])
    D = elasticity_matrix(E, nu)
    exx, eyy, gxy = np.linalg.solve(D, sigma)

    def u_exact(x, y):  # eps x plus the rotation that keeps node (L, 0) at u_y = 0
        return exx * x + gxy * y, eyy * y

    f = sum(edge_traction_load(m, e, traction(lambda x, y: sigma, n)) for e, n in NORMALS.items())
    assert np.abs(f.reshape(-1, 2).sum(axis=0)).max() < 1e-13  # self-equilibrated
    fixed = np.array([2 * m.bottom[0], 2 * m.bottom[0] + 1, 2 * m.bottom[-1] + 1])
    u = solve(assemble_stiffness(m, E, nu), f, fixed, np.zeros(3))
    assert np.abs(u - interpolate(m, u_exact)).max() < 1e-10
    assert energy_error(m, u, lambda x, y: (exx, eyy, gxy), D) < 1e-10


@pytest.mark.parametrize("element", ELEMENTS)
def test_consistent_loads_integrate_force_and_moment(element):
    m = distorted(structured_mesh(3.0, 2.0, 1.0, refine=2, element=element, grading=1.3))
    f = edge_traction_load(m, "bottom", lambda x, y: (1 + x, 2.0 + 0 * x), thickness=0.5).reshape(-1, 2)
    x = m.nodes[:, 0]
    assert np.allclose(f.sum(axis=0), [0.5 * (3 + 4.5), 0.5 * 6])
    assert np.isclose(x @ f[:, 0], 0.5 * (4.5 + 9))  # int x (1 + x) dx: N_a reproduce x on the edge
    b = body_force_load(m, lambda x, y: (x * y, 1.0)).reshape(-1, 2)
    assert np.allclose(b.sum(axis=0), [9 / 2 * 2, 6.0])  # int x y dA over [0,3]x[0,2], area


# ----------------------------------------------------------------------------- convergence
REFINE = [2, 4, 8, 16]
ORDER = {"Q4": 1, "Q8": 2, "Q9": 2}


def cantilever(P=1.0, length=4.0, c=1.0, E=1.0, nu=0.3):
    """Timoshenko & Goodier: plane-stress cantilever, parabolic shear P on x = 0, built in at
    x = length; y measured from the mid-line (the mesh's y - c)."""
    I, G = 2 * c**3 / 3, E / (2 * (1 + nu))

    def u(x, y):
        y = y - c
        ux = (-P * x**2 * y / (2 * E * I) - nu * P * y**3 / (6 * E * I) + P * y**3 / (6 * I * G)
              + (P * length**2 / (2 * E * I) - P * c**2 / (2 * I * G)) * y)
        uy = (nu * P * x * y**2 / (2 * E * I) + P * x**3 / (6 * E * I) - P * length**2 * x / (2 * E * I)
              + P * length**3 / (3 * E * I))
        return ux, uy

    def strain(x, y):
        y = y - c
        return -P * x * y / (E * I), nu * P * x * y / (E * I), P * (y**2 - c**2) / (2 * I * G)

    def stress(x, y):
        y = y - c
        return -P * x * y / I, 0 * x, -P * (c**2 - y**2) / (2 * I)

    return u, strain, stress


@pytest.mark.parametrize("element", ELEMENTS)
def test_convergence_cantilever_plane_stress(element):
    E, nu = 1.0, 0.3
    u_fn, strain_fn, stress_fn = cantilever(E=E, nu=nu)
    D = elasticity_matrix(E, nu, "stress")
    e_l2, e_en = [], []
    for r in REFINE:
        m = structured_mesh(4.0, 2.0, 1.0, refine=r, element=element)
        f = sum(edge_traction_load(m, e, traction(stress_fn, NORMALS[e])) for e in ("left", "top", "bottom"))
        fixed, values = dirichlet(m, m.right, u_fn)
        u = solve(assemble_stiffness(m, E, nu, "stress"), f, fixed, values)
        zero = np.zeros(m.n_dof)
        e_l2.append(l2_error(m, u, u_fn) / l2_error(m, zero, u_fn))
        e_en.append(energy_error(m, u, strain_fn, D) / energy_error(m, zero, strain_fn, D))
    h = 1.0 / np.array(REFINE)
    p = ORDER[element]
    assert abs(slope(h, e_l2) - (p + 1)) < 0.3, e_l2
    assert abs(slope(h, e_en) - p) < 0.3, e_en


@pytest.mark.parametrize("element", ELEMENTS)
def test_convergence_manufactured_plane_strain(element):
    E, nu, a, b = 1.0, 0.4, 1.0, 2.0
    lam, mu = lame_parameters(E, nu, "strain")

    def u_fn(x, y):
        return np.sin(a * x) * np.cos(b * y), np.cos(a * x) * np.sin(b * y)

    def strain_fn(x, y):
        cc, ss = np.cos(a * x) * np.cos(b * y), np.sin(a * x) * np.sin(b * y)
        return a * cc, b * cc, -(a + b) * ss

    def body(x, y):  # b = -mu lap u - (lam + mu) grad div u
        return ((mu * (a**2 + b**2) + (lam + mu) * (a + b) * a) * np.sin(a * x) * np.cos(b * y),
                (mu * (a**2 + b**2) + (lam + mu) * (a + b) * b) * np.cos(a * x) * np.sin(b * y))

    D = elasticity_matrix(E, nu, "strain")
    e_l2, e_en = [], []
    for r in REFINE:
        m = structured_mesh(2.0, 1.0, 1.0, refine=r, element=element)
        fixed, values = dirichlet(m, boundary_nodes(m), u_fn)
        f = body_force_load(m, body)
        u = solve(assemble_stiffness(m, E, nu, "strain"), f, fixed, values)
        zero = np.zeros(m.n_dof)
        e_l2.append(l2_error(m, u, u_fn) / l2_error(m, zero, u_fn))
        e_en.append(energy_error(m, u, strain_fn, D) / energy_error(m, zero, strain_fn, D))
    h = 1.0 / np.array(REFINE)
    p = ORDER[element]
    assert abs(slope(h, e_l2) - (p + 1)) < 0.3, e_l2
    assert abs(slope(h, e_en) - p) < 0.3, e_en
    # the plane matters: the same load on the plane-stress operator misses the field by far more
    u_wrong = solve(assemble_stiffness(m, E, nu, "stress"), f, fixed, values)
    assert l2_error(m, u_wrong, u_fn) / l2_error(m, zero, u_fn) > 100 * e_l2[-1]


# ----------------------------------------------------------------------------- bad arguments
MESH_ARGS = dict(L=40.0, H=20.0, d=10.0, refine=4, element="Q4", grading=1.0)


@pytest.mark.parametrize(
    "name, change",
    [("element", {"element": "Q6"}), ("L", {"L": 45.0}), ("L", {"L": -10.0}), ("refine", {"refine": 0}),
     ("refine", {"refine": 1.5}), ("grading", {"grading": 0.9}), ("grading", {"grading": 2.5}),
     ("H", {"H": 21.0}), ("d", {"d": 0.0})],
)
def test_bad_mesh_arguments_raise(name, change):
    with pytest.raises(ValueError, match=rf"^{name} ") as err:
        structured_mesh(**{**MESH_ARGS, **change})
    assert "\n" not in str(err.value)


def test_bad_material_and_load_arguments_raise():
    m = structured_mesh(**MESH_ARGS)
    for nu in (0.5, -1.0, 0.7):
        with pytest.raises(ValueError, match="^nu "):
            elasticity_matrix(1.0, nu)
        with pytest.raises(ValueError, match="^nu "):
            assemble_stiffness(m, 1.0, nu)
    with pytest.raises(ValueError, match="^plane "):
        elasticity_matrix(1.0, 0.3, plane="3d")
    with pytest.raises(ValueError, match="^E "):
        elasticity_matrix(0.0, 0.3)
    with pytest.raises(ValueError, match="^thickness "):
        assemble_stiffness(m, 1.0, 0.3, thickness=0.0)
    with pytest.raises(ValueError, match="^edge "):
        edge_traction_load(m, "front", lambda x, y: (x, y))
    flipped = dataclasses.replace(m, elements=m.elements[:, ::-1])  # clockwise elements
    with pytest.raises(ValueError, match="^mesh: "):
        assemble_stiffness(flipped, 1.0, 0.3)
