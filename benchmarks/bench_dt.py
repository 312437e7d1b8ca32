"""Accuracy in distribution: the fixed-step engine (and other meshes) against the exact engine.

A *scheme* is an engine, a time step and a mesh.  The reference is the exact engine on the
paper-faithful mesh; the schemes are the ``stepped`` engine at every ``dt`` of the config (same
mesh) and, optionally, the exact engine on other meshes.  Every scheme runs seeds 0..n-1 of the same
parameter point; the runs are interleaved seed by seed (seed i of every scheme, then seed i + 1),
so a change of machine load hits every scheme alike.  Per trajectory: F_mean (the exact curve
average over Phase 4), F_max (the largest force) and F_s (the largest Phase-4 peak), from
:func:`frontpile.analysis.trajectory_stats`, and its cost, the CPU time of the one core it runs on
(:func:`benchlib.timed`; the wall time is stored too; operator excluded: it is shared by every
trajectory of a geometry).

Per scheme and quantity (:func:`summarise_dt`): the bias ``mean(scheme) - mean(reference)`` with its
standard error, the two-sample KS distance (and p-value), and the noise level of a figure that
averages 100 trajectories, ``sd_ref / sqrt(100)`` (and, for the KS distance, the mean distance of two
independent samples of 100).  :func:`fit_dt_bias` fits ``mean(dt) = m0 + c dt`` to the stepped
schemes (weighted by 1/se^2, dt up to ``fit_dt_max``), so the dt at which the first-order bias
``c dt`` equals the noise of 100 trajectories is resolved even where a single dt's bias is not.

Used by the Snakemake ``bench`` target (workflow/rules/bench.smk).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from benchlib import bias_se, ks_distance, ks_null_mean, log, noise, timed
from scipy import stats

__all__ = ["QUANTITIES", "schemes", "run_dt_study", "summarise_dt", "fit_dt_bias", "largest_dt_below_noise",
           "markdown_dt"]

QUANTITIES = {"F_mean": "mean F (Phase 4)", "F_max": "F_max", "F_s": "F_s (largest Phase-4 peak)"}
MESH_KEYS = ("coupling", "element", "refine", "grading")


def _mesh_label(m: dict) -> str:
    g = float(m.get("grading", 1.0))
    return f"{m.get('coupling', 'node')} {m.get('element', 'Q4')} r={int(m.get('refine', 1))}" + (
        "" if g == 1.0 else f" graded {g:g}")


def schemes(cfg: dict) -> list[dict]:
    """Reference first, then stepped at every dt, then the exact engine on every extra mesh."""
    out = [{"scheme": "exact", "study": "reference", "engine": "exact", "dt": float("nan"), "mesh": {},
            "seeds": int(cfg["reference_seeds"])}]
    for dt in cfg["dt"]:
        out.append({"scheme": f"stepped dt={float(dt):g}", "study": "dt", "engine": "stepped", "dt": float(dt),
                    "mesh": {}, "seeds": int(cfg["seeds"])})
    for m in cfg.get("meshes") or []:
        out.append({"scheme": f"exact {_mesh_label(m)}", "study": "mesh", "engine": "exact", "dt": float("nan"),
                    "mesh": {k: m[k] for k in MESH_KEYS if k in m}, "seeds": int(cfg.get("mesh_seeds", cfg["seeds"]))})
    return out


def run_dt_study(cfg: dict, model: dict | None = None) -> pd.DataFrame:
    """Every trajectory of every scheme, interleaved by seed: one row per trajectory (tidy)."""
    from frontpile import analysis, make_params
    from frontpile.operators.cache import get_operator
    from frontpile.simulate import simulate

    base = {**(model or {}), **cfg["params"]}
    sch = schemes(cfg)
    runs = []
    for s in sch:
        p = make_params({**base, **s["mesh"]})
        op = get_operator(p)
        simulate(p, engine=s["engine"], dt=None if s["engine"] == "exact" else s["dt"], operator=op,
                 u_max=5 * p.d)  # compile, factorise (cached per geometry)
        runs.append((s, p, op))
    n_max = max(s["seeds"] for s in sch)
    rows = []
    for i in range(n_max):
        for s, p, op in runs:
            if i >= s["seeds"]:
                continue
            dt = None if s["engine"] == "exact" else s["dt"]
            tr, _, cpu = timed(simulate, p, engine=s["engine"], dt=dt, seed=i, operator=op,
                               u_max=cfg["u_max"] * p.L)
            u, F, _ = tr.polyline()
            prom = 0.1 * p.F0T
            st = analysis.trajectory_stats(u, F, prom, tr.u_phase4)
            rows.append({
                "scheme": s["scheme"], "study": s["study"], "engine": s["engine"], "dt": s["dt"],
                "coupling": p.coupling, "element": p.element, "refine": p.refine, "grading": p.grading,
                "L_d": p.L / p.d, "H_d": p.H / p.d, "k_on0": p.k_on0, "seed": i,
                "F_mean": st["F_mean"], "F_max": st["F_max"], "F_s": st["F_s"], "F_S_traj": st["F_S_traj"],
                "n_peaks_phase4": st["n_peaks_phase4"], "u_phase4_nm": st["u_phase4"], "n_events": len(tr.ev_u),
                "wall_s": tr.wall_s, "cpu_s": cpu, "n_b": op.n_b,
            })
        if i % 20 == 0 or i == n_max - 1:
            log(f"  distribution study: seed {i + 1}/{n_max}")
    return pd.DataFrame(rows)


def summarise_dt(df: pd.DataFrame, cfg: dict) -> pd.DataFrame:
    """One row per (scheme, quantity): bias ± s.e., KS distance, noise of n = noise_trajectories."""
    n_noise = int(cfg.get("noise_trajectories", 100))
    ref = df[df["study"] == "reference"]
    cpu_ref = float(ref["cpu_s"].mean())
    out = []
    for scheme, sub in df.groupby("scheme", sort=False):
        for q in QUANTITIES:
            a, b = ref[q].to_numpy(float), sub[q].to_numpy(float)
            bias, se = bias_se(a, b)
            fa, fb = a[np.isfinite(a)], b[np.isfinite(b)]
            nz = noise(fa, n_noise)
            ks = ks_distance(fa, fb)
            ks_p = float(stats.ks_2samp(fa, fb).pvalue) if len(fa) and len(fb) else float("nan")
            out.append({
                "scheme": scheme, "study": sub["study"].iloc[0], "engine": sub["engine"].iloc[0],
                "dt": sub["dt"].iloc[0], "coupling": sub["coupling"].iloc[0], "element": sub["element"].iloc[0],
                "refine": sub["refine"].iloc[0], "grading": sub["grading"].iloc[0], "quantity": q,
                "n": int(len(fb)), "n_ref": int(len(fa)), "n_nan": int(len(b) - len(fb)),
                "mean": float(fb.mean()) if len(fb) else float("nan"),
                "sd": float(fb.std(ddof=1)) if len(fb) > 1 else float("nan"),
                "bias": bias, "bias_se": se, "z": bias / se if se > 0 else float("nan"),
                "noise": nz, "noise_trajectories": n_noise,
                "below_noise": bool(abs(bias) < nz) if np.isfinite(bias) else False,
                "below_noise_95": bool(abs(bias) + 1.96 * se < nz) if np.isfinite(bias) else False,
                "consistent": bool(abs(bias) < 2 * se) if np.isfinite(bias) and se > 0 else bool(bias == 0),
                "ks": ks, "ks_p": ks_p, "ks_floor": ks_null_mean(len(fa), len(fb)) if len(fb) else float("nan"),
                "ks_noise": ks_null_mean(n_noise, n_noise),
                "wall_s": float(sub["wall_s"].mean()), "cpu_s": float(sub["cpu_s"].mean()),
                "cost_ratio": float(sub["cpu_s"].mean()) / cpu_ref,
            })
    return pd.DataFrame(out)


def fit_dt_bias(summary: pd.DataFrame, cfg: dict) -> pd.DataFrame:
    """Weighted fit mean(dt) = m0 + c dt over the stepped schemes with dt <= fit_dt_max.

    Per quantity: c and its s.e., m0 - mean_ref (the extrapolation to dt = 0 against the exact
    engine: consistent if within its s.e.), the chi^2 of the fit, and dt_noise = noise / |c|, the
    time step at which the fitted bias equals the noise of ``noise_trajectories`` trajectories.
    """
    dt_max = float(cfg.get("fit_dt_max", max(cfg["dt"])))
    ref = summary[summary["study"] == "reference"].set_index("quantity")
    out = []
    for q in QUANTITIES:
        s = summary[(summary["study"] == "dt") & (summary["quantity"] == q) & (summary["dt"] <= dt_max * (1 + 1e-9))]
        s = s[np.isfinite(s["mean"]) & (s["sd"] > 0)]
        if len(s) < 2:
            continue
        x = s["dt"].to_numpy(float)
        y = s["mean"].to_numpy(float)
        se_y = (s["sd"] / np.sqrt(s["n"])).to_numpy(float)  # the scheme's own s.e. (not the reference's)
        w = 1.0 / se_y**2
        A = np.stack([np.ones_like(x), x], axis=1)
        cov = np.linalg.inv(A.T @ (A * w[:, None]))
        m0, c = cov @ (A.T @ (w * y))
        chi2 = float(np.sum(w * (y - m0 - c * x) ** 2))
        m_ref = float(ref.loc[q, "mean"])
        se_ref = float(ref.loc[q, "sd"]) / math.sqrt(float(ref.loc[q, "n"]))
        nz = float(ref.loc[q, "noise"])
        out.append({
            "quantity": q, "dt_max": dt_max, "n_dt": int(len(s)),
            "slope": float(c), "slope_se": float(math.sqrt(cov[1, 1])),
            "intercept": float(m0), "intercept_se": float(math.sqrt(cov[0, 0])), "mean_ref": m_ref,
            "intercept_minus_ref": float(m0 - m_ref),
            "intercept_minus_ref_se": float(math.hypot(math.sqrt(cov[0, 0]), se_ref)),
            "chi2": chi2, "dof": int(len(s) - 2), "noise": nz,
            "dt_noise": float(nz / abs(c)) if c != 0 else float("inf"),
            "dt_noise_95": float(nz / (abs(c) + 1.96 * math.sqrt(cov[1, 1]))),
        })
    return pd.DataFrame(out)


def largest_dt_below_noise(summary: pd.DataFrame, column: str = "below_noise") -> dict:
    """Per quantity: the largest dt such that it and every smaller dt has ``column`` true (NaN if none)."""
    out = {}
    for q in QUANTITIES:
        s = summary[(summary["study"] == "dt") & (summary["quantity"] == q)].sort_values("dt")
        best = float("nan")
        for _, r in s.iterrows():
            if not r[column]:
                break
            best = float(r["dt"])
        out[q] = best
    return out


def _short(q: str) -> str:
    return QUANTITIES[q].split(" (")[0]


def _dt_text(x: float) -> str:
    return "none" if not np.isfinite(x) else f"{x:g} s"


def markdown_dt(summary: pd.DataFrame, fits: pd.DataFrame, cfg: dict, point: str) -> str:
    n_noise = int(cfg.get("noise_trajectories", 100))
    ref = summary[summary["study"] == "reference"].set_index("quantity")
    L = [f"{point}; reference: exact engine, {int(ref['n'].iloc[0])} trajectories, "
         f"{ref['cpu_s'].iloc[0]:.3f} s (CPU) each. Noise of {n_noise} trajectories (s.e. of their mean): "
         + ", ".join(f"{_short(q)} {ref.loc[q, 'noise']:.2f} pN" for q in QUANTITIES)
         + f"; KS distance of two independent samples of {n_noise}: {ks_null_mean(n_noise, n_noise):.3f}.", ""]
    head = " | ".join(f"bias {_short(q)} (pN) | KS {_short(q)}" for q in QUANTITIES)
    L += [f"| scheme | n | CPU / trajectory (s) | x exact | {head} |",
          "|---|---|---|---|" + "---|---|" * len(QUANTITIES)]
    for scheme, sub in summary[summary["study"] != "reference"].groupby("scheme", sort=False):
        sub = sub.set_index("quantity")
        cells = []
        for q in QUANTITIES:
            r = sub.loc[q]
            mark = "**" if r["below_noise"] else ""
            cells.append(f"{mark}{r['bias']:+.2f} ± {r['bias_se']:.2f}{mark} | {r['ks']:.3f}")
        r0 = sub.iloc[0]
        L.append(f"| {scheme} | {int(r0['n'])} | {r0['cpu_s']:.3f} | {r0['cost_ratio']:.2f} | "
                 + " | ".join(cells) + " |")
    floor = summary[summary["study"] == "dt"]["ks_floor"].max()
    L += ["", f"Bold: |bias| below the noise of {n_noise} trajectories. KS floor of these sample sizes (mean "
          f"distance under the null): {floor:.3f}.", ""]
    summary = summary.copy()
    summary["consistent"] = (summary["bias"].abs() < 2 * summary["bias_se"]) | (summary["bias"] == 0)
    lo, hi = largest_dt_below_noise(summary), largest_dt_below_noise(summary, "below_noise_95")
    ok = largest_dt_below_noise(summary, "consistent")
    se_st = summary.loc[summary["study"] == "dt", "bias_se"]
    L += ["Largest dt such that it and every smaller dt ...", "",
          "- show no detectable bias (|bias| < 2 s.e.): "
          + ", ".join(f"{_short(q)} {_dt_text(ok[q])}" for q in QUANTITIES),
          f"- have |bias| below the noise of {n_noise} trajectories: "
          + ", ".join(f"{_short(q)} {_dt_text(lo[q])}" for q in QUANTITIES),
          "- have the 95 % upper bound |bias| + 1.96 s.e. below that noise: "
          + ", ".join(f"{_short(q)} {_dt_text(hi[q])}" for q in QUANTITIES)
          + f" (per dt, 1.96 s.e. alone is {1.96 * se_st.min():.1f}-{1.96 * se_st.max():.1f} pN here; "
          "the fit below pools the time steps)", ""]
    if len(fits):
        L += [f"Fit of the stepped means, mean(dt) = m0 + c dt (dt <= {fits['dt_max'].iloc[0]:g} s):", "",
              "| quantity | c (pN/s) | m0 - exact (pN) | chi^2 / dof | dt where c dt = noise (s) "
              "| same, 95 % bound (s) |", "|---|---|---|---|---|---|"]
        for _, f in fits.iterrows():
            L.append(f"| {QUANTITIES[f['quantity']]} | {f['slope']:+.1f} ± {f['slope_se']:.1f} | "
                     f"{f['intercept_minus_ref']:+.2f} ± {f['intercept_minus_ref_se']:.2f} | "
                     f"{f['chi2']:.1f} / {f['dof']} | {f['dt_noise']:.3g} | {f['dt_noise_95']:.3g} |")
        L.append("")
    return "\n".join(L)
