"""The ``frontpile`` command line, atomic output and the progress bar.

Three layers:

* bad input: every case gives exit status 2 and exactly one stderr line naming the culprit, before
  any work (the simulator is replaced by one that fails if called); once through the real console
  script in a subprocess, to prove that no traceback escapes;
* the CLI around the simulator, with a stand-in simulator (JSON line, progress bar, a run failing
  at run time leaves existing output untouched);
* end to end with the real simulator: JSON summary, Parquet columns and metadata, the figure, and
  bit-identical output for one seed.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
import shutil
import subprocess
import sys
import types
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import frontpile
from frontpile import cli
from frontpile.cli import ProgressBar, progress_wanted
from frontpile.io import (
    METADATA_KEY,
    read_parquet_metadata,
    write_json_atomic,
    write_parquet_atomic,
    write_text_atomic,
)
from frontpile.params import PARAMETERS, ModelStateError, make_params

ROOT = Path(__file__).resolve().parents[1]
CURVE_COLUMNS = ["u_nm", "t_s", "F_pN", "A_nm", "n_attached"]
SUMMARY_KEYS = {"F_max_pN", "F_mean_pN", "A_mean_nm", "n_breaks", "n_attachments", "setup_s", "wall_s", "engine"}
TINY = ["--set", "L=100", "--set", "H=50", "--set", "k_on0=0"]


def one_error_line(err: str) -> str:
    lines = err.strip("\n").splitlines()
    assert len(lines) == 1, f"expected one stderr line, got {lines!r}"
    assert lines[0].startswith("frontpile: error: "), lines[0]
    assert "Traceback" not in err
    return lines[0]


# ----------------------------------------------------------------------------------- stand-in simulator
class FakeTrajectory:
    def __init__(self, params, engine, seed, dt):
        self.params, self.engine, self.seed, self.dt = params, engine, seed, dt

    def curve(self, du=None):
        u = np.array([0.0, 10.0, 10.0, 20.0])
        F = np.array([0.0, 30.0, 20.0, 25.0])
        n = np.array([11, 11, 10, 10])
        return pd.DataFrame({"u_nm": u, "t_s": u / self.params.V, "F_pN": F, "A_nm": n * self.params.d,
                             "n_attached": n})

    def summary(self):
        return {"F_max_pN": np.float64(30.0), "F_mean_pN": 22.5, "A_mean_nm": 100.0, "n_breaks": np.int64(1),
                "n_attachments": 0, "setup_s": 0.01, "wall_s": 0.02, "engine": self.engine,
                "u_phase4_nm": float("nan")}

    def metadata(self):
        meta = {name: str(getattr(self.params, name)) for name in PARAMETERS}
        meta.update(engine=self.engine, seed=str(self.seed), dt=str(self.dt), version=frontpile.__version__)
        return meta


@pytest.fixture
def fake_sim(monkeypatch):
    """Replace frontpile.simulate by a stand-in; ``fake.calls`` records each call's keywords."""
    fake = types.ModuleType("frontpile.simulate")
    fake.calls = []
    fake.error = None

    class Record:
        pass

    def simulate(params, engine="exact", dt=None, seed=0, u_max=None, record=None, stop_after_peaks=None,
                 progress=None, store="auto"):
        fake.calls.append(dict(params=params, engine=engine, dt=dt, seed=seed, u_max=u_max, progress=progress,
                               store=store))
        if progress is not None:
            progress(0.5)
        if fake.error is not None:
            raise fake.error
        return FakeTrajectory(params, engine, seed, dt)

    fake.Record, fake.simulate = Record, simulate
    monkeypatch.setitem(sys.modules, "frontpile.simulate", fake)
    return fake


