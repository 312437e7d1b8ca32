"""LAPACK's band Cholesky (dpbtrf) and band solve (dpbtrs) from scipy's bundled library, callable from numba.

Registered with LLVM under fixed names as :mod:`frontpile.engine.store.blas` does for dsyrk, so numba's
on-disk cache stays valid across processes.  The band arrays are C-ordered (n, w + 1) with
``band[j, t] = A[j + t, j]``: to Fortran that is LAPACK's lower band storage AB (w + 1, n).
With NUMBA_DISABLE_JIT=1 the symbols cannot be called; scipy's wrappers stand in.
"""

from __future__ import annotations

import llvmlite.binding as _llvm
import numpy as np
from numba import types
from numba.core import config as _nb_config
from numba.extending import get_cython_function_address

from ..jit import njit

_llvm.add_symbol("frontpile_dpbtrf", get_cython_function_address("scipy.linalg.cython_lapack", "dpbtrf"))
_llvm.add_symbol("frontpile_dpbtrs", get_cython_function_address("scipy.linalg.cython_lapack", "dpbtrs"))
_vp = types.voidptr
_dpbtrf = types.ExternalFunction("frontpile_dpbtrf", types.void(_vp, _vp, _vp, _vp, _vp, _vp))
_dpbtrs = types.ExternalFunction("frontpile_dpbtrs", types.void(_vp, _vp, _vp, _vp, _vp, _vp, _vp, _vp, _vp))


@njit(cache=True)
def pbtrf(A):
    """Lower band Cholesky factor of the C-ordered band A (n, w + 1) in place; False if not SPD."""
    ch = np.empty(1, np.uint8)
    ch[0] = 76  # 'L'
    iv = np.empty(4, np.int32)
    iv[0] = A.shape[0]
    iv[1] = A.shape[1] - 1
    iv[2] = A.shape[1]
    iv[3] = 0
    _dpbtrf(ch.ctypes, iv[0:].ctypes, iv[1:].ctypes, A.ctypes, iv[2:].ctypes, iv[3:].ctypes)
    return iv[3] == 0


@njit(cache=True)
def pbtrs(Lf, Y):
    """Y <- (L L^T)^-1 Y for each row of the C-ordered Y (nr, n), factor Lf from :func:`pbtrf`."""
    ch = np.empty(1, np.uint8)
    ch[0] = 76
    iv = np.empty(6, np.int32)
    iv[0] = Lf.shape[0]
    iv[1] = Lf.shape[1] - 1
    iv[2] = Y.shape[0]
    iv[3] = Lf.shape[1]
    iv[4] = Y.shape[1]
    iv[5] = 0
    _dpbtrs(ch.ctypes, iv[0:].ctypes, iv[1:].ctypes, iv[2:].ctypes, Lf.ctypes, iv[3:].ctypes, Y.ctypes,
            iv[4:].ctypes, iv[5:].ctypes)


if _nb_config.DISABLE_JIT:  # interpreted stand-ins (the registered symbols cannot be called from Python)
    from scipy.linalg import lapack as _lapack

    def pbtrf(A):  # noqa: F811
        c, info = _lapack.dpbtrf(np.ascontiguousarray(A.T), lower=1)
        A[:, :] = c.T
        return info == 0

    def pbtrs(Lf, Y):  # noqa: F811
        x, info = _lapack.dpbtrs(np.ascontiguousarray(Lf.T), Y.T, lower=1)
        Y[:, :] = x.T
