"""Your own study (frontpile.study, workflow/study.smk, `make study`).

Fast: a bad study file gets one line naming the culprit, from load_study and from snakemake, and no
job starts; points, geometries and batches are the paper planner's; defaults are the paper's scene
defaults.  Slow (real Snakemake, a temporary directory holding a copy of config/): the tiny study
(config/studies/tiny.yaml, 4 points x 3 trajectories, L = 60 d) runs with its summary, figure and
report; its NaN rules hold; adding one grid value reruns only the new points and leaves the old
rows bit-identical; more trajectories plan only the new batches.  Wall times are printed, not
asserted.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from frontpile.params import PARAMETERS
from frontpile.study import COUNTS, STATISTICS, StudyError, load_study

ROOT = Path(__file__).resolve().parents[1]
SCHEMAS = ROOT / "workflow" / "schemas"
MODEL = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["model"]
TINY = yaml.safe_load((ROOT / "config" / "studies" / "tiny.yaml").read_text())
TIMEOUT_S = 900


def write_study(tmp_path, data, name="study.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def base(**changes):
    data = {"name": "bad", "grid": {"k_on0": [1, 3]}, "trajectories": 2}
    data.update(changes)
    return data


# ------------------------------------------------------------------------------------ validation
BAD = [
    (base(grid={"kon": [1, 3]}), "grid.kon: unknown key"),
    (base(params={"kk": 1}), "params.kk: unknown key"),
    (base(grid={"nu": [0.6]}), "grid.nu.0"),
    (base(grid={"L": [605]}), "point L=605: parameter L: must be a positive multiple of d"),
    (base(grid={"k_on0": []}), "grid.k_on0"),
    (base(trajectoires=3), "trajectoires: unknown key"),
    (base(trajectories=0), "trajectories"),
    (base(engine="fast"), "engine"),
    (base(plot={"y": ["F_x"]}), "plot.y: unknown statistic 'F_x'"),
    (base(plot={"x": "V"}), "plot.x: 'V' is not a varied parameter"),
    (base(plot={"colour": "k"}), "plot.colour: unknown key"),
    (base(record={"profiles_at": [2.0]}), "record.profiles_at: values beyond u_max = 1.4"),
    (base(min_phase4_peaks=2), "min_phase4_peaks needs stop_after_peaks"),
    ({"name": "bad", "trajectories": 2}, "give `grid` and/or `points`"),
    (base(name="no spaces"), "name"),
    (base(points=[{}]), "points[0]: empty point"),
    (base(grid={"k_on0": [1], "k": [1], "E": [1], "V": [1]}), "have no place in the figure"),
]


@pytest.mark.parametrize("data, culprit", BAD, ids=[c for _, c in BAD])
def test_bad_study_gets_one_line_naming_the_culprit(tmp_path, data, culprit):
    path = write_study(tmp_path, data)
    with pytest.raises(StudyError) as err:
        load_study(path, MODEL, SCHEMAS)
    msg = str(err.value)
    assert "\n" not in msg and msg.startswith(str(path)) and culprit in msg, msg


def test_bad_yaml_and_missing_file(tmp_path):
    (tmp_path / "broken.yaml").write_text("name: x\ngrid: {k: [1\n")
    for path in (tmp_path / "broken.yaml", tmp_path / "missing.yaml"):
        with pytest.raises(StudyError) as err:
            load_study(path, MODEL, SCHEMAS)
        assert "\n" not in str(err.value) and str(path) in str(err.value)


def test_defaults_are_the_paper_scene_defaults(tmp_path):
    study = load_study(write_study(tmp_path, {"name": "d", "grid": {"k": [0.3]}}), MODEL, SCHEMAS, engine="stepped")
    scene = yaml.safe_load((SCHEMAS / "config.schema.yaml").read_text())["$defs"]["scene"]["properties"]
    for key in ("trajectories", "batch_size", "u_max", "stop_after_peaks", "min_phase4_peaks"):
        assert study.spec[key] == scene[key]["default"], key
    assert study.spec["record"] == {k: v["default"] for k, v in scene["record"]["properties"].items()}
    assert study.spec["engine"] == "stepped"  # the config's engine when the study names none
    assert study.plot == {"x": "k", "hue": None, "panels": None, "y": ["F_S", "F_s", "F_max", "F_mean"], "logx": None}


def test_points_geometries_and_batches_are_the_paper_planners(tmp_path):
    from frontpile.plan import make_plan

    data = {"name": "s", "params": {"L": 600}, "grid": {"k_on0": [0, 1, 3.0], "E": [5, 10]},
            "points": [{"k_on0": 2, "H": 200}, {"k_on0": 1.0, "E": 5}], "trajectories": 7, "batch_size": 3}
    study = load_study(write_study(tmp_path, data), MODEL, SCHEMAS)
    scene = {k: v for k, v in data.items() if k != "name"}
    plan = make_plan({"model": MODEL, "scenes": {"s": scene}, "figures": {}})
    assert [p.point for p in study.points] == plan.scenes["s"]  # the repeated point counted once
    for p in study.points:
        q = plan.points[("s", p.point)]
        assert (p.swept, p.params, p.geometry, p.n_traj, p.batches) == (q.swept, q.params, q.geometry, q.n_traj,
                                                                          q.batches)
    assert study.geometries == plan.geometries
    assert study.varied == ["k_on0", "E", "H"] and study.plot["panels"] == "H"
    assert study.point("k_on0~0_E~5_H~100").n_traj == 1  # deterministic: one trajectory


@pytest.mark.parametrize("varied, n", [
    ({"points": [{"k_on0": 1}, {"E": 10}]}, 2),  # points alone: those two, not the defaults besides
    ({"grid": {"k_on0": [1, 3], "E": [5, 10]}}, 4),
    ({"grid": {"k_on0": [1, 3]}, "points": [{"k_on0": 1, "E": 10}, {"k_on0": 3}]}, 3),
])
def test_a_study_plans_exactly_its_grid_product_and_its_points(tmp_path, varied, n):
    study = load_study(write_study(tmp_path, {"name": "s", "params": {"L": 1500, "H": 100}, **varied}),
                       MODEL, SCHEMAS)
    assert len(study.points) == n, [p.point for p in study.points]
    if "grid" not in varied:
        assert "k_on0~3_E~5" not in [p.point for p in study.points]  # the study's params alone


def synthetic_summary(varied: dict):
    """A summary table over the product of ``varied`` with made-up statistics (some NaN)."""
    import itertools

    import pandas as pd

    rng = np.random.default_rng(1)
    rows = []
    for combo in itertools.product(*varied.values()):
        row = dict(zip(varied, combo))
        for s in STATISTICS:
            m = rng.uniform(50, 150)
            row.update({s: m, f"{s}_lo": m - rng.uniform(0, 10), f"{s}_hi": m + rng.uniform(0, 10)})
        rows.append(row)
    df = pd.DataFrame(rows)
    df.loc[0, ["F_S", "F_S_lo", "F_S_hi"]] = np.nan  # a point without Phase-4 peaks
    df.loc[1, ["F_s_lo", "F_s_hi"]] = np.nan  # a point with one trajectory
    return df


def test_sweep_plot_with_panels_and_a_categorical_x(tmp_path):
    import matplotlib.image as mpimg

    from frontpile.study import plot_study

    summary = synthetic_summary({"coupling": ["node", "patch"], "k_on0": [0.1, 1.0, 10.0], "E": [2.0, 5.0]})
    plot = {"x": "coupling", "hue": "k_on0", "panels": "E", "y": ["F_S", "F_s", "A_mean"], "logx": None}
    plot_study(summary, plot, tmp_path / "a.png", tmp_path / "a.pdf", title="synthetic")
    img = mpimg.imread(tmp_path / "a.png")
    assert img.shape[0] > 500 and img.shape[1] > 1000 and img[..., :3].std() > 0.05
    assert (tmp_path / "a.pdf").read_bytes()[:5] == b"%PDF-"
    plot_study(summary, dict(plot, x="k_on0", hue="coupling"), tmp_path / "b.png", tmp_path / "b.pdf")  # log x
    assert not list(tmp_path.glob(".*.tmp"))  # atomic writes leave no temporary file


def test_summary_table_names_a_missing_statistic():
    from frontpile.study import summary_table

    row = synthetic_summary({"k": [0.3]}).assign(point="k~0.3").drop(columns=["A_mean_hi"])
    with pytest.raises(KeyError, match="A_mean_hi"):
        summary_table([row], ["k"])


# ------------------------------------------------------------------------------- through snakemake
def snakemake(work, study, *args, timeout=TIMEOUT_S):
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe) if exe.exists() else "snakemake", "-s", str(ROOT / "workflow" / "study.smk"), "--directory",
           str(work), "--profile", str(ROOT / "profiles" / "local"), "--cores", "2", "--config", f"study={study}",
           *args]
    return subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=timeout)


def planned_jobs(res) -> list[tuple[str, dict]]:
    """(rule, wildcards) of every job of a dry run, without the target rule `study`."""
    jobs = []
    for line in (res.stdout + res.stderr).splitlines():
        m = re.match(r"^(?:local)?rule (\S+):$", line.strip())
        if m:
            jobs.append((m.group(1), {}))
            continue
        m = re.match(r"^wildcards: (.*)$", line.strip())
        if m and jobs:
            jobs[-1][1].update(dict(kv.split("=", 1) for kv in m.group(1).split(", ")))
    return [(r, w) for r, w in jobs if r != "study"]


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    work = tmp_path_factory.mktemp("study")
    shutil.copytree(ROOT / "config", work / "config")
    return work


@pytest.fixture
def fresh_work(tmp_path):
    """A working directory of its own, with nothing built in it (the module's ``work`` holds the tiny
    run's results once a test has asked for it, whatever the order the tests run in)."""
    shutil.copytree(ROOT / "config", tmp_path / "config")
    return tmp_path


def test_bad_study_starts_no_job(fresh_work):
    work = fresh_work
    bad = write_study(work, base(grid={"kon": [1, 3]}), "bad.yaml")
    res = snakemake(work, bad.name)
    assert res.returncode != 0
    lines = [ln for ln in (res.stdout + res.stderr).splitlines() if ln.strip()]
    assert lines[-1] == f"{bad.name}: grid.kon: unknown key (known: {' '.join(PARAMETERS)})", lines
    assert all(ln.startswith(("Using profile", "Config file")) for ln in lines[:-1]), lines  # snakemake's own
    assert not (work / "results").exists()
    res = subprocess.run([sys.executable, "-m", "frontpile.study", bad.name, "--schemas", str(SCHEMAS)], cwd=work,
                         capture_output=True, text=True)
    assert res.returncode == 2 and res.stderr.strip() == lines[-1] and not res.stdout


def test_slurm_profile_plans_the_study_alone(fresh_work):
    """`--profile profiles/slurm` alone, as the paper (dry run: nothing is submitted)."""
    import snakemake_executor_plugin_slurm  # noqa: F401  (locked: requirements/lock.in)

    from frontpile.operators.cost_model import RUNTIME_FLOOR_MIN

    work = fresh_work

    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe) if exe.exists() else "snakemake", "-s", str(ROOT / "workflow" / "study.smk"), "--directory",
           str(work), "--profile", str(ROOT / "profiles" / "slurm"), "--dry-run",
           "--config", "study=config/studies/tiny.yaml"]
    res = subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=TIMEOUT_S)
    assert res.returncode == 0, (res.stdout + res.stderr)[-3000:]
    rules = sorted(r for r, _ in planned_jobs(res))
    assert rules == sorted(["operator"] + ["study_simulate"] * 4 + ["study_point"] * 4
                           + ["study_summary", "study_figure"]), rules
    out = res.stdout + res.stderr
    assert "slurm_partition" not in out  # the partition is the user's to set (commented in the profile)
    assert f"runtime={RUNTIME_FLOOR_MIN}," in out  # the cost model's request (tiny jobs: the floor)
    assert not (work / "results").exists()


