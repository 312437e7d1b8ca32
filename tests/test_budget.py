"""What a run may cost (frontpile.budget): sizes no job may have are refused before any job, in one
line naming the point, the parameter and the figure (the paper's workflow and a study through real
Snakemake, `python -m frontpile.study`, the CLI); the estimate's arithmetic; the calibration probe
and the line printed before a run, with a real probe.
"""

from __future__ import annotations

import copy
import math
import shutil
import subprocess
import sys
import types
from pathlib import Path

import pytest
import snakemake.utils as snakemake_utils
import yaml

from frontpile import budget
from frontpile.params import make_params
from frontpile.plan import make_plan

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
HUGE = {"params": {"L": 10000000000, "H": 100}, "points": [{"k_on0": 3}]}


def plan_of(scene: dict, limits: dict | None = None):
    cfg = {"scenes": {"s": scene}, "figures": {"f": {"script": "x.py", "scenes": ["s"], "title": "t"}},
           **({"limits": limits} if limits else {})}
    cfg = copy.deepcopy(cfg)
    snakemake_utils.validate(cfg, str(SCHEMA))
    return make_plan(cfg), cfg


def snakemake(*args, cwd, timeout=600):
    exe = Path(sys.executable).with_name("snakemake")
    return subprocess.run([str(exe) if exe.exists() else "snakemake", "--cores", "1", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=timeout)


# ------------------------------------------------------------------------------ refusal
def test_a_point_above_the_memory_of_a_job_is_refused_naming_point_parameter_and_figure():
    plan, cfg = plan_of(HUGE)
    with pytest.raises(budget.SizeError) as e:
        budget.check_points(plan.points.values(), cfg["limits"])
    msg = str(e.value)
    assert msg.startswith("config: point s/k_on0~3: L=1e+10: building its operator needs 47.6 TB of memory "
                          "(predicted, banded store), above this machine's memory"), msg
    assert "\n" not in msg


def test_the_caps_are_the_configs():
    thin = {"params": {"L": 20000, "H": 100}, "grid": {"k_on0": [3]}, "trajectories": 2, "batch_size": 2}
    plan, cfg = plan_of(thin)
    budget.check_points(plan.points.values(), cfg["limits"])  # 2000 d on this machine: fits
    plan, cfg = plan_of(thin, {"job_mem_mb": 1000})  # a cluster's cap per job, stated in the config
    with pytest.raises(budget.SizeError, match=r"point s/k_on0~3: L=20000: .* above limits\.job_mem_mb \(1 GB\)"):
        budget.check_points(plan.points.values(), cfg["limits"])
    many = {**thin, "trajectories": 100000, "batch_size": 100}
    plan, cfg = plan_of(many)
    with pytest.raises(budget.SizeError) as e:
        budget.check_points(plan.points.values(), cfg["limits"])
    assert "100000 trajectories need" in str(e.value) and "above limits.point_core_hours (20)" in str(e.value)
    plan, cfg = plan_of(many, {"point_core_hours": 1e6})
    budget.check_points(plan.points.values(), cfg["limits"])


def test_every_point_of_the_paper_and_its_overlays_passes():
    from snakemake.utils import update_config

    for extra in ([], ["extended.yaml"], ["sensitivity.yaml"], ["quick.yaml"]):
        cfg: dict = {}
        for f in ["config.yaml", *extra]:
            update_config(cfg, yaml.safe_load((ROOT / "config" / f).read_text()))
        snakemake_utils.validate(cfg, str(SCHEMA))
        budget.check_points(make_plan(cfg).points.values(), cfg["limits"])


def test_the_culprit_is_the_parameter_that_makes_the_strip_large():
    assert budget.culprit(make_params({"L": 1e10})) == "L=1e+10"
    assert budget.culprit(make_params({"L": 1500, "H": 1e7})) == "H=1e+07"
    assert budget.culprit(make_params({"L": 1500, "refine": 400})) == "refine=400"


def test_the_paper_workflow_stops_while_parsed_and_creates_nothing(tmp_path):
    shutil.copytree(ROOT / "config", tmp_path / "config")
    (tmp_path / "huge.yaml").write_text(yaml.safe_dump({"scenes": {"huge": HUGE}}))
    res = snakemake("--snakefile", str(ROOT / "Snakefile"), "--directory", str(tmp_path),
                    "--configfile", "config/config.yaml", "huge.yaml", cwd=tmp_path)  # a real run, not a dry one
    out = res.stdout + res.stderr
    assert res.returncode != 0
    assert "config: point huge/k_on0~3: L=1e+10: building its operator needs 47.6 TB of memory" in out, out[-3000:]
    assert "rule operator" not in out and "rule simulate" not in out
    assert not (tmp_path / "results").exists()


def test_a_study_stops_while_parsed_and_creates_nothing(tmp_path):
    shutil.copytree(ROOT / "config", tmp_path / "config")
    (tmp_path / "huge.yaml").write_text(yaml.safe_dump({"name": "huge", **HUGE}))
    line = ("huge.yaml: point k_on0~3: L=1e+10: building its operator needs 47.6 TB of memory (predicted, banded "
            "store), above this machine's memory")
    res = subprocess.run([sys.executable, "-m", "frontpile.study", "huge.yaml", "--schemas",
                          str(ROOT / "workflow" / "schemas")], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert res.returncode == 2 and res.stdout == ""
    assert len(res.stderr.strip().splitlines()) == 1 and res.stderr.startswith(line), res.stderr
    res = snakemake("-s", str(ROOT / "workflow" / "study.smk"), "--directory", str(tmp_path), "--config",
                    "study=huge.yaml", cwd=tmp_path)
    assert res.returncode != 0 and line in res.stderr, res.stderr[-3000:]
    assert not (tmp_path / "results").exists()


@pytest.mark.parametrize("assignment, culprit", [("L=1e10", "L=1e+10"), ("H=1e7", "H=1e+07")])
def test_the_cli_names_the_parameter_that_makes_a_run_impossible(assignment, culprit):
    from frontpile import cli

    res = subprocess.run([sys.executable, "-m", "frontpile", "simulate", "--set", assignment],
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == cli.EXIT_USAGE and res.stdout == ""
    err = res.stderr.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"frontpile: error: {culprit}: building its operator needs "), err
    assert "k_on0" not in err[0]


# ------------------------------------------------------------------------------ the estimate
def test_estimate_is_core_time_over_cores_never_below_the_longest_job():
    assert budget.estimate([60.0] * 10, cores=2) == (600.0, 300.0)
    assert budget.estimate([60.0] * 10, cores=1, factor=2.0) == (1200.0, 1200.0)
    assert budget.estimate([1000.0, 10.0], cores=4) == (1010.0, 1000.0)
    assert budget.estimate([], cores=2, compile_s=120.0) == (120.0, 60.0)


def test_job_seconds_are_the_cost_models():
    from frontpile.operators import cost_model as solver

    plan, _ = plan_of({"params": {"L": 1500, "H": 100}, "grid": {"k_on0": [3]}, "trajectories": 10, "batch_size": 5})
    pt = next(iter(plan.points.values()))
    p = make_params(pt.params)
    want = budget.JOB_START_S + solver.job_setup_seconds(p, "dense") + 5 * solver.trajectory_seconds(p, "dense", 1.4 * 1500)
    assert math.isclose(budget.job_seconds("simulate", pt, "0-4"), want)
    geo = plan.geometries[pt.geometry]
    assert math.isclose(budget.job_seconds("operator", geometry=geo),
                        budget.JOB_START_S + solver.operator_seconds(make_params(geo), "dense"))
    assert budget.job_seconds("aggregate") == budget.OTHER_JOB_S


def test_the_probe_measures_this_machine():
    pr = budget.probe()
    assert 0.05 < pr.syrk_factor < 50 and pr.wall_over_cpu >= 0.5 and pr.seconds < 120
    assert pr.factor >= min(pr.syrk_factor, pr.traj_factor if pr.traj_factor == pr.traj_factor else pr.syrk_factor)


def fake_workflow(seconds, cores=2):
    jobs = [types.SimpleNamespace(s=s) for s in seconds]
    return types.SimpleNamespace(dag=types.SimpleNamespace(needrun_jobs=lambda: jobs),
                                 global_resources={"_cores": cores}, executor_plugin=types.SimpleNamespace(name="local"))


def test_announce_prints_the_estimate_before_a_long_run_and_took_its_end(capsys):
    clock = budget.announce(fake_workflow([10.0]), lambda job: job.s)  # seconds: no probe, no line
    if not budget._engine_compiled():
        pytest.skip("the engine is not compiled yet: the estimate would include its compilation")
    assert capsys.readouterr().out == "" and "estimate_wall" not in clock
    clock = budget.announce(fake_workflow([100.0] * 12), lambda job: job.s)
    out = capsys.readouterr().out
    assert out.startswith("frontpile: estimate 12 jobs, ") and "core-min" in out and "probe factor" in out, out
    assert clock["estimate_wall"] >= 100.0
    budget.took(clock, True)
    assert capsys.readouterr().out.startswith("frontpile: finished after ")


def test_a_real_run_records_the_users_config_once_planned_and_says_what_it_took(tmp_path):
    """What `make paper CONFIG=mine.yaml` passes (FRONTPILE_REGISTER, FRONTPILE_BASE): the workflow records
    both in the tree once it has planned the run (rules/common.smk, onstart) and prints what it took."""
    import os

    from frontpile import overlays

    shutil.copytree(ROOT / "config", tmp_path / "config")
    scene = {"params": {"L": 600, "H": 100}, "grid": {"k_on0": [3]}, "trajectories": 1, "batch_size": 1}
    (tmp_path / "mine.yaml").write_text(yaml.safe_dump({"scenes": {"mine": scene}}))
    target = "results/data/stats/scene=mine/point=k_on0~3/trajs=0-0.parquet"
    env = {**os.environ, "FRONTPILE_REGISTER": "mine.yaml", "FRONTPILE_BASE": "config/config.yaml"}
    exe = Path(sys.executable).with_name("snakemake")
    res = subprocess.run([str(exe) if exe.exists() else "snakemake", "--cores", "1", "--snakefile", str(ROOT / "Snakefile"),
                          "--directory", str(tmp_path), "--configfile", "mine.yaml", "--", target], cwd=tmp_path,
                         capture_output=True, text=True, timeout=900, env=env)
    assert res.returncode == 0, (res.stdout + res.stderr)[-3000:]
    assert overlays.read("results", tmp_path) == ["mine.yaml"]
    assert overlays.recorded_bases("results", tmp_path) == ["config/config.yaml"]
    assert "frontpile: finished after " in res.stdout + res.stderr
