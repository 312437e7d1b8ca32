"""One trajectory of the model: engines ``exact`` (default), ``stepped`` and ``naive``.

>>> from frontpile import make_params
>>> from frontpile.simulate import simulate
>>> traj = simulate(make_params({"L": 100, "H": 50, "k_on0": 0}))
>>> round(traj.summary()["F_max_pN"]) > 0
True
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
import time

import numpy as np
import pandas as pd
from threadpoolctl import threadpool_limits

from . import __version__
from . import kernel as kr
from .operator import Operator, get_operator
from .params import ModelStateError, ParameterError, Params

__all__ = ["Record", "Trajectory", "simulate", "simulate_batch", "trajectory_seed", "default_dt", "ENGINES"]

ENGINES = ("exact", "stepped", "naive")
MAX_STEPS = 5e7  # stepped/naive: refuse a dt that could not finish
# Event budget. Up front, runs whose estimated event count (estimated_events) exceeds it are refused;
# while running, a trajectory stops with ModelStateError once it has recorded this many events
# (the event log alone would need ~8 GB). At ~50 us per event this is hours of one core.
MAX_EVENTS = 1e8
N_CHUNKS = 50  # the compiled loop returns to Python (progress, buffers) at 50 fixed points of u


@dataclasses.dataclass(frozen=True)
class Record:
    """What a trajectory records (a scene that needs peak forces must not pay for profiles).

    profiles_at : u/L values at which the interface force profile is stored
    kymograph : number of profiles on a uniform u grid over [0, u_max] (0 = none)
    """

    profiles_at: tuple[float, ...] = ()
    kymograph: int = 0


def trajectory_seed(p: Params, i: int) -> int:
    """32-bit seed of trajectory i of parameter point p: SeedSequence keyed on (p, i)."""
    h = int.from_bytes(hashlib.sha256(p.canonical().encode()).digest()[:16], "little")
    return int(np.random.SeedSequence(entropy=h, spawn_key=(int(i),)).generate_state(1, dtype=np.uint32)[0])


def default_dt(p: Params) -> float:
    """Stepped/naive default: the grip moves d/100 per step."""
    return 0.01 * p.d / p.V


@dataclasses.dataclass
class Trajectory:
    params: Params
    engine: str
    seed: int
    dt: float | None
    u_max: float
    u_end: float
    ev_u: np.ndarray
    ev_kind: np.ndarray
    ev_spring: np.ndarray
    ev_site: np.ndarray
    ev_F_before: np.ndarray
    ev_F_after: np.ndarray
    ev_slope: np.ndarray
    ev_F_reaction: np.ndarray
    ev_f_max: np.ndarray  # largest attached spring force after the event (threshold breaking)
    ev_n_attached: np.ndarray
    F0: float
    slope0: float
    n0: int
    u_phase4: float
    snap_u: np.ndarray
    snap_label: np.ndarray
    snap: np.ndarray  # (n_snap, N, 4): fx, fy (force on the body), attached, site
    n_original: int
    drift: float
    n_refactor: int
    setup_s: float
    wall_s: float
    stop_reason: str = "u_max"

    # -------------------------------------------------------------- curves
    def polyline(self):
        """The exact piecewise-linear F(u), n(u) as sample arrays (two samples per event)."""
        m = len(self.ev_u)
        u = np.empty(2 * m + 2)
        F = np.empty(2 * m + 2)
        n = np.empty(2 * m + 2, np.int64)
        u[0], F[0], n[0] = 0.0, self.F0, self.n0
        n_prev = np.concatenate([[self.n0], self.ev_n_attached[:-1]]) if m else np.array([], np.int64)
        u[1:-1:2], F[1:-1:2], n[1:-1:2] = self.ev_u, self.ev_F_before, n_prev
        u[2:-1:2], F[2:-1:2], n[2:-1:2] = self.ev_u, self.ev_F_after, self.ev_n_attached
        last_u = self.ev_u[-1] if m else 0.0
        last_F = self.ev_F_after[-1] if m else self.F0
        last_s = self.ev_slope[-1] if m else self.slope0
        u[-1] = self.u_end
        F[-1] = last_F + last_s * (self.u_end - last_u)
        n[-1] = self.ev_n_attached[-1] if m else self.n0
        return u, F, n

    def F_at(self, ug):
        """F on arbitrary u values (right-continuous: the value just after an event)."""
        ug = np.asarray(ug, float)
        idx = np.searchsorted(self.ev_u, ug, side="right") - 1
        Fa = np.concatenate([[self.F0], self.ev_F_after])
        sl = np.concatenate([[self.slope0], self.ev_slope])
        u0 = np.concatenate([[0.0], self.ev_u])
        nn = np.concatenate([[self.n0], self.ev_n_attached])
        return Fa[idx + 1] + sl[idx + 1] * (ug - u0[idx + 1]), nn[idx + 1]

    def curve(self, du: float | None = None) -> pd.DataFrame:
        """F(u), A(u): ``du=None`` gives the exact polyline (two rows per event); else a u grid."""
        if du is None:
            u, F, n = self.polyline()
        else:
            u = np.arange(0.0, self.u_end + 0.5 * du, du)
            u = u[u <= self.u_end + 1e-9]
            F, n = self.F_at(u)
        return pd.DataFrame(
            {"u_nm": u, "t_s": u / self.params.V, "F_pN": F, "A_nm": n * self.params.d, "n_attached": n}
        )

    def mean_over_u(self, values_u, values, lo, hi):
        u, v = np.asarray(values_u, float), np.asarray(values, float)
        if hi <= lo:
            return float("nan")
        grid = np.concatenate([[lo], u[(u > lo) & (u < hi)], [hi]])
        # evaluate the polyline at lo/hi by interpolation (jumps: vertical, zero measure)
        vl = np.interp(lo, u, v)
        vh = np.interp(hi, u, v)
        inner = (u > lo) & (u < hi)
        vg = np.concatenate([[vl], v[inner], [vh]])
        return float(np.trapezoid(vg, grid) / (hi - lo))

    # -------------------------------------------------------------- tables
    def events(self) -> pd.DataFrame:
        kind = np.where(self.ev_kind == kr.EV_BREAK, "break", "attach")
        return pd.DataFrame(
            {
                "u_nm": self.ev_u, "kind": kind, "spring": self.ev_spring, "site": self.ev_site,
                "F_before_pN": self.ev_F_before, "F_after_pN": self.ev_F_after,
                "F_reaction_pN": self.ev_F_reaction, "f_max_pN": self.ev_f_max, "n_attached": self.ev_n_attached,
            }
        )

    def profiles(self) -> pd.DataFrame:
        """One row per spring per snapshot (force on the body from each spring)."""
        ns, N = self.snap.shape[:2]
        if ns == 0:
            return pd.DataFrame(columns=["snapshot", "label", "u_nm", "u_over_L", "spring", "x_nm", "fx_pN",
                                         "fy_pN", "f_pN", "attached", "site"])
        s = np.repeat(np.arange(ns), N)
        sp = np.tile(np.arange(N), ns)
        fx = self.snap[:, :, 0].ravel()
        fy = self.snap[:, :, 1].ravel()
        return pd.DataFrame(
            {
                "snapshot": s, "label": np.repeat(self.snap_label, N), "u_nm": np.repeat(self.snap_u, N),
                "u_over_L": np.repeat(self.snap_u / self.params.L, N), "spring": sp, "x_nm": sp * self.params.d,
                "fx_pN": fx, "fy_pN": fy, "f_pN": np.hypot(fx, fy), "attached": self.snap[:, :, 2].ravel() > 0.5,
                "site": self.snap[:, :, 3].ravel().astype(np.int64),
            }
        )

    def summary(self) -> dict:
        u, F, n = self.polyline()
        lo = 0.5 * self.params.L
        return {
            "F_max_pN": float(F.max()),
            "F_mean_pN": self.mean_over_u(u, F, lo, self.u_end),
            "A_mean_nm": self.mean_over_u(u, n * self.params.d, lo, self.u_end),
            "n_breaks": int(np.sum(self.ev_kind == kr.EV_BREAK)),
            "n_attachments": int(np.sum(self.ev_kind == kr.EV_ATTACH)),
            "n_events": int(len(self.ev_u)),
            "u_phase4_nm": float(self.u_phase4),
            "u_end_nm": float(self.u_end),
            "F0T_pN": float(self.params.F0T),
            "setup_s": float(self.setup_s),
            "wall_s": float(self.wall_s),
            "engine": self.engine,
            "seed": int(self.seed),
            "drift": float(self.drift),
            "stop_reason": self.stop_reason,
        }

    def metadata(self) -> dict[str, str]:
        md = {name: str(v) for name, v in self.params.as_dict().items()}
        md.update(engine=self.engine, seed=str(self.seed), dt=str(self.dt), u_max=str(self.u_max),
                  version=__version__, rng_seed=str(trajectory_seed(self.params, self.seed)))
        return md


# ----------------------------------------------------------------------------- set-up
_P_CACHE: dict = {}


def initial_state(op: Operator, p: Params):
    """Attached set at u = 0 (every existing spring on its own site) and the inverse of K_A."""
    N = p.n_springs
    exists = np.ones(N, bool)
    missing = p.missing_springs()
    exists[missing] = False
    if p.grip == "roller" and not exists.any():
        raise ModelStateError("state not solvable: grip=roller with no spring at all (every spring is a defect)")
    key = (op.key, p.k, tuple(missing.tolist()))
    P = _P_CACHE.get(key)
    if P is None:
        P = kr.system_matrix(op.Sc, op.cidx, op.cval, exists, p.k)
        ok = kr.spd_inverse(P)  # Cholesky inverse in place (LAPACK dpotrf + dpotri)
        if not ok:
            raise ModelStateError(
                "state not solvable: the interface system is singular at u = 0 "
                f"(grip={p.grip}, {int(exists.sum())} springs attached)"
            )
        if len(_P_CACHE) > 4:
            _P_CACHE.clear()
        _P_CACHE[key] = P
    return exists, P.copy()


def _energy_cutoff(p: Params) -> float:
    return p.kBT * math.log(1.0 / p.rate_cutoff)


def _validate_run(p: Params, engine: str, dt, u_max, seed):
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


#: interface DOFs from which the exact engine's batch sizes switch to their large-interface values
LARGE_N = 1000


def default_n_updates(n: int) -> int:
    """Stored update terms before a fold, for n interface DOFs. A fold costs ~n^2 per term whatever
    the batch; bigger batches run BLAS faster (measured: ~1.4x from 48 to 128 terms at n >= 1000),
    while each new term costs O(n m) to form, which only matters for small n."""
    return 48 if n < LARGE_N else 128


def default_check_every(n: int) -> int:
    """Events between the periodic residual checks, for n interface DOFs (see frontpile.kernel):
    each check is two O(n^2) passes over the dense Sc, so large interfaces check less often."""
    return 64 if n < LARGE_N else 256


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
    operator : a condensed operator for p's geometry (default: built or loaded from the cache)
    refactor_every : events between drift checkpoints (a fresh inverse compared with the updated one)
    n_updates : Sherman-Morrison terms stored before they are folded into the inverse (default
        :func:`default_n_updates`, larger for large interfaces where BLAS runs faster on more terms)
    """
    _validate_run(p, engine, dt, u_max, seed)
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
    if prominence is None:
        prominence = 0.1 * p.F0T
    t0 = time.perf_counter()
    if engine == "naive":
        from .naive import run_naive

        return run_naive(p, dt, seed, u_max, record, stop_after_peaks, progress, prominence)
    op = operator if operator is not None else get_operator(p)
    exists, P0 = initial_state(op, p)
    setup_s = time.perf_counter() - t0  # mesh + condensation (or loading them) + initial factorisation
    t1 = time.perf_counter()
    N = p.n_springs
    n = op.n_b
    R = math.sqrt(2 * _energy_cutoff(p) / p.k)
    off = int(math.ceil(R / p.d)) + 16
    n_sites = N + int(math.ceil(u_max / p.d)) + 2 * off + 16
    occ = -np.ones(n_sites, np.int64)
    att = exists.copy()
    site = np.where(exists, np.arange(N), -(1 << 40)).astype(np.int64)
    occ[np.arange(N)[exists] + off] = np.arange(N)[exists]
    orig = exists.copy()
    broken = np.zeros(N, bool)
    if n_updates is None:
        n_updates = default_n_updates(n)
    Xs = np.zeros((n_updates, n))
    gam = np.zeros(n_updates)
    r = op.rhs(att, site, p.k, p.d)
    z = np.stack([P0 @ r[0], P0 @ r[1]])
    xbuf = np.zeros((2, n))
    wa = np.zeros((N, 2))
    wb = np.zeros((N, 2))
    cst = np.zeros(13)
    cst[kr.C_K], cst[kr.C_FB], cst[kr.C_KBT] = p.k, p.f_b, p.kBT
    cst[kr.C_KON], cst[kr.C_KOFF], cst[kr.C_V], cst[kr.C_D] = p.k_on0, p.k_off0, p.V, p.d
    cst[kr.C_ECUT], cst[kr.C_PROM], cst[kr.C_TOL] = _energy_cutoff(p), prominence, 1e-12
    cst[kr.C_DT] = dt if dt is not None else 0.0
    cst[kr.C_UMAX] = u_max
    cst[kr.C_SCN] = float(np.abs(op.Sc).sum(axis=1).max()) + 2 * p.k  # |K_A|_inf bound
    flg = np.zeros(7, np.int64)
    flg[kr.F_ROLLER] = 1 if p.grip == "roller" else 0
    flg[kr.F_BELL] = 1 if p.breaking == "bell" else 0
    flg[kr.F_DUMODE] = {"spring": 0, "relaxed": 1, "total": 2}[p.dU]
    flg[kr.F_MAXPEAKS] = int(stop_after_peaks or 0)
    flg[kr.F_REFACT] = int(refactor_every)
    flg[kr.F_OFF] = off
    flg[kr.F_CHECK] = default_check_every(n)
    stv = np.array([0.0, np.nan, -np.inf, 0.0, 0.0, 0.0, 0.0])
    sti = np.zeros(12, np.int64)
    sti[kr.I_NORIG] = int(orig.sum())
    sti[kr.I_NATT] = int(att.sum())
    snap_u, snap_label = _snapshot_grid(p, record, u_max)
    snap = np.zeros((len(snap_u), N, 4))
    kr.affine(z, op.cidx, op.cval, op.cp, wa, wb)
    F0, slope0, n0 = kr.friction(att, site, op.X, wa, wb, p.d, p.k, 0.0)
    kr.seed_rng(trajectory_seed(p, seed))
    loop = kr.run_exact if engine == "exact" else kr.run_stepped
    with threadpool_limits(1):  # one trajectory, one core: BLAS threads only fight over tiny products
        stop_reason = _drive(loop, p, op, u_max, progress, exists, att, site, occ, orig, broken, P0, Xs, gam, z, r,
                             xbuf, wa, wb, cst, flg, stv, sti, snap_u, snap, N, off)
    evf, evi = _BUF["evf"], _BUF["evi"]
    ne = int(sti[kr.I_NEV])
    return Trajectory(
        params=p, engine=engine, seed=int(seed), dt=dt, u_max=u_max, u_end=float(stv[kr.S_U]),
        ev_u=evf[:ne, 0].copy(), ev_kind=evi[:ne, 0].astype(np.int8), ev_spring=evi[:ne, 1].copy(),
        ev_site=evi[:ne, 2].copy(), ev_F_before=evf[:ne, 1].copy(), ev_F_after=evf[:ne, 2].copy(),
        ev_slope=evf[:ne, 3].copy(), ev_F_reaction=evf[:ne, 4].copy(), ev_f_max=evf[:ne, 5].copy(), ev_n_attached=evi[:ne, 3].copy(),
        F0=float(F0), slope0=float(slope0), n0=int(n0), u_phase4=float(stv[kr.S_UP4]),
        snap_u=snap_u[: int(sti[kr.I_SNAP])], snap_label=snap_label[: int(sti[kr.I_SNAP])],
        snap=snap[: int(sti[kr.I_SNAP])], n_original=int(orig.sum()),
        drift=float(stv[kr.S_DRIFT]) if sti[kr.I_NCHK] else float("nan"),
        n_refactor=int(sti[kr.I_NREF]), setup_s=setup_s, wall_s=time.perf_counter() - t1, stop_reason=stop_reason,
    )


