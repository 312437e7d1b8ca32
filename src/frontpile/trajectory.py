"""What one trajectory is: its record of events and profiles, its seed, and what it records.

:class:`Trajectory` is the result of every engine (``exact``, ``stepped``, ``naive``); it is built
from the engines' event record (columns named in :mod:`frontpile.engine.layout`) by
:meth:`Trajectory.from_record`.  :func:`trajectory_seed` is the random stream of trajectory i of a
parameter point, :func:`snapshot_grid` the u values at which a :class:`Record` asks for profiles.
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import pandas as pd

from . import __version__
from .engine.layout import EF_FA, EF_FB, EF_FMAX, EF_FR, EF_SLOPE, EF_U, EI_KIND, EI_NATT, EI_SITE, EI_SPRING, EV_ATTACH, EV_BREAK
from .params import Params

__all__ = ["Record", "Trajectory", "trajectory_seed", "snapshot_grid", "plot_trajectory"]


@dataclasses.dataclass(frozen=True)
class Record:
    """What a trajectory records (a scene that needs peak forces must not pay for profiles).

    profiles_at : u/L values at which the interface force profile is stored
    kymograph : number of profiles on a uniform u grid over [0, u_max] (0 = none)
    """

    profiles_at: tuple[float, ...] = ()
    kymograph: int = 0


def trajectory_seed(p: Params, i: int) -> int:
    """32-bit seed of trajectory i of parameter point p: SeedSequence keyed on (p, i)."""
    h = int.from_bytes(hashlib.sha256(p.canonical().encode()).digest()[:16], "little")
    return int(np.random.SeedSequence(entropy=h, spawn_key=(int(i),)).generate_state(1, dtype=np.uint32)[0])


@dataclasses.dataclass
class Trajectory:
    """One trajectory: the event log (``ev_*``, one entry per break or attachment), the initial state
    (``F0``, ``slope0``, ``n0``), the snapshots and the run's bookkeeping.  F(u) is piecewise linear
    between events (:meth:`polyline`, :meth:`F_at`, :meth:`curve`)."""

    params: Params
    engine: str
    seed: int
    dt: float | None
    u_max: float
    u_end: float
    ev_u: np.ndarray
    ev_kind: np.ndarray
    ev_spring: np.ndarray
    ev_site: np.ndarray
    ev_F_before: np.ndarray
    ev_F_after: np.ndarray
    ev_slope: np.ndarray
    ev_F_reaction: np.ndarray
    ev_f_max: np.ndarray  # largest attached spring force after the event (threshold breaking)
    ev_n_attached: np.ndarray
    F0: float
    slope0: float
    n0: int
    u_phase4: float
    snap_u: np.ndarray
    snap_label: np.ndarray
    snap: np.ndarray  # (n_snap, N, 4): fx, fy (force on the body), attached, site
    n_original: int
    drift: float
    n_refactor: int
    setup_s: float
    wall_s: float
    stop_reason: str = "u_max"

    # -------------------------------------------------------------- construction
    @classmethod
    def from_record(cls, evf, evi, ne, snap_u, snap_label, snap, ns, **fields) -> "Trajectory":
        """The trajectory of the first ``ne`` rows of the event record (evf, evi) and the first ``ns``
        snapshots; ``fields`` are the remaining attributes."""
        return cls(
            ev_u=evf[:ne, EF_U].copy(), ev_kind=evi[:ne, EI_KIND].astype(np.int8), ev_spring=evi[:ne, EI_SPRING].copy(),
            ev_site=evi[:ne, EI_SITE].copy(), ev_F_before=evf[:ne, EF_FB].copy(), ev_F_after=evf[:ne, EF_FA].copy(),
            ev_slope=evf[:ne, EF_SLOPE].copy(), ev_F_reaction=evf[:ne, EF_FR].copy(), ev_f_max=evf[:ne, EF_FMAX].copy(),
            ev_n_attached=evi[:ne, EI_NATT].copy(), snap_u=snap_u[:ns], snap_label=snap_label[:ns], snap=snap[:ns],
            **fields,
        )


    # -------------------------------------------------------------- curves
    def polyline(self):
        """The exact piecewise-linear F(u), n(u) as sample arrays (two samples per event)."""
        m = len(self.ev_u)
        u = np.empty(2 * m + 2)
        F = np.empty(2 * m + 2)
        n = np.empty(2 * m + 2, np.int64)
        u[0], F[0], n[0] = 0.0, self.F0, self.n0
        n_prev = np.concatenate([[self.n0], self.ev_n_attached[:-1]]) if m else np.array([], np.int64)
        u[1:-1:2], F[1:-1:2], n[1:-1:2] = self.ev_u, self.ev_F_before, n_prev
        u[2:-1:2], F[2:-1:2], n[2:-1:2] = self.ev_u, self.ev_F_after, self.ev_n_attached
        last_u = self.ev_u[-1] if m else 0.0
        last_F = self.ev_F_after[-1] if m else self.F0
        last_s = self.ev_slope[-1] if m else self.slope0
        u[-1] = self.u_end
        F[-1] = last_F + last_s * (self.u_end - last_u)
        n[-1] = self.ev_n_attached[-1] if m else self.n0
        return u, F, n

    def F_at(self, ug):
        """F on arbitrary u values (right-continuous: the value just after an event)."""
        ug = np.asarray(ug, float)
        idx = np.searchsorted(self.ev_u, ug, side="right") - 1
        Fa = np.concatenate([[self.F0], self.ev_F_after])
        sl = np.concatenate([[self.slope0], self.ev_slope])
        u0 = np.concatenate([[0.0], self.ev_u])
        nn = np.concatenate([[self.n0], self.ev_n_attached])
        return Fa[idx + 1] + sl[idx + 1] * (ug - u0[idx + 1]), nn[idx + 1]

    def curve(self, du: float | None = None) -> pd.DataFrame:
        """F(u), A(u): ``du=None`` gives the exact polyline (two rows per event); else a u grid."""
        if du is None:
            u, F, n = self.polyline()
        else:
            u = np.arange(0.0, self.u_end + 0.5 * du, du)
            u = u[u <= self.u_end + 1e-9]
            F, n = self.F_at(u)
        import pandas as pd  # lazily: a run that writes no table starts ~1 s sooner without it
        return pd.DataFrame(
            {"u_nm": u, "t_s": u / self.params.V, "F_pN": F, "A_nm": n * self.params.d, "n_attached": n}
        )

    # -------------------------------------------------------------- tables
    def events(self) -> pd.DataFrame:
        import pandas as pd  # lazily: a run that writes no table starts ~1 s sooner without it
        kind = np.where(self.ev_kind == EV_BREAK, "break", "attach")
        return pd.DataFrame(
            {
                "u_nm": self.ev_u, "kind": kind, "spring": self.ev_spring, "site": self.ev_site,
                "F_before_pN": self.ev_F_before, "F_after_pN": self.ev_F_after,
                "F_reaction_pN": self.ev_F_reaction, "f_max_pN": self.ev_f_max, "n_attached": self.ev_n_attached,
            }
        )

    def profiles(self) -> pd.DataFrame:
        """One row per spring per snapshot (force on the body from each spring)."""
        import pandas as pd  # lazily: a run that writes no table starts ~1 s sooner without it
        ns, N = self.snap.shape[:2]
        if ns == 0:
            return pd.DataFrame(columns=["snapshot", "label", "u_nm", "u_over_L", "spring", "x_nm", "fx_pN",
                                         "fy_pN", "f_pN", "attached", "site"])
        s = np.repeat(np.arange(ns), N)
        sp = np.tile(np.arange(N), ns)
        fx = self.snap[:, :, 0].ravel()
        fy = self.snap[:, :, 1].ravel()
        return pd.DataFrame(
            {
                "snapshot": s, "label": np.repeat(self.snap_label, N), "u_nm": np.repeat(self.snap_u, N),
                "u_over_L": np.repeat(self.snap_u / self.params.L, N), "spring": sp, "x_nm": sp * self.params.d,
                "fx_pN": fx, "fy_pN": fy, "f_pN": np.hypot(fx, fy), "attached": self.snap[:, :, 2].ravel() > 0.5,
                "site": self.snap[:, :, 3].ravel().astype(np.int64),
            }
        )

    def window_mean(self, u, values, lo: float) -> float:
        """Mean of a polyline of this trajectory over [lo, u_end] by frontpile.analysis.mean_over_u
        (the one rule for a curve's average); NaN when the window is empty (u_end <= lo)."""
        from .analysis.phase4 import mean_over_u  # lazy: the engine's import does not pull in scipy.stats

        return mean_over_u(u, values, lo, self.u_end) if self.u_end > lo else float("nan")

    def summary(self) -> dict:
        u, F, n = self.polyline()
        lo = 0.5 * self.params.L
        return {
            "F_max_pN": float(F.max()),
            "F_mean_pN": self.window_mean(u, F, lo),
            "A_mean_nm": self.window_mean(u, n * self.params.d, lo),
            "n_breaks": int(np.sum(self.ev_kind == EV_BREAK)),
            "n_attachments": int(np.sum(self.ev_kind == EV_ATTACH)),
            "n_events": int(len(self.ev_u)),
            "u_phase4_nm": float(self.u_phase4),
            "u_end_nm": float(self.u_end),
            "F0T_pN": float(self.params.F0T),
            "setup_s": float(self.setup_s),
            "wall_s": float(self.wall_s),
            "engine": self.engine,
            "seed": int(self.seed),
            "drift": float(self.drift),
            "stop_reason": self.stop_reason,
        }

    def metadata(self) -> dict[str, str]:
        md = {name: str(v) for name, v in self.params.as_dict().items()}
        md.update(engine=self.engine, seed=str(self.seed), dt=str(self.dt), u_max=str(self.u_max),
                  version=__version__, rng_seed=str(trajectory_seed(self.params, self.seed)))
        return md


def snapshot_grid(p: Params, record: Record, u_max: float):
    """The u values (sorted, within [0, u_max]) and labels ("profile", "kymograph") of the snapshots
    ``record`` asks for."""
    us = [(float(f) * p.L, "profile") for f in record.profiles_at]
    if record.kymograph:
        us += [(float(x), "kymograph") for x in np.linspace(0.0, u_max, int(record.kymograph))]
    us = [x for x in us if 0.0 <= x[0] <= u_max * (1 + 1e-12)]
    us.sort(key=lambda x: x[0])
    return np.array([x[0] for x in us], float), np.array([x[1] for x in us], dtype=object)


def plot_trajectory(traj, path: str | os.PathLike, summary: dict | None = None) -> Path:
    """Quick-look figure: F(u) above A(u), Kendall's F_0T dashed; written atomically (.png/.pdf)."""
    import seaborn as sns
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from .io import atomic_path

    path = Path(path)
    curve = traj.curve()
    p = traj.params
    with sns.axes_style("whitegrid"), sns.plotting_context("notebook"):
        fig = Figure(figsize=(7.0, 5.5), layout="constrained")
        FigureCanvasAgg(fig)
        ax_f, ax_a = fig.subplots(2, 1, sharex=True)
        ax_f.plot(curve["u_nm"], curve["F_pN"], lw=1.0, color="C0")
        ax_f.axhline(p.F0T, ls="--", lw=1.0, color="C3", label=f"Kendall $F_{{0T}}$ = {p.F0T:.0f} pN")
        ax_f.set_ylabel("F (pN)")
        u4 = (traj.summary() if summary is None else summary).get("u_phase4_nm")
        if u4 is not None and math.isfinite(u4):
            for ax in (ax_f, ax_a):
                ax.axvline(u4, ls=":", lw=1.0, color="0.4", label="Phase 4 onset" if ax is ax_f else None)
        ax_a.plot(curve["u_nm"], curve["A_nm"], lw=1.0, color="C2")
        fig.legend(loc="outside lower center", ncols=2, frameon=False, fontsize="small")
        ax_a.set_ylabel("A (nm, b = 1 nm)")
        ax_a.set_xlabel("u (nm)")
        fig.suptitle(
            f"{traj.engine}, seed {traj.seed}: L = {p.L:g} nm, H = {p.H:g} nm, k_on0 = {p.k_on0:g} /s, "
            f"V = {p.V:g} nm/s",
            fontsize="small",
        )
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=path.suffix.lstrip(".").lower(), dpi=150)
    return path
