"""The exact engine's store in the workflow: config key `solver`, the plan's per-point choice, the
operator file of each store, the memory requests (frontpile.operators.cost_model.predicted_memory_mb), and one
tiny real Snakemake run with a scene forced to banded against the same scene on dense.
"""

from __future__ import annotations

import copy
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))

import snakemake.utils as snakemake_utils  # noqa: E402  (a locked dependency: no skip)

from frontpile.operators.cost_model import STAGES, predicted_memory_mb  # noqa: E402
from frontpile.params import make_params  # noqa: E402
from frontpile.plan import ConfigError, make_plan, operator_memory_mb, simulate_memory_mb  # noqa: E402

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
THIN = {"H": 100, "d": 10}


def config(top: dict | None = None, **scenes) -> dict:
    """A small validated config: the given scenes (name -> scene dict), one figure naming the first."""
    cfg = {"scenes": scenes or {"s": {"grid": {"k_on0": [1, 3]}}}, **(top or {})}
    cfg["figures"] = {"f": {"script": "x.py", "scenes": [next(iter(cfg["scenes"]))], "title": "t"}}
    cfg = copy.deepcopy(cfg)
    snakemake_utils.validate(cfg, str(SCHEMA))
    return cfg


# ------------------------------------------------------------------------------ config checks
def test_schema_default_is_auto_and_a_scene_inherits_it():
    cfg = config()
    assert cfg["solver"] == "auto" and "solver" not in cfg["scenes"]["s"]
    plan = make_plan(cfg)
    assert {p.store for p in plan.points.values()} == {"dense"}  # L = 150 d: auto keeps dense


@pytest.mark.parametrize("top, scene, message", [
    ({"solver": "band"}, {}, "config: solver: expected one of auto, dense, banded, got 'band'"),
    ({}, {"solver": "band"}, "config: scenes.s.solver: expected one of auto, dense, banded, got 'band'"),
    ({"solver": "banded", "engine": "stepped"}, {},
     "config: solver: banded refused at point s/k_on0~1 (engine=stepped: the banded store serves the exact engine"),
])
def test_bad_solver_is_one_line_naming_the_key(top, scene, message):
    cfg = config(top, s={"grid": {"k_on0": [1, 3]}, **scene})
    with pytest.raises(ConfigError) as e:
        make_plan(cfg)
    assert str(e.value).startswith(message) and "\n" not in str(e.value), str(e.value)


def test_auto_refusal_is_not_an_error():
    """auto (or dense) with dU = relaxed simply runs dense."""
    plan = make_plan(config({"solver": "auto"}, s={"params": {"dU": "relaxed", "L": 50000, **THIN},
                                                   "grid": {"k_on0": [1]}}))
    assert [p.store for p in plan.points.values()] == ["dense"]


# ------------------------------------------------------------------------------ the plan
def test_plan_resolves_the_solver_per_point():
    cfg = config({"solver": "dense"},
                 auto_L={"solver": "auto", "params": THIN, "grid": {"L": [1500, 80000]}},
                 forced={"solver": "banded", "params": THIN, "grid": {"L": [1500]}},
                 inherit={"params": THIN, "grid": {"L": [1500, 80000]}})
    plan = make_plan(cfg)
    got = {(p.scene, p.point): p.store for p in plan.points.values()}
    assert got == {("auto_L", "L~1500"): "dense", ("auto_L", "L~80000"): "banded",  # cost model: 8000 d banded
                   ("forced", "L~1500"): "banded", ("inherit", "L~1500"): "dense", ("inherit", "L~80000"): "dense"}
    # one operator file per (geometry, store): the banded id is the dense one plus _solver~banded
    dense_150 = plan.points[("inherit", "L~1500")].geometry
    assert plan.points[("auto_L", "L~1500")].geometry == dense_150
    assert plan.points[("forced", "L~1500")].geometry == dense_150 + "_solver~banded"
    assert plan.geometries[dense_150 + "_solver~banded"] == {**plan.geometries[dense_150], "solver": "banded"}
    assert "solver" not in plan.geometries[dense_150]  # a dense geometry's params are the former ones
    assert set(plan.geometries) == {p.geometry for p in plan.points.values()}


