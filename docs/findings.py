"""The findings blocks of docs/findings.md, from a paper run's own tables (used by docs/generate.py).

Sources, all under the run's results/ directory, read by column name (a missing column is an
error naming the file and the column):

* ``paper_check.csv``: the claims ledger, one row per registry entry (docs/findings_claims.py: the
  tally, the verdict lists and docs/claims.md);
* ``paper_context.csv``: one row per context check of config ``paper_check`` (:data:`CHECK_COLUMNS`:
  the window rule's slopes, the local slopes, the static fronts);
* ``data/summary/scene=*/summary.parquet``: one row per parameter point (:data:`SUMMARY_COLUMNS`),
  whose Parquet metadata records ``git_commit`` and ``frontpile_version`` of the run;
* ``figures/sensitivity.csv`` if ``make sensitivity`` ran (:data:`SENSITIVITY_COLUMNS`).

The tables record no date, so the run's date is the modification time of paper_check.csv (the
provenance block says so). Text quoted from the run (rules, notes) is copied as written, except
that a citation of the model page written before it was committed, ``MODEL.md``, reads
``docs/model.md``.
"""

from __future__ import annotations

import datetime as _dt
import json
import math
from pathlib import Path

import findings_claims
import findings_size
import pandas as pd

__all__ = ["CHECK_COLUMNS", "SUMMARY_COLUMNS", "SENSITIVITY_COLUMNS", "SLOPE_CHECKS", "read_checks",
           "read_summaries", "provenance", "blocks"]

CHECK_COLUMNS = ("check", "quantity", "paper", "ours", "ours_lo", "ours_hi", "tolerance", "rule", "holds",
                 "scenes", "note")
SUMMARY_COLUMNS = ("scene", "L", "d", "H", "F0T_pN", "n_run", "F_S", "F_S_lo", "F_S_hi", "F_s_mean", "F_s_lo",
                   "F_s_hi", "wall_s")
SENSITIVITY_COLUMNS = ("H_d", "series", "statistic", "slope", "stderr")
#: the checks whose scenes give the F_S(L) table
SLOPE_CHECKS = ("slope_thin", "slope_thick")
PAPER = "Cao, Yao & Chen (the paper, as quoted in the paper check's `paper` column)"


def _need(df: pd.DataFrame, columns, where) -> pd.DataFrame:
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise KeyError(f"{where}: column(s) {', '.join(missing)} missing (docs/findings.py reads them by name)")
    return df


def read_checks(results: Path) -> pd.DataFrame:
    """paper_context.csv, every column of :data:`CHECK_COLUMNS` present."""
    path = Path(results) / "paper_context.csv"
    df = pd.read_csv(path, keep_default_na=False, na_values=[""])
    _need(df, CHECK_COLUMNS, path)
    df["holds"] = df["holds"].astype(str)
    return df


def read_summaries(results: Path) -> tuple[pd.DataFrame, list[dict]]:
    """Every scene's summary rows (with a ``scene`` column) and each file's Parquet metadata."""
    from frontpile.io import read_parquet_metadata

    files = sorted((Path(results) / "data" / "summary").glob("scene=*/summary.parquet"))
    if not files:
        raise OSError(f"{results}/data/summary: no scene=*/summary.parquet")
    frames, metas = [], []
    for f in files:
        df = pd.read_parquet(f)
        df["scene"] = f.parent.name.split("=", 1)[1]
        frames.append(_need(df, SUMMARY_COLUMNS, f))
        metas.append(read_parquet_metadata(f))
    return pd.concat(frames, ignore_index=True), metas


