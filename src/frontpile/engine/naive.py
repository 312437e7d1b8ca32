"""The ``naive`` engine: the paper's fixed-step scheme with a full sparse FE solve at every solve.

This is the program a user would write first, and the tests' oracle for the linear algebra only
(condensation, Sherman-Morrison updates, folds, refinement): no condensation, no low-rank updates.
The bulk stiffness is assembled once; at every solve the spring stiffnesses are added to it, the grip
is imposed, and the free DOFs are solved with ``scipy.sparse.linalg.spsolve`` (two right-hand sides:
the offsets and the unit grip displacement, so F(u) between solves is known exactly).  The kinetics
are NOT independent: the decisions (the breaking law, the avalanche order, the attachment rates and
draws: ``frontpile.engine.kinetics``) and the event bookkeeping are the compiled ``stepped`` engine's
own functions fed with this solver's spring displacements, and random numbers are drawn from
``RandomState(seed)`` in the same order, so ``naive`` and ``stepped`` give the same trajectory up to
round-off, and agreeing with naive says nothing about the kinetics (tests/kinetics_reference.py
checks those against closed forms).
"""

from __future__ import annotations

import math
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..params import ModelStateError, Params
from . import layout as L
from .events import detach
from .kinetics import (
    at_threshold,
    attach_gate2,
    attach_rates,
    break_rate,
    energy_cutoff,
    has_break_rate,
    law_code,
    pending_avalanche,
    step_probability,
)
from .pack import constants, event_capacity, springs
from .records import peak_watch, record, snapshots
from .state_of_u import ext2, friction, most_loaded

# attach_rates reads coupling arrays only for dU != spring, which naive refuses
_NO_CIDX = -np.ones((1, 2, 1), np.int64)
_NO_CVAL = np.zeros((1, 2, 1))
_NO_P = np.zeros((1, 1))
_NO_G = np.zeros(1)


class FullSolver:
    """Spring-loaded strip, solved on the full mesh for a given attached set."""

    def __init__(self, p: Params):
        from ..fe import assemble_stiffness
        from ..operators.coupling import build_mesh, coupling_rows, prescribed_dofs

        mesh = build_mesh(p)
        self.p = p
        self.K = assemble_stiffness(mesh, p.E, p.nu, plane=p.plane, thickness=1.0).tocsr()
        self.n_dof = mesh.n_dof
        self.pres, self.g = prescribed_dofs(mesh, p.grip)
        is_p = np.zeros(self.n_dof, bool)
        is_p[self.pres] = True
        self.free = np.flatnonzero(~is_p)
        self.X, rows = coupling_rows(mesh, p)
        N = len(rows)
        # spring-point displacement w_i,c = Cc[i] . u  (global DOFs, prescribed included)
        rx, cx, vx, ry, cy, vy = [], [], [], [], [], []
        for i, (nodes, w) in enumerate(rows):
            rx += [i] * len(nodes)
            cx += list(2 * nodes)
            vx += list(w)
            ry += [i] * len(nodes)
            cy += list(2 * nodes + 1)
            vy += list(w)
        self.Cx = sp.csr_matrix((vx, (rx, cx)), shape=(N, self.n_dof))
        self.Cy = sp.csr_matrix((vy, (ry, cy)), shape=(N, self.n_dof))
        self.up = np.zeros(self.n_dof)
        self.up[self.pres] = self.g

    def solve(self, att, site):
        """Affine state: displacement of every spring point w = wa + wb u, and the reaction F(u)."""
        p = self.p
        if p.grip == "roller" and not att.any():
            raise ModelStateError(
                "state not solvable: grip=roller with no spring attached (the body is free to move vertically "
                "once the last spring breaks); use grip=clamped"
            )
        a = att.astype(float)
        Ka = sp.diags(p.k * a)
        Ksys = (self.K + self.Cx.T @ Ka @ self.Cx + self.Cy.T @ Ka @ self.Cy).tocsr()
        D = np.where(att, self.X - site * p.d, 0.0)
        rhs0 = -(self.Cx.T @ (p.k * a * D))
        f = self.free
        Kff = Ksys[f][:, f].tocsc()
        Kfp_up = Ksys[f] @ self.up
        B = np.column_stack([rhs0[f], -Kfp_up])
        try:
            X = spla.spsolve(Kff, B)
        except RuntimeError as exc:  # pragma: no cover - singular factor
            raise ModelStateError(f"state not solvable: {exc}") from None
        if not np.all(np.isfinite(X)):
            raise ModelStateError(
                f"state not solvable: grip={p.grip} with {int(att.sum())} springs attached (singular system)"
            )
        u0 = np.zeros(self.n_dof)
        u1 = self.up.copy()
        u0[f], u1[f] = X[:, 0], X[:, 1]
        wa = np.column_stack([self.Cx @ u0, self.Cy @ u0])
        wb = np.column_stack([self.Cx @ u1, self.Cy @ u1])
        # reaction on the grip: g . (Ksys u - rhs)_p, affine in u
        R0 = (Ksys @ u0 - rhs0)[self.pres] @ self.g
        R1 = (Ksys @ u1)[self.pres] @ self.g
        return wa, wb, R0, R1


