"""The audit of the printed equations."""

import numpy as np
import pytest
import sympy as sp

from cutterdyn.model import paper
from cutterdyn.model.audit import (
    audit_printed_equations, compare, compare_variants, describe_difference, read_audit_csv, write_audit_csv
)
from cutterdyn.model.state_model import StateModel, characteristic_coefficients
from cutterdyn.model.symbols import param, state


@pytest.fixture(scope="module")
def rows(derivation):
    return {r.equation: r for r in audit_printed_equations(derivation.abc, derivation.models)}


@pytest.mark.parametrize("system", ["original", "controlled"])
@pytest.mark.slow
def test_printed_charpoly_matches_sympy_charpoly_of_printed_jacobian(system):
    """Eqs (20) and (30) against sympy's charpoly of the printed (18) and (28)."""
    printed = paper.printed_charpoly_coefficients(system)
    computed = characteristic_coefficients(paper.printed_jacobian(system))
    assert len(printed) == len(computed) == (5 if system == "original" else 4)
    for p, c in zip(printed, computed):
        assert sp.simplify(p - c) == 0


@pytest.mark.slow
def test_audit_covers_every_printed_equation(rows):
    for label in ("(9)", "(10)", "(11)", "(12)", "(13)", "(18)", "(28)"):
        assert label in rows
    assert sum(k.startswith("(15) row") for k in rows) == 5
    assert sum(k.startswith("(17) d") for k in rows) == 5
    assert sum(k.startswith("(27) d") for k in rows) == 4
    assert sum(k.startswith("(20) p") for k in rows) == 5
    assert sum(k.startswith("(30) p") for k in rows) == 4
    assert {r.status for r in rows.values()} <= {"agrees", "differs"}


def test_audit_finds_the_torque_sign(rows):
    for label in ("(17) domega1/dt", "(27) domega1/dt"):
        r = rows[label]
        assert r.status == "differs"
        assert sp.simplify(sp.sympify(r.difference, locals={"I_q": state("I_q"), "psi_f": param("psi_f"),
                                                            "J1": param("J1")})
                           + sp.sqrt(6) * state("I_q") * param("psi_f") / param("J1")) == 0
        assert "sign of term" in r.note and "flipped" in r.note


def test_audit_finds_the_typo_and_the_stiffness_sign(rows):
    assert rows["(10)"].status == "differs" and "M in place of H" in rows["(10)"].note
    assert rows["(13)"].status == "differs" and "flipped" in rows["(13)"].note
    assert rows["(12)"].status == "agrees" and rows["(9)"].status == "agrees"


def test_audit_follows_the_derivation(derivation):
    """Change the derived model and the audit must change: nothing is typed in."""
    models = dict(derivation.models)
    d = models[("derived", "original")]
    flipped = d.rhs.copy()
    flipped[3] = flipped[3].subs(param("psi_f"), -param("psi_f"))  # now equal to the printed row
    models[("derived", "original")] = StateModel("derived", "original", flipped)
    rows = {r.equation: r for r in audit_printed_equations(derivation.abc, models)}
    assert all(r.status == "agrees" for k, r in rows.items() if k.startswith("(17)"))
    assert rows["(27) domega1/dt"].status == "differs"  # the controlled model was not changed


def test_describe_difference_readings():
    x, y, H, M = sp.symbols("x y H M")
    assert describe_difference(-x + y, x + y) == "sign of term x flipped"
    assert describe_difference(2 * x + y, x + y) == "term x has factor 2"
    assert describe_difference(x, x + y) == "missing term y"
    assert describe_difference(x + y, x) == "symbol(s) y not in the derived model; extra term y"
    assert "M in place of H" in describe_difference(M * x + y, H * x + y)


def test_compare_matrices_reports_entries():
    rng = np.random.default_rng(0)
    a, b = sp.symbols("a b")
    row = compare("(X)", sp.Matrix([[a, b], [0, 1]]), sp.Matrix([[a, -b], [0, 1]]), "ref", rng)
    assert row.status == "differs" and row.difference == "[1,2]: 2*b" and "entry [1,2]" in row.note
    assert compare("(Y)", sp.Matrix([[a]]), sp.Matrix([[a]]), "ref", rng).status == "agrees"


def test_zero_test_sees_through_unsimplified_identities():
    rng = np.random.default_rng(0)
    th = sp.Symbol("th")
    row = compare("(Z)", sp.sin(th) ** 2 + sp.cos(th) ** 2, sp.Integer(1), "ref", rng)
    assert row.status == "agrees"


def test_audit_csv_roundtrip(rows, tmp_path):
    write_audit_csv(list(rows.values()), tmp_path / "a.csv")
    back = read_audit_csv(tmp_path / "a.csv")
    assert back == list(rows.values())
    assert (tmp_path / "a.csv").read_text().splitlines()[0] == "equation,status,difference,note"


@pytest.mark.parametrize("system, label", [("original", "(17)"), ("controlled", "(27)")])
def test_variants_differ_exactly_where_the_audit_says(derivation, rows, system, label):
    # The two variants' right-hand sides, compared symbolically, differ in exactly the
    # rows the audit of the printed state equations marks, by exactly its difference.
    derived, printed = derivation.models[("derived", system)], derivation.models[("printed", system)]
    diffs = {d["state"]: d["difference"] for d in compare_variants(derived, printed)}
    audited = {r.equation.split(" d")[1].split("/dt")[0]: r for r in rows.values() if r.equation.startswith(label + " d")}
    assert set(audited) == set(derived.state_names)
    assert set(diffs) == {s for s, r in audited.items() if r.status == "differs"}
    names = {str(s): s for s in (*derived.states, *derived.parameters)}
    for s, d in diffs.items():
        assert sp.simplify(d - sp.sympify(audited[s].difference, locals=names)) == 0
    # Here: the torque term of the rotor equation, sign flipped, and nothing else.
    assert set(diffs) == {"omega1"}
    assert sp.simplify(diffs["omega1"] + sp.sqrt(6) * state("I_q") * param("psi_f") / param("J1")) == 0


def test_solving_for_a_target_agrees_with_sympys_solve():
    """The affine shortcut of the audit's solve against sp.solve, and the fallback for the rest."""
    from cutterdyn.model.audit import _solve_for

    t_, J, b, c = sp.symbols("t J b c", positive=True)
    th = sp.Function("theta")(t_)
    acc = th.diff(t_, 2)
    eq = sp.Eq(J * acc + b * th.diff(t_) * sp.cos(th), c * sp.sin(th) - 3)
    assert sp.simplify(_solve_for(eq, acc) - sp.solve(eq, acc)[0]) == 0
    assert _solve_for(eq, acc) == sp.expand(sp.solve(eq, acc)[0])
    u = sp.Symbol("u")
    assert _solve_for(sp.Eq(sp.exp(u), J), u) == sp.log(J)  # not affine: sympy's solve
    with pytest.raises(RuntimeError, match="cannot solve"):
        _solve_for(sp.Eq(u**2, 4), u)
