"""The speed-against-error bench: its statistics on known cases, and the `bench` target end to end.

* KS distance (identical samples 0, disjoint 1, equal to scipy's statistic), the bias and its
  standard error, the noise of n trajectories, the null mean of the KS distance, Richardson
  extrapolation, power-law fits, the Pareto front and the dt-bias fit, on inputs with known answers;
* the `bench` target is not part of `all`;
* the `bench` target through real Snakemake on config/bench_quick.yaml (tiny strips, a few seeds):
  every Parquet table and figure exists and is not trivial, and the numbers are sane.
"""

from __future__ import annotations

import json
import math
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import stats

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_dt import QUANTITIES, fit_dt_bias  # noqa: E402
from bench_plots import pareto_front  # noqa: E402
from benchlib import bias_se, fit_power_law, ks_critical, ks_distance, ks_null_mean, noise, richardson  # noqa: E402

TABLES = {
    "accuracy": {"family", "refine", "F0_pN", "F_ref_pN", "error_pN", "wall_s", "cpu_s", "is_default"},
    "accuracy_families": {"family", "order_3pt", "richardson_pN", "order_fit"},
    "dt_study": {"scheme", "engine", "dt", "seed", "F_mean", "F_max", "F_s", "wall_s", "cpu_s"},
    "dt_summary": {"scheme", "quantity", "bias", "bias_se", "ks", "noise", "below_noise"},
    "dt_fits": {"quantity", "slope", "slope_se", "dt_noise"},
    "engines": {"engine", "seed", "wall_s", "cpu_s", "n_events", "F_mean", "F_max"},
    "engines_summary": {"engine", "wall_mean_s", "us_per_event", "slower_than_exact"},
    "numba": {"mode", "wall_s"},
    "scaling": {"H_d", "L_d", "N", "operator_s", "operator_cpu_s", "setup_cpu_s", "cpu_s", "us_per_event"},
    "scaling_fits": {"H_d", "measure", "exponent", "exponent_se"},
}
FIGURES = ("accuracy", "dt_study", "scaling")


# ------------------------------------------------------------------------------ statistics
def test_events_per_net_change_counts_only_net_changes():
    from bench_breakdown import events_per_net_change

    # every spring changes once: one event per net change
    assert events_per_net_change(range(8), 4) == 1.0
    # 0 breaks and re-attaches (no net change) before 1, 2 change: 4 events for a window of 2
    assert events_per_net_change([0, 0, 1, 2], 2) == 2.0
    # no window closes: nan, not a made-up ratio
    assert math.isnan(events_per_net_change([5, 5, 5, 5], 2))
    # the open tail after the last full window is not counted
    assert events_per_net_change([0, 1, 2, 2, 2], 2) == 1.0


def test_immediate_reattachments_count_only_the_spring_just_broken():
    from bench_ideas import immediate_reattachments

    from frontpile.engine.layout import EV_ATTACH as A
    from frontpile.engine.layout import EV_BREAK as B

    kind = np.array([B, A, B, A, B, B, A, A])
    spring = np.array([3, 3, 4, 5, 6, 7, 7, 6])
    # 3 breaks and re-attaches next (yes); 4 breaks, 5 attaches (no); 7 breaks, re-attaches next
    # (yes); 6 re-attaches after another event (no)
    assert immediate_reattachments(kind, spring) == 2
    assert immediate_reattachments(kind[:1], spring[:1]) == 0


def test_row_reach_is_the_span_above_the_threshold_of_each_row():
    from bench_ideas import row_reach

    n = 9
    # entries decaying by 1e-3 per index from the diagonal: above 1e-16 of the peak within 5 of it
    P = np.array([[10.0 ** (-3 * abs(i - j)) for j in range(n)] for i in range(n)])
    reach = row_reach(P, tau=1e-16)
    # row 0 reaches 0..5, row 4 the whole row (0..8, |i - j| <= 4), row 8 3..8
    assert reach.tolist()[0] == 6 and reach[4] == 9 and reach[8] == 6
    assert (row_reach(np.ones((4, 4))) == 4).all()


