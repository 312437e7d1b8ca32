# The figure registry (config `figures`): one rule per figure, generated here in a loop.  Figure
# rules only read tables, so restyling (config `plot`) never reruns a simulation.
#
# group "plots" (figures and the paper check, workflow/rules/check.smk): on a cluster
# (profiles/slurm, `group-components: plots=N`) N of these jobs, seconds each, go into one
# submission. Local runs ignore groups.


from frontpile import checks  # noqa: E402


def _paper_values(spec):
    """{check: {paper, scenes, window_d}} of the checks a figure names in options.paper_slope (config
    paper_check; scenes: the check's own and its optional ones; window_d: its window rule, if any)."""
    names = (spec.get("options") or {}).get("paper_slope") or []
    pc = checks.resolve(config["paper_check"])
    return {n: {"paper": checks.paper_value(n, pc),
                "scenes": [*pc[n]["scenes"], *(s for s in pc[n].get("optional_scenes") or [] if s in SCENES)],
                **({"window_d": list(pc[n]["window_d"])} if "window_d" in pc[n] else {})} for n in names}


def _figure_rule(name, spec):
    tables = ("summary", "fronts", "trajectories", "profiles")

    rule:
        name:
            f"figure_{name}"
        input:
            **scene_inputs(spec["scenes"], tables),
        output:
            png=report(
                figure_outputs(name)["png"],
                caption=f"../report/{spec.get('caption', name + '.rst')}",
                category="Figures",
                labels={"figure": name},
            ),
            **{ext: path for ext, path in figure_outputs(name).items() if ext != "png"},
        log:
            f"{R}/logs/figures/{name}.log",
        params:
            name=name,
            figure=spec,
            plot=config["plot"],
            paper=_paper_values(spec),
        group:
            "plots"
        resources:
            mem_mb=2000,
            runtime=10,
        threads: 1
        script:
            f"../scripts/figures/{spec['script']}"


for _name, _spec in FIGURES.items():
    _figure_rule(_name, _spec)
