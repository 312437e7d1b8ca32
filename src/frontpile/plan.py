"""The workflow's plan: from the validated config to parameter points, batches and geometries.

Plain Python (snakemake only for its ``Paramspace`` naming, when installed), used by
``workflow/rules/common.smk``, ``workflow/rules/shared.smk`` and by the tests.

A *scene* is a set of parameter *points*: the Cartesian product of its ``grid`` plus its explicit
``points``, each on top of ``model`` and the scene's ``params``.  A point is named by the values of
the scene's swept parameters, written canonically (``snakemake.utils.Paramspace`` pattern
``name~value_name~value``; 1 and 1.0 are both ``1``, so they are one point).  Every point is
validated by :func:`frontpile.make_params` before any job exists.  The paper checks are split here
into those to run and those the config cannot feed (:func:`frontpile.checks.select`).  A figure's
(or check's) ``optional_scenes`` join its ``scenes`` where the config has them (``Plan.figures``:
the registry with each figure's scenes so resolved).

A point runs in batches of its scene's ``batch_size``, or of the first ``batch_sizes`` entry whose
parameter values it takes (so points added to a scene can run in larger jobs while the existing
points keep their batches).

The store of the exact engine (``solver``: top level, or per scene; :mod:`frontpile.operators.cost_model`) is
resolved here per point (:func:`frontpile.operators.cost_model.choose`: ``auto`` -> ``dense`` or ``banded`` by the
whole predicted cost of the point's trajectories and jobs, a dense operator already in the results
tree counting as built; a forced ``banded`` the point cannot run stops the plan).  It never enters a point's id,
seeds or columns; it enters only its operator file: a banded point's geometry id ends in
``_solver~banded`` (a band operator, no dense matrix), a dense point's is the plain geometry id.
"""

from __future__ import annotations

import dataclasses
import itertools
import json
import math
from pathlib import Path

import pandas as pd

from . import checks
from .batch import TABLES
from .operators import cost_model
from .operators.cost_model import STORE_REQUESTS, predicted_memory_mb
from .params import PARAMETERS, ParameterError, make_params

__all__ = ["ConfigError", "Point", "Plan", "make_plan", "canonical", "batches", "TABLES", "operator_memory_mb",
           "simulate_memory_mb", "runtime_minutes", "operator_runtime_minutes"]


GEOMETRY = [n for n, s in PARAMETERS.items() if s.geometry]


class ConfigError(ValueError):
    """The configuration is inconsistent; the message names the offending key."""


def canonical(params) -> dict[str, str]:
    """Canonical string of every parameter of a validated :class:`~frontpile.params.Params`."""
    return {k: str(v) for k, v in json.loads(params.canonical()).items()}


def batches(n_traj: int, batch_size: int) -> list[tuple[int, int]]:
    """Inclusive seed ranges of the jobs of a point: (0, b-1), (b, 2b-1), ... up to n_traj - 1.

    The ranges depend only on ``batch_size`` for all but the last, so raising ``n_traj`` keeps
    every full batch and adds new ones.

    >>> batches(5, 2)
    [(0, 1), (2, 3), (4, 4)]
    """
    return [(a, min(a + batch_size, n_traj) - 1) for a in range(0, n_traj, batch_size)]


def is_deterministic(p) -> bool:
    """Threshold breaking without re-attachment: every seed gives the same trajectory."""
    return p.breaking == "threshold" and p.k_on0 == 0


@dataclasses.dataclass(frozen=True)
class Point:
    scene: str
    point: str  # readable id, Paramspace pattern of the swept values
    swept: dict  # swept name -> canonical string
    params: dict  # every parameter, typed values (as make_params gives them)
    canon: dict  # every parameter, canonical strings
    geometry: str  # readable id of the condensed operator
    n_traj: int
    batch_size: int
    store: str = "dense"  # the exact engine's store, decided here once: "dense" or "banded"
    store_reason: str = ""  # why (frontpile.operators.cost_model.Choice.reason)
    u_max: float = 1.4  # the scene's u_max, in units of L

    @property
    def batches(self) -> list[str]:
        return [f"{a}-{b}" for a, b in batches(self.n_traj, self.batch_size)]


