"""The one seam into the compiled engines: :func:`prepare` a state, :func:`drive` it.

``prepare(p, operator, ...)`` builds an :class:`~frontpile.engine.pack.EngineState` of the exact or the
stepped engine on the operator's store (its first base, the spring bookkeeping, the affine state
and the buffers); ``drive(state, until)`` runs the compiled loop to ``until`` (default the state's
u_max) in chunks, growing its buffers when they fill, and returns why it stopped.  The state keeps
everything a caller reads afterwards (events, snapshots, counters: names in
:mod:`frontpile.engine.layout`).  :func:`frontpile.simulate.simulate` is ``prepare``, ``drive`` and
the :class:`~frontpile.trajectory.Trajectory` made from the state; tests and benchmarks that need the
state itself call the same two functions.

>>> from frontpile import make_params
>>> from frontpile.engine import drive, prepare
>>> from frontpile.operators.condensed import build_operator
>>> p = make_params({"L": 100, "H": 50, "k_on0": 0})
>>> st = prepare(p, build_operator(p), u_max=30.0, rng_seed=1)
>>> drive(st), st.store
('u_max', 'dense')
"""

from __future__ import annotations

import math
import time

import numpy as np

from ..params import ModelStateError, ParameterError, Params
from .layout import (
    C_DT,
    C_V,
    EF_FA,
    EF_U,
    EI_KIND,
    EI_SITE,
    EI_SPRING,
    I_NEV,
    I_WHY,
    S_U,
    ST_FULL,
    ST_PEAKS,
    ST_POOL,
    ST_SINGULAR,
    WHY_ROLLER,
)
from .pack import EngineState, pack, springs
from .state_of_u import affine, friction

__all__ = ["prepare", "drive", "events_of", "pause_points", "N_CHUNKS"]

N_CHUNKS = 50  # the compiled loop returns to Python (progress, buffers) at 50 fixed points of u
LOOPS = ("exact", "stepped")


def pause_points(stepped: bool, u_max: float, du: float) -> list[float]:
    """The u values at which the compiled loop returns to Python (progress, buffers).

    The loop always pauses at the same points (progress or not), so a trajectory never depends on
    whether a progress bar was shown; stepped pauses on whole steps."""
    if stepped:
        spc = max(1, math.ceil(u_max / N_CHUNKS / du))
        stops = [min((c * spc) * du, u_max) for c in range(1, math.ceil(u_max / (spc * du)) + 1)]
    else:
        stops = [u_max * c / N_CHUNKS for c in range(1, N_CHUNKS + 1)]
    stops[-1] = u_max
    return stops


def prepare(p: Params, operator, *, engine: str = "exact", u_max: float, dt: float | None = None,
            prominence: float | None = None, n_updates: int | None = None, check_every: int | None = None,
            refactor_every: int = 20000, stop_after_peaks: int = 0, snap_u=None, rng_seed: int | None = None,
            att=None, site=None, u0: float = 0.0, base=None, pauses=None) -> EngineState:
    """The state of a run of ``p`` on ``engine`` ("exact" or "stepped") over the operator's store.

    ``operator``: a condensed (dense store) or band operator (banded store) of p's geometry; the store
    is the operator's (``operator.store``), decided before.  ``dt``: the stepped engine's step (s);
    ``prominence``: of the online peak count (default 0.1 F_0T); ``n_updates`` / ``check_every``: the
    store's batch sizes (default :mod:`frontpile.operators.cache`'s); ``snap_u``: the snapshot grid;
    ``rng_seed``: the compiled generator's seed, set on the first :func:`drive` (None: left as it is).
    A run from a given state (tests): ``att`` and ``site`` (the attached springs and their sites,
    default every existing spring on its own site), ``u0`` the grip displacement, ``base`` the store's
    first base for that set (default computed).  ``pauses``: the loop's return points (default
    :func:`pause_points`)."""
    from . import store
    from .store.initial import initial_base

    if engine not in LOOPS:
        raise ParameterError(f"engine: the compiled loops are {', '.join(LOOPS)}, got {engine!r}")
    if engine == "stepped" and operator.store != "dense":
        raise ParameterError(f"engine=stepped: runs on the dense store only, the operator given is {operator.store}")
    if engine == "stepped" and dt is None:
        raise ParameterError("dt: the stepped engine needs a time step")
    spr = springs(p, u_max, att=att, site=site)
    if base is None:
        base = initial_base(operator, p, spr.att)
    base_done = time.perf_counter()
    n_default, check_default = store.module(operator.store).batch_sizes(operator)
    n_updates = n_default if n_updates is None else n_updates
    check_every = check_default if check_every is None else check_every
    st = pack(p, operator, base, spr, u_max=u_max, dt=dt, prominence=0.1 * p.F0T if prominence is None else prominence,
              n_updates=n_updates, check_every=check_every, refactor_every=refactor_every,
              stop_after_peaks=stop_after_peaks or 0, snap_u=snap_u, u0=u0)
    affine(st.z, operator.cidx, operator.cval, operator.cp, st.wa, st.wb)
    F0, slope0, n0 = friction(spr.att, spr.site, operator.X, st.wa, st.wb, p.d, p.k, float(u0))
    st.params, st.engine, st.u_max, st.rng_seed, st.base_done = p, engine, float(u_max), rng_seed, base_done
    st.F0, st.slope0, st.n0 = float(F0), float(slope0), int(n0)
    if pauses is None:
        pauses = pause_points(engine == "stepped", u_max, st.cst[C_V] * st.cst[C_DT])
    st.pauses = tuple(float(x) for x in pauses)
    return st


