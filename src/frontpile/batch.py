"""A batch spec -> its four tables: trajectories ``first..last`` of one parameter point.

A *batch spec* is the plain dict the workflow hands every ``simulate`` job (``workflow/rules/
shared.smk: batch_spec``, as JSON, to :mod:`frontpile.jobs`): ``scene``, ``point``, ``params``
(every model parameter), ``first``/``last`` (the seeds), ``engine``, ``store`` (the exact engine's
store, the plan's choice; a spec without it runs ``auto``), ``u_max`` (x L), ``stop_after_peaks``,
``min_phase4_peaks``, ``record`` (``curves``, ``curve_points``, ``profiles_at``, ``kymograph``) and
``prominence`` (x F_0T).  :func:`run_batch` runs it and returns one table per :data:`TABLES`
(one row per curve sample, stick-slip peak, spring of a stored profile, and trajectory), every row
carrying the model parameters as columns, plus the metadata every file of the batch stores.

Re-run rule: with ``stop_after_peaks`` a trajectory stops after that many online slips; if it then
has fewer than ``min_phase4_peaks`` Phase-4 peaks it is run again from its seed (the same random
stream) with twice the slips, until it has them or stops for another reason.
"""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Mapping
from typing import TYPE_CHECKING

import pandas as pd

from . import analysis, make_params
from .params import PARAMETERS

if TYPE_CHECKING:
    from .trajectory import Record

__all__ = ["TABLES", "TABLE_SCHEMAS", "run_batch", "run_trajectory", "stats_row", "with_params"]

#: The per-batch tables, in the order of the ``simulate`` rule's outputs.
TABLES = ("trajectories", "peaks", "profiles", "stats")

#: Column dtypes of the tables when a batch has no rows (stats always has one row per trajectory).
TABLE_SCHEMAS = {
    "trajectories": {"traj": "int64", "u_nm": "float64", "t_s": "float64", "F_pN": "float64", "A_nm": "float64",
                     "n_attached": "int64"},
    "peaks": {"traj": "int64", **{c: "float64" for c in analysis.PEAK_COLUMNS}, "F0T_pN": "float64"},
    "profiles": {"traj": "int64", "snapshot": "int64", "label": "object", "u_nm": "float64", "u_over_L": "float64",
                 "spring": "int64", "x_nm": "float64", "fx_pN": "float64", "fy_pN": "float64", "f_pN": "float64",
                 "attached": "bool", "site": "int64", "F_pN": "float64"},
}

_log = logging.getLogger("frontpile.batch")


def run_trajectory(p, spec: Mapping, seed: int, *, u_max: float, prominence: float, record: Record, operator=None,
                   log=_log):
    """One trajectory of a batch, re-run longer (same seed) until it has ``min_phase4_peaks``.

    Returns
    -------
    tuple
        ``(trajectory, peaks table, runs, stop_after_peaks used)``.
    """
    from .simulate import simulate  # the engine loads only when a batch runs (the plan imports TABLES)

    stop = spec["stop_after_peaks"]
    runs = 0
    while True:
        runs += 1
        traj = simulate(p, engine=spec["engine"], seed=seed, u_max=u_max, record=record,
                        stop_after_peaks=stop, operator=operator, prominence=prominence)
        u, F, _ = traj.polyline()
        peaks = analysis.find_peaks_F(u, F, prominence, traj.u_phase4)
        n4 = int(peaks["phase4"].sum())
        if stop is None or traj.stop_reason != "peaks" or n4 >= spec["min_phase4_peaks"]:
            return traj, peaks, runs, stop
        log.info("trajectory %d: %d Phase-4 peaks after %d online slips; running again with %d",
                 seed, n4, stop, 2 * stop)
        stop *= 2


def stats_row(p, traj, seed: int, st: dict, runs: int, stop, prominence: float) -> dict:
    """The stats table's row of one trajectory (``st``: :func:`frontpile.analysis.trajectory_stats`)."""
    from .simulate import trajectory_seed

    sm = traj.summary()
    return {
        "traj": seed, "rng_seed": trajectory_seed(p, seed), **st,
        "n_events": sm["n_events"], "n_breaks": sm["n_breaks"], "n_attachments": sm["n_attachments"],
        "A_mean_nm": sm["A_mean_nm"], "F0T_pN": p.F0T, "stop_reason": traj.stop_reason,
        "stop_after_peaks": -1 if stop is None else int(stop), "runs": runs,
        "wall_s": sm["wall_s"], "drift": sm["drift"], "prominence_pN": prominence,
    }


def _frame(parts: list, name: str) -> pd.DataFrame:
    if parts:
        return pd.concat(parts, ignore_index=True)
    return pd.DataFrame({c: pd.Series(dtype=t) for c, t in TABLE_SCHEMAS[name].items()})


def with_params(df: pd.DataFrame, params: Mapping) -> pd.DataFrame:
    """Append one column per model parameter (constant over the table), typed by its kind."""
    df = df.copy()
    for name, spec in PARAMETERS.items():
        dtype = {float: "float64", int: "int64", str: "string"}[spec.kind]
        df[name] = pd.Series([params[name]] * len(df), index=df.index, dtype=dtype)
    return df


