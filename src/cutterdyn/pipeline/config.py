"""Validate a cutterdyn config: its shape against the JSON schema ``schemas/config.schema.yaml``
(the single source of truth for it), then the checks a schema cannot express (names that must
refer to scenarios, claims or parameters; ranges; inheritance). Every problem is one
:class:`cutterdyn.pipeline.loader.ConfigError` line naming the key and value.
"""

from __future__ import annotations

import copy
import difflib
from importlib import resources
from pathlib import Path
from typing import Any, Iterable, Mapping

import jsonschema
import yaml

from ..linear.settings import StabilitySettings
from ..names import PARAMETER_NAMES, STATE_NAMES
from .loader import _MISSING, ConfigError, _SafeLoader, check_finite, load_yaml
from .scenarios import _unknown_scenario, is_model_scenario, resolve_model_scenario, resolve_scenario, scenario_laws
from .selection import branch_tag, chart_axes, claims_scenario, study_scenarios
from .study_checks import (check_comparisons, check_model_cases, check_model_claims, check_model_scenario,
                           check_range, check_study_keys)

__all__ = ["R_WINDOW", "SCHEMA_PATH", "load_schema", "validate_config", "apply_overrides", "load_config"]


#: The physical window of a stator resistance [ohm]: every R range must lie inside it.
R_WINDOW = (0.0, 100.0)


SCHEMA_PATH = Path(str(resources.files("cutterdyn") / "schemas" / "config.schema.yaml"))


def load_schema() -> dict:
    """Return the config JSON schema."""
    return yaml.load(SCHEMA_PATH.read_text(), Loader=_SafeLoader)


def _dotted(path: Iterable[Any]) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "<config>"


def _schema_error(err: jsonschema.ValidationError) -> ConfigError:
    """Turn a jsonschema error into a one-line ConfigError."""
    key = _dotted(err.absolute_path)
    v = err.validator
    if v == "additionalProperties":
        allowed = sorted(err.schema.get("properties", {}))
        extra = sorted(set(err.instance) - set(allowed))
        name = extra[0] if extra else "?"
        hint = difflib.get_close_matches(name, allowed, n=1)
        tip = f" (did you mean {hint[0]!r}?)" if hint else (f" (allowed: {', '.join(allowed)})" if allowed else "")
        return ConfigError(f"{key}.{name}" if err.absolute_path else name, _MISSING, f"unknown key{tip}")
    if v == "required":
        missing = [r for r in err.validator_value if r not in err.instance]
        return ConfigError(f"{key}.{missing[0]}" if err.absolute_path else missing[0], _MISSING,
                           "required key is missing")
    if v == "type":
        want = err.validator_value
        problem = f"must be a {want}, not {type(err.instance).__name__}"
        if want == "number" and isinstance(err.instance, str) and _looks_numeric(err.instance):
            problem += " (YAML reads a float such as 4.0e5 as text: write 4.0e+5)"
        return ConfigError(key, err.instance, problem)
    if v == "exclusiveMinimum":
        return ConfigError(key, err.instance, f"must be > {err.validator_value}")
    if v == "minimum":
        return ConfigError(key, err.instance, f"must be >= {err.validator_value}")
    if v == "maximum":
        return ConfigError(key, err.instance, f"must be <= {err.validator_value:g}")
    if v == "enum":
        return ConfigError(key, err.instance, "must be one of " + ", ".join(map(str, err.validator_value)))
    if v in ("minItems", "maxItems"):
        return ConfigError(key, err.instance, err.message.replace(repr(err.instance), "value"))
    if v == "pattern":
        return ConfigError(key, err.instance, f"must match {err.validator_value}")
    return ConfigError(key, err.instance, err.message)


