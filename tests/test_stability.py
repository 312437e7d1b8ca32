"""Numerical stability under stress.

1. A stress grid over extreme parameters (k, E, f_b, V, kBT three decades either side of the default,
   each with k_on0 in {0, 3, 1e4}; k_on0 from 0 to 1e4; H/d from 1 to 1000; L/d from 2 to 3000; nu up
   to 0.499 in plane strain): every case lies inside the model and must run with every invariant
   holding (a refusal, up front or mid-run, fails); the refusal cases, outside the model, must be
   refused up front in one line designating exactly the parameter at fault.  Cases run in a child
   process with a timeout, so a hang is a reported failure, not a stuck CI job.  ``pytest -s``
   prints the table.
2. Long-run drift of the low-rank updates (slow): >= 1e6 events, fresh-solve checkpoints.
3. Degenerate states: everything detached, one site for all, a spring exactly at f_b, u_max shorter
   than one event, L = d.

Invariants (see ``stability_reference.invariants``): no NaN/inf; force balance
|F - F_reaction| <= 1e-9 max(|F|, f_b) + 1e3 eps |tu u| after every event (the second term is the
round-off floor of the independently computed reaction ``tu u - rb . u_b``, a difference of two terms
of size |tu u| that cancel to the spring force; it matters only when |tu u| >> f_b: a strip ~1e8 times
stiffer than the springs (E d / k), f_b tiny against E d u, u ~ 1e6 nm, or nu -> 0.5; the table counts
the cases that needed it (column "(floor)"); the measured error stays below 1e3 eps |tu u|); no
attached spring above f_b after an avalanche; 0 <= attached <= N; F after sampled events equal to a
fresh dense solve of the replayed attached set (``oracles.Interface``) and, for node coupling, to the
full strip assembled and solved without the condensation (``oracles.Strip``); Sc symmetric positive
definite (clamped grip).
"""

from __future__ import annotations

import math
import re
import time

import numpy as np
import pytest
import stability_reference as sr

from frontpile import ModelStateError, ParameterError, make_params
from frontpile.engine import layout as L
from frontpile.engine.kinetics import attach_rates
from frontpile.engine.state_of_u import ext2
from frontpile.operators.condensed import build_operator
from frontpile.params import Params
from frontpile.simulate import simulate

BASE = {"L": 200.0, "H": 50.0}  # 21 springs, 5 element rows: a case takes milliseconds
DEF = Params()
DECADES = (1e-3, 1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3)
SCALED = ("k", "E", "f_b", "V", "kBT")
KON = (0.0, 3.0, 1e4)
CASE_TIMEOUT = 60.0  # s; the slowest default case takes ~10 s (f_b = 0.01, k_on0 = 1e4: 1.3e5 events)


# Cases checked at a looser force balance than the grid's 1e-9: case id -> (tolerance, reason). Each is
# still checked (a real break of the balance fails it), only not to the last digits that the BLAS
# kernels decide.
LOOSER: dict[str, tuple[float, str]] = {
    "k 1e-4/1e4:k=3000,k_on0=10000": (
        1e-8, "beyond the required range: springs 1e4 x stiffer than the default under fast re-attachment; "
              "the exact engine's worst event balances to just above 1e-9 under OpenBLAS's Haswell kernels "
              "and just below under Sandybridge's"),
}


def _grid():
    cases = []
    for name in SCALED:
        for f in DECADES:
            for kon in KON:
                cases.append((name, {name: getattr(DEF, name) * f, "k_on0": kon}))
    for kon in (0.0, 1e-3, 1.0, 3.0, 100.0, 1e4):
        cases.append(("k_on0", {"k_on0": kon}))
    for h in (1, 3, 10, 100, 1000):
        for kon in (0.0, 1e4):
            cases.append(("H/d", {"H": 10.0 * h, "k_on0": kon}))
    for n in (2, 5, 20, 150, 300):  # 1000 and 3000: test_stress_grid_giant_strip (slow)
        for kon in (0.0, 1e4):
            cases.append(("L/d", {"L": 10.0 * n, "k_on0": kon}))
    for nu in (-0.99, 0.0, 0.3, 0.45, 0.49, 0.499):
        for kon in (0.0, 1e4):
            cases.append(("nu (strain)", {"nu": nu, "plane": "strain", "k_on0": kon}))
    cases.append(("nu (stress)", {"nu": 0.499, "plane": "stress"}))
    return cases


