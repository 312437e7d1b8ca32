"""Names of every slot of the engine's state arrays, record columns, pool columns, markers and sizes.

The compiled loops take plain numpy arrays (numba has no cheap structs); this module is the one place
that says what each position of them holds.  Pure Python, no numba: :mod:`frontpile.trajectory` and
the tests read it without compiling anything.

Arrays (built by :func:`frontpile.engine.pack.pack`):

``cst`` (float, ``N_CST``)
    constants of the run, ``C_*``
``flg`` (int, ``N_FLG``)
    integer settings, ``F_*`` (the breaking law's code is ``flg[F_LAW]``, see
    :mod:`frontpile.engine.kinetics`)
``stv`` (float, ``N_STV``) / ``sti`` (int, ``N_STI``)
    running state, ``S_*`` / ``I_*``; ``STV_INIT`` is ``stv`` at the start
``evf`` (float, cap x ``N_EVF``) / ``evi`` (int, cap x ``N_EVI``)
    one row per event, columns ``EF_*`` / ``EI_*``
``pool_f`` (float, n x ``N_PF``) / ``pool_i`` (int, n x ``N_PI``)
    candidate events of the exact engine's thinning window, columns ``PF_*`` / ``PI_*``
``snap`` (float, n_snap x N x ``N_SNAP``)
    interface force profiles, columns ``SN_*``
"""

from __future__ import annotations

import math

# ----------------------------------------------------------------------------- event kinds
EV_BREAK = 1
EV_ATTACH = 2

# ----------------------------------------------------------------------------- markers
#: ``site[i]`` of a detached spring (far from any real site index, so a stray use shows at once)
DETACHED = -(1 << 40)
#: ``occ[j + off]`` of a free site
FREE = -1
#: ``snap[..., SN_SITE]`` of a detached spring
SNAP_DETACHED = -1.0

# ----------------------------------------------------------------------------- status codes of the loops
ST_DONE = 0  # reached u_stop
ST_FULL = 1  # event buffer full: grow and call again
ST_SINGULAR = 2  # the state cannot be solved (why: sti[I_WHY])
ST_PEAKS = 3  # the requested number of Phase-4 peaks was seen
ST_POOL = 4  # candidate pool full: grow and call again

# why a loop returned ST_SINGULAR (sti[I_WHY])
WHY_ROLLER = 1  # a roller grip and the last attached spring breaks: nothing holds the body vertically
WHY_ILLCOND = 2  # a Sherman-Morrison denominator vanished: the interface system is numerically singular

# ----------------------------------------------------------------------------- float constants cst
C_K = 0  # spring stiffness k, pN/nm
C_FB = 1  # breaking force f_b, pN
C_KBT = 2  # thermal energy, pN nm
C_KON = 3  # attempt rate of attachment k_on0, 1/s
C_KOFF = 4  # Bell's zero-force rate k_off0, 1/s
C_V = 5  # grip speed, nm/s
C_D = 6  # site spacing, nm
C_ECUT = 7  # energy cut-off of the attachment candidates, pN nm
C_PROM = 8  # prominence of the online peak count, pN
C_TOL = 9  # relative tolerance on the squared breaking extension
C_DT = 10  # time step of the stepped engine, s (0 for exact)
C_UMAX = 11  # end of the run, nm
C_SCN = 12  # bound on |K_A|_inf for the backward error
N_CST = 13

# ----------------------------------------------------------------------------- int settings flg
F_LAW = 0  # breaking law code (kinetics.LAW_*)
F_DUMODE = 1  # attachment energy dU (DU_MODES)
F_MAXPEAKS = 2  # stop after this many Phase-4 peaks (0: never)
F_REFACT = 3  # events between rebuilds of the inverse
F_OFF = 4  # offset of site 0 in occ
F_ROLLER = 5  # 1 for a roller grip
F_CHECK = 6  # events between residual checks
F_STORE = 7  # the store of K_A^-1: STORE_DENSE (engine.store.dense) or STORE_BANDED (engine.store.banded)
N_FLG = 8

# ----------------------------------------------------------------------------- float state stv
S_U = 0  # grip displacement reached
S_UP4 = 1  # u at which the last original spring broke (start of Phase 4), nan before
S_PK = 2  # running maximum of F (peak count)
S_DRIFT = 3  # largest drift measured at a rebuild
S_UPK = 4  # u of the running maximum
S_ERR = 5  # accumulated error bound of the updates since the last check
S_TR = 6  # running trough of F while slipping
N_STV = 7
STV_INIT = (0.0, math.nan, -math.inf, 0.0, 0.0, 0.0, 0.0)

