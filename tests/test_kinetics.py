"""Stochastic kinetics of the engines against exact results (fixed seeds).

A rigid body (E huge, H = d) moves every spring node exactly with the grip, so two problems have
exact laws (derived in ``kinetics_reference.py``):

1. one spring, threshold breaking, re-attachment with the Kramers factor: the displacement from a
   break to the next attachment, the attachment offset, and the renewal rate of the cycles;
2. Bell rupture of identically loaded springs under a constant loading rate.

Each statistical check comes with a negative control: the same statistic against a wrong model
must reject it, so the checks can fail.
"""

from __future__ import annotations

import dataclasses
import math

import kinetics_reference as kref
import numpy as np
import pytest
from scipy import stats

from frontpile import make_params
from frontpile.params import PARAMETERS
from frontpile.simulate import Record, simulate

P_OK = 0.01  # a correct model must not be rejected at this level
P_WRONG = 1e-3  # a wrong model must be rejected at this level

# ----------------------------------------------------------------------------- 1. one spring
# N = 2 springs at x = 0 and x = d; the grip-corner spring (1) is removed: one spring, one node.
# k_on0 = 3 /s: one isolated site pass attaches with probability 1 - exp(-(k_on0/V) sigma sqrt(2 pi)) = 0.43.
SINGLE = {"L": 10, "H": 10, "d": 10, "E": 1e7, "defects": "1", "k_on0": 3.0, "breaking": "threshold"}
SINGLE_SEEDS = (0, 1, 2)
U_LONG = 1e6  # nm: ~19 000 break/attach cycles per trajectory
X0 = 0.0  # position of the one spring (spring 0)


def single_params():
    return make_params(SINGLE)


def reattach_reference(p):
    rho = p.f_b / p.k
    return kref.Reattach(k_on0=p.k_on0, V=p.V, k=p.k, kBT=p.kBT, d=p.d, v0=rho, rho=rho)


def cycles(traj):
    """Break/attach pairs of the single spring (events must alternate, starting with a break)."""
    p = traj.params
    ev = traj.events()
    assert (ev.spring == 0).all()
    kinds = ev.kind.to_numpy()
    assert kinds[0] == "break"
    assert (kinds[0::2] == "break").all() and (kinds[1::2] == "attach").all()
    b, a = ev.iloc[0::2], ev.iloc[1::2]
    n = len(a)
    u_b, u_a, j = b.u_nm.to_numpy(), a.u_nm.to_numpy(), a.site.to_numpy()
    return {
        "u_b": u_b, "site_b": b.site.to_numpy(), "F_break": b.F_before_pN.to_numpy(),
        "F_after_break": b.F_after_pN.to_numpy(),
        "u_a": u_a, "site_a": j, "F_attach": a.F_after_pN.to_numpy(), "F_before_attach": a.F_before_pN.to_numpy(),
        "D": u_a - u_b[:n],  # grip (= node) displacement from a break to the next attachment
        "w": X0 + u_a - j * p.d,  # rigid node position x_0 + u minus the chosen site
        "C": np.diff(u_b),  # complete break-to-break cycles
        "U": traj.u_end - u_b[0],  # displacement observed since the first break
    }


@pytest.fixture(scope="module")
def single_exact():
    p = single_params()
    return [cycles(simulate(p, engine="exact", seed=s, u_max=U_LONG)) for s in SINGLE_SEEDS]


@pytest.fixture(scope="module")
def single_reference():
    ref = reattach_reference(single_params())
    return ref, ref.moments()


def pooled(cyc, key):
    return np.concatenate([c[key] for c in cyc])


