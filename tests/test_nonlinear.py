"""The nonlinear stage's presentation of the multiple-scales steps."""

import sympy as sp

from cutterdyn.nonlinear import _LONG_ENTRY, _TERMS_PER_LINE, _step_latex


def test_a_column_of_long_entries_is_set_a_few_terms_to_a_line():
    x, y = sp.symbols("x y")
    long_entry = sum(sp.Float(1.25 + k) * x**k * y for k in range(40)) - 7 * x
    assert len(sp.latex(long_entry)) > _LONG_ENTRY
    lhs = (sp.MatrixSymbol("D_0", 2, 2) - sp.MatrixSymbol("J", 2, 2)) * sp.MatrixSymbol("Y_3", 2, 1)
    text = _step_latex("order3.rhs", sp.Eq(lhs, sp.Matrix([long_entry, x])))
    assert text.startswith(r"\begin{aligned}") and text.endswith(r"\end{aligned}")
    lines = text[len(r"\begin{aligned}"):-len(r"\end{aligned}")].split(r" \\ ")
    first = r"\left[\left(D_{0} - J\right) Y_{3}\right]_{1} &= "
    assert lines[0].startswith(first)
    assert lines[-1] == r"\left[\left(D_{0} - J\right) Y_{3}\right]_{2} &= x"
    body = [lines[0][len(first):]] + [ln.removeprefix(r"&\quad ") for ln in lines[1:-1]]
    # Every term once, in the printer's order, at most _TERMS_PER_LINE to a line: the lines
    # joined are the printer's LaTeX of the whole entry.
    assert len(body) == -(-len(long_entry.as_ordered_terms()) // _TERMS_PER_LINE)
    assert "".join(body).replace(" ", "") == sp.latex(long_entry).replace(" ", "")


def test_a_short_step_is_sympys_own_latex():
    r = sp.Symbol("r")
    step = sp.Eq(sp.MatrixSymbol("Y_1", 2, 1), sp.Matrix([r, 0]))
    assert _step_latex("order1", step) == sp.latex(step)
    assert _step_latex("T", sp.Matrix([[1.5, 0], [0, 2]])) == sp.latex(sp.Matrix([[1.5, 0], [0, 2]]))
