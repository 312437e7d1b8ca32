"""Digests of a few fixed trajectories, so that a refactor can prove it changed no bit, on any machine.

``CASES`` names each trajectory by its parameters, engine and seed; :func:`digest` hashes every array
and scalar a :class:`~frontpile.simulate.Trajectory` carries about the physics (event log, snapshots,
initial state, end point, drift), never timings.

The last bits of a trajectory depend on the numerical platform it ran on, not only on the code:
OpenBLAS picks its kernels by CPU (``Haswell``, ``Sandybridge``, ...) and its blocking by the CPU's
caches and its thread count, numpy dispatches SIMD loops by CPU, glibc's libm picks FMA variants. Two
machines that agree on the BLAS core, SIMD targets and versions can still part in the last bits (seen:
two AMD EPYC hosts, both OpenBLAS ``Haswell`` on 2 threads, parted by up to 1e-12 of the scale in three
cases). So ``tests/digests.json`` records the digests *per platform* (:func:`platform`: the CPU itself
(vendor, family, model, stepping, caches), the BLAS core and thread count, numpy's enabled SIMD
targets, the libm-relevant CPU flags and the versions of the numerical stack), and :func:`plan` decides
how a machine checks them:

``bit-for-bit``
    this process's platform is a recorded one: the digests must match exactly;
``bit-for-bit (forced)``
    a platform recorded on this same CPU can be reproduced by forcing OpenBLAS's core
    (``OPENBLAS_CORETYPE``) and thread count (``OPENBLAS_NUM_THREADS``) and switching numpy's extra
    SIMD targets off (``NPY_DISABLE_CPU_FEATURES``) in a subprocess, whose own platform is verified
    before its digests are compared;
``tolerance``
    neither: the same trajectories are compared with ``tests/digests_reference.npz`` (the arrays of a
    recorded run), integers and strings exactly, floats to :data:`RTOL` of each array's scale. Two BLAS
    cores of one machine differ by about 1e-12 of the scale (measured when recording), so this still
    fails on any real change of the physics.

A new machine therefore takes the tolerance path unless its CPU was recorded: that path is the
portable check, bit for bit the refactor check on a recorded machine. ``FRONTPILE_DIGESTS=tolerance``
forces the last path (to exercise it). ``python tests/digests.py --record Haswell Sandybridge`` adds
this machine: one platform per named OpenBLAS core (each in a subprocess), replacing earlier entries of
the same platform and keeping the others. A commit that changes results on purpose re-records with
``--fresh`` (drops every other machine's entries, which no longer hold, and rewrites the reference
arrays from the first core) and says why.
"""

from __future__ import annotations

import argparse
import hashlib
import io
import json
import os
import platform as _platform
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
STORE = HERE / "digests.json"
REFERENCE = HERE / "digests_reference.npz"

#: tolerance path: floats must agree to this fraction of the array's largest magnitude (at least 1)
RTOL = 1e-9

#: name -> (parameter overrides, simulate() keyword arguments)
CASES: dict[str, tuple[dict, dict]] = {
    "exact_thin": ({"L": 600, "H": 100}, {"engine": "exact", "seed": 3, "record": {"profiles_at": (0.5, 1.0)}}),
    "exact_thick": ({"L": 400, "H": 1000, "k_on0": 6}, {"engine": "exact", "seed": 1}),
    "exact_deterministic": ({"L": 600, "H": 100, "k_on0": 0}, {"engine": "exact", "seed": 0}),
    "stepped": ({"L": 400, "H": 100}, {"engine": "stepped", "seed": 2, "record": {"kymograph": 5}}),
    "bell": ({"L": 400, "H": 100, "breaking": "bell", "k_off0": 1.0}, {"engine": "exact", "seed": 4}),
    "bell_stepped": ({"L": 300, "H": 100, "breaking": "bell"}, {"engine": "stepped", "seed": 5, "dt": 0.02}),
    "patch": ({"L": 400, "H": 100, "coupling": "patch", "refine": 2}, {"engine": "exact", "seed": 6}),
    "defects": ({"L": 600, "H": 100, "defects": "3,7,12", "defect_fraction": 0.1, "defect_seed": 2},
                {"engine": "exact", "seed": 7, "stop_after_peaks": 3}),
    "relaxed_dU": ({"L": 300, "H": 100, "dU": "relaxed"}, {"engine": "exact", "seed": 8}),
    "roller": ({"L": 300, "H": 100, "grip": "roller", "k_on0": 20}, {"engine": "exact", "seed": 9, "u_max": 90.0}),
    "naive": ({"L": 200, "H": 50}, {"engine": "naive", "seed": 10, "dt": 0.05, "u_max": 150.0}),
}