def test_reference_is_self_consistent(single_reference):
    """The closed form H (erf sums) agrees with quadrature of the hazard; the joint density has mass 1."""
    from scipy.integrate import quad

    ref, m = single_reference
    for x in (0.7, 5.0, 23.0, 61.0):
        num, _ = quad(lambda t: ref.hazard(t)[0], 0.0, x, limit=200, epsabs=1e-13)
        assert ref.H(x)[0] == pytest.approx(num, rel=1e-10)
    assert m["mass"] == pytest.approx(1.0, abs=1e-8)
    assert m["E_D"] == pytest.approx(m["E_D_from_S"], rel=1e-8)
    assert float(ref.cdf(ref.x_max())) == pytest.approx(1.0, abs=1e-15)
    assert 0.3 < -math.expm1(-ref.per_pass) < 0.6  # a site pass attaches with probability ~0.43
    # the site choice given v is a normalised distribution
    jj, pj = ref.site_probabilities(np.array([0.0, 3.3, 5.0, 107.2]))
    np.testing.assert_allclose(pj.sum(axis=1), 1.0, rtol=1e-14)


def test_single_spring_is_rigid_and_breaks_at_threshold(single_exact):
    """Rigid body: every force is k (x_0 + u - s_j); a break happens exactly at |f| = f_b."""
    p = single_params()
    rho = p.f_b / p.k
    for c in single_exact:
        n = len(c["u_a"])
        # attached force = k (node - site) for a rigid node at x_0 + u = u (to 1e-6 relative; the
        # force is a difference F_after - F_before of forces ~ f_b, so its round-off is ~1e-12 f_b)
        np.testing.assert_allclose(c["F_attach"], p.k * c["w"], rtol=1e-6, atol=1e-10 * p.f_b)
        # the spring breaks from the site it attached to, when its force (= k times its extension
        # as the simulator sees it) reaches f_b, to 1e-9 ...
        np.testing.assert_array_equal(c["site_b"][1 : n + 1], c["site_a"][: len(c["site_b"]) - 1])
        np.testing.assert_allclose(c["F_break"], p.f_b, rtol=1e-9)
        # ... at grip displacement s_j + f_b / k (rigid body: 1e-6)
        np.testing.assert_allclose(c["u_b"] - c["site_b"] * p.d, rho, rtol=1e-6)
        # a free body carries no force; nothing attached before an attachment
        np.testing.assert_array_equal(c["F_after_break"], 0.0)
        np.testing.assert_array_equal(c["F_before_attach"], 0.0)
        assert c["site_b"][0] == 0 and c["u_b"][0] == pytest.approx(rho, rel=1e-6)


def test_gap_to_reattachment_exact_engine(single_exact, single_reference):
    """KS of the break-to-attachment displacement D against the exact CDF 1 - exp(-H(x))."""
    ref, _ = single_reference
    D = pooled(single_exact, "D")
    assert len(D) > 50_000
    p_seed = [stats.kstest(c["D"], ref.cdf).pvalue for c in single_exact]
    p_all = stats.kstest(D, ref.cdf).pvalue
    print(f"KS D (exact engine): per seed {np.round(p_seed, 3)}, pooled {p_all:.3f}, n = {len(D)}")
    assert p_all > P_OK
    # negative controls: k_on0 doubled, the factor 1/2 dropped from dU, and the Kramers factor
    # replaced by its average over a period (a site-blind constant hazard with the same mean)
    wrong = {
        "k_on0 x2": dataclasses.replace(ref, k_on0=2 * ref.k_on0).cdf,
        "k_on0 x1.1": dataclasses.replace(ref, k_on0=1.1 * ref.k_on0).cdf,
        "dU = k g^2": dataclasses.replace(ref, energy_factor=1.0).cdf,
        "no site dependence": lambda x: -np.expm1(-ref.per_pass / ref.d * np.maximum(x, 0.0)),
    }
    for name, cdf in wrong.items():
        pw = stats.kstest(D, cdf).pvalue
        print(f"  negative control {name}: KS p = {pw:.2e}")
        assert pw < P_WRONG, name


