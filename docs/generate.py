"""Regenerate the generated blocks of README.md and docs/*.md: ``make docs``.

A generated block sits between two markers and is rewritten whole; everything outside the markers
is prose that people edit::

    <!-- NAME -->
    ...generated...
    <!-- /NAME -->

(the parameter table keeps the markers of :data:`frontpile.cli.README_BEGIN` / ``README_END``).

========================  ==========================================  =====================
block                     source                                      page
========================  ==========================================  =====================
parameter table           :data:`frontpile.params.PARAMETERS`         README.md
``solver:model``,         :mod:`frontpile.operators.cost_model`, the plan of        docs/benchmarks.md,
``cluster:requests``,     config/config.yaml (:mod:`frontpile.plan`)  docs/cluster.md
``cluster:jobs``,         (jobs: config/quick.yaml, profiles/slurm;
``cluster:memory``        memory: predicted_memory_mb)
``bench:accuracy``,       the sections of benchmarks/bench_results.md docs/benchmarks.md
``bench:dt``,             (written by ``python benchmarks/bench.py
``bench:engines``,        readme`` after ``make bench``; bench:ab,
``bench:stats``,          bench:stats, bench:drift ... by their own
``bench:drift``, ...      benchmarks/bench_*.py ``--md``)
``bench:ideas``,          the same file, and the frozen tables of       docs/design-notes.md
``bench:stats_ab``,       earlier engines in
``notes:*``               benchmarks/design_measurements.md
``setup:costs``           benchmarks/costs.json (written by             README.md
                          ``python benchmarks/bench_costs.py -- CMD``)
``mutation:score``,       benchmarks/mutation.json (written by          docs/testing.md
``mutation:equivalent``   ``python benchmarks/mutation.py``) and
                          benchmarks/mutation_equivalent.yaml
``findings:*``            a paper run's results/ (``--results``):     docs/findings.md,
                          paper_check.csv (the claims ledger),        README.md (tally)
                          paper_context.csv, data/summary, figures/
``claims:*``              the run's paper_check.csv and the registry  docs/claims.md
                          config/claims.yaml
docs/img/fig1.png         results/figures/fig1.png, downscaled        README.md
docs/img/strip.png,       docs/pictures.py (the trajectory picture    docs/model.md
docs/img/trajectory.png   simulates the thin default: seconds)
========================  ==========================================  =====================

The first two sources are committed, so ``tests/test_docs.py`` checks those blocks against them.
results/ is not committed: without ``<results>/paper_check.csv`` the findings blocks and the
picture are left as they are (and the script says so).

This tool lives in docs/ beside the pages it writes: it is neither part of the installed package
(nothing in ``frontpile`` needs it) nor a Snakemake script (no rule runs it).

Usage: ``python docs/generate.py [--results DIR] [--check] [--no-pictures]``; ``--check`` writes nothing
and exits with status 1 if a block would change; without it the pictures are redrawn too.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
BENCHMARKS = ROOT / "benchmarks"
sys.path.insert(0, str(HERE))

import findings  # noqa: E402
import findings_claims  # noqa: E402
import findings_size  # noqa: E402

__all__ = ["BENCH_SECTIONS", "NOTES_SECTIONS", "DESIGN_SECTIONS", "CLUSTER_SECTIONS", "costs_block", "mutation_blocks",
           "replace_block",
           "read_blocks", "parameter_block", "bench_blocks", "expected", "regenerate", "copy_figure", "main"]

#: bench block name -> the start of its section heading in benchmarks/bench_results.md
BENCH_SECTIONS = {
    "bench:accuracy": "Deterministic accuracy",
    "bench:dt": "Time-step accuracy",
    "bench:engines": "Engines side by side",
    "bench:breakdown": "Cost per event, step by step (",
    "bench:crossover": "Dense against banded store",
}
#: blocks of docs/design-notes.md from benchmarks/bench_results.md (current tables that measure a kept or
#: dropped idea: the engine against an earlier tree, the stores' agreement, the counts behind two ideas)
NOTES_SECTIONS = {
    "bench:ab": "Engine A/B, interleaved",
    "bench:stats": "Dense and banded store in distribution",
    "bench:drift": "Drift over 10^6 events",
    "bench:ideas": "Two ideas measured and dropped",
    "bench:stats_ab": "The engine against an earlier tree",
}
#: blocks of docs/cluster.md from benchmarks/bench_results.md (what a job pays on a full node)
CLUSTER_SECTIONS = {
    "bench:shared": "A job alone against a full node",
}
#: blocks of docs/design-notes.md from benchmarks/design_measurements.md (tables of earlier engines, frozen)
DESIGN_SECTIONS = {
    "notes:breakdown_fixed_costs": "Cost per event, step by step, with the fixed costs per window cut",
    "notes:breakdown_columns": "Cost per event, step by step, with columns eight terms per pass",
    "notes:breakdown_pool": "Cost per event, step by step, with one pool row per detached spring",
    "notes:breakdown_dsymv": "Cost per event, step by step, with the refinement by dsymv",
}
BENCH_RESULTS = ROOT / "benchmarks" / "bench_results.md"
DESIGN_RESULTS = ROOT / "benchmarks" / "design_measurements.md"
COSTS = ROOT / "benchmarks" / "costs.json"
PAPER_CONFIG = ROOT / "config" / "config.yaml"
QUICK_CONFIG = ROOT / "config" / "quick.yaml"
SLURM_PROFILE = ROOT / "profiles" / "slurm" / "config.yaml"
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
FIGURE = ("figures/fig1.png", HERE / "img" / "fig1.png")
FIGURE_WIDTH_PX = 900
#: the paper run's slope-against-window figure, for docs/findings.md's window section
WINDOW_FIGURE = ("figures/slope_window.png", HERE / "img" / "slope_window.png")
_BLOCK = re.compile(r"<!-- (?P<name>[a-z_]+:[a-z_0-9]+) -->\n(?P<body>.*?)<!-- /(?P=name) -->", re.S)


def replace_block(text: str, name: str, body: str, where: str = "text") -> str:
    """``text`` with the block ``name`` replaced by ``body``; ValueError if its markers are missing."""
    from frontpile import cli

    if name == "parameters":
        begin, end = cli.README_BEGIN, cli.README_END
    else:
        begin, end = f"<!-- {name} -->", f"<!-- /{name} -->"
    if text.count(begin) != 1 or text.count(end) != 1 or text.index(begin) > text.index(end):
        raise ValueError(f"{where}: needs exactly one block {begin} ... {end}")
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    return f"{head}{begin}\n{body.strip(chr(10))}\n{end}{tail}"


def read_blocks(text: str) -> dict[str, str]:
    """Every generated block of ``text``: name -> body (the parameter table under 'parameters')."""
    from frontpile import cli

    out = {m["name"]: m["body"].strip("\n") for m in _BLOCK.finditer(text)}
    if cli.README_BEGIN in text and cli.README_END in text:
        out["parameters"] = text.split(cli.README_BEGIN, 1)[1].split(cli.README_END, 1)[0].strip("\n")
    return out


def parameter_block() -> str:
    """The parameter table, from :data:`frontpile.params.PARAMETERS`."""
    from frontpile.cli import params_table

    return params_table(markdown=True)


def bench_blocks(path: Path = BENCH_RESULTS, wanted: dict[str, str] | None = None) -> dict[str, str]:
    """The bench blocks: the body of each ``## `` section of benchmarks/bench_results.md (``wanted``:
    block name -> the start of its section's heading; default :data:`BENCH_SECTIONS`)."""
    text = Path(path).read_text(encoding="utf-8")
    sections = {}
    for part in re.split(r"^## ", text, flags=re.M)[1:]:
        title, _, body = part.partition("\n")
        # the writers of some sections keep their own <!-- name --> markers there: not copied
        body = "\n".join(line for line in body.splitlines() if not re.fullmatch(r"<!-- /?[\w:-]+ -->", line))
        sections[title.strip()] = body.strip("\n")
    out = {}
    for name, start in (BENCH_SECTIONS if wanted is None else wanted).items():
        hits = [body for title, body in sections.items() if title.startswith(start)]
        if len(hits) != 1:
            raise ValueError(f"{path}: needs one section '## {start}...' for block {name}, found {len(hits)}")
        out[name] = hits[0]
    return out


