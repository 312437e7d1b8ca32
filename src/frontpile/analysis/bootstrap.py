"""Confidence intervals: the one bootstrap every statistic of the project uses.

Every interval of a summary row (``F_S``, ``F_s``, the means of ``F_max``, ``F_mean``, ``A_mean``,
``u_phase4``) comes from :func:`bootstrap_ci`: ``scipy.stats.bootstrap`` with the BCa method
(:data:`METHOD`) at the configured ``confidence_level``, resampling *trajectories*.  With fewer
than two values the interval is NaN; when the statistic is constant under resampling the interval
collapses to the estimate; if BCa degenerates (non-finite bounds) the percentile interval is used.
A fit's interval (:func:`normal_interval`) is ``estimate +- z stderr`` with ``z`` the normal
quantile of the same ``confidence_level``.

Reproducibility, :func:`point_seed`
    Each summary row draws its resamples from its own generator, seeded by a hash of the base seed
    (config ``analysis.bootstrap_seed``) and the row's identity (scene, point, statistic), so adding
    or removing a point leaves every other row bit-unchanged.
"""

from __future__ import annotations

import hashlib
import json
import warnings

import numpy as np

__all__ = ["METHOD", "bootstrap_ci", "mean_ci", "normal_interval", "z_value", "point_seed"]

#: The bootstrap method of every interval (``scipy.stats.bootstrap``'s name).
METHOD = "BCa"


def bootstrap_ci(data: tuple, statistic, estimate: float, constant: bool, confidence_level: float = 0.95,
                 n_resamples: int = 9999, method: str = METHOD, rng=None) -> tuple[float, float]:
    """Bootstrap interval of ``statistic`` over the paired samples ``data``.

    Parameters
    ----------
    data : tuple of array_like
        One or more equally long samples (resampled together when more than one).
    statistic : callable
        Vectorised statistic ``f(*samples, axis=-1)``.
    estimate : float
        The statistic of the data, returned as both bounds when ``constant``.
    constant : bool
        The statistic cannot change under resampling (all values equal).
    confidence_level : float
        Of the interval, in (0, 1).
    n_resamples : int
        Bootstrap resamples.
    method : str
        ``scipy.stats.bootstrap`` method (default :data:`METHOD`).
    rng : int or numpy.random.Generator, optional
        Seed or generator.

    Returns
    -------
    tuple of float
        ``(lo, hi)``; NaN with fewer than two values.
    """
    n = len(data[0])
    if n < 2:
        return float("nan"), float("nan")
    if constant:
        return estimate, estimate
    from scipy import stats  # here, not at import: scipy.stats costs a simulate job ~0.8 s of start-up

    kwargs = dict(paired=len(data) > 1, vectorized=True, confidence_level=confidence_level,
                  n_resamples=n_resamples, rng=rng)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", stats.DegenerateDataWarning)
        res = stats.bootstrap(data, statistic, method=method, **kwargs)
        lo, hi = res.confidence_interval
        if not (np.isfinite(lo) and np.isfinite(hi)) and method.lower() != "percentile":
            res = stats.bootstrap(data, statistic, method="percentile", **kwargs)
            lo, hi = res.confidence_interval
    return float(lo), float(hi)


def mean_ci(x, confidence_level: float = 0.95, n_resamples: int = 9999, rng=None) -> tuple[float, float, float]:
    """Mean of the finite values of ``x`` and its bootstrap interval (:func:`bootstrap_ci`).

    Returns
    -------
    tuple of float
        ``(mean, lo, hi)``; all NaN without finite values, the bounds NaN with one value.

    Examples
    --------
    >>> mean_ci([2.0, 2.0, 2.0])
    (2.0, 2.0, 2.0)
    """
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return float("nan"), float("nan"), float("nan")
    m = float(x.mean())
    lo, hi = bootstrap_ci((x,), np.mean, m, bool(np.ptp(x) == 0), confidence_level, n_resamples, rng=rng)
    return m, lo, hi


def z_value(confidence_level: float) -> float:
    """Two-sided normal quantile of ``confidence_level`` (1.96 for 0.95).

    >>> round(z_value(0.95), 3)
    1.96
    """
    if not 0 < confidence_level < 1:
        raise ValueError(f"confidence_level must be in (0, 1), got {confidence_level}")
    from scipy import stats

    return float(stats.norm.ppf(0.5 + confidence_level / 2))


def normal_interval(estimate: float, stderr: float, confidence_level: float = 0.95) -> tuple[float, float]:
    """``estimate -+ z stderr`` with ``z = z_value(confidence_level)`` (a fit's interval)."""
    z = z_value(confidence_level)
    return float(estimate - z * stderr), float(estimate + z * stderr)


def point_seed(base_seed: int, *key) -> int:
    """A 63-bit seed from ``base_seed`` and a JSON-able key (e.g. scene, point, statistic).

    The same key always gives the same seed, different keys independent streams.

    >>> point_seed(0, "thin_kon", "k_on0~3") == point_seed(0, "thin_kon", "k_on0~3")
    True
    """
    text = json.dumps([int(base_seed), *key], sort_keys=True, default=str)
    return int.from_bytes(hashlib.sha256(text.encode()).digest()[:8], "little") >> 1
