"""Tests of frontpile.analysis: curve averages, Phase 4, stick-slip peaks, F_S, fronts, size fit."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from frontpile.analysis import (
    PEAK_COLUMNS,
    TAIL_GAP,
    count_fronts,
    default_prominence,
    find_fronts,
    find_peaks_F,
    fit_shear_off_vs_L,
    front_decay_length,
    mean_over_u,
    phase4_onset,
    phase4_peak_summary,
    shear_off,
    trajectory_stats,
)

FAST = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


# --------------------------------------------------------------------------------------------------
# mean_over_u
# --------------------------------------------------------------------------------------------------
def test_mean_over_u_hand_example_with_jump_and_partial_segments():
    u = [0.0, 1.0, 1.0, 3.0]
    F = [0.0, 2.0, 5.0, 1.0]
    # whole: ramp 0->2 on [0, 1] (area 1), jump, ramp 5->1 on [1, 3] (area 6)
    assert mean_over_u(u, F) == pytest.approx(7.0 / 3.0, rel=1e-14)
    # [0.5, 2]: F(0.5) = 1, F(1-) = 2 -> 0.75; F(1+) = 5, F(2) = 3 -> 4
    assert mean_over_u(u, F, 0.5, 2.0) == pytest.approx(4.75 / 1.5, rel=1e-14)
    # window inside one segment: linear -> value at the midpoint
    assert mean_over_u(u, F, 1.5, 2.5) == pytest.approx(3.0, rel=1e-14)
    # window ending exactly at the jump only sees the left branch
    assert mean_over_u(u, F, 0.0, 1.0) == pytest.approx(1.0, rel=1e-14)
    assert mean_over_u(u, F, 1.0, 3.0) == pytest.approx(3.0, rel=1e-14)


def test_mean_over_u_degenerate_and_errors():
    u, F = [0.0, 1.0, 2.0], [1.0, 3.0, 1.0]
    assert np.isnan(mean_over_u(u, F, 1.0, 1.0))
    assert np.isnan(mean_over_u(u, F, np.nan, 2.0))
    with pytest.raises(ValueError):
        mean_over_u(u, F, -0.1, 1.0)
    with pytest.raises(ValueError):
        mean_over_u(u, F, 0.0, 2.5)
    with pytest.raises(ValueError):
        mean_over_u(u, F, 1.5, 1.0)
    with pytest.raises(ValueError):
        mean_over_u([0.0, 2.0, 1.0], F)


@st.composite
def step_curves(draw):
    """Piecewise-constant F with jumps (two samples per jump) and a window [a, b]."""
    n = draw(st.integers(1, 8))
    widths = np.array(draw(st.lists(st.floats(0.1, 5.0), min_size=n, max_size=n)))
    levels = np.array(draw(st.lists(st.floats(-50.0, 50.0), min_size=n, max_size=n)))
    edges = np.concatenate([[0.0], np.cumsum(widths)])
    u = np.repeat(edges, 2)[1:-1]  # e0, e1, e1, e2, e2, ..., en
    F = np.repeat(levels, 2)
    ta, tb = sorted(draw(st.tuples(st.floats(0, 1), st.floats(0, 1))))
    a, b = edges[-1] * ta, edges[-1] * tb
    return u, F, edges, levels, a, b


@FAST
@given(step_curves())
def test_mean_over_u_exact_for_step_functions(curve):
    u, F, edges, levels, a, b = curve
    assume(b - a >= 1e-9)
    overlap = np.clip(np.minimum(edges[1:], b) - np.maximum(edges[:-1], a), 0.0, None)
    expected = np.sum(levels * overlap) / (b - a)
    assert mean_over_u(u, F, a, b) == pytest.approx(expected, rel=1e-9, abs=1e-9)


@FAST
@given(
    st.floats(-10, 10),
    st.floats(-10, 10),
    st.lists(st.floats(0.0, 10.0), min_size=2, max_size=12),
    st.floats(0, 1),
    st.floats(0, 1),
)
def test_mean_over_u_exact_for_linear_function(alpha, beta, pts, ta, tb):
    u = np.sort(np.array(pts))
    assume(u[-1] - u[0] >= 1e-6)
    a, b = sorted((u[0] + ta * (u[-1] - u[0]), u[0] + tb * (u[-1] - u[0])))
    assume(b - a >= 1e-9)
    F = alpha * u + beta
    assert mean_over_u(u, F, a, b) == pytest.approx(alpha * (a + b) / 2 + beta, rel=1e-9, abs=1e-8)


@FAST
@given(step_curves(), st.floats(0, 1))
def test_mean_over_u_is_additive(curve, tc):
    u, F, _, _, a, b = curve
    F = F + np.linspace(0.0, 3.0, F.size)  # make it genuinely piecewise linear
    c = a + tc * (b - a)
    assume(min(c - a, b - c) >= 1e-9)
    whole = mean_over_u(u, F, a, b) * (b - a)
    parts = mean_over_u(u, F, a, c) * (c - a) + mean_over_u(u, F, c, b) * (b - c)
    assert whole == pytest.approx(parts, rel=1e-9, abs=1e-9)


# --------------------------------------------------------------------------------------------------
# phase4_onset
# --------------------------------------------------------------------------------------------------
def test_phase4_onset_examples():
    ev_u = [1.0, 2.0, 2.5, 3.0, 4.0]
    assert phase4_onset(ev_u, ["break", "attach", "break", "break", "break"], [0, 0, 1, 0, 2], [0, 1]) == 2.5
    assert phase4_onset(ev_u, [1, 2, 1, 1, 1], [0, 0, 1, 0, 2], [0, 1, 2]) == 4.0
    # attachments never count, a spring not in `original` never matters
    assert np.isnan(phase4_onset(ev_u, [1, 2, 2, 1, 1], [0, 1, 1, 0, 2], [0, 1]))
    assert np.isnan(phase4_onset([], [], [], [0]))
    assert phase4_onset([], [], [], []) == 0.0
    with pytest.raises(ValueError):
        phase4_onset([1.0], ["snap"], [0], [0])


@st.composite
def event_logs(draw):
    n = draw(st.integers(1, 8))
    original = draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=n, unique=True))
    m = draw(st.integers(0, 40))
    du = draw(st.lists(st.sampled_from([0.0, 0.1, 0.5, 1.0, 2.3]), min_size=m, max_size=m))
    ev_u = np.cumsum(du)
    kinds = draw(st.lists(st.sampled_from([1, 2]), min_size=m, max_size=m))
    springs = draw(st.lists(st.integers(0, n - 1), min_size=m, max_size=m))
    as_str = draw(st.booleans())
    ev_kind = [{1: "break", 2: "attach"}[k] for k in kinds] if as_str else kinds
    return ev_u, ev_kind, np.array(springs, dtype=int), original, kinds


@FAST
@given(event_logs())
def test_phase4_onset_is_first_u_with_all_original_broken(log):
    ev_u, ev_kind, springs, original, kinds = log
    # reference: walk the log in time order
    broken, expected = set(), np.nan
    for u, k, s in zip(ev_u, kinds, springs):
        if k == 1:
            broken.add(int(s))
        if set(original) <= broken:
            expected = u
            break
    got = phase4_onset(ev_u, ev_kind, springs, np.array(original))
    if np.isnan(expected):
        assert np.isnan(got)
    else:
        assert got == expected
        # equivalently: max over original springs of the first break time
        firsts = [min(u for u, k, s in zip(ev_u, kinds, springs) if k == 1 and s == i) for i in original]
        assert got == max(firsts)


# --------------------------------------------------------------------------------------------------
# find_peaks_F
# --------------------------------------------------------------------------------------------------
def test_find_peaks_saw_tooth_with_vertical_slips():
    u = [0.0, 1.0, 1.0, 2.0, 2.0, 3.5, 3.5, 4.0]
    F = [0.0, 10.0, 2.0, 8.0, 1.0, 9.0, 0.0, 1.0]
    t = find_peaks_F(u, F, prominence=1.0, u_phase4=2.0)
    assert tuple(t.columns) == PEAK_COLUMNS
    np.testing.assert_array_equal(t["u_peak"], [1.0, 2.0, 3.5])
    np.testing.assert_array_equal(t["F_peak"], [10.0, 8.0, 9.0])
    np.testing.assert_array_equal(t["drop"], [8.0, 7.0, 9.0])
    np.testing.assert_array_equal(t["stick_length"], [1.0, 1.0, 1.5])
    np.testing.assert_array_equal(t["recurrence"], [np.nan, 1.0, 1.5])
    np.testing.assert_array_equal(t["phase4"], [False, True, True])


def test_find_peaks_stick_starts_at_end_of_zero_force_plateau():
    # slip to 0 at u = 1, slides at F = 0 until u = 3, loads again to 6 at u = 5
    u = [0.0, 1.0, 1.0, 3.0, 5.0, 5.0, 6.0]
    F = [0.0, 7.0, 0.0, 0.0, 6.0, 0.0, 0.0]
    t = find_peaks_F(u, F, prominence=1.0)
    np.testing.assert_array_equal(t["u_peak"], [1.0, 5.0])
    np.testing.assert_array_equal(t["stick_length"], [1.0, 2.0])
    np.testing.assert_array_equal(t["recurrence"], [np.nan, 4.0])
    assert not t["phase4"].any()  # u_phase4 = NaN by default


def test_find_peaks_at_upper_sample_of_upward_jump():
    # an attachment jump 2 -> 10 at u = 1, then unloading to 0
    t = find_peaks_F([0.0, 1.0, 1.0, 2.0, 3.0], [0.0, 2.0, 10.0, 4.0, 0.0], prominence=1.0)
    assert t[["u_peak", "F_peak", "drop", "stick_length"]].values.tolist() == [[1.0, 10.0, 10.0, 1.0]]


def test_find_peaks_duplicate_samples_and_plateau():
    # exact duplicate sample at the top (an event that did not change F) -> one peak
    t = find_peaks_F([0.0, 2.0, 2.0, 2.0, 3.0], [0.0, 6.0, 6.0, 1.0, 1.5], prominence=1.0)
    assert t[["u_peak", "F_peak", "drop"]].values.tolist() == [[2.0, 6.0, 5.0]]
    # flat top held from u = 1 to u = 2, then a vertical slip: one peak at the left edge
    t = find_peaks_F([0.0, 1.0, 1.5, 2.0, 2.0, 3.0], [0.0, 5.0, 5.0, 5.0, 0.0, 1.0], prominence=1.0)
    assert t[["u_peak", "F_peak", "drop", "stick_length"]].values.tolist() == [[1.0, 5.0, 5.0, 1.0]]
    # the same plateau made of a kink sample and a jump sample at the same value
    t = find_peaks_F([0.0, 1.0, 1.0, 2.0, 2.0, 3.0], [0.0, 5.0, 5.0, 5.0, 0.0, 1.0], prominence=1.0)
    assert t["u_peak"].tolist() == [1.0]


def test_find_peaks_small_slips_are_not_peaks():
    # peak 10 at u = 1 is followed by a slip of only 0.5 before the curve rises to 12
    u = [0.0, 1.0, 1.0, 2.0, 2.0, 3.0]
    F = [0.0, 10.0, 9.5, 12.0, 0.0, 0.2]
    t = find_peaks_F(u, F, prominence=1.0)
    assert t["u_peak"].tolist() == [2.0]
    assert t["stick_length"].tolist() == [2.0]
    # the same slip counts with a smaller threshold
    t = find_peaks_F(u, F, prominence=0.4)
    assert t["u_peak"].tolist() == [1.0, 2.0]
    np.testing.assert_allclose(t["drop"], [0.5, 12.0])
    # no peak: monotone curve, and the last sample is never a peak
    assert len(find_peaks_F([0.0, 1.0, 2.0], [0.0, 1.0, 5.0], prominence=1.0)) == 0
    assert list(find_peaks_F([0.0, 1.0], [0.0, 5.0], 1.0).columns) == list(PEAK_COLUMNS)
    with pytest.raises(ValueError):
        find_peaks_F([0.0, 1.0, 2.0], [0.0, 1.0, 0.0], prominence=0.0)


def _scipy_peaks(x, prominence):
    from scipy import signal

    _, props = signal.find_peaks(x, prominence=prominence, plateau_size=1)
    return props["left_edges"], props["prominences"]


@pytest.mark.parametrize("levels", [3, 6, 1000])
def test_prominent_peaks_equal_scipy_find_peaks(levels):
    """Our peak finder against scipy.signal.find_peaks: few levels make ties, plateaus at the ends,
    peaks of equal height on both sides and zero-prominence candidates common."""
    from frontpile.analysis.prominence import prominent_peaks

    rng = np.random.default_rng(levels)
    n_peaks = 0
    for _ in range(400):
        x = rng.integers(0, levels, size=int(rng.integers(0, 40))).astype(float)
        for threshold in (0.5, 1.0, 2.0, levels / 2):
            left, prom = prominent_peaks(x, threshold)
            ref_left, ref_prom = _scipy_peaks(x, threshold)
            np.testing.assert_array_equal(left, ref_left)
            np.testing.assert_array_equal(prom, ref_prom)
            n_peaks += left.size
    assert n_peaks > 1000  # the cases do have peaks


def test_prominent_peaks_equal_scipy_on_a_trajectory():
    from frontpile import make_params
    from frontpile.analysis.prominence import prominent_peaks
    from frontpile.simulate import simulate

    p = make_params({"k_on0": 3.0})
    u, F, _ = simulate(p, seed=2, u_max=1.4 * p.L).polyline()
    for threshold in (0.01 * p.F0T, 0.1 * p.F0T):
        left, prom = prominent_peaks(F, threshold)
        ref_left, ref_prom = _scipy_peaks(F, threshold)
        assert left.size > 5
        np.testing.assert_array_equal(left, ref_left)
        np.testing.assert_array_equal(prom, ref_prom)
    with pytest.raises(ValueError, match="one-dimensional"):
        prominent_peaks(np.zeros((3, 3)), 1.0)


def test_default_prominence():
    assert default_prominence(130.0) == pytest.approx(13.0)


@st.composite
def saw_tooth(draw):
    """Stick-slip curve with known peaks: rises with small wiggles and upward jumps (< p/5), slips
    (vertical, two-step avalanche or steep) of >> p, optional zero-slope holds after slips."""
    p = draw(st.sampled_from([0.5, 1.0, 3.0]))
    n_teeth = draw(st.integers(1, 7))
    fl = lambda lo, hi: draw(st.floats(lo, hi, allow_nan=False))  # noqa: E731
    u_list, F_list = [0.0], [0.0]
    expect = []
    F_min, u_start, first = 0.0, 0.0, True
    for _ in range(n_teeth):
        rise, stick = fl(10, 30) * p, fl(0.5, 5.0)
        F_peak, u_peak = F_min + rise, u_start + stick
        m = draw(st.integers(0, 4))
        ts = sorted(draw(st.lists(st.floats(0.05, 0.95), min_size=m, max_size=m, unique=True)))
        for t in ts:
            Fi = F_min + rise * t + fl(-0.2, 0.2) * p
            u_list.append(u_start + stick * t)
            F_list.append(Fi)
            if draw(st.booleans()):  # small upward jump (an attachment)
                u_list.append(u_start + stick * t)
                F_list.append(Fi + fl(0.0, 0.2) * p)
        u_list.append(u_peak)
        F_list.append(F_peak)
        if draw(st.booleans()):  # event at the peak that does not change F
            u_list.append(u_peak)
            F_list.append(F_peak)
        drop = fl(10, 30) * p
        F_min = F_peak - drop
        kind = draw(st.sampled_from(["vertical", "avalanche", "steep"]))
        if kind == "vertical":
            u_end = u_peak
            u_list.append(u_peak)
            F_list.append(F_min)
        elif kind == "avalanche":
            e = fl(0.01, 0.1)
            u_end = u_peak + e
            mid = F_peak - 0.5 * drop
            u_list += [u_peak, u_end, u_end]
            F_list += [mid, mid - 0.1 * drop, F_min]
        else:
            u_end = u_peak + fl(0.01, 0.1)
            u_list.append(u_end)
            F_list.append(F_min)
        hold = draw(st.sampled_from([0.0, 0.0, 0.7, 2.0]))
        if hold:
            u_list.append(u_end + hold)
            F_list.append(F_min)
        expect.append(
            dict(u_peak=u_peak, F_peak=F_peak, drop=drop, stick=(u_peak if first else u_peak - u_stick0))  # noqa: F821 (set at the end of the first pass)
        )
        first = False
        u_stick0 = u_end + hold
        u_start = u_stick0
    u_list.append(u_start + 1.0)
    F_list.append(F_min + fl(0.0, 0.5) * p)
    u4 = fl(0.0, 1.0) * u_list[-1]
    return np.array(u_list), np.array(F_list), p, pd.DataFrame(expect), u4


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(saw_tooth())
def test_find_peaks_recovers_generated_saw_tooth(curve):
    u, F, p, expect, u4 = curve
    t = find_peaks_F(u, F, prominence=p, u_phase4=u4)
    assert len(t) == len(expect)
    np.testing.assert_allclose(t["u_peak"], expect["u_peak"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(t["F_peak"], expect["F_peak"], rtol=1e-12)
    np.testing.assert_allclose(t["drop"], expect["drop"], rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(t["stick_length"], expect["stick"], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(t["recurrence"].iloc[1:], np.diff(expect["u_peak"]), atol=1e-12)
    np.testing.assert_array_equal(t["phase4"], expect["u_peak"] >= u4)
    assert (t["drop"] >= p).all() and (t["prominence"] >= p).all()


def test_trajectory_stats():
    u = np.array([0.0, 1.0, 1.0, 2.0, 2.0, 3.5, 3.5, 4.0])
    F = np.array([0.0, 10.0, 2.0, 8.0, 1.0, 9.0, 0.0, 1.0])
    s = trajectory_stats(u, F, prominence=1.0, u_phase4=2.0)
    assert s["F_s"] == 9.0 and s["F_S_traj"] == 8.5 and s["n_peaks_phase4"] == 2
    assert s["n_peaks"] == 3 and s["F_max"] == 10.0
    # Phase 4 is [2, 4]: ramp 1 -> 9 over 1.5 (area 7.5), ramp 0 -> 1 over 0.5 (area 0.25)
    assert s["F_mean"] == pytest.approx((7.5 + 0.25) / 2.0, rel=1e-14)
    assert s["F_mean_all"] == pytest.approx(mean_over_u(u, F), rel=1e-14)
    s = trajectory_stats(u, F, prominence=1.0, u_phase4=np.nan)
    assert np.isnan(s["F_s"]) and np.isnan(s["F_S_traj"]) and np.isnan(s["F_mean"])
    assert s["n_peaks_phase4"] == 0 and s["F_max"] == 10.0


# --------------------------------------------------------------------------------------------------
# shear_off
# --------------------------------------------------------------------------------------------------
def synthetic_peaks(seed: int, n_traj: int = 100, mu: float = 300.0, sigma: float = 40.0):
    rng = np.random.default_rng(seed)
    rows = []
    for tr in range(n_traj):
        n4 = rng.integers(1, 11)
        rows += [dict(traj=tr, F_peak=400.0 + 50 * tr / n_traj, phase4=False)]  # a Phase-2 peak
        rows += [dict(traj=tr, F_peak=v, phase4=True) for v in rng.normal(mu, sigma, n4)]
    return pd.DataFrame(rows)


def test_shear_off_pooled_mean_ci_and_per_trajectory_max():
    peaks = synthetic_peaks(seed=0)
    peaks = pd.concat([peaks, pd.DataFrame([dict(traj=999, F_peak=500.0, phase4=False)])])
    res = shear_off(peaks, rng=1)
    p4 = peaks[peaks["phase4"]]
    assert res["F_S"] == pytest.approx(p4["F_peak"].mean(), rel=1e-12)
    assert res["n_traj"] == 100 and res["n_traj_excluded"] == 1 and res["n_peaks"] == len(p4)
    assert res["F_S_lo"] < 300.0 < res["F_S_hi"]
    per = phase4_peak_summary(peaks)
    np.testing.assert_allclose(per["F_s"], p4.groupby("traj")["F_peak"].max().to_numpy())
    assert res["F_s_mean"] == pytest.approx(per["F_s"].mean(), rel=1e-12)
    assert res["F_s_lo"] < res["F_s_mean"] < res["F_s_hi"]
    # reproducible with a seed
    again = shear_off(peaks, rng=1)
    assert again["F_S_lo"] == res["F_S_lo"] and again["F_s_hi"] == res["F_s_hi"]


def test_shear_off_ci_coverage():
    # nominal 95 %: over 40 independent samples expect about 38 hits; 33 is ~3 sigma below
    hits = 0
    for seed in range(100, 140):
        res = shear_off(synthetic_peaks(seed=seed, n_traj=40), rng=seed, n_resamples=999)
        hits += res["F_S_lo"] < 300.0 < res["F_S_hi"]
    assert hits >= 33


def test_shear_off_resamples_trajectories_not_peaks():
    # 30 trajectories, each 40 identical peaks: the spread is between trajectories only
    rng = np.random.default_rng(3)
    levels = rng.normal(100.0, 10.0, 30)
    peaks = pd.DataFrame(
        [dict(traj=t, F_peak=v, phase4=True) for t, v in enumerate(levels) for _ in range(40)]
    )
    res = shear_off(peaks, rng=0, n_resamples=2000)
    width = res["F_S_hi"] - res["F_S_lo"]
    by_traj = 2 * 1.96 * levels.std(ddof=1) / np.sqrt(30)  # ~7
    assert 0.6 * by_traj < width < 1.5 * by_traj  # resampling peaks would give ~by_traj / 6


def test_shear_off_by_groups_and_degenerate_cases():
    a = synthetic_peaks(seed=1, n_traj=20, mu=200.0).assign(L=300.0)
    b = synthetic_peaks(seed=2, n_traj=20, mu=400.0).assign(L=600.0)
    res = shear_off(pd.concat([a, b]), by="L", rng=0, n_resamples=999)
    assert list(res["L"]) == [300.0, 600.0]
    assert res["F_S"].tolist() == pytest.approx(
        [a.loc[a.phase4, "F_peak"].mean(), b.loc[b.phase4, "F_peak"].mean()], rel=1e-12
    )
    assert (res["F_S_lo"] < res["F_S"]).all() and (res["F_S"] < res["F_S_hi"]).all()
    one = shear_off(pd.DataFrame(dict(traj=[0, 0], F_peak=[5.0, 7.0], phase4=[True, True])))
    assert one["F_S"] == 6.0 and one["F_s_mean"] == 7.0 and np.isnan(one["F_S_lo"])
    const = shear_off(pd.DataFrame(dict(traj=[0, 1, 2], F_peak=[5.0] * 3, phase4=[True] * 3)))
    assert const["F_S_lo"] == const["F_S_hi"] == 5.0


# --------------------------------------------------------------------------------------------------
# fit_shear_off_vs_L
# --------------------------------------------------------------------------------------------------
def test_fit_recovers_exact_line():
    d, F0T = 10.0, 129.0
    L = np.array([300.0, 600.0, 900.0, 1200.0, 1500.0])
    F_S = F0T * (0.0073 * L / d + 0.8)
    fit = fit_shear_off_vs_L(L, F_S, F0T, d)
    assert fit["slope"] == pytest.approx(0.0073, rel=1e-10)
    assert fit["intercept"] == pytest.approx(0.8, rel=1e-10)
    assert fit["r"] == pytest.approx(1.0) and fit["stderr"] == pytest.approx(0.0, abs=1e-12)
    assert fit["front_size_d"] == pytest.approx(1 / 0.0073, rel=1e-10)
    assert fit["n"] == 5


def test_fit_noisy_line_within_stderr_and_drops_nan():
    rng = np.random.default_rng(11)
    d, F0T = 10.0, 129.0
    L = np.repeat([300.0, 600.0, 900.0, 1200.0, 1500.0], 4)
    F_S = F0T * (0.0037 * L / d + 1.1 + rng.normal(0, 0.02, L.size))
    F_S[0] = np.nan
    fit = fit_shear_off_vs_L(L, F_S, F0T, d)
    assert fit["n"] == L.size - 1
    assert abs(fit["slope"] - 0.0037) < 4 * fit["stderr"]
    assert abs(fit["intercept"] - 1.1) < 4 * fit["intercept_stderr"]
    with pytest.raises(ValueError):
        fit_shear_off_vs_L([300.0, 300.0], [1.0, 2.0], F0T, d)


# --------------------------------------------------------------------------------------------------
# fronts
# --------------------------------------------------------------------------------------------------
F_B = 10.0
D = 10.0


def kendall(n=151, tip=100, l=13.0):
    """Single Kendall-like front: f = f_b exp(-(x_tip - x) / l) behind the tip, detached ahead."""
    x = D * np.arange(n)
    x_tip = D * tip
    f = np.where(x <= x_tip, F_B * np.exp(-(x_tip - x) / (l * D)), 0.0)
    return x, f, x <= x_tip


def piled(widths, gaps, ls, tips=None, lead=5, noise=0.0, seed=0):
    """Fronts facing +x, each a block of w springs with an exponential tail (decay length l springs)
    and its tip at the right end, followed by a gap of detached springs."""
    rng = np.random.default_rng(seed)
    tips = [1.0] * len(widths) if tips is None else tips
    f = [np.zeros(lead)]
    att = [np.zeros(lead, bool)]
    for w, g, l, ft in zip(widths, gaps, ls, tips):
        f.append(F_B * ft * np.exp(-(w - 1 - np.arange(w)) / l))
        att.append(np.ones(w, bool))
        f.append(np.zeros(g))
        att.append(np.zeros(g, bool))
    f = np.concatenate(f)
    att = np.concatenate(att)
    f = f + noise * F_B * rng.uniform(-1, 1, f.size) * att
    return D * np.arange(f.size), f, att


def test_single_kendall_front():
    x, f, att = kendall()
    fr = find_fronts(x, f, att, F_B)
    assert len(fr) == 1
    row = fr.iloc[0]
    assert row["x_tip"] == 1000.0 and row["direction"] == 1 and row["f_tip"] == F_B
    assert row["n_tail"] == int(np.floor(13.0 * np.log(5.0)))  # springs with f >= 0.2 f_b
    assert row["i_last"] == 100 and row["i_first"] == 100 - int(np.floor(13.0 * np.log(20.0)))
    assert row["force_sum"] == pytest.approx(f[int(row["i_first"]) : 101].sum())
    # ahead zone attached but unloaded, signed (negative) forces, reversed and shuffled order
    assert count_fronts(x, f, None, F_B) == 1
    assert count_fronts(x, -f, att, F_B) == 1
    mirrored = find_fronts(-x, f, att, F_B)
    assert len(mirrored) == 1 and mirrored["direction"].iloc[0] == -1
    perm = np.random.default_rng(0).permutation(x.size)
    assert count_fronts(x[perm], f[perm], att[perm], F_B) == 1


def test_front_decay_length_recovers_the_tail_of_the_largest_front():
    x, f, att = kendall(l=13.0)
    assert front_decay_length(x, f, att, F_B) == pytest.approx(13.0 * D, rel=1e-9)
    assert front_decay_length(-x, f, att, F_B) == pytest.approx(13.0 * D, rel=1e-9)  # facing -x
    # two fronts: the one with the larger load (longer tail) is measured
    x2, f2, att2 = piled([40, 90], [10, 10], [4.0, 20.0])
    assert front_decay_length(x2, f2, att2, F_B) == pytest.approx(20.0 * D, rel=1e-9)
    assert np.isnan(front_decay_length(x, np.full(x.size, 0.3 * F_B), att, F_B))  # no front
    # a precomputed fronts table of the same arrays gives the same length
    fr = find_fronts(x2, f2, att2, F_B, extent_fraction=0.01)
    assert front_decay_length(x2, f2, att2, F_B, fronts=fr) == front_decay_length(x2, f2, att2, F_B)


def test_front_at_interface_end():
    x, f, att = kendall(n=101, tip=100)
    assert count_fronts(x, f, att, F_B) == 1
    assert count_fronts(x, f, att, F_B, ends_detached=False) == 0


def test_a_tail_dotted_with_detached_springs_is_one_front():
    """Re-attachment leaves single detached springs in a front's tail: read across (max_gap), the
    front keeps its tip and its whole extent; spring by spring (max_gap=0) the tail is cut short."""
    x, f, att = kendall(l=15.0)
    clean = find_fronts(x, f, att, F_B).iloc[0]
    dotted = att.copy()
    dotted[100 - 2 :: -4] = False  # every fourth spring behind the tip (tip and its neighbour kept)
    fr = find_fronts(x, f, dotted, F_B)
    assert len(fr) == 1 and fr["x_tip"].iloc[0] == clean["x_tip"]
    assert fr["x_first"].iloc[0] == pytest.approx(clean["x_first"], abs=D)
    assert fr["n_springs"].iloc[0] == dotted[int(fr["i_first"].iloc[0]) : 101].sum()
    raw = find_fronts(x, f, dotted, F_B, max_gap=0, envelope=0)
    assert len(raw) == 0 or raw["length"].max() < 0.2 * clean["length"]


def test_freshly_attached_springs_in_a_tail_do_not_end_the_front():
    """Springs that have just re-attached carry little load: the envelope fills such dips (at most
    ``envelope`` springs wide); without it the extent stops at the first dip."""
    x, f, att = kendall(l=15.0)
    clean = find_fronts(x, f, att, F_B).iloc[0]
    low = f.copy()
    low[100 - 3 :: -5] = 0.01 * F_B
    fr = find_fronts(x, low, att, F_B)
    assert len(fr) == 1 and fr["x_first"].iloc[0] == pytest.approx(clean["x_first"], abs=2 * D)
    assert fr["force_sum"].iloc[0] < clean["force_sum"]  # the springs' own loads, not the envelope's
    raw = find_fronts(x, low, att, F_B, envelope=0)  # each dip ends a front: short pieces only
    assert len(raw) >= 1 and raw["length"].max() <= 5 * D < 0.2 * clean["length"]


def test_a_detached_run_longer_than_tail_gap_ends_the_tail():
    x, f, att = kendall(l=15.0)
    full = find_fronts(x, f, att, F_B)["i_first"].iloc[0]
    cut = att.copy()
    cut[100 - 22 : 100 - 19] = False  # three detached springs, 20 to 22 behind the tip: read across
    assert find_fronts(x, f, cut, F_B)["i_first"].iloc[0] == full
    assert find_fronts(x, f, cut, F_B, tail_gap=2)["i_first"].iloc[0] == 100 - 19
    long_cut = att.copy()
    long_cut[100 - 20 - TAIL_GAP : 100 - 19] = False  # a run longer than tail_gap ends the tail
    assert find_fronts(x, f, long_cut, F_B)["i_first"].iloc[0] == 100 - 19
    with pytest.raises(ValueError, match="tail_gap"):
        find_fronts(x, f, att, F_B, tail_gap=1)


def fig2_like(seed=0):
    """A front as the thin strip's profiles at k_on0 d / V = 0.06 draw it (Fig. 2a-b): a crack-like rise
    over 80 springs to f_b, its tail dotted with runs of 1 to 5 detached springs (broken springs stay
    detached for about 17 d of sliding), one spring at 0.75 f_b left attached two springs ahead of the
    tip, then the detached zone."""
    rng = np.random.default_rng(seed)
    n, tip = 160, 100
    x = D * np.arange(n)
    f = np.where(x <= tip * D, F_B * np.exp(-(tip * D - x) / (30.0 * D)), 0.0)
    att = x <= tip * D
    i = tip - 3
    while i > tip - 80:
        run = int(rng.integers(1, 6))
        att[i - run + 1 : i + 1] = False
        i -= run + int(rng.integers(2, 6))
    att[tip + 2], f[tip + 2] = True, 0.75 * F_B
    att[tip + 1] = False
    return x, f, att


@pytest.mark.parametrize("seed", range(5))
def test_a_fig2_like_rise_is_one_front(seed):
    """The profiles a reader sees as one crack-like rise (Fig. 2a-b): one front, its tip at the top of
    the rise, its extent over the rise; read as before (tail and edge across 2 springs, the edge test
    on the nearest spring only) it is no front at all, or one cut short."""
    x, f, att = fig2_like(seed)
    fr = find_fronts(x, f, att, F_B)
    assert len(fr) == 1
    assert fr["x_tip"].iloc[0] == 100 * D and fr["direction"].iloc[0] == 1
    assert fr["length"].iloc[0] >= 60 * D
    before = find_fronts(x, f, att, F_B, tail_gap=2, edge_springs=0)
    assert len(before) == 0 or before["length"].max() < 40 * D


def test_the_envelope_leaves_a_monotone_profile_as_it_is():
    x, f, att = kendall(l=9.0)
    pd.testing.assert_frame_equal(find_fronts(x, f, att, F_B), find_fronts(x, f, att, F_B, envelope=0, max_gap=0))
    x2, f2, att2 = piled([40, 25, 60], [3, 5, 4], [6.0, 4.0, 12.0])
    pd.testing.assert_frame_equal(find_fronts(x2, f2, att2, F_B), find_fronts(x2, f2, att2, F_B, envelope=0))


def test_steep_piled_fronts_read_as_one_through_the_envelope():
    """The envelope's price: a front whose tail rises over about ``envelope`` springs, piled without a
    gap against the one behind, fills the notch between them."""
    x, f, att = piled([6, 6], [0, 10], [3.0, 3.0], tips=[0.8125, 1.0])
    assert count_fronts(x, f, att, F_B) == 1
    assert count_fronts(x, f, att, F_B, envelope=0) == 2


@pytest.mark.parametrize("bad", [{"max_gap": -1}, {"envelope": 1.5}])
def test_front_rule_refuses_a_bad_count(bad):
    x, f, att = kendall()
    with pytest.raises(ValueError, match=next(iter(bad))):
        find_fronts(x, f, att, F_B, **bad)


@pytest.mark.parametrize("gap", [0, 2])
@pytest.mark.parametrize("sep", [8, 12, 20, 40, 80])
def test_two_fronts_at_varying_separation(gap, sep):
    l = 5.0
    x, f, att = piled([60, sep - gap], [gap, 10], [l, l])
    fr = find_fronts(x, f, att, F_B)
    assert len(fr) == 2
    np.testing.assert_array_equal(fr["i_tip"], [5 + 59, 5 + 59 + sep])
    assert (fr["direction"] == 1).all()


def test_three_fronts_with_noise_and_unequal_tips():
    x, f, att = piled([40, 25, 60], [3, 0, 4], [6.0, 4.0, 12.0], tips=[0.95, 0.8, 1.0], noise=0.02)
    assert count_fronts(x, f, att, F_B) == 3


def test_no_fronts():
    x = D * np.arange(120)
    assert count_fronts(x, np.zeros(120), np.zeros(120, bool), F_B) == 0  # all detached
    assert count_fronts(x, F_B * np.ones(120), np.zeros(120, bool), F_B) == 0  # detached -> unloaded
    assert count_fronts(x, 0.6 * F_B * np.ones(120), None, F_B) == 0  # uniform, below tip level
    assert count_fronts(x, 0.9 * F_B * np.ones(120), None, F_B) == 0  # uniform: no decay
    rng = np.random.default_rng(5)
    assert count_fronts(x, F_B * (0.3 + 0.02 * rng.standard_normal(120)), None, F_B) == 0
    lone = np.zeros(120)
    lone[60] = F_B
    assert count_fronts(x, lone, lone > 0, F_B) == 0  # a lone loaded spring


def test_close_tips_without_gap_read_as_one_front_and_merging():
    # tips 2 springs apart, no detached spring between: one front with a notch
    x, f, att = piled([60, 2], [0, 10], [5.0, 5.0])
    assert count_fronts(x, f, att, F_B) == 1
    # two resolved fronts 12 springs apart merge under min_separation
    x, f, att = piled([60, 12], [2, 10], [5.0, 5.0])
    assert count_fronts(x, f, att, F_B) == 2
    fr = find_fronts(x, f, att, F_B, min_separation=15 * D)
    assert len(fr) == 1 and fr["i_first"].iloc[0] < 64 < fr["i_last"].iloc[0]


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    st.lists(
        st.tuples(
            st.floats(5.0, 15.0),  # decay length l (springs; steeper: test_steep_piled_fronts_...)
            st.integers(0, 4),  # detached gap ahead of the tip
            st.floats(0.8, 1.0),  # tip load / f_b
            st.floats(1.6, 4.0),  # block width / l
        ),
        min_size=1,
        max_size=5,
    ),
    st.floats(0.0, 0.02),
    st.booleans(),
    st.integers(0, 2**16),
)
def test_k_separated_fronts_are_counted(spec, noise, mirror, seed):
    """Fronts piled up (with or without a detached gap) are counted one by one, where the module
    docstring says they are resolved: tails of at least about 2 envelope springs."""
    ls = [s[0] for s in spec]
    gaps = [s[1] for s in spec]
    tips = [s[2] for s in spec]
    widths = [max(5, int(np.ceil(s[3] * s[0])) + 1) for s in spec]
    x, f, att = piled(widths, gaps, ls, tips=tips, noise=noise, seed=seed)
    if mirror:
        x = -x
    assert count_fronts(x, f, att, F_B) == len(spec)


# --------------------------------------------------------------------------------------------------
# One CI method, per-point bootstrap seeds (the scene summary)
# --------------------------------------------------------------------------------------------------
def _scene_tables(points, n_traj=12, seed=0):
    """Synthetic stats and peaks tables of a scene: every model parameter, the stats columns the
    summary reads, per trajectory a few Phase-4 peaks."""
    from frontpile.params import PARAMETERS

    rng = np.random.default_rng(seed)
    stats_rows, peak_rows = [], []
    for k, point in enumerate(points):
        for tr in range(n_traj):
            stats_rows.append({"point": point, "traj": tr, **{n: s.default for n, s in PARAMETERS.items()},
                               "F0T_pN": 129.1, "F_max": rng.normal(300 + k, 20), "F_mean": rng.normal(200, 10),
                               "A_mean_nm": rng.normal(1000, 50), "u_phase4": rng.normal(150, 5),
                               "wall_s": 0.1, "n_events": 100})
            peak_rows += [{"point": point, "traj": tr, "F_peak": v, "phase4": True}
                          for v in rng.normal(250 + 10 * k, 15, rng.integers(1, 6))]
    return pd.DataFrame(stats_rows), pd.DataFrame(peak_rows)


CFG = {"confidence_level": 0.95, "n_resamples": 500, "bootstrap_seed": 0}
NO_FRONTS = pd.DataFrame({"point": pd.Series(dtype=str), "label": pd.Series(dtype=str),
                          "n_fronts": pd.Series(dtype=float), "front_length_mean_nm": pd.Series(dtype=float)})


def test_adding_a_point_leaves_the_other_summary_rows_bit_unchanged():
    from frontpile.analysis import summary_table

    st3, pk3 = _scene_tables(["a", "b", "c"])
    two = {p: {"k_on0": p} for p in ("a", "c")}
    three = {p: {"k_on0": p} for p in ("a", "b", "c")}  # "b" inserted before "c"
    s2 = summary_table("scene", two, st3[st3["point"] != "b"], pk3[pk3["point"] != "b"], NO_FRONTS, CFG)
    s3 = summary_table("scene", three, st3, pk3, NO_FRONTS, CFG)
    pd.testing.assert_frame_equal(s2.set_index("point"), s3.set_index("point").loc[["a", "c"]], check_exact=True)
    # the rows carry real intervals (not collapsed), and each statistic has its own stream
    row = s3.set_index("point").loc["c"]
    assert row["F_S_lo"] < row["F_S"] < row["F_S_hi"] and row["F_max_lo"] < row["F_max"] < row["F_max_hi"]
    # another base seed moves the intervals, not the estimates
    other = summary_table("scene", two, st3[st3["point"] != "b"], pk3[pk3["point"] != "b"], NO_FRONTS,
                          {**CFG, "bootstrap_seed": 1}).set_index("point")
    assert other.loc["c", "F_S"] == row["F_S"] and other.loc["c", "F_S_lo"] != row["F_S_lo"]


def test_summary_means_use_the_same_bca_interval_as_shear_off():
    from scipy import stats as sps

    from frontpile.analysis import METHOD, mean_ci, point_seed

    x = np.random.default_rng(5).lognormal(0, 1, 40)  # skewed: BCa and percentile differ
    m, lo, hi = mean_ci(x, 0.9, 999, rng=point_seed(0, "s", "p", "F_max"))
    ref = sps.bootstrap((x,), np.mean, method=METHOD, confidence_level=0.9, n_resamples=999,
                        rng=point_seed(0, "s", "p", "F_max")).confidence_interval
    assert METHOD == "BCa" and (lo, hi) == (ref.low, ref.high) and m == x.mean()
    wide = mean_ci(x, 0.99, 999, rng=1)
    assert wide[1] < lo and wide[2] > hi  # honours confidence_level


def test_normal_interval_follows_the_confidence_level():
    from frontpile.analysis import normal_interval, z_value

    assert z_value(0.95) == pytest.approx(1.959964, abs=1e-6)
    assert normal_interval(1.0, 0.1, 0.95) == pytest.approx((1 - 0.1959964, 1 + 0.1959964), abs=1e-6)
    assert normal_interval(1.0, 0.1, 0.5)[1] == pytest.approx(1 + 0.1 * 0.6744898, abs=1e-6)
    with pytest.raises(ValueError, match="confidence_level"):
        z_value(95)


def test_slope_table_fits_each_series():
    from frontpile.analysis import series_groups, slope_table

    L = np.array([1500.0, 3000.0, 5000.0])
    s = pd.DataFrame({"scene": "x", "H": 100.0, "L": L, "d": 10.0, "F0T_pN": 130.0, "n_run": 5,
                      "F_S": 130.0 * (1 + 0.007 * L / 10), "F_s_mean": 130.0 * (2 + 0.01 * L / 10),
                      "dU": ["spring"] * 3})
    t = slope_table(series_groups(s, {"run": ["x"]}), {100.0: 0.0073})
    assert list(t["statistic"]) == ["F_S", "F_s"] and list(t["series"]) == ["run", "run"]
    assert t["slope"].to_numpy() == pytest.approx([0.007, 0.01])
    assert t["ours_over_paper"].iloc[0] == pytest.approx(0.007 / 0.0073)


def test_trajectory_summary_means_use_the_one_rule():
    """Trajectory.summary's F_mean / A_mean are analysis.mean_over_u over [L/2, u_end]; NaN if empty."""
    from frontpile import make_params
    from frontpile.simulate import simulate

    t = simulate(make_params({"L": 300, "H": 100}), seed=1)
    u, F, n = t.polyline()
    s = t.summary()
    assert s["F_mean_pN"] == mean_over_u(u, F, 0.5 * t.params.L, t.u_end)
    assert s["A_mean_nm"] == mean_over_u(u, n * t.params.d, 0.5 * t.params.L, t.u_end)
    short = simulate(make_params({"L": 300, "H": 100}), seed=1, u_max=100.0)  # u_end < L / 2
    assert np.isnan(short.summary()["F_mean_pN"]) and np.isnan(short.summary()["A_mean_nm"])


