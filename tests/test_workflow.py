"""The paper workflow's plan and config checks (fast: no simulation).

The planning code (frontpile.plan) is tested directly; the
config checks are tested through real Snakemake, which must stop while parsing, before any job, naming the bad key.
"""

from __future__ import annotations

import copy
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))

import snakemake.utils as snakemake_utils  # noqa: E402  (a locked dependency: no skip)

from frontpile.params import PARAMETERS  # noqa: E402
from frontpile.plan import ConfigError, batches, make_plan  # noqa: E402

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
PAPER_FIGURES = {"fig1", "fig2", "fig3", "fig4", "fig5", "ed_fig1", "ed_fig2", "ed_fig3", "ed_fig4", "ed_fig5",
                 "ed_table1", "size_law", "slope_window"}


def load(name="config.yaml"):
    return yaml.safe_load((ROOT / "config" / name).read_text())


def validated(cfg):
    cfg = copy.deepcopy(cfg)
    snakemake_utils.validate(cfg, str(SCHEMA))
    return cfg


def merged(*cfgs):
    from snakemake.utils import update_config

    out = {}
    for c in cfgs:
        update_config(out, copy.deepcopy(c))
    return out


# ------------------------------------------------------------------------------ the schema
def test_schema_knows_exactly_the_simulator_parameters():
    schema = yaml.safe_load(SCHEMA.read_text())
    names = set(PARAMETERS)
    assert set(schema["properties"]["model"]["properties"]) == names
    assert set(schema["$defs"]["param_values"]["properties"]) == names
    assert set(schema["$defs"]["grid_values"]["properties"]) == names
    # and its defaults are the simulator's
    for name, spec in PARAMETERS.items():
        default = schema["properties"]["model"]["properties"][name]["default"]
        assert default == spec.default, name


def test_schema_value_checks_are_the_simulators():
    """Each parameter's value block of the schema ($defs) is params.value_schema of its Spec, and
    make_params accepts exactly the values the schema does at and beyond every bound."""
    from frontpile.params import CHECK_BOUNDS, ParameterError, make_params, value_schema

    defs = yaml.safe_load(SCHEMA.read_text())["$defs"]
    for name, spec in PARAMETERS.items():
        block = {k: v for k, v in defs[name].items() if k != "description"}
        assert block == value_schema(spec), name
    geometry_free = {"k", "f_b", "k_on0", "k_off0", "V", "kBT", "defect_fraction", "defect_seed", "rate_cutoff"}
    for name in geometry_free & set(PARAMETERS):
        spec = PARAMETERS[name]
        for key, bound in CHECK_BOUNDS[spec.check].items():
            step = 1 if spec.kind is int else 1e-6
            inside = {"minimum": bound, "maximum": bound, "exclusiveMinimum": bound + step,
                      "exclusiveMaximum": bound - step}[key]
            outside = {"minimum": bound - step, "maximum": bound + step, "exclusiveMinimum": bound,
                       "exclusiveMaximum": bound}[key]
            make_params({name: spec.kind(inside)})
            with pytest.raises(ParameterError):
                make_params({name: spec.kind(outside)})


def test_config_model_block_is_the_simulators_defaults():
    """config/config.yaml's `model:` block (a file users edit) repeats params.PARAMETERS exactly."""
    model = load()["model"]
    unknown = set(model) - set(PARAMETERS)
    assert not unknown, f"config.yaml model: unknown parameters {sorted(unknown)}"
    for name, value in model.items():
        default = PARAMETERS[name].default
        assert value == default and type(value) is type(default) or (
            isinstance(default, float) and isinstance(value, int) and float(value) == default), \
            f"config.yaml model.{name} = {value!r}, params.PARAMETERS default {default!r}"


def test_schema_fills_defaults():
    cfg = validated({"scenes": {"s": {"grid": {"k_on0": [1]}}},
                     "figures": {"f": {"script": "x.py", "scenes": ["s"], "title": "t"}}})
    scene = cfg["scenes"]["s"]
    assert scene["trajectories"] == 1 and scene["u_max"] == 1.4 and scene["record"]["curves"] is False
    assert cfg["model"]["E"] == 5 and cfg["outdir"] == "results" and cfg["plot"]["dpi"] == 200


