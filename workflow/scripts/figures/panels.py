"""Panels the figure scripts share: curves, profiles, F_S against L, log axes, parameter selection."""

from __future__ import annotations

import matplotlib
import numpy as np
import pandas as pd

from frontpile import analysis

__all__ = ["curve_panel", "select", "profile_panel", "shear_off_panel", "log_axis"]


def curve_panel(ax, traj: pd.DataFrame, summary: pd.DataFrame, y: str, colors, normalise: str = "F0T"):
    """Representative curves (trajectory 0 of every point), one colour per k_on0 d/V."""
    pts = summary.sort_values("k_on0")
    for color, (_, row) in zip(colors, pts.iterrows()):
        c = traj[(traj["point"] == row["point"]) & (traj["traj"] == traj[traj["point"] == row["point"]]["traj"].min())]
        if c.empty:
            continue
        x = c["u_nm"] / row["L"]
        if y == "F":
            yy = c["F_pN"] / row["F0T_pN"]
        else:
            yy = c["A_nm"] / row["L"]
        ax.plot(x, yy, color=color, lw=0.8, label=f"{row['k_on0'] * row['d'] / row['V']:g}")
    ax.set_xlabel("u / L")


def select(df: pd.DataFrame, spec: dict) -> pd.DataFrame:
    """Rows whose parameters take the figure's `select` values (numbers compared with tolerance)."""
    for key, values in (spec.get("select") or {}).items():
        col = df[key]
        if pd.api.types.is_numeric_dtype(col):
            mask = np.zeros(len(df), bool)
            for v in values:
                mask |= np.isclose(col.to_numpy(float), float(v), rtol=1e-9, atol=0)
        else:
            mask = col.astype(str).isin([str(v) for v in values]).to_numpy()
        df = df[mask]
    return df


def profile_panel(ax, prof: pd.DataFrame, row, snapshot_u=None, ref: pd.DataFrame | None = None, n_fronts=None):
    """Force per spring f / f_b against x / L for one stored snapshot of trajectory 0."""
    p = prof[prof["point"] == row["point"]]
    if p.empty:
        return None
    p = p[p["traj"] == p["traj"].min()]
    p = p[p["label"] == "profile"] if (p["label"] == "profile").any() else p
    us = np.sort(p["u_nm"].unique())
    u = us[-1] if snapshot_u is None else us[np.argmin(np.abs(us - snapshot_u))]
    s = p[p["u_nm"] == u].sort_values("x_nm")
    f = np.where(s["attached"], s["f_pN"], 0.0) / row["f_b"]
    ax.plot(s["x_nm"] / row["L"], f, lw=0.8, color="C0")
    ax.fill_between(s["x_nm"] / row["L"], 0, f, color="C0", alpha=0.25, lw=0)
    if ref is not None and len(ref):
        ax.plot(ref["x_nm"] / ref["L"], np.where(ref["attached"], ref["f_pN"], 0.0) / ref["f_b"], ls="--",
                color="0.2", lw=0.8, label=r"$k_{on}^0 = 0$")
    ax.set_ylim(0, 1.08)
    ax.set_xlim(0, 1)
    ax.set_xlabel("x / L")
    ax.set_ylabel(r"$f / f_b$")
    text = f"u/L = {u / row['L']:.3g}"
    if n_fronts is not None:
        text += f", {n_fronts} front" + ("s" if n_fronts != 1 else "")
    ax.text(0.02, 0.97, text, transform=ax.transAxes, va="top", fontsize="x-small")
    return u


def shear_off_panel(ax, s: pd.DataFrame, annotate_n: bool = False, window_d=None):
    """F_S / F_0T against L / d with bootstrap error bars and, with two or more L in ``window_d``
    (every L when None), the linear fit of frontpile.analysis.fit_window over them, drawn over the
    window (slope in the legend). ``s``: summary rows with finite F_S."""
    x = s["L"] / s["d"]
    y = s["F_S"] / s["F0T_pN"]
    err = np.vstack([(s["F_S"] - s["F_S_lo"]) / s["F0T_pN"], (s["F_S_hi"] - s["F_S"]) / s["F0T_pN"]])
    ax.errorbar(x, y, yerr=np.nan_to_num(err), marker="o", ms=4, capsize=2, lw=0, elinewidth=1, color="C0",
                label=r"$F_S$")
    if annotate_n:
        for xi, yi, ni in zip(x, y, s["n_run"]):
            ax.annotate(f"n={ni}", (xi, yi), textcoords="offset points", xytext=(3, -9), fontsize="xx-small")
    inside = analysis.in_window(x, window_d)
    if x[inside].nunique() >= 2:
        fit = analysis.fit_window(s["L"], s["F_S"], s["F0T_pN"], s["d"], window_d)
        xx = np.linspace(0 if window_d is None else fit["first_d"], fit["last_d"] * (1.05 if window_d is None else 1), 50)
        where = "" if window_d is None else f", L/d = {fit['first_d']:g}-{fit['last_d']:g}"
        ax.plot(xx, fit["intercept"] + fit["slope"] * xx, color="C1", lw=1,
                label=f"slope {fit['slope']:.4f} ± {fit['stderr']:.4f}{where}")


def log_axis(ax, values, axis="x"):
    """Log scale with plain tick labels at the grid values."""
    from matplotlib.ticker import FixedLocator, NullFormatter, NullLocator

    values = sorted({float(v) for v in values if v > 0})
    getattr(ax, f"set_{axis}scale")("log")
    a = getattr(ax, f"{axis}axis")
    if len(values) > 8:
        values = values[:: int(np.ceil(len(values) / 6))]
    a.set_major_locator(FixedLocator(values))
    a.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))
    a.set_minor_locator(NullLocator())
    a.set_minor_formatter(NullFormatter())