#: strip heights (in d) and interface sizes (in d) of the cost-model table, and the memory it assumes
MODEL_H_D, MODEL_L_D, MODEL_MEM_GIB = (10, 100), (150, 500, 1000, 2000, 3000, 5000, 10000), 24


def solver_model_block() -> str:
    """What :mod:`frontpile.operators.cost_model`'s cost model predicts per store, thin and thick (code, not a run)."""
    import os

    from frontpile import make_params
    from frontpile.operators import cost_model as solver

    lines = [f"Predicted by `frontpile.operators.cost_model` (its constants, fitted to the crossover table above) for a "
             f"{MODEL_MEM_GIB} GiB machine, k_on0 d/V = 0.6, node Q4; dense memory = "
             f"`DENSE_BYTES_PER_NB2` n_b^2, the band factor 8 n_f (w + 1) bytes; `auto` is what "
             "`choose_store` picks for one trajectory to u = 1.4 L from scratch (the whole cost: set-up + "
             "events x cost per event).", "",
             "| H / d | L / d | n_b | dense memory (GB) | dense ms / event | n_f | w | band factor (MB) | "
             "banded ms / event | auto |", "|---" * 10 + "|"]
    old = os.environ.get("FRONTPILE_MEM_BYTES")
    os.environ["FRONTPILE_MEM_BYTES"] = str(MODEL_MEM_GIB * 2**30)
    try:
        for H in MODEL_H_D:
            for L in MODEL_L_D:
                p = make_params({"L": 10.0 * L, "H": 10.0 * H, "d": 10.0})
                n_b, n_f, w = solver.system_shape(p)
                dense, band = solver.predicted_cost(p)
                lines.append(f"| {H} | {L} | {n_b:.0f} | {solver.DENSE_BYTES_PER_NB2 * n_b * n_b / 1e9:.2f} | "
                             f"{dense * 1e3:.3g} | {n_f:.0f} | {w} | {8 * n_f * (w + 1) / 1e6:.0f} | {band * 1e3:.3g} | "
                             f"{solver.choose_store(p, 'exact', 'auto', cached=False)} |")
    finally:
        if old is None:
            os.environ.pop("FRONTPILE_MEM_BYTES")
        else:
            os.environ["FRONTPILE_MEM_BYTES"] = old
    return "\n".join(lines)


