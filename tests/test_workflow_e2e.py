"""End to end: the quick scene set through real Snakemake, then incremental re-runs by dry run.

One real run of config/quick.yaml (the repository's Snakefile, a temporary working directory
holding a copy of config/; the session fixture `quick_local_run` in tests/conftest.py, which
tests/slurm/test_slurm.py compares its SLURM run with), then:
  * every figure (PNG + PDF), the paper check (CSV + Markdown) and the report exist and are not trivial;
  * the tables read back as one Hive-partitioned pyarrow dataset, with provenance in the metadata;
  * dry runs after config changes schedule exactly the jobs that must rerun: one k_on0 value
    -> that point, its scene's summary, the figures using the scene and the check; more
    trajectories -> only the new batches (and their dependants); a plot setting -> only figures.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow
import snakemake as _snakemake_package  # noqa: E402,F401  (locked: an import error fails, never skips)

OUT = "results/quick"


def registered_figures() -> list[str]:
    """The figures the quick run draws: the registry of config/config.yaml with config/quick.yaml's on top."""
    figs = {}
    for name in ("config.yaml", "quick.yaml"):
        figs.update(yaml.safe_load((ROOT / "config" / name).read_text()).get("figures") or {})
    return sorted(figs)


FIGURES = registered_figures()


def snakemake(workdir, *args, timeout=900):
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe) if exe.exists() else "snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory",
           str(workdir), "--profile", str(ROOT / "profiles" / "local"), "--cores", "2", *args]
    return subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout)


def overlay(workdir, name, data):
    path = workdir / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data))
    return ["--configfile", "config/quick.yaml", path.name]


def planned_jobs(res) -> list[tuple[str, dict]]:
    """(rule, wildcards) of every job of a dry run's output (a failed dry run plans nothing: it fails here)."""
    assert res.returncode == 0, (res.stdout + res.stderr)[-3000:]
    jobs, rule = [], None
    for line in (res.stdout + res.stderr).splitlines():
        m = re.match(r"^(?:local)?rule (\S+):$", line.strip())
        if m:
            rule = m.group(1)
            jobs.append((rule, {}))
            continue
        m = re.match(r"^wildcards: (.*)$", line.strip())
        if m and jobs and rule != "all":
            jobs[-1][1].update(dict(kv.split("=", 1) for kv in m.group(1).split(", ")))
    return [(r, w) for r, w in jobs if r != "all"]  # the target rule runs whenever anything does


def copy_of_run(work: Path, tmp_path: Path) -> Path:
    """A copy of the shared run's working directory (config, results, Snakemake's metadata, mtimes kept),
    for a test that runs jobs into it."""
    dst = tmp_path / "work"
    shutil.copytree(work, dst, symlinks=True)
    return dst


@pytest.fixture(scope="module")
def run(quick_local_run):
    """(workdir, seconds, result) of the one real run (tests/conftest.py; shared with tests/slurm)."""
    return quick_local_run.work, quick_local_run.elapsed, quick_local_run.result


def test_quick_set_runs(run):
    """The run completes every job; its time is printed, not asserted (timings belong in benchmarks/)."""
    work, elapsed, res = run
    assert res.returncode == 0, res.stderr[-3000:]
    n_jobs = int(re.search(r"^total\s+(\d+)", res.stdout + res.stderr, re.M).group(1))
    print(f"quick set: {n_jobs} jobs in {elapsed:.0f} s")


def test_every_figure_is_written_and_not_trivial(run):
    import matplotlib.image as mpimg
    from PIL import Image

    work = run[0]
    for name in FIGURES:
        png = work / OUT / "figures" / f"{name}.png"
        pdf = work / OUT / "figures" / f"{name}.pdf"
        assert png.stat().st_size > 20_000, name
        img = mpimg.imread(png)
        assert img.shape[0] >= 200 and img.shape[1] >= 300, name
        assert img[..., :3].std() > 0.05, f"{name} is blank"
        assert pdf.read_bytes()[:5] == b"%PDF-" and pdf.stat().st_size > 10_000, name
        with Image.open(png) as im:  # the run's provenance (figlib.Figure.save)
            assert {"frontpile_version", "git_commit", "lock_sha256"} <= set(im.text), (name, im.text)


