"""The banded store (frontpile.operators.band, frontpile.engine.store.banded) against the dense one.

Same trajectories as the dense engine (deterministic curve to 1e-9, the same event sequence for the
same seed), the dense path's invariants after every event (force balance, no spring above f_b after
an avalanche, no drift against fresh factorisations), every feature the exact engine has (the
attachment energies dU = relaxed / total from the band factor's own compliance solves); the stepped
engine refused in one line.
"""

from __future__ import annotations

import numpy as np
import pytest
from operator_reference import band_cholesky, band_dense

from frontpile import make_params
from frontpile.engine import layout as L
from frontpile.engine.store.band_lapack import pbtrf
from frontpile.engine.store.banded import apply_K as band_apply_K
from frontpile.engine.store.banded import band_solve
from frontpile.engine.store.banded import system_matrix as band_system
from frontpile.engine.store.dense import system_matrix
from frontpile.operators.band import build_band_operator
from frontpile.operators.condensed import build_operator
from frontpile.operators.cost_model import choose_store
from frontpile.params import ParameterError
from frontpile.simulate import simulate


@pytest.mark.parametrize("over", [{}, {"coupling": "patch"}, {"element": "Q9", "grip": "roller"},
                                  {"refine": 2, "grading": 1.5}])
def test_band_solution_equals_condensed_solution(over):
    """K_A u_f = r on the whole strip gives on the interface what the condensed Sc gives, and the
    grip reaction tu u - rb . u agrees."""
    p = make_params({"L": 300, "H": 60, **over})
    bo, op = build_band_operator(p), build_operator(p)
    assert bo.band.shape == (bo.n_f, bo.w + 1) and bo.w < bo.n_f / 10  # no dense n x n anywhere
    if not over:  # Q4, 7 nodes per column: a node couples 7 + 1 nodes ahead, 2 DOFs each, + 1
        assert bo.w == 2 * (p.H / p.d + 2) + 1
    rng = np.random.default_rng(1)
    att = rng.random(p.n_springs) < 0.7
    att[0] = True
    site = np.arange(p.n_springs) + rng.integers(-1, 2, p.n_springs)
    A = band_system(bo.band, bo.cidx, bo.cval, att, p.k)
    assert pbtrf(A)
    r = bo.rhs(att, site, p.k, p.d)
    z = r.copy()
    band_solve(A, z, 0)
    rd = op.rhs(att, site, p.k, p.d)
    zd = np.linalg.solve(system_matrix(op.Sc, op.cidx, op.cval, att, p.k), rd.T).T
    pos = {int(g): a for a, g in enumerate(bo.free_dofs)}
    idx = np.array([pos[int(g)] for g in op.b_dofs])
    assert np.abs(z[:, idx] - zd).max() <= 1e-12 * np.abs(zd).max()
    for c in range(2):  # reaction per unit: tu - rb . z1 and -rb . z0
        fb = (bo.tu if c else 0.0) - bo.rb @ z[c]
        fd = (op.tu if c else 0.0) - op.rb @ zd[c]
        assert fb == pytest.approx(fd, rel=1e-10, abs=1e-10 * abs(op.tu))


def test_band_kernels_equal_dense_algebra():
    p = make_params({"L": 200, "H": 50})
    bo = build_band_operator(p)
    att = np.ones(p.n_springs, bool)
    A = band_system(bo.band, bo.cidx, bo.cval, att, p.k)
    Ad = band_dense(A)
    Lf = A.copy()
    assert band_cholesky(Lf)
    Lp = A.copy()
    assert pbtrf(Lp)
    assert np.abs(Lf - Lp).max() <= 1e-12 * np.abs(Lp).max()
    Y = np.random.default_rng(0).random((2, bo.n_f))
    assert np.allclose(band_apply_K(bo.band, bo.cidx, bo.cval, att, p.k, Y), Y @ Ad, rtol=1e-13, atol=1e-12)
    X = Y.copy()
    band_solve(Lp, X, 0)
    assert np.abs(X @ Ad - Y).max() <= 1e-11
    bad = A.copy()
    bad[3, 0] = -1.0
    assert not pbtrf(bad) and not band_cholesky(A.copy() * np.r_[[[1.0]] * 3, [[-1.0]], [[1.0]] * (bo.n_f - 4)])


