"""Exact kinetics of two problems the simulator must reproduce (reference for ``test_kinetics.py``).

Both assume a rigid body: every spring node sits at ``x_i + u``, ``y = 0``.  Units nm, pN, s.

1. One spring, threshold breaking, re-attachment with the Kramers factor.  After a break at node
   position ``v0`` the node slides over the sites ``s_j = j d`` and attaches with hazard per unit
   grip displacement::

       h(v) = (k_on0 / V) sum_j exp(-(v - j d)^2 / (2 sigma^2)),     sigma^2 = kBT / k

   so the displacement ``D`` from the break to the next attachment has ``P(D > x) = exp(-H(x))``
   with the closed form (one erf per site)::

       H(x) = (k_on0 / V) sigma sqrt(pi / 2) sum_j [erf((v0 + x - j d) / (sigma sqrt 2))
                                                     - erf((v0 - j d) / (sigma sqrt 2))].

   Given an attachment at ``v`` the site is ``j`` with probability ``p_j(v) ~ exp(-(v - j d)^2 /
   (2 sigma^2))``; the offset is ``w = v - j d``.  The spring then breaks when ``w + (u - u_a)``
   reaches ``rho = f_b / k``, at node position ``j d + rho``: every cycle starts from the same phase
   ``rho mod d``, so the cycles ``C = D + rho - w`` are i.i.d. (a renewal process) and the
   attachment count per unit u tends to ``1 / E[C]`` with variance ``Var(C) / E[C]^3`` per unit u.

2. Bell rupture under a constant loading rate ``r = k V``: hazard ``k_off0 exp(f / f_b)`` in time,
   survival ``S(f) = exp(-a (exp(f / f_b) - 1))`` with ``a = k_off0 f_b / (k V)``, mean
   ``int_0^inf S df = f_b e^a E1(a)``.

Everything that is not an erf or E1 is a plain quadrature on a fine grid (Simpson's rule), so the
moments are exact to ~1e-10, far below any statistical tolerance of the tests.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy.integrate import cumulative_simpson, simpson
from scipy.special import erf, exp1


# ----------------------------------------------------------------------------- 1. re-attachment
@dataclasses.dataclass(frozen=True)
class Reattach:
    """A detached spring on a rigid body sliding over open sites ``j d`` (all integers j)."""

    k_on0: float  # 1/s
    V: float  # nm/s
    k: float  # pN/nm
    kBT: float  # pN nm
    d: float  # nm
    v0: float  # node position at the break, nm
    rho: float = math.nan  # breaking extension f_b / k, nm (cycle statistics only)
    energy_factor: float = 0.5  # dU = energy_factor * k g^2 (the model: 1/2)

    @property
    def sigma(self) -> float:
        """Width of the Kramers factor exp(-dU / kBT) as a Gaussian in the gap."""
        return math.sqrt(self.kBT / (2.0 * self.energy_factor * self.k))

    @property
    def per_pass(self) -> float:
        """Integrated hazard of one isolated site pass, (k_on0 / V) sigma sqrt(2 pi)."""
        return self.k_on0 / self.V * self.sigma * math.sqrt(2 * math.pi)

    def x_max(self, tail: float = 45.0) -> float:
        """A displacement beyond which P(D > x) < exp(-tail)."""
        return self.d * (tail / self.per_pass + 3.0) + 10 * self.sigma

    def sites(self, x_hi: float) -> np.ndarray:
        lo = math.floor((self.v0 - 12 * self.sigma) / self.d)
        hi = math.ceil((self.v0 + x_hi + 12 * self.sigma) / self.d)
        return np.arange(lo, hi + 1)

    # hazard and its integral
    def hazard(self, x) -> np.ndarray:
        """h(v0 + x) per nm of grip displacement."""
        x = np.atleast_1d(np.asarray(x, float))
        j = self.sites(max(float(x.max(initial=0.0)), 0.0))
        g = np.exp(-0.5 * ((self.v0 + x[:, None] - j[None, :] * self.d) / self.sigma) ** 2)
        return self.k_on0 / self.V * g.sum(axis=1)

    def H(self, x) -> np.ndarray:
        """Integrated hazard from the break to v0 + x (closed form, erf per site)."""
        x = np.atleast_1d(np.asarray(x, float))
        j = self.sites(max(float(x.max(initial=0.0)), 0.0))
        s2 = self.sigma * math.sqrt(2.0)
        a = erf((self.v0 + x[:, None] - j[None, :] * self.d) / s2)
        b = erf((self.v0 - j * self.d) / s2)
        return self.k_on0 / self.V * self.sigma * math.sqrt(math.pi / 2) * (a - b[None, :]).sum(axis=1)

    def cdf(self, x) -> np.ndarray:
        """P(D <= x), exact."""
        x = np.asarray(x, float)
        out = -np.expm1(-self.H(np.maximum(x, 0.0)))
        return np.where(x < 0, 0.0, out).reshape(x.shape)

    # joint law of (D, site) on a grid
    def grid(self, n: int = 20001):
        """x grid, sites j, joint density f[x, j] = (k_on0 / V) g_j(v0 + x) exp(-H(x))."""
        x = np.linspace(0.0, self.x_max(), n)
        j = self.sites(x[-1])
        g = np.exp(-0.5 * ((self.v0 + x[:, None] - j[None, :] * self.d) / self.sigma) ** 2)
        S = np.exp(-self.H(x))
        return x, j, self.k_on0 / self.V * g * S[:, None]

    def moments(self) -> dict:
        """E[D], E[w], E[C], Var(C) and the mass of the density (1 up to quadrature)."""
        x, j, f = self.grid()
        w = self.v0 + x[:, None] - j[None, :] * self.d
        C = x[:, None] + self.rho - w
        mass = simpson(f.sum(axis=1), x=x)
        ED = simpson((x[:, None] * f).sum(axis=1), x=x)
        EW = simpson((w * f).sum(axis=1), x=x)
        EC = simpson((C * f).sum(axis=1), x=x)
        EC2 = simpson((C * C * f).sum(axis=1), x=x)
        ES = simpson(np.exp(-self.H(x)), x=x)  # E[D] again, as the integral of the survival
        return {"mass": mass, "E_D": ED, "E_D_from_S": ES, "E_w": EW, "E_C": EC, "var_C": EC2 - EC * EC}

    def offset_cdf(self):
        """Marginal CDF of the attachment offset w = v - j d, as a vectorised callable."""
        x, j, f = self.grid()
        G = cumulative_simpson(f, x=x, axis=0, initial=0.0)  # G[:, j] = P(D <= x, site j)
        shift = j * self.d - self.v0

        def F(w):
            w = np.atleast_1d(np.asarray(w, float))
            out = np.zeros_like(w)
            for c in range(len(j)):
                out += np.interp(w + shift[c], x, G[:, c], left=0.0, right=G[-1, c])
            return out

        return F

    def site_probabilities(self, v):
        """p_j(v): probability that an attachment at node position v chooses site j (all sites open)."""
        v = np.atleast_1d(np.asarray(v, float))
        jj = np.arange(-12, 13)[None, :] + np.round(v / self.d)[:, None]
        lw = -0.5 * ((v[:, None] - jj * self.d) / self.sigma) ** 2
        lw -= lw.max(axis=1, keepdims=True)
        p = np.exp(lw)
        p /= p.sum(axis=1, keepdims=True)
        return jj.astype(np.int64), p


def randomised_pit(ref: Reattach, v, j, rng) -> np.ndarray:
    """U = P(J > j | v) + xi P(J = j | v): uniform on (0, 1) iff the sites are chosen by p_j(v).

    Sites ordered by their offset w = v - j d (ascending w = descending j)."""
    jj, p = ref.site_probabilities(v)
    j = np.asarray(j)[:, None]
    above = np.where(jj > j, p, 0.0).sum(axis=1)
    at = np.where(jj == j, p, 0.0).sum(axis=1)
    return above + rng.random(len(at)) * at


# ----------------------------------------------------------------------------- 2. Bell rupture
@dataclasses.dataclass(frozen=True)
class BellRamp:
    """Rupture under a constant loading rate r = k V from zero force (time hazard k_off0 e^{f/f_b})."""

    k_off0: float
    f_b: float
    k: float
    V: float

    @property
    def a(self) -> float:
        return self.k_off0 * self.f_b / (self.k * self.V)

    def survival(self, f) -> np.ndarray:
        f = np.asarray(f, float)
        return np.where(f < 0, 1.0, np.exp(-self.a * np.expm1(np.maximum(f, 0.0) / self.f_b)))

    def cdf(self, f) -> np.ndarray:
        return 1.0 - self.survival(f)

    def mean(self) -> float:
        """Closed form f_b e^a E1(a)."""
        return self.f_b * math.exp(self.a) * float(exp1(self.a))

    def moments_quadrature(self) -> tuple[float, float]:
        """Mean and variance by quadrature of the survival (E f^2 = int 2 f S df)."""
        f_hi = self.f_b * math.log1p(60.0 / self.a)
        f = np.linspace(0.0, f_hi, 200001)
        S = self.survival(f)
        m = simpson(S, x=f)
        m2 = simpson(2 * f * S, x=f)
        return m, m2 - m * m


def stepped_cycle(ref: Reattach, du: float, n_steps: int | None = None) -> dict:
    """The same renewal cycle under the paper's fixed-step scheme (grip step du = V dt, d / du integer).

    The break happens at the first grid point where the extension reaches rho, b = ceil(rho / du) du
    past the site; in the same step and at every later grid point v_n = b + n du (n = 0, 1, ...) the
    detached spring attaches with probability 1 - exp(-h(v_n) du), to site j with probability
    p_j(v_n).  So C = n du + b - w exactly, and its law is a finite sum."""
    b = math.ceil(ref.rho / du * (1 - 1e-12)) * du
    step = dataclasses.replace(ref, v0=b)
    n_steps = n_steps or int(math.ceil(step.x_max() / du))
    n = np.arange(n_steps)
    v = b + n * du
    q = -np.expm1(-step.hazard(n * du) * du)  # attach probability at step n, given none before
    logS = np.concatenate([[0.0], np.cumsum(np.log1p(-q))[:-1]])
    pn = np.exp(logS) * q
    jj, pj = step.site_probabilities(v)
    Ew_n = (pj * (v[:, None] - jj * ref.d)).sum(axis=1)
    Ew2_n = (pj * (v[:, None] - jj * ref.d) ** 2).sum(axis=1)
    x = n * du
    EC = np.sum(pn * (x + b - Ew_n))
    EC2 = np.sum(pn * ((x + b) ** 2 - 2 * (x + b) * Ew_n + Ew2_n))
    return {"mass": pn.sum(), "b": b, "p_n": pn, "E_D": np.sum(pn * x), "E_C": EC, "var_C": EC2 - EC * EC}