#: the commands whose cost "Before you start" states, in its order
COST_COMMANDS = ("make venv", "make test", "make quick", "make paper", "make extended", "make bench")


def costs_block(path: Path = COSTS) -> str:
    """README's table of what each command costs: wall time and disk added to the checkout, as
    ``benchmarks/bench_costs.py`` measured them (a command not measured yet says how to measure it)."""
    import json

    data = json.loads(Path(path).read_text(encoding="utf-8")) if Path(path).exists() else {}
    runs = data.get("runs", {})
    lines = ["| command | wall time | disk added to the checkout | measured |", "|---|---|---|---|"]
    for cmd in dict.fromkeys((*COST_COMMANDS, *runs)):
        r = runs.get(cmd)
        if r is None:
            lines.append(f"| `{cmd}` | not measured yet | - | `python benchmarks/bench_costs.py -- {cmd}` |")
            continue
        m, s = divmod(round(r["wall_s"]), 60)
        h, m = divmod(m, 60)
        wall = f"{h} h {m:02d} min" if h else f"{m} min {s:02d} s" if m else f"{s} s"
        lines.append(f"| `{cmd}` | {wall} | {r['disk_added_bytes'] / 1e6:,.0f} MB | {r['date']}, {r['cpu']} "
                     f"({r['cores']} cores), commit {r['git_commit']}, {r['state']} |")
    return "\n".join(lines)


def mutation_blocks() -> dict[str, str]:
    """docs/testing.md's mutation score per module and its equivalent mutants (``benchmarks/mutation.py``)."""
    sys.path.insert(0, str(BENCHMARKS))  # this checkout's, wherever ROOT points (the tests write copies)
    import mutation

    return {"mutation:score": mutation.markdown(), "mutation:equivalent": mutation.equivalent_block()}


