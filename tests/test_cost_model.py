"""The stores' cost model is fitted by code: the committed constants (src/frontpile/operators/
cost_model.json) are what benchmarks/fit_cost_model.py gives from the committed bench measurements."""

import importlib.util
import json
from pathlib import Path

import pytest

from frontpile.operators import cost_model

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def fitter():
    spec = importlib.util.spec_from_file_location("fit_cost_model", ROOT / "benchmarks" / "fit_cost_model.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_committed_constants_are_the_refit(fitter):
    """Fails when a measurement, a parameter of the fit or the data file changed without a refit
    (`python benchmarks/fit_cost_model.py` rewrites it)."""
    committed = json.loads(cost_model.COST_MODEL_FILE.read_text())
    assert fitter.differences(committed, fitter.fit()) == []


def test_the_cost_model_reads_the_data_file():
    constants = json.loads(cost_model.COST_MODEL_FILE.read_text())["constants"]
    assert constants and all(getattr(cost_model, name) == value for name, value in constants.items())


def test_margins_are_parameters_of_the_fit(fitter):
    """The cost margin scales every fitted cost; the event rates and the memory envelope stay."""
    base = fitter.fit()["constants"]
    doubled = fitter.fit({**fitter.PARAMETERS, "cost_margin": 2.0})["constants"]
    for name in ("DENSE_S_PER_NB2", "BAND_S_PER_NW", "DENSE_COND_S", "BAND_SETUP_S_PER_NW", "DENSE_INV_S_PER_NB3"):
        assert doubled[name] == pytest.approx(2 * base[name], rel=1e-3), name
    for name in ("EVENTS_PER_D", "DENSE_BYTES_PER_NB2", "DENSE_COND_EXP"):
        assert doubled[name] == base[name], name
    assert fitter.differences({"parameters": fitter.PARAMETERS, "constants": base},
                              {"parameters": fitter.PARAMETERS, "constants": doubled})


def test_the_fit_follows_the_measurements(fitter, tmp_path, monkeypatch):
    """A crossover table whose banded cells cost twice as much gives twice the banded constant."""
    rows = [json.loads(line) for line in fitter.CROSSOVER.read_text().splitlines() if line.strip()]
    for r in rows:
        if r["solver"] == "banded":
            r["ms_per_event_cpu"] *= 2
    path = tmp_path / "crossover.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in rows))
    base = fitter.fit()["constants"]
    monkeypatch.setattr(fitter, "CROSSOVER", path)
    moved = fitter.fit()["constants"]
    assert moved["BAND_S_PER_NW"] == pytest.approx(2 * base["BAND_S_PER_NW"], rel=1e-3)
    assert moved["DENSE_S_PER_NB2"] == base["DENSE_S_PER_NB2"]
