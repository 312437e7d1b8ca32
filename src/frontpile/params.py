"""Model parameters: names, units, defaults (the paper's Extended Data Table 1) and validation.

Units: nm, pN, s; so 1 MPa = 1 pN/nm^2 and k_B T = 4.14 pN nm.

Every parameter has a name, a type and a check; :func:`make_params` builds a validated
:class:`Params` from defaults plus overrides and raises :class:`ParameterError` (one line naming the
culprit) on anything unknown, mistyped or non-physical.  Nothing here imports snakemake.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from typing import Any

__all__ = [
    "ParameterError",
    "ModelStateError",
    "Params",
    "PARAMETERS",
    "make_params",
    "parse_assignment",
    "kendall_force",
    "geometry_key",
]


class ParameterError(ValueError):
    """A parameter is unknown, of the wrong type, or non-physical.  The message names it."""


class ModelStateError(RuntimeError):
    """The model reached a state it cannot solve (e.g. a roller grip with nothing attached)."""


@dataclasses.dataclass(frozen=True)
class Spec:
    name: str
    kind: type
    default: Any
    unit: str
    doc: str
    choices: tuple = ()
    check: str = ""  # "pos", "nonneg", "nu", "int>=1", "grading", "fraction"
    geometry: bool = False  # does it change the condensed operator?


PARAMETERS: dict[str, Spec] = {
    s.name: s
    for s in [
        Spec("L", float, 1500.0, "nm", "strip length (interface size)", check="pos", geometry=True),
        Spec("H", float, 100.0, "nm", "strip height", check="pos", geometry=True),
        Spec("d", float, 10.0, "nm", "spring (and site) spacing", check="pos", geometry=True),
        Spec("E", float, 5.0, "MPa", "Young's modulus (1 MPa = 1 pN/nm^2)", check="pos", geometry=True),
        Spec("nu", float, 0.3, "-", "Poisson's ratio", check="nu", geometry=True),
        Spec("k", float, 0.3, "pN/nm", "spring stiffness", check="pos"),
        Spec("f_b", float, 10.0, "pN", "breaking force (threshold) / force scale (Bell)", check="pos"),
        Spec("k_on0", float, 3.0, "1/s", "re-attachment rate at zero energy", check="nonneg"),
        Spec("k_off0", float, 1.0, "1/s", "Bell breaking rate at zero force", check="nonneg"),
        Spec("V", float, 50.0, "nm/s", "sliding velocity", check="pos"),
        Spec("kBT", float, 4.14, "pN nm", "thermal energy", check="pos"),
        Spec("plane", str, "stress", "", "plane stress or plane strain", ("stress", "strain"), geometry=True),
        Spec("grip", str, "clamped", "", "right-edge grip: clamped (u_y = 0) or roller (u_y free)",
             ("clamped", "roller"), geometry=True),
        Spec("coupling", str, "node", "", "spring acts on a mesh node or on its tributary patch",
             ("node", "patch"), geometry=True),
        Spec("refine", int, 1, "-", "interface refinement r: element size d/r", check="int>=1", geometry=True),
        Spec("element", str, "Q4", "", "finite element", ("Q4", "Q8", "Q9"), geometry=True),
        Spec("grading", float, 1.0, "-", "growth ratio of element height away from the interface (1 = uniform)",
             check="grading", geometry=True),
        Spec("breaking", str, "threshold", "", "deterministic threshold or Bell (random) breaking",
             ("threshold", "bell")),
        Spec("dU", str, "spring", "", "attachment energy: spring | relaxed | total", ("spring", "relaxed", "total")),
        Spec("defects", str, "", "", "missing springs: comma-separated indices, e.g. '3,7,12'"),
        Spec("defect_fraction", float, 0.0, "-", "random fraction of missing springs", check="fraction"),
        Spec("defect_seed", int, 0, "-", "seed of the random defect pattern", check="int>=0"),
        Spec("rate_cutoff", float, 1e-9, "-", "skip attachment pairs whose rate is below this fraction of k_on0",
             check="cutoff"),
    ]
}


@dataclasses.dataclass(frozen=True)
class Params:
    L: float = 1500.0
    H: float = 100.0
    d: float = 10.0
    E: float = 5.0
    nu: float = 0.3
    k: float = 0.3
    f_b: float = 10.0
    k_on0: float = 3.0
    k_off0: float = 1.0
    V: float = 50.0
    kBT: float = 4.14
    plane: str = "stress"
    grip: str = "clamped"
    coupling: str = "node"
    refine: int = 1
    element: str = "Q4"
    grading: float = 1.0
    breaking: str = "threshold"
    dU: str = "spring"
    defects: str = ""
    defect_fraction: float = 0.0
    defect_seed: int = 0
    rate_cutoff: float = 1e-9

    # ------------------------------------------------------------------ derived
    @property
    def n_springs(self) -> int:
        """N = L/d + 1 spring positions (before defects)."""
        return int(round(self.L / self.d)) + 1

    @property
    def F0T(self) -> float:
        """Kendall's prediction f_b sqrt(E H b / (k d)), b = 1 nm."""
        return kendall_force(self)

    def as_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    def canonical(self) -> str:
        """A canonical JSON string: equal parameters give equal strings (1 and 1.0 are one value)."""
        out = {}
        for name, spec in PARAMETERS.items():
            v = getattr(self, name)
            out[name] = _canon_value(v, spec.kind)
        return json.dumps(out, sort_keys=True, separators=(",", ":"))

    def missing_springs(self):
        """Sorted indices of missing springs (explicit list plus random fraction)."""
        import numpy as np

        n = self.n_springs
        idx = set()
        if self.defects.strip():
            idx.update(int(s) for s in self.defects.split(",") if s.strip())
        if self.defect_fraction > 0:
            rng = np.random.default_rng(np.random.SeedSequence([self.defect_seed, n, 0xDEFEC7]))
            m = int(round(self.defect_fraction * n))
            idx.update(int(i) for i in rng.choice(n, size=m, replace=False))
        return np.array(sorted(idx), dtype=np.int64)


