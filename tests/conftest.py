"""Fixtures shared by several test files.

``quick_local_run``: one real local run of the quick scene set (config/quick.yaml, the repository's
Snakefile, profiles/local, 2 cores) in a temporary working directory holding a copy of config/.
It is session-scoped because it takes minutes: tests/test_workflow_e2e.py checks its outputs and
incremental re-runs, and tests/slurm/test_slurm.py compares a SLURM run of the same set with it.
Tests must not change anything under its results/.
"""

from __future__ import annotations

import dataclasses
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

ROOT = Path(__file__).resolve().parents[1]

#: CI runs .ci/run with CI=true: there a missing component fails the run instead of skipping tests
IN_CI = os.environ.get("CI", "").lower() in ("1", "true", "yes")

# One Hypothesis profile for every property test, locally as in CI: derandomized (the same examples on
# every run, so a failure anywhere can be reproduced), no example database, no deadline (numba compiles
# on first use). A test's own @settings changes only what it names (e.g. max_examples).
settings.register_profile("frontpile", derandomize=True, database=None, deadline=None, print_blob=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("frontpile")


def unavailable(reason: str):
    """Skip a test whose component is missing, except in CI, where the same gap fails the test."""
    if IN_CI:
        pytest.fail(f"cannot run in CI: {reason}")
    pytest.skip(reason)
QUICK_TIMEOUT_S = 1800  # a hung run must not block CI forever (the run takes 3-9 min here)


def snakemake_exe() -> str:
    exe = Path(sys.executable).with_name("snakemake")
    return str(exe) if exe.exists() else "snakemake"


@dataclasses.dataclass(frozen=True)
class QuickRun:
    work: Path  # working directory (config/ copied in, outputs in results/quick/)
    elapsed: float  # seconds
    result: subprocess.CompletedProcess


@pytest.fixture(scope="session")
def quick_local_run(tmp_path_factory) -> QuickRun:
    work = tmp_path_factory.mktemp("quick")
    shutil.copytree(ROOT / "config", work / "config")
    cmd = [snakemake_exe(), "--snakefile", str(ROOT / "Snakefile"), "--directory", str(work),
           "--profile", str(ROOT / "profiles" / "local"), "--cores", "2", "--configfile", "config/quick.yaml"]
    t0 = time.perf_counter()
    res = subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=QUICK_TIMEOUT_S)
    elapsed = time.perf_counter() - t0
    print(f"[quick_local_run] local run of the quick set: {elapsed:.0f} s")
    assert res.returncode == 0, (res.stdout + res.stderr)[-6000:]
    return QuickRun(work=work, elapsed=elapsed, result=res)


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    """Say which path the digests took on this machine (tests/test_digests.py)."""
    from test_digests import DIGEST_PATH

    text = config.stash.get(DIGEST_PATH, None)
    if text:
        terminalreporter.write_sep("-", "frontpile digests")
        terminalreporter.write_line(text)
