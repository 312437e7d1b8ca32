"""A parametric study of your own: one YAML file -> validated points, a summary table, a sweep plot.

A study file (reference: ``docs/study.md``) names a ``grid`` (Cartesian product) and/or explicit
``points`` over the model parameters, on top of ``config/config.yaml``'s ``model:`` block and the
study's ``params``, exactly as the paper's scenes do. :func:`load_study` checks it against
``workflow/schemas/study.schema.yaml`` (whose parameter names, value checks and defaults are those
of the paper's ``config.schema.yaml``), then every point with :func:`frontpile.make_params`, then
the ``plot`` block; any problem raises :class:`StudyError` with one line naming the culprit.

The points are expanded, named, validated and batched by the paper's planner
(:func:`frontpile.plan.make_plan`, the study being one scene), so a point's batch files, its seeds
(:func:`frontpile.simulate.trajectory_seed`) and its operator are the ones the paper would use.
:func:`summary_table` turns the per-point summary rows of the paper's aggregation into the study's
``summary.csv`` columns; :func:`plot_study` draws the sweep figure.

Run as ``python -m frontpile.study STUDY.yaml`` it validates the file, refuses a point no job may
have (:func:`frontpile.budget.check_points`: memory per job, core-hours, the config's ``limits``) and
prints the study's output folder (used by ``make study``); a bad file prints one line and exits
with status 2.
"""

from __future__ import annotations

import copy
import dataclasses
import re
import sys
from pathlib import Path

import yaml

from .params import PARAMETERS
from .plan import ConfigError, make_plan

__all__ = ["StudyError", "Study", "STATISTICS", "COUNTS", "load_study", "validate_spec", "summary_table",
           "default_plot", "plot_study"]

#: per-point statistics of the paper's summary rows, each with ``<stat>_lo``/``<stat>_hi`` (CI)
STATISTICS = ("F_max", "F_s", "F_S", "F_mean", "A_mean", "u_phase4")
#: per-point numbers without a CI (counts, sums, extremes, front statistics)
COUNTS = ("n_run", "n_traj_phase4", "n_peaks_phase4", "F_max_max", "fronts_mean", "front_length_mean_nm",
          "n_events", "wall_s", "F0T_pN")
#: names of the paper's summary rows that the study spells differently
RENAME = {"F_s_mean": "F_s"}
DEFAULT_Y = ("F_S", "F_s", "F_max", "F_mean")
#: the study keys that make its scene for the paper's planner
SCENE_KEYS = ("params", "grid", "points", "trajectories", "batch_size", "u_max", "stop_after_peaks",
              "min_phase4_peaks", "record", "solver")


class StudyError(ValueError):
    """The study file is invalid; the message (one line) names the file and the culprit."""


@dataclasses.dataclass(frozen=True)
class Study:
    """A validated study: its file's content with defaults, its points, geometries and plot."""

    name: str
    spec: dict  # the study file with every default filled in
    varied: list  # varied parameter names, in file order
    points: list  # frontpile.plan.Point, grid product first, then explicit points
    geometries: dict  # geometry id -> geometry parameters
    plot: dict  # resolved: x, y, hue, panels, logx

    def __post_init__(self):
        object.__setattr__(self, "_by_id", {p.point: p for p in self.points})

    def point(self, pid: str):
        """The point named ``pid`` (KeyError if the study has none)."""
        return self._by_id[pid]


# ---------------------------------------------------------------------------------- validation
def _schemas(schema_dir: Path):
    from jsonschema import Draft202012Validator
    from referencing import Registry
    from referencing.jsonschema import DRAFT202012

    docs = {n: yaml.safe_load((schema_dir / n).read_text()) for n in ("study.schema.yaml", "config.schema.yaml")}
    registry = Registry().with_resources((n, DRAFT202012.create_resource(d)) for n, d in docs.items())
    return Draft202012Validator(docs["study.schema.yaml"], registry=registry), registry


def _error_line(err, where: str) -> str:
    path = ".".join(str(p) for p in err.absolute_path)
    at = f"{path}." if path else ""
    if err.validator == "additionalProperties" and isinstance(err.instance, dict):
        known = list((err.schema.get("properties") or {}))
        extra = [k for k in err.instance if k not in known]
        return f"{where}: {at}{extra[0]}: unknown key (known: {' '.join(known)})"
    if err.validator == "anyOf" and not path:
        return f"{where}: give `grid` and/or `points` (the varied parameters)"
    return f"{where}: {path or '(top level)'}: {err.message}"


