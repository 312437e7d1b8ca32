"""The paper check: the claims ledger and the context rows.

The ledger (:mod:`.claims`: the rule kinds and verdicts; :mod:`.ledger`: evaluation and tally) tests
every statement of the registry ``config/claims.yaml`` on the run's tables.  The context rows below
(config ``paper_check``: the window rule's slopes the figures draw, the local and wide-window slopes,
the static fronts) set summary tables against the paper's numbers without a verdict of their own.

Where things live
-----------------
* **Values**: every paper value, tolerance and scene list is written once, in the config
  (``config/config.yaml``, key ``paper_check``)::

      slope_thin: {kind: slope, scenes: [thin_L], optional_scenes: [thin_L_long], window_d: [50, 300],
                   paper: <the slope>, tolerance: 0.3}
      front_size_thin: {kind: front_size, slope_from: slope_thin, paper: <1 / the slope>, ...}

  ``kind`` names the rule (default: the entry's own name); ``paper`` is the paper's number (or
  its words, for a trend); ``paper_from`` reuses another entry's ``paper``; ``optional_scenes``
  are read whenever the config has them (an overlay's); ``slope_from`` takes another entry's
  scenes, optional scenes and ``window_d`` where the entry sets none (:func:`resolve`); further
  keys are the rule's options (e.g. ``kon_dv``; ``context: true`` makes a slope a context row).

* **The window rule**: a slope of F / F_0T against L / d is fitted over the sizes inside the
  entry's ``window_d`` (``[first, last]`` in L / d, ``null`` open;
  :func:`frontpile.analysis.fit_window`); its note gives the slope over the other windows ending
  at the same size and over the widest window the run holds.  Figures and captions read the same values
  (:func:`paper_value`; captions through ``snakemake.config``).
* **Rules**: one function per kind here, registered with :func:`register`, with a ``needs``
  function that tells from the planned points alone whether the config can feed it.  A new check
  is one function plus one config entry.

Outcomes
--------
:func:`select` (at parse time) splits the configured checks into those to run and those
*skipped*, with the reason (a scene the config does not have, too few points for the rule, e.g.
the quick set's single L per strip for a slope).  :func:`evaluate` runs the others; a rule that
finds its data lacking raises :class:`NotEvaluable` (a row with ``holds = n/a`` and the reason);
any other exception propagates and fails the run.  Intervals are at the config's
``confidence_level``: the trajectory bootstrap of the summary tables, or
``+- z(confidence_level)`` standard errors of a fit.

Table columns (:data:`COLUMNS`): check, quantity, paper, ours, ours_lo, ours_hi, tolerance, rule,
holds (yes / no / context / n/a / skipped), scenes, note.
"""

from . import rules  # noqa: F401  (registers one rule per kind)
from .core import (
                   COLUMNS,
                   REGISTRY,
                   Context,
                   Kind,
                   NotEvaluable,
                   evaluate,
                   kind_of,
                   paper_value,
                   register,
                   resolve,
                   select,
                   skipped_rows,
                   to_markdown,
)

__all__ = ["COLUMNS", "kind_of", "Kind", "NotEvaluable", "Context", "REGISTRY", "register", "paper_value",
           "resolve", "select", "evaluate", "skipped_rows", "to_markdown"]