def _canon_value(v, kind):
    if kind is float:
        v = float(v)
        return repr(v) if not v.is_integer() else repr(int(v)) if abs(v) < 1e15 else repr(v)
    if kind is int:
        return int(v)
    return str(v)


def kendall_force(p: Params, b: float = 1.0) -> float:
    return p.f_b * math.sqrt(p.E * p.H * b / (p.k * p.d))


def _coerce(spec: Spec, value: Any):
    name = spec.name
    if spec.kind is float:
        if isinstance(value, bool):
            raise ParameterError(f"parameter {name}: expected a number, got {value!r}")
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise ParameterError(f"parameter {name}: expected a number, got {value!r}") from None
        if not math.isfinite(v):
            raise ParameterError(f"parameter {name}: must be finite, got {value!r}")
        return v
    if spec.kind is int:
        if isinstance(value, bool):
            raise ParameterError(f"parameter {name}: expected an integer, got {value!r}")
        if isinstance(value, float):
            if not value.is_integer():
                raise ParameterError(f"parameter {name}: expected an integer, got {value!r}")
            return int(value)
        try:
            return int(str(value).strip())
        except ValueError:
            try:
                f = float(str(value))
            except ValueError:
                raise ParameterError(f"parameter {name}: expected an integer, got {value!r}") from None
            if not f.is_integer():
                raise ParameterError(f"parameter {name}: expected an integer, got {value!r}") from None
            return int(f)
    v = str(value)
    if spec.choices and v not in spec.choices:
        raise ParameterError(f"parameter {name}: expected one of {', '.join(spec.choices)}, got {value!r}")
    return v