# ----------------------------------------------------------------------------------- bad input
BAD_INPUT = [
    (["--set", "kon=1"], "'kon'"),
    (["--set", "L=abc"], "parameter L"),
    (["--set", "L"], "'L'"),
    (["--set", "refine=1.5"], "parameter refine"),
    (["--set", "plane=flat"], "parameter plane"),
    (["--set", "k=0"], "parameter k"),
    (["--set", "k=-0.3"], "parameter k"),
    (["--set", "E=0"], "parameter E"),
    (["--set", "V=0"], "parameter V"),
    (["--set", "nu=0.5"], "parameter nu"),
    (["--set", "L=155"], "parameter L"),
    (["--set", "k_on0=-1"], "parameter k_on0"),
    (["--dt", "0"], "--dt"),
    (["--dt", "-1e-3"], "--dt"),
    (["--dt", "nan"], "--dt"),
    (["--dt", "fast"], "--dt"),
    (["--u-max", "0"], "--u-max"),
    (["--u-max", "-5"], "--u-max"),
    (["--seed", "-1"], "--seed"),
    (["--seed", "1.5"], "--seed"),
    (["--engine", "magic"], "--engine"),
    (["--out", "traj.csv"], "--out"),
    (["--out", "no/such/dir/traj.parquet"], "--out"),
    (["--plot", "traj.jpg"], "--plot"),
    (["--plot", "no/such/dir/traj.png"], "--plot"),
    (["--frobnicate"], "--frobnicate"),
]