# parameter values outside the model: refused up front by make_params, naming the parameter
# (the override, the parameter the one-line refusal must designate)
REFUSALS = [
    ({"k": 0.0}, "k"), ({"k": -0.3}, "k"), ({"k": math.inf}, "k"), ({"E": 0.0}, "E"), ({"E": math.nan}, "E"),
    ({"f_b": 0.0}, "f_b"), ({"f_b": -1.0}, "f_b"), ({"k_on0": -1.0}, "k_on0"), ({"V": 0.0}, "V"), ({"kBT": 0.0}, "kBT"),
    ({"nu": 0.5, "plane": "strain"}, "nu"), ({"nu": -1.0}, "nu"), ({"H": 15.0}, "H"), ({"H": 0.0}, "H"),
    ({"L": 205.0}, "L"), ({"L": 0.0}, "L"), ({"d": 0.0}, "d"), ({"stiffness": 1.0}, "stiffness"),
]


def _case_id(group, over):
    return group + ":" + ",".join(f"{k}={v:.10g}" if isinstance(v, float) else f"{k}={v}" for k, v in over.items())


def _params(cases):
    out = []
    for group, over in cases:
        out.append(pytest.param(group, over, id=_case_id(group, over)))
    return out


# ----------------------------------------------------------------------------- fixtures
@pytest.fixture(scope="module")
def worker():
    w = sr.Worker()
    yield w
    w.close()


_ROWS: list = []


@pytest.fixture(scope="module")
def grid_table():
    yield _ROWS
    if _ROWS:
        print("\n" + format_table(_ROWS))


def format_table(rows):
    groups: dict = {}
    for group, _, r in rows:
        g = groups.setdefault(group, {"tried": 0, "passed": 0, "loosened": 0, "refused": 0, "failed": 0,
                                      "hang": 0, "crash": 0, "wall": 0.0, "fb": 0.0, "replay": 0.0})
        g["tried"] += 1
        g[r["status"]] += 1
        g["loosened"] += bool(r.get("loosened"))
        g["wall"] += r.get("wall_s", 0.0)
        for m in r.get("metrics", {}).values():
            g["fb"] = max(g["fb"], m.get("force_balance", 0.0))
            g["replay"] = max(g["replay"], m.get("replay_F", 0.0))
    head = (f"{'parameter':<14}{'tried':>6}{'passed':>7}{'(floor)':>8}{'refused':>8}{'failed':>7}{'hang':>5}"
            f"{'crash':>6}{'max |F-F_R|/F':>15}{'max replay':>12}{'wall s':>8}")
    lines = ["stress grid (exact + stepped engines per case; (floor): passed only with the reaction's "
             "round-off floor)", head, "-" * len(head)]
    tot = {k: 0 for k in ("tried", "passed", "loosened", "refused", "failed", "hang", "crash")}
    for name, g in groups.items():
        lines.append(f"{name:<14}{g['tried']:>6}{g['passed']:>7}{g['loosened']:>8}{g['refused']:>8}{g['failed']:>7}"
                     f"{g['hang']:>5}{g['crash']:>6}{g['fb']:>15.2e}{g['replay']:>12.2e}{g['wall']:>8.1f}")
        for k in tot:
            tot[k] += g[k]
    lines.append("-" * len(head))
    lines.append(f"{'total':<14}{tot['tried']:>6}{tot['passed']:>7}{tot['loosened']:>8}{tot['refused']:>8}"
                 f"{tot['failed']:>7}{tot['hang']:>5}{tot['crash']:>6}")
    bad = [(g, o, r) for g, o, r in rows if r["status"] not in ("passed", "refused") or r.get("loosened")]
    for g, o, r in bad:
        lines.append(f"  {r['status']:>7} {_case_id(g, o)}: " + "; ".join(r["violations"][:2] or
                                                                        ["needed the round-off floor"]))
    return "\n".join(lines)


def _describe(r):
    return (f"{r['status']}: {r.get('violations')} {r.get('message', '')} (culprit {r.get('culprit')}, "
            f"{r.get('where')}) {r.get('error', '')}")


# ----------------------------------------------------------------------------- 1. the stress grid
@pytest.mark.parametrize("group, over", _params(_grid()))
def test_stress_grid(group, over, worker, grid_table):
    """Every case lies inside the model: it must run with every invariant intact (a refusal, up front
    or mid-run, fails)."""
    r = worker.run(CASE_TIMEOUT, over={**BASE, **over})
    grid_table.append((group, over, r))
    assert r["status"] == "passed", _describe(r)


