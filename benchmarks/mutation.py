"""Mutation score of the fast tests over the engine's kinetics and events and the analysis modules.

Each module is mutated by cosmic-ray (its core operators: every binary, comparison, unary and boolean
operator replaced, numbers nudged, conditions negated, loops emptied, ``break`` / ``continue``
swapped) in a copy of the checkout, so the checkout itself is never edited, and a mutant is
*killed* when the module's test command fails on it (a timeout counts as killed, as cosmic-ray
counts it).  The test commands are fast tests only, never tests/test_digests.py: a bit-for-bit
digest fails on any change, so it says the code changed, not that it is wrong.

The compiled modules (``engine/kinetics.py``, ``engine/events.py``) run their tests under
``NUMBA_DISABLE_JIT=1``: numba's on-disk cache of a module that inlines a kernel does not see an
edit of the kernel's file, and compiled code would hide the mutant.  Their ``RemoveDecorator``
mutants (dropping ``@njit``) change nothing under ``NUMBA_DISABLE_JIT=1`` and are not run; the
normal suite compiles every kernel.

The score is killed / (run - equivalent), ``equivalent`` being the survivors listed in
benchmarks/mutation_equivalent.yaml with the reason each cannot change a result.  A module with
more mutants than ``--sample`` runs a seeded random sample of them (the sample is drawn from the
mutants sorted by operator and occurrence, so it is the same on every machine).

Usage::

    python benchmarks/mutation.py --module kinetics --tests after   # one module, one test set
    python benchmarks/mutation.py --all                             # every module, both test sets
    python benchmarks/mutation.py --md                              # the table from the json

Results go to benchmarks/mutation.json (one entry per module and test set, with every survivor),
``--md`` prints the table docs/testing.md shows (``make docs`` puts it there).  Every run is under
``nice -n 15``.  Only the standard library, cosmic-ray, pytest and PyYAML are needed.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "mutation.json"
EQUIVALENT = ROOT / "benchmarks" / "mutation_equivalent.yaml"

PYTEST = "python -m pytest -x -q -p no:randomly -p no:cacheprovider"
#: what today's suite runs fast against the compiled kernels (the rest is trajectory-level)
KERNELS_BEFORE = "tests/test_kinetics.py tests/test_oracles.py -k 'contract or engine_energy_forms'"
KERNELS_AFTER = ("tests/test_kernels.py tests/test_kinetics.py tests/test_oracles.py "
                 "-k 'test_kernels or contract or engine_energy_forms'")


def _analysis(files: str, select: str) -> dict:
    """An analysis module's test sets: the tests of ``files`` that ``select`` names (before), and the
    same with the mutation tests of the analysis (after), those first: with ``-x`` a mutant they kill
    stops there, and the before tests have already let every re-run mutant through."""
    return {"before": f"{files} -k '{select}'",
            "after": f"tests/test_analysis_mutants.py {files} -k '{select} or test_analysis_mutants'"}


#: module -> (path, NUMBA_DISABLE_JIT, {test set: pytest arguments})
MODULES = {
    "kinetics": ("src/frontpile/engine/kinetics.py", True,
                 {"before": KERNELS_BEFORE, "after": KERNELS_AFTER}),
    "events": ("src/frontpile/engine/events.py", True,
               {"before": KERNELS_BEFORE, "after": KERNELS_AFTER}),
    "peaks": ("src/frontpile/analysis/peaks.py", False, _analysis(
        "tests/test_analysis.py", "peaks or trajectory_stats or shear_off or summary or default_prominence")),
    "phase4": ("src/frontpile/analysis/phase4.py", False, _analysis(
        "tests/test_analysis.py", "mean_over_u or phase4 or trajectory_stats or find_peaks or summary")),
    "size_effect": ("src/frontpile/analysis/size_effect.py", False, _analysis(
        "tests/test_analysis.py tests/test_checks.py", "fit or window or slope or front_size")),
}
#: operators not run (see the module docstring)
SKIP_OPERATORS = ("core/RemoveDecorator",)
SAMPLE, SEED, TIMEOUT_S = 60, 20240, 120.0


def cosmic_ray(*args) -> list[str]:
    return ["nice", "-n", "15", str(Path(sys.executable).with_name("cosmic-ray")), *args]


def copy_checkout(dst: Path) -> None:
    """The checkout's tracked and untracked (not ignored) files, as they are on disk."""
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT, check=True,
                           capture_output=True).stdout.decode().split("\0")
    for f in filter(None, files):
        src = ROOT / f
        if src.is_file():
            (dst / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dst / f)


