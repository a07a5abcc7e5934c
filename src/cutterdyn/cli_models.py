"""The ``cutterdyn`` command's reading of its arguments: ``NAME=VALUE`` overrides, and a model the
config gives by its equations, its scenario resolved from the command line (``--over``,
``--over-range``, ``--set``), its crossings and their JSON.
"""

from __future__ import annotations

import argparse
import difflib
import math
from typing import Iterable

from .names import PARAMETER_NAMES
from .pipeline.config import load_config
from .pipeline.loader import _MISSING, ConfigError

__all__ = ["parse_assignment", "model_scenario", "model_crossings", "crossing_json", "refuse_configured"]


def parse_assignment(text: str, names: Iterable[str] = PARAMETER_NAMES) -> tuple[str, float]:
    """Parse ``NAME=VALUE`` from the command line into a parameter override.

    ``names`` are the parameters that may be set: by default the paper's; a scenario's
    laws add their own.

    Raises
    ------
    ConfigError
        For an unknown name or a value that is not a number.
    """
    if "=" not in text:
        raise ConfigError("--set", text, "must be NAME=VALUE")
    name, raw = (s.strip() for s in text.split("=", 1))
    names = list(names)
    if name not in names:
        hint = difflib.get_close_matches(name, names, n=1)
        raise ConfigError(f"--set {name}", _MISSING,
                          "unknown parameter" + (f" (did you mean {hint[0]!r}?)" if hint else ""))
    try:
        value = float(raw)
    except ValueError:
        raise ConfigError(f"--set {name}", raw, "must be a number") from None
    if not math.isfinite(value):
        raise ConfigError(f"--set {name}", raw, "must be a finite number")
    return name, value


def model_scenario(args: argparse.Namespace):
    """The scenario of a configured model ``--scenario`` names, or None for the paper's: its
    model (continued in ``--over``), parameter vector (``--set`` applied), seed and range."""
    import numpy as np

    from .pipeline.scenarios import is_model_scenario, resolve_model_scenario

    config = load_config(args.config)
    if not is_model_scenario(config, args.scenario):
        return None
    for flag in ("variant", "system", "R_range"):
        if getattr(args, flag) is not None:
            raise ConfigError("--" + flag.replace("_", "-"), getattr(args, flag),
                              "is for the paper's model; scenario " + repr(args.scenario)
                              + " is of a configured model (use --over and --over-range)")
    if args.Kc:
        raise ConfigError("--Kc", args.Kc, "is for the paper's model (set a configured model's gains with --set)")
    sc = resolve_model_scenario(config, args.scenario, args.over)
    p = np.array(sc.parameters, dtype=float)
    for a in args.set:
        name, value = parse_assignment(a, sc.model.parameter_names)
        p[sc.model.parameter_names.index(name)] = value
    if args.over_range is None:
        raise ConfigError("--over-range", None, f"is required for a configured model (the range of "
                                                f"{sc.continuation_parameter})")
    lo, hi = args.over_range
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise ConfigError("--over-range", [lo, hi], "must be finite with LO < HI")
    if not 10 <= args.n_grid <= 100000:
        raise ConfigError("--n-grid", args.n_grid, "must be in 10..100000")
    return sc, p, (lo, hi)


def model_crossings(sc, p, value_range: tuple[float, float], n_grid: int) -> list:
    """Every crossing of a configured model's equilibrium (from its seed) over the range."""
    from .linear.crossings import find_crossings
    from .linear.numeric import linear_model

    return find_crossings(linear_model(sc.model), p, value_range, n_grid, x_start=sc.seed)[0]


def crossing_json(c) -> dict:
    """A crossing as ``cutterdyn hopf`` prints it, its parameter's value under ``value``."""
    return {"value": c.value, "omega0": c.omega0, "kind": c.kind, "dRe": c.dRe, "dIm": c.dIm,
            "loses_stability": c.loses_stability, "others": [[e.real, e.imag] for e in c.others]}


def refuse_configured(args: argparse.Namespace, command: str) -> None:
    """One line where a command that runs on the paper's model only is given a configured one."""
    from .pipeline.scenarios import is_model_scenario

    if is_model_scenario(load_config(args.config), args.scenario):
        raise ConfigError("--scenario", args.scenario, f"is of a configured model: {command} does not run on one "
                                                       "yet (hopf and lyapunov do)")


