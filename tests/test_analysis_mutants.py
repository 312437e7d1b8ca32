"""Assertions the analysis tests lacked, each written against a mutant of the analysis modules that
they let through (benchmarks/mutation.py measures the score; docs/testing.md shows it): the
contracts that a plausible bug would break, checked exactly.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from frontpile.analysis import mean_over_u, phase4_onset


# ----------------------------------------------------------------------------- phase4
def test_phase4_onset_of_a_long_log():
    """More events than Python keeps shared small integers for: the length check compares values."""
    n = 300
    ev_u = np.linspace(0.0, 30.0, n)
    kind = np.where(np.arange(n) % 3 == 2, 2, 1)
    spring = np.arange(n) % 7
    first = [ev_u[(kind == 1) & (spring == i)].min() for i in range(7)]
    assert phase4_onset(ev_u, kind, spring, np.arange(7)) == max(first) > ev_u[6]
    with pytest.raises(ValueError, match="same length"):
        phase4_onset(ev_u, kind, spring[:-1], np.arange(7))


def test_phase4_onset_reads_kinds_stored_as_floats():
    """An event log read back from a table may hold its kinds as 1.0 / 2.0: the same onset as the
    integer and string kinds, max over the original springs of their first break."""
    ev_u = [1.0, 2.0, 2.5, 3.0, 4.0]
    spring = [0, 1, 1, 0, 2]
    kinds = [1, 2, 1, 1, 1]  # spring 1 attaches at 2.0 and breaks at 2.5
    want = max(1.0, 2.5, 4.0)
    for k in (kinds, np.asarray(kinds, float), np.asarray(kinds, np.float32),
              ["break" if x == 1 else "attach" for x in kinds]):
        assert phase4_onset(ev_u, k, spring, [0, 1, 2]) == want
    assert phase4_onset(ev_u, np.asarray(kinds, float), spring, [1]) == 2.5  # not the attachment's 2.0


def test_curve_refuses_unequal_shapes_and_any_non_finite_value():
    with pytest.raises(ValueError, match="1-D of equal length"):
        mean_over_u([0.0, 1.0, 2.0], [1.0, 2.0])
    with pytest.raises(ValueError, match="1-D of equal length"):
        mean_over_u(np.zeros((2, 2)), np.zeros((2, 2)))
    for u, F in (([0.0, 1.0, 2.0], [1.0, np.nan, 2.0]), ([0.0, np.inf, 2.0], [1.0, 2.0, 3.0])):
        with pytest.raises(ValueError, match="must be finite"):
            mean_over_u(u, F)


def test_an_empty_window_is_nan_without_a_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert np.isnan(mean_over_u([0.0, 1.0, 2.0], [1.0, 3.0, 1.0], 0.5, 0.5))


# ----------------------------------------------------------------------------- peaks
def _peaks_by_definition(u, F, prominence, u_phase4):
    """The peaks table written from the rules of analysis/peaks.py's docstring, with scipy's
    find_peaks as the peak finder."""
    from scipy.signal import find_peaks

    u, F = np.asarray(u, float), np.asarray(F, float)
    keep = np.r_[True, (np.diff(u) != 0) | (np.diff(F) != 0)]  # rule 1
    u, F = u[keep], F[keep]
    _, props = find_peaks(F, prominence=prominence, plateau_size=1)  # rules 2-4
    idx = props["left_edges"].tolist()  # a plateau: its left edge
    prom = dict(zip(idx, props["prominences"].tolist()))
    while True:  # rule 5
        ends = idx[1:] + [len(F)]
        ok = [F[i] - F[i:e].min() >= prominence for i, e in zip(idx, ends)]
        if all(ok):
            break
        idx = [i for i, o in zip(idx, ok) if o]
    rows = []
    for n, i in enumerate(idx):
        end = idx[n + 1] if n + 1 < len(idx) else len(F)
        if n == 0:
            stick = u[i] - u[0]
        else:
            lo = idx[n - 1]
            w = F[lo : i + 1]
            last = lo + max(q for q in range(w.size) if w[q] == w.min())  # rule 6: the last minimum
            stick = u[i] - u[last]
        rows.append((u[i], F[i], F[i] - F[i:end].min(), stick, u[i] - u[idx[n - 1]] if n else np.nan,
                     bool(u[i] >= u_phase4), prom[i]))
    return rows


def _saw(rng, n):
    """A stick-slip curve on integers (ties, plateaus, duplicates and drops equal to the threshold)."""
    u, F, x, f = [0.0], [0.0], 0.0, 0.0
    for _ in range(n):
        x += float(rng.integers(0, 3))
        f = float(rng.integers(0, 9))
        u.append(x)
        F.append(f)
        if rng.random() < 0.3:  # a duplicate sample or a vertical jump
            u.append(x)
            F.append(f if rng.random() < 0.5 else float(rng.integers(0, 9)))
    return np.array(u), np.array(F)


@pytest.mark.parametrize("seed", range(12))
def test_find_peaks_follows_its_rules_on_random_integer_curves(seed):
    from frontpile.analysis import find_peaks_F

    rng = np.random.default_rng(seed)
    u, F = _saw(rng, 40)
    u = u + 1.0  # the record need not start at 0
    prom = float(rng.integers(1, 4))
    u4 = float(np.median(u))
    t = find_peaks_F(u, F, prom, u4)
    want = _peaks_by_definition(u, F, prom, u4)
    assert len(want) >= 2
    got = list(t.itertuples(index=False, name=None))
    assert len(got) == len(want)
    for g, w in zip(got, want):
        assert g[5] == w[5]
        np.testing.assert_array_equal(np.array(g[:5] + g[6:], float), np.array(w[:5] + w[6:], float))


def test_find_peaks_refuses_a_bad_prominence_and_finds_none_on_a_ramp():
    from frontpile.analysis import find_peaks_F

    for bad in (0.0, -1.0, np.nan, np.inf):
        with pytest.raises(ValueError, match="positive number"):
            find_peaks_F([0.0, 1.0, 2.0], [0.0, 5.0, 0.0], bad)
    t = find_peaks_F([0.0, 1.0, 2.0], [0.0, 1.0, 2.0], 0.5)
    assert len(t) == 0 and tuple(t.columns) == ("u_peak", "F_peak", "drop", "stick_length", "recurrence",
                                                "phase4", "prominence")
    assert t["phase4"].dtype == bool and all(t[c].dtype == float for c in t.columns if c != "phase4")
    # a peak exactly at u_phase4 is a Phase-4 peak
    t = find_peaks_F([0.0, 1.0, 1.0, 2.0], [0.0, 4.0, 0.0, 0.0], 1.0, u_phase4=1.0)
    assert t["phase4"].tolist() == [True]


def test_trajectory_stats_by_definition():
    from frontpile.analysis import find_peaks_F, trajectory_stats

    rng = np.random.default_rng(5)
    u, F = _saw(rng, 60)
    u = u + 2.0
    u4 = float(u[len(u) // 2])
    peaks = find_peaks_F(u, F, 1.0, u4)
    p4 = peaks.loc[peaks["phase4"], "F_peak"]
    assert 2 <= len(p4) < len(peaks)
    s = trajectory_stats(u, F, 1.0, u4)
    assert s["F_s"] == p4.max() and s["F_S_traj"] == pytest.approx(p4.mean(), rel=1e-14)
    assert s["n_peaks_phase4"] == len(p4) and s["n_peaks"] == len(peaks)
    assert s["F_max"] == F.max() and s["u_phase4"] == u4 and s["u_end"] == u[-1]
    assert s["F_mean"] == pytest.approx(_average(u, F, u4, u[-1]), rel=1e-12)
    assert s["F_mean_all"] == pytest.approx(_average(u, F, u[0], u[-1]), rel=1e-12)
    # Phase 4 from before the record's start: its average is the record's
    s = trajectory_stats(u, F, 1.0, u[0] - 5.0)
    assert s["F_mean"] == pytest.approx(s["F_mean_all"], rel=1e-12) and s["n_peaks_phase4"] == len(peaks)
    # Phase 4 at the record's end: empty, NaN; not reached: NaN
    for late in (u[-1], u[-1] + 1.0, np.nan):
        s = trajectory_stats(u, F, 1.0, late)
        assert np.isnan(s["F_mean"]) and np.isnan(s["F_s"]) and s["n_peaks_phase4"] == 0


def _average(u, F, lo, hi):
    """The average of the piecewise-linear curve over [lo, hi] on a fine grid (midpoint rule on each
    segment of positive width)."""
    total = 0.0
    for a, b, fa, fb in zip(u[:-1], u[1:], F[:-1], F[1:]):
        if b <= a:
            continue
        s = np.linspace(max(a, lo), min(b, hi), 201)
        if s[-1] <= s[0]:
            continue
        mid = 0.5 * (s[1:] + s[:-1])
        total += float(np.sum((fa + (fb - fa) * (mid - a) / (b - a)) * np.diff(s)))
    return total / (hi - lo)


def test_mean_over_u_against_a_fine_grid():
    rng = np.random.default_rng(2)
    u, F = _saw(rng, 30)
    for lo, hi in ((u[0], u[-1]), (u[3] + 0.25, u[-4] - 0.5), (u[5], u[5] + 0.75)):
        assert mean_over_u(u, F, lo, hi) == pytest.approx(_average(u, F, lo, hi), rel=1e-12)
    with pytest.raises(ValueError, match="outside the record"):
        mean_over_u(u, F, u[0] - 1e-9, u[-1])
    with pytest.raises(ValueError, match="outside the record"):
        mean_over_u(u, F, u[0], u[-1] + 1e-9)
    with pytest.raises(ValueError, match="< u_lo"):
        mean_over_u(u, F, u[5] + 0.5, u[5])
    with pytest.raises(ValueError, match="non-decreasing"):
        mean_over_u([0.0, 2.0, 1.0], [0.0, 1.0, 2.0])
    with pytest.raises(ValueError, match="empty"):
        mean_over_u([], [])
    assert np.isnan(mean_over_u(u, F, np.nan, u[-1])) and np.isnan(mean_over_u(u, F, u[0], np.nan))


def test_phase4_peak_summary_and_shear_off_by_definition():
    import pandas as pd

    from frontpile.analysis import phase4_peak_summary, shear_off

    peaks = pd.DataFrame({"L": [1.0] * 6 + [2.0] * 4,
                          "traj": [0, 0, 0, 1, 1, 2, 0, 0, 1, 1],
                          "F_peak": [9.0, 3.0, 5.0, 7.0, 8.0, 4.0, 2.0, 6.0, 1.0, 3.0],
                          "phase4": [False, True, True, True, True, False, True, True, False, True]})
    s = phase4_peak_summary(peaks, by="L")
    assert s.columns.tolist() == ["L", "traj", "F_s", "F_S_traj", "F_sum", "n_peaks_phase4"]
    assert s.values.tolist() == [[1.0, 0, 5.0, 4.0, 8.0, 2], [1.0, 1, 8.0, 7.5, 15.0, 2],
                                 [2.0, 0, 6.0, 4.0, 8.0, 2], [2.0, 1, 3.0, 3.0, 3.0, 1]]
    assert s["n_peaks_phase4"].dtype.kind == "i"
    assert phase4_peak_summary(peaks, by=["L"]).equals(s)
    with pytest.raises(KeyError, match="lacks columns"):
        phase4_peak_summary(peaks.drop(columns="phase4"))
    with pytest.raises(KeyError, match="lacks columns"):
        phase4_peak_summary(peaks, by="H")
    r = shear_off(peaks, by="L", rng=0, n_resamples=199, confidence_level=0.9)
    assert r.columns.tolist()[:2] == ["L", "F_S"]
    one = r.iloc[0]
    assert one["F_S"] == (3 + 5 + 7 + 8) / 4 and one["F_s_mean"] == (5 + 8) / 2
    assert one["n_traj"] == 2 and one["n_traj_excluded"] == 1 and one["n_peaks"] == 4
    assert one["confidence_level"] == 0.9
    two = r.iloc[1]
    assert two["F_S"] == (2 + 6 + 3) / 3 and two["F_s_mean"] == 4.5 and two["n_traj_excluded"] == 0
    assert two["n_peaks"] == 3
    # trajectories of equal mean but different counts: the pooled mean is still constant under
    # resampling of trajectories only if every trajectory's mean is the same
    eq = pd.DataFrame({"traj": [0, 0, 1], "F_peak": [4.0, 6.0, 5.0], "phase4": [True] * 3})
    e = shear_off(eq, rng=0, n_resamples=199)
    assert e["F_S"] == 5.0 and e["F_S_lo"] == e["F_S_hi"] == 5.0
    assert e["F_s_mean"] == 5.5 and e["F_s_lo"] < e["F_s_hi"]
    none = shear_off(pd.DataFrame({"traj": [0, 1], "F_peak": [4.0, 6.0], "phase4": [False, False]}), rng=0)
    assert np.isnan(none["F_S"]) and np.isnan(none["F_s_mean"]) and none["n_traj"] == 0
    assert none["n_traj_excluded"] == 2 and none["n_peaks"] == 0


# ----------------------------------------------------------------------------- size_effect
def _ols(x, y):
    """Least squares by the normal equations: slope, intercept, their standard errors, r."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    n = x.size
    xm, ym = x.mean(), y.mean()
    sxx, sxy, syy = ((x - xm) ** 2).sum(), ((x - xm) * (y - ym)).sum(), ((y - ym) ** 2).sum()
    b = sxy / sxx
    a = ym - b * xm
    s2 = ((y - a - b * x) ** 2).sum() / (n - 2)
    return b, a, np.sqrt(s2 / sxx), np.sqrt(s2 * (1 / n + xm**2 / sxx)), sxy / np.sqrt(sxx * syy)


