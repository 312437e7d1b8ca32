"""Linear size effect: the shear-off force against the interface length.

Linear size effect, :func:`fit_shear_off_vs_L`
    ``scipy.stats.linregress`` of ``F_S / F0T`` against ``L / d``; ``front_size_d = 1 / slope`` is
    the paper's reading of the slope as the size of one front in units of ``d`` (each front carrying
    ``F0T``, fronts contiguous).  Non-finite points are dropped.
"""

from __future__ import annotations

import numpy as np

__all__ = ["SPLIT", "SLOPE_STATISTICS", "SLOPE_COLUMNS", "WINDOW_COLUMNS", "fit_shear_off_vs_L", "in_window",
           "fit_window", "window_slopes", "series_groups", "slope_table"]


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
# Fit windows
# --------------------------------------------------------------------------------------------------
#: Columns of :func:`window_slopes`.
WINDOW_COLUMNS = ("first_d", "last_d", "n_sizes", "n", "slope", "stderr", "intercept", "r")


def in_window(x, window_d) -> np.ndarray:
    """Mask of sizes ``x`` (L / d) inside ``window_d = (first, last)``, inclusive; ``None`` is open.

    Inclusive within ``1e-9 max(1, |x|)``, so that a size computed as ``L / d`` lands in the window
    its round value names."""
    x = np.asarray(x, dtype=float)
    lo, hi = (window_d or (None, None))
    lo = -np.inf if lo is None else float(lo)
    hi = np.inf if hi is None else float(hi)
    tol = 1e-9 * np.maximum(1.0, np.abs(x))
    return (x >= lo - tol) & (x <= hi + tol)


def fit_window(L, F_S, F0T, d, window_d=(None, None)) -> dict:
    """:func:`fit_shear_off_vs_L` over the sizes inside ``window_d`` (see :func:`in_window`).

    Returns the fit's dict plus ``first_d`` and ``last_d``, the smallest and largest size used, and
    ``sizes`` (the distinct sizes used, ascending).  Raises ``ValueError`` for fewer than two sizes.

    >>> fit = fit_window([500, 1000, 3000, 10000], [1.5, 2.0, 4.0, 99.0], 1.0, 10.0, (None, 300))
    >>> round(fit["slope"], 6), fit["first_d"], fit["last_d"], fit["n"]
    (0.01, 50.0, 300.0, 3)
    """
    L, F_S, F0T, d = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (L, F_S, F0T, d)))
    x = (L / d).reshape(-1)
    ok = in_window(x, window_d) & np.isfinite(x) & np.isfinite(F_S.reshape(-1))
    fit = fit_shear_off_vs_L(L.reshape(-1)[ok], F_S.reshape(-1)[ok], F0T.reshape(-1)[ok], d.reshape(-1)[ok])
    sizes = np.unique(x[ok])
    return {**fit, "first_d": float(sizes[0]), "last_d": float(sizes[-1]), "sizes": [float(v) for v in sizes]}


def window_slopes(L, F_S, F0T, d, min_sizes: int = 3):
    """The fitted slope over every window of consecutive sizes with at least ``min_sizes`` sizes.

    Parameters
    ----------
    L, F_S, F0T, d : array_like
        As :func:`fit_shear_off_vs_L` (several rows may share a size; non-finite rows are dropped).
    min_sizes : int
        Smallest number of distinct sizes in a window (2 adds the local slopes between neighbours).

    Returns
    -------
    pandas.DataFrame
        One row per window, columns :data:`WINDOW_COLUMNS` (``n_sizes`` distinct sizes, ``n`` rows
        fitted; ``stderr`` is NaN for a two-size window), ordered by ``first_d`` then ``last_d``.

    Examples
    --------
    >>> w = window_slopes([500, 1000, 1500], [2.0, 3.0, 4.0], 1.0, 10.0, min_sizes=2)
    >>> w[["first_d", "last_d", "n_sizes"]].to_numpy().tolist()
    [[50.0, 100.0, 2.0], [50.0, 150.0, 3.0], [100.0, 150.0, 2.0]]
    >>> [round(v, 6) for v in w["slope"]]
    [0.02, 0.02, 0.02]
    """
    import pandas as pd

    L, F_S, F0T, d = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (L, F_S, F0T, d)))
    L, F_S, F0T, d = (a.reshape(-1) for a in (L, F_S, F0T, d))
    x = L / d
    ok = np.isfinite(x) & np.isfinite(F_S / F0T)
    sizes = np.unique(x[ok])
    rows = []
    for i in range(sizes.size):
        for j in range(i + max(int(min_sizes), 2) - 1, sizes.size):
            fit = fit_window(L[ok], F_S[ok], F0T[ok], d[ok], (sizes[i], sizes[j]))
            n_sizes = j - i + 1
            rows.append({"first_d": float(sizes[i]), "last_d": float(sizes[j]), "n_sizes": n_sizes, "n": fit["n"],
                         "slope": fit["slope"], "stderr": fit["stderr"] if fit["n"] > 2 else np.nan,
                         "intercept": fit["intercept"], "r": fit["r"]})
    return pd.DataFrame(rows, columns=list(WINDOW_COLUMNS))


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
