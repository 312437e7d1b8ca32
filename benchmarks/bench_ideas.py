"""The measurements behind two ideas for the dense store that were weighed and dropped (docs/design-notes.md).

1. **Immediate re-attachment.** A spring that breaks and re-attaches as the very next event leaves
   K_A as it was before the break. Its two stored terms could then be dropped from the store, which
   would put P back exactly as it was before the break, instead of storing two more terms. The
   share of events that are such a re-attachment bounds what this saves, in fold and columns alike.
2. **The reach of a term.** Along a strip, the response to one spring decays with distance. A term
   that is negligible far from its spring could be folded only where it is not. This measures the
   span of the entries above ``TAU`` of the peak, as a share of n: of the initial inverse's rows, and
   of the terms stored at several points u of a trajectory (those the next fold would take). The
   square of that share is the part of the fold's flops that such a term would still need.

Both quantities are properties of the trajectories and of the operator, not timings, so the host
does not move them.

    python benchmarks/bench_ideas.py [--seeds 2] [--md]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

#: an entry below this fraction of its row's peak counts as outside the term's reach
TAU = 1e-16
#: bench_ab.py cases whose event logs are counted
EVENT_CASES = ("thin", "N501_bell", "N1001_thin", "N1001_thick")
#: (label, parameter overrides) of the geometries whose initial inverse is measured
REACH_CASES = (("thin default, N = 151", {"L": 1500.0, "H": 100.0}),
               ("thin, N = 501", {"L": 5000.0, "H": 100.0}),
               ("thin, N = 1001", {"L": 10000.0, "H": 100.0}),
               ("thick, N = 1001", {"L": 10000.0, "H": 1000.0}))


#: (label, parameter overrides) of the trajectories whose stored terms are measured, and the points
#: u / L at which (seed 0; each point a trajectory of its own from u = 0)
TERM_CASES = (("thin, N = 1001", {"L": 10000.0, "H": 100.0}), ("thick, N = 1001", {"L": 10000.0, "H": 1000.0}))
TERM_U_L = (0.15, 0.3, 0.7, 1.4)


def immediate_reattachments(kind: np.ndarray, spring: np.ndarray) -> int:
    """Events that attach the spring whose break was the event just before."""
    from frontpile.engine.layout import EV_ATTACH, EV_BREAK

    return int(np.sum((kind[1:] == EV_ATTACH) & (kind[:-1] == EV_BREAK) & (spring[1:] == spring[:-1])))


def row_reach(P: np.ndarray, tau: float = TAU) -> np.ndarray:
    """Per row of the symmetric P: the span (last - first + 1) of the entries above tau times the
    row's largest magnitude."""
    A = np.abs(P)
    big = A > tau * A.max(axis=1, keepdims=True)
    n = P.shape[1]
    first = np.argmax(big, axis=1)
    last = n - 1 - np.argmax(big[:, ::-1], axis=1)
    return last - first + 1


def measure_events(seeds: int) -> list[dict]:
    """Events and immediate re-attachments of each EVENT_CASES case over ``seeds`` seeds."""
    from bench_ab import CASES
    from benchlib import log

    from frontpile import make_params
    from frontpile.operators.cache import get_operator
    from frontpile.simulate import simulate

    rows = []
    for case in EVENT_CASES:
        over, kw = CASES[case]
        p = make_params(over)
        op = get_operator(p)
        events = imm = 0
        for seed in range(seeds):
            t = simulate(p, seed=seed, operator=op, **kw)
            events += len(t.ev_u)
            imm += immediate_reattachments(t.ev_kind, t.ev_spring)
        log(f"{case}: {events} events, {imm} immediate re-attachments")
        rows.append({"case": case, "N": int(op.cidx.shape[0]), "u_max": kw.get("u_max", "1.4 L"), "seeds": seeds,
                     "events": events, "immediate": imm, "share": imm / events})
    return rows


