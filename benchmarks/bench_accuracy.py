"""Deterministic accuracy: the k_on0 = 0 force peak F_0 against mesh resolution, and its cost.

Every case is one geometry (strip, coupling, element, interface refinement r, grading) with its
operator built from scratch (no cache), then one exact trajectory without re-attachment
(threshold breaking, so it is deterministic) up to ``u_max``; F_0 is its largest force.  Cost =
operator build + initial factorisation + trajectory, CPU time of one core (:func:`benchlib.timed`;
the wall time is stored too).

Resolution families (config ``bench.accuracy.families``): a coupling (node / patch), an element
(Q4 / Q8 / Q9) and a grading, over a list of refinements r = 1, 2, 4, ...  The element size is d/r
along the whole strip; through the thickness the rows are d/r high with ``grading`` 1 (uniform),
or grow geometrically from d/r at the interface up to d with ``grading`` > 1 (so the grading
families are the through-thickness resolution study: the same interface resolution with 3-4x fewer
element rows).  There is no coarser-than-d row option: at r = 1 every mesh has rows of height d.

The reference F_ref of a strip is the Richardson extrapolation of the reference family's three
finest refinements (default: patch coupling, Q9); every family gets its observed order from its own
three finest refinements (reference-free, :func:`benchlib.richardson`) and a fitted order
(slope of log |F_0 - F_ref| against log r).  Node coupling has no limit: a point force on a 2-D
continuum has a log-singular compliance, F_0 creeps up by a constant amount per doubling of r.

Used by the Snakemake ``bench`` target (workflow/rules/bench.smk).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from benchlib import log, richardson, timed

__all__ = ["cases", "check_config", "run_accuracy", "summarise_accuracy", "markdown_accuracy", "family_name"]


def family_name(coupling: str, element: str, grading: float) -> str:
    return f"{coupling} {element}" + ("" if float(grading) == 1.0 else f" graded {float(grading):g}")


def cases(cfg: dict) -> list[dict]:
    """Every (strip, family, refine) case of the config, the default included, no duplicates."""
    out, seen = [], set()

    def add(strip, coupling, element, grading, r):
        key = (strip, coupling, element, float(grading), int(r))
        if key in seen:
            return
        seen.add(key)
        out.append({"strip": strip, "coupling": coupling, "element": element, "grading": float(grading),
                    "refine": int(r), "family": family_name(coupling, element, grading)})

    d = cfg["default"]
    for fam in cfg["families"]:
        for strip in fam.get("strips") or list(cfg["strips"]):
            for r in fam["refine"]:
                add(strip, fam["coupling"], fam["element"], fam.get("grading", 1.0), r)
    add(d["strip"], d["coupling"], d["element"], d.get("grading", 1.0), d["refine"])
    return out


def check_config(cfg: dict, model: dict | None = None) -> None:
    """Stop before any job on an inconsistent ``bench.accuracy`` (ValueError naming the key)."""
    from frontpile import ParameterError, make_params

    strips = cfg["strips"]
    if cfg["default"]["strip"] not in strips:
        raise ValueError(f"config: bench.accuracy.default.strip: unknown strip {cfg['default']['strip']!r} "
                         f"(known: {', '.join(strips)})")
    for k, fam in enumerate(cfg["families"]):
        for s in fam.get("strips") or []:
            if s not in strips:
                raise ValueError(f"config: bench.accuracy.families[{k}].strips: unknown strip {s!r}")
    ref = cfg["reference"]
    rf = [f for f in cfg["families"] if (f["coupling"], f["element"], float(f.get("grading", 1.0)))
          == (ref["coupling"], ref["element"], float(ref.get("grading", 1.0)))]
    rs = sorted({int(r) for f in rf for r in f["refine"]})
    if len(rs) < 3 or not all(b == 2 * a for a, b in zip(rs[-3:], rs[-2:])):
        raise ValueError("config: bench.accuracy.reference: the reference family needs three refinements in "
                         f"ratio 2 among `families` (Richardson), got r = {rs}")
    for c in cases(cfg):
        st = strips[c["strip"]]
        try:
            make_params({**(model or {}), "L": st["L"], "H": st["H"], "coupling": c["coupling"],
                         "element": c["element"], "refine": c["refine"], "grading": c["grading"]})
        except ParameterError as e:
            raise ValueError(f"config: bench.accuracy ({c['strip']}, {c['family']}, r = {c['refine']}): {e}") from None


def run_accuracy(cfg: dict, model: dict | None = None) -> pd.DataFrame:
    """Measure every case: one row per case (tidy)."""
    from frontpile import make_params
    from frontpile.fe.mesh import row_heights
    from frontpile.operator import build_operator
    from frontpile.simulate import simulate

    model = dict(model or {})
    simulate(make_params({**model, "L": 300, "H": 100, "k_on0": 0}), u_max=50)  # compile the loop
    d = cfg["default"]
    rows = []
    for c in cases(cfg):
        strip = cfg["strips"][c["strip"]]
        over = {**model, "L": strip["L"], "H": strip["H"], "k_on0": 0, "breaking": "threshold",
                "coupling": c["coupling"], "element": c["element"], "refine": c["refine"], "grading": c["grading"]}
        p = make_params(over)
        op, t_op, c_op = timed(build_operator, p)
        tr, _, c_tr = timed(simulate, p, operator=op, u_max=cfg["u_max"] * p.L)
        u, F, _ = tr.polyline()
        i = int(np.argmax(F))
        is_default = (c["strip"] == d["strip"] and c["coupling"] == d["coupling"] and c["element"] == d["element"]
                      and c["refine"] == int(d["refine"]) and c["grading"] == float(d.get("grading", 1.0)))
        rows.append({
            **c, "L_d": p.L / p.d, "H_d": p.H / p.d, "n_rows": len(row_heights(p.H, p.d, p.refine, p.grading)),
            "n_b": op.n_b, "n_dof": op.n_dof, "F0_pN": float(F[i]), "u_peak_nm": float(u[i]),
            "F0T_pN": p.F0T, "operator_s": t_op, "setup_s": tr.setup_s, "trajectory_s": tr.wall_s,
            "wall_s": t_op + tr.setup_s + tr.wall_s, "operator_cpu_s": c_op, "trajectory_cpu_s": c_tr,
            "cpu_s": c_op + c_tr, "n_events": len(tr.ev_u), "is_default": bool(is_default),
        })
        log(f"  accuracy {c['strip']} {c['family']:18s} r={c['refine']}: F0 = {F[i]:.4f} pN "
            f"(operator {t_op:.1f} s wall / {c_op:.1f} s CPU, trajectory {tr.setup_s + tr.wall_s:.1f} s / "
            f"{c_tr:.1f} s, n_b = {op.n_b})")
    return pd.DataFrame(rows)


def _fit_order(r, err) -> float:
    """Slope of log|err| against log r (negative: convergence at that order)."""
    r, err = np.asarray(r, float), np.abs(np.asarray(err, float))
    ok = err > 0
    if ok.sum() < 2:
        return float("nan")
    return float(-np.polyfit(np.log(r[ok]), np.log(err[ok]), 1)[0])


def summarise_accuracy(df: pd.DataFrame, cfg: dict) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Add the reference and errors to the case table; one row per (strip, family) with orders.

    Returns (cases with F_ref_pN, error_pN, rel_error; families with order_3pt, richardson_pN,
    order_fit, increment_pN of the last doubling, finest r and its error and wall time).
    """
    ref = cfg["reference"]
    ref_name = family_name(ref["coupling"], ref["element"], ref.get("grading", 1.0))
    df = df.copy()
    fams = []
    for strip, sub in df.groupby("strip", sort=False):
        rs = sub[sub["family"] == ref_name].sort_values("refine")
        q_ref, F_ref = richardson(rs["F0_pN"].to_numpy())
        ratio_ok = len(rs) >= 3 and np.allclose(np.diff(np.log2(rs["refine"].to_numpy()[-3:])), 1)
        if not ratio_ok or not math.isfinite(F_ref):
            F_ref = float(rs["F0_pN"].iloc[-1]) if len(rs) else float("nan")  # finest available
            q_ref = float("nan")
        df.loc[sub.index, "F_ref_pN"] = F_ref
        df.loc[sub.index, "reference"] = ref_name
        df.loc[sub.index, "reference_order"] = q_ref
        for fam, fs in sub.groupby("family", sort=False):
            fs = fs.sort_values("refine")
            F = fs["F0_pN"].to_numpy()
            q3, lim = richardson(F) if len(F) >= 3 else (float("nan"), float("nan"))
            err = F - F_ref
            fams.append({
                "strip": strip, "family": fam, "coupling": fs["coupling"].iloc[0], "element": fs["element"].iloc[0],
                "grading": fs["grading"].iloc[0], "refine": ",".join(str(int(x)) for x in fs["refine"]),
                "n_levels": len(F), "order_3pt": q3, "richardson_pN": lim,
                "order_fit": _fit_order(fs["refine"], err) if fam != ref_name else q_ref,
                "increment_pN": float(F[-1] - F[-2]) if len(F) > 1 else float("nan"),
                "finest_refine": int(fs["refine"].iloc[-1]), "finest_error_pN": float(err[-1]),
                "finest_wall_s": float(fs["wall_s"].iloc[-1]), "finest_cpu_s": float(fs["cpu_s"].iloc[-1]),
                "F_ref_pN": F_ref, "is_reference": fam == ref_name,
            })
    df["error_pN"] = df["F0_pN"] - df["F_ref_pN"]
    df["rel_error"] = df["error_pN"] / df["F_ref_pN"]
    df["abs_error_pN"] = df["error_pN"].abs()
    return df, pd.DataFrame(fams)


