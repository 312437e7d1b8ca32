# Snakemake 9 profile for running frontpile's workflow on a SLURM cluster.
#
#   snakemake --profile profiles/slurm ...        (needs: pip install snakemake-executor-plugin-slurm)
#
# Keys are snakemake's command-line options without the leading "--"; anything given on the
# command line overrides this file. Tested with snakemake 9.27.1 and
# snakemake-executor-plugin-slurm 2.8.0 against Slurm 22.05 (Debian 12), see .ci/slurm/NOTES.md.
#
# What a user typically changes is marked  >>> CHANGE <<<.

executor: slurm

# How many SLURM jobs snakemake keeps submitted (queued or running) at once.
jobs: 50

# Cap on the CPUs a single submission may ask for. Grouped jobs (see group-components) sum
# their resources; snakemake limits a group to this many cores and runs the rest of the group
# one after another inside the allocation. A group asking for more CPUs than any node has would
# stay PENDING forever.  >>> CHANGE to the CPUs of one node of your partition <<<
cores: 2

# Failed jobs are resubmitted this many times; rules can grow their request with the attempt,
# e.g.  resources: mem_mb=lambda wc, attempt: 2000 * attempt
retries: 2

# Resources of every rule that does not set its own. The workflow's simulation rules derive
# runtime / mem_mb / cpus_per_task from the parameter point (a large-L job asks for more),
# so these are only portable fallbacks.
default-resources:
  # >>> CHANGE: your cluster's partition (sinfo -s lists them) <<<
  - slurm_partition=debug
  # >>> CHANGE (if your cluster wants one): the account to charge, e.g. slurm_account=myproject.
  #     Without it the plugin tries to guess one via sacct and otherwise submits without -A;
  #     on a cluster without accounting use  slurm-no-account: true  below instead.
  # - slurm_account=myproject
  - runtime=10          # minutes (sbatch --time)
  - mem_mb=1000         # MB per job (sbatch --mem)
  - cpus_per_task=1

# Short jobs: groups of a rule's jobs submitted together as one SLURM job. A rule joins a group
# with `group: "<name>"` in the Snakefile; "<name>=N" puts N connected components (here:
# independent parameter points) into one submission. >>> CHANGE N to taste <<<
group-components:
  - short=5

# ---- executor plugin settings (snakemake --help | grep -A3 -- --slurm-) --------------------
# Poll job states with squeue, not sacct: sacct needs slurmdbd accounting, and without it fails
# and snakemake waits forever. The plugin still falls back to sacct (if installed) unless the
# cluster's MinJobAge >= 3 x slurm-init-seconds-before-status-checks; check it with
#   scontrol show config | grep MinJobAge      (Slurm's default is 300 s)
# On a cluster with working accounting, sacct is the more robust choice.
slurm-status-command: squeue
# Seconds before the first status check (plugin default 40); later checks back off by 10 s up
# to 180 s while nothing finishes.
slurm-init-seconds-before-status-checks: 5
# SLURM logs of failed jobs are kept under .snakemake/slurm_logs/; successful ones are deleted.
# slurm-keep-successful-logs: true
# slurm-no-account: true
# slurm-qos: normal
# slurm-reservation: myreservation

# Keep going with independent jobs when one fails (after its retries), report all at the end.
keep-going: true
# Cluster file systems can lag: wait this long for an output file to appear on the submit host.
latency-wait: 60
printshellcmds: true