# ------------------------------------------------------------------------------ the scenes
@pytest.fixture(scope="module")
def full():
    cfg = validated(load())
    return cfg, make_plan(cfg, ROOT / "workflow")


def test_every_paper_figure_has_a_rule_and_scenes(full):
    cfg, plan = full
    assert PAPER_FIGURES <= set(cfg["figures"])
    for name, fig in cfg["figures"].items():
        assert fig["scenes"], name
        assert all(plan.scenes[s] for s in fig["scenes"]), name


def _sizes(plan, scene):
    return sorted(plan.points[(scene, p)].params["L"] / plan.points[(scene, p)].params["d"] for p in plan.scenes[scene])


def test_L_sweeps_cover_the_papers_sizes_and_the_1000_d_points_are_the_extended_overlays(full):
    cfg, plan = full
    assert _sizes(plan, "thin_L") == _sizes(plan, "bell_L") == [50, 75, 100, 150, 200, 300, 500]
    assert _sizes(plan, "thick_L") == [100, 150, 200, 300, 500]
    assert "thin_L_long" not in plan.scenes and "thick_L_long" not in plan.scenes
    ecfg = validated(merged(load(), load("extended.yaml")))
    eplan = make_plan(ecfg, ROOT / "workflow")
    for scene in ("thin_L_long", "thick_L_long"):
        pts = [eplan.points[(scene, p)] for p in eplan.scenes[scene]]
        assert [p.params["L"] / p.params["d"] for p in pts] == [1000]
        assert all(p.n_traj == 100 and p.batch_size == 5 for p in pts), scene
    # the size-law figure and the slope checks read them where they exist, fig1 / fig3 never need them
    assert plan.figures["size_law"]["scenes"] == ["thin_L", "bell_L"]
    assert eplan.figures["size_law"]["scenes"] == ["thin_L", "bell_L", "thin_L_long", "thin_L_extended",
                                                   "bell_L_extended"]
    assert plan.checks["slope_thin"]["scenes"] == ["thin_L"]
    assert eplan.checks["context_slope_wide_thin"]["scenes"] == ["thin_L", "thin_L_long"]
    assert eplan.checks["context_slope_wide_thick"]["scenes"] == ["thick_L", "thick_L_long"]
    for fig in ("fig1", "fig3"):
        assert not any(s.endswith("_long") for s in cfg["figures"][fig]["scenes"]), fig


def test_every_stochastic_F_point_runs_the_papers_100_trajectories_and_former_batches_hold(full):
    """make paper runs the paper's counts (100 trajectories at every F_s / F_S point, the Bell scenes
    included); the points of the former grids keep their batches (so a results tree that has them
    runs no new job for them), and the new small points run in jobs of up to 100 trajectories."""
    cfg, plan = full
    for scene in ("thin_kon", "thick_kon", "thin_L", "thick_L", "velocity", "bell_E", "bell_L"):
        pts = [plan.points[(scene, p)] for p in plan.scenes[scene]]
        stochastic = [p for p in pts if p.params["k_on0"] > 0 or p.params["breaking"] == "bell"]
        assert stochastic and all(p.n_traj == 100 for p in stochastic), scene
    former = {("thin_L", L): 50 for L in (1500, 3000, 5000)} | {("thick_L", L): 50 for L in (3000, 5000)}
    former |= {("bell_L", L): 5 for L in (1500, 3000, 5000)}
    for (scene, L), size in former.items():
        assert plan.points[(scene, f"L~{L}")].batch_size == size, (scene, L)
    assert all(plan.points[("bell_E", p)].batch_size == 50 for p in plan.scenes["bell_E"])
    assert [plan.points[("thin_L", f"L~{L}")].batch_size for L in (500, 750, 1000, 2000)] == [100, 100, 100, 50]
    assert plan.points[("bell_L", "L~2000")].batch_size == 25


