"""Statistical equality of engines and stores: z-tests over many seeds.

Two comparisons, each on the same seeds:

- ``A_vs_B``: an earlier engine A (the ``src`` folder of another checkout, e.g. ``../main/src``) against
  this tree's B, both with the dense store;
- ``dense_vs_banded``: this tree's dense store against its banded store
  (``simulate(p, store="dense" | "banded")``).

Cases: ``thin`` (L = 150 d, H = 10 d, defaults, to the default u_max = 1.4 L; seeds 0..99) and
``N1001_thin`` (L = 1000 d, H = 10 d, defaults, to u_max = 3000 nm as bench_ab.py; seeds 0..29).
Every sample runs in a worker process of its own source tree (``PYTHONPATH=<src>``, as bench_ab.py),
so A and B import different code; the workers are started once per case and answer one seed at a
time, in turn (one process busy at a time).  Each worker stores the event log and the exact curve
of each trajectory (``.npz`` in a scratch directory); this process reads them and computes the
per-trajectory statistics with *this* tree's analysis (the same code for every sample): the largest
force ``F_max``, the Phase-4 peaks (``analysis.trajectory_stats``: largest and mean Phase-4 peak,
counts), ``Trajectory.summary``'s window means ``F_mean_pN`` and ``A_mean_nm`` (u >= L / 2), the
event counts, the Phase-4 onset, the last force and contact area.

Per statistic and comparison: the two means; the paired z (mean of the per-seed differences over
its standard error; ``identical`` and z = 0 when every difference is exactly 0); the unpaired
two-sample z = (m_A - m_B) / sqrt(s_A^2 / n_A + s_B^2 / n_B); the largest per-seed |difference|.
Pass: |z| < 3 for both.  Per comparison also: how many seeds took the identical event sequence
(kind, spring, site of every event, and the same count), and for the others the first event at
which the sequences part and the largest |F| and |u| difference before it.

    python benchmarks/bench_stats.py --a ../main/src --b src [--case thin] [--seeds 100]
        [--banded-seeds 10] [--out benchmarks/stats.json] [--md]
    python benchmarks/bench_stats.py --render benchmarks/stats.json --md   # table only, no run

``--out`` merges each case's rows (with every per-seed sample) into the JSON as soon as the case is
done, so cases can be run one invocation at a time.

``--md`` writes the dense-against-banded table into block ``bench:stats`` of
benchmarks/bench_results.md and the A-against-B table into block ``bench:stats_ab`` (each appended with
its section if missing); ``python docs/generate.py`` then copies the first into docs/benchmarks.md and
the second into docs/design-notes.md.  The trees are named by their commits
(:func:`benchlib.tree_label`), in the tables and in the JSON.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent

#: name -> (parameter overrides, simulate keyword arguments, seeds)
CASES = {
    "thin": ({"L": 1500.0, "H": 100.0}, {}, 100),
    "N1001_thin": ({"L": 10000.0, "H": 100.0}, {"u_max": 3000.0}, 30),
}

#: block of benchmarks/bench_results.md -> (the comparison it holds, its section's title)
BLOCKS = {
    "bench:stats": ("dense_vs_banded", "Dense and banded store in distribution (bench_stats.py)"),
    "bench:stats_ab": ("A_vs_B", "The engine against an earlier tree in distribution (bench_stats.py)"),
}

#: comparison -> how the table's first line names it
COMPARED = {"A_vs_B": "A against B dense", "dense_vs_banded": "B dense against B banded"}

#: statistic -> how it is printed
STATS = {
    "F_max": "F_max (pN), largest force of the record",
    "F_s": "F_s (pN), largest Phase-4 peak",
    "F_S_traj": "mean Phase-4 peak (pN)",
    "n_peaks": "stick-slip peaks",
    "n_peaks_phase4": "Phase-4 peaks",
    "F_mean_pN": "F_mean (pN), u >= L/2",
    "A_mean_nm": "A_mean (nm), u >= L/2",
    "F_mean_all": "F mean over the record (pN)",
    "n_events": "events",
    "n_breaks": "breaks",
    "n_attachments": "attachments",
    "u_phase4_nm": "Phase-4 onset u_4 (nm)",
    "F_end": "F at u_end (pN)",
    "n_att_end": "springs attached at u_end",
}

WORKER = r"""
import json, sys
import numpy as np
from frontpile import make_params
from frontpile.simulate import simulate
over, kw, store, scratch, label = json.loads(sys.argv[1])
p = make_params(over)
try:
    from frontpile.operators.cache import band_operator, get_operator
