"""Audit of the paper's printed equations against the derivation.

Each printed equation is compared with its reference: the Lagrange–Maxwell result for
eqs (9)–(13), (15), (17), (27), and sympy's own linearization and charpoly of the
*printed* preceding equation for (18), (20), (28), (30), so that each error is
attributed to the step where it is made. The difference (printed minus reference) and
the one-line note are both computed; nothing in the audit is typed in.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np
import sympy as sp

from ..files import write_csv
from . import paper
from .derivation.pmsm import AbcModel
from .state_model import StateModel, characteristic_coefficients
from .symbols import abc_functions, t

__all__ = [
    "AuditRow",
    "difference",
    "describe_difference",
    "compare",
    "audit_printed_equations",
    "compare_variants",
    "audit_models",
    "write_audit_csv",
    "read_audit_csv",
]


@dataclass(frozen=True)
class AuditRow:
    """One row of ``audit.csv``."""

    equation: str
    status: str       # "agrees" | "differs"
    difference: str   # printed minus reference, simplified, as text
    note: str


def _is_zero(expr: sp.Expr, rng: np.random.Generator) -> bool:
    """Decide whether an expression is identically zero.

    ``simplify`` is tried first; a numeric check at random points guards against
    ``simplify`` failing to reduce an identity to 0 (it is not a decision procedure).
    """
    if expr == 0:
        return True
    atoms = sorted(expr.free_symbols | expr.atoms(sp.core.function.AppliedUndef)
                   | expr.atoms(sp.Derivative), key=sp.default_sort_key)
    for _ in range(3):
        vals = {a: sp.Float(rng.uniform(0.5, 2.0)) for a in atoms}
        if abs(complex(expr.xreplace(vals).evalf())) > 1e-9:
            return False
    return True


def difference(printed: sp.Expr, reference: sp.Expr) -> sp.Expr:
    """Return ``printed - reference``, simplified (trig identities expanded)."""
    d = sp.expand(sp.expand_trig(sp.expand((printed - reference).doit())))
    return sp.simplify(d) if d != 0 else d


def _terms(expr: sp.Expr) -> list[sp.Expr]:
    return list(sp.Add.make_args(sp.expand(sp.expand_trig(sp.expand(expr.doit())))))


def describe_difference(printed: sp.Expr, reference: sp.Expr, max_items: int = 3) -> str:
    """Read a difference in plain words: flipped signs, factors, missing or extra terms.

    Terms are matched when their ratio is a number; a ratio of -1 is a sign error,
    any other number a wrong factor. Symbols that occur only in the printed form are
    named (an undefined symbol is usually a typo).
    """
    p_terms, r_terms = _terms(printed), _terms(reference)
    findings: list[str] = []
    unknown = printed.free_symbols - reference.free_symbols
    if unknown:
        findings.append("symbol(s) " + ", ".join(sorted(map(str, unknown))) + " not in the derived model")
    unmatched_r = list(r_terms)
    extra = []
    for p in p_terms:
        for r in unmatched_r:
            ratio = sp.simplify(p / r)
            if ratio.is_number:
                unmatched_r.remove(r)
                if ratio == -1:
                    findings.append(f"sign of term {sp.sstr(r)} flipped")
                elif ratio != 1:
                    findings.append(f"term {sp.sstr(r)} has factor {sp.sstr(ratio)}")
                break
        else:
            extra.append(p)
    for p in list(extra):
        # A printed term with an undefined symbol that matches a missing term once that
        # symbol is replaced by a model symbol is a misprint of that symbol.
        for u in sorted(p.free_symbols & unknown, key=str):
            swap = next(((r, s) for r in unmatched_r for s in sorted(reference.free_symbols, key=str)
                         if sp.simplify(p.subs(u, s) - r) == 0), None)
            if swap:
                r, s = swap
                findings.append(f"term {sp.sstr(r)} printed with {u} in place of {s}")
                extra.remove(p)
                unmatched_r.remove(r)
                break
    findings += [f"extra term {sp.sstr(p)}" for p in extra]
    findings += [f"missing term {sp.sstr(r)}" for r in unmatched_r]
    if not findings:
        return "terms regroup to a nonzero difference"
    more = len(findings) - max_items
    text = "; ".join(findings[:max_items])
    return text + (f"; and {more} more" if more > 0 else "")


def compare(equation: str, printed: sp.Expr, reference: sp.Expr, against: str,
            rng: np.random.Generator) -> AuditRow:
    """Compare one printed expression (or matrix) with its reference.

    Parameters
    ----------
    equation : str
        Label, e.g. ``"(17) omega1"``.
    printed, reference : sympy.Expr or sympy.Matrix
    against : str
        What the reference is, for the note.
    rng : numpy.random.Generator
        For the numeric zero test.
    """
    if isinstance(printed, sp.MatrixBase):
        if printed.shape != reference.shape:
            return AuditRow(equation, "differs", f"shape {printed.shape} vs {reference.shape}",
                            f"vs {against}: different shape")
        diffs, notes = [], []
        for (i, j), _ in np.ndenumerate(np.empty(printed.shape)):
            d = difference(printed[i, j], reference[i, j])
            if not _is_zero(d, rng):
                diffs.append(f"[{i + 1},{j + 1}]: {sp.sstr(d)}")
                notes.append(f"entry [{i + 1},{j + 1}]: "
                             + describe_difference(printed[i, j], reference[i, j], max_items=1))
        if not diffs:
            return AuditRow(equation, "agrees", "0", f"vs {against}: agrees")
        return AuditRow(equation, "differs", "; ".join(diffs), f"vs {against}: " + "; ".join(notes))
    d = difference(printed, reference)
    if _is_zero(d, rng):
        return AuditRow(equation, "agrees", "0", f"vs {against}: agrees")
    return AuditRow(equation, "differs", sp.sstr(d),
                    f"vs {against}: " + describe_difference(printed, reference))


def _solve_for(eq: sp.Eq, target: sp.Expr) -> sp.Expr:
    """``eq`` solved for ``target``, expanded.

    Each audited equation is affine in its target (a voltage or an acceleration), a t + b = 0:
    t = -b/a directly, a quarter of the time of ``sp.solve``, whose simplification ``expand``
    undoes. Anything else goes to ``sp.solve``."""
    e = (eq.lhs - eq.rhs).doit()
    a = e.diff(target)
    if a != 0 and not a.has(target):
        return sp.expand(-e.subs(target, 0) / a)
    sol = sp.solve(eq.doit(), target)
    if len(sol) != 1:
        raise RuntimeError(f"cannot solve {eq} for {target}")
    return sp.expand(sol[0])


def audit_printed_equations(abc: AbcModel, models: dict[tuple[str, str], StateModel],
                            seed: int = 0) -> list[AuditRow]:
    """Audit eqs (9)–(13), (15), (17), (18), (20), (27), (28), (30).

    Parameters
    ----------
    abc : AbcModel
        The derived three-phase model.
    models : dict
        ``{(variant, system): StateModel}`` for both variants and both systems.
    seed : int
        Seed of the numeric zero test (deterministic output).

    Returns
    -------
    list of AuditRow
    """
    rng = np.random.default_rng(seed)
    f = abc_functions()
    th1, th2 = f["theta1"], f["theta2"]
    derived_eqs = abc.equations  # Lagrange–Maxwell, in order e_a, e_b, e_c, theta1, theta2
    voltage_targets = (f["u_a"], f["u_b"], f["u_c"])
    mech_targets = (th1.diff(t, 2), th2.diff(t, 2))
    targets = (*voltage_targets, *mech_targets)
    coords = ("e_a", "e_b", "e_c", "theta1", "theta2")
    rows: list[AuditRow] = []

    printed_abc = paper.printed_abc_equations()
    for k, (label, target) in enumerate(zip(("9", "10", "11", "12", "13"), targets)):
        rows.append(compare(f"({label})", _solve_for(printed_abc[label], target),
                            _solve_for(derived_eqs[k], target),
                            f"Lagrange–Maxwell equation for {coords[k]}", rng))
    for k, eq in enumerate(paper.printed_eq15()):
        rows.append(compare(f"(15) row {k + 1}", _solve_for(eq, targets[k]),
                            _solve_for(derived_eqs[k], targets[k]),
                            f"Lagrange–Maxwell equation for {coords[k]}", rng))

    for system, (eq_model, eq_jac, eq_poly) in {"original": ("17", "18", "20"),
                                                "controlled": ("27", "28", "30")}.items():
        printed, derived = models[("printed", system)], models[("derived", system)]
        for name, p_row, d_row in zip(printed.state_names, printed.rhs, derived.rhs):
            rows.append(compare(f"({eq_model}) d{name}/dt", p_row, d_row,
                                "the derived dq model" + (" with I_d = 0 and u_q of eq (26)"
                                                          if system == "controlled" else ""), rng))
        origin = {s: 0 for s in printed.states}
        jac_ref = printed.jacobian().subs(origin)
        rows.append(compare(f"({eq_jac})", paper.printed_jacobian(system), jac_ref,
                            f"sympy's Jacobian of the printed ({eq_model}) at x = 0", rng))
        p_printed = paper.printed_charpoly_coefficients(system)
        p_ref = characteristic_coefficients(paper.printed_jacobian(system))
        for n, (pp, pr) in enumerate(zip(p_printed, p_ref), start=1):
            rows.append(compare(f"({eq_poly}) p{n}", pp, pr,
                                f"sympy's charpoly of the printed ({eq_jac})", rng))
    return rows


def write_audit_csv(rows: Sequence[AuditRow], path: str | Path) -> None:
    """Write audit rows with columns ``equation,status,difference,note``."""
    write_csv([vars(r) for r in rows], ["equation", "status", "difference", "note"], path)


def read_audit_csv(path: str | Path) -> list[AuditRow]:
    """Read rows written by :func:`write_audit_csv`."""
    with open(path, newline="") as fh:
        return [AuditRow(r["equation"], r["status"], r["difference"], r["note"]) for r in csv.DictReader(fh)]


def compare_variants(derived: StateModel, printed: StateModel) -> list[dict]:
    """Where two model variants of one system differ, row by row of the state equations.

    Returns
    -------
    list of dict
        For each state whose right-hand side differs: ``state``, the two right-hand
        sides and ``difference`` (printed minus derived, simplified), as sympy expressions.
    """
    if derived.system != printed.system:
        raise ValueError(f"cannot compare a {derived.system} model with a {printed.system} model")
    out = []
    for name, a, b in zip(derived.state_names, derived.rhs, printed.rhs):
        # simplify, not expand: the printed rows put 1/(L - H) where derived has -1/(H - L).
        d = sp.simplify(b - a)
        if d != 0:
            out.append({"state": name, "derived": a, "printed": b, "difference": d})
    return out


def _plain(expr: sp.Expr) -> sp.Expr:
    """``expr`` with every symbol replaced by a plain one of its name: two models' symbols of one
    name are one quantity whatever assumptions each model's parser gave them."""
    return expr.xreplace({s: sp.Symbol(s.name) for s in expr.free_symbols})


def audit_models(reference: StateModel, other: StateModel, reference_label: str,
                 rng: np.random.Generator) -> list[AuditRow]:
    """Each state equation of ``other`` against ``reference``'s of the same state (two models of
    one system, e.g. one as a paper prints it and one derived from its energies), as
    :func:`compare` judges them: the difference (other minus reference) and what it is in words. A
    state only one of them has is a row that says so."""
    ref = dict(zip(reference.state_names, reference.rhs))
    mine = dict(zip(other.state_names, other.rhs))
    rows = []
    for name in [*reference.state_names, *[n for n in other.state_names if n not in ref]]:
        if name not in mine or name not in ref:
            rows.append(AuditRow(name, "differs", "", f"a state of {'the reference' if name in ref else 'this model'}"
                                                      " only"))
            continue
        rows.append(compare(name, _plain(mine[name]), _plain(ref[name]), reference_label, rng))
    return rows
