"""AUTO-07p as a second engine: the same branches by collocation, driven through its Fortran core.

Debian's ``auto-07p`` 0.9.2 ships the compiled core (``/usr/lib/auto-07p/lib/*.o``); its
Python layer fails under numpy 2, so this module does what that layer would:

1. writes the equations file from the sympy model (right-hand side, exact Jacobian and
   R-derivative, by sympy's Fortran printer);
2. writes the constants file ``fort.2`` (AUTO's ``key= value`` form);
3. compiles it with gfortran and links it against the package's objects;
4. runs it: equilibria first (``IPS= 1``), then the cycles from each Hopf label
   (``IPS= 2``, restarting from ``fort.3``);
5. parses ``fort.7`` (one row per point; AUTO's manual, "Output files").

Parameters: ``PAR(1)`` is R; the others sit at ``PAR(30 + i)`` in
:data:`cutterdyn.symbols.PARAMETER_NAMES` order (``PAR(11)`` is AUTO's period), and
``PAR(20)``/``PAR(21)`` receive the maximum and minimum of ω1 over the solution (PVLS), and
``PAR(22)`` the amplitude less 5 % of the largest so far on the run (zero where a cycle
shrinks back onto an equilibrium).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping

import numpy as np
import sympy as sp

from ..model import StateModel, per_model
from ..symbols import PARAMETER_NAMES, param, symbol

__all__ = ["AUTO_LIB", "auto_available", "AutoPoint", "AutoBranch", "AutoPicture", "AutoRunner", "parse_fort7", "AUTO_TYPES"]

AUTO_LIB = Path(os.environ.get("CUTTERDYN_AUTO_LIB", "/usr/lib/auto-07p/lib"))

#: AUTO's type codes in fort.7 (its manual), by our special-point names.
AUTO_TYPES = {1: "BP", 2: "LP", 3: "HB", 5: "LPC", 6: "BPC", 7: "PD", 8: "NS", 9: "END", -4: "UZ", 4: "UZ"}
_LINK_OBJECTS = ("main.o", "ae.o", "auto_constants.o", "blas.o", "bvp.o", "compat.o", "equilibrium.o", "floquet.o",
                 "homcont.o", "interfaces.o", "io.o", "lapack.o", "maps.o", "mesh.o", "mpi.o", "optimization.o",
                 "parabolic.o", "periodic.o", "solvebv.o", "support.o", "timeint.o", "toolboxae.o", "toolboxbv.o")


def auto_available() -> str:
    """Empty when AUTO-07p and gfortran can be used; else the reason they cannot."""
    if shutil.which("gfortran") is None:
        return "gfortran is not installed (Debian package gfortran)"
    missing = [o for o in _LINK_OBJECTS if not (AUTO_LIB / o).exists()]
    if missing:
        return f"AUTO-07p is not installed (Debian package auto-07p): {AUTO_LIB}/{missing[0]} is missing"
    return ""


@dataclass
class AutoPoint:
    """One row of fort.7: its numbers by the column names of the header above it."""

    branch: int
    point: int
    type: int
    label: int
    values: dict
    stable: bool

    @property
    def R(self) -> float:
        return self.values["PAR(1)"]

    @property
    def amplitude_omega1(self) -> float:
        """Half the peak-to-peak of ω1 (PVLS's PAR(20) - PAR(21)); 0 on an equilibrium."""
        return 0.5 * (self.values["PAR(20)"] - self.values["PAR(21)"])

    @property
    def period(self) -> float:
        return self.values.get("PERIOD", float("nan"))

    def state(self) -> dict[int, float]:
        """The state components fort.7 prints for an equilibrium, by 0-based index (AUTO
        prints only the first few)."""
        return {int(k[2:-1]) - 1: v for k, v in self.values.items() if k.startswith("U(")}

    def at_state(self, x: Mapping[int, float], rel: float = 1e-3) -> bool:
        """Whether each state component fort.7 prints lies within ``rel`` of ``x``'s (by
        0-based index; relative, with 1 as the floor of the scale)."""
        return all(abs(v - x[i]) <= rel * (1.0 + abs(x[i])) for i, v in self.state().items() if i in x)


@dataclass
class AutoBranch:
    """The rows of one AUTO run."""

    points: list[AutoPoint] = field(default_factory=list)

    def special(self) -> list[AutoPoint]:
        return [p for p in self.points if p.type in AUTO_TYPES]


def parse_fort7(text: str) -> AutoBranch:
    """Parse fort.7: each data row (BR != 0) as BR, PT, TY, LAB and its numbers, named by the
    last header row (``0 PT TY LAB PAR(1) L2-NORM ...``; AUTO prints only the first few
    state columns, so the names are read, not assumed). A negative PT marks a stable solution."""
    out = AutoBranch()
    names: list[str] = []
    for line in text.splitlines():
        f = line.split()
        if not f:
            continue
        if f[0] == "0":
            if len(f) > 4 and f[1:4] == ["PT", "TY", "LAB"]:
                # Column names may hold one space ("MAX U(1)"): split on runs of 2+ spaces.
                import re

                names = re.split(r"\s{2,}", line.split("LAB", 1)[1].strip())
            continue
        try:
            br, pt, ty, lab = (int(v) for v in f[:4])
            vals = [float(v.replace("D", "E")) for v in f[4:]]
        except ValueError as e:
            raise ValueError(f"fort.7: unreadable row {line!r}") from e
        if not names or len(vals) != len(names):
            raise ValueError(f"fort.7: row with {len(vals)} numbers under a header of {len(names)}: {line!r}")
        out.points.append(AutoPoint(br, abs(pt), ty, lab, dict(zip(names, vals)), pt < 0))
    return out


def _same_point(a: AutoPoint, b: AutoPoint) -> bool:
    """Whether two special points are one point found on two runs: R within 1e-4 and every
    printed state component within 1e-3, relative. AUTO locates a point to EPSS (1e-6) in its
    own step measure; one Hopf point met on two runs differs by up to 5e-6 in R."""
    return abs(a.R - b.R) <= 1e-4 * abs(b.R) and a.at_state(b.state())


def _par_index(name: str, names: tuple[str, ...] = PARAMETER_NAMES) -> int:
    # R is AUTO's continuation parameter PAR(1); the others from PAR(30) on (NPAR= 50 holds
    # the paper's sixteen and up to four of a scenario's laws' own).
    return 1 if name == "R" else 30 + names.index(name)


def equations_file(model: StateModel) -> str:
    """The AUTO equations file (Fortran 90) of a model, with its exact Jacobian and dF/dR.

    The parameters, the starting R and the starting equilibrium are read from ``start.dat``
    (see :meth:`AutoRunner._start`), so one compiled file serves every branch, every gain
    and every scenario of the model."""
    n = len(model.states)
    names_p = model.parameter_names
    if 30 + len(names_p) > 49:
        raise ValueError(f"AUTO's PAR array (NPAR= 50) holds at most {49 - 30 - len(PARAMETER_NAMES) + 1} "
                         f"law parameters; this model has {len(names_p) - len(PARAMETER_NAMES)}")
    xs = {s: sp.Symbol(f"x_{i + 1}") for i, s in enumerate(model.states)}
    ps = {symbol(k): sp.Symbol(f"p_{_par_index(k, names_p)}") for k in names_p}
    rhs = [e.xreplace({**xs, **ps}) for e in model.rhs]
    X = [xs[s] for s in model.states]

    def fc(expr, target):
        return sp.fcode(expr, assign_to=target, standard=95, source_format="free", strict=False)

    names = [str(v) for v in X] + sorted({str(v) for v in ps.values()})
    decl = ", ".join(names[:8]) + "".join(f"\n  DOUBLE PRECISION :: {', '.join(names[k:k + 8])}"
                                          for k in range(8, len(names), 8))
    body = [f"  x_{i + 1} = U({i + 1})" for i in range(n)]
    body += [f"  p_{_par_index(k, names_p)} = PAR({_par_index(k, names_p)})" for k in names_p]
    body += [fc(e, f"F({i + 1})") for i, e in enumerate(rhs)]
    body.append("  IF (IJAC == 0) RETURN")
    body += [fc(rhs[i].diff(X[j]), f"DFDU({i + 1},{j + 1})") for i in range(n) for j in range(n)]
    body.append("  IF (IJAC == 1) RETURN")
    R = ps[param("R")]
    body += [fc(rhs[i].diff(R), f"DFDP({i + 1},1)") for i in range(n)]
    iw = model.state_names.index("omega1") + 1
    start = ["  OPEN(UNIT=77, FILE='start.dat', STATUS='OLD')",
             "  READ(77,*) " + ", ".join(f"PAR({_par_index(k, names_p)})" for k in names_p),
             "  READ(77,*) PAR(1)", "  READ(77,*) (U(i), i=1,NDIM)", "  CLOSE(77)"]
    return f"""! Generated by cutterdyn.bifurcation.auto from the sympy model ({model.variant}, {model.system}).
SUBROUTINE FUNC(NDIM,U,ICP,PAR,IJAC,F,DFDU,DFDP)
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM, ICP(*), IJAC
  DOUBLE PRECISION, INTENT(IN) :: U(NDIM), PAR(*)
  DOUBLE PRECISION, INTENT(OUT) :: F(NDIM)
  DOUBLE PRECISION, INTENT(INOUT) :: DFDU(NDIM,NDIM), DFDP(NDIM,*)
  DOUBLE PRECISION :: {decl}
{chr(10).join(body)}
END SUBROUTINE FUNC

SUBROUTINE STPNT(NDIM,U,PAR,T)
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM
  DOUBLE PRECISION, INTENT(INOUT) :: U(NDIM), PAR(*)
  DOUBLE PRECISION, INTENT(IN) :: T
  INTEGER :: i
{chr(10).join(start)}
END SUBROUTINE STPNT

SUBROUTINE PVLS(NDIM,U,PAR)
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM
  DOUBLE PRECISION, INTENT(IN) :: U(NDIM)
  DOUBLE PRECISION, INTENT(INOUT) :: PAR(*)
  DOUBLE PRECISION, EXTERNAL :: GETP
  DOUBLE PRECISION, SAVE :: PEAK = 0.0D0
  DOUBLE PRECISION :: AMP
  PAR(20) = GETP('MAX', {iw}, U)
  PAR(21) = GETP('MIN', {iw}, U)
  ! PAR(22) falls through zero where a cycle that grew shrinks below 5 % of its largest
  ! amplitude: the arrival at a Hopf point, where the shooting continuation also ends.
  AMP = 0.5D0 * (PAR(20) - PAR(21))
  PEAK = MAX(PEAK, AMP)
  IF (PEAK > 0.0D0) THEN
    PAR(22) = AMP - 0.05D0 * PEAK
  ELSE
    PAR(22) = 1.0D0
  END IF
END SUBROUTINE PVLS

SUBROUTINE BCND
END SUBROUTINE BCND

SUBROUTINE ICND
END SUBROUTINE ICND

SUBROUTINE FOPT
END SUBROUTINE FOPT
"""


#: Each model's equations file, written once per model object (every picture of a job keys
#: its executable by it).
_equations_source = per_model(equations_file)


def _fnum(v: float) -> str:
    return f"{float(v):.17e}".replace("e", "d")


def constants(ndim: int, ips: int, irs: int, R_range: tuple[float, float], nmx: int, ds: float, dsmax: float,
              isw: int = 1, thu: dict[int, float] | None = None, second: tuple[int, float, float] | None = None,
              stop_at_hopf: bool = False) -> str:
    """fort.2 in AUTO's ``key= value`` form (``isw= -1``: switch branches at a branch point;
    ``isw= 2`` with ``second`` = (PAR index, lo, hi): continue the special point in R and that
    parameter; ``thu``: weights of the states in the arclength, by 1-based index;
    ``stop_at_hopf``: a cycle branch stops where its cycle shrinks back onto an equilibrium,
    PVLS's PAR(22) = 0, as the shooting continuation's does; else AUTO follows a family that
    joins two Hopf points round and round to NMX)."""
    icp = [1, 20, 21] if ips == 1 else [1, 11, 20, 21]
    lo, hi = R_range
    stops = {1: [lo, hi]}
    if stop_at_hopf:
        icp, stops[22] = icp + [22], 0.0
    if second is not None:
        icp = [1, second[0]] + ([11] if ips == 2 else []) + [20, 21]
        stops[second[0]] = [second[1], second[2]]
    # NTST 50 mesh intervals of 4 collocation points: the folds agree with the shooting to
    # 1e-10 as with 100, in four fifths of the time (AUTO adapts the mesh along the orbit).
    return (f"NDIM= {ndim}, IPS= {ips}, IRS= {irs}, ILP= 1, ICP= {icp}, NTST= 50, NCOL= 4, IAD= 3, ISP= 2, "
            f"ISW= {isw}, IPLT= 0, NBC= 0, NINT= 0, NMX= {nmx}, RL0= {lo!r}, RL1= {hi!r}, A0= 0.0, A1= 1.0e+6, "
            f"NPR= 100000, MXBF= 0, IID= 0, ITMX= 8, ITNW= 7, NWTN= 3, JAC= 1, EPSL= 1e-08, EPSU= 1e-08, "
            f"EPSS= 1e-06, DS= {ds!r}, DSMIN= 1e-07, DSMAX= {dsmax!r}, IADS= 1, NPAR= 50, "
            f"THL= {{11: 0.0, 20: 0.0, 21: 0.0, 22: 0.0}}, THU= {thu or {}}, UZSTOP= {stops}\n")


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
                state_scale: np.ndarray | None = None) -> "AutoPicture":
        """Equilibrium branches from each start (equilibrium, R, direction of R), the branches
        switched onto at their branch points (both directions), and the cycle branch from every
        Hopf point on any of them. ``state_scale``: the size of each state along the branches,
        so that AUTO's arclength steps R as finely on a branch of large currents as near zero."""
        if self.reason:
            raise RuntimeError(self.reason)
        d = self._folder()
        try:
            n = self._compile(model, d)
            pic = AutoPicture()
            counter = iter(range(10**6))

            def run(text: str, restart: Path | None) -> tuple[AutoBranch, Path] | None:
                (d / "fort.2").write_text(text)
                if restart is not None:
                    shutil.copy(restart, d / "fort.3")
                try:
                    self._run(["./eqs.exe"], d)
                except RuntimeError:
                    return None
                keep = d / f"run{next(counter)}.8"
                shutil.copy(d / "fort.8", keep)
                return parse_fort7((d / "fort.7").read_text()), keep

            thu = None
            if state_scale is not None:
                thu = {i + 1: float(1.0 / max(1.0, abs(v)) ** 2) for i, v in enumerate(state_scale)}
            runs = []
            for x0, R0, direction in starts:
                self._start(d, (x0, R0), p)
                first = run(constants(n, 1, 0, R_range, max_points, 1e-3 * (1 if direction >= 0 else -1), 0.005,
                                      thu=thu), None)
                if first is None:
                    continue
                runs.append(first)
                for bp in [q for q in first[0].points if q.type == 1]:
                    for ds in (1e-3, -1e-3):
                        r = run(constants(n, 1, bp.label, R_range, max_points, ds, 0.005, isw=-1, thu=thu), first[1])
                        if r is not None:
                            runs.append(r)
            if not runs:
                raise RuntimeError("AUTO-07p failed on every equilibrium branch")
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
                    r = run(constants(n, 2, hb.label, R_range, max_points, 1e-3, 2.0, stop_at_hopf=True), saved)
                    if r is not None:
                        pic.cycles[hb.R] = r[0]
            return pic
        finally:
            shutil.rmtree(d, ignore_errors=True)

    def hopf_curve(self, model: StateModel, p: np.ndarray, start: tuple[np.ndarray, float], R0: float, other: str,
                   other_range: tuple[float, float], R_range: tuple[float, float],
                   max_points: int = 400) -> list[tuple[float, float]]:
        """AUTO's two-parameter continuation of the Hopf point nearest R0 in (R, ``other``), both
        directions: the (R, other) pairs of the curve."""
        if self.reason:
            raise RuntimeError(self.reason)
        d = self._folder()
        try:
            n, hb = self._hopf_label(model, p, d, start, R0, R_range)
            shutil.copy(d / "fort.8", d / "start.8")
            k = _par_index(other, model.parameter_names)
            points = self._both_ways(d, lambda ds: constants(n, 1, hb.label, R_range, max_points, ds, 0.01, isw=2,
                                                             second=(k, other_range[0], other_range[1])))
            return [(q.R, q.values[f"PAR({k})"]) for q in points]
        finally:
            shutil.rmtree(d, ignore_errors=True)

    def fold_curve(self, model: StateModel, p: np.ndarray, start: tuple[np.ndarray, float], R0: float, other: str,
                   other_range: tuple[float, float], R_range: tuple[float, float], near_R: float,
                   max_points: int = 120) -> list[tuple[float, float, float]]:
        """AUTO's two-parameter continuation of the fold of cycles nearest ``near_R`` on the cycle
        branch from the Hopf point nearest R0, in (R, ``other``): (R, other, period) of the curve."""
        if self.reason:
            raise RuntimeError(self.reason)
        d = self._folder()
        try:
            n, hb = self._hopf_label(model, p, d, start, R0, R_range)
            shutil.copy(d / "fort.8", d / "fort.3")
            (d / "fort.2").write_text(constants(n, 2, hb.label, R_range, 800, 1e-3, 2.0, stop_at_hopf=True))
            self._run(["./eqs.exe"], d)
            lpcs = [q for q in parse_fort7((d / "fort.7").read_text()).points if q.type == 5]
            if not lpcs:
                raise RuntimeError("AUTO-07p found no fold of cycles on the branch")
            lpc = min(lpcs, key=lambda q: abs(q.R - near_R))
            k = _par_index(other, model.parameter_names)
            second = (k, other_range[0], other_range[1])
            # AUTO first generates the starting data of the fold's extended system and stops at
            # an EP label ("Generating starting data"); the continuation restarts from that label.
            shutil.copy(d / "fort.8", d / "fort.3")
            (d / "fort.2").write_text(constants(n, 2, lpc.label, R_range, 5, 1e-3, 0.05, isw=2, second=second))
            self._run(["./eqs.exe"], d)
            ep = parse_fort7((d / "fort.7").read_text()).points[-1]
            shutil.copy(d / "fort.8", d / "start.8")
            points = self._both_ways(d, lambda ds: constants(n, 2, ep.label, R_range, max_points, ds, 0.5, isw=2,
                                                             second=second))
            return [(q.R, q.values[f"PAR({k})"], q.period) for q in [ep] + points]
        finally:
            shutil.rmtree(d, ignore_errors=True)

    def _both_ways(self, d: Path, fort2: Callable[[float], str]) -> list[AutoPoint]:
        """Restart from ``d/start.8`` in both directions (``fort2(ds)`` gives the constants) and
        return the points of both runs; a run AUTO fails is skipped."""
        points = []
        for ds in (1e-3, -1e-3):
            shutil.copy(d / "start.8", d / "fort.3")
            (d / "fort.2").write_text(fort2(ds))
            try:
                self._run(["./eqs.exe"], d)
            except RuntimeError:
                continue
            points += parse_fort7((d / "fort.7").read_text()).points
        return points

    def _hopf_label(self, model: StateModel, p: np.ndarray, d: Path, start: tuple[np.ndarray, float], R0: float,
                    R_range: tuple[float, float]) -> tuple[int, AutoPoint]:
        """Compile, follow the equilibria from ``start`` and return (n, the Hopf point nearest R0);
        its solution is in ``d/fort.8``."""
        n = self._compile(model, d)
        self._start(d, start, p)
        (d / "fort.2").write_text(constants(n, 1, 0, R_range, 2000, 1e-3, 0.005))
        self._run(["./eqs.exe"], d)
        hbs = [q for q in parse_fort7((d / "fort.7").read_text()).points if q.type == 3]
        if not hbs:
            raise RuntimeError("AUTO-07p found no Hopf point to continue")
        hb = min(hbs, key=lambda q: abs(q.R - R0))
        if abs(hb.R - R0) > 1e-4 * abs(R0):
            # Another Hopf point's curve would be compared with this one's: no cross-check.
            raise RuntimeError(f"AUTO-07p found no Hopf point at R0 = {R0:.6g} (nearest {hb.R:.6g})")
        return n, hb

    def _compile(self, model: StateModel, d: Path) -> int:
        """Put the model's AUTO executable in ``d`` as ``eqs.exe``; the state dimension.

        The executable holds no parameter value, so it is compiled once per model and kept in
        the kernel cache (:func:`cutterdyn.batch.cache_dir`), named by the hash of its source
        and of the compile and link commands: every later picture, gain, scenario and job of
        the same model copies it."""
        from ..batch import cache_dir

        source = _equations_source(model)
        compile_cmd = ["gfortran", "-O2", "-ffree-line-length-none", "-c", "eqs.f90"]
        link_cmd = ["gfortran", "-fopenmp", "-o", "eqs.exe", "eqs.o"] + [str(AUTO_LIB / o) for o in _LINK_OBJECTS]
        digest = hashlib.sha256("\n".join([source, *compile_cmd, *link_cmd]).encode()).hexdigest()[:20]
        cached = cache_dir() / f"auto_{digest}.exe"
        if cached.exists():
            shutil.copy2(cached, d / "eqs.exe")
            return len(model.states)
        (d / "eqs.f90").write_text(source)
        self._run(compile_cmd, d)
        self._run(link_cmd, d)
        # Copied under a private name and renamed: two jobs compiling the same model at once
        # both leave a whole executable.
        tmp = cached.with_name(f"{cached.name}.{os.getpid()}.tmp")
        shutil.copy2(d / "eqs.exe", tmp)
        os.replace(tmp, cached)
        return len(model.states)

    @staticmethod
    def _start(d: Path, start: tuple[np.ndarray, float], p: np.ndarray) -> None:
        """``start.dat`` for STPNT: the parameters (in the model's order), the starting R and
        the starting equilibrium."""
        x0, R0 = start
        (d / "start.dat").write_text(" ".join(_fnum(v) for v in p) + "\n" + f"{float(R0)!r}\n"
                                     + " ".join(repr(float(v)) for v in x0) + "\n")

    def _run(self, cmd: list[str], cwd: Path) -> None:
        # One OpenMP thread: a job holds one of Snakemake's cores, and on a system this small
        # AUTO's threads cost more CPU than they save (one scenario's cycle runs: 13.5
        # CPU-seconds in 6.9 s on two threads, 11.0 s on one).
        env = {**os.environ, "OMP_NUM_THREADS": "1"}
        try:
            r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=self.timeout, env=env)
        except subprocess.TimeoutExpired as e:
            raise RuntimeError(f"{cmd[0]} timed out after {self.timeout:g} s") from e
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd[:2])} failed: {(r.stderr or r.stdout).strip()[-400:]}")
