"""From simulated trajectories to the paper's quantities, one idea per module.

=================  ==================================================================
module             what it defines
=================  ==================================================================
``phase4``         Phase-4 onset, the exact average of a piecewise-linear curve
``peaks``          stick-slip peaks, per-trajectory statistics, the shear-off force
``bootstrap``      the one confidence-interval method (BCa), per-point seeds, fit CIs
``fronts``         adhesive fronts in a force profile, their tail decay length
``size_effect``    the linear fit of F_S / F_0T against L / d, fit windows, slope tables
``theory``         closed forms: Kendall's force, the shear-lag length
``summary``        a scene's batch tables -> its summary and fronts tables
=================  ==================================================================

Everything works on the exact output of the simulator: per trajectory a piecewise-linear friction
curve ``F(u)`` sampled at its breakpoints (every event contributes two samples at the same ``u``),
plus an event log.  Units: nm, pN.  Each module's docstring states its definitions.
"""

from __future__ import annotations

from .bootstrap import METHOD, bootstrap_ci, mean_ci, normal_interval, point_seed, z_value
from .fronts import EDGE_SPRINGS, FRONT_COLUMNS, TAIL_GAP, count_fronts, find_fronts, front_decay_length
from .peaks import PEAK_COLUMNS, default_prominence, find_peaks_F, phase4_peak_summary, shear_off, trajectory_stats
from .phase4 import mean_over_u, phase4_onset
from .size_effect import (
                          SLOPE_COLUMNS,
                          SLOPE_STATISTICS,
                          SPLIT,
                          WINDOW_COLUMNS,
                          fit_shear_off_vs_L,
                          fit_window,
                          in_window,
                          series_groups,
                          slope_table,
                          window_slopes,
)
from .summary import CENSUS_COLUMNS, front_census, fronts_table, summary_table
from .theory import kendall_force, shear_lag_length

__all__ = [
    "PEAK_COLUMNS",
    "FRONT_COLUMNS",
    "METHOD",
    "phase4_onset",
    "mean_over_u",
    "default_prominence",
    "find_peaks_F",
    "trajectory_stats",
    "phase4_peak_summary",
    "shear_off",
    "bootstrap_ci",
    "mean_ci",
    "normal_interval",
    "z_value",
    "point_seed",
    "find_fronts",
    "TAIL_GAP",
    "EDGE_SPRINGS",
    "count_fronts",
    "front_decay_length",
    "fit_shear_off_vs_L",
    "fit_window",
    "in_window",
    "window_slopes",
    "WINDOW_COLUMNS",
    "SPLIT",
    "SLOPE_STATISTICS",
    "SLOPE_COLUMNS",
    "series_groups",
    "slope_table",
    "fronts_table",
    "summary_table",
    "front_census",
    "CENSUS_COLUMNS",
    "kendall_force",
    "shear_lag_length",
]
