"""Checks of the names and values a config's model gives (``models.<name>``), shared by the
models given by their equations and by their energies."""

from __future__ import annotations

import keyword
from dataclasses import dataclass, replace
from typing import Any, Mapping

import numpy as np
import sympy as sp

from .expressions import CONSTANTS, FUNCTIONS, LawError, _NAME
from .state_model import CONFIGURED, StateModel, characteristic_coefficients

__all__ = ["check_names", "check_parameters", "check_keys_among", "configured_state_model", "continued_first", "ModelOutline",
           "outline_state_model", "SYMBOLIC_CHARPOLY_STATES", "SYMBOLIC_CHARPOLY_OPS"]


def check_names(value: Any, key: str, what: str) -> list[str]:
    """``value`` as a non-empty list of distinct names, each a letter, then letters, digits or _."""
    if not isinstance(value, list) or not value:
        raise LawError(key, value, f"must be a non-empty list of {what} names")
    for i, name in enumerate(value):
        if (not isinstance(name, str) or not _NAME.fullmatch(name) or name in FUNCTIONS or name in CONSTANTS
                or keyword.iskeyword(name)):
            raise LawError(f"{key}[{i}]", name, f"is not a {what} name (a letter, then letters, digits or _; "
                                                "not a function's, a constant's or a Python keyword)")
    dup = next((n for n in value if value.count(n) > 1), None)
    if dup is not None:
        raise LawError(key, value, f"names {dup!r} twice")
    return list(value)


def check_keys_among(mapping: Mapping, known: list[str], key: str, what: str, plural: str) -> None:
    """Each key of ``mapping`` (at ``key``) one of ``known``, else one line: ``<key>.<k> = <value>:
    is <what> (the <plural>: ...)``, e.g. an equation for no state."""
    for k in mapping:
        if k not in known:
            raise LawError(f"{key}.{k}", mapping[k], f"is {what} (the {plural}: " + ", ".join(known) + ")")


def check_parameters(params: Any, key: str, taken: Mapping[str, str] | None = None) -> list[str]:
    """The parameter names of ``params`` (name to a finite number), none of them a name in
    ``taken`` (name to what it already names, e.g. ``"a state"``)."""
    if not isinstance(params, Mapping) or not params:
        raise LawError(key, params, "must map each parameter name to its default value")
    names = check_names(list(params), key, "parameter")
    for p, v in params.items():
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v):
            raise LawError(f"{key}.{p}", v, "must be a finite number")
        if taken and p in taken:
            raise LawError(f"{key}.{p}", v, f"is also {taken[p]}'s name")
    return names


#: The most states whose characteristic polynomial is formed symbolically (8 states: 0.1 s; 10: 5 s).
SYMBOLIC_CHARPOLY_STATES = 8
#: The most operations (sympy's ``count_ops``, summed over the Jacobian) whose characteristic
#: polynomial is formed symbolically: its coefficients are expanded, which blows up on large
#: entries whatever the states. AUTO-07p's demo pla (Plant's neuron, 5 states, rational functions
#: of exponentials) has 778 and had not finished in 10 min; the examples and the gallery have 58 at most.
SYMBOLIC_CHARPOLY_OPS = 300


@dataclass(frozen=True)
class ModelOutline:
    """A config's model as its spec names it, checked but not built: what the config check
    needs of it (a derivation by energies takes seconds of sympy at 18 states).

    Attributes
    ----------
    variant : str
        The model's name.
    state_names, parameter_names : tuple of str
        Its states, and its parameters with the continued one first (as the built model's).
    measured_state : str
    """

    variant: str
    state_names: tuple[str, ...]
    parameter_names: tuple[str, ...]
    measured_state: str


def outline_state_model(name: str, spec: Mapping, key: str, states: list[str], parameters: list[str],
                        continued: str) -> ModelOutline:
    """The :class:`ModelOutline` of a config's model: its continued parameter first, its
    ``measured_state`` (default its first state) and the states of its ``units`` checked."""
    measured = spec.get("measured_state", states[0])
    if measured not in states:
        raise LawError(f"{key}.measured_state", measured, "is no state of the model (the states: "
                       + ", ".join(states) + ")")
    check_keys_among(spec.get("units", {}), states, f"{key}.units", "a unit of no state", "states")
    return ModelOutline(variant=name, state_names=tuple(states), parameter_names=_continued_order(parameters, continued),
                        measured_state=measured)


def configured_state_model(name: str, spec: Mapping, key: str, rhs, states: list[str], parameters: list[str],
                           continued: str) -> StateModel:
    """The :class:`StateModel` of a config's model: its continued parameter first, its
    ``measured_state`` (default its first state) checked, its characteristic polynomial formed."""
    measured = outline_state_model(name, spec, key, states, parameters, continued).measured_state
    model = StateModel(variant=name, system=CONFIGURED, rhs=rhs, own_states=tuple(states),
                       own_parameters=_continued_order(parameters, continued), own_measured=measured,
                       own_units=tuple((s, str(spec["units"][s])) for s in states if s in spec.get("units", {})))
    # The symbolic characteristic polynomial grows exponentially with the states (Berkowitz on a
    # dense symbolic Jacobian) and with its entries' size (expanded): past SYMBOLIC_CHARPOLY_STATES
    # or SYMBOLIC_CHARPOLY_OPS the analysis forms it numerically.
    if len(states) > SYMBOLIC_CHARPOLY_STATES:
        return model
    J = model.jacobian()  # (once: its size decides, and the polynomial is formed from it)
    if sum(sp.count_ops(e) for e in J) > SYMBOLIC_CHARPOLY_OPS:
        return model
    return replace(model, charpoly=characteristic_coefficients(J))


def _continued_order(parameters, continued: str) -> tuple[str, ...]:
    return (continued, *[p for p in parameters if p != continued])


def continued_first(model: StateModel, continued: str) -> StateModel:
    """A configured model with the parameter ``continued`` put first (the one every analysis
    continues in), the others in their order: the model :func:`configured_state_model` builds
    from the same equations with ``continued`` (its characteristic coefficients do not depend
    on the order, so they are kept)."""
    if continued not in model.own_parameters:
        raise ValueError(f"model {model.variant!r} has no parameter {continued!r}")
    return replace(model, own_parameters=_continued_order(model.own_parameters, continued))