def test_fit_shear_off_vs_L_is_least_squares_of_the_normalised_points():
    from scipy import stats as sps

    from frontpile.analysis import fit_shear_off_vs_L

    rng = np.random.default_rng(4)
    d = np.array([10.0, 10.0, 8.0, 8.0, 10.0, 12.5, 10.0])  # per-point spacing and Kendall force
    L = np.array([300.0, 600.0, 720.0, 960.0, 1500.0, 2500.0, np.nan])
    F0T = np.array([130.0, 130.0, 120.0, 120.0, 130.0, 140.0, 130.0])
    F_S = F0T * (0.004 * L / d + 0.9 + rng.normal(0, 0.05, L.size))
    F_S[4] = np.inf  # dropped, as the NaN L is
    fit = fit_shear_off_vs_L(L, F_S, F0T, d)
    ok = np.isfinite(L) & np.isfinite(F_S)
    x, y = (L / d)[ok], (F_S / F0T)[ok]
    b, a, sb, sa, r = _ols(x, y)
    assert fit["n"] == 5
    for key, want in (("slope", b), ("intercept", a), ("stderr", sb), ("intercept_stderr", sa), ("r", r),
                      ("front_size_d", 1 / b)):
        assert fit[key] == pytest.approx(want, rel=1e-9), key
    t = b / sb  # two-sided p of the slope, Student's t with n - 2 degrees of freedom
    assert fit["pvalue"] == pytest.approx(2 * sps.t.sf(abs(t), 3), rel=1e-9)
    flat = fit_shear_off_vs_L([300.0, 600.0, 900.0], [260.0, 260.0, 260.0], 130.0, 10.0)
    assert flat["slope"] == 0.0 and flat["front_size_d"] == math.inf and flat["intercept"] == 2.0
    falling = fit_shear_off_vs_L([300.0, 600.0], [2.0, 1.0], 1.0, 10.0)  # a negative slope: its inverse
    assert falling["slope"] == pytest.approx(-1 / 30) and falling["front_size_d"] == pytest.approx(-30.0)
    # three rows at two sizes fit; one finite size does not
    assert fit_shear_off_vs_L([300.0, 300.0, 600.0], [1.0, 3.0, 4.0], 1.0, 10.0)["slope"] == pytest.approx(2 / 30)
    with pytest.raises(ValueError, match="two distinct"):
        fit_shear_off_vs_L([300.0, 600.0, 900.0], [1.0, np.nan, np.nan], 1.0, 10.0)