#: simulate and operator jobs of the paper run listed in docs/cluster.md's request block
CLUSTER_TOP_JOBS = 8


def _paper_plan(*overlays: Path):
    """The plan of config/config.yaml (with ``overlays`` merged on top as Snakemake's ``--configfile``
    does) as a fresh results tree has it (no operator built yet), on the cost model's 24 GiB machine,
    with the schema's defaults."""
    import os
    import tempfile

    import yaml
    from snakemake.utils import update_config, validate

    from frontpile.plan import make_plan

    cfg = yaml.safe_load(PAPER_CONFIG.read_text())
    for f in overlays:
        update_config(cfg, yaml.safe_load(Path(f).read_text()))
    validate(cfg, str(SCHEMA))
    old_env, old_cwd = os.environ.get("FRONTPILE_MEM_BYTES"), os.getcwd()
    os.environ["FRONTPILE_MEM_BYTES"] = str(MODEL_MEM_GIB * 2**30)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            os.chdir(tmp)
            return make_plan(cfg)
    finally:
        os.chdir(old_cwd)
        if old_env is None:
            os.environ.pop("FRONTPILE_MEM_BYTES")
        else:
            os.environ["FRONTPILE_MEM_BYTES"] = old_env


def cluster_requests_block() -> str:
    """The runtime and memory requests of the paper run's largest jobs (frontpile.plan, code, not a run)."""
    from frontpile import make_params
    from frontpile.operators import cost_model as solver
    from frontpile.plan import operator_memory_mb, operator_runtime_minutes, runtime_minutes, simulate_memory_mb

    plan = _paper_plan()
    jobs = []
    for p in plan.points.values():
        q = make_params(p.params)
        for trajs in p.batches:
            a, b = (int(x) for x in trajs.split("-"))
            jobs.append((runtime_minutes(p, trajs), p, trajs, solver.job_seconds(q, p.store, p.u_max * q.L, b - a + 1)))
    jobs.sort(key=lambda j: (-j[3], j[1].scene, j[1].point, j[2]))
    n_floor = sum(1 for j in jobs if j[0] <= solver.RUNTIME_FLOOR_MIN)
    lines = [f"The plan of `config/config.yaml` (`frontpile.plan`, the cost model of `frontpile.operators.cost_model`; safety "
             f"factor {solver.SAFETY:g}, floor {solver.RUNTIME_FLOOR_MIN} min, first attempt; a retry asks "
             f"for the attempt's multiple): {len(jobs)} simulate jobs, {n_floor} of them at the floor. "
             f"The {CLUSTER_TOP_JOBS} largest by predicted time:", "",
             "| scene | point | store | trajectories | predicted (s) | runtime request (min) | mem_mb |",
             "|---" * 7 + "|"]
    for req, p, trajs, sec in jobs[:CLUSTER_TOP_JOBS]:
        a, b = (int(x) for x in trajs.split("-"))
        lines.append(f"| {p.scene} | {p.point} | {p.store} | {b - a + 1} | {sec:.3g} | {req} | {simulate_memory_mb(p)} |")
    def build_s(g):
        gg = dict(g)
        store = gg.pop("solver", "dense")
        return solver.operator_seconds(make_params(gg), store)

    ops = sorted(plan.geometries.items(), key=lambda g: -build_s(g[1]))[:4]
    lines += ["", f"Operator jobs, the {len(ops)} largest of {len(plan.geometries)}:", "",
              "| geometry | store | predicted build (s) | runtime request (min) | mem_mb |", "|---" * 5 + "|"]
    for geo, g in ops:
        store = g.get("solver", "dense")
        lines.append(f"| {geo} | {store} | {build_s(g):.3g} | "
                     f"{operator_runtime_minutes(g)} | {operator_memory_mb(g)} |")
    return "\n".join(lines)


