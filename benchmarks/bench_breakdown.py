"""Where the time of an event goes: the exact (and stepped) engine's cost per event, split by step.

Method (timers that do not touch the loop): a trajectory is run as ``simulate`` runs it, timing the
whole (CPU time of this process) and reading the engine's counters (events, windows of the exact
loop, folds, residual checks).  Its final state is then kept, and each step of the loop is timed alone
on that state, many times over, by compiled repeat loops (min of three): the fold at a full store,
the column assembly (both columns of a spring, at the store's mean fill), the next-break search and
horizon, the attachment pool, the break pool (Bell), the thinning draw, the residual check, the
bookkeeping of an event (spring displacements, friction, reaction, most loaded spring) and one
return to Python (a chunk of :func:`frontpile.engine.drive`).  Each is multiplied by how often a trajectory runs it per
event; what the trajectory took beyond their sum is "rest" (the loop's own work, the rest of an
update, records, snapshots, cache effects).  The fold's rate is set against this core's dsyrk
(scipy.linalg.blas, Fortran-ordered, one thread) on the same sizes.

``python benchmarks/bench_breakdown.py [--quick]`` writes the table into
``benchmarks/bench_results.md`` (block ``bench:breakdown``; appended if missing), replacing the one
there: the section holds the current engine's table only.  The table of an engine that a design
note compares (``--md-file benchmarks/design_measurements.md --tag notes:<name> --label ...``) goes
to that file instead, which docs/generate.py copies into docs/design-notes.md.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

import numpy as np
from numba import njit

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import RESULTS_MD, log, machine, write_block  # noqa: E402

#: (N springs, H/d, law, engine); N = 2001 stepped is left out (the stepped loop's rates, not the
#: inverse store, and about a minute a point on a shared core)
GRID_N = (151, 501, 1001, 2001)
QUICK_N = (151, 1001)


@njit(cache=False)
def _rep_cols(reps, P0, Xs, gam, m, cidx, cval, out, out2, att):
    N = cidx.shape[0]
    q = 0
    for r in range(reps):
        i = (r * 7919) % N
        _apply_P2(P0, Xs, gam, m, cidx[i, 0], cval[i, 0], cidx[i, 1], cval[i, 1], out, out2)
        q += 1
    return q


@njit(cache=False)
def _rep_fold(reps, P0, Xs, gam, sti, m):
    for _ in range(reps):
        sti[7] = m
        _fold(P0, Xs, gam, sti)


def _make_repeaters():
    """Compiled repeat loops around each step (a call from Python costs ~1 us of argument unboxing,
    as much as some steps: the loops call the step reps times inside compiled code)."""
    global _REP
    import importlib

    from frontpile.engine import exact as E

    def first(*names):  # the module under its current name, or an older engine's
        for name in names:
            try:
                return importlib.import_module(f"frontpile.engine.{name}")
            except ImportError:
                continue
        raise ImportError(f"none of frontpile.engine.{{{', '.join(names)}}}")

    G = first("state_of_u", "geometry")
    T = first("store.terms", "terms", "inverse")
    I = first("store.dense", "inverse")
    nb_, hz_, ap_, bp_, th_ = E.next_break, E.horizon, E.attachment_pool, E.break_pool, E.thinning
    af_, fr_, re_, ml_ = G.affine, G.friction, G.reaction, G.most_loaded
    ak_, be_ = I.apply_K, T.backward_error

    @njit
    def rep_nb(reps, law, u, rho, att, exists, site, X, wa, wb, d, u_stop, kon, sig0):
        s = 0.0
        for _ in range(reps):
            u_brk, i_brk, vmax, emax = nb_(law, u, rho, att, exists, site, X, wa, wb, d)
            s += hz_(law, u, u_brk, u_stop, d, kon, sig0, vmax, rho, emax)
        return s

    @njit
    def rep_ap(reps, u, u_h, opr, spr, inv, aff, cst, flg, sti, pf, pi):
        s = 0
        for _ in range(reps):
            s += ap_(u, u_h, opr, spr, inv, aff, cst, flg, sti, pf, pi)[0]
        return s

    @njit
    def rep_bp(reps, u, u_h, law, X, spr, aff, cst, pf, pi):
        s = 0
        for _ in range(reps):
            s += bp_(u, u_h, 0, 0.0, law, X, spr, aff, cst, pf, pi)[0]
        return s

    @njit
    def rep_th(reps, u, u_h, np_, tot, law, rho2, X, spr, aff, cst, flg, pf, pi):
        s = 0
        for _ in range(reps):
            s += th_(u, u_h, np_, tot, law, rho2, X, spr, aff, cst, flg, pf, pi)[0]
        return s

    @njit
    def rep_chk(reps, Sc, cidx, cval, att, k, z, r, scn):
        s = 0.0
        for _ in range(reps):
            s += be_(r - ak_(Sc, cidx, cval, att, k, z), z, r, scn)
        return s

    @njit
    def rep_bk(reps, z, rb, tu, cidx, cval, cp, X, att, site, wa, wb, d, k, u):
        s = 0.0
        for _ in range(reps):
            af_(z, cidx, cval, cp, wa, wb)
            s += fr_(att, site, X, wa, wb, d, k, u)[0]
            s += fr_(att, site, X, wa, wb, d, k, u)[0]
            s += re_(rb, tu, z, att, site, X, wa, wb, cp, d, k, u)
            s += ml_(att, site, X, wa, wb, d, u)[1]
        return s

    _REP = {"nb": rep_nb, "ap": rep_ap, "bp": rep_bp, "th": rep_th, "chk": rep_chk, "bk": rep_bk}


def _import_engine():
    global _apply_P2, _fold
    from frontpile.engine.store import dense as inverse

    _fold = inverse.fold
    if hasattr(inverse, "sub_terms"):  # an apply_P2 that takes the scratch of its coefficients
        ap2 = inverse.apply_P2

        @njit
        def with_scratch(P0, Xs, gam, m, ci, cv, di, dv, out, out2):
            ap2(P0, Xs, gam, m, ci, cv, di, dv, out, out2, np.empty((2, m)))  # as change_spring calls it

        _apply_P2 = with_scratch
    elif hasattr(inverse, "apply_P2"):
        _apply_P2 = inverse.apply_P2
    else:  # the code before the fused pass: two columns by two calls
        ap = inverse.apply_P

        @njit
        def two(P0, Xs, gam, m, ci, cv, di, dv, out, out2):
            ap(P0, Xs, gam, m, ci, cv, out)
            ap(P0, Xs, gam, m, di, dv, out2)

        _apply_P2 = two
    _make_repeaters()


def events_per_net_change(springs, batch: int) -> float:
    """Events per net change of the attached set, in windows that close when ``batch`` springs have
    changed net (a spring that breaks and re-attaches within a window leaves K_A as it was: no net
    change).  The gain a store of net changes could make over today's store of events (the idea
    "net changes, not events" of docs/design-notes.md), at the same fold size (``batch`` = stored terms / 2); nan if no window
    closed."""
    changed: set = set()
    events = windows = total = 0
    for s in springs:
        events += 1
        changed ^= {int(s)}
        if len(changed) >= batch:
            windows += 1
            total += events
            events = 0
            changed = set()
    return total / (windows * batch) if windows else float("nan")


def _best(fn, *a, reps=3):
    """Min over ``reps`` of the CPU time of fn(*a)."""
    best = math.inf
    for _ in range(reps):
        t0 = time.process_time()
        fn(*a)
        best = min(best, time.process_time() - t0)
    return best


def _per_call(fn, args, target_s=0.05):
    """CPU seconds per call of fn(*args), repeated enough to take ~target_s."""
    fn(*args)
    n = 1
    while True:
        t = _best(lambda: [fn(*args) for _ in range(n)], reps=1)
        if t > target_s / 3 or n > 1 << 20:
            break
        n *= 4
    return _best(lambda: [fn(*args) for _ in range(n)]) / n


def trajectory_state(p, engine, u_max):
    """Run one trajectory the way simulate does (the engine's seam), keep its state: (state, CPU s,
    chunks called)."""
    from threadpoolctl import threadpool_limits

    from frontpile import simulate as S
    from frontpile.engine import drive, prepare
    from frontpile.operators.cache import get_operator

    op = get_operator(p)
    dt = None if engine == "exact" else S.default_dt(p)
    snap_u, _ = S.snapshot_grid(p, S.Record(), u_max)
    st = prepare(p, op, engine=engine, u_max=u_max, dt=dt, prominence=0.1 * p.F0T, refactor_every=20000,
                 snap_u=snap_u, rng_seed=S.trajectory_seed(p, 0))
    with threadpool_limits(1):
        t0 = time.process_time()
        drive(st)
        cpu = time.process_time() - t0
    return op, st, cpu, st.chunks


def measure(N: int, H_d: float, law: str, engine: str, span_d: float | None) -> dict:
    """One point of the breakdown: per-event microseconds of each step and the counts."""
    from threadpoolctl import threadpool_limits

    from frontpile import make_params
    from frontpile.engine import exact as E
    from frontpile.engine import layout as L

    kw = {"L": 10.0 * (N - 1), "H": 10.0 * H_d, "k_on0": 3}
    if law == "bell":
        kw.update(breaking="bell", k_off0=1.0)
    p = make_params(kw)
    u_max = 1.4 * p.L if span_d is None else min(1.4 * p.L, span_d * p.d)
    trajectory_state(p, engine, min(u_max, 3 * p.d))  # compile
    op, st, cpu, chunks = trajectory_state(p, engine, u_max)
    if N <= 501:  # cheap: the better of two runs (the machine is shared)
        op, st, cpu2, chunks = trajectory_state(p, engine, u_max)
        cpu = min(cpu, cpu2)
    sti = st.sti
    nev = max(int(sti[L.I_NEV]), 1)
    nwin = int(sti[L.I_NWIN]) if hasattr(L, "I_NWIN") else 0
    nfold = int(sti[L.I_NFOLD]) if hasattr(L, "I_NFOLD") else 0
    nres = int(sti[L.I_NRES]) if hasattr(L, "I_NRES") else 0
    n = op.n_b
    mu = st.Xs.shape[0]
    opr, spr, inv, aff, cst, flg, stv, sti_, rec, pool = st.args()
    exists, att, site, occ, orig, broken = spr
    P0, Xs, gam, z, r, xbuf = inv
    wa, wb = aff
    u = float(stv[L.S_U])
    k, d = p.k, p.d
    lawc = int(flg[L.F_LAW])
    rho = cst[L.C_FB] / k
    rng = np.random.default_rng(0)
    net = events_per_net_change(st.evi[:nev, L.EI_SPRING], mu // 2)
    out = {"N": N, "n": n, "H_d": H_d, "law": law, "engine": engine, "u_max_d": u_max / d, "events": nev,
           "events_per_net": net,
           "windows": nwin, "folds": nfold, "checks": nres, "rebuilds": int(sti[L.I_NREF]),
           "cpu_s": cpu, "chunks": chunks, "m_store": mu,
           "us_event": cpu / nev * 1e6}
    with threadpool_limits(1):
        Pc = P0.copy()
        Xc = rng.standard_normal((mu, n)) * 1e-3
        gc = rng.standard_normal(mu)
        sc = np.zeros(32, np.int64)
        t_fold = _per_call(_rep_fold, (1, Pc, Xc, gc, sc, mu), 0.1)
        o1, o2 = np.zeros(n), np.zeros(n)
        t_cols = _per_call(_rep_cols, (200, P0, Xc, gc, mu // 2, opr[3], opr[4], o1, o2, att), 0.05) / 200
        R = _REP
        X = opr[6]
        kon, sig0 = cst[L.C_KON], math.sqrt(cst[L.C_KBT] / k)
        K = 100
        t_nb = _per_call(R["nb"], (K, lawc, u, rho, att, exists, site, X, wa, wb, d, u + 10 * d, kon, sig0)) / K
        u_brk, i_brk, vmax, emax = E.next_break(lawc, u, rho, att, exists, site, X, wa, wb, d)
        u_h = E.horizon(lawc, u, u_brk, u + 10 * d, d, kon, sig0, vmax, rho, emax)
        pf, pi = pool
        t_ap = _per_call(R["ap"], (K, u, u_h, opr, spr, inv, aff, cst, flg, sti_, pf, pi)) / K
        np_, tot = E.attachment_pool(u, u_h, opr, spr, inv, aff, cst, flg, sti_, pf, pi)
        t_bp = 0.0
        if law == "bell":
            t_bp = _per_call(R["bp"], (K, u, u_h, lawc, X, spr, aff, cst, pf, pi)) / K
            np_, tot = E.break_pool(u, u_h, max(np_, 0), tot, lawc, X, spr, aff, cst, pf, pi)
        rho2 = rho * rho * (1.0 - cst[L.C_TOL])
        t_th = _per_call(R["th"], (K, u, u_h, np_, tot, lawc, rho2, X, spr, aff, cst, flg, pf, pi)) / K
        t_chk = _per_call(R["chk"], (4, opr[0], opr[3], opr[4], att, k, z, r, cst[L.C_SCN])) / 4
        t_bk = _per_call(R["bk"], (K, z, opr[1], opr[2], opr[3], opr[4], opr[5], X, att, site, wa, wb, d, k, u)) / K
        loop = E.run_exact if engine == "exact" else __import__("frontpile.engine.stepped", fromlist=["x"]).run_stepped
        t_chunk = _per_call(lambda: loop(u, *st.args()), (), 0.02)
    flop = float(n) * n * mu  # the fold's two dsyrk: n^2 per term (both halves of the triangle counted)
    wpe = nwin / nev
    parts = {"fold": t_fold * nfold / nev, "columns": t_cols * 1.0,
             "next break + horizon": t_nb * wpe, "attachment pool": t_ap * wpe, "break pool": t_bp * wpe,
             "thinning": t_th * wpe, "residual checks": t_chk * nres / nev, "bookkeeping": t_bk,
             "chunks (Python)": t_chunk * chunks / nev}
    if engine == "stepped":  # the stepped loop has no windows: its rate sweep is in "rest"
        for key in ("next break + horizon", "attachment pool", "break pool", "thinning"):
            parts[key] = float("nan")
    for key, v in parts.items():
        out[key] = v * 1e6
    out["rest"] = out["us_event"] - np.nansum([out[key] for key in parts])
    out["fold_gflops"] = flop / t_fold / 1e9
    out["fold_per_call_ms"] = t_fold * 1e3
    return out


def blas_rates(sizes) -> list[dict]:
    """This core's dsyrk and dgemm (scipy.linalg.blas, Fortran order, one thread) in GFlop/s,
    counting n^2 k for dsyrk (the triangle's work twice, as for the fold) and 2 n^2 k for dgemm."""
    from scipy.linalg import blas
    from threadpoolctl import threadpool_limits

    rows = []
    with threadpool_limits(1):
        for n, kk in sizes:
            rng = np.random.default_rng(n)
            C = np.asfortranarray(rng.standard_normal((n, n)))
            A = np.asfortranarray(rng.standard_normal((n, kk)))
            ts = _per_call(lambda: blas.dsyrk(-1.0, A, beta=1.0, c=C, overwrite_c=1, lower=1), (), 0.1)
            tg = _per_call(lambda: blas.dgemm(-1.0, A, A, beta=1.0, c=C, overwrite_c=1, trans_b=1), (), 0.1)
            rows.append({"n": n, "k": kk, "dsyrk": n * n * kk / ts / 1e9, "dgemm": 2.0 * n * n * kk / tg / 1e9})
    return rows


PARTS = ("fold", "columns", "next break + horizon", "attachment pool", "break pool", "thinning", "residual checks",
         "bookkeeping", "chunks (Python)", "rest")


def markdown(rows, rates, m, elapsed, label) -> str:
    def f(v):
        return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.1f}"

    lines = [f"**{label}** Measured {m['date']} on {m['cpu']} ({m['cores']} cores, shared: load average "
             f"{m['load_avg_at_start']:.2f} at start), commit {m['git_commit']}, numba {m['numba']}; CPU time of "
             f"one core; this run took {elapsed:.0f} s. Trajectory: seed 0, k_on0 = 3 /s, from u = 0 to the "
             "span given (1.4 L for N = 151). Parts: us per event (step timed alone on the trajectory's "
             "final state x how often the trajectory ran it per event); rest = total - the parts (it holds the "
             "rebuilds of the inverse, O(n^3), that the error bound asked for, and the cache misses of the "
             "running loop).  N = 2001 has no stepped rows (a minute a point on a shared core).", "",
             "| N | n | H/d | law | engine | span (d) | events | events / net change | windows / event | "
             "rebuilds (in rest) | total us / event | "
             + " | ".join(PARTS) + " | fold GFlop/s (dsyrk rate) |",
             "|---" * (13 + len(PARTS)) + "|"]
    rate = {rr["n"]: rr["dsyrk"] for rr in rates}
    for r in rows:
        ref = rate.get(r["n"])
        lines.append(f"| {r['N']} | {r['n']} | {r['H_d']:g} | {r['law']} | {r['engine']} | {r['u_max_d']:.0f} | "
                     f"{r['events']} | {r['events_per_net']:.2f} | {r['windows'] / r['events']:.2f} | {r['rebuilds']} | {r['us_event']:.1f} | "  # noqa: E501
                     + " | ".join(f(r[p]) for p in PARTS)
                     + f" | {r['fold_gflops']:.1f}" + (f" ({ref:.1f})" if ref else "") + " |")
    lines += ["", "This core's BLAS-3 rate (scipy.linalg.blas, Fortran order, one thread; GFlop/s, dsyrk "
              "counted n^2 k):", "", "| n | k | dsyrk | dgemm |", "|---|---|---|---|"]
    lines += [f"| {rr['n']} | {rr['k']} | {rr['dsyrk']:.1f} | {rr['dgemm']:.1f} |" for rr in rates]
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="N = 151 and 1001 only")
    ap.add_argument("--N", type=int, nargs="*", help="these N only")
    ap.add_argument("--engines", nargs="*", default=["exact", "stepped"])
    ap.add_argument("--laws", nargs="*", default=["threshold", "bell"])
    ap.add_argument("--H", type=float, nargs="*", default=[10.0, 100.0], help="heights in d")
    ap.add_argument("--span", type=float, default=150.0, help="sliding span in d for N > 151 (default 150)")
    ap.add_argument("--label", default="The exact engine's cost per event by step.",
                    help="first words of the block: what the table measures")
    ap.add_argument("--tag", default="bench:breakdown")
    ap.add_argument("--no-write", action="store_true")
    ap.add_argument("--md-file", default=str(RESULTS_MD), help="the Markdown file of the block "
                    "(default: benchmarks/bench_results.md)")
    a = ap.parse_args(argv)
    _import_engine()
    m = machine()
    t0 = time.perf_counter()
    rows = []
    for N in a.N or (QUICK_N if a.quick else GRID_N):
        for H_d in a.H:
            for law in a.laws:
                for engine in a.engines:
                    if engine == "stepped" and (N > 1001 or law == "bell" and N > 151):
                        continue
                    r = measure(N, H_d, law, engine, None if N <= 151 else a.span)
                    rows.append(r)
                    log(f"N={N} H={H_d:g}d {law} {engine}: {r['us_event']:.1f} us/event, " + ", ".join(
                        f"{p} {r[p]:.1f}" for p in PARTS if not math.isnan(r[p])))
    rates = blas_rates([(300, 48), (1000, 48), (2000, 128), (4000, 128)])
    md = markdown(rows, rates, m, time.perf_counter() - t0, a.label)
    print(md)
    if not a.no_write:
        write_block(md, a.tag, "Cost per event, step by step (bench_breakdown.py)", a.md_file)


if __name__ == "__main__":
    main()
