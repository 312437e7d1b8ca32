"""Digests of a few fixed trajectories, so that a refactor can prove it changed no bit.

``CASES`` names each trajectory by its parameters, engine and seed; :func:`digest` hashes every array
and scalar a :class:`~frontpile.simulate.Trajectory` carries about the physics (event log, snapshots,
initial state, end point, drift), never timings. ``tests/digests.json`` holds the digests recorded with
the commit it names; ``python tests/digests.py`` re-records them (do that only in a commit that changes
results on purpose, and say why there).
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
STORE = HERE / "digests.json"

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


def record() -> dict:
    commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=HERE, capture_output=True, text=True).stdout.strip()
    out = {"commit": commit, "digests": {name: digest(run_case(name)) for name in CASES}}
    STORE.write_text(json.dumps(out, indent=1) + "\n")
    return out


if __name__ == "__main__":
    print(json.dumps(record(), indent=1))
    sys.exit(0)
