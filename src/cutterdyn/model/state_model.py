"""State models of the drive: the derived and the printed variant of each system.

A :class:`StateModel` is the symbolic right-hand side ``x' = f(x; p)`` with its state
and parameter names. Models travel between pipeline stages as JSON (sympy ``srepr``),
so a later stage uses exactly the model the derivation stage wrote.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Callable

import numpy as np
import sympy as sp

from ..files import write_text
from ..names import STATE_UNITS, SYSTEMS, VARIANTS
from .symbols import PARAMETER_NAMES, STATE_NAMES, latex, symbol

__all__ = [
    "VARIANTS",
    "SYSTEMS",
    "CONFIGURED",
    "StateModel",
    "characteristic_coefficients",
    "save_model",
    "load_model",
    "load_model_record",
    "load_singular_factors",
    "per_model",
]


#: The system of a model the config gives by its own equations (its variant is its name).
CONFIGURED = "configured"


@dataclass(frozen=True)
class StateModel:
    """A symbolic state model ``x' = f(x; p)``.

    Attributes
    ----------
    variant : {"derived", "printed"}, or a configured model's name
    system : {"original", "controlled", "configured"}
    rhs : sympy.Matrix
        Column of right-hand sides, one per state.
    charpoly : tuple of sympy.Expr, optional
        p_1..p_n of det(λI - ∂f/∂x), in the states and parameters; computed once by
        :meth:`with_charpoly` (the 5x5 one takes seconds) and carried in the JSON.
    extra_states : tuple of str
        A controller law's own states (a PI integrator), after the system's states.
    extra_parameters : tuple of str
        A scenario's laws' own parameters, sorted, after the paper's parameters.
    own_states, own_parameters : tuple of str
        A model of the config's own (system :data:`CONFIGURED`, variant its name): its states
        and parameters, in place of the paper's; its continuation parameter comes first.
    own_measured : str
        Its measured state (default: its first).
    own_units : tuple of (str, str)
        Its states' units, where its config gives them (see :attr:`state_units`).
    """

    variant: str
    system: str
    rhs: sp.Matrix
    charpoly: tuple | None = field(default=None, compare=False)
    extra_states: tuple[str, ...] = ()
    extra_parameters: tuple[str, ...] = ()
    own_states: tuple[str, ...] = ()
    own_parameters: tuple[str, ...] = ()
    own_measured: str = ""
    own_units: tuple[tuple[str, str], ...] = ()

    @property
    def state_units(self) -> dict[str, str]:
        """Each state's unit, where it has one: the paper's SI units, or those its config gives."""
        if self.system == CONFIGURED:
            return dict(self.own_units)
        return {n: STATE_UNITS[n] for n in self.state_names if n in STATE_UNITS}

    @property
    def state_names(self) -> tuple[str, ...]:
        """Names of the states, in order."""
        if self.system == CONFIGURED:
            return tuple(self.own_states)
        return STATE_NAMES[self.system] + tuple(self.extra_states)

    @property
    def measured_state(self) -> str:
        """The state whose amplitude a cycle's size is told by, and whose range bounds the
        equilibrium search: the drive's speed ω1 for the paper's model."""
        if self.system == CONFIGURED:
            return self.own_measured or self.own_states[0]
        return "omega1"

    @property
    def measured_index(self) -> int:
        """The index of :attr:`measured_state` among the states."""
        return self.state_names.index(self.measured_state)

    @property
    def search_axes(self) -> tuple[tuple[int, ...], bool]:
        """The states a multistart equilibrium search sets to each start value w (the others
        0), and whether a solution's first such state must lie in the searched range: the
        paper's drive's two speeds, equal at every equilibrium of eq (17); every state of a
        configured model, unbounded (its equilibria may lie anywhere on the diagonal's way)."""
        if self.system == CONFIGURED:
            return tuple(range(len(self.own_states))), False
        names = self.state_names
        return (names.index("omega1"), names.index("omega2")), True

    @property
    def states(self) -> list[sp.Symbol]:
        """State symbols, in order."""
        return [symbol(n) for n in self.state_names]

    @property
    def parameter_names(self) -> tuple[str, ...]:
        """Names of the parameters: :data:`cutterdyn.names.PARAMETER_NAMES`, then the laws' own
        (a configured model's own, its continuation parameter first). The first is the one
        every analysis continues in."""
        if self.system == CONFIGURED:
            return tuple(self.own_parameters)
        return PARAMETER_NAMES + tuple(self.extra_parameters)

    @property
    def parameters(self) -> list[sp.Symbol]:
        """All parameter symbols, in :attr:`parameter_names` order."""
        return [symbol(n) for n in self.parameter_names]

    def jacobian(self) -> sp.Matrix:
        """Exact Jacobian ∂f/∂x."""
        return self.rhs.jacobian(self.states)

    def characteristic_coefficients(self) -> tuple:
        """p_1..p_n of ``det(λI - J) = λ^n + p_1 λ^(n-1) + ... + p_n``, J = ∂f/∂x."""
        if self.charpoly is not None:
            return self.charpoly
        return characteristic_coefficients(self.jacobian())

    def with_charpoly(self) -> "StateModel":
        """A copy carrying its characteristic coefficients."""
        return replace(self, charpoly=self.characteristic_coefficients())

    def lambdify(self) -> Callable[[np.ndarray, np.ndarray], np.ndarray]:
        """Return ``f(x, p)`` as a numpy function (p in PARAMETER_NAMES order)."""
        fn = sp.lambdify([self.states, self.parameters], list(self.rhs), modules="numpy", cse=True)

        def f(x: np.ndarray, p: np.ndarray) -> np.ndarray:
            return np.array(fn(x, p), dtype=float)

        return f

    def to_dict(self) -> dict:
        """Return a JSON-ready description (exact srepr plus LaTeX)."""
        return {
            "variant": self.variant,
            "system": self.system,
            "states": list(self.state_names),
            "parameters": list(self.parameter_names),
            "rhs": [sp.srepr(e) for e in self.rhs],
            "latex": [latex(e) for e in self.rhs],
            **({"charpoly": [sp.srepr(c) for c in self.charpoly]} if self.charpoly is not None else {}),
            **({"measured_state": self.own_measured} if self.own_measured else {}),
            **({"units": dict(self.own_units)} if self.own_units else {}),
        }

    @classmethod
    def from_dict(cls, data: dict) -> "StateModel":
        """Rebuild a model written by :meth:`to_dict`."""
        if data["system"] == CONFIGURED:
            rhs = sp.Matrix([_from_srepr(s) for s in data["rhs"]])
            if rhs.shape[0] != len(data["states"]):
                raise ValueError(f"{rhs.shape[0]} right-hand sides for {len(data['states'])} states")
            cp = tuple(_from_srepr(s) for s in data["charpoly"]) if "charpoly" in data else None
            return cls(variant=data["variant"], system=CONFIGURED, rhs=rhs, charpoly=cp,
                       own_states=tuple(data["states"]), own_parameters=tuple(data["parameters"]),
                       own_measured=data.get("measured_state", ""),
                       own_units=tuple((n, data["units"][n]) for n in data["states"] if n in data.get("units", {})))
        base = STATE_NAMES[data["system"]]
        if tuple(data["states"][:len(base)]) != base:
            raise ValueError(f"model file states {data['states']} do not match system {data['system']!r}")
        names = tuple(data.get("parameters", PARAMETER_NAMES))
        if names[:len(PARAMETER_NAMES)] != PARAMETER_NAMES:
            raise ValueError(f"model file parameters {list(names)} do not start with the paper's")
        rhs = sp.Matrix([_from_srepr(s) for s in data["rhs"]])
        if rhs.shape[0] != len(data["states"]):
            raise ValueError(f"{rhs.shape[0]} right-hand sides for {len(data['states'])} states")
        cp = tuple(_from_srepr(s) for s in data["charpoly"]) if "charpoly" in data else None
        return cls(variant=data["variant"], system=data["system"], rhs=rhs, charpoly=cp,
                   extra_states=tuple(data["states"][len(base):]), extra_parameters=names[len(PARAMETER_NAMES):])


_SYMPY_NAMES: dict[str, object] = {}


def _from_srepr(text: str) -> sp.Expr:
    """The expression whose ``sp.srepr`` is ``text``.

    ``srepr``'s documented inverse, ``eval`` among sympy's names: what ``sp.sympify`` ends in,
    without its tokenizer and transformations, which took 0.15 s of each job's four models.
    A name sympy does not have is an error here (``sympify`` would invent a symbol for it).
    """
    if not isinstance(text, str):
        raise TypeError(f"expected an srepr string, got {type(text).__name__}")
    if not _SYMPY_NAMES:
        exec("from sympy import *", _SYMPY_NAMES)  # noqa: S102 - the names srepr prints
        del _SYMPY_NAMES["__builtins__"]  # which exec put there: no builtins in a model file
        # and the classes it prints that sympy does not export (ExprCondPair, in a Piecewise)
        todo = [sp.Basic]
        while todo:
            cls = todo.pop()
            todo.extend(cls.__subclasses__())
            _SYMPY_NAMES.setdefault(cls.__name__, cls)
    try:
        expr = eval(text, {"__builtins__": {}}, _SYMPY_NAMES)  # noqa: S307 - our own srepr
    except Exception as exc:  # a damaged file can raise anything eval or a constructor raises
        raise ValueError(f"not an srepr expression ({type(exc).__name__}: {exc})") from None
    if not isinstance(expr, sp.Basic):
        raise ValueError(f"not an srepr expression: {text[:60]!r}")
    return expr


def characteristic_coefficients(matrix: sp.Matrix) -> tuple[sp.Expr, ...]:
    """p_1..p_n of ``det(λI - A) = λ^n + p_1 λ^(n-1) + ... + p_n``, each expanded.

    Berkowitz over the domain of the matrix's entries (sympy's ``DomainMatrix.charpoly``),
    each coefficient expanded, not simplified: ``Matrix.charpoly`` gives the same expressions
    but builds a ``PurePoly`` of them first, which took 0.5 s of the 0.53 s for a 5x5 model.
    """
    dm = matrix.to_DM()
    return tuple(sp.expand(dm.domain.to_sympy(c)) for c in dm.charpoly()[1:])


def save_model(model: StateModel, path: str | Path) -> None:
    """Write a model to JSON."""
    write_text(json.dumps(model.to_dict(), indent=1, sort_keys=True) + "\n", path)


def load_model(path: str | Path) -> StateModel:
    """Read a model written by :func:`save_model` (checked: a damaged file is one line naming it)."""
    from ..intermediates import read_document

    return _model_from_document(read_document(path, "model"), path)


def load_model_record(path: str | Path) -> StateModel:
    """The state model of a study's model record (rule ``model_record``: the model with its
    derivation), which the study's later jobs analyse, so that none parses or derives the
    model again (by energies, seconds of sympy). Checked as :func:`load_model` is."""
    from ..intermediates import read_document

    return _model_from_document(read_document(path, "study_model")["state_model"], path)


def load_singular_factors(path: str | Path) -> list[tuple[str, sp.Expr]]:
    """The singular factors of a study's model record (what, expression): where a model derived
    from its energies is undefined (its mass matrix's and transform's determinants)."""
    from ..intermediates import IntermediateError, read_document

    try:
        return [(str(f["what"]), _from_srepr(f["expression"]))
                for f in read_document(path, "study_model")["singular_factors"]]
    except (ValueError, TypeError, KeyError, SyntaxError, sp.SympifyError) as exc:
        raise IntermediateError(path, f"has no readable singular factors ({exc})") from None


def _model_from_document(data: dict, path: str | Path) -> StateModel:
    """The model of :meth:`StateModel.to_dict`'s ``data``, read from the file ``path``; one
    that is not a state model is an :class:`~cutterdyn.intermediates.IntermediateError` naming it."""
    from ..intermediates import IntermediateError

    try:
        if not isinstance(data, dict):
            raise TypeError(f"a JSON object is needed, not {type(data).__name__}")
        return StateModel.from_dict(data)
    except (ValueError, TypeError, KeyError, SyntaxError, sp.SympifyError) as exc:
        raise IntermediateError(path, f"is not a state model ({exc})") from None


def per_model(factory: Callable[[StateModel], object]) -> Callable[[StateModel], object]:
    """Memoize a numeric form of a model per model object (built once, whoever asks first).

    The analysis modules build their numeric forms (lambdified Jacobians, compiled kernels)
    with this, so the model holds only the equations and imports none of them.
    """
    cache: dict[int, tuple[StateModel, object]] = {}

    def get(model: StateModel):
        hit = cache.get(id(model))
        if hit is None or hit[0] is not model:  # the model is kept, so its id is never reused
            hit = cache[id(model)] = (model, factory(model))
        return hit[1]

    get.__doc__ = f"The memoized ``{getattr(factory, '__name__', 'form')}`` of a model."
    return get
