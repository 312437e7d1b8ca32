"""Drift of the exact engine's K_A^-1 stores over 10^6 events: dense against banded.

One long trajectory of the thin default strip (L = 150 d, H = 10 d, k_on0 = 3 /s, seed 0): the grip
slides far past L (the model allows any u: the substrate's sites run to u_max, and in Phase 4 events
keep coming at ~1.44 per nm), to u_max = 720 000 nm (480 L), which gives ~1.04 x 10^6 events in one
run (no chaining).  Each variant runs in a worker process of its own (``PYTHONPATH=<src>``,
``nice``d by the caller), which sets the run up and drives it through the engine's seam
(:func:`frontpile.engine.prepare`, :func:`frontpile.engine.drive`, as ``simulate`` does), keeps the
state and reports:

- events, CPU seconds of the run (``time.process_time``, set-up excluded) and us per event;
- the drift (``Trajectory.drift``): the largest drift the engine measured at its periodic checkpoints
  (``S_DRIFT``: relative max difference of the updated displacement field u_b = z0 + z1 u and of
  its slope z1 from a fresh solve, every ``refactor_every`` events without a rebuild; NaN if no
  checkpoint was reached) and the number of such checkpoints (``I_NCHK``);
- the rebuilds of the store (``I_NREF``; those beyond the checkpoints were forced by the residual
  check's last resort), the folds (dense), the residual checks (``I_NRES``, both stores:
  the schedule is one, ``keep_accurate`` of :mod:`frontpile.engine.store`);
- at the end of the run: the force balance of the updated solution, max |r - K_A z| (pN, both rows
  z0, z1 of u_b) and the relative backward error max|r - K_A z| / (|K_A| |z| + |r|), then the drift
  of a final checkpoint (the engine's own ``refactor``, measure on) and, dense only, the error of the
  updated inverse itself, max |P0 - sum gam x x^T - inv(K_A)| / max |inv(K_A)|.

Variants: ``dense`` and ``banded`` with the defaults of ``simulate`` (refactor_every = 20000), and
``dense_norebuild`` (refactor_every = 10^9: no scheduled rebuild, the store lives on folds, refinement
and the residual check alone).  The event logs of the variants are compared with ``dense``'s: the
first event whose kind, spring or site differs, and the largest |F| difference before it.

    python benchmarks/bench_drift.py [--u-max 720000] [--variants dense banded dense_norebuild]
        [--out benchmarks/drift.json] [--md]

``--md`` writes block ``bench:drift`` of benchmarks/bench_results.md (section appended if missing).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
PARAMS = {"L": 1500.0, "H": 100.0}
#: variant -> (store, refactor_every)
VARIANTS = {"dense": ("dense", 20000), "banded": ("banded", 20000), "dense_norebuild": ("dense", 10**9),
            "banded_norebuild": ("banded", 10**9)}


def worker(store: str, refactor_every: int, u_max: float, seed: int, npz: str) -> dict:
    """One long trajectory in this process, set up and driven through the engine's seam (as simulate
    does it); the engine's counters and the end-of-run checks on the state it leaves."""
    from threadpoolctl import threadpool_limits

    from frontpile import make_params
    from frontpile.engine import drive, events_of, prepare
    from frontpile.engine import layout as L
    from frontpile.operators.cache import operator_of
    from frontpile.simulate import trajectory_seed

    p = make_params(PARAMS)
    op = operator_of(p, store)
    with threadpool_limits(1):
        drive(prepare(p, op, u_max=5 * p.d, rng_seed=trajectory_seed(p, seed)))  # compile, factorise
        c0 = time.process_time()
        st = prepare(p, op, u_max=u_max, refactor_every=refactor_every, rng_seed=trajectory_seed(p, seed))
        c1 = time.process_time()
        w0 = time.perf_counter()
        stop_reason = drive(st)
        cpu, wall = time.process_time() - c1, time.perf_counter() - w0
    sti, stv = st.sti, st.stv
    ev = events_of(st)
    n_ev = len(ev["u"])
    out = {"solver": store, "refactor_every": refactor_every, "seed": seed, "u_max": u_max, "u_end": float(stv[L.S_U]),
           "stop_reason": stop_reason, "events": n_ev, "cpu_s": cpu, "wall_s": wall, "setup_cpu_s": c1 - c0,
           "us_per_event": cpu / max(n_ev, 1) * 1e6,
           "drift_max": float(stv[L.S_DRIFT]) if sti[L.I_NCHK] else float("nan"),
           "drift_checkpoints": int(sti[L.I_NCHK]),
           "rebuilds": int(sti[L.I_NREF]), "folds": int(sti[L.I_NFOLD]) if store == "dense" else None,
           "residual_checks": int(sti[L.I_NRES]), "n_dof": int(op.n_unknowns),
           "band_w": int(getattr(op, "w", 0)) or None, "stored_terms": int(st.Xs.shape[0])}
    out.update(final_checks(store, p, st))
    np.savez(npz, ev_u=ev["u"], ev_kind=ev["kind"].astype(np.int8), ev_spring=ev["spring"], ev_site=ev["site"],
             ev_F_after=ev["F_after"])
    return out