@dataclasses.dataclass
class Plan:
    points: dict  # (scene, point) -> Point
    scenes: dict  # scene -> list of point ids (config order)
    geometries: dict  # geometry id -> parameter dict of the geometry
    checks: dict = dataclasses.field(default_factory=dict)  # paper checks to run: name -> config entry
    checks_skipped: dict = dataclasses.field(default_factory=dict)  # name -> why it is skipped
    figures: dict = dataclasses.field(default_factory=dict)  # registry, optional scenes resolved

    def table(self) -> pd.DataFrame:
        rows = []
        for p in self.points.values():
            rows.append({"scene": p.scene, "point": p.point, "geometry": p.geometry, "solver": p.store,
                         "n_traj": p.n_traj, "batches": len(p.batches), **p.canon})
        return pd.DataFrame(rows)


def _paramspace_ids(df: pd.DataFrame) -> list[str]:
    """Readable ids via ``snakemake.utils.Paramspace`` when available (same pattern otherwise)."""
    try:
        from snakemake.utils import Paramspace
    except ImportError:  # pragma: no cover - the workflow always has snakemake
        return ["_".join(f"{c}~{v}" for c, v in row.items()) for _, row in df.iterrows()]
    return list(Paramspace(df, filename_params="*", param_sep="~").instance_patterns)


def geometry_id(canon: dict, store: str = "dense") -> str:
    """Readable id of a point's operator file: the geometry, plus ``_solver~banded`` for a band one
    (the config key's name, as the users' results trees have it)."""
    geo = "_".join(f"{n}~{canon[n]}" for n in GEOMETRY)
    return geo if store == "dense" else f"{geo}_solver~{store}"


def _store_request(config: dict, name: str, scene: dict) -> tuple[str, str]:
    """(requested store, config key it came from: ``solver``) of a scene, checked against STORE_REQUESTS."""
    if "solver" in scene:
        key, value = f"scenes.{name}.solver", scene["solver"]
    else:
        key, value = "solver", config.get("solver", "auto")
    if value not in STORE_REQUESTS:
        raise ConfigError(f"config: {key}: expected one of {', '.join(STORE_REQUESTS)}, got {value!r}")
    return value, key


def _decide_store(p, engine: str, requested: str, key: str, where: str, **run) -> cost_model.Choice:
    """The store a point runs on, decided once for the workflow (everything after reads
    ``Point.store``); a forced banded the point cannot run names the key and the point."""
    try:
        return cost_model.choose(p, engine, requested, **run)
    except ParameterError as e:
        why = str(e).removeprefix(f"solver={requested}: ")
        raise ConfigError(f"config: {key}: {requested} refused at point {where} ({why})") from None


def _run_shape(config: dict, name: str, scene: dict, p, canon: dict) -> dict:
    """What the whole-cost choice of a point's store weighs: u_max (nm), trajectories, jobs, and
    whether the results tree already holds the point's dense operator (its condensation is then paid)."""
    n_traj = 1 if is_deterministic(p) else int(scene.get("trajectories", 1))
    dense_file = Path(str(config.get("outdir", "results"))) / "operators" / f"{geometry_id(canon)}.npz"
    return dict(u_max=float(scene.get("u_max", 1.4)) * p.L, n_traj=n_traj,
                n_jobs=len(batches(n_traj, _scene_batch_size(name, scene, p))), cached=dense_file.is_file())


def operator_memory_mb(geometry: dict) -> int:
    """Memory request (MB) of the operator job of a plan geometry (:func:`frontpile.operators.cost_model.predicted_memory_mb`)."""
    g = dict(geometry)
    store = g.pop("solver", "dense")  # a band geometry names its store under the config's key
    return predicted_memory_mb(make_params(g), store, "operator")


def simulate_memory_mb(point: Point) -> int:
    """Memory request (MB) of one simulate job of ``point`` on its store."""
    return predicted_memory_mb(make_params(point.params), point.store, "simulate")


