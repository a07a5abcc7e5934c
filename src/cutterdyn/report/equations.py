"""LaTeX to SVG for the report: the same SVG goes into the HTML and the PDF.

WeasyPrint runs no JavaScript, so MathJax or KaTeX would never reach the PDF; ziamath
typesets LaTeX to SVG in pure Python (STIX Two Math), with no TeX installation.
"""

from __future__ import annotations

from typing import Mapping

__all__ = ["render_equation", "state_equation", "EquationError", "typeset_equations", "preload_equations"]

# Every equation typeset in this process, by size and LaTeX: the report's typeset stage
# writes them out, and the report job preloads them instead of typesetting anew.
_TYPESET: dict[str, str] = {}



def state_equation(state: str, rhs_latex: str) -> str:
    """LaTeX of a state equation, ``\\dot{x} = rhs``, with the state named as sympy prints it."""
    from ..model.symbols import latex_name  # sympy, only for the state's LaTeX name

    return r"\dot{%s} = %s" % (latex_name(state), rhs_latex)


class EquationError(ValueError):
    """A LaTeX string ziamath cannot typeset."""


def render_equation(latex: str, size: float = 13.0) -> str:
    """Typeset one LaTeX equation as an inline SVG element.

    Parameters
    ----------
    latex : str
        LaTeX math (no surrounding dollars), e.g. sympy's ``latex()`` output.
    size : float
        Base font size in points.

    Returns
    -------
    str
        An ``<svg>`` element with ``role="img"`` and the LaTeX source as its title, so
        the source stays readable (and searchable) beside the typeset form.
    """
    key = f"{size!r}|{latex}"
    if key in _TYPESET:
        return _TYPESET[key]
    import ziamath  # slow to typeset, slow to import: only where an equation is new

    # Plain SVG 1.1 paths (no <symbol>/<use>): many equations inline in one page must not
    # share glyph ids, and WeasyPrint renders plain paths most faithfully.
    ziamath.config.svg2 = False
    try:
        svg = ziamath.Latex(latex, size=size).svg()
    except Exception as err:  # ziamath raises bare exceptions from its parser
        raise EquationError(f"cannot typeset {latex[:80]!r}: {err}") from err
    title = latex.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    head, rest = svg.split(">", 1)
    _TYPESET[key] = f'{head} role="img" class="eq"><title>{title}</title>{rest}'
    return _TYPESET[key]


def typeset_equations() -> dict[str, str]:
    """Every equation typeset so far in this process (key: size and LaTeX)."""
    return dict(_TYPESET)


def preload_equations(typeset: Mapping[str, str]) -> None:
    """Take equations typeset elsewhere (:func:`typeset_equations` of another process)."""
    _TYPESET.update(typeset)