def test_attachment_rate_renewal_exact_engine(single_exact, single_reference):
    """Attachments per unit u -> 1 / E[C] (renewal theorem), within 3 standard errors."""
    _, m = single_reference
    rate0 = 1.0 / m["E_C"]
    n_att = sum(len(c["u_a"]) for c in single_exact)
    U = sum(c["U"] for c in single_exact)
    se = math.sqrt(m["var_C"] / m["E_C"] ** 3 / U)
    z = (n_att / U - rate0) / se
    print(f"attachments per nm: {n_att / U:.6f} vs renewal {rate0:.6f} (z = {z:+.2f})")
    assert abs(z) < 3
    # the cycles themselves: mean and variance of C
    C = pooled(single_exact, "C")
    zc = (C.mean() - m["E_C"]) / math.sqrt(m["var_C"] / len(C))
    print(f"mean cycle {C.mean():.3f} nm vs exact {m['E_C']:.3f} nm (z = {zc:+.2f})")
    assert abs(zc) < 3
    assert C.var() == pytest.approx(m["var_C"], rel=0.05)
    # negative control: the renewal values of a model with k_on0 10 % higher are rejected
    m_bad = dataclasses.replace(single_reference[0], k_on0=1.1 * single_reference[0].k_on0).moments()
    z_bad = (n_att / U - 1 / m_bad["E_C"]) / se
    print(f"  negative control k_on0 x1.1: renewal rate {1 / m_bad['E_C']:.6f} (z = {z_bad:+.1f})")
    assert abs(z_bad) > 5


def test_attachment_offset_exact_engine(single_exact, single_reference):
    """The offset w = v - j d of the chosen site: its marginal law, and its law given v."""
    ref, m = single_reference
    w = pooled(single_exact, "w")
    assert w.mean() == pytest.approx(m["E_w"], abs=3 * w.std() / math.sqrt(len(w)))
    p_marg = stats.kstest(w, ref.offset_cdf()).pvalue
    # given the attachment position v, site j is chosen with probability p_j(v) ~ exp(-k w^2 / 2kBT):
    # the randomised probability integral transform is uniform iff that is so
    v, j = pooled(single_exact, "u_a"), pooled(single_exact, "site_a")
    rng = np.random.default_rng(20240611)
    p_cond = stats.kstest(kref.randomised_pit(ref, v, j, rng), "uniform").pvalue
    print(f"offset: KS marginal p = {p_marg:.3f}, KS conditional (PIT) p = {p_cond:.3f}")
    assert p_marg > P_OK and p_cond > P_OK
    # negative controls: the site choice with dU = k g^2, and the marginal of that model
    bad = dataclasses.replace(ref, energy_factor=1.0)
    pw_cond = stats.kstest(kref.randomised_pit(bad, v, j, np.random.default_rng(20240611)), "uniform").pvalue
    pw_marg = stats.kstest(w, bad.offset_cdf()).pvalue
    print(f"  negative control dU = k g^2: conditional p = {pw_cond:.2e}, marginal p = {pw_marg:.2e}")
    assert pw_cond < P_WRONG and pw_marg < P_WRONG


# ----------------------------------------------------------------------------- 1b. stepped engine
@pytest.fixture(scope="module")
def single_stepped():
    """Default dt (grip step d / 100) and a coarse dt (grip step d / 5)."""
    p = single_params()
    out = {}
    for du, seeds in ((0.01 * p.d, (0, 1)), (0.2 * p.d, (0,))):
        out[du] = [cycles(simulate(p, engine="stepped", dt=du / p.V, seed=s, u_max=U_LONG)) for s in seeds]
    return out


