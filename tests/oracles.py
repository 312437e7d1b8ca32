"""Independent references for what the engines share: written from the model's definition
(docs/model.md), importing nothing from ``frontpile.engine``.

The engines (exact, stepped, naive) all call the same avalanche rule, threshold root, attachment
energy and affine state, so comparing them with each other cannot catch an error in those.  The
references here take only the inputs the engines are built from (the condensed operator of
``frontpile.operator``, the mesh of ``frontpile.fe``, the parameters) and work everything else out
in plain numpy, one fresh linear solve per state:

:class:`Interface`
    equilibrium of the condensed strip for one attached set: the spring extensions as affine
    functions of the grip displacement u, the friction force, the compliance at a spring point.
:func:`threshold_run`
    a whole threshold-breaking trajectory without re-attachment (k_on0 = 0): the grip displacement
    at which the next spring reaches f_b (from the linearity of the extensions in u), then the
    avalanche at that u (the most loaded spring at or above f_b breaks, a fresh solve, again), and
    so on.  :func:`compare_threshold_logs` lists how an engine's event log differs from it.
:func:`attachment_energies`
    dU of a detached spring and a site for ``dU = spring | relaxed | total`` from their definitions
    (two equilibria, before and after the attachment), and :func:`energy_forms` the closed forms
    they reduce to (docs/model.md).  :func:`compare_energies` lists the differences.
:class:`Strip`
    the full strip, assembled here element by element (``fe_reference``'s textbook element
    stiffness) on the mesh of ``frontpile.fe``, with the grip and the springs added and solved
    directly: F without the condensation, the operator or the inverse store.

Each ``compare_*`` returns a list of mismatch messages (empty: agreement), so a test can feed it a
deliberately wrong variant's output and assert that the mismatch is seen.
"""

from __future__ import annotations

import dataclasses
import math

import fe_reference
import numpy as np


# ----------------------------------------------------------------------------- the condensed interface
def coupling_matrix(op) -> np.ndarray:
    """C (N, 2, n_b): spring i's point moves by C[i] u_b (+ cp_i u), from the operator's compact form."""
    N = op.cidx.shape[0]
    C = np.zeros((N, 2, op.n_b))
    for i in range(N):
        for c in range(2):
            for a, j in enumerate(op.cidx[i, c]):
                if j >= 0:
                    C[i, c, j] += op.cval[i, c, a]
    return C