@pytest.mark.parametrize("args, culprit", BAD_INPUT, ids=[" ".join(a) for a, _ in BAD_INPUT])
def test_bad_input_exits_2_with_one_line_naming_it(args, culprit, fake_sim, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert cli.main(["simulate", *args]) == 2
    out, err = capsys.readouterr()
    assert culprit in one_error_line(err)
    assert out == ""
    assert fake_sim.calls == [], "validation must come before any work"
    assert list(tmp_path.iterdir()) == []


def test_output_directory_that_is_a_file_is_rejected(fake_sim, capsys, tmp_path):
    (tmp_path / "file").write_text("x")
    assert cli.main(["simulate", "--out", str(tmp_path / "file" / "t.parquet")]) == 2
    assert "--out" in one_error_line(capsys.readouterr().err)


def test_no_command_prints_the_help_with_the_usage_status(capsys):
    assert cli.main([]) == 2
    out, err = capsys.readouterr()
    assert out.startswith("usage: frontpile") and "simulate one trajectory" in out and err == ""


@pytest.mark.parametrize("module", ["frontpile", "frontpile.cli"])
def test_python_m_runs_the_command_line(module):
    """`python -m frontpile` and `python -m frontpile.cli` are the console script."""
    res = subprocess.run([sys.executable, "-m", module, "params"], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert res.stdout.splitlines()[0].split()[:3] == ["name", "default", "unit"]
    bare = subprocess.run([sys.executable, "-m", module], capture_output=True, text=True, timeout=120)
    assert bare.returncode == 2 and bare.stdout.startswith("usage: frontpile"), bare.stderr
    run = subprocess.run([sys.executable, "-m", module, "simulate", "--set", "L=100", "--set", "H=20",
                          "--u-max", "20", "--json"], capture_output=True, text=True, timeout=900)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout)["u_end_nm"] == 20.0


def test_help_exits_0(capsys):
    assert cli.main(["simulate", "--help"]) == 0
    out = capsys.readouterr().out
    for option in ["--set", "--engine", "--dt", "--seed", "--u-max", "--out", "--plot", "--json"]:
        assert option in out


def _console_script() -> str:
    here = Path(sys.executable).with_name("frontpile")
    found = str(here) if here.exists() else shutil.which("frontpile")
    assert found, "the frontpile console script is not installed (pip install -e .)"
    return found


@pytest.mark.parametrize("args, culprit", [
    (["--set", "k=0"], "parameter k"),
    (["--set", "nosuch=1", "--json"], "'nosuch'"),
    (["--dt", "-1", "--out", "missing/t.parquet"], "--dt"),
])
def test_console_script_prints_one_line_and_no_traceback(args, culprit, tmp_path):
    proc = subprocess.run([_console_script(), "simulate", *args], capture_output=True, text=True,
                          cwd=tmp_path, timeout=60)
    assert proc.returncode == 2, proc.stderr
    assert culprit in one_error_line(proc.stderr)
    assert proc.stdout == ""


# ----------------------------------------------------------------------------------- frontpile params
def test_params_lists_every_parameter_with_default_and_unit(capsys):
    assert cli.main(["params"]) == 0
    rows = {line.split()[0]: line for line in capsys.readouterr().out.splitlines()[1:]}
    assert list(rows) == list(PARAMETERS)
    for name, spec in PARAMETERS.items():
        if spec.unit:
            assert spec.unit in rows[name]
        if spec.kind is not str:
            assert float(rows[name].split()[1]) == spec.default


def _readme_table() -> str:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert cli.README_BEGIN in text and cli.README_END in text, "README lost its parameter-table markers"
    return text.split(cli.README_BEGIN, 1)[1].split(cli.README_END, 1)[0].strip()


def test_readme_table_lists_every_parameter():
    names = re.findall(r"^\| `([^`]+)` \|", _readme_table(), flags=re.M)
    assert names == list(PARAMETERS)


def test_readme_table_is_up_to_date():
    assert _readme_table() == cli.params_table(markdown=True), "run `make readme`"


# ----------------------------------------------------------------------------------- CLI around the simulator
def test_json_is_one_line_and_passes_the_options_through(fake_sim, capsys):
    argv = ["simulate", "--set", "L=200", "--engine", "stepped", "--dt", "1e-3", "--seed", "7",
            "--u-max", "280", "--json"]
    assert cli.main(argv) == 0
    out, err = capsys.readouterr()
    assert err == ""
    lines = out.splitlines()
    assert len(lines) == 1
    summary = json.loads(lines[0])
    assert SUMMARY_KEYS <= set(summary)
    assert summary["u_phase4_nm"] is None  # NaN becomes null: strict JSON
    (call,) = fake_sim.calls
    assert call["params"] == make_params({"L": 200})
    assert (call["engine"], call["dt"], call["seed"], call["u_max"]) == ("stepped", 1e-3, 7, 280.0)


def test_defaults_reach_the_simulator(fake_sim, capsys):
    assert cli.main(["simulate"]) == 0
    (call,) = fake_sim.calls
    assert call["params"] == make_params({})
    assert (call["engine"], call["dt"], call["seed"], call["u_max"]) == ("exact", None, 0, None)
    assert "F_max_pN" in capsys.readouterr().out


def test_last_set_of_a_name_wins(fake_sim, capsys):
    assert cli.main(["simulate", "--set", "H=50", "--set", "H=200", "--json"]) == 0
    assert fake_sim.calls[0]["params"].H == 200.0


def test_no_progress_bar_with_json(fake_sim, capsys, monkeypatch):
    monkeypatch.setenv("FRONTPILE_PROGRESS", "1")
    assert cli.main(["simulate", "--json"]) == 0
    assert fake_sim.calls[0]["progress"].enabled is False
    assert cli.main(["simulate"]) == 0
    assert fake_sim.calls[1]["progress"].enabled is True
    err = capsys.readouterr().err.splitlines()  # a run shorter than the delay draws nothing ...
    assert [ln for ln in err if not ln.startswith("frontpile: store ")] == []  # ... but the store's log line


def test_model_state_error_is_one_line_and_leaves_outputs_untouched(fake_sim, capsys, tmp_path):
    out, fig = tmp_path / "t.parquet", tmp_path / "t.png"
    out.write_bytes(b"old parquet")
    fig.write_bytes(b"old figure")
    fake_sim.error = ModelStateError("roller grip with no spring attached: the body is free to move")
    assert cli.main(["simulate", "--set", "grip=roller", "--out", str(out), "--plot", str(fig), "--json"]) == 2
    std = capsys.readouterr()
    assert "roller grip with no spring attached" in one_error_line(std.err)
    assert std.out == ""
    assert out.read_bytes() == b"old parquet" and fig.read_bytes() == b"old figure"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.parquet", "t.png"]


def test_out_and_plot_with_stand_in(fake_sim, capsys, tmp_path):
    out, fig = tmp_path / "t.parquet", tmp_path / "t.pdf"
    assert cli.main(["simulate", "--out", str(out), "--plot", str(fig), "--json"]) == 0
    assert list(pd.read_parquet(out).columns) == CURVE_COLUMNS
    assert read_parquet_metadata(out)["engine"] == "exact"
    assert fig.read_bytes()[:5] == b"%PDF-"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.parquet", "t.pdf"]


# ----------------------------------------------------------------------------------- atomic writes
def test_parquet_round_trip_keeps_metadata(tmp_path):
    df = pd.DataFrame({"u_nm": [0.0, 1.0], "n_attached": [3, 2]})
    path = write_parquet_atomic(df, tmp_path / "x.parquet", {"L": "1500", "engine": "exact", "n": 3})
    pd.testing.assert_frame_equal(pd.read_parquet(path), df)
    assert read_parquet_metadata(path) == {"L": "1500", "engine": "exact", "n": "3"}
    import pyarrow.parquet as pq

    assert METADATA_KEY in pq.read_schema(path).metadata
    assert os.stat(path).st_mode & 0o777 == 0o666 & ~_umask()
    assert [p.name for p in tmp_path.iterdir()] == ["x.parquet"]


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def test_failed_write_leaves_existing_file_and_no_temp(tmp_path, monkeypatch):
    import pyarrow.parquet as pq

    target = tmp_path / "x.parquet"
    target.write_bytes(b"previous")

    def broken(table, where, **kw):
        Path(where).write_bytes(b"half a file")
        raise OSError("disk full")

    monkeypatch.setattr(pq, "write_table", broken)
    with pytest.raises(OSError, match="disk full"):
        write_parquet_atomic(pd.DataFrame({"a": [1]}), target, {})
    assert target.read_bytes() == b"previous"
    assert [p.name for p in tmp_path.iterdir()] == ["x.parquet"]


def test_text_and_json_writers(tmp_path):
    write_text_atomic("héllo\n", tmp_path / "a.txt")
    write_json_atomic({"b": 1, "a": [1, 2]}, tmp_path / "a.json")
    assert (tmp_path / "a.txt").read_text(encoding="utf-8") == "héllo\n"
    assert json.loads((tmp_path / "a.json").read_text()) == {"a": [1, 2], "b": 1}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.json", "a.txt"]


def test_every_writer_gives_ordinary_permissions(tmp_path):
    """Figures (the workflow's and the benchmarks'), operators and tables all go through
    io.atomic_path: a new directory is made, the file is 0666 minus the umask, no temp file is left."""
    import sys

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from frontpile import make_params
    from frontpile.io import atomic_path
    from frontpile.operators.condensed import build_operator

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
    import bench_plots

    fig, _ = plt.subplots()
    bench_plots.save(fig, tmp_path / "figs" / "a.png", tmp_path / "figs" / "a.pdf", dpi=20)
    op = build_operator(make_params({"L": 100, "H": 20, "k_on0": 0}))
    op.save(tmp_path / "ops" / "g.npz")
    with atomic_path(tmp_path / "x" / "t.csv", suffix=".csv") as tmp:
        assert tmp.name.endswith(".csv")
        tmp.write_text("a\n")
    want = 0o666 & ~_umask()
    for path in ("figs/a.png", "figs/a.pdf", "ops/g.npz", "x/t.csv"):
        assert os.stat(tmp_path / path).st_mode & 0o777 == want, path
    assert sorted(p.name for d in ("figs", "ops", "x") for p in (tmp_path / d).iterdir()) == \
        ["a.pdf", "a.png", "g.npz", "t.csv"]


# ----------------------------------------------------------------------------------- progress bar
def test_progress_bar_silent_before_delay_then_draws_and_ends_line():
    quiet = io.StringIO()
    bar = ProgressBar(stream=quiet, enabled=True, delay=60)
    bar(0.3)
    bar.close()
    assert quiet.getvalue() == ""
    loud = io.StringIO()
    with ProgressBar(label="run", stream=loud, enabled=True, delay=0, min_interval=0) as bar:
        bar(0.25)
        bar(0.5)
    text = loud.getvalue()
    assert text.count("\r") == 3 and text.endswith("\n")  # two updates and the final state
    assert " 25%" in text and " 50%" in text


def test_progress_bar_disabled_draws_nothing():
    out = io.StringIO()
    with ProgressBar(stream=out, enabled=False, delay=0, min_interval=0) as bar:
        bar(0.5)
    assert out.getvalue() == ""


def test_progress_wanted_follows_env_then_tty(monkeypatch):
    monkeypatch.delenv("FRONTPILE_PROGRESS", raising=False)
    assert progress_wanted(io.StringIO()) is False
    monkeypatch.setenv("FRONTPILE_PROGRESS", "1")
    assert progress_wanted(io.StringIO()) is True
    monkeypatch.setenv("FRONTPILE_PROGRESS", "0")

    class Tty(io.StringIO):
        def isatty(self):
            return True

    assert progress_wanted(Tty()) is False
    monkeypatch.delenv("FRONTPILE_PROGRESS")
    assert progress_wanted(Tty()) is True


# ----------------------------------------------------------------------------------- end to end (real simulator)
@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    """One tiny real run (11 springs, no re-attachment) with --json, --out and --plot."""
    d = tmp_path_factory.mktemp("tiny")
    argv = ["simulate", *TINY, "--json", "--out", str(d / "traj.parquet"), "--plot", str(d / "traj.png")]
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        status = cli.main(argv)
    return status, stdout.getvalue(), d


def test_real_json_summary(tiny_run):
    status, out, _ = tiny_run
    assert status == 0
    (line,) = out.splitlines()
    s = json.loads(line)
    assert SUMMARY_KEYS <= set(s)
    p = make_params({"L": 100, "H": 50, "k_on0": 0})
    assert s["engine"] == "exact"
    assert s["n_attachments"] == 0  # k_on0 = 0: nothing re-attaches
    assert 1 <= s["n_breaks"] <= p.n_springs  # so each spring breaks at most once
    # F is minus the sum of spring forces, each at most f_b
    assert 0 < s["F_mean_pN"] <= s["F_max_pN"] <= p.n_springs * p.f_b * (1 + 1e-9)
    assert 0 <= s["A_mean_nm"] <= p.n_springs * p.d


def test_real_parquet_columns_and_metadata(tiny_run):
    _, out, d = tiny_run
    df = pd.read_parquet(d / "traj.parquet")
    assert set(CURVE_COLUMNS) <= set(df.columns)
    p = make_params({"L": 100, "H": 50, "k_on0": 0})
    assert np.all(np.diff(df["u_nm"]) >= 0)
    np.testing.assert_allclose(df["t_s"] * p.V, df["u_nm"], rtol=1e-12, atol=1e-9)  # u = V t
    np.testing.assert_allclose(df["A_nm"], df["n_attached"] * p.d)  # A = n d b, b = 1 nm
    assert df["u_nm"].iloc[-1] == pytest.approx(1.4 * p.L)  # --u-max defaults to 1.4 L
    assert df["F_pN"].max() == pytest.approx(json.loads(out)["F_max_pN"], rel=1e-12)
    meta = read_parquet_metadata(d / "traj.parquet")
    assert set(PARAMETERS) <= set(meta)
    assert float(meta["L"]) == 100 and float(meta["H"]) == 50 and float(meta["k_on0"]) == 0
    assert meta["engine"] == "exact" and int(meta["seed"]) == 0
    assert frontpile.__version__ in meta.values()


def test_real_plot_is_a_png_and_no_temp_files(tiny_run):
    _, _, d = tiny_run
    png = (d / "traj.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000
    assert sorted(p.name for p in d.iterdir()) == ["traj.parquet", "traj.png"]


def test_real_same_seed_gives_bit_identical_parquet(tmp_path, capsys):
    args = ["simulate", "--set", "L=100", "--set", "H=50", "--set", "k_on0=30", "--seed", "3"]
    for name in ("a", "b"):
        assert cli.main([*args, "--json", "--out", str(tmp_path / f"{name}.parquet")]) == 0
    assert (tmp_path / "a.parquet").read_bytes() == (tmp_path / "b.parquet").read_bytes()


def test_real_unsolvable_state_is_one_line_and_leaves_output_untouched(tmp_path, capsys):
    """A roller grip with nothing attached has no solution: one line naming it, exit 2, old file kept."""
    out = tmp_path / "t.parquet"
    out.write_bytes(b"previous run")
    argv = ["simulate", *TINY, "--set", "grip=roller", "--out", str(out), "--json"]
    assert cli.main(argv) == 2
    std = capsys.readouterr()
    assert "roller" in one_error_line(std.err)
    assert std.out == ""
    assert out.read_bytes() == b"previous run"
    assert [p.name for p in tmp_path.iterdir()] == ["t.parquet"]
