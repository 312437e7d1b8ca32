"""The simulator: condensation, the three engines, invariants, paper numbers, seeds, variants."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from frontpile import ModelStateError, ParameterError, make_params
from frontpile.engine import layout as L
from frontpile.engine.naive import FullSolver
from frontpile.engine.state_of_u import affine
from frontpile.engine.store.blas import spd_inverse
from frontpile.engine.store.dense import GEMM_FOLD_MAX_N, apply_P, apply_P2, fold, system_matrix
from frontpile.engine.store.terms import zero_where_unloaded
from frontpile.operators.cache import LARGE_N, default_check_every
from frontpile.operators.condensed import build_operator, load_operator
from frontpile.simulate import Record, simulate, simulate_batch, trajectory_seed

SMALL = {"L": 300, "H": 100, "k_on0": 0}  # 31 springs, thin


def condensed_solution(op, p, att, site):
    """Fresh dense solve of the condensed system: spring-point displacements wa + wb u."""
    K = system_matrix(op.Sc, op.cidx, op.cval, att, p.k)
    r = op.rhs(att, site, p.k, p.d)
    z = np.linalg.solve(K, r.T).T
    wa = np.zeros((len(att), 2))
    wb = np.zeros((len(att), 2))
    affine(np.ascontiguousarray(z), op.cidx, op.cval, op.cp, wa, wb)
    return wa, wb


@pytest.mark.parametrize(
    "over",
    [
        {},
        {"coupling": "patch", "refine": 2},
        {"element": "Q9", "plane": "strain", "nu": 0.45},
        {"element": "Q8", "grip": "roller", "refine": 2, "grading": 1.5},
    ],
)
def test_condensed_equals_full_solve(over):
    p = make_params({**SMALL, **over})
    op = build_operator(p)
    full = FullSolver(p)
    rng = np.random.default_rng(1)
    N = p.n_springs
    for _ in range(3):
        att = rng.random(N) < 0.6
        att[0] = True
        site = np.where(att, np.arange(N) + rng.integers(-2, 3, N), L.DETACHED).astype(np.int64)
        wa_c, wb_c = condensed_solution(op, p, att, site)
        wa_f, wb_f, _, _ = full.solve(att, site)
        scale = np.abs(wa_f).max() + np.abs(wb_f).max()
        assert np.abs(wa_c - wa_f).max() <= 1e-9 * scale
        assert np.abs(wb_c - wb_f).max() <= 1e-9 * scale


@pytest.mark.parametrize("coupling", ["node", "patch"])
def test_affine_sums_the_coupling_entries_in_order_bit_for_bit(coupling):
    """Node coupling (one entry per component) runs its own loop in `affine`; both loops give the
    bits of the sums taken in the entries' order, starting from 0.0."""
    p = make_params({**SMALL, "coupling": coupling})
    op = build_operator(p)
    N, _, S = op.cidx.shape
    assert (S == 1) == (coupling == "node")
    z = np.random.default_rng(3).standard_normal((2, op.Sc.shape[0]))
    z[:, ::7] = -0.0  # signed zeros: 0.0 + (-0.0) is +0.0, as the sums give
    wa = np.full((N, 2), np.nan)
    wb = np.full((N, 2), np.nan)
    affine(z, op.cidx, op.cval, op.cp, wa, wb)
    for i in range(N):
        for c in range(2):
            s0 = s1 = 0.0
            for a in range(S):
                j = op.cidx[i, c, a]
                if j >= 0:
                    s0 += op.cval[i, c, a] * z[0, j]
                    s1 += op.cval[i, c, a] * z[1, j]
            assert wa[i, c] == s0 and math.copysign(1.0, wa[i, c]) == math.copysign(1.0, s0)
            assert wb[i, c] == s1 + op.cp[i, c]


def test_operator_save_load_roundtrip(tmp_path):
    p = make_params(SMALL)
    op = build_operator(p)
    op.save(tmp_path / "op.npz")
    op2 = load_operator(tmp_path / "op.npz", p)
    assert np.array_equal(op.Sc, op2.Sc) and np.array_equal(op.rb, op2.rb) and op.tu == op2.tu
    with pytest.raises(ValueError, match="another geometry"):
        load_operator(tmp_path / "op.npz", make_params({**SMALL, "H": 200}))
    a = simulate(p, operator=op)
    b = simulate(p, operator=op2)
    assert np.array_equal(a.ev_u, b.ev_u)