def mutants(db) -> list:
    """(job id, mutation spec) of every work item, sorted by operator and occurrence."""
    items = [(w.job_id, w.mutations[0]) for w in db.work_items]
    return sorted(items, key=lambda t: (t[1].operator_name, t[1].occurrence))


def key(spec) -> str:
    """A mutant's name: operator, occurrence, line:column (stable while the module is unchanged)."""
    return f"{spec.operator_name.removeprefix('core/')}#{spec.occurrence}@{spec.start_pos[0]}:{spec.start_pos[1]}"


def load_equivalent() -> dict:
    import yaml

    data = yaml.safe_load(EQUIVALENT.read_text(encoding="utf-8")) if EQUIVALENT.exists() else {}
    return {m: {e["mutant"]: e["why"] for e in (data or {}).get(m) or []} for m in MODULES}


def run_module(module: str, tests: str, sample: int, seed: int, timeout: float, only: list[str] | None) -> dict:
    """Mutate ``module`` in a copy of the checkout, run test set ``tests`` on each (sampled) mutant."""
    from cosmic_ray.work_db import WorkDB, use_db
    from cosmic_ray.work_item import WorkerOutcome, WorkResult

    path, nojit, commands = MODULES[module]
    work = Path(tempfile.mkdtemp(prefix=f"mutation-{module}-"))
    try:
        copy_checkout(work)
        cfg, session = work / "cr.toml", work / "session.sqlite"
        command = f"{PYTEST} {commands[tests]}"
        cfg.write_text(f'[cosmic-ray]\nmodule-path = "{path}"\ntimeout = {timeout}\nexcluded-modules = []\n'
                       f'test-command = "{command}"\n\n[cosmic-ray.distributor]\nname = "local"\n', encoding="utf-8")
        env = {**os.environ, "PYTHONPATH": str(work / "src"), "PYTHONHASHSEED": "0",
               "NUMBA_CACHE_DIR": str(work / ".numba")}
        if nojit:
            env["NUMBA_DISABLE_JIT"] = "1"
        subprocess.run(cosmic_ray("init", str(cfg), str(session)), cwd=work, env=env, check=True)
        with use_db(str(session), WorkDB.Mode.open) as db:
            items = mutants(db)
            runnable = [(j, s) for j, s in items if s.operator_name not in SKIP_OPERATORS]
            chosen = runnable if len(runnable) <= sample else random.Random(seed).sample(runnable, sample)
            if only is not None:  # re-run exactly these mutants (e.g. the survivors of another test set)
                chosen = [(j, s) for j, s in runnable if key(s) in set(only)]
            keep = {j for j, _ in chosen}
            skip = WorkResult(worker_outcome=WorkerOutcome.SKIPPED)
            db.set_multiple_results([j for j, _ in items if j not in keep], skip)
        # the unmutated module must pass its tests, or every mutant would count as killed
        run = command.replace("python", shlex.quote(sys.executable), 1)
        base = subprocess.run(f"nice -n 15 {run}", shell=True, cwd=work, env=env, capture_output=True, text=True)
        if base.returncode != 0:
            raise SystemExit(f"mutation: {module}: the unmutated module fails its tests ({command}):\n"
                             + (base.stdout + base.stderr)[-3000:])
        cfg.write_text(cfg.read_text(encoding="utf-8").replace(command, run), encoding="utf-8")
        t0 = time.perf_counter()
        subprocess.run(cosmic_ray("exec", str(cfg), str(session)), cwd=work, env=env, check=True)
        wall = time.perf_counter() - t0
        with use_db(str(session), WorkDB.Mode.open) as db:
            spec = {j: s for j, s in mutants(db)}
            outcome = {}
            for job, res in db.results:
                if res.worker_outcome == WorkerOutcome.SKIPPED:
                    continue
                outcome[key(spec[job])] = (res, spec[job])
        survivors = sorted(k for k, (r, _) in outcome.items() if r.worker_outcome == WorkerOutcome.NORMAL
                           and not r.is_killed)
        errors = sorted(k for k, (r, _) in outcome.items() if r.worker_outcome != WorkerOutcome.NORMAL)
        diffs = {k: outcome[k][0].diff for k in survivors}
        return {"module": module, "path": path, "tests": tests, "command": command,
                "NUMBA_DISABLE_JIT": nojit, "total": len(items), "skipped_operators": len(items) - len(runnable),
                "sampled": len(chosen) < len(runnable), "sample_seed": seed if len(chosen) < len(runnable) else None,
                "run": len(outcome), "killed": len(outcome) - len(survivors) - len(errors), "errors": errors,
                "survivors": survivors, "diffs": diffs,
                "wall_s": round(wall, 1)}
    finally:
        shutil.rmtree(work, ignore_errors=True)


