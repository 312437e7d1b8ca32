# frontpile: the Snakemake workflow that regenerates every figure and number of the paper.
#
#   snakemake --profile profiles/local                      # the full reproduction (`make paper`)
#   snakemake --profile profiles/local --configfile config/quick.yaml    # minutes (`make quick`)
#   snakemake --report results/report.html                    # browsable figures + paper check
#   snakemake --profile profiles/local bench                # speed against error -> results/bench/
#
# Table of contents only: the rules live in workflow/rules/, the scripts in workflow/scripts/.


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/operators.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/aggregate.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/check.smk"
include: "workflow/rules/bench.smk"  # target `bench` (speed against error), not part of `all`


rule all:
    input:
        all_figures(),
        R + "/paper_check.csv",
        R + "/paper_check.md",
        R + "/paper_context.csv",
    default_target: True
