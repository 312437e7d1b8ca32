"""The run's tables as the claims rules read them, and the bootstrap over trajectories they share.

:class:`Tables` reads ``<results>/data/<table>/scene=<s>/...`` through :mod:`frontpile.io` (the summary
and fronts tables one file a scene; stats, peaks, profiles and trajectories one file a batch), once
a table, for the scenes of this run only (a scene the run does not hold raises
:class:`~frontpile.checks.claims.NotRun`).  Rows are picked by ``where`` mappings (:func:`select`).

:func:`boot` resamples trajectories: each *group* (one parameter point, or any set of rows the rule
treats as one sample) is a per-trajectory numerator and denominator, its statistic the ratio of their
sums (a mean: denominators 1; the pooled Phase-4 mean F_S: peak sums over peak counts).  A rule
combines the groups' resampled statistics with numpy and reads the percentile interval.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from ..analysis.bootstrap import point_seed
from .claims import NotRun

__all__ = ["Tables", "select", "Group", "boot", "trajectory_groups", "deterministic"]

BATCH_TABLES = ("stats", "peaks", "profiles", "trajectories")
SCENE_TABLES = ("summary", "fronts")


class Tables:
    """The tables of one run under ``results`` for ``scenes`` (the scenes its config ran).

    ``level``, ``n_resamples`` and ``seed`` are the config's ``analysis`` (intervals of every rule)."""

    def __init__(self, results, scenes: Sequence[str], level: float = 0.95, n_resamples: int = 2000,
                 seed: int = 0, frames: Mapping | None = None):
        self.results = Path(results) if results is not None else None
        self.scenes = set(scenes)
        self.level, self.n_resamples, self.seed = float(level), int(n_resamples), int(seed)
        self._cache: dict = dict(frames or {})  # (table, scene) -> DataFrame (tests pass frames)

    def has(self, scene: str) -> bool:
        return scene in self.scenes

    def read(self, table: str, scene: str) -> pd.DataFrame:
        """Table ``table`` of ``scene`` (``NotRun`` if the run has no such scene or no such files)."""
        key = (table, scene)
        if key in self._cache:
            return self._cache[key]
        if scene not in self.scenes:
            raise NotRun(f"scene {scene} is not in this run")
        if self.results is None:
            raise NotRun(f"no {table} table of scene {scene}")
        from ..io import read_scene_table, read_tables

        base = self.results / "data" / table / f"scene={scene}"
        if table in SCENE_TABLES:
            paths = sorted(base.glob(f"{table}.parquet"))
            df = read_scene_table(paths) if paths else pd.DataFrame()
        elif table in BATCH_TABLES:
            paths = sorted(base.glob("point=*/trajs=*.parquet"))
            df = read_tables(paths) if paths else pd.DataFrame()
        else:
            raise ValueError(f"unknown table {table!r} (known: {', '.join(SCENE_TABLES + BATCH_TABLES)})")
        if df.empty:
            raise NotRun(f"no {table} rows for scene {scene} under {base.parent.parent.name}/")
        self._cache[key] = df
        return df

    def rows(self, table: str, scene: str, where: Mapping | None = None) -> pd.DataFrame:
        """The rows of ``table`` of ``scene`` whose parameters match ``where`` (``NotRun`` if none)."""
        df = self.read(table, scene)
        if table in BATCH_TABLES or table == "fronts":
            df = self._with_params(df, scene, table)
        out = select(df, where)
        if out.empty:
            raise NotRun(f"no {table} rows of scene {scene} with {dict(where or {})}")
        return out

    def _with_params(self, df: pd.DataFrame, scene: str, table: str) -> pd.DataFrame:
        """Batch tables carry the parameters; the fronts table gets them from the summary (by point)."""
        if table != "fronts" or "k_on0" in df.columns:
            return df
        summ = self.read("summary", scene)
        extra = [c for c in summ.columns if c not in df.columns or c == "point"]
        return df.merge(summ[extra], on="point", how="left")

    def rng(self, *key) -> np.random.Generator:
        return np.random.default_rng(point_seed(self.seed, *map(str, key)))