@pytest.fixture(scope="module")
def tiny_run(work):
    """The tiny study, run for real, then its report (wall time of both printed)."""
    t0 = time.perf_counter()
    res = snakemake(work, "config/studies/tiny.yaml")
    assert res.returncode == 0, (res.stdout + res.stderr)[-6000:]
    rep = snakemake(work, "config/studies/tiny.yaml", "--report", "results/studies/tiny/report.html")
    assert rep.returncode == 0, (rep.stdout + rep.stderr)[-3000:]
    elapsed = time.perf_counter() - t0
    print(f"[tiny study] 4 points x 3 trajectories (L = 60 d), run + report: {elapsed:.1f} s")
    return work / "results" / "studies" / "tiny", res


@pytest.mark.slow
def test_tiny_study_runs_only_its_own_rules(tiny_run):
    out, res = tiny_run
    rules = {r for r, _ in planned_jobs(res)}
    assert rules == {"operator", "study_simulate", "study_point", "study_summary", "study_figure"}, rules
    assert not (out.parents[1] / "data").exists() and not (out.parents[1] / "figures").exists()
    assert (out.parents[1] / "operators").is_dir()  # shared with the paper's run


@pytest.mark.slow
def test_the_paper_workflow_reuses_the_study_operator(tiny_run):
    """One operator per geometry: the paper's Snakefile finds the study's operator up to date."""
    out, _ = tiny_run
    work = out.parents[2]
    (work / "geo.yaml").write_text(yaml.safe_dump({"scenes": {"geo_probe": {"params": TINY["params"],
                                                                            "grid": {"k": [0.3]}}}}))
    (operator,) = (work / "results" / "operators").glob("*.npz")
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe) if exe.exists() else "snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory", str(work),
           "--profile", str(ROOT / "profiles" / "local"), "--cores", "1", "--dry-run",
           "--configfile", "config/config.yaml", "geo.yaml", "--", str(operator.relative_to(work))]
    res = subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=TIMEOUT_S)
    assert res.returncode == 0, (res.stdout + res.stderr)[-3000:]
    assert "Nothing to be done" in res.stdout + res.stderr, (res.stdout + res.stderr)[-3000:]


