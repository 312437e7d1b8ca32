"""The workflow's simulate and operator jobs, as commands: ``python -m frontpile.jobs simulate|operator``.

The ``simulate`` and ``operator`` rules call this module from a ``shell:`` command instead of
running a workflow script.  Snakemake's code trigger re-runs a ``script:`` rule's jobs whenever the
script file is newer than their outputs, and a ``shell:`` rule's only when the command's text
changes; a module the command imports is not tracked.  So editing this module, the batch runner or
the engine re-runs no simulation by itself: the rules carry :data:`RESULTS_VERSION` as a param
instead, and Snakemake re-runs their jobs when, and only when, it changes (docs/design-notes.md,
"An explicit rerun decision").

``simulate`` runs one batch spec (:mod:`frontpile.batch`) on its point's operator and writes the
four tables; ``operator`` builds one geometry's operator, condensed (dense store) or band (banded).
Each logs to its job's log file and writes its outputs atomically.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

__all__ = ["RESULTS_LAYOUT", "ENGINE_DIGESTS", "RESULTS_VERSION", "main", "run_simulate", "run_operator"]

#: Bumped by hand when what a batch or operator file holds changes outside the engine (a column, a
#: statistic of the stats table, the operator file's layout).
RESULTS_LAYOUT = 1
#: The first 16 hex digits of the sha256 of tests/digests.json, the engine's results bit for bit:
#: tests/test_workflow.py fails when the digests change and this does not, so a change of the
#: engine's results changes :data:`RESULTS_VERSION` too.
ENGINE_DIGESTS = "3b2e7b2a8ff569e2"
#: The param of the simulate and operator rules: their jobs re-run exactly when it changes.
RESULTS_VERSION = f"{RESULTS_LAYOUT}-{ENGINE_DIGESTS}"


def run_simulate(spec: dict, operator_path: str, outputs: dict, log_path: str, fail_once: bool = False,
                 attempt: int = 1) -> None:
    """One batch: ``spec`` on the operator file of its store -> the four tables at ``outputs``."""
    from . import make_params
    from .batch import TABLES, run_batch
    from .io import job_logging, table_metadata, write_parquet_atomic

    log = job_logging(log_path)
    # fault injection for the tests (config debug.fail_once, rules/common.smk): the chosen job fails on
    # its first attempt, so that a retry has to complete it
    if fail_once and attempt == 1:
        raise RuntimeError(f"frontpile debug.fail_once: forced failure of {spec['scene']}/{spec['point']}/"
                           f"{spec['first']}-{spec['last']} on attempt 1")
    p = make_params(spec["params"])
    if spec["store"] == "banded":
        from .operators.band import load_band_operator as load
    else:
        from .operators.condensed import load_operator as load
    tables, meta = run_batch(spec, operator=load(operator_path, p), log=log)
    meta = table_metadata(**meta)
    for name in TABLES:
        write_parquet_atomic(tables[name], outputs[name], meta)
    log.info("wrote " + ", ".join(f"{name}: {len(tables[name])} rows" for name in TABLES))


def run_operator(geometry: dict, out: str, log_path: str) -> None:
    """Mesh, assemble and condense one geometry (a banded geometry: assemble its band operator); save it."""
    from . import make_params
    from .io import job_logging

    log = job_logging(log_path)
    geometry = dict(geometry)
    store = geometry.pop("solver", "dense")  # the plan names the store of a banded geometry only
    p = make_params(geometry)
    log.info("building the %s operator of %s", store, geometry)
    t0 = time.perf_counter()
    if store == "banded":
        from .operators.band import build_band_operator

        op = build_band_operator(p)
    else:
        from .operators.condensed import build_operator

        op = build_operator(p)
    op.save(out)
    if store == "banded":
        log.info("done in %.1f s: %d free DOFs, half-bandwidth %d", time.perf_counter() - t0, op.n_f, op.w)
    else:
        log.info("done in %.1f s: %d interface DOFs, %d DOFs in total", time.perf_counter() - t0, op.n_b, op.n_dof)


def _json_arg(text: str) -> dict:
    try:
        value = json.loads(text)
    except json.JSONDecodeError as e:
        raise argparse.ArgumentTypeError(f"not JSON ({e})") from None
    if not isinstance(value, dict):
        raise argparse.ArgumentTypeError("expected a JSON object")
    return value


def main(argv=None) -> int:
    from .batch import TABLES

    ap = argparse.ArgumentParser(prog="python -m frontpile.jobs", description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="job", required=True)
    s = sub.add_parser("simulate", help="one batch spec -> its four tables")
    s.add_argument("--spec", type=_json_arg, required=True, help="the batch spec, JSON")
    s.add_argument("--operator", required=True, help="the point's operator file")
    for name in TABLES:
        s.add_argument(f"--{name}", required=True, help=f"the {name} table to write")
    s.add_argument("--log", required=True)
    s.add_argument("--fail-once", action="store_true", help="tests only: fail on the first attempt")
    s.add_argument("--attempt", type=int, default=1)
    o = sub.add_parser("operator", help="one geometry -> its operator file")
    o.add_argument("--geometry", type=_json_arg, required=True, help="the geometry's parameters, JSON")
    o.add_argument("--out", required=True)
    o.add_argument("--log", required=True)
    a = ap.parse_args(argv)
    if a.job == "simulate":
        run_simulate(a.spec, a.operator, {name: getattr(a, name) for name in TABLES}, a.log, a.fail_once, a.attempt)
    else:
        run_operator(a.geometry, a.out, a.log)
    return 0


if __name__ == "__main__":
    sys.exit(main())