def _tables_of(p, spec, traj, peaks, seed):
    """(curve, peaks, profiles) parts of one trajectory (None where the batch records none)."""
    rec = spec["record"]
    pk = peaks.copy()
    pk.insert(0, "traj", seed)
    pk["F0T_pN"] = p.F0T
    cv = pr = None
    if rec["curves"]:
        n_pts = int(rec["curve_points"])
        cv = traj.curve() if len(traj.polyline()[0]) <= n_pts else traj.curve(du=traj.u_end / (n_pts - 1))
        cv.insert(0, "traj", seed)
    if len(traj.snap_u):
        pr = traj.profiles()
        pr.insert(0, "traj", seed)
        pr["F_pN"] = traj.F_at(pr["u_nm"].to_numpy())[0]
    return cv, pk, pr


def process_age_s() -> float:
    """Seconds since this process started (Linux /proc; nan elsewhere): a job's start-up before its log."""
    import os
    from pathlib import Path

    try:
        start = int(Path("/proc/self/stat").read_text().rsplit(")", 1)[1].split()[19])
        uptime = float(Path("/proc/uptime").read_text().split()[0])
        return uptime - start / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError, IndexError):
        return float("nan")


def batch_operator(p, spec: Mapping, u_max: float, n_traj: int):
    """(operator, log line) of a batch given no operator: the store the spec names (the plan's decision),
    or for ``auto`` the cost model's choice for this batch,
    decided here once for all its trajectories."""
    from .operators.cache import operator_of
    from .operators.cost_model import choose

    store = spec.get("store", "auto")
    line = f"{store} (the spec's)"
    if store == "auto":
        choice = choose(p, spec["engine"], "auto", u_max=u_max, n_traj=n_traj)
        store, line = choice.store, f"auto -> {choice.store}: {choice.reason}"
    return operator_of(p, store), line


def run_batch(spec: Mapping, operator=None, log=_log) -> tuple[dict, dict]:
    """Run a batch spec.

    Parameters
    ----------
    spec : mapping
        The batch spec (module docstring).
    operator : frontpile.operators.condensed.Operator or frontpile.operators.band.BandOperator, optional
        The point's operator, dense or banded: its store is the batch's (when None, the operator of
        the spec's ``store``, :func:`batch_operator`).
    log : logging.Logger
        Progress, one line per trajectory.

    Returns
    -------
    tuple of dict
        ``({table name: DataFrame}, metadata)``: the :data:`TABLES` with the parameter columns,
        and the batch's metadata (scene, point, parameters, engine, solver, seeds, stop rule, record).
    """
    from .simulate import Record, trajectory_seed

    p = make_params(spec["params"])
    rec = spec["record"]
    record = Record(profiles_at=tuple(rec["profiles_at"]), kymograph=int(rec["kymograph"]))
    u_max = spec["u_max"] * p.L
    prom = spec["prominence"] * p.F0T  # config analysis.prominence is in units of F0T
    seeds = range(spec["first"], spec["last"] + 1)
    log.info("process start-up %.2f s (interpreter, imports; workflow/request_report.py adds it)", process_age_s())
    log.info("scene %s point %s: trajectories %d..%d, u_max = %g nm, F0T = %.2f pN, prominence %.2f pN",
             spec["scene"], spec["point"], spec["first"], spec["last"], u_max, p.F0T, prom)
    if spec["engine"] == "naive":
        line = "none (the naive engine)"
    elif operator is None:
        operator, line = batch_operator(p, spec, u_max, len(seeds))
    else:
        line = f"{operator.store} (the operator given: the plan's choice)"
    log.info("store %s", line)
    parts = {name: [] for name in TABLES}
    t0 = time.perf_counter()
    for i in seeds:
        traj, peaks, runs, stop = run_trajectory(p, spec, i, u_max=u_max, prominence=prom, record=record,
                                                 operator=operator, log=log)
        u, F, _ = traj.polyline()
        st = analysis.trajectory_stats(u, F, prom, traj.u_phase4)
        parts["stats"].append(stats_row(p, traj, i, st, runs, stop, prom))
        for name, part in zip(("trajectories", "peaks", "profiles"), _tables_of(p, spec, traj, peaks, i)):
            if part is not None:
                parts[name].append(part)
        log.info("trajectory %d: %d events, u_end = %.0f nm (%s), %d Phase-4 peaks, F_s = %.1f pN, %.2f s",
                 i, parts["stats"][-1]["n_events"], traj.u_end, traj.stop_reason, st["n_peaks_phase4"], st["F_s"],
                 parts["stats"][-1]["wall_s"])
    tables = {name: _frame(parts[name], name) for name in TABLES if name != "stats"}
    tables["stats"] = pd.DataFrame(parts["stats"])
    if "phase4" in tables["peaks"]:
        tables["peaks"]["phase4"] = tables["peaks"]["phase4"].astype(bool)
    tables = {name: with_params(tables[name], p.as_dict()) for name in TABLES}
    meta = dict(scene=spec["scene"], point=spec["point"], parameters=json.loads(p.canonical()),
                engine=spec["engine"], solver=operator.store if operator is not None else "none",
                trajectories=[spec["first"], spec["last"]],
                seeds={str(i): trajectory_seed(p, i) for i in seeds}, u_max_nm=u_max,
                stop_after_peaks=spec["stop_after_peaks"], record=rec, prominence_pN=prom)
    log.info("ran %s in %.1f s", ", ".join(f"{k}: {len(v)} rows" for k, v in tables.items()), time.perf_counter() - t0)
    return tables, meta
