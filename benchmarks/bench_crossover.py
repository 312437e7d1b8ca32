"""Crossover of the exact engine's two stores: dense (condensed inverse) against banded (band factor).

For each thin strip (H = 10 d, k_on0 d/V = 0.6, node Q4, seed 0) and store, one worker process builds
the operator from scratch (no cache), runs to ``u_max`` and reports its setup time, run time, peak
memory (``ru_maxrss`` of the worker) and the cost per event in the window ``[u_lo, u_max]`` (CPU
seconds of the worker, which a loaded machine inflates less than wall time, and wall seconds).

    python benchmarks/bench_crossover.py                       # L = 150 .. 2000 d, both stores
    python benchmarks/bench_crossover.py --L 5000 --solvers banded
    python benchmarks/bench_crossover.py --render              # table from the rows measured so far

Rows are appended to ``benchmarks/crossover.jsonl`` (one JSON object per worker, with machine and
date); ``--render`` writes the table into the ``<!-- crossover -->`` block of
``benchmarks/bench_results.md`` (appended if missing).  Nothing is typed by hand.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROWS = HERE / "crossover.jsonl"
RESULTS = HERE / "bench_results.md"


def worker(L_d: int, solver: str, u_max: float, u_lo: float) -> dict:
    """One measurement in this process (called by the driver in a fresh subprocess)."""
    from frontpile import make_params
    from frontpile.simulate import simulate

    p = make_params({"L": 10.0 * L_d, "H": 100, "k_on0": 3.0})
    c0, w0 = time.process_time(), time.perf_counter()
    if solver == "dense":
        from frontpile.operators.condensed import build_operator

        op = build_operator(p)
    else:
        from frontpile.operators.band import build_band_operator

        op = build_band_operator(p)
    build_cpu, build_wall = time.process_time() - c0, time.perf_counter() - w0
    marks = []
    tr = simulate(p, operator=op, seed=0, u_max=u_max,
                  progress=lambda f: marks.append((f * u_max, time.process_time(), time.perf_counter())))
    total_cpu, total_wall = time.process_time() - c0, time.perf_counter() - w0
    import numpy as np

    us = np.array([m[0] for m in marks])
    i0 = int(np.searchsorted(us, u_lo - 1e-9))
    n_win = int(np.searchsorted(tr.ev_u, us[-1], "right") - np.searchsorted(tr.ev_u, us[i0], "right"))
    return {
        "L_d": L_d, "solver": solver, "u_max": u_max, "u_lo": u_lo, "n_dof": int(op.n_unknowns),
        "w": int(getattr(op, "w", 0)), "events": int(len(tr.ev_u)), "events_window": n_win,
        "build_cpu_s": build_cpu, "build_wall_s": build_wall, "total_cpu_s": total_cpu, "total_wall_s": total_wall,
        "ms_per_event_cpu": 1e3 * (marks[-1][1] - marks[i0][1]) / max(n_win, 1),
        "ms_per_event_wall": 1e3 * (marks[-1][2] - marks[i0][2]) / max(n_win, 1),
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "rebuilds": int(tr.n_refactor),  # O(n_b^3) rebuilds of the dense inverse (band: refactorisations)
    }


def drive(Ls, solvers, u_max, u_lo, nice):
    sys.path.insert(0, str(HERE))
    from benchlib import machine

    env = dict(os.environ, MPLBACKEND="Agg")
    for L_d in Ls:
        for s in solvers:
            cmd = [sys.executable, __file__, "--worker", str(L_d), s, str(u_max), str(u_lo)]
            if nice:
                cmd = ["nice", "-n", str(nice)] + cmd
            t0 = time.perf_counter()
            out = subprocess.run(cmd, capture_output=True, text=True, env=env)
            if out.returncode != 0:
                print(f"L = {L_d} d {s}: failed\n{out.stderr[-2000:]}", file=sys.stderr, flush=True)
                continue
            row = json.loads(out.stdout.strip().splitlines()[-1])
            row.update(machine())
            with open(ROWS, "a") as f:
                f.write(json.dumps(row) + "\n")
            print(f"L = {L_d} d {s}: {time.perf_counter() - t0:.0f} s, {row['ms_per_event_cpu']:.3f} ms/event, "
                  f"{row['peak_rss_mb']:.0f} MB", file=sys.stderr, flush=True)


def render() -> str:
    """The crossover table (last row per L and store) as Markdown, written into bench_results.md."""
    rows = {}
    for line in ROWS.read_text().splitlines():
        r = json.loads(line)
        rows[(r["L_d"], r["solver"])] = r
    Ls = sorted({k[0] for k in rows})
    any_row = next(iter(rows.values()))
    dates = sorted({r["date"] for r in rows.values()})
    commits = sorted({r["git_commit"] for r in rows.values()})
    md = [f"Measured {dates[0]} to {dates[-1]} on {any_row['cpu']} ({any_row['cores']} cores, shared), commits "
          f"{', '.join(commits)}, numpy {any_row['numpy']}, numba {any_row['numba']}; one worker process per "
          "cell, `nice`d; each row says when, at which commit and under what load (load average at the "
          "workers' starts) its two cells were measured: compare the stores within a row.",
          "Thin strip (H = 10 d), k_on0 d/V = 0.6, node Q4, seed 0, run to u = u_max; cost per event in the "
          "window u_lo..u_max (CPU ms of the worker; wall ms in brackets, with the run's rebuilds of the inverse or "
          "refactorisations of the band where recorded; the same window for both stores); "
          "setup = operator (dense: condensed, banded: band of the full strip) from scratch, CPU s; memory = "
          "peak RSS of the worker; total = setup + run, CPU s (wall s in brackets).", "",
          "| L / d | window u (nm) | dense setup (s) | dense memory (MB) | dense ms / event | banded setup (s) "
          "| banded memory (MB) | banded ms / event | banded / dense per event | total from scratch dense / banded (s) "
          "| measured (date, commit, load) |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
    for L_d in Ls:
        d, b = rows.get((L_d, "dense")), rows.get((L_d, "banded"))

        def cells(r):
            if r is None:
                return ["does not fit" if L_d >= 10000 else "-"] * 3
            rebuilds = f"; {r['rebuilds']} rebuilds" if "rebuilds" in r else ""  # rows of older runs lack it
            return [f"{r['build_cpu_s']:.1f}", f"{r['peak_rss_mb']:.0f}",
                    f"{r['ms_per_event_cpu']:.3f} ({r['ms_per_event_wall']:.3f}{rebuilds})"]

        ratio = f"{b['ms_per_event_cpu'] / d['ms_per_event_cpu']:.2f}" if d and b else "-"

        def total(r):
            return f"{r['total_cpu_s']:.0f} ({r['total_wall_s']:.0f})" if r else "-"

        r = d or b
        window = f"{r['u_lo']:g}..{r['u_max']:g}"
        when = sorted({(x["date"][:10], x["git_commit"]) for x in (d, b) if x})
        load = "-".join(f"{x['load_avg_at_start']:.1f}" for x in (d, b) if x)
        md.append(f"| {L_d} | {window} | " + " | ".join(cells(d) + cells(b) + [ratio, total(d) + " / " + total(b)])
                  + f" | {'; '.join(f'{a} {c}' for a, c in when)}, {load} |")
    text = "\n".join(md) + "\n"
    sys.path.insert(0, str(HERE))
    from benchlib import write_block

    write_block(text, "crossover", "Dense against banded store (crossover)", RESULTS)
    return text


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--L", type=int, nargs="+", default=[150, 300, 500, 1000, 2000])
    ap.add_argument("--solvers", nargs="+", default=["dense", "banded"], choices=["dense", "banded"])
    ap.add_argument("--u-max", type=float, default=2000.0)
    ap.add_argument("--u-lo", type=float, default=1000.0)
    ap.add_argument("--nice", type=int, default=10)
    ap.add_argument("--render", action="store_true")
    ap.add_argument("--worker", nargs=4, metavar=("L_D", "SOLVER", "U_MAX", "U_LO"))
    a = ap.parse_args(argv)
    if a.worker:
        L_d, s, u_max, u_lo = a.worker
        print(json.dumps(worker(int(L_d), s, float(u_max), float(u_lo))))
        return 0
    if not a.render:
        drive(a.L, a.solvers, a.u_max, a.u_lo, a.nice)
    print(render())
    return 0


if __name__ == "__main__":
    sys.exit(main())
