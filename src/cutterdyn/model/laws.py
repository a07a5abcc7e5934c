"""The controller and load laws of a scenario, from the config, applied to the state models.

A scenario may replace the paper's feedback ``u_q = Kc ω1 + Kn ω1³`` (eq 26) and its load
torque ``κ + γ ω2 + χ ω2² + T_L`` (eq 17) by expressions in the states and parameters
(parsed safely by :mod:`cutterdyn.model.expressions`), add parameters with default values, and
add controller states (a PI integrator). This module turns such a spec into :class:`Laws`,
applies them to the state models, and says what they change.
"""

from __future__ import annotations

import keyword
import math
from dataclasses import dataclass, field
from typing import Any, Mapping

import sympy as sp

from ..names import SYSTEMS
from .expressions import _NAME, _PARSE_GLOBALS, FUNCTIONS, LawError, parse_law_expression
from .state_model import StateModel
from .symbols import PARAMETER_NAMES, STATE_NAMES, latex, param, state
from .symbols import symbol as _symbol

__all__ = ["PAPER_U_Q", "PAPER_LOAD", "Laws", "parse_laws", "apply_laws", "models_under_laws"]


#: The paper's laws, as a config would write them (eq 26 and the load of eq 17).
PAPER_U_Q = "Kc*omega1 + Kn*omega1**3"


PAPER_LOAD = "kappa + gamma*omega2 + chi*omega2**2 + T_L"


# States the load may use: those of both systems (it acts on the original system too).
_LOAD_STATES = tuple(n for n in STATE_NAMES["original"] if n in STATE_NAMES["controlled"])


@dataclass(frozen=True)
class Laws:
    """A scenario's controller and load laws.

    Attributes
    ----------
    u_q : sympy.Expr or None
        The q-axis voltage of the controlled system; None for the paper's eq (26).
    load : sympy.Expr or None
        The load torque on the drum; None for the paper's eq (17).
    parameters : dict
        The laws' own parameters and their default values.
    states : dict
        The controller's own states and their right-hand sides, in order.
    text : dict
        The spec as the config wrote it (for the report).
    """

    u_q: sp.Expr | None = None
    load: sp.Expr | None = None
    parameters: dict[str, float] = field(default_factory=dict)
    states: dict[str, sp.Expr] = field(default_factory=dict)
    text: dict = field(default_factory=dict, compare=False)

    @property
    def is_paper(self) -> bool:
        """True when these are the paper's laws (the models of the derivation stage apply)."""
        return self.u_q is None and self.load is None and not self.parameters and not self.states

    @property
    def parameter_names(self) -> tuple[str, ...]:
        """The laws' own parameters, sorted (the order they take after the paper's)."""
        return tuple(sorted(self.parameters))


def parse_laws(controller: Mapping | None, load: Any, key: str = "scenario") -> Laws:
    """Parse a scenario's ``controller`` and ``load`` keys.

    Parameters
    ----------
    controller : mapping or None
        ``u_q`` (expression), ``parameters`` (name: default), ``states`` (name: right-hand side).
    load : str or None
        The load torque expression.
    key : str
        The scenario's config key (``scenarios.<name>``), the prefix of every error's key.

    Raises
    ------
    LawError
    """
    controller = dict(controller or {})
    unknown = sorted(set(controller) - {"u_q", "parameters", "states"})
    if unknown:
        raise LawError(f"{key}.controller.{unknown[0]}", controller[unknown[0]], "unknown key (allowed: u_q, parameters, states)")
    taken = set(PARAMETER_NAMES) | set(STATE_NAMES["original"])
    new_params: dict[str, float] = {}
    for name, value in (controller.get("parameters") or {}).items():
        k = f"{key}.controller.parameters.{name}"
        _check_new_name(str(name), k, taken)
        if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
            raise LawError(k, value, "the default value must be a finite number")
        new_params[str(name)] = float(value)
    new_states = [str(s) for s in (controller.get("states") or {})]
    for name in new_states:
        _check_new_name(name, f"{key}.controller.states.{name}", taken | set(new_params))
    controlled = STATE_NAMES["controlled"] + tuple(new_states)
    names = set(PARAMETER_NAMES) - {"u_q", "u_d"} | set(new_params)
    text: dict = {}
    u_q = None
    if "u_q" in controller:
        u_q = parse_law_expression(controller["u_q"], f"{key}.controller.u_q", names | set(controlled), controlled)
        text["u_q"] = str(controller["u_q"]).strip()
    states = {}
    for name in new_states:
        rhs = controller["states"][name]
        states[name] = parse_law_expression(rhs, f"{key}.controller.states.{name}", names | set(controlled), controlled)
        text.setdefault("states", {})[name] = str(rhs).strip()
    if states and u_q is None:
        raise LawError(f"{key}.controller.states", controller["states"],
                       "a controller state needs a u_q law that uses it")
    unused = [s for s in states if u_q is not None and _symbol(s) not in u_q.free_symbols]
    if unused:
        raise LawError(f"{key}.controller.states.{unused[0]}", text["states"][unused[0]],
                       "the state is not used by controller.u_q, so it cannot act on the drive")
    load_expr = None
    if load is not None:
        load_expr = parse_law_expression(load, f"{key}.load", names | set(_LOAD_STATES), STATE_NAMES["original"])
        text["load"] = str(load).strip()
    if new_params:
        text["parameters"] = dict(new_params)
    return Laws(u_q=u_q, load=load_expr, parameters=new_params, states=states, text=text)


