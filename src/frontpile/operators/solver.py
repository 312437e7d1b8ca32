"""Which store of K_A^-1 the exact engine uses: ``dense`` (condensed inverse) or ``banded`` (factor).

Both are exact to round-off and give the same trajectory (same seed stream, same events, the same
record and table columns); they differ in cost.  ``auto`` (the default) picks the one with the lower
predicted cost of the whole run (below), from a cost model whose constants are fitted to the crossover
table (``benchmarks/bench_crossover.py`` measures it; docs/benchmarks.md shows it and what the model
predicts).  Its cost per event:

* dense (:mod:`frontpile.engine.inverse`): an event adds two Sherman-Morrison terms that are folded
  into the dense inverse by dsyrk, ``DENSE_S_PER_NB2 * n_b^2`` seconds (n_b interface DOFs), plus the
  O(n_b) work of the terms, the pools and the bookkeeping, ``POOL_S_PER_NB * n_b``; past
  ``DENSE_BIG_NB`` (the inverse outgrows the caches) a measured power law;
* banded (:mod:`frontpile.engine.banded`): one forward and one back substitution of both components
  over the band factor plus the stored terms and the amortised rebuilds, ``BAND_S_PER_NW * n_f (w + 1)``
  seconds (n_f free DOFs, w the half-bandwidth; the pool work is small beside it and included).

``auto`` picks by the whole cost of the run (:func:`choose`), not per event alone: the set-up
(:func:`setup_seconds`: the dense store's condensation, O(n_b^2.5), unless the operator is cached,
and its initial inverse, O(n_b^3), which a cached operator does not save; the band operator's
assembly and factor, O(n_f w)) plus the expected events (:func:`expected_events`) times the cost per
event.  A geometry whose dense store would not fit in memory (``DENSE_BYTES_PER_NB2 * n_b^2`` bytes
above :func:`available_bytes`) runs banded whatever the costs.  Otherwise a run with dU = relaxed or
total stays dense (each detached spring's compliance is a read of the dense inverse but a solve through
the band factor, which the model does not price); a run the banded store cannot serve
(:func:`banded_refusal`) keeps ``auto`` on dense, and a forced ``banded`` refuses in one line.

The same model gives the workflow's runtime requests (:func:`job_runtime_minutes`): every constant
of the cost of a run is in this module, each with the table it comes from.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import os

from ..params import ParameterError, Params

__all__ = ["SOLVERS", "STAGES", "Choice", "choose", "choose_solver", "banded_refusal", "predicted_cost",
           "predicted_memory_mb", "system_shape", "expected_events", "job_setup_seconds", "job_seconds",
           "job_runtime_minutes", "operator_runtime_minutes"]

SOLVERS = ("auto", "dense", "banded")
#: the workflow's jobs whose memory :func:`predicted_memory_mb` predicts
STAGES = ("operator", "simulate")

# fitted to the crossover table (benchmarks/bench_crossover.py, rows in benchmarks/crossover.jsonl,
# block bench:crossover of docs/benchmarks.md; CPU ms of the worker, thin strips H = 10 d,
# k_on0 d/V = 0.6, node Q4, cost per event in u = 1000..2000 nm).  Dense: DENSE_S_PER_NB2 n_b^2 +
# POOL_S_PER_NB n_b through the 4000 d cell, checked against the cells below it and against the thin
# default of bench_ab and bench_breakdown; beyond DENSE_BIG_NB (4000 d: the inverse no longer fits any
# cache) the cost grows as n_b^DENSE_BIG_EXP from the 4000 d cell to the 5000 d one.  Banded: the cost
# per n_f (w + 1) of its cells, rounded up.  The block solver:model of docs/benchmarks.md gives what
# these constants predict, and where auto switches to banded.
DENSE_S_PER_NB2 = 3.80e-11
POOL_S_PER_NB = 4.7e-8
DENSE_BIG_NB = 8000
DENSE_BIG_S = 2.811e-3  # measured at n_b = DENSE_BIG_NB (4000 d)
DENSE_BIG_EXP = 2.24  # log(4.633 / 2.811) / log(1.25): 4000 d to 5000 d
BAND_S_PER_NW = 2.5e-9
#: peak bytes of a dense run per n_b^2 (operator build, Sc, the inverse and its rebuild copies)
DENSE_BYTES_PER_NB2 = 77.0

# Memory (peak resident set of one trajectory run from scratch, operator build included: the memory
# columns of the crossover table; thin strips H = 10 d, node Q4): a Python process with numpy,
# scipy, numba and the compiled engine loaded holds ~270 MB (MEM_BASE_MB).  Dense: 508 MB at
# L = 1000 d, 1397 MB at 2000 d (n_b = 4000), 7499 MB at 5000 d (n_b = 10000), i.e. the base plus
# DENSE_BYTES_PER_NB2 n_b^2 (77 bytes: Sc, the inverse, the system matrix and the rebuild copies;
# the condensation's own peak is below it).  Banded: 268 MB at 150 d, 451 MB at 5000 d
# (n_f = 110000, w = 25), 598 MB at 10000 d (n_f = 220000): the base plus BAND_BYTES_PER_NW
# n_f (w + 1) (57-63 bytes measured: the band, its factor and the rebuild copy, the coupling and
# the records).  A request is MEM_MARGIN times the prediction, never below MEM_FLOOR_MB (the fixed
# request the workflow made before, under which every job of the paper's runs fitted); a dense
# operator job also never below the former mesh rule, MEM_MESH_MB + MEM_MB_PER_NODE per mesh node
# (tall strips: the layered condensation works on whole columns; the banded build is an O(N)
# assembly, inside its measured peaks).  SLURM kills a job past its
# request, so every constant errs high.
MEM_BASE_MB = 270.0
BAND_BYTES_PER_NW = 64.0
MEM_MARGIN = 1.3
MEM_FLOOR_MB = 1000
MEM_MESH_MB = 500.0
MEM_MB_PER_NODE = 0.03

# ---- the whole cost of a run: set-up + expected events x cost per event --------------------------
# Tables named here are generated blocks of docs/benchmarks.md (from benchmarks/bench_results.md) and
# docs/findings.md (from a run's tables); every constant errs high.
#
# Set-up of the dense store.  The condensation (operator build) grows as n_b^DENSE_COND_EXP: the
# bench:crossover table's dense setup column, 103.9 s at 2500 d and 587.8 s at 5000 d (thin, n_b = 2 L/d):
# log(587.8 / 103.9) / log 2 = 2.50; DENSE_COND_S is the 5000 d cell.  Thick strips condense more
# slowly (layered condensation): bench:engines' cost-against-size table, operator build at 2000 d,
# 40.7 s at H = 100 d against 22.5 s at H = 10 d, so a factor (H / 10 d)^DENSE_COND_H_EXP (1.82).
# The initial inverse (every spring attached), once per job, O(n_b^3): the same table's initial
# factorisation, 1.9 s at n_b = 4000 (both H), is DENSE_INV_S_PER_NB3 n_b^3.  Loading a saved operator
# reads 8 n_b^2 bytes of Sc: DENSE_LOAD_S_PER_NB2 (a disk at 100 MB/s; 0.8 s at 5000 d from a page cache).
DENSE_COND_S = 587.8
DENSE_COND_NB = 10000
DENSE_COND_EXP = 2.50
DENSE_COND_H_EXP = 0.26
DENSE_COND_MIN_S = 0.2  # bench:crossover's 150 d cell (the mesh and the Python around the condensation)
DENSE_INV_S_PER_NB3 = 3.0e-11
DENSE_LOAD_S_PER_NB2 = 8.0e-8
# Set-up of the banded store: the band operator's O(n_f w) assembly plus its first factor, the
# bench:crossover table's banded setup column, 1.4 s at 5000 d and 2.8 s at 10000 d (n_f (w + 1) =
# 2.86e6 and 5.72e6): 4.9e-7 s per n_f (w + 1); the constant rounds it up and counts it per job too.
BAND_SETUP_S_PER_NW = 5.0e-7
BAND_SETUP_MIN_S = 0.2
#
# Events of a trajectory (:func:`expected_events`).  Loading breaks every spring about once (N events);
# with re-attachment the sliding then takes EVENTS_PER_D (L / 150 d)^EVENTS_L_EXP events per d of
# sliding at k_on0 d / V = 0.6 on a thin strip:
#   - bench:stats (thin row, dense vs banded): the thin default (N = 151, u = 1.4 L = 210 d) takes
#     2845.6 events a trajectory, (2845.6 - 151) / 210 = 12.8 per d;
#   - findings:size_law (the thin_L_extended 5000 d row): 1.43e3 core-s per trajectory to u = L on the
#     banded store, at its 10.9 ms per event of bench:crossover's 5000 d row, ~131,000 events: 25 per d
#     of sliding, log(25 / 12.8) / log(5000 / 150) = 0.19;
#   - thick strips take more per d: bench:engines' cost-against-size table, events per d of sliding at
#     H = 100 d against H = 10 d, 2.4 at 1000 d and 2.1 at 2000 d: (H / 10 d)^EVENTS_H_EXP = 2.3;
#   - the sliding term is taken linear in k_on0 d / V (more re-attachments, more breaks: an upper
#     bound; none without re-attachment);
#   - Bell breaking breaks springs anywhere, not at fronts: its sliding term grows as N.  findings:size_law's
#     bell_L rows (150, 300, 500 d) and bell_L_extended row (1000 d), core-s per trajectory to u = L
#     divided by the dense store's cost per event (solver:model), give 0.348, 0.346, 0.372 and 0.354
#     events per spring and d of sliding: EVENTS_BELL_PER_N.
EVENTS_PER_D = 12.8
EVENTS_L_EXP = 0.19
EVENTS_H_EXP = 0.37
EVENTS_BELL_PER_N = 0.375
EVENTS_X0 = 0.6  # k_on0 d / V of the calibration
#
# Runtime requests of the workflow's jobs (:func:`job_runtime_minutes`, :func:`operator_runtime_minutes`):
# SAFETY x attempt x the predicted seconds, at least RUNTIME_FLOOR_MIN.  JOB_START_S: a job's start-up
# (a local job's is about 2 s, config/config.yaml's batch-size comments; on a cluster node Snakemake
# parses the workflow again first).  The first jobs on a fresh numba cache also compile the engine
# (frontpile.engine.jit; the first Bell trajectory of a quick run on a 2-core machine loaded by two
# other runs took 101 s, its three next 2 s each); the floor and the safety factor cover it: a request
# is at least max(RUNTIME_FLOOR_MIN min, SAFETY x (JOB_START_S + compute)), above JOB_START_S + 120 s
# + compute for every compute.  The measurements it was fitted to (findings:size_law's core-s per trajectory,
# threshold 150-5000 d and Bell 150-1000 d) lie between 0.9 and 1.8 times the model's trajectory
# seconds, so SAFETY = 3 keeps a request above its job and within 5x of it.
SAFETY = 3.0
#
# auto leaves the dense store only where the banded one saves at least AUTO_MIN_SAVING_S and
# AUTO_MIN_SAVING_FRAC of the dense run's predicted cost: a change of store gives a point a new
# operator file and re-runs its results, which seconds of saving (within the model's error) do not pay for.
AUTO_MIN_SAVING_S = 60.0
AUTO_MIN_SAVING_FRAC = 0.25
RUNTIME_FLOOR_MIN = 5
JOB_START_S = 10.0


def banded_refusal(p: Params, engine: str) -> str | None:
    """Why the banded store cannot run ``p`` on ``engine`` (one line), or None if it can."""
    if engine != "exact":
        return f"engine={engine}: the banded store serves the exact engine only"
    return None


@functools.lru_cache(maxsize=64)
def _per_column(H: float, d: float, refine: int, element: str, grading: float, coupling: str, grip: str):
    from ..params import make_params
    from .band import band_shape

    q = make_params({"L": 4 * d, "H": H, "d": d, "refine": refine, "element": element, "grading": grading,
                     "coupling": coupling, "grip": grip})
    n_f, n_int, w = band_shape(q)
    return n_f / 4.0, n_int / 4.0, w


def system_shape(p: Params):
    """(n_b, n_f, w): interface DOFs of the dense store, free DOFs and half-bandwidth of the banded one
    (from a 4 d strip of the same cross-section, so no large mesh is built)."""
    nf_per_d, nb_per_d, w = _per_column(p.H, p.d, p.refine, p.element, p.grading, p.coupling, p.grip)
    nd = p.L / p.d
    return nb_per_d * nd, nf_per_d * nd, w


def predicted_cost(p: Params):
    """Predicted seconds per event (dense, banded) for ``p``."""
    n_b, n_f, w = system_shape(p)
    if n_b <= DENSE_BIG_NB:
        dense = DENSE_S_PER_NB2 * n_b * n_b + POOL_S_PER_NB * n_b
    else:
        dense = DENSE_BIG_S * (n_b / DENSE_BIG_NB) ** DENSE_BIG_EXP
    return dense, BAND_S_PER_NW * n_f * (w + 1)


def available_bytes() -> float:
    """Memory this process may use: FRONTPILE_MEM_BYTES if set, else the machine's physical memory."""
    env = os.environ.get("FRONTPILE_MEM_BYTES")
    if env:
        return float(env)
    try:
        return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return float("inf")