# ----------------------------------------------------------------------------- int state sti
I_NEV = 0  # events recorded
I_NBROKEN = 1  # original springs broken at least once
I_PEAKS = 2  # Phase-4 peaks counted
I_SINCE = 3  # updates since the last rebuild
I_NREF = 4  # rebuilds of the inverse
I_SNAP = 5  # snapshots taken
I_NATT = 6  # springs attached
I_M = 7  # stored Sherman-Morrison terms
I_NORIG = 8  # original springs
I_WHY = 9  # why ST_SINGULAR (WHY_*)
I_SLIP = 10  # 1 while slipping (peak count)
I_NCHK = 11  # drift measurements
I_NWIN = 12  # windows of the exact loop (passes that pooled candidates; the cost breakdown's counts)
I_NFOLD = 13  # folds of the stored update terms into P0
I_NRES = 14  # residual checks (keep_accurate's O(n^2) passes)
N_STI = 15

# ----------------------------------------------------------------------------- event record evf / evi
EF_U = 0  # u of the event, nm
EF_FB = 1  # friction just before, pN
EF_FA = 2  # friction just after, pN
EF_SLOPE = 3  # dF/du after, pN/nm
EF_FR = 4  # grip reaction after, pN
EF_FMAX = 5  # largest attached spring force after (threshold laws), pN
N_EVF = 6
EI_KIND = 0  # EV_BREAK or EV_ATTACH
EI_SPRING = 1  # spring index
EI_SITE = 2  # site index
EI_NATT = 3  # springs attached after
N_EVI = 4

# ----------------------------------------------------------------------------- candidate pool
# a row is a break of one attached spring, or the attachment of one detached spring to any of the
# PI_NOPEN open sites in its reach (each bounded by the same PF_BOUND: the row's total is PI_NOPEN x
# PF_BOUND, and the draw picks the site uniformly among them; exact.thinning)
PF_CUM = 0  # cumulative total bound (the draw searches it)
PF_BOUND = 1  # the rate bound of one candidate event of this row over the window, 1/s
PF_Q00 = 2  # attachments: the spring's energy matrix Q (dU = 1/2 g^T Q g), entries 00, 01, 11
PF_Q01 = 3
PF_Q11 = 4
N_PF = 5
PI_KIND = 0  # EV_BREAK or EV_ATTACH
PI_SPRING = 1
PI_SITE = 2  # attachments: the first site in reach (index j, site x = j d)
PI_NOPEN = 3  # attachments: open sites in reach; breaks: 1
N_PI = 4

# ----------------------------------------------------------------------------- snapshots
SN_FX = 0  # force of the spring on the body, x, pN
SN_FY = 1  # y
SN_ATT = 2  # 1.0 attached, 0.0 detached
SN_SITE = 3  # site index (SNAP_DETACHED if detached)
N_SNAP = 4

# ----------------------------------------------------------------------------- sizes
#: sites kept beyond the cut-off radius on each side of the lattice
SITE_MARGIN = 16
#: extra sites at the far end of the lattice
SITE_TAIL = 16
#: smallest event buffer
EV_CAP_MIN = 1 << 15
#: event buffer rows per spring at the start, plus a constant
EV_CAP_PER_SPRING = 16
EV_CAP_EXTRA = 64
#: room the loops keep free in the event buffer before starting a step (one avalanche: <= 4 N + 8)
EV_ROOM_PER_SPRING = 4
EV_ROOM_EXTRA = 8
#: first size of the candidate pool: per spring its cut-off window (2 off sites) plus POOL_PER_SPRING
#: sites, one break per spring, plus POOL_EXTRA
POOL_PER_SPRING = 8
POOL_EXTRA = 16
#: first size of the stepped engine's per-spring candidate buffers (grown when full)
RATES_START = 4096
#: relative tolerance on the squared breaking extension (cst[C_TOL])
BREAK_TOL = 1e-12

#: stores of K_A^-1 (flg[F_STORE])
STORE_DENSE = 0
STORE_BANDED = 1

#: attachment energy modes (flg[F_DUMODE])
DU_MODES = {"spring": 0, "relaxed": 1, "total": 2}
