"""Harness test of cluster submission against a real single-node SLURM (issue 5).

Starts the cluster with .ci/slurm/start.sh unless one is already up, runs the tiny workflow in
tests/slurm/Snakefile with `--executor slurm --profile profiles/slurm`, and checks that
  * every job really went through sbatch (SLURM job ids recorded by the jobs, squeue history),
  * the short "point" jobs were grouped into one submission,
  * the outputs equal those of a local run (`--cores 2`),
  * the job that fails on purpose on its first attempt is reported and completed by a retry.
Stops the daemons with .ci/slurm/stop.sh afterwards if this test started them.

Needs root plus the packages from .ci/slurm/install.sh (the fixture runs it when something is
missing). Outside CI the test is skipped when that is impossible; in CI (CI=true) it fails.
Run:  pytest -m slurm tests/slurm -v
"""

from __future__ import annotations

import importlib.util
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.slurm

REPO = Path(__file__).resolve().parents[2]
CI_DIR = REPO / ".ci" / "slurm"
PROFILE = REPO / "profiles" / "slurm"
SNAKEFILE = Path(__file__).resolve().parent / "Snakefile"
N_POINTS = 4
# seconds: a hung status loop must not eat CI's budget (snakemake ignores SIGTERM while it
# still waits for jobs, so the whole process group gets SIGKILL)
RUN_TIMEOUT = int(os.environ.get("FRONTPILE_SLURM_RUN_TIMEOUT", "480"))
IN_CI = os.environ.get("CI", "").lower() in ("1", "true", "yes")


def _unavailable(reason: str):
    if IN_CI:
        pytest.fail(f"SLURM test cannot run in CI: {reason}")
    pytest.skip(reason)