class Interface:
    """Equilibrium of the condensed strip with springs ``att`` on sites ``site`` (one fresh solve).

    The strip's energy at grip displacement u is 1/2 u_b^T Sc u_b - u rb . u_b + 1/2 tu u^2, each
    attached spring's 1/2 k |e_i|^2 with e_i = (X_i + w_x,i - s_i d, w_y,i), w_i = C_i u_b + cp_i u.
    Its minimum solves (Sc + k sum_A C_i^T C_i) u_b = rb u - k sum_A C_i^T (cp_i u + (X_i - s_i d, 0)),
    affine in u: u_b = z0 + z1 u.  C is read from the operator's compact form (``cidx``, ``cval``).
    """

    def __init__(self, op, k, d, att, site, C=None):
        self.op, self.k, self.d = op, float(k), float(d)
        self.att = np.asarray(att, bool).copy()
        self.site = np.where(self.att, np.asarray(site), -1).astype(np.int64)
        self._C = C
        A = np.flatnonzero(self.att)
        ci, cv = op.cidx[A], op.cval[A]  # (nA, 2, nc)
        K = np.array(op.Sc, dtype=float, copy=True)
        r0 = np.zeros(op.n_b)
        r1 = np.array(op.rb, dtype=float, copy=True)
        nc = ci.shape[2]
        for c in (0, 1):
            for a in range(nc):
                for b in range(nc):
                    on = (ci[:, c, a] >= 0) & (ci[:, c, b] >= 0)
                    np.add.at(K, (ci[on, c, a], ci[on, c, b]), self.k * cv[on, c, a] * cv[on, c, b])
        off = op.X[A] - self.site[A] * self.d
        for a in range(nc):
            on = ci[:, 0, a] >= 0
            np.add.at(r0, ci[on, 0, a], -self.k * cv[on, 0, a] * off[on])
            np.add.at(r1, ci[on, 0, a], -self.k * cv[on, 0, a] * op.cp[A[on], 0])
        self.K = K
        z = np.linalg.solve(K, np.stack([r0, r1], axis=1))
        self.z = np.ascontiguousarray(z.T)  # (2, n_b)
        self.wa = self._apply_C(self.z[0])  # (N, 2)
        self.wb = self._apply_C(self.z[1]) + op.cp

    def _apply_C(self, v):
        """C v for every spring point, (N, 2)."""
        ci, cv = self.op.cidx, self.op.cval
        return np.sum(np.where(ci >= 0, cv * v[np.maximum(ci, 0)], 0.0), axis=2)

    @property
    def C(self):
        if self._C is None:
            self._C = coupling_matrix(self.op)
        return self._C

    def point(self, u):
        """Spring points' positions (N, 2): (X_i + w_x, w_y)."""
        w = self.wa + self.wb * u
        return np.stack([self.op.X + w[:, 0], w[:, 1]], axis=1)

    def extension(self, u):
        """e_i(u) = a_i + b_i u of every spring (rows of detached springs: nan), as (a, b)."""
        a = self.wa.copy()
        a[:, 0] += self.op.X - self.site * self.d
        a[~self.att] = np.nan
        b = self.wb.copy()
        b[~self.att] = np.nan
        return a + b * u, b

    def forces(self, u):
        """|f_i| = k |e_i| of every spring at u (0 for a detached one)."""
        e, _ = self.extension(u)
        return np.where(self.att, self.k * np.hypot(e[:, 0], e[:, 1]), 0.0)

    def F(self, u):
        """Friction force: minus the sum of the horizontal spring forces on the body, k sum_A e_x."""
        e, _ = self.extension(u)
        return float(self.k * np.sum(e[self.att, 0]))

    def compliance(self, i):
        """2x2 compliance G_i = C_i K_A^-1 C_i^T of spring i's point in this state."""
        Ci = self.C[i]
        return Ci @ np.linalg.solve(self.K, Ci.T)

    def energy(self, u):
        """The system's energy at u: the strip's (from its deformation relative to the rigid
        translation u t, which stores nothing: Sc t = rb, rb . t = tu) plus every attached spring's."""
        t = (np.asarray(self.op.b_dofs) % 2 == 0).astype(float)
        v = self.z[0] + self.z[1] * u - u * t
        e, _ = self.extension(u)
        return float(0.5 * v @ self.op.Sc @ v + 0.5 * self.k * np.sum(e[self.att] ** 2))


# ----------------------------------------------------------------------------- threshold breaking
def crossing(state: Interface, u, rho):
    """The grip displacement u' >= u at which the first attached spring reaches |e| = rho, and which
    spring, from e_i(u') = e_i(u) + b_i (u' - u): the smallest root of |b|^2 s^2 + 2 e.b s + |e|^2 - rho^2.
    Returns (u', spring, gap to the second root found, relative to u' - u) or (inf, -1, inf)."""
    e, b = state.extension(u)
    roots = []
    for i in np.flatnonzero(state.att):
        bb = float(b[i] @ b[i])
        if bb == 0.0:
            continue
        eb = float(e[i] @ b[i])
        c = float(e[i] @ e[i]) - rho * rho
        if c >= 0:
            s = 0.0
        else:
            q = math.sqrt(eb * eb - bb * c)
            s = (q - eb) / bb if eb <= 0 else -c / (eb + q)  # each form where it does not cancel
        roots.append((u + s, int(i)))
    if not roots:
        return math.inf, -1, math.inf
    roots.sort()
    gap = (roots[1][0] - roots[0][0]) / max(roots[0][0] - u, 1e-300) if len(roots) > 1 else math.inf
    return roots[0][0], roots[0][1], gap


@dataclasses.dataclass
class OracleLog:
    u: np.ndarray
    spring: np.ndarray
    site: np.ndarray
    F_before: np.ndarray
    F_after: np.ndarray
    f_max: np.ndarray  # largest attached force after the event
    first: np.ndarray  # True at a threshold crossing, False inside an avalanche
    margin: float  # smallest relative gap of any decision taken (ties below this are ambiguous)

    def as_events(self) -> "EventLog":
        """This log in an engine's form (``ev_*`` arrays, every event a break)."""
        return EventLog(self.u.copy(), np.ones(len(self.u), np.int8), self.spring.copy(), self.site.copy(),
                        self.F_before.copy(), self.F_after.copy(), self.f_max.copy())