def expected_events(p: Params, u_max: float) -> float:
    """Expected events of one trajectory of ``p`` up to ``u_max`` (nm), from the measured counts above:
    N (loading) plus, with re-attachment, a rate per d of sliding that grows slowly with L and H."""
    N = p.n_springs
    if p.k_on0 <= 0:
        return float(N)
    if p.breaking == "bell":
        rate = EVENTS_BELL_PER_N * N
    else:
        rate = EVENTS_PER_D * (p.L / (150.0 * p.d)) ** EVENTS_L_EXP
    rate *= max(1.0, p.H / (10.0 * p.d)) ** EVENTS_H_EXP * (p.k_on0 * p.d / p.V) / EVENTS_X0
    return N + rate * u_max / p.d


def _dense_memory_bytes(n_b: float) -> float:
    return DENSE_BYTES_PER_NB2 * n_b * n_b


def operator_seconds(p: Params, store: str) -> float:
    """Predicted seconds to build the operator of ``p``'s geometry for ``store`` (condensed or band)."""
    n_b, n_f, w = system_shape(p)
    if store == "dense":
        return (DENSE_COND_MIN_S + DENSE_COND_S * (n_b / DENSE_COND_NB) ** DENSE_COND_EXP
                * max(1.0, p.H / (10.0 * p.d)) ** DENSE_COND_H_EXP)
    return BAND_SETUP_MIN_S + BAND_SETUP_S_PER_NW * n_f * (w + 1)


