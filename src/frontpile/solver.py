"""Which store of K_A^-1 the exact engine uses: ``dense`` (condensed inverse) or ``banded`` (factor).

Both are exact to round-off and give the same trajectory (same seed stream, same events, the same
record and table columns); they differ in cost.  ``auto`` (the default) picks the one with the lower
predicted cost per event, from a cost model whose constants are fitted to the crossover table
(``benchmarks/bench_crossover.py`` measures it; docs/benchmarks.md shows it and what the model predicts):

* dense (:mod:`frontpile.engine.inverse`): an event adds two Sherman-Morrison terms that are folded
  into the dense inverse by dsyrk, ``DENSE_S_PER_NB2 * n_b^2`` seconds (n_b interface DOFs), plus the
  O(n_b) work of the terms, the pools and the bookkeeping, ``POOL_S_PER_NB * n_b``; past
  ``DENSE_BIG_NB`` (the inverse outgrows the caches) a measured power law;
* banded (:mod:`frontpile.engine.banded`): one forward and one back substitution of both components
  over the band factor plus the stored terms and the amortised rebuilds, ``BAND_S_PER_NW * n_f (w + 1)``
  seconds (n_f free DOFs, w the half-bandwidth; the pool work is small beside it and included).

A geometry whose dense store would not fit in memory (``DENSE_BYTES_PER_NB2 * n_b^2`` bytes above
:func:`available_bytes`) runs banded whatever the costs.  Features the banded store cannot serve
(:func:`banded_refusal`) keep ``auto`` on dense; a forced ``banded`` refuses in one line.
"""

from __future__ import annotations

import functools
import math
import os

from .params import ParameterError, Params

__all__ = ["SOLVERS", "STAGES", "choose_solver", "banded_refusal", "predicted_cost", "predicted_memory_mb",
           "system_shape"]

SOLVERS = ("auto", "dense", "banded")
#: the workflow's jobs whose memory :func:`predicted_memory_mb` predicts
STAGES = ("operator", "simulate")

# fitted to the crossover table (benchmarks/bench_crossover.py, rows in benchmarks/crossover.jsonl,
# block bench:crossover of docs/benchmarks.md; CPU ms of the worker, thin strips H = 10 d,
# k_on0 d/V = 0.6, node Q4, cost per event in u = 1000..2000 nm).  Dense: DENSE_S_PER_NB2 n_b^2 +
# POOL_S_PER_NB n_b through the 4000 d cell, checked against the cells below it and against the thin
# default of bench_ab and bench_breakdown; beyond DENSE_BIG_NB (4000 d: the inverse no longer fits any
# cache) the cost grows as n_b^DENSE_BIG_EXP from the 4000 d cell to the 5000 d one.  Banded: the cost
# per n_f (w + 1) of its cells, rounded up.  The block solver:model of docs/benchmarks.md gives what
# these constants predict, and where auto switches to banded.
DENSE_S_PER_NB2 = 3.80e-11
POOL_S_PER_NB = 4.7e-8
DENSE_BIG_NB = 8000
DENSE_BIG_S = 2.811e-3  # measured at n_b = DENSE_BIG_NB (4000 d)
DENSE_BIG_EXP = 2.24  # log(4.633 / 2.811) / log(1.25): 4000 d to 5000 d
BAND_S_PER_NW = 2.5e-9
#: peak bytes of a dense run per n_b^2 (operator build, Sc, the inverse and its rebuild copies)
DENSE_BYTES_PER_NB2 = 77.0

# Memory (peak resident set of one trajectory run from scratch, operator build included: the memory
# columns of the crossover table; thin strips H = 10 d, node Q4): a Python process with numpy,
# scipy, numba and the compiled engine loaded holds ~270 MB (MEM_BASE_MB).  Dense: 508 MB at
# L = 1000 d, 1397 MB at 2000 d (n_b = 4000), 7499 MB at 5000 d (n_b = 10000), i.e. the base plus
# DENSE_BYTES_PER_NB2 n_b^2 (77 bytes: Sc, the inverse, the system matrix and the rebuild copies;
# the condensation's own peak is below it).  Banded: 268 MB at 150 d, 451 MB at 5000 d
# (n_f = 110000, w = 25), 598 MB at 10000 d (n_f = 220000): the base plus BAND_BYTES_PER_NW
# n_f (w + 1) (57-63 bytes measured: the band, its factor and the rebuild copy, the coupling and
# the records).  A request is MEM_MARGIN times the prediction, never below MEM_FLOOR_MB (the fixed
# request the workflow made before, under which every job of the paper's runs fitted); a dense
# operator job also never below the former mesh rule, MEM_MESH_MB + MEM_MB_PER_NODE per mesh node
# (tall strips: the layered condensation works on whole columns; the banded build is an O(N)
# assembly, inside its measured peaks).  SLURM kills a job past its
# request, so every constant errs high.
MEM_BASE_MB = 270.0
BAND_BYTES_PER_NW = 64.0
MEM_MARGIN = 1.3
MEM_FLOOR_MB = 1000
MEM_MESH_MB = 500.0
MEM_MB_PER_NODE = 0.03


