"""Every kernel of ``engine/kinetics.py`` and ``engine/events.py`` called directly on small hand-built
inputs, against closed forms or the independent references of ``oracles.py``.

These run in seconds with or without ``NUMBA_DISABLE_JIT=1``, so they are also the tests the
mutation score of the two compiled modules is measured with (benchmarks/mutation.py; the
trajectory-level tests are far too slow without the compiler).

1. The scalar laws (attachment rate, step probability, threshold root, Bell's rate and horizon) and
   the dispatchers of each breaking law, against their formulas.
2. ``attach_rates``: first on hand-built arrays where every energy is exact (the cut-off, the gate,
   the scan range, occupied sites, the lattice ends); then one detached spring's candidates in a
   state with neighbours detached (so the relaxed and total energies have x-y cross terms), against
   a brute force over every site with the energy 1/2 g^T Q g of the reference's compliance
   (``oracles.energy_forms``).
3. ``pending_avalanche``: the most loaded spring at or above the threshold, from the extensions
   worked out here.
4. ``detach`` and ``apply_event``: the bookkeeping of a break and of an attachment, the avalanche a
   break starts (its order, F before and after every event and the largest force left, against a
   fresh solve of the reference after each break), Bell breaking without avalanche, the roller grip
   refusing to drop its last spring; dense and banded stores.
"""

from __future__ import annotations

import math

import numpy as np
import oracles as O
import pytest

from frontpile import make_params
from frontpile.engine import kinetics as kn
from frontpile.engine import layout as L
from frontpile.engine import prepare
from frontpile.engine.events import apply_event, detach
from frontpile.operators.cache import band_operator
from frontpile.operators.condensed import build_operator

CASE = {"L": 200, "H": 50, "k_on0": 3.0}
THR, BELL = kn.LAWS["threshold"], kn.LAWS["bell"]


# ----------------------------------------------------------------------------- 1. scalar laws
@pytest.mark.parametrize("kon, dU, kBT", [(3.0, 4.14, 4.14), (0.7, 1.3, 2.5), (5.0, 0.0, 4.14), (2.0, 9.0, 0.5)])
def test_attach_rate_is_kon_times_the_kramers_factor(kon, dU, kBT):
    assert kn.attach_rate(kon, dU, kBT) == pytest.approx(kon * math.exp(-dU / kBT), rel=1e-14)


@pytest.mark.parametrize("rate, dt", [(2.0, 0.1), (0.3, 3.0), (5.0, 1e-4), (0.0, 1.0)])
def test_step_probability_is_one_minus_the_survival(rate, dt):
    assert kn.step_probability(rate, dt) == pytest.approx(-math.expm1(-rate * dt), rel=1e-9, abs=1e-300)


def _smallest_root(ec, eb, rho):
    """Smallest s >= 0 with |ec + eb s| = rho, by numpy's polynomial roots (0 if already there)."""
    ec, eb = np.asarray(ec, float), np.asarray(eb, float)
    if ec @ ec >= rho * rho:
        return 0.0
    r = np.roots([eb @ eb, 2 * ec @ eb, ec @ ec - rho * rho])
    return float(min(x.real for x in r if abs(x.imag) < 1e-12 and x.real >= 0))


# (ec, eb, rho): growing along x, against the motion (the root beyond the turn), skew, y alone
ROOT_CASES = [((3.0, 0.0), (1.0, 0.0), 5.0), ((-2.0, 0.5), (0.7, 0.2), 4.0), ((1.0, -2.0), (-0.4, 1.1), 3.0),
              ((0.0, 0.5), (0.0, 2.0), 1.5), ((2.5, 1.5), (0.3, -0.9), 3.5)]


@pytest.mark.parametrize("ec, eb, rho", ROOT_CASES)
def test_threshold_root_is_where_the_extension_reaches_rho(ec, eb, rho):
    a = eb[0] ** 2 + eb[1] ** 2
    s = kn.threshold_root(ec[0], ec[1], eb[0], eb[1], a, rho)
    assert s == pytest.approx(_smallest_root(ec, eb, rho), rel=1e-12)
    e = np.add(ec, np.multiply(eb, s))
    assert math.hypot(*e) == pytest.approx(rho, rel=1e-12)
    assert kn.break_root(THR, ec[0], ec[1], eb[0], eb[1], a, rho) == s
    assert kn.break_root(BELL, ec[0], ec[1], eb[0], eb[1], a, rho) == math.inf