def measure_reach() -> list[dict]:
    """The reach of the initial inverse's rows for each REACH_CASES geometry."""
    from benchlib import log
    from threadpoolctl import threadpool_limits

    from frontpile import make_params
    from frontpile.engine import prepare
    from frontpile.operators.cache import get_operator

    rows = []
    for label, over in REACH_CASES:
        p = make_params(over)
        op = get_operator(p)
        with threadpool_limits(1):
            P0 = prepare(p, op, u_max=1.4 * p.L).base  # the initial inverse, every spring on its site
        P = np.triu(P0) + np.triu(P0, 1).T  # the store keeps the upper triangle
        n = P.shape[0]
        share = row_reach(P) / n
        log(f"{label}: n = {n}, reach share min {share.min():.3f}, mean {share.mean():.3f}")
        rows.append({"case": label, "n": n, "H_d": p.H / p.d, "min": float(share.min()),
                     "end": float(share[0]), "middle": float(share[n // 2]), "fold": float(np.mean(share**2))})
    return rows


def measure_terms() -> list[dict]:
    """The span of the terms stored at each TERM_U_L point of each TERM_CASES trajectory (seed 0), the
    state the exact engine leaves at that u (run as simulate runs it, by bench_breakdown's
    :func:`trajectory_state`; the final fold not yet done)."""
    from bench_breakdown import trajectory_state
    from benchlib import log

    from frontpile import make_params
    from frontpile.engine import layout as L

    rows = []
    for label, over in TERM_CASES:
        p = make_params(over)
        for f in TERM_U_L:
            op, st, _, _ = trajectory_state(p, "exact", f * p.L)
            m = int(st.sti[L.I_M])
            share = row_reach(st.Xs[:m]) / op.n_b if m else np.array([np.nan])
            log(f"{label}, u = {f:g} L: {m} stored terms, span share mean {share.mean():.3f}")
            rows.append({"case": label, "u_L": f, "events": int(st.sti[L.I_NEV]), "terms": m,
                         "mean": float(share.mean()), "min": float(share.min()), "fold": float(np.mean(share**2))})
    return rows


def markdown(ev: list[dict], reach: list[dict], terms: list[dict], m: dict) -> str:
    """Block ``bench:ideas``."""
    lines = [f"Measured {m['date']} on {m['cpu']}, commit {m['git_commit']} (counts and spans: the host does not "
             "move them).", "",
             "**Immediate re-attachments** (the spring whose break was the event before re-attaches; bench_ab.py's "
             "cases, seeds 0 on):", "",
             "| case | N | u_max | seeds | events | immediate re-attachments | share of events |",
             "|---|---|---|---|---|---|---|"]
    for r in ev:
        lines.append(f"| {r['case']} | {r['N']} | {r['u_max']} | {r['seeds']} | {r['events']} | {r['immediate']} "
                     f"| {r['share']:.4f} |")
    lines += ["", f"**Reach of the initial inverse's rows** (span of the entries above {TAU:g} of the row's peak, "
              "as a share of the n interface DOFs; fold share: the mean over rows of the span's share squared, "
              "the part of the fold a term truncated to that span would keep):", "",
              "| geometry | H / d | n | smallest span | span of the end row | span of the middle row | fold share |",
              "|---|---|---|---|---|---|---|"]
    for r in reach:
        lines.append(f"| {r['case']} | {r['H_d']:g} | {r['n']} | {r['min']:.3f} | {r['end']:.3f} | {r['middle']:.3f} "
                     f"| {r['fold']:.3f} |")
    lines += ["", "**Reach of the stored terms along a trajectory** (seed 0, run from u = 0 to each u; the terms the "
              "next fold would take, their span as above):", "",
              "| trajectory | u / L | events | stored terms | mean span | smallest span | fold share |",
              "|---|---|---|---|---|---|---|"]
    for r in terms:
        lines.append(f"| {r['case']} | {r['u_L']:g} | {r['events']} | {r['terms']} | {r['mean']:.3f} | {r['min']:.3f} "
                     f"| {r['fold']:.3f} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> str:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=2, help="trajectories per case for the event counts")
    ap.add_argument("--md", action="store_true", help="write block bench:ideas of benchmarks/bench_results.md")
    args = ap.parse_args(argv)
    if args.seeds < 1:
        ap.error(f"--seeds: expected at least 1, got {args.seeds}")
    from benchlib import machine, write_block

    m = machine()
    md = markdown(measure_events(args.seeds), measure_reach(), measure_terms(), m)
    print(md)
    if args.md:
        write_block(md, "bench:ideas", "Two ideas measured and dropped (bench_ideas.py)")
    return md


if __name__ == "__main__":
    main()
