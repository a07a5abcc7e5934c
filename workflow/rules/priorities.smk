# Scheduling. The report waits for every job, so each rule's priority follows the work left
# after its job on the longest path to the report ("bottom level" list scheduling): the
# calibration, then the scenarios' chains (stability, nonlinear, simulation, continuation),
# the report's scenario's first, then the long leaves (design chart, typesetting, the
# uncertainty chunks and their gather), the short ones last. Left to itself Snakemake's greedy
# scheduler ran the other scenarios' chains last, one job after another, with a core idle
# before the report.
FOCUS = claims_scenario(CONFIG)
PRIORITY = {"compile_kernels": 9, "calibrate": 9, "chain": (8, 6), "continuation": (7, 4), "chart": 5, "typeset": 5,
            "uncertainty_chunk": 5, "uncertainty": 4, "basins": 3, "case_figures": 3, "chi_sweep": 2,
            "scenario_analysis": 7, "simulate_case": 3}


def scenario_priority(step):
    """The priority of a per-scenario rule's job (``PRIORITY[step]``: the report's scenario's, another's)."""
    focus, other = PRIORITY[step]
    return lambda wildcards: focus if wildcards.scenario == FOCUS else other
