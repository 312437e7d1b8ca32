"""frontpile.io: the commit, the lock's hash and the version a result records."""

import hashlib
import os
import shutil
import subprocess
from pathlib import Path

import pytest

import frontpile
from frontpile.io import git_commit, lock_sha256, provenance, source_root

ROOT = Path(__file__).resolve().parents[1]
IN_CI = os.environ.get("CI", "").lower() in ("1", "true", "yes")
# outside CI a machine without git skips these (said by -rs); in CI (.ci/run installs git) they run and fail
needs_git = pytest.mark.skipif(shutil.which("git") is None and not IN_CI, reason="git is not installed")


def _git(repo: Path, *args: str) -> str:
    cmd = ["git", "-C", str(repo), "-c", "user.name=t", "-c", "user.email=t@t", *args]
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.strip()


def _repo(tmp_path: Path, lock_text: str) -> Path:
    """A git repository with a committed requirements/lock.txt."""
    (tmp_path / "requirements").mkdir()
    (tmp_path / "requirements" / "lock.txt").write_text(lock_text)
    _git(tmp_path, "init", "-q")
    _git(tmp_path, "add", ".")
    _git(tmp_path, "commit", "-q", "-m", "lock")
    return tmp_path


@needs_git
def test_records_commit_and_lock_hash(tmp_path):
    repo = _repo(tmp_path, "numpy==2.4.6\n")
    p = provenance(repo)
    assert p == {
        "commit": _git(repo, "rev-parse", "HEAD"),
        "lock_sha256": hashlib.sha256(b"numpy==2.4.6\n").hexdigest()[:16],
        "frontpile": frontpile.__version__,
    }


@needs_git
def test_follows_lock_and_commit(tmp_path):
    """A new lock gives a new hash, a new commit a new commit id."""
    repo = _repo(tmp_path, "numpy==2.4.6\n")
    before = provenance(repo)
    (repo / "requirements" / "lock.txt").write_text("numpy==2.4.7\n")
    _git(repo, "commit", "-q", "-am", "new lock")
    after = provenance(repo)
    assert after["lock_sha256"] != before["lock_sha256"]
    assert after["commit"] != before["commit"]


def test_unknown_outside_a_repository(tmp_path):
    """No git work tree and no lock: both say "unknown" instead of failing."""
    p = provenance(tmp_path)
    assert p["commit"] == "unknown" and p["lock_sha256"] == "unknown"
    assert git_commit(None) == "unknown" and lock_sha256(None) == "unknown"


def test_lock_hash_length(tmp_path):
    f = tmp_path / "lock.txt"
    f.write_bytes(b"x")
    assert lock_sha256(f) == hashlib.sha256(b"x").hexdigest()[:16]
    assert lock_sha256(f, chars=64) == hashlib.sha256(b"x").hexdigest()


@needs_git
@pytest.mark.skipif(not (ROOT / ".git").exists() and not IN_CI, reason="not run from a git checkout")
def test_this_checkout():
    """Run from this source tree: its root, its HEAD and the sha256 of its lock."""
    assert source_root() == ROOT
    p = provenance()
    assert p["commit"] == _git(ROOT, "rev-parse", "HEAD")
    lock = (ROOT / "requirements" / "lock.txt").read_bytes()
    assert p["lock_sha256"] == hashlib.sha256(lock).hexdigest()[:16]


def test_table_metadata_carries_lock_and_commit():
    """What every result table records: the tables' keys plus the lock hash, same as provenance()."""
    from frontpile.io import table_metadata

    md = table_metadata(scene="x")
    p = provenance()
    assert md["lock_sha256"] == p["lock_sha256"] and md["frontpile_version"] == p["frontpile"]
    assert md["git_commit"].split("-dirty")[0] == p["commit"] and md["scene"] == "x"


@needs_git
def test_figures_record_version_commit_and_lock(tmp_path):
    """figlib.Figure.save writes the run's provenance into the PNG's text and the PDF's keywords."""
    import sys
    import types

    from PIL import Image

    from frontpile.io import table_metadata

    sys.path.insert(0, str(ROOT / "workflow" / "scripts" / "figures"))
    try:
        import figlib
    finally:
        sys.path.pop(0)
    out = {"png": str(tmp_path / "f.png"), "pdf": str(tmp_path / "f.pdf")}
    plot = {"context": "paper", "style": "ticks", "palette": "colorblind", "font_scale": 1.0, "dpi": 50,
            "panel_width": 2, "panel_height": 2}
    sm = types.SimpleNamespace(output=out, params=types.SimpleNamespace(figure={"title": "T", "scenes": []}, plot=plot),
                               log=[str(tmp_path / "f.log")], input=types.SimpleNamespace())
    F = figlib.Figure(sm)
    F.panels(1, 1)
    F.save()
    want = table_metadata()
    with Image.open(out["png"]) as im:
        assert {k: im.text.get(k) for k in want} == want and im.text["Title"] == "T"
    pdf = Path(out["pdf"]).read_bytes()
    assert f"git_commit={want['git_commit']}".encode() in pdf and f"lock_sha256={want['lock_sha256']}".encode() in pdf
