"""The claims ledger: the rule kinds a registry entry (``config/claims.yaml``) may name, and the verdicts.

Every entry of the registry is one statement of the paper.  A testable entry names a ``rule`` of
:data:`RULE_KINDS`, the rule's ``args`` and a ``threshold``: the number the paper's word becomes.
A rule reads the run's tables and returns a :class:`Measure`: a statistic with its interval and the
direction the statement asks of it.  :func:`decide` turns a measure and a threshold into one of

* ``holds``: the interval excludes the negation of the statement;
* ``fails``: the interval excludes the statement;
* ``undecided``: neither (more data would decide it);

and the ledger adds ``not run`` (the scenes are not in this run) and ``not testable`` (the entry
says why).  Each row also gives the verdict at 0.5x and 2x the threshold.

Tests (``Measure.test``), with t the threshold and [lo, hi] the interval:

* ``at_least``: statement value >= t; holds if lo >= t, fails if hi < t;
* ``at_most``: statement value <= t; holds if hi <= t, fails if lo > t;
* ``within``: statement |value - 1| <= t (a ratio); holds if [lo, hi] lies inside [1 - t, 1 + t],
  fails if it lies wholly outside.

Args common to every kind: ``scene`` (or ``scenes``), the scene(s) of ``config/config.yaml`` (or of
an overlay) the rule reads; ``where`` (a mapping column -> value selecting the points, e.g.
``{k_on0: 3}``).  Sizes (``L``, windows) are in d; rates as ``k_on0`` in 1/s unless the arg says
``kdv`` (k_on0 d / V).
"""

from __future__ import annotations

#: rule kind -> one line: its args and how its threshold is read.
RULE_KINDS: dict[str, str] = {
    "linear": (
        "args scene, quantity (F_S), lower [L0, L1], upper [L1, L2] (d): the slope of quantity / F_0T "
        "against L / d over the upper window divided by the slope over the lower one, interval by bootstrap "
        "over trajectories at each L; test at_least: 'linear' holds if the ratio's interval lies above "
        "threshold (e.g. 0.7), fails if below; a concave law fails (thin, thick, Bell)"),
    "slope": (
        "args scene, quantity (F_S), window [L0, L1] (d), paper (the slope of quantity / F_0T per L / d): "
        "ours / paper, interval from the trajectory bootstrap; test within: |ratio - 1| <= threshold"),
    "saturates": (
        "args scene, quantity (F_s_mean), where: rise of quantity per decade of k_on0 over the top decade "
        "[k_max / 10, k_max] divided by the rise per decade over the bottom decade [k_min, 10 k_min] "
        "(k_min the smallest k_on0 > 0; values at the ends interpolated in log k), bootstrap interval; "
        "test at_most: holds if the ratio's interval lies below threshold (e.g. 0.5); ln k gives 1: fails"),
    "monotone": (
        "args scene, x (column of the grid, e.g. k_on0, L, V, E), quantity, sign (+1 rises, -1 falls), "
        "where: Kendall's tau of quantity against x over the grid times sign, interval by bootstrap over "
        "trajectories; test at_least: holds if tau's interval lies above threshold (e.g. 0.5)"),
    "compare": (
        "args a {scene, where}, b {scene, where}, quantity, table (summary | fronts | stats): mean of a "
        "over mean of b, interval by bootstrap over trajectories of each; test at_least threshold "
        "(a exceeds b by the factor threshold, e.g. 1.0: a > b) or, with less: true, the ratio b / a"),
    "close": (
        "args a, b, quantity, table (as compare): ratio a / b; test within: |a / b - 1| <= threshold "
        "(e.g. 0.1: 'indistinguishable', 'close to')"),
    "value": (
        "args scene, where, quantity, paper (a number in the quantity's unit; or per_F0T: true for "
        "quantity / F_0T): ours / paper with the trajectory interval; test within |ratio - 1| <= threshold"),
    "exceeds": (
        "args scene, where, quantity, per_F0T (bool): ours (/ F_0T) with its interval; test at_least "
        "threshold (e.g. 'more than three times F_0T': quantity per_F0T, threshold 3)"),
    "fronts_trend": (
        "args scene, where (k_on0 ...), measure (count | density: count per L in units of 1 / (100 d) | "
        "force: force carried per front / F_0T), u_over_L [lo, hi] (the snapshots read), trend (grows | "
        "constant): grows: measure at the largest L over at the smallest, bootstrap over trajectories and "
        "snapshots, test at_least threshold (e.g. 1.5; equal counts fail); constant: test within threshold"),
    "fronts_compare": (
        "args a {scene, where}, b {scene, where}, measure (as fronts_trend, or growth: the count at the "
        "largest L over the smallest), u_over_L: measure of a over b, bootstrap over trajectories of each; "
        "test at_least threshold (or within, with close: true)"),
    "front_size": (
        "args scene (the size-law scene), window [L0, L1] (d), static {scene, where} (a k_on0 = 0 scene "
        "whose interface is long enough), extent (fraction of f_b where the static front ends, e.g. 0.05), "
        "min_margin (d between the front's end and the interface's far end, else undecided): 1 / slope "
        "over the measured static extent; test within threshold"),
    "front_spacing": (
        "args scene, where, u_over_L, static extent as front_size: the smallest gap between neighbouring "
        "fronts over the static front's extent, the least over snapshots; test at_most threshold "
        "(e.g. 1: 'the separation can be smaller than the size of a front'); holds if some snapshot has it"),
    "phases": (
        "args scene, where, part (four | fp_below_peak | phase2_same), b {where} for phase2_same: four: the "
        "number of distinct phases read off F(u) at k_on0 = 0 (rise, peak, drop, plateau at F_P; exact, one "
        "trajectory), test at_least threshold (4); fp_below_peak: F_P / the Phase-2 peak, test at_most "
        "threshold; phase2_same: Phase-2 peak of a over that of b, test within threshold"),
    "contact_area": (
        "args scene, where, part (drops | recovers | tracks_force): from A(u) of Fig. 1b: drops: A at the end "
        "of Phase 3 over A at u = 0, test at_most threshold; recovers: the Phase-4 mean of A over the "
        "Phase-3 minimum, test at_least threshold; tracks_force: Pearson r of A and F over Phase 4, "
        "test at_least threshold"),
    "incremental_slips": (
        "args scene, where: from the kymograph's curves (ED Fig. 5): the share of the force drops between "
        "sampled displacements that are smaller than prominence x F_0T (small slips) during the stick "
        "phases and during the slip phases; test at_least threshold (a share > 0 in both phases: holds)"),
    "rate_equivalence": (
        "args a {scene, where}, b {scene, where} with equal k_on0 d / V: the model makes a velocity "
        "statement one about k_on0 d / V (tests: a simulate() property); F_S of a over b, test within "
        "threshold; also reads a velocity statement as monotone in k_on0 d / V (args x: kdv)"),
    "defects": (
        "args scene, clean {where}, defected {where}, quantity (F_max | F_S), table: the defected points' "
        "mean over the defect-free point's, interval over defect samples and trajectories; test at_most "
        "threshold ('no effect or lower': 1) or, with above: true, at_least ('much higher': e.g. 1.5)"),
    "fronts_value": (
        "args scene, where, u_over_L, measure (count | density | force | force_density | coverage | single), "
        "test (at_least | within), paper (within: the value the measure is divided by): the measure's mean "
        "over the stored profiles, interval by bootstrap over trajectories"),
    "fronts_similar": (
        "args scene, where, u_over_L: in each profile with two or more fronts the coefficient of variation "
        "of the force the fronts carry; mean over profiles (bootstrap over trajectories); test at_most"),
    "general_law": (
        "args scene (profiles), summary_scene (F_S), where, u_over_L: F_S / F_0T over (fronts per profile x "
        "force per front / F_0T) at each size both scenes hold, the size farthest from 1; test within"),
    "load_spread": (
        "args scene, where, u_over_L, bins, level: the share of the interface's bins whose mean spring load "
        "(detached 0) is at least level f_b, mean over profiles; test at_least"),
    "strained_share": (
        "args scene, where, u_over_L, level, test: the share of the interface's springs attached with "
        "f >= level f_b, mean over profiles; test as given (default at_most)"),
    "gaps": (
        "args scene, where, u_over_L, min_run: the share of profiles holding an interior run of at least "
        "min_run detached springs between attached ones; test at_least"),
    "stick_slip": (
        "args scene(s), where, part: present (share of trajectories with a Phase-4 stick-slip peak, the "
        "least over points; at_least) | contrast (a {where} minus b {where}; at_least) | drop_share (mean "
        "Phase-4 slip over the Phase-4 mean force; at_least) | abrupt (not implemented)"),
    "slip_scales": "args scene, where: spread of the Phase-4 force drops of exact curves (not implemented)",
    "cluster_growth": "args scene, where: re-attached clusters that grow into fronts (not implemented)",
}

