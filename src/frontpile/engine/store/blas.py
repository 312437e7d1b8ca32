"""BLAS / LAPACK glue: dsyrk, dgemm, dsymv, dpotrf, dpotri from scipy's bundled libraries, callable from numba.

numba exposes no syrk and no Cholesky inverse, so the symbols are registered with LLVM under fixed
names and called as external functions; the compiled code refers to them by those names, so numba's
on-disk cache stays valid across processes.

* dsyrk (symmetric rank-k update) does half the flops of a general product, and runs faster than
  numba's np.dot for the folds of the dense store.
* dgemm in strips of the upper triangle folds terms of both signs in one product per strip, with
  all m terms as the inner dimension where dsyrk needs one call per sign with about m / 2 each: the
  faster of the two for small inverses (``dense.GEMM_FOLD_MAX_N``), the slower for large ones.
* dsymv (symmetric matrix times a vector) reads one triangle: half the memory of a dgemv, which is
  what a product with a large dense matrix costs (dsymm on two rows packs the matrix first, and is
  the slower: docs/design-notes.md, "The refinement and the residual by dsymv").  The refinement applies the inverse,
  of which the folds keep only the upper triangle current, and the residual the stiffness Sc with it.
* dpotrf + dpotri (Cholesky factorisation and the inverse from it, n^3 flops in all, half those of
  an LU-based inv(): docs/design-notes.md, "Rebuilds by Cholesky") make the initial inverse and the
  rebuilds (``dense.refactor``, which falls back to LU-based inv() only if K_A is not positive
  definite).  A rebuild refines the solution from the fresh inverse; tests/test_stability.py's
  stress grid holds the force balance with it.

With NUMBA_DISABLE_JIT=1 (the bench's compiled-against-interpreted comparison, debugging) the
registered symbols cannot be called from Python; the same operations go through numpy / scipy
instead (the stand-ins at the end of this module).
"""

from __future__ import annotations

import llvmlite.binding as _llvm
import numpy as np
from numba import types
from numba.core import config as _nb_config
from numba.extending import get_cython_function_address

from ..jit import njit

_llvm.add_symbol("frontpile_dsyrk", get_cython_function_address("scipy.linalg.cython_blas", "dsyrk"))
_vp = types.voidptr
_dsyrk = types.ExternalFunction("frontpile_dsyrk", types.void(_vp, _vp, _vp, _vp, _vp, _vp, _vp, _vp, _vp, _vp))
_llvm.add_symbol("frontpile_dgemm", get_cython_function_address("scipy.linalg.cython_blas", "dgemm"))
_dgemm = types.ExternalFunction("frontpile_dgemm", types.void(*([_vp] * 13)))
_llvm.add_symbol("frontpile_dsymv", get_cython_function_address("scipy.linalg.cython_blas", "dsymv"))
_dsymv = types.ExternalFunction("frontpile_dsymv", types.void(_vp, _vp, _vp, _vp, _vp, _vp, _vp, _vp, _vp, _vp))
_llvm.add_symbol("frontpile_dpotrf", get_cython_function_address("scipy.linalg.cython_lapack", "dpotrf"))
_llvm.add_symbol("frontpile_dpotri", get_cython_function_address("scipy.linalg.cython_lapack", "dpotri"))
_dpotrf = types.ExternalFunction("frontpile_dpotrf", types.void(_vp, _vp, _vp, _vp, _vp))
_dpotri = types.ExternalFunction("frontpile_dpotri", types.void(_vp, _vp, _vp, _vp, _vp))


@njit(cache=True)
def syrk_upper(P, W, m, alpha):
    """P += alpha W[:m]^T W[:m] on the upper triangle of the C-ordered square P (BLAS dsyrk; the
    strict lower triangle is left as it was)."""
    ch = np.empty(2, np.uint8)
    ch[0] = 76  # 'L': BLAS sees P^T (Fortran order), whose lower triangle is P's upper one
    ch[1] = 78  # 'N': W^T as Fortran (n x m), lda = row length of W
    iv = np.empty(4, np.int32)
    iv[0] = P.shape[0]
    iv[1] = m
    iv[2] = W.shape[1]
    iv[3] = P.shape[0]
    dv = np.empty(2, np.float64)
    dv[0] = alpha
    dv[1] = 1.0
    _dsyrk(ch[0:].ctypes, ch[1:].ctypes, iv[0:].ctypes, iv[1:].ctypes, dv[0:].ctypes, W.ctypes,
           iv[2:].ctypes, dv[1:].ctypes, P.ctypes, iv[3:].ctypes)