#: Trajectory attributes that are results (everything but timings and bookkeeping of the run)
FIELDS = ("u_end", "ev_u", "ev_kind", "ev_spring", "ev_site", "ev_F_before", "ev_F_after", "ev_slope",
          "ev_F_reaction", "ev_f_max", "ev_n_attached", "F0", "slope0", "n0", "u_phase4", "snap_u", "snap",
          "n_original", "drift", "n_refactor", "stop_reason")

#: /proc/cpuinfo flags an OpenBLAS core's kernels need (a core not listed is never forced)
CORE_NEEDS: dict[str, tuple[str, ...]] = {
    "Prescott": ("sse3",), "Katmai": ("sse3",), "Core2": ("ssse3",), "Nehalem": ("ssse3", "sse4_2"),
    "Sandybridge": ("avx",), "Haswell": ("avx2", "fma"), "Zen": ("avx2", "fma"),
    "SkylakeX": ("avx512f", "avx512cd", "avx512bw", "avx512dq", "avx512vl"),
    "Cooperlake": ("avx512f", "avx512cd", "avx512bw", "avx512dq", "avx512vl", "avx512_bf16"),
}
#: CPU flags that change which libm variant glibc picks (they are part of the platform, never forced)
LIBM_FLAGS = ("fma", "avx2", "avx512f")


# ---------------------------------------------------------------------------------------- running
def run_case(name: str):
    from frontpile import make_params
    from frontpile.simulate import Record, simulate

    over, kw = CASES[name]
    kw = dict(kw)
    if "record" in kw:
        kw["record"] = Record(**kw["record"])
    return simulate(make_params(over), **kw)


def digest(traj) -> str:
    h = hashlib.sha256()
    for f in FIELDS:
        v = getattr(traj, f)
        h.update(f.encode())
        if isinstance(v, np.ndarray):
            a = np.ascontiguousarray(v)
            h.update(str(a.dtype).encode() + str(a.shape).encode() + a.tobytes())
        elif isinstance(v, float):
            h.update(np.float64(v).tobytes())
        else:
            h.update(repr(v).encode())
    return h.hexdigest()


def arrays(traj) -> dict[str, np.ndarray]:
    """The trajectory's result fields as arrays (the tolerance path's reference)."""
    return {f: np.asarray(getattr(traj, f)) for f in FIELDS}


# --------------------------------------------------------------------------------------- platform
def cpu_flags() -> set[str]:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("flags"):
                return set(line.split(":", 1)[1].split())
    except OSError:
        pass
    return set()


def cpu_identity() -> dict:
    """The CPU as OpenBLAS sees it when it sizes its blocks: vendor, family, model, stepping, caches."""
    info: dict = {}
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            key = key.strip()
            if key in ("vendor_id", "cpu family", "model", "model name", "stepping") and key not in info:
                info[key] = value.strip()
    except OSError:
        pass
    caches = []
    for index in sorted(Path("/sys/devices/system/cpu/cpu0/cache").glob("index*")):
        try:
            parts = [(index / f).read_text().strip() for f in ("level", "type", "size")]
        except OSError:
            continue
        caches.append(" ".join(parts))
    info["caches"] = caches
    return info


