"""The config checks of a study's configured models (a config's ``models:`` scenarios and
``cases:``), beside :mod:`cutterdyn.pipeline.config`'s: each bad value a :class:`ConfigError`
naming its key."""

from __future__ import annotations

from typing import Mapping

from .loader import ConfigError

__all__ = ["STUDY_SCENARIO_KEYS", "check_study_keys", "check_model_scenario", "check_model_cases", "check_comparisons", "check_model_claims", "check_range"]


#: A scenario's keys that only a scenario of a configured model (``model:``) reads.
STUDY_SCENARIO_KEYS = ("continuation_parameter", "equilibrium_seed", "equilibrium_seed_at", "range", "gains", "temperature", "chart",
                       "calibration", "sweep")


def check_study_keys(name: str, spec: Mapping) -> None:
    """A scenario of the paper's model (no ``model:``) has none of :data:`STUDY_SCENARIO_KEYS`: it
    takes them from the top-level sections, and would ignore them silently."""
    ignored = [k for k in STUDY_SCENARIO_KEYS if k in spec and "model" not in spec]
    if ignored:
        raise ConfigError(f"scenarios.{name}.{ignored[0]}", spec[ignored[0]], "is for a scenario of a configured "
                          "model (one with model:); a scenario of the paper's model takes it from the top-level "
                          "sections (stability, chart, temperature, calibrations)")


def check_model_scenario(config: Mapping, name: str, sc) -> None:
    """A configured model's scenario: its range ordered, its sweep's parameter and its calibration's
    free ones its model's other than the continued one, over ordered ranges, the calibration's
    targets crossing claims of the scenario."""
    spec = config["scenarios"][name]
    if "range" in spec:
        check_range(f"scenarios.{name}.range", spec["range"])
    sweep = spec.get("sweep")
    if sweep:
        names = list(sc.model.parameter_names)
        if sweep["parameter"] not in names[1:]:
            raise ConfigError(f"scenarios.{name}.sweep.parameter", sweep["parameter"],
                              f"must be a parameter of model {spec['model']!r} other than the continued "
                              f"{names[0]} (one of {', '.join(names[1:])})")
        check_range(f"scenarios.{name}.sweep.range", sweep["range"])
    cal = spec.get("calibration")
    if cal:
        names = list(sc.model.parameter_names)
        for p, bounds in cal["free"].items():
            key = f"scenarios.{name}.calibration.free.{p}"
            if p not in names[1:]:
                raise ConfigError(key, bounds, f"must be a parameter of model {spec['model']!r} other than the "
                                  f"continued {names[0]} (one of {', '.join(names[1:])})")
            check_range(key, bounds)
        claims = {c["id"]: c for c in config.get("claims") or [] if c["scenario"] == name}
        for i, cid in enumerate(cal["targets"]):
            if claims.get(cid, {}).get("measure") != "crossing":
                raise ConfigError(f"scenarios.{name}.calibration.targets[{i}]", cid, "must be the id of a crossing "
                                  "claim on this scenario (" + ", ".join(k for k, c in claims.items()
                                                                          if c["measure"] == "crossing") + ")")


def check_model_cases(config: Mapping, resolved: Mapping) -> None:
    """A study's cases (``cases:``) of configured models' scenarios: ``x0`` one number or one per
    state, the phase portrait's and the basins' two states the model's, two different ones."""
    for name, case in (config.get("cases") or {}).items():
        sc = resolved.get(case["scenario"])
        if sc is None:
            continue  # a scenario that is not a configured model's: the workflow says so
        states = list(sc.model.state_names)
        x0 = case["x0"]
        if isinstance(x0, list) and len(x0) != len(states):
            raise ConfigError(f"cases.{name}.x0", x0, f"the model of scenario {case['scenario']!r} has {len(states)} states ("
                              + ", ".join(states) + ")")
        pairs = [("phase", case.get("phase"))] + [("basins.states", (case.get("basins") or {}).get("states"))]
        for key, pair in pairs:
            if pair is None:
                continue
            for s in pair:
                if s not in states:
                    raise ConfigError(f"cases.{name}.{key}", pair, f"{s!r} is no state of the model ("
                                      + ", ".join(states) + ")")
            if pair[0] == pair[1]:
                raise ConfigError(f"cases.{name}.{key}", pair, "names one state twice")


def check_comparisons(config: Mapping, resolved: Mapping) -> None:
    """Each comparison (``comparisons:``) names two different run scenarios of configured models."""
    run = config["run"]["scenarios"]
    for name, spec in (config.get("comparisons") or {}).items():
        key = f"comparisons.{name}.scenarios"
        for i, s in enumerate(spec["scenarios"]):
            if s not in resolved or s not in run:
                raise ConfigError(f"{key}[{i}]", s, "must be a run scenario of a configured model ("
                                  + ", ".join(n for n in run if n in resolved) + ")")
        if spec["scenarios"][0] == spec["scenarios"][1]:
            raise ConfigError(key, spec["scenarios"], "names one scenario twice: a comparison sets two side by side")


def check_model_claims(config: Mapping) -> None:
    """A study's claims (``claims:``): each id once (a second would give two rows under one text)."""
    seen = {}
    for i, c in enumerate(config.get("claims") or []):
        if c["id"] in seen:
            raise ConfigError(f"claims[{i}].id", c["id"], f"is claims[{seen[c['id']]}]'s too: each claim needs an id "
                                                          "of its own")
        seen[c["id"]] = i


def check_range(key: str, value: list, positive: bool = False) -> None:
    """A range ``[lo, hi]`` at ``key``: ordered, and with ``positive`` above zero."""
    lo, hi = value
    if lo >= hi:
        raise ConfigError(key, value, f"lower bound {lo} must be below upper bound {hi}")
    if positive and lo <= 0:
        raise ConfigError(key, value, f"lower bound {lo} must be > 0")