def step_index_chisquare(D, du, law_ref, n_bins=30):
    """Chi-square of the observed step index n = D / du against the exact discrete law."""
    n = np.rint(D / du).astype(np.int64)
    np.testing.assert_allclose(n * du, D, atol=1e-6 * du)  # attachments happen on the grid
    pn = law_ref["p_n"]
    cum = np.cumsum(pn)
    edges = np.searchsorted(cum, np.linspace(0, 1, n_bins + 1)[1:-1])  # ~equiprobable groups of n
    edges = np.unique(edges)
    group = np.searchsorted(edges, n, side="left")  # n <= edges[0] -> group 0
    obs = np.bincount(group, minlength=len(edges) + 1)
    exp_ = np.array([g.sum() for g in np.split(pn, edges + 1)]) * len(n)
    exp_ *= obs.sum() / exp_.sum()
    return stats.chisquare(obs, exp_).pvalue


def test_stepped_engine_small_dt_matches_exact(single_stepped, single_reference):
    """Default dt: mean cycle and attachment rate within 3 s.e. of the continuous exact values."""
    ref, m = single_reference
    p = single_params()
    cyc = single_stepped[0.01 * p.d]
    C = pooled(cyc, "C")
    zc = (C.mean() - m["E_C"]) / math.sqrt(m["var_C"] / len(C))
    n_att = sum(len(c["u_a"]) for c in cyc)
    U = sum(c["U"] for c in cyc)
    zr = (n_att / U - 1 / m["E_C"]) / math.sqrt(m["var_C"] / m["E_C"] ** 3 / U)
    print(f"stepped dt default: mean cycle {C.mean():.3f} vs exact {m['E_C']:.3f} (z = {zc:+.2f}); rate z = {zr:+.2f}")
    assert abs(zc) < 3 and abs(zr) < 3
    # and its gaps follow the exact discrete law of the fixed-step scheme
    law = kref.stepped_cycle(ref, 0.01 * p.d)
    assert law["E_C"] == pytest.approx(m["E_C"], abs=0.01 * p.d)  # the scheme's bias is O(du)
    pchi = step_index_chisquare(pooled(cyc, "D"), 0.01 * p.d, law)
    print(f"  step index chi-square vs discrete law: p = {pchi:.3f}")
    assert pchi > P_OK


def test_stepped_engine_bias_shrinks_with_dt(single_stepped, single_reference):
    """Coarse dt: the scheme follows its own discrete law, visibly not the continuous one; the
    discrete law converges to the continuous one linearly in the grip step."""
    ref, m = single_reference
    p = single_params()
    du = 0.2 * p.d
    D = pooled(single_stepped[du], "D")
    law = kref.stepped_cycle(ref, du)
    pchi = step_index_chisquare(D, du, law)
    p_cont = stats.kstest(D, ref.cdf).pvalue  # negative control: coarse steps are detectably biased
    C = pooled(single_stepped[du], "C")
    zc = (C.mean() - law["E_C"]) / math.sqrt(law["var_C"] / len(C))
    print(f"stepped du = {du} nm: chi-square vs discrete law p = {pchi:.3f}, mean cycle z = {zc:+.2f}, "
          f"KS vs continuous p = {p_cont:.1e}")
    assert pchi > P_OK and abs(zc) < 3
    assert p_cont < P_WRONG
    # bias of E[D] and E[C] of the scheme, as the step shrinks (d / du integer)
    steps = [p.d / q for q in (5, 10, 20, 50, 100, 200, 500)]
    bias_D = np.array([kref.stepped_cycle(ref, s)["E_D"] - m["E_D"] for s in steps])
    bias_C = np.array([kref.stepped_cycle(ref, s)["E_C"] - m["E_C"] for s in steps])
    print("  bias of E[D] / du:", np.round(bias_D / steps, 3), " of E[C] / du:", np.round(bias_C / steps, 3))
    assert np.all(np.abs(bias_C) < 0.25 * np.array(steps))
    assert np.all(np.abs(bias_D) < 1.0 * np.array(steps))
    assert np.all(np.diff(np.abs(bias_D)) < 0)


