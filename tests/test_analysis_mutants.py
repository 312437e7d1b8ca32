"""Assertions the analysis tests lacked, each written against a mutant of the analysis modules that
they let through (benchmarks/mutation.py measures the score; docs/testing.md shows it): the
contracts that a plausible bug would break, checked exactly.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from frontpile.analysis import mean_over_u, phase4_onset


# ----------------------------------------------------------------------------- phase4
def test_phase4_onset_of_a_long_log():
    """More events than Python keeps shared small integers for: the length check compares values."""
    n = 300
    ev_u = np.linspace(0.0, 30.0, n)
    kind = np.where(np.arange(n) % 3 == 2, 2, 1)
    spring = np.arange(n) % 7
    first = [ev_u[(kind == 1) & (spring == i)].min() for i in range(7)]
    assert phase4_onset(ev_u, kind, spring, np.arange(7)) == max(first) > ev_u[6]
    with pytest.raises(ValueError, match="same length"):
        phase4_onset(ev_u, kind, spring[:-1], np.arange(7))


def test_curve_refuses_unequal_shapes_and_any_non_finite_value():
    with pytest.raises(ValueError, match="1-D of equal length"):
        mean_over_u([0.0, 1.0, 2.0], [1.0, 2.0])
    with pytest.raises(ValueError, match="1-D of equal length"):
        mean_over_u(np.zeros((2, 2)), np.zeros((2, 2)))
    for u, F in (([0.0, 1.0, 2.0], [1.0, np.nan, 2.0]), ([0.0, np.inf, 2.0], [1.0, 2.0, 3.0])):
        with pytest.raises(ValueError, match="must be finite"):
            mean_over_u(u, F)


def test_an_empty_window_is_nan_without_a_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert np.isnan(mean_over_u([0.0, 1.0, 2.0], [1.0, 3.0, 1.0], 0.5, 0.5))