def test_point_ids_seeds_and_params_do_not_depend_on_the_solver():
    scenes = {"a": {"params": THIN, "grid": {"L": [1500, 3000], "k_on0": [0, 3]}, "trajectories": 5, "batch_size": 2},
              "b": {"params": {"L": 1500, "H": 1000}, "points": [{"k_on0": 1}, {"V": 20}]}}
    plans = {s: make_plan(config({"solver": s}, **scenes)) for s in ("auto", "dense", "banded")}
    ref = plans["dense"]
    for s, plan in plans.items():
        assert plan.scenes == ref.scenes, s
        for key, p in plan.points.items():
            q = ref.points[key]
            assert (p.point, p.swept, p.params, p.canon, p.n_traj, p.batches) == \
                   (q.point, q.swept, q.params, q.canon, q.n_traj, q.batches), (s, key)
            assert p.geometry.removesuffix("_solver~banded") == q.geometry
    assert {p.store for p in plans["banded"].points.values()} == {"banded"}
    assert ref.scenes["b"] == ["k_on0~1_V~50", "k_on0~3_V~20"]  # points alone: exactly the two listed


# ------------------------------------------------------------------------------ memory
def thin(L_d: float, **kw):
    return make_params({"L": L_d * 10.0, **THIN, **kw})


def test_memory_is_at_least_the_measured_peaks():
    measured_dense = {1000: 508, 2000: 1397, 5000: 7499}  # MB, peak RSS of a run from scratch (thin)
    measured_band = {150: 268, 5000: 451, 10000: 598}
    for L_d, mb in measured_dense.items():
        for stage in STAGES:
            assert predicted_memory_mb(thin(L_d), "dense", stage) >= mb, (L_d, stage)
    for L_d, mb in measured_band.items():
        for stage in STAGES:
            assert predicted_memory_mb(thin(L_d), "banded", stage) >= mb, (L_d, stage)
    assert predicted_memory_mb(thin(5000), "dense", "operator") >= 8 * 1024  # 8 GB at least: the dense operator of 5000 d
    band, dense = (predicted_memory_mb(thin(5000), s, "simulate") for s in ("banded", "dense"))
    assert band < dense / 5


def test_memory_is_monotone_and_follows_the_path():
    Ls = [60, 150, 500, 1000, 2000, 3000, 5000, 10000, 20000]
    for solver in ("dense", "banded"):
        for stage in STAGES:
            for H in (100, 1000):
                mb = [predicted_memory_mb(make_params({"L": L * 10.0, "H": H}), solver, stage) for L in Ls]
                assert mb == sorted(mb), (solver, stage, H, mb)
    # thicker strips never ask for less
    for solver in ("dense", "banded"):
        thick, thin_ = (predicted_memory_mb(thin(1000, H=H), solver, "operator") for H in (1000, 100))
        assert thick >= thin_
    # the store is decided before (the plan): auto is not one; a bad stage is an error
    with pytest.raises(ValueError, match="store: expected dense or banded"):
        predicted_memory_mb(thin(8000), "auto")
    with pytest.raises(ValueError, match="stage"):
        predicted_memory_mb(thin(100), "dense", "aggregate")


def test_plan_memory_requests_use_the_points_store():
    plan = make_plan(config(s={"params": THIN, "grid": {"L": [50000]}, "solver": "dense"},
                            b={"params": THIN, "grid": {"L": [50000]}, "solver": "banded"}))
    dense, band = plan.points[("s", "L~50000")], plan.points[("b", "L~50000")]
    assert operator_memory_mb(plan.geometries[dense.geometry]) >= 8 * 1024
    assert operator_memory_mb(plan.geometries[band.geometry]) <= 1500
    assert simulate_memory_mb(dense) >= 7499 and simulate_memory_mb(band) <= 1500