def test_batch_sizes_entries_match_by_value_and_name_unknown_parameters():
    cfg = merged(load(), {"scenes": {"thin_L": {"batch_sizes": [{"L": [500.0, 3000], "batch_size": 7}]}}})
    plan = make_plan(validated(cfg))
    assert [plan.points[("thin_L", f"L~{L}")].batch_size for L in (500, 750, 3000)] == [7, 50, 7]
    assert plan.points[("thin_L", "L~500")].batches[:2] == ["0-6", "7-13"]
    bad = merged(load(), {"scenes": {"thin_L": {"batch_sizes": [{"LL": [500], "batch_size": 7}]}}})
    with pytest.raises(ConfigError, match=r"scenes\.thin_L\.batch_sizes\[0\]\.LL: unknown parameter"):
        make_plan(validated(bad))


def test_optional_scenes_are_scenes_of_some_config_file():
    """An optional scene that no file in config/ defines would be a typo that is silently never drawn."""
    defined = set()
    for f in (ROOT / "config").glob("*.yaml"):
        defined |= set((yaml.safe_load(f.read_text()) or {}).get("scenes") or {})
    for f in (ROOT / "config").glob("*.yaml"):
        c = yaml.safe_load(f.read_text()) or {}
        for where in ("figures", "paper_check"):
            for name, spec in (c.get(where) or {}).items():
                unknown = set(spec.get("optional_scenes") or []) - defined
                assert not unknown, f"{f.name}: {where}.{name}.optional_scenes: {sorted(unknown)}"


def test_a_figure_may_name_a_series_scene_that_is_only_optional(full):
    cfg, plan = full
    assert "thin_L_long" not in plan.figures["size_law"]["scenes"]
    bad = merged(load(), {"figures": {"size_law": {"options": {"series": {"threshold": ["thin_L", "thin_kon"]}}}}})
    with pytest.raises(ConfigError, match=r"figures\.size_law\.options\.series\.threshold: scene\(s\) thin_kon"):
        make_plan(validated(bad))


def test_sensitivity_overlay_adds_its_scenes_and_figure_and_keeps_the_paper_run(full):
    """config/sensitivity.yaml: the other attachment energies and a longer Phase-4 window at the
    paper's L sweep, plus a figure with a CSV table; the paper run's points are untouched."""
    cfg, plan = full
    scfg = validated(merged(load(), load("sensitivity.yaml")))
    splan = make_plan(scfg, ROOT / "workflow")
    for key, pt in plan.points.items():
        assert splan.points[key].params == pt.params and splan.points[key].batches == pt.batches, key
    added = {k: v for k, v in splan.points.items() if k not in plan.points}
    assert {k[0] for k in added} == {"thin_L_dU", "thin_L_window", "thick_L_dU"}
    dU = {v.params["dU"] for k, v in added.items() if k[0].endswith("_dU")}
    assert dU == {"relaxed", "total"}
    assert {v.params["L"] for v in added.values()} >= {1500, 10000} and all(v.n_traj == 20 for v in added.values())
    fig = scfg["figures"]["sensitivity"]
    assert fig["table"] is True and set(fig["options"]["series"]) and fig["options"]["paper_slope"]
    assert all(cfg["figures"][f].get("table") is False for f in cfg["figures"]  # schema default
               if f not in ("size_law", "slope_window"))
    bad = merged(load(), load("sensitivity.yaml"))
    bad["figures"]["sensitivity"]["options"]["series"]["u <= L"] = ["thin_L_dU", "thin_kon"]
    with pytest.raises(ConfigError, match=r"figures\.sensitivity\.options\.series\.u <= L: scene\(s\) thin_kon"):
        make_plan(validated(bad), ROOT / "workflow")


def test_k_on0_zero_with_threshold_breaking_runs_once(full):
    cfg, plan = full
    zero = [p for p in plan.points.values() if p.params["k_on0"] == 0]
    assert zero and all(p.n_traj == 1 and p.batches == ["0-0"] for p in zero if p.params["breaking"] == "threshold")
    kon = [p for p in plan.points.values() if p.scene == "thin_kon" and p.params["k_on0"] > 0]
    assert all(p.n_traj == 100 for p in kon)


def test_one_operator_per_geometry(full):
    cfg, plan = full
    geos = {p.geometry for p in plan.points.values()}
    assert geos == set(plan.geometries)
    # every thin L = 150 d point of every scene shares one operator (k_on0, V, breaking, defects do not matter)
    thin150 = {p.geometry for p in plan.points.values()
               if p.params["L"] == 1500 and p.params["H"] == 100 and p.params["E"] == 5 and p.params["refine"] == 1
               and p.params["coupling"] == "node"}
    assert len(thin150) == 1


