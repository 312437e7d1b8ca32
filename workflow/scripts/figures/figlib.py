"""Shared plotting helpers of the figure scripts (seaborn styling, loading, saving)."""

from __future__ import annotations

import string

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import seaborn as sns  # noqa: E402

from frontpile.io import atomic_path, job_logging, read_scene_table, read_tables, table_metadata  # noqa: E402
from frontpile.io import write_text_atomic as write_text  # noqa: E402

__all__ = ["Figure", "kon_dv", "fmt_num", "curve_panel", "select", "profile_panel", "shear_off_panel", "log_axis"]


def kon_dv(df: pd.DataFrame) -> pd.Series:
    """The paper's dimensionless re-attachment rate k_on0 d / V."""
    return df["k_on0"] * df["d"] / df["V"]


def fmt_num(x: float) -> str:
    return f"{x:g}"


class Figure:
    """One figure job: style from params.plot, data of the listed scenes, atomic PNG + PDF."""

    def __init__(self, snakemake):
        self.sm = snakemake
        self.log = job_logging(snakemake)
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
        """Write the PNG and the PDF, each with the run's version, commit and lock hash in its metadata
        (PNG text chunks; the PDF's Keywords as ``key=value; ...``): the data's parameters and seeds
        are in the tables drawn from."""
        fig = fig or self.fig
        fig.suptitle(self.spec["title"], fontsize="medium")
        prov = table_metadata()
        meta = {"png": {"Title": self.spec["title"], **prov},
                "pdf": {"Title": self.spec["title"], "Keywords": "; ".join(f"{k}={v}" for k, v in prov.items())}}
        for key in ("png", "pdf"):
            with atomic_path(self.sm.output[key], suffix=f".{key}") as tmp:
                fig.savefig(tmp, dpi=self.plot["dpi"], format=key, metadata=meta[key])
        plt.close(fig)
        self.log.info("wrote %s", ", ".join(self.sm.output))


from panels import curve_panel, log_axis, profile_panel, select, shear_off_panel  # noqa: E402,F401  (re-exported)