def banded_refusal(p: Params, engine: str) -> str | None:
    """Why the banded store cannot run ``p`` on ``engine`` (one line), or None if it can."""
    if engine != "exact":
        return f"engine={engine}: the banded store serves the exact engine only"
    if p.dU != "spring":
        return f"dU={p.dU}: needs entries of the inverse (C_i K_A^-1 C_i^T), which the banded store does not keep"
    return None


@functools.lru_cache(maxsize=64)
def _per_column(H: float, d: float, refine: int, element: str, grading: float, coupling: str, grip: str):
    from .band_operator import build_band_operator
    from .params import make_params

    q = make_params({"L": 4 * d, "H": H, "d": d, "refine": refine, "element": element, "grading": grading,
                     "coupling": coupling, "grip": grip})
    bo = build_band_operator(q)
    n_int = int(len({int(j) for j in bo.cidx[bo.cidx >= 0]}))
    return bo.n_b / 4.0, n_int / 4.0, bo.w


def system_shape(p: Params):
    """(n_b, n_f, w): interface DOFs of the dense store, free DOFs and half-bandwidth of the banded one
    (from a 4 d strip of the same cross-section, so no large mesh is built)."""
    nf_per_d, nb_per_d, w = _per_column(p.H, p.d, p.refine, p.element, p.grading, p.coupling, p.grip)
    nd = p.L / p.d
    return nb_per_d * nd, nf_per_d * nd, w


def predicted_cost(p: Params):
    """Predicted seconds per event (dense, banded) for ``p``."""
    n_b, n_f, w = system_shape(p)
    if n_b <= DENSE_BIG_NB:
        dense = DENSE_S_PER_NB2 * n_b * n_b + POOL_S_PER_NB * n_b
    else:
        dense = DENSE_BIG_S * (n_b / DENSE_BIG_NB) ** DENSE_BIG_EXP
    return dense, BAND_S_PER_NW * n_f * (w + 1)


def available_bytes() -> float:
    """Memory this process may use: FRONTPILE_MEM_BYTES if set, else the machine's physical memory."""
    env = os.environ.get("FRONTPILE_MEM_BYTES")
    if env:
        return float(env)
    try:
        return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return float("inf")


def choose_solver(p: Params, engine: str, solver: str) -> str:
    """The store ("dense" or "banded") that runs ``p`` on ``engine`` for the requested ``solver``."""
    if solver not in SOLVERS:
        raise ParameterError(f"solver: expected one of {', '.join(SOLVERS)}, got {solver!r}")
    why = banded_refusal(p, engine)
    if solver == "banded":
        if why is not None:
            raise ParameterError(f"solver=banded: {why}")
        return "banded"
    if solver == "dense" or why is not None:
        return "dense"
    n_b = system_shape(p)[0]
    if DENSE_BYTES_PER_NB2 * n_b * n_b > available_bytes():
        return "banded"
    dense_s, band_s = predicted_cost(p)
    return "banded" if band_s < dense_s else "dense"


def predicted_memory_mb(p: Params, solver: str, stage: str = "simulate") -> int:
    """Memory (MB) to request for a workflow job of ``p`` run on the ``solver`` store ("dense" or
    "banded"; "auto" is resolved for the exact engine): ``stage`` "operator" (building the operator
    file of that store) or "simulate" (a batch of trajectories).  From the measured peaks above:
    MEM_MARGIN x (MEM_BASE_MB + the store's bytes), at least MEM_FLOOR_MB; monotone in L and H."""
    if stage not in STAGES:
        raise ValueError(f"stage: expected one of {', '.join(STAGES)}, got {stage!r}")
    if solver == "auto":
        solver = choose_solver(p, "exact", "auto")
    if solver not in ("dense", "banded"):
        raise ValueError(f"solver: expected dense, banded or auto, got {solver!r}")
    n_b, n_f, w = system_shape(p)
    store = DENSE_BYTES_PER_NB2 * n_b * n_b if solver == "dense" else BAND_BYTES_PER_NW * n_f * (w + 1)
    mb = max(float(MEM_FLOOR_MB), MEM_MARGIN * (MEM_BASE_MB + store / 1e6))
    if stage == "operator" and solver == "dense":
        nodes = (p.L / p.d * p.refine + 1) * (p.H / p.d * p.refine + 1)
        mb = max(mb, MEM_MESH_MB + MEM_MB_PER_NODE * nodes)
    return int(math.ceil(mb))