def job_setup_seconds(p: Params, store: str) -> float:
    """Predicted seconds a job (or a CLI run) spends before its first trajectory once the operator
    exists: loading it and the initial inverse (dense) or factor (banded)."""
    n_b, n_f, w = system_shape(p)
    if store == "dense":
        return DENSE_LOAD_S_PER_NB2 * n_b * n_b + DENSE_INV_S_PER_NB3 * n_b ** 3
    return BAND_SETUP_MIN_S + BAND_SETUP_S_PER_NW * n_f * (w + 1)


def trajectory_seconds(p: Params, store: str, u_max: float) -> float:
    """Predicted seconds of one trajectory's events on ``store``: expected events x cost per event."""
    dense, band = predicted_cost(p)
    return expected_events(p, u_max) * (dense if store == "dense" else band)


def run_seconds(p: Params, store: str, u_max: float, n_traj: int = 1, n_jobs: int = 1,
                cached: bool = False) -> float:
    """Predicted seconds of ``n_traj`` trajectories in ``n_jobs`` jobs on ``store``, the operator
    built once (not at all for a ``cached`` dense operator: the cache saves the condensation only)."""
    build = 0.0 if (store == "dense" and cached) else operator_seconds(p, store)
    return build + n_jobs * job_setup_seconds(p, store) + n_traj * trajectory_seconds(p, store, u_max)