def test_threshold_root_is_zero_at_and_beyond_rho_and_inf_without_motion():
    assert kn.threshold_root(5.0, 0.0, 1.0, 0.0, 1.0, 5.0) == 0.0  # at rho
    assert kn.threshold_root(4.0, 4.0, 1.0, 0.0, 1.0, 5.0) == 0.0  # beyond
    assert kn.break_root(THR, 1.0, 0.0, 0.0, 0.0, 0.0, 5.0) == math.inf  # |eb| = 0: never reaches rho


@pytest.mark.parametrize("koff, f, fb", [(1.0, 7.0, 10.0), (0.2, -3.0, 4.0), (3.0, 25.0, 10.0)])
def test_bell_rate_and_dispatch(koff, f, fb):
    want = koff * math.exp(f / fb)
    assert kn.bell_rate(koff, f, fb) == pytest.approx(want, rel=1e-14)
    assert kn.break_rate(BELL, koff, f, fb) == pytest.approx(want, rel=1e-14)
    assert kn.break_rate(THR, koff, f, fb) == 0.0


@pytest.mark.parametrize("rho, emax", [(5.0, 4.0), (33.3, 0.81), (2.0, 7.0)])
def test_bell_horizon_bounds_the_change_of_extension_by_half_rho(rho, emax):
    h = kn.bell_horizon(rho, emax)
    assert h == pytest.approx(0.5 * rho / math.sqrt(emax), rel=1e-14)
    assert math.sqrt(emax) * h == pytest.approx(rho / 2, rel=1e-14)  # fastest extension, whole window
    assert kn.rate_horizon(BELL, rho, emax) == h and kn.rate_horizon(THR, rho, emax) == math.inf


def test_law_dispatchers():
    assert kn.at_threshold(THR) is True and kn.at_threshold(BELL) is False
    assert kn.attach_gate2(THR, 12.5) == 12.5 and kn.attach_gate2(BELL, 12.5) == math.inf
    assert kn.has_break_rate(BELL, 0.5) and not kn.has_break_rate(BELL, 0.0) and not kn.has_break_rate(THR, 0.5)
    assert not kn.has_break_rate(BELL, -1.0)


# ----------------------------------------------------------------------------- states
def _state(over=None, store="dense", detached=(), u=0.0, refactor_every=10**6, check_every=10**6):
    """An engine state of CASE (+ over) set up by the seam (:func:`frontpile.engine.prepare`), springs
    ``detached`` broken at u by apply_event; and the dense operator (the reference's input)."""
    p = make_params({**CASE, **(over or {})})
    op = build_operator(p)
    bop = band_operator(p) if store == "banded" else op
    st = prepare(p, bop, u_max=100.0, prominence=1.0, n_updates=48, check_every=check_every,
                 refactor_every=refactor_every)
    assert st.store == store and st.flg[L.F_STORE] == (L.STORE_BANDED if store == "banded" else L.STORE_DENSE)
    for i in detached:
        assert _apply(st, L.EV_BREAK, i, 0, u)
    return p, op, st


def _apply(st, kind, i, j, u):
    opr, sp, inv, aff, cst, flg, stv, sti, rec, pool = st.args()
    return apply_event(np.int64(kind), np.int64(i), np.int64(j), float(u), opr, sp, inv, aff, cst, flg, stv, sti,
                       st.evf, st.evi)


def _events(st, start=0):
    n = int(st.sti[L.I_NEV])
    return st.evf[start:n], st.evi[start:n]


