"""Layered (doubling) condensation against the sparse-LU Schur complement of the full mesh.

``python tests/test_layers.py`` prints the timing comparison with the old route (L = 300 d, H = 100 d)
and the layered time for L = 1000 d and 1500 d.
"""

import sys
import time

import numpy as np
import pytest

from frontpile import layers
from frontpile.fe import assemble_stiffness, row_heights, structured_mesh
from frontpile.layers import condense_to, layered_condensation
from frontpile.operator import coupling_rows, dof_partition, prescribed_dofs, schur_complement
from frontpile.params import make_params

D = 10.0
E, NU = 5.0, 0.3
TOL = 1e-10


def free_bottom_dofs(mesh, pres):
    b = (2 * np.asarray(mesh.bottom)[:, None] + np.arange(2)).ravel()
    return np.setdiff1d(b, pres)


def reference(L, H, d, refine, element, grading, E, nu, plane, grip, b=None):
    """operator.schur_complement on the full mesh with b = the free bottom DOFs (or the given b)."""
    mesh = structured_mesh(L, H, d, refine=refine, element=element, grading=grading)
    K = assemble_stiffness(mesh, E, nu, plane=plane)
    pres, g = prescribed_dofs(mesh, grip)
    if b is None:
        b = free_bottom_dofs(mesh, pres)
    rest = np.ones(mesh.n_dof, bool)
    rest[pres] = False
    rest[b] = False
    S, rb, tu = schur_complement(K, b, np.flatnonzero(rest), pres, g)
    return b, S, rb, tu


def rel(a, b):
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))) / np.max(np.abs(b)))


def check_against_reference(args, b=None):
    dofs, S, rb, tu = layered_condensation(*args)
    b0, S0, rb0, tu0 = reference(*args)
    np.testing.assert_array_equal(dofs, b0)
    assert S.shape == (len(dofs), len(dofs))
    assert np.array_equal(S, S.T)
    assert rel(S, S0) < TOL, rel(S, S0)
    assert rel(rb, rb0) < TOL, rel(rb, rb0)
    assert abs(tu - tu0) / abs(tu0) < TOL
    return dofs, S, rb, tu


MESHES = [  # (element, refine, grading)
    ("Q4", 1, 1.0), ("Q4", 2, 1.0), ("Q4", 2, 1.5),
    ("Q8", 1, 1.0), ("Q8", 2, 1.0), ("Q8", 2, 1.5),
    ("Q9", 1, 1.0), ("Q9", 2, 1.0), ("Q9", 2, 1.5),
]


@pytest.mark.parametrize("ny", [1, 2, 3, 5, 8, 13])
@pytest.mark.parametrize("element,refine,grading", MESHES)
@pytest.mark.parametrize("plane,grip", [("stress", "clamped"), ("strain", "roller"), ("stress", "roller"), ("strain", "clamped")])
def test_matches_full_schur_complement(ny, element, refine, grading, plane, grip):
    L = 5 * D
    H = ny * D / refine
    check_against_reference((L, H, D, refine, element, grading, E, NU, plane, grip))


@pytest.mark.parametrize("grip", ["clamped", "roller"])
def test_many_rows_and_several_grading_groups(grip):
    # refine 4, grading 1.3: heights 2.5, 3.25, 4.2, ... capped at d -> singleton groups under a long top group
    h = row_heights(300.0, D, 4, 1.3)
    assert len(np.unique(h.round(9))) >= 4 and np.sum(np.isclose(h, D)) >= 20
    check_against_reference((4 * D, 300.0, D, 4, "Q4", 1.3, E, NU, "stress", grip))
    check_against_reference((4 * D, 37 * D, D, 1, "Q8", 1.0, E, NU, "strain", grip))  # 37 rows


def test_roller_is_semidefinite_and_clamped_definite():
    args = (6 * D, 4 * D, D, 1, "Q9", 1.0, E, NU, "stress")
    dofs, S, rb, tu = layered_condensation(*args, "roller")
    ty = (dofs % 2 == 1).astype(float)  # u_y translation of the bottom edge
    ev = np.linalg.eigvalsh(S)
    assert abs(ev[0]) < 1e-10 * ev[-1] and ev[1] > 1e-6 * ev[-1]
    assert np.abs(S @ ty).max() < 1e-10 * np.abs(S).max()
    assert abs(rb @ ty) < 1e-10 * np.abs(rb).max()
    _, Sc, _, _ = layered_condensation(*args, "clamped")
    assert np.linalg.eigvalsh(Sc)[0] > 1e-6 * np.abs(Sc).max()


@pytest.mark.parametrize("element", ["Q4", "Q9"])
def test_every_factorised_block_is_spd_for_the_roller(monkeypatch, element):
    seen = []
    chol = layers._cholesky

    def recording(M, what):
        ev = np.linalg.eigvalsh(np.array(M))
        seen.append((what, ev[0] / ev[-1]))
        return chol(M, what)

    monkeypatch.setattr(layers, "_cholesky", recording)
    check_against_reference((5 * D, 6.5 * D, D, 2, element, 1.5, E, NU, "strain", "roller"))
    whats = {w for w, _ in seen}
    assert {"top-line", "joining-line", "shared-line x", "shared-line y"} <= whats
    assert min(r for _, r in seen) > 1e-8