@pytest.mark.parametrize("L_d, u_frac", [(150, 1.4), (1000, 0.5)])
def test_deterministic_curve_equals_dense(L_d, u_frac):
    p = make_params({"L": 10.0 * L_d, "H": 100, "k_on0": 0})
    a = simulate(p, store="banded", u_max=u_frac * p.L)
    b = simulate(p, store="dense", u_max=u_frac * p.L)
    assert len(a.ev_u) == len(b.ev_u) > L_d / 2
    assert np.array_equal(a.ev_spring, b.ev_spring) and np.array_equal(a.ev_kind, b.ev_kind)
    assert np.abs(a.ev_u - b.ev_u).max() <= 1e-9 * p.L
    # the last few springs hold an almost free strip (the system's condition number explodes): there
    # the two stores' round-off differs by up to 1e-8 of F (1.5e-6 pN with 2 springs left at 1000 d)
    held = b.ev_n_attached >= 10
    assert np.abs(a.ev_F_after - b.ev_F_after)[held].max() <= 1e-9 * max(np.abs(b.ev_F_after).max(), p.f_b)


def test_same_seed_same_event_sequence():
    """Round-off differs between the stores, but not enough to change a thinning decision here."""
    p = make_params({"L": 1500, "H": 100, "k_on0": 3.0})
    a = simulate(p, store="banded", seed=2, u_max=1500)
    b = simulate(p, store="dense", seed=2, u_max=1500)
    assert len(a.ev_u) == len(b.ev_u) > 1000
    for col in ("ev_kind", "ev_spring", "ev_site"):
        assert np.array_equal(getattr(a, col), getattr(b, col)), col
    # measured: up to 3.3e-9 f_b over these ~2000 events on three OpenBLAS cores (round-off accumulates
    # between refactorisations); an error of the store's algebra would be orders of magnitude larger
    assert np.abs(a.ev_F_after - b.ev_F_after).max() <= 1e-8 * p.f_b


@pytest.fixture(scope="module")
def long_banded():
    p = make_params({"L": 1500, "H": 100, "k_on0": 3.0})
    return p, simulate(p, store="banded", seed=7, u_max=2 * p.L, refactor_every=500)


def test_banded_invariants_every_event(long_banded):
    p, tr = long_banded
    assert tr.summary()["n_events"] > 2000
    scale = np.maximum(np.abs(tr.ev_F_after), p.f_b)
    assert np.all(np.abs(tr.ev_F_after - tr.ev_F_reaction) <= 1e-9 * scale)
    last_of_u = np.r_[tr.ev_u[1:] != tr.ev_u[:-1], True]
    assert np.all(tr.ev_f_max[last_of_u] <= p.f_b * (1 + 1e-9))
    assert np.sum(~last_of_u) > 10
    assert tr.n_refactor >= 3 and tr.drift < 1e-9


@pytest.mark.parametrize("over", [{"breaking": "bell", "k_off0": 1.0}, {"coupling": "patch"},
                                  {"defects": "3,7,12"}, {"defect_fraction": 0.2, "defect_seed": 5},
                                  {"element": "Q9"}, {"grip": "roller"}, {"dU": "relaxed", "k_on0": 3.0},
                                  {"dU": "total", "k_on0": 3.0}])
def test_banded_variants_equal_dense(over):
    p = make_params({"L": 400, "H": 100, **over})
    u = 100 if p.grip == "roller" else 300
    a = simulate(p, store="banded", seed=1, u_max=u)
    b = simulate(p, store="dense", seed=1, u_max=u)
    assert len(a.ev_u) > 20
    scale = np.maximum(np.abs(a.ev_F_after), p.f_b)
    assert np.all(np.abs(a.ev_F_after - a.ev_F_reaction) <= 1e-9 * scale)
    if p.breaking == "threshold":
        last_of_u = np.r_[a.ev_u[1:] != a.ev_u[:-1], True]
        assert np.all(a.ev_f_max[last_of_u] <= p.f_b * (1 + 1e-9))
    assert np.array_equal(a.ev_spring, b.ev_spring) and np.array_equal(a.ev_kind, b.ev_kind)
    # measured: at most 3e-11 f_b (Q9) on three OpenBLAS cores
    assert np.abs(a.ev_F_after - b.ev_F_after).max() <= 1e-9 * p.f_b


