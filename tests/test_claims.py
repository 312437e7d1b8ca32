"""The claims ledger's rules on synthetic tables: each kind with a table it must pass, one it must fail
and one it cannot decide (wide intervals); the verdicts and the tally; the velocity equivalence
k_on0 d / V as a property of the model."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from frontpile.checks import claims, ledger
from frontpile.checks.claims import Measure, decide
from frontpile.checks.tables import Tables

ledger.load_kinds()
RULES = claims.RULES
F0T = 130.0
BASE = {"H": 100.0, "d": 10.0, "E": 5.0, "k": 0.3, "f_b": 10.0, "k_on0": 3.0, "k_off0": 1.0, "V": 50.0,
        "breaking": "threshold", "defect_fraction": 0.0, "defect_seed": 0, "refine": 1, "coupling": "node",
        "L": 1500.0, "F0T_pN": F0T}


def stats(points: dict, n_traj: int, fn, noise: float, seed: int = 0) -> pd.DataFrame:
    """A stats table: per point (name -> parameter overrides) n_traj trajectories whose forces are
    fn(params) x (1 + noise x standard normal)."""
    rng = np.random.default_rng(seed)
    rows = []
    for name, over in points.items():
        p = {**BASE, **over}
        mean = fn(p)
        for i in range(n_traj):
            v = mean * (1 + noise * rng.standard_normal())
            rows.append({**p, "point": name, "traj": i, "F_S_traj": v, "n_peaks_phase4": 4, "F_s": v, "F_max": v,
                         "F_mean": 0.8 * v, "A_mean_nm": 0.3 * p["L"], "u_phase4": 0.3 * p["L"]})
    return pd.DataFrame(rows)


def tables(frames: dict) -> Tables:
    scenes = {s for _, s in frames}
    return Tables(None, scenes, 0.95, 400, 0, frames=frames)


def verdict(kind, t, args, threshold):
    return decide(RULES[kind](t, args), threshold)


def test_decide_reads_the_interval_three_ways():
    m = Measure("x", 1.0, 0.9, 1.1, "at_least")
    assert [decide(m, t) for t in (0.8, 1.0, 1.2)] == ["holds", "undecided", "fails"]
    m.test = "at_most"
    assert [decide(m, t) for t in (1.2, 1.0, 0.8)] == ["holds", "undecided", "fails"]
    w = Measure("r", 1.05, 1.02, 1.08, "within")
    assert [decide(w, t) for t in (0.1, 0.05, 0.01)] == ["holds", "undecided", "fails"]
    assert decide(Measure("x", 5.0, test="at_least"), 1.0) == "undecided"  # no interval
    assert decide(Measure("x", 5.0, test="at_least", exact=True), 1.0) == "holds"  # deterministic


SIZES = {f"L~{L}": {"L": float(L)} for L in (500, 750, 1000, 1500, 2000, 3000)}
LIN = {"scene": "thin_L", "quantity": "F_S", "lower": [50, 100], "upper": [100, 300]}


@pytest.mark.parametrize("law, n, noise, expected", [
    (lambda p: F0T * (1 + 0.0073 * p["L"] / 10), 50, 0.03, "holds"),  # linear
    (lambda p: F0T * 0.1 * np.sqrt(p["L"]), 50, 0.03, "fails"),  # concave
    (lambda p: F0T * (1 + 0.0073 * p["L"] / 10), 3, 0.6, "undecided"),  # wide intervals
])
def test_linear(law, n, noise, expected):
    t = tables({("stats", "thin_L"): stats(SIZES, n, law, noise)})
    assert verdict("linear", t, LIN, 0.7) == expected


RATES = {f"k~{k}": {"k_on0": k} for k in (0.05, 0.1, 0.3, 0.5, 1, 2, 3, 5, 10)}


@pytest.mark.parametrize("law, n, noise, expected", [
    (lambda p: F0T * (1 + 3 * (1 - np.exp(-p["k_on0"] / 0.3))), 100, 0.03, "holds"),  # saturates
    (lambda p: F0T * (4 + np.log(p["k_on0"])), 100, 0.03, "fails"),  # logarithmic: never saturates
    (lambda p: F0T * (1 + 3 * (1 - np.exp(-p["k_on0"] / 0.3))), 3, 1.0, "undecided"),
])
def test_saturates(law, n, noise, expected):
    t = tables({("stats", "thin_kon"): stats(RATES, n, law, noise)})
    assert verdict("saturates", t, {"scene": "thin_kon", "quantity": "F_s_mean"}, 0.25) == expected


@pytest.mark.parametrize("sign, n, noise, expected", [(1, 50, 0.02, "holds"), (-1, 50, 0.02, "fails"),
                                                      (1, 3, 0.5, "undecided")])
def test_monotone(sign, n, noise, expected):
    t = tables({("stats", "thin_kon"): stats(RATES, n, lambda p: F0T * (1 + np.log1p(p["k_on0"])), noise)})
    args = {"scene": "thin_kon", "x": "k_on0", "quantity": "F_s_mean", "sign": sign}
    assert verdict("monotone", t, args, 0.5) == expected


def _two(fa, fb, n, noise):
    pts = {"a": {"E": 1.0}, "b": {"E": 25.0}}
    return tables({("stats", "bell_E"): stats(pts, n, lambda p: fa if p["E"] == 1.0 else fb, noise)})


@pytest.mark.parametrize("fa, fb, n, noise, expected", [(150, 100, 50, 0.05, "holds"), (100, 150, 50, 0.05, "fails"),
                                                        (105, 100, 3, 0.5, "undecided")])
def test_compare(fa, fb, n, noise, expected):
    args = {"a": {"scene": "bell_E", "where": {"E": 1}}, "b": {"scene": "bell_E", "where": {"E": 25}},
            "quantity": "F_mean"}
    assert verdict("compare", _two(fa, fb, n, noise), args, 1.0) == expected


@pytest.mark.parametrize("fa, n, noise, expected", [(101, 100, 0.02, "holds"), (150, 100, 0.02, "fails"),
                                                    (101, 3, 0.5, "undecided")])
def test_close_and_value(fa, n, noise, expected):
    args = {"a": {"scene": "bell_E", "where": {"E": 1}}, "b": {"scene": "bell_E", "where": {"E": 25}},
            "quantity": "F_max"}
    t = _two(fa, 100, n, noise)
    assert verdict("close", t, args, 0.1) == expected
    val = {"scene": "bell_E", "where": {"E": 1}, "quantity": "F_max", "paper": 100.0}
    assert verdict("value", t, val, 0.1) == expected
    exc = {"scene": "bell_E", "where": {"E": 1}, "quantity": "F_max", "per_F0T": True}
    assert verdict("exceeds", t, exc, 1.0) == {"holds": "fails", "fails": "holds"}.get(expected, expected)


def test_value_of_a_deterministic_point_is_exact():
    pts = {"k0": {"k_on0": 0.0}}
    t = tables({("stats", "thin_curves"): stats(pts, 1, lambda p: 140.0, 0.0)})
    args = {"scene": "thin_curves", "where": {"k_on0": 0}, "quantity": "F_max", "paper": 140.0}
    assert verdict("value", t, args, 0.05) == "holds"
    assert verdict("value", t, {**args, "paper": 100.0}, 0.05) == "fails"


def fronts(counts: dict, n_traj: int, spread: float, seed: int = 0) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(fronts table, summary) of profile points L -> mean front count, three snapshots a trajectory."""
    rng = np.random.default_rng(seed)
    rows, summ = [], []
    for L, mean in counts.items():
        point = f"L~{L}"
        summ.append({**BASE, "point": point, "L": float(L)})
        for i in range(n_traj):
            for snap, u in enumerate((0.8, 0.9, 1.0)):
                n = max(0, int(round(mean + spread * rng.standard_normal())))
                rows.append({"point": point, "traj": i, "snapshot": snap, "label": "profile", "u_over_L": u,
                             "n_fronts": n, "front_force_sum_pN": 0.7 * F0T * n, "front_length_mean_nm": 300.0,
                             "n_attached": 50})
    return pd.DataFrame(rows), pd.DataFrame(summ)


