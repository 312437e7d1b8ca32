"""The ``naive`` engine: the paper's fixed-step scheme with a full sparse FE solve at every solve.

This is the program a user would write first and the oracle of the tests: no condensation, no
low-rank updates.  The bulk stiffness is assembled once; at every solve the spring stiffnesses are
added to it, the grip is imposed, and the free DOFs are solved with ``scipy.sparse.linalg.spsolve``
(two right-hand sides: the offsets and the unit grip displacement, so F(u) between solves is known
exactly).  The decisions (avalanche order, attachment rates and draws) are the compiled ``stepped``
engine's own functions fed with this solver's spring displacements, and random numbers are drawn
from ``RandomState(seed)`` in the same order, so ``naive`` and ``stepped`` give the same trajectory
up to round-off.
"""

from __future__ import annotations

import math
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from . import kernel as kr
from .engine import layout as L
from .engine.pack import constants, springs
from .params import ModelStateError, Params
from .trajectory import Trajectory, energy_cutoff, snapshot_grid, trajectory_seed


# attach_rates reads coupling arrays only for dU != spring, which naive refuses
_NO_CIDX = -np.ones((1, 2, 1), np.int64)
_NO_CVAL = np.zeros((1, 2, 1))


class FullSolver:
    """Spring-loaded strip, solved on the full mesh for a given attached set."""

    def __init__(self, p: Params):
        from .fe import assemble_stiffness
        from .operator import build_mesh, coupling_rows, prescribed_dofs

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