@njit(cache=True)
def gemm_strips_upper(P, X, Y, m, b):
    """P -= X[:m]^T Y[:m] on the upper triangle of the C-ordered square P (BLAS dgemm, one per strip
    of b rows of P, each from its diagonal to the end of the row).  The product must be symmetric
    (Y = G X for a diagonal G); the strict lower triangle of each b x b diagonal block is written
    too, the rest of the strict lower triangle is left as it was."""
    n = P.shape[0]
    ch = np.empty(2, np.uint8)
    ch[0] = 78  # 'N': A = X^T as Fortran (n x m), ld = row length of X
    ch[1] = 84  # 'T': B = the strip's columns of Y^T (Fortran b x m), transposed to m x b
    iv = np.empty(6, np.int32)
    iv[2] = m
    iv[3] = X.shape[1]
    iv[4] = n
    iv[5] = Y.shape[1]
    dv = np.empty(2, np.float64)
    dv[0] = -1.0
    dv[1] = 1.0
    xf = X.ravel()
    yf = Y.ravel()
    pf = P.ravel()
    for j0 in range(0, n, b):
        # BLAS sees the Fortran P^T: its columns j0 .. j0 + b, rows j0 .. n, are P's rows j0 .. j0 + b
        # from column j0 on
        iv[0] = n - j0
        iv[1] = min(b, n - j0)
        _dgemm(ch[0:].ctypes, ch[1:].ctypes, iv[0:].ctypes, iv[1:].ctypes, iv[2:].ctypes, dv[0:].ctypes,
               xf[j0:].ctypes, iv[3:].ctypes, yf[j0:].ctypes, iv[5:].ctypes, dv[1:].ctypes,
               pf[j0 * n + j0:].ctypes, iv[4:].ctypes)


@njit(cache=True)
def symv_upper(P, B, out):
    """out[c] = P B[c] for each C-ordered row of B, P C-ordered and symmetric, of which only the
    upper triangle is read (BLAS dsymv per row; P's strict lower triangle may be stale)."""
    ch = np.empty(1, np.uint8)
    ch[0] = 76  # 'L': the Fortran view (P^T) has P's upper triangle as its lower one
    iv = np.empty(2, np.int32)
    iv[0] = P.shape[0]
    iv[1] = 1
    dv = np.empty(2, np.float64)
    dv[0] = 1.0
    dv[1] = 0.0
    for c in range(B.shape[0]):
        b = B[c]
        o = out[c]
        _dsymv(ch.ctypes, iv[0:].ctypes, dv[0:].ctypes, P.ctypes, iv[0:].ctypes, b.ctypes, iv[1:].ctypes,
               dv[1:].ctypes, o.ctypes, iv[1:].ctypes)


@njit(cache=True)
def mirror_upper(P):
    """Copy the upper triangle of P onto the lower one (blocked transpose)."""
    n = P.shape[0]
    B = 128  # block size: faster than 64 at n = 2002
    for j0 in range(0, n, B):
        for i0 in range(j0, n, B):
            for j in range(j0, min(j0 + B, n)):
                for i in range(max(i0, j + 1), min(i0 + B, n)):
                    P[i, j] = P[j, i]


@njit(cache=True)
def spd_inverse(A):
    """Overwrite the symmetric positive definite C-ordered A with its inverse (LAPACK Cholesky
    dpotrf + dpotri on one triangle, then mirrored). Returns False, with A destroyed, if the
    factorisation finds A not positive definite."""
    ch = np.empty(1, np.uint8)
    ch[0] = 76  # 'L' of the Fortran view (A^T = A), i.e. the upper triangle of the C array
    iv = np.empty(3, np.int32)
    iv[0] = A.shape[0]
    iv[1] = A.shape[0]
    iv[2] = 0
    _dpotrf(ch.ctypes, iv[0:].ctypes, A.ctypes, iv[1:].ctypes, iv[2:].ctypes)
    if iv[2] != 0:
        return False
    _dpotri(ch.ctypes, iv[0:].ctypes, A.ctypes, iv[1:].ctypes, iv[2:].ctypes)
    if iv[2] != 0:
        return False
    mirror_upper(A)
    return True


# ----------------------------------------------------------------------------- interpreted mode
if _nb_config.DISABLE_JIT:
    import scipy.linalg.lapack as _lapack

    def syrk_upper(P, W, m, alpha):  # noqa: F811
        iu = np.triu_indices(P.shape[0])
        P[iu] += alpha * (W[:m].T @ W[:m])[iu]

    def gemm_strips_upper(P, X, Y, m, b):  # noqa: F811
        iu = np.triu_indices(P.shape[0])
        P[iu] -= (X[:m].T @ Y[:m])[iu]

    def symv_upper(P, B, out):  # noqa: F811
        out[:, :] = B @ (np.triu(P) + np.triu(P, 1).T)

    def spd_inverse(A):  # noqa: F811
        c, info = _lapack.dpotrf(A, lower=False)
        if info != 0:
            return False
        inv, info = _lapack.dpotri(c, lower=False)
        if info != 0:
            return False
        A[:, :] = np.triu(inv) + np.triu(inv, 1).T
        return True
