"""One trajectory of the model: engines ``exact`` (default), ``stepped`` and ``naive``.

The exact engine keeps K_A^-1 in one of two stores (:mod:`frontpile.engine.store`): ``dense`` (the
condensed interface inverse, :mod:`frontpile.engine.store.dense`) or ``banded`` (a band Cholesky factor
of the full strip, :mod:`frontpile.engine.store.banded`); ``store="auto"`` picks by a cost model.  The
store changes no random draw and no recorded column.

>>> from frontpile import make_params
>>> from frontpile.simulate import simulate
>>> traj = simulate(make_params({"L": 100, "H": 50, "k_on0": 0}))
>>> round(traj.summary()["F_max_pN"]) > 0
True
"""

from __future__ import annotations

import functools
import math
import time

from threadpoolctl import ThreadpoolController

from .engine import ENGINES, drive, prepare
from .engine import layout as L
from .operators.cache import operator_of
from .operators.condensed import Operator
from .operators.cost_model import STORE_REQUESTS, banded_refusal, choose
from .params import ParameterError, Params
from .trajectory import Record, Trajectory, snapshot_grid, trajectory_seed

__all__ = ["Record", "Trajectory", "simulate", "simulate_batch", "trajectory_seed", "default_dt", "ENGINES"]

MAX_STEPS = 5e7  # stepped/naive: refuse a dt that could not finish
# Event budget. Up front, runs whose estimated event count (estimated_events) exceeds it are refused;
# while running, a trajectory stops with ModelStateError once it has recorded this many events
# (the event log alone would need ~8 GB): hours of one core at the engine's cost per event.
MAX_EVENTS = 1e8


def default_dt(p: Params) -> float:
    """Stepped/naive default: the grip moves d/100 per step."""
    return 0.01 * p.d / p.V


def _validate_run(p: Params, engine: str, dt, u_max, seed, store):
    """Every input of a run checked before any work: returns (u_max, dt) with their defaults."""
    if engine not in ENGINES:
        raise ParameterError(f"engine: expected one of {', '.join(ENGINES)}, got {engine!r}")
    if dt is not None and not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
        raise ParameterError(f"dt: must be a positive number of seconds, got {dt!r}")
    if u_max is not None and not (math.isfinite(u_max) and u_max > 0):
        raise ParameterError(f"u_max: must be > 0 nm, got {u_max!r}")
    if int(seed) < 0:
        raise ParameterError(f"seed: must be >= 0, got {seed!r}")
    if engine == "naive" and p.dU != "spring":
        raise ParameterError(f"dU: the naive engine implements dU=spring only, got {p.dU!r}")
    if store not in STORE_REQUESTS:
        raise ParameterError(f"store: expected one of {', '.join(STORE_REQUESTS)}, got {store!r}")
    if store == "banded" and engine != "exact":
        raise ParameterError(f"store=banded: {banded_refusal(p, engine)}")
    u_max = 1.4 * p.L if u_max is None else float(u_max)
    if engine != "exact" and dt is None:
        dt = default_dt(p)
    if engine != "exact" and u_max / (p.V * dt) > MAX_STEPS:
        raise ParameterError(
            f"dt: {dt:g} s would take {u_max / (p.V * dt):.3g} steps to reach u_max = {u_max:g} nm "
            f"(limit {MAX_STEPS:.0e}); use a larger dt or the exact engine"
        )
    n_est = estimated_events(p, u_max)
    if n_est > MAX_EVENTS:
        raise ParameterError(
            f"parameter k_on0: {p.k_on0:g} /s with kBT = {p.kBT:g} pN nm, V = {p.V:g} nm/s and u_max = {u_max:g} nm would "
            f"take an estimated {n_est:.2g} events (attach-break storm; budget "
            f"{MAX_EVENTS:.0e}); lower k_on0 or kBT, raise V, or shorten u_max"
        )
    return u_max, dt


def estimated_events(p: Params, u_max: float) -> float:
    """A rough upper estimate of a trajectory's events, used to refuse event storms up front.

    Ordinary sliding: every spring breaks (and, with re-attachment, re-attaches) about once per f_b / k
    of slip, so ~N (1 + 2 u_max k / f_b) events. Storms: an attachment far from its site (extension
    above f_b / 2, Boltzmann weight exp(-k (f_b / 2k)^2 / 2 kBT) = exp(-f_b^2 / (8 k kBT))) is broken
    again by the next small slide, and such attach-break cycles repeat at the attempt rate k_on0 for
    the u_max / V seconds of the run: N k_on0 (u_max / V) exp(-f_b^2 / (8 k kBT)) more.
    """
    N = p.n_springs
    ordinary = N * (1.0 + (2.0 * u_max * p.k / p.f_b if p.k_on0 > 0 else 0.0))
    storm = math.exp(-min(p.f_b**2 / (8.0 * p.k * p.kBT), 700.0))
    return ordinary + N * p.k_on0 * (u_max / p.V) * storm


@functools.cache
def _blas_controller() -> ThreadpoolController:
    return ThreadpoolController()


def one_blas_thread():
    """A context holding BLAS to one thread.  The controller (which scans the loaded libraries, ~0.6 ms)
    is made once per process; ``threadpool_limits(1)`` would make it anew for every trajectory."""
    return _blas_controller().limit(limits=1)


