"""The nonlinear stage's presentation of the multiple-scales steps."""

import sympy as sp

from cutterdyn.nonlinear.steps import _LONG_ENTRY, _SHOWN_LINES, _TERMS_PER_LINE, step_entry


def test_a_column_of_long_entries_is_set_a_few_terms_to_a_line():
    x, y = sp.symbols("x y")
    long_entry = sum(sp.Float(1.25 + k) * x**k * y for k in range(40)) - 7 * x
    assert len(sp.latex(long_entry)) > _LONG_ENTRY
    lhs = (sp.MatrixSymbol("D_0", 2, 2) - sp.MatrixSymbol("J", 2, 2)) * sp.MatrixSymbol("Y_3", 2, 1)
    text = step_entry("order3.rhs", sp.Eq(lhs, sp.Matrix([long_entry, x])))["latex"]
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
    assert step_entry("order1", step) == {"key": "order1", "latex": sp.latex(step)}
    assert step_entry("T", sp.Matrix([[1.5, 0], [0, 2]]))["latex"] == sp.latex(sp.Matrix([[1.5, 0], [0, 2]]))


def _lines(aligned: str) -> list[str]:
    return aligned[len(r"\begin{aligned}"):-len(r"\end{aligned}")].split(r" \\ ")


def test_the_abridged_step_is_each_components_first_line_and_counts_its_terms():
    x, y = sp.symbols("x y")
    long_entry = sum(sp.Float(1.25 + k) * x**k * y for k in range(40))
    second = sum(sp.Float(2.5 + k) * y**k for k in range(5))  # two lines: also cut
    step = step_entry("h", sp.Matrix([long_entry, second, x]))
    full, short = _lines(step["latex"]), _lines(step["abridged"]["latex"])
    starts = [i for i, ln in enumerate(full) if ln.startswith(r"\left[")]
    # Each component keeps its first _SHOWN_LINES lines unchanged; a cut one ends in "+ \ldots".
    assert _SHOWN_LINES == 1 and len(short) == len(starts) == 3
    for ln, i, cut in zip(short, starts, (True, True, False)):
        assert ln == (full[i] + r" + \ldots" if cut else full[i])
    n_terms = [len(e.as_ordered_terms()) for e in (long_entry, second)] + [1]
    assert step["abridged"]["terms"] == sum(n_terms) == 46
    assert step["abridged"]["shown"] == 2 * _TERMS_PER_LINE + 1


def test_a_column_whose_components_fit_one_line_is_not_abridged():
    ys = sp.symbols("y_1:9")
    # three terms, so one line, but long enough to be set in lines
    entry = sum(sp.Float(1.123456 + k) * sp.Mul(*[y**(k + 2) for y in ys]) for k in range(_TERMS_PER_LINE))
    assert len(sp.latex(entry)) > _LONG_ENTRY
    step = step_entry("Y", sp.Matrix([entry, ys[0]]))
    assert step["latex"].startswith(r"\begin{aligned}") and "abridged" not in step
