"""What a run will cost, before it starts: sizes a job cannot have are refused, the rest is estimated.

**Refusal** (:func:`check_points`, while the workflow is parsed, and :func:`size_refusal` for the
command line).  The cost model (:mod:`frontpile.operators.cost_model`) predicts each point's memory per
job (:func:`~frontpile.operators.cost_model.predicted_memory_mb`, the operator build and a simulate batch
on the point's store) and its compute (:func:`~frontpile.operators.cost_model.run_seconds`, every
trajectory and job of the point).  A point whose memory exceeds what one job may have (config
``limits.job_mem_mb``; unset: the memory of the machine the workflow is parsed on,
:func:`~frontpile.operators.cost_model.available_bytes`) or whose compute exceeds ``limits.point_core_hours``
stops the run in one line naming the point, the parameter that sets its size, and the figure.

**Estimate** (:func:`announce`, the workflow's ``onstart``, before the first job).  The jobs Snakemake
is about to run are priced by the cost model (the same seconds as the cluster requests, without
their safety factor) plus a measured start-up per job, and scaled by a calibration probe
(:func:`probe`, a few seconds): a dense fold of rank 16 (BLAS ``dsyrk``, what the dense store's
cost per event grows with) and four trajectories of the thin default, each timed in CPU seconds
against the rate the cost model was fitted at (:data:`PROBE_REF_SYRK_S_PER_N2`,
:data:`PROBE_REF_TRAJ_S`, the fastest of five probes on the machine type of the fit, an AMD EPYC of
2 cores, while it was shared), times the sharing of the cores by other work (:attr:`Probe.sharing`:
the wall over CPU time of as many probes side by side as the run uses cores).  The wall time is the
core time over the cores the run uses (the profile's cores, at most the CPUs this process may run
on), never below the longest job.  The run's end (:func:`took`) prints the wall time and the CPU
time of the jobs.
"""

from __future__ import annotations

import dataclasses
import json
import os
import resource
import subprocess
import sys
import time

from ..operators import cost_model as _solver
from ..params import PARAMETERS, make_params

__all__ = ["SizeError", "culprit", "size_refusal", "check_points", "Probe", "probe", "job_seconds",
           "estimate", "announce", "took", "PROBE_REF_SYRK_S_PER_N2", "PROBE_REF_TRAJ_S"]

#: default of ``limits.point_core_hours``: ten times the largest point of the extended run
POINT_CORE_HOURS = 20.0
#: start-up of one local job (interpreter, imports, Snakemake's script preamble): the simulate logs'
#: "process start-up" line of a paper run, 1.0-3.8 s
JOB_START_S = 2.5
#: seconds of a job that is neither an operator build nor a batch (an aggregate, a figure, the check)
OTHER_JOB_S = 8.0
#: first compilation of the engine on a fresh numba cache, paid by the first jobs (frontpile.engine.jit)
COMPILE_S = 60.0
#: the probe's fold: a dsyrk of rank PROBE_RANK on the upper triangle of an n x n matrix, repeated
#: (the dense store folds its terms in blocks, so compute-bound as here)
PROBE_N, PROBE_RANK, PROBE_FOLDS = 1500, 16, 200
#: the probe's trajectories: the thin default (L = 150 d, H = 10 d, k_on0 = 3 /s), seeds 0 to 3
PROBE_SEEDS = (0, 1, 2, 3)
#: the probe's rates on the machine the cost model was fitted at (process CPU time, one BLAS thread):
#: seconds per n^2 of one rank-2 fold at n = PROBE_N, and seconds of the probe's trajectories' events
PROBE_REF_SYRK_S_PER_N2 = 6.1e-10
PROBE_REF_TRAJ_S = 0.245


class SizeError(ValueError):
    """A point no job may run; the message (one line) names the point, the parameter and the figure."""


def culprit(p) -> str:
    """The geometry parameter that makes ``p`` large: the one furthest above its default, as ``name=value``."""
    ratios = {n: getattr(p, n) / PARAMETERS[n].default for n in ("L", "H", "refine")}
    name = max(ratios, key=ratios.get)
    return f"{name}={getattr(p, name):g}"


def _fmt_mb(mb: float) -> str:
    return f"{mb / 1e6:,.1f} TB" if mb >= 1e6 else f"{mb / 1e3:.3g} GB"


def _mem_cap_mb(limits: dict | None) -> tuple[float, str]:
    cap = (limits or {}).get("job_mem_mb")
    if cap:
        return float(cap), "limits.job_mem_mb"
    return _solver.available_bytes() / 1e6, "this machine's memory"


