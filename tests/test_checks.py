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
    files = [ROOT / "src" / "frontpile" / "checks.py", *(ROOT / "workflow").rglob("*.py"),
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