def run_naive(p: Params, dt, seed, u_max, record, stop_after_peaks, progress, prominence):
    t0 = time.perf_counter()
    S = FullSolver(p)
    N = p.n_springs
    spr = springs(p, u_max)
    exists, att, site, occ, orig, broken, off = spr.exists, spr.att, spr.site, spr.occ, spr.orig, spr.broken, spr.off
    setup_s = time.perf_counter() - t0
    t1 = time.perf_counter()
    rng = np.random.RandomState(trajectory_seed(p, seed))
    k, d, kBT, kon, koff = p.k, p.d, p.kBT, p.k_on0, p.k_off0
    Ecut = energy_cutoff(p)
    du = p.V * dt
    rho2 = (p.f_b / k) ** 2 * (1.0 - L.BREAK_TOL)
    bell = p.breaking == "bell"
    snap_u, snap_label = snapshot_grid(p, record, u_max)
    snap = np.zeros((len(snap_u), N, L.N_SNAP))
    # the online peak count and the snapshots share the compiled rules (peak_watch, snapshots) and
    # their state slots
    pcst, _, pstv, sti = constants(p, spr, u_max=u_max, dt=dt, prominence=prominence)
    dummyP = np.zeros((1, 1))
    dummyX = np.zeros((1, 1))
    dummyg = np.zeros(1)
    js = np.empty(L.RATES_START, np.int64)
    rs = np.empty(L.RATES_START)
    ev = []  # (u, kind, i, j, Fb, Fa, slope, FR, n, f_max)
    st = {"u_p4": math.nan, "nbroken": 0, "peaks": 0}
    n_orig = int(orig.sum())

    def state():
        wa, wb, R0, R1 = S.solve(att, site)
        return wa, wb, R0, R1

    wa, wb, R0, R1 = state()
    F0, slope0, n0 = kr.friction(att, site, S.X, wa, wb, d, k, 0.0)

    def apply_event(kind, i, j, u):
        nonlocal wa, wb, R0, R1
        while True:
            Fb = kr.friction(att, site, S.X, wa, wb, d, k, u)[0]
            if kind == kr.EV_BREAK:
                j = int(site[i])
                occ[j + off] = -1
                att[i] = False
                site[i] = L.DETACHED
                if orig[i] and not broken[i]:
                    broken[i] = True
                    st["nbroken"] += 1
                    if st["nbroken"] == n_orig:
                        st["u_p4"] = u
            else:
                att[i] = True
                site[i] = j
                occ[j + off] = i
            wa, wb, R0, R1 = state()
            Fa, sa, na = kr.friction(att, site, S.X, wa, wb, d, k, u)
            q, vmax = kr.most_loaded(att, site, S.X, wa, wb, d, u)
            ev.append((u, kind, i, j, Fb, Fa, sa, R0 + R1 * u, na, k * math.sqrt(vmax)))
            pstv[kr.S_UP4] = st["u_p4"]
            kr.peak_watch(pstv, sti, pcst, u, Fb, Fa)
            st["peaks"] = int(sti[L.I_PEAKS])
            if bell:
                return
            if vmax < rho2:
                return
            kind, i = kr.EV_BREAK, q

    u = 0.0
    stop_reason = "u_max"
    last_report = time.perf_counter()
    while True:
        if stop_after_peaks and st["peaks"] >= stop_after_peaks:
            stop_reason = "peaks"
            break
        if u >= u_max * (1 - 1e-15):
            kr.snapshots(u_max, snap_u, snap, sti, att, site, S.X, wa, wb, d, k, True)
            u = u_max
            break
        nstep = int(round(u / du)) + 1
        u = min(nstep * du, u_max)
        kr.snapshots(u, snap_u, snap, sti, att, site, S.X, wa, wb, d, k, False)
        if bell:
            if koff > 0:
                plan = []
                for i in range(N):
                    if att[i]:
                        f = k * math.sqrt(kr.ext2(i, att, site, S.X, wa, wb, d, u))
                        if rng.random_sample() < 1.0 - math.exp(-koff * math.exp(f / p.f_b) * dt):
                            plan.append(i)
                for i in plan:
                    apply_event(kr.EV_BREAK, i, 0, u)
        else:
            q = kr.pending_avalanche(att, site, S.X, wa, wb, d, u, rho2)
            if q >= 0:
                apply_event(kr.EV_BREAK, q, 0, u)
        if kon > 0:
            perm = [i for i in range(N) if exists[i] and not att[i]]
            for a in range(len(perm) - 1, 0, -1):
                b = int(rng.random_sample() * (a + 1))
                perm[a], perm[b] = perm[b], perm[a]
            plan = []
            for i in perm:
                gmax2 = math.inf if bell else rho2
                n = kr.attach_rates(i, u, 0, k, kBT, kon, Ecut, d, off, S.X, wa, wb, occ, _NO_CIDX, _NO_CVAL,
                                    dummyP, dummyX, dummyg, 0, js, rs, gmax2)
                while n < 0:  # more open sites within the cut-off than the buffers hold
                    js, rs = np.empty(2 * len(js), np.int64), np.empty(2 * len(rs))
                    n = kr.attach_rates(i, u, 0, k, kBT, kon, Ecut, d, off, S.X, wa, wb, occ, _NO_CIDX, _NO_CVAL,
                                        dummyP, dummyX, dummyg, 0, js, rs, gmax2)
                tot = float(rs[:n].sum()) if n else 0.0
                x1 = rng.random_sample()
                if n == 0 or x1 >= 1.0 - math.exp(-tot * dt):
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
                if occ[jj + off] >= 0:
                    continue
                apply_event(kr.EV_ATTACH, i, jj, u)
        if progress is not None and time.perf_counter() - last_report > 0.5:
            progress(u / u_max)
            last_report = time.perf_counter()
    if progress is not None:
        progress(1.0)
    ev = np.array(ev, dtype=float).reshape(-1, 10)
    evf = np.column_stack([ev[:, 0], ev[:, 4], ev[:, 5], ev[:, 6], ev[:, 7], ev[:, 9]])  # EF_* columns
    evi = ev[:, [1, 2, 3, 8]].astype(np.int64)  # EI_* columns
    return Trajectory.from_record(
        evf, evi, len(ev), snap_u, snap_label, snap, int(sti[L.I_SNAP]),
        params=p, engine="naive", seed=int(seed), dt=dt, u_max=u_max, u_end=float(u),
        F0=float(F0), slope0=float(slope0), n0=int(n0), u_phase4=float(st["u_p4"]), n_original=n_orig, drift=0.0,
        n_refactor=0, setup_s=setup_s, wall_s=time.perf_counter() - t1, stop_reason=stop_reason,
    )
