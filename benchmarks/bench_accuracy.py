"""Deterministic accuracy: the k_on0 = 0 force peak against mesh resolution and coupling.

Run:  python benchmarks/bench_accuracy.py      (a few minutes)

Writes benchmarks/results/accuracy.json and accuracy.md, and the README block between
``<!-- bench:accuracy -->`` markers.  The Richardson estimate assumes the observed order of the
last three refinements (patch coupling converges; node coupling creeps and has no limit).
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_engines import ROOT, machine, update_readme  # noqa: E402

from frontpile import make_params  # noqa: E402
from frontpile.simulate import simulate  # noqa: E402


def peak(over: dict, u_max: float) -> tuple[float, float]:
    p = make_params({"k_on0": 0, **over})
    tr = simulate(p, u_max=u_max)
    return tr.summary()["F_max_pN"], tr.setup_s + tr.wall_s


def richardson(r, F):
    """Observed order from three refinements (ratio 2) and the extrapolated limit."""
    d1, d2 = F[1] - F[0], F[2] - F[1]
    if d1 == 0 or d2 / d1 <= 0:
        return float("nan"), float("nan")
    q = float(np.log2(d1 / d2))
    if q < 0.25:  # increments do not shrink: no limit to extrapolate to (log creep)
        return q, float("nan")
    return q, float(F[2] + d2 / (2**q - 1))


def main():
    m = machine()
    rows = []
    for coupling in ("node", "patch"):
        for r in (1, 2, 4):
            for L_d, u_max in ((60, 300.0), (150, 600.0)):
                F, t = peak({"L": 10.0 * L_d, "H": 100.0, "coupling": coupling, "refine": r}, u_max)
                rows.append({"L_d": L_d, "coupling": coupling, "refine": r, "F_peak_pN": F, "time_s": t})
                print(f"  L={L_d}d {coupling:5s} r={r}: {F:.2f} pN ({t:.1f} s)", file=sys.stderr, flush=True)
    fits = {}
    for L_d in (60, 150):
        for coupling in ("node", "patch"):
            F = [x["F_peak_pN"] for x in rows if x["L_d"] == L_d and x["coupling"] == coupling]
            q, lim = richardson([1, 2, 4], F)
            fits[f"{L_d}-{coupling}"] = {"order": q, "limit": lim, "F": F}
    F0T = make_params({}).F0T
    default = next(x["F_peak_pN"] for x in rows if x["L_d"] == 150 and x["coupling"] == "node" and x["refine"] == 1)
    lines = [f"Measured {m['date']} ({m['cpu']}). Thin strip H = 10 d, k_on0 = 0, Q4, plane stress.", "",
             f"- Paper-faithful default (L = 150 d, node coupling, r = 1): peak **{default:.1f} pN** against the "
             f"paper's 140 pN ({100 * (default - 140) / 140:+.1f} %); Kendall's F_0T = {F0T:.1f} pN.", "",
             "| L/d | coupling | r = 1 | r = 2 | r = 4 | observed order | Richardson limit |", "|---|---|---|---|---|---|---|"]
    for key, f in fits.items():
        L_d, coupling = key.split("-")
        lim = "no limit (creeps)" if not np.isfinite(f["limit"]) else f"{f['limit']:.2f}"
        order = "-" if not np.isfinite(f["order"]) else f"{f['order']:.2f}"
        if not np.isfinite(f["limit"]):
            inc = np.diff(f["F"])
            lim = f"none: +{inc[0]:.2f}, +{inc[1]:.2f} pN per doubling (log creep)"
        lines.append(f"| {L_d} | {coupling} | " + " | ".join(f"{x:.2f}" for x in f["F"]) + f" | {order} | {lim} |")
    pl = fits["150-patch"]["limit"]
    if np.isfinite(pl):
        lines += ["", f"The default is {100 * (default - pl) / pl:+.1f} % from the converged (patch, Richardson) "
                  f"peak of the same strip, {pl:.1f} pN."]
    md = "\n".join(lines) + "\n"
    out = ROOT / "benchmarks" / "results"
    out.mkdir(parents=True, exist_ok=True)
    (out / "accuracy.json").write_text(json.dumps({"machine": m, "rows": rows, "fits": fits}, indent=1))
    (out / "accuracy.md").write_text(md)
    update_readme(md, "bench:accuracy")
    print(md)


if __name__ == "__main__":
    main()