def score(entry: dict, equivalent: dict) -> dict:
    """killed / (run - equivalent), with the equivalent survivors named."""
    eq = [k for k in entry["survivors"] if k in equivalent.get(entry["module"], {})]
    live = [k for k in entry["survivors"] if k not in eq]
    denom = entry["run"] - len(eq)
    return {**entry, "equivalent": eq, "live_survivors": live,
            "score": round(entry["killed"] / denom, 4) if denom else None}


def load() -> dict:
    return json.loads(RESULTS.read_text(encoding="utf-8")) if RESULTS.exists() else {}


def save(data: dict) -> None:
    RESULTS.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n", encoding="utf-8")


def rerun(module: str, tests: str, sample: int, seed: int, timeout: float, only: list[str], jobs: int) -> dict:
    """:func:`run_module` on exactly the mutants ``only``, split over ``jobs`` copies of the checkout
    run at once; the parts' counts summed."""
    from concurrent.futures import ThreadPoolExecutor

    parts = [p for p in (only[i::max(jobs, 1)] for i in range(max(jobs, 1))) if p]
    if len(parts) <= 1:
        return run_module(module, tests, sample, seed, timeout, only=only)
    with ThreadPoolExecutor(len(parts)) as pool:
        done = list(pool.map(lambda p: run_module(module, tests, sample, seed, timeout, only=p), parts))
    entry = dict(done[0])
    for key_ in ("run", "killed"):
        entry[key_] = sum(e[key_] for e in done)
    for key_ in ("errors", "survivors"):
        entry[key_] = sorted(k for e in done for k in e[key_])
    entry["diffs"] = {k: v for e in done for k, v in e["diffs"].items()}
    entry["wall_s"] = max(e["wall_s"] for e in done)
    return entry


def measure(module: str, tests: str, sample: int, seed: int, timeout: float, jobs: int = 1) -> dict:
    """One module and test set.  ``after`` re-runs only the survivors of the recorded ``before`` run of
    the same sample (the after tests contain the before tests, so what those killed stays killed),
    ``jobs`` of them at once."""
    data = load()
    before = data.get(f"{module}:before")
    if tests == "after" and before and before.get("sample_seed") in (seed, None):
        entry = rerun(module, tests, sample, seed, timeout, before["survivors"], jobs)
        entry.update({"run": before["run"], "killed": before["killed"] + entry["killed"],
                      "errors": before["errors"] + entry["errors"], "sampled": before["sampled"],
                      "sample_seed": before["sample_seed"], "rerun_of_before_survivors": True})
    else:
        entry = run_module(module, tests, sample, seed, timeout, only=None)
    entry = score(entry, load_equivalent())
    import fcntl

    with open(RESULTS.with_suffix(".lock"), "w") as lock:  # two modules may finish at once
        fcntl.flock(lock, fcntl.LOCK_EX)
        data = load()
        data[f"{module}:{tests}"] = entry
        save(data)
    return entry


