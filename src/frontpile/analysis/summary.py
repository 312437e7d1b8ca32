"""A scene's batch tables -> its summary (one row per point) and its fronts table (one row per profile).

summary: the swept values (``swept_<name>``) and every model parameter; trajectories run; ``F_S``
(pooled mean of Phase-4 peaks) and ``F_s_mean`` (mean largest Phase-4 peak) with trajectory-
bootstrap intervals (:func:`~frontpile.analysis.peaks.shear_off`); the means of ``F_max``,
``F_mean`` (Phase 4), ``A_mean`` and ``u_phase4`` with intervals of the same method
(:func:`~frontpile.analysis.bootstrap.mean_ci`); the mean number of adhesive fronts over the stored
profiles.  Every row draws its resamples from generators seeded by its own scene, point and
statistic (:func:`~frontpile.analysis.bootstrap.point_seed`), so adding a point changes no other row.

fronts: per stored profile (trajectory and snapshot) the number and size of its fronts
(:func:`~frontpile.analysis.fronts.find_fronts`; the longest front's extent traced to 0.05 f_b and
to 0.01 f_b) and the e-folding length of the largest front's tail
(:func:`~frontpile.analysis.fronts.front_decay_length`).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from ..params import PARAMETERS
from .bootstrap import mean_ci, point_seed
from .fronts import find_fronts, front_decay_length
from .peaks import shear_off

__all__ = ["FRONTS_TABLE_COLUMNS", "SHEAR_OFF_COLUMNS", "MEAN_CI_COLUMNS", "fronts_table", "summary_table"]

#: Columns of :func:`fronts_table`.
FRONTS_TABLE_COLUMNS = (
    "point", "traj", "snapshot", "label", "u_nm", "u_over_L", "F_pN", "n_attached", "n_fronts",
    "front_length_mean_nm", "front_length_max_nm", "front_length_max_1pc_nm", "front_decay_nm",
    "front_force_sum_pN", "total_force_pN",
)
#: Summary columns from :func:`~frontpile.analysis.peaks.shear_off` (NaN without Phase-4 peaks).
SHEAR_OFF_COLUMNS = ("F_S", "F_S_lo", "F_S_hi", "F_s_mean", "F_s_lo", "F_s_hi")
#: (stats column, summary name): means with intervals, as ``<name>``, ``<name>_lo``, ``<name>_hi``.
MEAN_CI_COLUMNS = (("F_max", "F_max"), ("F_mean", "F_mean"), ("A_mean_nm", "A_mean"), ("u_phase4", "u_phase4"))


def _front_row(g: pd.DataFrame) -> dict:
    g = g.sort_values("x_nm")
    f_b = float(g["f_b"].iloc[0])
    xg, fg, ag = g["x_nm"].to_numpy(), g["f_pN"].to_numpy(), g["attached"].to_numpy()
    fr = find_fronts(xg, fg, ag, f_b)
    fr1 = find_fronts(xg, fg, ag, f_b, extent_fraction=0.01)
    return {
        "label": str(g["label"].iloc[0]), "u_nm": float(g["u_nm"].iloc[0]),
        "u_over_L": float(g["u_over_L"].iloc[0]), "F_pN": float(g["F_pN"].iloc[0]),
        "n_attached": int(g["attached"].sum()), "n_fronts": int(len(fr)),
        "front_length_mean_nm": float(fr["length"].mean()) if len(fr) else np.nan,
        "front_length_max_nm": float(fr["length"].max()) if len(fr) else np.nan,
        "front_length_max_1pc_nm": float(fr1["length"].max()) if len(fr1) else np.nan,
        "front_decay_nm": front_decay_length(xg, fg, ag, f_b, lo=0.01, fronts=fr1),
        "front_force_sum_pN": float(fr["force_sum"].sum()) if len(fr) else 0.0,
        "total_force_pN": float(np.where(g["attached"], g["f_pN"], 0.0).sum()),
    }


def fronts_table(profiles: pd.DataFrame) -> pd.DataFrame:
    """One row per stored profile of a profiles table (columns :data:`FRONTS_TABLE_COLUMNS`)."""
    rows = []
    if len(profiles):
        for (point, traj, snap), g in profiles.groupby(["point", "traj", "snapshot"], sort=True):
            rows.append({"point": point, "traj": int(traj), "snapshot": int(snap), **_front_row(g)})
    return pd.DataFrame(rows, columns=list(FRONTS_TABLE_COLUMNS))


def _point_row(scene: str, point: str, swept: Mapping, s: pd.DataFrame, p: pd.DataFrame, f: pd.DataFrame,
               analysis: Mapping) -> dict:
    first = s.iloc[0]
    level, n_res, seed = analysis["confidence_level"], analysis["n_resamples"], analysis["bootstrap_seed"]
    row = {"point": point, **{f"swept_{k}": v for k, v in swept.items()}}
    row.update({name: first[name] for name in PARAMETERS})
    row["F0T_pN"] = float(first["F0T_pN"])
    row["n_run"] = int(len(s))
    if len(p) and p["phase4"].any():
        so = shear_off(p, traj="traj", confidence_level=level, n_resamples=n_res,
                       rng=point_seed(seed, scene, point, "shear_off"))
        row.update({k: so[k] for k in SHEAR_OFF_COLUMNS})
        row["n_traj_phase4"] = int(so["n_traj"])
        row["n_peaks_phase4"] = int(so["n_peaks"])
    else:
        row.update({k: np.nan for k in SHEAR_OFF_COLUMNS})
        row["n_traj_phase4"] = 0
        row["n_peaks_phase4"] = 0
    for col, name in MEAN_CI_COLUMNS:
        m, lo, hi = mean_ci(s[col], level, n_res, rng=point_seed(seed, scene, point, name))
        row[name], row[f"{name}_lo"], row[f"{name}_hi"] = m, lo, hi
    row["F_max_max"] = float(s["F_max"].max())
    row["wall_s"] = float(s["wall_s"].sum())
    row["n_events"] = int(s["n_events"].sum())
    f = f[f["label"] == "profile"]
    row["fronts_mean"] = float(f["n_fronts"].mean()) if len(f) else np.nan
    row["front_length_mean_nm"] = float(f["front_length_mean_nm"].mean()) if len(f) else np.nan
    return row


def summary_table(scene: str, points: Mapping[str, Mapping], stats: pd.DataFrame, peaks: pd.DataFrame,
                  fronts: pd.DataFrame, analysis: Mapping) -> pd.DataFrame:
    """One row per point of a scene.

    Parameters
    ----------
    scene : str
        Scene name (part of every row's bootstrap seed).
    points : mapping
        Point id -> its swept values (``{name: canonical string}``), in the config's order.
    stats, peaks, fronts : pandas.DataFrame
        The scene's stats and peaks batch tables and its :func:`fronts_table`, each with a
        ``point`` column.
    analysis : mapping
        Config ``analysis``: ``confidence_level``, ``n_resamples``, ``bootstrap_seed``.

    Returns
    -------
    pandas.DataFrame
    """
    rows = []
    for point, swept in points.items():
        s = stats[stats["point"] == point]
        if s.empty:
            raise RuntimeError(f"scene {scene}: no trajectories of point {point}")
        p = peaks[peaks["point"] == point] if len(peaks) else peaks
        f = fronts[fronts["point"] == point]
        rows.append(_point_row(scene, point, swept, s, p, f, analysis))
    return pd.DataFrame(rows)