# ----------------------------------------------------------------------------- 2a. attach_rates by hand
# (before the real states: a scan range gone wrong fails an assertion here instead of scanning forever)
def _by_hand(x, y, k, Ecut, occ, off, js_len=64, gate=math.inf, kon=3.0, kBT=4.14, d=1.0, u=2.0):
    """attach_rates of spring 1 (spring energy, Q = k I) at gap (x - j d, y) to site j, every array
    built here: X, wa, wb put the spring at (x, y) at u."""
    X = np.array([0.0, x - 0.25 * u])
    wa = np.array([[0.0, 0.0], [0.0, y]])
    wb = np.array([[0.0, 0.0], [0.25, 0.0]])
    js, rs = np.zeros(js_len, np.int64), np.zeros(js_len)
    # the spring energy reads no compliance: empty coupling and store arrays of the compiled types
    n = kn.attach_rates(1, u, L.DU_MODES["spring"], k, kBT, kon, Ecut, d, off, X, wa, wb, occ,
                        -np.ones((2, 2, 1), np.int64), np.zeros((2, 2, 1)), L.STORE_DENSE, np.zeros((1, 1)),
                        np.zeros((1, 1)), np.zeros(1), 0, js, rs, gate)
    return n, js[: max(n, 0)].tolist(), rs[: max(n, 0)].tolist()


def test_attach_rates_by_hand_keeps_the_cutoff_and_drops_the_gate_boundary():
    """Spring energy dU = k/2 |g|^2 at gap g = (11 - j, 1), k = 2: dU = (11 - j)^2 + 1, exact in
    floating point.  E_cut = 5 keeps j = 9..13 (dU = 5 at both ends: at the cut-off is kept); a gate
    on |g|^2 drops the sites at and beyond it; rates k_on0 e^(-dU / kBT)."""
    occ = np.full(40, L.FREE, np.int64)
    off = 10
    n, js, rs = _by_hand(11.0, 1.0, 2.0, 5.0, occ, off)
    assert js == [9, 10, 11, 12, 13]
    for j, r in zip(js, rs):
        assert r == pytest.approx(3.0 * math.exp(-((11 - j) ** 2 + 1) / 4.14), rel=1e-14)
    assert _by_hand(11.0, 1.0, 2.0, 5.0, occ, off, gate=5.0)[1] == [10, 11, 12]  # |g|^2 = 5 is at the gate
    assert _by_hand(11.0, 1.0, 2.0, 5.0, occ, off, gate=2.0)[1] == [11]
    assert _by_hand(11.0, 1.0, 2.0, 5.0 - 1e-12, occ, off)[1] == [10, 11, 12]  # just below: the ends go
    # the scan covers exactly the sites that can be within the cut-off: a buffer of exactly that many
    # is enough, one fewer is not
    assert _by_hand(11.0, 1.0, 2.0, 5.0, occ, off, js_len=5)[0] == 5
    assert _by_hand(11.0, 1.0, 2.0, 5.0, occ, off, js_len=4)[0] == -1
    # off the lattice (y = 0, a wide cut-off): candidates up to |gx| = 6, the buffer exactly their count
    n, js, _ = _by_hand(11.5, 0.0, 2.0, 36.0, occ, off, js_len=12)
    assert n == 12 and js == list(range(6, 18))
    # a soft spring (k = 1/2 < 1): dU = |g|^2 / 4 <= 4.5 reaches |gx| = sqrt(18), sites 8..15
    n, js, rs = _by_hand(11.5, 0.0, 0.5, 4.5, occ, off, js_len=8)
    assert n == 8 and js == list(range(8, 16))
    assert rs[0] == pytest.approx(3.0 * math.exp(-0.25 * 3.5**2 / 4.14), rel=1e-14)


def test_attach_rates_by_hand_skips_occupied_sites_and_the_lattice_ends():
    """Sites occupied by springs 0 and 3 are no candidates; a lattice covering exactly j = 9..13
    (site 9 its first entry, 13 its last) keeps both ends and reads nothing beyond."""
    off = -9
    occ = np.full(5, L.FREE, np.int64)
    assert _by_hand(11.0, 1.0, 2.0, 5.0, occ, off)[1] == [9, 10, 11, 12, 13]
    occ[12 + off], occ[10 + off] = 0, 3
    assert _by_hand(11.0, 1.0, 2.0, 5.0, occ, off)[1] == [9, 11, 13]
    # a wider cut-off reaches past both ends: still only the lattice's sites
    assert _by_hand(11.0, 1.0, 2.0, 50.0, occ, off)[1] == [9, 11, 13]
    # a lattice covering j = 7..11: the sites in reach beyond either end are no candidates
    occ2 = np.full(5, L.FREE, np.int64)
    assert _by_hand(11.0, 1.0, 2.0, 50.0, occ2, -7)[1] == [7, 8, 9, 10, 11]


