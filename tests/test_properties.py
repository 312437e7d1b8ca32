"""Property-based tests (hypothesis) of the engines on random small problems (stability under random input).

* ``exact`` against ``naive`` with k_on0 = 0 (a deterministic curve): the same springs break in the
  same order, and each break of ``naive`` (the paper's stepped scheme, full FE solve per state) comes
  within one grip step after the exact one: u_exact <= u_naive <= u_exact + V dt.
* ``stepped`` against ``naive`` with k_on0 > 0 and the same seed: they share the random stream, so
  the event sequences (kind, spring, site) are identical and u, F agree to round-off.  Naive shares
  the kinetics too (attach_rates, pending_avalanche, the breaking law), so this is an oracle for the
  linear algebra (condensation, low-rank updates) only; the kinetics are checked against
  tests/kinetics_reference.py.

Draws are derandomized (the same examples on every run, so a CI failure can be reproduced).
"""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from frontpile import make_params
from frontpile.simulate import default_dt, simulate

PROPS = settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow],
                 derandomize=True, print_blob=True)


def log_uniform(lo, hi):
    return st.floats(np.log10(lo), np.log10(hi)).map(lambda x: float(10.0**x))


@st.composite
def small_problems(draw):
    return {
        "L": 10.0 * draw(st.integers(3, 8)),
        "H": 10.0 * draw(st.integers(1, 4)),
        "E": draw(log_uniform(0.5, 50.0)),
        "k": draw(log_uniform(0.03, 3.0)),
        "f_b": draw(log_uniform(1.0, 100.0)),
        "nu": draw(st.sampled_from([0.0, 0.3, 0.45])),
        "plane": draw(st.sampled_from(["stress", "strain"])),
    }


def _describe(a, b):
    n = max(len(a.ev_u), len(b.ev_u))
    rows = []
    for e in range(min(n, 40)):
        ra = (a.ev_spring[e], round(float(a.ev_u[e]), 6)) if e < len(a.ev_u) else None
        rb = (b.ev_spring[e], round(float(b.ev_u[e]), 6)) if e < len(b.ev_u) else None
        rows.append(f"{e}: {ra} {rb}")
    return "\n".join(rows)


@PROPS
@given(over=small_problems(), step=st.sampled_from([0.01, 0.05]))
def test_exact_vs_naive_same_break_sequence_within_one_step(over, step):
    p = make_params({**over, "k_on0": 0.0})
    # generous u_max: the exact engine costs ~ u_max / d cheap iterations; it stops when all broke
    u_big = 10.0 * (p.f_b / p.k + p.f_b * p.L / (p.E * p.H)) + 10 * p.d
    ex = simulate(p, engine="exact", u_max=u_big)
    assert len(ex.ev_u) == p.n_springs and ex.ev_n_attached[-1] == 0, "exact: not every spring broke"
    dt = step * p.d / p.V  # grip step V dt = step * d
    du = p.V * dt
    nv = simulate(p, engine="naive", dt=dt, u_max=float(ex.ev_u[-1]) + 3 * du)
    assert np.array_equal(ex.ev_spring, nv.ev_spring), _describe(ex, nv)
    assert np.all(ex.ev_kind == 1) and np.all(nv.ev_kind == 1)
    tol = 1e-9 * max(1.0, float(ex.ev_u[-1]))
    lag = nv.ev_u - ex.ev_u
    assert np.all(lag >= -tol) and np.all(lag <= du + tol), (lag.min(), lag.max(), du, _describe(ex, nv))


@PROPS
@given(over=small_problems(), k_on0=log_uniform(0.3, 300.0), seed=st.integers(0, 2**20),
       breaking=st.sampled_from(["threshold", "bell"]))
def test_stepped_vs_naive_identical_events_same_seed(over, k_on0, seed, breaking):
    p = make_params({**over, "k_on0": k_on0, "breaking": breaking})
    u_max = 2.0 * p.f_b / p.k + p.L
    dt = max(default_dt(p), u_max / (1500 * p.V))  # at most ~1500 steps of the pure-Python oracle
    st_ = simulate(p, engine="stepped", dt=dt, seed=seed, u_max=u_max)
    nv = simulate(p, engine="naive", dt=dt, seed=seed, u_max=u_max)
    assert len(st_.ev_u) == len(nv.ev_u), _describe(st_, nv)
    assert np.array_equal(st_.ev_kind, nv.ev_kind)
    assert np.array_equal(st_.ev_spring, nv.ev_spring), _describe(st_, nv)
    assert np.array_equal(st_.ev_site, nv.ev_site)
    assert np.allclose(st_.ev_u, nv.ev_u, rtol=0, atol=1e-9 * max(1.0, u_max))
    scale = max(p.f_b, float(np.abs(nv.ev_F_after).max(initial=0.0)))
    assert np.allclose(st_.ev_F_after, nv.ev_F_after, rtol=0, atol=1e-8 * scale)
    assert np.array_equal(st_.ev_n_attached, nv.ev_n_attached)