@pytest.mark.parametrize("over, culprit", REFUSALS, ids=[_case_id("refusal", o) for o, _ in REFUSALS])
def test_stress_grid_refusals(over, culprit, worker, grid_table):
    """Refused up front (by make_params), in one line designating exactly the parameter at fault."""
    r = worker.run(CASE_TIMEOUT, over={**BASE, **over})
    grid_table.append(("refusal", over, r))
    assert r["status"] == "refused" and r["where"] == "make_params", _describe(r)
    assert r["culprit"] == culprit, _describe(r)


GIANT = [("L/d", {"L": 10000.0, "k_on0": 1e4}), ("L/d", {"L": 30000.0, "k_on0": 3.0})]


@pytest.mark.slow
@pytest.mark.parametrize("group, over", _params(GIANT))
def test_stress_grid_giant_strip(group, over, worker, grid_table):
    """L/d = 1000 and 3000: n_b = 2000 / 6000 interface DOFs; condensation and the dense initial
    factorisation (O(n_b^3), ~3 GB at n_b = 6000) dominate.  Measured (2 shared cores): L/d = 1000 ~20 s,
    L/d = 3000 ~5.5 min (build 164 s, initial factorisation ~140 s)."""
    big = over["L"] > 20000
    r = worker.run(1200.0, over={**BASE, **over}, engines=("exact",) if big else ("exact", "stepped"),
                   samples=1 if big else 4)
    grid_table.append((group, over, r))
    print(f"\n{_case_id(group, over)}: build {r.get('build_s', 0.0):.1f} s, exact run "
          f"{r.get('exact_s', float('nan')):.1f} s, total {r['wall_s']:.1f} s")
    assert r["status"] == "passed", _describe(r)


# ----------------------------------------------------------------------------- 1b. beyond the required range
BEYOND = [(f"{name} 1e-4/1e4", {name: getattr(DEF, name) * f, "k_on0": kon})
          for name in SCALED for f in (1e-4, 1e4) for kon in KON]
# the parameter a refusal of a beyond-range case must designate: the one scaled, for a corner the one
# whose rule refuses it (the event budget names k_on0; a roller grip left with nothing attached, grip)
BEYOND_CULPRIT = {**{_case_id(g, o): g.split()[0] for g, o in BEYOND},
                  _case_id("corners", {"k_on0": 1e4, "kBT": 4140.0, "V": 0.05}): "k_on0",
                  _case_id("corners", {"grip": "roller", "k_on0": 0.0}): "grip"}
CORNERS = [("corners", o) for o in [
    {"k": 300.0, "E": 5e-3}, {"k": 3e-4, "E": 5e3}, {"k": 300.0, "E": 5e3}, {"k": 3e-4, "E": 5e-3},
    {"f_b": 0.01, "E": 5e3}, {"f_b": 0.01, "k": 3e-4}, {"f_b": 1e4, "k": 300.0},
    {"nu": 0.499, "plane": "strain", "E": 5e3, "k": 3e-4}, {"nu": 0.49999999, "plane": "strain"},
    {"nu": 0.499, "plane": "strain", "element": "Q9"}, {"nu": 0.499, "plane": "strain", "coupling": "patch", "refine": 2},
    {"k_on0": 1e4, "V": 0.05}, {"k_on0": 1e4, "kBT": 4.14e-3, "k": 300.0}, {"k_on0": 1e4, "kBT": 4140.0, "k": 3e-4},
    {"k_on0": 1e4, "kBT": 4140.0, "V": 0.05},
    {"breaking": "bell", "f_b": 0.01}, {"breaking": "bell", "f_b": 1e4}, {"breaking": "bell", "k_off0": 1e4},
    {"dU": "relaxed", "k_on0": 1e4}, {"dU": "total", "k": 300.0, "E": 5e-3}, {"grip": "roller", "k_on0": 1e4},
    {"grip": "roller", "k_on0": 0.0},
]]
@pytest.mark.slow
@pytest.mark.parametrize("group, over", _params(BEYOND + CORNERS))
def test_stress_beyond_range(group, over, worker, grid_table):
    """Outside the required range (4 decades, corners of the grid, variants): each case either runs with
    every invariant intact or is refused in one line designating the parameter of BEYOND_CULPRIT (a
    corner without an entry there must run)."""
    r = worker.run(30.0, over={**BASE, **over}, fb_rel=LOOSER.get(_case_id(group, over), (1e-9, ""))[0])
    grid_table.append((group, over, r))
    if r["status"] == "refused":
        assert r["culprit"] == BEYOND_CULPRIT.get(_case_id(group, over)), _describe(r)
    else:
        assert r["status"] == "passed", _describe(r)