def _matches(col: pd.Series, value, d: pd.Series | None) -> pd.Series:
    vals = value if isinstance(value, (list, tuple)) else [value]
    out = pd.Series(False, index=col.index)
    for v in vals:
        if isinstance(v, str):
            out |= col.astype(str) == v
        else:
            x = col.astype(float) / d if d is not None else col.astype(float)
            out |= np.isclose(x, float(v), rtol=1e-9, atol=1e-12)
    return out


def select(df: pd.DataFrame, where: Mapping | None) -> pd.DataFrame:
    """Rows of ``df`` whose columns match ``where`` (value or list of values; ``L`` in units of d;
    ``kdv``: k_on0 d / V)."""
    if not where:
        return df
    mask = pd.Series(True, index=df.index)
    for key, value in where.items():
        if key == "kdv":
            col = df["k_on0"] * df["d"] / df["V"]
            mask &= _matches(col, value, None)
        elif key == "L":
            mask &= _matches(df["L"], value, df["d"])
        elif key in df.columns:
            mask &= _matches(df[key], value, None)
        else:
            raise KeyError(f"where: no column {key!r}")
    return df[mask]


def deterministic(rows: pd.DataFrame) -> bool:
    """No re-attachment under threshold breaking: every trajectory of these points is the same."""
    return bool(len(rows)) and bool(((rows["k_on0"] == 0) & (rows["breaking"].astype(str) == "threshold")).all())


class Group:
    """One sample: per-trajectory numerators and denominators; its statistic sum(num) / sum(den)."""

    def __init__(self, num, den=None, exact: bool = False):
        self.exact = bool(exact)  # a deterministic point: its one trajectory is the point's value
        self.num = np.asarray(num, dtype=float)
        self.den = np.ones_like(self.num) if den is None else np.asarray(den, dtype=float)
        ok = np.isfinite(self.num) & np.isfinite(self.den)
        self.num, self.den = self.num[ok], self.den[ok]

    @property
    def n(self) -> int:
        return int(self.num.size)

    def value(self) -> float:
        s = self.den.sum()
        return float(self.num.sum() / s) if s > 0 else math.nan

    def resample(self, n_res: int, rng: np.random.Generator) -> np.ndarray:
        if self.n == 0:
            return np.full(n_res, np.nan)
        idx = rng.integers(0, self.n, size=(n_res, self.n))
        with np.errstate(invalid="ignore", divide="ignore"):
            return self.num[idx].sum(axis=1) / self.den[idx].sum(axis=1)


def boot(t: Tables, groups: Sequence[Group], combine: Callable, key, exact: bool = False
         ) -> tuple[float, float, float]:
    """(estimate, lo, hi) of ``combine(*group statistics)`` with the percentile interval of the
    trajectory bootstrap; no interval (NaN) where a group has fewer than two trajectories, unless
    ``exact`` (a group that is ``exact`` itself resamples to its value)."""
    est = float(combine(*[np.array([g.value()]) for g in groups])[0])
    if exact or all(g.exact for g in groups) or any(g.n < 2 and not g.exact for g in groups):
        return est, math.nan, math.nan
    rng = t.rng(*key) if isinstance(key, (list, tuple)) else t.rng(key)
    sims = np.asarray(combine(*[g.resample(t.n_resamples, rng) for g in groups]), dtype=float)
    sims = sims[np.isfinite(sims)]
    if sims.size < 0.9 * t.n_resamples:
        return est, math.nan, math.nan
    a = (1 - t.level) / 2
    lo, hi = np.quantile(sims, [a, 1 - a])
    return est, float(lo), float(hi)


def trajectory_groups(rows: pd.DataFrame, num: str, den: str | None = None, by: str = "point"
                      ) -> dict[str, Group]:
    """One group per ``by`` value (a point) from per-trajectory rows (stats): ``num`` (times ``den``
    for a pooled mean, with ``den`` the weight) over ``den``."""
    out = {}
    for key, g in rows.groupby(by, sort=False):
        if den is None:
            out[key] = Group(g[num].to_numpy())
        else:
            w = g[den].to_numpy(dtype=float)
            v = g[num].to_numpy(dtype=float)
            out[key] = Group(np.where(w > 0, v * w, 0.0), w)
    return out