def test_front_census_counts_fronts_per_length_and_force_per_front():
    from frontpile.analysis import CENSUS_COLUMNS, front_census

    summary = pd.DataFrame({"scene": ["s", "s"], "point": ["L~1500", "L~3000"], "breaking": ["threshold", "bell"],
                            "H": 100.0, "L": [1500.0, 3000.0], "d": 10.0, "F0T_pN": 100.0, "n_run": [2, 1]})
    fronts = pd.DataFrame({
        "scene": "s", "point": ["L~1500", "L~1500", "L~1500", "L~3000", "L~3000"],
        "label": ["profile", "profile", "early", "profile", "profile"],
        "F_pN": [200.0, 300.0, 999.0, 400.0, 400.0], "n_fronts": [1, 3, 9, 0, 2],
        "front_force_sum_pN": [100.0, 240.0, 1.0, 0.0, 300.0], "total_force_pN": [200.0, 300.0, 1.0, 400.0, 400.0],
        "front_length_mean_nm": [400.0, 200.0, 1.0, np.nan, 500.0]})
    c = front_census(fronts, summary)
    assert tuple(c.columns) == CENSUS_COLUMNS and list(c["point"]) == ["L~1500", "L~3000"]
    a, b = c.iloc[0], c.iloc[1]
    assert a["profiles"] == 2 and a["F_over_F0T"] == pytest.approx(2.5)  # the "early" snapshot is left out
    assert a["fronts_per_profile"] == 2.0 and a["fronts_per_1000d"] == pytest.approx(2.0 / 150 * 1000)
    assert a["force_per_front_over_F0T"] == pytest.approx((100.0 + 80.0) / 2 / 100.0)
    assert a["share_in_fronts"] == pytest.approx((0.5 + 0.8) / 2) and a["front_length_d"] == pytest.approx(30.0)
    assert b["force_per_front_over_F0T"] == pytest.approx(1.5)  # profiles without a front do not count
    assert b["share_in_fronts"] == pytest.approx(0.375) and b["breaking"] == "bell"
    assert front_census(fronts.iloc[:0], summary).empty


