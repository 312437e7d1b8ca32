"""Helpers shared by the workflow's scripts: logging, provenance, atomic Parquet, reading tables."""

from __future__ import annotations

import contextlib
import json
import logging
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import pandas as pd

from frontpile import __version__
from frontpile.params import PARAMETERS

PARAM_NAMES = list(PARAMETERS)


def setup_logging(snakemake) -> logging.Logger:
    """Log to snakemake.log[0] (and capture warnings and uncaught exceptions there)."""
    path = snakemake.log[0]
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


def git_commit() -> str:
    """HEAD of the repository holding this workflow (+ '-dirty' if the tree has changes)."""
    here = Path(__file__).resolve().parent
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True,
                              timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=here,
                               capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return (head or "unknown") + ("-dirty" if dirty else "")


def provenance(**extra) -> dict:
    """Metadata every table carries: package version, git commit, plus the caller's entries."""
    return {"frontpile_version": __version__, "git_commit": git_commit(), **extra}


def write_parquet(df: pd.DataFrame, path, metadata: dict) -> None:
    """Atomic Parquet with metadata (frontpile.io when present, else temp file + os.replace)."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    try:
        from frontpile.io import write_parquet_atomic
    except ImportError:  # pragma: no cover - older package
        write_parquet_atomic = None
    if write_parquet_atomic is not None:
        write_parquet_atomic(df, path, metadata)
        return
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.Table.from_pandas(df, preserve_index=False)
    meta = dict(table.schema.metadata or {})
    meta[b"frontpile"] = json.dumps({k: v if isinstance(v, str) else json.dumps(v) for k, v in metadata.items()},
                                    sort_keys=True).encode()
    table = table.replace_schema_metadata(meta)
    fd, tmp = tempfile.mkstemp(dir=Path(path).parent, prefix=f".{Path(path).name}.", suffix=".tmp")
    os.close(fd)
    try:
        pq.write_table(table, tmp)
        os.replace(tmp, path)
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)


def write_text(text: str, path) -> None:
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=Path(path).parent, prefix=f".{Path(path).name}.", suffix=".tmp")
    os.close(fd)
    try:
        Path(tmp).write_text(text, encoding="utf-8")
        os.replace(tmp, path)
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)


def with_params(df: pd.DataFrame, params: dict) -> pd.DataFrame:
    """Append one column per model parameter (constant over the table)."""
    df = df.copy()
    for name in PARAM_NAMES:
        df[name] = pd.Series([params[name]] * len(df), index=df.index, dtype=_dtype(name))
    return df


def _dtype(name):
    kind = PARAMETERS[name].kind
    return {float: "float64", int: "int64", str: "string"}[kind]


def read_tables(paths, columns=None) -> pd.DataFrame:
    """Concatenate batch tables, adding the Hive partition values (scene, point, trajs) as columns."""
    frames = []
    for path in paths:
        df = pd.read_parquet(path, columns=columns)
        for part in Path(path).parent.parts[-2:]:
            if "=" in part:
                key, value = part.split("=", 1)
                df[key] = value
        stem = Path(path).stem
        if "=" in stem:
            df[stem.split("=", 1)[0]] = stem.split("=", 1)[1]
        frames.append(df)
    frames = [f for f in frames if len(f)] or frames[:1]
    if not frames:
        return pd.DataFrame()
    return pd.concat(frames, ignore_index=True)


def read_scene_table(paths, scenes=None) -> pd.DataFrame:
    """Summary / fronts tables of several scenes (one file per scene) with a `scene` column."""
    frames = []
    for path in paths:
        df = pd.read_parquet(path)
        df["scene"] = Path(path).parent.name.split("=", 1)[1]
        frames.append(df)
    out = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()
    if scenes is not None and len(out):
        out = out[out["scene"].isin(scenes)]
    return out