# ----------------------------------------------------------------------------- 2b. attach_rates in a real state
DETACH = (3, 4, 9, 0)


@pytest.mark.parametrize("mode", ["spring", "relaxed", "total"])
@pytest.mark.parametrize("gate", [math.inf, 150.0])
def test_attach_rates_are_every_open_site_within_the_cutoff(mode, gate):
    """Each detached spring's candidates against a brute force over every site: open, gap^2 below the
    gate, dU = 1/2 g^T Q g (Q from the reference's compliance) at most E_cut; rate k_on0 e^(-dU/kBT)."""
    p, op, st = _state({"dU": mode}, detached=DETACH, u=5.0)
    u = 7.5
    sp = st.spr
    ref = O.Interface(op, p.k, p.d, sp.att, sp.site)
    kBT, kon, Ecut = 4.14, 3.0, 60.0
    off = sp.off
    js = np.zeros(64, np.int64)
    rs = np.zeros(64)
    opr = st.opr
    seen_cross, seen_out = 0.0, 0
    for i in DETACH:
        n = kn.attach_rates(i, u, L.DU_MODES[mode], p.k, kBT, kon, Ecut, p.d, off, opr[6], st.wa, st.wb, sp.occ,
                            opr[3], opr[4], st.flg[L.F_STORE], st.base, st.Xs, st.gam, st.sti[L.I_M], js, rs, gate)
        assert n >= 1
        got = dict(zip(js[:n].tolist(), rs[:n].tolist()))
        Q = O.energy_forms(ref.compliance(i), p.k)[mode]
        seen_cross = max(seen_cross, abs(Q[0, 1]) / p.k)
        x = ref.point(u)[i]
        want = {}
        for j in range(-off, sp.occ.shape[0] - off):
            g = x - np.array([j * p.d, 0.0])
            dU = 0.5 * g @ Q @ g
            if sp.occ[j + off] >= 0 or g @ g >= gate or dU > Ecut:
                seen_out += int(abs(g[0]) < 3 * p.d)
                continue
            want[j] = kon * math.exp(-dU / kBT)
        assert sorted(got) == sorted(want), (i, sorted(got), sorted(want))
        for j, r in want.items():
            assert got[j] == pytest.approx(r, rel=1e-9), (i, j)
        assert len(set(js[:n].tolist())) == n  # each site once
    assert seen_out > 0  # the cut-off, the gate or an occupied site excluded a near site
    if mode != "spring":
        assert seen_cross > 1e-3


def test_attach_rates_asks_for_room_and_skips_the_lattice_ends():
    p, op, st = _state(detached=(0, 1, 2), u=1.0)
    sp, opr = st.spr, st.opr
    args = (1.0, 0, p.k, 4.14, 3.0, 200.0, p.d, sp.off, opr[6], st.wa, st.wb, sp.occ, opr[3], opr[4],
            st.flg[L.F_STORE], st.base, st.Xs, st.gam, st.sti[L.I_M])
    js, rs = np.zeros(64, np.int64), np.zeros(64)
    n = kn.attach_rates(1, *args, js, rs)
    assert n >= 2
    assert kn.attach_rates(1, *args, np.zeros(n - 1, np.int64), np.zeros(n - 1)) == -1
    assert kn.attach_rates(1, *args, np.zeros(n, np.int64), np.zeros(n)) == n
    # a lattice of fewer sites: the sites beyond its ends are no candidates (and nothing is read there)
    occ = sp.occ[: sp.off + 2].copy()
    m = kn.attach_rates(1, *args[:11], occ, *args[12:], js, rs)
    assert 1 <= m < n and set(js[:m].tolist()) == {j for j in js[:n].tolist() if 0 <= j + sp.off < occ.shape[0]}


