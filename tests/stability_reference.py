"""Helpers of the stability tests: invariant checks, replay of a trajectory's attached set, fresh solves.

Nothing here is a test; ``test_stability.py`` and ``test_properties.py`` import it.
"""

from __future__ import annotations

import math

import numpy as np
import oracles

from frontpile.engine import layout as L
from frontpile.engine.store.dense import system_matrix

EPS = np.finfo(float).eps


def replay(p, tr, upto):
    """Attached set and sites after event ``upto`` (index into the event log), rebuilt from the log.

    Starts from every existing spring on its own site and applies the logged breaks/attachments, so it
    checks the log itself as well (a break must hit an attached spring, an attachment a free site).
    """
    att, site, occupied = initial_sites(p)
    for e in range(upto + 1):
        apply_logged_event(tr, e, att, site, occupied)
    return att, site


def initial_sites(p):
    """Attached flags, sites and the site -> spring map of the initial state (every existing spring
    on its own site)."""
    N = p.n_springs
    att = np.ones(N, bool)
    att[p.missing_springs()] = False
    site = np.where(att, np.arange(N), L.DETACHED).astype(np.int64)
    occupied = {int(site[i]): i for i in np.flatnonzero(att)}
    return att, site, occupied


def apply_logged_event(tr, e, att, site, occupied):
    """Apply logged event e to the replayed state, checking it against that state (a break must hit
    an attached spring on the logged site, an attachment a detached spring and a free site)."""
    i, j = int(tr.ev_spring[e]), int(tr.ev_site[e])
    if tr.ev_kind[e] == L.EV_BREAK:
        assert att[i], f"event {e}: break of detached spring {i}"
        assert site[i] == j, f"event {e}: spring {i} broke from site {j}, was on {site[i]}"
        att[i] = False
        del occupied[j]
        site[i] = L.DETACHED
    else:
        assert not att[i], f"event {e}: attachment of attached spring {i}"
        assert j not in occupied, f"event {e}: spring {i} attached to site {j} held by {occupied.get(j)}"
        att[i] = True
        site[i] = j
        occupied[j] = i


def fresh_state(op, p, att, site):
    """Fresh dense solve of the condensed system for this attached set, assembled and solved by
    ``oracles.Interface`` (nothing of the engine's): (wa, wb, z) with w = wa + wb u."""
    st = oracles.Interface(op, p.k, p.d, att, site)
    return st.wa, st.wb, st.z


def fresh_F(op, p, att, site, u):
    """F(u) = k sum_A e_x from a fresh solve (``oracles.Interface``), and the largest attached force."""
    st = oracles.Interface(op, p.k, p.d, att, site)
    return st.F(u), float(st.forces(u).max()) if np.any(att) else 0.0


def reaction_floor(op, tr):
    """Round-off floor of the independent grip reaction at each event: eps |tu| |u|.

    The reaction is ``tu u - rb . u_b(u)``: a difference of two terms of size ~ |tu u| that cancel to
    the (much smaller) spring force when the strip is far stiffer than the springs (E d / k large) or
    nearly incompressible.  Its absolute error is therefore ~ eps |tu u| times a conditioning factor.
    """
    return EPS * abs(op.tu) * np.abs(tr.ev_u)


def operator_checks(p, op):
    """Sc symmetric; positive definite (clamped grip) or with exactly one zero mode (roller grip: the
    vertical translation is free).  Returns (metrics, violations)."""
    bad = []
    Sc = op.Sc
    m = {"Sc_asym": float(np.abs(Sc - Sc.T).max() / np.abs(Sc).max())}
    if m["Sc_asym"] > 1e-12:
        bad.append(f"Sc not symmetric: {m['Sc_asym']:.3g}")
    S = 0.5 * (Sc + Sc.T)
    if p.grip == "clamped":
        try:
            np.linalg.cholesky(S)
        except np.linalg.LinAlgError:
            bad.append("Sc not positive definite (Cholesky fails)")
        if op.n_b <= 1000:
            ev = np.linalg.eigvalsh(S)
            m["Sc_eig_ratio"] = float(ev[0] / ev[-1])
            if not ev[0] > 0:
                bad.append(f"Sc not positive definite: smallest eigenvalue {ev[0]:.3g} (largest {ev[-1]:.3g})")
    else:
        ev = np.linalg.eigvalsh(S)
        m["Sc_eig_ratio"] = float(ev[1] / ev[-1])
        if not (abs(ev[0]) <= 1e-9 * ev[-1] and ev[1] > 1e-9 * ev[-1]):
            bad.append(f"roller Sc: expected one zero mode, eigenvalues {ev[:3]} (largest {ev[-1]:.3g})")
    return m, bad