def test_banded_stops_after_peaks_like_dense():
    p = make_params({"L": 1500, "H": 100, "k_on0": 3.0})
    a = simulate(p, store="banded", seed=0, stop_after_peaks=2)
    b = simulate(p, store="dense", seed=0, stop_after_peaks=2)
    assert a.stop_reason == b.stop_reason == "peaks" and a.u_end == pytest.approx(b.u_end, rel=1e-9)


def test_refusals_and_choice(monkeypatch):
    p = make_params({"L": 300, "H": 100, "dU": "relaxed"})
    with pytest.raises(ParameterError, match="store=banded: engine=stepped"):
        simulate(make_params({"L": 300}), engine="stepped", store="banded")
    with pytest.raises(ParameterError, match="store: expected one of"):
        simulate(make_params({"L": 300}), store="sparse")
    assert choose_store(p, "exact", "auto") == "dense"  # dU = relaxed keeps auto on dense
    assert choose_store(p, "exact", "banded") == "banded"
    q = make_params({"L": 1500, "H": 100})
    assert choose_store(q, "exact", "auto") == "dense"  # the paper's sizes: dense is faster per event
    monkeypatch.setenv("FRONTPILE_MEM_BYTES", "1e6")  # the dense store would not fit
    assert choose_store(q, "exact", "auto") == "banded"
    q_rel = make_params({"L": 1500, "H": 100, "dU": "relaxed"})
    assert choose_store(q_rel, "exact", "auto") == "banded"  # dU = relaxed too, where dense cannot fit
    tr = simulate(q, u_max=100)
    assert tr.summary()["n_events"] > 0
    # the run took the banded store: its bits are the banded run's, not the dense one's (which differ)
    banded, dense = simulate(q, store="banded", u_max=100), simulate(q, store="dense", u_max=100)
    assert np.array_equal(tr.ev_F_after, banded.ev_F_after)
    assert not np.array_equal(tr.ev_F_after, dense.ev_F_after)
    assert choose_store(q, "exact", "dense") == "dense"


def test_flag_marks_the_store():
    from frontpile.engine import prepare

    p = make_params({"L": 200, "H": 50})
    bo = build_band_operator(p)
    st = prepare(p, bo, u_max=100.0, prominence=1.0, n_updates=16, check_every=64, refactor_every=1000)
    assert st.flg[L.F_STORE] == L.STORE_BANDED and st.store == "banded" and st.z.shape == (2, bo.n_f)


def test_cli_solver_option(capsys):
    from frontpile import cli

    assert cli.main(["simulate", "--set", "L=300", "--engine", "stepped", "--solver", "banded"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "solver=banded: engine=stepped" in err[0]
    assert cli.main(["simulate", "--set", "L=300", "--solver", "banded", "--u-max", "100", "--json"]) == 0


@pytest.mark.parametrize("element,coupling,grip,refine,grading", [
    ("Q4", "node", "clamped", 1, 1.0), ("Q4", "patch", "roller", 2, 1.0), ("Q8", "node", "clamped", 2, 1.5),
    ("Q8", "patch", "clamped", 1, 1.0), ("Q9", "node", "roller", 2, 1.5), ("Q9", "patch", "clamped", 2, 1.0)])
@pytest.mark.parametrize("H", [100, 1000])
def test_band_shape_is_the_assembled_systems(element, coupling, grip, refine, grading, H):
    """The store choice's shape (unknowns, coupled columns, half-bandwidth) read off the mesh alone is
    the one of the assembled band operator, so a job that loads a cached operator need not assemble."""
    from frontpile.operators.band import band_shape

    p = make_params({"L": 40, "H": H, "element": element, "coupling": coupling, "grip": grip, "refine": refine,
                     "grading": grading})
    bo = build_band_operator(p)
    assert band_shape(p) == (bo.n_f, len({int(j) for j in bo.cidx[bo.cidx >= 0]}), bo.w)
