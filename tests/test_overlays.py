"""Overlays that add up (frontpile.overlays): the registry of a results tree, and with real Snakemake on
a copy of the quick run's tree (the session fixture `quick_local_run`, tests/conftest.py, left as it
is): paper, then a quick sensitivity overlay, then a quick extended one, then paper again runs
nothing; every summary counts every overlay's trajectories; `workflow/stale.py` lists nothing, and
after `drop` it lists the dropped overlay's files.  The request report (workflow/request_report.py)
runs over the quick run's tree too.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from frontpile import overlays

ROOT = Path(__file__).resolve().parents[1]
OUT = "results/quick"


# ------------------------------------------------------------------------------ the registry
def test_registry_adds_in_order_once_and_drops(tmp_path):
    for name in ("a.yaml", "b.yaml"):
        (tmp_path / name).write_text("{}\n")
    assert overlays.read("res", tmp_path) == [] and overlays.snakemake_args("res", (), tmp_path) == []
    assert overlays.add("res", ["b.yaml", "a.yaml"], tmp_path) == ["b.yaml", "a.yaml"]
    assert overlays.add("res", ["./b.yaml"], tmp_path) == ["b.yaml", "a.yaml"]  # listed once, keeps its place
    assert overlays.snakemake_args("res", ["base.yaml"], tmp_path) == ["--configfile", "base.yaml", "b.yaml", "a.yaml"]
    assert sorted(p.name for p in (tmp_path / "res").iterdir()) == ["overlays.txt"]  # no temporary file left
    assert overlays.drop("res", "b.yaml", tmp_path) == ["a.yaml"]
    with pytest.raises(overlays.OverlayError, match=r"overlay b.yaml: not run into res \(its overlays: a.yaml\)"):
        overlays.drop("res", "b.yaml", tmp_path)


def test_merge_appends_to_the_given_configfile_list(tmp_path):
    (tmp_path / "s.yaml").write_text("{}\n")
    overlays.add("res", ["s.yaml"], tmp_path)
    got = overlays.merge_args(["--directory", "w", "--configfile", "q.yaml", "--dry-run"], "res", tmp_path)
    assert got == ["--directory", "w", "--configfile", "q.yaml", "s.yaml", "--dry-run"]
    assert overlays.merge_args(["--dry-run"], "res", tmp_path) == ["--dry-run", "--configfile", "s.yaml"]


def test_a_tree_records_its_base_and_a_preview_records_nothing(tmp_path, monkeypatch):
    for name in ("q.yaml", "s.yaml", "my.yaml"):
        (tmp_path / name).write_text("{}\n")
    overlays.add("res", ["s.yaml"], tmp_path)
    assert overlays.set_bases("res", ["q.yaml"], tmp_path) == ["q.yaml"]
    assert overlays.read("res", tmp_path) == ["s.yaml"] and overlays.recorded_bases("res", tmp_path) == ["q.yaml"]
    # a call without --base takes the recorded one; --with comes last and is not registered
    assert overlays.snakemake_args("res", (), tmp_path, extra=["my.yaml"]) == ["--configfile", "q.yaml", "s.yaml", "my.yaml"]
    assert overlays.merge_args(["--dry-run"], "res", tmp_path) == ["--dry-run", "--configfile", "q.yaml", "s.yaml"]
    overlays.drop("res", "s.yaml", tmp_path)
    assert overlays.recorded_bases("res", tmp_path) == ["q.yaml"]  # dropping an overlay keeps the base
    monkeypatch.chdir(tmp_path)
    assert overlays.main(["--outdir", "res", "--with", "my.yaml"]) == 0
    assert overlays.read("res") == []
    assert overlays.main(["--outdir", "new", "--base", "q.yaml"]) == 0
    assert not (tmp_path / "new").exists()  # a tree not made yet: the workflow records its base once planned


def test_a_missing_overlay_is_one_line_naming_it(tmp_path, capsys):
    os.chdir(tmp_path)
    assert overlays.main(["--add", "config/nope.yaml"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["overlays: error: overlay config/nope.yaml: no such config file"]
    assert not (tmp_path / "results").exists()  # nothing written
    (tmp_path / "gone.yaml").write_text("{}\n")
    overlays.add("results", ["gone.yaml"])
    (tmp_path / "gone.yaml").unlink()
    assert overlays.main([]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "overlay gone.yaml does not exist" in err[0] and "drop-overlay OVERLAY=gone.yaml" in err[0]


# ------------------------------------------------------------------------------ real Snakemake
def _snakemake(work, *args, timeout=600):
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe) if exe.exists() else "snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory", str(work),
           "--profile", str(ROOT / "profiles" / "local"), "--cores", "2", *args]
    return subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=timeout)


def _quick_overlay(src: str, grids: dict) -> dict:
    """The overlay ``src`` with tiny grids (two trajectories, batches of one or two) over the quick set's L."""
    data = yaml.safe_load((ROOT / src).read_text())
    for name in QUICK_OWN & set(data["scenes"]):  # the quick set's own version of the scene stays
        del data["scenes"][name]
    for name, scene in data["scenes"].items():
        scene["grid"] = {**scene["grid"], "L": grids[name]}
        if "dU" in scene["grid"]:
            scene["grid"]["dU"] = ["relaxed"]
        scene["trajectories"] = 2
        scene["batch_size"] = min(scene.get("batch_size", 2), 2)
    return data