@dataclasses.dataclass
class EventLog:
    """The event-log columns :func:`compare_threshold_logs` reads (a trajectory has them too)."""

    ev_u: np.ndarray
    ev_kind: np.ndarray
    ev_spring: np.ndarray
    ev_site: np.ndarray
    ev_F_before: np.ndarray
    ev_F_after: np.ndarray
    ev_f_max: np.ndarray

    @classmethod
    def of(cls, tr) -> "EventLog":
        """A copy of trajectory ``tr``'s columns (to edit into a wrong variant)."""
        return cls(*(getattr(tr, f.name).copy() for f in dataclasses.fields(cls)))


def most_loaded_first(forces, over):
    """The model's rule: of the springs at or above f_b, the most loaded breaks first."""
    return int(np.flatnonzero(over)[np.argmax(forces[over])])


def threshold_run(op, p, u_max, pick=most_loaded_first, tie=1e-9):
    """The event log of a threshold-breaking run without re-attachment, from the model's definition.

    From the initial state (every existing spring on its own site) the grip moves to the next
    crossing; the spring there breaks; at the same u the strip is re-solved and every spring at or
    above f_b breaks too, the one ``pick`` chooses first (the model: the most loaded), one at a time
    with a fresh solve after each, until none is; then the next crossing.  ``tie``: loads within this
    relative distance of f_b (or of each other) count as ties, and the smallest gap met is returned
    as ``margin`` so a comparison can tell whether its cases decide anything.
    """
    N = p.n_springs
    att = np.ones(N, bool)
    att[p.missing_springs()] = False
    site = np.where(att, np.arange(N), -1)
    rho = p.f_b / p.k
    rows = []
    margin = math.inf
    u = 0.0
    st = Interface(op, p.k, p.d, att, site)
    while att.any():
        u_c, i, gap = crossing(st, u, rho)
        if u_c > u_max:
            break
        margin = min(margin, gap)
        u = u_c
        first = True
        while True:
            F_before = st.F(u)
            j = int(site[i])
            att[i] = False
            site[i] = -1
            st = Interface(op, p.k, p.d, att, site)
            f = st.forces(u)
            fmax = float(f.max()) if att.any() else 0.0
            rows.append((u, i, j, F_before, st.F(u), fmax, first))
            first = False
            if not att.any():
                break
            rel = np.abs(f[att] / p.f_b - 1.0)
            margin = min(margin, float(rel.min()))
            over = att & (f >= p.f_b)
            if not over.any():
                break
            top = np.sort(f[over])[::-1]
            if len(top) > 1:
                margin = min(margin, float((top[0] - top[1]) / p.f_b))
            i = pick(f, over)
    cols = list(zip(*rows)) if rows else [[]] * 7
    return OracleLog(np.array(cols[0], float), np.array(cols[1], np.int64), np.array(cols[2], np.int64),
                     np.array(cols[3], float), np.array(cols[4], float), np.array(cols[5], float),
                     np.array(cols[6], bool), margin)