def test_bench_readme_replaces_only_its_own_sections():
    """`bench.py readme` rewrites the sections of its blocks in bench_results.md and keeps every other
    section (bench_ab.py's, bench_stats.py's ...) as it was; a missing section is appended."""
    import bench

    text = ("# head\n\n## " + bench.TITLES["bench:engines"] + "\n\nold engines\n\n"
            "## Engine A/B, interleaved (bench_ab.py)\n\n<!-- bench:ab -->\nab table\n<!-- /bench:ab -->\n")
    new = bench.replace_sections(text, {"bench:engines": "new engines", "bench:dt": "new dt"})
    assert "old engines" not in new and "new engines" in new
    assert "<!-- bench:ab -->\nab table\n<!-- /bench:ab -->" in new and new.startswith(bench.HEAD)
    assert new.index("new engines") < new.index("## Engine A/B") < new.index("## " + bench.TITLES["bench:dt"])
    assert bench.replace_sections(new, {"bench:engines": "new engines", "bench:dt": "new dt"}) == new


def test_ks_distance_known_cases():
    rng = np.random.default_rng(1)
    x = rng.normal(size=50)
    assert ks_distance(x, x) == 0.0
    assert ks_distance(x, rng.permutation(x)) == 0.0
    assert ks_distance([1, 2, 3], [4, 5]) == 1.0
    assert ks_distance([4, 5], [1, 2, 3]) == 1.0
    assert ks_distance([1, 2], [2, 3]) == 0.5
    assert ks_distance([1, 2, np.nan], [1, 2]) == 0.0  # NaNs dropped
    for _ in range(20):
        a, b = rng.normal(size=rng.integers(5, 60)), rng.normal(0.3, 1.2, size=rng.integers(5, 60))
        assert ks_distance(a, b) == pytest.approx(stats.ks_2samp(a, b).statistic, abs=1e-12)


def test_ks_null_mean_and_critical_value():
    rng = np.random.default_rng(2)
    n = m = 100
    d = [ks_distance(rng.normal(size=n), rng.normal(size=m)) for _ in range(400)]
    # the asymptotic mean overestimates slightly at finite n (discreteness); 10 % covers it
    assert np.mean(d) == pytest.approx(ks_null_mean(n, m), rel=0.1)
    assert np.mean(np.array(d) > ks_critical(n, m, 0.05)) < 0.1
    assert ks_critical(n, m, 0.05) == pytest.approx(1.358 * math.sqrt(2 / 100), rel=1e-3)


def test_bias_and_its_standard_error():
    bias, se = bias_se([0.0, 2.0], [1.0, 3.0, 5.0])
    assert bias == 2.0
    assert se == pytest.approx(math.sqrt(2.0 / 2 + 4.0 / 3))  # var_a = 2, var_b = 4
    a = np.arange(10.0)
    assert bias_se(a, a) == (0.0, pytest.approx(math.sqrt(2 * a.var(ddof=1) / 10)))
    # the s.e. is right: the spread of the bias over many draws
    rng = np.random.default_rng(3)
    draws = [bias_se(rng.normal(0, 2, 40), rng.normal(1, 3, 60)) for _ in range(2000)]
    b = np.array([x[0] for x in draws])
    assert b.mean() == pytest.approx(1.0, abs=0.05)
    assert np.mean([x[1] for x in draws]) == pytest.approx(b.std(), rel=0.05)
    assert math.isnan(bias_se([1.0], [1.0, 2.0])[1])


def test_noise_of_n_trajectories():
    x = np.array([1.0, 3.0, 5.0, 7.0])
    assert noise(x, 100) == pytest.approx(x.std(ddof=1) / 10)
    assert noise(x, 4) == pytest.approx(x.std(ddof=1) / 2)


def test_richardson_recovers_order_and_limit():
    r = np.array([1, 2, 4, 8])
    F = 141.0 - 3.0 * r ** -2.0
    q, lim = richardson(F)
    assert q == pytest.approx(2.0) and lim == pytest.approx(141.0)
    q, lim = richardson(100 + 1.6 * np.log2(r))  # log creep: no limit
    assert q == pytest.approx(0.0, abs=1e-12) and math.isnan(lim)
    assert math.isnan(richardson([1.0, 2.0])[0])


