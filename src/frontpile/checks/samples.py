"""Per-trajectory samples of a quantity, the unit every claims rule resamples (:mod:`.tables`).

:func:`samples` returns one row per trajectory of the selected points: ``point``, ``traj``, ``num``,
``den`` (the trajectory's share of the group statistic sum(num) / sum(den)) and the point's
parameters.  Quantities:

* stats table (default): ``F_S`` (pooled Phase-4 mean: the trajectory's peak sum over its peak
  count), ``F_s_mean`` (largest Phase-4 peak), ``F_max``, ``F_mean``, ``A_mean`` (attached length,
  nm), ``A_share`` (attached length over L), ``u_phase4``, ``F_mean_per_A_mean`` (ratio of the
  means), ``stick_slip`` (1 if the trajectory's Phase 4 holds a peak, else 0), ``F0T_pN``;
* peaks table: ``F_peak_pre4`` (largest peak before Phase 4), ``drop`` (mean Phase-4 slip),
  ``fp_over_pre4`` (largest Phase-4 peak over the largest before), ``pre4_over_F_S`` (largest
  peak before Phase 4 over the trajectory's mean Phase-4 peak);
* fronts table (``u_over_L`` picks the snapshots): ``n_fronts`` / ``count`` (fronts per profile),
  ``density`` (fronts per 100 d of interface), ``force`` (force a front carries over F_0T),
  ``force_density`` (the fronts' summed force per 100 d over F_0T), ``coverage`` (the fronts'
  summed extent over L), ``single`` (1 if the profile holds exactly one front).

``per_F0T`` divides forces by the point's F_0T.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from .claims import NotRun
from .tables import Tables

__all__ = ["samples", "PARAM_COLUMNS"]

PARAM_COLUMNS = ("L", "H", "d", "E", "k", "f_b", "k_on0", "k_off0", "V", "breaking", "defect_fraction",
                 "defect_seed", "refine", "coupling")
STATS = {"F_S": ("F_S_traj", "n_peaks_phase4"), "F_s_mean": ("F_s", None), "F_max": ("F_max", None),
         "F_mean": ("F_mean", None), "A_mean": ("A_mean_nm", None), "u_phase4": ("u_phase4", None),
         "F0T_pN": ("F0T_pN", None)}
FRONTS = ("n_fronts", "count", "density", "force", "force_density", "coverage", "single")
PEAKS = ("F_peak_pre4", "drop", "fp_over_pre4", "pre4_over_F_S")


def _params(rows: pd.DataFrame) -> pd.DataFrame:
    cols = ["point", *[c for c in (*PARAM_COLUMNS, "F0T_pN") if c in rows.columns]]
    return rows[cols].drop_duplicates("point")


def _stats(t: Tables, scene, where, quantity) -> pd.DataFrame:
    s = t.rows("stats", scene, where)
    out = s[["point", "traj"]].copy()
    if quantity in STATS:
        col, w = STATS[quantity]
        v = s[col].to_numpy(dtype=float)
        if w is None:
            out["num"], out["den"] = v, 1.0
        else:
            n = s[w].to_numpy(dtype=float)
            out["num"], out["den"] = np.where(n > 0, v * n, 0.0), n
    elif quantity == "A_share":
        out["num"], out["den"] = s["A_mean_nm"].to_numpy(float) / s["L"].to_numpy(float), 1.0
    elif quantity == "F_mean_per_A_mean":
        out["num"], out["den"] = s["F_mean"].to_numpy(float), s["A_mean_nm"].to_numpy(float)
    elif quantity == "stick_slip":
        out["num"], out["den"] = (s["n_peaks_phase4"] > 0).astype(float).to_numpy(), 1.0
    else:
        raise KeyError(f"unknown stats quantity {quantity!r}")
    return out.merge(_params(s), on="point")


def _peaks(t: Tables, scene, where, quantity) -> pd.DataFrame:
    s = t.rows("stats", scene, where)
    p = t.rows("peaks", scene, where)
    pre = p[~p["phase4"].astype(bool)].groupby(["point", "traj"])["F_peak"].max().rename("pre4")
    ph4 = p[p["phase4"].astype(bool)].groupby(["point", "traj"])
    df = s.set_index(["point", "traj"]).join(pre).join(ph4["drop"].mean().rename("drop_mean")).reset_index()
    if quantity == "F_peak_pre4":
        num = df["pre4"]
    elif quantity == "drop":
        num = df["drop_mean"]
    elif quantity == "fp_over_pre4":
        num = df["F_s"] / df["pre4"]
    elif quantity == "pre4_over_F_S":
        num = df["pre4"] / df["F_S_traj"]
    else:
        raise KeyError(f"unknown peaks quantity {quantity!r}")
    out = df[["point", "traj"]].copy()
    out["num"], out["den"] = num.to_numpy(dtype=float), 1.0
    return out.merge(_params(s), on="point")


def _fronts(t: Tables, scene, where, quantity, u_over_L) -> pd.DataFrame:
    f = t.rows("fronts", scene, where)
    f = f[f["label"].astype(str) == "profile"] if "label" in f.columns else f
    if u_over_L is not None:
        lo, hi = u_over_L
        f = f[(f["u_over_L"] >= lo - 1e-9) & (f["u_over_L"] <= hi + 1e-9)]
    if f.empty:
        raise NotRun(f"no stored profiles of scene {scene} at u/L in {u_over_L}")
    n = f["n_fronts"].to_numpy(dtype=float)
    L, d, F0T = (f[c].to_numpy(dtype=float) for c in ("L", "d", "F0T_pN"))
    fsum = f["front_force_sum_pN"].to_numpy(dtype=float)
    if quantity in ("n_fronts", "count"):
        num, den = n, np.ones_like(n)
    elif quantity == "density":
        num, den = n / (L / (100 * d)), np.ones_like(n)
    elif quantity == "force":
        num, den = fsum / F0T, n  # summed over the fronts of the trajectory's profiles, per front
    elif quantity == "force_density":
        num, den = fsum / F0T / (L / (100 * d)), np.ones_like(n)
    elif quantity == "coverage":
        num, den = np.nan_to_num(f["front_length_mean_nm"].to_numpy(float)) * n / L, np.ones_like(n)
    elif quantity == "single":
        keep = f["n_attached"].to_numpy() > 0
        num, den = (n == 1).astype(float) * keep, keep.astype(float)
    else:
        raise KeyError(f"unknown fronts quantity {quantity!r}")
    out = pd.DataFrame({"point": f["point"].to_numpy(), "traj": f["traj"].to_numpy(), "num": num, "den": den})
    out = out.groupby(["point", "traj"], sort=False, as_index=False)[["num", "den"]].sum()
    return out.merge(_params(f), on="point")


def samples(t: Tables, scene: str, where: Mapping | None, quantity: str, table: str | None = None,
            u_over_L=None, per_F0T: bool = False) -> pd.DataFrame:
    """One row per trajectory (module docstring); ``NotRun`` where the run lacks the data."""
    table = table or ("fronts" if quantity in FRONTS else "peaks" if quantity in PEAKS else "stats")
    if table == "summary":
        table = "stats"  # the summary's means are the stats table's per-trajectory values
    if table == "stats":
        out = _stats(t, scene, where, quantity)
    elif table == "peaks":
        out = _peaks(t, scene, where, quantity)
    elif table == "fronts":
        out = _fronts(t, scene, where, quantity, u_over_L)
    else:
        raise KeyError(f"unknown table {table!r} for quantity {quantity!r}")
    if per_F0T:
        out["num"] = out["num"] / out["F0T_pN"]
    return out