# ----------------------------------------------------------------------------- 3. pending_avalanche
def _ext2(att, site, X, wa, wb, d, u):
    ex = X + wa[:, 0] + wb[:, 0] * u - site * d
    ey = wa[:, 1] + wb[:, 1] * u
    return np.where(att, ex * ex + ey * ey, -1.0)


def test_pending_avalanche_is_the_most_loaded_at_or_above_the_threshold():
    rng = np.random.default_rng(3)
    N, d = 9, 10.0
    X = np.arange(N) * d
    site = np.arange(N).astype(np.int64)
    wa = rng.uniform(-3, 3, (N, 2))
    wb = rng.uniform(-0.5, 0.5, (N, 2))
    att = np.ones(N, bool)
    att[[2, 6]] = False
    u = 4.0
    e2 = _ext2(att, site, X, wa, wb, d, u)
    order = np.argsort(e2)[::-1]
    top, second = int(order[0]), int(order[1])
    assert e2[top] > e2[second] > 0
    # a detached spring's (would-be) extension is ignored, however large
    wa2 = wa.copy()
    wa2[2, 0] = 1e3
    assert kn.pending_avalanche(att, site, X, wa2, wb, d, u, e2[second]) == top
    assert kn.pending_avalanche(att, site, X, wa, wb, d, u, e2[top]) == top  # at the threshold counts
    assert kn.pending_avalanche(att, site, X, wa, wb, d, u, e2[top] * (1 + 1e-12)) == -1
    assert kn.pending_avalanche(att, site, X, wa, wb, d, u, 0.5 * (e2[top] + e2[second])) == top
    assert kn.pending_avalanche(np.zeros(N, bool), site, X, wa, wb, d, u, 0.0) == -1


# ----------------------------------------------------------------------------- 4. detach, apply_event
def _spr(N=5, off=3):
    att = np.array([True, True, True, False, True])
    site = np.array([0, 1, 4, L.DETACHED, 2], np.int64)
    occ = np.full(12, L.FREE, np.int64)
    occ[site[att] + off] = np.flatnonzero(att)
    orig = np.array([True, True, False, True, True])
    broken = np.array([False, True, False, True, False])
    return (np.ones(N, bool), att, site, occ, orig, broken)


def test_detach_frees_the_site_and_counts_each_original_bond_once():
    spr = _spr()
    exists, att, site, occ, orig, broken = spr
    stv, sti = np.full(L.N_STV, np.nan), np.zeros(L.N_STI, np.int64)
    sti[L.I_NORIG], sti[L.I_NBROKEN] = 4, 2  # springs 1 and 3 have broken before
    assert detach(0, 1.5, spr, 10.0, 3, stv, sti) == 0  # original, first break
    assert not att[0] and site[0] == L.DETACHED and occ[3] == L.FREE and broken[0]
    assert sti[L.I_NBROKEN] == 3 and np.isnan(stv[L.S_UP4])
    assert detach(1, 2.5, spr, 10.0, 3, stv, sti) == 1  # broken before: not counted again
    assert sti[L.I_NBROKEN] == 3 and np.isnan(stv[L.S_UP4]) and occ[4] == L.FREE
    assert detach(2, 3.0, spr, 10.0, 3, stv, sti) == 4  # not original: not counted
    assert sti[L.I_NBROKEN] == 3 and not broken[2] and occ[7] == L.FREE
    assert detach(4, 4.25, spr, 10.0, 3, stv, sti) == 2  # the last original bond: Phase 4 starts
    assert sti[L.I_NBROKEN] == 4 and stv[L.S_UP4] == 4.25
    assert (occ == L.FREE).all() and not att.any() and (site == L.DETACHED).all()


def _reference_avalanche(op, p, att, site, u, first):
    """Break ``first`` at u, then, re-solved after each break, the most loaded at or above f_b:
    rows (spring, site, F before, F after, largest force after)."""
    att, site = att.copy(), site.copy()
    st = O.Interface(op, p.k, p.d, att, site)
    rows, i = [], first
    while True:
        Fb, j = st.F(u), int(site[i])
        att[i], site[i] = False, -1
        st = O.Interface(op, p.k, p.d, att, site)
        f = st.forces(u)
        rows.append((i, j, Fb, st.F(u), float(f.max())))
        over = att & (f >= p.f_b)
        assert not np.any(att & (np.abs(f / p.f_b - 1) < 1e-6))  # no near-tie: the case decides
        if not over.any():
            return rows
        i = O.most_loaded_first(f, over)


