"""Kinetics: the attachment law and every breaking law, each written here and nowhere else.

Attachment.  A detached spring attaches to an open site at rate ``k_on0 exp(-dU / kBT)``
(:func:`attach_rate`), dU the energy the attachment stores (``frontpile.engine.state_of_u.energy_matrix``:
spring, relaxed or total); pairs with dU above the cut-off ``E_cut`` (:func:`energy_cutoff`) are
dropped.  :func:`attach_rates` lists one spring's candidates at one u (stepped, naive); the exact
engine bounds the same law over a window of u (``frontpile.engine.exact``).

Breaking laws.  A law is chosen by its code ``flg[F_LAW]`` (:data:`LAWS` maps ``Params.breaking`` to
it).  What a law supplies to the loops, through the dispatchers below:

``at_threshold(law)``
    whether the law breaks a spring deterministically once its extension reaches ``rho = f_b / k``.
    If so the exact loop takes :func:`break_root` (the u at which an attached spring reaches rho) as
    its next deterministic event; after every event the springs at or above rho break at once, the
    most loaded first (the avalanche, :func:`pending_avalanche`); and no spring attaches beyond rho
    (:func:`attach_gate2`).
``has_break_rate(law, koff)`` and ``break_rate(law, koff, f, f_b)``
    whether the law has a stochastic breaking rate, and that rate at spring force ``f``.  The exact
    loop bounds it over a window by the rate at the window's largest extension (an extension is the
    norm of an affine function of u, so it is convex along the window and largest at an end) and
    thins; the stepped loop breaks with probability :func:`step_probability` per step.
``rate_horizon(law, rho, emax)``
    the longest window of u (``emax``: the largest squared rate of change of an extension) over which
    that bound stays tight.  Bell: the force changes by at most f_b / 2, so the bound is within
    e^(1/2) of the rate.

A new law is one function set (its rate and horizon, or its threshold) and one entry: a code in
:data:`LAWS` and a branch in each dispatcher.
"""

from __future__ import annotations

import math

import numpy as np

from .jit import njit
from .state_of_u import energy_matrix, most_loaded, site_x

LAW_THRESHOLD = 0  # breaks at f_b (deterministic)
LAW_BELL = 1  # breaks at rate k_off0 exp(f / f_b) (Bell)
#: breaking law name (``Params.breaking``) -> code (``flg[F_LAW]``)
LAWS = {"threshold": LAW_THRESHOLD, "bell": LAW_BELL}


def law_code(name: str) -> int:
    """The code of breaking law ``name`` (a key of :data:`LAWS`)."""
    if name not in LAWS:
        raise ValueError(f"breaking: expected one of {', '.join(LAWS)}, got {name!r}")
    return LAWS[name]


# ----------------------------------------------------------------------------- attachment law
def energy_cutoff(p) -> float:
    """Attachment energy beyond which a candidate's rate is below ``rate_cutoff`` k_on0: kBT ln(1/rate_cutoff)."""
    return p.kBT * math.log(1.0 / p.rate_cutoff)


@njit(cache=True, inline="always")
def attach_rate(kon, dU, kBT):
    """Attachment rate of a pair storing energy dU: k_on0 exp(-dU / kBT)."""
    return kon * math.exp(-dU / kBT)


@njit(cache=True, inline="always")
def step_probability(rate, dt):
    """Probability that an event of the given rate happens within one step dt."""
    return 1.0 - math.exp(-rate * dt)


# ----------------------------------------------------------------------------- threshold law
@njit(cache=True, inline="always")
def threshold_root(ecx, ecy, ebx, eby, a, rho):
    """Distance in u until the extension e(u) = ec + eb (u' - u) reaches rho (0 if it is there)."""
    bp = ecx * ebx + ecy * eby
    c = ecx * ecx + ecy * ecy - rho * rho
    return -c / (bp + math.sqrt(bp * bp - a * c)) if c < 0 else 0.0


