"""Shared plotting helpers of the figure scripts (seaborn styling, loading, saving)."""

from __future__ import annotations

import string
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # workflow/scripts
from common import read_scene_table, read_tables, setup_logging, write_text  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import seaborn as sns  # noqa: E402

from frontpile.io import atomic_path  # noqa: E402

__all__ = ["Figure", "kon_dv", "fmt_num"]


def kon_dv(df: pd.DataFrame) -> pd.Series:
    """The paper's dimensionless re-attachment rate k_on0 d / V."""
    return df["k_on0"] * df["d"] / df["V"]


def fmt_num(x: float) -> str:
    return f"{x:g}"


class Figure:
    """One figure job: style from params.plot, data of the listed scenes, atomic PNG + PDF."""

    def __init__(self, snakemake):
        self.sm = snakemake
        self.log = setup_logging(snakemake)
        self.spec = snakemake.params.figure
        self.plot = snakemake.params.plot
        self.scenes = list(self.spec["scenes"])
        sns.set_theme(context=self.plot["context"], style=self.plot["style"], palette=self.plot["palette"],
                      font_scale=self.plot["font_scale"])
        self._cache: dict = {}

    # ------------------------------------------------------------------ data
    def summary(self, scene: str | None = None) -> pd.DataFrame:
        df = self._get("summary", lambda: read_scene_table(self.sm.input.summary))
        return df if scene is None else df[df["scene"] == scene].reset_index(drop=True)

    def fronts(self, scene: str | None = None) -> pd.DataFrame:
        df = self._get("fronts", lambda: read_scene_table(self.sm.input.fronts))
        return df if scene is None else df[df["scene"] == scene].reset_index(drop=True)

    def batches(self, table: str, scene: str) -> pd.DataFrame:
        files = [f for f in self.sm.input[table] if f"/scene={scene}/" in f]
        return self._get((table, scene), lambda: read_tables(files))

    def _get(self, key, fn):
        if key not in self._cache:
            self._cache[key] = fn()
        return self._cache[key]

    # ------------------------------------------------------------------ layout
    def panels(self, nrows: int, ncols: int, **kw):
        w, h = self.plot["panel_width"], self.plot["panel_height"]
        fig, axes = plt.subplots(nrows, ncols, figsize=(w * ncols, h * nrows), squeeze=False,
                                 constrained_layout=True, **kw)
        self.fig = fig
        return fig, axes

    @staticmethod
    def label(axes, letters=None):
        axes = list(np.ravel(axes))
        letters = letters or string.ascii_lowercase
        for ax, letter in zip(axes, letters):
            ax.set_title(letter, loc="left", fontweight="bold")

    def colors(self, n: int):
        return sns.color_palette(self.plot["palette"], max(n, 1))

    @staticmethod
    def empty(ax, text="no data in this scene set"):
        ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes, fontsize="small")
        ax.set_xticks([])
        ax.set_yticks([])

    # ------------------------------------------------------------------ output
    def save_table(self, df: pd.DataFrame):
        """The numbers drawn, as <figure>.csv (figures with `table: true` in the registry)."""
        write_text(df.to_csv(index=False), self.sm.output["csv"])

    def save(self, fig=None):
        fig = fig or self.fig
        fig.suptitle(self.spec["title"], fontsize="medium")
        for key in ("png", "pdf"):
            with atomic_path(self.sm.output[key], suffix=f".{key}") as tmp:
                fig.savefig(tmp, dpi=self.plot["dpi"], format=key)
        plt.close(fig)
        self.log.info("wrote %s", ", ".join(self.sm.output))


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


def shear_off_panel(ax, s: pd.DataFrame, annotate_n: bool = False):
    """F_S / F_0T against L / d with bootstrap error bars and, with two or more L, the linear fit of
    frontpile.analysis.fit_shear_off_vs_L (slope in the legend). ``s``: summary rows with finite F_S."""
    from frontpile import analysis

    x = s["L"] / s["d"]
    y = s["F_S"] / s["F0T_pN"]
    err = np.vstack([(s["F_S"] - s["F_S_lo"]) / s["F0T_pN"], (s["F_S_hi"] - s["F_S"]) / s["F0T_pN"]])
    ax.errorbar(x, y, yerr=np.nan_to_num(err), marker="o", ms=4, capsize=2, lw=0, elinewidth=1, color="C0",
                label=r"$F_S$")
    if annotate_n:
        for xi, yi, ni in zip(x, y, s["n_run"]):
            ax.annotate(f"n={ni}", (xi, yi), textcoords="offset points", xytext=(3, -9), fontsize="xx-small")
    if x.nunique() >= 2:
        fit = analysis.fit_shear_off_vs_L(s["L"], s["F_S"], s["F0T_pN"], s["d"])
        xx = np.linspace(0, x.max() * 1.05, 50)
        ax.plot(xx, fit["intercept"] + fit["slope"] * xx, color="C1", lw=1,
                label=f"slope {fit['slope']:.4f} ± {fit['stderr']:.4f}")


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