# ----------------------------------------------------------------------------- 2. Bell rupture
# 101 springs on a rigid strip (E = 1e11 MPa: with E = 1e7 the 100 d strip stretches by 4e-4 of u
# under its 101 springs, so rigidity to 1e-6 needs a stiffer body), no re-attachment.
# a = k_off0 f_b / (k V) = 0.05: ruptures at ~2.6 f_b.
BELL = {"L": 1000, "H": 10, "d": 10, "E": 1e11, "k_on0": 0.0, "breaking": "bell", "k_off0": 0.075}
BELL_SEEDS = tuple(range(10))
BELL_U_MAX = 400.0  # nm: force 120 pN = 12 f_b, survival exp(-8e3)


def bell_params():
    return make_params(BELL)


def bell_ruptures(traj):
    """Rupture forces of every spring (F_before - F_after) and the rigid-body checks."""
    p = traj.params
    ev = traj.events()
    assert (ev.kind == "break").all()
    np.testing.assert_array_equal(np.sort(ev.spring.to_numpy()), np.arange(p.n_springs))  # each once
    f = (ev.F_before_pN - ev.F_after_pN).to_numpy()
    s = ev.spring.to_numpy()
    # rigid: each spring's force at its break is k (x_i + u - s_i) = k u (to 1e-6)
    np.testing.assert_allclose(f, p.k * (s * p.d + ev.u_nm.to_numpy() - ev.site.to_numpy() * p.d), rtol=1e-6)
    return f


@pytest.fixture(scope="module")
def bell_exact():
    p = bell_params()
    out = []
    for s in BELL_SEEDS:
        traj = simulate(p, engine="exact", seed=s, u_max=BELL_U_MAX, record=Record(profiles_at=(0.02,)))
        pr = traj.profiles()  # rigidity of the attached springs at u = 20 nm
        att = pr[pr.attached]
        np.testing.assert_allclose(-att.fx_pN, p.k * (att.x_nm + att.u_nm - att.site * p.d), rtol=1e-6)
        out.append(bell_ruptures(traj))
    return np.concatenate(out)


def test_bell_reference():
    b = kref.BellRamp(k_off0=BELL["k_off0"], f_b=10.0, k=0.3, V=50.0)
    m, var = b.moments_quadrature()
    assert b.mean() == pytest.approx(m, rel=1e-9)  # closed form f_b e^a E1(a) vs quadrature
    assert 2 * b.f_b < m < 4 * b.f_b
    assert var > 0
    assert float(b.survival(0.0)) == 1.0


def test_bell_rupture_forces_exact_engine(bell_exact):
    p = bell_params()
    b = kref.BellRamp(k_off0=p.k_off0, f_b=p.f_b, k=p.k, V=p.V)
    f = bell_exact
    m, var = b.moments_quadrature()
    pks = stats.kstest(f, b.cdf).pvalue
    z = (f.mean() - m) / math.sqrt(var / len(f))
    print(f"Bell exact engine: n = {len(f)}, KS p = {pks:.3f}, mean {f.mean():.3f} pN vs exact {m:.3f} pN (z = {z:+.2f})")
    assert pks > P_OK and abs(z) < 3
    # negative controls: k_off0 doubled; the force scale f_b 10 % larger
    bad = kref.BellRamp(k_off0=2 * p.k_off0, f_b=p.f_b, k=p.k, V=p.V)
    pw = stats.kstest(f, bad.cdf).pvalue
    zw = (f.mean() - bad.moments_quadrature()[0]) / math.sqrt(var / len(f))
    bad2 = kref.BellRamp(k_off0=p.k_off0, f_b=1.1 * p.f_b, k=p.k, V=p.V)
    pw2 = stats.kstest(f, bad2.cdf).pvalue
    print(f"  negative control k_off0 x2: KS p = {pw:.1e}, z = {zw:+.1f}; f_b x1.1: KS p = {pw2:.1e}")
    assert pw < P_WRONG and abs(zw) > 5 and pw2 < P_WRONG


