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

__all__ = ["FRONTS_TABLE_COLUMNS", "SHEAR_OFF_COLUMNS", "MEAN_CI_COLUMNS", "CENSUS_COLUMNS", "fronts_table",
           "summary_table", "front_census"]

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


#: Columns of :func:`front_census`.
CENSUS_COLUMNS = ("scene", "point", "breaking", "H_d", "L_d", "trajectories", "profiles", "F_over_F0T",
                  "fronts_per_profile", "fronts_per_1000d", "force_per_front_over_F0T", "share_in_fronts",
                  "front_length_d")


def front_census(fronts: pd.DataFrame, summary: pd.DataFrame, label: str = "profile") -> pd.DataFrame:
    """Fronts per length and force per front, one row per point with stored profiles.

    ``fronts`` is a :func:`fronts_table` with a ``scene`` column (rows of snapshot ``label`` only are
    used), ``summary`` the matching :func:`summary_table` rows (``scene``, ``point``, the parameters,
    ``F0T_pN``, ``n_run``).  Per point, over its profiles: the mean grip force F / F_0T at the
    profiles, the mean number of fronts, that number per 1000 d of interface, the mean force a front
    carries (``front_force_sum / n_fronts`` over profiles with a front) over F_0T, the mean share of
    the interface force carried by fronts, and the mean front length in d.  Columns
    :data:`CENSUS_COLUMNS`, ordered as the summary rows.
    """
    rows = []
    fr = fronts[fronts["label"] == label]
    for _, r in summary.iterrows():
        g = fr[(fr["scene"] == r["scene"]) & (fr["point"] == r["point"])]
        if g.empty:
            continue
        d, f0 = float(r["d"]), float(r["F0T_pN"])
        has = g[g["n_fronts"] > 0]
        per_front = float((has["front_force_sum_pN"] / has["n_fronts"]).mean()) if len(has) else np.nan
        total = g["total_force_pN"].to_numpy(float)
        share = np.where(total > 0, g["front_force_sum_pN"].to_numpy(float) / np.where(total > 0, total, 1.0), np.nan)
        rows.append({"scene": r["scene"], "point": r["point"], "breaking": r["breaking"], "H_d": float(r["H"]) / d,
                     "L_d": float(r["L"]) / d, "trajectories": int(r["n_run"]), "profiles": int(len(g)),
                     "F_over_F0T": float(g["F_pN"].mean()) / f0, "fronts_per_profile": float(g["n_fronts"].mean()),
                     "fronts_per_1000d": float(g["n_fronts"].mean()) / (float(r["L"]) / d) * 1000.0,
                     "force_per_front_over_F0T": per_front / f0,
                     "share_in_fronts": float(np.nanmean(share)) if np.isfinite(share).any() else np.nan,
                     "front_length_d": float(g["front_length_mean_nm"].mean()) / d})
    return pd.DataFrame(rows, columns=list(CENSUS_COLUMNS))
