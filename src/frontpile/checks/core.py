"""The registry of the paper checks, the selection of those a config can feed, their evaluation and
their table (the package docstring, :mod:`frontpile.checks`, tells where everything lives)."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping

import numpy as np
import pandas as pd

__all__ = ["COLUMNS", "NotEvaluable", "Context", "REGISTRY", "register", "paper_value", "resolve", "select",
           "evaluate", "skipped_rows", "to_markdown"]

#: Columns of the check table, in order.
COLUMNS = ("check", "quantity", "paper", "ours", "ours_lo", "ours_hi", "tolerance", "rule", "holds", "scenes",
           "note")


class NotEvaluable(RuntimeError):
    """The check's data lack what its rule needs (reported as a row, not a failure)."""


@dataclasses.dataclass(frozen=True)
class Kind:
    fn: Callable  # (Context) -> None, adds rows
    needs: Callable  # (points: list of param dicts, spec) -> reason or None


#: kind -> :class:`Kind`.
REGISTRY: dict[str, Kind] = {}


def register(kind: str, needs: Callable | None = None):
    """Decorator: register ``fn(ctx)`` as the rule of ``kind``; ``needs(points, spec)`` gives a skip reason."""
    def deco(fn):
        REGISTRY[kind] = Kind(fn, needs or (lambda points, spec: None))
        return fn
    return deco


def kind_of(name: str, spec: Mapping) -> str:
    return spec.get("kind", name)


def paper_value(name: str, checks: Mapping):
    """The paper's value of check ``name`` (following ``paper_from``)."""
    seen = []
    while "paper" not in checks[name]:
        seen.append(name)
        name = checks[name].get("paper_from")
        if name is None or name in seen or name not in checks:
            raise KeyError(f"paper_check.{seen[0]}: no `paper` value (paper_from: {name!r})")
    return checks[name]["paper"]


def resolve(checks: Mapping) -> dict:
    """The checks with ``slope_from`` followed: scenes, optional scenes and window taken from there.

    Raises ``ValueError`` naming the entry when ``slope_from`` names no entry or the entry has no scenes.
    """
    out = {}
    for name, spec in checks.items():
        spec = dict(spec)
        src = spec.get("slope_from")
        if src is not None:
            if src not in checks or src == name:
                raise ValueError(f"config: paper_check.{name}.slope_from: {src!r} is not another paper_check entry")
            base = checks[src]
            spec.setdefault("scenes", list(base.get("scenes") or []))
            if not spec.get("optional_scenes"):
                spec["optional_scenes"] = list(base.get("optional_scenes") or [])
            if "window_d" in base:
                spec.setdefault("window_d", list(base["window_d"]))
        if not spec.get("scenes"):
            raise ValueError(f"config: paper_check.{name}: no scenes (give scenes or slope_from)")
        out[name] = spec
    return out


# ------------------------------------------------------------------------------------ selection
def select(checks: Mapping, scenes: Mapping[str, list]) -> tuple[dict, dict]:
    """Split the configured checks into (to run, skipped: name -> reason).

    Parameters
    ----------
    checks : mapping
        Config ``paper_check``.
    scenes : mapping
        Scene name -> the parameter dicts of its planned points (every scene of the config).

    Returns
    -------
    tuple of dict
        The checks to run (after :func:`resolve`, ``scenes`` holding the optional scenes the
        config has too) and the skipped ones with the reason.

    Raises
    ------
    ValueError
        For an unknown ``kind`` or a missing paper value, naming the entry.
    """
    run, skipped = {}, {}
    resolved = resolve(checks)
    for name, spec in resolved.items():
        kind = kind_of(name, spec)
        if kind not in REGISTRY:
            raise ValueError(f"config: paper_check.{name}: unknown kind {kind!r} (known: {', '.join(REGISTRY)})")
        try:
            paper_value(name, checks)
        except KeyError as e:
            raise ValueError(f"config: {e.args[0]}") from None
        missing = [s for s in spec["scenes"] if s not in scenes]
        if missing:
            skipped[name] = f"scene(s) {', '.join(missing)} not in this config"
            continue
        present = [*spec["scenes"], *(s for s in spec.get("optional_scenes") or []
                                        if s in scenes and s not in spec["scenes"])]
        spec = {**spec, "scenes": present}
        reason = REGISTRY[kind].needs([p for s in present for p in scenes[s]], spec)
        if reason:
            skipped[name] = reason
        else:
            run[name] = spec
    return run, skipped


def _distinct(points, key, where=lambda p: True) -> int:
    return len({p[key] for p in points if where(p)})


def _need(n_min: int, key: str, where=lambda p: True, what: str = ""):
    def needs(points, spec):
        n = _distinct(points, key, where)
        return None if n >= n_min else f"needs {n_min} values of {key}{what}, the config has {n}"
    return needs


def _kdv(p) -> float:
    return p["k_on0"] * p["d"] / p["V"]