def test_in_window_is_inclusive_within_a_relative_tolerance():
    from frontpile.analysis import in_window

    for edge in (0.5, 300.0):
        tol = 1e-9 * max(1.0, edge)
        x = [edge - 1.5 * tol, edge - 0.8 * tol, edge, edge + 0.8 * tol, edge + 1.5 * tol]
        assert in_window(x, (edge, None)).tolist() == [False, True, True, True, True], edge
        assert in_window(x, (None, edge)).tolist() == [True, True, True, True, False], edge
        assert in_window(x, (edge, edge)).tolist() == [False, True, True, True, False], edge
    # exactly at the tolerance (|x| < 1: 1e-9) is inside
    assert in_window([0.5 - 1e-9, 0.5 + 1e-9], (0.5, 0.5)).tolist() == [True, True]
    assert in_window([-1e9, 0.0, 1e9], None).all() and in_window([-1e9, 1e9], (None, None)).all()
    assert in_window([1.0, 2.0, 3.0], (2, 2)).tolist() == [False, True, False]


def test_fit_window_and_window_slopes_by_definition():
    from frontpile.analysis import fit_window, window_slopes

    rng = np.random.default_rng(8)
    sizes = np.array([30.0, 50.0, 80.0, 120.0, 200.0])
    x = np.repeat(sizes, 2)
    d = 10.0
    y = 1.0 + 0.01 * x + rng.normal(0, 0.05, x.size)
    L, F = x * d, 130.0 * y
    F[3] = np.nan  # one row at size 50 dropped
    w = fit_window(L, F, 130.0, d, (50, 120))
    keep = (x >= 50) & (x <= 120) & np.isfinite(F)
    b, a, sb, _, r = _ols(x[keep], y[keep])
    assert (w["first_d"], w["last_d"], w["sizes"], w["n"]) == (50.0, 120.0, [50.0, 80.0, 120.0], 5)
    assert w["slope"] == pytest.approx(b, rel=1e-9) and w["stderr"] == pytest.approx(sb, rel=1e-9)
    t = window_slopes(L, F, 130.0, d, min_sizes=3)
    spans = [(i, j) for i in range(5) for j in range(i + 2, 5)]
    assert [(r.first_d, r.last_d) for r in t.itertuples()] == [(sizes[i], sizes[j]) for i, j in spans]
    for r, (i, j) in zip(t.itertuples(), spans):
        k = (x >= sizes[i]) & (x <= sizes[j]) & np.isfinite(F)
        b, a, sb, _, rr = _ols(x[k], y[k])
        assert r.n_sizes == j - i + 1 and r.n == k.sum()
        assert (r.slope, r.intercept, r.stderr, r.r) == pytest.approx((b, a, sb, rr), rel=1e-9)
    # min_sizes below two means two (a one-size window has no slope); two rows at two sizes: no stderr
    two = window_slopes(L[:4], F[:4] * [1, 1, 1, 1], 130.0, d, min_sizes=1)
    assert [(r.first_d, r.last_d, r.n) for r in two.itertuples()] == [(30.0, 50.0, 3)]
    pair = window_slopes([300.0, 500.0, 800.0], [130.0, 150.0, 180.0], 130.0, d, min_sizes=2)
    assert pair["stderr"].isna().tolist() == [True, False, True]
    assert pair["n"].tolist() == [2, 3, 2] and pair["n_sizes"].tolist() == [2, 3, 2]