def size_refusal(p, store: str, where: str, limits: dict | None = None, n_traj: int = 1, n_jobs: int = 1,
                 u_max: float | None = None, hours: bool = True) -> str | None:
    """Why no job may run point ``p`` on ``store`` (one line), or None; ``hours``: the core-hour cap too."""
    cap, what = _mem_cap_mb(limits)
    for stage, doing in (("operator", "building its operator"), ("simulate", "a batch of its trajectories")):
        mb = _solver.predicted_memory_mb(p, store, stage)
        if mb > cap:
            return (f"{where}: {culprit(p)}: {doing} needs {_fmt_mb(mb)} of memory (predicted, "
                    f"{store} store), above {what} ({_fmt_mb(cap)})")
    if not hours:
        return None
    hours_cap = float((limits or {}).get("point_core_hours") or POINT_CORE_HOURS)
    u = 1.4 * p.L if u_max is None else u_max
    need = _solver.run_seconds(p, store, u, n_traj, n_jobs) / 3600.0
    if need > hours_cap:
        return (f"{where}: {culprit(p)}: {n_traj} trajectories need {need:,.4g} core-hours (predicted, "
                f"{store} store), above limits.point_core_hours ({hours_cap:g})")
    return None


def check_points(points, limits: dict | None = None, where=None) -> None:
    """Raise :class:`SizeError` for the first point (:class:`frontpile.plan.Point`) no job may run;
    ``where(point)`` names it (default ``config: point <scene>/<point>``)."""
    for pt in points:
        p = make_params(pt.params)
        at = where(pt) if where else f"config: point {pt.scene}/{pt.point}"
        why = size_refusal(p, pt.store, at, limits, pt.n_traj, len(pt.batches), pt.u_max * p.L)
        if why:
            raise SizeError(why)


# --------------------------------------------------------------------------------- the estimate
@dataclasses.dataclass(frozen=True)
class Probe:
    syrk_factor: float  # this machine's fold time over the reference (> 1: slower)
    traj_factor: float  # likewise the short trajectory (nan: not run, the engine not compiled yet)
    wall_over_cpu: float  # the probe's wall time over its CPU time (> 1: the cores are shared)
    seconds: float  # what the probe took
    load_per_cpu: float = 0.0  # the machine's 1-minute load average per CPU before the run

    @property
    def sharing(self) -> float:
        """How much slower a job runs for the other work on the machine: the probes' wall over CPU
        time, run side by side as the run's jobs will be (the load average per CPU is shown beside it
        but not used: the scheduler may split the machine by session, not by process)."""
        return max(1.0, self.wall_over_cpu)

    @property
    def factor(self) -> float:
        """The scale of the cost model's seconds here: the mean of the two rates (the fold's alone when
        no trajectory ran), times :attr:`sharing`."""
        parts = [f for f in (self.syrk_factor, self.traj_factor) if f == f]
        return sum(parts) / len(parts) * self.sharing


def _engine_compiled() -> bool:
    """Whether numba's cache holds the compiled engine (its index files beside the sources)."""
    from pathlib import Path

    cache = Path(__file__).parents[1] / "engine" / "__pycache__"
    return cache.is_dir() and sum(1 for _ in cache.glob("*.nbi")) >= 20


def _probe_here(with_trajectory: bool, folds: int = PROBE_FOLDS) -> dict:
    import numpy as np
    from scipy.linalg.blas import dsyrk

    from ..simulate import one_blas_thread, simulate

    out, w, c = {}, 0.0, 0.0
    with one_blas_thread():
        rng = np.random.default_rng(0)
        mat = np.asfortranarray(rng.standard_normal((PROBE_N, PROBE_N)))
        terms = np.asfortranarray(rng.standard_normal((PROBE_N, PROBE_RANK)) * 1e-3)
        w0, c0 = time.perf_counter(), time.process_time()
        for _ in range(folds):
            mat = dsyrk(1.0, terms, beta=1.0, c=mat, overwrite_c=1)
        c, w = time.process_time() - c0, time.perf_counter() - w0
        out["syrk_s_per_n2"] = c / folds / PROBE_N ** 2
    if with_trajectory:
        p = make_params({"L": 1500, "H": 100})
        simulate(make_params({"L": 100, "H": 20}), u_max=20.0)  # loads the compiled engine
        simulate(p, u_max=1.0)  # builds or loads the operator
        w0, c0 = time.perf_counter(), time.process_time()
        for seed in PROBE_SEEDS:
            simulate(p, seed=seed)
        out["traj_s"] = time.process_time() - c0
        c, w = c + out["traj_s"], w + time.perf_counter() - w0
    out["wall_s"], out["cpu_s"] = w, c  # of the timed parts only (not the imports)
    return out


