"""The symbols shared by the derivation, the paper transcription and the models.

Parameter names are the paper's and are the same in the config, on the command line
and in every result file. Defining each symbol once keeps the derived and the printed
equations comparable term by term.
"""

from __future__ import annotations

import sympy as sp

from ..names import PARAMETER_INDEX, PARAMETER_NAMES, STATE_NAMES

__all__ = [
    "PARAMETER_NAMES",
    "PARAMETER_INDEX",
    "PARAMETERS",
    "STATE_NAMES",
    "t",
    "param",
    "state",
    "symbol",
    "abc_functions",
    "current_functions",
    "SQRT6_2",
    "latex",
    "latex_name",
]

t = sp.Symbol("t", real=True)

# Physical parameters are real; positivity is a property of a scenario, not of the
# symbol, so that sign errors in printed equations are not simplified away.
PARAMETERS: dict[str, sp.Symbol] = {name: sp.Symbol(name, real=True) for name in PARAMETER_NAMES}

_STATES: dict[str, sp.Symbol] = {
    name: sp.Symbol(name, real=True) for name in STATE_NAMES["original"]
}

#: sqrt(6)/2, the flux factor of the power-invariant transform.
SQRT6_2 = sp.sqrt(6) / 2


def param(name: str) -> sp.Symbol:
    """Return the sympy symbol of a named parameter.

    Parameters
    ----------
    name : str
        One of :data:`PARAMETER_NAMES`.

    Returns
    -------
    sympy.Symbol
    """
    return PARAMETERS[name]


def state(name: str) -> sp.Symbol:
    """Return the sympy symbol of a named dq state (``I_d``, ``I_q``, ``alpha``, ...)."""
    return _STATES[name]


def symbol(name: str) -> sp.Symbol:
    """Return the real symbol of any state or parameter name: the paper's, or one a
    scenario's controller law adds (equal to the symbol a law's expression holds)."""
    return PARAMETERS.get(name) or _STATES.get(name) or sp.Symbol(name, real=True)


def abc_functions() -> dict[str, sp.Function]:
    """Return the time functions of the three-phase model.

    Returns
    -------
    dict
        ``e_a, e_b, e_c`` (charges), ``theta1, theta2`` (angles) and ``u_a, u_b, u_c``
        (phase voltages), each a function of :data:`t`.
    """
    names = ("e_a", "e_b", "e_c", "theta1", "theta2", "u_a", "u_b", "u_c")
    return {name: sp.Function(name, real=True)(t) for name in names}


def current_functions() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """Return the phase currents i_a(t), i_b(t), i_c(t) as time functions (shared by the
    derivation and the paper's transcription, which must not depend on each other)."""
    return tuple(sp.Function(n, real=True)(t) for n in ("i_a", "i_b", "i_c"))


def _decorated(name: str) -> bool:
    """Whether sympy's printer would read more into the name than subscripts: a superscript
    (``u__2`` as u²) or a modifier suffix (``uabs`` as |u|, ``xhat``, ``vbar``, ``aprime``)."""
    from sympy.printing.conventions import split_super_sub
    from sympy.printing.latex import modifier_dict

    base, supers, _ = split_super_sub(name)
    return bool(supers) or any(base.lower().endswith(k) and len(base) > len(k) for k in modifier_dict)


def latex(expr) -> str:
    """sympy's LaTeX of ``expr``, each symbol whose name sympy would decorate set as written
    (``\\mathrm{uabs}``, not |u|); the paper's names print as sympy prints them."""
    names = {sym: r"\mathrm{%s}" % sym.name.replace("_", r"\_") for sym in getattr(expr, "free_symbols", ())
             if isinstance(sym, sp.Symbol) and _decorated(sym.name)}
    return sp.latex(expr, symbol_names=names) if names else sp.latex(expr)


def latex_name(name: str) -> str:
    """The LaTeX of a state's or parameter's name, as :func:`latex` sets it in an expression."""
    return latex(sp.Symbol(name))
