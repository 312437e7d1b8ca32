"""The claims ledger's blocks (used by docs/generate.py): docs/claims.md from the registry
(config/claims.yaml) and a paper run's ``paper_check.csv``; the tally and the verdict lists of
docs/findings.md and the README.

Sources: ``<results>/paper_check.csv`` (one row per registry entry, :data:`LEDGER_COLUMNS`, read by
name: a missing column is an error naming the file and the column) and the registry, for each
entry's reading of the paper's words.  An entry that ``repeats`` another is listed under it and not
counted again.
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

__all__ = ["LEDGER_COLUMNS", "read_ledger", "blocks"]

LEDGER_COLUMNS = ("id", "kind", "class", "where", "quote", "rule", "quantity", "value", "lo", "hi", "test",
                  "threshold", "verdict", "verdict_half", "verdict_double", "visible", "data", "repeats", "note")
KINDS = ("number", "trend", "comparison", "shape")
VERDICTS = ("holds", "fails", "undecided", "not run", "not testable")  # and "not evaluated": no run
REGISTRY = Path(__file__).resolve().parents[1] / "config" / "claims.yaml"


def read_ledger(results: Path) -> pd.DataFrame:
    path = Path(results) / "paper_check.csv"
    df = pd.read_csv(path, keep_default_na=False, na_values=[""])
    missing = [c for c in LEDGER_COLUMNS if c not in df.columns]
    if missing:
        raise KeyError(f"{path}: column(s) {', '.join(missing)} missing (docs/findings_claims.py reads them by name)")
    for c in ("repeats", "note", "quantity", "test", "verdict_half", "verdict_double"):
        df[c] = df[c].fillna("").astype(str)
    return df


def _readings() -> dict:
    import yaml

    if not REGISTRY.exists():
        return {}
    doc = yaml.safe_load(REGISTRY.read_text()) or {}
    return {e["id"]: e for e in doc.get("claims") or []}


def _num(v) -> str:
    try:
        x = float(v)
    except (TypeError, ValueError):
        return str(v)
    return "" if not math.isfinite(x) else f"{x:.3g}"


def _measure(r) -> str:
    s = f"{r['quantity']} = {_num(r['value'])}" if _num(r["value"]) else ""
    if _num(r["lo"]) and _num(r["hi"]) and r["lo"] != r["hi"]:
        s += f" ({_num(r['lo'])} to {_num(r['hi'])})"
    if s and r["test"]:
        s += f"; statement {r['test'].replace('_', ' ')} {_num(r['threshold'])}"
    return s


def counts(df: pd.DataFrame) -> pd.DataFrame:
    """Statements (repeats not counted) by class and kind: classified, testable and each verdict."""
    d = df[df["repeats"] == ""]
    rows = []
    for cls in ("paper", "input", "requirement"):
        part = d[d["class"] == cls]
        kinds = (*KINDS, "all") if cls == "paper" else ("all",)
        for kind in kinds:
            k = part if kind == "all" else part[part["kind"] == kind]
            rec = {"class": cls, "kind": kind, "classified": len(k), "testable": int((k["verdict"] != "not testable").sum())}
            rec.update({v: int((k["verdict"] == v).sum()) for v in VERDICTS})
            rows.append(rec)
    return pd.DataFrame(rows)


def _tally_table(df: pd.DataFrame) -> str:
    c = counts(df)
    lines = ["| statements | kind | classified | testable | hold | fail | undecided | not run | not testable |",
             "|---|---|---|---|---|---|---|---|---|"]
    label = {"paper": "the paper's", "input": "checks of the inputs", "requirement": "the model's requirements"}
    for rec in c.to_dict("records"):
        lines.append(f"| {label[rec['class']]} | {rec['kind']} | {rec['classified']} | {rec['testable']} | "
                     f"{rec['holds']} | {rec['fails']} | {rec['undecided']} | {rec['not run']} | "
                     f"{rec['not testable']} |")
    return "\n".join(lines)


def _sentence(df: pd.DataFrame, short: bool) -> str:
    c = counts(df).set_index(["class", "kind"])
    p = c.loc[("paper", "all")]
    s = (f"Of the paper's **{int(p['classified'])}** statements about the model's behaviour, "
         f"{int(p['testable'])} are testable: **{int(p['holds'])} of {int(p['testable'])}** hold, "
         f"{int(p['fails'])} fail, {int(p['undecided'])} are undecided and {int(p['not run'])} not run in this run "
         f"({int(p['not testable'])} not testable).")
    other = [(cls, c.loc[(cls, "all")]) for cls in ("input", "requirement") if (cls, "all") in c.index]
    name = {"input": "inputs", "requirement": "requirements"}
    extra = "; ".join(f"{int(o['holds'])} of {int(o['testable'])} checks of the {name[cls]} hold"
                      for cls, o in other if o["classified"])
    if extra:
        s += f" Apart: {extra}."
    return s + (" The ledger: [docs/claims.md](docs/claims.md)." if short else "")


def _link(r, prefix: str) -> str:
    return f"[`{r['id']}`]({prefix}claims.md#{r['id']})"


def _list(df: pd.DataFrame, verdicts, prefix: str = "") -> str:
    d = df[(df["repeats"] == "") & (df["class"] == "paper") & df["verdict"].isin(verdicts)]
    if d.empty:
        return "None in this run."
    out = []
    for _, r in d.iterrows():
        m = _measure(r)
        tail = f": {m}" if m else f": {r['note']}" if r["note"] else ""
        out.append(f"- {_link(r, prefix)} ({r['where']}) \"{r['quote']}\"{tail}.")
    return "\n".join(out)


def _ledger_table(df: pd.DataFrame) -> str:
    readings = _readings()
    out = []
    for _, r in df.iterrows():
        e = readings.get(r["id"], {})
        head = f"### {r['id']}\n\n\"{r['quote']}\" ({r['where']}; {r['kind']}, {r['class']})"
        if r["repeats"]:
            head += f"; repeats [`{r['repeats']}`](#{r['repeats']})"
        body = [head, ""]
        if r["verdict"] == "not testable":
            body.append(f"Not testable: {r['note']}")
        elif r["verdict"] == "not evaluated":
            body.append(f"Rule `{r['rule']}`, threshold {_num(r['threshold'])}"
                        + (" (outcome visible when written)" if str(r["visible"]).lower() == "true" else "") + ".")
            if e.get("reading"):
                body.append(f"Reading: {' '.join(str(e['reading']).split())}")
        else:
            body.append(f"**{r['verdict']}** (at 0.5x the threshold: {r['verdict_half'] or '-'}; at 2x: "
                        f"{r['verdict_double'] or '-'}). Rule `{r['rule']}`, threshold {_num(r['threshold'])}"
                        + (" (outcome visible when written)" if str(r["visible"]).lower() == "true" else "") + ".")
            if _measure(r):
                body.append(f"Measured: {_measure(r)}.")
            if r["note"]:
                body.append(f"Note: {r['note']}.")
            if e.get("reading"):
                body.append(f"Reading: {' '.join(str(e['reading']).split())}")
        out.append("\n".join(body))
    return "\n\n".join(out)


def registry_rows() -> pd.DataFrame:
    """The registry alone as ledger rows (no run: testable entries 'not evaluated')."""
    rows = []
    for e in _readings().values():
        rows.append({"id": e["id"], "kind": e["kind"], "class": e["class"], "where": e["where"], "quote": e["quote"],
                     "rule": e.get("rule", ""), "quantity": "", "value": math.nan, "lo": math.nan, "hi": math.nan,
                     "test": "", "threshold": e.get("threshold", math.nan),
                     "verdict": "not evaluated" if e["testable"] else "not testable", "verdict_half": "",
                     "verdict_double": "", "visible": bool(e.get("visible")), "data": e.get("data", "paper"),
                     "repeats": e.get("repeats") or "", "note": "" if e["testable"] else e.get("why_not", "")})
    return pd.DataFrame(rows, columns=list(LEDGER_COLUMNS))


def registry_blocks() -> dict[str, str]:
    """docs/claims.md's blocks from the registry alone, before any run of this commit."""
    df = registry_rows()
    c = counts(df).set_index(["class", "kind"]).loc[("paper", "all")]
    tally = (f"The registry classifies {int(c['classified'])} statements of the paper about the model's behaviour "
             f"({int(c['testable'])} testable); no run of this commit is evaluated here yet: `make paper` then "
             f"`make docs` writes the verdicts.")
    return {"claims:tally": tally, "claims:ledger": _ledger_table(df)}


def blocks(results: Path) -> dict[str, dict[str, str]]:
    """{"claims": docs/claims.md's blocks, "findings": docs/findings.md's, "readme": the README's}."""
    df = read_ledger(results)
    return {
        "claims": {"claims:tally": _sentence(df, False).replace("**", "") + "\n\n" + _tally_table(df),
                   "claims:ledger": _ledger_table(df)},
        "findings": {"findings:tally": _sentence(df, False) + "\n\n" + _tally_table(df),
                     "findings:holds": _list(df, ("holds",)),
                     "findings:fails": _list(df, ("fails",)),
                     "findings:undecided": _list(df, ("undecided", "not run"))},
        "readme": {"findings:tally": "In the last run documented: " + _sentence(df, True)},
    }