def final_checks(store_name: str, p, st) -> dict:
    """Force balance of the final updated solution, the drift of a final checkpoint and (dense) the
    error of the updated inverse, on the engine state ``st`` at the end of the run."""
    from frontpile.engine import layout as L
    from frontpile.engine import store
    from frontpile.engine.store.terms import backward_error

    opr, spr, inv, aff, cst, flg, stv, sti, rec, pool = st.args()
    att = spr[1]
    Sc, rb, tu, cidx, cval, cp, X = opr
    P0, Xs, gam, z, r, xbuf = inv
    u = float(stv[L.S_U])
    mod = store.module(store_name)
    res = r - mod.apply_K(Sc, cidx, cval, att, p.k, z)
    out = {"final_residual_pN": float(np.abs(res).max()),
           "final_backward_error": float(backward_error(res, z, r, cst[L.C_SCN])),
           "final_terms_stored": int(sti[L.I_M])}
    if store_name == "dense":  # the updated inverse against a fresh one (before refactor overwrites P0)
        from frontpile.engine.store.blas import mirror_upper

        P = P0.copy()
        mirror_upper(P)
        m = int(sti[L.I_M])
        P -= (Xs[:m].T * gam[:m]) @ Xs[:m]
        K = mod.system_matrix(Sc, cidx, cval, att, p.k)
        Pf = np.linalg.inv(K)
        out["final_inverse_error"] = float(np.abs(P - Pf).max() / np.abs(Pf).max())
    stv[L.S_DRIFT] = 0.0
    mod.refactor(opr, att, p.k, inv, stv, sti, u, True)
    out["final_drift"] = float(stv[L.S_DRIFT])
    return out


def divergence(a: dict, b: dict) -> dict:
    """First event at which two logs part (kind, spring or site differ, or the shorter one ends) and
    the largest |F after| and |u| differences before it."""
    na, nb = len(a["ev_u"]), len(b["ev_u"])
    m = min(na, nb)
    same = ((a["ev_kind"][:m] == b["ev_kind"][:m]) & (a["ev_spring"][:m] == b["ev_spring"][:m])
            & (a["ev_site"][:m] == b["ev_site"][:m]))
    first = m if same.all() else int(np.argmin(same))
    dF = np.abs(a["ev_F_after"][:first] - b["ev_F_after"][:first])
    du = np.abs(a["ev_u"][:first] - b["ev_u"][:first])
    out = {"identical_events": first == m and na == nb, "first_divergent_event": None if first == m and na == nb
           else first, "u_at_divergence": float(a["ev_u"][first]) if first < m else None,
           "max_dF_before_pN": float(dF.max()) if first else 0.0, "max_du_before_nm": float(du.max()) if first else 0.0}
    for k in (10**3, 10**4, 10**5):  # how the difference grew before the logs parted
        if k <= first:
            out[f"max_dF_first_{k}"] = float(dF[:k].max())
    return out


