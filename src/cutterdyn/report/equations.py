"""LaTeX to SVG for the report: the same SVG goes into the HTML and the PDF.

WeasyPrint runs no JavaScript, so MathJax or KaTeX would never reach the PDF; ziamath
typesets LaTeX to SVG in pure Python (STIX Two Math), with no TeX installation.
"""

from __future__ import annotations

from functools import lru_cache

import ziamath

__all__ = ["render_equation", "state_equation", "EquationError"]

# Plain SVG 1.1 paths (no <symbol>/<use>): many equations inline in one page must not
# share glyph ids, and WeasyPrint renders plain paths most faithfully.
ziamath.config.svg2 = False


def state_equation(state: str, rhs_latex: str) -> str:
    """LaTeX of a state equation, ``\\dot{x} = rhs``, with the state named as sympy prints it."""
    import sympy as sp  # only for the state's LaTeX name

    return r"\dot{%s} = %s" % (sp.latex(sp.Symbol(state)), rhs_latex)


class EquationError(ValueError):
    """A LaTeX string ziamath cannot typeset."""


@lru_cache(maxsize=None)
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
    try:
        svg = ziamath.Latex(latex, size=size).svg()
    except Exception as err:  # ziamath raises bare exceptions from its parser
        raise EquationError(f"cannot typeset {latex[:80]!r}: {err}") from err
    title = latex.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    head, rest = svg.split(">", 1)
    return f'{head} role="img" class="eq"><title>{title}</title>{rest}'
