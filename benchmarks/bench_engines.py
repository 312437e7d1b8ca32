"""Engines side by side, and the cost per event against the number of springs.

Run:  python benchmarks/bench_engines.py            (full: 20 seeds, naive included; ~30 min)
      python benchmarks/bench_engines.py --quick    (3 seeds, small scaling grid; ~2 min)

Writes benchmarks/results/engines.json and engines.md (machine, date, every number) and, unless
--no-readme, replaces the block between ``<!-- bench:engines -->`` markers in README.md with the
Markdown table.  Times are one core (BLAS pinned to one thread), setup (mesh + condensation +
initial factorisation) excluded from per-trajectory times.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import platform
import re
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import scipy  # noqa: E402
from scipy import stats  # noqa: E402

import frontpile  # noqa: E402
from frontpile import make_params  # noqa: E402
from frontpile.operator import get_operator  # noqa: E402
from frontpile.simulate import simulate  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def machine() -> dict:
    cpu = ""
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import numba

    return {
        "date": dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "cpu": cpu, "cores": os.cpu_count(), "platform": platform.platform(),
        "python": platform.python_version(), "numpy": np.__version__, "scipy": scipy.__version__,
        "numba": numba.__version__, "frontpile": frontpile.__version__,
        "load_avg_at_start": os.getloadavg()[0],
    }


def mean_se(x):
    x = np.asarray(x, float)
    return float(x.mean()), float(x.std(ddof=1) / np.sqrt(len(x))) if len(x) > 1 else float("nan")


def engines_side_by_side(seeds: int, dt_naive: float, with_naive: bool) -> dict:
    p = make_params({})  # thin default: L = 150 d, H = 10 d, k_on0 d/V = 0.6
    get_operator(p)
    simulate(p, seed=0)  # compile / warm
    rows = {}
    engines = [("exact", None), ("stepped", dt_naive)] + ([("naive", dt_naive)] if with_naive else [])
    for eng, dtt in engines:
        wall, fmean, fmax, nev = [], [], [], []
        for i in range(seeds):
            tr = simulate(p, engine=eng, dt=dtt, seed=i)
            s = tr.summary()
            wall.append(s["wall_s"])
            fmean.append(s["F_mean_pN"])
            fmax.append(s["F_max_pN"])
            nev.append(s["n_events"])
            print(f"  {eng:8s} seed {i:3d}  wall {s['wall_s']:8.3f} s  F_mean {s['F_mean_pN']:7.1f}  F_max "
                  f"{s['F_max_pN']:7.1f}  events {s['n_events']}", file=sys.stderr, flush=True)
        rows[eng] = {
            "dt_s": dtt, "wall_mean_s": float(np.mean(wall)), "wall_median_s": float(np.median(wall)),
            "F_mean": mean_se(fmean), "F_max": mean_se(fmax), "events_mean": float(np.mean(nev)),
            "us_per_event": float(np.sum(wall) / np.sum(nev) * 1e6), "seeds": seeds,
            "F_mean_all": fmean, "F_max_all": fmax,
        }
    out = {"point": "L=150d H=10d k_on0 d/V=0.6 u_max=1.4L", "engines": rows}
    ref = rows["exact"]
    for eng in rows:
        if eng == "exact":
            continue
        r = rows[eng]
        for q in ("F_mean", "F_max"):
            (m1, s1), (m2, s2) = ref[q], r[q]
            r[f"{q}_z"] = float((m2 - m1) / np.hypot(s1, s2))
            r[f"{q}_ks_p"] = float(stats.ks_2samp(ref[f"{q}_all"], r[f"{q}_all"]).pvalue)
        r["speedup_of_exact"] = r["wall_mean_s"] / ref["wall_mean_s"]
    return out


def scaling(Ls_d, Hs_d, peaks: int) -> dict:
    res = []
    for H_d in Hs_d:
        for L_d in Ls_d:
            p = make_params({"L": 10.0 * L_d, "H": 10.0 * H_d})
            t0 = time.perf_counter()
            op = get_operator(p)
            t_op = time.perf_counter() - t0
            simulate(p, seed=0, operator=op, u_max=50)  # factorisation cached, warm
            walls, evs = [], []
            for i in range(2 if p.n_springs <= 700 else 1):
                tr = simulate(p, seed=i, operator=op, stop_after_peaks=peaks)
                walls.append(tr.wall_s)
                evs.append(len(tr.ev_u))
            per = float(np.sum(walls) / np.sum(evs))
            res.append({"L_d": L_d, "H_d": H_d, "N": p.n_springs, "n_b": op.n_b, "operator_s": t_op,
                        "operator_build_s": op.setup_s, "events": float(np.mean(evs)), "wall_s": float(np.mean(walls)),
                        "us_per_event": per * 1e6})
            print(f"  scaling H={H_d}d L={L_d}d: {per * 1e6:.1f} us/event ({np.mean(evs):.0f} events), operator "
                  f"{t_op:.1f} s", file=sys.stderr, flush=True)
    fits = {}
    for H_d in Hs_d:
        sub = [r for r in res if r["H_d"] == H_d]
        if len(sub) >= 3:
            f = stats.linregress(np.log([r["N"] for r in sub]), np.log([r["us_per_event"] for r in sub]))
            g = stats.linregress(np.log([r["N"] for r in sub[-3:]]), np.log([r["us_per_event"] for r in sub[-3:]]))
            fits[str(H_d)] = {"exponent_all": f.slope, "exponent_all_se": f.stderr, "exponent_top3": g.slope}
    return {"rows": res, "fits": fits}


def numba_vs_interpreted() -> dict:
    """The same event loop compiled and interpreted (NUMBA_DISABLE_JIT=1), on a small problem."""
    import subprocess

    code = ("import json,time;from frontpile import make_params;from frontpile.simulate import simulate;"
            "p=make_params({'L':300,'H':100});simulate(p,u_max=20);t=simulate(p,u_max=150);"
            "print(json.dumps({'wall_s':t.wall_s,'events':len(t.ev_u)}))")
    out = {}
    for name, env in (("compiled", {}), ("interpreted", {"NUMBA_DISABLE_JIT": "1"})):
        r = subprocess.run([sys.executable, "-c", code], env={**os.environ, **env}, capture_output=True, text=True,
                           check=True)
        out[name] = json.loads(r.stdout.strip().splitlines()[-1])
    out["ratio"] = out["interpreted"]["wall_s"] / out["compiled"]["wall_s"]
    print(f"  numba: compiled {out['compiled']['wall_s']:.4f} s, interpreted {out['interpreted']['wall_s']:.2f} s "
          f"({out['ratio']:.0f}x)", file=sys.stderr, flush=True)
    return out


def markdown(m: dict, eng: dict, sc: dict, nb: dict) -> str:
    L = [f"Measured {m['date']} on {m['cpu']} ({m['cores']} cores; load average at start {m['load_avg_at_start']:.2f}), "
         f"one core per trajectory, frontpile {m['frontpile']}, numpy {m['numpy']}, numba {m['numba']}.", ""]
    if eng is None or sc is None:
        missing = "engines" if eng is None else "scaling"
        eng = eng or {"point": "-", "engines": {}}
        sc = sc or {"rows": [], "fits": {}}
        L += [f"(part '{missing}' not measured yet)", ""]
    L += [f"**Engines side by side** ({eng['point']}, {eng['engines'].get('exact', {}).get('seeds', 0)} seeds each):", "",
          "| engine | dt (s) | wall / trajectory (s) | us / event | mean F (pN) | F_max (pN) | z (mean F, F_max) vs exact | exact is faster by |",
          "|---|---|---|---|---|---|---|---|"]
    for name, r in eng["engines"].items():
        z = "" if name == "exact" else f"{r['F_mean_z']:+.2f}, {r['F_max_z']:+.2f}"
        sp = "" if name == "exact" else f"{r['speedup_of_exact']:.0f}x"
        L.append(f"| {name} | {r['dt_s'] if r['dt_s'] else 'event-driven'} | {r['wall_mean_s']:.3f} | "
                 f"{r['us_per_event']:.0f} | {r['F_mean'][0]:.1f} ± {r['F_mean'][1]:.1f} | "
                 f"{r['F_max'][0]:.1f} ± {r['F_max'][1]:.1f} | {z} | {sp} |")
    L += ["", "z = (mean - mean_exact) / combined standard error; |z| < 2 means the statistics agree.", "",
          "**Cost per event against interface size** (exact; each trajectory stopped after its first Phase-4 peaks):", "",
          "| H/d | L/d | springs N | interface DOFs | operator build (s) | events | us / event |", "|---|---|---|---|---|---|---|"]
    for r in sc["rows"]:
        L.append(f"| {r['H_d']} | {r['L_d']} | {r['N']} | {r['n_b']} | {r['operator_build_s']:.1f} | {r['events']:.0f} | "
                 f"{r['us_per_event']:.0f} |")
    L.append("")
    for H_d, f in sc["fits"].items():
        L.append(f"- H = {H_d} d: per-event cost grows as N^{f['exponent_all']:.2f} ± {f['exponent_all_se']:.2f} over the "
                 f"whole range, N^{f['exponent_top3']:.2f} over the three largest sizes.")
    L += ["", f"**numba**: the same exact-engine loop (L = 30 d, H = 10 d, u_max = 150 nm, "
          f"{nb['compiled']['events']} events) takes {nb['compiled']['wall_s']:.4f} s compiled and "
          f"{nb['interpreted']['wall_s']:.2f} s interpreted (NUMBA_DISABLE_JIT=1): {nb['ratio']:.0f}x."]
    return "\n".join(L) + "\n"


def update_readme(md: str, tag: str = "bench:engines"):
    f = ROOT / "README.md"
    text = f.read_text()
    pat = re.compile(rf"(<!-- {tag} -->\n).*?(<!-- /{tag} -->)", re.S)
    if not pat.search(text):
        print(f"README.md has no <!-- {tag} --> block; not updated", file=sys.stderr)
        return
    f.write_text(pat.sub(lambda mm: mm.group(1) + md + mm.group(2), text))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--naive-dt", type=float, default=0.02, help="dt of stepped/naive (s); 0.02 s = grip step d/10")
    ap.add_argument("--no-naive", action="store_true")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--parts", default="engines,scaling",
                    help="parts to measure (engines, scaling); the others are taken from the last engines.json")
    ap.add_argument("--no-readme", action="store_true")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results"))
    a = ap.parse_args(argv)
    m = machine()
    if a.quick:
        eng = engines_side_by_side(3, a.naive_dt, not a.no_naive)
        sc = scaling([50, 100, 150], [10], peaks=2)
    else:
        parts = set(a.parts.split(","))
        f = Path(a.out) / "engines.json"
        prev = json.loads(f.read_text()) if f.exists() else {}
        eng = engines_side_by_side(a.seeds, a.naive_dt, not a.no_naive) if "engines" in parts else prev.get("engines")
        sc = scaling([150, 300, 600, 1000, 1500], [10, 100], peaks=3) if "scaling" in parts else prev.get("scaling")
    nb = numba_vs_interpreted()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    md = markdown(m, eng, sc, nb)
    suffix = "-quick" if a.quick else ""
    (out / f"engines{suffix}.json").write_text(json.dumps({"machine": m, "engines": eng, "scaling": sc, "numba": nb}, indent=1))
    (out / f"engines{suffix}.md").write_text(md)
    if not a.no_readme and not a.quick:
        update_readme(md)
    print(md)


if __name__ == "__main__":
    main()