# ------------------------------------------------------------------ fit windows (size_effect)
SIZES = np.array([50.0, 75.0, 100.0, 150.0, 200.0, 300.0, 500.0])


def test_window_slopes_of_an_exactly_linear_law_are_its_slope_everywhere():
    from frontpile.analysis import WINDOW_COLUMNS, window_slopes

    d, f0 = 10.0, 130.0
    t = window_slopes(SIZES * d, f0 * (0.4 + 0.0073 * SIZES), f0, d, min_sizes=2)
    assert list(t.columns) == list(WINDOW_COLUMNS)
    n = SIZES.size
    assert len(t) == n * (n - 1) // 2  # every window of consecutive sizes, two sizes and up
    assert np.allclose(t["slope"], 0.0073, rtol=1e-10)
    assert np.allclose(t.loc[t["n_sizes"] > 2, "stderr"], 0.0, atol=1e-9)
    assert t.loc[t["n_sizes"] == 2, "stderr"].isna().all()
    assert len(window_slopes(SIZES * d, f0 * SIZES, f0, d, min_sizes=3)) == (n - 1) * (n - 2) // 2


def test_window_slopes_of_an_exact_log_law_match_the_closed_form():
    """F / F_0T = a + b ln(L / d): least squares over a window is b cov(x, ln x) / var(x); between
    neighbours it is b (ln x2 - ln x1) / (x2 - x1). Both fall with the window's position."""
    from frontpile.analysis import fit_window, window_slopes

    d, f0, b = 10.0, 130.0, 1.2
    F = f0 * (0.3 + b * np.log(SIZES))
    t = window_slopes(SIZES * d, F, f0, d, min_sizes=2)
    for r in t.itertuples():
        x = SIZES[(SIZES >= r.first_d) & (SIZES <= r.last_d)]
        expected = b * np.cov(x, np.log(x), bias=True)[0, 1] / np.var(x)
        assert r.slope == pytest.approx(expected, rel=1e-10), (r.first_d, r.last_d)
    local = t[t["n_sizes"] == 2]
    assert np.allclose(local["slope"], b * np.diff(np.log(SIZES)) / np.diff(SIZES), rtol=1e-10)
    assert (np.diff(local["slope"]) < 0).all()
    rule = fit_window(SIZES * d, F, f0, d, (50, 300))
    assert (rule["first_d"], rule["last_d"], rule["n"]) == (50.0, 300.0, 6)
    late = fit_window(SIZES * d, F, f0, d, (150, None))
    assert late["sizes"] == [150.0, 200.0, 300.0, 500.0] and late["slope"] < rule["slope"]


