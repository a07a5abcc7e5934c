"""Parameters of a model exchanged or relabelled: an exact renaming of symbols, so that an
analysis written over given parameter places (a crossing search in R, the design chart's
axes) runs over any parameters.
"""

from __future__ import annotations

from typing import Mapping

import numpy as np

from .state_model import StateModel, per_model

__all__ = ["exchange_parameters", "relabel_parameters", "place_parameters"]


_exchanged = per_model(lambda model: {})  # each model's exchanged copies, by the pair


def exchange_parameters(model: StateModel, p: np.ndarray, a: str, b: str) -> tuple[StateModel, np.ndarray]:
    """The model and parameter vector with parameters ``a`` and ``b`` exchanged.

    An exact renaming of two symbols: a stage that works in R (a crossing search, the design
    chart's R axis) or in Kn (the chart's other axis) then works in any parameter, the
    result's "R" (or "Kn") being the value of the other.
    """
    from dataclasses import replace

    names = list(model.parameter_names)
    for n in (a, b):
        if n not in names:
            raise ValueError(f"{n!r} is not a parameter of the model")
    if a == b:
        return model, np.array(p, dtype=float)
    # One exchanged model per model and pair, so that its numeric forms (linear_model, ...)
    # are built once however often a stage exchanges the same two parameters.
    swaps = _exchanged(model)
    if (a, b) not in swaps:
        A, B = model.parameters[names.index(a)], model.parameters[names.index(b)]
        swap = {A: B, B: A}
        cp = model.charpoly  # a model too large for its symbolic one has none (numeric coefficients)
        swaps[(a, b)] = replace(model, rhs=model.rhs.xreplace(swap),
                                charpoly=None if cp is None else tuple(c.xreplace(swap) for c in cp))
    swapped = swaps[(a, b)]
    q = np.array(p, dtype=float)
    ia, ib = names.index(a), names.index(b)
    q[[ia, ib]] = q[[ib, ia]]
    return swapped, q


def relabel_parameters(model: StateModel, p: np.ndarray,
                       slots: Mapping[str, str]) -> tuple[StateModel, np.ndarray]:
    """The model and parameter vector with parameter ``slots[s]`` in the place of ``s``.

    A sequence of :func:`exchange_parameters`: a stage written over the places R, Kn and Kc
    (the design chart) then works over any parameters, ``{"R": "Kc", "Kn": "Kd"}`` putting Kc
    where the stage continues R and Kd where it steps Kn (the displaced R and Kn take the
    vacated places). The names in ``slots`` must be distinct.
    """
    wanted = list(slots.values())
    if len(set(wanted)) != len(wanted):
        raise ValueError(f"the parameters {wanted} are not distinct")
    names = list(model.parameter_names)
    held = {n: n for n in names}          # place -> the parameter it holds
    m, q = model, np.array(p, dtype=float)
    for place, name in slots.items():
        if name not in names:
            raise ValueError(f"{name!r} is not a parameter of the model")
        where = next(k for k, v in held.items() if v == name)
        if where != place:
            m, q = exchange_parameters(m, q, place, where)
            held[place], held[where] = held[where], held[place]
    return m, q


def place_parameters(model: StateModel, p: np.ndarray, places: Mapping[str, str]) -> tuple[StateModel, np.ndarray]:
    """The model with parameter ``places[s]`` standing in the place named ``s`` (R, Kn, Kc).

    A model that has parameters of those names (the paper's) exchanges them
    (:func:`relabel_parameters`); a model the config gives, which has its own names, is renamed
    instead: ``places[s]`` becomes ``s`` (and a parameter of its own named ``s`` but standing in
    no place, ``_s``), its vector unchanged. Either way a stage written over the places runs
    over the chosen parameters.
    """
    from dataclasses import replace

    from .symbols import symbol

    names = list(model.parameter_names)
    if all(s in names for s in places):
        return relabel_parameters(model, p, places)
    chosen = list(places.values())
    for n in chosen:
        if n not in names:
            raise ValueError(f"{n!r} is not a parameter of the model")
    if len(set(chosen)) != len(chosen):
        raise ValueError(f"the parameters {chosen} are not distinct")
    if "R" in places and places["R"] != names[0]:
        raise ValueError(f"the continued parameter {places['R']!r} must come first (it is {names[0]!r})")
    back = {v: k for k, v in places.items()}
    new = [back.get(n, "_" + n if n in places else n) for n in names]
    rename = {symbol(a): symbol(b) for a, b in zip(names, new) if a != b}
    cp = model.charpoly
    renamed = replace(model, rhs=model.rhs.xreplace(rename),
                      charpoly=None if cp is None else tuple(c.xreplace(rename) for c in cp), own_parameters=tuple(new))
    return renamed, np.array(p, dtype=float)
