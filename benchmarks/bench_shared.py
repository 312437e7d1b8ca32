"""Cost per event of a trajectory alone on the machine against two running at once (one per core).

A cluster node runs several jobs side by side, and a dense store past the last-level cache is bound by
memory bandwidth, which they share: the cost per event a job sees on a full node is not the one the
bench measures alone.  Two worker processes (the same tree, :data:`bench_ab.WORKER` in a
:class:`benchlib.TreeWorker`: compiled and with the operator loaded before any timing) run the same
case; each repeat times a trajectory of worker A alone, then one of each worker at the same time,
then one of worker B alone.  The measure is the worker's CPU time per event, set-up excluded (memory
stalls count as CPU time, so this is what a core pays); the ratio shared / alone per case is what
docs/cluster.md shows under "A full node", beside the safety factor of the runtime requests.

    python benchmarks/bench_shared.py --repeats 4 [--case N2001_thin ...] [--md]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from bench_ab import CASES as AB_CASES  # noqa: E402
from bench_ab import WORKER  # noqa: E402
from benchlib import TreeWorker  # noqa: E402

#: bench_ab's cases plus a dense inverse of n = 6000 (288 MB, nine times this machine's L3)
CASES = {**AB_CASES, "N3001_thin": ({"L": 30000.0, "H": 100.0}, {"u_max": 1500.0, "store": "dense"})}
DEFAULT_CASES = ("thin", "N1001_thin", "N2001_thin", "N3001_thin", "banded_thin")


def _ask(workers, seed):
    """One trajectory of ``seed`` on each worker, all at the same time."""
    for w in workers:
        w.send(seed)
    return [w.receive() for w in workers]


def run_case(src: Path, case: str, repeats: int) -> dict:
    over, kw = CASES[case]
    a, b = (TreeWorker(str(src), WORKER, json.dumps([over, kw])) for _ in range(2))
    alone, shared, n_shared = [], [], 0
    try:
        for r in range(repeats):
            seed = 100 + r
            ra = a.run(seed)
            rs = _ask([a, b], seed)
            rb = b.run(seed)
            alone += [x["cpu_s"] / max(x["events"], 1) for x in (ra, rb)]
            shared += [x["cpu_s"] / max(x["events"], 1) for x in rs]
            n_shared += len(rs)
            print(f"{case} repeat {r + 1}/{repeats}: alone {np.mean(alone[-2:]) * 1e6:.1f} us/event, "
                  f"both cores {np.mean(shared[-2:]) * 1e6:.1f} us/event ({ra['events']} events)",
                  file=sys.stderr, flush=True)
    finally:
        a.close()
        b.close()
    alone, shared = np.array(alone), np.array(shared)
    return {"case": case, "L": over["L"], "H": over["H"], "solver": kw.get("store", "auto"),
            "events": int(ra["events"]), "trajectories_alone": len(alone), "trajectories_shared": n_shared,
            "us_per_event_alone": float(np.median(alone) * 1e6), "us_per_event_shared": float(np.median(shared) * 1e6),
            "shared_over_alone": float(np.median(shared) / np.median(alone))}


def write_markdown(out: list, m: dict) -> None:
    from benchlib import write_block

    lines = [f"Measured {m['date']} on {m['cpu']} ({m['cores']} cores, load average {m['load_avg_at_start']:.2f} "
             f"at start), commit {m['git_commit']}; CPU time per event of a worker, set-up excluded, median over "
             "the repeats: alone (the other core idle) and with both cores running the same case.", "",
             "| case | L (nm) | H (nm) | store | events / trajectory | alone us / event | both cores us / event "
             "| both / alone |", "|---|---|---|---|---|---|---|---|"]
    for r in out:
        lines.append(f"| {r['case']} | {r['L']:g} | {r['H']:g} | {r['solver']} | {r['events']} | "
                     f"{r['us_per_event_alone']:.1f} | {r['us_per_event_shared']:.1f} | {r['shared_over_alone']:.2f} |")
    write_block("\n".join(lines) + "\n", "bench:shared", "A job alone against a full node (bench_shared.py)")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--src", default=str(HERE.parent / "src"), help="src folder of the tree to time (default: this one)")
    ap.add_argument("--case", action="append", choices=sorted(CASES), help=f"default: {', '.join(DEFAULT_CASES)}")
    ap.add_argument("--repeats", type=int, default=4)
    ap.add_argument("--md", action="store_true", help="write the table into benchmarks/bench_results.md (block bench:shared)")
    ap.add_argument("--json", help="also write the rows to this JSON file")
    args = ap.parse_args(argv)
    if args.repeats < 1:
        ap.error(f"--repeats: at least 1, got {args.repeats}")
    from benchlib import machine

    m = machine()
    out = [run_case(Path(args.src), c, args.repeats) for c in (args.case or DEFAULT_CASES)]
    for r in out:
        print(json.dumps(r))
    if args.json:
        Path(args.json).write_text(json.dumps({"machine": m, "rows": out}, indent=1) + "\n")
    if args.md:
        write_markdown(out, m)


if __name__ == "__main__":
    main()
