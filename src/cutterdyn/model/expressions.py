"""Expressions from a config, parsed safely into sympy.

An expression is checked on Python's syntax tree before sympy sees it: only numbers, names, the
arithmetic operators and calls of the whitelisted functions pass, so no code in a config is ever
evaluated. Every stage differentiates a model in its states up to third order (Jacobian, l1),
so an expression whose derivatives there are not smooth (``Abs``, ``Min``/``Max`` of a state) is
refused with the reason.
"""

from __future__ import annotations

import ast
import re
from typing import Any, Callable

import sympy as sp
from sympy.parsing.sympy_parser import auto_number, parse_expr

from .symbols import symbol as _symbol

__all__ = ["FUNCTIONS", "LawError", "parse_law_expression"]


#: The functions a law may call, by the name it uses.
FUNCTIONS: dict[str, Callable] = {
    "tanh": sp.tanh, "sqrt": sp.sqrt, "exp": sp.exp, "log": sp.log, "sin": sp.sin, "cos": sp.cos,
    "atan": sp.atan, "sinh": sp.sinh, "cosh": sp.cosh, "erf": sp.erf,
    "Min": sp.Min, "Max": sp.Max, "Abs": sp.Abs, "sign": sp.sign,
}


_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


_OPERATORS = (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow, ast.USub, ast.UAdd)


# Atoms whose presence in a derivative means the law is not smooth there.
_NOT_SMOOTH = (sp.Heaviside, sp.DiracDelta, sp.sign, sp.Abs, sp.Min, sp.Max, sp.Piecewise, sp.Derivative, sp.Subs)


_PARSE_GLOBALS = {"__builtins__": {}, "Integer": sp.Integer, "Float": sp.Float, "Rational": sp.Rational, **FUNCTIONS}


class LawError(ValueError):
    """A law in the config is invalid; ``key`` names it, the message says why in one line."""

    def __init__(self, key: str, value: Any, problem: str):
        self.key, self.value, self.problem = key, value, problem
        super().__init__(f"{key} = {value!r}: {problem}")


def _check_syntax(text: str, key: str, names: set[str]) -> None:
    """Refuse anything but numbers, known names, arithmetic and whitelisted calls."""
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as exc:
        raise LawError(key, text, f"is not an expression (syntax error at column {exc.offset})") from None
    for node in ast.walk(tree):
        if isinstance(node, (ast.Expression, ast.Load)) or isinstance(node, _OPERATORS):
            continue
        if isinstance(node, ast.BinOp) and isinstance(node.op, _OPERATORS):
            continue
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, _OPERATORS):
            continue
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool):
            continue
        if isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name) or node.func.id not in FUNCTIONS:
                what = node.func.id if isinstance(node.func, ast.Name) else ast.unparse(node.func)
                raise LawError(key, text, f"calls {what!r}, which is not an allowed function "
                                          f"(allowed: {', '.join(sorted(FUNCTIONS))})")
            if node.keywords:
                raise LawError(key, text, f"{node.func.id}() takes no keyword arguments")
            continue
        if isinstance(node, ast.Name):
            if node.id not in names and node.id not in FUNCTIONS:
                import difflib

                hint = difflib.get_close_matches(node.id, sorted(names), n=1)
                raise LawError(key, text, f"unknown symbol {node.id!r}"
                               + (f" (did you mean {hint[0]!r}?)" if hint else "")
                               + "; a law may use " + ", ".join(sorted(names)))
            continue
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.BitXor):
            raise LawError(key, text, "uses ^, which is not a power here: write ** for powers")
        kinds = {ast.Attribute: "attribute access", ast.Lambda: "a lambda", ast.Subscript: "indexing",
                 ast.Constant: "a constant that is not a number"}
        kind = next((v for k, v in kinds.items() if isinstance(node, k)), type(node).__name__)
        raise LawError(key, text, f"holds {kind}, which a law may not: only numbers, symbols, "
                                  "+ - * / ** and the allowed functions")


def parse_law_expression(text: Any, key: str, names: set[str], states: tuple[str, ...] = ()) -> sp.Expr:
    """Parse one law into a sympy expression, safely.

    Parameters
    ----------
    text : str
        The expression, as the config writes it.
    key : str
        Its config key, named by every error.
    names : set of str
        The state and parameter names it may use.
    states : tuple of str
        The states it is differentiated in (to third order): it must be smooth in them.

    Raises
    ------
    LawError
    """
    if not isinstance(text, str) or not text.strip():
        raise LawError(key, text, "must be a non-empty expression in quotes")
    text = text.strip()
    _check_syntax(text, key, names)
    local = {n: _symbol(n) for n in names}
    try:
        expr = parse_expr(text, local_dict=local, global_dict=dict(_PARSE_GLOBALS), transformations=(auto_number,))
    except Exception as exc:  # sympy's own evaluation errors (e.g. a wrong number of arguments)
        raise LawError(key, text, f"cannot be evaluated ({type(exc).__name__}: {exc})") from None
    if not isinstance(expr, sp.Expr) or expr.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
        raise LawError(key, text, "is not a finite real expression")
    _check_smooth(expr, text, key, [_symbol(s) for s in states if s in names])
    return expr


def _check_smooth(expr: sp.Expr, text: str, key: str, xs: list[sp.Symbol]) -> None:
    """Refuse a law whose first three derivatives in the states hold a non-smooth atom."""
    current = [expr]
    states = set(xs)
    for order in (1, 2, 3):
        current = [sp.diff(e, x) for e in current for x in xs]
        for d in current:
            # A kink in the parameters alone (Max(Kc, 0)) is no kink in the states.
            bad = next((a for a in sp.preorder_traversal(d)
                        if isinstance(a, _NOT_SMOOTH) and a.free_symbols & states), None)
            if bad is not None:
                raise LawError(key, text, f"is not smooth in the states: its derivative of order {order} "
                                          f"holds {bad}, and the Jacobian and l1 need three derivatives "
                                          "(write a smooth saturation such as U*tanh(x/U))")
