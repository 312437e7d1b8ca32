"""Rule `operator`: mesh, assemble and condense one geometry (or, for a banded geometry, assemble
its band operator, frontpile.band_operator); save it as .npz (atomic: frontpile.io.atomic_path)."""

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from common import setup_logging  # noqa: E402

from frontpile import make_params  # noqa: E402
from frontpile.band_operator import build_band_operator  # noqa: E402
from frontpile.operator import build_operator  # noqa: E402

log = setup_logging(snakemake)  # noqa: F821
geometry = dict(snakemake.params.geometry)  # noqa: F821
solver = geometry.pop("solver", "dense")  # only a banded geometry names its store (frontpile.plan)
p = make_params(geometry)
log.info("building the %s operator of %s", solver, geometry)
t0 = time.perf_counter()
op = build_band_operator(p) if solver == "banded" else build_operator(p)
op.save(snakemake.output.operator)  # noqa: F821
if solver == "banded":
    log.info("done in %.1f s: %d free DOFs, half-bandwidth %d", time.perf_counter() - t0, op.n_f, op.w)
else:
    log.info("done in %.1f s: %d interface DOFs, %d DOFs in total", time.perf_counter() - t0, op.n_b, op.n_dof)