def invariants(p, tr, op=None, fb_rel=1e-9, floor_factor=0.0):
    """Check the trajectory invariants; returns (metrics, violations) — violations is a list of strings.

    force balance: |F - F_reaction| <= fb_rel max(|F|, f_b) + floor_factor * eps |tu u| (op needed for
    the floor)
    threshold breaking: after the last event at each u no attached spring is above f_b (1 + 1e-9)
    0 <= attached <= N, n changes by -1 (break) / +1 (attachment)
    """
    bad = []
    m = {"n_events": int(len(tr.ev_u))}
    arrays = ("ev_u", "ev_F_before", "ev_F_after", "ev_F_reaction", "ev_f_max", "ev_slope")
    for name in arrays:
        a = getattr(tr, name)
        if not np.all(np.isfinite(a)):
            bad.append(f"{name} has {int(np.sum(~np.isfinite(a)))} non-finite values")
    for name in ("F0", "slope0", "u_end"):
        if not math.isfinite(getattr(tr, name)):
            bad.append(f"{name} = {getattr(tr, name)}")
    if len(tr.ev_u):
        if np.any(np.diff(tr.ev_u) < 0):
            bad.append("event u not monotone")
        scale = np.maximum(np.abs(tr.ev_F_after), p.f_b)
        err = np.abs(tr.ev_F_after - tr.ev_F_reaction)
        m["force_balance"] = float(np.max(err / scale))
        tol = fb_rel * scale
        if op is not None and floor_factor:
            floor = reaction_floor(op, tr)
            tol = tol + floor_factor * floor
            m["fb_over_floor"] = float(np.max(err / np.maximum(floor, 1e-300)))
        if np.any(err > tol):
            e = int(np.argmax(err - tol))
            bad.append(f"force balance: event {e} |F - F_reaction| = {err[e]:.3g} > {tol[e]:.3g} "
                       f"(relative {err[e] / scale[e]:.3g})")
        n = tr.ev_n_attached
        m["n_min"], m["n_max"] = int(n.min()), int(n.max())
        if n.min() < 0 or n.max() > p.n_springs:
            bad.append(f"attached count outside 0..{p.n_springs}: [{n.min()}, {n.max()}]")
        dn = np.diff(np.r_[tr.n0, n])
        if not np.array_equal(dn, np.where(tr.ev_kind == L.EV_BREAK, -1, 1)):
            bad.append("attached count does not change by -1/+1 per break/attachment")
        if p.breaking == "threshold":
            last = np.r_[tr.ev_u[1:] != tr.ev_u[:-1], True]
            m["f_max_over_fb"] = float(np.max(tr.ev_f_max[last]) / p.f_b)
            if m["f_max_over_fb"] > 1 + 1e-9:
                e = int(np.flatnonzero(last)[np.argmax(tr.ev_f_max[last])])
                bad.append(f"attached spring above f_b after the avalanche at u = {tr.ev_u[e]:.6g}: "
                           f"{tr.ev_f_max[e]:.6g} > f_b = {p.f_b:g}")
    if not (0 <= tr.n0 <= p.n_springs):
        bad.append(f"n0 = {tr.n0}")
    return m, bad