@dataclasses.dataclass(frozen=True)
class Choice:
    """The store a run takes and why (one line, for the CLI's and the job log's line)."""

    store: str  # "dense" or "banded"
    reason: str
    dense_s: float = math.nan  # predicted whole cost of the run on each store (nan: not compared)
    banded_s: float = math.nan


def _fmt_s(x: float) -> str:
    return f"{x:.3g} s" if x < 100 else f"{x:,.0f} s"


def _breakdown(p: Params, store: str, u_max: float, n_traj: int, n_jobs: int, cached: bool) -> str:
    ev = expected_events(p, u_max)
    dense, band = predicted_cost(p)
    per = dense if store == "dense" else band
    if store == "dense":
        build = "condensation cached" if cached else f"condensation {_fmt_s(operator_seconds(p, 'dense'))}"
        parts = [build, f"initial inverse {_fmt_s(n_jobs * job_setup_seconds(p, 'dense'))}"]
    else:
        parts = [f"band set-up {_fmt_s(operator_seconds(p, 'banded') + n_jobs * job_setup_seconds(p, 'banded'))}"]
    traj = f"{n_traj} x " if n_traj > 1 else ""
    return " + ".join(parts) + f" + {traj}{ev:,.0f} events x {per * 1e3:.3g} ms"