def platform() -> dict:
    """This process's numerical platform: everything besides the code that moves a trajectory's last bits."""
    import numba
    import scipy
    import scipy.linalg  # noqa: F401  (loads scipy's own OpenBLAS, which the engine calls)
    import threadpoolctl
    from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__

    import frontpile.simulate  # noqa: F401  (every BLAS the engine uses is loaded)

    blas = [i for i in threadpoolctl.threadpool_info() if i.get("user_api") == "blas"]
    flags = cpu_flags()
    return {
        "machine": _platform.machine(),
        "cpu": cpu_identity(),
        "blas_core": sorted({str(i.get("architecture")) for i in blas}),
        "blas_threads": sorted({int(i.get("num_threads", 0)) for i in blas}),
        "blas": sorted({f"{i.get('internal_api')} {i.get('version')}" for i in blas}),
        "numpy_simd": [f for f in __cpu_dispatch__ if __cpu_features__.get(f)],
        "libm_flags": [f for f in LIBM_FLAGS if f in flags],
        "versions": {"numpy": np.__version__, "scipy": scipy.__version__, "numba": numba.__version__},
    }


def recorded() -> list[dict]:
    return json.loads(STORE.read_text())["platforms"]


def forcing_env(target: dict, here: dict, flags: set[str]) -> dict | None:
    """Environment variables under which this machine reproduces platform ``target``, or None."""
    if len(target.get("blas_core", ())) != 1 or len(target.get("blas_threads", ())) != 1:
        return None
    core, threads = target["blas_core"][0], target["blas_threads"][0]
    same = ("machine", "cpu", "blas", "libm_flags", "versions")
    if any(target.get(k) != here[k] for k in same) or core not in CORE_NEEDS:
        return None
    if not set(CORE_NEEDS[core]) <= flags or not set(target["numpy_simd"]) <= set(here["numpy_simd"]):
        return None
    extra = [f for f in here["numpy_simd"] if f not in target["numpy_simd"]]
    env = {"OPENBLAS_CORETYPE": core, "OPENBLAS_NUM_THREADS": str(threads)}
    if extra:
        env["NPY_DISABLE_CPU_FEATURES"] = " ".join(extra)
    return env


def plan() -> tuple[str, dict | None, dict | None]:
    """How this machine checks the digests: (path, recorded platform entry, environment to force).

    ``path`` is ``"bit-for-bit"``, ``"bit-for-bit (forced)"`` or ``"tolerance"`` (module docstring).
    """
    if os.environ.get("FRONTPILE_DIGESTS") == "tolerance":
        return "tolerance", None, None
    here, entries, flags = platform(), recorded(), cpu_flags()
    for e in entries:
        if e["platform"] == here:
            return "bit-for-bit", e, None
    for e in entries:
        env = forcing_env(e["platform"], here, flags)
        if env is not None:
            return "bit-for-bit (forced)", e, env
    return "tolerance", None, None


def describe(path: str, entry: dict | None, env: dict | None) -> str:
    if path == "bit-for-bit":
        return f"bit-for-bit: this process's platform is the recorded one (OpenBLAS core {entry['platform']['blas_core'][0]})"
    if path == "bit-for-bit (forced)":
        forced = " ".join(f"{k}={v}" for k, v in env.items())
        return f"bit-for-bit in a subprocess forced to a recorded platform ({forced})"
    why = ("FRONTPILE_DIGESTS=tolerance" if os.environ.get("FRONTPILE_DIGESTS") == "tolerance"
           else f"no recorded platform can be reproduced here (this CPU: {platform()['cpu'].get('model name', '?')}, "
                f"OpenBLAS {platform()['blas_core']})")
    return (f"tolerance: {why}; "
            f"the trajectories are compared with {REFERENCE.name} to {RTOL:g} of each array's scale")


def digests_in_subprocess(env: dict) -> tuple[dict, dict]:
    """(platform, digests) computed by a fresh interpreter under ``env`` added to this one's."""
    full = {**os.environ, **env}
    full.pop("FRONTPILE_DIGESTS", None)
    res = subprocess.run([sys.executable, str(Path(__file__)), "--compute"], env=full, capture_output=True,
                         text=True, timeout=1800, cwd=HERE)
    if res.returncode != 0:
        raise RuntimeError(f"digest subprocess under {env} failed:\n{res.stderr[-3000:]}")
    out = json.loads(res.stdout.strip().splitlines()[-1])
    return out["platform"], out["digests"]