# ----------------------------------------------------------------------------- replay checks
def replay_check(p, tr, op, samples=8, rel=1e-9, extra=()):
    """F_after of sampled events against a fresh dense solve of the replayed attached set.

    Independent of the low-rank updates: the attached set is rebuilt from the event log (which
    also checks that no two springs ever hold one site) and solved from scratch.  Returns the largest
    relative error |F - F_fresh| / max(|F_fresh|, f_b) and the largest relative excess of the fresh
    f_max over f_b at the last event of a u (threshold breaking).  ``extra``: more event indices to check.
    """
    m = len(tr.ev_u)
    if m == 0:
        return 0.0, 0.0
    idx = sorted(set(np.linspace(0, m - 1, min(samples, m)).astype(int).tolist()[: samples - 1]) | {m - 1}
                 | {int(e) for e in extra})
    att, site, occupied = initial_sites(p)
    err, over = 0.0, 0.0
    want = set(idx)
    for e in range(m):
        apply_logged_event(tr, e, att, site, occupied)
        if e in want:
            F, fm = fresh_F(op, p, att, site, tr.ev_u[e])
            err = max(err, abs(F - tr.ev_F_after[e]) / max(abs(F), p.f_b))
            last = e == m - 1 or tr.ev_u[e + 1] != tr.ev_u[e]
            if last and p.breaking == "threshold":
                over = max(over, fm / p.f_b - 1.0)
    return err, over


def strip_check(p, tr, strip, samples=3):
    """F_after of sampled events (and the last) against the full strip assembled and solved without
    the condensation (``oracles.Strip``) for the replayed attached set: the largest relative error
    |F - F_strip| / max(|F_strip|, f_b)."""
    m = len(tr.ev_u)
    if m == 0:
        return 0.0
    want = set(np.linspace(0, m - 1, min(samples, m)).astype(int).tolist()) | {m - 1}
    att, site, occupied = initial_sites(p)
    err = 0.0
    for e in range(max(want) + 1):
        apply_logged_event(tr, e, att, site, occupied)
        if e in want:
            F, _ = strip.F(att, site, tr.ev_u[e])
            err = max(err, abs(F - tr.ev_F_after[e]) / max(abs(F), p.f_b))
    return err


def culprit(message):
    """The parameter a refusal designates: ``parameter NAME: ...`` (or ``unknown parameter 'NAME'``) for
    a ParameterError; for a ModelStateError, the first ``NAME=value`` or ``NAME = value`` naming a
    model parameter.  None if the message designates none."""
    import re

    from frontpile.params import PARAMETERS

    m = re.match(r"(?:unknown )?parameter '?([A-Za-z_][A-Za-z_0-9]*)'?", message)
    if m:
        return m.group(1)
    for m in re.finditer(r"\b([A-Za-z_][A-Za-z_0-9]*) ?= ?\S", message):
        if m.group(1) in PARAMETERS:
            return m.group(1)
    return None


STRIP_MAX_DOF = 50000  # the full-strip reference runs on every grid case up to this size


# ----------------------------------------------------------------------------- the grid worker
def u_max_rule(p):
    """Past the first break (at u = f_b / k on the grip spring) and through a short strip's detachment."""
    return 1.5 * p.f_b / p.k + 0.5 * min(p.L, 200 * p.d)


FB_FLOOR = 1e3  # force balance: allowed |F - F_reaction| floor, in units of eps |tu u| (see reaction_floor)