@pytest.mark.slow
def test_tiny_summary_columns_and_nan_rules(tiny_run):
    import pandas as pd

    out, _ = tiny_run
    summary = pd.read_parquet(out / "summary.parquet")
    stats = [c for s in STATISTICS for c in (s, f"{s}_lo", f"{s}_hi")]
    assert list(summary.columns[:3 + len(stats)]) == ["point", "k_on0", "k", *stats]
    assert set(COUNTS) | set(PARAMETERS) <= set(summary.columns)
    assert not any(c.startswith("swept_") for c in summary.columns)
    assert list(summary["point"]) == ["k_on0~0_k~0.3", "k_on0~0_k~0.6", "k_on0~3_k~0.3", "k_on0~3_k~0.6"]
    csv = pd.read_csv(out / "summary.csv")
    pd.testing.assert_frame_equal(csv[stats + ["k_on0", "k"]], summary[stats + ["k_on0", "k"]], check_exact=True)
    det = summary[summary["k_on0"] == 0]
    assert (det["n_run"] == 1).all()  # deterministic: one trajectory, so no interval
    assert det[[c for c in stats if c.endswith(("_lo", "_hi"))]].isna().all().all()
    for _, row in summary.iterrows():
        assert np.isnan(row["F_S"]) == (row["n_peaks_phase4"] == 0) == np.isnan(row["F_s"])
    kon = summary[summary["k_on0"] == 3]
    assert (kon["n_run"] == 3).all() and (kon["n_peaks_phase4"] > 0).all()
    for s in ("F_max", "F_S", "F_s", "A_mean"):
        assert (kon[f"{s}_lo"] <= kon[s]).all() and (kon[s] <= kon[f"{s}_hi"]).all(), s
    peaks = pd.read_parquet(out / "data" / "peaks")  # Hive dataset, as the paper's tables
    assert set(peaks["point"]) == set(summary["point"]) and peaks["traj"].max() == 2