def markdown_accuracy(df: pd.DataFrame, fams: pd.DataFrame, cfg: dict, paper_peak: float = 140.0) -> str:
    """Tables: F_0 per family and r, observed orders, the default's distance from F_ref."""
    L = []
    for strip, sub in df.groupby("strip", sort=False):
        s0 = sub.iloc[0]
        F_ref, q_ref = s0["F_ref_pN"], s0["reference_order"]
        rs = sorted(sub["refine"].unique())
        L += [f"**{strip} strip** (L = {s0['L_d']:g} d, H = {s0['H_d']:g} d; F_0T = {s0['F0T_pN']:.1f} pN). "
              f"Reference F_ref = **{F_ref:.3f} pN**: Richardson extrapolation of {s0['reference']} "
              f"(observed order {q_ref:.2f}).", "",
              "| family | " + " | ".join(f"r = {r}" for r in rs) + " | observed order (3 finest) | "
              "Richardson limit (pN) | fitted order vs F_ref | error of finest (pN) | cost of finest (CPU s) |",
              "|---|" + "---|" * len(rs) + "---|---|---|---|---|"]
        for _, f in fams[fams["strip"] == strip].iterrows():
            fs = sub[sub["family"] == f["family"]].set_index("refine")
            cells = [f"{fs.loc[r, 'F0_pN']:.3f}" if r in fs.index else "" for r in rs]
            q3 = "-" if not np.isfinite(f["order_3pt"]) else f"{f['order_3pt']:.2f}"
            lim = (f"{f['richardson_pN']:.3f}" if np.isfinite(f["richardson_pN"])
                   else (f"none (+{f['increment_pN']:.2f} pN per doubling)" if f["n_levels"] >= 3 else "-"))
            of = "-" if not np.isfinite(f["order_fit"]) else f"{f['order_fit']:.2f}"
            L.append(f"| {f['family']} | " + " | ".join(cells) + f" | {q3} | {lim} | {of} | "
                     f"{f['finest_error_pN']:+.3f} | {f['finest_cpu_s']:.1f} |")
        L.append("")
        dd = sub[sub["is_default"]]
        if len(dd):
            r0 = dd.iloc[0]
            L.append(f"- Paper-faithful default ({r0['family']}, r = {r0['refine']}): F_0 = **{r0['F0_pN']:.2f} pN**, "
                     f"{r0['error_pN']:+.2f} pN ({100 * r0['rel_error']:+.2f} %) from F_ref, "
                     f"{100 * (r0['F0_pN'] - paper_peak) / paper_peak:+.1f} % from the paper's {paper_peak:g} pN; "
                     f"cost {r0['cpu_s']:.2f} s.")
        for tol in (1e-3, 1e-4):
            ok = sub[sub["abs_error_pN"] <= tol * F_ref].sort_values("cpu_s")
            if len(ok):
                b = ok.iloc[0]
                L.append(f"- Cheapest case within {100 * tol:g} % of F_ref: {b['family']}, r = {b['refine']} "
                         f"({b['error_pN']:+.3f} pN, {b['cpu_s']:.2f} s).")
        L.append("")
    return "\n".join(L)
