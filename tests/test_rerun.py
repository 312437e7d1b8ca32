"""The workflow's rerun decision, with Snakemake really started.

One tiny real run (one point, two batches, one figure of its own) in a copy of the workflow and of
the package (``src/`` on PYTHONPATH, so that a test can edit code without touching the repository),
then dry runs on copies of that tree:
  * editing the job module or the batch runner (the simulate side's code) plans no job;
  * an edited figure script plans its figure alone;
  * a changed results version (frontpile.jobs.RESULTS_VERSION) plans every operator and simulate
    job and their dependants.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow
OUT = "results/rr"
FIGURE = f"{OUT}/figures/tiny.png"
FIGURE_SCRIPT = '''"""A figure of the rerun tests: the number of summary rows."""
import pandas as pd

n = sum(len(pd.read_parquet(f)) for f in snakemake.input.summary)  # noqa: F821
for path in (snakemake.output.png, snakemake.output.pdf):  # noqa: F821
    open(path, "w").write(f"{n} rows\\n")
'''
OVERLAY = {"outdir": OUT,
           "scenes": {"tiny": {"params": {"L": 300}, "grid": {"k_on0": [3]}, "trajectories": 2, "batch_size": 1}},
           "figures": {"tiny": {"script": "tiny.py", "scenes": ["tiny"], "title": "tiny"}}}


def snakemake(work: Path, *args):
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe) if exe.exists() else "snakemake", "--snakefile", str(work / "Snakefile"), "--directory", str(work),
           "--profile", str(work / "profiles" / "local"), "--cores", "2", "--configfile", "config/config.yaml",
           "tiny.yaml", *args, "--", FIGURE]
    env = dict(os.environ, PYTHONPATH=str(work / "src"))
    return subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=900, env=env)


def planned(res) -> list[str]:
    """The rules of every job a dry run plans (the target rule aside)."""
    assert res.returncode == 0, (res.stdout + res.stderr)[-4000:]
    rules = [m.group(1) for line in (res.stdout + res.stderr).splitlines()
             if (m := re.match(r"^(?:local)?rule (\S+):$", line.strip()))]
    return sorted(r for r in rules if r != "all")


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    """The working directory of the real run: Snakefile, workflow, config, profiles, src, results."""
    work = tmp_path_factory.mktemp("rerun")
    ignore = shutil.ignore_patterns("*.egg-info")  # __pycache__ kept: numba's cache of the engine (mtimes kept)
    for name in ("workflow", "config", "profiles", "src"):
        shutil.copytree(ROOT / name, work / name, ignore=ignore)
    shutil.copy2(ROOT / "Snakefile", work / "Snakefile")
    (work / "workflow" / "scripts" / "figures" / "tiny.py").write_text(FIGURE_SCRIPT)
    (work / "workflow" / "report" / "tiny.rst").write_text("The rerun tests' figure.\n")
    (work / "tiny.yaml").write_text(yaml.safe_dump(OVERLAY))
    res = snakemake(work)
    assert res.returncode == 0, (res.stdout + res.stderr)[-6000:]
    assert (work / FIGURE).read_text() == "1 rows\n"
    assert planned(snakemake(work, "--dry-run")) == []
    return work


@pytest.fixture
def copy(tree, tmp_path):
    """A copy of the finished tree (results, Snakemake's metadata and mtimes kept)."""
    dst = tmp_path / "work"
    shutil.copytree(tree, dst, symlinks=True)
    return dst


def _append(path: Path, text: str):
    path.write_text(path.read_text() + text)


def test_editing_the_simulate_side_code_reruns_nothing(copy):
    for module in ("jobs.py", "batch.py"):
        _append(copy / "src" / "frontpile" / module, "\n# an edit that changes no result\n")
    _append(copy / "workflow" / "rules" / "simulate.smk", "\n# an edit outside the rule\n")
    assert planned(snakemake(copy, "--dry-run")) == []


def test_an_edited_figure_script_reruns_its_figure_alone(copy):
    _append(copy / "workflow" / "scripts" / "figures" / "tiny.py", "# restyled\n")
    assert planned(snakemake(copy, "--dry-run")) == ["figure_tiny"]


def test_a_changed_results_version_reruns_the_simulations(copy):
    jobs = copy / "src" / "frontpile" / "jobs.py"
    text = jobs.read_text()
    assert "\nRESULTS_LAYOUT = 1\n" in text
    jobs.write_text(text.replace("\nRESULTS_LAYOUT = 1\n", "\nRESULTS_LAYOUT = 2\n"))
    res = snakemake(copy, "--dry-run")
    assert planned(res) == ["aggregate", "figure_tiny", "operator", "simulate", "simulate"]
    assert "Params have changed since last execution" in res.stdout + res.stderr
