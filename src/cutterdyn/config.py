"""Load and validate a cutterdyn config, and resolve a scenario to its parameters.

The JSON schema ``schemas/config.schema.yaml`` is the single source of truth for the
config's shape; :func:`validate_config` adds only the checks a schema cannot express.
Every problem is reported as one :class:`ConfigError` line naming the key and value.
"""

from __future__ import annotations

import copy
import difflib
import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, Iterable, Mapping

import jsonschema
import yaml

from .names import PARAMETER_NAMES

__all__ = [
    "ConfigError",
    "chart_axes",
    "detail_scenarios",
    "Scenario",
    "SCHEMA_PATH",
    "load_schema",
    "load_config",
    "validate_config",
    "resolve_scenario",
    "apply_overrides",
    "parse_assignment",
    "scenario_spec",
    "apply_fit",
    "run_calibrations",
    "claims_scenario",
    "load_yaml",
    "scenario_laws",
    "check_finite",
    "R_WINDOW",
]

#: The physical window of a stator resistance [ohm]: every R range must lie inside it.
R_WINDOW = (0.0, 100.0)

SCHEMA_PATH = Path(str(resources.files("cutterdyn") / "schemas" / "config.schema.yaml"))


class ConfigError(ValueError):
    """A config value is invalid; the message is one line naming key and value."""

    def __init__(self, key: str, value: Any, problem: str):
        self.key, self.value, self.problem = key, value, problem
        shown = "" if value is _MISSING else f" = {value!r}"
        super().__init__(f"config error: {key}{shown}: {problem}")


_MISSING = object()


@dataclass(frozen=True)
class Scenario:
    """A named parameter set with the origin of each value.

    Attributes
    ----------
    name : str
    title : str
    parameters : dict
        All of :data:`cutterdyn.symbols.PARAMETER_NAMES`, then the laws' own, as floats.
    provenance : dict
        ``{name: {"origin": "paper"|"choice"|"fit"|"user", "note": str}}`` for every parameter.
    laws : dict
        The scenario's ``controller`` and ``load`` keys as the config gives them (inherited
        through ``base``; empty for the paper's laws); :func:`cutterdyn.laws.parse_laws` reads them.
    """

    name: str
    title: str
    parameters: dict[str, float]
    provenance: dict[str, dict[str, str]]
    laws: dict = field(default_factory=dict)

    def vector(self) -> list[float]:
        """Parameter values in :data:`PARAMETER_NAMES` order."""
        return [self.parameters[n] for n in PARAMETER_NAMES]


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


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def check_finite(value: Any, key: str = "<config>") -> None:
    """Reject NaN and infinity anywhere in a config (YAML's .nan and .inf are floats, and a
    JSON schema's number bounds do not catch them)."""
    if isinstance(value, Mapping):
        for k, v in value.items():
            check_finite(v, f"{key}.{k}" if key != "<config>" else str(k))
    elif isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            check_finite(v, f"{key}[{i}]")
    elif isinstance(value, float) and not math.isfinite(value):
        raise ConfigError(key, value, "must be a finite number")


# libyaml's parser where PyYAML has it: ten times faster, and parsing is most of a no-op run's config check
_SafeLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _StrictLoader(_SafeLoader):
    """YAML's safe loader that refuses a key given twice in one mapping."""


