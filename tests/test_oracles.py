"""The engines against the independent references of ``oracles.py``, and each reference's negative
control: the comparison it makes reports a mismatch on a deliberately wrong variant.

1. Threshold breaking without re-attachment: the engine's whole event log (which spring breaks, in
   which order inside each avalanche, the u of each threshold crossing, F before and after, the
   largest force left) against a pure-Python run that re-solves the strip after every break.
2. The attachment energies dU (spring, relaxed, total): from their definitions (two equilibria)
   against the closed forms of docs/model.md, and the engine's quadratic forms, read from its
   inverse store in the middle of a run (stored Sherman-Morrison terms, neighbours detached, so the
   x-y cross terms are far from zero), against both.
3. The full strip assembled here, F against the engine's.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import oracles as O
import pytest

from frontpile import make_params
from frontpile.engine import layout as L
from frontpile.operators.condensed import build_operator
from frontpile.simulate import simulate

# deterministic cases, thin (H = 10 d) and thick (H = 100 d), a patch-coupled one and one with defects
THRESHOLD_CASES = {
    "thin": {"L": 300, "H": 100, "k_on0": 0},
    "thick": {"L": 300, "H": 1000, "k_on0": 0},
    "patch": {"L": 200, "H": 100, "k_on0": 0, "coupling": "patch"},
    "defects": {"L": 200, "H": 50, "k_on0": 0, "defects": "5,6,12"},
}


def index_order(forces, over):
    """A wrong avalanche rule: the lowest-numbered spring at or above f_b first (not the most loaded)."""
    return int(np.flatnonzero(over)[0])


def least_loaded(forces, over):
    """A wrong avalanche rule: the least loaded spring at or above f_b first."""
    return int(np.flatnonzero(over)[np.argmin(forces[over])])


@pytest.fixture(scope="module", params=list(THRESHOLD_CASES))
def threshold_case(request):
    p = make_params(THRESHOLD_CASES[request.param])
    op = build_operator(p)
    u_max = 1.4 * p.L
    return request.param, p, op, simulate(p, operator=op, u_max=u_max), O.threshold_run(op, p, u_max)


# ----------------------------------------------------------------------------- 1. avalanches and crossings
def test_threshold_run_matches_the_reference(threshold_case):
    name, p, op, tr, ref = threshold_case
    # the premise: every spring breaks, in avalanches of several breaks, and every decision the
    # reference took (which spring crosses first, which is most loaded, whether one is at f_b) is
    # decided by far more than the comparison's tolerance
    assert len(ref.u) == p.n_springs - len(p.missing_springs())
    sizes = np.diff(np.flatnonzero(np.r_[ref.first, True]))
    assert sizes.max() >= 5, sizes
    assert ref.margin > 1e-5, ref.margin
    bad = O.compare_threshold_logs(tr, ref, p.f_b)
    assert not bad, (name, bad)


@pytest.mark.parametrize("rule", [index_order, least_loaded])
def test_avalanche_order_matters_in_these_cases(threshold_case, rule):
    """Negative control: a run breaking the springs at or above f_b in another order than most loaded
    first gives a log that the comparison rejects (so the cases hold avalanches where two or more
    springs are at or above f_b at once, and the order is checked)."""
    name, p, op, tr, ref = threshold_case
    wrong = O.threshold_run(op, p, 1.4 * p.L, pick=rule)
    bad = O.compare_threshold_logs(wrong.as_events(), ref, p.f_b)
    assert bad, (name, rule.__name__)
    assert any("spring" in b for b in bad), bad


def test_threshold_comparison_sees_each_wrong_log():
    """Negative controls of compare_threshold_logs on hand-made variants of the engine's own log:
    two breaks of one avalanche swapped, a crossing 1e-7 late, an avalanche split over two u, a force
    off by 1e-7, an event missing, an attachment in a run without re-attachment."""
    p = make_params(THRESHOLD_CASES["thin"])
    op = build_operator(p)
    tr = simulate(p, operator=op, u_max=1.4 * p.L)
    ref = O.threshold_run(op, p, 1.4 * p.L)
    assert not O.compare_threshold_logs(tr, ref, p.f_b)
    av = int(np.flatnonzero(~ref.first)[0])  # the second break of the first avalanche
    crossing = int(np.flatnonzero(ref.first)[1])

    def variant(edit):
        log = O.EventLog.of(tr)
        edit(log)
        return O.compare_threshold_logs(log, ref, p.f_b)

    def swap(log):
        for a in ("ev_spring", "ev_site"):
            getattr(log, a)[[av - 1, av]] = getattr(log, a)[[av, av - 1]]

    def late(log):
        log.ev_u[crossing:] *= 1 + 1e-7

    def split(log):
        log.ev_u[av:] += 1e-6

    def force(log):
        log.ev_F_after[av] *= 1 + 1e-7

    def fmax(log):
        log.ev_f_max[crossing] *= 1 + 1e-7

    def missing(log):
        for f in dataclasses.fields(log):
            setattr(log, f.name, np.delete(getattr(log, f.name), av))

    def attach(log):
        log.ev_kind[av] = L.EV_ATTACH

    for edit in (swap, late, split, force, fmax, missing, attach):
        assert variant(edit), edit.__name__


def test_crossing_is_where_the_spring_reaches_f_b():
    """The reference's crossing, checked from outside: at u' the chosen spring carries f_b (re-solved
    at u'), every other one less; slightly before u' none is at f_b."""
    p = make_params(THRESHOLD_CASES["thin"])
    op = build_operator(p)
    att = np.ones(p.n_springs, bool)
    att[[3, 17]] = False
    site = np.arange(p.n_springs)
    st = O.Interface(op, p.k, p.d, att, site)
    u_c, i, gap = O.crossing(st, 0.0, p.f_b / p.k)
    f = st.forces(u_c)
    assert f[i] == pytest.approx(p.f_b, rel=1e-12)
    assert np.all(np.delete(f, i) < p.f_b) and gap > 1e-6
    assert st.forces(u_c * (1 - 1e-9)).max() < p.f_b


# ----------------------------------------------------------------------------- 2. attachment energies
ENERGY = {"L": 200, "H": 50, "k_on0": 3.0}
DETACH = (3, 4, 9, 0)  # breaks applied through the engine: neighbours 3, 4 and the free end 0


def _engine_midrun(mode, store="dense"):
    """An exact-engine state of ``ENERGY`` (dU = mode) after the breaks of DETACH at u = 5 nm, applied by
    the engine's own apply_event: the store (dense inverse, or band factor of the whole strip) then
    holds Sherman-Morrison terms.  Returns the condensed operator (the references' input) beside it."""
    from frontpile.engine import prepare
    from frontpile.engine.events import apply_event
    from frontpile.operators.band import build_band_operator

    p = make_params({**ENERGY, "dU": mode})
    op = build_operator(p)
    bo = build_band_operator(p) if store == "banded" else op
    st = prepare(p, bo, u_max=100.0, prominence=1.0, n_updates=48, check_every=10**6, refactor_every=10**6)
    opr, sp, inv, aff, cst, flg, stv, sti, rec, pool = st.args()
    u = 5.0
    for i in DETACH:
        assert apply_event(np.int64(L.EV_BREAK), np.int64(i), np.int64(0), u, opr, sp, inv, aff, cst, flg, stv, sti,
                           st.evf, st.evi)
    assert sti[L.I_NEV] == len(DETACH) and sti[L.I_M] >= 2 * len(DETACH) and sti[L.I_NREF] == 0
    return p, op, st, u


def _engine_Q(st, i, mode):
    from frontpile.engine.state_of_u import energy_matrix

    q00, q01, q11 = energy_matrix(np.int64(i), np.int64(L.DU_MODES[mode]), st.cst[L.C_K], st.flg[L.F_STORE],
                                  st.opr[3], st.opr[4], st.base, st.Xs, st.gam, st.sti[L.I_M])
    return np.array([[q00, q01], [q01, q11]])


def test_energy_definitions_equal_the_closed_forms():
    """The closed forms of docs/model.md follow from the definitions: two equilibria (before and after
    the attachment) give the same dU as 1/2 g^T Q g with Q from the compliance of the spring's point,
    for several springs and sites, gaps with both components."""
    p = make_params(ENERGY)
    op = build_operator(p)
    att = np.ones(p.n_springs, bool)
    att[list(DETACH)] = False
    site = np.arange(p.n_springs)
    st = O.Interface(op, p.k, p.d, att, site)
    u = 5.0
    seen_cross = 0.0
    for i in DETACH:
        G = st.compliance(i)
        Q = O.energy_forms(G, p.k)
        seen_cross = max(seen_cross, abs(Q["relaxed"][0, 1]) / p.k, abs(Q["total"][0, 1]) / p.k)
        x = st.point(u)[i]
        for j in (int(np.floor(x[0] / p.d)), int(np.ceil(x[0] / p.d)) + 1):
            dU, g = O.attachment_energies(op, p, att, site, i, j, u, st.C)
            assert abs(g[1]) > 1e-3 and abs(g[0]) > 1.0, g
            forms = {m: 0.5 * g @ Qm @ g for m, Qm in Q.items()}
            assert not O.compare_energies(forms, dU, rtol=1e-9), O.compare_energies(forms, dU, rtol=1e-9)
            assert dU["relaxed"] < dU["total"] < dU["spring"]
    assert seen_cross > 1e-3  # the states have cross terms (q01 != 0) that matter


@pytest.mark.parametrize("store", ["dense", "banded"])
@pytest.mark.parametrize("mode", ["spring", "relaxed", "total"])
def test_engine_energy_forms_match_the_definitions(mode, store):
    """The engine's Q (energy_matrix on its updated store, and as the exact engine's attachment pool
    records it) against the reference's Q for the replayed state, and the engine's dU = 1/2 g^T Q g
    against the two-equilibria dU, for every detached spring and two sites each.  The banded store
    solves the whole strip; the references condense it (the interface block of the strip's inverse is
    the inverse of the condensed system)."""
    from frontpile.engine.exact import attachment_pool

    p, op, st, u = _engine_midrun(mode, store)
    att, site = st.spr.att.copy(), st.spr.site.copy()
    ref = O.Interface(op, p.k, p.d, att, site)
    opr, sp, inv, aff, cst, flg, stv, sti, rec, (pool_f, pool_i) = st.args()
    from frontpile.engine.state_of_u import affine

    affine(st.z, opr[3], opr[4], opr[5], st.wa, st.wb)
    n, _ = attachment_pool(u, u + 1.0, opr, sp, inv, aff, cst, flg, sti, pool_f, pool_i)
    pooled = {int(pool_i[r, L.PI_SPRING]): pool_f[r, [L.PF_Q00, L.PF_Q01, L.PF_Q11]] for r in range(n)}
    assert sorted(pooled) == sorted(DETACH)
    cross = 0.0
    for i in DETACH:
        Qe = _engine_Q(st, i, mode)
        Qr = O.energy_forms(ref.compliance(i), p.k)[mode]
        assert not O.compare_energies({mode: Qe}, {mode: Qr}), O.compare_energies({mode: Qe}, {mode: Qr})
        assert np.array_equal(pooled[i], [Qe[0, 0], Qe[0, 1], Qe[1, 1]])
        cross = max(cross, abs(Qr[0, 1]) / p.k)
        x = ref.point(u)[i]
        for j in (int(np.floor(x[0] / p.d)), int(np.ceil(x[0] / p.d)) + 1):
            dU, g = O.attachment_energies(op, p, att, site, i, j, u, ref.C)
            assert not O.compare_energies({mode: 0.5 * g @ Qe @ g}, {mode: dU[mode]})
    if mode != "spring":
        assert cross > 1e-3, cross


@pytest.mark.parametrize("mode", ["relaxed", "total"])
def test_energy_comparison_sees_a_dropped_cross_term(mode):
    """Negative controls: the engine's Q with its cross term dropped (q01 = 0), and Q from a
    compliance whose x-y coupling was dropped (g01 = 0), are both rejected by the comparison with the
    two-equilibria dU, for a spring and site where the gap has both components."""
    p, op, st, u = _engine_midrun(mode)
    att, site = st.spr.att.copy(), st.spr.site.copy()
    ref = O.Interface(op, p.k, p.d, att, site)
    rejected = 0
    for i in DETACH:
        Qe = _engine_Q(st, i, mode)
        no_q01 = Qe * np.array([[1, 0], [0, 1]])
        G = ref.compliance(i)
        Qd = O.energy_forms(np.diag(np.diag(G)), p.k)[mode]
        x = ref.point(u)[i]
        j = int(np.ceil(x[0] / p.d)) + 1
        dU, g = O.attachment_energies(op, p, att, site, i, j, u, ref.C)
        assert not O.compare_energies({mode: 0.5 * g @ Qe @ g}, {mode: dU[mode]})
        wrong = [O.compare_energies({mode: 0.5 * g @ Qw @ g}, {mode: dU[mode]}) for Qw in (no_q01, Qd)]
        rejected += all(wrong)
        assert all(O.compare_energies({mode: Qw}, {mode: Qe}) for Qw in (no_q01, Qd)), i
    assert rejected >= 3, rejected


# ----------------------------------------------------------------------------- 3. the full strip
STRIP_CASES = {
    "Q4": {"L": 200, "H": 50, "k_on0": 3.0},
    "Q9 strain nu 0.45": {"L": 100, "H": 30, "element": "Q9", "plane": "strain", "nu": 0.45, "k_on0": 3.0},
    "roller": {"L": 200, "H": 50, "grip": "roller", "k_on0": 1e4},
    "refine 2, graded": {"L": 100, "H": 100, "refine": 2, "grading": 1.5, "k_on0": 3.0},
}


def strip_errors(p, tr, strip, events):
    """Relative |F_engine - F_strip| / max(|F_strip|, f_b) after the given events (replayed sets)."""
    import stability_reference as sr

    att, site, occupied = sr.initial_sites(p)
    out = []
    want = set(int(e) for e in events)
    for e in range(max(want) + 1):
        sr.apply_logged_event(tr, e, att, site, occupied)
        if e in want:
            F, _ = strip.F(att, site, tr.ev_u[e])
            out.append(abs(F - tr.ev_F_after[e]) / max(abs(F), p.f_b))
    return np.array(out)


@pytest.mark.parametrize("name", list(STRIP_CASES))
def test_engine_F_matches_the_full_strip(name):
    p = make_params(STRIP_CASES[name])
    tr = simulate(p, seed=2, u_max=300.0)
    assert np.sum(tr.ev_kind == L.EV_ATTACH) >= 3
    events = np.linspace(0, len(tr.ev_u) - 1, 6).astype(int)
    err = strip_errors(p, tr, O.Strip(p), events)
    assert err.max() <= 1e-9, (name, err)


def test_strip_comparison_sees_a_wrong_body():
    """Negative control: the engine run on the operator of a body 1 % stiffer (E) than p's, and on one
    with the other Poisson's ratio, disagrees with the strip of p by far more than the tolerance."""
    p = make_params(STRIP_CASES["Q4"])
    strip = O.Strip(p)
    for wrong in ({"E": p.E * 1.01}, {"nu": 0.25}):
        op = build_operator(make_params({**STRIP_CASES["Q4"], **wrong}))
        tr = simulate(p, seed=2, u_max=300.0, operator=op)
        err = strip_errors(p, tr, strip, np.linspace(0, len(tr.ev_u) - 1, 6).astype(int))
        assert err.max() > 1e-6, (wrong, err)
