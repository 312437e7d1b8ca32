"""Where a result came from: the git commit, the environment lock and the frontpile version.

Results record :func:`provenance` as metadata beside their data (never as an input of a rule, so a
new lock or commit does not rerun anything). The lock is ``requirements/lock.txt`` of the source
tree frontpile is imported from; ``make venv`` installs exactly its versions.

Examples
--------
>>> from frontpile.provenance import provenance
>>> sorted(provenance())
['commit', 'frontpile', 'lock_sha256']
"""

from __future__ import annotations

import hashlib
import subprocess
from pathlib import Path

UNKNOWN = "unknown"
LOCK_RELPATH = Path("requirements", "lock.txt")
HASH_CHARS = 16


def source_root() -> Path | None:
    """The repository root frontpile is imported from, or None for an installed copy.

    Returns
    -------
    pathlib.Path or None
        The directory holding ``pyproject.toml`` and ``src/frontpile`` (an editable install or
        ``PYTHONPATH=src``); None when the package lives elsewhere (a wheel in site-packages).
    """
    root = Path(__file__).resolve().parents[2]
    if (root / "pyproject.toml").is_file() and (root / "src" / "frontpile").is_dir():
        return root
    return None


def git_commit(root: Path | None) -> str:
    """The commit checked out at ``root`` (40 hex digits), or ``"unknown"``.

    ``"unknown"`` when ``root`` is None, is no git work tree, or git is missing. Uncommitted
    changes are not flagged.
    """
    if root is None:
        return UNKNOWN
    try:
        out = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "--verify", "HEAD"],
            capture_output=True, text=True, timeout=10,
        )
    except (OSError, subprocess.TimeoutExpired):
        return UNKNOWN
    commit = out.stdout.strip()
    if out.returncode != 0 or len(commit) != 40:
        return UNKNOWN
    return commit


def is_dirty(root: Path | None) -> bool:
    """Whether the work tree at ``root`` has uncommitted changes to tracked files (False if unknown)."""
    if root is None:
        return False
    try:
        out = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                             capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.TimeoutExpired):
        return False
    return out.returncode == 0 and bool(out.stdout.strip())


def table_metadata(**extra) -> dict[str, str]:
    """Metadata every result table carries: version, commit (``-dirty`` if the tree has changes), lock.

    The keys are the ones the tables have always had (``frontpile_version``, ``git_commit``) plus
    ``lock_sha256``; ``extra`` entries are added as they are.
    """
    root = source_root()
    p = provenance(root)
    commit = p["commit"] + ("-dirty" if is_dirty(root) else "")
    return {"frontpile_version": p["frontpile"], "git_commit": commit, "lock_sha256": p["lock_sha256"], **extra}


def lock_sha256(path: Path | None, chars: int = HASH_CHARS) -> str:
    """The first ``chars`` hex digits of the sha256 of the lock file, or ``"unknown"``.

    Parameters
    ----------
    path : pathlib.Path or None
        The lock file; None or a missing file gives ``"unknown"``.
    chars : int
        How many leading hex digits to keep (64 is the whole digest).
    """
    if path is None or not path.is_file():
        return UNKNOWN
    return hashlib.sha256(path.read_bytes()).hexdigest()[:chars]


def provenance(root: Path | None = None) -> dict[str, str]:
    """Commit, lock hash and frontpile version of the code that runs now.

    Parameters
    ----------
    root : pathlib.Path, optional
        The repository root; default: the one frontpile is imported from (:func:`source_root`).

    Returns
    -------
    dict
        ``{"commit": <git commit or "unknown">, "lock_sha256": <first 16 hex digits of the sha256
        of requirements/lock.txt or "unknown">, "frontpile": <version>}``, all strings.
    """
    from frontpile import __version__

    root = source_root() if root is None else Path(root)
    lock = None if root is None else root / LOCK_RELPATH
    return {"commit": git_commit(root), "lock_sha256": lock_sha256(lock), "frontpile": __version__}