@pytest.mark.parametrize("store", ["dense", "banded"])
def test_a_break_starts_the_avalanche_most_loaded_first(store):
    """All springs attached at a u past the first crossing: the break of the most loaded one starts an
    avalanche; the engine's events (spring, site, F before and after, largest force left, the reaction
    balancing F, springs attached) against the reference, and the state it leaves."""
    p, op, st = _state(store=store)
    sp = st.spr
    u = 50.0
    ref0 = O.Interface(op, p.k, p.d, sp.att, sp.site)
    f0 = ref0.forces(u)
    assert (f0 >= p.f_b).sum() >= 2
    first = int(np.argmax(f0))
    want = _reference_avalanche(op, p, sp.att, sp.site, u, first)
    assert len(want) > (f0 >= p.f_b).sum()  # each break loads the next spring over f_b
    assert _apply(st, L.EV_BREAK, first, 0, u)
    evf, evi = _events(st)
    assert len(evf) == len(want)
    assert (evi[:, L.EI_KIND] == L.EV_BREAK).all() and (evf[:, L.EF_U] == u).all()
    assert evi[:, L.EI_SPRING].tolist() == [r[0] for r in want]
    assert evi[:, L.EI_SITE].tolist() == [r[1] for r in want]
    for col, c in ((L.EF_FB, 2), (L.EF_FA, 3), (L.EF_FMAX, 4)):
        assert np.allclose(evf[:, col], [r[c] for r in want], rtol=1e-9, atol=1e-9 * p.f_b), col
    assert np.allclose(evf[:, L.EF_FR], evf[:, L.EF_FA], rtol=1e-8, atol=1e-8 * p.f_b)  # force balance
    n_att = p.n_springs - np.arange(1, len(want) + 1)
    assert evi[:, L.EI_NATT].tolist() == n_att.tolist() and st.sti[L.I_NATT] == n_att[-1]
    gone = [r[0] for r in want]
    assert not sp.att[gone].any() and (sp.site[gone] == L.DETACHED).all() and (sp.occ[np.array(gone) + sp.off] == L.FREE).all()
    assert sp.broken[gone].all() and st.sti[L.I_NBROKEN] == len(gone)
    assert np.allclose(ref0.F(u), evf[0, L.EF_FB]) and evf[-1, L.EF_FMAX] < p.f_b


def test_an_attachment_takes_the_site_and_re_solves():
    p, op, st = _state(detached=(5, 6), u=2.0)
    sp = st.spr
    u, i, j = 3.0, 5, 7
    att, site = sp.att.copy(), sp.site.copy()
    att[i], site[i] = True, j
    want = O.Interface(op, p.k, p.d, att, site)
    before = O.Interface(op, p.k, p.d, sp.att, np.where(sp.att, sp.site, -1))
    n0 = int(st.sti[L.I_NEV])
    assert _apply(st, L.EV_ATTACH, i, j, u)
    evf, evi = _events(st, n0)
    assert len(evf) == 1 and evi[0, L.EI_KIND] == L.EV_ATTACH and evi[0, L.EI_SPRING] == i and evi[0, L.EI_SITE] == j
    assert sp.att[i] and sp.site[i] == j and sp.occ[j + sp.off] == i
    assert evf[0, L.EF_FB] == pytest.approx(before.F(u), rel=1e-9)
    assert evf[0, L.EF_FA] == pytest.approx(want.F(u), rel=1e-9)
    assert evf[0, L.EF_FMAX] == pytest.approx(want.forces(u).max(), rel=1e-9)
    assert evi[0, L.EI_NATT] == p.n_springs - 1 == st.sti[L.I_NATT]
    assert st.sti[L.I_NBROKEN] == 2  # an attachment breaks nothing
    # the new state's affine extensions are the reference's
    e, _ = want.extension(u)
    a = sp.att
    ex = st.opr[6][a] + st.wa[a, 0] + st.wb[a, 0] * u - sp.site[a] * p.d
    ey = st.wa[a, 1] + st.wb[a, 1] * u
    assert np.allclose(ex, e[a, 0], rtol=0, atol=1e-9) and np.allclose(ey, e[a, 1], rtol=0, atol=1e-9)