#: The verdicts of a ledger row.
VERDICTS = ("holds", "fails", "undecided", "not run", "not testable")
#: The tests a rule's :class:`Measure` may ask for.
TESTS = ("at_least", "at_most", "within")

import dataclasses  # noqa: E402
import math  # noqa: E402
from collections.abc import Callable  # noqa: E402


class NotRun(RuntimeError):
    """The data a rule reads are not in this run (its row: ``not run``, with the reason)."""


@dataclasses.dataclass
class Measure:
    """What a rule measured: ``value`` with its interval [``lo``, ``hi``] and the ``test`` the statement
    asks of it (:data:`TESTS`).  ``exact``: the value has no sampling error (one deterministic
    trajectory: no re-attachment under threshold breaking), its interval is the value itself."""

    quantity: str
    value: float
    lo: float = math.nan
    hi: float = math.nan
    test: str = "at_least"
    note: str = ""
    exact: bool = False

    def interval(self) -> tuple[float, float]:
        if self.exact and math.isfinite(self.value):
            return self.value, self.value
        return self.lo, self.hi


def decide(m: Measure, threshold: float) -> str:
    """holds / fails / undecided of measure ``m`` against ``threshold`` (module docstring)."""
    if m.test not in TESTS:
        raise ValueError(f"unknown test {m.test!r} (known: {', '.join(TESTS)})")
    lo, hi = m.interval()
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return "undecided"
    t = float(threshold)
    if m.test == "at_least":
        return "holds" if lo >= t else "fails" if hi < t else "undecided"
    if m.test == "at_most":
        return "holds" if hi <= t else "fails" if lo > t else "undecided"
    a, b = 1 - t, 1 + t
    return "holds" if a <= lo and hi <= b else "fails" if hi < a or lo > b else "undecided"


#: rule kind -> function(tables, args) -> Measure; filled by the kinds modules through :func:`rule`.
RULES: dict[str, Callable] = {}


def rule(kind: str):
    """Decorator: register ``fn(tables, args) -> Measure`` as the rule of ``kind`` (named in RULE_KINDS)."""
    if kind not in RULE_KINDS:
        raise KeyError(f"rule kind {kind!r} has no entry in RULE_KINDS")

    def deco(fn):
        RULES[kind] = fn
        return fn
    return deco