def test_bell_rupture_forces_stepped_engine():
    """The fixed-step scheme at its default dt: same law within the statistics."""
    p = bell_params()
    b = kref.BellRamp(k_off0=p.k_off0, f_b=p.f_b, k=p.k, V=p.V)
    f = np.concatenate([bell_ruptures(simulate(p, engine="stepped", seed=s, u_max=BELL_U_MAX)) for s in BELL_SEEDS])
    m, var = b.moments_quadrature()
    pks = stats.kstest(f, b.cdf).pvalue
    z = (f.mean() - m) / math.sqrt(var / len(f))
    print(f"Bell stepped engine: n = {len(f)}, KS p = {pks:.3f}, mean {f.mean():.3f} pN vs exact {m:.3f} pN (z = {z:+.2f})")
    assert pks > P_OK and abs(z) < 3


def test_each_breaking_choice_is_one_law_with_its_contract():
    """Every ``breaking`` choice of the parameters has a law code, an unknown name is refused, and each
    law supplies what the loops ask of it (kinetics module docstring): threshold has a root, an
    attachment gate and no rate; Bell has its rate k_off0 exp(f / f_b), a finite horizon, no root."""
    from frontpile.engine import kinetics as kn

    spec = PARAMETERS["breaking"]
    assert set(spec.choices) == set(kn.LAWS)
    with pytest.raises(ValueError, match="^breaking: "):
        kn.law_code("plastic")
    thr, bell = kn.LAWS["threshold"], kn.LAWS["bell"]
    assert kn.at_threshold(thr) and not kn.at_threshold(bell)
    # root: extension 3 growing at 1 per nm reaches rho = 5 after 2 nm
    assert kn.break_root(thr, 3.0, 0.0, 1.0, 0.0, 1.0, 5.0) == pytest.approx(2.0, rel=1e-15)
    assert kn.break_root(bell, 3.0, 0.0, 1.0, 0.0, 1.0, 5.0) == math.inf
    assert kn.attach_gate2(thr, 25.0) == 25.0 and kn.attach_gate2(bell, 25.0) == math.inf
    assert not kn.has_break_rate(thr, 1.0) and kn.has_break_rate(bell, 1.0) and not kn.has_break_rate(bell, 0.0)
    assert kn.break_rate(thr, 2.0, 7.0, 10.0) == 0.0
    assert kn.break_rate(bell, 2.0, 7.0, 10.0) == pytest.approx(2.0 * math.exp(0.7), rel=1e-15)
    assert kn.rate_horizon(thr, 5.0, 4.0) == math.inf and kn.rate_horizon(bell, 5.0, 4.0) == pytest.approx(1.25)
    assert kn.attach_rate(3.0, 4.14, 4.14) == pytest.approx(3.0 / math.e, rel=1e-15)


# ----------------------------------------------------------------------------- 3. one window's draw
# The exact engine pools one row per detached spring (its open sites in reach, one bound for all) and
# leaves each pair's own rate to the draw (engine/exact.py).  On one fixed window with several
# detached springs moving past open and occupied sites, the first event of the draw must follow the
# exact law of the first event of the pairs' Poisson processes: pair (i, j) first, at rate
# lambda_ij(s) / V per nm, with probability int lambda_ij exp(-int Lambda) ds, or none in the window.
WINDOW_DRAWS = 40000


def _window_state(kon):
    from frontpile.engine import prepare
    from frontpile.operators.cache import get_operator
    from frontpile.simulate import snapshot_grid

    p = make_params({"L": 80, "H": 20, "k_on0": kon})
    st = prepare(p, get_operator(p), u_max=50.0, prominence=1.0, check_every=64, refactor_every=20000,
                 snap_u=snapshot_grid(p, Record(), 50.0)[0])
    return p, st


def _spring_energy(k, gx, gy):
    """dU of the spring attachment energy (docs/model.md): the energy the new spring stores, 1/2 k |g|^2."""
    return 0.5 * k * (gx * gx + gy * gy)