def test_series_groups_and_slope_table_by_definition():
    import pandas as pd

    from frontpile.analysis import SLOPE_COLUMNS, series_groups, slope_table

    rows = []
    for scene, H, kon in (("a", 100.0, 3.0), ("b", 100.0, 5.0), ("c", 50.0, 3.0)):
        for L, n in ((1500.0, 4), (500.0, 3), (3000.0, 5)):
            rows.append({"scene": scene, "H": H, "L": L, "d": 10.0, "F0T_pN": 130.0, "n_run": n, "k_on0": kon,
                         "dU": "spring", "F_S": 130.0 * (1 + 0.002 * kon * L / 10),
                         "F_s_mean": np.nan if scene == "c" else 130.0 * (2 + 0.001 * L / 10)})
    s = pd.DataFrame(rows)
    g = series_groups(s, {"run": ["a", "b"], "thin": ["c"]})
    assert [(H, name) for H, name, _ in g] == [(100.0, "run, k_on0 = 3"), (100.0, "run, k_on0 = 5"),
                                                (50.0, "thin")]
    assert all(part["L"].tolist() == [500.0, 1500.0, 3000.0] for _, _, part in g)
    named = series_groups(s.assign(dU=["spring", "relaxed"] * 4 + ["spring"]), {"x": ["a"]})
    assert sorted(name for _, name, _ in named) == ["x, dU = relaxed", "x, dU = spring"]
    t = slope_table(g, {100.0: 0.006})
    assert list(t.columns) == list(SLOPE_COLUMNS)
    # by H, then statistic, the series in their order; scene c has no finite F_s
    assert [(r.H_nm, r.statistic, r.series) for r in t.itertuples()] == [
        (50.0, "F_S", "thin"), (100.0, "F_S", "run, k_on0 = 3"), (100.0, "F_S", "run, k_on0 = 5"),
        (100.0, "F_s", "run, k_on0 = 3"), (100.0, "F_s", "run, k_on0 = 5")]
    r = t.iloc[1]
    assert r["slope"] == pytest.approx(0.006, rel=1e-9) and r["intercept"] == pytest.approx(1.0, rel=1e-9)
    assert r["ours_over_paper"] == pytest.approx(1.0, rel=1e-9) and r["paper_slope"] == 0.006
    assert r["H_d"] == 10.0 and r["n_L"] == 3 and r["L_d"] == "50 150 300" and r["trajectories"] == "3 4 5"
    assert r["r"] == pytest.approx(1.0) and r["stderr"] == pytest.approx(0.0, abs=1e-9)
    assert np.isnan(t.iloc[0]["paper_slope"]) and np.isnan(t.iloc[0]["ours_over_paper"])
    assert t.iloc[0]["H_d"] == 5.0
    assert t.iloc[3]["slope"] == pytest.approx(0.001, rel=1e-9)
    two = slope_table(series_groups(s[s["L"] != 3000.0], {"run": ["a"]}))  # two L: a fit
    assert two["statistic"].tolist() == ["F_S", "F_s"] and two["n_L"].tolist() == [2, 2]
    one = s[s["L"] == 500.0]  # a single L per series: no fit, no row
    assert len(slope_table(series_groups(one, {"run": ["a"]}))) == 0


