"""AUTO-07p as a second engine: the same branches by collocation, driven through its Fortran core.

Debian's ``auto-07p`` 0.9.2 ships the compiled core (``/usr/lib/auto-07p/lib/*.o``); its
Python layer fails under numpy 2, so this module does what that layer would: it compiles the
equations file (:mod:`cutterdyn.bifurcation.auto.fortran`) with gfortran against the package's
objects, once per model into the kernel cache; runs it, equilibria first (``IPS= 1``), then the
cycles from each Hopf label (``IPS= 2``, restarting from ``fort.3``), and two-parameter
continuations of Hopf points and folds of cycles; and parses ``fort.7``
(:mod:`cutterdyn.bifurcation.auto.fort7`).
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np

from ...model.state_model import StateModel
from ..continuation import step_cap_scale
from .executable import AutoExecError, AutoExecutable
from .fort7 import AutoBranch, AutoPoint, _same_point, parse_fort7
from .fortran import _par_index, constants
from .picture import AutoPicture, cut_at_hopf, cut_at_period, demote_degenerate

__all__ = ["AutoRunner", "AutoExecError", "WINDOW"]


#: The largest step of a cycle run, in AUTO's arclength of states weighted by their size on the
#: family (``meshes``' scale): about 50 steps across a family where convergence is easy.
CYCLE_DSMAX = 0.02
#: The largest step of a cycle run whose family's size is not known: chu's folds of cycles at
#: 10.9022 and 11.1208, beside period doublings, were located 2e-5 off (their periods 4e-3) at
#: 0.005, to 1e-8 at 0.002.
UNSCALED_DSMAX = 0.002
#: A cycle run takes at most this many times the equilibrium runs' points.
CYCLE_POINTS = 12
#: At most this many equilibrium runs in one picture (starts and switches at branch points).
MAX_EQUILIBRIUM_RUNS = 24
#: A Hopf point AUTO's steps pass over is looked for again in a window of this fraction of R
#: about it.
WINDOW = 1e-3


def _arclength_weights(scale) -> dict[int, float]:
    """THU: each state weighted in AUTO's arclength by 1 / its size squared, 1 the floor of the size."""
    return {i + 1: float(1.0 / max(1.0, abs(v)) ** 2) for i, v in enumerate(scale)}


def _window_constants(n: int, R_h: float, thu: dict | None) -> str:
    """fort.2 of an equilibrium run through the window about R_h in steps of 2e-5 R_h."""
    return constants(n, 1, 0, (R_h * (1 - WINDOW), R_h * (1 + WINDOW)), 400, 2e-5 * abs(R_h), 2e-4 * abs(R_h),
                     thu=thu)