@pytest.mark.parametrize("over", [{}, {"coupling": "patch", "refine": 2}, {"grip": "roller"}, {"element": "Q8"}])
def test_rigid_translation_loads_nothing(over, tmp_path):
    """A rigid x-translation of the strip (u_b = t u with the grip) is load-free in the stored
    operator to round-off: Sc t = rb, rb . t = tu. The condensation alone leaves ~1e-13 of |rb|
    (checked here against schur_complement's direct route), which the reaction turns into a
    force-balance error growing with u; a file written with the condensed rb, tu is made
    consistent on load."""
    from operator_reference import schur_complement

    from frontpile.fe.assemble import assemble_stiffness
    from frontpile.operators.condensed import translation_consistent
    from frontpile.operators.coupling import build_mesh, coupling_rows, dof_partition, prescribed_dofs

    p = make_params({**SMALL, **over})
    op = build_operator(p)
    t = (op.b_dofs % 2 == 0).astype(float)
    scale = np.abs(op.Sc).sum(axis=1).max()
    assert np.abs(op.Sc @ t - op.rb).max() <= 8 * np.finfo(float).eps * scale
    assert op.tu == math.fsum(op.rb[t == 1])
    # the direct Schur complement agrees with the consistent rb, tu to its own round-off
    mesh = build_mesh(p)
    pres, g = prescribed_dofs(mesh, p.grip)
    _, rows = coupling_rows(mesh, p)
    b, i = dof_partition(mesh.n_dof, pres, rows)
    K = assemble_stiffness(mesh, p.E, p.nu, p.plane)
    Sc_d, rb_d, tu_d = schur_complement(K, b, i, pres, g)
    assert np.abs(rb_d - op.rb).max() <= 1e-10 * np.abs(op.rb).max()
    assert abs(tu_d - op.tu) <= 1e-10 * abs(op.tu)
    # idempotent, and an old file (condensed rb, tu) is corrected when loaded
    rb2, tu2 = translation_consistent(op.Sc, op.b_dofs)
    assert np.array_equal(rb2, op.rb) and tu2 == op.tu
    old = dataclasses.replace(op, rb=op.rb * (1 + 1e-13), tu=op.tu * (1 - 1e-13))
    old.save(tmp_path / "old.npz")
    with np.load(tmp_path / "old.npz") as z:  # as a format-1 file (written before the derivation)
        np.savez(tmp_path / "v1.npz", **{**dict(z), "format_version": 1})
    new = load_operator(tmp_path / "v1.npz", p)
    assert np.array_equal(new.rb, op.rb) and new.tu == op.tu
    # a current file is trusted as written (no second derivation at every load)
    kept = load_operator(tmp_path / "old.npz", p)
    assert np.array_equal(kept.rb, old.rb) and kept.tu == old.tu


def test_condensed_operator_is_spd():
    op = build_operator(make_params(SMALL))
    assert np.allclose(op.Sc, op.Sc.T, rtol=0, atol=1e-12 * np.abs(op.Sc).max())
    assert np.linalg.eigvalsh(op.Sc).min() > 0


# ----------------------------------------------------------------------------- engines agree
def test_engines_same_deterministic_curve():
    p = make_params(SMALL)
    ex = simulate(p, engine="exact")
    dt = 0.002
    st = simulate(p, engine="stepped", dt=dt)
    nv = simulate(p, engine="naive", dt=dt)
    # naive and stepped take identical decisions: same events, same forces to round-off
    assert np.array_equal(st.ev_spring, nv.ev_spring)
    assert np.allclose(st.ev_u, nv.ev_u, rtol=0, atol=1e-9)
    assert np.allclose(st.ev_F_after, nv.ev_F_after, rtol=1e-9, atol=1e-9 * p.F0T)
    # exact: every spring breaks once, in the same order, within one grip step of stepped
    assert len(ex.ev_u) == p.n_springs == len(st.ev_u)
    du = p.V * dt
    assert np.all(st.ev_u - ex.ev_u >= -1e-9) and np.all(st.ev_u - ex.ev_u <= du + 1e-9)
    assert abs(st.summary()["F_max_pN"] - ex.summary()["F_max_pN"]) <= 0.01 * ex.summary()["F_max_pN"]


def _curve_l1(a, b, ug):
    return float(np.trapezoid(np.abs(a.F_at(ug)[0] - b.F_at(ug)[0]), ug))