def test_point_ids_are_canonical_paramspace_patterns():
    cfg = validated(merged(load(), {"scenes": {"thin_kon": {"grid": {"k_on0": [1, 1.0, 0.5, 3.0]}}}}))
    plan = make_plan(cfg)
    assert plan.scenes["thin_kon"] == ["k_on0~1", "k_on0~0.5", "k_on0~3"]
    p = plan.points[("thin_kon", "k_on0~1")]
    assert p.params["k_on0"] == 1.0 and p.canon["L"] == "1500"
    # several swept parameters: name~value joined by "_" (snakemake.utils.Paramspace, filename_params="*")
    assert "L~3000_k_on0~0.3" in plan.scenes["thin_profiles_L"]


def test_batches_are_stable_when_the_count_grows():
    small, large = batches(100, 25), batches(150, 25)
    assert small == large[: len(small)]
    assert batches(5, 2) == [(0, 1), (2, 3), (4, 4)]


def test_explicit_points_and_unknown_scene():
    cfg = load()
    plan = make_plan(validated(cfg))
    assert plan.scenes["defects_thin"][0] == "defect_fraction~0_defect_seed~0"
    bad = merged(cfg, {"figures": {"fig1": {"scenes": ["thin_curves", "nope"]}}})
    with pytest.raises(ConfigError, match=r"figures\.fig1\.scenes: unknown scene 'nope'"):
        make_plan(validated(bad))
    # a check whose scene the config lacks is skipped (with the reason), not an error ...
    gone = merged(cfg, {"paper_check": {"context_front_static_thin": {"scenes": ["nope"], "tolerance": 0.1}}})
    plan = make_plan(validated(gone))
    assert "context_front_static_thin" not in plan.checks and "nope" in plan.checks_skipped["context_front_static_thin"]
    # ... but a rule that does not exist is
    bad = merged(cfg, {"paper_check": {"slope_thin": {"kind": "slop"}}})
    with pytest.raises(ConfigError, match=r"paper_check\.slope_thin: unknown kind 'slop'"):
        make_plan(validated(bad))


@pytest.mark.parametrize("scene, ids", [
    ({"params": {"L": 1500, "H": 100}, "points": [{"k_on0": 1}, {"E": 10}]}, ["k_on0~1_E~5", "k_on0~3_E~10"]),
    ({"grid": {"k_on0": [1, 3], "V": [10, 20]}}, ["k_on0~1_V~10", "k_on0~1_V~20", "k_on0~3_V~10", "k_on0~3_V~20"]),
    ({"grid": {"k_on0": [1, 3]}, "points": [{"k_on0": 0.5, "E": 10}, {"k_on0": 3}]},
     ["k_on0~1_E~5", "k_on0~3_E~5", "k_on0~0.5_E~10"]),  # the grid's k_on0 = 3 given again: one point
])
def test_a_scene_plans_exactly_its_grid_product_and_its_points(scene, ids):
    """Points alone plan those points (an empty grid adds no point of the scene's params alone); a
    grid plans its product; both plan the product, then the points, a repeated point once."""
    cfg = validated({"scenes": {"s": scene}, "figures": {"f": {"script": "x.py", "scenes": ["s"], "title": "t"}}})
    plan = make_plan(cfg)
    assert plan.scenes["s"] == ids
    assert len(plan.points) == len(ids)


def test_physically_invalid_point_is_named():
    cfg = merged(load(), {"scenes": {"thin_L": {"grid": {"L": [1500, 1505]}}}})
    with pytest.raises(ConfigError, match=r"scenes\.thin_L \(point L=1505\).*parameter L"):
        make_plan(validated(cfg))


# ------------------------------------------------------------------------------ through Snakemake
@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    """A copy of the workflow (Snakefile, workflow/, config/, profiles/) to run Snakemake in."""
    d = tmp_path_factory.mktemp("wf")
    shutil.copy(ROOT / "Snakefile", d / "Snakefile")
    for sub in ("workflow", "config", "profiles"):
        shutil.copytree(ROOT / sub, d / sub, ignore=shutil.ignore_patterns("__pycache__"))
    return d


