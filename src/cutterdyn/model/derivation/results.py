"""Run the whole derivation once and write its steps for the report and later stages."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from ...files import write_text
from ..laws import Laws, apply_laws
from ..paper import printed_state_rhs
from ..state_model import SYSTEMS, VARIANTS, StateModel
from .park import DqModel, derive_dq_model
from .pmsm import AbcModel, derive_abc_model
from .steps import DerivationStep, export_steps

__all__ = ["Derivation", "derive_all", "build_state_model", "write_steps_json", "write_steps_tex"]


@dataclass
class Derivation:
    """Everything the derivation produces.

    Attributes
    ----------
    abc : AbcModel
    dq : DqModel
    models : dict
        ``{(variant, system): StateModel}`` for every variant and system.
    """

    abc: AbcModel
    dq: DqModel
    models: dict[tuple[str, str], StateModel]

    @property
    def steps(self) -> list[DerivationStep]:
        """All steps, from the energies to the controlled state model."""
        steps = list(self.abc.steps) + list(self.dq.steps)
        ctrl = self.models[("derived", "controlled")]
        steps.append(DerivationStep("controlled.state_equations",
                                    "Controlled model: I_d = 0, u_q = Kc*omega1 + Kn*omega1^3, eq (26)",
                                    ctrl.rhs))
        return steps


def build_state_model(variant: str, system: str, derived_original_rhs: sp.Matrix | None = None) -> StateModel:
    """Build a state model of one variant and system.

    Parameters
    ----------
    variant : {"derived", "printed"}
        ``derived``: from the Lagrange–Maxwell derivation; ``printed``: eq (17)/(27).
    system : {"original", "controlled"}
    derived_original_rhs : sympy.Matrix, optional
        The derived dq model, to avoid deriving it again.
    """
    if variant not in VARIANTS:
        raise ValueError(f"variant must be one of {VARIANTS}, got {variant!r}")
    if system not in SYSTEMS:
        raise ValueError(f"system must be one of {SYSTEMS}, got {system!r}")
    if variant == "printed":
        return StateModel(variant, system, printed_state_rhs(system))
    if derived_original_rhs is None:
        derived_original_rhs = derive_dq_model(derive_abc_model()).rhs
    # The controlled system follows from the derived one by eq (26)'s substitution: the
    # paper's laws, the same route a scenario's own laws take.
    return apply_laws(StateModel(variant, "original", sp.Matrix(derived_original_rhs)), Laws(), system)


def derive_all() -> Derivation:
    """Derive the three-phase and dq models and build every state model."""
    abc = derive_abc_model()
    dq = derive_dq_model(abc)
    models = {(v, s): build_state_model(v, s, dq.rhs).with_charpoly() for v in VARIANTS for s in SYSTEMS}
    return Derivation(abc=abc, dq=dq, models=models)


def write_steps_json(steps: list[DerivationStep], path: str | Path) -> None:
    """Write the steps (LaTeX and exact srepr) as JSON."""
    write_text(json.dumps(export_steps(steps), indent=1, sort_keys=True) + "\n", path)


def write_steps_tex(steps: list[DerivationStep], path: str | Path) -> None:
    """Write the steps as a standalone LaTeX document."""
    lines = [r"\documentclass{article}", r"\usepackage{amsmath}", r"\allowdisplaybreaks",
             r"\begin{document}", r"\section*{Lagrange--Maxwell derivation}"]
    for s in export_steps(steps):
        title = s["title"].replace("_", r"\_")
        lines += [rf"\paragraph{{{title}}}", r"\begin{equation*}", s["latex"], r"\end{equation*}"]
    lines.append(r"\end{document}")
    write_text("\n".join(lines) + "\n", path)