def test_bell_breaking_has_no_avalanche():
    """The same overloaded state under Bell breaking: the break is one event, however loaded the rest."""
    p, op, st = _state({"breaking": "bell"})
    sp = st.spr
    u = 50.0
    f0 = O.Interface(op, p.k, p.d, sp.att, sp.site).forces(u)
    first = int(np.argmax(f0))
    assert _apply(st, L.EV_BREAK, first, 0, u)
    evf, evi = _events(st)
    assert len(evf) == 1 and evi[0, L.EI_SPRING] == first
    after = O.Interface(op, p.k, p.d, sp.att, np.where(sp.att, sp.site, -1))
    assert (after.forces(u) >= p.f_b).sum() >= 1  # the threshold law would have gone on
    assert evf[0, L.EF_FA] == pytest.approx(after.F(u), rel=1e-9)


def test_roller_grip_refuses_to_drop_its_last_spring():
    p, op, st = _state({"grip": "roller"})
    sp = st.spr
    keep = 4
    for i in range(p.n_springs):
        if i != keep:
            assert _apply(st, L.EV_BREAK, i, 0, 0.0)
    assert st.sti[L.I_NATT] == 1 and sp.att.sum() == 1 and st.sti[L.I_WHY] == 0
    n0 = int(st.sti[L.I_NEV])
    assert not _apply(st, L.EV_BREAK, keep, 0, 0.0)
    assert st.sti[L.I_WHY] == L.WHY_ROLLER and sp.att[keep] and st.sti[L.I_NEV] == n0  # nothing changed


@pytest.mark.parametrize("kind", ["break", "attach"])
def test_a_change_that_would_make_K_A_singular_is_refused(kind):
    """A break or an attachment whose Sherman-Morrison denominator 1 + sigma c P c is not positive
    (forced here by scaling the inverse: c P c grows past 1 / k for a break, turns negative for an
    attachment) is refused before any bookkeeping: apply_event returns False with the ill-conditioned
    reason, records no event and leaves the spring where it was."""
    i = 7
    p, op, st = _state(detached=(i,) if kind == "attach" else ())
    sp = st.spr
    st.base[:, :] *= 1e6 if kind == "break" else -1e6
    n0, m0 = int(st.sti[L.I_NEV]), int(st.sti[L.I_M])
    att0, site0 = sp.att.copy(), sp.site.copy()
    assert not _apply(st, L.EV_BREAK if kind == "break" else L.EV_ATTACH, i, i, 0.0)
    assert st.sti[L.I_WHY] == L.WHY_ILLCOND and st.sti[L.I_NEV] == n0 and st.sti[L.I_M] == m0
    assert np.array_equal(sp.att, att0) and np.array_equal(sp.site, site0)


def test_a_failed_rebuild_stops_the_event():
    """The banded store's rebuild fails on a K_A that is not positive definite (here: the operator's
    band with its diagonal negated, read only by the rebuild): the event it follows returns False with
    the ill-conditioned reason instead of going on with the old factor."""
    p, op, st = _state(store="banded", refactor_every=1)
    band = st.opr[0].copy()
    band[:, 0] *= -1.0
    st.opr = (band, *st.opr[1:])
    assert not _apply(st, L.EV_BREAK, 7, 0, 0.0)
    assert st.sti[L.I_WHY] == L.WHY_ILLCOND and st.sti[L.I_NREF] == 0


def test_a_clamped_grip_lets_the_last_spring_go():
    p, op, st = _state()
    for i in range(p.n_springs):
        assert _apply(st, L.EV_BREAK, i, 0, 0.0)
    assert st.sti[L.I_NATT] == 0 and not st.spr.att.any() and st.sti[L.I_WHY] == 0
    evf, evi = _events(st)
    assert len(evf) == p.n_springs and evi[:, L.EI_NATT].tolist() == list(range(p.n_springs - 1, -1, -1))
    assert np.allclose(evf[-1, [L.EF_FA, L.EF_FMAX]], 0.0, atol=1e-12)


