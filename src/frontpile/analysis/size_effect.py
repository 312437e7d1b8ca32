"""Linear size effect: the shear-off force against the interface length.

Linear size effect, :func:`fit_shear_off_vs_L`
    ``scipy.stats.linregress`` of ``F_S / F0T`` against ``L / d``; ``front_size_d = 1 / slope`` is
    the paper's reading of the slope as the size of one front in units of ``d`` (each front carrying
    ``F0T``, fronts contiguous).  Non-finite points are dropped.
"""

from __future__ import annotations

import numpy as np

__all__ = ["SPLIT", "SLOPE_STATISTICS", "SLOPE_COLUMNS", "fit_shear_off_vs_L", "series_groups", "slope_table"]


def fit_shear_off_vs_L(L, F_S, F0T, d) -> dict:
    """Linear fit of ``F_S / F0T`` against ``L / d`` (``scipy.stats.linregress``).

    Parameters
    ----------
    L : array_like of float
        Interface lengths (nm).
    F_S : array_like of float
        Shear-off forces (pN).
    F0T : float or array_like
        Kendall force(s) used for normalisation (pN).
    d : float or array_like
        Spring spacing(s) (nm).

    Returns
    -------
    dict
        ``slope``, ``intercept``, ``stderr`` (of the slope), ``intercept_stderr``, ``r``,
        ``pvalue``, ``n`` (points used) and ``front_size_d = 1 / slope``.

    Examples
    --------
    >>> fit = fit_shear_off_vs_L([300, 600, 900], [130 * (0.0073 * 30 + 1), 130 * (0.0073 * 60 + 1),
    ...                          130 * (0.0073 * 90 + 1)], 130.0, 10.0)
    >>> round(fit["slope"], 6), round(fit["front_size_d"], 1)
    (0.0073, 137.0)
    """
    L, F_S, F0T, d = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (L, F_S, F0T, d)))
    xs = (L / d).reshape(-1)
    ys = (F_S / F0T).reshape(-1)
    ok = np.isfinite(xs) & np.isfinite(ys)
    xs, ys = xs[ok], ys[ok]
    if np.unique(xs).size < 2:
        raise ValueError("need at least two distinct finite L values to fit")
    from scipy import stats  # here, not at import (start-up of every simulate job)

    res = stats.linregress(xs, ys)
    return {
        "slope": float(res.slope),
        "intercept": float(res.intercept),
        "stderr": float(res.stderr),
        "intercept_stderr": float(res.intercept_stderr),
        "r": float(res.rvalue),
        "pvalue": float(res.pvalue),
        "n": int(xs.size),
        "front_size_d": float(1.0 / res.slope) if res.slope != 0 else float("inf"),
    }


# --------------------------------------------------------------------------------------------------
# Slope tables: the fit per series of summary rows (the sensitivity figure's numbers)
# --------------------------------------------------------------------------------------------------
#: Model parameters that split a series when they vary inside it (L is the abscissa).
SPLIT = ("dU", "coupling", "element", "refine", "grading", "plane", "grip", "breaking", "k_on0", "V", "E", "k")
#: statistic -> (summary column, lower bound, upper bound).
SLOPE_STATISTICS = {"F_S": ("F_S", "F_S_lo", "F_S_hi"), "F_s": ("F_s_mean", "F_s_lo", "F_s_hi")}
#: Columns of :func:`slope_table`.
SLOPE_COLUMNS = ("H_nm", "H_d", "series", "statistic", "slope", "stderr", "intercept", "r", "n_L", "L_d",
                 "trajectories", "paper_slope", "ours_over_paper")


def _fmt(k, v) -> str:
    return f", {k} = {v:g}" if isinstance(v, float) else f", {k} = {v}"


def series_groups(summary, series: dict, split=SPLIT) -> list:
    """Summary rows grouped into series: ``[(H, name, rows sorted by L), ...]``.

    Parameters
    ----------
    summary : pandas.DataFrame
        Summary rows of several scenes (a ``scene`` column).
    series : dict
        label -> list of scenes pooled into that series.
    split : sequence of str
        Parameters that split a series further where they vary inside it (named in the label).
    """
    parts = []
    for label, scenes in series.items():
        s = summary[summary["scene"].isin(scenes)]
        for H, sh in s.groupby("H"):
            keys = [c for c in split if c in sh and sh[c].nunique() > 1]
            for vals, g in (sh.groupby(keys) if keys else [((), sh)]):
                vals = vals if isinstance(vals, tuple) else (vals,)
                parts.append((H, label + "".join(_fmt(k, v) for k, v in zip(keys, vals)), g.sort_values("L")))
    return parts


def slope_table(groups: list, paper_slope: dict | None = None):
    """The fit of :func:`fit_shear_off_vs_L` per group and statistic (:data:`SLOPE_STATISTICS`).

    Parameters
    ----------
    groups : list
        :func:`series_groups` output.
    paper_slope : dict, optional
        H (nm) -> the paper's slope (``ours_over_paper`` is NaN where none is given).

    Returns
    -------
    pandas.DataFrame
        One row per group and statistic with at least two distinct finite L, columns
        :data:`SLOPE_COLUMNS`, ordered by H, then statistic, then series.
    """
    import pandas as pd

    paper_slope = paper_slope or {}
    rows = []
    for H, name, g in groups:
        for stat, (col, _, _) in SLOPE_STATISTICS.items():
            g1 = g[np.isfinite(g[col])]
            x = g1["L"] / g1["d"]
            if x.nunique() < 2:
                continue
            fit = fit_shear_off_vs_L(g1["L"], g1[col], g1["F0T_pN"], g1["d"])
            p = float(paper_slope.get(float(H), np.nan))
            rows.append({"H_nm": H, "H_d": H / float(g1["d"].iloc[0]), "series": name, "statistic": stat,
                         "slope": fit["slope"], "stderr": fit["stderr"], "intercept": fit["intercept"],
                         "r": fit["r"], "n_L": fit["n"], "L_d": " ".join(f"{v:g}" for v in x),
                         "trajectories": " ".join(str(int(n)) for n in g1["n_run"]),
                         "paper_slope": p, "ours_over_paper": fit["slope"] / p})
    order = list(SLOPE_STATISTICS)
    rows.sort(key=lambda r: (r["H_nm"], order.index(r["statistic"])))  # stable: series order kept
    return pd.DataFrame(rows, columns=list(SLOPE_COLUMNS))
