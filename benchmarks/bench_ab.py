"""A/B cost per event of two source trees of frontpile, interleaved in one run.

Each tree runs in its own worker process (``PYTHONPATH=<src>``), started once, compiled and with its
operator loaded before any timing; then the same trajectories (same parameters, same seeds) alternate
A, B, A, B, ... so that whatever else loads the machine loads both alike.  The measure is the CPU time
of the worker (``time.process_time``, one core: BLAS pinned to one thread by ``simulate``) per event,
set-up excluded; the trajectories of both trees must have the same event count (the digest test
proves them bit-identical, this is a cheap cross-check).  Reported per case: the ratio B / A of the
summed cost, the median of the per-pair ratios and its spread.

    python benchmarks/bench_ab.py --a ../main/src --b src --repeats 8 [--case thin ...] [--md]

``--a`` and ``--b`` are the ``src`` folders of two checkouts (``git worktree add ../main main`` makes
one of main beside this one); the table names each by its commit (:func:`benchlib.tree_label`).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

#: name -> (parameter overrides, simulate keyword arguments)
CASES = {
    "thin": ({"L": 1500.0, "H": 100.0}, {}),
    "N301_thin": ({"L": 3000.0, "H": 100.0}, {}),  # n = 600: the dgemm-strip fold's range (GEMM_FOLD_MAX_N)
    "N501_thin": ({"L": 5000.0, "H": 100.0}, {"u_max": 2500.0}),  # N = 501, past the first breaks
    "N501_thick": ({"L": 5000.0, "H": 1000.0}, {"u_max": 2500.0}),
    # N = 501 with Bell breaking (bell_L's largest point: most of a clean clone's make faithful)
    "N501_bell": ({"L": 5000.0, "H": 100.0, "breaking": "bell", "k_on0": 3.0, "k_off0": 1.0}, {"u_max": 1500.0}),
    "N1001_thin": ({"L": 10000.0, "H": 100.0}, {"u_max": 3000.0}),  # N = 1001: the fold's sizes
    "N1001_thick": ({"L": 10000.0, "H": 1000.0}, {"u_max": 3000.0}),
    "N2001_thin": ({"L": 20000.0, "H": 100.0}, {"u_max": 1500.0, "store": "dense"}),  # n = 4000
    "banded_thin": ({"L": 1500.0, "H": 100.0}, {"store": "banded"}),  # the banded store at the thin default
}

WORKER = r"""
import inspect, json, sys, time
from frontpile import make_params
try:
    from frontpile.operators.cache import get_operator
except ImportError:  # a tree from before the operator cache had its name
    from frontpile.operators.store import get_operator
from frontpile.simulate import simulate
over, kw = json.loads(sys.argv[1])
p = make_params(over)
op = None if kw.get("store") == "banded" else get_operator(p)  # banded: simulate builds its band
if "store" not in inspect.signature(simulate).parameters:  # a tree whose simulate calls it solver
    kw = {("solver" if k == "store" else k): v for k, v in kw.items()}
simulate(p, seed=0, operator=op, u_max=5 * p.d)  # compile, factorise
print(json.dumps({"ready": True}), flush=True)
for line in sys.stdin:
    seed = int(line)
    c0 = time.process_time()
    t = simulate(p, seed=seed, operator=op, **kw)
    cpu = time.process_time() - c0
    print(json.dumps({"seed": seed, "cpu_s": cpu - t.setup_s, "wall_s": t.wall_s, "events": len(t.ev_u),
                      "F_end": float(t.ev_F_after[-1]) if len(t.ev_u) else 0.0}), flush=True)
