"""Fit the constants of the stores' cost model (:mod:`frontpile.operators.cost_model`) to the bench
measurements it rests on, and write them to ``src/frontpile/operators/cost_model.json``.

    python benchmarks/fit_cost_model.py           # refit and write the data file
    python benchmarks/fit_cost_model.py --check   # exit 1 (naming the constants) if it differs from the refit

Sources, all committed: ``benchmarks/crossover.jsonl`` (``bench_crossover.py``: cost per event,
set-up and peak memory of each store on thin strips), ``benchmarks/stats.json`` (``bench_stats.py``:
the events of the thin default) and the *cost against interface size* table of
``benchmarks/bench_results.md`` (``bench.py``'s engines part: thick against thin strips).  The fit's
choices and safety margins are :data:`PARAMETERS`, written into the data file beside the constants;
a change of either is a deliberate refit (``tests/test_cost_model.py`` fails until the data file is
rewritten, and the commit says which points of the configs change store).
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
CROSSOVER = HERE / "crossover.jsonl"
STATS = HERE / "stats.json"
BENCH_RESULTS = HERE / "bench_results.md"
OUT = ROOT / "src" / "frontpile" / "operators" / "cost_model.json"
DIGITS = 4  # significant digits kept in the data file

#: The fit's stated choices.  Fitted costs are multiplied by ``cost_margin``; the memory constants
#: are the upper envelope of every measured peak (every row, not only the last per cell).
PARAMETERS = {
    # crossover cells fitted for cost per event and set-up: load average at the worker's start at most
    # this (the last row per size and store; cells measured on a loaded machine are left out)
    "quiet_load": 2.0,
    # the dense cost per event is a n_b^2 + b n_b (least squares, relative) up to this size; beyond it
    # (the inverse outgrows the caches) a power law from there to the largest fitted dense cell
    "dense_big_L_d": 4000,
    # every fitted cost per event and set-up times this (1: as measured)
    "cost_margin": 1.0,
    # cells below this many n_f (w + 1) (banded) or n_b^2 (dense) do not enter the memory slopes
    # (there the process's base memory dominates the peak)
    "memory_min_size": 1.0e6,
    # a saved dense operator is read at this rate (bytes per second; 8 n_b^2 bytes)
    "disk_bytes_per_s": 1.0e8,
    # the event rate's growth with L and the Bell rate per spring: from a paper run's stats tables
    # (core-s per trajectory of the size-law scenes), not from committed bench data, so taken as given
    "events_L_exp": 0.19,
    "events_bell_per_n": 0.375,
    # k_on0 d / V of the bench's strips (bench_stats' thin default): the event rate's calibration point
    "events_x0": 0.6,
    # runtime request = safety x attempt x predicted seconds, at least runtime_floor_min x attempt;
    # job_start_s: a job's start-up before its first trajectory
    "safety": 3.0,
    "runtime_floor_min": 5,
    "job_start_s": 10.0,
    # memory request = mem_margin x predicted peak, at least mem_floor_mb; a dense operator job also
    # at least mem_mesh_mb + mem_mb_per_node per mesh node (the layered condensation of tall strips)
    "mem_margin": 1.3,
    "mem_floor_mb": 1000,
    "mem_mesh_mb": 500.0,
    "mem_mb_per_node": 0.03,
    # auto leaves the dense store only where the banded one saves at least this many seconds and
    # this fraction of the dense run's predicted cost (a change of store gives a point a new operator
    # file and re-runs its results, which a saving within the model's error does not pay for)
    "auto_min_saving_s": 60.0,
    "auto_min_saving_frac": 0.25,
}


def _round(x: float) -> float:
    return float(f"{x:.{DIGITS}g}")


def crossover_rows(path: Path | None = None) -> list[dict]:
    """Every row of the crossover measurements (default :data:`CROSSOVER`), in the order measured."""
    text = (CROSSOVER if path is None else path).read_text()
    return [json.loads(line) for line in text.splitlines() if line.strip()]


def last_cells(rows: list[dict]) -> dict:
    """{(L / d, store): row}: the last row per size and store (as bench_crossover.py renders them)."""
    return {(r["L_d"], r["solver"]): r for r in rows}


def markdown_table(text: str, heading: str) -> list[dict]:
    """The rows (header -> cell) of the first Markdown table after the line starting ``heading``."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(heading))
    rows, header = [], None
    for line in lines[start + 1:]:
        if not line.startswith("|"):
            if header is not None:
                break
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if header is None:
            header = cells
        elif not re.fullmatch(r"-+", cells[0]):
            rows.append(dict(zip(header, cells)))
    return rows


