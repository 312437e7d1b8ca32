"""Negative controls of the metrics the tests trust: each is shown to see an error put there on purpose.

- drift (``Trajectory.drift``, the largest relative difference between the updated solution and a
  fresh one at the refactorisation checkpoints; asserted by the stability and banded tests): an
  inverse store perturbed on purpose, dense and banded, is reported at the size of its error;
- the residual check (``keep_accurate``: backward error, refinement, rebuild): a corrupted inverse is
  refined back to round-off, or rebuilt when refinement cannot, and without the check the corruption
  shows in F;
- force balance (``stability_reference.invariants``): a reaction or a force perturbed in one event is
  reported.

The reference for "right" is the independent fresh solve of ``oracles.Interface``.
"""

from __future__ import annotations

import numpy as np
import oracles as O
import pytest
import stability_reference as sr

from frontpile import make_params
from frontpile.operators.condensed import build_operator
from frontpile.simulate import simulate

CASE = {"L": 200.0, "H": 50.0, "k_on0": 1e4}  # 21 springs, fast re-attachment: many events per nm
U_MAX = 300.0
NEVER = 10**9  # a schedule that never fires within these runs


def _start(p, op):
    """Every spring on its own site at u = 0, and the exact inverse of that state (dense)."""
    att = np.ones(p.n_springs, bool)
    site = np.arange(p.n_springs)
    K = O.Interface(op, p.k, p.d, att, site).K
    P = np.linalg.inv(K)
    return att, site, 0.5 * (P + P.T)


def _F_errors(p, op, res):
    """|F_after - F_fresh| / max(|F_fresh|, f_b) of every event of a run_from_state result."""
    att, site, occupied = sr.initial_sites(p)
    err = np.empty(len(res.ev_u))
    for e in range(len(res.ev_u)):
        sr.apply_logged_event(res, e, att, site, occupied)
        F, _ = sr.fresh_F(op, p, att, site, res.ev_u[e])
        err[e] = abs(F - res.ev_F_after[e]) / max(abs(F), p.f_b)
    return err


@pytest.fixture(scope="module")
def case():
    p = make_params(CASE)
    return p, build_operator(p)


# ----------------------------------------------------------------------------- drift
@pytest.mark.parametrize("scale", [0.0, 1e-7, 1e-5])
def test_drift_reports_a_perturbed_store(case, scale):
    """The initial inverse scaled by (1 + scale): every solution the store gives is off by ~scale until
    the first checkpoint (every 40 events, no residual check in between), where the drift must report
    it; scale 0 is the control that the drift is round-off on a sound store."""
    p, op = case
    att, site, P = _start(p, op)
    res = sr.run_from_state(p, op, att, site, 0.0, U_MAX, P0=P * (1 + scale), refactor_every=40,
                            stops=[U_MAX / 2], check_every=NEVER)
    drift = res.trace[-1][1]
    assert res.trace[-1][3] >= 2 and res.trace[-1][2] >= 80  # checkpoints happened, after enough events
    if scale == 0.0:
        assert drift < 1e-11, drift
    else:
        assert 0.1 * scale < drift < 10 * scale, (scale, drift)


def test_drift_reports_a_perturbed_band_factor():
    """The banded store: its band Cholesky factor scaled by (1 + 1e-6) (the inverse then off by ~2e-6)
    is reported by the drift at the first checkpoint (after 20 events: the store rebuilds its factor for
    room every 24, which would wipe the error out unmeasured); the unperturbed factor gives round-off."""
    from frontpile.engine import prepare
    from frontpile.operators.cache import band_operator

    p = make_params(CASE)
    bop = band_operator(p)
    att = np.ones(p.n_springs, bool)
    site = np.arange(p.n_springs)
    drifts = {}
    for scale in (0.0, 1e-6):
        Lf = prepare(p, bop, u_max=U_MAX).base  # the first band factor, every spring on its site
        res = sr.run_from_state(p, bop, att, site, 0.0, U_MAX, P0=Lf * (1 + scale), refactor_every=20,
                                check_every=NEVER)
        assert res.trace[-1][3] >= 2
        drifts[scale] = res.trace[-1][1]
    assert drifts[0.0] < 1e-11 and 2e-7 < drifts[1e-6] < 2e-5, drifts


# ----------------------------------------------------------------------------- the residual check
@pytest.mark.parametrize("corrupt, rebuilt", [(1 + 1e-6, False), (0.5, True)])
def test_residual_check_repairs_a_corrupted_inverse(case, corrupt, rebuilt):
    """An initial inverse scaled by ``corrupt`` and no scheduled rebuild: with the residual check
    after every event, F stays at round-off of a fresh solve; a small corruption is refined away
    (no rebuild), a gross one (refinement contracts by 1/2 a step, three steps leave 1/8) makes
    the check rebuild the inverse.  Control: the same run without the check is off in F."""
    p, op = case
    att, site, P = _start(p, op)
    checked = sr.run_from_state(p, op, att, site, 0.0, U_MAX, P0=P * corrupt, refactor_every=NEVER, check_every=1)
    err = _F_errors(p, op, checked)
    assert len(err) >= 40 and err.max() <= 1e-9, err.max()
    assert (checked.trace[-1][3] >= 1) == rebuilt, checked.trace
    unchecked = sr.run_from_state(p, op, att, site, 0.0, U_MAX, P0=P * corrupt, refactor_every=NEVER,
                                  check_every=NEVER)
    assert unchecked.trace[-1][3] == 0
    assert _F_errors(p, op, unchecked).max() > 1e-3 * abs(corrupt - 1), "the corruption did not show"


# ----------------------------------------------------------------------------- force balance
def test_force_balance_sees_a_perturbed_reaction(case):
    """invariants() on a real trajectory: clean, then with one event's reaction, or its force, off by
    1e-8 relative (10x the tolerance): reported, naming that event."""
    p, op = case
    tr = simulate(p, operator=op, seed=0, u_max=U_MAX)
    m, bad = sr.invariants(p, tr, op, floor_factor=sr.FB_FLOOR)
    assert not bad and m["force_balance"] < 1e-10, (bad, m)
    e = len(tr.ev_u) // 2
    for field in ("ev_F_reaction", "ev_F_after"):
        orig = getattr(tr, field).copy()
        arr = getattr(tr, field)
        arr[e] += 1e-8 * max(abs(orig[e]), p.f_b)
        m, bad = sr.invariants(p, tr, op, floor_factor=sr.FB_FLOOR)
        arr[:] = orig
        assert any(b.startswith(f"force balance: event {e} ") for b in bad), (field, bad)


def test_replay_and_strip_checks_see_a_perturbed_force(case):
    """The fresh-solve replay (replay_check) and the full-strip check (strip_check): a force off by
    1e-8 relative in one sampled event is reported above their 1e-9 tolerance; the clean log is not."""
    p, op = case
    tr = simulate(p, operator=op, seed=0, u_max=U_MAX)
    strip = O.Strip(p)
    assert sr.replay_check(p, tr, op)[0] <= 1e-9 and sr.strip_check(p, tr, strip) <= 1e-9
    e = len(tr.ev_u) - 1  # both always check the last event
    tr.ev_F_after[e] += 1e-8 * max(abs(tr.ev_F_after[e]), p.f_b)
    assert sr.replay_check(p, tr, op)[0] > 5e-9
    assert sr.strip_check(p, tr, strip) > 5e-9
