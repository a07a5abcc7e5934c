"""The ``cutterdyn`` command's reading of its arguments: ``NAME=VALUE`` overrides, and a model the
config gives by its equations, its scenario resolved from the command line (``--over``,
``--over-range``, ``--set``), its crossings and their JSON.
"""

from __future__ import annotations

import argparse
import difflib
import math
import re
from typing import Iterable

from .names import PARAMETER_NAMES
from .pipeline.config import load_config
from .pipeline.loader import _MISSING, ConfigError

__all__ = ["parse_assignment", "model_scenario", "model_crossings", "model_picture", "crossing_json",
           "model_chart"]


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
    # A decimal number as a config writes it; Python's float() also takes 5_46 as 546.
    if math.isfinite(value) and not re.fullmatch(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", raw):
        raise ConfigError(f"--set {name}", raw, "must be a number (digits, a point, an exponent)")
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
    """Every crossing over the range on every equilibrium branch of a configured model the
    continuation reaches from its seed's (the branches switched onto at branch points too)."""
    from .bifurcation.branch_crossings import crossings_on_branches
    from .linear.numeric import linear_model

    return crossings_on_branches(linear_model(sc.model), p, value_range, n_grid, seed=sc.seed,
                                 seeds=sc.equilibrium_seeds(p, value_range[0]))


def model_picture(engine: str, sc, p, value_range: tuple[float, float]) -> dict:
    """``cutterdyn continue`` on a configured model: every equilibrium branch (through the
    seed's equilibrium, or every one found at both ends of the range) and every cycle branch
    from its Hopf points, by the own engine or AUTO-07p; values of the continuation
    parameter under ``value``, amplitudes of the measured state under ``amplitude``."""
    from .bifurcation.auto.runner import AutoRunner
    from .bifurcation.auto_drive import auto_failures, auto_picture, auto_rows, auto_step
    from .bifurcation.picture import bifurcation_picture, equilibrium_picture
    from .linear.equilibria import EquilibriumError
    from .linear.numeric import linear_model
    from .nonlinear.lyapunov import multilinear_forms

    model = sc.model
    lm, forms = linear_model(model), multilinear_forms(model)
    seeds = sc.equilibrium_seeds(p, value_range[0])
    head = {"parameter": sc.continuation_parameter, "measured_state": model.measured_state}
    if engine == "cutterdyn":
        pic = bifurcation_picture(lm, forms, p, value_range, seeds=seeds)
        points = [{"type": s.type, "value": s.R, "amplitude": s.amplitude, "period": s.period,
                   "branch": s.branch} for s in pic.special_points if s.type != "END"]
        branches = [{"branch": b.id, "from": None, "end": b.end, "n_points": len(b.R)} for b in pic.equilibria]
        branches += [{"branch": b.id, "from": pic.origins[b.id]["R"], "end": b.end, "n_points": len(b.points)}
                     for b in pic.cycles]
        return {**head, "special_points": points, "branches": branches}
    runner = AutoRunner()
    if runner.reason:
        raise EquilibriumError(f"--engine auto: {runner.reason}")
    eqs = equilibrium_picture(lm, p, value_range, forms, seeds=seeds)
    if not eqs:
        raise EquilibriumError(f"no equilibrium found in {sc.continuation_parameter} = "
                               f"[{value_range[0]:g}, {value_range[1]:g}]")
    auto = auto_picture(runner, model, p, eqs, value_range, step=auto_step(value_range))
    auto_failures(auto)
    points, branches = auto_rows(auto, value="value", amplitude="amplitude")
    return {**head, "special_points": points, "branches": branches}


def model_chart(sc, p, x_range: tuple[float, float], y: str, y_range: tuple[float, float], n_y: int,
                held: str | None) -> dict:
    """``cutterdyn chart`` on a configured model: the design chart in (its continuation parameter,
    ``y``) with ``held`` at its value; Bautin points and the fold-of-cycles curve, by name."""
    from .bifurcation.chart import ChartSettings
    from .bifurcation.chart_study import chart_over

    x, held = sc.chart_axes(y, held, "--y", "--held")
    ch = chart_over(sc.model, p, x_range, y, held, ChartSettings(y_range=tuple(y_range), n_y=n_y, check_n_y=0),
                    seeds=sc.equilibrium_seeds(p, x_range[0]))
    return {"parameter": x, "y": y, "held": {held: float(p[sc.model.parameter_names.index(held)])},
            "measured_state": sc.model.measured_state,
            "hopf": {"value": ch.R0, "omega0": ch.omega0} if ch.R0 is not None else None,
            "bautin": [{x: b["R"], y: b["y"], "omega0": b["omega0"], "l2": b["l2"]} for b in ch.bautin],
            "lpc_curve": [{y: f["y"], x: f["R"], "amplitude": f["amplitude"], "period": f["period"]}
                          for f in ch.lpc]}


def crossing_json(c, law=None) -> dict:
    """A crossing as ``cutterdyn hopf`` prints it, its parameter's value under ``value`` (and,
    by the scenario's copper law ``law``, its winding temperature)."""
    from .linear.temperature import critical_temperature

    return {"value": c.value, "omega0": c.omega0, "kind": c.kind, "dRe": c.dRe, "dIm": c.dIm,
            "loses_stability": c.loses_stability, "others": [[e.real, e.imag] for e in c.others],
            "equilibrium": list(c.equilibrium), **critical_temperature(law, c.value)}