def _have_everything() -> bool:
    bins = ["slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "munged"]
    have_bins = all(shutil.which(b) or Path("/usr/sbin", b).exists() for b in bins)
    have_plugin = importlib.util.find_spec("snakemake_executor_plugin_slurm") is not None
    return have_bins and have_plugin


def _cluster_up() -> bool:
    try:
        out = subprocess.run(
            ["sinfo", "-h", "-o", "%T"], capture_output=True, text=True, timeout=10
        )
    except (OSError, subprocess.TimeoutExpired):
        return False
    return out.returncode == 0 and any(
        s.strip() in ("idle", "mixed", "allocated", "completing") for s in out.stdout.split()
    )


def _bash(script: Path, timeout: int = 600) -> float:
    t0 = time.monotonic()
    env = dict(os.environ, PYTHON=sys.executable)
    subprocess.run(["bash", str(script)], check=True, timeout=timeout, env=env)
    return time.monotonic() - t0


@pytest.fixture(scope="module")
def slurm_cluster():
    """A running single-node SLURM; started (and afterwards stopped) here if needed."""
    if os.geteuid() != 0:
        _unavailable("needs root to run munged/slurmctld/slurmd")
    if not _have_everything():
        if shutil.which("apt-get") is None:
            _unavailable("slurm-wlm/munge not installed and no apt-get")
        dt = _bash(CI_DIR / "install.sh")
        print(f"[slurm] install.sh took {dt:.1f} s")
        importlib.invalidate_caches()
    if not _have_everything():
        _unavailable("install.sh did not provide slurm + the snakemake SLURM plugin")

    started_here = False
    if not _cluster_up():
        dt = _bash(CI_DIR / "start.sh", timeout=180)
        print(f"[slurm] start.sh took {dt:.1f} s")
        started_here = True
    try:
        yield
    finally:
        if started_here:
            dt = _bash(CI_DIR / "stop.sh", timeout=180)
            print(f"[slurm] stop.sh took {dt:.1f} s")


def _run_snakemake(workdir: Path, extra: list[str]) -> tuple[int, str, float]:
    """Run snakemake in workdir; return (exit code, combined log, seconds)."""
    workdir.mkdir(parents=True, exist_ok=True)
    shutil.copy(SNAKEFILE, workdir / "Snakefile")
    cmd = [
        sys.executable, "-m", "snakemake",
        "--snakefile", str(workdir / "Snakefile"),
        "--directory", str(workdir),
        *extra,
    ]  # fmt: skip
    t0 = time.monotonic()
    logf = workdir / "snakemake.out"
    with open(logf, "w") as fh:
        proc = subprocess.Popen(
            cmd, cwd=workdir, stdout=fh, stderr=subprocess.STDOUT, start_new_session=True
        )
        try:
            rc = proc.wait(timeout=RUN_TIMEOUT)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            rc = -9
    log = logf.read_text()
    if rc == -9:
        # cancel what this run left in the queue (jobs are named after the SLURM run ID)
        m = re.search(r"SLURM run ID: (\S+)", log)
        if m:
            subprocess.run(["scancel", "--name", m.group(1)], check=False)
        log += f"\n[test] snakemake killed after {RUN_TIMEOUT} s\n"
    return rc, log, time.monotonic() - t0


def _results(workdir: Path) -> dict[str, bytes]:
    root = workdir / "results"
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_slurm_run_matches_local_and_retries(slurm_cluster, tmp_path):
    t_all = time.monotonic()

    # ---- local reference run: same workflow, same "seeds", no forced failure
    local = tmp_path / "local"
    rc, log_local, t_local = _run_snakemake(
        local, ["--cores", "2", "--config", f"n_points={N_POINTS}"]
    )
    assert rc == 0, log_local[-3000:]
    ref = _results(local)
    assert len(ref) == N_POINTS + 2, sorted(ref)

    # ---- the same on SLURM, with one job failing on its first attempt
    remote = tmp_path / "slurm"
    rc, log, t_slurm = _run_snakemake(
        remote,
        [
            "--executor", "slurm",
            "--profile", str(PROFILE),
            # poll early: the test's jobs take seconds (profile default is 5 s)
            "--slurm-init-seconds-before-status-checks", "1",
            "--retries", "1",
            "--slurm-keep-successful-logs",
            "--config", f"n_points={N_POINTS}", "fail_once=True",
        ],
    )  # fmt: skip
    print(f"[slurm] local run {t_local:.1f} s, SLURM run {t_slurm:.1f} s")
    assert rc == 0, log[-6000:]

    # outputs equal those of the local run
    assert _results(remote) == ref

    # the plugin used squeue (no accounting here: sacct would hang the run)
    assert "Falling back to 'sacct'" not in log
    run_id = re.search(r"SLURM run ID: (\S+)", log).group(1)

    # every job went through sbatch: job ids recorded inside the jobs ...
    where = {p.name: p.read_text().split() for p in (remote / "where").iterdir()}
    point_ids = {where[f"point_{i}.txt"][0] for i in range(N_POINTS)}
    assert all(j.isdigit() for j in point_ids), where
    # ... the short jobs were grouped into a single submission (group-components short=5)
    assert len(point_ids) == 1, where
    assert "Group job short" in log
    # ... and the combine job that succeeded ran as a separate SLURM job, on attempt 2
    assert where["combine.txt"][0].isdigit() and where["combine.txt"][0] not in point_ids
    assert where["combine.txt"][1:] == ["attempt", "2"], where["combine.txt"]

    # the forced failure is reported by snakemake, then retried
    m = re.search(r"Error in rule combine:\s*\n\s*message: SLURM-job '(\d+)' failed", log)
    assert m, log[-6000:]
    failed_id = m.group(1)
    assert "Trying to restart job" in log
    assert re.search(r"Finished job(id)?: \d+ \(Rule: combine\)", log), log[-3000:]
    # the failed job's SLURM log is kept and holds the job's own error
    failed_log = remote / ".snakemake" / "slurm_logs" / "rule_combine" / f"{failed_id}.log"
    assert "forced failure on attempt 1" in failed_log.read_text()

    # SLURM's own view (finished jobs stay visible for MinJobAge): 1 group + 2 combine + summary
    sq = subprocess.run(
        ["squeue", "--states=all", "--noheader", "--format=%i|%T", "--name", run_id],
        capture_output=True, text=True, check=True,
    ).stdout  # fmt: skip
    states = dict(line.split("|") for line in sq.split())
    assert states.get(failed_id) == "FAILED", states
    assert sorted(states.values()) == ["COMPLETED"] * 3 + ["FAILED"], states

    print(f"[slurm] test body took {time.monotonic() - t_all:.1f} s")
