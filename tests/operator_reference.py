"""Slow, direct references for the operators (:mod:`frontpile.operators`), used by the tests only.

* :func:`schur_complement`: the condensation by a sparse LU of the interior, one solve per
  interface DOF, against which the layered condensation (:mod:`frontpile.operators.layers`) and the
  stored operator's translation consistency are checked;
* :func:`band_dense`: the dense symmetric matrix of a lower band (:mod:`frontpile.operators.band`);
* :func:`band_cholesky`: the plain column algorithm of the band Cholesky factor, the reference for
  LAPACK's blocked dpbtrf that the banded store calls (:mod:`frontpile.engine.store.band_lapack`).
"""

from __future__ import annotations

import math

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla


def schur_complement(K: sp.csr_matrix, b, i, p, g, block: int = 256):
    """Dense Schur complement of K onto b (interior i eliminated, p prescribed with u_p = g u):
    (Sc, rb, tu) as :mod:`frontpile.operators.condensed` defines them."""
    K = K.tocsc()
    Kbb = K[b][:, b].toarray()
    Kbi = K[b][:, i]
    Kib = K[i][:, b].tocsc()
    Kip_g = K[i][:, p] @ g
    Kbp_g = K[b][:, p] @ g
    Kpp_gg = float(g @ (K[p][:, p] @ g))
    Kpi_g = K[p][:, i].T @ g
    lu = spla.splu(K[i][:, i].tocsc(), permc_spec="MMD_AT_PLUS_A")
    Sc = Kbb.copy()
    nb = len(b)
    for a in range(0, nb, block):
        cols = Kib[:, a : a + block].toarray()
        Sc[:, a : a + block] -= Kbi @ lu.solve(cols)
    y = lu.solve(np.asarray(Kip_g))
    rb = -(np.asarray(Kbp_g) - Kbi @ y)
    tu = Kpp_gg - float(np.asarray(Kpi_g) @ y)
    Sc = 0.5 * (Sc + Sc.T)
    return Sc, np.asarray(rb, float), tu


def band_dense(band: np.ndarray) -> np.ndarray:
    """The dense symmetric matrix of a lower band (``band[j, t] = A[j + t, j]``)."""
    n, w1 = band.shape
    A = np.zeros((n, n))
    for t in range(w1):
        j = np.arange(n - t)
        A[j + t, j] = band[j, t]
        A[j, j + t] = band[j, t]
    return A


def band_cholesky(A: np.ndarray) -> bool:
    """Lower band Cholesky factor of the band A (n x (w + 1), ``A[j, t] = K[j + t, j]``) in place, column
    by column; False if A is not positive definite."""
    n, w1 = A.shape
    w = w1 - 1
    for j in range(n):
        ajj = A[j, 0]
        if not ajj > 0.0:
            return False
        ajj = math.sqrt(ajj)
        A[j, 0] = ajj
        kn = min(w, n - 1 - j)
        A[j, 1: kn + 1] *= 1.0 / ajj
        for c in range(1, kn + 1):
            vc = A[j, c]
            if vc != 0.0:
                A[j + c, 0: kn + 1 - c] -= A[j, c: kn + 1] * vc
    return True