def test_stepped_converges_to_exact_first_order():
    p = make_params(SMALL)
    ex = simulate(p, engine="exact")
    ug = np.linspace(0, ex.u_end, 200001)
    dts = np.array([0.04, 0.02, 0.01, 0.005])
    err = np.array([_curve_l1(simulate(p, engine="stepped", dt=dt), ex, ug) for dt in dts])
    slope = np.polyfit(np.log(dts), np.log(err), 1)[0]
    assert 0.8 <= slope <= 1.2, (slope, err)


# ----------------------------------------------------------------------------- invariants
@pytest.fixture(scope="module")
def long_run():
    p = make_params({"L": 1500, "H": 100, "k_on0": 3.0})
    return p, simulate(p, seed=7, u_max=3 * p.L, refactor_every=500)


def test_force_balance_every_event(long_run):
    p, tr = long_run
    assert tr.summary()["n_events"] > 3000
    scale = np.maximum(np.abs(tr.ev_F_after), p.f_b)
    assert np.all(np.abs(tr.ev_F_after - tr.ev_F_reaction) <= 1e-9 * scale)
    assert np.all(np.isfinite(tr.ev_F_after))


def test_no_attached_spring_above_fb_after_avalanche(long_run):
    p, tr = long_run
    last_of_u = np.r_[tr.ev_u[1:] != tr.ev_u[:-1], True]
    assert np.all(tr.ev_f_max[last_of_u] <= p.f_b * (1 + 1e-9))
    # and the avalanche really happens: some events are multi-break avalanches
    assert np.sum(~last_of_u) > 10


def test_lowrank_updates_do_not_drift(long_run):
    p, tr = long_run
    assert tr.n_refactor >= 5
    assert tr.drift < 1e-9


@pytest.mark.parametrize("H", [100, 1000])
def test_large_interface_check_interval_keeps_the_invariants(H):
    """From store.LARGE_N interface DOFs up the residual check runs less often
    (store.default_check_every):
    force balance to 1e-9 of max(|F|, f_b) after every event, no spring above f_b after an
    avalanche, and no drift against fresh solves, at L = 500 d (n = 1000, the smallest interface
    that uses it).

    The strict scale holds on the thick strip only since rb and tu are derived from Sc
    (operator.translation_consistent): with the condensed ones the reaction carried
    (tu - t^T Sc t) u, 4e-9 of F right after a large slip (5e-8 pN at u = 1500 nm); now 8e-12."""
    p = make_params({"L": 5000, "H": H, "k_on0": 3.0})
    op = build_operator(p)
    every = default_check_every(op.n_b)
    assert op.n_b >= LARGE_N and every > default_check_every(LARGE_N - 1)
    tr = simulate(p, seed=3, u_max=0.3 * p.L, operator=op, refactor_every=1000)
    assert len(tr.ev_u) > 3 * every and tr.n_refactor >= 2
    scale = np.maximum(np.abs(tr.ev_F_after), p.f_b)
    assert np.all(np.abs(tr.ev_F_after - tr.ev_F_reaction) <= 1e-9 * scale)
    last_of_u = np.r_[tr.ev_u[1:] != tr.ev_u[:-1], True]
    assert np.all(tr.ev_f_max[last_of_u] <= p.f_b * (1 + 1e-9))
    assert tr.drift < 1e-9


def test_attached_count_and_area_consistent(long_run):
    p, tr = long_run
    n = tr.ev_n_attached
    assert n.min() >= 0 and n.max() <= p.n_springs
    dn = np.diff(np.r_[tr.n0, n])
    assert np.array_equal(dn, np.where(tr.ev_kind == L.EV_BREAK, -1, 1))


# ----------------------------------------------------------------------------- the paper's numbers
def test_thin_default_peak_near_paper_140pN():
    p = make_params({"k_on0": 0})  # L = 150 d, H = 10 d
    F = simulate(p, u_max=600).summary()["F_max_pN"]
    assert abs(F - 140.0) <= 0.05 * 140.0
    assert F > p.F0T  # Kendall (129 pN) underestimates the FE peak


