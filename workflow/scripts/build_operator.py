"""Rule `operator`: mesh, assemble and condense one geometry; save it as .npz."""

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from common import setup_logging  # noqa: E402

from frontpile import make_params  # noqa: E402
from frontpile.operator import build_operator  # noqa: E402

log = setup_logging(snakemake)  # noqa: F821
p = make_params(snakemake.params.geometry)  # noqa: F821
log.info("building the operator of %s", snakemake.params.geometry)  # noqa: F821
t0 = time.perf_counter()
op = build_operator(p)
op.save(snakemake.output.operator)  # noqa: F821  (atomic: frontpile.io.atomic_path)
log.info("done in %.1f s: %d interface DOFs, %d DOFs in total", time.perf_counter() - t0, op.n_b, op.n_dof)
