"""Closed forms of the model: Kendall's peel force and the shear-lag length of a thin strip.

Both are for a membrane strip (no shear, no bending) of axial stiffness ``E H b`` on a bed of
springs of stiffness ``k`` every ``d``; the finite-element solid approaches them as ``H / l -> 0``.
"""

from __future__ import annotations

import numpy as np

__all__ = ["kendall_force", "shear_lag_length"]


def kendall_force(f_b: float, E: float, H: float, k: float, d: float, b: float = 1.0) -> float:
    """Kendall's force ``F_0T = f_b sqrt(E H b / (k d))`` (pN for pN, MPa, nm, pN/nm, nm).

    The load of a shear-lag front whose tip spring is at ``f_b``: ``f_b l / d`` with ``l``
    the :func:`shear_lag_length` (for ``l >> d``).

    Examples
    --------
    >>> round(kendall_force(10.0, 5.0, 100.0, 0.3, 10.0), 1)   # the thin default
    129.1
    """
    return float(f_b * np.sqrt(E * H * b / (k * d)))


def shear_lag_length(E: float, H: float, d: float, k: float, b: float = 1.0) -> float:
    """Shear-lag length ``sqrt(E H b d / k)`` of a thin strip on springs of stiffness k every d.

    A membrane (no shear, no bending) strip of axial stiffness ``E H b`` on a bed of stiffness
    ``k / d`` per length obeys ``E H b u'' = (k / d) u``: a loaded front decays as
    ``exp(-s / l)`` with this ``l``.  Kendall's force is ``F_0T = f_b sqrt(E H b / (k d)) =
    f_b l / d``, about the load of such a front with its tip spring at ``f_b`` (for ``l >> d``).

    Examples
    --------
    >>> round(shear_lag_length(5.0, 100.0, 10.0, 0.3), 2)   # the thin default: 12.9 d
    129.1
    """
    return float(np.sqrt(E * H * b * d / k))
