# Default profile of frontpile's workflow: a local run on this machine.
#   snakemake --profile profiles/default [--configfile config/quick.yaml]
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
