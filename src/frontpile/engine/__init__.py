"""The compiled engines (numba): ``exact`` (event-driven, continuous u) and ``stepped`` (fixed dt).

Module map (each module one idea; nothing here is imported by this ``__init__``, so
``frontpile.engine.layout`` can be read without compiling anything):

``layout``    names of every slot, record / pool / snapshot column, marker and size (pure Python)
``jit``       ``njit`` for every compiled module, and numba's optimisation level, set once (-O2)
``pack``      the one set-up of the state arrays, shared by exact, stepped and naive
``blas``      BLAS / LAPACK symbols callable from numba (dsyrk, Cholesky inverse), interpreted stand-ins
``terms``     the Sherman-Morrison terms both stores keep: append, right-hand side, drift, residual
``inverse``   the dense store: the inverse's rows, fold, rebuild, refinement, compliance reads
``banded``    the banded store: band factor solves, rebuild, refinement, compliance solves
``store``     the one interface to the stores (dispatch on the state's flag) and the keep-accurate schedule
``state_of_u`` the state as a function of u: spring extensions, friction, reaction, dU matrix
``naive``     the full-FE reference engine (pure Python, a sparse solve per state; the kernels' decisions)
``kinetics``  the attachment law and the breaking laws (the only place they are written)
``records``   event rows, force profiles, the online Phase-4 peak count
``events``    one break or attachment applied to the state (then the threshold avalanche)
``exact``     the event-driven loop as named steps (next break, horizon, pools, thinning)
``stepped``   the fixed-step loop

Units: nm, pN, s.  Rates are per second; hazards in u are rates / V.  Only ``np.random.random()`` is
drawn (numba's generator is numpy's legacy MT19937, so the pure-Python ``naive`` engine with
``RandomState(seed)`` sees the same stream as ``stepped``).

A constant argument of a call between compiled functions is written ``np.int64(0)`` or
``np.bool_(False)``, never ``0`` or ``False``, and no argument is left to its default: numba compiles
a function once more for every literal or omitted argument, which made the first compilation of a
clean clone much longer (tests/test_engine.py checks that each function has one signature).
"""

#: the engines :func:`frontpile.simulate.simulate` runs (the command line's ``--engine`` choices)
ENGINES = ("exact", "stepped", "naive")
