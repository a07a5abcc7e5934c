"""Models the config gives by their state equations (or, delegated to
:mod:`cutterdyn.model.derivation.energies`, by their energies): ``models.<name>`` with ``states``,
``parameters`` (name to default value), ``equations`` (state to right-hand side) and optionally
``measured_state`` (the state whose amplitude sizes a cycle; default the first), e.g. the
dimensionless PMSM of Li et al. (2002)::

    models:
      pmsm_li2002:
        states: [i_d, i_q, omega]
        parameters: {sigma: 5.46, gamma: 20.0, u_d: 0.0, u_q: 0.0, T_L: 0.0}
        equations:
          i_d: "-i_d + omega*i_q + u_d"
          i_q: "-i_q - omega*i_d + gamma*omega + u_q"
          omega: "sigma*(i_q - omega) - T_L"

Each right-hand side goes through the laws' safe parser (:func:`parse_law_expression`: no code
evaluated, size bounded, smooth in the states to third order). The model is a
:class:`StateModel` of system :data:`CONFIGURED` whose first parameter is the one continued
(a scenario's ``continuation_parameter``), so every analysis that continues a model's first
parameter runs on it unchanged.
"""

from __future__ import annotations

import json

from typing import Mapping

import numpy as np
import sympy as sp

from .expressions import LawError, parse_law_expression
from .spec import (ModelOutline, check_keys_among, check_names, check_parameters, configured_state_model,
                   outline_state_model)
from .state_model import StateModel

__all__ = ["configured_model", "outline_model", "configured_parameters"]


def configured_model(name: str, spec: Mapping, continuation_parameter: str | None = None,
                     key: str | None = None) -> StateModel:
    """The state model ``models.<name>`` of a config, its continuation parameter first.

    Parameters
    ----------
    name : str
        The model's name (its :attr:`StateModel.variant`).
    spec : mapping
        ``states``, ``parameters`` and ``equations`` as the config gives them.
    continuation_parameter : str, optional
        The parameter put first (default: the first the config lists).
    key : str, optional
        The config key errors name (default ``models.<name>``).

    Raises
    ------
    LawError
        One line naming the key: an undeclared symbol, a state without an equation, an
        equation for no state, a right-hand side that is not smooth in the states, a name
        used as both a state and a parameter.
    """
    key = key or f"models.{name}"
    try:
        # One process derives one model once (the config check, then the job's stage): by its
        # energies that is seconds of sympy at 18 states.
        memo = (name, json.dumps(spec, sort_keys=True, default=str), continuation_parameter, key)
    except (TypeError, ValueError):
        memo = None
    if memo is not None and memo in _MODELS:
        return _MODELS[memo]
    model = _configured_model(name, spec, continuation_parameter, key)
    if memo is not None:
        _MODELS[memo] = model
    return model


#: The models built in this process, by (name, spec, continued parameter, key).
_MODELS: dict = {}


def outline_model(name: str, spec: Mapping, continuation_parameter: str | None = None,
                  key: str | None = None) -> ModelOutline:
    """The names of the model ``models.<name>``, its spec checked but the model not built.

    Every name, every expression's symbols and smoothness are checked as
    :func:`configured_model` checks them; what only the derivation finds (by energies: a
    singular mass matrix, states that do not determine the coordinates) is left to it.

    Parameters
    ----------
    name, spec, continuation_parameter, key
        As :func:`configured_model`'s.

    Raises
    ------
    LawError
        One line naming the key, as :func:`configured_model`'s.
    """
    key = key or f"models.{name}"
    _check_form(spec, key)
    if "energies" in spec:
        from .derivation.energies_spec import outline_energies_model

        return outline_energies_model(name, spec, continuation_parameter, key)
    _, states, pnames, cp = _parse_equations(spec, continuation_parameter, key)
    return outline_state_model(name, spec, key, states, pnames, cp)


def _check_form(spec: Mapping, key: str) -> None:
    if not isinstance(spec, Mapping):
        raise LawError(key, spec, "must be a mapping with states, parameters and equations")
    if ("energies" in spec) == ("equations" in spec):
        raise LawError(key, sorted(spec), "must give the model by its equations (equations:) or by its energies "
                                          "(energies:), one of the two")


def _configured_model(name: str, spec: Mapping, continuation_parameter: str | None, key: str) -> StateModel:
    """:func:`configured_model`, built."""
    _check_form(spec, key)
    if "energies" in spec:
        from .derivation.energies import derive_energies_model

        return derive_energies_model(name, spec, continuation_parameter, key).model
    rhs, states, pnames, cp = _parse_equations(spec, continuation_parameter, key)
    return configured_state_model(name, spec, key, rhs, states, pnames, cp)


def _parse_equations(spec: Mapping, continuation_parameter: str | None, key: str):
    """A model by its equations: its right-hand sides parsed, its states, parameters and continued one."""
    states = check_names(spec.get("states"), f"{key}.states", "state")
    pnames = check_parameters(spec.get("parameters"), f"{key}.parameters", dict.fromkeys(states, "a state"))
    eqs = spec.get("equations")
    if not isinstance(eqs, Mapping):
        raise LawError(f"{key}.equations", eqs, "must map each state to its right-hand side")
    check_keys_among(eqs, states, f"{key}.equations", "an equation for no state", "states")
    for s in states:
        if s not in eqs:
            raise LawError(f"{key}.equations", sorted(eqs), f"the state {s!r} has no equation")
    cp = pnames[0] if continuation_parameter is None else continuation_parameter
    if cp not in pnames:
        raise LawError(f"{key}.parameters", pnames, f"has no parameter {cp!r} to continue in")
    known = set(states) | set(pnames)
    rhs = sp.Matrix([parse_law_expression(eqs[s], f"{key}.equations.{s}", known, tuple(states)) for s in states])
    return rhs, states, pnames, cp


def configured_parameters(model: StateModel, defaults: Mapping[str, float], overrides: Mapping[str, float],
                          key: str) -> np.ndarray:
    """The parameter vector of a configured model, in its order: the model's defaults with a
    scenario's overrides (an override of no parameter of the model is an error naming it)."""
    for p, v in overrides.items():
        if p not in model.parameter_names:
            raise LawError(f"{key}.{p}", v, "is no parameter of the model (its parameters: "
                                            + ", ".join(model.parameter_names) + ")")
    values = {**defaults, **overrides}
    return np.array([float(values[p]) for p in model.parameter_names])
