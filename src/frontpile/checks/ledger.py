"""The claims ledger: every registry entry (``config/claims.yaml``) with its verdict on one run, and
the tally.

:func:`load_registry` reads and checks the registry (a bad entry is a one-line error naming it);
:func:`evaluate` gives one row per entry (:data:`COLUMNS`): its rule's measure, interval and verdict
at the threshold, at half and at twice it; ``not run`` where the run lacks the rule's scenes or
tables (an overlay's), ``not testable`` with the entry's reason.  :func:`tally` counts statements
(an entry that ``repeats`` another is one statement: it is listed, not counted), by kind for the
paper's statements and apart for the checks of the inputs and of the model's requirements.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import pandas as pd

from .claims import RULE_KINDS, RULES, VERDICTS, NotRun, decide
from .tables import Tables


def load_kinds() -> dict:
    """Import the modules that register the rules into :data:`frontpile.checks.claims.RULES` (kept out
    of import time: the plan imports checks); the rule kinds import :mod:`.claims`, never this module."""
    from . import kinds_curves, kinds_fronts, kinds_points  # noqa: F401

    return RULES

__all__ = ["COLUMNS", "KINDS", "CLASSES", "load_kinds", "load_registry", "scenes_of", "evaluate", "tally", "to_markdown"]

COLUMNS = ("id", "kind", "class", "where", "quote", "rule", "quantity", "value", "lo", "hi", "test", "threshold",
           "verdict", "verdict_half", "verdict_double", "visible", "data", "repeats", "note")
KINDS = ("number", "trend", "comparison", "shape")
CLASSES = ("paper", "input", "requirement")
REQUIRED = ("id", "quote", "where", "kind", "class", "testable")


def load_registry(path) -> list[dict]:
    """The registry's entries, checked: fields, kinds, classes, unique ids, a known rule or a why_not."""
    import yaml

    path = Path(path)
    doc = yaml.safe_load(path.read_text()) or {}
    entries = doc.get("claims")
    if not isinstance(entries, list):
        raise ValueError(f"{path.name}: no `claims:` list")
    seen = set()
    for i, e in enumerate(entries):
        name = e.get("id", f"entry {i}")
        missing = [k for k in REQUIRED if k not in e]
        if missing:
            raise ValueError(f"{path.name}: {name}: missing {', '.join(missing)}")
        if name in seen:
            raise ValueError(f"{path.name}: {name}: duplicate id")
        seen.add(name)
        if e["kind"] not in KINDS or e["class"] not in CLASSES:
            raise ValueError(f"{path.name}: {name}: kind {e['kind']!r} / class {e['class']!r} not one of "
                             f"{KINDS} / {CLASSES}")
        if e["testable"] and e.get("rule") not in RULE_KINDS:
            raise ValueError(f"{path.name}: {name}: rule {e.get('rule')!r} is not a rule kind "
                             f"(frontpile.checks.claims.RULE_KINDS)")
        if e["testable"] and "threshold" not in e:
            raise ValueError(f"{path.name}: {name}: no threshold")
        if not e["testable"] and not e.get("why_not"):
            raise ValueError(f"{path.name}: {name}: not testable and no why_not")
    return entries


def _walk_scenes(obj, out: set):
    if isinstance(obj, Mapping):
        for k, v in obj.items():
            if k in ("scene", "summary_scene") and isinstance(v, str):
                out.add(v)
            elif k in ("scenes", "optional_scenes") and isinstance(v, list):
                out.update(v)
            elif k != "needs":
                _walk_scenes(v, out)


def scenes_of(entries: Sequence[Mapping]) -> set[str]:
    """Every scene a testable entry's args name."""
    out: set[str] = set()
    for e in entries:
        if e.get("testable"):
            _walk_scenes(e.get("args") or {}, out)
    return out


def _with_optional(t: Tables, args: Mapping) -> dict:
    """The args reading the richest scene this run holds: the last of ``optional_scenes`` present (the
    registry lists them plainest first; each is a superset of ``scene``'s data for the rule: more
    trajectories or more snapshots of the same points), with ``optional_where`` if the entry gives one."""
    args = dict(args)
    opt = [s for s in args.get("optional_scenes") or [] if t.has(s)]
    if opt and "scene" in args:
        args["scene"] = opt[-1]
        if "optional_where" in args:
            args["where"] = args["optional_where"]
    return args