def _fill_defaults(instance: dict, schema: dict, resolver) -> None:
    """Set every missing property that has a default (following $ref), recursing into objects."""
    while "$ref" in schema:
        extra = {k: v for k, v in schema.items() if k != "$ref"}
        resolved = resolver.lookup(schema["$ref"])
        schema, resolver = {**resolved.contents, **extra}, resolved.resolver
    for key, sub in (schema.get("properties") or {}).items():
        target = sub
        res = resolver
        while "$ref" in target:
            looked = res.lookup(target["$ref"])
            target, res = {**looked.contents, **{k: v for k, v in target.items() if k != "$ref"}}, looked.resolver
        if key not in instance and "default" in target:
            instance[key] = copy.deepcopy(target["default"])
        if isinstance(instance.get(key), dict) and target.get("properties"):
            _fill_defaults(instance[key], target, res)


def validate_spec(data, schema_dir, where: str = "study") -> dict:
    """The study file's mapping, checked against the study schema, with every default filled in.

    Raises
    ------
    StudyError
        one line: ``<where>: <key path>: <problem>``.
    """
    if not isinstance(data, dict):
        raise StudyError(f"{where}: expected a mapping of study keys, got {type(data).__name__}")
    validator, registry = _schemas(Path(schema_dir))
    from jsonschema.exceptions import best_match

    err = best_match(validator.iter_errors(data))
    if err is not None:
        raise StudyError(_error_line(err, where))
    spec = copy.deepcopy(data)
    _fill_defaults(spec, validator.schema, registry.resolver(base_uri="study.schema.yaml"))
    return spec


# ----------------------------------------------------------------------------------- expansion
def _expand(spec: dict, model: dict, where: str):
    """The study as one scene of the paper's planner: its points, varied parameters and geometries.

    The planner (:func:`frontpile.plan.make_plan`) names, validates (:func:`frontpile.make_params`)
    and batches the points exactly as it does the paper's scenes; its one-line errors are re-worded
    to name the study file instead of ``config: scenes.<name>``.
    """
    name = spec["name"]
    scene = {k: spec[k] for k in SCENE_KEYS if k in spec}
    try:
        plan = make_plan({"model": model, "scenes": {name: scene}, "figures": {},
                          "engine": spec.get("engine", "exact")})
    except ConfigError as e:
        msg = re.sub(rf"^config: scenes\.{re.escape(name)} \(point (.*?)\): ", rf"{where}: point \1: ", str(e))
        msg = re.sub(rf"^config: scenes\.{re.escape(name)}[.:]\s*", f"{where}: ", msg)
        raise StudyError(msg.replace("config: model:", f"{where}: config model:")) from None
    points = [plan.points[(name, pid)] for pid in plan.scenes[name]]
    return list(points[0].swept), points, plan.geometries


def default_plot(varied: list, points: list) -> dict:
    """x: the varied parameter with most values; hue and panels: the next ones (by value count)."""
    counts = {k: len({p.swept[k] for p in points}) for k in varied}
    order = sorted(varied, key=lambda k: (-counts[k], varied.index(k)))
    return {"x": order[0] if order else None, "hue": order[1] if len(order) > 1 else None,
            "panels": order[2] if len(order) > 2 else None}


def _resolve_plot(plot: dict, varied: list, points: list, where: str) -> dict:
    for key in ("x", "hue", "panels"):
        v = plot.get(key)
        if v is not None and v not in varied:
            raise StudyError(f"{where}: plot.{key}: {v!r} is not a varied parameter "
                             f"(varied: {' '.join(varied) or 'none'})")
    for stat in plot.get("y") or []:
        if stat not in STATISTICS:
            raise StudyError(f"{where}: plot.y: unknown statistic {stat!r} (known: {' '.join(STATISTICS)})")
    given = {k: plot[k] for k in ("x", "hue", "panels") if plot.get(k) is not None}
    if len(set(given.values())) < len(given):
        raise StudyError(f"{where}: plot: x, hue and panels must be different parameters, got {given}")
    rest = [k for k in default_plot(varied, points).values() if k and k not in given.values()]
    out = {}
    for key in ("x", "hue", "panels"):
        out[key] = plot[key] if key in plot else (rest.pop(0) if rest else None)
    left = [k for k in varied if k not in out.values()]
    if left:
        raise StudyError(f"{where}: plot: varied parameter(s) {' '.join(left)} have no place in the figure "
                         "(x, hue, panels); name them in plot or vary at most three")
    out["y"] = list(plot.get("y") or DEFAULT_Y)
    out["logx"] = plot.get("logx")
    return out