def test_row_block_matches_raw_assembly():
    """The mirror-averaged row block equals the row's condensed stiffness computed directly
    (so a row really is mirror-symmetric, which the stored-half representation assumes)."""
    cases = [(el, g, r, h) for el in ("Q4", "Q8", "Q9") for g in ("clamped", "roller") for r, h in [(1, D), (2, 5.0)]]
    for element, grip, refine, h in cases:
        L = 4 * D
        blk = layers._row_block(L, h, D, refine, element, E, NU, "strain", grip)
        mesh = structured_mesh(L, h, D, refine=refine, element=element)
        K = assemble_stiffness(mesh, E, NU, plane="strain")
        pres, g = prescribed_dofs(mesh, grip)
        line = lambda nodes, grip=grip: layers.line_free_dofs(nodes, grip)  # noqa: E731
        bot, top = line(mesh.bottom), line(mesh.top)
        bot, top = bot[layers._x_first(bot)], top[layers._x_first(top)]
        r = np.concatenate([bot, top])
        rest = np.ones(mesh.n_dof, bool)
        rest[pres] = rest[r] = False
        S, rb, tu = schur_complement(K, r, np.flatnonzero(rest), pres, g)
        A = blk.full()
        n2 = len(r)
        assert rel(A[:n2, :n2], S) < 1e-13
        assert rel(-A[:n2, n2], rb) < 1e-13
        assert abs(A[n2, n2] - tu) < 1e-13 * abs(tu)


def test_plan_covers_the_rows():
    for m in range(1, 300):
        k = layers._plan(m)
        assert 0 <= k < max(1, m.bit_length())
        assert sum(((m >> j) & 1) << j for j in range(k)) + (m >> k) * (1 << k) == m
    assert layers._plan(1) == 0 and layers._plan(100) >= 4


@pytest.mark.parametrize("grip", ["clamped", "roller"])
def test_condense_to_operator_interface(grip):
    """Node coupling with refine 2: b = the spring nodes only; condense_to reduces S to them."""
    p = make_params(dict(L=6 * D, H=3 * D, d=D, refine=2, element="Q9", grading=1.5, grip=grip, plane="strain"))
    mesh = structured_mesh(p.L, p.H, p.d, refine=p.refine, element=p.element, grading=p.grading)
    pres, _ = prescribed_dofs(mesh, grip)
    _, rows = coupling_rows(mesh, p)
    b, _ = dof_partition(mesh.n_dof, pres, rows)
    dofs, S, rb, tu = layered_condensation(p.L, p.H, p.d, p.refine, p.element, p.grading, p.E, p.nu, p.plane, grip)
    assert len(b) < len(dofs)
    kb, Sb, rbb, tub = condense_to(dofs, S, rb, tu, b)
    _, S0, rb0, tu0 = reference(p.L, p.H, p.d, p.refine, p.element, p.grading, p.E, p.nu, p.plane, grip, b=b)
    np.testing.assert_array_equal(kb, b)
    assert rel(Sb, S0) < TOL and rel(rbb, rb0) < TOL and abs(tub - tu0) < TOL * abs(tu0)
    with pytest.raises(ValueError):
        condense_to(dofs, S, rb, tu, [10**9])


def test_rejects_unknown_grip():
    with pytest.raises(ValueError):
        layered_condensation(5 * D, D, D, 1, "Q4", 1.0, E, NU, "stress", "glued")


def test_thick_strip_is_translation_consistent_and_definite():
    """L = 300 d, H = 100 d (Q4, clamped; too large for the full-Schur reference): the condensed system
    is exactly symmetric, positive definite, and a rigid translation of the interface with the grip
    (u_x = 1 everywhere) costs no force: S t_x = rb and rb . t_x = tu (to 1e-11 of their size, after
    100 rows of layered elimination). Timings of the condensation belong to the benchmarks
    (``python tests/test_layers.py`` prints them)."""
    dofs, S, rb, tu = layered_condensation(300 * D, 100 * D, D, 1, "Q4", 1.0, E, NU, "stress", "clamped")
    assert np.array_equal(S, S.T)
    assert np.linalg.eigvalsh(S)[0] > 1e-6 * np.abs(S).max()
    tx = (dofs % 2 == 0).astype(float)
    assert np.abs(S @ tx - rb).max() <= 1e-11 * np.abs(rb).max()
    assert abs(rb @ tx - tu) <= 1e-11 * abs(tu)


def _timing_main():  # pragma: no cover
    for Ld, ref in [(300, True), (1000, False), (1500, False)]:
        args = (Ld * D, 100 * D, D, 1, "Q4", 1.0, E, NU, "stress", "clamped")
        t = time.perf_counter()
        dofs, S, rb, tu = layered_condensation(*args)
        t1 = time.perf_counter() - t
        print(f"L={Ld}d H=100d Q4: n_b = {len(dofs)}, layered {t1:.2f} s", flush=True)
        if ref:
            t = time.perf_counter()
            _, S0, rb0, tu0 = reference(*args)
            t0 = time.perf_counter() - t
            print(f"  old route {t0:.1f} s; rel. error S {rel(S, S0):.1e}, rb {rel(rb, rb0):.1e}, tu {abs(tu - tu0) / tu0:.1e}")


if __name__ == "__main__":  # pragma: no cover
    sys.exit(_timing_main())
