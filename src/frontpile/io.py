"""Atomic file output: Parquet with frontpile metadata, text and JSON.

Every writer goes through a temporary file in the target's own directory followed by
:func:`os.replace`, so a reader (or a Snakemake job) never sees a half-written file, and a run that
fails leaves an existing output untouched.

The Parquet writers keep the trajectory's parameters inside the file: the schema metadata holds one
key, ``b"frontpile"``, whose value is a JSON object of strings (every parameter, the engine, the
seed, dt, the package version).  A file still makes sense when moved.
"""

from __future__ import annotations

import contextlib
import json
import os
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