def _lstsq_rel(xs, ys):
    """a, b minimising sum ((a x^2 + b x) / y - 1)^2."""
    s11 = sum((x * x / y) ** 2 for x, y in zip(xs, ys))
    s12 = sum((x * x / y) * (x / y) for x, y in zip(xs, ys))
    s22 = sum((x / y) ** 2 for x, y in zip(xs, ys))
    r1 = sum(x * x / y for x, y in zip(xs, ys))
    r2 = sum(x / y for x, y in zip(xs, ys))
    det = s11 * s22 - s12 * s12
    return (r1 * s22 - r2 * s12) / det, (s11 * r2 - s12 * r1) / det


def _loglog_slope(xs, ys):
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def _fit_crossover(rows: list[dict], P: dict) -> dict:
    m = P["cost_margin"]
    cells = last_cells(rows)
    quiet = {k: r for k, r in cells.items() if r["load_avg_at_start"] <= P["quiet_load"]}
    dense = sorted((r for (_, s), r in quiet.items() if s == "dense"), key=lambda r: r["n_dof"])
    band = [r for (_, s), r in quiet.items() if s == "banded"]
    big_nb = 2 * P["dense_big_L_d"]  # n_b = 2 L / d on the thin strips the bench measures
    small = [r for r in dense if r["n_dof"] <= big_nb]
    a, b = _lstsq_rel([r["n_dof"] for r in small], [r["ms_per_event_cpu"] * 1e-3 for r in small])
    big_s = a * big_nb ** 2 + b * big_nb
    top = dense[-1]
    nw = lambda r: r["n_dof"] * (r["w"] + 1)  # noqa: E731
    every_dense = [r for r in rows if r["solver"] == "dense"]  # memory: every measured peak
    every_band = [r for r in rows if r["solver"] == "banded"]
    base_mb = min(r["peak_rss_mb"] for r in rows)
    return {
        "DENSE_S_PER_NB2": m * a,
        "POOL_S_PER_NB": m * b,
        "DENSE_BIG_NB": big_nb,
        "DENSE_BIG_S": m * big_s,
        "DENSE_BIG_EXP": math.log(top["ms_per_event_cpu"] * 1e-3 / big_s) / math.log(top["n_dof"] / big_nb),
        "BAND_S_PER_NW": m * sum(r["ms_per_event_cpu"] * 1e-3 / nw(r) for r in band) / len(band),
        # set-up: the condensation as a power law of n_b (log-log least squares), scaled at the largest cell
        "DENSE_COND_EXP": _loglog_slope([r["n_dof"] for r in dense], [r["build_cpu_s"] for r in dense]),
        "DENSE_COND_NB": top["n_dof"],
        "DENSE_COND_S": m * top["build_cpu_s"],
        "DENSE_COND_MIN_S": m * min(r["build_cpu_s"] for (_, s), r in cells.items() if s == "dense"),
        "BAND_SETUP_S_PER_NW": m * sum(r["build_cpu_s"] / nw(r) for r in band) / len(band),
        "BAND_SETUP_MIN_S": m * min(r["build_cpu_s"] for (_, s), r in cells.items() if s == "banded"),
        # memory: the smallest peak is the process's base; the stores' bytes the envelope above it
        "MEM_BASE_MB": base_mb,
        "DENSE_BYTES_PER_NB2": max((r["peak_rss_mb"] - base_mb) * 1e6 / r["n_dof"] ** 2 for r in every_dense
                                   if r["n_dof"] ** 2 >= P["memory_min_size"]),
        "BAND_BYTES_PER_NW": max((r["peak_rss_mb"] - base_mb) * 1e6 / nw(r) for r in every_band
                                 if nw(r) >= P["memory_min_size"]),
    }