def load_study(path, model: dict, schema_dir, engine: str = "exact", solver: str = "auto") -> Study:
    """Read, validate and expand a study file.

    Parameters
    ----------
    path : path-like
        The study YAML file.
    model : dict
        ``config/config.yaml``'s ``model:`` block (the defaults under the study's ``params``).
    schema_dir : path-like
        ``workflow/schemas`` (``study.schema.yaml`` and the ``config.schema.yaml`` it refers to).
    engine : str
        The engine of a study that names none (the config's ``engine``).
    solver : str
        The exact engine's store for a study that names none (the config's ``solver``).

    Raises
    ------
    StudyError
        one line naming the file and the culprit, before anything runs.
    """
    where = str(path)
    try:
        data = yaml.safe_load(Path(path).read_text())
    except OSError as e:
        raise StudyError(f"{where}: cannot read the study file ({e.strerror})") from None
    except yaml.YAMLError as e:
        raise StudyError(f"{where}: not valid YAML ({str(e).splitlines()[0]})") from None
    if isinstance(data, dict) and "engine" not in data:
        data["engine"] = engine  # the config's engine, before the schema's default
    if isinstance(data, dict) and "solver" not in data:
        data["solver"] = solver  # likewise the config's solver (checked by the planner)
    spec = validate_spec(data, schema_dir, where)
    spec.setdefault("params", {})
    varied, points, geometries = _expand(spec, dict(model or {}), where)
    plot = _resolve_plot(spec.get("plot") or {}, varied, points, where)
    return Study(name=spec["name"], spec=spec, varied=varied, points=points, geometries=geometries, plot=plot)


# ------------------------------------------------------------------------------- summary table
def summary_table(rows, varied: list):
    """The study's summary: one row per point, from the paper aggregation's per-point rows.

    ``rows`` are one-row tables of :func:`frontpile.analysis.summary_table` (one per point, in the
    study's order); ``varied`` the study's varied parameters (:attr:`Study.varied`).

    Columns: ``point``, every varied parameter (named as the parameter, typed), for each of
    :data:`STATISTICS` ``<stat>``, ``<stat>_lo``, ``<stat>_hi``, the :data:`COUNTS`, then every
    other model parameter. A statistic that does not exist for a point is NaN (``F_s``, ``F_S``
    without a Phase-4 peak; ``F_mean``, ``u_phase4`` without Phase 4; every ``_lo``/``_hi`` with
    fewer than two trajectories).
    """
    import pandas as pd

    df = pd.concat(list(rows), ignore_index=True).rename(columns=RENAME)
    stats = [c for s in STATISTICS for c in (s, f"{s}_lo", f"{s}_hi")]
    missing = [c for c in [*stats, *COUNTS, *PARAMETERS] if c not in df.columns]
    if missing:
        raise KeyError(f"study summary: the per-point summaries lack column(s) {' '.join(missing)}")
    others = [n for n in PARAMETERS if n not in varied]
    cols = ["point", *varied, *stats, *COUNTS, *others]
    return df[cols + [c for c in df.columns if c not in cols and not c.startswith("swept_")]]


# ---------------------------------------------------------------------------------- sweep plot
def _values(series):
    """Sort key and axis position of a column: numbers as numbers, anything else by appearance."""
    try:
        return series.astype(float).to_numpy(), True
    except (TypeError, ValueError):
        cats = list(dict.fromkeys(series.astype(str)))
        return series.astype(str).map({c: i for i, c in enumerate(cats)}).to_numpy(float), False


