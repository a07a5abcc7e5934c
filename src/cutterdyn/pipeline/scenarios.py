"""A scenario resolved to its parameters: ``base`` inheritance, the origin of every value, its
controller and load laws, and a calibration's fitted values applied.
"""

from __future__ import annotations

import copy
import difflib
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Mapping

from ..names import PARAMETER_NAMES
from .loader import _MISSING, ConfigError

if TYPE_CHECKING:  # the main process's config check imports this module: no sympy there
    from ..model.state_model import StateModel

__all__ = ["Scenario", "ModelScenario", "is_model_scenario", "resolve_scenario", "resolve_model_scenario",
           "scenario_laws", "scenario_spec", "apply_fit"]


@dataclass(frozen=True)
class Scenario:
    """A named parameter set with the origin of each value.

    Attributes
    ----------
    name : str
    title : str
    parameters : dict
        All of :data:`cutterdyn.names.PARAMETER_NAMES`, then the laws' own, as floats.
    provenance : dict
        ``{name: {"origin": "paper"|"choice"|"fit"|"user", "note": str}}`` for every parameter.
    laws : dict
        The scenario's ``controller`` and ``load`` keys as the config gives them (inherited
        through ``base``; empty for the paper's laws); :func:`cutterdyn.model.laws.parse_laws` reads them.
    """

    name: str
    title: str
    parameters: dict[str, float]
    provenance: dict[str, dict[str, str]]
    laws: dict = field(default_factory=dict)

    def vector(self) -> list[float]:
        """Parameter values in :data:`PARAMETER_NAMES` order."""
        return [self.parameters[n] for n in PARAMETER_NAMES]


@dataclass(frozen=True)
class ModelScenario:
    """A scenario of a model the config gives by its equations (``model:``).

    Attributes
    ----------
    name, title : str
    model : StateModel
        The configured model, its continuation parameter first.
    parameters : numpy.ndarray
        Its parameter vector, in the model's order: the model's defaults, the scenario's values.
    seed : numpy.ndarray or None
        ``equilibrium_seed``: a state near the operating equilibrium.
    seed_at : float or None
        ``equilibrium_seed_at``: the continuation parameter's value the seed is given at (None:
        the range's lower end, or wherever it is asked for).
    gains : tuple of str
    temperature : mapping or None
        The copper law of its continuation parameter (``temperature``), where it is continued in
        the parameter the config names (not in another one ``--over`` picks).
    """

    name: str
    title: str
    model: Any
    parameters: Any
    seed: Any = None
    seed_at: float | None = None
    gains: tuple[str, ...] = ()
    temperature: Any = None

    @property
    def continuation_parameter(self) -> str:
        return self.model.parameter_names[0]

    def chart_axes(self, y: str, held: str | None, y_key: str, held_key: str) -> tuple[str, str]:
        """The design chart's axes: the continuation parameter, and the held parameter (``held``,
        or the model's first other than those two); ``y`` one of the gains where the scenario
        names them. Errors name ``y_key`` and ``held_key``."""
        names = self.model.parameter_names
        x = names[0]
        if y not in names or y == x:
            raise ConfigError(y_key, y, f"must be a parameter of model {self.model.variant!r} other than {x} "
                              "(one of " + ", ".join(n for n in names if n != x) + ")")
        if self.gains and y not in self.gains:
            raise ConfigError(y_key, y, f"is not one of scenario {self.name!r}'s gains ({', '.join(self.gains)})")
        held = held or next((n for n in names if n not in (x, y)), None)
        if held is None or held not in names or held in (x, y):
            raise ConfigError(held_key, held, f"must be a parameter of model {self.model.variant!r} other than "
                                              f"{x} and {y}")
        return x, held

    def equilibrium_seeds(self, p, at: float) -> list | None:
        """The equilibrium at the continuation parameter ``at``, by Newton from the seed, as the
        seeds of the bifurcation picture (None without a seed: the multistart search decides). A
        seed given at another value (``seed_at``) is solved there and its branch followed to ``at``
        by arclength, through its folds.

        Raises
        ------
        EquilibriumError
            Where Newton from the seed finds none, or its branch does not reach ``at``.
        """
        if self.seed is None:
            return None
        from ..bifurcation.equilibria import trace_equilibrium
        from ..linear.equilibria import EquilibriumError
        from ..linear.numeric import linear_model
        from ..parameters import with_continued

        lm, given = linear_model(self.model), at if self.seed_at is None else self.seed_at
        x = lm.newton(self.seed, with_continued(p, given))
        cp = self.continuation_parameter
        if x is None:
            raise EquilibriumError(f"no equilibrium near scenarios.{self.name}.equilibrium_seed at {cp} = {given:g}")
        if given != at:
            x = trace_equilibrium(lm, p, x, given, at)
            if x is None:
                raise EquilibriumError(f"the branch of the equilibrium through scenarios.{self.name}.equilibrium_seed "
                                       f"at {cp} = {given:g} does not reach {cp} = {at:g}")
        return [x]

    def equilibrium_at(self, p, at: float, start: float):
        """The scenario's equilibrium at ``at`` of its continuation parameter: from the seed's
        equilibrium at ``start`` (the range's lower end, :meth:`equilibrium_seeds`) followed along the parameter to
        ``at``, so that a far ``at`` stays on the seed's branch (Newton from the seed there may
        land on another). Without a seed, the equilibrium nearest the origin at ``at``.

        Raises
        ------
        EquilibriumError
            Where none is found, or the branch is lost on the way.
        """
        import numpy as np

        from ..linear.equilibria import EquilibriumError, follow_equilibrium, nearest_equilibrium
        from ..linear.numeric import linear_model
        from ..parameters import with_continued

        lm = linear_model(self.model)
        if self.seed is None:
            x = nearest_equilibrium(lm, with_continued(p, at))
            if x is None:
                raise EquilibriumError(f"no equilibrium at {self.continuation_parameter} = {at:g}")
            return x
        x = self.equilibrium_seeds(p, start)[0]
        return x if at == start else follow_equilibrium(lm, p, np.linspace(start, at, 201), x)[-1]