"""


def Worker(src: str, case: str, u_max: float | None = None):
    """A worker on one source tree answering one trajectory of ``case`` per seed sent."""
    from benchlib import TreeWorker

    over, kw = CASES[case]
    kw = {**kw, "u_max": u_max} if u_max else kw
    return TreeWorker(src, WORKER, json.dumps([over, kw]))


def measure(a: str, b: str, case: str, repeats: int, seeds: int, u_max: float | None = None) -> dict:
    """Interleaved A/B runs of ``case``: ``repeats`` rounds over ``seeds`` seeds, order A B then B A
    in alternate rounds (no systematic first-mover effect)."""
    wa, wb = Worker(a, case, u_max), Worker(b, case, u_max)
    rows = []
    try:
        for rep in range(repeats):
            for seed in range(seeds):
                order = (("A", wa), ("B", wb)) if (rep + seed) % 2 == 0 else (("B", wb), ("A", wa))
                res = {name: w.run(seed) for name, w in order}
                same = res["A"]["events"] == res["B"]["events"] and res["A"]["F_end"] == res["B"]["F_end"]
                rows.append((res["A"]["cpu_s"], res["B"]["cpu_s"], res["A"]["events"], res["B"]["events"], same))
                print(f"  {case} rep {rep} seed {seed}: A {res['A']['cpu_s']:.3f} s ({res['A']['events']} events), "
                      f"B {res['B']['cpu_s']:.3f} s ({res['B']['events']} events)" + ("" if same else ", different"),
                      file=sys.stderr, flush=True)
    finally:
        wa.close()
        wb.close()
    A, B, ea, eb, same = (np.array(x, float) for x in zip(*rows))
    r = (B / eb) / (A / ea)  # per event: trajectories that round-off parted need not have the same count
    return {"case": case, "u_max": u_max or CASES[case][1].get("u_max", "1.4 L"), "pairs": len(rows),
            "identical_pairs": int(same.sum()), "events_per_traj": float(ea.mean()),
            "events_per_traj_B": float(eb.mean()),
            "us_per_event_A": float(A.sum() / ea.sum() * 1e6), "us_per_event_B": float(B.sum() / eb.sum() * 1e6),
            "ratio_B_over_A": float((B.sum() / eb.sum()) / (A.sum() / ea.sum())), "median_pair_ratio": float(np.median(r)),
            "pair_ratio_q25": float(np.quantile(r, 0.25)), "pair_ratio_q75": float(np.quantile(r, 0.75))}


def write_markdown(out: list, a: str, b: str, m: dict) -> None:
    """The A/B table as block ``bench:ab`` of benchmarks/bench_results.md (appended if missing)."""
    from benchlib import tree_label, write_block

    lines = [f"Measured {m['date']} on {m['cpu']} ({m['cores']} cores, shared: load average "
             f"{m['load_avg_at_start']:.2f} at start), commit {m['git_commit']}; A = {tree_label(a)}, B = {tree_label(b)}; CPU time "  # noqa: E501
             "of each worker per event, set-up excluded; A and B run the same seeds alternately (A B, then B A). "
             "Identical pairs: those whose A and B took the same trajectory (event count and last force equal); "
             "where round-off parted them (a changed summation order, a rebuild by another factorisation) the "
             "ratio is still per event, of each tree's own events.", "",
             "| case | u_max | pairs (identical) | events / trajectory A (B) | A us / event | B us / event | B / A "
             "| median pair B / A (IQR) |", "|---|---|---|---|---|---|---|---|"]
    for r in out:
        lines.append(f"| {r['case']} | {r['u_max']} | {r['pairs']} ({r['identical_pairs']}) | "
                     f"{r['events_per_traj']:.0f} ({r['events_per_traj_B']:.0f}) | "
                     f"{r['us_per_event_A']:.1f} | {r['us_per_event_B']:.1f} | {r['ratio_B_over_A']:.3f} | "
                     f"{r['median_pair_ratio']:.3f} ({r['pair_ratio_q25']:.3f}-{r['pair_ratio_q75']:.3f}) |")
    write_block("\n".join(lines) + "\n", "bench:ab", "Engine A/B, interleaved (bench_ab.py)")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--a", required=True, help="src folder of A (the reference), e.g. ../main/src")
    ap.add_argument("--b", required=True, help="source dir of B (the candidate)")
    ap.add_argument("--case", action="append", choices=sorted(CASES), help="default: all")
    ap.add_argument("--repeats", type=int, default=6)
    ap.add_argument("--seeds", type=int, default=2)
    ap.add_argument("--u-max", type=float, help="grip displacement of every trajectory, nm (default: the case's)")
    ap.add_argument("--out", help="write the results as JSON here")
    ap.add_argument("--md", action="store_true", help="write the table into benchmarks/bench_results.md (block bench:ab)")
    args = ap.parse_args(argv)
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from benchlib import machine

    m0 = machine()
    out = [measure(args.a, args.b, c, args.repeats, args.seeds, args.u_max) for c in (args.case or list(CASES))]
    for r in out:
        print(f"{r['case']:12s} {r['pairs']:3d} pairs ({r['identical_pairs']} identical), {r['events_per_traj']:.0f} events/trajectory: "  # noqa: E501
              f"A {r['us_per_event_A']:.1f} us/event, B {r['us_per_event_B']:.1f} us/event, "
              f"B/A = {r['ratio_B_over_A']:.3f} (median pair {r['median_pair_ratio']:.3f}, "
              f"IQR {r['pair_ratio_q25']:.3f}-{r['pair_ratio_q75']:.3f})")
    if args.md:
        write_markdown(out, args.a, args.b, m0)
    if args.out:
        tmp = Path(args.out).with_suffix(".tmp")
        tmp.write_text(json.dumps(out, indent=1) + "\n")
        tmp.replace(args.out)
    return out


if __name__ == "__main__":
    main()
