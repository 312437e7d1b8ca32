"""Which store of K_A^-1 the exact engine uses: ``dense`` (condensed inverse) or ``banded`` (factor).

Both are exact to round-off and give the same trajectory (same seed stream, same events, the same
record and table columns); they differ in cost.  ``auto`` (the default) picks the one with the lower
predicted cost of the run, from a cost model whose constants live in ``cost_model.json`` beside this
module, written by ``benchmarks/fit_cost_model.py`` from the committed bench measurements (that
script states what each constant is fitted to, and the fit's margins; docs/benchmarks.md's
``solver:model`` block shows what the constants predict):

* dense (:mod:`frontpile.engine.store.dense`): an event folds two Sherman-Morrison terms into the dense
  inverse (dsyrk), ``DENSE_S_PER_NB2 * n_b^2`` seconds (n_b interface DOFs), plus the O(n_b) work of
  the terms, the pools and the bookkeeping, ``POOL_S_PER_NB * n_b``; past ``DENSE_BIG_NB`` (the
  inverse outgrows the caches) a power law, ``DENSE_BIG_S * (n_b / DENSE_BIG_NB)^DENSE_BIG_EXP``;
* banded (:mod:`frontpile.engine.store.banded`): one forward and one back substitution of both components
  over the band factor plus the stored terms and the amortised rebuilds, ``BAND_S_PER_NW * n_f (w + 1)``
  seconds (n_f free DOFs, w the half-bandwidth).

``auto`` picks by the whole cost of the run (:func:`choose`), not per event alone: the set-up
(:func:`operator_seconds`, :func:`job_setup_seconds`: the dense store's condensation, O(n_b^2.5),
unless the operator is cached, and its initial inverse, O(n_b^3), which a cached operator does not
save; the band operator's assembly and factor, O(n_f w)) plus the expected events
(:func:`expected_events`) times the cost per event.  A geometry whose dense store would not fit in
memory (``DENSE_BYTES_PER_NB2 * n_b^2`` bytes above :func:`available_bytes`) runs banded whatever the
costs.  Otherwise a run with dU = relaxed or total stays dense (each detached spring's compliance is
a read of the dense inverse but a solve through the band factor, which the model does not price); a
run the banded store cannot serve (:func:`banded_refusal`) keeps ``auto`` on dense, and a forced
``banded`` refuses in one line.

The same model gives the workflow's runtime and memory requests (:func:`job_runtime_minutes`,
:func:`operator_runtime_minutes`, :func:`predicted_memory_mb`).
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
import os
from pathlib import Path

from ..params import ParameterError, Params

__all__ = ["STORE_REQUESTS", "STAGES", "Choice", "choose", "choose_store", "banded_refusal", "predicted_cost",
           "predicted_memory_mb", "system_shape", "expected_events", "job_setup_seconds", "job_seconds",
           "job_runtime_minutes", "operator_runtime_minutes"]

#: what a run may ask for: a store, or ``auto`` (the users' config key ``solver`` and the command line's
#: ``--solver`` take these values; docs/simulator.md)
STORE_REQUESTS = ("auto", "dense", "banded")
#: the workflow's jobs whose memory :func:`predicted_memory_mb` predicts
STAGES = ("operator", "simulate")

#: the data file of the fitted constants and the fit's parameters (benchmarks/fit_cost_model.py)
COST_MODEL_FILE = Path(__file__).with_name("cost_model.json")
_C = json.loads(COST_MODEL_FILE.read_text(encoding="utf-8"))["constants"]

# cost per event (seconds): dense a n_b^2 + b n_b up to DENSE_BIG_NB, a power law beyond; banded per n_f (w + 1)
DENSE_S_PER_NB2 = _C["DENSE_S_PER_NB2"]
POOL_S_PER_NB = _C["POOL_S_PER_NB"]
DENSE_BIG_NB = _C["DENSE_BIG_NB"]
DENSE_BIG_S = _C["DENSE_BIG_S"]
DENSE_BIG_EXP = _C["DENSE_BIG_EXP"]
BAND_S_PER_NW = _C["BAND_S_PER_NW"]
# peak memory of a run from scratch: the process's base plus the store's bytes
MEM_BASE_MB = _C["MEM_BASE_MB"]
DENSE_BYTES_PER_NB2 = _C["DENSE_BYTES_PER_NB2"]
BAND_BYTES_PER_NW = _C["BAND_BYTES_PER_NW"]
# a request is MEM_MARGIN x the prediction, never below MEM_FLOOR_MB; a dense operator job also never
# below MEM_MESH_MB + MEM_MB_PER_NODE per mesh node (tall strips: the layered condensation works on
# whole columns).  SLURM kills a job past its request.
MEM_MARGIN = _C["MEM_MARGIN"]
MEM_FLOOR_MB = _C["MEM_FLOOR_MB"]
MEM_MESH_MB = _C["MEM_MESH_MB"]
MEM_MB_PER_NODE = _C["MEM_MB_PER_NODE"]
# set-up of the dense store: the condensation, DENSE_COND_S at n_b = DENSE_COND_NB, growing as
# n_b^DENSE_COND_EXP and (H / 10 d)^DENSE_COND_H_EXP, at least DENSE_COND_MIN_S; the initial inverse
# DENSE_INV_S_PER_NB3 n_b^3 per job; reading a saved operator DENSE_LOAD_S_PER_NB2 n_b^2
DENSE_COND_S = _C["DENSE_COND_S"]
DENSE_COND_NB = _C["DENSE_COND_NB"]
DENSE_COND_EXP = _C["DENSE_COND_EXP"]
DENSE_COND_H_EXP = _C["DENSE_COND_H_EXP"]
DENSE_COND_MIN_S = _C["DENSE_COND_MIN_S"]
DENSE_INV_S_PER_NB3 = _C["DENSE_INV_S_PER_NB3"]
DENSE_LOAD_S_PER_NB2 = _C["DENSE_LOAD_S_PER_NB2"]
# set-up of the banded store: the band operator's assembly and its first factor, per job too
BAND_SETUP_S_PER_NW = _C["BAND_SETUP_S_PER_NW"]
BAND_SETUP_MIN_S = _C["BAND_SETUP_MIN_S"]
# events of a trajectory (:func:`expected_events`): N while loading, then with re-attachment
# EVENTS_PER_D (L / 150 d)^EVENTS_L_EXP (H / 10 d)^EVENTS_H_EXP per d of sliding at k_on0 d / V =
# EVENTS_X0, linear in k_on0 d / V (more re-attachments, more breaks: an upper bound); Bell breaking
# breaks springs anywhere, not at fronts: EVENTS_BELL_PER_N per spring and d of sliding
EVENTS_PER_D = _C["EVENTS_PER_D"]
EVENTS_L_EXP = _C["EVENTS_L_EXP"]
EVENTS_H_EXP = _C["EVENTS_H_EXP"]
EVENTS_BELL_PER_N = _C["EVENTS_BELL_PER_N"]
EVENTS_X0 = _C["EVENTS_X0"]
# runtime requests: SAFETY x attempt x the predicted seconds (JOB_START_S of start-up included), at
# least RUNTIME_FLOOR_MIN x attempt (the floor also covers the engine's first compilation on a fresh
# numba cache)
SAFETY = _C["SAFETY"]
RUNTIME_FLOOR_MIN = _C["RUNTIME_FLOOR_MIN"]
JOB_START_S = _C["JOB_START_S"]
# auto leaves the dense store only where the banded one saves at least AUTO_MIN_SAVING_S and
# AUTO_MIN_SAVING_FRAC of the dense run's predicted cost: a change of store gives a point a new
# operator file and re-runs its results, which a saving within the model's error does not pay for
AUTO_MIN_SAVING_S = _C["AUTO_MIN_SAVING_S"]
AUTO_MIN_SAVING_FRAC = _C["AUTO_MIN_SAVING_FRAC"]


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
    """Expected events of one trajectory of ``p`` up to ``u_max`` (nm), from the fitted counts:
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