TREND = {"scene": "thin_profiles_L", "where": {"k_on0": 3}, "measure": "count", "u_over_L": [0.8, 1.0],
         "trend": "grows"}


@pytest.mark.parametrize("counts, n, spread, expected", [
    ({1500: 1.0, 3000: 2.0, 5000: 3.5}, 20, 0.3, "holds"),
    ({1500: 2.0, 3000: 2.0, 5000: 2.0}, 20, 0.3, "fails"),  # equal counts
    ({1500: 1.0, 3000: 2.0, 5000: 2.5}, 3, 2.0, "undecided"),
])
def test_fronts_trend(counts, n, spread, expected):
    f, s = fronts(counts, n, spread)
    t = tables({("fronts", "thin_profiles_L"): f, ("summary", "thin_profiles_L"): s})
    assert verdict("fronts_trend", t, TREND, 1.5) == expected


def test_fronts_trend_of_one_trajectory_is_undecided():
    """Snapshots of one trajectory are one sample: no interval, whatever the counts."""
    f, s = fronts({1500: 1.0, 5000: 4.0}, 1, 0.0)
    t = tables({("fronts", "thin_profiles_L"): f, ("summary", "thin_profiles_L"): s})
    assert verdict("fronts_trend", t, TREND, 1.5) == "undecided"