def snakemake(workdir, *args, timeout=300):
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe) if exe.exists() else "snakemake", "--cores", "1", *args]
    return subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout)


BAD = {
    "misspelt scene key": ({"scenes": {"thin_kon": {"trajectorys": 5}}}, ["trajectorys", "thin_kon"]),
    "misspelt top-level key": ({"figurs": {}}, ["figurs"]),
    "negative modulus": ({"model": {"E": -5}}, ["'E'", "-5"]),
    "negative modulus in a scene": ({"scenes": {"bell_E": {"grid": {"E": [1, -2]}}}}, ["'E'", "bell_E"]),
    "empty grid": ({"scenes": {"thin_kon": {"grid": {"k_on0": []}}}}, ["k_on0", "thin_kon"]),
    "unknown parameter in a grid": ({"scenes": {"thin_kon": {"grid": {"k_onn": [1]}}}}, ["k_onn"]),
    "figure naming an unknown scene": ({"figures": {"fig2": {"scenes": ["thin_profile_L"]}}},
                                       ["figures.fig2.scenes", "thin_profile_L"]),
    "misspelt solver in a scene": ({"scenes": {"thin_kon": {"solver": "band"}}},
                                   ["config: scenes.thin_kon.solver: expected one of auto, dense, banded, got 'band'"]),
    "banded solver the engine cannot run": ({"solver": "banded", "engine": "stepped"},
                                            ["config: solver: banded refused at point", "engine=stepped"]),
}


@pytest.mark.parametrize("case", list(BAD))
def test_bad_config_stops_before_any_job(workdir, case):
    overlay, words = BAD[case]
    path = workdir / f"bad_{case.replace(' ', '_')}.yaml"
    path.write_text(yaml.safe_dump(overlay))
    # a real run (not a dry run): it must fail while parsing, so no job starts and nothing is written
    res = snakemake(workdir, "--configfile", "config/quick.yaml", path.name)
    out = res.stdout + res.stderr
    assert res.returncode != 0, out
    for w in words:
        assert w in out, (w, out[-2000:])
    assert "localrule" not in out and "Job stats" not in out
    assert not (workdir / "results").exists()


def test_quick_and_full_dags_build(workdir):
    for args in ([], ["--configfile", "config/quick.yaml"], ["--configfile", "config/extended.yaml"],
                 ["--configfile", "config/sensitivity.yaml"]):
        res = snakemake(workdir, "--dry-run", "--quiet", "rules", *args)
        assert res.returncode == 0, res.stderr[-3000:]
        out = res.stdout + res.stderr
        for fig in PAPER_FIGURES:
            assert f"figure_{fig}" in out
        assert "paper_check" in out and "operator" in out
        assert ("figure_sensitivity" in out) == ("config/sensitivity.yaml" in args)


# ------------------------------------------------------------------------------ the rerun decision
def test_the_results_version_follows_the_engines_digests():
    """frontpile.jobs.ENGINE_DIGESTS is the sha256 of tests/digests.json (the engine's results bit for
    bit), so a change of the engine's results changes RESULTS_VERSION, the param that re-runs the
    simulate and operator jobs (tests/test_rerun.py starts Snakemake on it)."""
    import hashlib

    from frontpile import jobs

    digest = hashlib.sha256((ROOT / "tests" / "digests.json").read_bytes()).hexdigest()[:16]
    assert jobs.ENGINE_DIGESTS == digest, (
        f"tests/digests.json changed: set frontpile.jobs.ENGINE_DIGESTS = {digest!r} (every simulate job re-runs)")
    assert jobs.RESULTS_VERSION == f"{jobs.RESULTS_LAYOUT}-{digest}"


def test_the_simulate_and_operator_rules_are_commands_carrying_the_results_version():
    """Their code is not tracked (shell:, no script:), the results version is (params)."""
    for path, rule in (("rules/simulate.smk", "simulate"), ("rules/operators.smk", "operator"),
                       ("study.smk", "study_simulate")):
        text = (ROOT / "workflow" / path).read_text()
        body = text[text.index(f"rule {rule}:"):]
        body = body[:body.find("\nrule ", 1)] if "\nrule " in body[1:] else body
        assert "results=RESULTS_VERSION" in body and "script:" not in body and "shell:" in body, path