def plot_study(summary, plot: dict, png, pdf, style: dict | None = None, title: str = ""):
    """The sweep figure: x = ``plot['x']``, one panel per statistic of ``plot['y']`` (columns),
    one line per ``plot['hue']`` value, one row of panels per ``plot['panels']`` value; every
    point with its CI (``<stat>_lo``..``<stat>_hi``) as an error bar. PNG and PDF, atomically."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    import seaborn as sns

    from .io import atomic_path

    style = style or {}
    sns.set_theme(context=style.get("context", "paper"), style=style.get("style", "ticks"),
                  font_scale=style.get("font_scale", 1.0))
    x, hue, panels, ys = plot["x"], plot["hue"], plot["panels"], plot["y"]
    rows = list(dict.fromkeys(summary[panels])) if panels else [None]
    hues = list(dict.fromkeys(summary[hue])) if hue else [None]
    colors = sns.color_palette(style.get("palette", "viridis"), max(len(hues), 1))
    fig, axes = plt.subplots(len(rows), len(ys), squeeze=False, sharex=True, constrained_layout=True,
                             figsize=(style.get("panel_width", 3.2) * len(ys), style.get("panel_height", 2.5) * len(rows)))
    xv, numeric = _values(summary[x]) if x else (np.zeros(len(summary)), True)
    logx = plot.get("logx")
    if logx is None:
        pos = xv[np.isfinite(xv)]
        logx = bool(numeric and x and pos.size and pos.min() > 0 and pos.max() / pos.min() >= 20)
    for r, rv in enumerate(rows):
        for c, stat in enumerate(ys):
            ax = axes[r][c]
            for j, hv in enumerate(hues):
                sel = np.ones(len(summary), bool)
                if panels:
                    sel &= (summary[panels] == rv).to_numpy()
                if hue:
                    sel &= (summary[hue] == hv).to_numpy()
                g = summary[sel]
                order = np.argsort(xv[sel], kind="stable")
                est = g[stat].to_numpy(float)[order]
                err = np.clip([est - g[f"{stat}_lo"].to_numpy(float)[order],
                               g[f"{stat}_hi"].to_numpy(float)[order] - est], 0, None)
                ax.errorbar(xv[sel][order], est, yerr=np.nan_to_num(err), marker="o", ms=4, capsize=2,
                            color=colors[j], label=None if hv is None else f"{hv:g}" if isinstance(hv, float) else str(hv))
            ax.set_ylabel(f"{stat} (nm)" if stat in ("A_mean", "u_phase4") else f"{stat} (pN)")
            if panels and c == 0:
                ax.set_title(f"{panels} = {rv:g}" if isinstance(rv, float) else f"{panels} = {rv}", loc="left")
            if logx:
                ax.set_xscale("log")
            if not numeric:
                cats = list(dict.fromkeys(summary[x].astype(str)))
                ax.set_xticks(range(len(cats)), cats)
            if r == len(rows) - 1:
                ax.set_xlabel(x or "")
    if hue:
        axes[0][-1].legend(title=hue, fontsize="small", frameon=False)
    if title:
        fig.suptitle(title)
    for path, fmt in ((png, "png"), (pdf, "pdf")):
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=fmt, dpi=style.get("dpi", 200))
    plt.close(fig)


# ----------------------------------------------------------------------------------------- CLI
def main(argv=None) -> int:
    """``python -m frontpile.study STUDY.yaml [--config config/config.yaml] [--schemas DIR]``."""
    import argparse

    ap = argparse.ArgumentParser(prog="python -m frontpile.study", description=main.__doc__)
    ap.add_argument("study")
    ap.add_argument("--config", default="config/config.yaml")
    ap.add_argument("--schemas", default="workflow/schemas")
    a = ap.parse_args(argv)
    cfg = yaml.safe_load(Path(a.config).read_text()) or {}
    from .budget import SizeError, check_points

    try:
        st = load_study(a.study, cfg.get("model") or {}, a.schemas, cfg.get("engine", "exact"),
                        cfg.get("solver", "auto"))
        check_points(st.points, cfg.get("limits"), lambda pt: f"{a.study}: point {pt.point}")
    except (StudyError, SizeError) as e:
        print(e, file=sys.stderr)
        return 2
    print(f"{str(cfg.get('outdir', 'results')).rstrip('/')}/studies/{st.name}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