def _exact_first_event(p, st, u, u_h, nodes=4001):
    """{(i, j): probability that pair (i, j) attaches first in [u, u_h)}, and P(none), from the pairs'
    rates on a fine grid (trapezoid rule). Written from the model's definitions alone (nothing from the
    engine's kinetics): rate k_on0 exp(-dU / kBT), dU = 1/2 k |g|^2 of the extension g the spring would
    have on site j, no attachment at or beyond the breaking extension (threshold law), pairs whose
    smallest dU in the window is above the energy cut-off left out."""
    from frontpile.engine import layout as L

    cst, flg = st.cst, st.flg
    k, d, kBT, kon, Ecut = cst[L.C_K], cst[L.C_D], cst[L.C_KBT], cst[L.C_KON], cst[L.C_ECUT]
    off = int(flg[L.F_OFF])
    gate2 = (p.f_b / p.k) ** 2 * (1.0 - cst[L.C_TOL]) if p.breaking == "threshold" else np.inf
    s = np.linspace(0.0, u_h - u, nodes)
    rates = {}
    X, sp = st.opr[6], st.spr
    for i in np.flatnonzero(sp.exists & ~sp.att):
        x0 = X[i] + st.wa[i, 0] + st.wb[i, 0] * u
        y0 = st.wa[i, 1] + st.wb[i, 1] * u
        for j in range(-off, sp.occ.shape[0] - off):
            if sp.occ[j + off] >= 0:
                continue
            gx = x0 + st.wb[i, 0] * s - j * d
            gy = y0 + st.wb[i, 1] * s
            dU = _spring_energy(k, gx, gy)
            if dU.min() > Ecut:
                continue
            lam = kon * np.exp(-dU / kBT) / cst[L.C_V]
            lam[gx * gx + gy * gy >= gate2] = 0.0
            rates[(int(i), j)] = lam
    Lam = np.sum(list(rates.values()), axis=0)
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (Lam[1:] + Lam[:-1]) * np.diff(s))])
    surv = np.exp(-cum)
    prob = {key: float(np.trapezoid(lam * surv, s)) for key, lam in rates.items()}
    return prob, float(surv[-1])


