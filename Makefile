# frontpile: `make test` runs the test suite, `make demo` simulates one trajectory.
# Both create ./.venv on first use (override: make test VENV=/path/to/venv PYTHON=python3.11; that venv
# then gets the lock's exact versions installed into it, replacing what it had).
# The venv holds the exact versions of requirements/lock.txt (`make lock` re-resolves it), installed by uv.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.frontpile-installed
LOCK   := requirements/lock.txt
DEMO   := results/demo

.PHONY: help venv lock uv-lock test lint demo docs readme clean

help:  ## list the targets
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed 's/:.*## /\t/'

$(PY):
	$(PYTHON) -m venv $(VENV)

# uv installs (faster than pip on a fresh machine: parallel downloads, the bytecode compiled on
# every core) and re-resolves the lock. It is itself pinned, with the sha256 of every
# wheel, in requirements/uv.txt, and installed by pip into build/uv-venv/ on first use.
UV_PIN := requirements/uv.txt
UV_BIN := build/uv-venv/bin/uv

$(UV_BIN): $(UV_PIN)
	$(PYTHON) -m venv build/uv-venv
	build/uv-venv/bin/python -m pip install --quiet --require-hashes -r $(UV_PIN)
	@touch $@

# Every package from the lock (hash-checked), then frontpile itself without dependencies, built by
# the locked setuptools. The stamp holds the lock's sha256 (tests/test_lock.py compares it); it is
# remade, and the venv re-installed, whenever the lock or pyproject.toml changes. A package the new
# lock no longer has stays installed (neither installer removes it): `rm -rf .venv` for a clean one.
# `make venv PIP=1` installs with the venv's own pip instead of uv (the same hash-checked lock; for a
# machine that reaches a package index only through pip's configuration).
ifdef PIP
INSTALL := $(PY) -m pip install --quiet
INSTALLER :=
else
INSTALL := $(UV_BIN) pip install --quiet --python $(PY) --compile-bytecode
INSTALLER := $(UV_BIN)
endif

$(STAMP): $(LOCK) pyproject.toml | $(PY) $(INSTALLER)
	@rm -f $@
	$(INSTALL) --require-hashes -r $(LOCK)
	$(INSTALL) --no-deps --no-build-isolation -e .
	@$(PY) -c "import hashlib, sys; print(hashlib.sha256(open(sys.argv[1], 'rb').read()).hexdigest(), sys.argv[1])" $(LOCK) > $@

venv: $(STAMP)  ## create .venv with the exact versions of requirements/lock.txt, frontpile editable

# `make lock` re-resolves the lock from pyproject.toml (dependencies + test and workflow extras) and
# requirements/lock.in (the SLURM plugin, the build backend) for Python 3.11 on Linux x86-64, with
# the sha256 of every file, and keeps each pin that still fits; `make lock UPGRADE=1` moves every
# package to its newest fitting version. `make uv-lock UV_VERSION=x.y.z` re-pins uv itself.
UV ?= $(UV_BIN)

lock: | $(UV)  ## re-resolve requirements/lock.txt with uv (keeps pins; UPGRADE=1 upgrades every package)
	$(UV) pip compile pyproject.toml requirements/lock.in --extra test --extra workflow \
		--generate-hashes --python-version 3.11 --python-platform x86_64-manylinux_2_28 \
		--custom-compile-command "make lock" $(if $(UPGRADE),--upgrade) --quiet -o $(LOCK)

uv-lock: | $(UV)  ## re-pin requirements/uv.txt to UV_VERSION (with the hash of every wheel)
	@test -n "$(UV_VERSION)" || { echo "make uv-lock: give the version, e.g. make uv-lock UV_VERSION=0.13.15" >&2; exit 1; }
	echo "uv==$(UV_VERSION)" | $(UV) pip compile - --generate-hashes --python-version 3.11 --python-platform x86_64-manylinux_2_28 \
		--custom-compile-command "make uv-lock" --quiet -o $(UV_PIN)

# -rs lists every skipped test with its reason. The tests run in the files' order; SHUFFLE=1 runs them in
# a random order (pytest-randomly prints its seed), SHUFFLE=<seed> repeats that order.
SHUFFLE ?=
SHUFFLE_ARGS := $(if $(SHUFFLE),$(if $(filter 1,$(SHUFFLE)),,--randomly-seed=$(SHUFFLE)),-p no:randomly)
test: $(STAMP)  ## lint (ruff, pyproject.toml) and run the test suite (fails if no test ran; SHUFFLE=1: in a random order)
	$(VENV)/bin/ruff check --quiet .
	$(PY) -m pytest -q -rs --durations=15 $(SHUFFLE_ARGS)

lint: $(STAMP)  ## ruff alone (pyflakes, pycodestyle, import order, bugbear: pyproject.toml [tool.ruff])
	$(VENV)/bin/ruff check .

demo: $(STAMP)  ## one trajectory of the thin default (L = 150 d, H = 10 d) -> results/demo/
	@mkdir -p $(DEMO)
	$(VENV)/bin/frontpile simulate --set L=1500 --set H=100 --json \
		--out $(DEMO)/traj.parquet --plot $(DEMO)/traj.png

RESULTS ?= results
docs: $(STAMP)  ## regenerate the generated blocks of README.md and docs/ (params, bench tables, findings of RESULTS=results) and docs/img's pictures
	$(PY) docs/generate.py --results $(RESULTS)