def provenance(results: Path, summary: pd.DataFrame, metas: list[dict]) -> str:
    """Which run the blocks come from: commit and version (metadata), date (file time), cost."""
    commits = sorted({m.get("git_commit", "unknown") for m in metas})
    versions = sorted({m.get("frontpile_version", "unknown") for m in metas})
    when = _dt.datetime.fromtimestamp((Path(results) / "paper_check.csv").stat().st_mtime, _dt.timezone.utc)
    commit = ", ".join(f"`{c[:12]}{'-dirty' if c.endswith('-dirty') else ''}`" for c in commits)
    simulated = _batch_commits(results)
    by = ", ".join(f"`{c[:12]}{'-dirty' if c.endswith('-dirty') else ''}`" for c in simulated)
    sims = (f" Its trajectories were simulated by commit {by} (the metadata of `results/data/stats`)."
            if simulated and simulated != commits else "")
    return (f"From a paper run (`make paper`) of commit {commit}, frontpile {', '.join(versions)}: the commit "
            f"and version are read from the Parquet metadata of `results/data/summary`.{sims} The date, "
            f"{when:%Y-%m-%d %H:%M} UTC, is the modification time of `results/paper_check.csv` (the tables "
            f"record no date). The run holds {int(summary['n_run'].sum())} trajectories in "
            f"{summary['scene'].nunique()} scenes ({len(summary)} points); their trajectories took "
            f"{summary['wall_s'].sum():.0f} core-seconds (column `wall_s` of `results/data/summary`). "
            f"{_overlays_line(results)}")


def _batch_commits(results: Path) -> list[str]:
    """The commits that simulated the tree's batches (the stats tables' metadata, every batch file)."""
    from frontpile.io import read_parquet_metadata

    files = sorted((Path(results) / "data" / "stats").glob("scene=*/point=*/trajs=*.parquet"))
    return sorted({read_parquet_metadata(f).get("git_commit", "unknown") for f in files})


def _overlays_line(results: Path) -> str:
    """The overlays the tree holds (its ``overlays.txt``, written by each overlay target)."""
    from frontpile import overlays

    names = overlays.read(results, check=False)
    if not names:
        return "The tree holds no overlay: these are `make paper`'s scenes alone."
    held = ", ".join(f"`{n}`" for n in names)
    return f"The tree also holds the overlays {held} (its `overlays.txt`): the run is `make paper` plus these."


def _cost(summary: pd.DataFrame) -> str:
    """Where the run's time went: core-seconds of the trajectories per scene, largest first."""
    g = summary.groupby("scene").agg(points=("wall_s", "size"), trajectories=("n_run", "sum"),
                                     core_s=("wall_s", "sum")).sort_values("core_s", ascending=False)
    total = float(g["core_s"].sum()) or 1.0
    lines = ["| scene | points | trajectories | core-s of trajectories | share |", "|---" * 5 + "|"]
    lines += [f"| {sc} | {int(r['points'])} | {int(r['trajectories'])} | {r['core_s']:.0f} | {r['core_s'] / total:.0%} |"
              for sc, r in g.iterrows()]
    return "\n".join(lines)


def _num(v) -> str:
    if isinstance(v, str):
        try:
            v = float(v)
        except ValueError:
            return v.replace("MODEL.md", "docs/model.md").replace("|", "\\|")
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return f"{v:.4g}"


def _ours(r) -> str:
    s = _num(r["ours"])
    if _num(r["ours_lo"]) and _num(r["ours_hi"]):
        s += f" ({_num(r['ours_lo'])} to {_num(r['ours_hi'])})"
    return s


def _ratio(r) -> str:
    try:
        p, o = float(r["paper"]), float(r["ours"])
    except (TypeError, ValueError):
        return ""
    return f"{o / p:.2f}" if p and math.isfinite(o) and math.isfinite(p) else ""


def _checks_table(checks: pd.DataFrame) -> str:
    lines = ["| check | quantity | paper's value | ours (interval) | ours / paper | tolerance | holds |",
             "|---|---|---|---|---|---|---|"]
    for _, r in checks.iterrows():
        lines.append(f"| `{r['check']}` | {_num(r['quantity'])} | {_num(r['paper'])} | {_ours(r)} | {_ratio(r)} | "
                     f"{_num(r['tolerance'])} | {r['holds']} |")
    return "\n".join(lines)


def _notes(checks: pd.DataFrame, which) -> str:
    rows = checks[checks["holds"].isin(which)]
    if rows.empty:
        return "None in this run."
    return "\n".join(f"- **`{r['check']}`** ({_num(r['quantity'])}): paper's value {_num(r['paper'])}, ours "
                     f"{_ours(r)}. Rule: {_num(r['rule'])}. {_num(r['note'])}".rstrip() for _, r in rows.iterrows())


