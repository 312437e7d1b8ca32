"""The size-law blocks of docs/findings.md, from a run's own tables (used by findings.py).

Sources, under the run's results/ directory, read by column name:

* ``figures/size_law.csv``: the slopes of the ``size_law`` figure (``make paper``; its 1000-5000 d
  points from config/extended.yaml), columns :data:`SLOPE_COLUMNS`;
* ``data/summary/scene=*/summary.parquet``: F_S and F_s per point (the caller's summary frame);
* ``figures/fronts_L.csv``: fronts per length and force per front of the ``fronts_L`` figure
  (``make extended``), columns :data:`CENSUS_COLUMNS`;

and one committed file, docs/external_references.yaml: readings checked outside this project, quoted
as such (block ``findings:external``; always generated).
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd
import yaml

__all__ = ["SIZE_LAW_SCENES", "SLOPE_COLUMNS", "CENSUS_COLUMNS", "size_law", "fronts", "external",
           "blocks"]

HERE = Path(__file__).resolve().parent
EXTERNAL = HERE / "external_references.yaml"
#: scenes whose F_S(L) the size-law table lists (paper run, then config/extended.yaml), in this order
SIZE_LAW_SCENES = ("thin_L", "thin_L_long", "thin_L_extended", "bell_L", "bell_L_extended")
SLOPE_COLUMNS = ("H_d", "series", "statistic", "slope", "stderr", "r", "L_d", "trajectories", "ours_over_paper")
CENSUS_COLUMNS = ("scene", "breaking", "L_d", "trajectories", "profiles", "F_over_F0T", "fronts_per_profile",
                  "fronts_per_1000d", "force_per_front_over_F0T", "share_in_fronts", "front_length_d")


def _num(v, digits: int = 4) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return f"{v:.{digits}g}"


def _need(df: pd.DataFrame, columns, where) -> pd.DataFrame:
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise KeyError(f"{where}: column(s) {', '.join(missing)} missing (docs/findings_size.py reads them by name)")
    return df


def _law(r) -> str:
    return str(r.get("breaking", "threshold"))


def _provenance(path: Path, metas: list[dict]) -> str:
    import datetime as dt

    commits = sorted({m.get("git_commit", "unknown") for m in metas})
    when = dt.datetime.fromtimestamp(path.stat().st_mtime, dt.timezone.utc)
    return (f"From the run of commit {', '.join(f'`{c[:12]}`' for c in commits)} (Parquet metadata of "
            f"`results/data/summary`), `{path.parent.name}/{path.name}` written {when:%Y-%m-%d %H:%M} UTC.")


def size_law(results: Path, summary: pd.DataFrame, metas: list[dict] | None = None) -> str:
    """F_S(L) of the size-law scenes and the slopes of ``figures/size_law.csv`` (which must exist)."""
    path = Path(results) / "figures" / "size_law.csv"
    rows = summary[summary["scene"].isin(SIZE_LAW_SCENES)].copy()
    rows["order"] = rows["scene"].map({s: i for i, s in enumerate(SIZE_LAW_SCENES)})
    lines = ["| scene | breaking | H / d | L / d | trajectories | F_S (pN, interval) | F_S / F_0T | "
             "F_s (pN, interval) | F_s / F_0T | core-s per trajectory |", "|---" * 10 + "|"]
    for _, r in rows.sort_values(["order", "L"]).iterrows():
        lines.append(f"| {r['scene']} | {_law(r)} | {r['H'] / r['d']:g} | {r['L'] / r['d']:g} | {int(r['n_run'])} | "
                     f"{_num(r['F_S'])} ({_num(r['F_S_lo'])} to {_num(r['F_S_hi'])}) | "
                     f"{_num(r['F_S'] / r['F0T_pN'])} | {_num(r['F_s_mean'])} ({_num(r['F_s_lo'])} to "
                     f"{_num(r['F_s_hi'])}) | {_num(r['F_s_mean'] / r['F0T_pN'])} | "
                     f"{_num(r['wall_s'] / max(int(r['n_run']), 1), 3)} |")
    sl = _need(pd.read_csv(path), SLOPE_COLUMNS, path)
    out = [_provenance(path, metas or []) + " F_S(L) point by point (summary tables of the run):", "", *lines, "",
           "Slopes of F / F_0T against L / d fitted per series (`results/figures/size_law.csv`, ± standard "
           "error of the fit):", "", "| series | statistic | L / d | slope | r | slope / paper's |", "|---" * 6 + "|"]
    for _, r in sl.iterrows():
        err = f"± {_num(r['stderr'], 2)}" if len(str(r["L_d"]).split()) > 2 else "(two points: no error)"
        out.append(f"| {r['series']} | {r['statistic']} | {r['L_d']} | {_num(r['slope'])} {err} | "
                   f"{_num(r['r'], 3)} | {_num(r['ours_over_paper'], 2)} |")
    return "\n".join(out)


def fronts(results: Path, metas: list[dict] | None = None) -> str:
    """Fronts per length and force per front in Phase 4, threshold against Bell breaking
    (``figures/fronts_L.csv``, which must exist; :func:`frontpile.analysis.front_census`)."""
    path = Path(results) / "figures" / "fronts_L.csv"
    c = _need(pd.read_csv(path), CENSUS_COLUMNS, path)
    lines = ["| scene | breaking | L / d | trajectories | profiles | F / F_0T at the profiles | fronts per profile | "
             "fronts per 1000 d | force per front / F_0T | share of the force in fronts | mean front length (d) |",
             "|---" * 11 + "|"]
    for _, r in c.iterrows():
        lines.append(f"| {r['scene']} | {r['breaking']} | {r['L_d']:g} | {int(r['trajectories'])} | {int(r['profiles'])} | "
                     f"{_num(r['F_over_F0T'], 3)} | {_num(r['fronts_per_profile'], 3)} | "
                     f"{_num(r['fronts_per_1000d'], 3)} | {_num(r['force_per_front_over_F0T'], 3)} | "
                     f"{_num(r['share_in_fronts'], 2)} | {_num(r['front_length_d'], 3)} |")
    return (_provenance(path, metas or []) + " Phase-4 force profiles (`results/figures/fronts_L.csv`; fronts "
            "as `frontpile.analysis.fronts` finds them):\n\n" + "\n".join(lines))


def external(path: Path = EXTERNAL, summary: pd.DataFrame | None = None) -> str:
    """The external references, quoted as such, beside this run's values where it has them."""
    refs = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    out = []
    for ref in refs:
        vals = ", ".join(f"{_num(v)} ({k if isinstance(k, str) else f'L = {k} d'})" for k, v in ref["values"].items())
        line = f"- **External reference: {ref['name']}** ({ref['setup']}). {ref['quantity']}: {vals}."
        scene = ref.get("compare_scene")
        if scene and summary is not None and "scene" in summary:
            s = summary[summary["scene"] == scene]
            ours = [f"{_num(float(s.loc[(s['L'] / s['d']).round() == float(k), 'F_S'].iloc[0]))} at L = {k} d"
                    for k in ref["values"] if ((s["L"] / s["d"]).round() == float(k)).any()]
            if ours:
                line += f" This run's F_S ({scene}): {', '.join(ours)}."
        out.append(line + f" Reading: {ref['reading']}.")
    return "\n".join(out)


#: the figures of ``make extended`` whose tables these blocks read
FIGURES = ("size_law.csv", "fronts_L.csv")


def blocks(results: Path, summary: pd.DataFrame, metas: list[dict] | None = None) -> dict[str, str]:
    """Block name -> Markdown for the size-law part of docs/findings.md (a run with the paper check
    gives them with the other findings blocks; a run of ``make extended``'s figures alone, these only).
    The size-law and fronts blocks only if the run has their figure's table: a plain ``make paper`` run
    leaves those of an earlier extended run in place."""
    out = {"findings:external": external(EXTERNAL, summary)}
    # a run without `make extended`'s figures leaves their blocks as they are (they name their own run)
    if (Path(results) / "figures" / "size_law.csv").exists():
        out["findings:size_law"] = size_law(results, summary, metas)
    if (Path(results) / "figures" / "fronts_L.csv").exists():
        out["findings:fronts"] = fronts(results, metas)
    return out