def test_a_full_event_buffer_pauses_the_avalanche():
    """Room for two events: the avalanche stops after the second (the caller grows the buffer and
    resumes), with the state of the events recorded."""
    p, op, st = _state()
    sp = st.spr
    u = 50.0
    want = _reference_avalanche(op, p, sp.att, sp.site, u, int(np.argmax(O.Interface(op, p.k, p.d, sp.att,
                                                                                        sp.site).forces(u))))
    assert len(want) > 2
    st.evf, st.evi = st.evf[:2].copy(), st.evi[:2].copy()
    assert _apply(st, L.EV_BREAK, want[0][0], 0, u)
    assert st.sti[L.I_NEV] == 2 and st.evi[:, L.EI_SPRING].tolist() == [want[0][0], want[1][0]]
    assert sp.att.sum() == p.n_springs - 2


def test_the_avalanche_threshold_is_f_b_within_its_tolerance():
    """A spring loaded just below f_b, inside the relative tolerance on the squared extension, breaks in
    the avalanche; with that tolerance zero it does not, nor does one loaded twice the tolerance below
    (the tolerance is a factor 1 - tol on f_b^2 / k^2, no larger)."""
    p, op, st0 = _state()
    sp = st0.spr
    # the u at which the most loaded spring is at f_b (1 - tol / 4) after the first break
    first = p.n_springs - 1
    att, site = sp.att.copy(), sp.site.copy()
    att[first], site[first] = False, -1
    after = O.Interface(op, p.k, p.d, att, site)
    tol = float(st0.cst[L.C_TOL])
    assert 0 < tol < 1e-3
    for below, t, breaks in ((tol / 4, tol, True), (tol / 4, 0.0, False), (2 * tol, tol, False)):
        u_c, i, _ = O.crossing(after, 0.0, p.f_b / p.k * math.sqrt(1 - below))
        _, _, st = _state()
        st.cst[L.C_TOL] = t
        assert _apply(st, L.EV_BREAK, first, 0, u_c)
        assert (st.sti[L.I_NEV] >= 2) == breaks, (below, t)
        if breaks:
            assert st.evi[1, L.EI_SPRING] == i


@pytest.mark.parametrize("store", ["dense", "banded"])
@pytest.mark.parametrize("every", ["refactor", "check"])
def test_the_accuracy_upkeep_after_each_event_is_the_stores_own(store, every):
    """A rebuild (or a residual check) after every event, on either store: the avalanche and an
    attachment still give the reference's forces, and every event was followed by its upkeep."""
    kw = {"refactor_every": 1} if every == "refactor" else {"check_every": 1}
    p, op, st = _state(store=store, **kw)
    sp = st.spr
    u = 50.0
    first = int(np.argmax(O.Interface(op, p.k, p.d, sp.att, sp.site).forces(u)))
    want = _reference_avalanche(op, p, sp.att, sp.site, u, first)
    nref0 = int(st.sti[L.I_NREF])
    assert _apply(st, L.EV_BREAK, first, 0, u)
    evf, evi = _events(st)
    assert evi[:, L.EI_SPRING].tolist() == [r[0] for r in want]
    assert np.allclose(evf[:, L.EF_FA], [r[3] for r in want], rtol=1e-9, atol=1e-9 * p.f_b)
    if every == "refactor":
        assert st.sti[L.I_NREF] - nref0 == len(want)
    i, j = want[0][0], want[0][1]  # the first spring back on its site
    att, site = sp.att.copy(), sp.site.copy()
    att[i], site[i] = True, j
    n0 = int(st.sti[L.I_NEV])
    assert _apply(st, L.EV_ATTACH, i, j, u + 1.0)
    ref = O.Interface(op, p.k, p.d, att, np.where(att, site, -1))
    assert st.evi[n0, L.EI_KIND] == L.EV_ATTACH  # (the avalanche it may start follows)
    assert st.evf[n0, L.EF_FA] == pytest.approx(ref.F(u + 1.0), rel=1e-9)
