# Local profile of frontpile's workflow: a run on this machine. The Makefile names it
# (`--profile profiles/local`); Snakemake never applies it by itself (the workflow has no
# profiles/default, the one profile Snakemake would apply implicitly to every run).
#   snakemake --profile profiles/local [--configfile config/quick.yaml]
# Keys are snakemake's command-line options without the leading "--"; the command line wins.
# Resources (memory, runtime) are set per rule in workflow/rules/, not here.

# Use every core of the machine (each job is single-threaded).
cores: all
# Finish a job that was interrupted (its outputs are removed and it runs again).
rerun-incomplete: true
# Keep going with independent jobs when one fails; report all failures at the end.
keep-going: true
# Print the shell command of each job that has one (every rule here runs a script, so none does;
# Snakemake prints each job's reason for running by itself).
printshellcmds: true
show-failed-logs: true
# The greedy scheduler: cheap per scheduling round (the ILP one spends CPU on many small jobs).
scheduler: greedy