def drive(variants, u_max: float, seed: int, nice: int, scratch: str) -> list[dict]:
    from benchlib import log, machine

    rows, logs = [], {}
    for v in variants:
        store, every = VARIANTS[v]
        npz = f"{scratch}/{v}.npz"
        cmd = [sys.executable, __file__, "--worker", json.dumps([store, every, u_max, seed, npz])]
        if nice:
            cmd = ["nice", "-n", str(nice)] + cmd
        m = machine()
        t0 = time.perf_counter()
        res = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ))
        if res.returncode != 0:
            raise RuntimeError(f"{v}: worker failed\n{res.stderr[-3000:]}")
        row = {"variant": v, **json.loads(res.stdout.strip().splitlines()[-1]), "machine": m,
               "elapsed_wall_s": time.perf_counter() - t0}
        with np.load(npz) as z:
            logs[v] = {k: z[k] for k in z.files}
        if v != "dense" and "dense" not in logs and Path(f"{scratch}/dense.npz").exists():  # an earlier run's
            with np.load(f"{scratch}/dense.npz") as z:
                logs["dense"] = {k: z[k] for k in z.files}
        if v != "dense" and "dense" in logs:
            row["vs_dense"] = divergence(logs["dense"], logs[v])
        rows.append(row)
        log(f"{v}: {row['events']} events, {row['cpu_s']:.0f} CPU s ({row['us_per_event']:.1f} us/event), drift "
            f"{row['drift_max']:.3g} at {row['drift_checkpoints']} checkpoints, final drift {row['final_drift']:.3g}, "
            f"rebuilds {row['rebuilds']}, residual {row['final_residual_pN']:.3g} pN")
    return rows


def _g(v, fmt=".2g"):
    return "-" if v is None or (isinstance(v, float) and v != v) else format(v, fmt) if isinstance(v, float) else str(v)