def test_window_draw_follows_the_pairs_exact_first_event_law():
    """Detached springs drifting past a row of sites, some occupied: the draw's first event (pair,
    or none) against the exact law by chi-square, and each row's bound above every rate it covers;
    negative control: the same draws against a law with each spring's pairs equally likely (what a
    draw that took the uniform site pick for the pair's law would give)."""
    from numba import njit

    from frontpile.engine import layout as L
    from frontpile.engine.exact import attachment_pool, thinning
    from frontpile.engine.stepped import seed_rng

    p, st = _window_state(kon=4.0)
    rng = np.random.default_rng(5)
    sp, X = st.spr, st.opr[6]
    N = sp.att.shape[0]
    off = int(st.flg[L.F_OFF])
    d = p.d
    # springs 1, 3, 4, 6 detached, sites 2 and 5 occupied by springs 2 and 5 (the rest free)
    sp.att[:] = False
    sp.site[:] = L.DETACHED
    sp.occ[:] = L.FREE
    for i in (2, 5):
        sp.att[i] = True
        sp.site[i] = i
        sp.occ[i + off] = i
    sp.exists[:] = False
    sp.exists[[1, 2, 3, 4, 5, 6]] = True
    st.wa[:, 0] = rng.uniform(-4.0, 4.0, N)
    st.wa[:, 1] = rng.uniform(-1.0, 1.0, N)
    st.wb[:, 0] = rng.uniform(0.3, 1.0, N)  # drifting right at 0.3 to 1 nm per nm of u
    st.wb[:, 1] = rng.uniform(-0.05, 0.05, N)
    u, u_h = 0.0, 0.9 * d
    opr, spr, inv, aff, cst, flg, stv, sti, rec, pool = st.args()
    pool_f, pool_i = pool
    rho2 = (cst[L.C_FB] / p.k) ** 2 * (1.0 - cst[L.C_TOL])
    np_, tot = attachment_pool(u, u_h, opr, spr, inv, aff, cst, flg, sti, pool_f, pool_i)
    assert np_ > 2 and tot > 0
    # every pair a row covers has its rate below the row's bound over the whole window
    k, kBT, kon = p.k, cst[L.C_KBT], cst[L.C_KON]
    for r in range(np_):
        i, j, nopen = pool_i[r, L.PI_SPRING], pool_i[r, L.PI_SITE], pool_i[r, L.PI_NOPEN]
        x0 = X[i] + st.wa[i, 0] + st.wb[i, 0] * u
        y0 = st.wa[i, 1] + st.wb[i, 1] * u
        seen = 0
        while seen < nopen:
            if sp.occ[j + off] < 0:
                t = np.linspace(0.0, u_h - u, 2001)
                dU = _spring_energy(k, x0 + st.wb[i, 0] * t - j * d, y0 + st.wb[i, 1] * t)
                assert kon * np.exp(-dU.min() / kBT) <= pool_f[r, L.PF_BOUND] * (1 + 1e-12)
                seen += 1
            j += 1

    @njit
    def draws(n, u, u_h, np_, tot, law, rho2, X, spr, aff, cst, flg, pool_f, pool_i):
        out = np.empty((n, 2), np.int64)
        for t in range(n):
            kind, ie, je, uc = thinning(u, u_h, np_, tot, law, rho2, X, spr, aff, cst, flg, pool_f, pool_i)
            out[t, 0] = ie if kind == L.EV_ATTACH else -1
            out[t, 1] = je
        return out

    seed_rng(20261219)
    got = draws(WINDOW_DRAWS, u, u_h, np_, tot, int(flg[L.F_LAW]), rho2, X, spr, aff, cst, flg, pool_f, pool_i)
    prob, p_none = _exact_first_event(p, st, u, u_h)
    keys = sorted(prob)
    counts = {key: 0 for key in keys}
    none = 0
    for ie, je in got:
        if ie < 0:
            none += 1
        else:
            assert (int(ie), int(je)) in counts, f"pair ({ie}, {je}) drawn: outside the cut-off or occupied"
            counts[(int(ie), int(je))] += 1
    assert abs(sum(prob.values()) + p_none - 1.0) < 1e-4  # the quadrature

    def chi2_p(model):
        exp_ = np.array([model[key] for key in keys] + [p_none]) * WINDOW_DRAWS
        obs = np.array([counts[key] for key in keys] + [none], float)
        big = exp_ >= 5  # pool the rare pairs into one class
        e = np.concatenate([exp_[big], [exp_[~big].sum()]])
        o = np.concatenate([obs[big], [obs[~big].sum()]])
        keep = e > 0
        return stats.chisquare(o[keep], e[keep] * o[keep].sum() / e[keep].sum()).pvalue, int(big.sum())

    pv, classes = chi2_p(prob)
    print(f"window draw: {len(keys)} pairs ({classes} classes of >= 5 expected), P(none) = {p_none:.3f}, "
          f"chi-square p = {pv:.3f}")
    assert classes >= 6 and 0.05 < p_none < 0.95
    assert pv > P_OK
    # negative control: each spring's pairs equally likely (the site pick without the acceptance at
    # the pair's own rate) must be rejected
    flat = {}
    for i in {key[0] for key in keys}:
        mine = [key for key in keys if key[0] == i]
        tot_i = sum(prob[key] for key in mine)
        for key in mine:
            flat[key] = tot_i / len(mine)
    pw, _ = chi2_p(flat)
    print(f"  negative control (each spring's pairs equally likely): p = {pw:.2e}")
    assert pw < P_WRONG
