"""Figures of the speed-against-error benchmark (seaborn; PNG + PDF, written atomically).

- :func:`plot_accuracy`: F_0 against refinement per resolution family, and the Pareto plot of
  |F_0 - F_ref| against cost (operator build + trajectory), default marked, Pareto front dashed.
- :func:`plot_dt`: bias ± s.e. of mean F, F_max, F_s and the KS distance against dt and against the
  CPU time per trajectory (cost on one core), with the noise of 100 trajectories as a grey band / line.
- :func:`plot_scaling`: cost per event, operator build and factorisation against N (log-log) with
  the fitted power laws, and the engines side by side.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import seaborn as sns  # noqa: E402

__all__ = ["style", "save", "plot_accuracy", "plot_dt", "plot_scaling", "pareto_front"]

DEFAULT_PLOT = {"context": "paper", "style": "ticks", "palette": "viridis", "font_scale": 1.0, "dpi": 200,
                "panel_width": 3.2, "panel_height": 2.5}


def style(plot: dict | None = None) -> dict:
    pl = {**DEFAULT_PLOT, **(plot or {})}
    sns.set_theme(context=pl["context"], style=pl["style"], palette=pl["palette"], font_scale=pl["font_scale"])
    return pl


def save(fig, png, pdf, dpi: int = 200) -> None:
    """PNG and PDF of ``fig``, each written atomically (frontpile.io.atomic_path)."""
    from frontpile.io import atomic_path

    for target, fmt in ((png, "png"), (pdf, "pdf")):
        with atomic_path(target, suffix=f".{fmt}") as tmp:
            fig.savefig(tmp, dpi=dpi, format=fmt)
    plt.close(fig)


def _panels(pl, nrows, ncols):
    return plt.subplots(nrows, ncols, figsize=(pl["panel_width"] * ncols * 1.15, pl["panel_height"] * nrows * 1.1),
                        squeeze=False, constrained_layout=True)


def pareto_front(cost, err) -> np.ndarray:
    """Indices of the Pareto-optimal points (no other point is both cheaper and more accurate), by cost."""
    cost, err = np.asarray(cost, float), np.asarray(err, float)
    order = np.argsort(cost, kind="stable")
    best, out = np.inf, []
    for i in order:
        if err[i] < best:
            out.append(i)
            best = err[i]
    return np.array(out, int)


def plot_accuracy(cases: pd.DataFrame, png, pdf, plot: dict | None = None) -> None:
    pl = style(plot)
    strips = list(dict.fromkeys(cases["strip"]))
    fig, axes = _panels(pl, len(strips), 2)
    fams = list(dict.fromkeys(cases["family"]))
    colors = dict(zip(fams, sns.color_palette("tab10", len(fams))))
    markers = dict(zip(fams, "osD^v<>phX*"[: len(fams)] if len(fams) <= 11 else ["o"] * len(fams)))
    for row, strip in zip(axes, strips):
        sub = cases[cases["strip"] == strip]
        F_ref = sub["F_ref_pN"].iloc[0]
        ax = row[0]
        for fam in fams:
            fs = sub[sub["family"] == fam].sort_values("refine")
            if fs.empty:
                continue
            ax.plot(fs["refine"], fs["F0_pN"], marker=markers[fam], color=colors[fam], lw=1, ms=4, label=fam)
        ax.axhline(F_ref, color="k", ls="--", lw=0.8, label=f"F_ref = {F_ref:.2f} pN")
        d = sub[sub["is_default"]]
        if len(d):
            ax.plot(d["refine"], d["F0_pN"], marker="*", color="crimson", ms=12, ls="none", label="default", zorder=5)
        ax.set_xscale("log", base=2)
        ax.set_xlabel("interface refinement r (element size d/r)")
        ax.set_ylabel(r"$F_0$ (pN), $k_{on0} = 0$")
        ax.set_title(f"{strip}: L = {sub['L_d'].iloc[0]:g} d, H = {sub['H_d'].iloc[0]:g} d", fontsize="small")
        ax.legend(fontsize="xx-small", ncol=1, frameon=False)
        ax = row[1]
        err = sub["abs_error_pN"].clip(lower=1e-4)
        for fam in fams:
            fs = sub[sub["family"] == fam].sort_values("refine")
            if fs.empty:
                continue
            ax.plot(fs["cpu_s"], fs["abs_error_pN"].clip(lower=1e-4), marker=markers[fam], color=colors[fam], lw=1,
                    ms=4, label=fam)
            for _, r in fs.iterrows():
                ax.annotate(f"{int(r['refine'])}", (r["cpu_s"], max(r["abs_error_pN"], 1e-4)), fontsize=5,
                            xytext=(2, 2), textcoords="offset points", color=colors[fam])
        front = pareto_front(sub["cpu_s"], err)
        ax.step(sub["cpu_s"].to_numpy()[front], err.to_numpy()[front], where="post", color="k", ls=":", lw=0.8,
                label="Pareto front")
        if len(d):
            ax.plot(d["cpu_s"], d["abs_error_pN"].clip(lower=1e-4), marker="*", color="crimson", ms=12, ls="none",
                    label="default", zorder=5)
        ax.axhline(1e-3 * F_ref, color="0.5", lw=0.6, ls="--")
        ax.text(sub["cpu_s"].min(), 1.05e-3 * F_ref, "0.1 %", fontsize=6, color="0.4")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("cost: operator + trajectory (CPU s)")
        ax.set_ylabel(r"$|F_0 - F_{ref}|$ (pN)")
        ax.set_title("error against cost (numbers: r)", fontsize="small")
    fig.suptitle("Deterministic accuracy: peak force without re-attachment against mesh resolution",
                 fontsize="medium")
    save(fig, png, pdf, pl["dpi"])


def plot_dt(summary: pd.DataFrame, fits: pd.DataFrame, png, pdf, plot: dict | None = None) -> None:
    """Columns: quantities; rows: bias and KS against dt, then bias and KS against cost (CPU time)."""
    from bench_dt import QUANTITIES

    pl = style(plot)
    qs = list(QUANTITIES)
    fig, axes = _panels(pl, 4, len(qs))
    ref = summary[summary["study"] == "reference"].set_index("quantity")
    dts = summary[summary["study"] == "dt"]
    mesh = summary[summary["study"] == "mesh"]
    n_noise = int(summary["noise_trajectories"].iloc[0])
    c_st, c_mesh, c_fit, c_ok = "tab:blue", "tab:orange", "tab:red", "tab:green"
    for block, xname in enumerate(("dt", "cpu_s")):
        for j, q in enumerate(qs):
            ax_b, ax_k = axes[2 * block, j], axes[2 * block + 1, j]
            s = dts[dts["quantity"] == q].sort_values("dt")
            nz = ref.loc[q, "noise"]
            ax_b.axhspan(-nz, nz, color="0.85", lw=0, label=f"± noise of {n_noise} trajectories")
            ax_b.axhline(0, color="k", lw=0.6)
            ax_b.errorbar(s[xname], s["bias"], yerr=s["bias_se"], marker="o", ms=3, lw=1, capsize=2, color=c_st,
                          label="stepped (± s.e.)")
            ax_k.plot(s[xname], s["ks"], marker="o", ms=3, lw=1, color=c_st, label="stepped")
            ok = s[s["below_noise"]]
            ax_b.plot(ok[xname], ok["bias"], ls="none", marker="o", ms=7, mfc="none", mec=c_ok,
                      label="|bias| < noise")
            if xname == "dt":
                f = fits[fits["quantity"] == q] if len(fits) else fits
                if len(f):
                    f = f.iloc[0]
                    xx = np.geomspace(s["dt"].min(), f["dt_max"], 50)
                    ax_b.plot(xx, f["intercept_minus_ref"] + f["slope"] * xx, color=c_fit, lw=0.8, ls="--",
                              label=f"fit: c = {f['slope']:.0f} ± {f['slope_se']:.0f} pN/s")
                    if np.isfinite(f["dt_noise"]) and s["dt"].min() / 10 <= f["dt_noise"] <= s["dt"].max():
                        ax_b.axvline(f["dt_noise"], color=c_fit, lw=0.6, ls=":", label="|c| dt = noise")
                for ax in (ax_b, ax_k):
                    ax.set_xscale("log")
                ax_k.set_xlabel("time step dt (s)")
            else:
                wx = ref.loc[q, "cpu_s"]
                for ax in (ax_b, ax_k):
                    ax.axvline(wx, color="crimson", lw=0.8, ls="--", label="exact engine")
                    ax.set_xscale("log")
                m = mesh[mesh["quantity"] == q]
                if len(m):
                    ax_b.errorbar(m["cpu_s"], m["bias"], yerr=m["bias_se"], marker="s", ms=3, ls="none", capsize=2,
                                  color=c_mesh, label="exact, other meshes")
                    ax_k.plot(m["cpu_s"], m["ks"], marker="s", ms=3, ls="none", color=c_mesh,
                              label="exact, other meshes")
                    for _, r in m.iterrows():
                        for ax, yv in ((ax_b, r["bias"]), (ax_k, r["ks"])):
                            ax.annotate(r["scheme"].replace("exact ", ""), (r["cpu_s"], yv), fontsize=4.5,
                                        xytext=(3, 3), textcoords="offset points", color=c_mesh)
                for _, r in s.iterrows():
                    for ax, yv in ((ax_b, r["bias"]), (ax_k, r["ks"])):
                        ax.annotate(f"{r['dt']:g}", (r["cpu_s"], yv), fontsize=5, xytext=(3, -7),
                                    textcoords="offset points", color=c_st)
                ax_k.set_xlabel("cost per trajectory (CPU s, one core; labels: dt)")
            ax_k.axhline(ref.loc[q, "ks_noise"], color="0.4", lw=0.8, ls="--",
                         label=f"mean KS of two samples of {n_noise}")
            if len(s):
                ax_k.axhline(s["ks_floor"].max(), color="0.4", lw=0.8, ls=":", label="mean KS of these sample sizes")
            ax_b.set_title(QUANTITIES[q], fontsize="small")
            ax_b.set_ylabel("bias vs exact (pN)")
            ax_k.set_ylabel("KS distance to exact")
            ks_all = np.concatenate([s["ks"].to_numpy(float), mesh.loc[mesh["quantity"] == q, "ks"].to_numpy(float)
                                     if xname == "cpu_s" else np.array([])])
            top = float(np.nanmax(ks_all)) if np.isfinite(ks_all).any() else 0.3
            ax_k.set_ylim(0, max(0.3, 1.1 * top))
            if j == 0:
                ax_b.legend(fontsize="xx-small", frameon=False)
                ax_k.legend(fontsize="xx-small", frameon=False)
    pt = dts.iloc[0] if len(dts) else summary.iloc[0]
    fig.suptitle(f"Fixed-step engine against exact, in distribution ({int(pt['n'])} trajectories per dt, "
                 f"{int(pt['n_ref'])} exact): against dt (rows 1-2) and cost (rows 3-4)", fontsize="medium")
    save(fig, png, pdf, pl["dpi"])


def plot_scaling(scaling: pd.DataFrame, fits: pd.DataFrame, engines: pd.DataFrame, png, pdf,
                 plot: dict | None = None) -> None:
    pl = style(plot)
    fig, axes = _panels(pl, 1, 3)
    agg = scaling.groupby(["H_d", "L_d", "N"], as_index=False).agg(
        cpu=("cpu_s", "sum"), ev=("n_events", "sum"), operator_s=("operator_cpu_s", "first"),
        setup_s=("setup_cpu_s", "first"))
    agg["us_per_event"] = agg["cpu"] / agg["ev"] * 1e6
    Hs = sorted(agg["H_d"].unique())
    colors = dict(zip(Hs, sns.color_palette(pl["palette"], len(Hs) + 1)))

    def fitline(ax, H_d, measure, color, ls="--", what=""):
        f = fits[(fits["H_d"] == H_d) & (fits["measure"] == measure) & (fits["range"] == "all")]
        if f.empty or not np.isfinite(f["exponent"].iloc[0]):
            return
        f = f.iloc[0]
        N = np.geomspace(f["N_min"], f["N_max"], 20)
        se = "" if not np.isfinite(f["exponent_se"]) else f" ± {f['exponent_se']:.2f}"
        ax.plot(N, f["prefactor"] * N ** f["exponent"], color=color, ls=ls, lw=0.8,
                label=f"{what}H = {H_d:g} d: N^{f['exponent']:.2f}{se}")

    ax = axes[0, 0]
    for H_d in Hs:
        s = agg[agg["H_d"] == H_d].sort_values("N")
        ax.plot(s["N"], s["us_per_event"], "o", color=colors[H_d], ms=4)
        fitline(ax, H_d, "us_per_event", colors[H_d])
    ax.set(xscale="log", yscale="log", xlabel="springs N = L/d + 1", ylabel="CPU time per event (us)")
    ax.set_title("exact engine: cost per event", fontsize="small")
    ax.legend(fontsize="xx-small", frameon=False)
    ax = axes[0, 1]
    for H_d in Hs:
        s = agg[agg["H_d"] == H_d].sort_values("N")
        ax.plot(s["N"], s["operator_s"], "o", color=colors[H_d], ms=4)
        fitline(ax, H_d, "operator_s", colors[H_d], what="build, ")
        ax.plot(s["N"], s["setup_s"], "s", color=colors[H_d], ms=3, mfc="none")
        fitline(ax, H_d, "setup_s", colors[H_d], ls=":", what="factorisation, ")
    ax.set(xscale="log", yscale="log", xlabel="springs N = L/d + 1", ylabel="CPU time (s)")
    ax.set_title("operator build (o) and initial factorisation (s)", fontsize="small")
    ax.legend(fontsize="xx-small", frameon=False)
    ax = axes[0, 2]
    e = engines.copy()
    e["label"] = [f"{r.engine}" + ("" if not np.isfinite(r.dt) else f"\ndt={r.dt:g} s") for r in e.itertuples()]
    sns.stripplot(data=e, x="label", y="cpu_s", ax=ax, size=3, color="C0", jitter=0.2)
    ax.set_yscale("log")
    ax.set(xlabel="", ylabel="CPU time per trajectory (s)")
    ax.set_title(f"engines side by side (L = {e['L_d'].iloc[0]:g} d, H = {e['H_d'].iloc[0]:g} d)", fontsize="small")
    fig.suptitle("Cost against interface size, and the engines side by side", fontsize="medium")
    save(fig, png, pdf, pl["dpi"])