def _check(spec: Spec, v):
    name, c = spec.name, spec.check
    if c == "pos" and not v > 0:
        raise ParameterError(f"parameter {name}: must be > 0 ({spec.unit}), got {v!r}")
    if c == "nonneg" and not v >= 0:
        raise ParameterError(f"parameter {name}: must be >= 0 ({spec.unit}), got {v!r}")
    if c == "nu" and not (-1.0 < v < 0.5):
        raise ParameterError(f"parameter {name}: Poisson's ratio must lie in (-1, 0.5), got {v!r}")
    if c == "int>=1" and v < 1:
        raise ParameterError(f"parameter {name}: must be an integer >= 1, got {v!r}")
    if c == "int>=0" and v < 0:
        raise ParameterError(f"parameter {name}: must be an integer >= 0, got {v!r}")
    if c == "grading" and not (1.0 <= v <= 2.0):
        raise ParameterError(f"parameter {name}: element-height growth ratio must lie in [1, 2], got {v!r}")
    if c == "fraction" and not (0.0 <= v < 1.0):
        raise ParameterError(f"parameter {name}: must lie in [0, 1), got {v!r}")
    if c == "cutoff" and not (0.0 < v < 1.0):
        raise ParameterError(f"parameter {name}: must lie in (0, 1), got {v!r}")


def _is_multiple(a: float, b: float) -> bool:
    q = a / b
    return abs(q - round(q)) <= 1e-9 * max(1.0, abs(q)) and round(q) >= 1


def make_params(overrides: dict[str, Any] | None = None, base: Params | None = None) -> Params:
    """Validated parameters: ``base`` (default: the paper's Table 1) with ``overrides`` applied.

    Raises
    ------
    ParameterError
        one line naming the first culprit.

    Examples
    --------
    >>> make_params({"H": 100, "L": 1500}).n_springs
    151
    """
    base = base or Params()
    values = base.as_dict()
    for name, value in (overrides or {}).items():
        if name not in PARAMETERS:
            known = " ".join(PARAMETERS)
            raise ParameterError(f"unknown parameter {name!r} (known: {known})")
        values[name] = _coerce(PARAMETERS[name], value)
    for name, spec in PARAMETERS.items():
        if spec.kind is not str:
            _check(spec, values[name])
        elif spec.choices and values[name] not in spec.choices:
            raise ParameterError(f"parameter {name}: expected one of {', '.join(spec.choices)}, got {values[name]!r}")
    if not _is_multiple(values["L"], values["d"]):
        raise ParameterError(f"parameter L: must be a positive multiple of d = {values['d']:g} nm, got {values['L']:g}")
    if not _is_multiple(values["H"], values["d"] / values["refine"]):
        raise ParameterError(
            f"parameter H: must be a multiple of the interface element size d/refine = "
            f"{values['d'] / values['refine']:g} nm, got {values['H']:g}"
        )
    if values["k"] > 1e6 * values["E"] * 1.0:  # E b with b = 1 nm
        raise ParameterError(
            f"parameter k: {values['k']:g} pN/nm is more than 1e6 times the body's stiffness scale E b = "
            f"{values['E']:g} pN/nm; the interface system cannot be solved to round-off"
        )
    n = int(round(values["L"] / values["d"])) + 1
    if values["defects"].strip():
        try:
            idx = [int(s) for s in values["defects"].split(",") if s.strip()]
        except ValueError:
            raise ParameterError(
                f"parameter defects: expected comma-separated spring indices, got {values['defects']!r}") from None
        bad = [i for i in idx if not 0 <= i < n]
        if bad:
            raise ParameterError(f"parameter defects: spring index {bad[0]} outside 0..{n - 1}")
        values["defects"] = ",".join(str(i) for i in sorted(set(idx)))
    return Params(**values)


def parse_assignment(text: str) -> tuple[str, str]:
    """Split ``NAME=VALUE``; raises ParameterError naming the malformed text."""
    if "=" not in text:
        raise ParameterError(f"--set expects NAME=VALUE, got {text!r}")
    name, value = text.split("=", 1)
    name = name.strip()
    if name not in PARAMETERS:
        raise ParameterError(f"unknown parameter {name!r} (known: {' '.join(PARAMETERS)})")
    return name, value.strip()


def geometry_key(p: Params) -> str:
    """Hash of the parameters that define the condensed operator (mesh, material, grip, coupling)."""
    geo = {n: _canon_value(getattr(p, n), s.kind) for n, s in PARAMETERS.items() if s.geometry}
    return hashlib.sha256(json.dumps(geo, sort_keys=True).encode()).hexdigest()[:16]