def _shear_off(checks: pd.DataFrame, summary: pd.DataFrame) -> str:
    lines = ["| check | scene | H / d | L / d | trajectories | F_S (pN, interval) | F_S / F_0T | "
             "F_s (pN, interval) | F_s / F_0T |", "|---|---|---|---|---|---|---|---|---|"]
    for _, c in checks[checks["check"].isin(SLOPE_CHECKS)].iterrows():
        s = summary[summary["scene"].isin(str(c["scenes"]).split())].sort_values("L")
        for _, r in s.iterrows():
            lines.append(
                f"| `{c['check']}` | {r['scene']} | {r['H'] / r['d']:g} | {r['L'] / r['d']:g} | {int(r['n_run'])} | "
                f"{_num(r['F_S'])} ({_num(r['F_S_lo'])} to {_num(r['F_S_hi'])}) | {_num(r['F_S'] / r['F0T_pN'])} | "
                f"{_num(r['F_s_mean'])} ({_num(r['F_s_lo'])} to {_num(r['F_s_hi'])}) | "
                f"{_num(r['F_s_mean'] / r['F0T_pN'])} |")
    return "\n".join(lines) if len(lines) > 2 else f"This run has none of the checks {', '.join(SLOPE_CHECKS)}."


def _sensitivity(results: Path) -> str:
    path = Path(results) / "figures" / "sensitivity.csv"
    if not path.exists():
        return ("This run has no `results/figures/sensitivity.csv`: `make sensitivity` (after `make paper`) "
                "adds it, and `make docs` then fills this table.")
    df = _need(pd.read_csv(path), SENSITIVITY_COLUMNS, path)
    df["cell"] = [f"{_num(s)} ± {_num(e)}" for s, e in zip(df["slope"], df["stderr"])]
    df["column"] = [f"H = {h:g} d, {st}" for h, st in zip(df["H_d"], df["statistic"])]
    wide = df.pivot_table(index="series", columns="column", values="cell", aggfunc="first", sort=False).fillna("")
    lines = ["| series | " + " | ".join(wide.columns) + " |", "|---" * (len(wide.columns) + 1) + "|"]
    lines += [f"| {i} | " + " | ".join(row) + " |" for i, row in zip(wide.index, wide.to_numpy())]
    if "paper_slope" in df.columns:
        paper = df.drop_duplicates("H_d").set_index("H_d")["paper_slope"]
        lines.append("\nThe paper's slopes (" + PAPER.split(" (")[0] + "): " + ", ".join(
            f"{_num(v)} at H = {h:g} d" for h, v in paper.items() if math.isfinite(v)) + ".")
    return "Slopes of F / F_0T against L / d (± standard error of the fit; `results/figures/sensitivity.csv`):\n\n" \
        + "\n".join(lines)


#: the checks fitted under the window rule (their notes give the slope over the other windows)
WINDOW_CHECKS = ("slope_thin", "slope_thick")


def blocks(results: Path) -> dict[str, str]:
    """Block name -> Markdown, for docs/findings.md (and ``findings:tally_short`` for the README)."""
    results = Path(results)
    checks = read_checks(results)
    summary, metas = read_summaries(results)
    ledger = findings_claims.blocks(results)
    return {
        "findings:run": provenance(results, summary, metas),
        **ledger["findings"],
        "findings:tally_short": ledger["readme"]["findings:tally"],
        "findings:checks": _checks_table(checks),
        "findings:windows": _notes(checks[checks["check"].isin(WINDOW_CHECKS)], ("yes", "no", "n/a")),
        "findings:cost": _cost(summary),
        "findings:context": _notes(checks, ("context",)),
        "findings:shear_off": _shear_off(checks, summary),
        "findings:sensitivity": _sensitivity(results),
        **findings_size.blocks(results, summary, metas),
    }


if __name__ == "__main__":  # print the blocks of a results directory: python docs/findings.py results
    import sys

    print(json.dumps(blocks(Path(sys.argv[1] if len(sys.argv) > 1 else "results")), indent=1))