def test_thin_front_decays_at_the_shear_lag_length_as_H_goes_to_zero():
    """Closed form: a membrane strip on springs has an exponential front of length
    sqrt(E H b d / k) (= F_0T d / f_b). The FE front's tail approaches it as H / l -> 0, with the
    deviation (shear through the thickness) falling at second order in H / l."""
    from frontpile import analysis

    ratios, h = [], []
    for H in (10, 20, 50, 100):  # 1, 2, 5, 10 d
        p = make_params({"L": 1500, "H": H, "k_on0": 0})
        tr = simulate(p, u_max=0.06 * p.L, record=Record(profiles_at=(0.05,)))
        pr = tr.profiles()
        ell = analysis.shear_lag_length(p.E, p.H, p.d, p.k)
        assert ell * p.f_b / p.d == pytest.approx(p.F0T, rel=1e-12)
        lam = analysis.front_decay_length(pr["x_nm"], pr["f_pN"], pr["attached"], p.f_b)
        ratios.append(lam / ell)
        h.append(H / ell)
    dev = np.array(ratios) - 1
    assert abs(dev[0]) < 0.03, ratios
    assert np.all(np.diff(dev) > 0), ratios
    rate = np.polyfit(np.log(h), np.log(dev), 1)[0]
    assert 1.5 < rate < 3.0, (rate, ratios)


def test_node_coupling_creeps_patch_converges():
    def peak(c, r):
        p = make_params({"L": 600, "H": 100, "k_on0": 0, "coupling": c, "refine": r})
        return simulate(p, u_max=300).summary()["F_max_pN"]

    node = np.array([peak("node", r) for r in (1, 2, 4)])
    patch = np.array([peak("patch", r) for r in (1, 2, 4)])
    dn, dp = np.diff(node), np.diff(patch)
    assert np.all(dn > 0) and dn[1] / dn[0] > 0.8  # log creep: increments do not shrink
    assert np.all(dp > 0) and dp[1] / dp[0] < 0.75  # converging: increments shrink
    assert np.all(patch < node)


def test_reattachment_raises_friction_over_kendall():
    p = make_params({})  # k_on0 d / V = 0.6
    tr = simulate(p, seed=0)
    assert tr.summary()["F_max_pN"] > 2.0 * p.F0T
    assert tr.summary()["n_attachments"] > 500
    assert math.isfinite(tr.u_phase4)


# ----------------------------------------------------------------------------- seeds
def test_same_seed_bit_identical_parquet(tmp_path):
    from frontpile.io import write_parquet_atomic

    p = make_params({"L": 500, "H": 100})
    a = simulate(p, seed=3)
    b = simulate(p, seed=3)
    write_parquet_atomic(a.curve(), tmp_path / "a.parquet", a.metadata())
    write_parquet_atomic(b.curve(), tmp_path / "b.parquet", b.metadata())
    assert (tmp_path / "a.parquet").read_bytes() == (tmp_path / "b.parquet").read_bytes()
    c = simulate(p, seed=4)
    assert not np.array_equal(a.ev_u, c.ev_u)


def test_trajectory_identical_in_batches():
    p = make_params({"L": 500, "H": 100})
    batch = simulate_batch(p, range(10))
    for i in (0, 3, 9):
        one = simulate(p, seed=i)
        assert np.array_equal(batch[i].ev_u, one.ev_u)
        assert np.array_equal(batch[i].ev_F_after, one.ev_F_after)
    assert trajectory_seed(p, 3) != trajectory_seed(p, 4)
    assert trajectory_seed(p, 3) == trajectory_seed(make_params({"L": 500.0, "H": 100}), 3)


# ----------------------------------------------------------------------------- variants
@pytest.mark.parametrize(
    "over",
    [
        {"breaking": "bell", "k_off0": 1.0},
        {"dU": "relaxed"},
        {"dU": "total"},
        {"coupling": "patch"},
        {"plane": "strain"},
        {"grip": "roller"},
        {"defects": "3,7,12"},
        {"defect_fraction": 0.2, "defect_seed": 5},
        {"element": "Q9"},
        {"refine": 2, "grading": 1.5},
    ],
)
def test_variants_run_with_invariants(over):
    p = make_params({"L": 400, "H": 100, **over})
    # a roller grip is solvable only while something holds the body: stop before Phase 3 ends
    tr = simulate(p, seed=1, u_max=100 if p.grip == "roller" else 300)
    s = tr.summary()
    assert s["n_events"] > 20
    scale = np.maximum(np.abs(tr.ev_F_after), p.f_b)
    assert np.all(np.abs(tr.ev_F_after - tr.ev_F_reaction) <= 1e-9 * scale)
    if p.breaking == "threshold":
        last_of_u = np.r_[tr.ev_u[1:] != tr.ev_u[:-1], True]
        assert np.all(tr.ev_f_max[last_of_u] <= p.f_b * (1 + 1e-9))
    missing = p.missing_springs()
    if len(missing):
        assert not np.isin(tr.ev_spring, missing).any()
        assert tr.n0 == p.n_springs - len(missing)