class AutoRunner(AutoExecutable):
    """Compile a model's equations once, then run equilibrium and cycle continuations in R
    (its parameters :class:`cutterdyn.bifurcation.auto.executable.AutoExecutable`'s)."""


    def picture(self, model: StateModel, p: np.ndarray, starts: list[tuple[np.ndarray, float, float]],
                R_range: tuple[float, float], max_points: int = 800,
                state_scale: np.ndarray | None = None, state_max: np.ndarray | None = None,
                amplitude_max: float = np.inf,
                period_max_factor: float = np.inf, max_branches: int = 0, switches_per_branch: int = 0,
                hopf: Sequence[tuple[np.ndarray, float, np.ndarray]] = (), meshes: Mapping[float, Mapping] | None = None,
                step: float = 1.0) -> "AutoPicture":
        """Equilibrium branches from each start (equilibrium, R, direction of R), the branches
        switched onto at their branch points (both directions), and the cycle branch from every
        Hopf point on any of them. ``state_scale``: the typical size of each state along the
        branches, so that AUTO's arclength steps R as finely on a branch of large currents as near
        zero; ``state_max``: the largest, twice whose norm bounds the equilibrium runs' (A1),
        and by which the states of a cycle run without ``meshes`` are weighted;
        ``amplitude_max``: a cycle branch stops where a state's amplitude passes it;
        ``period_max_factor``: where its period passes that multiple of its Hopf period.
        ``switches_per_branch``: at the first so many period doublings and branch points of each
        cycle branch, the doubled family (or the other one, both ways) is followed too, while
        there are fewer than ``max_branches`` cycle branches (the own engine's budget).

        ``hopf``: Hopf points found by the other engine, (equilibrium, R, the equilibrium at
        R (1 - :data:`WINDOW`), from which AUTO starts without correcting it). One AUTO's runs pass
        over is looked for again by a run of short steps through a window of 1e-3 R about it
        (AUTO's test function is the real part of the eigenvalue nearest the imaginary axis, so
        a pair crossing fast while a slow pair lingers near the axis shows only in steps that
        short). ``meshes``: for the cycles from the Hopf point at each R (by the nearest R), their
        mesh intervals ``ntst`` (default 50) and ``scale``, the largest amplitude of each state on
        the family (floored at 1), which weights the states in the arclength (so that a family whose current
        swings by kA is not crossed in steps of 0.005 A; a Hopf point not within 1e-4 of one of
        them takes the defaults), and optionally ``period_stop``, where
        the family ends at a homoclinic orbit: AUTO stops at that period as the shooting did; ``dsmax``,
        the largest step (default :data:`CYCLE_DSMAX`). ``step`` scales the equilibrium runs' steps
        (DS 1e-3, DSMAX 0.005, set for an R range 0.19 wide) to another range."""
        if self.reason:
            raise RuntimeError(self.reason)
        d = self._folder()
        try:
            n = self._compile(model, d)
            pic = AutoPicture()
            counter = iter(range(10**6))

            errors: list[str] = []

            def run(text: str, restart: Path | None, what: str) -> tuple[AutoBranch, Path] | None:
                # A failed run loses its branch, not the picture: it is named in ``errors``.
                (d / "fort.2").write_text(text)
                if restart is not None:
                    shutil.copy(restart, d / "fort.3")
                try:
                    self._exec(d)
                except RuntimeError as exc:
                    errors.append(f"{what}: {' '.join(str(exc).split())}")
                    return None
                keep = d / f"run{next(counter)}.8"
                shutil.copy(d / "fort.8", keep)
                return parse_fort7((d / "fort.7").read_text()), keep

            thu = None if state_scale is None else _arclength_weights(state_scale)
            # A branch whose states run off to infinity as R tends to a bound it never reaches
            # (pp2's fish below zero, R ~ 1e-300 and exp(-5 fish) overflowing) ends where its
            # norm is twice the largest of ours, not after NMX steps of overflow.
            norm_max = 1.0e6 if state_max is None else 2.0 * (1.0 + float(np.linalg.norm(state_max)))
            thu_cycles = thu
            runs = []
            for x0, R0, direction in starts:
                self._start(d, (x0, R0), p, amplitude_max, period_max_factor)
                first = run(constants(n, 1, 0, R_range, max_points, 1e-3 * step * (1 if direction >= 0 else -1),
                                      0.005 * step, thu=thu, norm_max=norm_max), None, f"equilibria from {R0:.6g}")
                if first is not None:
                    runs.append(first)
            # Every branch point on every branch is switched at once, both ways (pp2's
            # transcritical point 0.8219 lies on the branch switched onto at 0.6).
            switched: list[AutoPoint] = []
            k = 0
            while k < len(runs) and len(runs) < MAX_EQUILIBRIUM_RUNS:
                branch, saved = runs[k]
                k += 1
                for bp in [q for q in branch.points if q.type == 1]:
                    if any(_same_point(bp, q) for q in switched):
                        continue
                    switched.append(bp)
                    for ds in (1e-3 * step, -1e-3 * step):
                        r = run(constants(n, 1, bp.label, R_range, max_points, ds, 0.005 * step, isw=-1, thu=thu,
                                          norm_max=norm_max), saved, f"equilibria from the branch point at {bp.R:.6g}")
                        if r is not None:
                            runs.append(r)
            if not runs:
                raise RuntimeError("AUTO-07p failed on every equilibrium branch"
                                   + (f": {errors[-1]}" if errors else ""))
            found = [q for b, _ in runs for q in b.points if q.type == 3]
            for x_h, R_h, x_w in hopf:
                if any(abs(q.R - R_h) <= 1e-4 * abs(R_h) and q.at_state(dict(enumerate(x_h))) for q in found):
                    continue
                self._start(d, (x_w, R_h * (1 - WINDOW)), p, amplitude_max, period_max_factor)
                local = run(_window_constants(n, R_h, thu), None, f"equilibria about {R_h:.6g}")
                if local is not None:
                    runs.append(local)
            continued: list[AutoPoint] = []
            cycle_runs = []  # (branch, its fort.8, its fort.2's settings)
            for branch, saved in runs:
                pic.equilibria.append(branch)
                for hb in [q for q in branch.points if q.type == 3]:
                    first = next((q for q in continued if _same_point(hb, q)), None)
                    if first is not None:
                        # The same Hopf point reached again from a branch point: its cycles are
                        # those continued from where it was first met.
                        pic.cycles += [(hb, b) for q, b in pic.cycles if q is first]
                        continue
                    continued.append(hb)
                    near = min(meshes, key=lambda r_: abs(r_ - hb.R)) if meshes else None
                    mesh = meshes[near] if near is not None and abs(near - hb.R) <= 1e-4 * abs(hb.R) else {}
                    thu_c = thu_cycles
                    if "scale" in mesh:
                        thu_c = _arclength_weights(mesh["scale"])
                    # CYCLE_DSMAX is a step in the arclength weighted by the family's size; without
                    # those weights the arclength is in the states' own units (by their size at the
                    # special points): UNSCALED_DSMAX. Either is set for up to five states, and is
                    # longer in a larger model as the own engine's is (at 18 states AUTO took 9600
                    # steps, 300 s, on a family it ends in 155 steps so).
                    dsmax = mesh.get("dsmax", CYCLE_DSMAX if "scale" in mesh else UNSCALED_DSMAX) * step_cap_scale(n)
                    how = {"thu": thu_c, "stop_at_hopf": True, "ntst": mesh.get("ntst", 50),
                           "period_stop": mesh.get("period_stop")}
                    r = run(constants(n, 2, hb.label, R_range, CYCLE_POINTS * max_points, 1e-3, dsmax, **how), saved,
                            f"cycles from the Hopf point at {hb.R:.6g}")
                    if r is not None:
                        pic.cycles.append((hb, r[0]))
                        cycle_runs.append((r[0], r[1], {**how, "dsmax": dsmax}))
            hopf_R = [q.R for b, _ in runs for q in b.points if q.type == 3]

            def clean(b: AutoBranch) -> AutoBranch:
                return demote_degenerate(cut_at_period(cut_at_hopf(b), period_max_factor), hopf_R)

            done = {id(b): clean(b) for _, b in pic.cycles}  # shared branches stay shared
            pic.cycles = [(hb, done[id(b)]) for hb, b in pic.cycles]
            # The switches, breadth first: at each branch's first period doublings and branch
            # points (not at its first point, where a switched run starts on its parent's).
            queue = [(done[id(b)], saved, how) for b, saved, how in cycle_runs]
            while queue and switches_per_branch:
                parent, saved, how = queue.pop(0)
                points = [q for q in parent.points[1:] if q.type in (6, 7)][:switches_per_branch]
                for q in points:
                    for ds in ((1e-3,) if q.type == 7 else (1e-3, -1e-3)):
                        if len(pic.cycle_branches()) + len(pic.switched) >= max_branches:
                            break
                        # A period doubling's family has twice the period: twice the mesh.
                        sw = {**how, "ntst": 2 * how["ntst"] if q.type == 7 else how["ntst"]}
                        r = run(constants(n, 2, q.label, R_range, CYCLE_POINTS * max_points, ds, sw["dsmax"],
                                          isw=-1, **{k: v for k, v in sw.items() if k != "dsmax"}), saved,
                                f"cycles switched at the {'PD' if q.type == 7 else 'BPC'} at {q.R:.6g}")
                        if r is not None:
                            b = clean(r[0])
                            pic.switched.append((q, b))
                            queue.append((b, r[1], sw))
            pic.errors = errors
            return pic
        finally:
            shutil.rmtree(d, ignore_errors=True)

    def hopf_curve(self, model: StateModel, p: np.ndarray, start: tuple[np.ndarray, float], R0: float, other: str,
                   other_range: tuple[float, float], R_range: tuple[float, float],
                   max_points: int = 400, x_hopf: np.ndarray | None = None) -> list[tuple[float, float]]:
        """AUTO's two-parameter continuation of the Hopf point nearest R0 in (R, ``other``), both
        directions: the (R, other) pairs of the curve (``x_hopf``: see :meth:`_hopf_label`)."""
        if self.reason:
            raise RuntimeError(self.reason)
        d = self._folder()
        try:
            n, hb = self._hopf_label(model, p, d, start, R0, R_range, x_hopf)
            shutil.copy(d / "fort.8", d / "start.8")
            k = _par_index(other, model.parameter_names)
            points = self._both_ways(d, lambda ds: constants(n, 1, hb.label, R_range, max_points, ds, 0.01, isw=2,
                                                             second=(k, other_range[0], other_range[1])))
            return [(q.R, q.values[f"PAR({k})"]) for q in points]
        finally:
            shutil.rmtree(d, ignore_errors=True)

    def fold_at(self, model: StateModel, p: np.ndarray, start: tuple[np.ndarray, float], R0: float,
                R_range: tuple[float, float], near_R: float, x_hopf: np.ndarray | None = None) -> AutoPoint:
        """AUTO's fold of cycles nearest ``near_R`` on the cycle branch from the Hopf point nearest
        R0, at the parameters ``p`` (a one-parameter run in R)."""
        if self.reason:
            raise RuntimeError(self.reason)
        d = self._folder()
        try:
            return self._fold_label(model, p, d, start, R0, R_range, near_R, x_hopf)[1]
        finally:
            shutil.rmtree(d, ignore_errors=True)

    def fold_curve(self, model: StateModel, p: np.ndarray, start: tuple[np.ndarray, float], R0: float, other: str,
                   other_range: tuple[float, float], R_range: tuple[float, float], near_R: float,
                   max_points: int = 120, x_hopf: np.ndarray | None = None) -> list[tuple[float, float, float]]:
        """AUTO's two-parameter continuation of the fold of cycles nearest ``near_R`` on the cycle
        branch from the Hopf point nearest R0, in (R, ``other``): (R, other, period) of the curve."""
        if self.reason:
            raise RuntimeError(self.reason)
        d = self._folder()
        try:
            n, lpc = self._fold_label(model, p, d, start, R0, R_range, near_R, x_hopf)
            k = _par_index(other, model.parameter_names)
            second = (k, other_range[0], other_range[1])
            # AUTO first generates the starting data of the fold's extended system and stops at
            # an EP label ("Generating starting data"); the continuation restarts from that label.
            shutil.copy(d / "fort.8", d / "fort.3")
            (d / "fort.2").write_text(constants(n, 2, lpc.label, R_range, 5, 1e-3, 0.05, isw=2, second=second))
            self._exec(d)
            ep = parse_fort7((d / "fort.7").read_text()).points[-1]
            shutil.copy(d / "fort.8", d / "start.8")
            points = self._both_ways(d, lambda ds: constants(n, 2, ep.label, R_range, max_points, ds, 0.5, isw=2,
                                                             second=second))
            return [(q.R, q.values[f"PAR({k})"], q.period) for q in [ep] + points]
        finally:
            shutil.rmtree(d, ignore_errors=True)

    def _fold_label(self, model: StateModel, p: np.ndarray, d: Path, start: tuple[np.ndarray, float], R0: float,
                    R_range: tuple[float, float], near_R: float, x_hopf: np.ndarray | None = None
                    ) -> tuple[int, AutoPoint]:
        """Compile, follow the cycles from the Hopf point nearest R0 and return (n, the fold of
        cycles nearest ``near_R``); its solution is in ``d/fort.8``."""
        n, hb = self._hopf_label(model, p, d, start, R0, R_range, x_hopf)
        shutil.copy(d / "fort.8", d / "fort.3")
        (d / "fort.2").write_text(constants(n, 2, hb.label, R_range, 800, 1e-3, 2.0, stop_at_hopf=True))
        self._exec(d)
        lpcs = [q for q in parse_fort7((d / "fort.7").read_text()).points if q.type == 5]
        if not lpcs:
            raise RuntimeError("AUTO-07p found no fold of cycles on the branch")
        return n, min(lpcs, key=lambda q: abs(q.R - near_R))

    def _both_ways(self, d: Path, fort2: Callable[[float], str]) -> list[AutoPoint]:
        """Restart from ``d/start.8`` in both directions (``fort2(ds)`` gives the constants) and
        return the points of both runs; a run AUTO fails is skipped."""
        points = []
        for ds in (1e-3, -1e-3):
            shutil.copy(d / "start.8", d / "fort.3")
            (d / "fort.2").write_text(fort2(ds))
            try:
                self._exec(d)
            except RuntimeError:
                continue
            points += parse_fort7((d / "fort.7").read_text()).points
        return points

    def _hopf_label(self, model: StateModel, p: np.ndarray, d: Path, start: tuple[np.ndarray, float], R0: float,
                    R_range: tuple[float, float], x_hopf: np.ndarray | None = None) -> tuple[int, AutoPoint]:
        """Compile, follow the equilibria from ``start`` and return (n, the Hopf point nearest R0);
        its solution is in ``d/fort.8``. ``x_hopf``: the equilibrium at R0, from which a Hopf
        point the run passes over is looked for again."""
        n = self._compile(model, d)
        self._start(d, start, p)
        (d / "fort.2").write_text(constants(n, 1, 0, R_range, 2000, 1e-3, 0.005))
        self._exec(d)
        hbs = [q for q in parse_fort7((d / "fort.7").read_text()).points if q.type == 3]
        if not any(abs(q.R - R0) <= 1e-4 * abs(R0) for q in hbs) and x_hopf is not None:
            # Passed over (see :meth:`picture`): looked for again in short steps about R0.
            self._start(d, (x_hopf, R0 * (1 - WINDOW)), p)
            (d / "fort.2").write_text(_window_constants(n, R0, None))
            self._exec(d)
            hbs = [q for q in parse_fort7((d / "fort.7").read_text()).points if q.type == 3]
        if not hbs:
            raise RuntimeError("AUTO-07p found no Hopf point to continue")
        hb = min(hbs, key=lambda q: abs(q.R - R0))
        if abs(hb.R - R0) > 1e-4 * abs(R0):
            # Another Hopf point's curve would be compared with this one's: no cross-check.
            raise RuntimeError(f"AUTO-07p found no Hopf point at R0 = {R0:.6g} (nearest {hb.R:.6g})")
        return n, hb
