# The report's inputs: every result it reads, and the benchmark file of every job before it.


def report_results():
    """Every result the report reads: all scenarios' claims, parameters, stability and
    continuation (the erratum shows each), the focus scenario's other stage outputs, every fit."""
    focus = claims_scenario(CONFIG)
    return {
        "claims": "results/claims.csv",
        "derivation": rules.derive.output,
        "parameters": expand(rules.stability.output.parameters, scenario=SCENARIOS),
        "fits": expand(FIT_PATTERN, calibration=RUN_CALIBRATIONS, variant=FIT_VARIANTS),
        "comparison": rules.calibrate.output.comparison if RUN_CALIBRATIONS else [],
        "stability": expand(rules.stability.output, scenario=SCENARIOS),
        "temperatures": rules.critical_temperatures.output,
        "nonlinear": expand(rules.nonlinear.output, scenario=focus),
        "simulations": expand([*rules.simulate.output, *rules.case_figures.output], scenario=focus),
        "continuation": expand(rules.continuation.output, scenario=SCENARIOS),
        "charts": expand(rules.chart.output, scenario=focus),
        "sweeps": expand(rules.chi_sweep.output, scenario=focus, variant=VARIANTS),
        "basins": expand(rules.basins.output, scenario=focus, variant=VARIANTS),
        "laws": [f"results/laws/{s}/laws.json" for s in SCENARIOS if s in LAW_SETS],
        "uncertainty": expand(rules.uncertainty.output, scenario=[focus] if focus in UNCERTAINTY_SCENARIOS else []),
    }


def benchmark_files():
    """The benchmark file of every job the run makes before the report, generated from the rules:
    from the targets of ``all`` and the report's inputs, each file's producing rule and its
    wildcards give a job, whose inputs give further jobs; each job's benchmark is its rule's
    benchmark pattern at its wildcards (for the report's provenance section)."""
    todo = [str(f) for f in rules.all.input] + [str(f) for f in rules.report.input if not callable(f)]
    todo += [str(f) for v in report_results().values() for f in ([v] if isinstance(v, str) else v)]
    producers = [r for r in workflow.rules if r.name not in ("all", "report")]
    seen, jobs = set(), {}
    while todo:
        f = todo.pop()
        if f in seen:
            continue
        seen.add(f)
        if not f.startswith("results/"):
            continue  # a source file: the config, a template, a package module
        rule_ = next((r for r in producers if r.is_producer(f)), None)
        if rule_ is None:
            continue
        wildcards = dict(rule_.get_wildcards(f))
        key = (rule_.name, tuple(sorted(wildcards.items())))
        if key not in jobs:
            jobs[key] = rule_.expand_benchmark(wildcards) if rule_.benchmark else None
            todo += [str(i) for i in rule_.expand_input(wildcards)[0]]
    return sorted(str(b) for b in jobs.values() if b is not None)


def report_inputs(wildcards):
    """What the report reads (:func:`report_results`) and the benchmark of each job before it."""
    return {**report_results(), "benchmarks": benchmark_files()}