# ------------------------------------------------------------------------------ operator files
def test_band_operator_file_round_trip_and_kinds_are_told_apart(tmp_path):
    from frontpile.operators.band import build_band_operator, load_band_operator
    from frontpile.operators.condensed import build_operator, load_operator

    p = thin(30)
    bo = build_band_operator(p)
    bo.save(tmp_path / "b.npz")
    back = load_band_operator(tmp_path / "b.npz", p)
    for f in ("band", "rb", "cidx", "cval", "cp", "X", "free_dofs"):
        assert np.array_equal(getattr(back, f), getattr(bo, f)), f
    with np.load(tmp_path / "b.npz") as z:  # the file's keys, as saved operators have them
        assert np.array_equal(z["Sc"], bo.band) and np.array_equal(z["b_dofs"], bo.free_dofs)
    assert (back.tu, back.n_dof, back.key, back.store) == (bo.tu, bo.n_dof, bo.key, "banded")
    with pytest.raises(ValueError, match="banded operator, not a dense"):
        load_operator(tmp_path / "b.npz", p)
    build_operator(p).save(tmp_path / "d.npz")
    with pytest.raises(ValueError, match="not a band operator"):
        load_band_operator(tmp_path / "d.npz", p)
    with pytest.raises(ValueError, match="another geometry"):
        load_band_operator(tmp_path / "b.npz", thin(40))
    assert sorted(f.name for f in tmp_path.iterdir()) == ["b.npz", "d.npz"]  # atomic writes leave no temporary


# ------------------------------------------------------------------------------ through Snakemake
TINY = {"params": {"L": 600, "H": 100}, "grid": {"k_on0": [3]}, "trajectories": 2, "batch_size": 2,
        "record": {"curves": True}}
OUT = "results/sw"


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    """The repository's Snakefile on a copy of config/ plus two tiny scenes, one forced dense, one banded."""
    import shutil

    work = tmp_path_factory.mktemp("solver")
    shutil.copytree(ROOT / "config", work / "config")
    (work / "solver.yaml").write_text(yaml.safe_dump({"outdir": OUT, "scenes": {
        "tiny_dense": {**TINY, "solver": "dense"}, "tiny_banded": {**TINY, "solver": "banded"}}}))
    targets = [f"{OUT}/data/{t}/scene={s}/point=k_on0~3/trajs=0-1.parquet"
               for t in ("trajectories", "stats") for s in ("tiny_dense", "tiny_banded")]
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe) if exe.exists() else "snakemake", "--snakefile", str(ROOT / "Snakefile"), "--directory", str(work),
           "--profile", str(ROOT / "profiles" / "local"), "--cores", "2", "--configfile", "config/config.yaml",
           "solver.yaml", "--", *targets]
    res = subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, (res.stdout + res.stderr)[-6000:]
    return work / OUT, res