# ----------------------------------------------------------------------------- Bell law
@njit(cache=True, inline="always")
def bell_rate(koff, f, fb):
    """Bell's breaking rate at spring force f: k_off0 exp(f / f_b)."""
    return koff * math.exp(f / fb)


@njit(cache=True, inline="always")
def bell_horizon(rho, emax):
    """Window over which no extension changes by more than rho / 2 (the force by more than f_b / 2)."""
    return 0.5 * rho / math.sqrt(emax)


# ----------------------------------------------------------------------------- dispatchers
@njit(cache=True, inline="always")
def at_threshold(law):
    """Whether the law breaks at extension f_b / k (root, avalanche, attachment gate)."""
    return law == LAW_THRESHOLD


@njit(cache=True, inline="always")
def break_root(law, ecx, ecy, ebx, eby, a, rho):
    """Distance in u to the law's deterministic break of a spring (inf if none); a = |eb|^2."""
    if law == LAW_THRESHOLD and a > 0.0:
        return threshold_root(ecx, ecy, ebx, eby, a, rho)
    return np.inf


@njit(cache=True, inline="always")
def attach_gate2(law, rho2):
    """Squared extension at and beyond which no spring attaches (inf: no gate)."""
    if law == LAW_THRESHOLD:
        return rho2
    return np.inf


@njit(cache=True, inline="always")
def has_break_rate(law, koff):
    """Whether the law has a (non-zero) stochastic breaking rate."""
    return law == LAW_BELL and koff > 0


@njit(cache=True, inline="always")
def break_rate(law, koff, f, fb):
    """The law's breaking rate at spring force f (0 if it has none)."""
    if law == LAW_BELL:
        return bell_rate(koff, f, fb)
    return 0.0


@njit(cache=True, inline="always")
def rate_horizon(law, rho, emax):
    """Longest window of u over which the law's rate bound stays tight (inf: no rate)."""
    if law == LAW_BELL:
        return bell_horizon(rho, emax)
    return np.inf


# ----------------------------------------------------------------------------- candidates at one u
@njit(cache=True)
def attach_rates(i, u, mode, k, kBT, kon, Ecut, d, off, X, wa, wb, occ, cidx, cval, store, base, Xs, gam, m, js,
                 rs, gmax2=np.inf):
    """Rates of detached spring i to every open site within the cut-off, at u.  Returns the count
    (-1 if js, rs are too short); ``gmax2`` is :func:`attach_gate2`."""
    q00, q01, q11 = energy_matrix(i, mode, k, store, cidx, cval, base, Xs, gam, m)
    lmin = 0.5 * (q00 + q11) - math.sqrt(0.25 * (q00 - q11) ** 2 + q01**2)
    R = math.sqrt(2.0 * Ecut / max(lmin, 1e-300))
    x = X[i] + wa[i, 0] + wb[i, 0] * u
    y = wa[i, 1] + wb[i, 1] * u
    n = 0
    for j in range(int(math.ceil((x - R) / d)), int(math.floor((x + R) / d)) + 1):
        if j + off < 0 or j + off >= occ.shape[0] or occ[j + off] >= 0:
            continue
        if n >= js.shape[0]:
            return -1  # the caller grows js, rs and asks again
        gx = x - site_x(j, d)
        if gx * gx + y * y >= gmax2:  # threshold breaking: never attach beyond f_b / k
            continue
        dU = 0.5 * (q00 * gx * gx + 2 * q01 * gx * y + q11 * y * y)
        if dU > Ecut:
            continue
        js[n] = j
        rs[n] = attach_rate(kon, dU, kBT)
        n += 1
    return n


@njit(cache=True)
def pending_avalanche(att, site, X, wa, wb, d, u, rho2):
    """Threshold laws: the spring that breaks next at u (most loaded at or above f_b), or -1."""
    best, vmax = most_loaded(att, site, X, wa, wb, d, u)
    return best if vmax >= rho2 else -1
