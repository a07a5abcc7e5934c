"""The drive's state models: symbols, the paper's printed equations, the Lagrange–Maxwell
derivation, controller and load laws, and the audit of the printed equations.

Modules
-------
symbols
    The sympy symbols of the paper's parameters and states.
state_model
    :class:`StateModel`, ``x' = f(x; p)``, and its files.
paper
    The paper's printed equations, transcribed.
laws
    A scenario's controller and load laws applied to a model.
configured, spec
    Models a config gives by their equations (or energies), and the checks of their names.
audit
    Each printed equation against the derivation.
derivation
    Lagrange–Maxwell, the three-phase model, the Park transform, the dq state models.
"""