def test_dU_choices_order_rates():
    """relaxed < total < spring energy for every pair (strictly, as quadratic forms on a real state), so
    more attachments: the mean count over 8 seeds is ordered by more than two standard errors of the
    paired differences.  Fails if dU were ignored (equal forms, equal counts: same stream)."""
    from frontpile.engine.state_of_u import energy_matrix

    base = {"L": 400, "H": 100}
    p = make_params(base)
    op = build_operator(p)
    att = np.ones(p.n_springs, bool)
    i = p.n_springs // 2
    att[i] = False
    P0 = np.linalg.inv(system_matrix(op.Sc, op.cidx, op.cval, att, p.k))
    Q = {}
    for m, code in L.DU_MODES.items():
        q00, q01, q11 = energy_matrix(i, code, p.k, L.STORE_DENSE, op.cidx, op.cval, P0, np.zeros((1, op.n_b)),
                                      np.zeros(1), 0)
        Q[m] = np.array([[q00, q01], [q01, q11]])
    assert np.linalg.eigvalsh(Q["spring"] - Q["total"]).min() > 1e-6 * p.k
    assert np.linalg.eigvalsh(Q["total"] - Q["relaxed"]).min() > 1e-6 * p.k
    n = {m: np.array([simulate(make_params({**base, "dU": m}), seed=s, u_max=400).summary()["n_attachments"]
                      for s in range(8)]) for m in ("spring", "total", "relaxed")}
    for lo, hi in (("spring", "total"), ("total", "relaxed")):
        diff = n[hi] - n[lo]
        assert diff.mean() > 2 * diff.std(ddof=1) / np.sqrt(len(diff)), (lo, hi, n[lo], n[hi])


def test_profiles_recorded_only_when_asked():
    p = make_params({"L": 400, "H": 100})
    tr = simulate(p, seed=0)
    assert tr.profiles().empty
    tr = simulate(p, seed=0, record=Record(profiles_at=(0.5, 1.4), kymograph=5))
    prof = tr.profiles()
    assert sorted(prof["snapshot"].unique()) == list(range(7))
    snap = prof[prof.label == "profile"]
    assert np.allclose(sorted(snap.u_over_L.unique()), [0.5, 1.4])
    # the profile satisfies force balance with F at that u: F = -sum fx
    for u, g in snap.groupby("u_nm"):
        F = tr.F_at([u])[0][0]
        assert abs(F + g.fx_pN.sum()) <= 1e-8 * max(abs(F), 1)


def test_stop_after_peaks():
    p = make_params({"L": 500, "H": 100})
    tr = simulate(p, seed=0, stop_after_peaks=2)
    assert tr.stop_reason == "peaks" and tr.u_end < 1.4 * p.L


def test_roller_grip_with_nothing_attached_is_a_clear_error():
    p = make_params({"L": 200, "H": 100, "k_on0": 0, "grip": "roller"})
    with pytest.raises(ModelStateError, match="roller"):
        simulate(p, u_max=2000)


@pytest.mark.parametrize(
    "kw, name",
    [({"engine": "fast"}, "engine"), ({"dt": 0.0}, "dt"), ({"dt": -1.0, "engine": "stepped"}, "dt"),
     ({"u_max": -5.0}, "u_max"), ({"seed": -1}, "seed")],
)
def test_bad_run_arguments(kw, name):
    with pytest.raises(ParameterError, match=name):
        simulate(make_params(SMALL), **kw)


@pytest.mark.parametrize(
    "over, name",
    [({"k": 0}, "k"), ({"k": -1}, "k"), ({"L": 305}, "L"), ({"E": -5}, "E"), ({"nu": 0.5}, "nu"),
     ({"bogus": 1}, "bogus"), ({"k": "soft"}, "k"), ({"refine": 1.5}, "refine"), ({"plane": "3d"}, "plane"),
     ({"defects": "1,x"}, "defects"), ({"defects": "99"}, "defects"), ({"V": 0}, "V")],
)
def test_bad_parameters(over, name):
    with pytest.raises(ParameterError, match=name):
        make_params({**SMALL, **over})