@pytest.mark.slow
def test_tiny_figure_and_report(tiny_run):
    import matplotlib.image as mpimg

    out, _ = tiny_run
    img = mpimg.imread(out / "figures" / "tiny.png")
    assert img.shape[1] > 1000 and img[..., :3].std() > 0.05
    assert (out / "figures" / "tiny.pdf").read_bytes()[:5] == b"%PDF-"
    html = (out / "report.html").read_text(errors="replace")
    assert "tiny.png" in html and "summary.csv" in html  # both outputs the study wraps in report()


@pytest.mark.slow
def test_one_more_value_reruns_only_the_new_points(tiny_run):
    import pandas as pd

    out, _ = tiny_run
    work = out.parents[2]
    old = pd.read_parquet(out / "summary.parquet")
    old_files = {p: p.stat().st_mtime_ns for p in (out / "points").rglob("*.parquet")}
    old_files.update({p: p.stat().st_mtime_ns for p in (out / "data").rglob("*.parquet")})
    more = dict(TINY, grid={"k_on0": [0, 1, 3], "k": [0.3, 0.6]})
    study = write_study(work / "config" / "studies", more, "tiny_more.yaml").relative_to(work)
    dry = snakemake(work, study, "--dry-run")
    assert dry.returncode == 0, dry.stderr[-3000:]
    jobs = planned_jobs(dry)
    new = {"k_on0~1_k~0.3", "k_on0~1_k~0.6"}
    assert sorted(r for r, _ in jobs) == sorted(["study_simulate"] * 2 + ["study_point"] * 2
                                                 + ["study_summary", "study_figure"]), jobs
    assert {w["point"] for r, w in jobs if r in ("study_simulate", "study_point")} == new
    t0 = time.perf_counter()
    res = snakemake(work, study)
    assert res.returncode == 0, (res.stdout + res.stderr)[-6000:]
    print(f"[tiny study] one more k_on0 value (2 new points): {time.perf_counter() - t0:.1f} s")
    assert {p: p.stat().st_mtime_ns for p in old_files} == old_files  # no old batch or row rewritten
    now = pd.read_parquet(out / "summary.parquet")
    assert len(now) == 6 and set(now["point"]) - set(old["point"]) == new
    kept = now[now["point"].isin(old["point"])].reset_index(drop=True)
    pd.testing.assert_frame_equal(kept, old, check_exact=True)


@pytest.mark.slow
def test_more_trajectories_plan_only_the_new_batches(tiny_run):
    out, _ = tiny_run
    work = out.parents[2]
    study = write_study(work / "config" / "studies", dict(TINY, trajectories=6), "tiny_6.yaml").relative_to(work)
    dry = snakemake(work, study, "--dry-run")
    assert dry.returncode == 0, dry.stderr[-3000:]
    sims = [w for r, w in planned_jobs(dry) if r == "study_simulate"]
    det = {"k_on0~0_k~0.3", "k_on0~0_k~0.6"}  # deterministic: still one trajectory, nothing to add
    assert sorted((w["point"], w["trajs"]) for w in sims) == [("k_on0~3_k~0.3", "3-5"), ("k_on0~3_k~0.6", "3-5")]
    assert {w["point"] for r, w in planned_jobs(dry) if r == "study_point"} == {"k_on0~3_k~0.3", "k_on0~3_k~0.6"}
    assert not det & {w["point"] for w in sims}