def test_phase4_peak_summary_has_no_row_for_an_unobserved_category():
    """A categorical trajectory column: a trajectory without a Phase-4 peak (or never in the table)
    gets no row, as the docstring says; the rows are the trajectories with one, by definition."""
    import pandas as pd

    from frontpile.analysis import phase4_peak_summary

    traj = pd.Categorical(["a", "a", "b", "c"], categories=["a", "b", "c", "d"])
    peaks = pd.DataFrame({"traj": traj, "F_peak": [5.0, 7.0, 3.0, 4.0], "phase4": [True, True, False, True]})
    out = phase4_peak_summary(peaks)
    assert out["traj"].astype(str).tolist() == ["a", "c"]
    assert out["F_s"].tolist() == [7.0, 4.0] and out["F_S_traj"].tolist() == [6.0, 4.0]
    assert out["F_sum"].tolist() == [12.0, 4.0] and out["n_peaks_phase4"].tolist() == [2, 1]


def test_shear_off_interval_is_a_point_only_for_a_constant_statistic():
    """Two trajectories of different mean peaks: the pooled mean varies under resampling of
    trajectories, so its interval has width and holds the estimate; equal means: a point."""
    import pandas as pd

    from frontpile.analysis import shear_off

    varying = pd.DataFrame({"traj": [0, 0, 1, 1, 2], "F_peak": [3.0, 5.0, 7.0, 8.0, 6.0], "phase4": [True] * 5})
    v = shear_off(varying, rng=0, n_resamples=199)
    assert v["F_S"] == 29.0 / 5
    assert v["F_S_lo"] < v["F_S_hi"] and v["F_S_lo"] <= v["F_S"] <= v["F_S_hi"]
    assert v["F_s_lo"] < v["F_s_hi"] and v["F_s_lo"] <= v["F_s_mean"] <= v["F_s_hi"]