# --------------------------------------------------------------------------------------- tolerance
def load_reference() -> dict[str, dict[str, np.ndarray]]:
    with np.load(REFERENCE, allow_pickle=False) as z:
        ref: dict[str, dict[str, np.ndarray]] = {}
        for key in z.files:
            name, field = key.split("/", 1)
            ref.setdefault(name, {})[field] = z[key]
    return ref


def differences(got: dict[str, np.ndarray], ref: dict[str, np.ndarray], rtol: float = RTOL) -> list[str]:
    """Where trajectory arrays ``got`` leave the reference: shapes, integers and strings exactly; floats
    to ``rtol`` of the reference array's largest magnitude (at least 1), NaN where the reference has NaN."""
    bad = []
    for f in FIELDS:
        a, b = np.asarray(got[f]), np.asarray(ref[f])
        if a.shape != b.shape:
            bad.append(f"{f}: shape {a.shape} against {b.shape}")
        elif b.dtype.kind == "f" or a.dtype.kind == "f":
            a, b = a.astype(float), b.astype(float)
            if not np.array_equal(np.isnan(a), np.isnan(b)):
                bad.append(f"{f}: NaN at other places")
                continue
            ok = ~np.isnan(b)
            if not ok.any():
                continue
            scale = max(1.0, float(np.max(np.abs(b[ok]))))
            worst = float(np.max(np.abs(a[ok] - b[ok])))
            if worst > rtol * scale:
                bad.append(f"{f}: differs by {worst:.3g} (allowed {rtol * scale:.3g})")
        elif not np.array_equal(a, b):
            n = int(np.sum(a != b)) if a.shape else 1
            bad.append(f"{f}: {n} entries differ")
    return bad


# ---------------------------------------------------------------------------------------- recording
def compute() -> dict:
    return {"platform": platform(), "digests": {name: digest(run_case(name)) for name in sorted(CASES)}}


def record(cores: list[str], fresh: bool = False) -> dict:
    """Record this machine under each OpenBLAS core; ``fresh``: drop every other entry, rewrite the reference."""
    commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=HERE, capture_output=True, text=True).stdout.strip()
    entries = []
    for core in cores:
        plat, dig = digests_in_subprocess({"OPENBLAS_CORETYPE": core})
        if plat["blas_core"] != [core]:
            raise SystemExit(f"OPENBLAS_CORETYPE={core} ran {plat['blas_core']}: not a core this machine runs")
        entries.append({"platform": plat, "commit": commit, "digests": dig})
    if fresh or not REFERENCE.exists():
        env = {**os.environ, "OPENBLAS_CORETYPE": cores[0]}
        subprocess.run([sys.executable, str(Path(__file__)), "--reference"], env=env, check=True, cwd=HERE)
    kept = [] if fresh or not STORE.exists() else recorded()
    # an entry of another machine stays; one of this platform is replaced; one recorded without some
    # field of today's platform (an older fingerprint) can never match again and goes
    kept = [e for e in kept if set(e["platform"]) == set(entries[0]["platform"])
            and all(e["platform"] != n["platform"] for n in entries)]
    out = {"platforms": kept + entries}
    tmp = STORE.with_suffix(".tmp")
    tmp.write_text(json.dumps(out, indent=1) + "\n")
    tmp.replace(STORE)
    return out


def write_reference() -> None:
    buf = io.BytesIO()
    np.savez_compressed(buf, **{f"{n}/{f}": v for n in sorted(CASES) for f, v in arrays(run_case(n)).items()})
    tmp = REFERENCE.with_suffix(".tmp")
    tmp.write_bytes(buf.getvalue())
    tmp.replace(REFERENCE)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--record", nargs="+", metavar="CORE", help="re-record under these OpenBLAS cores")
    g.add_argument("--compute", action="store_true", help="print this process's platform and digests (JSON)")
    g.add_argument("--reference", action="store_true", help="write the tolerance path's reference arrays")
    ap.add_argument("--fresh", action="store_true",
                    help="with --record: results changed on purpose; drop other machines, rewrite the reference")
    a = ap.parse_args()
    if a.compute:
        print(json.dumps(compute()))
    elif a.reference:
        write_reference()
    else:
        print(json.dumps(record(a.record, a.fresh), indent=1))
