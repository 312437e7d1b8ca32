# Snakemake 9 profile for running frontpile's workflow on a SLURM cluster.
#
#   snakemake --profile profiles/slurm ...
#                                (the plugin is in requirements/lock.txt: `make venv` installs it)
#
# This profile is all a cluster run takes: the local settings (`cores: all` and the rest) are in
# profiles/local, which the Makefile names, and the workflow has no profiles/default (the profile
# snakemake applies implicitly to every run). A run of more than one core on SLURM stops with an
# error before submitting anything (check_cluster_cores in workflow/rules/shared.smk).
#
# Keys are snakemake's command-line options without the leading "--"; anything given on the
# command line overrides this file. Tested with snakemake 9.27.1 and
# snakemake-executor-plugin-slurm 2.8.0 against Slurm 22.05 (Debian 12), see .ci/slurm/NOTES.md.
#
# What a user typically changes is marked  >>> CHANGE <<<.

executor: slurm

# How many SLURM jobs snakemake keeps submitted (queued or running) at once.
jobs: 50

# CPUs of one group submission (see group-components), and the cap on any rule's threads.
# Grouped jobs are sized as if they ran side by side up to this many cores, but the SLURM plugin
# (2.8.0, with snakemake-executor-plugin-slurm-jobstep 0.6.1) runs the jobs of a group one after
# another inside the allocation (github.com/snakemake/snakemake-executor-plugin-slurm/issues/469). With 1, a group asks for 1 CPU, the largest
# memory of its jobs and the sum of their runtimes, which is what it uses. With 2 (measured on
# the test cluster: a group of 4 jobs of runtime=2) it asks for 2 CPUs, twice the memory and
# --time=4, runs exactly as long, and the second CPU idles; the --time then covers only half of
# the jobs' runtimes. Every rule of this workflow is single-threaded, so 1 costs nothing. Raise
# it only for multi-threaded rules, never above the CPUs of one node (such a submission would
# stay PENDING forever).
cores: 1

# Failed jobs are resubmitted this many times. simulate and operator jobs ask for a runtime that
# grows with the attempt (frontpile.operators.cost_model.job_runtime_minutes: attempt 2 asks for twice attempt 1's),
# so a job that ran out of time gets more on its retry.
retries: 2

# Resources of every rule that does not set its own. The rules set theirs (workflow/rules/):
# simulate's and operator's runtime and mem_mb come from the engine's cost model (frontpile.operators.cost_model:
# expected events x cost per event + set-up, x a safety factor; memory from measured peaks); every
# rule asks for one CPU. So these are only portable fallbacks.
# >>> CHANGE: the memory one job may have on your nodes. A point predicted above it is refused while
#     the workflow is parsed (config `limits.job_mem_mb`; unset, the memory of the host that parses
#     the workflow, here the login node): put {limits: {job_mem_mb: <MB>}} in a config file of yours
#     (docs/cluster.md, "What a job may have").
default-resources:
  # >>> CHANGE: your cluster's partition (sinfo -s lists them); without it SLURM takes its default <<<
  # - slurm_partition=batch
  # >>> CHANGE (if your cluster wants one): the account to charge, e.g. slurm_account=myproject.
  #     Without it the plugin tries to guess one via sacct and otherwise submits without -A;
  #     on a cluster without accounting use  slurm-no-account: true  below instead.
  # - slurm_account=myproject
  - runtime=10          # minutes (sbatch --time)
  - mem_mb=1000         # MB per job (sbatch --mem)
  - cpus_per_task=1

# Short jobs: groups of jobs submitted together as one SLURM job, so that jobs of seconds do not
# each pay a scheduler round trip. A rule joins a group with `group: "<name>"` in its .smk file;
# "<name>=N" puts N connected components of the group's jobs (here: N independent jobs) into one
# submission, which runs them one after another (see `cores` above). The workflow's groups:
#   short      simulate (one batch of trajectories of one parameter point)
#   summaries  aggregate (one scene's summary and fronts tables)
#   plots      figure_* and paper_check
# A failed job fails its whole group; a retry resubmits the group.  >>> CHANGE N to taste <<<
# (keep N x a job's runtime below your partition's time limit; `cores: 1` sums the runtimes).
group-components:
  - short=5
  - summaries=9
  - plots=6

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
# Print the log file of a failed job (the SLURM log of a failed submission is kept anyway).
show-failed-logs: true
# The greedy scheduler: cheap per scheduling round (as in profiles/local).
scheduler: greedy
# Cluster file systems can lag: wait this long for an output file to appear on the submit host.
latency-wait: 60
printshellcmds: true