def markdown(rows: list) -> str:
    m = rows[0]["machine"]
    lines = [f"Measured {m['date']} to {rows[-1]['machine']['date']} on {m['cpu']} ({m['cores']} cores, shared: "
             f"load average {min(r['machine']['load_avg_at_start'] for r in rows):.1f}-"
             f"{max(r['machine']['load_avg_at_start'] for r in rows):.1f} at the workers' starts), commit "
             f"{m['git_commit']}, numba {m['numba']}; one `nice`d worker per variant. Thin strip L = 150 d, "
             f"H = 10 d, defaults (k_on0 = 3 /s), seed {rows[0]['seed']}, one run from u = 0 to u_max = "
             f"{rows[0]['u_max']:g} nm ({rows[0]['u_max'] / PARAMS['L']:g} L; the sites run to u_max, events keep "
             "coming in Phase 4). drift max: the engine's `Trajectory.drift` (largest relative difference of the "
             "updated u_b = z0 + z1 u, or of z1, from a fresh solve at its checkpoints, every refactor_every "
             "events without a rebuild; `-`: no checkpoint reached). Rebuilds: all rebuilds of the store "
             "(beyond the checkpoints: forced by the residual check; banded: its rebuilds for room are not "
             "counted). At the end of the run: force balance max |r - K_A z| (pN) and relative backward error "
             "of the updated solution, the drift of one final checkpoint, and (dense) the relative error of the "
             "updated inverse P0 - sum gam x x^T against inv(K_A). CPU time of the worker, set-up excluded.", "",
             "| variant | refactor_every | events | CPU s | us / event | drift max (checkpoints) | rebuilds | "
             "folds | residual checks | end: max \\|r - K_A z\\| (pN) | end: backward error | end: drift | "
             "end: inverse error |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['variant']} | {r['refactor_every']:.0e} | {r['events']} | {r['cpu_s']:.0f} | "
                     f"{r['us_per_event']:.1f} | {_g(r['drift_max'])} ({r['drift_checkpoints']}) | {r['rebuilds']} | "
                     f"{_g(r['folds'])} | {_g(r['residual_checks'])} | {_g(r['final_residual_pN'])} | "
                     f"{_g(r['final_backward_error'])} | {_g(r['final_drift'])} | {_g(r.get('final_inverse_error'))} |")
    lines.append("")
    for r in rows:
        d = r.get("vs_dense")
        if not d:
            continue
        if d["identical_events"]:
            s = (f"took the same {r['events']} events as `dense` (same kind, spring, site); the largest |F| "
                 f"difference at an event was {d['max_dF_before_pN']:.2g} pN (" + ", ".join(
                     f"{d[k]:.2g} pN over the first {k.rsplit('_', 1)[1]}" for k in d if k.startswith("max_dF_first_"))
                 + f"), |u| {d['max_du_before_nm']:.2g} nm")
        elif d["u_at_divergence"] is None:
            s = (f"took the same events as `dense` over all {d['first_divergent_event']} events of the shorter "
                 f"run (same kind, spring, site; largest |F| difference at an event {d['max_dF_before_pN']:.2g} pN)")
        else:
            s = (f"parted from `dense` at event {d['first_divergent_event']} (u = {_g(d['u_at_divergence'], '.6g')} nm)"
                 + "; before it the largest |F| difference at an event was "
                 + f"{d['max_dF_before_pN']:.2g} pN (" + ", ".join(
                     f"{d[k]:.2g} pN over the first {k.rsplit('_', 1)[1]}" for k in d if k.startswith("max_dF_first_"))
                 + f"), |u| {d['max_du_before_nm']:.2g} nm")
        lines.append(f"- `{r['variant']}` {s}.")
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--u-max", type=float, default=720000.0, help="grip displacement, nm (default 720000: ~1e6 events)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--variants", nargs="*", default=["dense", "dense_norebuild", "banded"], choices=sorted(VARIANTS))
    ap.add_argument("--nice", type=int, default=19)
    ap.add_argument("--out", help="merge the rows into this JSON (rows of the variants run replaced)")
    ap.add_argument("--render", help="no run: the table from this JSON (written by --out)")
    ap.add_argument("--logs", help="keep the event logs (npz) here (default: a temporary directory); a later "
                    "run with the same --logs compares its variants with the dense run kept there")
    ap.add_argument("--md", action="store_true", help="write block bench:drift of benchmarks/bench_results.md")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        print(json.dumps(worker(*json.loads(args.worker))))
        return None
    sys.path.insert(0, str(HERE))
    if args.render:
        rows = json.loads(Path(args.render).read_text())
    else:
        if args.logs:
            Path(args.logs).mkdir(parents=True, exist_ok=True)
            rows = drive(args.variants, args.u_max, args.seed, args.nice, args.logs)
        else:
            with tempfile.TemporaryDirectory(prefix="bench_drift_") as scratch:
                rows = drive(args.variants, args.u_max, args.seed, args.nice, scratch)
        if args.out and Path(args.out).exists():  # merge: rows of the variants run now replaced
            done = {r["variant"] for r in rows}
            rows = [r for r in json.loads(Path(args.out).read_text()) if r["variant"] not in done] + rows
    md = markdown(rows)
    print(md)
    if args.out and not args.render:
        tmp = Path(args.out).with_suffix(".tmp")
        tmp.write_text(json.dumps(rows, indent=1) + "\n")
        tmp.replace(args.out)
    if args.md:
        from benchlib import write_block

        write_block(md, "bench:drift", "Drift over 10^6 events (bench_drift.py)")
    return rows


if __name__ == "__main__":
    main()