@pytest.mark.parametrize("engine", ["exact", "stepped"])
def test_progress_reporting_does_not_change_the_trajectory(engine):
    p = make_params({"L": 400, "H": 100})
    seen = []
    a = simulate(p, engine=engine, seed=5, progress=seen.append)
    b = simulate(p, engine=engine, seed=5)
    assert np.array_equal(a.ev_u, b.ev_u) and np.array_equal(a.ev_F_after, b.ev_F_after)
    assert len(seen) >= 10 and seen[-1] == 1.0 and seen == sorted(seen)


def test_online_peak_count_matches_find_peaks():
    """stop_after_peaks counts slips as find_peaks does: one avalanche is one slip."""
    from frontpile import analysis

    p = make_params({"L": 1500, "H": 100})
    tr = simulate(p, seed=4, stop_after_peaks=6)
    u, F, _ = tr.polyline()
    pk = analysis.find_peaks_F(u, F, 0.1 * p.F0T, tr.u_phase4)
    n4 = int(pk.phase4.sum())
    assert tr.stop_reason == "peaks"
    assert 5 <= n4 <= 7, n4


@pytest.mark.parametrize("n, m", [(7, 1), (64, 48), (130, 17), (GEMM_FOLD_MAX_N, 30), (GEMM_FOLD_MAX_N + 1, 30)])
def test_fold_is_the_signed_rank_k_update(n, m):
    """fold() (dgemm strips up to GEMM_FOLD_MAX_N rows, the last strip short at n = 7 and 130; two
    BLAS dsyrk calls above) leaves in P0's upper triangle
    P0 - sum_s gam_s x_s x_s^T for mixed-sign gam; apply_P and apply_P2 (reading that triangle)
    give the columns of the updated P, apply_P2 bit-identical to two apply_P calls, for 3 fresh
    terms and for 13 (apply_P2's passes of eight and of one term)."""
    rng = np.random.default_rng(n + m)
    A = rng.standard_normal((n, n))
    P0 = A @ A.T + n * np.eye(n)
    Xs = rng.standard_normal((m + 13, n))  # extra rows beyond m must be ignored
    gam = rng.standard_normal(m + 13)
    gam[0] = 0.0
    want = P0 - (Xs[:m].T * gam[:m]) @ Xs[:m]
    sti = np.zeros(16, np.int64)
    sti[L.I_M] = m
    got = P0.copy()
    fold(got, Xs, gam, sti)
    assert sti[L.I_M] == 0
    iu = np.triu_indices(n)
    assert np.abs(got[iu] - want[iu]).max() <= 1e-13 * np.abs(want).max()
    # columns from the upper triangle only (the lower one is stale: poison it)
    got[np.tril_indices(n, -1)] = np.nan
    ci = np.array([n // 2, -1, 0], np.int64)
    cv = np.array([0.5, 9.0, -1.5])
    di = np.array([n - 1], np.int64)
    dv = np.array([2.0])
    c = np.zeros(n)
    c[0] += -1.5
    c[n // 2] += 0.5
    d = np.zeros(n)
    d[n - 1] = 2.0
    for k in (3, 13):  # the extra rows as fresh terms on the folded P0
        Pk = want - (Xs[m:m + k].T * gam[m:m + k]) @ Xs[m:m + k]
        x1, x2, y1, y2 = (np.zeros(n) for _ in range(4))
        apply_P(got, Xs[m:], gam[m:], k, ci, cv, x1)
        apply_P(got, Xs[m:], gam[m:], k, di, dv, x2)
        apply_P2(got, Xs[m:], gam[m:], k, ci, cv, di, dv, y1, y2, np.empty((2, k)))
        assert np.abs(x1 - Pk @ c).max() <= 1e-12 * np.abs(Pk).max()
        assert np.abs(x2 - Pk @ d).max() <= 1e-12 * np.abs(Pk).max()
        assert np.array_equal(x1, y1) and np.array_equal(x2, y2)


def test_zero_where_unloaded_sets_the_exact_solution_of_a_zero_row():
    """zero_where_unloaded(): with r0 exactly zero and z0 round-off on the field at u, z0 becomes
    exactly zero (K z0 = 0); with any r0 entry nonzero, or z0 above ZERO_ROW_TOL of the field (an
    error of the updated inverse, not round-off), z is untouched."""
    n = 40
    rng = np.random.default_rng(1)
    r = np.stack([np.zeros(n), rng.standard_normal(n)])
    z = rng.standard_normal((2, n))
    u = 100.0
    z[0] *= 1e-12  # round-off left from offsets carried earlier
    z1 = z[1].copy()
    assert zero_where_unloaded(z, r, u)
    assert not z[0].any() and np.array_equal(z[1], z1)
    z[0] = 1e-8 * z[1]  # far above round-off on the field: an error to refine, not to erase
    assert not zero_where_unloaded(z, r, u)
    assert np.array_equal(z[0], 1e-8 * z[1])
    r[0, 7] = 1e-30
    z[0] = 1e-12
    assert not zero_where_unloaded(z, r, u)
    assert np.all(z[0] == 1e-12)


@pytest.mark.parametrize("n", [1, 7, 300])
def test_spd_inverse_is_the_inverse_and_refuses_an_indefinite_matrix(n):
    """spd_inverse() (LAPACK dpotrf + dpotri on one triangle, then mirrored) equals the inverse
    to round-off, exactly symmetric; a matrix with a negative eigenvalue is refused (False)."""
    rng = np.random.default_rng(n)
    A = rng.standard_normal((n, n))
    K = A @ A.T + n * np.eye(n)
    got = K.copy()
    assert spd_inverse(got)
    assert np.array_equal(got, got.T)
    assert np.abs(got @ K - np.eye(n)).max() <= 1e-13
    B = K - (np.linalg.eigvalsh(K).max() + 1.0) * np.outer(np.eye(n)[0], np.eye(n)[0])
    assert not spd_inverse(B.copy())


@pytest.mark.parametrize("n, k", [(1, 1), (7, 2), (300, 2), (301, 3)])
def test_symv_upper_reads_only_the_upper_triangle(n, k):
    """symv_upper(P, B, out) (BLAS dsymv) is B P for the symmetric P whose upper triangle it is given,
    whatever the strict lower triangle holds (the folds leave it stale)."""
    from frontpile.engine.store.blas import symv_upper

    rng = np.random.default_rng(n)
    A = rng.standard_normal((n, n))
    P = A + A.T
    B = rng.standard_normal((k, n))
    stale = P.copy()
    stale[np.tril_indices(n, -1)] = 1e6 * rng.standard_normal(n * (n - 1) // 2)
    out = np.full((k, n), np.nan)
    symv_upper(stale, B, out)
    np.testing.assert_allclose(out, B @ P, rtol=1e-13, atol=1e-12 * np.abs(B @ P).max())


def test_event_storm_refused_up_front():
    """k_on0 = 1e4 /s with kBT 1000x the default and V / 1000: every attachment is soon broken again
    (~1e6 events per nm); refused before any work, naming k_on0, instead of running for days."""
    import frontpile.simulate as sim

    p = make_params({"L": 200.0, "H": 50.0, "k_on0": 1e4, "kBT": 4140.0, "V": 0.05})
    assert sim.estimated_events(p, 150.0) > sim.MAX_EVENTS
    with pytest.raises(ParameterError, match=r"^parameter k_on0: .*events"):
        simulate(p, u_max=150.0)
    # the same rates at the default kBT hold their sites: allowed
    q = make_params({"L": 200.0, "H": 50.0, "k_on0": 1e4, "V": 0.05})
    assert sim.estimated_events(q, 150.0) < 1e-3 * sim.MAX_EVENTS
    # the paper's default is far inside the budget, and the estimate bounds its real event count
    d = make_params({})
    tr = simulate(d, seed=0)
    assert len(tr.ev_u) <= sim.estimated_events(d, 1.4 * d.L) < 1e-3 * sim.MAX_EVENTS


def test_event_budget_stops_a_running_trajectory(monkeypatch):
    """The runtime guard: a trajectory that records more than MAX_EVENTS events stops with a clear
    ModelStateError (checked when the event buffer fills, every 32768 events here)."""
    import frontpile.simulate as sim

    p = make_params({})
    u_max = 30 * p.L  # ~60000 events
    monkeypatch.setattr(sim, "MAX_EVENTS", 30000)
    monkeypatch.setattr(sim, "estimated_events", lambda p, u_max: 0.0)  # only the runtime guard acts
    with pytest.raises(ModelStateError, match=r"^event budget: .* events recorded by u = "):
        simulate(p, u_max=u_max)


def test_interpreted_kernel_takes_the_same_events_as_the_compiled_one():
    """NUMBA_DISABLE_JIT=1 runs the same loop as plain Python, with numpy / scipy standing in for the
    BLAS / LAPACK symbols the compiled code calls (fold, initial inverse): same events, same forces."""
    import json
    import os
    import subprocess
    import sys

    from frontpile.simulate import simulate

    over = {"L": 300.0, "H": 100.0, "k_on0": 3.0}
    code = ("import json; from frontpile import make_params; from frontpile.simulate import simulate; "
            f"t = simulate(make_params({over!r}), seed=2, u_max=150.0, n_updates=4); "
            "print(json.dumps({'kind': t.ev_kind.tolist(), 'spring': t.ev_spring.tolist(), "
            "'F': t.ev_F_after.tolist()}))")
    res = subprocess.run([sys.executable, "-c", code], env={**os.environ, "NUMBA_DISABLE_JIT": "1"},
                         capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr[-3000:]
    got = json.loads(res.stdout.strip().splitlines()[-1])
    want = simulate(make_params(over), seed=2, u_max=150.0, n_updates=4)
    assert len(want.ev_kind) > 20  # breaks and attachments, several folds of 4 terms
    assert got["kind"] == want.ev_kind.tolist() and got["spring"] == want.ev_spring.tolist()
    assert np.allclose(got["F"], want.ev_F_after, rtol=1e-9, atol=1e-9)


_ONE_SIGNATURE_SCRIPT = """
import importlib, json, pkgutil
import frontpile.engine as engine
from frontpile import make_params
from frontpile.simulate import Record, simulate

p = make_params({"L": 600, "k_on0": 3.0, "breaking": "bell"})
rec = Record(profiles_at=(0.5, 1.0))
for kw in ({}, {"store": "banded"}, {"engine": "stepped", "dt": 0.01}):
    simulate(p, seed=1, u_max=p.L, record=rec, refactor_every=300, **kw)
p = make_params({"L": 600})
simulate(p, seed=0, u_max=p.L, record=rec, refactor_every=300)
many = {}
for info in pkgutil.walk_packages(engine.__path__, "frontpile.engine."):  # the store's folder too
    mod = importlib.import_module(info.name)
    for name, obj in vars(mod).items():
        if getattr(obj, "__module__", None) == mod.__name__ and hasattr(obj, "signatures"):
            if len(obj.signatures) > 1:
                many[mod.__name__ + "." + name] = [str(s) for s in obj.signatures]
print(json.dumps(many))
"""


def test_every_compiled_function_has_one_signature():
    """A literal or omitted argument makes numba compile a function again (frontpile.engine's
    docstring): run the exact engine (dense and banded, threshold and Bell) and the stepped one in a
    fresh process and ask every compiled function of the engine how many signatures it holds."""
    import json
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-c", _ONE_SIGNATURE_SCRIPT], capture_output=True, text=True, check=True)
    assert json.loads(out.stdout.strip().splitlines()[-1]) == {}


_OPT_SCRIPT = """
import json
from numba.core import config
from frontpile.engine import jit
from frontpile.engine.exact import run_exact  # noqa: F401  (a compiled module, imported as simulate does)
print(json.dumps([int(config.OPT), jit.OPT_LEVEL]))
"""


@pytest.mark.parametrize("env, level", [(None, 2), ("3", 3), ("1", 1)])
def test_the_engine_compiles_at_its_optimisation_level_unless_numba_opt_is_set(env, level):
    """frontpile.engine.jit sets numba's level once for every compiled module; NUMBA_OPT wins."""
    import json
    import os
    import subprocess
    import sys

    environ = {k: v for k, v in os.environ.items() if k != "NUMBA_OPT"}
    if env is not None:
        environ["NUMBA_OPT"] = env
    out = subprocess.run([sys.executable, "-c", _OPT_SCRIPT], capture_output=True, text=True, check=True, env=environ)
    assert json.loads(out.stdout.strip().splitlines()[-1]) == [level, 2]


def test_every_compiled_module_takes_njit_from_engine_jit():
    """The optimisation level is set in frontpile.engine.jit, so a module that decorates with numba's
    own njit (imported before jit ever is) could compile at another level: only jit.py imports it."""
    import re
    from pathlib import Path

    src = Path(__file__).resolve().parents[1] / "src" / "frontpile"
    direct = re.compile(r"^\s*from numba import .*\bnjit\b|\bnumba\.njit\b|^\s*from numba import .*\bjit\b", re.M)
    bad = [str(p.relative_to(src)) for p in sorted(src.rglob("*.py"))
           if p.name != "jit.py" and direct.search(p.read_text(encoding="utf-8"))]
    assert bad == [], f"these modules take njit from numba, not frontpile.engine.jit: {bad}"