except ImportError:  # a tree from before the operator cache had its name
    from frontpile.operators.store import band_operator, get_operator
op = band_operator(p) if store == "banded" else get_operator(p)  # the operator's store is the run's
simulate(p, seed=0, operator=op, **{**kw, "u_max": 5 * p.d})  # compile, factorise
print(json.dumps({"ready": True}), flush=True)
for line in sys.stdin:
    seed = int(line)
    t = simulate(p, seed=seed, operator=op, **kw)
    u, F, n = t.polyline()
    f = f"{scratch}/{label}_{seed}.npz"
    np.savez(f, u=u, F=F, n=n, ev_u=t.ev_u, ev_kind=t.ev_kind, ev_spring=t.ev_spring, ev_site=t.ev_site,
             ev_F_after=t.ev_F_after)
    s = t.summary()
    s = {k: v for k, v in s.items() if isinstance(v, (int, float))}
    print(json.dumps({"seed": seed, "file": f, "u_phase4": float(t.u_phase4), "F0T": float(p.F0T),
                      "summary": s}), flush=True)
"""


def Worker(src: str, case: str, store: str | None, scratch: str, label: str):
    """A worker on one source tree and store answering one trajectory of ``case`` per seed sent."""
    from benchlib import TreeWorker

    over, kw, _ = CASES[case]
    return TreeWorker(src, WORKER, json.dumps([over, kw, store, scratch, label]))


def trajectory_row(res: dict) -> tuple[dict, dict]:
    """(statistics, event arrays) of one worker answer, the statistics by this tree's analysis."""
    from frontpile.analysis import default_prominence, trajectory_stats

    with np.load(res["file"]) as z:
        arr = {k: z[k] for k in z.files}
    os.unlink(res["file"])
    st = trajectory_stats(arr["u"], arr["F"], default_prominence(res["F0T"]), res["u_phase4"])
    s = res["summary"]
    row = {"F_max": st["F_max"], "F_s": st["F_s"], "F_S_traj": st["F_S_traj"], "n_peaks": st["n_peaks"],
           "n_peaks_phase4": st["n_peaks_phase4"], "F_mean_pN": s["F_mean_pN"], "A_mean_nm": s["A_mean_nm"],
           "F_mean_all": st["F_mean_all"], "n_events": s["n_events"], "n_breaks": s["n_breaks"],
           "n_attachments": s["n_attachments"], "u_phase4_nm": s["u_phase4_nm"], "F_end": float(arr["F"][-1]),
           "n_att_end": int(arr["n"][-1])}
    return row, arr


def divergence(a: dict, b: dict) -> dict:
    """Where two event logs part: the first event whose kind, spring or site differ (or the end of the
    shorter log), and the largest |F after| and |u| difference over the common prefix."""
    na, nb = len(a["ev_u"]), len(b["ev_u"])
    m = min(na, nb)
    same = ((a["ev_kind"][:m] == b["ev_kind"][:m]) & (a["ev_spring"][:m] == b["ev_spring"][:m])
            & (a["ev_site"][:m] == b["ev_site"][:m]))
    first = int(np.argmin(same)) if not same.all() else m
    k = first
    dF = float(np.max(np.abs(a["ev_F_after"][:k] - b["ev_F_after"][:k]))) if k else 0.0
    du = float(np.max(np.abs(a["ev_u"][:k] - b["ev_u"][:k]))) if k else 0.0
    identical = first == m and na == nb
    bitwise = identical and bool(np.array_equal(a["ev_u"], b["ev_u"]) and np.array_equal(a["F"], b["F"]))
    return {"identical_events": identical, "bitwise": bitwise, "first_divergent_event": None if identical else first,
            "events_a": na, "events_b": nb, "max_dF_before": dF, "max_du_before": du}


