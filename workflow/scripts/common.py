"""Helpers shared by the workflow's scripts: logging, provenance, atomic output (frontpile.io), reading tables."""

from __future__ import annotations

import logging
import sys
from pathlib import Path

import pandas as pd
import pyarrow as pa
import pyarrow.dataset as ds
import pyarrow.parquet as pq

from frontpile.io import write_parquet_atomic, write_text_atomic
from frontpile.provenance import table_metadata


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


def provenance(**extra) -> dict:
    """Metadata every table carries: version, git commit, lock hash (frontpile.provenance), plus ``extra``."""
    return table_metadata(**extra)


def write_parquet(df: pd.DataFrame, path, metadata: dict) -> None:
    """Atomic Parquet with metadata (frontpile.io.write_parquet_atomic), creating the directory."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    write_parquet_atomic(df, path, metadata)


def write_text(text: str, path) -> None:
    """Atomic text file (frontpile.io.write_text_atomic), creating the directory."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    write_text_atomic(text, path)


def _read_hive(paths, keys: list[str], columns=None, file_key: str | None = None) -> pd.DataFrame:
    """Files of one Hive-partitioned table (``<table>/<k1>=<v1>/.../file``) as one pyarrow dataset,
    read in the given order; the partition values ``keys`` (directories) and, with ``file_key``, the
    value in the file name become columns. Schemas are unified (a column missing in a file is null)."""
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


def read_tables(paths, columns=None) -> pd.DataFrame:
    """Batch tables (``<table>/scene=<s>/point=<p>/trajs=<a>-<b>.parquet``) through pyarrow.dataset,
    with the partition values scene, point and trajs as columns."""
    return _read_hive(paths, ["scene", "point"], columns, file_key="trajs")


def read_scene_table(paths, scenes=None) -> pd.DataFrame:
    """Summary / fronts tables of several scenes (``<table>/scene=<s>/<table>.parquet``) through
    pyarrow.dataset, with a `scene` column."""
    out = _read_hive(paths, ["scene"])
    if scenes is not None and len(out):
        out = out[out["scene"].isin(scenes)]
    return out