@pytest.mark.slow
def test_forced_banded_scene_builds_a_band_operator_and_equals_dense(tiny_run):
    import pandas as pd

    from frontpile.io import read_parquet_metadata

    out, res = tiny_run
    ops = sorted((out / "operators").glob("*.npz"))
    assert len(ops) == 2, ops
    (band,) = [f for f in ops if f.stem.endswith("_solver~banded")]
    (dense,) = [f for f in ops if f != band]
    assert band.stem == dense.stem + "_solver~banded"
    with np.load(band) as z:
        assert str(z["store"]) == "banded"
        n_f, w1 = z["Sc"].shape
        assert w1 < n_f / 10  # the band, not an n x n matrix
        assert all(a.ndim < 2 or a.shape[0] != a.shape[1] or a.shape[0] < 10 for a in (z[k] for k in z.files))
    with np.load(dense) as z:
        assert z["Sc"].shape[0] == z["Sc"].shape[1]  # the condensed operator
    for table in ("trajectories", "stats"):
        d, b = (pd.read_parquet(out / "data" / table / f"scene={s}" / "point=k_on0~3" / "trajs=0-1.parquet")
                for s in ("tiny_dense", "tiny_banded"))
        assert list(d.columns) == list(b.columns) and len(d) == len(b) > 0, table
        if table == "stats":
            assert (d["n_events"] == b["n_events"]).all() and (d["rng_seed"] == b["rng_seed"]).all()
        num = [c for c in d.columns if pd.api.types.is_float_dtype(d[c]) and c not in ("wall_s", "drift")]
        for c in num:
            x, y = d[c].to_numpy(), b[c].to_numpy()
            scale = max(float(np.nanmax(np.abs(x))), 1e-300) if np.isfinite(x).any() else 1.0
            assert np.allclose(x, y, rtol=1e-9, atol=1e-9 * scale, equal_nan=True), (table, c)
    metas = {s: read_parquet_metadata(out / "data" / "stats" / f"scene={s}" / "point=k_on0~3" / "trajs=0-1.parquet")
             for s in ("tiny_dense", "tiny_banded")}
    assert [metas[s]["solver"] for s in ("tiny_dense", "tiny_banded")] == ["dense", "banded"]
    assert metas["tiny_dense"]["seeds"] == metas["tiny_banded"]["seeds"]


def test_a_study_takes_the_solver_like_the_engine(tmp_path):
    from frontpile.study import StudyError, load_study

    schemas = ROOT / "workflow" / "schemas"
    model = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["model"]
    f = tmp_path / "st.yaml"
    f.write_text(yaml.safe_dump({"name": "st", "params": {"L": 600}, "grid": {"k_on0": [1]}}))
    assert [p.store for p in load_study(f, model, schemas).points] == ["dense"]
    forced = load_study(f, model, schemas, solver="banded")  # the config's solver, as the engine
    geo = forced.points[0].geometry
    assert geo.endswith("_solver~banded") and list(forced.geometries) == [geo]
    f.write_text(yaml.safe_dump({"name": "st", "params": {"L": 600}, "grid": {"k_on0": [1]}, "solver": "band"}))
    with pytest.raises(StudyError, match=rf"^{f}: solver: expected one of auto, dense, banded, got 'band'$"):
        load_study(f, model, schemas)
    f.write_text(yaml.safe_dump({"name": "st", "params": {"L": 600}, "grid": {"k_on0": [1]}, "solver": "banded",
                                 "engine": "stepped"}))
    with pytest.raises(StudyError, match=rf"^{f}: solver: banded refused at point st/k_on0~1 \(engine=stepped"):
        load_study(f, model, schemas)


# ------------------------------------------------------------------ the whole cost of a run
def _merged(*files) -> dict:
    cfg: dict = {}
    for f in files:
        snakemake_utils.update_config(cfg, yaml.safe_load((ROOT / f).read_text()))
    snakemake_utils.validate(cfg, str(SCHEMA))
    return cfg


def _per_event_choice(p) -> str:
    """auto as it chose before the whole cost: the memory cap, then the cheaper store per event."""
    from frontpile.operators import cost_model as solver

    if p.dU != "spring":  # the banded store served dU = spring only
        return "dense"
    n_b = solver.system_shape(p)[0]
    if solver.DENSE_BYTES_PER_NB2 * n_b * n_b > solver.available_bytes():
        return "banded"
    dense, band = solver.predicted_cost(p)
    return "banded" if band < dense else "dense"


#: points whose store the whole cost changes (none: every config's point keeps its operator and results)
FLIPPED: dict = {}


@pytest.mark.parametrize("files", [("config/config.yaml",), ("config/config.yaml", "config/quick.yaml"),
                                   ("config/config.yaml", "config/sensitivity.yaml", "config/extended.yaml")])