readme: docs  ## the same as `make docs`

clean:  ## remove results/demo (never .venv)
	rm -rf $(DEMO)

# ---- the paper's Snakemake workflow (Snakefile, workflow/, config/) -------------------------------
SNAKEMAKE := $(VENV)/bin/snakemake

.PHONY: paper quick bench sensitivity extended drop-overlay overlays study stale prune

# Overlays add up: a results tree remembers the overlays run into it (RESULTS/overlays.txt, written by
# each overlay target, frontpile.overlays), and every target below runs Snakemake with the config plus
# all of them, in the order applied. `make drop-overlay OVERLAY=...` removes one from the tree.
OVERLAYS_OF = $(PY) -m frontpile.overlays --outdir $(RESULTS)
# CONFIG: your own config file(s), on top of the tracked config and the tree's overlays, e.g.
# `make paper CONFIG=my.yaml`. The workflow records it in the tree as an overlay once it has planned
# the run (FRONTPILE_REGISTER, rules/common.smk), so later targets on the tree keep it. DRY=1: a dry
# run (snakemake -n) shows what the change (or an overlay target: make extended DRY=1) re-runs;
# nothing runs and nothing is recorded.
CONFIG ?=
DRY ?=
# $(call on_tree,[--add FILE ...],[BASE FILE]): Snakemake, then the report, on RESULTS with its overlays.
# The tree records its base config file (FRONTPILE_BASE, as the overlays), so `make stale`, `make prune`
# and the overlay targets on it (RESULTS=results/quick) judge and run it against the config it was made with.
define on_tree
	@args="$$($(OVERLAYS_OF) $(if $(DRY),$(subst --add,--with,$(1)),$(1)) $(foreach f,$(2),--base $(f)) $(foreach f,$(CONFIG),--with $(f)))" || exit 2; \
	echo "$(SNAKEMAKE) --profile profiles/local $$args$(if $(DRY), --dry-run)"; \
	$(if $(DRY),$(SNAKEMAKE) --profile profiles/local $$args --dry-run,\
	FRONTPILE_BASE="$(2)" FRONTPILE_REGISTER="$(CONFIG)" $(SNAKEMAKE) --profile profiles/local $$args && \
	$(SNAKEMAKE) --profile profiles/local $$args --report $(RESULTS)/report.html)
endef

paper: $(STAMP)  ## full reproduction: every figure and the paper check -> results/, report -> results/report.html (with the tree's overlays; CONFIG=my.yaml: yours on top; DRY=1: what would run)
	$(call on_tree,)

quick: RESULTS = results/quick
quick: $(STAMP)  ## quick scene set (minutes on 2 cores) -> results/quick/, report -> results/quick/report.html
	$(call on_tree,,config/quick.yaml)

bench: $(STAMP)  ## speed against error (tens of minutes on 2 cores) -> results/bench/ (tables, figures, bench.md)
	$(SNAKEMAKE) --profile profiles/local bench

sensitivity: $(STAMP)  ## after `paper`: the F_S(L) slope under the other dU choices and a longer window -> results/figures/sensitivity.*
	$(call on_tree,--add config/sensitivity.yaml)

# EXTENDED: more overlays on top of config/extended.yaml, registered with it, e.g. config/extended_2core.yaml
# (the part one 2-core machine affords: L up to 3000 d; `make drop-overlay OVERLAY=config/extended_2core.yaml`
# before a full `make extended`).
EXTENDED ?=
extended: $(STAMP)  ## after `paper`: F_S(L) out to L = 5000 d and fronts, thin (hours: config/extended.yaml) -> results/figures/fronts_L.*, size_law.* redrawn
	$(call on_tree,--add config/extended.yaml $(foreach f,$(EXTENDED),--add $(f)))

overlays: $(STAMP)  ## list the overlays run into RESULTS (results/overlays.txt), in the order applied
	@$(OVERLAYS_OF) --list

drop-overlay: $(STAMP)  ## forget an overlay of RESULTS: make drop-overlay OVERLAY=config/sensitivity.yaml (its files stay; `make stale` lists them)
	@test -n "$(OVERLAY)" || { echo "make drop-overlay: name the overlay, e.g. make drop-overlay OVERLAY=config/sensitivity.yaml" >&2; exit 2; }
	@$(OVERLAYS_OF) --drop $(OVERLAY)

study: $(STAMP)  ## your own sweep, alone: make study STUDY=config/studies/e_kon.yaml -> results/studies/<name>/ (+ report.html)
	@test -n "$(STUDY)" || { echo "make study: name the study file, e.g. make study STUDY=config/studies/e_kon.yaml" >&2; exit 2; }
	@$(PY) -m frontpile.study $(STUDY) >/dev/null
	$(SNAKEMAKE) -s workflow/study.smk --profile profiles/local --config study=$(STUDY)
	$(SNAKEMAKE) -s workflow/study.smk --profile profiles/local --config study=$(STUDY) \
		--report $$($(PY) -m frontpile.study $(STUDY))/report.html

stale: $(STAMP)  ## list files under RESULTS/data and RESULTS/operators that the tree's config (its recorded base, e.g. RESULTS=results/quick) and overlays no longer produce
	$(PY) workflow/stale.py --outdir $(RESULTS)

prune: $(STAMP)  ## move those files to RESULTS/stale/<UTC time>/ (nothing is deleted)
	$(PY) workflow/stale.py --outdir $(RESULTS) --move