# ----------------------------------------------------------------------------- known defects (reported)
def _attach_rates_all(k, kBT, kon=3.0, d=10.0, N=21, i=10):
    """attach_rates of spring i of a rigid row at u = 0 with every site open, growing js / rs as the
    stepped engine does when it returns -1; and the expected total rate over all sites in the cut-off."""
    Ecut = kBT * math.log(1e9)
    R = math.sqrt(2 * Ecut / k)
    off = int(math.ceil(R / d)) + 16
    occ = -np.ones(N + 100 + 2 * off + 16, np.int64)
    X = np.arange(N) * d
    wa, wb = np.zeros((N, 2)), np.zeros((N, 2))
    js, rs = np.empty(4096, np.int64), np.empty(4096)
    args = (L.STORE_DENSE, np.zeros((1, 1)), np.zeros((1, 1)), np.zeros(1), 0)
    while True:
        n = attach_rates(i, 0.0, 0, k, kBT, kon, Ecut, d, off, X, wa, wb, occ, -np.ones((1, 2, 1), np.int64),
                            np.zeros((1, 2, 1)), *args, js, rs)
        if n >= 0:
            break
        js, rs = np.empty(2 * len(js), np.int64), np.empty(2 * len(rs))
    j = np.arange(math.ceil((X[i] - R) / d), math.floor((X[i] + R) / d) + 1)
    dU = 0.5 * k * (X[i] - j * d) ** 2
    return n, rs[:n].sum(), int((dU <= Ecut).sum()), kon * np.exp(-dU[dU <= Ecut] / kBT).sum()


def test_stepped_attach_rates_cover_every_site_within_cutoff():
    """kBT / k = 1.4e8 nm^2 (k 1e-3 x, kBT 1e4 x the default): R = 7.6e4 nm, 15125 sites in the cut-off.
    Before e756ff3 attach_rates kept the first 4096 (j = -7552..-3457): 14.0 /s instead of 8834 /s."""
    n, total, n_expected, expected = _attach_rates_all(3e-4, 41400.0)
    assert n == n_expected == 15125
    assert total == pytest.approx(expected, rel=1e-9)


NAIVE_MANY_SITES = {"L": 40.0, "H": 10.0, "k": 3e-4, "kBT": 41400.0, "k_on0": 3.0, "f_b": 0.03}


def test_naive_matches_stepped_with_more_than_4096_sites_in_reach():
    """kBT / k = 1.4e8 nm^2: ~15000 open sites within the cut-off of every detached spring.

    What the stepped/naive comparison checks: both callers grow their candidate buffers alike when
    attach_rates returns -1, and the linear algebra agrees.  It cannot see a wrong rate (naive calls
    the same attach_rates); the rates themselves are checked against a direct sum by
    test_stepped_attach_rates_cover_every_site_within_cutoff.  Independently of attach_rates, every
    attachment is checked here against the attachment gate of threshold breaking (extension to the
    site below f_b / k) on a fresh solve of the replayed state."""
    p = make_params(NAIVE_MANY_SITES)
    kw = {"dt": 0.5 * p.d / p.V, "seed": 4, "u_max": 600.0}
    a = simulate(p, engine="stepped", **kw)
    b = simulate(p, engine="naive", **kw)
    assert np.sum(a.ev_kind == L.EV_ATTACH) >= 5
    assert np.array_equal(a.ev_spring, b.ev_spring) and np.array_equal(a.ev_site, b.ev_site), (
        list(zip(a.ev_kind[:8], a.ev_spring[:8], a.ev_site[:8])), list(zip(b.ev_kind[:8], b.ev_spring[:8], b.ev_site[:8])))
    op = build_operator(p)
    att, site, occupied = sr.initial_sites(p)
    for e in range(len(a.ev_u)):
        if a.ev_kind[e] == L.EV_ATTACH:
            wa, wb, _ = sr.fresh_state(op, p, att, site)
            i, j, u = int(a.ev_spring[e]), int(a.ev_site[e]), a.ev_u[e]
            gx = op.X[i] + wa[i, 0] + wb[i, 0] * u - j * p.d
            gy = wa[i, 1] + wb[i, 1] * u
            assert math.hypot(gx, gy) < p.f_b / p.k, (e, i, j, math.hypot(gx, gy))
        sr.apply_logged_event(a, e, att, site, occupied)