def test_the_whole_cost_keeps_every_configured_point_on_its_store(files, monkeypatch, tmp_path):
    monkeypatch.setenv("FRONTPILE_MEM_BYTES", str(24 * 2**30))  # the machine the configs were run on
    monkeypatch.chdir(tmp_path)  # no results tree: every operator is to be built
    plan = make_plan(_merged(*files))
    got = {k: p.store for k, p in plan.points.items() if p.store != _per_event_choice(make_params(p.params))}
    assert got == {k: v for k, v in FLIPPED.items() if k in plan.points}
    assert all(p.store_reason for p in plan.points.values())


def test_long_thin_strip_from_scratch_runs_banded_and_says_why(monkeypatch):
    from frontpile.operators import cost_model as solver

    monkeypatch.setenv("FRONTPILE_MEM_BYTES", str(24 * 2**30))
    p = make_params({"L": 50000, **THIN})  # 5000 d thin: dense is cheaper per event ...
    dense, band = solver.predicted_cost(p)
    assert dense < band
    c = solver.choose(p, "exact", "auto", u_max=2000, cached=False)  # ... but its condensation dominates
    assert c.store == "banded" and c.banded_s < c.dense_s / 5
    assert c.reason.startswith("auto: predicted") and "condensation" in c.reason and "against dense" in c.reason
    # a cached condensed operator saves the condensation, not the initial inverse
    cached = solver.choose(p, "exact", "auto", u_max=2000, cached=True)
    assert cached.dense_s == pytest.approx(c.dense_s - solver.operator_seconds(p, "dense"))
    assert "condensation cached" in cached.reason
    # many long trajectories pay the condensation back: dense again (the extended overlay's 5000 d point)
    assert solver.choose(p, "exact", "auto", u_max=p.L, n_traj=10, n_jobs=10, cached=False).store == "dense"
    # the memory cap refuses dense whatever the costs, and says so
    monkeypatch.setenv("FRONTPILE_MEM_BYTES", "1e9")
    capped = solver.choose(p, "exact", "auto", u_max=p.L, n_traj=10, n_jobs=10)
    assert capped.store == "banded" and "memory cap" in capped.reason
    # small N stays dense (the paper's default point)
    q = make_params({"L": 1500, **THIN})
    assert solver.choose(q, "exact", "auto").store == "dense"
    assert solver.choose(q, "exact", "dense").reason == "solver=dense requested"


def test_the_cli_logs_the_store_and_its_reason(capsys):
    from frontpile import cli

    assert cli.main(["simulate", "--set", "L=300", "--u-max", "60", "--json"]) == 0
    err = capsys.readouterr().err
    assert "frontpile: store dense: auto: predicted" in err and "against banded" in err, err


# ------------------------------------------------------------------ runtime requests
def test_runtime_requests_come_from_the_cost_model_and_grow_with_the_attempt():
    from frontpile.operators import cost_model as solver
    from frontpile.plan import operator_runtime_minutes, runtime_minutes

    cfg = config(s={"params": THIN, "grid": {"L": [1500, 10000, 30000]}, "trajectories": 10, "batch_size": 5})
    plan = make_plan(cfg)
    pts = [plan.points[("s", f"L~{L}")] for L in (1500, 10000, 30000)]
    mins = [runtime_minutes(p) for p in pts]
    assert mins[0] == solver.RUNTIME_FLOOR_MIN and mins[0] <= mins[1] < mins[2]  # small jobs sit at the floor
    for p in pts:
        q = make_params(p.params)
        job = solver.job_seconds(q, p.store, p.u_max * q.L, 5)
        assert runtime_minutes(p) * 60 >= solver.SAFETY * job  # the stated safety factor
        assert runtime_minutes(p) * 60 >= job + 120.0  # a first job's compilation on a fresh numba cache
        assert runtime_minutes(p, attempt=2) >= 2 * runtime_minutes(p) - 1  # a retry asks for about twice
        assert runtime_minutes(p, "0-0") <= runtime_minutes(p, "0-4")  # a short last batch asks less
    for geo in plan.geometries.values():
        assert operator_runtime_minutes(geo, attempt=2) > operator_runtime_minutes(geo) >= solver.RUNTIME_FLOOR_MIN