def _scene_points(name: str, scene: dict, model: dict) -> list[tuple[dict, dict]]:
    """(overrides, swept-values) pairs of a scene, grid product first, then explicit points."""
    grid = scene.get("grid") or {}
    out = []
    keys = list(grid)
    for key, values in grid.items():
        if not values:
            raise ConfigError(f"config: scenes.{name}.grid.{key}: empty grid (give at least one value)")
    # the product of an empty grid is one empty combination (the scene's params alone): a scene of
    # explicit points alone plans those points only
    for combo in itertools.product(*(grid[k] for k in keys)) if keys else ():
        out.append(dict(zip(keys, combo)))
    for i, pt in enumerate(scene.get("points") or []):
        if not pt:
            raise ConfigError(f"config: scenes.{name}.points[{i}]: empty point")
        out.append(dict(pt))
    if not out:
        raise ConfigError(f"config: scenes.{name}: no grid and no points")
    return out


def _same_value(value, wanted) -> bool:
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        try:
            return math.isclose(float(value), float(wanted), rel_tol=1e-12, abs_tol=0.0)
        except (TypeError, ValueError):
            return False
    return str(value) == str(wanted)


def _scene_batch_size(name: str, scene: dict, p) -> int:
    """The batch size of point ``p``: the first ``batch_sizes`` entry it matches, else ``batch_size``."""
    for i, entry in enumerate(scene.get("batch_sizes") or []):
        where = {k: v for k, v in entry.items() if k != "batch_size"}
        for key in where:
            if key not in PARAMETERS:
                raise ConfigError(f"config: scenes.{name}.batch_sizes[{i}].{key}: unknown parameter")
        if all(any(_same_value(getattr(p, k), v) for v in vals) for k, vals in where.items()):
            return int(entry["batch_size"])
    return int(scene.get("batch_size", 25))