def choose(p: Params, engine: str, request: str, u_max: float | None = None, n_traj: int = 1,
           n_jobs: int = 1, cached: bool | None = None) -> Choice:
    """The store ("dense" or "banded") that runs ``p`` on ``engine`` for ``request`` ("auto", "dense" or
    "banded"), and why.

    ``auto`` compares the whole predicted cost of the run: ``n_traj`` trajectories up to ``u_max`` nm
    (default 1.4 L) in ``n_jobs`` jobs, each store's operator built once, except a ``cached`` dense
    operator (None: look in the operator cache, :func:`frontpile.operators.cache.get_operator`'s), which saves
    the condensation but not the initial inverse nor the dense store's memory.  The dense store is
    refused when its memory would exceed :func:`available_bytes`."""
    if request not in STORE_REQUESTS:
        raise ParameterError(f"solver: expected one of {', '.join(STORE_REQUESTS)}, got {request!r}")
    why = banded_refusal(p, engine)
    if request == "banded":
        if why is not None:
            raise ParameterError(f"solver=banded: {why}")
        return Choice("banded", "solver=banded requested")
    if request == "dense":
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


def choose_store(p: Params, engine: str, request: str, **run) -> str:
    """The store ("dense" or "banded") that runs ``p`` on ``engine`` for ``request``
    (:func:`choose`, whose keyword arguments describe the run)."""
    return choose(p, engine, request, **run).store


def dense_operator_cached(p: Params) -> bool:
    """Whether the operator cache (:func:`frontpile.operators.cache.get_operator`) holds ``p``'s condensed operator."""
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


def predicted_memory_mb(p: Params, store: str, stage: str = "simulate") -> int:
    """Memory (MB) to request for a workflow job of ``p`` run on ``store`` ("dense" or "banded", the
    plan's decision): ``stage`` "operator" (building the operator file of that store) or "simulate" (a
    batch of trajectories).  From the fitted peaks: MEM_MARGIN x (MEM_BASE_MB + the store's bytes), at
    least MEM_FLOOR_MB; monotone in L and H."""
    if stage not in STAGES:
        raise ValueError(f"stage: expected one of {', '.join(STAGES)}, got {stage!r}")
    if store not in ("dense", "banded"):
        raise ValueError(f"store: expected dense or banded (a decided store), got {store!r}")
    n_b, n_f, w = system_shape(p)
    held = DENSE_BYTES_PER_NB2 * n_b * n_b if store == "dense" else BAND_BYTES_PER_NW * n_f * (w + 1)
    mb = max(float(MEM_FLOOR_MB), MEM_MARGIN * (MEM_BASE_MB + held / 1e6))
    if stage == "operator" and store == "dense":
        nodes = (p.L / p.d * p.refine + 1) * (p.H / p.d * p.refine + 1)
        mb = max(mb, MEM_MESH_MB + MEM_MB_PER_NODE * nodes)
    return int(math.ceil(mb))
