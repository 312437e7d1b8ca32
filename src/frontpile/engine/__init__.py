"""The compiled engines (numba): ``exact`` (event-driven, continuous u) and ``stepped`` (fixed dt).

The seam (``__all__``): :func:`prepare` sets up a state of a run on an operator's store, :func:`drive`
runs it (:mod:`frontpile.engine.run`); :func:`frontpile.simulate.simulate`, the tests and the
benchmarks set up and drive the engine through these two names only.  They load on first use, so
importing this package (for :data:`ENGINES`, or ``frontpile.engine.layout``) compiles nothing.

Module map (each module one idea):

``run``       the seam: prepare a state, drive it (pause points, buffer growth, stop reasons)
``layout``    names of every slot, record / pool / snapshot column, marker and size (pure Python)
``jit``       ``njit`` for every compiled module, and numba's optimisation level, set once (-O2)
``pack``      the one set-up of the state arrays, shared by exact, stepped and naive
``store/``    the store of K_A^-1, one folder: its interface (dispatch on the state's flag) and the
              keep-accurate schedule (``__init__``), the terms both stores keep (``terms``), the dense
              store (``dense``), the banded store (``banded``), the first inverse or factor
              (``initial``), the BLAS / LAPACK symbols callable from numba (``blas``, ``band_lapack``)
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
a function once more for every literal or omitted argument, which lengthens the first compilation of
a clean clone (tests/test_engine.py checks that each function has one signature).
"""

#: the engines :func:`frontpile.simulate.simulate` runs (the command line's ``--engine`` choices)
ENGINES = ("exact", "stepped", "naive")

__all__ = ["ENGINES", "prepare", "drive", "events_of"]


def __getattr__(name):  # the seam loads on first use (PEP 562)
    if name in ("prepare", "drive", "events_of"):
        from . import run

        return getattr(run, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
