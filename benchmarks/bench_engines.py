"""Engines side by side, and the cost against interface size L and height H.

:func:`run_engines`: the three engines (``exact``, ``stepped``, ``naive``) on one parameter point,
interleaved seed by seed (seed i of every engine, then seed i + 1; naive only for its first few
seeds: it takes ~300x longer), one core each (BLAS pinned to one thread), setup excluded.  Naive
takes the same decisions from the same random stream as stepped, so their trajectories agree to
round-off (the table records the largest difference).

:func:`run_scaling`: per (H, L) the operator build from scratch (no cache), the initial
factorisation, and exact trajectories stopped early (after the first Phase-4 peaks, or after
``u_max_d`` spring spacings of sliding, whichever comes first), giving the cost per event;
:func:`fit_scaling` fits power laws in the number of springs N (= L/d + 1) per H.

Used by the Snakemake ``bench`` target (workflow/rules/bench.smk).  The cost of one source tree
against another (a refactor against the commit before it) is ``benchmarks/bench_ab.py``: both trees
interleaved in one run, same seeds.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pandas as pd
from benchlib import fit_power_law, log, mean_se, timed

__all__ = ["run_engines", "summarise_engines", "run_scaling", "fit_scaling", "numba_vs_interpreted",
           "markdown_engines", "markdown_scaling"]


def _stats(tr, p):
    from frontpile import analysis

    u, F, _ = tr.polyline()
    st = analysis.trajectory_stats(u, F, 0.1 * p.F0T, tr.u_phase4)
    return {"F_mean": st["F_mean"], "F_max": st["F_max"], "F_s": st["F_s"], "n_peaks_phase4": st["n_peaks_phase4"]}


def run_engines(cfg: dict, model: dict | None = None) -> pd.DataFrame:
    """One row per trajectory: engine, dt, seed, wall and CPU time, events and the statistics."""
    from frontpile import make_params
    from frontpile.operators.cache import get_operator
    from frontpile.simulate import simulate

    p = make_params({**(model or {}), **cfg["params"]})
    op = get_operator(p)
    simulate(p, seed=0, operator=op, u_max=5 * p.d)  # compile / factorise
    simulate(p, engine="stepped", dt=cfg["dt"], seed=0, operator=op, u_max=5 * p.d)
    engines = [("exact", None, int(cfg["seeds"])), ("stepped", float(cfg["dt"]), int(cfg["seeds"])),
               ("naive", float(cfg["dt"]), int(cfg["naive_seeds"]))]
    rows = []
    for i in range(max(n for *_, n in engines)):
        for eng, dt, n in engines:
            if i >= n:
                continue
            tr, _, cpu = timed(simulate, p, engine=eng, dt=dt, seed=i,
                               operator=None if eng == "naive" else op, u_max=cfg["u_max"] * p.L)
            if eng == "naive":  # naive assembles its FE system per trajectory: set-up, excluded like the others'
                cpu = max(cpu - tr.setup_s, 0.0)
            rows.append({"engine": eng, "dt": float("nan") if dt is None else dt, "seed": i,
                         "L_d": p.L / p.d, "H_d": p.H / p.d, "k_on0": p.k_on0, "wall_s": tr.wall_s, "cpu_s": cpu,
                         "n_events": len(tr.ev_u), **_stats(tr, p)})
            log(f"  engines {eng:8s} seed {i:3d}: {tr.wall_s:8.3f} s wall, {cpu:8.3f} s CPU, "
                f"{len(tr.ev_u)} events")
    return pd.DataFrame(rows)


def summarise_engines(df: pd.DataFrame) -> pd.DataFrame:
    """One row per engine: mean CPU (and wall) time, us/event, statistics ± s.e., z against exact, ratios."""
    ex = df[df["engine"] == "exact"]
    out = []
    for eng, sub in df.groupby("engine", sort=False):
        r = {"engine": eng, "dt": sub["dt"].iloc[0], "seeds": len(sub),
             "wall_mean_s": float(sub["wall_s"].mean()),
             "cpu_mean_s": float(sub["cpu_s"].mean()), "cpu_median_s": float(sub["cpu_s"].median()),
             "us_per_event": float(sub["cpu_s"].sum() / sub["n_events"].sum() * 1e6),
             "events_mean": float(sub["n_events"].mean())}
        for q in ("F_mean", "F_max", "F_s"):
            m, s = mean_se(sub[q])
            m0, s0 = mean_se(ex[q])
            r[f"{q}_mean"], r[f"{q}_se"] = m, s
            r[f"{q}_z"] = float((m - m0) / np.hypot(s, s0)) if eng != "exact" else float("nan")
        # the same seeds of exact, for a like-for-like time ratio
        same = ex[ex["seed"].isin(sub["seed"])]
        r["slower_than_exact"] = float(sub["cpu_s"].sum() / same["cpu_s"].sum())
        out.append(r)
    s = pd.DataFrame(out)
    st, nv = df[df["engine"] == "stepped"].set_index("seed"), df[df["engine"] == "naive"].set_index("seed")
    common = st.index.intersection(nv.index)
    diff = float(np.nanmax(np.abs(st.loc[common, ["F_mean", "F_max"]].to_numpy()
                                  - nv.loc[common, ["F_mean", "F_max"]].to_numpy()))) if len(common) else float("nan")
    s["naive_minus_stepped_max_pN"] = diff
    return s


def fold_cost(n: int, repeats: int = 3) -> float:
    """CPU microseconds per event of the exact engine's fold at n interface DOFs: one fold of
    ``default_n_updates(n)`` stored terms (mixed signs, as in a run), divided by the events that fill
    the store (two terms per event, one per displacement component). It is the engine's O(n^2)
    floor per event: the dense inverse takes every update."""
    import time

    from threadpoolctl import threadpool_limits

    from frontpile.engine.layout import I_M
    from frontpile.engine.store.dense import fold
    from frontpile.operators.cache import default_n_updates

    m = default_n_updates(n)
    rng = np.random.default_rng(0)
    A = rng.standard_normal((n, n))
    P0 = A @ A.T / n + np.eye(n)
    Xs = rng.standard_normal((m, n)) / np.sqrt(n)
    gam = rng.choice([-1.0, 1.0], m) * rng.uniform(0.1, 1.0, m)
    sti = np.zeros(16, np.int64)
    best = np.inf
    with threadpool_limits(1):  # as in simulate: one BLAS thread (idle BLAS threads would spin on the clock)
        for _ in range(repeats + 1):  # the first call loads the compiled code
            sti[I_M] = m
            c0 = time.process_time()
            fold(P0, Xs, gam, sti)
            best = min(best, time.process_time() - c0) if _ else best
    return best / (m / 2) * 1e6


def run_scaling(cfg: dict, model: dict | None = None) -> pd.DataFrame:
    """One row per trajectory: H, L, N, interface DOFs, operator build and factorisation time,
    events, wall and CPU time and the CPU cost per event (exact engine, stopped early)."""
    from frontpile import make_params
    from frontpile.operators.condensed import build_operator
    from frontpile.simulate import simulate

    simulate(make_params({**(model or {}), "L": 300, "H": 100}), u_max=50)  # compile
    rows = []
    for H_d in cfg["H_d"]:
        for L_d in cfg["L_d"]:
            base = {**(model or {}), **cfg.get("params", {})}
            d = make_params(base).d
            p = make_params({**base, "L": L_d * d, "H": H_d * d})
            op, t_op, c_op = timed(build_operator, p)
            warm, _, c_fac = timed(simulate, p, operator=op, u_max=0.1 * p.d)  # the initial factorisation
            t_fac = warm.setup_s
            u_max = min(cfg["u_max_d"] * p.d, 1.4 * p.L)
            fold_us = fold_cost(op.n_b)
            n_traj = int(cfg["trajectories"]) if p.n_springs <= int(cfg["large_N"]) else int(cfg["large_trajectories"])
            for i in range(n_traj):
                tr, _, cpu = timed(simulate, p, seed=i, operator=op, u_max=u_max,
                                   stop_after_peaks=int(cfg["stop_after_peaks"]))
                ne = len(tr.ev_u)
                fb = (float(np.max(np.abs(tr.ev_F_after - tr.ev_F_reaction) / np.maximum(np.abs(tr.ev_F_after), p.f_b)))
                      if ne else float("nan"))
                rows.append({"H_d": H_d, "L_d": L_d, "N": p.n_springs, "n_b": op.n_b, "n_dof": op.n_dof, "seed": i,
                             "operator_s": t_op, "operator_cpu_s": c_op, "setup_s": t_fac, "setup_cpu_s": c_fac,
                             "wall_s": tr.wall_s, "cpu_s": cpu, "n_events": ne,
                             "u_end_nm": tr.u_end, "u_end_d": tr.u_end / p.d, "stop_reason": tr.stop_reason,
                             "us_per_event": cpu / ne * 1e6 if ne else float("nan"),
                             "us_per_event_wall": tr.wall_s / ne * 1e6 if ne else float("nan"),
                             "fold_us_per_event": fold_us, "force_balance": fb,
                             "events_per_d": ne / (tr.u_end / p.d) if tr.u_end > 0 else float("nan")})
                log(f"  scaling H={H_d}d L={L_d}d seed {i}: operator {t_op:.1f} s ({c_op:.1f} s CPU), factorisation "
                    f"{c_fac:.1f} s CPU, {ne} events in {tr.wall_s:.1f} s ({cpu:.1f} s CPU, "
                    f"{rows[-1]['us_per_event']:.0f} us/event, {tr.stop_reason})")
    return pd.DataFrame(rows)


def fit_scaling(df: pd.DataFrame, top: int = 3) -> pd.DataFrame:
    """Per H and cost measure: power-law exponent in N over all sizes and over the ``top`` largest."""
    agg = df.groupby(["H_d", "L_d", "N"], as_index=False).agg(
        us_per_event=("cpu_s", "sum"), n_events=("n_events", "sum"), operator_s=("operator_cpu_s", "first"),
        setup_s=("setup_cpu_s", "first"), events_per_d=("events_per_d", "mean"))
    agg["us_per_event"] = agg["us_per_event"] / agg["n_events"] * 1e6
    out = []
    for H_d, sub in agg.groupby("H_d"):
        sub = sub.sort_values("N")
        for measure in ("us_per_event", "operator_s", "setup_s", "events_per_d"):
            for rng, part in (("all", sub), (f"top{top}", sub.tail(top))):
                f = fit_power_law(part["N"], part[measure])
                out.append({"H_d": H_d, "measure": measure, "range": rng, "N_min": int(part["N"].min()),
                            "N_max": int(part["N"].max()), **f})
    return pd.DataFrame(out)


def numba_vs_interpreted() -> pd.DataFrame:
    """The same exact-engine loop compiled and interpreted (NUMBA_DISABLE_JIT=1), on a small problem."""
    code = ("import json,time;from frontpile import make_params;from frontpile.simulate import simulate;"
            "p=make_params({'L':300,'H':100});simulate(p,u_max=20);t=simulate(p,u_max=150);"
            "print(json.dumps({'wall_s':t.wall_s,'events':len(t.ev_u)}))")
    rows = []
    for name, env in (("compiled", {}), ("interpreted", {"NUMBA_DISABLE_JIT": "1"})):
        r = subprocess.run([sys.executable, "-c", code], env={**os.environ, **env}, capture_output=True, text=True,
                           check=True)
        rows.append({"mode": name, **json.loads(r.stdout.strip().splitlines()[-1])})
    df = pd.DataFrame(rows)
    log(f"  numba: compiled {df['wall_s'][0]:.4f} s, interpreted {df['wall_s'][1]:.2f} s")
    return df


def markdown_engines(s: pd.DataFrame, point: str, nb: pd.DataFrame | None = None) -> str:
    L = [f"**Engines side by side** ({point}; seeds interleaved; CPU time of one core, set-up excluded):", "",
         "| engine | dt (s) | trajectories | CPU / trajectory (s) | us / event | mean F (pN) | F_max (pN) | F_s (pN) "
         "| z (mean F, F_max, F_s) vs exact | time / exact's (same seeds) |",
         "|---|---|---|---|---|---|---|---|---|---|"]
    for _, r in s.iterrows():
        z = "" if r["engine"] == "exact" else f"{r['F_mean_z']:+.2f}, {r['F_max_z']:+.2f}, {r['F_s_z']:+.2f}"
        dt = "event-driven" if not np.isfinite(r["dt"]) else f"{r['dt']:g}"
        L.append(f"| {r['engine']} | {dt} | {r['seeds']} | {r['cpu_mean_s']:.3f} | {r['us_per_event']:.0f} | "
                 f"{r['F_mean_mean']:.1f} ± {r['F_mean_se']:.1f} | {r['F_max_mean']:.1f} ± {r['F_max_se']:.1f} | "
                 f"{r['F_s_mean']:.1f} ± {r['F_s_se']:.1f} | {z} | {r['slower_than_exact']:.2f} |")
    L += ["", "z = (mean - mean_exact) / combined standard error (|z| < 2: the statistics agree). Naive and stepped "
          f"trajectories of the same seed differ by at most {s['naive_minus_stepped_max_pN'].iloc[0]:.1e} pN."]
    if nb is not None and len(nb) == 2:
        c, i = nb.set_index("mode").loc["compiled"], nb.set_index("mode").loc["interpreted"]
        L += ["", f"numba: the same exact-engine loop (L = 30 d, H = 10 d, u_max = 150 nm, {int(c['events'])} events) "
              f"takes {c['wall_s']:.4f} s compiled and {i['wall_s']:.2f} s interpreted (NUMBA_DISABLE_JIT=1): "
              f"{i['wall_s'] / c['wall_s']:.0f}x."]
    return "\n".join(L) + "\n"


def markdown_scaling(df: pd.DataFrame, fits: pd.DataFrame) -> str:
    agg = df.groupby(["H_d", "L_d"], as_index=False).agg(
        N=("N", "first"), n_b=("n_b", "first"), operator_s=("operator_cpu_s", "first"),
        operator_wall=("operator_s", "first"), setup_s=("setup_cpu_s", "first"), cpu=("cpu_s", "sum"),
        wall=("wall_s", "sum"), ev=("n_events", "sum"), u_end_d=("u_end_d", "mean"), traj=("seed", "count"),
        stop=("stop_reason", lambda x: ",".join(sorted(set(x)))),
        fold=("fold_us_per_event", "first") if "fold_us_per_event" in df else ("cpu_s", lambda x: np.nan),
        fb=("force_balance", "max") if "force_balance" in df else ("cpu_s", lambda x: np.nan))
    L = ["**Cost against interface size** (exact engine, CPU time of one core; operator built from scratch; "
         "trajectories stopped after their first Phase-4 peaks or a fixed sliding distance):", "",
         "| H/d | L/d | springs N | interface DOFs | operator build (s) | initial factorisation (s) | trajectories | "
         "events | sliding (d) | us / event | us / event (wall) | of which fold (us) | force balance (**) |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for _, r in agg.iterrows():
        L.append(f"| {r['H_d']:g} | {r['L_d']:g} | {r['N']} | {r['n_b']} | {r['operator_s']:.1f} | "
                 f"{r['setup_s']:.1f} | {r['traj']} | {r['ev'] / r['traj']:.0f} | {r['u_end_d']:.0f} | "
                 f"{r['cpu'] / r['ev'] * 1e6:.0f} | {r['wall'] / r['ev'] * 1e6:.0f} | {r['fold']:.0f} | "
                 f"{r['fb']:.1e} |")
    L += ["", "Fitted exponents q of cost ~ N^q (least squares in log-log; ± standard error):", "",
          "| H/d | measure | all sizes | three largest |", "|---|---|---|---|"]
    names = {"us_per_event": "time per event", "operator_s": "operator build", "setup_s": "initial factorisation",
             "events_per_d": "events per d of sliding (*)"}
    for (H_d, m), sub in fits.groupby(["H_d", "measure"], sort=False):
        a = sub[sub["range"] == "all"].iloc[0]
        t = sub[sub["range"] != "all"].iloc[0]
        se = "" if not np.isfinite(a["exponent_se"]) else f" ± {a['exponent_se']:.2f}"
        L.append(f"| {H_d:g} | {names[m]} | {a['exponent']:.2f}{se} (N = {a['N_min']}-{a['N_max']}) | "
                 f"{t['exponent']:.2f} |")
    L += ["", "(*) over the measured window only (it ends before Phase 4 for the largest thin strips), so not "
          "the steady-sliding event rate.",
          "Fold: the CPU cost per event of folding the stored rank-1 terms into the dense inverse (the engine's "
          "`fold`: BLAS dgemm strips up to `GEMM_FOLD_MAX_N` rows, two dsyrk above), timed alone on random data of "
          "the same size; it is O(n^2) per event by construction, the floor "
          "of a dense-inverse engine.",
          "(**) The largest |F - F_reaction| / max(|F|, f_b) after any event of the size's trajectories: the spring "
          "sum against the grip reaction of the condensed system (the force-balance invariant; bound 1e-9)."]
    return "\n".join(L) + "\n"