def compare_threshold_logs(tr, ref: OracleLog, f_b, rtol=1e-9):
    """How an engine's event log (``ev_*`` arrays of a trajectory) differs from the reference: the
    order of the breaks (spring and site of each), which events share one u (the avalanches), the u of
    each threshold crossing, F before and after each event and the largest force left.  Returns a
    list of messages (empty: the logs agree)."""
    bad = []
    n = len(tr.ev_u)
    if n != len(ref.u):
        bad.append(f"{n} events, reference {len(ref.u)}")
    m = min(n, len(ref.u))
    kinds = set(np.unique(tr.ev_kind[:m]).tolist())
    if kinds - {1}:  # EV_BREAK
        bad.append(f"event kinds {sorted(kinds)}: a run without re-attachment has breaks only")
    for e in range(m):
        if tr.ev_spring[e] != ref.spring[e] or tr.ev_site[e] != ref.site[e]:
            bad.append(f"event {e}: spring {tr.ev_spring[e]} on site {tr.ev_site[e]}, reference spring "
                       f"{ref.spring[e]} on site {ref.site[e]}")
            break
    same = np.r_[False, tr.ev_u[1:m] == tr.ev_u[: m - 1]]
    if not np.array_equal(~same, ref.first[:m]):
        e = int(np.flatnonzero(~same != ref.first[:m])[0])
        bad.append(f"event {e}: {'starts' if not same[e] else 'continues'} an avalanche, reference "
                   f"{'starts' if ref.first[e] else 'continues'} one")
    du = np.abs(tr.ev_u[:m] - ref.u[:m]) / np.maximum(np.abs(ref.u[:m]), 1.0)
    if m and du.max() > rtol:
        e = int(np.argmax(du))
        bad.append(f"event {e}: u = {tr.ev_u[e]:.12g}, reference {ref.u[e]:.12g} (relative {du[e]:.3g})")
    for name, ours, theirs in (("F_before", tr.ev_F_before, ref.F_before), ("F_after", tr.ev_F_after, ref.F_after),
                               ("f_max", tr.ev_f_max, ref.f_max)):
        err = np.abs(ours[:m] - theirs[:m]) / np.maximum(np.abs(theirs[:m]), f_b)
        if m and err.max() > rtol:
            e = int(np.argmax(err))
            bad.append(f"event {e}: {name} = {ours[e]:.12g}, reference {theirs[e]:.12g} (relative {err[e]:.3g})")
    return bad


# ----------------------------------------------------------------------------- attachment energies
def attachment_energies(op, p, att, site, i, j, u, C=None):
    """dU of detached spring i attaching to site j at grip displacement u, from the definitions:

    spring   1/2 k |g|^2, g the gap from the spring's current point to the site;
    relaxed  1/2 k |e'|^2, e' the new spring's extension once the strip has re-equilibrated with it;
    total    the system's energy after the attachment (re-equilibrated) minus before, at the same u.
    Also returns g.  Two fresh solves, no closed form."""
    assert not att[i], f"spring {i} is attached"
    before = Interface(op, p.k, p.d, att, site, C)
    g = before.point(u)[i] - np.array([j * p.d, 0.0])
    att2, site2 = np.asarray(att, bool).copy(), np.asarray(site).copy()
    att2[i], site2[i] = True, j
    after = Interface(op, p.k, p.d, att2, site2, before._C)
    e_new = after.extension(u)[0][i]
    return {"spring": 0.5 * p.k * float(g @ g), "relaxed": 0.5 * p.k * float(e_new @ e_new),
            "total": after.energy(u) - before.energy(u)}, g


def energy_forms(G, k):
    """The closed forms dU = 1/2 g^T Q g (docs/model.md) from the 2x2 compliance G of the spring's
    point: spring Q = k I; relaxed Q = k M^-T M^-1 with M = I + k G (the new extension is M^-1 g);
    total Q = k M^-1 = (G + I / k)^-1."""
    M = np.eye(2) + k * G
    Mi = np.linalg.inv(M)
    return {"spring": k * np.eye(2), "relaxed": k * Mi.T @ Mi, "total": 0.5 * k * (Mi + Mi.T)}


def compare_energies(got: dict, want: dict, rtol=1e-9):
    """Mismatches between two sets of energies {mode: dU} (or of matrices {mode: Q}), relative to the
    largest entry of each reference value."""
    bad = []
    for mode, w in want.items():
        g = np.asarray(got[mode], float)
        w = np.asarray(w, float)
        scale = max(float(np.max(np.abs(w))), 1e-300)
        err = float(np.max(np.abs(g - w))) / scale
        if err > rtol:
            bad.append(f"{mode}: {np.array2string(g, precision=12)} against {np.array2string(w, precision=12)} "
                       f"(relative {err:.3g})")
    return bad


# ----------------------------------------------------------------------------- the full strip
_KE_CACHE: dict = {}


