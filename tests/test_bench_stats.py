"""The statistics of benchmarks/bench_stats.py and the log comparison of bench_drift.py, on known cases
(pure numpy: no trajectory is simulated)."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

import bench_drift  # noqa: E402
import bench_stats as bs  # noqa: E402


def test_identical_samples_give_zero_and_identical():
    t = bs.z_tests([1.0, 2.0, 4.0], [1.0, 2.0, 4.0])
    assert t["identical"] and t["z_paired"] == 0.0 and t["z_unpaired"] == 0.0 and t["max_abs_diff"] == 0.0
    assert bs.verdict(t) == "identical"


def test_paired_and_unpaired_z_on_a_known_case():
    a, b = np.array([1.0, 2.0, 3.0, 4.0]), np.array([0.0, 2.0, 2.0, 3.0])
    t = bs.z_tests(a, b)
    d = a - b  # 1, 0, 1, 1
    assert math.isclose(t["z_paired"], d.mean() / (d.std(ddof=1) / 2))
    assert math.isclose(t["z_unpaired"], (a.mean() - b.mean()) / math.sqrt(a.var(ddof=1) / 4 + b.var(ddof=1) / 4))
    assert t["max_abs_diff"] == 1.0 and t["n"] == 4


def test_nan_pairs_are_dropped_and_round_off_is_named():
    t = bs.z_tests([1.0, np.nan, 3.0, 5.0], [1.0, 2.0, 3.0 + 1e-12, 5.0 - 1e-12])
    assert t["n"] == 3 and not t["identical"]
    assert bs.verdict(t) == "round-off"
    far = bs.z_tests(np.arange(10.0), np.arange(10.0) + 100.0)
    assert bs.verdict(far) == "**fail**"


def _log(kinds, springs, F):
    n = len(kinds)
    return {"ev_u": np.arange(n, dtype=float), "ev_kind": np.array(kinds), "ev_spring": np.array(springs),
            "ev_site": np.array(springs), "ev_F_after": np.array(F, float), "F": np.array(F, float)}


def test_divergence_finds_the_first_differing_event():
    a = _log([1, 2, 1, 2], [0, 1, 2, 3], [1.0, 2.0, 3.0, 4.0])
    b = _log([1, 2, 2, 2], [0, 1, 2, 3], [1.0, 2.5, 3.0, 4.0])
    for d in (bs.divergence(a, b), bench_drift.divergence(a, b)):
        assert d["first_divergent_event"] == 2 and not d["identical_events"]
    assert bs.divergence(a, b)["max_dF_before"] == 0.5
    same = bs.divergence(a, a)
    assert same["identical_events"] and same["bitwise"] and same["first_divergent_event"] is None