def test_power_law_fit_and_pareto_front():
    N = np.array([100, 200, 500, 1000.0])
    f = fit_power_law(N, 3e-3 * N**2.2)
    assert f["exponent"] == pytest.approx(2.2) and f["prefactor"] == pytest.approx(3e-3)
    assert f["exponent_se"] == pytest.approx(0.0, abs=1e-9)
    cost = np.array([1.0, 2.0, 3.0, 4.0, 0.5])
    err = np.array([0.5, 0.6, 0.1, 0.2, 0.9])
    assert list(pareto_front(cost, err)) == [4, 0, 2]


def test_dt_bias_fit_recovers_a_linear_bias():
    rng = np.random.default_rng(4)
    c, m_ref, sd, n = 150.0, 240.0, 17.0, 400
    rows = [{"study": "reference", "quantity": q, "mean": m_ref, "sd": sd, "n": 1000, "noise": sd / 10,
             "bias_se": 0.0, "dt": np.nan} for q in QUANTITIES]
    for dt in (0.005, 0.01, 0.02, 0.05):
        for q in QUANTITIES:
            rows.append({"study": "dt", "quantity": q, "mean": m_ref + c * dt + rng.normal(0, sd / math.sqrt(n)),
                         "sd": sd, "n": n, "noise": sd / 10, "bias_se": 1.0, "dt": dt})
    fits = fit_dt_bias(pd.DataFrame(rows), {"dt": [0.005, 0.01, 0.02, 0.05], "fit_dt_max": 0.05})
    assert len(fits) == len(QUANTITIES)
    for _, f in fits.iterrows():
        assert abs(f["slope"] - c) < 4 * f["slope_se"]
        assert abs(f["intercept_minus_ref"]) < 4 * f["intercept_se"]
        assert f["dt_noise"] == pytest.approx(1.7 / abs(f["slope"]))


# ------------------------------------------------------------------------------ the target
def _snakemake(workdir, *args, timeout=600):
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe) if exe.exists() else "snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory",
           str(workdir), "--cores", "2", *args]
    return subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def bench_run(tmp_path_factory):
    work = tmp_path_factory.mktemp("bench")
    shutil.copytree(ROOT / "config", work / "config")
    res = _snakemake(work, "bench", "--configfile", "config/bench_quick.yaml")
    assert res.returncode == 0, (res.stdout + res.stderr)[-6000:]
    return work / "results" / "bench_quick", work


def test_bench_config_defaults_and_checks(tmp_path):
    import copy

    import yaml
    from snakemake.utils import validate

    cfg = {"scenes": {"s": {"grid": {"k_on0": [1]}}},
           "figures": {"f": {"script": "x.py", "scenes": ["s"], "title": "t"}}}
    validate(cfg, str(ROOT / "workflow" / "schemas" / "config.schema.yaml"))
    b = cfg["bench"]
    assert b["outdir"] == "results/bench" and b["dt_study"]["noise_trajectories"] == 100
    assert b["scaling"]["H_d"] == [10, 100] and b["accuracy"]["reference"]["element"] == "Q9"
    full = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    validate(copy.deepcopy(full), str(ROOT / "workflow" / "schemas" / "config.schema.yaml"))
    bad = copy.deepcopy(full)
    bad["bench"]["dt_study"]["dt"] = [0.01, -0.1]
    with pytest.raises(Exception, match="dt"):
        validate(bad, str(ROOT / "workflow" / "schemas" / "config.schema.yaml"))
    # the accuracy section's meaning is checked while the Snakefile is parsed
    from bench_accuracy import check_config

    acc = copy.deepcopy(full["bench"]["accuracy"])
    acc["reference"] = {"coupling": "node", "element": "Q8"}
    with pytest.raises(ValueError, match="bench.accuracy.reference"):
        check_config(acc)
    acc = copy.deepcopy(full["bench"]["accuracy"])
    acc["default"]["strip"] = "thick"
    with pytest.raises(ValueError, match="bench.accuracy.default.strip"):
        check_config(acc)


def test_all_does_not_include_the_bench(tmp_path):
    shutil.copytree(ROOT / "config", tmp_path / "config")
    res = _snakemake(tmp_path, "--dry-run", "--configfile", "config/quick.yaml")
    assert res.returncode == 0, (res.stdout + res.stderr)[-3000:]
    assert not re.search(r"^(local)?rule bench", res.stdout + res.stderr, re.M)
    res = _snakemake(tmp_path, "--dry-run", "bench", "--configfile", "config/bench_quick.yaml")
    assert res.returncode == 0, (res.stdout + res.stderr)[-3000:]
    jobs = res.stdout + res.stderr
    for rule in ("bench_accuracy", "bench_dt", "bench_engines", "bench_scaling", "bench_figures", "bench_report"):
        assert rule in jobs
    assert not re.search(r"^(local)?rule (simulate|operator|aggregate):", jobs, re.M)  # no paper job