def cluster_jobs_block() -> str:
    """The quick set's jobs by rule and its SLURM submissions under profiles/slurm's group-components
    (each group's jobs are independent of each other, so n of them make ceil(n / size) submissions;
    an operator job goes alone; the target ``all`` runs no code and is not submitted)."""
    import yaml

    plan = _paper_plan(QUICK_CONFIG)
    sizes = {}
    for item in yaml.safe_load(SLURM_PROFILE.read_text()).get("group-components", []):
        name, _, n = str(item).partition("=")
        sizes[name.strip()] = int(n)
    jobs = {"short": sum(len(p.batches) for p in plan.points.values()), "summaries": len(plan.scenes),
            "plots": len(plan.figures) + (1 if plan.checks else 0)}
    subs = {g: -(-n // sizes.get(g, 1)) for g, n in jobs.items()}
    n_ops = len(plan.geometries)
    total = n_ops + sum(jobs.values())
    return (f"The quick set (`config/quick.yaml` on `config/config.yaml`, planned by `frontpile.plan`) has "
            f"{total} jobs besides the target `all`: {n_ops} `operator`, {jobs['short']} `simulate` (group "
            f"`short`, {sizes.get('short', 1)} a submission: {subs['short']}), {jobs['summaries']} `aggregate` "
            f"(`summaries`, {sizes.get('summaries', 1)} a submission: {subs['summaries']}) and {jobs['plots']} "
            f"figure and paper-check jobs (`plots`, {sizes.get('plots', 1)} a submission: {subs['plots']}), "
            f"so {n_ops + sum(subs.values())} submissions.")


#: the interface sizes (in d) of docs/cluster.md's memory block, thin strips
MEMORY_L_D = (150, 1000, 2000, 5000, 10000)


def cluster_memory_block() -> str:
    """The memory requests of frontpile.operators.cost_model.predicted_memory_mb for thin strips (code, not a run)."""
    from frontpile import make_params
    from frontpile.operators import cost_model as solver

    lines = [f"`predicted_memory_mb` = max({solver.MEM_FLOOR_MB} MB, {solver.MEM_MARGIN:g} x ({solver.MEM_BASE_MB:g} MB + "
             f"the store)); dense store {solver.DENSE_BYTES_PER_NB2:g} bytes per n_b^2, banded "
             f"{solver.BAND_BYTES_PER_NW:g} bytes per n_f (w + 1); a dense operator job at least "
             f"{solver.MEM_MESH_MB:g} MB + {solver.MEM_MB_PER_NODE:g} MB per mesh node. Requests (mem_mb), H = 10 d:", "",
             "| L (d) | n_b | n_f (w + 1) | dense operator | dense simulate | banded operator | banded simulate |",
             "|---" * 7 + "|"]
    for L_d in MEMORY_L_D:
        p = make_params({"L": L_d * 10.0, "H": 100.0})
        n_b, n_f, w = solver.system_shape(p)
        mem = [solver.predicted_memory_mb(p, s, stage) for s in ("dense", "banded") for stage in ("operator", "simulate")]
        lines.append(f"| {L_d} | {n_b:,.0f} | {n_f * (w + 1):,.0f} | " + " | ".join(f"{m:,}" for m in mem) + " |")
    return "\n".join(lines)


def expected(results: Path | None = None) -> dict[Path, dict[str, str]]:
    """Page -> block name -> body, for every block whose source is at hand."""
    pages = {ROOT / "README.md": {"parameters": parameter_block(), "setup:costs": costs_block()},
             HERE / "testing.md": mutation_blocks(),
             HERE / "benchmarks.md": {**bench_blocks(), "solver:model": solver_model_block()},
             HERE / "design-notes.md": {**bench_blocks(BENCH_RESULTS, NOTES_SECTIONS),
                                        **bench_blocks(DESIGN_RESULTS, DESIGN_SECTIONS)}}
    if (HERE / "cluster.md").exists():
        pages[HERE / "cluster.md"] = {"cluster:requests": cluster_requests_block(), "cluster:jobs": cluster_jobs_block(),
                                      "cluster:memory": cluster_memory_block(),
                                      **bench_blocks(BENCH_RESULTS, CLUSTER_SECTIONS)}
    if results is not None and (Path(results) / "paper_check.csv").exists():
        fb = findings.blocks(Path(results))
        pages[HERE / "findings.md"] = {k: v for k, v in fb.items() if k != "findings:tally_short"}
        pages[ROOT / "README.md"]["findings:tally"] = fb["findings:tally_short"]
        pages[HERE / "claims.md"] = findings_claims.blocks(Path(results))["claims"]
    elif results is not None and any((Path(results) / "figures" / f).exists() for f in findings_size.FIGURES):
        summary, metas = findings.read_summaries(Path(results))  # `make extended`'s figures alone
        pages[HERE / "findings.md"] = findings_size.blocks(Path(results), summary, metas)
    return pages


def regenerate(results: Path | None = None, check: bool = False) -> list[Path]:
    """Rewrite the blocks (atomically, only pages that change); return the pages that differ."""
    from frontpile.io import write_text_atomic

    changed = []
    for page, blocks in expected(results).items():
        old = page.read_text(encoding="utf-8")
        new = old
        for name, body in blocks.items():
            new = replace_block(new, name, body, where=str(page.relative_to(ROOT)))
        if new != old:
            changed.append(page)
            if not check:
                write_text_atomic(new, page)
    return changed


#: the size-law figures of ``make extended``, copied for docs/findings.md like fig1
EXTENDED_FIGURES = (("figures/size_law.png", HERE / "img" / "size_law.png"),
                    ("figures/fronts_L.png", HERE / "img" / "fronts_L.png"))


def copy_figure(results: Path, width_px: int = FIGURE_WIDTH_PX, figure=None) -> Path | None:
    """Copy of the run's ``figures/fig1.png`` (or ``figure``: (source in the run, destination)) as
    docs/img/fig1.png, at most ``width_px`` wide (Lanczos resampling and a 256-colour palette, with
    Pillow, which matplotlib requires); None if the run has no figure."""
    from PIL import Image

    from frontpile.io import atomic_path

    src, dst = figure or FIGURE
    src = Path(results) / src
    if not src.exists():
        return None
    with Image.open(src) as im:
        im = im.convert("RGB")
        if im.width > width_px:
            im = im.resize((width_px, round(im.height * width_px / im.width)), Image.LANCZOS)
        dst.parent.mkdir(parents=True, exist_ok=True)
        with atomic_path(dst) as tmp:
            im.quantize(colors=256).save(tmp, format="PNG", optimize=True)  # a palette PNG: a third the size
    return dst


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="regenerate the generated blocks of README.md and docs/*.md")
    ap.add_argument("--results", type=Path, default=ROOT / "results",
                    help="results/ of a paper run, for the findings blocks and the picture (default: ./results)")
    ap.add_argument("--check", action="store_true", help="write nothing; exit 1 if a block would change")
    ap.add_argument("--no-pictures", action="store_true", help="do not redraw docs/pictures.py's pictures")
    a = ap.parse_args(argv)
    try:
        if not (a.check or a.no_pictures):
            import pictures

            pictures.draw()
        for fig in EXTENDED_FIGURES if not a.check else ():  # `make extended`'s, with or without a paper run
            copy_figure(a.results, figure=fig)
        if not (a.results / "paper_check.csv").exists():
            only = [f for f in findings_size.FIGURES if (a.results / "figures" / f).exists()]
            print(f"docs: {a.results}/paper_check.csv not found: findings blocks and picture left as they are "
                  + (f"except the size-law blocks (from {', '.join(only)})" if only else
                     "(give --results DIR of a `make paper` run)"), file=sys.stderr)
        elif not a.check:
            if copy_figure(a.results) is None:
                print(f"docs: {a.results}/{FIGURE[0]} not found: picture left as it is", file=sys.stderr)
            copy_figure(a.results, figure=WINDOW_FIGURE)
        changed = regenerate(a.results, check=a.check)
    except (ValueError, KeyError, OSError) as exc:
        print(f"docs: error: {exc}", file=sys.stderr)
        return 2
    for page in changed:
        print(f"docs: {'would change' if a.check else 'rewrote'} {page.relative_to(ROOT)}")
    return 1 if (a.check and changed) else 0


if __name__ == "__main__":
    sys.exit(main())