def _looks_numeric(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _check_schema(config: Mapping) -> None:
    validator = jsonschema.Draft202012Validator(load_schema())
    errors = list(validator.iter_errors(config))
    if not errors:
        return
    # Report the deepest error first: it names the offending key, not its parent;
    # sort deterministically so the same config always reports the same line.
    def rank(e):
        return (-len(e.absolute_path), _dotted(e.absolute_path), e.validator)

    leafs = []
    for e in errors:
        leafs.extend(e.context or [e])
    raise _schema_error(sorted(leafs, key=rank)[0])


def validate_config(config: Mapping) -> dict:
    """Validate a config, returning a deep copy with every scenario resolvable.

    Parameters
    ----------
    config : mapping
        The parsed YAML.

    Returns
    -------
    dict

    Raises
    ------
    ConfigError
        For the first problem found, in a deterministic order.
    """
    if not isinstance(config, Mapping):
        raise ConfigError("<config>", config, "must be a mapping of keys to values")
    config = copy.deepcopy(dict(config))
    check_finite(config)
    _check_schema(config)
    scenarios = config["scenarios"]
    for name, sc in scenarios.items():
        base = sc.get("base")
        if base is not None and base not in scenarios:
            raise ConfigError(f"scenarios.{name}.base", base, _unknown_scenario(base, scenarios))
        check_study_keys(name, sc)
    calibrations = config.get("calibrations", {})
    known = {**scenarios, **calibrations}
    for name in calibrations:
        if name in scenarios:
            raise ConfigError(f"calibrations.{name}", _MISSING, "a scenario has the same name")
    _check_calibrations(config)
    for i, name in enumerate(config["run"]["scenarios"]):
        if name not in known:
            raise ConfigError(f"run.scenarios[{i}]", name, _unknown_scenario(name, known))
    run_cals = config["run"].get("calibrations")
    if run_cals is not None:
        for i, name in enumerate(run_cals):
            if name not in calibrations:
                raise ConfigError(f"run.calibrations[{i}]", name, "unknown calibration"
                                  + (f" (defined: {', '.join(sorted(calibrations))})" if calibrations else ""))
        for name in config["run"]["scenarios"]:
            if name in calibrations and name not in run_cals:
                raise ConfigError("run.calibrations", run_cals, f"must list {name!r}, which run.scenarios runs")
    study = study_scenarios(config) is not None  # a study has no model variants and no paper claims
    if not study and "variants" not in config["run"]:
        raise ConfigError("run.variants", _MISSING, "required: the model variants every stage is run for")
    cs = config["run"].get("claims_scenario")
    if cs is not None and not study and cs not in config["run"]["scenarios"]:
        raise ConfigError("run.claims_scenario", cs, "must be one of run.scenarios ("
                          + ", ".join(config["run"]["scenarios"]) + ")")
    resolved = {}
    for name in scenarios:
        if is_model_scenario(config, name):
            # The model's spec, parameters and seed; the model is derived by its stage, not here.
            resolved[name] = resolve_model_scenario(config, name, derive=False)
            check_model_scenario(config, name, resolved[name])
        else:
            resolve_scenario(config, name)  # inheritance cycles and L > H
    check_model_cases(config, resolved)
    _check_steps(config)
    check_comparisons(config, resolved)
    check_model_claims(config)
    for name, case in config.get("simulation", {}).get("cases", {}).items():
        x0 = case["x0"]
        n = len(STATE_NAMES[case["system"]])
        if isinstance(x0, list) and len(x0) != n:
            raise ConfigError(f"simulation.cases.{name}.x0", x0, f"the {case['system']} system has {n} states")
    bcase = config.get("basins", {}).get("case")
    if bcase is not None and bcase not in config.get("simulation", {}).get("cases", {}):
        raise ConfigError("basins.case", bcase, "is not one of simulation.cases")
    seen = {}
    for i, b in enumerate(config.get("continuation", {}).get("branches", [])):
        key = branch_tag(b)
        if key in seen:
            raise ConfigError(f"continuation.branches[{i}]", b, f"writes the same file as branches[{seen[key]}] "
                              "(the original system is Kc = Kn = 0)")
        seen[key] = i
    if "range" in config.get("simulation", {}).get("chi_sweep", {}):
        check_range("simulation.chi_sweep.range", config["simulation"]["chi_sweep"]["range"])
    stab = config.get("stability", {})
    if "R_range" in stab:
        check_range("stability.R_range", stab["R_range"], positive=True)
        if stab["R_range"][1] > R_WINDOW[1]:
            raise ConfigError("stability.R_range", stab["R_range"],
                              f"upper bound must be <= {R_WINDOW[1]:g} ohm (a stator resistance)")
    if "equilibrium_omega_range" in stab:
        check_range("stability.equilibrium_omega_range", stab["equilibrium_omega_range"])
    if "Kc_range" in stab.get("map", {}):
        check_range("stability.map.Kc_range", stab["map"]["Kc_range"])
    _check_gain_search(config)
    _check_chart(config)
    _check_uncertainty(config)
    _default_bistable_Kn(config)
    return config


def _default_bistable_Kn(config: dict) -> None:
    """``uncertainty.bistable.Kn`` defaults to ``nonlinear.Kn``: the bistable intervals at the
    cubic gains the nonlinear claims analyse."""
    b = (config.get("uncertainty") or {}).get("bistable")
    if b and "Kn" not in b:
        Kn = config.get("nonlinear", {}).get("Kn")
        if not Kn:
            raise ConfigError("uncertainty.bistable.Kn", _MISSING, "required where nonlinear.Kn is not set")
        b["Kn"] = list(Kn)


def _check_uncertainty(config: Mapping) -> None:
    """The uncertainty section: a power-of-2 base size and, for each run scenario it samples, its
    parameters and each distribution (a fitted parameter's ``from_fit`` naming a calibration
    that fits it; a configured model's, parameters of its model other than the continued one)."""
    from ..uncertainty.sampling import SamplingError, parse_distribution

    u = config.get("uncertainty")
    if not u:
        return
    n = int(u["n"])
    if n & (n - 1):
        raise ConfigError("uncertainty.n", u["n"], "must be a power of 2 (the Sobol' design's base size)")
    for design in ("bistable", "figure_cases"):
        if u.get(design):
            nb = int(u[design]["n"])
            if nb & (nb - 1):
                raise ConfigError(f"uncertainty.{design}.n", u[design]["n"],
                                  f"must be a power of 2 (the {design} design's Sobol' base size)")
    calibrations = config.get("calibrations", {})
    for name, spec in u["scenarios"].items():
        key = f"uncertainty.scenarios.{name}"
        if name not in config["run"]["scenarios"]:
            continue  # sampled only when run
        if is_model_scenario(config, name):
            from ..uncertainty.model_samples import model_distributions

            sc = resolve_model_scenario(config, name, derive=False)
            try:
                model_distributions(spec, key, sc.model.parameter_names, sc.parameters)
            except SamplingError as exc:
                raise ConfigError(exc.key, exc.value, exc.problem) from None
            continue
        params = resolve_scenario(config, calibrations[name]["base"] if name in calibrations else name).parameters
        for p, d in spec["parameters"].items():
            pkey = f"{key}.parameters.{p}"
            if p not in params:
                raise ConfigError(pkey, d, "is no parameter of the scenario")
            if p == "R":
                raise ConfigError(pkey, d, "is the continued parameter: every sample scans R over "
                                           "stability.R_range, so a distribution on it would be ignored")
            if "from_fit" in d:
                cal = d["from_fit"]
                if cal not in calibrations:
                    raise ConfigError(f"{pkey}.from_fit", cal, "unknown calibration"
                                      + (f" (defined: {', '.join(sorted(calibrations))})" if calibrations else ""))
                if p not in calibrations[cal].get("free", {}):
                    raise ConfigError(f"{pkey}.from_fit", cal, f"does not fit {p} (it fits "
                                      + ", ".join(sorted(calibrations[cal].get("free", {}))) + ")")
                continue
            try:
                parse_distribution(p, d, float(params[p]), pkey)
            except SamplingError as exc:
                raise ConfigError(exc.key, exc.value, exc.problem) from None


def _check_gain_search(config: Mapping) -> None:
    """Each searched gain: a parameter of some run scenario's models, with an ordered range."""
    ranges = config.get("stability", {}).get("gain_search", {}).get("ranges", {})
    if not ranges:
        return
    known = set(PARAMETER_NAMES)
    for name in config["run"]["scenarios"]:
        known |= set(scenario_laws(config, name).get("controller", {}).get("parameters", {}))
    for gain, rng in ranges.items():
        key = f"stability.gain_search.ranges.{gain}"
        if gain not in known:
            close = difflib.get_close_matches(gain, sorted(known), n=1)
            raise ConfigError(key, _MISSING, "not a parameter of any run scenario"
                              + (f" (did you mean {close[0]!r}?)" if close else ""))
        if gain == "R":
            raise ConfigError(key, _MISSING, "R is searched by stability.R_range; list the gains here")
        check_range(key, rng)


def _check_chart(config: Mapping) -> None:
    """The chart's axes: distinct parameters of the focus scenario's models, with the windows
    that a parameter other than R (continued) or Kc (held) needs."""
    chart = config.get("chart", {})
    x, y, at, _ = chart_axes(chart)
    focus = claims_scenario(config)
    if is_model_scenario(config, focus):
        return  # a configured model's chart is not computed yet (the CLI refuses it)
    known = list(PARAMETER_NAMES) + sorted(scenario_laws(config, focus).get("controller", {}).get("parameters", {}))
    for key, name in (("chart.x", x), ("chart.y", y), ("chart.at", at)):
        if name not in known:
            close = difflib.get_close_matches(name, known, n=1)
            raise ConfigError(key, name, f"is not a parameter of scenario {focus!r}"
                              + (f" (did you mean {close[0]!r}?)" if close else ""))
    if len({x, y, at}) < 3:
        raise ConfigError("chart", {"x": x, "y": y, "at": at}, "x, y and the held parameter must be distinct")
    if at != "Kc" and "at_values" not in chart:
        raise ConfigError("chart.at_values", _MISSING, f"required: the values of the held parameter {at}")
    for key, needed in (("x_range", x != "R"), ("at_range", at != "Kc")):
        if needed and key not in chart:
            raise ConfigError(f"chart.{key}", _MISSING, f"required: the chart's {'x' if key == 'x_range' else 'held'} "
                              f"parameter is {x if key == 'x_range' else at}, which has no default window")
    for key in ("x_range", "y_range", "at_range"):
        if key in chart:
            check_range(f"chart.{key}", chart[key], positive=key == "x_range" and x == "R")
    if at == "R":
        lo, hi = StabilitySettings.from_config(config.get("stability")).R_range
        for i, r in enumerate(chart["at_values"]):
            if not lo <= r <= hi:
                raise ConfigError(f"chart.at_values[{i}]", r, f"the held R must lie in stability.R_range [{lo:g}, {hi:g}]")


def _check_calibrations(config: Mapping) -> None:
    """Check what the schema cannot: base scenarios, bounds, and claim ids."""
    calibrations = config.get("calibrations", {})
    if not calibrations:
        return
    from ..claims.claims import load_claims

    claims = {c.id: c for c in load_claims()}
    for name, cal in calibrations.items():
        key = f"calibrations.{name}"
        if cal["base"] not in config["scenarios"]:
            raise ConfigError(f"{key}.base", cal["base"], _unknown_scenario(cal["base"], config["scenarios"]))
        for pname, bounds in cal["free"].items():
            check_range(f"{key}.free.{pname}", bounds)
        for which in ("targets", "held_out"):
            for i, cid in enumerate(cal.get(which, [])):
                c = claims.get(cid)
                if c is None:
                    hint = difflib.get_close_matches(cid, list(claims), n=1)
                    raise ConfigError(f"{key}.{which}[{i}]", cid, "unknown claim"
                                      + (f" (did you mean {hint[0]!r}?)" if hint else ""))
                if c.stage != "stability" or (which == "targets" and c.kind != "number"):
                    raise ConfigError(f"{key}.{which}[{i}]", cid, "must be a numeric claim of the stability stage"
                                      if which == "targets" else "must be a claim of the stability stage")
                # (the stability stage computes everything a calibration can fit: the
                # linearization, its eigenvalues and eigenvectors, Hopf points)
        overlap = set(cal["targets"]) & set(cal.get("held_out", []))
        if overlap:
            raise ConfigError(f"{key}.held_out", sorted(overlap), "a claim cannot be both fitted and held out")


#: The most fixed steps one trajectory may take (t_end / simulation.h): at 1e8 a case takes minutes.
MAX_STEPS = 10**8


def _check_steps(config: Mapping) -> None:
    """Every trajectory's span over the fixed step ``simulation.h`` (default 0.002) is at most
    :data:`MAX_STEPS` steps: a tiny step or a long span would run for hours unannounced."""
    sim = config.get("simulation") or {}
    h = float(sim.get("h", 0.002))
    spans = [("simulation.t_end", sim.get("t_end", 200.0))]
    spans += [(f"simulation.cases.{n}.t_end", c["t_end"]) for n, c in (sim.get("cases") or {}).items() if "t_end" in c]
    spans += [(f"cases.{n}.t_end", c["t_end"]) for n, c in (config.get("cases") or {}).items() if "t_end" in c]
    for key, span in spans:
        if float(span) / h > MAX_STEPS:
            raise ConfigError("simulation.h" if "h" in sim else key, sim.get("h", span),
                              f"{key} = {span:g} over a step of {h:g} is {float(span) / h:.3g} steps, more than "
                              f"{MAX_STEPS:.0e}: shorten the span or lengthen the step")


def apply_overrides(config: Mapping, scenario: str, overrides: Mapping[str, float]) -> dict:
    """Return a validated copy of ``config`` with parameters of ``scenario`` overridden.

    The overridden values pass through the same schema as the config's own.
    """
    cfg = copy.deepcopy(dict(config))
    if scenario not in cfg.get("scenarios", {}):
        raise ConfigError("scenario", scenario, _unknown_scenario(scenario, cfg.get("scenarios", {})))
    sc = cfg["scenarios"][scenario]
    sc.setdefault("parameters", {}).update(overrides)
    prov = sc.setdefault("provenance", {})
    for k in overrides:
        prov[k] = {"origin": "choice", "note": "set on the command line"}
    return validate_config(cfg)


def load_config(path: str | Path) -> dict:
    """Read (strictly, see :func:`load_yaml`) and validate a YAML config file.

    Raises
    ------
    ConfigError
        If the file is missing, is not YAML, holds a duplicate key, or is invalid.
    """
    data = load_yaml(path)
    return validate_config(data if data is not None else {})