def probe(copies: int = 1) -> Probe:
    """Time the fold and (once the engine is compiled) the short trajectory in fresh processes of one
    BLAS thread: ``copies`` of them side by side (the cores the run will use), the first with the
    trajectory; the sharing is their mean wall over CPU time."""
    traj = _engine_compiled()
    load = os.getloadavg()[0] / (os.cpu_count() or 1)
    t0 = time.perf_counter()
    cmd = [sys.executable, "-m", "frontpile.budget", "--probe"]
    # the copies without the trajectory fold for longer, so that they run beside all of the first one
    procs = [subprocess.Popen(cmd + (["--trajectory"] if traj and i == 0 else ["--long"] if traj else []),
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for i in range(max(1, copies))]
    runs = []
    for pr in procs:
        out, err = pr.communicate(timeout=600)
        if pr.returncode != 0:
            raise RuntimeError(f"the calibration probe failed: {(err or out).strip().splitlines()[-1:]}")
        runs.append(json.loads(out.strip().splitlines()[-1]))
    m = runs[0]
    return Probe(syrk_factor=min(r["syrk_s_per_n2"] for r in runs) / PROBE_REF_SYRK_S_PER_N2,
                 traj_factor=m["traj_s"] / PROBE_REF_TRAJ_S if "traj_s" in m else float("nan"),
                 wall_over_cpu=sum(r["wall_s"] / max(r["cpu_s"], 1e-9) for r in runs) / len(runs),
                 seconds=time.perf_counter() - t0, load_per_cpu=load)


def job_seconds(kind: str, point=None, trajs: str | None = None, geometry: dict | None = None) -> float:
    """Cost-model seconds of one job: ``kind`` "simulate" (``point``, seeds ``trajs`` "a-b"),
    "operator" (``geometry``, the plan's) or anything else (:data:`OTHER_JOB_S`)."""
    if kind == "simulate":
        p = make_params(point.params)
        first, last = (int(x) for x in trajs.split("-"))
        return (JOB_START_S + _solver.job_setup_seconds(p, point.store)
                + (last - first + 1) * _solver.trajectory_seconds(p, point.store, point.u_max * p.L))
    if kind == "operator":
        g = dict(geometry)
        store = g.pop("solver", "dense")
        return JOB_START_S + _solver.operator_seconds(make_params(g), store)
    return OTHER_JOB_S


def estimate(seconds: list[float], cores: int, factor: float = 1.0, compile_s: float = 0.0) -> tuple[float, float]:
    """(core-seconds, wall seconds) of jobs of the given model ``seconds`` on ``cores``, scaled by ``factor``."""
    scaled = [s * factor for s in seconds]
    core = sum(scaled) + compile_s
    return core, max(core / max(cores, 1), max(scaled, default=0.0))


def _cores_used(workflow) -> int:
    cores = workflow.global_resources.get("_cores")
    cores = getattr(cores, "value", cores)
    try:
        mine = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        mine = os.cpu_count() or 1
    return max(1, min(int(cores or mine), mine))


def _fmt_min(s: float) -> str:
    return f"{s:.0f} s" if s < 90 else f"{s / 60:,.1f} min"


def announce(workflow, price, stream=None) -> dict:
    """Print the estimate of the jobs Snakemake is about to run (``price(job)``: model seconds of one
    job) before the first one, and return the clock :func:`took` reads.  Runs the probe only when
    the unscaled estimate exceeds a minute of wall time."""
    clock = {"wall": time.perf_counter(), "children": _children_cpu()}
    if getattr(workflow, "dryrun", False) or (getattr(workflow.executor_plugin, "name", "") or "") != "local":
        return clock
    seconds = [price(job) for job in workflow.dag.needrun_jobs()]
    cores = _cores_used(workflow)
    compile_s = 0.0 if _engine_compiled() else COMPILE_S * min(cores, 2)
    _, wall = estimate(seconds, cores, 1.0, compile_s)
    if wall < 60.0:
        return clock
    pr = probe(cores)
    core, wall = estimate(seconds, cores, pr.factor, compile_s)
    traj = "not run (engine not compiled yet)" if pr.traj_factor != pr.traj_factor else f"{pr.traj_factor:.2f}"
    print(f"frontpile: estimate {len(seconds)} jobs, {core / 60:,.1f} core-min, about {_fmt_min(wall)} wall "
          f"on {cores} core(s) (cost model x probe factor {pr.factor:.2f}: fold {pr.syrk_factor:.2f}, "
          f"trajectory {traj}, sharing {pr.sharing:.2f}: wall/CPU of {cores} probe(s) side by side, "
          f"load {pr.load_per_cpu:.2f} per CPU; probe {pr.seconds:.1f} s)",
          file=stream or sys.stdout, flush=True)
    clock["estimate_wall"] = wall
    return clock


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def took(clock: dict, ok: bool, stream=None) -> None:
    """Print what the run took: wall time since :func:`announce`, and the CPU time of its jobs."""
    if not clock:
        return
    wall = time.perf_counter() - clock["wall"]
    cpu = _children_cpu() - clock["children"]
    est = f" (estimated {_fmt_min(clock['estimate_wall'])})" if "estimate_wall" in clock else ""
    print(f"frontpile: {'finished' if ok else 'stopped'} after {_fmt_min(wall)} wall{est}, "
          f"{cpu / 60:,.1f} core-min in its jobs", file=stream or sys.stdout, flush=True)


def main(argv=None) -> int:
    """``python -m frontpile.budget --probe [--trajectory | --long]``: the probe's raw times, one JSON line
    (``--long``: three times the folds, to run beside a copy with the trajectory)."""
    argv = sys.argv[1:] if argv is None else list(argv)
    if "--probe" not in argv:
        print("usage: python -m frontpile.budget --probe [--trajectory]", file=sys.stderr)
        return 2
    print(json.dumps(_probe_here("--trajectory" in argv, PROBE_FOLDS * (3 if "--long" in argv else 1))))
    return 0