def z_tests(x, y) -> dict:
    """Means, paired and unpaired z of samples x, y (same seeds; pairs with a NaN dropped)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    n = int(x.size)
    out = {"n": n, "mean_a": float(x.mean()) if n else math.nan, "mean_b": float(y.mean()) if n else math.nan}
    d = x - y
    identical = bool(n and np.all(d == 0))
    if n < 2:
        return {**out, "identical": identical, "z_paired": 0.0 if identical else math.nan,
                "z_unpaired": 0.0 if identical else math.nan, "max_abs_diff": float(np.abs(d).max()) if n else math.nan}
    sd = float(d.std(ddof=1))
    if identical:
        zp = 0.0
    elif sd == 0:
        zp = math.copysign(math.inf, float(d.mean()))
    else:
        zp = float(d.mean() / (sd / math.sqrt(n)))
    se = math.sqrt(x.var(ddof=1) / n + y.var(ddof=1) / n)
    zu = 0.0 if identical or (se == 0 and x.mean() == y.mean()) else (
        float((x.mean() - y.mean()) / se) if se > 0 else math.copysign(math.inf, float(x.mean() - y.mean())))
    return {**out, "identical": identical, "z_paired": zp, "z_unpaired": zu, "max_abs_diff": float(np.abs(d).max())}


def measure(a: str, b: str, case: str, seeds: int, scratch: str, banded_seeds: int | None = None) -> list[dict]:
    """Run ``seeds`` seeds of ``case`` on A (dense), B dense and B banded (its first ``banded_seeds``
    seeds only, default all), in turn; z-test both comparisons."""
    from benchlib import log, machine

    m0 = machine()
    nb = seeds if banded_seeds is None else min(banded_seeds, seeds)

    names = {"A": (a, None), "B_dense": (b, "dense"), "B_banded": (b, "banded")}
    workers = {k: Worker(src, case, store, scratch, f"{case}_{k}") for k, (src, store) in names.items()
               if nb > 0 or k != "B_banded"}
    rows = {k: [] for k in names}
    div = {"A_vs_B": [], "dense_vs_banded": []}
    try:
        for seed in range(seeds):
            arrs = {}
            for k, w in workers.items():
                if k == "B_banded" and seed >= nb:
                    continue
                r, arrs[k] = trajectory_row(w.run(seed))
                rows[k].append(r)
            div["A_vs_B"].append({"seed": seed, **divergence(arrs["A"], arrs["B_dense"])})
            if "B_banded" in arrs:
                div["dense_vs_banded"].append({"seed": seed, **divergence(arrs["B_dense"], arrs["B_banded"])})
            log(f"  {case} seed {seed}: events " + ", ".join(f"{k} {rows[k][-1]['n_events']}" for k in arrs)
                + "; F_max " + " / ".join(f"{rows[k][-1]['F_max']:.3f}" for k in arrs))
    finally:
        for w in workers.values():
            w.close()
    out = []
    for comp, (ka, kb) in {"A_vs_B": ("A", "B_dense"), "dense_vs_banded": ("B_dense", "B_banded")}.items():
        if not rows[kb]:
            continue
        n = len(rows[kb])
        stats = {s: z_tests([r[s] for r in rows[ka][:n]], [r[s] for r in rows[kb]]) for s in STATS}
        out.append({"case": case, "comparison": comp, "seeds": n, "machine": m0, "params": CASES[case][0],
                    "simulate_kw": CASES[case][1], "stats": stats, "divergence": div[comp],
                    "samples": {ka: rows[ka][:n], kb: rows[kb]}})
    return out


#: a per-seed difference this small against the statistic's size is round-off, not a difference in
#: distribution (the paired z of such differences measures a deterministic round-off bias)
ROUNDOFF = 1e-9


def verdict(t: dict) -> str:
    """identical / round-off (every |diff| <= ROUNDOFF max(|mean|, 1)) / pass (|z| < 3) / **fail**."""
    if t["identical"]:
        return "identical"
    if t["max_abs_diff"] <= ROUNDOFF * max(abs(t["mean_a"]), abs(t["mean_b"]), 1.0):
        return "round-off"
    if t["n"] < 2:
        return "n < 2"
    ok = all(abs(t[k]) < 3 for k in ("z_paired", "z_unpaired") if not math.isnan(t[k]))
    return "pass" if ok else "**fail**"


def _fmt(v: float) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, float) and math.isinf(v):
        return "inf" if v > 0 else "-inf"
    a = abs(v)
    return f"{v:.3g}" if a and (a < 1e-2 or a >= 1e5) else f"{v:.4g}" if a < 100 else f"{v:.1f}"


def divergence_line(r: dict) -> str:
    """One sentence: how many seeds took the identical event sequence, where the others part."""
    d = r["divergence"]
    n_id = sum(x["identical_events"] for x in d)
    n_bit = sum(x["bitwise"] for x in d)
    parted = [x for x in d if not x["identical_events"]]
    s = (f"**{r['case']}, {r['comparison'].replace('_', ' ')}**: {n_id} of {len(d)} seeds took the identical "
         f"event sequence ({n_bit} also bit-identical in u and F)")
    same = [x for x in d if x["identical_events"]]
    if same:
        s += (f"; over those, the largest |F| difference at an event is "
              f"{max(x['max_dF_before'] for x in same):.2g} pN")
    if parted:
        first = sorted(x["first_divergent_event"] for x in parted)
        s += (f"; {len(parted)} parted, at event {first[0]} at the earliest (median {int(np.median(first))}; "
              f"largest |F| difference before: {max(x['max_dF_before'] for x in parted):.2g} pN, "
              f"|u| {max(x['max_du_before'] for x in parted):.2g} nm)")
    return s + "."


def markdown(out: list, a: str, b: str, elapsed: float) -> str:
    ms = [r["machine"] for r in out]
    m = ms[0]
    # cases merged from runs of different commits (--out, one case at a time) name each its own
    per_case = {r["case"]: (r["machine"]["git_commit"], r.get("b", b)) for r in out}
    if len(set(per_case.values())) == 1:
        (commit, bdir), = set(per_case.values())
        code = f"commit {commit}, numba {m['numba']}; the runs took {elapsed:.0f} s. A = {a} (dense store), B = {bdir}"
    else:
        code = (f"numba {m['numba']}; the runs took {elapsed:.0f} s. A = {a} (dense store); B and the commit per case: "
                + "; ".join(f"{c}: commit {cm}" + ("" if bd == f"commit {cm}" else f", B = {bd}")
                            + f" ({min(r['machine']['date'] for r in out if r['case'] == c)})"
                            for c, (cm, bd) in per_case.items()))
    lines = [f"Measured {min(x['date'] for x in ms)} to {max(x['date'] for x in ms)} on {m['cpu']} ({m['cores']} "
             f"cores, shared: load average {min(x['load_avg_at_start'] for x in ms):.1f}-"
             f"{max(x['load_avg_at_start'] for x in ms):.1f} at the cases' starts), {code}; every sample in a worker "
             "process of its tree, the statistics by this tree's analysis. Compared on the same seeds: "
             + ", ".join(dict.fromkeys(COMPARED[r["comparison"]] for r in out)) + ". Paired z = mean of the per-seed differences / its standard error "  # noqa: E501
             "('identical': every difference exactly 0, z = 0); unpaired z = (m_A - m_B) / sqrt(s_A^2 / n + "
             "s_B^2 / n); pass: |z| < 3. Statistics: F_max the record's largest force; Phase-4 peaks by "
             "`analysis.trajectory_stats` (prominence 0.1 F0T); F_mean, A_mean by `Trajectory.summary` "
             "(u >= L / 2; rows left out where no trajectory reaches it). Verdict: `identical`; `round-off` when "
             f"every per-seed |diff| <= {ROUNDOFF:g} max(|mean|, 1) (the same trajectory to round-off, whatever "
             "the paired z of those differences); else `pass` if both |z| < 3.", ""]
    for r in out:
        lines.append(divergence_line(r))
        lines.append("")
    lines += ["| case | comparison | seeds | statistic | mean A | mean B | paired z | unpaired z | max per-seed "
              "\\|diff\\| | verdict |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in out:
        for s, label in STATS.items():
            t = r["stats"][s]
            if t["n"] == 0:
                continue
            zp = "identical" if t["identical"] else _fmt(t["z_paired"])
            lines.append(f"| {r['case']} | {r['comparison'].replace('_', ' ')} | {t['n']} | {label} | "
                         f"{_fmt(t['mean_a'])} | {_fmt(t['mean_b'])} | {zp} | {_fmt(t['z_unpaired'])} | "
                         f"{_fmt(t['max_abs_diff'])} | {verdict(t)} |")
    return "\n".join(lines) + "\n"


def save(path: str, rows: list, a: str, b: str, elapsed: float) -> dict:
    """Merge ``rows`` into the JSON at ``path`` (rows of the same case replaced), atomically."""
    p = Path(path)
    old = json.loads(p.read_text()) if p.exists() else {"rows": [], "elapsed_s": 0.0}
    cases = {r["case"] for r in rows}
    kept = [{**r, "b": r.get("b", old.get("b", b))} for r in old["rows"] if r["case"] not in cases]
    data = {"a": a, "b": b, "elapsed_s": float(old.get("elapsed_s", 0.0)) + elapsed,
            "rows": kept + [{**r, "b": b} for r in rows]}
    tmp = p.with_suffix(".tmp")
    tmp.write_text(json.dumps(data, indent=1) + "\n")
    tmp.replace(p)
    return data


def main(argv=None):
    import time

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--a", help="src folder of A (the earlier engine), e.g. ../main/src; required unless --render")
    ap.add_argument("--b", default=str(HERE.parent / "src"), help="source dir of B (this tree's src)")
    ap.add_argument("--case", action="append", choices=sorted(CASES), help="default: all")
    ap.add_argument("--seeds", type=int, help="seeds 0..n-1 (default: the case's, 100 thin, 30 N = 1001)")
    ap.add_argument("--banded-seeds", type=int, help="the banded store on the first n seeds only (default: all)")
    ap.add_argument("--out", help="merge the results (with every sample) into this JSON, case by case")
    ap.add_argument("--render", help="no run: the table from this JSON (written by --out)")
    ap.add_argument("--md", action="store_true", help="write block bench:stats of benchmarks/bench_results.md")
    args = ap.parse_args(argv)
    sys.path.insert(0, str(HERE))
    if args.render:  # the z-tests again from the stored samples (the rule may have changed since)
        data = json.loads(Path(args.render).read_text())
        for r in data["rows"]:
            xa, xb = r["samples"].values()
            r["stats"] = {s: z_tests([x[s] for x in xa], [x[s] for x in xb]) for s in STATS}
    else:
        if not args.a:
            ap.error("--a is required (the src folder of the earlier engine), unless --render")
        from benchlib import tree_label

        la, lb = tree_label(args.a), tree_label(args.b)
        data = {"a": la, "b": lb, "elapsed_s": 0.0, "rows": []}
        with tempfile.TemporaryDirectory(prefix="bench_stats_") as scratch:
            for c in args.case or list(CASES):
                t0 = time.perf_counter()
                rows = measure(args.a, args.b, c, args.seeds or CASES[c][2], scratch, args.banded_seeds)
                el = time.perf_counter() - t0
                data = save(args.out, rows, la, lb, el) if args.out else {
                    **data, "elapsed_s": data["elapsed_s"] + el, "rows": data["rows"] + [{**r, "b": lb} for r in rows]}
    order = {c: i for i, c in enumerate(CASES)}
    rows = sorted(data["rows"], key=lambda r: (order[r["case"]], r["comparison"]))
    for tag, (comparison, title) in BLOCKS.items():
        part = [r for r in rows if r["comparison"] == comparison]
        if not part:
            continue
        md = markdown(part, data["a"], data["b"], data["elapsed_s"])
        print(md)
        if args.md:
            from benchlib import write_block

            write_block(md, tag, title)
    return rows


if __name__ == "__main__":
    main()