_BUF: dict = {}


def _drive(loop, p, op, u_max, progress, exists, att, site, occ, orig, broken, P0, Xs, gam, z, r, xbuf, wa, wb,
           cst, flg, stv, sti, snap_u, snap, N, off):
    """Call the compiled loop in chunks of u (progress) and grow its buffers when they fill."""
    cap = max(1 << 15, 16 * N + 64)
    evf = np.zeros((cap, 6))
    evi = np.zeros((cap, 4), np.int64)
    pool_n = N * (2 * off + 8) + N + 16
    pool_f = np.zeros((pool_n, 5))
    pool_i = np.zeros((pool_n, 3), np.int64)
    # The loop always pauses at the same 50 points (progress or not), so a trajectory never depends on
    # whether a progress bar was shown; stepped pauses on whole steps.
    du = cst[kr.C_V] * cst[kr.C_DT]
    if loop is kr.run_stepped:
        spc = max(1, math.ceil(u_max / N_CHUNKS / du))
        stops = [min((c * spc) * du, u_max) for c in range(1, math.ceil(u_max / (spc * du)) + 1)]
    else:
        stops = [u_max * c / N_CHUNKS for c in range(1, N_CHUNKS + 1)]
    stops[-1] = u_max
    ci = 0
    u_stop = stops[0]
    stop_reason = "u_max"
    while True:
        status = loop(u_stop, op.Sc, op.rb, op.tu, op.cidx, op.cval, op.cp, op.X, exists, att, site, occ, orig, broken,
                      P0, Xs, gam, z, r, xbuf, wa, wb, cst, flg, stv, sti, evf, evi, snap_u, snap, pool_f, pool_i)
        if status == kr.ST_FULL:
            if sti[kr.I_NEV] >= MAX_EVENTS:
                raise ModelStateError(
                    f"event budget: {sti[kr.I_NEV]:.3g} events recorded by u = {stv[kr.S_U]:.6g} nm of u_max = "
                    f"{u_max:g} nm (limit {MAX_EVENTS:.0e}; k_on0 = {p.k_on0:g} /s, V = {p.V:g} nm/s)"
                )
            evf = np.concatenate([evf, np.zeros_like(evf)])
            evi = np.concatenate([evi, np.zeros_like(evi)])
            continue
        if status == kr.ST_POOL:
            pool_f = np.concatenate([pool_f, np.zeros_like(pool_f)])
            pool_i = np.concatenate([pool_i, np.zeros_like(pool_i)])
            continue
        if status == kr.ST_SINGULAR:
            if sti[kr.I_WHY] == kr.WHY_ROLLER:
                raise ModelStateError(
                    f"state not solvable: grip={p.grip} with no spring attached (the body is free to move "
                    f"vertically once the last spring breaks at u = {stv[kr.S_U]:.6g} nm); use grip=clamped"
                )
            raise ModelStateError(
                f"state not solvable: the interface system became numerically singular at u = {stv[kr.S_U]:.6g} nm "
                f"(springs k = {p.k:g} pN/nm far stiffer than the body, E b = {p.E:g} pN/nm)"
            )
        if status == kr.ST_PEAKS:
            stop_reason = "peaks"
            break
        if progress is not None:
            progress(u_stop / u_max)
        if u_stop >= u_max:
            break
        ci += 1
        u_stop = stops[ci]
    _BUF["evf"], _BUF["evi"] = evf, evi
    return stop_reason


def _snapshot_grid(p: Params, record: Record, u_max: float):
    us = [(float(f) * p.L, "profile") for f in record.profiles_at]
    if record.kymograph:
        us += [(float(x), "kymograph") for x in np.linspace(0.0, u_max, int(record.kymograph))]
    us = [x for x in us if 0.0 <= x[0] <= u_max * (1 + 1e-12)]
    us.sort(key=lambda x: x[0])
    return np.array([x[0] for x in us], float), np.array([x[1] for x in us], dtype=object)


def simulate_batch(p: Params, seeds, operator: Operator | None = None, **kw) -> list[Trajectory]:
    """Trajectories ``seeds`` of point p, sharing one operator; trajectory i is the same in any batch."""
    op = operator if operator is not None else get_operator(p)
    return [simulate(p, seed=int(i), operator=op, **kw) for i in seeds]