class NaiveRun:
    """One naive trajectory: the stepped scheme's decisions on :class:`FullSolver`'s displacements."""

    def __init__(self, p: Params, dt, stream_seed, u_max, snap_u, prominence):
        self.p, self.dt, self.u_max = p, dt, u_max
        self.S = FullSolver(p)
        self.spr = springs(p, u_max)
        self.rng = np.random.RandomState(stream_seed)
        self.law = law_code(p.breaking)
        self.rho2 = (p.f_b / p.k) ** 2 * (1.0 - L.BREAK_TOL)
        self.snap_u = snap_u
        self.snap = np.zeros((len(self.snap_u), p.n_springs, L.N_SNAP))
        # the online peak count, the snapshots and the break bookkeeping share the compiled rules
        # (peak_watch, snapshots, detach) and their state slots
        self.cst, _, self.stv, self.sti = constants(p, self.spr, u_max=u_max, dt=dt, prominence=prominence)
        self.js = np.empty(L.RATES_START, np.int64)
        self.rs = np.empty(L.RATES_START)
        cap = event_capacity(p.n_springs)  # the event record, as the compiled engines keep it
        self.evf = np.zeros((cap, L.N_EVF))
        self.evi = np.zeros((cap, L.N_EVI), np.int64)
        self.wa, self.wb, self.R0, self.R1 = self.S.solve(self.spr.att, self.spr.site)

    def friction(self, u):
        p, spr = self.p, self.spr
        return friction(spr.att, spr.site, self.S.X, self.wa, self.wb, p.d, p.k, u)

    def apply_event(self, kind, i, j, u):
        """One event, then (threshold laws) the avalanche, as :func:`frontpile.engine.events.apply_event`."""
        p, spr, X = self.p, self.spr, self.S.X
        k, d = p.k, p.d
        sprt = (spr.exists, spr.att, spr.site, spr.occ, spr.orig, spr.broken)
        while True:
            Fb = self.friction(u)[0]
            if kind == L.EV_BREAK:
                j = int(detach(i, u, sprt, d, spr.off, self.stv, self.sti))
            else:
                spr.att[i] = True
                spr.site[i] = j
                spr.occ[j + spr.off] = i
            self.wa, self.wb, self.R0, self.R1 = self.S.solve(spr.att, spr.site)
            Fa, sa, na = self.friction(u)
            q, vmax = most_loaded(spr.att, spr.site, X, self.wa, self.wb, d, u)
            if self.sti[L.I_NEV] == len(self.evf):
                self.evf = np.concatenate([self.evf, np.zeros_like(self.evf)])
                self.evi = np.concatenate([self.evi, np.zeros_like(self.evi)])
            record(self.evf, self.evi, self.sti, u, kind, i, j, Fb, Fa, sa, self.R0 + self.R1 * u, na)
            self.evf[self.sti[L.I_NEV] - 1, L.EF_FMAX] = k * math.sqrt(vmax)  # largest attached force after
            peak_watch(self.stv, self.sti, self.cst, u, Fb, Fa)
            if not at_threshold(self.law):
                return
            if vmax < self.rho2:
                return
            kind, i = L.EV_BREAK, q

    def break_step(self, u):
        """Breaking at the new u: the law's rate (all draws first), or the threshold's avalanche."""
        p, spr, rng = self.p, self.spr, self.rng
        if has_break_rate(self.law, p.k_off0):
            plan = []
            for i in range(p.n_springs):
                if spr.att[i]:
                    f = p.k * math.sqrt(ext2(i, spr.att, spr.site, self.S.X, self.wa, self.wb, p.d, u))
                    if rng.random_sample() < step_probability(break_rate(self.law, p.k_off0, f, p.f_b), self.dt):
                        plan.append(i)
            for i in plan:
                self.apply_event(L.EV_BREAK, i, 0, u)
        if at_threshold(self.law):
            q = pending_avalanche(spr.att, spr.site, self.S.X, self.wa, self.wb, p.d, u, self.rho2)
            if q >= 0:
                self.apply_event(L.EV_BREAK, q, 0, u)

    def attach_step(self, u):
        """Re-attachment: every detached spring, in random order, at the rates of this state."""
        p, spr, rng, dt = self.p, self.spr, self.rng, self.dt
        perm = [i for i in range(p.n_springs) if spr.exists[i] and not spr.att[i]]
        for a in range(len(perm) - 1, 0, -1):
            b = int(rng.random_sample() * (a + 1))
            perm[a], perm[b] = perm[b], perm[a]
        gmax2 = attach_gate2(self.law, self.rho2)
        Ecut = energy_cutoff(p)
        plan = []
        for i in perm:
            n = -1
            while n < 0:  # more open sites within the cut-off than the buffers hold: grow
                n = attach_rates(i, u, 0, p.k, p.kBT, p.k_on0, Ecut, p.d, spr.off, self.S.X, self.wa, self.wb, spr.occ,
                                 _NO_CIDX, _NO_CVAL, L.STORE_DENSE, _NO_P, _NO_P, _NO_G, 0, self.js, self.rs,
                                 gmax2)
                if n < 0:
                    self.js, self.rs = np.empty(2 * len(self.js), np.int64), np.empty(2 * len(self.rs))
            js, rs = self.js, self.rs
            tot = float(rs[:n].sum()) if n else 0.0
            x1 = rng.random_sample()
            if n == 0 or x1 >= step_probability(tot, dt):
                continue
            x2 = rng.random_sample() * tot
            acc = 0.0
            jj = int(js[n - 1])
            for t in range(n):
                acc += rs[t]
                if x2 < acc:
                    jj = int(js[t])
                    break
            plan.append((i, jj))
        for i, jj in plan:
            if spr.occ[jj + spr.off] >= 0:
                continue
            self.apply_event(L.EV_ATTACH, i, jj, u)

    def run(self, stop_after_peaks, progress) -> str:
        """Step to u_max (or the requested number of peaks); returns the stop reason."""
        p, spr, u_max = self.p, self.spr, self.u_max
        du = p.V * self.dt
        u = 0.0
        last_report = time.perf_counter()
        while True:
            if stop_after_peaks and int(self.sti[L.I_PEAKS]) >= stop_after_peaks:
                self.u = u
                return "peaks"
            if u >= u_max * (1 - 1e-15):
                snapshots(u_max, self.snap_u, self.snap, self.sti, spr.att, spr.site, self.S.X, self.wa, self.wb, p.d,
                          p.k, True)
                self.u = u_max
                return "u_max"
            nstep = int(round(u / du)) + 1
            u = min(nstep * du, u_max)
            snapshots(u, self.snap_u, self.snap, self.sti, spr.att, spr.site, self.S.X, self.wa, self.wb, p.d, p.k,
                      False)
            self.break_step(u)
            if p.k_on0 > 0:
                self.attach_step(u)
            if progress is not None and time.perf_counter() - last_report > 0.5:
                progress(u / u_max)
                last_report = time.perf_counter()


def run_naive(p: Params, dt, stream_seed, u_max, snap_u, stop_after_peaks, progress, prominence):
    """A naive trajectory (see the module docstring): the finished :class:`NaiveRun` (its record
    ``evf``, ``evi`` with ``sti[I_NEV]`` rows, snapshots ``snap``, ``F0`` at u = 0, end ``u``,
    ``stop_reason``) and its set-up seconds."""
    t0 = time.perf_counter()
    run = NaiveRun(p, dt, stream_seed, u_max, snap_u, prominence)
    setup_s = time.perf_counter() - t0
    run.F0 = run.friction(0.0)  # (F, slope, n attached) at u = 0
    run.stop_reason = run.run(stop_after_peaks, progress)
    if progress is not None:
        progress(1.0)
    return run, setup_s
