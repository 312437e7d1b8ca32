"""Behaviour unchanged by refactors: a few fixed trajectories are bit-identical to the recorded ones.

The digests in tests/digests.json were made with the commit named there (``python tests/digests.py``
re-records them). They hold on this project's build (numpy, scipy, numba, OpenBLAS as the venv
installs them): a change of those can move round-off and is a reason to re-record, said in its commit.
"""

import json

import pytest

from digests import CASES, STORE, digest, run_case

RECORDED = json.loads(STORE.read_text())


@pytest.mark.parametrize("name", sorted(CASES))
def test_trajectory_bit_identical(name):
    assert name in RECORDED["digests"], f"{name}: no recorded digest (run python tests/digests.py)"
    got = digest(run_case(name))
    assert got == RECORDED["digests"][name], (
        f"{name}: trajectory differs from the one recorded with {RECORDED['commit'][:10]}"
    )


def test_digest_sees_a_change():
    """The digest is not blind: one ulp in one event force changes it."""
    import numpy as np

    t = run_case("exact_deterministic")
    d0 = digest(t)
    t.ev_F_after[len(t.ev_F_after) // 2] = np.nextafter(t.ev_F_after[len(t.ev_F_after) // 2], np.inf)
    assert digest(t) != d0