def _construct_mapping(loader: _StrictLoader, node: yaml.MappingNode, deep: bool = False) -> dict:
    seen = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=True)
        if key in seen:
            raise ConfigError(f"{key}", _MISSING, f"duplicate key at line {key_node.start_mark.line + 1} "
                              f"(first at line {seen[key]}): YAML would silently keep the last value")
        seen[key] = key_node.start_mark.line + 1
    return loader.construct_mapping(node, deep=deep)


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def load_yaml(path: str | Path) -> Any:
    """Parse a YAML config file strictly: a missing file, invalid YAML or a duplicate key is a
    one-line :class:`ConfigError` naming the file (and the key and its line)."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise ConfigError("config file", str(path), exc.strerror or "cannot be read") from None
    try:
        return yaml.load(text, Loader=_StrictLoader)
    except ConfigError as exc:
        raise ConfigError(f"config file {path}: {exc.key}", _MISSING, exc.problem) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark else ""
        raise ConfigError("config file", str(path), f"is not valid YAML{where}") from None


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
    cs = config["run"].get("claims_scenario")
    if cs is not None and cs not in config["run"]["scenarios"]:
        raise ConfigError("run.claims_scenario", cs, "must be one of run.scenarios ("
                          + ", ".join(config["run"]["scenarios"]) + ")")
    for name in scenarios:
        resolve_scenario(config, name)  # inheritance cycles and L > H
    for name, case in config.get("simulation", {}).get("cases", {}).items():
        x0 = case["x0"]
        n = 5 if case["system"] == "original" else 4
        if isinstance(x0, list) and len(x0) != n:
            raise ConfigError(f"simulation.cases.{name}.x0", x0, f"the {case['system']} system has {n} states")
    bcase = config.get("basins", {}).get("case")
    if bcase is not None and bcase not in config.get("simulation", {}).get("cases", {}):
        raise ConfigError("basins.case", bcase, "is not one of simulation.cases")
    seen = {}
    for i, b in enumerate(config.get("continuation", {}).get("branches", [])):
        key = ("0", "0") if b["system"] == "original" else (f"{b.get('Kc', 0):g}", f"{b.get('Kn', 0):g}")
        if key in seen:
            raise ConfigError(f"continuation.branches[{i}]", b, f"writes the same file as branches[{seen[key]}] "
                              "(the original system is Kc = Kn = 0)")
        seen[key] = i
    if "range" in config.get("simulation", {}).get("chi_sweep", {}):
        _check_range("simulation.chi_sweep.range", config["simulation"]["chi_sweep"]["range"])
    stab = config.get("stability", {})
    if "R_range" in stab:
        _check_range("stability.R_range", stab["R_range"], positive=True)
        if stab["R_range"][1] > R_WINDOW[1]:
            raise ConfigError("stability.R_range", stab["R_range"],
                              f"upper bound must be <= {R_WINDOW[1]:g} ohm (a stator resistance)")
    if "equilibrium_omega_range" in stab:
        _check_range("stability.equilibrium_omega_range", stab["equilibrium_omega_range"])
    if "Kc_range" in stab.get("map", {}):
        _check_range("stability.map.Kc_range", stab["map"]["Kc_range"])
    _check_gain_search(config)
    _check_chart(config)
    return config


def chart_axes(chart: Mapping) -> tuple[str, str, str, list[float]]:
    """The design chart's axes from the config's ``chart`` section: the continued parameter x,
    the stepped one y, the held one and its values (defaults R, Kn, and Kc at 1.5)."""
    at = chart.get("at", "Kc")
    values = chart.get("at_values", [1.5] if at == "Kc" else None)
    return chart.get("x", "R"), chart.get("y", "Kn"), at, None if values is None else [float(v) for v in values]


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
        _check_range(key, rng)


def _check_chart(config: Mapping) -> None:
    """The chart's axes: distinct parameters of the focus scenario's models, with the windows
    that a parameter other than R (continued) or Kc (held) needs."""
    chart = config.get("chart", {})
    x, y, at, _ = chart_axes(chart)
    focus = claims_scenario(config)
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
            _check_range(f"chart.{key}", chart[key], positive=key == "x_range" and x == "R")
    if at == "R":
        lo, hi = config.get("stability", {}).get("R_range", [0.01, 0.2])
        for i, r in enumerate(chart["at_values"]):
            if not lo <= r <= hi:
                raise ConfigError(f"chart.at_values[{i}]", r, f"the held R must lie in stability.R_range [{lo:g}, {hi:g}]")


def _check_calibrations(config: Mapping) -> None:
    """Check what the schema cannot: base scenarios, bounds, and claim ids."""
    calibrations = config.get("calibrations", {})
    if not calibrations:
        return
    from .claims import load_claims  # claims are package data; loaded only when needed

    claims = {c.id: c for c in load_claims()}
    for name, cal in calibrations.items():
        key = f"calibrations.{name}"
        if cal["base"] not in config["scenarios"]:
            raise ConfigError(f"{key}.base", cal["base"], _unknown_scenario(cal["base"], config["scenarios"]))
        for pname, bounds in cal["free"].items():
            _check_range(f"{key}.free.{pname}", bounds)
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


def _check_range(key: str, value: list, positive: bool = False) -> None:
    lo, hi = value
    if lo >= hi:
        raise ConfigError(key, value, f"lower bound {lo} must be below upper bound {hi}")
    if positive and lo <= 0:
        raise ConfigError(key, value, f"lower bound {lo} must be > 0")


def _unknown_scenario(name: str, scenarios: Mapping) -> str:
    hint = difflib.get_close_matches(str(name), list(scenarios), n=1)
    known = ", ".join(sorted(scenarios))
    return "unknown scenario" + (f" (did you mean {hint[0]!r}?)" if hint else f" (defined: {known})")


def resolve_scenario(config: Mapping, name: str) -> Scenario:
    """Resolve a scenario, following ``base`` links, to a full parameter set.

    Parameters
    ----------
    config : mapping
        A config (validated or not; the scenario's values are checked here).
    name : str
        Scenario name.

    Returns
    -------
    Scenario

    Raises
    ------
    ConfigError
        For an unknown name, an inheritance cycle, a missing parameter or L <= H.
    """
    scenarios = config["scenarios"]
    if name not in scenarios:
        raise ConfigError("scenario", name, _unknown_scenario(name, scenarios))
    chain, cur = [], name
    while cur is not None:
        if cur in chain:
            raise ConfigError(f"scenarios.{name}.base", cur, "inheritance cycle: " + " -> ".join(chain + [cur]))
        chain.append(cur)
        cur = scenarios[cur].get("base")
    law_spec = scenario_laws(config, name)
    law_defaults, law_names = {}, ()
    if law_spec:  # the paper's laws need no parsing (nor sympy, when the workflow starts)
        from .laws import LawError, parse_laws

        try:
            laws = parse_laws(law_spec.get("controller"), law_spec.get("load"), f"scenarios.{name}")
        except LawError as exc:
            raise ConfigError(exc.key, exc.value, exc.problem) from None
        law_defaults, law_names = dict(laws.parameters), laws.parameter_names
    params: dict[str, float] = dict(law_defaults)
    prov: dict[str, dict[str, str]] = {k: {"origin": "choice", "note": "the default of the scenario's controller law"}
                                       for k in law_defaults}
    known = PARAMETER_NAMES + law_names
    for sc_name in reversed(chain):
        sc = scenarios[sc_name]
        for pname, value in (sc.get("parameters") or {}).items():
            if pname not in known:
                hint = difflib.get_close_matches(pname, known, n=1)
                raise ConfigError(f"scenarios.{sc_name}.parameters.{pname}", _MISSING, "unknown key" + (
                    f" (did you mean {hint[0]!r}?)" if hint else " (not a parameter of the paper or of the "
                                                                 "scenario's controller law)"))
            params[pname] = value
            prov[pname] = dict((sc.get("provenance") or {}).get(pname, {"origin": "user"}))
            prov[pname].setdefault("note", f"set in scenario {sc_name!r}")
    for pname in PARAMETER_NAMES:
        if pname not in params:
            raise ConfigError(f"scenarios.{name}.parameters.{pname}", _MISSING, "required parameter is missing")
        if not _is_number(params[pname]):
            raise ConfigError(f"scenarios.{name}.parameters.{pname}", params[pname], "must be a number")
    if params["L"] <= params["H"]:
        raise ConfigError(f"scenarios.{name}.parameters.H", params["H"],
                          f"must be below L = {params['L']!r}: L - H is the dq inductance")
    if params["H"] <= -params["L"] / 2:
        # The phase inductance matrix [[L, H, H], ...] has eigenvalues L - H (twice) and L + 2H:
        # the magnetic energy is positive only for -L/2 < H < L.
        raise ConfigError(f"scenarios.{name}.parameters.H", params["H"],
                          f"must be above -L/2 = {-params['L'] / 2!r}: the inductance matrix must be positive definite")
    title = next((scenarios[s]["title"] for s in chain if "title" in scenarios[s]), name)
    for pname in law_names:
        if not _is_number(params[pname]):
            raise ConfigError(f"scenarios.{name}.parameters.{pname}", params[pname], "must be a number")
    return Scenario(name=name, title=title,
                    parameters={n: float(params[n]) for n in known},
                    provenance={n: prov[n] for n in known}, laws=law_spec)


def scenario_laws(config: Mapping, name: str) -> dict:
    """A scenario's ``controller`` and ``load`` keys, each from the nearest scenario up its
    ``base`` chain that sets it (empty: the paper's laws). A calibration takes its base's."""
    cals = config.get("calibrations", {})
    cur = cals[name]["base"] if name in cals and name not in config["scenarios"] else name
    out: dict = {}
    seen = set()
    while cur is not None and cur not in seen and cur in config["scenarios"]:
        seen.add(cur)
        sc = config["scenarios"][cur]
        for key in ("controller", "load"):
            if key in sc and key not in out:
                out[key] = copy.deepcopy(sc[key])
        cur = sc.get("base")
    return out


def scenario_spec(config: Mapping, name: str) -> dict:
    """Describe a scenario or a calibration for a pipeline rule.

    Returns
    -------
    dict
        ``name``, ``title``, ``parameters``, ``provenance`` (of the scenario, or of a
        calibration's base), ``calibration`` (the calibration's name, or None) and, where
        the scenario has its own controller or load law, ``laws``.
    """
    cals = config.get("calibrations", {})
    if name in cals:
        base = resolve_scenario(config, cals[name]["base"])
        return {"name": name, "title": cals[name].get("title", name), "parameters": base.parameters,
                "provenance": base.provenance, "calibration": name, **({"laws": base.laws} if base.laws else {})}
    sc = resolve_scenario(config, name)
    return {"name": name, "title": sc.title, "parameters": sc.parameters, "provenance": sc.provenance,
            "calibration": None, **({"laws": sc.laws} if sc.laws else {})}


def claims_scenario(config: Mapping) -> str:
    """The scenario of the report's detailed sections: ``run.claims_scenario``, by default the first run."""
    return config["run"].get("claims_scenario", config["run"]["scenarios"][0])


def detail_scenarios(config: Mapping) -> list[str]:
    """The scenarios whose design chart, χ sweep, basins and case figures are computed
    (``run.detail``): by default the report's scenario, the only one the report shows them for;
    ``all``: every run one."""
    if config["run"].get("detail", "report") == "all":
        return list(config["run"]["scenarios"])
    return [claims_scenario(config)]


def run_calibrations(config: Mapping) -> list[str]:
    """The calibrations a run fits and compares: ``run.calibrations``, by default all."""
    cals = config.get("calibrations", {})
    return list(config["run"].get("calibrations", list(cals)))


def apply_fit(spec: Mapping, fit: Mapping | None) -> tuple[dict[str, float], dict[str, dict]]:
    """Parameters and provenance of a scenario spec, with a calibration's fitted values.

    Raises
    ------
    ConfigError
        If the spec is a calibration and no fit is given, or the fit is of another one.
    """
    params, prov = dict(spec["parameters"]), {k: dict(v) for k, v in spec["provenance"].items()}
    if spec.get("calibration") is None:
        return params, prov
    if fit is None or fit.get("name") != spec["calibration"]:
        raise ConfigError("scenario", spec["name"], "calibration has no matching fit.json")
    targets = ", ".join(fit["targets"])
    for k, v in fit["fitted"].items():
        params[k] = float(v)
        prov[k] = {"origin": "fit", "note": f"fitted by calibration {spec['calibration']!r} "
                                            f"({fit['variant']} model) to {targets}"}
    return params, prov


def parse_assignment(text: str, names: Iterable[str] = PARAMETER_NAMES) -> tuple[str, float]:
    """Parse ``NAME=VALUE`` from the command line into a parameter override.

    ``names`` are the parameters that may be set: by default the paper's; a scenario's
    laws add their own.

    Raises
    ------
    ConfigError
        For an unknown name or a value that is not a number.
    """
    if "=" not in text:
        raise ConfigError("--set", text, "must be NAME=VALUE")
    name, raw = (s.strip() for s in text.split("=", 1))
    names = list(names)
    if name not in names:
        hint = difflib.get_close_matches(name, names, n=1)
        raise ConfigError(f"--set {name}", _MISSING,
                          "unknown parameter" + (f" (did you mean {hint[0]!r}?)" if hint else ""))
    try:
        value = float(raw)
    except ValueError:
        raise ConfigError(f"--set {name}", raw, "must be a number") from None
    if not math.isfinite(value):
        raise ConfigError(f"--set {name}", raw, "must be a finite number")
    return name, value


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
