"""A model given by its energies (``models.<name>`` with ``energies:``), read: every name and
expression checked and parsed, the transform's matrix T of eq (16) formed, nothing derived. The
config check stops here (:func:`outline_energies_model`); the Lagrange–Maxwell derivation of
eq (7) (:mod:`cutterdyn.model.derivation.energies`) goes on from it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import sympy as sp

from ..expressions import LawError, parse_law_expression
from ..spec import ModelOutline, check_keys_among, check_names, check_parameters, outline_state_model
from ..symbols import symbol
from .rate_transform import transform_matrix

__all__ = ["EnergiesSpec", "parse_energies_spec", "outline_energies_model", "ENERGIES"]

#: The energies a model may give (with ``forces``).
ENERGIES = ("kinetic", "potential", "magnetic", "dissipation")


def _mapping(value: Any, key: str, what: str) -> Mapping:
    if not isinstance(value, Mapping) or not value:
        raise LawError(key, value, f"must be a mapping {what}")
    return value


def outline_energies_model(name: str, spec: Mapping, continuation_parameter: str | None = None,
                           key: str | None = None) -> ModelOutline:
    """The names of the model ``models.<name>`` by its energies, every expression parsed but
    the model not derived (the config check's: seconds of sympy saved at 18 states).

    Raises
    ------
    LawError
        One line naming the key, for what :func:`derive_energies_model` finds before it
        derives: names, symbols, smoothness, forces on no coordinate, the transform's shape.
    """
    key = key or f"models.{name}"
    sp_ = parse_energies_spec(spec, continuation_parameter, key)
    return outline_state_model(name, spec, key, sp_.states, sp_.pnames, sp_.cp)


@dataclass
class EnergiesSpec:
    """A model's energies spec, parsed: its names, the dummies the derivation works in (so that a
    state may share a rate's name), every expression in them."""

    coords_spec: Mapping
    coords: list
    rates: list
    new_rates: list
    pnames: list
    cp: str
    tr: Mapping
    dummy: dict
    inside: dict
    q_sym: dict
    v_sym: dict
    rate_of: dict
    parts: dict
    old: list
    T: Any
    forces: dict
    transformed: set
    held: list
    new_forces: list
    st_spec: Mapping
    states: list
    phi: dict


def parse_energies_spec(spec: Mapping, continuation_parameter: str | None, key: str) -> EnergiesSpec:
    """Every name and expression of ``models.<name>`` by its energies checked and parsed, in the
    order its keys are read (errors name ``key``'s sub-keys)."""
    coords_spec = _mapping(spec.get("coordinates"), f"{key}.coordinates",
                           "of each generalized coordinate to the name of its rate, e.g. {theta1: omega1}")
    coords = check_names(list(coords_spec), f"{key}.coordinates", "coordinate")
    rates = check_names([coords_spec[c] for c in coords], f"{key}.coordinates", "rate")
    taken = {**dict.fromkeys(coords, "a coordinate"), **dict.fromkeys(rates, "a rate")}
    both = next((r for r in rates if r in coords), None)
    if both is not None:
        raise LawError(f"{key}.coordinates", both, "names both a coordinate and a rate")
    tr = spec.get("transform")
    tr = {} if tr is None else _mapping(tr, f"{key}.transform", "with park: or matrix:, rates: and to:")
    new_rates = check_names(tr.get("to"), f"{key}.transform.to", "rate") if tr else []
    for i, r in enumerate(new_rates):
        if r in taken:
            raise LawError(f"{key}.transform.to[{i}]", r, f"is already {taken[r]}'s name")
    taken.update(dict.fromkeys(new_rates, "a new rate"))
    pnames = check_parameters(spec.get("parameters"), f"{key}.parameters", taken)
    cp = pnames[0] if continuation_parameter is None else continuation_parameter
    if cp not in pnames:
        raise LawError(f"{key}.parameters", pnames, f"has no parameter {cp!r} to continue in")

    # Coordinates and rates are dummies inside, so a state may share a rate's name (omega1: omega1).
    dummy = {n: sp.Dummy(n, real=True) for n in (*coords, *rates, *new_rates)}
    inside = {symbol(n): d for n, d in dummy.items()}
    q_sym = {c: dummy[c] for c in coords}
    v_sym = {c: dummy[r] for c, r in zip(coords, rates)}
    rate_of = dict(zip(rates, coords))
    base_names = set(coords) | set(rates) | set(pnames)
    smooth_in = tuple(coords) + tuple(rates)

    en = _mapping(spec.get("energies"), f"{key}.energies", "with kinetic, potential, magnetic, dissipation, forces")
    for k in en:
        if k not in (*ENERGIES, "forces"):
            raise LawError(f"{key}.energies.{k}", en[k], "is no part of the energies (kinetic, potential, magnetic, "
                                                         "dissipation, forces)")
    parts = {k: parse_law_expression(en[k], f"{key}.energies.{k}", base_names, smooth_in).xreplace(inside)
             if k in en else sp.Integer(0) for k in ENERGIES}
    if parts["kinetic"] == 0 and parts["magnetic"] == 0:
        raise LawError(f"{key}.energies", sorted(en), "needs a kinetic or a magnetic energy (no rate has inertia)")

    # The transform: which old rates, the new ones, T.
    old, T = [], None
    if tr:
        old = check_names(tr.get("rates"), f"{key}.transform.rates", "rate")
        for i, r in enumerate(old):
            if r not in rate_of:
                raise LawError(f"{key}.transform.rates[{i}]", r, "is no coordinate's rate (the rates: "
                               + ", ".join(rates) + ")")
        if len(new_rates) != len(old):
            raise LawError(f"{key}.transform.to", new_rates, f"must name {len(old)} new rates, one per rate "
                                                              "transformed")
        T = transform_matrix(tr, f"{key}.transform", len(old), coords, spec["parameters"]).xreplace(inside)
    forces_spec = en.get("forces") or {}
    if not isinstance(forces_spec, Mapping):
        raise LawError(f"{key}.energies.forces", forces_spec, "must map coordinates to their generalized forces")
    transformed = {rate_of[r] for r in old}
    check_keys_among(forces_spec, coords, f"{key}.energies.forces", "a force on no coordinate", "coordinates")
    for c in forces_spec:
        if c in transformed:
            raise LawError(f"{key}.energies.forces.{c}", forces_spec[c], "acts on a transformed rate: give it in "
                                                                         "transform.forces, by new rate")
    forces = {c: parse_law_expression(v, f"{key}.energies.forces.{c}", base_names, smooth_in).xreplace(inside)
              for c, v in forces_spec.items()}

    held, new_forces = [], []
    if tr:
        held = tr.get("held") or []
        held = check_names(held, f"{key}.transform.held", "rate") if held else []
        for i, r in enumerate(held):
            if r not in new_rates:
                raise LawError(f"{key}.transform.held[{i}]", r, "is no new rate of the transform (the new rates: "
                               + ", ".join(new_rates) + ")")
        tf = tr.get("forces") or {}
        if not isinstance(tf, Mapping):
            raise LawError(f"{key}.transform.forces", tf, "must map new rates to their generalized forces")
        check_keys_among(tf, new_rates, f"{key}.transform.forces", "a force on no new rate", "new rates")
        for r in tf:
            if r in held:
                raise LawError(f"{key}.transform.forces.{r}", tf[r], "acts on a held rate, whose force is whatever "
                                                                     "holds it: leave it out")
        names = base_names | set(new_rates)
        new_forces = [parse_law_expression(tf[r], f"{key}.transform.forces.{r}", names, smooth_in + tuple(new_rates))
                      .xreplace(inside) if r in tf else sp.Integer(0) for r in new_rates]

    # The states: expressions in the coordinates and the rates left after the transform.
    st_spec = _mapping(spec.get("states"), f"{key}.states", "of each state to its expression in the coordinates "
                                                            "and rates, e.g. {alpha: theta1 - theta2, omega1: omega1}")
    states = check_names(list(st_spec), f"{key}.states", "state")
    for s in states:
        if s in pnames:
            raise LawError(f"{key}.states.{s}", st_spec[s], "is also a parameter's name")
    allowed = (set(coords) | {coords_spec[c] for c in coords if c not in transformed}
               | {r for r in new_rates if r not in held} | set(pnames))
    phi = {s: parse_law_expression(str(st_spec[s]), f"{key}.states.{s}", allowed, ()).xreplace(inside)
           for s in states}
    return EnergiesSpec(coords_spec=coords_spec, coords=coords, rates=rates, new_rates=new_rates, pnames=pnames,
                           cp=cp, tr=tr, dummy=dummy, inside=inside, q_sym=q_sym, v_sym=v_sym, rate_of=rate_of,
                           parts=parts, old=old, T=T, forces=forces, transformed=transformed, held=held,
                           new_forces=new_forces, st_spec=st_spec, states=states, phi=phi)
