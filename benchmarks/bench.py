"""Speed against error: the parts of the ``bench`` target, their tidy Parquet files, figures and report.

The Snakemake target runs each part as one job (workflow/rules/bench.smk, config ``bench:``):

    snakemake --profile profiles/local bench          # full (~22 min on 2 cores)
    snakemake --profile profiles/local bench --configfile config/bench_quick.yaml   # smoke run

Parts (each one job on one core; the time-step and engine parts interleave their schemes seed by
seed, so that load changes hit all alike; costs are CPU seconds, :func:`benchlib.timed`):

==========  ============================================  ==========================================
part        tables (``bench.outdir``)                     module
==========  ============================================  ==========================================
accuracy    accuracy.parquet, accuracy_families.parquet   :mod:`bench_accuracy`
dt          dt_study.parquet, dt_summary.parquet,         :mod:`bench_dt`
            dt_fits.parquet
engines     engines.parquet, engines_summary.parquet,     :mod:`bench_engines`
            numba.parquet
scaling     scaling.parquet, scaling_fits.parquet         :mod:`bench_engines`
==========  ============================================  ==========================================

then ``figures/{accuracy,dt_study,scaling}.{png,pdf}`` (:mod:`bench_plots`) and ``bench.md``.

``python benchmarks/bench.py readme [results/bench]`` writes the measured tables of ``bench.md`` to
benchmarks/bench_results.md (committed), then ``make docs`` copies them into docs/benchmarks.md's
``<!-- bench:... -->`` blocks (the one copy readers see).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_accuracy  # noqa: E402
import bench_dt  # noqa: E402
import bench_engines  # noqa: E402
import bench_plots  # noqa: E402
import pandas as pd  # noqa: E402
from benchlib import ROOT, log, machine, write_table  # noqa: E402

from frontpile.io import write_text_atomic  # noqa: E402

__all__ = ["PARTS", "run_part", "make_figures", "report", "main"]

#: the tables each part writes (file stems under bench.outdir)
PARTS = {
    "accuracy": ("accuracy", "accuracy_families"),
    "dt": ("dt_study", "dt_summary", "dt_fits"),
    "engines": ("engines", "engines_summary", "numba"),
    "scaling": ("scaling", "scaling_fits"),
}
FIGURES = ("accuracy", "dt_study", "scaling")


def _point(params: dict, u_max: float) -> str:
    from frontpile import make_params

    p = make_params(params)
    return (f"L = {p.L / p.d:g} d, H = {p.H / p.d:g} d, k_on0 d/V = {p.k_on0 * p.d / p.V:g}, "
            f"{p.coupling} {p.element} r = {p.refine}, u_max = {u_max:g} L")


def run_part(part: str, bench: dict, model: dict, out: dict) -> dict:
    """Measure one part and write its tables; ``out`` maps each stem of PARTS[part] to a path."""
    from threadpoolctl import threadpool_limits

    m = machine()
    t0 = time.perf_counter()
    cfg = bench[part if part != "dt" else "dt_study"]
    with threadpool_limits(1):
        if part == "accuracy":
            raw = bench_accuracy.run_accuracy(cfg, model)
            tables = dict(zip(PARTS[part], bench_accuracy.summarise_accuracy(raw, cfg)))
        elif part == "dt":
            raw = bench_dt.run_dt_study(cfg, model)
            summ = bench_dt.summarise_dt(raw, cfg)
            tables = {"dt_study": raw, "dt_summary": summ, "dt_fits": bench_dt.fit_dt_bias(summ, cfg)}
        elif part == "engines":
            raw = bench_engines.run_engines(cfg, model)
            tables = {"engines": raw, "engines_summary": bench_engines.summarise_engines(raw),
                      "numba": bench_engines.numba_vs_interpreted() if cfg.get("numba", True) else pd.DataFrame(
                          {"mode": pd.Series(dtype=str), "wall_s": pd.Series(dtype=float),
                           "events": pd.Series(dtype=int)})}
        elif part == "scaling":
            raw = bench_engines.run_scaling(cfg, model)
            tables = {"scaling": raw, "scaling_fits": bench_engines.fit_scaling(raw)}
        else:
            raise ValueError(f"unknown part {part!r} (known: {', '.join(PARTS)})")
    elapsed = time.perf_counter() - t0
    m["load_avg_at_end"] = __import__("os").getloadavg()[0]
    point = _point({**model, **cfg["params"]}, cfg["u_max"]) if "params" in cfg and "u_max" in cfg else ""
    for stem, df in tables.items():
        write_table(df, out[stem], machine=m, part=part, config=cfg, model=model, elapsed_s=elapsed, point=point)
    log(f"bench part {part}: {elapsed:.0f} s")
    return tables


def _read(path):
    from frontpile.io import read_parquet_metadata

    return pd.read_parquet(path), {k: (json.loads(v) if k in ("machine", "config", "model") else v)
                                   for k, v in read_parquet_metadata(path).items()}


def make_figures(files: dict, out: dict, plot: dict | None = None) -> None:
    """files: stem -> Parquet path (every table of PARTS); out: f"{figure}_{png|pdf}" -> path."""
    acc, _ = _read(files["accuracy"])
    bench_plots.plot_accuracy(acc, out["accuracy_png"], out["accuracy_pdf"], plot)
    summ, _ = _read(files["dt_summary"])
    fits, _ = _read(files["dt_fits"])
    bench_plots.plot_dt(summ, fits, out["dt_study_png"], out["dt_study_pdf"], plot)
    sc, _ = _read(files["scaling"])
    scf, _ = _read(files["scaling_fits"])
    eng, _ = _read(files["engines"])
    bench_plots.plot_scaling(sc, scf, eng, out["scaling_png"], out["scaling_pdf"], plot)


def _machine_line(m: dict, elapsed, meta) -> str:
    return (f"Measured {m['date']} on {m['cpu']} ({m['cores']} cores; load average {m['load_avg_at_start']:.2f} at "
            f"start, {m.get('load_avg_at_end', float('nan')):.2f} at end), one core per job (times: CPU time of "
            f"that core), frontpile {m['frontpile']}, numpy {m['numpy']}, numba {m['numba']}; this part took "
            f"{float(elapsed):.0f} s.")


TITLES = {"bench:accuracy": "Deterministic accuracy (F_0 against mesh resolution)",
          "bench:dt": "Time-step accuracy in distribution (stepped against exact)",
          "bench:engines": "Engines side by side, cost against interface size"}
#: block -> the parts whose tables it reads
BLOCK_PARTS = {"bench:accuracy": ("accuracy",), "bench:dt": ("dt",), "bench:engines": ("engines", "scaling")}


def report(files: dict, tags=tuple(TITLES)) -> dict:
    """Markdown blocks (README tags -> text) of the blocks ``tags``, and the whole report of them under
    key 'all'."""
    blocks, metas = {}, []
    if "bench:accuracy" in tags:
        acc, ma = _read(files["accuracy"])
        fams, _ = _read(files["accuracy_families"])
        metas.append(ma)
        blocks["bench:accuracy"] = (_machine_line(ma["machine"], ma["elapsed_s"], ma) + " k_on0 = 0, threshold "
                                    "breaking, exact engine, plane stress; cost = CPU time of one core for the "
                                    "operator build (no cache) + trajectory.\n\n"
                                    + bench_accuracy.markdown_accuracy(acc, fams, ma["config"]))
    if "bench:dt" in tags:
        dts, md_ = _read(files["dt_summary"])
        dfit, _ = _read(files["dt_fits"])
        metas.append(md_)
        blocks["bench:dt"] = (_machine_line(md_["machine"], md_["elapsed_s"], md_) + "\n\n"
                              + bench_dt.markdown_dt(dts, dfit, md_["config"], md_["point"]))
    if "bench:engines" in tags:
        es, me = _read(files["engines_summary"])
        nb, _ = _read(files["numba"])
        sc, ms = _read(files["scaling"])
        scf, _ = _read(files["scaling_fits"])
        metas += [me, ms]
        blocks["bench:engines"] = (_machine_line(me["machine"], me["elapsed_s"], me) + "\n\n"
                                   + bench_engines.markdown_engines(es, me["point"], nb if len(nb) else None) + "\n"
                                   + _machine_line(ms["machine"], ms["elapsed_s"], ms) + "\n\n"
                                   + bench_engines.markdown_scaling(sc, scf))
    total = sum(float(x["elapsed_s"]) for x in metas)
    text = [f"# Speed against error (frontpile bench)\n\nSum of the parts' measuring time: {total / 60:.1f} min.\n"]
    for tag, md in blocks.items():
        text += [f"## {TITLES[tag]}\n", md]
    blocks["all"] = "\n".join(text)
    return blocks


HEAD = ("# Speed against error (frontpile bench)\n\nEach section comes from its own run, named in it (machine, "
        "date, load, duration).\n")


def replace_sections(text: str, blocks: dict) -> str:
    """``text`` (benchmarks/bench_results.md) with the body of each ``## TITLES[tag]`` section replaced
    by ``blocks[tag]`` (appended if missing); every other section is kept as it was."""
    lines = text.rstrip("\n").split("\n")
    first = next((t for t, line in enumerate(lines) if line.startswith("## ")), len(lines))
    lines[:first] = HEAD.split("\n")  # the sections come from different runs: no sum of their times
    for tag, md in blocks.items():
        head = f"## {TITLES[tag]}"
        body = ["", md.rstrip("\n"), ""]
        if head in lines:
            i = lines.index(head)
            j = next((t for t in range(i + 1, len(lines)) if lines[t].startswith("## ")), len(lines))
            lines[i + 1:j] = body
        else:
            lines += ["", head] + body
    return "\n".join(lines).rstrip("\n") + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description="write the bench report to benchmarks/bench_results.md (then: make docs)")
    ap.add_argument("command", choices=["readme"])
    ap.add_argument("dir", nargs="?", default=str(ROOT / "results" / "bench"))
    ap.add_argument("--part", action="append", choices=sorted({p for ps in BLOCK_PARTS.values() for p in ps}),
                    help="only the blocks of this part (engines: also needs scaling); default: every block")
    a = ap.parse_args(argv)
    d = Path(a.dir)
    files = {stem: d / f"{stem}.parquet" for stems in PARTS.values() for stem in stems}
    tags = [t for t, ps in BLOCK_PARTS.items() if not a.part or set(ps) & set(a.part)]
    missing = sorted({str(files[stem]) for t in tags for part in BLOCK_PARTS[t] for stem in PARTS[part]
                      if not files[stem].exists()})
    if missing:
        raise SystemExit(f"bench.py readme: missing bench table(s) {', '.join(missing)} (run that part first)")
    blocks = report(files, tags)
    out = ROOT / "benchmarks" / "bench_results.md"
    old = out.read_text(encoding="utf-8") if out.exists() else blocks["all"]
    # only this report's sections change: bench_ab.py, bench_stats.py ... keep theirs
    write_text_atomic(replace_sections(old, {t: blocks[t] for t in tags}), out)
    print(blocks["all"])
    log(f"wrote {', '.join(tags)} into {out.relative_to(ROOT)}; `make docs` copies them into docs/benchmarks.md")


if __name__ == "__main__":
    main()
