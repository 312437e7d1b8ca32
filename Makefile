# frontpile: `make test` runs the test suite, `make demo` simulates one trajectory.
# Both create ./.venv on first use (override: make test VENV=/path/to/venv PYTHON=python3.11).

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.frontpile-installed
DEMO   := results/demo

.PHONY: help venv test demo readme clean

help:  ## list the targets
	@grep -E '^[a-z]+:.*## ' $(MAKEFILE_LIST) | sed 's/:.*## /\t/'

$(PY):
	$(PYTHON) -m venv $(VENV)

$(STAMP): pyproject.toml | $(PY)
	$(PY) -m pip install --quiet -e '.[test,workflow]'
	@touch $@

venv: $(STAMP)  ## create .venv and install frontpile with its test and workflow extras

test: $(STAMP)  ## run the test suite (fails if no test ran)
	$(PY) -m pytest -q

demo: $(STAMP)  ## one trajectory of the thin default (L = 150 d, H = 10 d) -> results/demo/
	@mkdir -p $(DEMO)
	$(VENV)/bin/frontpile simulate --set L=1500 --set H=100 --json \
		--out $(DEMO)/traj.parquet --plot $(DEMO)/traj.png

readme: $(STAMP)  ## regenerate the parameter table in README.md from frontpile.params
	$(PY) -c "from frontpile.cli import update_readme_table as u; u('README.md')"

clean:  ## remove results/demo (never .venv)
	rm -rf $(DEMO)

# ---- the paper's Snakemake workflow (Snakefile, workflow/, config/) -------------------------------
SNAKEMAKE := $(VENV)/bin/snakemake

.PHONY: paper quick bench faithful sensitivity extended stale prune

paper: $(STAMP)  ## full reproduction: every figure and the paper check -> results/, report -> results/report.html
	$(SNAKEMAKE) --profile profiles/default
	$(SNAKEMAKE) --profile profiles/default --report results/report.html

quick: $(STAMP)  ## quick scene set (a few minutes on 2 cores) -> results/quick/, report -> results/quick/report.html
	$(SNAKEMAKE) --profile profiles/default --configfile config/quick.yaml
	$(SNAKEMAKE) --profile profiles/default --configfile config/quick.yaml --report results/quick/report.html

bench: $(STAMP)  ## speed against error (~20-25 min on 2 cores) -> results/bench/ (tables, figures, bench.md)
	$(SNAKEMAKE) --profile profiles/default bench

faithful: $(STAMP)  ## after `paper`: add the batches up to 100 trajectories at every F_s / F_S point (42 min more)
	$(SNAKEMAKE) --profile profiles/default --configfile config/faithful.yaml
	$(SNAKEMAKE) --profile profiles/default --configfile config/faithful.yaml --report results/report.html

sensitivity: $(STAMP)  ## after `paper`: the F_S(L) slope under the other dU choices and a longer window -> results/figures/sensitivity.*
	$(SNAKEMAKE) --profile profiles/default --configfile config/sensitivity.yaml
	$(SNAKEMAKE) --profile profiles/default --configfile config/sensitivity.yaml --report results/report.html

extended: $(STAMP)  ## after `paper`: F_S(L) out to L = 5000 d, thin (hours: see config/extended.yaml) -> results/figures/size_law.*
	$(SNAKEMAKE) --profile profiles/default --configfile config/extended.yaml
	$(SNAKEMAKE) --profile profiles/default --configfile config/extended.yaml --report results/report.html

stale: $(STAMP)  ## list files under results/data and results/operators that the config no longer produces
	$(PY) workflow/stale.py

prune: $(STAMP)  ## move those files to results/stale/<UTC time>/ (nothing is deleted)
	$(PY) workflow/stale.py --move
