"""Behaviour unchanged by refactors: a few fixed trajectories are bit-identical to the recorded ones.

The digests are recorded per numerical platform (tests/digests.py): where this machine runs a recorded
platform, or can be forced to one in a subprocess, every digest must match bit for bit; elsewhere the
same trajectories are held to the recorded arrays within round-off. The path taken is printed in the
test summary ("frontpile digests: ...").
"""

import json

import digests
import numpy as np
import pytest
from digests import CASES, differences, digest, load_reference, run_case


@pytest.fixture(scope="session")
def digest_check(request):
    """(path, description, {case: digest}) for this machine, computed once."""
    path, entry, env = digests.plan()
    text = digests.describe(path, entry, env)
    got = {}
    if path == "bit-for-bit (forced)":
        plat, got = digests.digests_in_subprocess(env)
        assert plat == entry["platform"], f"the forced subprocess ran {plat}, not the recorded {entry['platform']}"
    request.config.stash[DIGEST_PATH] = text
    return path, entry, got


DIGEST_PATH = pytest.StashKey[str]()


@pytest.mark.parametrize("name", sorted(CASES))
def test_trajectory_matches_the_recorded_one(name, digest_check):
    path, entry, got = digest_check
    if path == "tolerance":
        bad = differences(digests.arrays(run_case(name)), load_reference()[name])
        assert not bad, f"{name} ({path}): " + "; ".join(bad)
        return
    recorded = entry["digests"]
    assert name in recorded, f"{name}: no recorded digest (run python tests/digests.py --record ...)"
    if path == "bit-for-bit (forced)":
        value = got[name]
    else:
        traj = run_case(name)
        value = digest(traj)
    if value != recorded[name]:
        # say whether it is round-off (a platform factor the fingerprint misses) or a real change
        bad = differences(digests.arrays(run_case(name) if path != "bit-for-bit" else traj),
                          load_reference()[name])
        hint = ("; within the tolerance of the reference arrays, so round-off: a factor of this machine "
                "that digests.platform() does not see" if not bad else "; beyond round-off: " + "; ".join(bad))
        pytest.fail(f"{name} ({path}): trajectory differs from the one recorded{hint}")


def test_digest_sees_a_change():
    """The digest is not blind: one ulp in one event force changes it."""
    t = run_case("exact_deterministic")
    d0 = digest(t)
    t.ev_F_after[len(t.ev_F_after) // 2] = np.nextafter(t.ev_F_after[len(t.ev_F_after) // 2], np.inf)
    assert digest(t) != d0


def test_the_reference_holds_every_case_and_field():
    ref = load_reference()
    assert set(ref) == set(CASES)
    for name, fields in ref.items():
        assert set(fields) == set(digests.FIELDS), name


@pytest.fixture(scope="module")
def deterministic():
    return digests.arrays(run_case("exact_deterministic"))


def test_tolerance_path_accepts_round_off(deterministic):
    """A trajectory perturbed by 1e-12 of its scale (what another BLAS core does) passes."""
    got = {k: v.copy() for k, v in deterministic.items()}
    got["ev_F_after"] = got["ev_F_after"] * (1 + 1e-12)
    assert differences(got, deterministic) == []


@pytest.mark.parametrize("change", ["force_1e-7", "one_spring", "one_event_less", "kind", "nan"])
def test_tolerance_path_sees_a_real_change(deterministic, change):
    """Negative controls: each change a wrong engine could make is caught by the tolerance comparison."""
    got = {k: v.copy() for k, v in deterministic.items()}
    i = len(got["ev_u"]) // 2
    if change == "force_1e-7":
        got["ev_F_after"][i] *= 1 + 1e-7
    elif change == "one_spring":
        got["ev_spring"][i] += 1
    elif change == "one_event_less":
        for f in ("ev_u", "ev_kind", "ev_spring", "ev_site", "ev_F_before", "ev_F_after", "ev_slope",
                  "ev_F_reaction", "ev_f_max", "ev_n_attached"):
            got[f] = np.delete(got[f], i)
    elif change == "kind":
        got["ev_kind"][i] = got["ev_kind"][i] + 1
    elif change == "nan":
        got["ev_F_after"][i] = np.nan
    assert differences(got, deterministic), change


def test_round_off_of_another_core_is_well_inside_the_tolerance():
    """The recorded platforms' trajectories differ by round-off only: the tolerance is not so tight
    that another core would fail it, nor so loose that it is blind (the controls above)."""
    entries = digests.recorded()
    by_cpu: dict[str, list[dict]] = {}
    for e in entries:
        by_cpu.setdefault(json.dumps(e["platform"]["cpu"], sort_keys=True), []).append(e)
    assert any(len(v) >= 2 for v in by_cpu.values()), \
        "record at least two OpenBLAS cores of one machine (python tests/digests.py --record A B)"
    for same_cpu in by_cpu.values():
        plats = [json.dumps(e["platform"], sort_keys=True) for e in same_cpu]
        assert len(set(plats)) == len(plats), "two entries of one platform"
        if len(same_cpu) >= 2:  # two cores of one CPU give different bits (else one entry would do)
            assert same_cpu[0]["digests"] != same_cpu[1]["digests"]


def test_forcing_reproduces_a_core_that_this_cpu_runs():
    """forcing_env names only cores this CPU can run, and never one whose stack differs."""
    here = digests.platform()
    target = {**here, "blas_core": ["Sandybridge"]}
    env = digests.forcing_env(target, here, {"avx"})
    assert env == {"OPENBLAS_CORETYPE": "Sandybridge", "OPENBLAS_NUM_THREADS": str(here["blas_threads"][0])}
    # another CPU (here: other caches) is never forced: its blocking, not only its kernels, differs
    elsewhere = {**target, "cpu": {**here["cpu"], "caches": ["2 Unified 2048K"]}}
    assert digests.forcing_env(elsewhere, here, {"avx"}) is None
    assert digests.forcing_env(target, here, {"sse3"}) is None  # the CPU lacks AVX
    assert digests.forcing_env({**target, "blas_core": ["SkylakeX"]}, here, {"avx", "avx2", "fma"}) is None
    other = {**target, "versions": {**here["versions"], "numpy": "0.0"}}
    assert digests.forcing_env(other, here, {"avx"}) is None
    fewer = {**target, "numpy_simd": []}
    env = digests.forcing_env(fewer, here, {"avx"})
    assert env is not None and env.get("NPY_DISABLE_CPU_FEATURES", "") == " ".join(here["numpy_simd"])
