"""Expressions from a config, parsed safely into sympy.

An expression is checked on Python's syntax tree before sympy sees it: only numbers, names, the
arithmetic operators and calls of the whitelisted functions pass, so no code in a config is ever
evaluated; its length, size, nesting and expanded size are bounded (:data:`MAX_LENGTH` and the
others) before anything is built. Every stage differentiates a model in its states up to third order (Jacobian, l1),
so an expression whose derivatives there are not smooth (``Abs``, ``Min``/``Max`` of a state) is
refused with the reason.
"""

from __future__ import annotations

import ast
import math
import re
from typing import Any, Callable

import sympy as sp
from sympy.parsing.sympy_parser import auto_number, parse_expr

from .symbols import symbol as _symbol

__all__ = ["CONSTANTS", "FUNCTIONS", "LawError", "parse_law_expression"]


#: The functions a law may call, by the name it uses.
FUNCTIONS: dict[str, Callable] = {
    "tanh": sp.tanh, "sqrt": sp.sqrt, "exp": sp.exp, "log": sp.log, "sin": sp.sin, "cos": sp.cos,
    "atan": sp.atan, "sinh": sp.sinh, "cosh": sp.cosh, "erf": sp.erf,
    "Min": sp.Min, "Max": sp.Max, "Abs": sp.Abs, "sign": sp.sign,
}


#: The named constants an expression may use (a declared name of the same spelling wins).
CONSTANTS: dict[str, sp.Expr] = {"pi": sp.pi}


_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*")  # used with fullmatch: "$" would pass a final newline


_OPERATORS = (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow, ast.USub, ast.UAdd)


# Atoms whose presence in a derivative means the law is not smooth there.
_NOT_SMOOTH = (sp.Heaviside, sp.DiracDelta, sp.sign, sp.Abs, sp.Min, sp.Max, sp.Piecewise, sp.Derivative, sp.Subs)


_PARSE_GLOBALS = {"__builtins__": {}, "Integer": sp.Integer, "Float": sp.Float, "Rational": sp.Rational, **FUNCTIONS}


class LawError(ValueError):
    """A law in the config is invalid; ``key`` names it, the message says why in one line."""

    def __init__(self, key: str, value: Any, problem: str):
        self.key, self.value, self.problem = key, value, problem
        super().__init__(f"{key} = {value!r}: {problem}")


#: Limits on an expression from a config, checked on its text and syntax tree before sympy sees
#: it: a law is a formula of a few lines, and every stage expands and differentiates it.
MAX_LENGTH = 4000           # characters
MAX_NODES = 2000            # nodes of its syntax tree
MAX_DEPTH = 60              # nesting depth of its syntax tree
MAX_POWER = 12              # |n| of an integer power of an expression holding a state
MAX_TERMS = 20000           # terms of its expanded form, bounded from the tree before expanding


def _check_size(text: str, key: str) -> ast.Expression:
    """The syntax tree of ``text`` within :data:`MAX_LENGTH`, :data:`MAX_NODES` and
    :data:`MAX_DEPTH` (a long sum would otherwise exhaust Python's recursion)."""
    if len(text) > MAX_LENGTH:
        raise LawError(key, _abridged(text), f"is {len(text)} characters long; an expression may have at most "
                                             f"{MAX_LENGTH}")
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as exc:
        if "nested" in str(exc.msg):  # the parser's own limit on parentheses
            raise LawError(key, _abridged(text), f"nests deeper than {MAX_DEPTH} levels") from None
        raise LawError(key, _abridged(text), f"is not an expression (syntax error at column {exc.offset})") from None
    except (RecursionError, MemoryError):
        raise LawError(key, _abridged(text), f"nests deeper than {MAX_DEPTH} levels") from None
    count, depth = 0, 0
    stack = [(tree, 1)]
    while stack:
        node, d = stack.pop()
        count += 1
        depth = max(depth, d)
        if count > MAX_NODES:
            raise LawError(key, _abridged(text), f"has more than {MAX_NODES} terms, numbers and operators")
        if depth > MAX_DEPTH:
            raise LawError(key, _abridged(text), f"nests deeper than {MAX_DEPTH} levels")
        stack.extend((c, d + 1) for c in ast.iter_child_nodes(node))
    return tree