def simulate(
    p: Params,
    engine: str = "exact",
    dt: float | None = None,
    seed: int = 0,
    u_max: float | None = None,
    record: Record = Record(),
    stop_after_peaks: int | None = None,
    progress=None,
    operator: Operator | None = None,
    prominence: float | None = None,
    refactor_every: int = 20000,
    n_updates: int | None = None,
    store: str = "auto",
) -> Trajectory:
    """Simulate one trajectory.

    Parameters
    ----------
    p : validated :class:`~frontpile.params.Params`
    engine : "exact" (event-driven, continuous u), "stepped" (the paper's fixed dt), "naive"
        (stepped with a full sparse FE solve at every solve)
    dt : time step of stepped/naive in s (default :func:`default_dt`)
    seed : trajectory index i; its random stream is :func:`trajectory_seed` (p, i)
    u_max : stop at this grip displacement (default 1.4 L)
    record : what to store besides F(u), A(u) and the event log
    stop_after_peaks : stop once this many Phase-4 stick-slip peaks were seen (online rule: a
        running maximum followed by a drop of at least ``prominence``, default 0.1 F_0T)
    progress : callable(fraction) or None
    operator : an operator of p's geometry, condensed or band: its store (``operator.store``) is the
        run's (default: the operator of ``store``, built or loaded from the cache)
    refactor_every : events between drift checkpoints (a fresh inverse compared with the updated one)
    n_updates : Sherman-Morrison terms stored before they are folded into the inverse (default
        :func:`~frontpile.operators.cache.default_n_updates`, larger for large interfaces where BLAS
        runs faster on more terms; banded store: before the factor is rebuilt, default
        :func:`~frontpile.operators.cache.default_band_updates`)
    store : "auto" (the cost model's choice for this one trajectory,
        :func:`frontpile.operators.cost_model.choose`), "dense" or "banded": the exact engine's store
        of K_A^-1, used when no operator is given; it changes no draw and no recorded column
    """
    u_max, dt = _validate_run(p, engine, dt, u_max, seed, store)
    if prominence is None:
        prominence = 0.1 * p.F0T
    t0 = time.perf_counter()
    if engine == "naive":
        return _simulate_naive(p, dt, seed, u_max, record, stop_after_peaks, progress, prominence)
    if operator is not None and store not in ("auto", operator.store):
        raise ParameterError(f"store={store}: the operator given is a {operator.store} one")
    op = operator if operator is not None else operator_for(p, engine, store, u_max)
    snap_u, snap_label = snapshot_grid(p, record, u_max)
    st = prepare(p, op, engine=engine, u_max=u_max, dt=dt, prominence=prominence, n_updates=n_updates,
                 refactor_every=refactor_every, stop_after_peaks=stop_after_peaks or 0, snap_u=snap_u,
                 rng_seed=trajectory_seed(p, seed))
    t1 = st.base_done
    setup_s = t1 - t0  # mesh + condensation (or loading them) + the first factorisation; the run is wall_s
    with one_blas_thread():  # one trajectory, one core: BLAS threads only fight over tiny products
        stop_reason = drive(st, progress=progress, max_events=MAX_EVENTS)
    sti, stv = st.sti, st.stv
    return Trajectory.from_record(
        st.evf, st.evi, int(sti[L.I_NEV]), snap_u, snap_label, st.snap, int(sti[L.I_SNAP]),
        params=p, engine=engine, seed=int(seed), dt=dt, u_max=u_max, u_end=float(stv[L.S_U]),
        F0=st.F0, slope0=st.slope0, n0=st.n0, u_phase4=float(stv[L.S_UP4]), n_original=int(st.spr.orig.sum()),
        drift=float(stv[L.S_DRIFT]) if sti[L.I_NCHK] else float("nan"),
        n_refactor=int(sti[L.I_NREF]), setup_s=setup_s, wall_s=time.perf_counter() - t1, stop_reason=stop_reason,
    )


def operator_for(p: Params, engine: str, store: str, u_max: float):
    """The operator of a run given no operator: the one of ``store``, or for ``"auto"`` of the cost
    model's choice for one trajectory of ``p`` to ``u_max`` (the one place simulate decides)."""
    return operator_of(p, choose(p, engine, "auto", u_max=u_max).store if store == "auto" else store)


def _simulate_naive(p: Params, dt, seed, u_max, record, stop_after_peaks, progress, prominence) -> Trajectory:
    from .engine.naive import run_naive

    t1 = time.perf_counter()
    snap_u, snap_label = snapshot_grid(p, record, u_max)
    run, setup_s = run_naive(p, dt, trajectory_seed(p, seed), u_max, snap_u, stop_after_peaks, progress, prominence)
    F0, slope0, n0 = run.F0
    return Trajectory.from_record(
        run.evf, run.evi, int(run.sti[L.I_NEV]), snap_u, snap_label, run.snap, int(run.sti[L.I_SNAP]),
        params=p, engine="naive", seed=int(seed), dt=dt, u_max=u_max, u_end=float(run.u),
        F0=float(F0), slope0=float(slope0), n0=int(n0), u_phase4=float(run.stv[L.S_UP4]),
        n_original=int(run.spr.orig.sum()), drift=0.0, n_refactor=0, setup_s=setup_s,
        wall_s=time.perf_counter() - t1 - setup_s, stop_reason=run.stop_reason,
    )


def simulate_batch(p: Params, seeds, operator: Operator | None = None, **kw) -> list[Trajectory]:
    """Trajectories ``seeds`` of point p, sharing one operator; trajectory i is the same in any batch."""
    if operator is None and kw.get("engine", "exact") != "naive":
        u_max = 1.4 * p.L if kw.get("u_max") is None else float(kw["u_max"])
        operator = operator_for(p, kw.get("engine", "exact"), kw.pop("store", "auto"), u_max)
    return [simulate(p, seed=int(i), operator=operator, **kw) for i in seeds]