def is_model_scenario(config: Mapping, name: str) -> bool:
    """Whether the scenario ``name`` is of a model of ``models:`` (not the paper's)."""
    return "model" in (config.get("scenarios", {}).get(name) or {})


def resolve_model_scenario(config: Mapping, name: str, continuation_parameter: str | None = None,
                           model: StateModel | None = None, derive: bool = True) -> ModelScenario:
    """Resolve a scenario of a configured model: the model parsed with the scenario's
    continuation parameter (or ``continuation_parameter``) first, its parameter vector and
    equilibrium seed.

    ``model``: the scenario's model already built from the config (a study's model record,
    :func:`cutterdyn.model.state_model.load_model_record`), which is then not parsed or
    derived again; the continuation parameter is put first in it.

    ``derive=False``: the model's :class:`~cutterdyn.model.spec.ModelOutline` only, its spec
    checked but not built (the config check's: a derivation by energies takes seconds at 18
    states); what only the derivation finds is then the stage's error.

    Raises
    ------
    ConfigError
        One line naming the key: an unknown model, a parameter or gain the model lacks, a
        seed of the wrong length, keys of the paper's scenarios (base, controller, load), or
        any error of the model's equations (:func:`cutterdyn.model.configured.configured_model`).
    """
    import numpy as np

    from ..model.configured import configured_model, configured_parameters, outline_model
    from ..model.spec import continued_first
    from ..model.expressions import LawError

    sc = config["scenarios"][name]
    key = f"scenarios.{name}"
    models = config.get("models") or {}
    mname = sc["model"]
    if mname not in models:
        raise ConfigError(f"{key}.model", mname, "unknown model" + (
            f" (defined: {', '.join(sorted(models))})" if models else " (the config has no models:)"))
    for k in ("base", "controller", "load", "provenance"):
        if k in sc:
            raise ConfigError(f"{key}.{k}", _MISSING, "a scenario of a configured model has none (write laws into "
                                                      "the model's equations; give all its values in parameters)")
    spec = models[mname]
    cp_key = f"{key}.continuation_parameter" if continuation_parameter is None else "--over"
    cp = sc.get("continuation_parameter") if continuation_parameter is None else continuation_parameter
    if cp is not None and cp not in (spec.get("parameters") or {}):
        hint = difflib.get_close_matches(str(cp), list(spec.get("parameters") or {}), n=1)
        raise ConfigError(cp_key, cp, f"is no parameter of model {mname!r}"
                          + (f" (did you mean {hint[0]!r}?)" if hint else ""))
    try:
        if model is None:
            model = (configured_model if derive else outline_model)(mname, spec, cp)
        elif model.variant != mname:
            raise ValueError(f"the model given for scenario {name!r} is {model.variant!r}, not {mname!r}")
        elif cp is not None:  # else the record's own order: the config's, as configured_model gives
            model = continued_first(model, cp)
        p = configured_parameters(model, spec["parameters"], sc.get("parameters") or {}, f"{key}.parameters")
    except LawError as exc:
        raise ConfigError(exc.key, exc.value, exc.problem) from None
    for i, g in enumerate(sc.get("gains") or []):
        if g not in model.parameter_names:
            raise ConfigError(f"{key}.gains[{i}]", g, f"is no parameter of model {mname!r}")
    seed = sc.get("equilibrium_seed")
    if seed is not None:
        if len(seed) != len(model.state_names):
            raise ConfigError(f"{key}.equilibrium_seed", seed, f"model {mname!r} has {len(model.state_names)} states ("
                              + ", ".join(model.state_names) + ")")
        seed = np.array(seed, dtype=float)
    seed_at = sc.get("equilibrium_seed_at")
    if seed_at is not None and seed is None:
        raise ConfigError(f"{key}.equilibrium_seed_at", seed_at, "gives where equilibrium_seed is given: set that too")
    if seed_at is not None and "range" in sc and not min(sc["range"]) <= seed_at <= max(sc["range"]):
        raise ConfigError(f"{key}.equilibrium_seed_at", seed_at,
                          f"lies outside the scenario's range {list(sc['range'])}")
    as_configured = continuation_parameter is None or continuation_parameter == sc.get("continuation_parameter")
    return ModelScenario(name=name, title=sc.get("title", name), model=model, parameters=p, seed=seed,
                         seed_at=None if seed_at is None else float(seed_at),
                         gains=tuple(sc.get("gains") or ()), temperature=sc.get("temperature") if as_configured else None)


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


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
        from ..model.expressions import LawError
        from ..model.laws import parse_laws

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