@pytest.mark.parametrize("k", [3e7, 3e9])
def test_stiff_spring_refusal_names_the_culprit(k):
    """k d / E ~ 1e8..1e10: refused by make_params naming k (since e756ff3), or stopped with a message that
    names k; never the misleading 'grip=clamped with no spring attached ... use grip=clamped'."""
    try:
        p = make_params({**BASE, "k": k, "k_on0": 0.0})
        tr = simulate(p, u_max=200.0)
    except (ParameterError, ModelStateError) as exc:
        msg = str(exc)
        assert "no spring attached" not in msg, msg
        assert re.search(r"\bk = |\bparameter k\b(?!_)", msg), msg
    else:
        m, bad = sr.invariants(p, tr, build_operator(p), floor_factor=sr.FB_FLOOR)
        assert not bad, bad


STIFF = {**BASE, "k": 300.0, "k_on0": 1e4, "kBT": 0.0414}  # k 1e3 x, kBT 1e-2 x the default


def test_stiff_springs_lowrank_accuracy():
    """k / (stiffness of the free corner's y DOF) ~ 8e3: each break + re-attachment of spring 0 costs
    ~ eps (k/s)^2 ~ 1e-8 in the Sherman-Morrison updates.  Before e756ff3, after 2203 events F was 3e-6
    off a fresh solve while Trajectory.drift reported 0 (no checkpoint before 4000 events)."""
    p = make_params(STIFF)
    op = build_operator(p)
    tr = simulate(p, operator=op, u_max=1000.0)
    err, _ = sr.replay_check(p, tr, op, samples=20)
    assert err <= 1e-9, (len(tr.ev_u), err, tr.drift, tr.n_refactor)


def test_stiff_springs_drift_with_frequent_checkpoints():
    """Before e756ff3: drift 9.5e-8 > 1e-8 even with a checkpoint every 50 events."""
    p = make_params(STIFF)
    tr = simulate(p, u_max=1000.0, refactor_every=50)
    assert tr.n_refactor >= 40
    assert tr.drift <= 1e-8, (tr.drift, tr.n_refactor)


# ----------------------------------------------------------------------------- 2. long-run drift
DRIFT = {**BASE, "k_on0": 1e4}  # 21 springs, fast re-attachment: ~0.75 events per nm of grip travel
DRIFT_U = 1.4e6  # nm: ~1.04e6 events
DRIFT_EVERY = 250  # events between checkpoints: ~4180 checkpoints


def test_drift_short_run():
    """1e5 events, a checkpoint every 250: updated and fresh solutions agree to 1e-8 (default suite)."""
    p = make_params(DRIFT)
    op = build_operator(p)
    tr = simulate(p, operator=op, seed=0, u_max=DRIFT_U / 10, refactor_every=DRIFT_EVERY)
    assert len(tr.ev_u) >= 1e5 and tr.n_refactor >= 400
    assert tr.drift <= 1e-8
    m, bad = sr.invariants(p, tr, op, floor_factor=sr.FB_FLOOR)
    assert not bad, bad
    err, over = sr.replay_check(p, tr, op, samples=20)
    assert err <= 1e-9 and over <= 1e-9


@pytest.fixture(scope="module")
def long_runs():
    p = make_params(DRIFT)
    op = build_operator(p)
    runs = {}
    for seed in (0, 1, 2):
        t = time.perf_counter()
        tr = simulate(p, operator=op, seed=seed, u_max=DRIFT_U, refactor_every=DRIFT_EVERY)
        runs[seed] = (tr, time.perf_counter() - t)
    print("\nlong-run drift (L = 20 d, H = 5 d, k_on0 = 1e4 /s, u_max = 1.4e6 nm, checkpoint every 250 events)")
    for seed, (tr, w) in runs.items():
        print(f"  seed {seed}: {len(tr.ev_u):,} events in {w:.1f} s ({len(tr.ev_u) / w:,.0f} events/s), "
              f"{tr.n_refactor} checkpoints, max drift {tr.drift:.3g}")
    return p, op, runs