def _abridged(text: str, keep: int = 60) -> str:
    """A long expression as an error shows it: its start, and its length."""
    return text if len(text) <= keep else f"{text[:keep]}... ({len(text)} characters)"


def _expanded_terms(node: ast.AST, states: set[str], key: str, text: str) -> tuple[int, bool]:
    """An upper bound on the number of terms of ``node`` expanded, and whether it holds a state;
    integer powers of an expression holding a state beyond :data:`MAX_POWER` are refused."""
    if isinstance(node, ast.Expression):
        return _expanded_terms(node.body, states, key, text)
    if isinstance(node, ast.Name):
        return 1, node.id in states
    if isinstance(node, ast.Constant):
        return 1, False
    if isinstance(node, ast.UnaryOp):
        return _expanded_terms(node.operand, states, key, text)
    if isinstance(node, ast.Call):
        # A function is not expanded into its argument: one term (its argument's size counts once).
        parts = [_expanded_terms(a, states, key, text) for a in node.args]
        return 1, any(h for _, h in parts)
    if isinstance(node, ast.BinOp):
        a, ha = _expanded_terms(node.left, states, key, text)
        if isinstance(node.op, ast.Pow):
            n = node.right.value if isinstance(node.right, ast.Constant) else None
            if isinstance(n, int) and not isinstance(n, bool):
                if ha and abs(n) > MAX_POWER:
                    raise LawError(key, _abridged(text), f"raises an expression in the states to the power {n}; "
                                                         f"integer powers are limited to |n| <= {MAX_POWER}")
                # The multinomial count of (t_1 + ... + t_a)^n: C(a + n - 1, n).
                return (math.comb(a + abs(n) - 1, abs(n)) if n else 1), ha
            b, hb = _expanded_terms(node.right, states, key, text)
            return 1, ha or hb
        b, hb = _expanded_terms(node.right, states, key, text)
        if isinstance(node.op, (ast.Add, ast.Sub)):
            return a + b, ha or hb
        if isinstance(node.op, ast.Mult):
            return a * b, ha or hb
        return a, ha or hb  # a quotient expands its numerator only
    return 1, False


def _check_syntax(text: str, key: str, names: set[str], states: tuple[str, ...] = ()) -> None:
    """Refuse anything but numbers, known names, arithmetic and whitelisted calls, and an
    expression past the size limits (:data:`MAX_LENGTH` and the others)."""
    tree = _check_size(text, key)
    terms, _ = _expanded_terms(tree, set(states), key, text)
    if terms > MAX_TERMS:
        raise LawError(key, _abridged(text), f"would expand to about {terms:.3g} terms; an expression may expand "
                                             f"to at most {MAX_TERMS}")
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
            if node.id not in names and node.id not in FUNCTIONS and node.id not in CONSTANTS:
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
    _check_syntax(text, key, names, states)
    local = {**CONSTANTS, **{n: _symbol(n) for n in names}}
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
        # Only in the states a derivative still holds (in any other it is 0, which holds nothing):
        # at 18 states, 5832 third derivatives of each law become a few.
        current = [d for e in current for x in xs if x in e.free_symbols for d in (sp.diff(e, x),) if d != 0]
        for d in current:
            # A kink in the parameters alone (Max(Kc, 0)) is no kink in the states.
            bad = next((a for a in sp.preorder_traversal(d)
                        if isinstance(a, _NOT_SMOOTH) and a.free_symbols & states), None)
            if bad is not None:
                raise LawError(key, text, f"is not smooth in the states: its derivative of order {order} "
                                          f"holds {bad}, and the Jacobian and l1 need three derivatives "
                                          "(write a smooth saturation such as U*tanh(x/U))")
