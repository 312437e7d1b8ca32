"""Closed forms of the model: Kendall's peel force (:func:`frontpile.params.kendall_force`, which
``Params.F0T`` is) and the shear-lag length of a thin strip.

Both are for a membrane strip (no shear, no bending) of axial stiffness ``E H b`` on a bed of
springs of stiffness ``k`` every ``d``; the finite-element solid approaches them as ``H / l -> 0``.
"""

from __future__ import annotations

import numpy as np

from ..params import kendall_force

__all__ = ["kendall_force", "shear_lag_length"]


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
