"""The ``cutterdyn`` console script.

``cutterdyn hopf`` prints, as JSON, every crossing of the imaginary axis in an R range
for one scenario, model variant, system and gain; ``cutterdyn lyapunov`` the first
Lyapunov coefficient l1, the paper's Psi and the criticality at every Hopf point;
``cutterdyn continue`` the whole bifurcation picture in R (special points and branches),
by the shooting continuation or by AUTO-07p; ``cutterdyn chart`` the Bautin points and the
fold-of-cycles curve of the controller design chart. Bad input gets the same one-line errors as
the config, and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator, Sequence

from .intermediates import IntermediateError, read_document
from .pipeline.config import R_WINDOW, apply_overrides, load_config
from .pipeline.loader import ConfigError
from .pipeline.scenarios import apply_fit, scenario_spec
from .cli_models import (crossing_json, model_chart, model_crossings, model_picture, model_scenario,
                         parse_assignment)

__all__ = ["main", "build_parser", "parse_assignment"]


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", required=True, help="config YAML file")
    p.add_argument("--scenario", required=True, help="scenario or calibration name")
    p.add_argument("--variant", choices=["derived", "printed"], help="the paper's model: its variant (required for it)")
    p.add_argument("--system", choices=["original", "controlled"], help="the paper's model: its system (required for it)")
    p.add_argument("--Kc", type=float, default=0.0, help="linear feedback gain (controlled system)")
    p.add_argument("--R-range", nargs=2, type=float, metavar=("LO", "HI"),
                   help="the R range (required, except by hopf --over)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override a parameter of the scenario (repeatable)")
    p.add_argument("--n-grid", type=int, default=400, help="R grid points for bracketing (default 400)")
    p.add_argument("--results", default="results",
                   help="results folder holding calibration fits (default ./results)")


def _over(p: argparse.ArgumentParser, text: str) -> None:
    p.add_argument("--over", metavar="NAME", default=None, help=text)
    p.add_argument("--over-range", nargs=2, type=float, metavar=("LO", "HI"),
                   help="the range of --over (required with it, and for a configured model)")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser (exposed for tests and documentation)."""
    parser = argparse.ArgumentParser(prog="cutterdyn", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    hopf = sub.add_parser("hopf", help="crossings (Hopf and static) of the equilibrium in an R range")
    _common(hopf)
    _over(hopf, "search over this parameter (a gain, a law's parameter) instead of R, in --over-range, at R = "
                "the scenario's (or --set R=...); for a configured model, its continuation parameter by default")
    lyap = sub.add_parser("lyapunov", help="first Lyapunov coefficient l1 and the paper's Psi at each Hopf point")
    _common(lyap)
    _over(lyap, "a configured model's scenario: the parameter continued (default: the scenario's "
                "continuation_parameter), in --over-range")
    lyap.add_argument("--Kn", type=float, default=0.0, help="cubic feedback gain (controlled system)")
    cont = sub.add_parser("continue", help="every equilibrium and cycle branch in the R range, special points located")
    _common(cont)
    cont.add_argument("--Kn", type=float, default=0.0, help="cubic feedback gain (controlled system)")
    cont.add_argument("--engine", choices=["cutterdyn", "auto"], default="cutterdyn",
                      help="shooting continuation (default) or AUTO-07p's collocation")
    _over(cont, "a configured model's scenario: the parameter continued (default: the scenario's "
                "continuation_parameter), in --over-range")
    chart = sub.add_parser("chart", help="the controller design chart in (R, y), y = Kn by default: Bautin points "
                                          "and the fold-of-cycles curve")
    _common(chart)
    chart.add_argument("--y", default="Kn", metavar="NAME",
                       help="the chart's second axis: any parameter, a law's gain among them (default Kn)")
    chart.add_argument("--y-range", nargs=2, type=float, default=[0.0, 12.0], metavar=("LO", "HI"),
                       help="the window of --y (default 0 12)")
    chart.add_argument("--n-y", type=int, default=17, help="--y grid points of the fold-of-cycles curve (default 17)")
    _over(chart, "a configured model's scenario: the chart's first axis, continued (default: the scenario's "
                 "continuation_parameter), in --over-range")
    chart.add_argument("--held", metavar="NAME", default=None,
                       help="a configured model's scenario: the parameter held at its value in the place of the "
                            "paper's Kc (default: its first other parameter)")
    return parser


def _parameters(args: argparse.Namespace) -> dict[str, float]:
    config = load_config(args.config)
    known = {**config["scenarios"], **config.get("calibrations", {})}
    if args.scenario not in known:
        raise ConfigError("--scenario", args.scenario, "unknown scenario (defined: " + ", ".join(sorted(known)) + ")")
    fit = None
    if args.scenario in config.get("calibrations", {}):
        primary = config["calibrations"][args.scenario]["variant"]
        path = Path(args.results) / "calibration" / args.scenario / primary / "fit.json"
        if not path.exists():
            raise ConfigError("--scenario", args.scenario,
                              f"is a calibration and {path} does not exist (run the pipeline first)")
        try:  # the stages' reader: a damaged fit.json is one line naming it
            fit = read_document(path, "fit")
        except IntermediateError as exc:
            raise ConfigError("--scenario", args.scenario, f"is a calibration whose fit is unusable: {exc}") from None
    for flag in ("variant", "system"):
        if getattr(args, flag) is None:
            raise ConfigError(f"--{flag}", None, f"is required for the paper's model (scenario {args.scenario!r})")
    spec = scenario_spec(config, args.scenario)
    params, _ = apply_fit(spec, fit)
    overrides = dict(parse_assignment(a, params) for a in args.set)
    args.laws = spec.get("laws", {})
    if overrides:
        # Overrides pass through the config schema: the same errors as in a config file.
        probe = {"run": {"scenarios": ["cli"], "variants": [args.variant]},
                 "scenarios": {"cli": {"parameters": params, **args.laws}}}
        params = {**params, **overrides}
        try:
            apply_overrides(probe, "cli", overrides)
        except ConfigError as exc:
            key = exc.key.replace("scenarios.cli.parameters.", "--set ")
            raise ConfigError(key, exc.value, exc.problem) from None
    if args.R_range is None and getattr(args, "over", None) in (None, "R"):
        raise ConfigError("--R-range", None, "is required")
    for flag, value in (("--Kc", args.Kc), ("--Kn", getattr(args, "Kn", 0.0)), ("--R-range", args.R_range or [1.0]),
                        ("--y-range", getattr(args, "y_range", [0.0]))):
        if not all(math.isfinite(v) for v in (value if isinstance(value, list) else [value])):
            raise ConfigError(flag, value, "must be a finite number")
    if args.R_range is not None:  # (hopf --over holds R at the scenario's value)
        lo, hi = args.R_range
        if not 0 < lo < hi:
            raise ConfigError("--R-range", [lo, hi], "must satisfy 0 < LO < HI")
        if hi > R_WINDOW[1]:
            raise ConfigError("--R-range", [lo, hi], f"HI must be <= {R_WINDOW[1]:g} ohm (a stator resistance)")
    for gain in ("Kc", "Kn"):
        value = getattr(args, gain, 0.0)
        if args.system == "original" and value != 0:
            raise ConfigError(f"--{gain}", value, "the original system has no feedback (use --system controlled)")
    if not 10 <= args.n_grid <= 100000:
        raise ConfigError("--n-grid", args.n_grid, "must be in 10..100000")
    return params


def _model(args: argparse.Namespace, system: str):
    """The scenario's state model of the variant and system (under its own laws, if it has them)."""
    from .model.derivation.results import build_state_model
    from .model.laws import apply_laws, parse_laws

    if not args.laws:
        return build_state_model(args.variant, system)
    laws = parse_laws(args.laws.get("controller"), args.laws.get("load"), f"scenarios.{args.scenario}")
    return apply_laws(build_state_model(args.variant, "original"), laws, system)


def _crossings(args: argparse.Namespace):
    """The paper's model's crossings in R on every equilibrium branch the continuation reaches."""
    from .bifurcation.branch_crossings import crossings_on_branches
    from .linear.numeric import LinearModel
    from .parameters import parameter_vector

    params = _parameters(args)
    model = _model(args, args.system)
    gains = {"Kc": args.Kc, "Kn": getattr(args, "Kn", 0.0)} if args.system == "controlled" else {}
    p = parameter_vector(params, **gains)
    return model, p, crossings_on_branches(LinearModel(model), p, tuple(args.R_range), args.n_grid)


def _lyapunov(args: argparse.Namespace) -> dict:
    import numpy as np

    from .linear.temperature import critical_temperature, scenario_law
    from .nonlinear.lyapunov import MultilinearForms, criticality, hopf_coefficients
    from .parameters import with_continued

    configured = model_scenario(args)
    if configured is not None:
        sc, p, value_range = configured
        model, crossings = sc.model, model_crossings(sc, p, value_range, args.n_grid)
    else:
        if args.over not in (None, "R"):
            raise ConfigError("--over", args.over, "is for a configured model; the paper's is analysed in R")
        model, p, crossings = _crossings(args)
    forms = MultilinearForms(model)
    out = []
    for c in crossings:
        if c.kind != "hopf":
            continue
        q = with_continued(p, c.value)
        hc = hopf_coefficients(forms, np.array(c.equilibrium), q, c.omega0)
        row = {"value": c.value, "omega0": c.omega0, "l1": hc.l1, "psi": hc.psi,
               "criticality": criticality(hc.l1, abs(hc.c1)), "loses_stability": c.loses_stability}
        if configured is None:
            row["R0"] = row.pop("value")  # the paper's model keeps its name for it
        else:
            row.update(critical_temperature(scenario_law(configured[0].temperature), c.value))
        out.append(row)
    return {"hopf": out} if configured is None else {"parameter": model.parameter_names[0], "hopf": out}


def _continue(args: argparse.Namespace) -> dict:
    """The special points and branches of ``cutterdyn continue``."""
    from .bifurcation.auto.runner import AutoRunner
    from .bifurcation.auto_drive import auto_failures, auto_picture, auto_rows
    from .bifurcation.picture import equilibrium_picture
    from .bifurcation.picture import bifurcation_picture
    from .linear.equilibria import EquilibriumError
    from .linear.numeric import LinearModel
    from .nonlinear.lyapunov import MultilinearForms
    from .parameters import parameter_vector

    configured = model_scenario(args)
    if configured is not None:
        return model_picture(args.engine, *configured)
    if args.over not in (None, "R"):
        raise ConfigError("--over", args.over, "is for a configured model; the paper's is continued in R")
    params = _parameters(args)
    model = _model(args, args.system)
    gains = {"Kc": args.Kc, "Kn": args.Kn} if args.system == "controlled" else {}
    p = parameter_vector(params, **gains)
    lm, forms, R_range = LinearModel(model), MultilinearForms(model), tuple(args.R_range)
    if args.engine == "cutterdyn":
        pic = bifurcation_picture(lm, forms, p, R_range)
        amp = f"amplitude_{model.measured_state}"
        points = [{"type": sp.type, "R": sp.R, amp: sp.amplitude, "period": sp.period,
                   "branch": sp.branch} for sp in pic.special_points if sp.type != "END"]
        branches = [{"branch": b.id, "from": None, "end": b.end, "n_points": len(b.R)} for b in pic.equilibria]
        branches += [{"branch": b.id, "from": pic.origins[b.id]["R"], "end": b.end, "n_points": len(b.points)}
                     for b in pic.cycles]
        return {"special_points": points, "branches": branches}
    runner = AutoRunner()
    if runner.reason:
        raise EquilibriumError(f"--engine auto: {runner.reason}")
    eqs = equilibrium_picture(lm, p, R_range, forms)
    if not eqs:
        raise EquilibriumError(f"no equilibrium found in R = [{R_range[0]:g}, {R_range[1]:g}]")
    auto = auto_picture(runner, model, p, eqs, R_range)
    auto_failures(auto)
    points, branches = auto_rows(auto, "R", f"amplitude_{model.measured_state}")
    return {"special_points": points, "branches": branches}


def _chart(args: argparse.Namespace) -> dict:
    """The Bautin points and the fold-of-cycles curve of ``cutterdyn chart``."""
    from .bifurcation.chart import ChartSettings, design_chart
    from .linear.numeric import LinearModel
    from .nonlinear.lyapunov import MultilinearForms
    from .nonlinear.second_lyapunov import HigherForms
    from .parameters import parameter_vector

    configured = model_scenario(args)
    if configured is not None:
        sc, p, value_range = configured
        lo, hi = args.y_range
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            raise ConfigError("--y-range", [lo, hi], "must be finite with LO < HI")
        if not 2 <= args.n_y <= 400:
            raise ConfigError("--n-y", args.n_y, "must be in 2..400")
        return model_chart(sc, p, value_range, args.y, (lo, hi), args.n_y, args.held)
    if args.held is not None:
        raise ConfigError("--held", args.held, "is for a configured model (the paper's chart holds Kc: --Kc)")
    if args.system != "controlled":
        raise ConfigError("--system", args.system, "the design chart is of the controlled system (its gains)")
    lo, hi = args.y_range
    if not lo < hi:
        raise ConfigError("--y-range", [lo, hi], "must satisfy LO < HI")
    if not 2 <= args.n_y <= 400:
        raise ConfigError("--n-y", args.n_y, "must be in 2..400")
    params = _parameters(args)
    model = _model(args, "controlled")
    if args.y in ("R", "Kc") or args.y not in model.parameter_names:
        raise ConfigError("--y", args.y, "must be a parameter of the controlled model other than R and Kc (one of "
                          + ", ".join(n for n in model.parameter_names if n not in ("R", "Kc")) + ")")
    y = args.y
    ch = design_chart(model, LinearModel(model), MultilinearForms(model), HigherForms(model),
                      parameter_vector(params), y, "Kc", args.Kc, tuple(args.R_range),
                      ChartSettings(y_range=(lo, hi), n_y=args.n_y, check_n_y=0))
    return {"bautin": [{"Kc": b["held"], "R": b["R"], y: b["y"], "omega0": b["omega0"], "l2": b["l2"]}
                       for b in ch.bautin],
            "lpc_curve": [{y: f["y"], "R": f["R"], f"amplitude_{model.measured_state}": f["amplitude"],
                           "period": f["period"]}
                          for f in ch.lpc]}


def _hopf_over(args: argparse.Namespace) -> dict:
    """``cutterdyn hopf --over NAME``: the crossings as one parameter runs, R held."""
    from .linear.crossings import find_crossings_in
    from .parameters import parameter_vector

    if args.over_range is None:
        raise ConfigError("--over-range", None, "is required with --over")
    lo, hi = args.over_range
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise ConfigError("--over-range", [lo, hi], "must be finite with LO < HI")
    params = _parameters(args)
    if args.over not in params:
        import difflib

        hint = difflib.get_close_matches(args.over, list(params), n=1)
        raise ConfigError("--over", args.over, "unknown parameter" + (f" (did you mean {hint[0]!r}?)" if hint else ""))
    if args.over in ("Kc", "Kn") and args.system == "original":
        raise ConfigError("--over", args.over, "the original system has no feedback (use --system controlled)")
    model = _model(args, args.system)
    gains = {"Kc": args.Kc, "Kn": getattr(args, "Kn", 0.0)} if args.system == "controlled" else {}
    crossings = find_crossings_in(model, parameter_vector(params, **gains), args.over, (lo, hi), args.n_grid)
    return {"parameter": args.over, "crossings": [crossing_json(c) for c in crossings]}


def _hopf(args: argparse.Namespace) -> dict:
    configured = model_scenario(args)
    if configured is not None:
        from .linear.temperature import scenario_law

        sc, p, value_range = configured
        law = scenario_law(sc.temperature)
        return {"parameter": sc.continuation_parameter,
                "crossings": [crossing_json(c, law) for c in model_crossings(sc, p, value_range, args.n_grid)]}
    if args.over not in (None, "R"):
        return _hopf_over(args)
    _, _, crossings = _crossings(args)
    return {"crossings": [
        {"R0": c.value, "omega0": c.omega0, "kind": c.kind, "dRe_dR": c.dRe, "dIm_dR": c.dIm,
         "loses_stability": c.loses_stability,
         "others": [[e.real, e.imag] for e in c.others], "equilibrium": list(c.equilibrium)}
        for c in crossings]}


@contextmanager
def _stdout_to_stderr() -> Iterator[None]:
    """Standard output pointed at standard error while the body runs: file descriptor 1 (what
    native code writes) and ``sys.stdout`` (what Python prints)."""
    sys.stdout.flush()
    try:
        saved = os.dup(1)
    except OSError:  # no descriptor 1 to save
        yield
        return
    stdout = sys.stdout
    try:
        os.dup2(2, 1)
        sys.stdout = sys.stderr
        yield
    finally:
        sys.stdout.flush()
        sys.stdout = stdout
        os.dup2(saved, 1)
        os.close(saved)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the console script."""
    args = build_parser().parse_args(argv)
    from .linear.equilibria import EquilibriumError

    import numpy as np

    commands = {"hopf": _hopf, "lyapunov": _lyapunov, "continue": _continue, "chart": _chart}
    if sys.stderr.isatty():  # progress lines for a person watching; the JSON alone on stdout
        from .progress import show_progress

        show_progress()
    try:
        # numpy's raw overflow warnings stay off the terminal: what overflowed is reported, once,
        # by the check that finds it (a DegenerateError's line); and what a native library writes
        # to file descriptor 1 (LAPACK's DLASCL lines) goes to stderr, so stdout is the JSON alone.
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"), _stdout_to_stderr():
            out = commands[args.command](args)
    except ConfigError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    except (EquilibriumError, RuntimeError) as exc:
        print(f"no result: {exc}", file=sys.stderr)
        return 1
    json.dump(out, sys.stdout, indent=1, sort_keys=True)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