def choose(p: Params, engine: str, solver: str, u_max: float | None = None, n_traj: int = 1,
           n_jobs: int = 1, cached: bool | None = None) -> Choice:
    """The store ("dense" or "banded") that runs ``p`` on ``engine`` for the requested ``solver``, and why.

    ``auto`` compares the whole predicted cost of the run: ``n_traj`` trajectories up to ``u_max`` nm
    (default 1.4 L) in ``n_jobs`` jobs, each store's operator built once, except a ``cached`` dense
    operator (None: look in the operator cache, :func:`frontpile.operators.store.get_operator`'s), which saves
    the condensation but not the initial inverse nor the dense store's memory.  The dense store is
    refused when its memory would exceed :func:`available_bytes`."""
    if solver not in SOLVERS:
        raise ParameterError(f"solver: expected one of {', '.join(SOLVERS)}, got {solver!r}")
    why = banded_refusal(p, engine)
    if solver == "banded":
        if why is not None:
            raise ParameterError(f"solver=banded: {why}")
        return Choice("banded", "solver=banded requested")
    if solver == "dense":
        return Choice("dense", "solver=dense requested")
    if why is not None:
        return Choice("dense", f"auto: the banded store cannot run it ({why})")
    n_b = system_shape(p)[0]
    mem, cap = _dense_memory_bytes(n_b), available_bytes()
    if mem > cap:
        return Choice("banded", f"auto: the dense store needs {mem / 1e9:.3g} GB, above the memory cap "
                                f"{cap / 1e9:.3g} GB (FRONTPILE_MEM_BYTES, else this machine's memory)")
    if p.dU != "spring":
        return Choice("dense", f"auto: dU={p.dU} asks the store for the compliance at every detached spring, "
                               "which the cost model prices for the dense store only")
    u_max = 1.4 * p.L if u_max is None else float(u_max)
    if cached is None:
        cached = dense_operator_cached(p)
    d = run_seconds(p, "dense", u_max, n_traj, n_jobs, cached)
    b = run_seconds(p, "banded", u_max, n_traj, n_jobs)
    store = "banded" if (d - b > AUTO_MIN_SAVING_S and d - b > AUTO_MIN_SAVING_FRAC * d) else "dense"
    other = "dense" if store == "banded" else "banded"
    kw = dict(u_max=u_max, n_traj=n_traj, n_jobs=n_jobs, cached=cached)
    mine, theirs = (b, d) if store == "banded" else (d, b)
    reason = (f"auto: predicted {_fmt_s(mine)} ({_breakdown(p, store, **kw)}) against {other} "
              f"{_fmt_s(theirs)} ({_breakdown(p, other, **kw)})")
    if store == "dense" and b < d:
        reason += f"; banded would save less than {AUTO_MIN_SAVING_S:.0f} s or a quarter"
    return Choice(store, reason, dense_s=d, banded_s=b)


