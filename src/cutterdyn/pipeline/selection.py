"""What a run computes, from the config's ``run`` and ``chart`` sections: whether it is a study,
the report's scenario, the scenarios whose detailed stages run, the calibrations fitted, and the
design chart's axes.
No sympy or numpy here: the workflow reads these when it builds its job graph.
"""

from __future__ import annotations

from typing import Mapping

__all__ = ["chart_axes", "claims_scenario", "detail_scenarios", "paper_scenarios", "run_calibrations", "branch_gains",
           "branch_tag", "study_scenarios"]


def chart_axes(chart: Mapping) -> tuple[str, str, str, list[float]]:
    """The design chart's axes from the config's ``chart`` section: the continued parameter x,
    the stepped one y, the held one (defaults R, Kn, Kc) and its values (``at_values``; None
    without them: the chart is then at the scenario's own value of the held parameter)."""
    at = chart.get("at", "Kc")
    values = chart.get("at_values")
    return chart.get("x", "R"), chart.get("y", "Kn"), at, None if values is None else [float(v) for v in values]


def paper_scenarios(config: Mapping) -> list[str]:
    """The run's scenarios of the paper's model, in order (one of a configured model names its
    ``model:``)."""
    scenarios = config.get("scenarios", {})
    return [n for n in config["run"]["scenarios"] if "model" not in (scenarios.get(n) or {})]


def claims_scenario(config: Mapping) -> str:
    """The scenario of the paper report's detailed sections: ``run.claims_scenario``, by default
    the first run scenario of the paper's model (of a study, its first)."""
    paper = paper_scenarios(config)
    return config["run"].get("claims_scenario", (paper or config["run"]["scenarios"])[0])


def detail_scenarios(config: Mapping) -> list[str]:
    """The paper's scenarios whose design chart, χ sweep, basins and case figures are computed
    (``run.detail``): by default the report's scenario, the only one the report shows them for;
    ``all``: every run one (a configured model's scenario has its own stages)."""
    paper = paper_scenarios(config)
    if not paper:
        return []
    if config["run"].get("detail", "report") == "all":
        return paper
    return [claims_scenario(config)]


def run_calibrations(config: Mapping) -> list[str]:
    """The calibrations a run fits and compares: ``run.calibrations``, by default all."""
    cals = config.get("calibrations", {})
    return list(config["run"].get("calibrations", list(cals)))


def branch_gains(entry: Mapping) -> tuple[float, float]:
    """(Kc, Kn) of a configured branch (``continuation.branches``) or figure case: the original
    system has no feedback, Kc = Kn = 0."""
    if entry["system"] != "controlled":
        return 0.0, 0.0
    return float(entry.get("Kc", 0.0)), float(entry.get("Kn", 0.0))


def branch_tag(entry: Mapping) -> str:
    """The name of a branch's file, ``branch_<tag>.csv``: ``Kc<Kc>_Kn<Kn>`` of :func:`branch_gains`."""
    Kc, Kn = branch_gains(entry)
    return f"Kc{Kc:g}_Kn{Kn:g}"


def study_scenarios(config: Mapping) -> list[str] | None:
    """The run's scenarios when every one is of a configured model (a study), else None."""
    names = list(config.get("run", {}).get("scenarios", []))
    scenarios = config.get("scenarios", {})
    if names and all("model" in (scenarios.get(n) or {}) for n in names):
        return names
    return None
