"""frontpile.checks: the paper-check registry, its skip rule, its failure rule, values in config only."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from frontpile import checks

ROOT = Path(__file__).resolve().parents[1]


def config(name="config.yaml"):
    return yaml.safe_load((ROOT / "config" / name).read_text())


def test_every_configured_check_has_a_rule_and_a_paper_value():
    pc = config()["paper_check"]
    for name, spec in pc.items():
        assert checks.kind_of(name, spec) in checks.REGISTRY, name
        assert checks.paper_value(name, pc) is not None
    assert checks.paper_value("context_slope_F_s_thin", pc) == pc["slope_thin"]["paper"]


def test_paper_values_are_written_once_in_config():
    """No paper value of config paper_check is typed in the check code, a workflow script or a caption."""
    pc = config()["paper_check"]
    numbers = {str(spec["paper"]) for spec in pc.values() if isinstance(spec.get("paper"), float)}
    numbers |= {n.rstrip("0").rstrip(".") for n in numbers}
    files = [*(ROOT / "src" / "frontpile" / "checks").glob("*.py"), *(ROOT / "workflow").rglob("*.py"),
             *(ROOT / "workflow" / "report").glob("*.rst"), ROOT / "config" / "sensitivity.yaml"]
    for f in files:
        text = f.read_text()
        for n in numbers:
            if n in ("2", "2.0"):
                continue  # too common a token to search for
            assert not re.search(rf"(?<![\w.]){re.escape(n)}(?![\w.])", text), f"{n} typed in {f}"


def _points(**grid):
    base = {"k_on0": 3.0, "d": 10.0, "V": 50.0, "L": 1500.0, "refine": 1, "defect_fraction": 0.0, "defects": ""}
    keys = list(grid)
    return [{**base, **dict(zip(keys, vals))} for vals in zip(*grid.values())]


def test_select_skips_what_the_config_cannot_feed_and_says_why():
    pc = {"slope_thin": {"kind": "slope", "scenes": ["a", "b"], "paper": 0.0073, "tolerance": 0.3},
          "kendall": {"scenes": ["gone"], "paper": 130.0, "tolerance": 0.02},
          "velocity": {"scenes": ["v"], "paper": "< 0", "tolerance": 0.0}}
    run, skipped = checks.select(pc, {"a": _points(L=[1500.0]), "b": _points(L=[1500.0]),
                                      "v": _points(V=[25.0, 250.0])})
    assert list(run) == ["velocity"]
    assert skipped == {"slope_thin": "needs 2 values of L, the config has 1",
                       "kendall": "scene(s) gone not in this config"}
    rows = checks.skipped_rows(pc, skipped)
    assert [r["holds"] for r in rows] == ["skipped", "skipped"] and rows[0]["rule"].startswith("skipped: needs 2")
    assert set(rows[0]) == set(checks.COLUMNS)


def test_select_names_an_unknown_rule_or_a_missing_value():
    with pytest.raises(ValueError, match=r"paper_check\.x: unknown kind 'nope'"):
        checks.select({"x": {"kind": "nope", "scenes": ["a"], "paper": 1, "tolerance": 0}}, {"a": []})
    with pytest.raises(ValueError, match=r"paper_check\.x: no `paper` value"):
        checks.select({"x": {"kind": "slope", "scenes": ["a"], "paper_from": "y", "tolerance": 0}}, {"a": []})


def _summary():
    return pd.DataFrame({"scene": "v", "point": ["V~25", "V~250"], "V": [25.0, 250.0], "F0T_pN": 130.0,
                         "F_S": [300.0, 200.0], "F_S_lo": [290.0, 190.0], "F_S_hi": [310.0, 210.0]})


def test_a_crashing_check_fails_and_missing_data_is_a_row(monkeypatch):
    pc = {"velocity": {"scenes": ["v"], "paper": "< 0", "tolerance": 0.0}}
    rows = checks.evaluate(pc, pc, _summary(), pd.DataFrame(), 0.95)
    assert [r["holds"] for r in rows] == ["yes"] and rows[0]["paper"] == "< 0"

    def broken(ctx):
        raise ZeroDivisionError("a bug")

    monkeypatch.setitem(checks.REGISTRY, "velocity", checks.Kind(broken, lambda p, s: None))
    with pytest.raises(ZeroDivisionError, match="a bug"):
        checks.evaluate(pc, pc, _summary(), pd.DataFrame(), 0.95)

    def lacking(ctx):
        raise checks.NotEvaluable("no Phase-4 peaks")

    monkeypatch.setitem(checks.REGISTRY, "velocity", checks.Kind(lacking, lambda p, s: None))
    (row,) = checks.evaluate(pc, pc, _summary(), pd.DataFrame(), 0.95)
    assert row["holds"] == "n/a" and row["rule"] == "not evaluable" and row["note"] == "no Phase-4 peaks"


def test_slope_interval_follows_the_confidence_level():
    L = np.array([1500.0, 3000.0, 5000.0, 10000.0])
    noise = np.array([0.02, -0.03, 0.01, 0.0])
    s = pd.DataFrame({"scene": "a", "L": L, "d": 10.0, "F0T_pN": 130.0, "n_traj_phase4": 10,
                      "F_S": 130.0 * (1 + 0.0073 * L / 10 + noise)})
    pc = {"slope_thin": {"kind": "slope", "scenes": ["a"], "paper": 0.0073, "tolerance": 0.3}}
    (r95,) = checks.evaluate(pc, pc, s, pd.DataFrame(), 0.95)
    (r50,) = checks.evaluate(pc, pc, s, pd.DataFrame(), 0.50)
    assert r95["ours"] == r50["ours"] and r95["holds"] == "yes"
    ratio = (r95["ours_hi"] - r95["ours"]) / (r50["ours_hi"] - r50["ours"])
    assert ratio == pytest.approx(1.959964 / 0.6744898, rel=1e-6)
    md = checks.to_markdown([r50], 0.5)
    assert "ours (50 % interval)" in md and "| slope_thin |" in md


# ------------------------------------------------------------------ the window rule
SIZES = np.array([50.0, 75.0, 100.0, 150.0, 200.0, 300.0, 500.0, 1000.0])


def _size_law(scene_of=lambda x: "thin_L"):
    """A synthetic summary: F_S / F_0T = 0.6 + 0.008 L/d up to 100 d, then 0.002 L/d more per d."""
    x = SIZES
    y = np.where(x <= 100, 0.6 + 0.008 * x, 1.4 + 0.002 * (x - 100))
    return pd.DataFrame({"scene": [scene_of(v) for v in x], "L": x * 10, "d": 10.0, "F0T_pN": 130.0,
                         "F_S": 130 * y, "F_s_mean": 130 * (y + 0.5), "n_traj_phase4": 100})


def _expected(lo, hi):
    from scipy import stats

    s = _size_law()
    x, y = s["L"] / s["d"], s["F_S"] / s["F0T_pN"]
    m = (x >= lo) & (x <= hi)
    return stats.linregress(x[m], y[m]).slope


def _checks(**over):
    pc = config()["paper_check"]
    pc = {k: v for k, v in pc.items() if k in ("slope_thin", "context_slope_F_s_thin",
                                                  "context_slope_wide_thin", "context_slope_local_thin")}
    # 1 / slope (the claims ledger sets it against the static front; the rule stays for the context)
    pc["front_size_thin"] = {"kind": "front_size", "slope_from": "slope_thin", "paper": 137.0, "tolerance": 0.5}
    for k, v in over.items():
        pc[k] = {**pc[k], **v}
    return pc


def _run(pc, summary, level=0.95):
    scenes = {s: [{"L": L, "d": 10.0} for L in g["L"]] for s, g in summary.groupby("scene")}
    run, skipped = checks.select(pc, scenes)
    assert not skipped, skipped
    return {r["check"]: r for r in checks.evaluate(pc, run, summary, pd.DataFrame(), level)}


def test_window_rule_fits_over_the_configured_window_and_the_window_changes_it():
    pc = _checks()
    lo, hi = pc["slope_thin"]["window_d"]
    rows = _run(pc, _size_law())
    r = rows["slope_thin"]
    assert r["ours"] == pytest.approx(_expected(lo, hi), rel=1e-12)
    assert r["ours"] != pytest.approx(_expected(0, 1e9), rel=1e-3)  # not the fit over every size
    assert f"window {lo:g}-{hi:g} d" in r["note"] and "other windows" in r["note"]
    for start in (75, 100, 150):  # the other windows ending where the rule ends
        assert f"{start:g}-{hi:g} d: {_expected(start, hi):.4g}" in r["note"]
    assert f"50-1000 d: {_expected(50, 1000):.4g}" in r["note"]  # and the widest the run holds
    rows2 = _run(_checks(slope_thin={"window_d": [150, 300]}), _size_law())
    assert rows2["slope_thin"]["ours"] == pytest.approx(_expected(150, 300), rel=1e-12)
    # the quantities that follow the rule follow its window too
    assert rows2["front_size_thin"]["ours"] == pytest.approx(1 / _expected(150, 300), rel=1e-12)
    assert rows2["context_slope_F_s_thin"]["ours"] == pytest.approx(_expected(150, 300), rel=1e-9)


def test_front_size_is_one_over_the_slope_with_its_interval():
    rows = _run(_checks(), _size_law())
    s, f = rows["slope_thin"], rows["front_size_thin"]
    assert f["ours"] == pytest.approx(1 / s["ours"], rel=1e-12)
    assert f["ours_lo"] == pytest.approx(1 / s["ours_hi"], rel=1e-12)
    assert f["ours_hi"] == pytest.approx(1 / s["ours_lo"], rel=1e-12)
    assert f["holds"] == ("yes" if abs(f["ours"] / 137.0 - 1) <= 0.5 else "no")
    assert "not an independent check" in f["rule"]
    assert f["scenes"] == s["scenes"] == "thin_L"


def test_optional_scenes_join_when_present_and_are_no_error_when_absent():
    pc = _checks()
    small = _size_law()
    small = small[small["L"] <= 5000]  # no 1000 d point, no thin_L_long scene
    rows = _run(pc, small)
    assert rows["context_slope_wide_thin"]["quantity"].endswith("150-500")
    both = _size_law(lambda x: "thin_L_long" if x == 1000 else "thin_L")
    rows = _run(pc, both)
    wide = rows["context_slope_wide_thin"]
    assert wide["holds"] == "context" and wide["quantity"].endswith("150-1000")
    assert wide["ours"] == pytest.approx(_expected(150, 1000), rel=1e-12)
    assert wide["scenes"] == "thin_L thin_L_long"
    assert rows["slope_thin"]["ours"] == pytest.approx(_expected(50, 300), rel=1e-12)
    local = rows["context_slope_local_thin"]
    assert local["holds"] == "context" and local["ours"] == pytest.approx(0.008, rel=1e-9)
    assert local["note"].count(" d: ") == len(SIZES) - 1


def test_a_window_with_too_few_planned_sizes_is_skipped():
    pc = _checks()
    run, skipped = checks.select(pc, {"thin_L": [{"L": 5000.0, "d": 10.0}, {"L": 3000.0, "d": 10.0}]})
    assert skipped["slope_thin"] == "needs 2 values of L in the window 50-300 d, the config has 1"
    assert skipped["front_size_thin"] == skipped["slope_thin"]
    assert "context_slope_wide_thin" in run


def test_slope_from_must_name_another_entry():
    with pytest.raises(ValueError, match=r"paper_check\.f\.slope_from: 'nope'"):
        checks.select({"f": {"kind": "front_size", "slope_from": "nope", "paper": 1.0, "tolerance": 0.1}}, {})


def test_a_two_size_window_has_no_interval():
    rows = _run(_checks(slope_thin={"window_d": [200, 300]}), _size_law())
    r, f = rows["slope_thin"], rows["front_size_thin"]
    assert r["ours"] == pytest.approx(0.002, rel=1e-9)
    assert np.isnan(r["ours_lo"]) and np.isnan(r["ours_hi"]) and np.isnan(f["ours_lo"]) and np.isnan(f["ours_hi"])