def _fit_engines(text: str, P: dict) -> dict:
    """Thick against thin strips (H = 100 d against 10 d) at the table's sizes."""
    rows = markdown_table(text, "**Cost against interface size**")
    by = {(int(r["H/d"]), int(r["L/d"])): r for r in rows}
    Ls = sorted({L for _, L in by})
    H_lo, H_hi = min(h for h, _ in by), max(h for h, _ in by)
    ratio_H = math.log(H_hi / H_lo)
    top = Ls[-1]
    rate = lambda r: float(r["events"]) / float(r["sliding (d)"])  # noqa: E731
    big = [L for L in Ls if int(by[(H_lo, L)]["interface DOFs"]) >= 2000]  # sizes past the start-up's events
    return {
        "DENSE_COND_H_EXP": math.log(float(by[(H_hi, top)]["operator build (s)"])
                                     / float(by[(H_lo, top)]["operator build (s)"])) / ratio_H,
        "DENSE_INV_S_PER_NB3": P["cost_margin"] * max(
            float(by[(h, top)]["initial factorisation (s)"]) / int(by[(h, top)]["interface DOFs"]) ** 3
            for h in (H_lo, H_hi)),
        "EVENTS_H_EXP": max(math.log(rate(by[(H_hi, L)]) / rate(by[(H_lo, L)])) for L in big) / ratio_H,
    }


def _fit_events(stats: dict) -> dict:
    """Events per d of sliding of the thin default (bench_stats: N = L / d + 1 springs, u_max = 1.4 L)."""
    row = next(r for r in stats["rows"] if r["case"] == "thin" and r["comparison"] == "dense_vs_banded")
    L_d = row["params"]["L"] / 10.0  # d = 10 nm
    u_d = row["simulate_kw"].get("u_max", 1.4 * row["params"]["L"]) / 10.0
    return {"EVENTS_PER_D": (row["stats"]["n_events"]["mean_b"] - (L_d + 1)) / u_d}


def fit(parameters: dict | None = None) -> dict:
    """The data file's content: the parameters and the constants they and the measurements give."""
    P = dict(PARAMETERS if parameters is None else parameters)
    c = {**_fit_crossover(crossover_rows(), P), **_fit_engines(BENCH_RESULTS.read_text(encoding="utf-8"), P),
         **_fit_events(json.loads(STATS.read_text()))}
    c["DENSE_LOAD_S_PER_NB2"] = 8.0 / P["disk_bytes_per_s"]
    c.update({"EVENTS_L_EXP": P["events_L_exp"], "EVENTS_BELL_PER_N": P["events_bell_per_n"],
              "EVENTS_X0": P["events_x0"], "SAFETY": P["safety"], "RUNTIME_FLOOR_MIN": P["runtime_floor_min"],
              "JOB_START_S": P["job_start_s"], "MEM_MARGIN": P["mem_margin"], "MEM_FLOOR_MB": P["mem_floor_mb"],
              "MEM_MESH_MB": P["mem_mesh_mb"], "MEM_MB_PER_NODE": P["mem_mb_per_node"],
              "AUTO_MIN_SAVING_S": P["auto_min_saving_s"], "AUTO_MIN_SAVING_FRAC": P["auto_min_saving_frac"]})
    consts = {k: (v if isinstance(v, int) else _round(v)) for k, v in sorted(c.items())}
    return {"written_by": "benchmarks/fit_cost_model.py", "parameters": P, "constants": consts}


def differences(committed: dict, refit: dict) -> list[str]:
    """One line per constant or parameter whose committed value differs from the refit."""
    out = []
    for part in ("parameters", "constants"):
        a, b = committed.get(part, {}), refit[part]
        out += [f"{part}.{k}: committed {a.get(k)!r}, refit {b.get(k)!r}" for k in sorted(set(a) | set(b))
                if a.get(k) != b.get(k)]
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="compare the committed data file with the refit")
    a = ap.parse_args(argv)
    new = fit()
    if a.check:
        diff = differences(json.loads(OUT.read_text()), new)
        for line in diff:
            print(line, file=sys.stderr)
        return 1 if diff else 0
    tmp = OUT.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(new, indent=1) + "\n")
    tmp.replace(OUT)
    print(f"wrote {OUT.relative_to(ROOT)}: {len(new['constants'])} constants")
    return 0


if __name__ == "__main__":
    sys.exit(main())
