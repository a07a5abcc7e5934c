"""The names shared by the configuration, the result files and the models, without sympy.

The workflow reads them when it builds its job graph (so a run with nothing to do does not
pay for importing sympy); :mod:`cutterdyn.model.symbols` and :mod:`cutterdyn.model.state_model` use them.
"""

from __future__ import annotations

__all__ = ["PARAMETER_NAMES", "PARAMETER_INDEX", "STATE_NAMES", "STATE_UNITS", "VARIANTS", "SYSTEMS"]

#: Parameter names, in the order used in result files.
PARAMETER_NAMES: tuple[str, ...] = (
    "R", "L", "H", "K", "J1", "J2", "psi_f", "C",
    "kappa", "gamma", "chi", "T_L", "u_d", "u_q", "Kc", "Kn",
)
#: Each parameter's place in a parameter vector (a law's own parameters follow these).
PARAMETER_INDEX: dict[str, int] = {name: i for i, name in enumerate(PARAMETER_NAMES)}

#: State names of each system: the original five-state model of eq (17) and the
#: four-state controlled model of eq (27) (I_d = 0 by vector control).
STATE_NAMES: dict[str, tuple[str, ...]] = {
    "original": ("I_d", "I_q", "alpha", "omega1", "omega2"),
    "controlled": ("I_q", "alpha", "omega1", "omega2"),
}

#: The units of the states (SI): the phase currents, the shaft's twist, the angular speeds.
STATE_UNITS: dict[str, str] = {"I_d": "A", "I_q": "A", "alpha": "rad", "omega1": "rad/s", "omega2": "rad/s"}

#: The model variants: as derived here, and as the paper prints its equations.
VARIANTS: tuple[str, ...] = ("derived", "printed")
#: The systems: without feedback (eq 17) and with the controller (eq 27).
SYSTEMS: tuple[str, ...] = ("original", "controlled")