SENSITIVITY = {"thin_L_dU": [1500, 3000], "thin_L_window": [1500, 3000], "thick_L_dU": [1000, 1500]}
#: overlay scenes that config/quick.yaml defines itself (a quick version), left out of the quick overlays
QUICK_OWN = {"thin_L_long", "thick_L_long"}
EXTENDED = {"thin_L_extended": [1500, 3000], "thin_L_fronts": [1500, 3000], "bell_L_fronts": [1500, 3000],
            "bell_L_extended": [3000]}


def _jobs(res) -> list[str]:
    import re

    return [m.group(1) for m in re.finditer(r"^(?:local)?rule (\S+):$", res.stdout + res.stderr, re.M)
            if m.group(1) != "all"]


@pytest.mark.slow
def test_overlays_add_up_on_a_real_tree(quick_local_run, tmp_path):
    import pyarrow.dataset as ds
    from snakemake.utils import update_config, validate  # locked: a missing Snakemake fails, never skips

    from frontpile.plan import make_plan

    work = tmp_path / "tree"
    shutil.copytree(quick_local_run.work, work, symlinks=True, ignore=shutil.ignore_patterns("locks", "incomplete"))
    for name, src, grids in (("sensitivity_quick", "config/sensitivity.yaml", SENSITIVITY),
                             ("extended_quick", "config/extended.yaml", EXTENDED)):
        (work / "config" / f"{name}.yaml").write_text(yaml.safe_dump(_quick_overlay(src, grids)))

    def args():
        return overlays.snakemake_args(OUT, ["config/quick.yaml"], work)

    assert args() == ["--configfile", "config/quick.yaml"]  # the paper: no overlay yet, nothing to do
    assert _jobs(_snakemake(work, "--dry-run", *args())) == []
    for name in ("sensitivity_quick", "extended_quick"):  # each overlay target registers, then runs
        overlays.add(OUT, [f"config/{name}.yaml"], work)
        res = _snakemake(work, *args())
        assert res.returncode == 0, (res.stdout + res.stderr)[-4000:]
    assert overlays.read(OUT, work) == ["config/sensitivity_quick.yaml", "config/extended_quick.yaml"]
    res = _snakemake(work, "--dry-run", *args())  # the paper again, with the tree's overlays: nothing
    assert res.returncode == 0 and _jobs(res) == [], _jobs(res)
    assert (work / OUT / "figures" / "sensitivity.png").exists() and (work / OUT / "figures" / "size_law.png").exists()

    # every summary counts every overlay's trajectories: the plan of the merged config, point by point
    cfg: dict = {}
    for f in ["config/config.yaml", *args()[1:]]:  # the Snakefile's configfile, then the list
        update_config(cfg, yaml.safe_load((work / f).read_text()))
    validate(cfg, str(ROOT / "workflow" / "schemas" / "config.schema.yaml"))
    plan = make_plan(cfg)
    def table(name):
        return ds.dataset(str(work / OUT / "data" / name), partitioning="hive").to_table().to_pandas()

    summary, stats = table("summary"), table("stats")
    for scene in (*SENSITIVITY, *EXTENDED, "thin_L", "thin_kon"):
        for pid in plan.scenes[scene]:
            st = stats[(stats["scene"] == scene) & (stats["point"] == pid)]
            row = summary[(summary["scene"] == scene) & (summary["point"] == pid)]
            assert len(st) == plan.points[(scene, pid)].n_traj, (scene, pid, len(st))  # every batch on disk
            assert len(row) == 1 and int(row["n_traj_phase4"].iloc[0]) == int((st["n_peaks_phase4"] > 0).sum()), \
                (scene, pid, row)  # ... and in the point's summary

    stale = [sys.executable, str(ROOT / "workflow" / "stale.py"), "--outdir", OUT, "--", "--directory", str(work),
             "--configfile", "config/quick.yaml"]
    res = subprocess.run(stale, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0 and "nothing under" in res.stdout, res.stdout + res.stderr
    overlays.drop(OUT, "config/sensitivity_quick.yaml", work)  # `make drop-overlay`: its files become stale
    res = subprocess.run(stale, capture_output=True, text=True, timeout=300)
    listed = [ln for ln in res.stdout.splitlines() if ln.strip()]
    assert res.returncode == 0 and listed, res.stderr
    assert all("thin_L_dU" in ln or "thin_L_window" in ln or "thick_L_dU" in ln or "operators/" in ln for ln in listed)
    assert any("scene=thin_L_dU" in ln for ln in listed)


@pytest.mark.slow
def test_request_report_sets_each_request_against_its_job(quick_local_run, tmp_path):
    """workflow/request_report.py over the quick run: one row per simulate job with a log, its request
    the plan's, its measured time the log's span (start-up included) and at least the time spent in
    its trajectories; the exit status says whether a request is below its job. Whether the quick
    run's jobs fit their requests is the machine's speed, not the code's, so the negative control
    is a copy of the tree with one job's log stretched past its request."""
    import pandas as pd

    from frontpile.operators.cost_model import RUNTIME_FLOOR_MIN

    def report(work):
        csv = tmp_path / f"{work.name}.csv"
        cmd = [sys.executable, str(ROOT / "workflow" / "request_report.py"), "--directory", str(work),
               "--outdir", OUT, "--configfile", "config/quick.yaml", "--csv", str(csv)]
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
        assert res.returncode in (0, 1), res.stdout[-3000:] + res.stderr[-3000:]
        return res, pd.read_csv(csv)

    res, df = report(quick_local_run.work)
    logs = sorted((quick_local_run.work / OUT / "logs" / "simulate").rglob("*.log"))
    assert len(df) == len(logs) > 0
    assert (df.request_min >= RUNTIME_FLOOR_MIN).all() and (df.measured_s > 0).all()
    assert (df.trajectories_s <= df.measured_s + 0.01).all()  # trajectories run inside their job
    assert (res.returncode == 1) == bool((df.ratio < 1).any())
    print(f"[request_report] {res.stdout.strip().splitlines()[-1]}")

    work = tmp_path / "stretched"
    shutil.copytree(quick_local_run.work, work, symlinks=True, ignore=shutil.ignore_patterns("locks", "incomplete"))
    row = df.iloc[0]
    log = work / OUT / "logs" / "simulate" / f"scene={row.scene}" / f"point={row.point}" / f"trajs={row.trajs}.log"
    log.write_text("2000-01-01 00:00:00,000 INFO stretched: the job began long before its request\n" + log.read_text())
    res2, df2 = report(work)
    assert res2.returncode == 1, res2.stdout[-2000:]
    stretched = df2[(df2.scene == row.scene) & (df2.point == row.point) & (df2.trajs == row.trajs)]
    assert (stretched.ratio < 1).all() and len(stretched) == 1


# ------------------------------------------------------------------------------ a user's own config
def _planned_simulate_jobs(res) -> set[tuple[str, str, str]]:
    """(scene, point, trajs) of every simulate job a Snakemake dry run lists (grouped jobs indented)."""
    import re

    jobs, rule = set(), None
    for line in (res.stdout + res.stderr).splitlines():
        m = re.match(r"^(?:local)?rule (\S+):$", line.strip())
        if m:
            rule = m.group(1)
            continue
        m = re.match(r"^wildcards: scene=(\S+), point=(\S+), trajs=(\S+)$", line.strip())
        if m and rule == "simulate":
            jobs.add(m.groups())
    return jobs


def _tree_with_make(quick_local_run, tmp_path) -> Path:
    """A copy of the quick run's tree with the repository's Makefile, Snakefile, workflow and profiles
    beside it (linked), so the documented make command runs on it as in a checkout."""
    work = tmp_path / "tree"
    shutil.copytree(quick_local_run.work, work, symlinks=True, ignore=shutil.ignore_patterns("locks", "incomplete"))
    for name in ("Makefile", "Snakefile", "workflow", "profiles", "pyproject.toml", "requirements"):
        (work / name).symlink_to(ROOT / name)
    return work


@pytest.mark.slow
def test_a_users_config_previews_only_what_it_touches(quick_local_run, tmp_path):
    """`make quick CONFIG=my.yaml DRY=1` (README, "Changing a parameter", on the quick tree): a model
    default and a scene's grid changed in a file of the user's; the dry run lists exactly the batches of
    the points the change gives new parameters and of the new points, the tracked config is unchanged
    and nothing is recorded."""
    import hashlib

    from snakemake.utils import update_config, validate

    from frontpile.plan import make_plan

    work = _tree_with_make(quick_local_run, tmp_path)
    change = {"model": {"k_off0": 2}, "scenes": {"thin_kon": {"grid": {"k_on0": [0, 0.3, 3, 10, 5]}}}}
    (work / "my.yaml").write_text(yaml.safe_dump(change))
    tracked = {f: hashlib.sha256(f.read_bytes()).hexdigest() for f in sorted((ROOT / "config").glob("*.yaml"))}
    res = subprocess.run(["make", "quick", "CONFIG=my.yaml", "DRY=1", f"VENV={ROOT / '.venv'}", "PIP=1"], cwd=work,
                         capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, (res.stdout + res.stderr)[-4000:]
    assert "--configfile config/quick.yaml my.yaml --dry-run" in res.stdout  # the command it ran, printed

    def plan(*files):
        cfg: dict = {}
        for f in ("config/config.yaml", *files):
            update_config(cfg, yaml.safe_load((work / f).read_text()))
        validate(cfg, str(ROOT / "workflow" / "schemas" / "config.schema.yaml"))
        return make_plan(cfg)

    before, after = plan("config/quick.yaml"), plan("config/quick.yaml", "my.yaml")
    touched = {(s, pid, b) for (s, pid), p in after.points.items() for b in p.batches
               if (s, pid) not in before.points or before.points[(s, pid)].params != p.params}
    untouched = {(s, pid) for (s, pid), p in after.points.items() if (s, pid) in before.points} - {t[:2] for t in touched}
    assert ("thin_kon", "k_on0~5", "0-5") in touched and untouched  # a new point; the Bell scenes set k_off0
    assert _planned_simulate_jobs(res) == touched
    assert {s for s, _ in untouched} >= {"bell_E"}
    assert _jobs(res).count("operator") == 0  # no geometry changed
    assert {f: hashlib.sha256(f.read_bytes()).hexdigest() for f in tracked} == tracked
    assert "my.yaml" not in overlays.read(OUT, work)  # a preview records nothing


@pytest.mark.slow
def test_stale_judges_the_quick_tree_by_its_recorded_base(quick_local_run, tmp_path):
    """A tree that recorded no base is not judged against the paper's config (which would list, and
    `prune` move, the whole quick tree): one line, nothing moved; once the tree records
    config/quick.yaml (`make quick` does, as the overlays tool for a tree that exists), stale.py
    without any config file lists nothing."""
    work = _tree_with_make(quick_local_run, tmp_path)
    stale = [sys.executable, str(ROOT / "workflow" / "stale.py"), "--outdir", OUT, "--move", "--", "--directory", str(work)]
    files = sorted(p for p in (work / OUT / "data").rglob("*.parquet"))
    res = subprocess.run(stale, capture_output=True, text=True, timeout=300)
    assert res.returncode != 0 and "not to the tree results/quick/" in res.stderr, res.stdout + res.stderr
    assert sorted(p for p in (work / OUT / "data").rglob("*.parquet")) == files and not (work / OUT / "stale").exists()
    rec = subprocess.run([sys.executable, "-m", "frontpile.overlays", "--outdir", OUT, "--base", "config/quick.yaml"],
                         cwd=work, capture_output=True, text=True, timeout=120)
    assert rec.returncode == 0 and overlays.recorded_bases(OUT, work) == ["config/quick.yaml"], rec.stderr
    res = subprocess.run(stale, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0 and "nothing under" in res.stdout, res.stdout + res.stderr