def markdown(data: dict | None = None) -> str:
    """The table of docs/testing.md: per module and test set, killed / run / equivalent / score."""
    data = load() if data is None else data
    eq = load_equivalent()
    lines = ["| module | tests | mutants | run | killed | survived | equivalent | score |",
             "|---|---|---|---|---|---|---|---|"]
    commands = {}
    for module, (path, nojit, _) in MODULES.items():
        for tests in ("before", "after"):
            e = data.get(f"{module}:{tests}")
            if e is None:
                lines.append(f"| `{path.removeprefix('src/frontpile/')}` | {tests} | not measured yet | | | | | |")
                continue
            e = score(e, eq)
            commands[(tests, e["command"], nojit)] = None
            run = f"{e['run']} (seeded sample)" if e["sampled"] else f"{e['run']} (all)"
            pct = f"**{100 * e['score']:.1f} %**" if e["score"] is not None else "-"
            lines.append(f"| `{path.removeprefix('src/frontpile/')}` | {tests} | {e['total']} | {run} | {e['killed']} | "
                         f"{len(e['live_survivors'])} | {len(e['equivalent'])} | {pct} |")
    lines += ["", "Test commands (score = killed / (run - equivalent); mutants of `RemoveDecorator` not run):", ""]
    for tests, cmd, nojit in commands:
        lines.append(f"- {tests}: `{'NUMBA_DISABLE_JIT=1 ' if nojit else ''}{cmd}`")
    left = [(m, k) for m in MODULES for k in (data.get(f"{m}:after") and score(data[f"{m}:after"], eq)["live_survivors"]
                                                or [])]
    if left:
        lines += ["", "Survivors left after the new tests: " + ", ".join(f"`{m}: {k}`" for m, k in left) + "."]
    return "\n".join(lines)


def equivalent_block() -> str:
    """The equivalent mutants with why each cannot change a result (from benchmarks/mutation_equivalent.yaml)."""
    lines = ["| module | mutant (operator#occurrence@line:column) | why it is equivalent |", "|---|---|---|"]
    for module, entries in load_equivalent().items():
        for k, why in entries.items():
            lines.append(f"| {module} | `{k}` | {why} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--module", choices=list(MODULES), action="append", help="module(s) to measure")
    ap.add_argument("--all", action="store_true", help="every module")
    ap.add_argument("--tests", choices=("before", "after", "both"), default="both",
                    help="before: the suite without the mutation tests; after: with them")
    ap.add_argument("--sample", type=int, default=SAMPLE, help=f"mutants run per module at most (default {SAMPLE})")
    ap.add_argument("--seed", type=int, default=SEED, help="seed of the sample")
    ap.add_argument("--timeout", type=float, default=TIMEOUT_S, help="seconds per mutant (over: killed)")
    ap.add_argument("--jobs", type=int, default=1, help="after: survivors re-run this many at once (default 1)")
    ap.add_argument("--md", action="store_true", help="print the table of benchmarks/mutation.json and exit")
    a = ap.parse_args(argv)
    if a.md:
        print(markdown())
        return 0
    modules = list(MODULES) if a.all else (a.module or [])
    if not modules:
        ap.error("name --module M (one of " + ", ".join(MODULES) + ") or --all")
    if a.sample < 1:
        ap.error(f"--sample must be at least 1, got {a.sample}")
    for module in modules:
        for tests in (("before", "after") if a.tests == "both" else (a.tests,)):
            e = measure(module, tests, a.sample, a.seed, a.timeout, a.jobs)
            print(f"mutation: {module} {tests}: {e['killed']} of {e['run']} killed, {len(e['equivalent'])} equivalent, "
                  f"score {e['score']}, survivors {e['live_survivors']} ({e['wall_s']} s)", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
