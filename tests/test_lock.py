"""The environment lock: requirements/lock.txt pins a closed set that fits pyproject.toml, and the
venv running the tests holds exactly those versions.

``make venv`` installs the lock and writes its sha256 into ``<venv>/.frontpile-installed``. The venv
checks run in such a venv (CI sets FRONTPILE_REQUIRE_LOCK=1 so they can never be skipped there); in
an environment of one's own (``pip install -e .[test]``) they are skipped, the lock checks are not.
"""

import hashlib
import importlib.metadata as md
import os
import re
import sys
import tomllib
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

ROOT = Path(__file__).resolve().parents[1]
LOCK = ROOT / "requirements" / "lock.txt"
LOCK_IN = ROOT / "requirements" / "lock.in"
UV_PIN = ROOT / "requirements" / "uv.txt"
STAMP = Path(sys.prefix) / ".frontpile-installed"
PIN = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==([^\s;\\]+)")


def parse_lock(text: str) -> dict[str, tuple[str, int]]:
    """``{canonical name: (version, number of hashes)}`` of a ``uv pip compile`` output."""
    pins: dict[str, tuple[str, int]] = {}
    name = None
    for line in text.splitlines():
        m = PIN.match(line)
        if m:
            name = canonicalize_name(m[1])
            assert name not in pins, f"{LOCK.name}: {name} is pinned twice"
            pins[name] = (m[2], 0)
        elif line.strip().startswith("--hash=sha256:") and name is not None:
            pins[name] = (pins[name][0], pins[name][1] + 1)
        elif line and not line.startswith((" ", "#")):
            raise AssertionError(f"{LOCK.name}: not a pin: {line!r}")
    return pins


PINS = parse_lock(LOCK.read_text())


def top_requirements() -> list[Requirement]:
    """pyproject's dependencies with the extras ``make venv`` installs, and requirements/lock.in."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    reqs = list(project["dependencies"])
    for extra in ("test", "workflow"):
        reqs += project["optional-dependencies"][extra]
    for line in LOCK_IN.read_text().splitlines():
        if line.strip() and not line.lstrip().startswith("#"):
            reqs.append(line.strip())
    return [Requirement(r) for r in reqs]


def misfits(reqs, pins) -> list[str]:
    """Each requirement that the pins miss or pin outside its range, as one line."""
    bad = []
    for req in reqs:
        name = canonicalize_name(req.name)
        if name not in pins:
            bad.append(f"{req} is not in the lock")
        elif not req.specifier.contains(Version(pins[name][0]), prereleases=True):
            bad.append(f"{req}: the lock pins {name}=={pins[name][0]}")
    return bad


def drift(pins, installed=md.version) -> list[str]:
    """Each locked package the environment lacks or holds at another version, as one line."""
    bad = []
    for name, (version, _) in sorted(pins.items()):
        try:
            have = installed(name)
        except md.PackageNotFoundError:
            bad.append(f"{name}=={version} is locked but not installed")
            continue
        if Version(have) != Version(version):
            bad.append(f"{name}: installed {have}, locked {version}")
    return bad


def made_from_lock() -> bool:
    """True in a venv that ``make venv`` made (skip the venv checks elsewhere, never in CI)."""
    if os.environ.get("FRONTPILE_REQUIRE_LOCK") == "1":
        return True
    return STAMP.is_file()


needs_locked_venv = pytest.mark.skipif(
    not made_from_lock(), reason=f"{sys.prefix} is not a venv made by `make venv`"
)


def test_lock_pins_every_top_requirement_in_range():
    bad = misfits(top_requirements(), PINS)
    assert not bad, "requirements/lock.txt is out of date (make lock):\n" + "\n".join(bad)


def test_every_pin_has_hashes():
    bare = [name for name, (_, n) in PINS.items() if n == 0]
    assert not bare, f"pins without --hash (pip --require-hashes refuses them): {bare}"


def test_the_installer_is_pinned_with_hashes():
    """``make venv`` installs uv from requirements/uv.txt with pip --require-hashes, then the lock with it."""
    pins = parse_lock(UV_PIN.read_text())
    assert list(pins) == ["uv"] and pins["uv"][1] > 0, f"{UV_PIN.name} must pin uv alone, with hashes: {pins}"


def test_slurm_plugin_pin_matches_install_script():
    """.ci/slurm/install.sh installs the plugin only if the venv lacks this very version."""
    script = (ROOT / ".ci" / "slurm" / "install.sh").read_text()
    m = re.search(r"snakemake-executor-plugin-slurm==([0-9][^\s\"'}]*)", script)
    assert m, ".ci/slurm/install.sh names no pinned snakemake-executor-plugin-slurm"
    assert PINS["snakemake-executor-plugin-slurm"][0] == m[1]


def test_drift_is_seen():
    """The venv check is not blind: a wrong version and a missing package are both named."""
    pins = {"numpy": ("0.0.1", 1), "no-such-package-xyz": ("1.0", 1)}
    assert drift(pins) == [
        "no-such-package-xyz==1.0 is locked but not installed",
        f"numpy: installed {md.version('numpy')}, locked 0.0.1",
    ]
    assert misfits([Requirement("numpy>=1.26")], pins) == ["numpy>=1.26: the lock pins numpy==0.0.1"]


@needs_locked_venv
def test_venv_holds_the_lock():
    assert STAMP.is_file(), f"{STAMP} is missing: run make venv"
    want = hashlib.sha256(LOCK.read_bytes()).hexdigest()
    assert STAMP.read_text().split()[:1] == [want], (
        f"{sys.prefix} was installed from another lock than requirements/lock.txt: run make venv"
    )
    bad = drift(PINS)
    assert not bad, (
        f"{sys.prefix} drifted from requirements/lock.txt (re-install: rm {STAMP}; make venv):\n"
        + "\n".join(bad)
    )


@needs_locked_venv
def test_lock_is_closed():
    """Every dependency of every locked package (with the extras asked for) is locked, in range."""
    todo = [(canonicalize_name(r.name), frozenset(r.extras)) for r in top_requirements()]
    seen, bad = set(), []
    while todo:
        name, extras = todo.pop()
        if (name, extras) in seen or name not in PINS:
            continue
        seen.add((name, extras))
        try:
            requires = md.requires(name) or []
        except md.PackageNotFoundError:  # test_venv_holds_the_lock names it
            continue
        for text in requires:
            req = Requirement(text)
            if req.marker and not any(
                req.marker.evaluate({"extra": e}) for e in extras | {""}
            ):
                continue
            bad += [f"{name} needs {m}" for m in misfits([req], PINS)]
            todo.append((canonicalize_name(req.name), frozenset(req.extras)))
    assert not bad, "requirements/lock.txt is not closed (make lock):\n" + "\n".join(bad)
