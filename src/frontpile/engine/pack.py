"""The one set-up of the engines' state arrays (slots named in :mod:`frontpile.engine.layout`).

:func:`springs` builds the spring bookkeeping every engine shares (``exact``, ``stepped`` and the
pure-Python ``naive``), :func:`constants` the constant and running-state arrays, and :func:`pack`
adds the store of K_A^-1 (dense inverse or band factor, :mod:`frontpile.engine.store`) and the buffers
of the compiled loops.  Runs are set up
through :func:`frontpile.engine.prepare` (the engine's seam), which calls these.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..params import Params
from . import layout as L
from . import store
from .kinetics import energy_cutoff, law_code


@dataclasses.dataclass
class Springs:
    """Which springs exist, which are attached and where, the occupied sites, the original set.

    ``occ[j + off]`` is the spring on site j (``FREE`` if none); ``off`` is the site offset that keeps
    the lattice index non-negative within the attachment cut-off.
    """

    exists: np.ndarray
    att: np.ndarray
    site: np.ndarray
    occ: np.ndarray
    orig: np.ndarray
    broken: np.ndarray
    off: int


def site_offset(p: Params) -> int:
    """Sites kept before site 0: the attachment cut-off radius sqrt(2 E_cut / k) in sites, plus a margin."""
    R = math.sqrt(2 * energy_cutoff(p) / p.k)
    return int(math.ceil(R / p.d)) + L.SITE_MARGIN


def springs(p: Params, u_max: float, att=None, site=None) -> Springs:
    """Spring bookkeeping: by default every existing spring attached to its own site."""
    N = p.n_springs
    exists = np.ones(N, bool)
    exists[p.missing_springs()] = False
    if att is None:
        att = exists.copy()
        site = np.where(exists, np.arange(N), L.DETACHED).astype(np.int64)
    else:
        att = np.asarray(att, bool).copy()
        site = np.where(att, np.asarray(site, np.int64), L.DETACHED).astype(np.int64)
    off = site_offset(p)
    n_sites = N + int(math.ceil(u_max / p.d)) + 2 * off + L.SITE_TAIL
    occ = np.full(n_sites, L.FREE, np.int64)
    occ[site[att] + off] = np.flatnonzero(att)
    orig = exists.copy()
    broken = exists & ~att
    return Springs(exists, att, site, occ, orig, broken, off)


def constants(p: Params, spr: Springs, *, u_max: float, dt, prominence: float, stop_after_peaks: int = 0,
              refactor_every: int = 0, check_every: int = 1, scn: float = 0.0, u0: float = 0.0):
    """The constant arrays ``cst``, ``flg`` and the running state ``stv``, ``sti`` of a run."""
    cst = np.zeros(L.N_CST)
    cst[L.C_K], cst[L.C_FB], cst[L.C_KBT] = p.k, p.f_b, p.kBT
    cst[L.C_KON], cst[L.C_KOFF], cst[L.C_V], cst[L.C_D] = p.k_on0, p.k_off0, p.V, p.d
    cst[L.C_ECUT], cst[L.C_PROM], cst[L.C_TOL] = energy_cutoff(p), prominence, L.BREAK_TOL
    cst[L.C_DT] = dt if dt is not None else 0.0
    cst[L.C_UMAX] = u_max
    cst[L.C_SCN] = scn
    flg = np.zeros(L.N_FLG, np.int64)
    flg[L.F_ROLLER] = 1 if p.grip == "roller" else 0
    flg[L.F_LAW] = law_code(p.breaking)
    flg[L.F_DUMODE] = L.DU_MODES[p.dU]
    flg[L.F_MAXPEAKS] = int(stop_after_peaks or 0)
    flg[L.F_REFACT] = int(refactor_every)
    flg[L.F_OFF] = spr.off
    flg[L.F_CHECK] = int(check_every)
    stv = np.array(L.STV_INIT, float)
    stv[L.S_U] = float(u0)
    sti = np.zeros(L.N_STI, np.int64)
    sti[L.I_NORIG] = int(spr.orig.sum())
    sti[L.I_NATT] = int(spr.att.sum())
    sti[L.I_NBROKEN] = int(spr.broken.sum())
    return cst, flg, stv, sti


def event_capacity(N: int) -> int:
    """First size of the event record for N springs."""
    return max(L.EV_CAP_MIN, L.EV_CAP_PER_SPRING * N + L.EV_CAP_EXTRA)


def pool_capacity(N: int, off: int) -> int:
    """First size of the candidate pool: every detached spring over its cut-off window, every break."""
    return N * (2 * off + L.POOL_PER_SPRING) + N + L.POOL_EXTRA


@dataclasses.dataclass
class EngineState:
    """Every array the compiled loops read and write; :meth:`args` groups them as the loops take them.

    Groups (tuples, in this order inside each):
    ``opr`` = (system, rb, tu, cidx, cval, cp, X): the operator (its ``system``: the condensed Sc, or
    the strip's band), never written;
    ``spr`` = (exists, att, site, occ, orig, broken): spring bookkeeping;
    ``inv`` = (base, Xs, gam, z, r, xbuf): the store (its base: the dense inverse or the band factor;
    its terms Xs, gam) and the solution u_b = z0 + z1 u;
    ``aff`` = (wa, wb): spring-point displacements w = wa + wb u;
    ``rec`` = (evf, evi, snap_u, snap): event record and snapshots;
    ``pool`` = (pool_f, pool_i): the exact engine's candidates.
    """

    opr: tuple
    spr: Springs
    base: np.ndarray
    Xs: np.ndarray
    gam: np.ndarray
    z: np.ndarray
    r: np.ndarray
    xbuf: np.ndarray
    wa: np.ndarray
    wb: np.ndarray
    cst: np.ndarray
    flg: np.ndarray
    stv: np.ndarray
    sti: np.ndarray
    evf: np.ndarray
    evi: np.ndarray
    snap_u: np.ndarray
    snap: np.ndarray
    pool_f: np.ndarray
    pool_i: np.ndarray
    # the run around the arrays (set by frontpile.engine.prepare, read by frontpile.engine.drive)
    params: Params | None = None
    engine: str = "exact"
    u_max: float = math.nan
    pauses: tuple = ()  # the u values at which the compiled loop returns to Python
    rng_seed: int | None = None  # seeds the compiled generator on the first drive
    chunks: int = 0  # calls of the compiled loop so far
    base_done: float = math.nan  # time.perf_counter() once the first base was ready (the set-up's end)
    F0: float = math.nan  # friction, its slope dF/du and the attached springs at the start
    slope0: float = math.nan
    n0: int = 0

    @property
    def store(self) -> str:
        """The store of K_A^-1 this state runs on ("dense" or "banded")."""
        return store.NAMES[int(self.flg[L.F_STORE])]

    def args(self) -> tuple:
        """(opr, spr, inv, aff, cst, flg, stv, sti, rec, pool) for the loops."""
        s = self.spr
        return (self.opr, (s.exists, s.att, s.site, s.occ, s.orig, s.broken),
                (self.base, self.Xs, self.gam, self.z, self.r, self.xbuf), (self.wa, self.wb),
                self.cst, self.flg, self.stv, self.sti, (self.evf, self.evi, self.snap_u, self.snap),
                (self.pool_f, self.pool_i))

    def grow_events(self) -> None:
        self.evf = np.concatenate([self.evf, np.zeros_like(self.evf)])
        self.evi = np.concatenate([self.evi, np.zeros_like(self.evi)])

    def grow_pool(self) -> None:
        self.pool_f = np.concatenate([self.pool_f, np.zeros_like(self.pool_f)])
        self.pool_i = np.concatenate([self.pool_i, np.zeros_like(self.pool_i)])


def pack(p: Params, op, base: np.ndarray, spr: Springs, *, u_max: float, dt, prominence: float, n_updates: int,
         check_every: int, refactor_every: int, stop_after_peaks: int = 0, snap_u=None, u0: float = 0.0
         ) -> EngineState:
    """The state of a compiled run of p on operator op from the attached set ``spr`` at u0, on the
    store ``op.store`` whose first base is ``base`` (used in place).

    ``base`` is the inverse of K_A for ``spr.att`` (dense store), or the band Cholesky factor of K_A
    (banded store, see :mod:`frontpile.operators.band`); ``snap_u`` the snapshot grid.
    """
    N = p.n_springs
    n = op.n_unknowns
    Xs = np.zeros((n_updates, n))
    gam = np.zeros(n_updates)
    r = op.rhs(spr.att, spr.site, p.k, p.d)
    mod = store.module(op.store)
    z = mod.initial_solution(base, r)
    scn = mod.norm_bound(op.system, p.k)  # |K_A|_inf bound
    xbuf = np.zeros((2, n))
    wa = np.zeros((N, 2))
    wb = np.zeros((N, 2))
    cst, flg, stv, sti = constants(p, spr, u_max=u_max, dt=dt, prominence=prominence,
                                   stop_after_peaks=stop_after_peaks, refactor_every=refactor_every,
                                   check_every=check_every, scn=scn, u0=u0)
    flg[L.F_STORE] = store.CODES[op.store]
    snap_u = np.zeros(0) if snap_u is None else snap_u
    snap = np.zeros((len(snap_u), N, L.N_SNAP))
    cap = event_capacity(N)
    pool_n = pool_capacity(N, spr.off)
    return EngineState(
        opr=(op.system, op.rb, op.tu, op.cidx, op.cval, op.cp, op.X), spr=spr, base=base, Xs=Xs, gam=gam, z=z, r=r,
        xbuf=xbuf, wa=wa, wb=wb, cst=cst, flg=flg, stv=stv, sti=sti,
        evf=np.zeros((cap, L.N_EVF)), evi=np.zeros((cap, L.N_EVI), np.int64), snap_u=snap_u, snap=snap,
        pool_f=np.zeros((pool_n, L.N_PF)), pool_i=np.zeros((pool_n, L.N_PI), np.int64),
    )