def _element_stiffness(element, xy, D):
    """fe_reference's element stiffness, cached by the element's shape (a structured mesh has few)."""
    rel = np.round(xy - xy[0], 9)
    key = (element, rel.tobytes(), D.tobytes())
    Ke = _KE_CACHE.get(key)
    if Ke is None:
        if len(_KE_CACHE) > 4096:
            _KE_CACHE.clear()
        Ke = _KE_CACHE[key] = fe_reference.element_stiffness(element, xy, D, 1.0)
    return Ke


class Strip:
    """The whole strip, assembled here (textbook elements of ``fe_reference`` on ``frontpile.fe``'s
    mesh), clamped or roller grip at x = L, node-coupled springs (``coupling = node``).

    Written as the rigid translation u t (t = 1 on every x DOF, which the strip's energy ignores)
    plus a deformation v that vanishes on the grip: (K_ff + k sum_A c_i c_i^T) v_f = -k sum_A c_i
    (X_i + u - s_i d, 0), so the offsets of size u never enter the solve; the spring extensions are
    e_i = (X_i + u - s_i d, 0) + v_i and F = k sum_A e_x,i.
    """

    def __init__(self, p):
        import scipy.sparse as sp

        from frontpile.fe import structured_mesh

        if p.coupling != "node":
            raise ValueError(f"coupling={p.coupling}: the strip reference couples springs to nodes only")
        self.p = p
        mesh = structured_mesh(p.L, p.H, p.d, refine=p.refine, element=p.element, grading=p.grading)
        D = fe_reference.elasticity(p.E, p.nu, p.plane)
        rows, cols, vals = [], [], []
        for conn in mesh.elements:
            Ke = _element_stiffness(mesh.element, mesh.nodes[conn], D)
            dofs = np.ravel(np.column_stack([2 * conn, 2 * conn + 1]))
            rows.append(np.repeat(dofs, len(dofs)))
            cols.append(np.tile(dofs, len(dofs)))
            vals.append(Ke.ravel())
        n = mesh.n_dof
        K = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))
        right = np.asarray(mesh.right)
        fixed = set((2 * right).tolist())
        if p.grip == "clamped":
            fixed |= set((2 * right + 1).tolist())
        self.free = np.array(sorted(set(range(n)) - fixed))
        self.pos = -np.ones(n, np.int64)
        self.pos[self.free] = np.arange(len(self.free))
        self.Kff = K[self.free][:, self.free].tocsc()
        bottom = np.asarray(mesh.bottom)
        xb = mesh.nodes[bottom, 0]
        self.X = np.arange(p.n_springs) * p.d
        self.node = np.array([bottom[int(np.argmin(np.abs(xb - x)))] for x in self.X])
        assert np.allclose(mesh.nodes[self.node, 0], self.X, rtol=0, atol=1e-9 * p.d)

    def extensions(self, att, site, u):
        """Spring extensions (N, 2) at u for springs ``att`` on ``site`` (detached rows: nan)."""
        import scipy.sparse as sp
        import scipy.sparse.linalg as spla

        p = self.p
        A = np.flatnonzero(att)
        e0 = np.zeros((p.n_springs, 2))
        e0[:, 0] = self.X + u - np.asarray(site) * p.d
        nf = len(self.free)
        dofs = np.concatenate([self.pos[2 * self.node[A]], self.pos[2 * self.node[A] + 1]])
        on = dofs >= 0
        Ks = sp.csc_matrix((np.full(int(on.sum()), p.k), (dofs[on], dofs[on])), shape=(nf, nf))
        rhs = np.zeros(nf)
        ix = self.pos[2 * self.node[A]]
        np.add.at(rhs, ix[ix >= 0], -p.k * e0[A, 0][ix >= 0])
        v = spla.spsolve((self.Kff + Ks).tocsc(), rhs)
        e = e0.copy()
        for c in (0, 1):
            d = self.pos[2 * self.node + c]
            e[:, c] += np.where(d >= 0, v[np.maximum(d, 0)], 0.0)
        e[~np.asarray(att, bool)] = np.nan
        return e

    def F(self, att, site, u):
        """F(u) = k sum_A e_x and the largest attached spring force."""
        e = self.extensions(att, site, u)
        a = np.asarray(att, bool)
        f = self.p.k * np.hypot(e[a, 0], e[a, 1])
        return float(self.p.k * np.sum(e[a, 0])), float(f.max()) if a.any() else 0.0