def drive(st: EngineState, until: float | None = None, *, progress=None, max_events: float = math.inf) -> str:
    """Run the compiled loop of ``st`` from where it is to ``until`` (default its u_max), returning to
    Python at its pause points (``progress(fraction of u_max)`` after each) and growing its buffers
    when they fill.  Returns the stop reason: "u_max", "peaks" (the requested Phase-4 peaks were seen)
    or "until".  Raises ModelStateError when the state cannot be solved or past ``max_events`` events."""
    from .exact import run_exact
    from .stepped import run_stepped, seed_rng

    loop = run_exact if st.engine == "exact" else run_stepped
    if st.rng_seed is not None:
        seed_rng(int(st.rng_seed))
        st.rng_seed = None
    until = st.u_max if until is None else float(until)
    sti, stv = st.sti, st.stv
    for u_stop in [x for x in st.pauses if x < until] + [until]:
        if u_stop <= stv[S_U] and u_stop < until:
            continue
        while True:
            st.chunks += 1
            status = loop(u_stop, *st.args())
            if status == ST_FULL:
                if sti[I_NEV] >= max_events:
                    p = st.params
                    raise ModelStateError(
                        f"event budget: {sti[I_NEV]:.3g} events recorded by u = {stv[S_U]:.6g} nm of u_max = "
                        f"{st.u_max:g} nm (limit {max_events:.0e}; k_on0 = {p.k_on0:g} /s, V = {p.V:g} nm/s)"
                    )
                st.grow_events()
            elif status == ST_POOL:
                st.grow_pool()
            elif status == ST_SINGULAR:
                _raise_singular(st)
            elif status == ST_PEAKS:
                return "peaks"
            else:
                break
        if progress is not None:
            progress(u_stop / st.u_max)
    return "u_max" if until >= st.u_max else "until"


def _raise_singular(st: EngineState):
    p, u = st.params, st.stv[S_U]
    if st.sti[I_WHY] == WHY_ROLLER:
        raise ModelStateError(
            f"state not solvable: grip={p.grip} with no spring attached (the body is free to move "
            f"vertically once the last spring breaks at u = {u:.6g} nm); use grip=clamped"
        )
    raise ModelStateError(
        f"state not solvable: the interface system became numerically singular at u = {u:.6g} nm "
        f"(springs k = {p.k:g} pN/nm far stiffer than the body, E b = {p.E:g} pN/nm)"
    )


def events_of(st: EngineState) -> dict[str, np.ndarray]:
    """The state's event record as named columns (u, kind, spring, site, F after), a view of its rows."""
    n = int(st.sti[I_NEV])
    return {"u": st.evf[:n, EF_U], "kind": st.evi[:n, EI_KIND], "spring": st.evi[:n, EI_SPRING],
            "site": st.evi[:n, EI_SITE], "F_after": st.evf[:n, EF_FA]}