@pytest.mark.slow
def test_long_run_1e6_events_stays_accurate(long_runs):
    """>= 1e6 events: force balance and F against fresh solves at 50 sampled events hold throughout."""
    p, op, runs = long_runs
    for seed, (tr, _) in runs.items():
        assert len(tr.ev_u) >= 1_000_000 and tr.n_refactor >= 4000
        m, bad = sr.invariants(p, tr, op, floor_factor=sr.FB_FLOOR)
        assert not bad, (seed, bad)
        # 50 events evenly spread, and 200 of the states with at most one spring attached (where the
        # drift's reference scale collapses)
        few = np.flatnonzero(tr.ev_n_attached <= 1)
        err, over = sr.replay_check(p, tr, op, samples=50, extra=few[:: max(1, len(few) // 200)])
        # F ~ k sum (X_i - s_i d + w_i): offsets of size u = 1.4e6 nm cancel to extensions ~ 10 nm
        assert err <= 1e-9 + sr.FB_FLOOR * sr.EPS * abs(op.tu) * DRIFT_U / p.f_b, (seed, err)
        assert over <= 1e-9


@pytest.mark.slow
def test_long_run_drift_below_1e8_at_every_checkpoint(long_runs):
    p, op, runs = long_runs
    drifts = {seed: tr.drift for seed, (tr, _) in runs.items()}
    assert max(drifts.values()) <= 1e-8, drifts


# ----------------------------------------------------------------------------- 3. degenerate states
ENGINES = ("exact", "stepped", "naive")


def _run(p, engine, **kw):
    if engine != "exact":
        kw.setdefault("dt", 0.05 * p.d / p.V)
    return simulate(p, engine=engine, **kw)


@pytest.mark.parametrize("engine", ENGINES)
def test_all_detached_clamped_is_well_posed(engine):
    """k_on0 = 0: every spring breaks; F -> 0 exactly, the grip keeps moving, the run reaches u_max."""
    p = make_params({**BASE, "k_on0": 0.0})
    tr = _run(p, engine, u_max=600.0)
    op = build_operator(p)
    m, bad = sr.invariants(p, tr, op, floor_factor=sr.FB_FLOOR)
    assert not bad, bad
    assert len(tr.ev_u) == p.n_springs and tr.ev_n_attached[-1] == 0
    assert tr.ev_u[-1] < 600.0 and tr.u_end == 600.0
    assert abs(tr.ev_F_after[-1]) <= 1e-12 * p.f_b and abs(tr.ev_F_reaction[-1]) <= 1e-9 * p.f_b
    assert tr.ev_slope[-1] == 0.0
    F, n = tr.F_at([tr.ev_u[-1], 0.5 * (tr.ev_u[-1] + 600.0), 600.0])
    assert np.all(F == 0.0) and np.all(n == 0)


def test_all_detached_then_reattach():
    """The empty state is left again by attachments (rank-1 updates from P = Sc^-1)."""
    p = make_params({**BASE, "k_on0": 0.1})
    op = build_operator(p)
    tr = simulate(p, operator=op, seed=0, u_max=3000.0, refactor_every=20)
    n = tr.ev_n_attached
    empty = np.flatnonzero(n[:-1] == 0)
    assert len(empty) >= 10 and np.all(tr.ev_kind[empty + 1] == L.EV_ATTACH)
    m, bad = sr.invariants(p, tr, op)
    assert not bad, bad
    err, over = sr.replay_check(p, tr, op, samples=40)
    assert err <= 1e-9 and over <= 1e-9
    assert tr.drift <= 1e-10


@pytest.mark.parametrize("engine", ENGINES)
def test_all_detached_roller_is_a_clear_error(engine):
    """(naive before e756ff3: spsolve returned finite values for the singular system and the run went on.)"""
    p = make_params({**BASE, "k_on0": 0.0, "grip": "roller"})
    with pytest.raises(ModelStateError, match=r"grip=roller with no spring attached") as exc:
        _run(p, engine, u_max=600.0)
    if engine == "exact":
        u_last = float(str(exc.value).split("u = ")[1].split(" nm")[0])
        tr = simulate(p, u_max=u_last * (1 - 1e-6))  # just before the final avalanche: solvable
        assert tr.ev_n_attached[-1] >= 1 and np.all(tr.ev_u < u_last)
        m, bad = sr.invariants(p, tr, build_operator(p))
        assert not bad, bad


EVERY = ",".join(str(i) for i in range(make_params(BASE).n_springs))


@pytest.mark.parametrize("engine", ENGINES)
def test_no_spring_at_all_clamped(engine):
    """Every spring missing (defects), clamped grip: runs with F = 0 and no event."""
    p = make_params({**BASE, "defects": EVERY})
    tr = _run(p, engine, u_max=100.0)
    assert len(tr.ev_u) == 0 and tr.n0 == 0 and tr.F0 == 0.0 and tr.slope0 == 0.0 and tr.u_end == 100.0


@pytest.mark.parametrize("engine", ENGINES)
def test_no_spring_at_all_roller_is_a_clear_error(engine):
    """Before e756ff3: initial_state's Cholesky of the singular roller Sc succeeded at round-off (smallest
    eigenvalue 4e-16 of 7.3, P ~ 1e13) and the run went on with F = 0."""
    with pytest.raises(ModelStateError, match="grip=roller"):
        _run(make_params({**BASE, "defects": EVERY, "grip": "roller"}), engine, u_max=100.0)


# one open site for every detached spring, built by hand: L = 4 d, springs 0, 3, 4 attached on sites
# 1, 3, 4 at u = d / 2; springs 1 and 2 (at x ~ 15 and 25 nm) reach only site 2 (cut-off R = 7.4 nm)
ONE_SITE = {"L": 40.0, "H": 50.0, "kBT": 0.4, "k_on0": 1e4, "V": 0.05}
ONE_SITE_ATT = np.array([1, 0, 0, 1, 1], bool)
ONE_SITE_SITE = np.array([1, -1, -1, 3, 4])


@pytest.mark.parametrize("engine", ["exact", "stepped"])
def test_detached_springs_competing_for_one_site(engine):
    from frontpile.engine.kinetics import energy_cutoff

    p = make_params(ONE_SITE)
    op = build_operator(p)
    R = math.sqrt(2 * energy_cutoff(p) / p.k)
    winners = []
    for seed in range(30):
        res = sr.run_from_state(p, op, ONE_SITE_ATT, ONE_SITE_SITE, 5.0, 5.5, engine=engine, seed=seed,
                                dt=0.25 / p.V)  # stepped: both springs plan the same site in one step
        if seed == 0:  # the premise: only site 2 is open and within reach of springs 1 and 2
            x = res.positions0
            for i in (1, 2):
                near = [j for j in range(-5, 12) if abs(x[i] - j * p.d) <= R + 0.5 * p.d]
                assert [j for j in near if j not in (1, 3, 4)] == [2], (i, x[i], near)
        assert list(res.ev_kind) == [L.EV_ATTACH] and list(res.ev_site) == [2], (seed, res.ev_spring, res.ev_site)
        assert np.isfinite(res.ev_F_after).all()
        assert abs(res.ev_F_after[0] - res.ev_F_reaction[0]) <= 1e-9 * p.f_b
        assert res.ev_f_max[0] <= p.f_b
        winners.append(int(res.ev_spring[0]))
        # the loser is left detached with no reachable open site; the final state holds one spring per site
        held = res.site[res.att]
        assert len(set(held.tolist())) == len(held) == 4
    assert set(winners) == {1, 2}  # either may win


def test_same_step_conflicts_stress():
    """stepped, k_on0 dt >> 1 and a cut-off of ~20 sites: many detached springs pick the same site in one
    step; the later ones are skipped, never stacked (the replay asserts one spring per site)."""
    p = make_params({**BASE, "k_on0": 1e4, "kBT": 41.4})
    op = build_operator(p)
    tr = simulate(p, engine="stepped", dt=0.02, operator=op, seed=3, u_max=300.0)
    assert np.sum(tr.ev_kind == L.EV_ATTACH) > 100
    m, bad = sr.invariants(p, tr, op)
    assert not bad, bad
    sr.replay(p, tr, len(tr.ev_u) - 1)


# f_b / k = 32 nm exactly; the grip spring sits on a prescribed node (extension = u exactly); V dt = 2^-5 nm
AT_FB = {**BASE, "k": 0.25, "f_b": 8.0, "V": 32.0, "k_on0": 0.0}
AT_FB_DT = 2.0**-10


@pytest.mark.parametrize("engine", ENGINES)
def test_spring_exactly_at_fb_breaks(engine):
    p = make_params(AT_FB)
    kw = {} if engine == "exact" else {"dt": AT_FB_DT}
    u_star = p.f_b / p.k
    tr = simulate(p, engine=engine, u_max=u_star, **kw)
    assert len(tr.ev_u) >= 1 and tr.ev_spring[0] == p.n_springs - 1
    assert tr.ev_u[0] == pytest.approx(u_star, rel=1e-14, abs=0)
    # the force just before the break is the initial line F0 + slope0 u continued to u_star, and the
    # breaking spring (the most loaded one, on a fresh solve of the initial state) carries f_b there
    assert tr.ev_F_before[0] == pytest.approx(tr.F0 + tr.slope0 * u_star, rel=1e-12)
    att, site, _ = sr.initial_sites(p)
    F_fresh, f_top = sr.fresh_F(build_operator(p), p, att, site, u_star)
    assert tr.ev_F_before[0] == pytest.approx(F_fresh, rel=1e-9)
    assert f_top == pytest.approx(p.f_b, rel=1e-9)
    below = simulate(p, engine=engine, u_max=u_star * (1 - 1e-9), **kw)
    assert len(below.ev_u) == 0
    F, _ = below.F_at([below.u_end])
    assert F[0] == pytest.approx(below.F0 + below.slope0 * below.u_end, rel=1e-14)


def test_every_break_happens_at_exactly_fb():
    """Deterministic exact run: the first break of each avalanche is at force f_b (1e-9), later breaks of an
    avalanche at or above f_b; checked on fresh solves of the replayed state just before each break."""
    p = make_params({**BASE, "k_on0": 0.0})
    op = build_operator(p)
    tr = simulate(p, operator=op, u_max=600.0)
    assert len(tr.ev_u) == p.n_springs
    first = np.r_[True, tr.ev_u[1:] != tr.ev_u[:-1]]
    assert np.sum(~first) >= 3  # some avalanches
    for e in range(len(tr.ev_u)):
        att, site = sr.replay(p, tr, e - 1) if e else (np.ones(p.n_springs, bool), np.arange(p.n_springs))
        wa, wb, _ = sr.fresh_state(op, p, att, site)
        i = int(tr.ev_spring[e])
        f = p.k * math.sqrt(ext2(i, att, site, op.X, wa, wb, p.d, tr.ev_u[e]))
        if first[e]:
            assert f == pytest.approx(p.f_b, rel=1e-9), (e, f)
        else:
            assert f >= p.f_b * (1 - 1e-9), (e, f)


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("u_max", [1e-9, 1e-3, 10.0])
def test_u_max_shorter_than_one_event(engine, u_max):
    """No event before the first break (u = f_b / k = 33 nm): F(u_max) = F0 + slope0 u_max, F0 = 0."""
    p = make_params({**BASE, "k_on0": 3.0})  # every spring attached: no attachment possible either
    op = build_operator(p)
    tr = _run(p, engine, u_max=u_max, dt=0.1 * p.d / p.V)  # stepped: u_max < V dt for the two short ones
    assert len(tr.ev_u) == 0 and tr.u_end == u_max and tr.n0 == p.n_springs
    assert abs(tr.F0) <= 1e-12 * p.f_b
    wa, wb, _ = sr.fresh_state(op, p, np.ones(p.n_springs, bool), np.arange(p.n_springs))
    slope = p.k * wb[:, 0].sum()
    assert tr.slope0 == pytest.approx(slope, rel=1e-10)
    c = tr.curve()
    assert c.u_nm.iloc[-1] == u_max
    assert c.F_pN.iloc[-1] == pytest.approx(tr.F0 + tr.slope0 * u_max, rel=1e-12, abs=1e-15 * p.f_b)
    s = tr.summary()
    assert s["n_events"] == 0 and s["F_max_pN"] == pytest.approx(max(tr.F0, tr.F0 + tr.slope0 * u_max))


@pytest.mark.parametrize("H", [10.0, 50.0])
def test_two_springs_L_equals_d(H):
    p = make_params({"L": 10.0, "H": H, "k_on0": 0.0})
    assert p.n_springs == 2
    op = build_operator(p)
    m, bad = sr.operator_checks(p, op)
    assert not bad, bad
    runs = {e: _run(p, e, u_max=300.0, dt=0.01 * p.d / p.V) for e in ENGINES}
    for e, tr in runs.items():
        m, bad = sr.invariants(p, tr, op if e != "naive" else None)
        assert not bad, (e, bad)
        assert list(tr.ev_spring) == [1, 0], e  # the grip spring first
        assert tr.ev_n_attached[-1] == 0 and abs(tr.ev_F_after[-1]) <= 1e-12 * p.f_b
    du = p.V * 0.01 * p.d / p.V
    assert np.all(runs["naive"].ev_u - runs["exact"].ev_u >= -1e-9)
    assert np.all(runs["naive"].ev_u - runs["exact"].ev_u <= du + 1e-9)
    assert np.allclose(runs["stepped"].ev_u, runs["naive"].ev_u, rtol=0, atol=1e-9)
    kon = simulate(make_params({"L": 10.0, "H": H, "k_on0": 1e4}), seed=0, u_max=300.0)
    m, bad = sr.invariants(kon.params, kon, op)
    assert not bad and np.sum(kon.ev_kind == L.EV_ATTACH) > 5, bad
    with pytest.raises(ModelStateError, match="roller"):
        simulate(make_params({"L": 10.0, "H": H, "k_on0": 0.0, "grip": "roller"}), u_max=300.0)