def test_fit_window_needs_two_sizes_inside():
    from frontpile.analysis import fit_window, in_window

    assert in_window([50, 300, 300.0000001, 500], (50, 300)).tolist() == [True, True, True, False]
    with pytest.raises(ValueError, match="two distinct"):
        fit_window([500.0, 5000.0], [1.0, 2.0], 1.0, 10.0, (100, 300))


def test_fig2b_profile_reads_as_a_front():
    """Fig. 2b's case (thin, L = 150 d, k_on0 d / V = 0.06, u = L, trajectory 0): a crack-like rise
    towards f_b over most of the attached interface, its tail dotted with detached runs of up to four
    springs and a lone spring left ahead of the tip. It is one front, its tip at the top of the rise;
    read across 2 detached springs with the edge tested on the nearest spring only, as before, it was
    none. (Its extent stops at the first wiggle of the tail above rise_tolerance: a few springs.)"""
    from frontpile.params import make_params
    from frontpile.simulate import simulate
    from frontpile.trajectory import Record

    p = make_params({"L": 1500.0, "H": 100.0, "k_on0": 0.3})
    prof = simulate(p, seed=0, u_max=1500.0, record=Record(profiles_at=(1.0,))).profiles()
    x, f, att = prof["x_nm"].to_numpy(), prof["f_pN"].to_numpy(), prof["attached"].to_numpy()
    fr = find_fronts(x, f, att, p.f_b)
    assert len(fr) == 1 and fr["f_tip"].iloc[0] >= 0.85 * p.f_b and fr["x_tip"].iloc[0] >= 0.5 * p.L
    assert count_fronts(x, f, att, p.f_b, tail_gap=2, edge_springs=0) == 0
