"""The multiple-scales steps of eqs (40)–(59) as LaTeX, for the steps file and the report.

A step whose components are long polynomials is set one component per line group, and also
carries ``abridged``: the same step with each component cut after its first line, and how many
of its terms that shows. The report sets the abridged form (a page of 6-digit cubic
coefficients cannot be audited by eye, and costs the PDF seconds); ``latex`` keeps every term.
"""

from __future__ import annotations

import sympy as sp

from ..model.symbols import latex

__all__ = ["step_entry", "rounded"]

#: A column entry longer than this (LaTeX characters) is set on lines of ``_TERMS_PER_LINE``
#: terms each: a vector of long polynomials in one line cannot be read at print size.
_LONG_ENTRY = 200
_TERMS_PER_LINE = 3
#: Lines of each component the abridged form of a step shows.
_SHOWN_LINES = 1


def _component_lines(expr: sp.Basic) -> list[list[list[str]]] | None:
    """Per component of a step's column, the LaTeX of its terms in lines of
    ``_TERMS_PER_LINE``; None unless the step is a column with an entry longer than
    ``_LONG_ENTRY``."""
    rhs = expr.rhs if isinstance(expr, sp.Eq) else expr
    if not (isinstance(rhs, sp.MatrixBase) and rhs.shape[1] == 1
            and max(len(latex(e)) for e in rhs) > _LONG_ENTRY):
        return None
    components = []
    for entry in rhs:
        # the printer's own order of the terms
        terms = [latex(t) for t in entry.as_ordered_terms()] if isinstance(entry, sp.Add) else [latex(entry)]
        components.append([terms[j:j + _TERMS_PER_LINE] for j in range(0, len(terms), _TERMS_PER_LINE)])
    return components


def _aligned_latex(name: str, components: list[list[list[str]]], max_lines: int | None = None) -> str:
    """``[name]_i = t1 + t2 + t3`` then continuation lines, for each component ``i``, at most
    ``max_lines`` lines of each (a cut component ends in ``+ \\ldots``)."""
    lines = []
    for i, groups in enumerate(components, start=1):
        for g, group in enumerate(groups[:max_lines]):
            text = "".join((t if k == 0 and g == 0 else (" " + t if t.startswith("-") else " + " + t))
                           for k, t in enumerate(group))
            if max_lines is not None and g == max_lines - 1 and len(groups) > max_lines:
                text += r" + \ldots"
            lines.append((r"\left[%s\right]_{%d} &= " % (name, i) if g == 0 else r"&\quad ") + text)
    return r"\begin{aligned}" + r" \\ ".join(lines) + r"\end{aligned}"


def step_entry(key: str, expr: sp.Basic) -> dict:
    """One multiple-scales step for the steps file: its key and LaTeX, a column of long
    entries set one component per line group; and, where a component runs to more than
    ``_SHOWN_LINES`` lines, ``abridged``: the LaTeX with each component cut there, and how many
    of the step's terms it shows."""
    components = _component_lines(expr)
    if components is None:
        return {"key": key, "latex": latex(expr)}
    name = latex(expr.lhs) if isinstance(expr, sp.Eq) else latex(sp.Symbol(key))
    step = {"key": key, "latex": _aligned_latex(name, components)}
    if any(len(groups) > _SHOWN_LINES for groups in components):
        step["abridged"] = {"latex": _aligned_latex(name, components, _SHOWN_LINES),
                            "terms": sum(len(g) for groups in components for g in groups),
                            "shown": sum(len(g) for groups in components for g in groups[:_SHOWN_LINES])}
    return step


def rounded(expr: sp.Basic, digits: int) -> sp.Basic:
    """The expression with its floats shown to ``digits`` significant digits."""
    return expr.xreplace({f: sp.Float(f, digits) for f in expr.atoms(sp.Float)})
