"""Rule `simulate`: one batch spec -> its four tidy Parquet tables (frontpile.batch.run_batch).

Tables (one row per ...): trajectories (curve sample; only if the scene records curves), peaks
(stick-slip peak), profiles (spring per stored snapshot) and stats (trajectory).  Every row carries
the model parameters as columns and every file the parameters, seeds, engine, package version and
git commit as metadata.  The operator is dense (condensed) or, for a banded point, the band one.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))  # noqa: F821
from common import provenance, setup_logging, write_parquet  # noqa: E402

from frontpile import make_params  # noqa: E402
from frontpile.batch import TABLES, run_batch  # noqa: E402
from frontpile.band_operator import load_band_operator  # noqa: E402
from frontpile.operator import load_operator  # noqa: E402

log = setup_logging(snakemake)  # noqa: F821
spec = snakemake.params.spec  # noqa: F821
# Fault injection for the tests (config debug.fail_once, off by default; see rules/common.smk):
# the chosen job fails on its first attempt, so that a retry has to complete it.
if snakemake.params.get("fail_once") and snakemake.resources.get("attempt_no", 1) == 1:  # noqa: F821
    raise RuntimeError(f"frontpile debug.fail_once: forced failure of {spec['scene']}/{spec['point']}/"
                       f"{spec['first']}-{spec['last']} on attempt 1")
# the operator of the point's store (frontpile.plan): banded points name it in the spec, dense ones not
load = load_band_operator if spec.get("solver") == "banded" else load_operator
op = load(snakemake.input.operator, make_params(spec["params"]))  # noqa: F821
tables, meta = run_batch(spec, operator=op, log=log)
meta = provenance(**meta)
for name in TABLES:
    write_parquet(tables[name], getattr(snakemake.output, name), meta)  # noqa: F821
log.info("wrote " + ", ".join(f"{name}: {len(tables[name])} rows" for name in TABLES))