def test_bench_writes_every_table(bench_run):
    out, _ = bench_run
    import bench

    from frontpile.io import read_parquet_metadata

    assert set(TABLES) == {stem for stems in bench.PARTS.values() for stem in stems}
    smk = (ROOT / "workflow" / "rules" / "bench.smk").read_text()
    for part, stems in bench.PARTS.items():  # the rule file lists the same tables
        assert f'"{part}": {json.dumps(list(stems))}' in smk, part

    for stem, cols in TABLES.items():
        f = out / f"{stem}.parquet"
        assert f.exists(), f
        df = pd.read_parquet(f)
        assert len(df) > 0 or stem == "numba", stem  # the smoke set skips the interpreted numba run
        assert cols <= set(df.columns), (stem, cols - set(df.columns))
        meta = read_parquet_metadata(f)
        assert {"machine", "config", "elapsed_s", "frontpile_version"} <= set(meta), stem


def test_bench_figures_and_report_are_not_trivial(bench_run):
    out, _ = bench_run
    for name in FIGURES:
        png, pdf = out / "figures" / f"{name}.png", out / "figures" / f"{name}.pdf"
        assert png.stat().st_size > 20_000, png
        assert pdf.stat().st_size > 5_000, pdf
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and pdf.read_bytes()[:5] == b"%PDF-"
    md = (out / "bench.md").read_text()
    for heading in ("Deterministic accuracy", "Time-step accuracy", "Engines side by side", "Fitted exponents"):
        assert heading in md
    assert md.count("|---") >= 5


def test_bench_numbers_are_sane(bench_run):
    out, _ = bench_run
    acc = pd.read_parquet(out / "accuracy.parquet")
    assert acc["is_default"].sum() == 1
    assert np.isfinite(acc["F_ref_pN"]).all() and (acc["wall_s"] > 0).all()
    assert (acc["F0_pN"] > 0.5 * acc["F0T_pN"]).all()
    fam = pd.read_parquet(out / "accuracy_families.parquet").set_index("family")
    assert fam.loc["patch Q9", "is_reference"]
    assert fam.loc["node Q4", "order_3pt"] < 0.25  # node coupling creeps, no limit
    dt = pd.read_parquet(out / "dt_summary.parquet")
    assert dt["ks"].between(0, 1).all()
    assert set(dt["study"]) == {"reference", "dt", "mesh"}
    # every bias is mean(scheme) - mean(reference) of the per-seed table, recomputed here with pandas
    runs = pd.read_parquet(out / "dt_study.parquet")
    ref_runs = runs[runs["study"] == "reference"]
    assert len(ref_runs) == 8  # config/bench_quick.yaml: reference_seeds
    for _, row in dt[dt["study"] != "reference"].iterrows():
        a = ref_runs[row["quantity"]].dropna()
        b = runs.loc[runs["scheme"] == row["scheme"], row["quantity"]].dropna()
        assert row["n"] == len(b) and row["n_ref"] == len(a)
        if len(a) > 1 and len(b) > 1:
            assert row["bias"] == pytest.approx(b.mean() - a.mean(), rel=1e-9, abs=1e-12)
            se = np.sqrt(a.var(ddof=1) / len(a) + b.var(ddof=1) / len(b))
            assert row["bias_se"] == pytest.approx(se, rel=1e-9, abs=1e-12)
    eng = pd.read_parquet(out / "engines_summary.parquet").set_index("engine")
    assert eng.loc["naive", "naive_minus_stepped_max_pN"] < 1e-6  # same decisions, same stream
    assert np.isfinite(eng["slower_than_exact"]).all() and (eng["slower_than_exact"] > 0).all()  # a ratio reported, not asserted
    sc = pd.read_parquet(out / "scaling_fits.parquet")
    assert set(sc["measure"]) == {"us_per_event", "operator_s", "setup_s", "events_per_d"}
    assert np.isfinite(sc.loc[sc["range"] == "all", "exponent"]).all()
