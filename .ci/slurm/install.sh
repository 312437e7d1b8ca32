#!/usr/bin/env bash
# Idempotent install of a single-node SLURM for the cluster-submission test:
#   - Debian's slurm-wlm + munge (apt-get, non-interactive)
#   - snakemake-executor-plugin-slurm into the active Python environment
# Safe to call repeatedly: apt/pip steps are skipped when already satisfied.
# Needs root (apt-get). Usage, with the venv active:  source .venv/bin/activate && bash .ci/slurm/install.sh
set -euo pipefail

# Version pin of the Snakemake SLURM executor plugin (verified with snakemake 9.27.1, see NOTES.md).
SLURM_PLUGIN_SPEC="${SLURM_PLUGIN_SPEC:-snakemake-executor-plugin-slurm==2.8.0}"

log() { echo "[slurm-install] $*" >&2; }

need_apt=0
for bin in slurmctld slurmd sbatch squeue sinfo munged; do
    if ! command -v "$bin" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$bin" ]; then
        need_apt=1
    fi
done

if [ "$need_apt" = 1 ]; then
    if [ "$(id -u)" != 0 ]; then
        log "need root to apt-get install slurm-wlm munge"; exit 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    log "apt-get install slurm-wlm munge"
    apt_install() {
        apt-get install -y -qq --no-install-recommends -o DPkg::Lock::Timeout=300 \
            -o Dpkg::Options::=--force-confdef -o Dpkg::Options::=--force-confold \
            slurm-wlm munge >/dev/null
    }
    # 'apt-get update' first if the package lists do not know slurm-wlm yet; if the lists are
    # stale (install fails, e.g. a 404 for a superseded .deb), update and try once more.
    if ! apt-cache show slurm-wlm >/dev/null 2>&1; then
        apt-get update -qq -o DPkg::Lock::Timeout=300
    fi
    if ! apt_install; then
        log "apt-get install failed; apt-get update and retry"
        apt-get update -qq -o DPkg::Lock::Timeout=300
        apt_install
    fi
else
    log "slurm-wlm and munge already installed"
fi

PY="${PYTHON:-python}"
if ! command -v "$PY" >/dev/null 2>&1; then PY=python3; fi
want_ver="${SLURM_PLUGIN_SPEC##*==}"
have_ver="$("$PY" -c 'import importlib.metadata as m; print(m.version("snakemake-executor-plugin-slurm"))' 2>/dev/null || true)"
if [ "$have_ver" = "$want_ver" ]; then
    log "$SLURM_PLUGIN_SPEC already installed"
else
    log "pip install $SLURM_PLUGIN_SPEC (into $("$PY" -c 'import sys; print(sys.prefix)'))"
    "$PY" -m pip install -q "$SLURM_PLUGIN_SPEC"
fi

# (not `sinfo --version`: without a slurm.conf it tries a DNS SRV lookup and fails)
log "slurm: $(dpkg-query -W -f='${Version}' slurm-wlm), munge: $(dpkg-query -W -f='${Version}' munge)"
log "plugin: $("$PY" -c 'import importlib.metadata as m; print(m.version("snakemake-executor-plugin-slurm"))')"