def _row(e: Mapping) -> dict:
    return {"id": e["id"], "kind": e["kind"], "class": e["class"], "where": e["where"], "quote": e["quote"],
            "rule": e.get("rule", ""), "quantity": "", "value": math.nan, "lo": math.nan, "hi": math.nan, "test": "",
            "threshold": e.get("threshold", math.nan), "verdict": "not testable", "verdict_half": "",
            "verdict_double": "", "visible": bool(e.get("visible", False)), "data": e.get("data", "paper"),
            "repeats": e.get("repeats") or "", "note": e.get("why_not", "")}


def evaluate(entries: Sequence[Mapping], t: Tables) -> list[dict]:
    """One row per entry (:data:`COLUMNS`); a rule's error other than NotRun propagates (fails the run)."""
    rows = []
    for e in entries:
        row = _row(e)
        rows.append(row)
        if not e["testable"]:
            continue
        fn = RULES.get(e["rule"])
        if fn is None:
            row.update(verdict="not run", note=f"rule kind {e['rule']} has no implementation yet")
            continue
        try:
            m = fn(t, _with_optional(t, e.get("args") or {}))
        except NotRun as err:
            row.update(verdict="not run", note=str(err))
            continue
        thr = float(e["threshold"])
        lo, hi = m.interval()
        row.update(quantity=m.quantity, value=m.value, lo=lo, hi=hi, test=m.test, verdict=decide(m, thr),
                   verdict_half=decide(m, thr / 2), verdict_double=decide(m, thr * 2),
                   note=m.note + ("" if math.isfinite(lo) else "; no interval (fewer than two trajectories)"))
    return rows


def tally(rows: Sequence[Mapping]) -> pd.DataFrame:
    """Counts per class and kind (repeats listed, not counted): classified, testable and each verdict."""
    df = pd.DataFrame(rows, columns=list(COLUMNS))
    df = df[df["repeats"].astype(str) == ""]
    out = []
    for cls in CLASSES:
        part = df[df["class"] == cls]
        for kind in (*KINDS, "all"):
            k = part if kind == "all" else part[part["kind"] == kind]
            if cls != "paper" and kind != "all":
                continue
            rec = {"class": cls, "kind": kind, "classified": len(k), "testable": int((k["verdict"] != "not testable").sum())}
            rec.update({v: int((k["verdict"] == v).sum()) for v in VERDICTS})
            out.append(rec)
    return pd.DataFrame(out)


def _num(v) -> str:
    if isinstance(v, float):
        return "" if not math.isfinite(v) else f"{v:.3g}"
    return str(v).replace("|", "\\|").replace("\n", " ")


def to_markdown(rows: Sequence[Mapping], confidence_level: float) -> str:
    """The tally, then one line per entry: verdict, measure with its interval, threshold, 0.5x / 2x."""
    tab = tally(rows)
    lines = ["# Paper check: the claims ledger", "",
             f"Statements of the paper (an entry that repeats another is counted once); intervals at "
             f"{confidence_level * 100:g} %.", "",
             "| class | kind | classified | testable | holds | fails | undecided | not run | not testable |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in tab.itertuples(index=False):
        lines.append(f"| {r[0]} | {r[1]} | {r.classified} | {r.testable} | {r.holds} | {r.fails} | {r.undecided} | "
                     f"{r[7]} | {r[8]} |")
    lines += ["", "| id | kind | verdict | measure | value (interval) | test, threshold | at 0.5x / 2x |",
              "|---|---|---|---|---|---|---|"]
    for r in rows:
        val = _num(r["value"]) + (f" ({_num(r['lo'])} to {_num(r['hi'])})" if _num(r["lo"]) else "")
        lines.append(f"| {r['id']} | {r['kind']} | {r['verdict']} | {_num(r['quantity'])} | {val} | "
                     f"{r['test']} {_num(r['threshold'])} | {r['verdict_half']} / {r['verdict_double']} |")
    lines += ["", "Notes:", ""] + [f"- **{r['id']}** ({r['verdict']}): {_num(r['note'])}" for r in rows if r["note"]]
    return "\n".join(lines) + "\n"