@pytest.mark.parametrize("force, expected", [(0.7, "fails"), (1.0, "holds")])
def test_fronts_value_force_per_front(force, expected):
    f, s = fronts({1500: 2.0, 3000: 3.0}, 20, 0.3)
    f["front_force_sum_pN"] = force * F0T * f["n_fronts"]
    t = tables({("fronts", "thin_profiles_L"): f, ("summary", "thin_profiles_L"): s})
    args = {"scene": "thin_profiles_L", "measure": "force", "test": "within", "paper": 1.0, "u_over_L": [0.8, 1.0]}
    assert verdict("fronts_value", t, args, 0.1) == expected


def profiles(n_traj: int, fronts_per_profile, L=1500.0) -> pd.DataFrame:
    """Profiles of exponential fronts (decay 5 springs, tip f_b) spread evenly along the interface."""
    rows, n = [], int(L / 10)
    for i in range(n_traj):
        for snap in range(3):
            k = fronts_per_profile(i, snap)
            f = np.zeros(n)
            att = np.zeros(n, bool)
            for j in range(k):
                tip = int((j + 1) * n / (k + 1))
                seg = np.arange(max(0, tip - min(25, n // (k + 1) - 3)), tip + 1)  # a gap before the next
                f[seg] = 10.0 * np.exp(-(tip - seg) / 5.0)
                att[seg] = True
            for s in range(n):
                rows.append({**BASE, "L": L, "point": "p", "traj": i, "snapshot": snap, "label": "profile",
                             "u_over_L": 0.8 + 0.1 * snap, "x_nm": 10.0 * s, "f_pN": f[s], "attached": att[s]})
    return pd.DataFrame(rows)


def test_load_spread_and_strained_share():
    wide = tables({("profiles", "s"): profiles(5, lambda i, s: 8)})
    one = tables({("profiles", "s"): profiles(5, lambda i, s: 1)})
    args = {"scene": "s", "bins": 10, "level": 0.1}
    assert verdict("load_spread", wide, args, 0.8) == "holds"
    assert verdict("load_spread", one, args, 0.8) == "fails"
    share = {"scene": "s", "level": 0.05, "test": "at_most"}
    assert verdict("strained_share", one, share, 0.25) == "holds"
    assert verdict("strained_share", wide, share, 0.25) == "fails"


def test_fronts_similar_and_gaps():
    t = tables({("profiles", "s"): profiles(5, lambda i, s: 3)})
    assert verdict("fronts_similar", t, {"scene": "s"}, 0.3) == "holds"  # equal fronts
    assert verdict("gaps", t, {"scene": "s", "min_run": 3}, 0.9) == "holds"  # detached between fronts


def test_registry_rows_tally_and_not_run(tmp_path):
    reg = tmp_path / "claims.yaml"
    reg.write_text("""
version: 1
claims:
  - {id: a, quote: q, where: Abstract, kind: trend, class: paper, testable: true, rule: linear,
     args: {scene: thin_L, quantity: F_S, lower: [50, 100], upper: [100, 300]}, threshold: 0.7}
  - {id: b, quote: q, where: Abstract, kind: trend, class: paper, testable: true, rule: linear, repeats: a,
     args: {scene: thin_L, quantity: F_S, lower: [50, 100], upper: [100, 300]}, threshold: 0.7}
  - {id: c, quote: q, where: Methods, kind: shape, class: paper, testable: false, why_not: an analogy}
  - {id: d, quote: q, where: Methods, kind: number, class: input, testable: true, rule: value,
     args: {scene: missing, quantity: F_max, paper: 1.0}, threshold: 0.1}
""")
    entries = ledger.load_registry(reg)
    t = tables({("stats", "thin_L"): stats(SIZES, 50, lambda p: F0T * p["L"] / 500, 0.03)})
    rows = {r["id"]: r for r in ledger.evaluate(entries, t)}
    assert rows["a"]["verdict"] == "holds" and rows["a"]["verdict_half"] == "holds"
    assert rows["a"]["verdict_double"] == "fails"  # 1.4x the lower slope: a straight line has 1
    assert rows["c"]["verdict"] == "not testable" and rows["d"]["verdict"] == "not run"
    tab = ledger.tally(list(rows.values())).set_index(["class", "kind"])
    assert tab.loc[("paper", "all"), "classified"] == 2  # b repeats a: counted once
    assert tab.loc[("paper", "trend"), "holds"] == 1 and tab.loc[("input", "all"), "not run"] == 1
    md = ledger.to_markdown(list(rows.values()), 0.95)
    assert "| a | trend | holds |" in md


@pytest.mark.parametrize("bad, match", [
    ("{id: a, quote: q, where: w, kind: trend, class: paper, testable: true, rule: nope, threshold: 1}", "rule 'nope'"),
    ("{id: a, quote: q, where: w, kind: size, class: paper, testable: false, why_not: x}", "kind 'size'"),
    ("{id: a, quote: q, where: w, kind: trend, class: paper, testable: false}", "no why_not"),
])
def test_registry_refuses_a_bad_entry(tmp_path, bad, match):
    reg = tmp_path / "claims.yaml"
    reg.write_text(f"claims:\n  - {bad}\n")
    with pytest.raises(ValueError, match=match):
        ledger.load_registry(reg)


def test_the_project_registry_loads_and_names_known_kinds():
    from pathlib import Path

    entries = ledger.load_registry(Path(__file__).parents[1] / "config" / "claims.yaml")
    assert entries and all(e["rule"] in claims.RULE_KINDS for e in entries if e["testable"])


@pytest.mark.parametrize("breaking, extra", [("threshold", {}), ("bell", {"k_off0": 1.0})])
def test_velocity_enters_only_as_k_on0_d_over_V(monkeypatch, breaking, extra):
    """With the same random stream, scaling k_on0 (and k_off0) and V together gives the same events at
    the same u and the same F(u): a velocity statement is a statement about k_on0 d / V."""
    import frontpile.simulate as sim
    from frontpile.params import make_params

    monkeypatch.setattr(sim, "trajectory_seed", lambda p, i: 4321 + int(i))
    base = {"L": 400.0, "H": 100.0, "breaking": breaking}
    a = sim.simulate(make_params({**base, "k_on0": 3.0, "V": 50.0, **extra}), seed=0, u_max=400.0)
    scaled = {k: 2.5 * v for k, v in extra.items()}
    b = sim.simulate(make_params({**base, "k_on0": 7.5, "V": 125.0, **scaled}), seed=0, u_max=400.0)
    assert len(a.ev_u) > 20
    np.testing.assert_array_equal(a.ev_kind, b.ev_kind)  # the same events in the same order
    np.testing.assert_allclose(a.ev_u, b.ev_u, rtol=1e-12)  # at the same u (to round-off of the rates)
    ug = np.linspace(0.0, 400.0, 801)
    np.testing.assert_allclose(a.F_at(ug)[0], b.F_at(ug)[0], rtol=1e-9, atol=1e-9)


def sawtooth(small_drops: bool, n_traj: int = 4) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(curves, peaks) of a stick-slip F(u): rises over 100 nm to a peak, one slip of 0.5 F_0T, and
    with ``small_drops`` a drop of 0.02 F_0T in every stick and every slip made of two drops."""
    rows, peaks = [], []
    for i in range(n_traj):
        u = np.linspace(0.0, 1000.0, 2001)
        phase = (u % 100.0) / 100.0
        F = F0T * (2.0 + 0.5 * phase)
        if small_drops:
            F = F - 0.02 * F0T * (phase > 0.5)
            F = F - 0.1 * F0T * (((u % 100.0) >= 0.25) & ((u % 100.0) < 1.0))  # the slip's second drop
        for uu, ff in zip(u, F):
            rows.append({**BASE, "point": "p", "traj": i, "u_nm": uu, "F_pN": ff, "A_nm": 300.0})
        for k in range(1, 10):
            peaks.append({**BASE, "point": "p", "traj": i, "u_peak": 100.0 * k - 0.5, "F_peak": 2.5 * F0T,
                          "drop": 0.5 * F0T, "phase4": True})
    return pd.DataFrame(rows), pd.DataFrame(peaks)


@pytest.mark.parametrize("small, expected", [(True, "holds"), (False, "fails")])
def test_incremental_slips(small, expected):
    c, p = sawtooth(small)
    t = tables({("trajectories", "kymograph"): c, ("peaks", "kymograph"): p})
    assert verdict("incremental_slips", t, {"scene": "kymograph", "prominence": 0.1}, 0.5) == expected


@pytest.mark.parametrize("slope, n, noise, expected", [(0.0073, 50, 0.02, "holds"), (0.002, 50, 0.02, "fails"),
                                                       (0.0073, 3, 0.2, "undecided")])
def test_slope(slope, n, noise, expected):
    t = tables({("stats", "thin_L"): stats(SIZES, n, lambda p: F0T * (1 + slope * p["L"] / 10), noise)})
    args = {"scene": "thin_L", "quantity": "F_S", "window": [50, 300], "paper": 0.0073}
    assert verdict("slope", t, args, 0.3) == expected


@pytest.mark.parametrize("defected, expected", [(139.0, "holds"), (150.0, "fails")])
def test_defects_without_reattachment_are_exact(defected, expected):
    pts = {"clean": {"k_on0": 0.0, "defect_fraction": 0.0},
           **{f"s{i}": {"k_on0": 0.0, "defect_fraction": 0.1, "defect_seed": i} for i in (1, 2, 3)}}
    df = stats(pts, 1, lambda p: 140.0 if p["defect_fraction"] == 0 else defected, 0.0)
    t = tables({("stats", "defects_thin"): df})
    args = {"scenes": ["defects_thin"], "clean": {"defect_fraction": 0}, "defected": {"defect_fraction": 0.1},
            "quantity": "F_max", "over": "max"}
    assert verdict("defects", t, args, 1.0) == expected


@pytest.mark.parametrize("law, n, noise, expected", [
    (lambda p: F0T * (1 + p["k_on0"] * p["d"] / p["V"]), 100, 0.02, "holds"),  # a function of k_on0 d / V
    (lambda p: F0T * (1 + p["k_on0"] * p["d"] / p["V"]) * (p["V"] / 50) ** 0.3, 100, 0.02, "fails"),
    (lambda p: F0T * (1 + p["k_on0"] * p["d"] / p["V"]), 3, 0.3, "undecided"),
])
def test_rate_equivalence(law, n, noise, expected):
    vel = stats({f"V~{v}": {"V": float(v), "k_on0": 3.0} for v in (15, 150)}, n, law, noise, seed=1)
    kon = stats({f"k~{k}": {"k_on0": float(k)} for k in (10, 1)}, n, law, noise, seed=2)
    t = tables({("stats", "velocity_equiv"): vel, ("stats", "thin_kon"): kon})
    args = {"a": {"scene": "velocity_equiv"}, "b": {"scene": "thin_kon"}, "quantity": "F_S"}
    assert verdict("rate_equivalence", t, args, 0.05) == expected


@pytest.mark.parametrize("share, expected", [(1.0, "holds"), (0.5, "fails")])
def test_stick_slip_present(share, expected):
    df = stats(RATES, 40, lambda p: F0T, 0.0)
    df["n_peaks_phase4"] = np.where(df["traj"] < share * 40, 3, 0)
    t = tables({("stats", "thin_kon"): df})
    assert verdict("stick_slip", t, {"scene": "thin_kon", "part": "present"}, 0.9) == expected


@pytest.mark.parametrize("share, expected", [(0.1, "holds"), (0.6, "fails")])
def test_contact_area_share(share, expected):
    df = stats(RATES, 40, lambda p: F0T, 0.0)
    df["A_mean_nm"] = share * df["L"] * (1 + 0.01 * np.random.default_rng(0).standard_normal(len(df)))
    t = tables({("stats", "thin_kon"): df})
    args = {"scene": "thin_kon", "where": {"k_on0": 0.05}, "part": "share", "test": "at_most"}
    assert verdict("contact_area", t, args, 0.25) == expected


def _k0_curve(zero_after: bool) -> pd.DataFrame:
    u = np.linspace(0.0, 2100.0, 1500)
    F = np.where(u < 300, 140.0 * u / 300, np.where(u < 400, 140.0 * (400 - u) / 100, 0.0))
    if not zero_after:
        F = np.where(u >= 400, 30.0, F)  # a plateau: Phase 4 not at zero
    return pd.DataFrame({**BASE, "k_on0": 0.0, "point": "k0", "traj": 0, "u_nm": u, "F_pN": F,
                         "A_nm": np.maximum(0, 1500 - u)})


@pytest.mark.parametrize("zero_after, expected", [(True, "holds"), (False, "fails")])
def test_phases_four_at_k0(zero_after, expected):
    t = tables({("trajectories", "thin_curves"): _k0_curve(zero_after)})
    assert verdict("phases", t, {"scene": "thin_curves", "where": {"k_on0": 0}, "part": "four"}, 4) == expected
    drops = {"scene": "thin_curves", "where": {"k_on0": 0}, "part": "drops", "at_u_over_L": 1.0}
    assert verdict("contact_area", t, drops, 0.01) == "holds"  # A falls from L to 0 by u = L


@pytest.mark.parametrize("a, b, n, spread, expected", [(3.0, 1.0, 20, 0.3, "holds"), (1.0, 3.0, 20, 0.3, "fails"),
                                                       (1.6, 1.5, 3, 1.0, "undecided")])
def test_fronts_compare(a, b, n, spread, expected):
    fa, sa = fronts({1500: a, 3000: a}, n, spread, seed=1)
    fb, sb = fronts({1500: b, 3000: b}, n, spread, seed=2)
    sa["k_on0"], sb["k_on0"] = 3.0, 0.3
    fb["point"] = fb["point"] + "_low"
    sb["point"] = sb["point"] + "_low"
    t = tables({("fronts", "s"): pd.concat([fa, fb]), ("summary", "s"): pd.concat([sa, sb])})
    args = {"a": {"scene": "s", "where": {"k_on0": 3}}, "b": {"scene": "s", "where": {"k_on0": 0.3}},
            "measure": "count", "u_over_L": [0.8, 1.0]}
    assert verdict("fronts_compare", t, args, 1.0) == expected


@pytest.mark.parametrize("growth_a, expected", [(3.0, "holds"), (1.0, "fails")])
def test_fronts_compare_growth(growth_a, expected):
    """measure growth: a's count grows growth_a-fold from 1500 to 3000 nm, b's not at all; 'a grows at
    least twice as much as b' holds for 3-fold, fails for none."""
    fa, sa = fronts({1500: 1.0, 3000: growth_a}, 20, 0.2, seed=1)
    fb, sb = fronts({1500: 1.0, 3000: 1.0}, 20, 0.2, seed=2)
    sa["k_on0"], sb["k_on0"] = 3.0, 0.3
    fb["point"] = fb["point"] + "_low"
    sb["point"] = sb["point"] + "_low"
    t = tables({("fronts", "s"): pd.concat([fa, fb]), ("summary", "s"): pd.concat([sa, sb])})
    args = {"a": {"scene": "s", "where": {"k_on0": 3}}, "b": {"scene": "s", "where": {"k_on0": 0.3}},
            "measure": "growth", "u_over_L": [0.8, 1.0]}
    assert verdict("fronts_compare", t, args, 2.0) == expected


def _static_profile(front_d: int, L: float = 5000.0) -> pd.DataFrame:
    """A k_on0 = 0 profile: one exponential front (tail to 0.05 f_b over front_d springs) at x = L / 2."""
    n = int(L / 10)
    x = 10.0 * np.arange(n)
    tip = n // 2
    f = np.where(np.arange(n) <= tip, 10.0 * np.exp(-(tip - np.arange(n)) / (front_d / np.log(20))), 0.0)
    return pd.DataFrame({**BASE, "k_on0": 0.0, "L": L, "point": "s", "traj": 0, "snapshot": 0, "label": "profile",
                         "u_over_L": 0.1, "x_nm": x, "f_pN": f, "attached": np.arange(n) <= tip})


@pytest.mark.parametrize("front_d, expected", [(137, "holds"), (48, "fails")])
def test_front_size_against_the_static_front(front_d, expected):
    law = stats(SIZES, 50, lambda p: F0T * (1 + 0.0073 * p["L"] / 10), 0.01)
    t = tables({("stats", "thin_L"): law, ("profiles", "static"): _static_profile(front_d)})
    args = {"scene": "thin_L", "window": [50, 300], "static": {"scene": "static", "where": {"k_on0": 0}},
            "extent": 0.05, "min_margin": 50}
    assert verdict("front_size", t, args, 0.3) == expected
    with pytest.raises(claims.NotRun, match="long enough|from the interface"):
        RULES["front_size"](t, {**args, "min_margin": 400})  # the front reaches the interface's end


@pytest.mark.parametrize("k, expected", [(3, "holds"), (1, "fails")])
def test_front_spacing(k, expected):
    t = tables({("profiles", "s"): profiles(3, lambda i, s: k), ("profiles", "static"): _static_profile(137)})
    args = {"scene": "s", "static": {"scene": "static"}, "extent": 0.05}
    if k == 1:
        with pytest.raises(claims.NotRun, match="two fronts"):
            RULES["front_spacing"](t, args)
        return
    assert verdict("front_spacing", t, args, 1.0) == expected  # tips 375 nm apart, the static front 1370


@pytest.mark.parametrize("force, expected", [(1.0, "holds"), (0.4, "fails")])
def test_general_law(force, expected):
    f, s = fronts({1500: 2.0, 3000: 4.0}, 20, 0.0)
    f["front_force_sum_pN"] = force * F0T * f["n_fronts"]
    law = stats({"L~1500": {"L": 1500.0}, "L~3000": {"L": 3000.0}}, 50, lambda p: F0T * p["L"] / 750, 0.02)
    t = tables({("fronts", "p"): f, ("summary", "p"): s, ("stats", "thin_L"): law})
    args = {"scene": "p", "summary_scene": "thin_L", "u_over_L": [0.8, 1.0]}
    assert verdict("general_law", t, args, 0.3) == expected


@pytest.mark.parametrize("small, expected", [(False, 0.005)])
def test_stick_slip_abrupt_reads_fall_over_rise(small, expected):
    c, p = sawtooth(small)
    t = tables({("trajectories", "thin_curves"): c, ("peaks", "thin_curves"): p})
    m = RULES["stick_slip"](t, {"scene": "thin_curves", "part": "abrupt"})
    assert m.value == pytest.approx(expected, rel=0.05)  # a 0.5 nm fall after a 99.5 nm rise
    assert decide(m, 0.1) == "holds" and decide(m, 0.001) == "fails"


def test_a_deterministic_point_joins_the_bootstrap_as_its_value():
    """k_on0 = 0 runs one trajectory (the same for every seed): it resamples to itself, and a point
    without a value (no Phase-4 peak: F_s NaN) drops out of a trend instead of voiding it."""
    law = lambda p: F0T * (1 + np.log1p(p["k_on0"]))  # noqa: E731
    df = pd.concat([stats({"k0": {"k_on0": 0.0}}, 1, law, 0.0), stats(RATES, 50, law, 0.02)])
    t = tables({("stats", "thin_kon"): df})
    args = {"scene": "thin_kon", "x": "k_on0", "quantity": "F_max", "sign": 1}
    m = RULES["monotone"](t, args)
    assert np.isfinite(m.lo) and decide(m, 0.5) == "holds" and "= 0: " in m.note
    df.loc[df["k_on0"] == 0, "F_s"] = np.nan
    m = RULES["monotone"](tables({("stats", "thin_kon"): df}), {**args, "quantity": "F_s_mean"})
    assert decide(m, 0.5) == "holds" and "= 0: " not in m.note
    cmp = {"a": {"scene": "thin_kon", "where": {"k_on0": 0.05}}, "b": {"scene": "thin_kon", "where": {"k_on0": 0}},
           "quantity": "F_max"}
    assert decide(RULES["compare"](t, cmp), 1.0) == "holds"