def make_plan(config: dict, workflow_dir: str | Path | None = None) -> Plan:
    """Expand every scene of a (schema-validated) config; raise :class:`ConfigError` on nonsense."""
    model = dict(config.get("model") or {})
    try:
        make_params(model)
    except ParameterError as e:
        raise ConfigError(f"config: model: {e}") from None
    scenes_cfg = config["scenes"]
    engine = config.get("engine", "exact")
    points: dict = {}
    scenes: dict = {}
    geometries: dict = {}
    for name, scene in scenes_cfg.items():
        fixed = dict(scene.get("params") or {})
        requested, store_key = _store_request(config, name, scene)
        overrides = _scene_points(name, scene, model)
        swept_keys: list[str] = []
        for ov in overrides:
            for k in ov:
                if k not in swept_keys:
                    swept_keys.append(k)
        rows, metas = [], []
        for ov in overrides:
            values = {**model, **fixed, **ov}
            try:
                p = make_params(values)
            except ParameterError as e:
                where = ", ".join(f"{k}={v}" for k, v in ov.items())
                raise ConfigError(f"config: scenes.{name} (point {where}): {e}") from None
            canon = canonical(p)
            rows.append({k: canon[k] for k in swept_keys})
            metas.append((p, canon))
        df = pd.DataFrame(rows, columns=swept_keys).astype(str)
        ids = _paramspace_ids(df)
        scenes[name] = []
        for pid, (p, canon), (_, row) in zip(ids, metas, df.iterrows()):
            if pid in scenes[name]:
                continue  # the same point written twice (e.g. 1 and 1.0)
            n_traj = 1 if is_deterministic(p) else int(scene.get("trajectories", 1))
            u_max = float(scene.get("u_max", 1.4))
            choice = _decide_store(p, engine, requested, store_key, f"{name}/{pid}",
                                     **_run_shape(config, name, scene, p, canon))
            kind = choice.store
            geo = geometry_id(canon, kind)
            # a dense geometry's params stay exactly the former ones (no rerun of existing operators)
            geometries[geo] = {n: getattr(p, n) for n in GEOMETRY} | ({} if kind == "dense" else {"solver": kind})
            points[(name, pid)] = Point(
                scene=name, point=pid, swept=dict(row), params=p.as_dict(), canon=canon, geometry=geo,
                n_traj=n_traj, batch_size=_scene_batch_size(name, scene, p), store=kind, store_reason=choice.reason,
                u_max=u_max,
            )
            scenes[name].append(pid)
        for k, v in (scene.get("record") or {}).items():
            if k == "profiles_at" and any(x > scene.get("u_max", 1.4) * (1 + 1e-12) for x in v):
                raise ConfigError(f"config: scenes.{name}.record.profiles_at: values beyond u_max = "
                                  f"{scene.get('u_max', 1.4)} (in units of L) are never reached")
        if scene.get("min_phase4_peaks", 0) and not scene.get("stop_after_peaks"):
            raise ConfigError(f"config: scenes.{name}.min_phase4_peaks needs stop_after_peaks")

    def _known(kind: str, key: str, names):
        for s in names:
            if s not in scenes_cfg:
                raise ConfigError(f"config: {kind}.{key}.scenes: unknown scene {s!r} "
                                  f"(known: {', '.join(scenes_cfg)})")

    figures = {}
    for fig, spec in config["figures"].items():
        _known("figures", fig, spec["scenes"])
        optional = [s for s in spec.get("optional_scenes") or [] if s in scenes_cfg and s not in spec["scenes"]]
        figures[fig] = {**spec, "scenes": [*spec["scenes"], *optional]}
        series = (spec.get("options") or {}).get("series") or {}
        if not isinstance(series, dict):
            raise ConfigError(f"config: figures.{fig}.options.series: expected a mapping label -> [scene, ...]")
        for label, names in series.items():
            names = [names] if isinstance(names, str) else list(names)
            outside = [s for s in names if s not in spec["scenes"] and s not in (spec.get("optional_scenes") or [])]
            if outside:
                raise ConfigError(f"config: figures.{fig}.options.series.{label}: scene(s) {', '.join(outside)} "
                                  f"not among the figure's scenes or optional_scenes")
        for check in (spec.get("options") or {}).get("paper_slope") or []:
            if check not in (config.get("paper_check") or {}):
                raise ConfigError(f"config: figures.{fig}.options.paper_slope: {check!r} is not a paper_check entry")
        for key in spec.get("select") or {}:
            if key not in PARAMETERS:
                raise ConfigError(f"config: figures.{fig}.select.{key}: unknown parameter "
                                  f"(known: {' '.join(PARAMETERS)})")
        if workflow_dir is not None:
            script = Path(workflow_dir) / "scripts" / "figures" / spec["script"]
            if not script.exists():
                raise ConfigError(f"config: figures.{fig}.script: no such script {script}")
            caption = Path(workflow_dir) / "report" / spec.get("caption", f"{fig}.rst")
            if not caption.exists():
                raise ConfigError(f"config: figures.{fig}.caption: no such caption file {caption}")
    by_scene = {name: [points[(name, pid)].params for pid in pids] for name, pids in scenes.items()}
    try:
        run, skipped = checks.select(config.get("paper_check") or {}, by_scene)
    except ValueError as e:
        raise ConfigError(str(e)) from None
    return Plan(points=points, scenes=scenes, geometries=geometries, checks=run, checks_skipped=skipped,
                figures=figures)


def _batch_size_of(p: Point, trajs: str | None) -> int:
    if trajs is None:
        return min(p.batch_size, p.n_traj)
    first, last = (int(x) for x in trajs.split("-"))
    return last - first + 1


def runtime_minutes(p: Point, trajs: str | None = None, attempt: int = 1) -> int:
    """Wall-time request (minutes) of one simulate job of ``p`` (seeds ``trajs``, "a-b"; default a
    full batch): the engine's cost model (:func:`frontpile.operators.cost_model.job_runtime_minutes`), which grows
    with the attempt, so that a retry asks for more."""
    return cost_model.job_runtime_minutes(make_params(p.params), p.store, p.u_max * p.params["L"],
                                       _batch_size_of(p, trajs), attempt)


def operator_runtime_minutes(geometry: dict, attempt: int = 1) -> int:
    """Wall-time request (minutes) of the operator job of a plan geometry (dense or banded)."""
    g = dict(geometry)
    store = g.pop("solver", "dense")
    return cost_model.operator_runtime_minutes(make_params(g), store, attempt)
