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

import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np

from ...model.state_model import StateModel
from .fort7 import AutoBranch, AutoPoint, _same_point, parse_fort7
from .fortran import _LINK_OBJECTS, AUTO_LIB, _equations_source, _fnum, _par_index, auto_available, constants

__all__ = ["AutoPicture", "AutoRunner", "AutoExecError", "WINDOW"]


class AutoExecError(RuntimeError):
    """The AUTO-07p executable could not be started (damaged): compiled again once."""


def _file_digest(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()

#: The largest step of a cycle run, in AUTO's arclength of states weighted by their size on the
#: family (``meshes``' scale): about 50 steps across a family where convergence is easy.
CYCLE_DSMAX = 0.02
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


@dataclass
class AutoPicture:
    """What one :meth:`AutoRunner.picture` computes."""

    equilibria: list[AutoBranch] = field(default_factory=list)   # the first is through the start
    cycles: dict[float, AutoBranch] = field(default_factory=dict)  # by the R of their Hopf point

    def cycles_from(self, R: float, rel: float = 1e-6) -> AutoBranch | None:
        """The cycle branch from the Hopf point at R (within ``rel``), or None."""
        k = min(self.cycles, key=lambda r: abs(r - R)) if self.cycles else None
        return self.cycles[k] if k is not None and abs(k - R) <= rel * abs(R) else None

    def points(self, *types: int) -> list[AutoPoint]:
        """The special points of the given AUTO type codes on every equilibrium branch."""
        return [q for b in self.equilibria for q in b.points if q.type in types]


class AutoRunner:
    """Compile a model's equations once, then run equilibrium and cycle continuations in R.

    Parameters
    ----------
    workdir : path, optional
        Where the equations, executable and fort.* files go (default: a fresh temporary folder).
    timeout : float
        Seconds one AUTO run may take.
    """

    def __init__(self, workdir: str | Path | None = None, timeout: float = 120.0):
        self.reason = auto_available()
        self.workdir = Path(workdir) if workdir else None
        self.timeout = timeout

    def _folder(self) -> Path:
        d = Path(tempfile.mkdtemp(prefix="cutterdyn-auto-", dir=self.workdir))
        return d

    def picture(self, model: StateModel, p: np.ndarray, starts: list[tuple[np.ndarray, float, float]],
                R_range: tuple[float, float], max_points: int = 800,
                state_scale: np.ndarray | None = None, amplitude_max: float = np.inf,
                hopf: Sequence[tuple[np.ndarray, float]] = (), meshes: Mapping[float, Mapping] | None = None,
                step: float = 1.0) -> "AutoPicture":
        """Equilibrium branches from each start (equilibrium, R, direction of R), the branches
        switched onto at their branch points (both directions), and the cycle branch from every
        Hopf point on any of them. ``state_scale``: the size of each state along the branches,
        so that AUTO's arclength steps R as finely on a branch of large currents as near zero;
        ``amplitude_max``: a cycle branch stops where a state's amplitude passes it.

        ``hopf``: Hopf points found by the other engine, (equilibrium, R). One AUTO's runs pass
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

            def run(text: str, restart: Path | None) -> tuple[AutoBranch, Path] | None:
                (d / "fort.2").write_text(text)
                if restart is not None:
                    shutil.copy(restart, d / "fort.3")
                try:
                    self._exec(d)
                except RuntimeError as exc:
                    errors.append(str(exc))
                    return None
                keep = d / f"run{next(counter)}.8"
                shutil.copy(d / "fort.8", keep)
                return parse_fort7((d / "fort.7").read_text()), keep

            thu = None
            if state_scale is not None:
                thu = _arclength_weights(state_scale)
            runs = []
            for x0, R0, direction in starts:
                self._start(d, (x0, R0), p, amplitude_max)
                first = run(constants(n, 1, 0, R_range, max_points, 1e-3 * step * (1 if direction >= 0 else -1),
                                      0.005 * step, thu=thu), None)
                if first is None:
                    continue
                runs.append(first)
                for bp in [q for q in first[0].points if q.type == 1]:
                    for ds in (1e-3 * step, -1e-3 * step):
                        r = run(constants(n, 1, bp.label, R_range, max_points, ds, 0.005 * step, isw=-1, thu=thu),
                                first[1])
                        if r is not None:
                            runs.append(r)
            if not runs:
                raise RuntimeError("AUTO-07p failed on every equilibrium branch"
                                   + (f": {errors[-1]}" if errors else ""))
            found = [q for b, _ in runs for q in b.points if q.type == 3]
            for x_h, R_h in hopf:
                if any(abs(q.R - R_h) <= 1e-4 * abs(R_h) and q.at_state(dict(enumerate(x_h))) for q in found):
                    continue
                self._start(d, (x_h, R_h * (1 - WINDOW)), p, amplitude_max)
                local = run(_window_constants(n, R_h, thu), None)
                if local is not None:
                    runs.append(local)
            continued: list[AutoPoint] = []
            for branch, saved in runs:
                pic.equilibria.append(branch)
                for hb in [q for q in branch.points if q.type == 3]:
                    first = next((q for q in continued if _same_point(hb, q)), None)
                    if first is not None:
                        # The same Hopf point reached again from a branch point: its cycles are
                        # those continued from where it was first met.
                        if first.R in pic.cycles:
                            pic.cycles[hb.R] = pic.cycles[first.R]
                        continue
                    continued.append(hb)
                    near = min(meshes, key=lambda r_: abs(r_ - hb.R)) if meshes else None
                    mesh = meshes[near] if near is not None and abs(near - hb.R) <= 1e-4 * abs(hb.R) else {}
                    thu_c = thu
                    if "scale" in mesh:
                        thu_c = _arclength_weights(mesh["scale"])
                    # CYCLE_DSMAX is a step in the arclength weighted by the family's size; without
                    # those weights the arclength is in the states' own units: 0.005.
                    dsmax = mesh.get("dsmax", CYCLE_DSMAX if "scale" in mesh else 0.005)
                    r = run(constants(n, 2, hb.label, R_range, 4 * max_points, 1e-3, dsmax, thu=thu_c,
                                      stop_at_hopf=True, ntst=mesh.get("ntst", 50),
                                      period_stop=mesh.get("period_stop")), saved)
                    if r is not None:
                        pic.cycles[hb.R] = r[0]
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

    def _compile(self, model: StateModel, d: Path, fresh: bool = False) -> int:
        """Put the model's AUTO executable in ``d`` as ``eqs.exe``; the state dimension.

        The executable holds no parameter value, so it is compiled once per model and kept in
        the kernel cache (:func:`cutterdyn.simulation.kernels.compiled.cache_dir`), named by the hash of its source
        and of the compile and link commands: every later picture, gain, scenario and job of
        the same model copies it, after checking it against its checksum sidecar (one that
        does not match, or ``fresh``, is compiled again). The source stays in ``d`` beside it
        (``eqs.f90``), from which :meth:`_exec` compiles a copy that cannot start."""
        (d / "eqs.f90").write_text(_equations_source(model))
        self._build(d, fresh)
        return len(model.states)

    def _build(self, d: Path, fresh: bool = False) -> None:
        """``d/eqs.exe`` from ``d/eqs.f90``: the cached executable of that source, or compiled
        and linked (and cached, with its checksum) where there is none, it is damaged, or ``fresh``."""
        from ...simulation.kernels.compiled import cache_dir

        source = (d / "eqs.f90").read_text()
        compile_cmd = ["gfortran", "-O2", "-ffree-line-length-none", "-c", "eqs.f90"]
        link_cmd = ["gfortran", "-fopenmp", "-o", "eqs.exe", "eqs.o"] + [str(AUTO_LIB / o) for o in _LINK_OBJECTS]
        digest = hashlib.sha256("\n".join([source, *compile_cmd, *link_cmd]).encode()).hexdigest()[:20]
        cached = cache_dir() / f"auto_{digest}.exe"
        sidecar = cached.with_name(cached.name + ".sha256")
        if cached.exists() and not fresh:
            if sidecar.exists() and sidecar.read_text().strip() == _file_digest(cached):
                shutil.copy2(cached, d / "eqs.exe")
                return
            print(f"warning: kernel cache: the AUTO-07p executable {cached.name} does not match its checksum "
                  f"({'missing' if not sidecar.exists() else 'differs'}); compiling it afresh", file=sys.stderr)
        self._run(compile_cmd, d)
        self._run(link_cmd, d)
        # Copied under a private name and renamed, the checksum first: two jobs compiling the
        # same model at once both leave a whole executable, and a reader never sees one
        # without its checksum.
        for target, write in ((sidecar, lambda t: t.write_text(_file_digest(d / "eqs.exe") + "\n")),
                              (cached, lambda t: shutil.copy2(d / "eqs.exe", t))):
            tmp = target.with_name(f"{target.name}.{os.getpid()}.tmp")
            write(tmp)
            os.replace(tmp, target)

    def _exec(self, d: Path) -> None:
        """Run ``d/eqs.exe``; one that cannot even start (a damaged cached copy) is compiled
        afresh, with a warning, and run again. A run that writes no ``fort.7`` and ``fort.8``
        (a previous run's are removed first) is an error."""
        for f in ("fort.7", "fort.8"):
            (d / f).unlink(missing_ok=True)
        try:
            self._run(["./eqs.exe"], d)
        except AutoExecError as exc:
            print(f"warning: kernel cache: {exc}; compiling the AUTO-07p executable afresh", file=sys.stderr)
            self._build(d, fresh=True)
            self._run(["./eqs.exe"], d)
        if not (d / "fort.7").exists() or not (d / "fort.8").exists():
            raise RuntimeError("AUTO-07p exited without writing its output (fort.7, fort.8)")

    @staticmethod
    def _start(d: Path, start: tuple[np.ndarray, float], p: np.ndarray, amplitude_max: float = np.inf) -> None:
        """``start.dat`` for STPNT: the parameters (in the model's order), the starting R, the
        starting equilibrium and the cycles' amplitude bound (PAR(24))."""
        x0, R0 = start
        (d / "start.dat").write_text(" ".join(_fnum(v) for v in p) + "\n" + f"{float(R0)!r}\n"
                                     + " ".join(repr(float(v)) for v in x0) + "\n"
                                     + _fnum(min(float(amplitude_max), 1e300)) + "\n")

    def _run(self, cmd: list[str], cwd: Path) -> None:
        # One OpenMP thread: a job holds one of Snakemake's cores, and on a system this small
        # AUTO's threads cost more CPU than they save (one scenario's cycle runs: 13.5
        # CPU-seconds in 6.9 s on two threads, 11.0 s on one).
        env = {**os.environ, "OMP_NUM_THREADS": "1"}
        try:
            r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=self.timeout, env=env)
        except subprocess.TimeoutExpired as e:
            raise RuntimeError(f"{cmd[0]} timed out after {self.timeout:g} s") from e
        except OSError as e:  # not an executable at all (a truncated file: "Exec format error")
            raise AutoExecError(f"{cmd[0]} cannot be run: {e.strerror or e}") from e
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd[:2])} failed: {(r.stderr or r.stdout).strip()[-400:]}")