def test_paper_check_is_the_ledger_and_the_context_rows_stay(run):
    """paper_check.csv: one row per claims-registry entry with a verdict; paper_context.csv: the
    config's paper_check entries (the window-rule slopes and the context rows)."""
    import pandas as pd

    from frontpile.checks import ledger

    work = run[0]
    rows = pd.read_csv(work / OUT / "paper_check.csv", keep_default_na=False)
    entries = ledger.load_registry(ROOT / "config" / "claims.yaml")
    assert list(rows["id"]) == [e["id"] for e in entries]
    assert set(rows["verdict"]) <= set(ledger.VERDICTS) and "holds" in set(rows["verdict"])
    assert (rows.loc[rows["verdict"] == "not testable", "rule"] == "").all()
    kendall = rows.set_index("id").loc["kendall"]
    assert kendall["verdict"] == "holds" and abs(float(kendall["value"]) - 129.1 / 130) < 1e-3
    md = (work / OUT / "paper_check.md").read_text()
    assert md.count("\n|") >= len(rows) + 1 and "| id |" in md
    table = pd.read_csv(work / OUT / "paper_context.csv")
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    assert set(table["check"]) == set(config["paper_check"])
    assert {"paper", "ours", "ours_lo", "ours_hi", "tolerance", "holds", "rule"} <= set(table.columns)
    stated = table[~table["check"].str.startswith("context_")]
    assert set(stated["holds"]) <= {"yes", "no"}, stated[["check", "holds", "note"]]
    context = table[table["check"].str.startswith("context_")]
    # F_s readings, widest windows, local slopes, static fronts: each thin and thick
    assert len(context) == 8 and set(context["holds"]) == {"context"}, context[["check", "holds", "note"]]
    assert context["rule"].str.contains("ours / paper = ").all()
    assert table["ours"].notna().all()


def test_tables_are_one_hive_dataset_with_provenance(run):
    import pyarrow.dataset as ds

    from frontpile.io import read_parquet_metadata

    work = run[0]
    peaks = ds.dataset(work / OUT / "data" / "peaks", partitioning="hive").to_table().to_pandas()
    assert {"scene", "point", "traj", "F_peak", "drop", "stick_length", "phase4", "k_on0", "L"} <= set(peaks.columns)
    assert peaks["scene"].nunique() > 5
    kon = peaks[(peaks["scene"] == "thin_kon") & (peaks["point"] == "k_on0~3")]
    assert kon["traj"].nunique() == 6 and (kon["k_on0"] == 3).all() and kon["phase4"].any()
    files = sorted((work / OUT / "data" / "stats").rglob("*.parquet"))
    meta = read_parquet_metadata(files[0])
    for key in ("parameters", "seeds", "frontpile_version", "git_commit", "scene", "point", "engine"):
        assert key in meta, key
    summary = ds.dataset(work / OUT / "data" / "summary", partitioning="hive").to_table().to_pandas()
    s = summary[(summary["scene"] == "thin_kon") & (summary["point"] == "k_on0~3")].iloc[0]
    assert s["n_run"] == 6 and s["F_S_lo"] <= s["F_S"] <= s["F_S_hi"] and s["F_s_lo"] <= s["F_s_mean"] <= s["F_s_hi"]
    zero = summary[(summary["scene"] == "thin_kon") & (summary["point"] == "k_on0~0")].iloc[0]
    assert zero["n_run"] == 1  # deterministic: run once
    for table in ("summary", "fronts"):  # a scene's tables: its points, analysis, seeding rule, provenance
        meta = read_parquet_metadata(next((work / OUT / "data" / table).rglob("*.parquet")))
        for key in ("scene", "points", "analysis", "seeds", "frontpile_version", "git_commit", "lock_sha256"):
            assert key in meta, (table, key)


def test_report_has_every_figure(run):
    work = run[0]
    res = snakemake(work, "--configfile", "config/quick.yaml", "--report", "report.html")
    assert res.returncode == 0, res.stderr[-3000:]
    html = (work / "report.html").read_text(errors="replace")
    missing = [f for f in FIGURES if f"{f}.png" not in html]
    assert not missing, f"the report lacks the registered figures {missing}"
    assert "paper_check" in html


def test_nothing_to_do_after_a_run(run):
    work = run[0]
    res = snakemake(work, "--dry-run", "--configfile", "config/quick.yaml")
    assert res.returncode == 0, res.stderr[-3000:]
    assert planned_jobs(res) == [], planned_jobs(res)


def test_changing_one_k_on0_reruns_only_that_point_and_dependants(run):
    work = run[0]
    args = overlay(work, "kon", {"scenes": {"thin_kon": {"grid": {"k_on0": [0, 0.3, 3, 5]}}}})
    res = snakemake(work, "--dry-run", *args)
    jobs = planned_jobs(res)
    rules = Counter(r for r, _ in jobs)
    assert rules == Counter({"simulate": 1, "aggregate": 1, "figure_fig1": 1, "paper_check": 1}), jobs
    sim = [w for r, w in jobs if r == "simulate"][0]
    assert sim == {"scene": "thin_kon", "point": "k_on0~5", "trajs": "0-5"}
    assert [w for r, w in jobs if r == "aggregate"][0] == {"scene": "thin_kon"}
    # --summary agrees: of the simulation tables only the new point's are pending
    res = snakemake(work, "--summary", *args)
    rows = [ln.split("\t") for ln in res.stdout.splitlines() if "/data/stats/" in ln]
    pending = [r[0] for r in rows if r[-1] == "update pending"]
    assert pending and all("point=k_on0~5" in p for p in pending), pending


