"""The two pictures of docs/model.md, drawn from the code: ``python docs/pictures.py`` (``make docs`` runs it).

``docs/img/strip.png``
    The strip on its springs: L, H, d, the grip, the sites, a detached and a re-attached spring, and
    the two couplings (node, patch) side by side.  A schematic: a few springs, not to scale.
``docs/img/trajectory.png``
    F(u) of real trajectories of the thin default (``frontpile.simulate``, seed 0), analysed by
    ``frontpile.analysis`` as the workflow does: (a) without re-attachment (k_on0 = 0), the paper's
    Phases 1-4, its peak F_0 and Kendall's F_0T; (b) with the paper's k_on0 = 3 /s, the peaks
    ``find_peaks_F`` counts with their prominence, the onset of Phase 4, F_s of the trajectory and F_S
    over :data:`N_TRAJ` trajectories (``shear_off``).

Phases 1-3 are read off curve (a) by the paper's words, not computed by the analysis (which uses
Phase 4 alone): Phase 1 ends at the first break, Phase 2 is the stretch whose force stays within
:data:`PLATEAU` of the peak, Phase 3 the fall from there to the onset of Phase 4.

The PNGs carry no time stamp or software version, so drawing them again from the same code gives
the same bytes.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
IMG = HERE / "img"
PICTURES = {"strip": IMG / "strip.png", "trajectory": IMG / "trajectory.png"}
N_TRAJ = 20  # trajectories of panel (b)'s F_S
PLATEAU = 0.05  # Phase 2: F within 5 % of its peak
DPI = 110
PNG_META = {"Software": None}


def _save(fig, path: Path) -> Path:
    from frontpile.io import atomic_path

    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=DPI, metadata=PNG_META)
    return path


# ------------------------------------------------------------------------------- the strip
def _spring(ax, x0, y0, x1, y1, coils=5, amp=0.07, **kw):
    """A zigzag spring from (x0, y0) to (x1, y1)."""
    t = np.linspace(0, 1, 4 * coils + 1)
    zz = np.where(np.arange(t.size) % 2 == 1, amp * np.where(np.arange(t.size) % 4 == 1, 1, -1), 0.0)
    lead = 0.15
    s = lead + (1 - 2 * lead) * t
    x = np.concatenate([[x0], x0 + (x1 - x0) * s, [x1]])
    y = np.concatenate([[y0], y0 + (y1 - y0) * s, [y1]])
    dx, dy = x1 - x0, y1 - y0
    nrm = np.hypot(dx, dy)
    nx, ny = -dy / nrm, dx / nrm
    off = np.concatenate([[0], zz, [0]])
    ax.plot(x + nx * off, y + ny * off, **kw)


def draw_strip(path: Path = PICTURES["strip"]) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    fig = plt.figure(figsize=(10, 5.6))
    ax = fig.add_axes([0.02, 0.37, 0.96, 0.59])
    n = 12  # springs drawn (the thin default has 151)
    d, H, gap = 1.0, 2.2, 0.9  # drawing units: spacing, height, spring length
    Lw = (n - 1) * d
    y0 = 0.0  # the strip's bottom edge
    ax.add_patch(Rectangle((0, y0), Lw, H, facecolor="#dbe7f3", edgecolor="#1f4e79", lw=1.5))
    for x in np.arange(0, Lw + 1e-9, d):  # the Q4 mesh, element size d at r = 1
        ax.plot([x, x], [y0, y0 + H], color="#1f4e79", lw=0.4, alpha=0.5)
    for y in np.arange(y0, y0 + H + 1e-9, H / 2):
        ax.plot([0, Lw], [y, y], color="#1f4e79", lw=0.4, alpha=0.5)
    # substrate and its sites s_j = j d (it has no end)
    ys = y0 - gap
    ax.fill_between([-1.5, Lw + 2.6], ys - 0.35, ys, color="#cccccc", hatch="///", edgecolor="#888888", lw=0)
    ax.plot([-1.5, Lw + 2.6], [ys, ys], color="#555555", lw=1.2)
    sites = np.arange(-1, n + 2) * d
    ax.plot(sites, np.full(sites.size, ys), "o", ms=4, color="#555555", zorder=3)
    # springs: i attached to site i, except two detached ones (their sites free) and one that
    # re-attached to the free site of its detached neighbour (a site holds at most one spring)
    detached, moved = (4, 7), 8
    for i in range(n):
        x = i * d
        if i in detached:
            _spring(ax, x, y0, x + 0.15, y0 - 0.35, coils=2, amp=0.06, color="#c0392b", lw=1.2)
        else:
            xs = x - d if i == moved else x
            _spring(ax, x, y0, xs, ys, color="#2c7a2c" if i == moved else "#333333", lw=1.2)
        ax.plot([x], [y0], "o", ms=4, color="#1f4e79", zorder=4)
    ax.annotate("detached springs (re-attach at the rate k_on)", xy=(detached[0] * d + 0.1, y0 - 0.3),
                xytext=(detached[0] * d - 0.3, ys - 0.75), fontsize=9, color="#c0392b", ha="center",
                arrowprops=dict(arrowstyle="->", color="#c0392b", lw=0.8))
    ax.annotate("", xy=(detached[1] * d + 0.1, y0 - 0.3), xytext=(detached[0] * d + 1.9, ys - 0.6),
                arrowprops=dict(arrowstyle="->", color="#c0392b", lw=0.8))
    ax.annotate("re-attached to a free site", xy=(moved * d - 0.5, ys + 0.45), xytext=(moved * d + 1.2, ys - 0.75),
                fontsize=9, color="#2c7a2c", ha="center", arrowprops=dict(arrowstyle="->", color="#2c7a2c", lw=0.8))
    # the grip: a rigid right edge moved by u = V t
    gx = Lw
    ax.add_patch(Rectangle((gx, y0 - 0.05), 0.28, H + 0.1, facecolor="#555555"))
    ax.annotate("", xy=(gx + 1.45, y0 + H / 2), xytext=(gx + 0.32, y0 + H / 2),
                arrowprops=dict(arrowstyle="-|>", lw=2, color="#555555"))
    ax.text(gx + 0.45, y0 + H / 2 + 0.2, "u = V t", fontsize=10)
    ax.text(gx + 0.4, y0 + H + 0.15, "grip (x = L): clamped, u_y = 0\n(or roller: u_y free)", fontsize=9,
            va="bottom", ha="center")
    ax.text(-0.2, y0 + H + 0.15, "free end (x = 0)", fontsize=9, va="bottom", ha="left")
    # dimensions
    ax.annotate("", xy=(0, y0 + H + 1.05), xytext=(Lw, y0 + H + 1.05), arrowprops=dict(arrowstyle="<->", lw=0.8))
    ax.text(Lw / 2, y0 + H + 1.12, "L  (N = L / d + 1 springs at x_i = i d)", ha="center", va="bottom", fontsize=10)
    ax.annotate("", xy=(-0.55, y0), xytext=(-0.55, y0 + H), arrowprops=dict(arrowstyle="<->", lw=0.8))
    ax.text(-0.65, y0 + H / 2, "H", ha="right", va="center", fontsize=11)
    ax.annotate("", xy=(d, y0 + 0.35), xytext=(2 * d, y0 + 0.35), arrowprops=dict(arrowstyle="<->", lw=0.8))
    ax.text(1.5 * d, y0 + 0.42, "d", ha="center", va="bottom", fontsize=11)
    ax.text(Lw / 2, y0 + H / 2 + 0.1, "linear elastic strip: E, nu, plane stress; Q4 elements of size d / r",
            ha="center", va="center", fontsize=10, color="#1f4e79")
    ax.text(-1.4, ys - 1.35, "rigid substrate: a site (dot) every d, without end", fontsize=9, va="top")
    ax.text(-1.4, ys - 1.8, "springs: stiffness k, zero rest length (drawn long to be seen), break at |f| = f_b",
            fontsize=9, va="top")
    ax.set_xlim(-1.6, Lw + 2.7)
    ax.set_ylim(ys - 2.5, y0 + H + 1.6)
    ax.set_aspect("equal")
    ax.axis("off")
    fig.suptitle("The strip on its springs (schematic: a few springs, not to scale; the thin default has "
                 "151 springs and H = 10 d)", fontsize=10, x=0.02, y=0.995, ha="left")
    for k, (name, text) in enumerate((("node", "coupling=node (default): the spring acts on the mesh node at x_i"),
                                      ("patch", "coupling=patch: it acts on the mean over [x_i - d/2, x_i + d/2]"))):
        bx = fig.add_axes([0.04 + 0.48 * k, 0.01, 0.44, 0.28])
        _coupling(bx, name, text)
    return _save(fig, path)


def _coupling(ax, name: str, text: str):
    from matplotlib.patches import Rectangle

    ax.add_patch(Rectangle((0, 0), 4, 1.0, facecolor="#dbe7f3", edgecolor="#1f4e79", lw=1))
    for x in range(5):
        ax.plot([x, x], [0, 1.0], color="#1f4e79", lw=0.5, alpha=0.6)
        ax.plot([x], [0], "o", ms=4, color="#1f4e79", zorder=4)
    ax.plot([-0.3, 4.3], [-1.0, -1.0], color="#555555", lw=1.2)
    if name == "node":
        _spring(ax, 2, 0, 2, -1.0, color="#333333", lw=1.2)
        ax.plot([2], [0], "o", ms=7, color="#c0392b", zorder=5)
        ax.text(2.1, 0.08, "node x_i", fontsize=8, color="#c0392b", va="bottom")
    else:
        ax.plot([1.5, 2.5], [0, 0], color="#c0392b", lw=4, solid_capstyle="butt", zorder=5)
        for x in (1.5, 2.5):
            ax.plot([x, 2], [-0.02, -0.3], color="#c0392b", lw=0.8)
        _spring(ax, 2, -0.3, 2, -1.0, coils=3, color="#333333", lw=1.2)
        ax.text(2, 0.08, "[x_i - d/2, x_i + d/2]", fontsize=8, color="#c0392b", ha="center", va="bottom")
    ax.set_xlim(-0.4, 4.4)
    ax.set_ylim(-1.3, 1.4)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title(text, fontsize=9)


# ------------------------------------------------------------------------------- F(u)
def _phases(u, F, first_break: float, u4: float):
    """(end of Phase 1, end of Phase 2, onset of Phase 4) of a curve without re-attachment."""
    top = F.max()
    end2 = float(u[F >= (1 - PLATEAU) * top].max())
    return first_break, min(end2, u4), u4


def _trajectories():
    from frontpile import make_params
    from frontpile.analysis import default_prominence, find_peaks_F, shear_off
    from frontpile.operators.cache import get_operator
    from frontpile.simulate import simulate

    out = {}
    for kon in (0.0, 3.0):
        p = make_params({"k_on0": kon})
        op = get_operator(p)  # the thin default runs on the dense store
        seeds = [0] if kon == 0 else range(N_TRAJ)
        trajs = [simulate(p, seed=s, operator=op) for s in seeds]
        prom = default_prominence(p.F0T)
        peaks = []
        for t in trajs:
            u, F, _ = t.polyline()
            peaks.append(find_peaks_F(u, F, prom, t.u_phase4).assign(traj=t.seed))
        import pandas as pd

        allp = pd.concat(peaks, ignore_index=True)
        out[kon] = dict(p=p, traj=trajs[0], peaks=peaks[0], prom=prom,
                        F_S=float(shear_off(allp, rng=0, n_resamples=999)["F_S"]) if kon else float("nan"))
    return out


def draw_trajectory(path: Path = PICTURES["trajectory"]) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    runs = _trajectories()
    fig, (a, b) = plt.subplots(2, 1, figsize=(10, 8.6), gridspec_kw={"height_ratios": [1, 1.35]})
    # (a) no re-attachment: the paper's four phases
    r = runs[0.0]
    t, p = r["traj"], r["p"]
    u, F, _ = t.polyline()
    u1, u2, u4 = _phases(u, F, float(t.ev_u[t.ev_kind == 1].min()), float(t.u_phase4))
    x_end = 1.5 * u4
    keep = u <= x_end
    a.plot(np.append(u[keep], x_end), np.append(F[keep], 0.0), color="#1f4e79", lw=1.4)
    a.axhline(p.F0T, color="0.3", ls="--", lw=1)
    a.text(u1 + 10, p.F0T - 5, f"F_0T = f_b sqrt(E H b / (k d)) = {p.F0T:.1f} pN (Kendall's force)", ha="left",
           va="top", fontsize=9)
    i0 = int(np.argmax(F))
    a.plot([u[i0]], [F[i0]], "v", color="#c0392b", ms=8)
    a.annotate(f"F_0 = {F[i0]:.1f} pN (the peak without re-attachment)", xy=(u[i0], F[i0]),
               xytext=(u[i0] * 0.35, F[i0] + 22), fontsize=9, color="#c0392b",
               arrowprops=dict(arrowstyle="->", color="#c0392b", lw=0.8))
    spans = [(0, u1, "Phase 1"), (u1, u2, "Phase 2"), (u2, u4, None), (u4, x_end, "Phase 4: F = 0")]
    shades = ["#f4f4f4", "#e3ecf5", "#f9e3e1", "#e6f2e6"]
    for (lo, hi, name), c in zip(spans, shades):
        a.axvspan(lo, hi, color=c, zorder=0)
        if name:
            a.text((lo + hi) / 2, 8, name, ha="center", va="bottom", fontsize=9)
    width3 = f"{u4 - u2:.1f} nm wide" if u4 - u2 >= 0.05 else "at one u"
    a.annotate(f"Phase 3 ({width3}): the force falls as the last\nsprings break, here in one avalanche "
               f"at u = {u4:.0f} nm", xy=(u4, 60), xytext=(u4 + 25, 90), fontsize=8.5,
               arrowprops=dict(arrowstyle="->", lw=0.8))
    a.set_xlim(0, x_end)
    a.set_ylim(0, F.max() * 1.35)
    a.set_ylabel("F (pN)")
    a.set_title(f"(a) k_on0 = 0: thin default (L = {p.L:g} nm = {p.L / p.d:g} d, H = {p.H:g} nm), "
                "threshold breaking, seed 0", fontsize=10, loc="left")
    a.set_xlabel("grip displacement u (nm)")
    # (b) the paper's re-attachment rate: peaks, prominence, F_s, F_S
    r = runs[3.0]
    t, p, pk, prom = r["traj"], r["p"], r["peaks"], r["prom"]
    u, F, _ = t.polyline()
    b.plot(u, F, color="#1f4e79", lw=0.9)
    u4 = float(t.u_phase4)
    b.axvspan(u4, u[-1], color="#e6f2e6", zorder=0)
    b.axvline(u4, color="#2c7a2c", lw=1)
    b.text(u4 + 8, 8, f"Phase 4 from u_4 = {u4:.0f} nm: every original spring has broken once", color="#2c7a2c",
           fontsize=9, va="bottom", bbox=dict(facecolor="white", edgecolor="none", alpha=0.8, pad=1))
    b.text(u4 / 2, 8, "Phases 1-3", ha="center", va="bottom", fontsize=9)
    b.axhline(p.F0T, color="0.3", ls="--", lw=1)
    b.text(u[-1], p.F0T + 4, "F_0T", ha="right", va="bottom", fontsize=9)
    in4, out4 = pk[pk["phase4"]], pk[~pk["phase4"]]
    b.vlines(pk["u_peak"], pk["F_peak"] - pk["prominence"], pk["F_peak"], color="#e67e22", lw=1)
    b.plot(out4["u_peak"], out4["F_peak"], "o", ms=4, mfc="none", color="#7f8c8d", label="peak before Phase 4")
    b.plot(in4["u_peak"], in4["F_peak"], "o", ms=4, color="#e67e22", label="Phase-4 peak")
    b.plot([], [], color="#e67e22", lw=1, label=f"its prominence (a peak counts if >= 0.1 F_0T = {prom:.1f} pN)")
    j = in4["F_peak"].idxmax()  # F_s (ties: the first)
    F_s, u_s = float(in4.loc[j, "F_peak"]), float(in4.loc[j, "u_peak"])
    b.plot([u_s], [F_s], "*", ms=14, color="#c0392b", zorder=5, ls="none",
           label=f"F_s = F_P = {F_s:.0f} pN: largest Phase-4 peak (this trajectory)")
    b.axhline(r["F_S"], color="#8e44ad", lw=1.4, label=f"F_S = {r['F_S']:.0f} pN: mean Phase-4 peak of {N_TRAJ} "
              f"trajectories (this one: {in4['F_peak'].mean():.0f} pN)")
    b.set_xlim(0, u[-1])
    b.set_ylim(0, F.max() * 1.4)
    b.set_xlabel("grip displacement u (nm)")
    b.set_ylabel("F (pN)")
    b.legend(loc="upper left", fontsize=8, frameon=True, ncol=2)
    b.set_title(f"(b) k_on0 = {p.k_on0:g} /s (k_on0 d / V = {p.k_on0 * p.d / p.V:g}), the same strip, seed 0, "
                f"to u_max = 1.4 L", fontsize=10, loc="left")
    fig.tight_layout()
    return _save(fig, path)


def draw(which=tuple(PICTURES)) -> list[Path]:
    """Draw the pictures named in ``which`` (default both); return their paths."""
    out = []
    if "strip" in which:
        out.append(draw_strip())
    if "trajectory" in which:
        out.append(draw_trajectory())
    return out


if __name__ == "__main__":
    for f in draw(sys.argv[1:] or tuple(PICTURES)):
        print(f"docs: drew {f.relative_to(HERE.parent)}")
