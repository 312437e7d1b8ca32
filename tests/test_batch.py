"""frontpile.batch: a batch spec -> its four tables (the workflow's simulate rule, without Snakemake)."""

from __future__ import annotations

import pandas as pd
import pytest

from frontpile import make_params
from frontpile.batch import TABLE_SCHEMAS, TABLES, run_batch
from frontpile.params import PARAMETERS
from frontpile.simulate import trajectory_seed


def spec(**over):
    params = make_params({"L": 300, "H": 100, "k_on0": 3}).as_dict()
    base = {"scene": "s", "point": "k_on0~3", "params": params, "first": 0, "last": 1, "engine": "exact",
            "u_max": 1.0, "stop_after_peaks": None, "min_phase4_peaks": 0, "prominence": 0.1,
            "record": {"curves": True, "curve_points": 50, "profiles_at": [0.5], "kymograph": 0}}
    return {**base, **over}


def test_a_batch_gives_its_four_tables_with_parameters_and_seeds():
    tables, meta = run_batch(spec())
    assert list(tables) == list(TABLES)
    st = tables["stats"]
    assert list(st["traj"]) == [0, 1] and (st["runs"] == 1).all()
    p = make_params(spec()["params"])
    assert list(st["rng_seed"]) == [trajectory_seed(p, 0), trajectory_seed(p, 1)]
    assert meta["seeds"] == {"0": trajectory_seed(p, 0), "1": trajectory_seed(p, 1)}
    for name in ("trajectories", "peaks", "profiles"):
        assert set(TABLE_SCHEMAS[name]) <= set(tables[name].columns), name
        assert len(tables[name]) > 0, name
    for df in tables.values():
        assert set(PARAMETERS) <= set(df.columns) and (df["k_on0"] == 3.0).all()
    assert tables["peaks"]["phase4"].dtype == bool
    assert tables["trajectories"].groupby("traj").size().max() <= 50


def test_empty_tables_keep_their_schema():
    tables, _ = run_batch(spec(record={"curves": False, "curve_points": 50, "profiles_at": [], "kymograph": 0},
                               last=0))
    for name in ("trajectories", "profiles"):
        assert len(tables[name]) == 0
        assert [tables[name][c].dtype for c in TABLE_SCHEMAS[name]] == \
            [pd.Series(dtype=t).dtype for t in TABLE_SCHEMAS[name].values()], name


def test_too_few_phase4_peaks_reruns_the_same_seed_longer():
    tables, _ = run_batch(spec(stop_after_peaks=1, min_phase4_peaks=3, last=0))
    row = tables["stats"].iloc[0]
    assert row["runs"] > 1 and row["stop_after_peaks"] == 2 ** (row["runs"] - 1)
    assert row["n_peaks_phase4"] >= 3 or row["stop_reason"] != "peaks"
    with pytest.raises(KeyError):
        run_batch({k: v for k, v in spec().items() if k != "record"})


_JOB_SCRIPT = """
import json, sys
from frontpile import jobs
jobs.main(sys.argv[1:])  # the simulate rule's command, in this process
print(json.dumps({"sparse": sorted(m for m in sys.modules if m.startswith("scipy.sparse"))}))
"""


def test_a_dense_simulate_job_does_not_import_scipy_sparse(tmp_path):
    """scipy.sparse builds operators; a job that loads a dense one and runs its batch never needs it
    (about a tenth of a second of every job's start-up): a fresh process runs the simulate rule's
    command (frontpile.jobs) and lists the scipy.sparse modules it ended up with."""
    import json
    import subprocess
    import sys

    from frontpile.operators.condensed import build_operator

    s = {**spec(last=0), "store": "dense"}
    path = tmp_path / "op.npz"
    build_operator(make_params(s["params"])).save(path)
    tables = [arg for t in ("trajectories", "peaks", "profiles", "stats") for arg in (f"--{t}", str(tmp_path / f"{t}.parquet"))]
    out = subprocess.run([sys.executable, "-c", _JOB_SCRIPT, "simulate", "--spec", json.dumps(s), "--operator", str(path),
                          *tables, "--log", str(tmp_path / "job.log")], capture_output=True, text=True, check=True)
    got = json.loads(out.stdout.strip().splitlines()[-1])
    assert got == {"sparse": []}
    assert len(pd.read_parquet(tmp_path / "stats.parquet")) == 1
    assert "wrote trajectories" in (tmp_path / "job.log").read_text()