def test_more_trajectories_run_only_new_batches(run):
    work = run[0]
    args = overlay(work, "more", {"scenes": {"thin_kon": {"trajectories": 12}}})
    jobs = planned_jobs(snakemake(work, "--dry-run", *args))
    sims = sorted((w["point"], w["trajs"]) for r, w in jobs if r == "simulate")
    # the deterministic point k_on0 = 0 still runs once; the others get seeds 6..11 only
    assert sims == [("k_on0~0.3", "6-11"), ("k_on0~10", "6-11"), ("k_on0~3", "6-11")], jobs
    assert Counter(r for r, _ in jobs) == Counter({"simulate": 3, "aggregate": 1, "figure_fig1": 1, "paper_check": 1})


def test_a_plot_setting_reruns_only_figures(run):
    work = run[0]
    args = overlay(work, "style", {"plot": {"dpi": 100, "palette": "mako"}})
    jobs = planned_jobs(snakemake(work, "--dry-run", *args))
    rules = Counter(r for r, _ in jobs)
    assert rules == Counter({f"figure_{f}": 1 for f in FIGURES}), jobs


def test_stale_files_are_listed_and_moved_aside_not_deleted(run):
    """workflow/stale.py: a batch file of a point the config no longer has is listed (Snakemake's
    --list-untracked, restricted to <outdir>/data and operators), and --move moves it, byte for
    byte, to <outdir>/stale/<time>/; every planned file stays and the workflow still has nothing to do."""
    work = run[0]
    peaks = work / OUT / "data" / "peaks"
    src = sorted(peaks.rglob("*.parquet"))[0]
    fake = peaks / "scene=thin_kon" / "point=k_on0~999" / "trajs=0-5.parquet"
    fake.parent.mkdir(parents=True)
    shutil.copy(src, fake)
    tracked = sorted(p for p in (work / OUT / "data").rglob("*.parquet") if p != fake)
    cmd = [sys.executable, str(ROOT / "workflow" / "stale.py"), "--outdir", OUT, "--", "--directory", str(work),
           "--configfile", "config/quick.yaml"]
    try:
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
        assert res.returncode == 0, res.stderr[-3000:]
        assert [ln for ln in res.stdout.splitlines() if ln.strip()] == [str(fake.relative_to(work))]
        res = subprocess.run(cmd[:2] + ["--move"] + cmd[2:], capture_output=True, text=True, timeout=300)
        assert res.returncode == 0, res.stderr[-3000:]
        assert not fake.exists()
        moved = list((work / OUT / "stale").rglob("trajs=0-5.parquet"))
        assert len(moved) == 1 and moved[0].read_bytes() == src.read_bytes()
        assert sorted((work / OUT / "data").rglob("*.parquet")) == tracked
        assert planned_jobs(snakemake(work, "--dry-run", "--configfile", "config/quick.yaml")) == []
    finally:
        shutil.rmtree(fake.parent, ignore_errors=True)
        shutil.rmtree(work / OUT / "stale", ignore_errors=True)


def test_sensitivity_figure_fits_the_paper_checks_slopes(run, tmp_path):
    """The slope-sensitivity figure (config/sensitivity.yaml's registry entry, here over the quick
    set's own L scenes) runs alone on existing tables, and its CSV repeats the paper check's fits:
    F_S slope = slope_thin / slope_thick, F_s slope = the context rows."""
    import matplotlib.image as mpimg
    import pandas as pd

    work = copy_of_run(run[0], tmp_path)  # the shared run's tree stays as it was
    spec = yaml.safe_load((ROOT / "config" / "sensitivity.yaml").read_text())["figures"]["sensitivity"]
    spec["scenes"] = ["thin_L", "thin_L_long", "thick_L", "thick_L_long"]
    spec["options"]["series"] = {"thin": ["thin_L", "thin_L_long"], "thick": ["thick_L", "thick_L_long"]}
    args = overlay(work, "sensitivity_quick", {"figures": {"sensitivity": spec}})
    target = f"{OUT}/figures/sensitivity.png"
    jobs = planned_jobs(snakemake(work, "--dry-run", target, *args))  # target first: --configfile takes nargs
    assert [r for r, _ in jobs] == ["figure_sensitivity"], jobs
    res = snakemake(work, target, *args)
    assert res.returncode == 0, res.stderr[-3000:]
    table = pd.read_csv(work / OUT / "figures" / "sensitivity.csv")
    check = pd.read_csv(work / OUT / "paper_context.csv", keep_default_na=False).set_index("check")
    paper = {100: 0.0073, 1000: 0.0037}
    for H, strip in ((100, "thin"), (1000, "thick")):
        for stat, name in (("F_S", f"slope_{strip}"), ("F_s", f"context_slope_F_s_{strip}")):
            row = table[(table["H_nm"] == H) & (table["statistic"] == stat)]
            assert len(row) == 1, table
            assert row["slope"].iloc[0] == pytest.approx(float(check.loc[name, "ours"]), rel=1e-9)
            assert row["ours_over_paper"].iloc[0] == pytest.approx(row["slope"].iloc[0] / paper[H], rel=1e-12)
    img = mpimg.imread(work / target)
    assert img[..., :3].std() > 0.05
    assert (work / OUT / "figures" / "sensitivity.pdf").read_bytes()[:5] == b"%PDF-"