def _check_new_name(name: str, key: str, taken: set[str]) -> None:
    if not _NAME.fullmatch(name) or keyword.iskeyword(name):
        raise LawError(key, name, "must be a name of letters, digits and _, starting with a letter")
    if name in taken:
        raise LawError(key, name, "is already a parameter or state of the model")
    if name in FUNCTIONS or name in _PARSE_GLOBALS:
        raise LawError(key, name, "is the name of a function")


def _replace_load(rhs: sp.Matrix, load: sp.Expr) -> sp.Matrix:
    """The right-hand side with the paper's load torque replaced by ``load``.

    The model depends on the load only through the torque, affinely: ∂f/∂T_L is the column
    the torque enters by, and f + ∂f/∂T_L (load - paper's load) swaps it exactly. Checked,
    so a model in which κ, γ or χ appear otherwise is an error, not a silently wrong model.
    """
    T_L, kappa, gamma, chi, w2 = param("T_L"), param("kappa"), param("gamma"), param("chi"), state("omega2")
    col = sp.Matrix([sp.diff(e, T_L) for e in rhs])
    for e, c in zip(rhs, col):
        checks = (sp.diff(c, T_L), sp.diff(e, kappa) - c, sp.diff(e, gamma) - c * w2, sp.diff(e, chi) - c * w2**2)
        if any(sp.simplify(x) != 0 for x in checks):
            raise ValueError("the model does not depend on the load only through its torque: cannot replace it")
    paper = kappa + gamma * w2 + chi * w2**2 + T_L
    return sp.Matrix([sp.expand(e + c * (load - paper)) for e, c in zip(rhs, col)])


def apply_laws(original: StateModel, laws: Laws, system: str) -> StateModel:
    """The state model of one system under a scenario's laws, from the original system's model.

    Parameters
    ----------
    original : StateModel
        The five-state model of a variant (derived or printed), under the paper's laws.
    laws : Laws
    system : {"original", "controlled"}
        ``controlled`` applies vector control I_d = 0 and the feedback ``laws.u_q`` (the
        paper's eq (26) if None), drops the I_d equation and appends the controller's states.
    """
    if original.system != "original":
        raise ValueError(f"laws apply to the original system's model, got {original.system!r}")
    rhs = original.rhs if laws.load is None else _replace_load(original.rhs, laws.load)
    extra_params = laws.parameter_names
    if system == "original":
        return StateModel(original.variant, "original", sp.Matrix(rhs), extra_parameters=extra_params)
    if system != "controlled":
        raise ValueError(f"system must be 'original' or 'controlled', got {system!r}")
    w1 = state("omega1")
    u_q = laws.u_q if laws.u_q is not None else param("Kc") * w1 + param("Kn") * w1**3
    subs = {state("I_d"): 0, param("u_q"): u_q}
    body = [sp.expand(e.subs(subs)) for e in rhs[1:]] + [sp.expand(e) for e in laws.states.values()]
    return StateModel(original.variant, "controlled", sp.Matrix(body), extra_states=tuple(laws.states),
                      extra_parameters=extra_params)


def models_under_laws(originals: Mapping[str, StateModel], laws: Laws) -> tuple[dict[tuple[str, str], StateModel], dict]:
    """Every variant's models of both systems under a scenario's laws, and what the laws change.

    Parameters
    ----------
    originals : mapping
        The original-system model of each variant, under the paper's laws.
    laws : Laws

    Returns
    -------
    models : dict
        ``{(variant, system): StateModel}``, each carrying its characteristic coefficients.
    summary : dict
        ``laws.json``: each law as written and in LaTeX, and for each model the change of every
        right-hand side from the paper's laws (zero where the law leaves it alone).
    """
    summary = {"laws": laws.text, "latex": {k: latex(v) for k, v in
                                            (("u_q", laws.u_q), ("load", laws.load)) if v is not None},
               "states": {n: latex(e) for n, e in laws.states.items()}, "models": {}}
    models = {}
    for variant, original in sorted(originals.items()):
        for system in SYSTEMS:
            model = apply_laws(original, laws, system).with_charpoly()
            paper = apply_laws(original, Laws(), system)
            change = [latex(sp.simplify(a - b)) for a, b in zip(model.rhs, paper.rhs)]
            change += [latex(e) for e in model.rhs[len(paper.rhs):]]
            summary["models"][f"{variant}_{system}"] = {"states": list(model.state_names), "change": change}
            models[(variant, system)] = model
    return models, summary