def run_case(over, engines=("exact", "stepped"), u_max=None, steps=2000, samples=8, seed=1, fb_rel=1e-9, _ops={}):  # noqa: B006 (_ops: per-process operator cache)
    """One stress case; never raises.  Returns a dict: status passed | refused | failed | crash, and details.

    refused: make_params or simulate raised ParameterError, or the run raised ModelStateError; the
    message is one line and ``culprit`` the parameter it designates (:func:`culprit`), which the
    caller compares with the case's.  failed: an invariant was violated (``violations``), or a
    refusal is not one line or designates no parameter.  crash: anything else (``error`` holds the
    traceback).
    """
    import time
    import traceback

    from frontpile import ModelStateError, ParameterError, make_params
    from frontpile.operators.condensed import build_operator
    from frontpile.params import geometry_key
    from frontpile.simulate import simulate

    out = {"over": dict(over), "status": "passed", "violations": [], "loosened": False, "metrics": {}}
    t0 = time.perf_counter()
    try:
        try:
            p = make_params(over)
        except ParameterError as exc:
            return _refused(out, exc, "make_params")
        key = geometry_key(p)
        op = _ops.get(key)
        if op is None:
            t = time.perf_counter()
            op = build_operator(p)
            out["build_s"] = time.perf_counter() - t
            if op.n_b > 1500:
                _ops.clear()
            _ops[key] = op
        om, obad = operator_checks(p, op)
        out["metrics"]["operator"] = om
        out["violations"] += [f"operator: {v}" for v in obad]
        um = u_max_rule(p) if u_max is None else float(u_max)
        out["u_max"] = um
        strip = None
        for eng in engines:
            dt = None if eng == "exact" else um / (steps * p.V)
            t = time.perf_counter()
            try:
                tr = simulate(p, engine=eng, dt=dt, seed=seed, u_max=um, operator=op if eng != "naive" else None)
            except ModelStateError as exc:  # stopped mid-run
                return _refused(out, exc, f"{eng} run")
            except ParameterError as exc:  # refused before any work, e.g. the event budget
                return _refused(out, exc, f"{eng} set-up")
            out[f"{eng}_s"] = time.perf_counter() - t
            strict, bad = invariants(p, tr, op, fb_rel=fb_rel)
            loose, bad_loose = invariants(p, tr, op, fb_rel=fb_rel, floor_factor=FB_FLOOR)
            if bad and not bad_loose:
                out["loosened"] = True  # force balance holds only with the round-off floor of the reaction
            for v in bad_loose:
                out["violations"].append(f"{eng}: {v}")
            rerr, rover = replay_check(p, tr, op, samples=samples if op.n_b <= 1500 else min(samples, 2))
            out["metrics"][eng] = {**loose, "replay_F": rerr, "replay_fmax_excess": rover, "drift": tr.drift,
                                   "n_refactor": tr.n_refactor}
            tol = 1e-9 + FB_FLOOR * EPS * abs(op.tu) * um / p.f_b
            if rerr > tol:
                out["violations"].append(f"{eng}: F_after differs from a fresh solve by {rerr:.3g} (relative)")
            if rover > 1e-9:
                out["violations"].append(f"{eng}: fresh solve has an attached spring {rover:.3g} above f_b")
            if p.coupling == "node" and op.n_dof <= STRIP_MAX_DOF:
                if strip is None:
                    t = time.perf_counter()
                    strip = oracles.Strip(p)
                    out["strip_build_s"] = time.perf_counter() - t
                serr = strip_check(p, tr, strip)
                out["metrics"][eng]["strip_F"] = serr
                if serr > tol:
                    out["violations"].append(f"{eng}: F_after differs from the full strip by {serr:.3g} (relative)")
        if out["violations"]:
            out["status"] = "failed"
    except AssertionError as exc:
        out.update(status="failed", violations=out["violations"] + [f"event log: {exc}"])
    except Exception:  # noqa: BLE001 - the grid must report, not raise
        out.update(status="crash", error=traceback.format_exc())
    finally:
        out["wall_s"] = time.perf_counter() - t0
    return out


def _refused(out, exc, where):
    """Record a refusal; a message of more than one line, or one that designates no parameter, fails."""
    msg = str(exc)
    out.update(status="refused", message=msg, culprit=culprit(msg), where=where, kind=type(exc).__name__)
    if out["culprit"] is None or "\n" in msg.strip():
        out.update(status="failed", violations=[f"{where}: refusal does not name a culprit in one line: {msg}"])
    return out


def worker_main(conn):
    """Child process loop: receive (kwargs) jobs, send back run_case results; None stops."""
    while True:
        job = conn.recv()
        if job is None:
            return
        conn.send(run_case(**job))


