"""Result files: atomic output (Parquet with frontpile metadata, text, JSON), where a result came
from (commit, lock, version), the Hive-partitioned tables read back, and a workflow job's log.

Every writer goes through a temporary file in the target's own directory followed by
:func:`os.replace`, so a reader (or a Snakemake job) never sees a half-written file, and a run that
fails leaves an existing output untouched.

The Parquet writers keep the trajectory's parameters inside the file: the schema metadata holds one
key, ``b"frontpile"``, whose value is a JSON object of strings (every parameter, the engine, the
seed, dt, the package version).  A file still makes sense when moved.

Results record :func:`provenance` (the git commit, the environment lock ``requirements/lock.txt`` of
the source tree frontpile is imported from, and the version) as metadata beside their data, never as
an input of a rule, so a new lock or commit does not rerun anything; ``make venv`` installs exactly
the lock's versions.

>>> from frontpile.io import provenance
>>> sorted(provenance())
['commit', 'frontpile', 'lock_sha256']
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import os
import subprocess
import sys
import tempfile
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

__all__ = [
    "METADATA_KEY",
    "atomic_path",
    "write_parquet_atomic",
    "read_parquet_metadata",
    "write_text_atomic",
    "write_json_atomic",
    "read_tables",
    "read_scene_table",
    "job_logging",
    "provenance",
    "table_metadata",
    "source_root",
    "git_commit",
    "lock_sha256",
]

METADATA_KEY = b"frontpile"


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike, suffix: str = ".tmp") -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success move it onto ``path``, else delete it.

    The one atomic writer of the project (tables, text, figures, operators): the directory is
    created if needed, and the file gets ordinary permissions (``0666`` minus the umask, not
    ``mkstemp``'s ``0600``).  ``suffix`` ends the temporary name, for writers that choose the
    format by extension (``np.savez`` appends ``.npz`` to any other name).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> target = pathlib.Path(tempfile.mkdtemp()) / "x.txt"
    >>> with atomic_path(target) as tmp:
    ...     _ = tmp.write_text("hello")
    >>> target.read_text()
    'hello'
    """
    path = Path(path)
    directory = path.parent if str(path.parent) else Path(".")
    directory.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=suffix, dir=directory)
    os.close(fd)
    tmp = Path(tmp)
    try:
        yield tmp
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the file ordinary permissions
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _as_str_dict(metadata: Mapping[str, Any]) -> dict[str, str]:
    return {str(k): v if isinstance(v, str) else json.dumps(v) for k, v in metadata.items()}


def write_parquet_atomic(df, path: str | os.PathLike, metadata: Mapping[str, Any] | None = None) -> Path:
    """Write a pandas DataFrame to ``path`` as Parquet, atomically, with frontpile metadata.

    Parameters
    ----------
    df : pandas.DataFrame
        the table (the index is not stored).
    path : path-like
        the target; its directory is created if needed.
    metadata : mapping of str to str
        stored as JSON under the schema-metadata key ``b"frontpile"``; non-string values are
        JSON-encoded first.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.Table.from_pandas(df, preserve_index=False)
    meta = dict(table.schema.metadata or {})
    meta[METADATA_KEY] = json.dumps(_as_str_dict(metadata or {}), sort_keys=True).encode()
    table = table.replace_schema_metadata(meta)
    path = Path(path)
    with atomic_path(path) as tmp:
        pq.write_table(table, tmp)
    return path


def read_parquet_metadata(path: str | os.PathLike) -> dict[str, str]:
    """The frontpile metadata of a Parquet file written by :func:`write_parquet_atomic` ({} if none)."""
    import pyarrow.parquet as pq

    meta = pq.read_schema(path).metadata or {}
    raw = meta.get(METADATA_KEY)
    return json.loads(raw) if raw else {}


def write_text_atomic(text: str, path: str | os.PathLike, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` atomically."""
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding=encoding)
    return path


def write_json_atomic(obj: Any, path: str | os.PathLike, indent: int | None = 2) -> Path:
    """Write ``obj`` as JSON (sorted keys, trailing newline) to ``path`` atomically."""
    return write_text_atomic(json.dumps(obj, indent=indent, sort_keys=True) + "\n", path)


# ----------------------------------------------------------------------------- reading the tables back
def _read_hive(paths, keys: list[str], columns=None, file_key: str | None = None):
    """Files of one Hive-partitioned table (``<table>/<k1>=<v1>/.../file``) as one pyarrow dataset,
    read in the given order; the partition values ``keys`` (directories) and, with ``file_key``, the
    value in the file name become columns. Schemas are unified (a column missing in a file is null)."""
    import pandas as pd
    import pyarrow as pa
    import pyarrow.dataset as ds
    import pyarrow.parquet as pq

    paths = [str(p) for p in paths]
    if not paths:
        return pd.DataFrame()
    base = Path(paths[0]).parents[len(keys)]
    if any(Path(p).parents[len(keys)] != base for p in paths):
        raise ValueError(f"tables not all under {base}: {paths}")
    part_schema = pa.schema([(k, pa.string()) for k in keys])
    schema = pa.unify_schemas([*(pq.read_schema(p) for p in paths), part_schema], promote_options="permissive")
    dataset = ds.dataset(paths, schema=schema, format="parquet", partition_base_dir=str(base),
                         partitioning=ds.partitioning(part_schema, flavor="hive"))
    names = schema.names if columns is None else list(dict.fromkeys([*columns, *keys]))
    tables = []
    for frag in dataset.get_fragments():  # one per file, in the given order
        t = frag.to_table(schema=dataset.schema, columns=names)
        if file_key:
            value = Path(frag.path).stem.split("=", 1)[1]
            t = t.append_column(file_key, pa.array([value] * t.num_rows, pa.string()))
        tables.append(t)
    return pa.concat_tables(tables).to_pandas()


def read_tables(paths, columns=None):
    """Batch tables (``<table>/scene=<s>/point=<p>/trajs=<a>-<b>.parquet``) through pyarrow.dataset,
    with the partition values scene, point and trajs as columns."""
    return _read_hive(paths, ["scene", "point"], columns, file_key="trajs")


def read_scene_table(paths, scenes=None):
    """Summary / fronts tables of several scenes (``<table>/scene=<s>/<table>.parquet``) through
    pyarrow.dataset, with a `scene` column."""
    out = _read_hive(paths, ["scene"])
    if scenes is not None and len(out):
        out = out[out["scene"].isin(scenes)]
    return out


# ----------------------------------------------------------------------------- a workflow job's log
def job_logging(job) -> logging.Logger:
    """Log to a job's log file (and capture warnings and uncaught exceptions there).

    ``job`` is the file's path, or a Snakemake script's ``snakemake`` object (its ``log[0]``)."""
    path = job if isinstance(job, (str, os.PathLike)) else job.log[0]
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    logging.basicConfig(filename=path, filemode="w", level=logging.INFO,
                        format="%(asctime)s %(levelname)s %(message)s", force=True)
    logging.captureWarnings(True)
    log = logging.getLogger("frontpile.workflow")

    def _hook(kind, value, tb):
        log.error("uncaught exception", exc_info=(kind, value, tb))
        sys.__excepthook__(kind, value, tb)

    sys.excepthook = _hook
    return log


# ----------------------------------------------------------------------------- where a result came from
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