def _need_kdv(points, spec):
    if any(np.isclose(_kdv(p), spec.get("kon_dv", 0.6)) for p in points):
        return None
    return f"needs a point with k_on0 d/V = {spec.get('kon_dv', 0.6):g}"


def _need_defects(points, spec):
    clean = any(p["defect_fraction"] == 0 and not str(p["defects"]).strip() for p in points)
    other = any(p["defect_fraction"] > 0 or str(p["defects"]).strip() for p in points)
    return None if clean and other else "needs a defect-free point and one with defects"


_need_k0 = _need(1, "k_on0", lambda p: p["k_on0"] == 0, " equal to 0")


def _window_text(window) -> str:
    lo, hi = window or (None, None)
    return f"{'smallest' if lo is None else f'{lo:g}'}-{'largest' if hi is None else f'{hi:g}'} d"


def _need_window(points, spec):
    from ..analysis import in_window

    window = spec.get("window_d")
    sizes = {p["L"] / p["d"] for p in points}
    n = int(in_window(sorted(sizes), window).sum()) if sizes else 0
    where = f" in the window {_window_text(window)}" if window and any(v is not None for v in window) else ""
    return None if n >= 2 else f"needs 2 values of L{where}, the config has {n}"


# ------------------------------------------------------------------------------------ evaluation
@dataclasses.dataclass
class Context:
    """What a rule sees: its name and config entry, the summary and fronts tables, the CI level."""

    name: str
    spec: Mapping
    checks: Mapping
    summary: pd.DataFrame
    fronts: pd.DataFrame
    confidence_level: float
    rows: list

    @property
    def tol(self) -> float:
        return float(self.spec["tolerance"])

    @property
    def paper(self):
        return paper_value(self.name, self.checks)

    def scene(self) -> pd.DataFrame:
        s = self.summary[self.summary["scene"].isin(self.spec["scenes"])]
        if s.empty:
            raise NotEvaluable(f"no summary rows for scenes {self.spec['scenes']}")
        return s.copy()

    def add(self, quantity, ours, lo=np.nan, hi=np.nan, rule="", holds=None, note=""):
        h = "n/a" if holds is None else holds if isinstance(holds, str) else ("yes" if holds else "no")
        self.rows.append({"check": self.name, "quantity": quantity, "paper": self.paper, "ours": ours,
                          "ours_lo": lo, "ours_hi": hi, "tolerance": self.tol, "rule": rule, "holds": h,
                          "scenes": " ".join(self.spec["scenes"]), "note": note})


def evaluate(checks: Mapping, run: Mapping, summary: pd.DataFrame, fronts: pd.DataFrame,
             confidence_level: float) -> list[dict]:
    """Rows of the checks in ``run`` (a :func:`select` result); exceptions other than NotEvaluable propagate."""
    rows: list[dict] = []
    for name, spec in run.items():
        ctx = Context(name, spec, checks, summary, fronts, confidence_level, rows)
        try:
            REGISTRY[kind_of(name, spec)].fn(ctx)
        except NotEvaluable as e:
            ctx.add("-", np.nan, rule="not evaluable", note=str(e))
    return rows


def skipped_rows(checks: Mapping, skipped: Mapping[str, str]) -> list[dict]:
    """One row per skipped check (holds = skipped, the reason in rule)."""
    resolved = resolve(checks)
    return [{"check": name, "quantity": "-", "paper": paper_value(name, checks), "ours": np.nan, "ours_lo": np.nan,
             "ours_hi": np.nan, "tolerance": checks[name]["tolerance"], "rule": f"skipped: {reason}",
             "holds": "skipped", "scenes": " ".join(resolved[name]["scenes"]), "note": ""}
            for name, reason in skipped.items()]


def _cell(v) -> str:
    if isinstance(v, (float, np.floating)):
        return "" if not np.isfinite(v) else f"{v:.4g}"
    return str(v).replace("|", "\\|")


def to_markdown(rows: list[dict], confidence_level: float) -> str:
    """The check table as Markdown, then the rule and note of every row."""
    lines = [f"| check | quantity | paper | ours ({confidence_level * 100:g} % interval) | tolerance | holds |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        ours = _cell(r["ours"])
        if np.isfinite(r["ours_lo"]) and np.isfinite(r["ours_hi"]):
            ours += f" ({_cell(r['ours_lo'])} to {_cell(r['ours_hi'])})"
        lines.append(f"| {r['check']} | {_cell(r['quantity'])} | {_cell(r['paper'])} | {ours} | "
                     f"{_cell(r['tolerance'])} | {r['holds']} |")
    notes = [f"- **{r['check']}**: {r['rule']}. {r['note']}".rstrip() for r in rows]
    return "# Paper check\n\n" + "\n".join(lines) + "\n\nRules and notes:\n\n" + "\n".join(notes) + "\n"