class Worker:
    """One spawned child running :func:`run_case`, killed and restarted if a case overruns its timeout."""

    def __init__(self):
        import multiprocessing as mp

        self.ctx = mp.get_context("spawn")
        self.proc = None
        self._start()

    def _start(self):
        self.conn, child = self.ctx.Pipe()
        self.proc = self.ctx.Process(target=worker_main, args=(child,), daemon=True)
        self.proc.start()

    def run(self, timeout, **job):
        self.conn.send(job)
        if self.conn.poll(timeout):
            return self.conn.recv()
        self.proc.kill()  # the child we started, by its handle
        self.proc.join()
        self._start()
        return {"over": job.get("over"), "status": "hang", "violations": [f"no result within {timeout:g} s"],
                "metrics": {}, "loosened": False, "wall_s": float(timeout)}

    def close(self):
        try:
            self.conn.send(None)
            self.proc.join(10)
        finally:
            if self.proc.is_alive():
                self.proc.kill()
                self.proc.join()


# ----------------------------------------------------------------------------- a run from a given state
def run_from_state(p, op, att, site, u0, u_max, engine="exact", dt=None, seed=0, refactor_every=4000, stops=None,
                   P0=None, check_every=None):
    """Run the compiled loop of ``engine`` from an arbitrary attached set at grip displacement u0.

    Uses the engine's seam (:func:`frontpile.engine.prepare` and :func:`~frontpile.engine.drive`, which
    :func:`frontpile.simulate.simulate` calls with every spring on its own site at u = 0), so degenerate
    states are set up by the engine's own code.  Returns
    a namespace with the event arrays and the final att / site.  ``stops``: pause points in (u0, u_max];
    after each the running drift is recorded in ``trace`` as (u, drift so far, events so far,
    refactorisations so far).  ``seed`` is the raw generator seed (simulate uses ``trajectory_seed(p, i)``);
    ``P0`` the initial inverse (default: a fresh inv; for a banded operator, the band factor);
    ``check_every``: events between residual checks (default: the engines' own).
    """
    from types import SimpleNamespace

    from frontpile import simulate as sim
    from frontpile.engine import drive, prepare
    from frontpile.operators.cache import default_check_every

    if P0 is None and op.store == "dense":
        K = system_matrix(op.Sc, op.cidx, op.cval, np.asarray(att, bool), p.k)
        P0 = np.linalg.inv(K)
        P0 = 0.5 * (P0 + P0.T)
    if P0 is not None:
        P0 = np.ascontiguousarray(P0, dtype=float).copy()
    if engine != "exact" and dt is None:
        dt = sim.default_dt(p)
    # own pause points (simulate's, at fixed fractions of [0, u_max], assume a start at u = 0)
    pauses = (list(stops) if stops is not None else []) + [float(u_max)]
    st = prepare(p, op, engine=engine, u_max=u_max, dt=dt, prominence=0.1 * p.F0T, n_updates=48,
                 check_every=default_check_every(op.n_unknowns) if check_every is None else int(check_every),
                 refactor_every=refactor_every, att=att, site=site, u0=float(u0), base=P0, rng_seed=int(seed),
                 pauses=pauses)
    att, site, z, stv, sti = st.spr.att, st.spr.site, st.z, st.stv, st.sti
    F0, n0 = st.F0, st.n0
    positions = op.X + st.wa[:, 0] + st.wb[:, 0] * u0
    trace = []
    for u_stop in pauses:
        drive(st, until=u_stop)
        trace.append((float(u_stop), float(stv[L.S_DRIFT]), int(sti[L.I_NEV]), int(sti[L.I_NREF])))
    evf, evi = st.evf, st.evi
    ne = int(sti[L.I_NEV])
    return SimpleNamespace(
        ev_u=evf[:ne, 0].copy(), ev_kind=evi[:ne, 0].astype(np.int8), ev_spring=evi[:ne, 1].copy(),
        ev_site=evi[:ne, 2].copy(), ev_F_after=evf[:ne, 2].copy(), ev_F_reaction=evf[:ne, 4].copy(),
        ev_f_max=evf[:ne, 5].copy(), ev_n_attached=evi[:ne, 3].copy(), F0=float(F0), n0=int(n0),
        positions0=positions, trace=trace, z=z, att=att, site=site, u_end=float(stv[L.S_U]),
    )