def choose_solver(p: Params, engine: str, solver: str, **run) -> str:
    """The store ("dense" or "banded") that runs ``p`` on ``engine`` for the requested ``solver``
    (:func:`choose`, whose keyword arguments describe the run)."""
    return choose(p, engine, solver, **run).store


def dense_operator_cached(p: Params) -> bool:
    """Whether the operator cache (:func:`frontpile.operators.store.get_operator`) holds ``p``'s condensed operator."""
    from .condensed import cache_file

    try:
        return cache_file(p).is_file()
    except OSError:
        return False


def _runtime_minutes(seconds: float, attempt: int) -> int:
    return max(RUNTIME_FLOOR_MIN * int(attempt), int(math.ceil(SAFETY * int(attempt) * seconds / 60.0)))


def job_seconds(p: Params, store: str, u_max: float, n_traj: int) -> float:
    """Predicted seconds of one simulate job: start-up, the operator's load and initial inverse or
    factor, and ``n_traj`` trajectories up to ``u_max`` nm."""
    return JOB_START_S + job_setup_seconds(p, store) + n_traj * trajectory_seconds(p, store, u_max)


def job_runtime_minutes(p: Params, store: str, u_max: float, n_traj: int, attempt: int = 1) -> int:
    """Runtime request (minutes) of a simulate job: SAFETY x attempt x :func:`job_seconds`, at least
    RUNTIME_FLOOR_MIN x attempt."""
    return _runtime_minutes(job_seconds(p, store, u_max, n_traj), attempt)


def operator_runtime_minutes(p: Params, store: str, attempt: int = 1) -> int:
    """Runtime request (minutes) of the job that builds ``p``'s operator for ``store``."""
    return _runtime_minutes(JOB_START_S + operator_seconds(p, store), attempt)


def predicted_memory_mb(p: Params, solver: str, stage: str = "simulate") -> int:
    """Memory (MB) to request for a workflow job of ``p`` run on the ``solver`` store ("dense" or
    "banded"; "auto" is resolved for the exact engine): ``stage`` "operator" (building the operator
    file of that store) or "simulate" (a batch of trajectories).  From the measured peaks above:
    MEM_MARGIN x (MEM_BASE_MB + the store's bytes), at least MEM_FLOOR_MB; monotone in L and H."""
    if stage not in STAGES:
        raise ValueError(f"stage: expected one of {', '.join(STAGES)}, got {stage!r}")
    if solver == "auto":
        solver = choose_solver(p, "exact", "auto")
    if solver not in ("dense", "banded"):
        raise ValueError(f"solver: expected dense, banded or auto, got {solver!r}")
    n_b, n_f, w = system_shape(p)
    store = DENSE_BYTES_PER_NB2 * n_b * n_b if solver == "dense" else BAND_BYTES_PER_NW * n_f * (w + 1)
    mb = max(float(MEM_FLOOR_MB), MEM_MARGIN * (MEM_BASE_MB + store / 1e6))
    if stage == "operator" and solver == "dense":
        nodes = (p.L / p.d * p.refine + 1) * (p.H / p.d * p.refine + 1)
        mb = max(mb, MEM_MESH_MB + MEM_MB_PER_NODE * nodes)
    return int(math.ceil(mb))
