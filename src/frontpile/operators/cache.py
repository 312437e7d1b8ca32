"""The operator cache (a run's operator, built once) and the store's batch sizes.

The exact engine keeps K_A^-1 in one of two stores (:mod:`frontpile.operators.cost_model` picks, once per run):
``dense``, the inverse of the condensed system (:mod:`frontpile.operators.condensed`, updated by
:mod:`frontpile.engine.store.dense`), or ``banded``, the band Cholesky factor of the whole strip
(:mod:`frontpile.operators.band`, updated by :mod:`frontpile.engine.store.banded`); its first inverse or
factor is :mod:`frontpile.engine.store.initial`'s.  A condensed operator is saved in the operator cache
(``FRONTPILE_CACHE``, default ``~/.cache/frontpile``); the last few band operators are kept in memory.
"""

from __future__ import annotations

from ..params import Params, geometry_key
from .condensed import Operator, build_operator, cache_file, default_cache_dir, load_operator

__all__ = ["default_cache_dir", "cache_file", "get_operator", "band_operator", "operator_of", "LARGE_N", "default_n_updates",
           "default_band_updates", "default_check_every"]


# ----------------------------------------------------------------------------- operators
def get_operator(p: Params, path=None, cache: bool = True) -> Operator:
    """The condensed operator of ``p``'s geometry: from ``path``, from the cache, or built (and cached)."""
    if path is not None:
        return load_operator(path, p)
    f = cache_file(p)
    if cache and f.exists():
        try:
            return load_operator(f, p)
        except Exception:  # a corrupt cache entry is rebuilt, never trusted
            pass
    op = build_operator(p)
    if cache:
        try:
            op.save(f)
        except OSError:
            pass
    return op


_BAND_CACHE: dict = {}


def band_operator(p: Params):
    """The banded operator of p's geometry (built in O(N); the last few kept in memory)."""
    from .band import build_band_operator

    key = geometry_key(p)
    op = _BAND_CACHE.get(key)
    if op is None:
        op = build_band_operator(p)
        if len(_BAND_CACHE) > 2:
            _BAND_CACHE.clear()
        _BAND_CACHE[key] = op
    return op


def operator_of(p: Params, store: str):
    """The operator of ``p``'s geometry for a decided ``store`` ("dense": the condensed one, from the
    cache; "banded": the band one)."""
    if store not in ("dense", "banded"):
        raise ValueError(f"store: expected dense or banded (a decided store), got {store!r}")
    return band_operator(p) if store == "banded" else get_operator(p)


# ----------------------------------------------------------------------------- batch sizes
#: interface DOFs from which the exact engine's batch sizes switch to their large-interface values
LARGE_N = 1000


def default_n_updates(n: int) -> int:
    """Stored update terms before a fold, for n interface DOFs. A fold costs ~n^2 per term whatever
    the batch; bigger batches run BLAS faster (markedly so from 48 to 128 terms at n >= 1000),
    while each new term costs O(n m) to form, which only matters for small n."""
    return 48 if n < LARGE_N else 128


def default_band_updates(n: int, w: int) -> int:
    """Stored terms before the band factor is rebuilt (banded store): a rebuild costs ~n w^2 / 2,
    each stored term ~n per later event, so the cheapest batch grows like w (measured best near 2 w)."""
    return max(8, 2 * w)


def default_check_every(n: int) -> int:
    """Events between the periodic residual checks, for n interface DOFs (see frontpile.engine.store.dense):
    each check is two O(n^2) passes over the dense Sc, so large interfaces check less often."""
    return 64 if n < LARGE_N else 256
