"""AUTO-07p's input, generated: the equations file (Fortran 90, from the sympy model, with the
exact Jacobian and dF/dR by sympy's Fortran printer) and the constants file ``fort.2`` (AUTO's
``key= value`` form); and whether the Debian package's objects and gfortran are there to link.

Parameters: ``PAR(1)`` is the continuation parameter, a model's first (R for the paper's); the
others sit at ``PAR(30 + i)`` in the model's parameter order (``PAR(11)`` is AUTO's period), and
``PAR(20)``/``PAR(21)`` receive the maximum and minimum of the measured state (ω1 for the paper's
model) over the solution (PVLS), ``PAR(22)`` the amplitude less the fraction
:data:`cutterdyn.bifurcation.cycles.SHRUNK` of the largest so far on the run (zero where a cycle
shrinks back onto an equilibrium), ``PAR(23)`` the amplitude bound ``PAR(24)`` (read by
STPNT) less the largest state amplitude (zero where a cycle passes the bound), ``PAR(25)`` the
orbit's first Fourier coefficient, signed (zero where a step passes through a Hopf point) and ``PAR(26)`` the
period bound, ``PAR(27)`` (read by STPNT) times the Hopf period ``PAR(28)``, less the period.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np
import sympy as sp

from ...model.state_model import CONFIGURED, StateModel, per_model
from ..cycles import SHRUNK
from ...model.symbols import PARAMETER_NAMES, symbol

__all__ = ["AUTO_LIB", "auto_available", "equations_file", "constants", "mesh_intervals"]


AUTO_LIB = Path(os.environ.get("CUTTERDYN_AUTO_LIB", "/usr/lib/auto-07p/lib"))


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


def _par_index(name: str, names: tuple[str, ...] = PARAMETER_NAMES) -> int:
    # The continuation parameter, a model's first (R), is AUTO's PAR(1); the others from PAR(31)
    # on (NPAR= 50 holds the paper's sixteen and up to four of a scenario's laws' own).
    i = names.index(name)
    return 1 if i == 0 else 30 + i


def equations_file(model: StateModel) -> str:
    """The AUTO equations file (Fortran 90) of a model, with its exact Jacobian and dF/dR.

    The parameters, the starting R and the starting equilibrium are read from ``start.dat``
    (see :meth:`AutoRunner._start`), so one compiled file serves every branch, every gain
    and every scenario of the model."""
    n = len(model.states)
    names_p = model.parameter_names
    if 30 + len(names_p) > 49:
        if model.system == CONFIGURED:
            raise ValueError(f"AUTO's PAR array (NPAR= 50) holds at most 20 parameters; this model has {len(names_p)}")
        raise ValueError(f"AUTO's PAR array (NPAR= 50) holds at most {49 - 30 - len(PARAMETER_NAMES) + 1} "
                         f"law parameters; this model has {len(names_p) - len(PARAMETER_NAMES)}")
    xs = {s: sp.Symbol(f"x_{i + 1}") for i, s in enumerate(model.states)}
    ps = {symbol(k): sp.Symbol(f"p_{_par_index(k, names_p)}") for k in names_p}
    rhs = [e.xreplace({**xs, **ps}) for e in model.rhs]
    X = [xs[s] for s in model.states]

    def fc(expr, target):
        # Constants (pi, E, ...) as their values: fcode prints them as names it declares nowhere.
        expr = expr.xreplace({c: sp.Float(c.evalf(20), 20) for c in expr.atoms(sp.NumberSymbol)})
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
    R = ps[model.parameters[0]]  # the continuation parameter
    body += [fc(rhs[i].diff(R), f"DFDP({i + 1},1)") for i in range(n)]
    iw = model.measured_index + 1
    start = ["  OPEN(UNIT=77, FILE='start.dat', STATUS='OLD')",
             "  READ(77,*) " + ", ".join(f"PAR({_par_index(k, names_p)})" for k in names_p),
             "  READ(77,*) PAR(1)", "  READ(77,*) (U(i), i=1,NDIM)", "  READ(77,*) PAR(24)", "  READ(77,*) PAR(27)",
             "  CLOSE(77)"]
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
  ! The whole solution (AUTO's UPS): NDIM values at each of the NTST*NCOL+1 points of a cycle.
  DOUBLE PRECISION, INTENT(IN) :: U(NDIM,0:*)
  DOUBLE PRECISION, INTENT(INOUT) :: PAR(*)
  DOUBLE PRECISION, EXTERNAL :: GETP
  DOUBLE PRECISION, PARAMETER :: TWOPI = 6.283185307179586D0
  DOUBLE PRECISION, SAVE :: PEAK = 0.0D0, DR({n}) = 0.0D0, DI({n}) = 0.0D0
  DOUBLE PRECISION :: AMP, BIG, CR({n}), CI({n}), S, VN, DT, T, W(0:16)
  INTEGER :: i, j, k, m, NT, NC
  PAR(20) = GETP('MAX', {iw}, U)
  PAR(21) = GETP('MIN', {iw}, U)
  ! PAR(22) falls through zero where a cycle that grew shrinks below {_fnum(SHRUNK)} of its largest
  ! amplitude: the arrival at a Hopf point, where the shooting continuation also ends.
  AMP = 0.5D0 * (PAR(20) - PAR(21))
  PEAK = MAX(PEAK, AMP)
  IF (PEAK > 0.0D0) THEN
    PAR(22) = AMP - {_fnum(SHRUNK)} * PEAK
  ELSE
    PAR(22) = 1.0D0
  END IF
  ! PAR(23) falls through zero where the largest state amplitude passes the bound PAR(24),
  ! as the shooting continuation's amplitude bound does.
  BIG = 0.0D0
  DO i = 1, NDIM
    BIG = MAX(BIG, 0.5D0 * (GETP('MAX', i, U) - GETP('MIN', i, U)))
  END DO
  PAR(23) = PAR(24) - BIG
  ! PAR(25): the orbit's first Fourier coefficient along the last one met with a positive sign.
  ! AUTO's steps may pass through a Hopf point before the amplitude falls to the fraction above
  ! (abc: to 4 per cent of its largest), and there the coefficient changes sign (the phase
  ! condition holds the orbit's phase); elsewhere it turns slowly from step to step.
  PAR(25) = 1.0D0
  IF (GETP('DTM', 1, U) > 0.0D0) THEN
    NT = NINT(GETP('NTS', 1, U))
    NC = NINT(GETP('NCO', 1, U))
    DO k = 0, NC
      W(k) = GETP('WIN', k, U)
    END DO
    CR = 0.0D0
    CI = 0.0D0
    T = 0.0D0
    m = 0
    DO j = 1, NT
      DT = GETP('DTM', j, U)
      DO k = 0, NC
        CR = CR + DT * W(k) * U(:, m + k) * COS(TWOPI * (T + k * DT / NC))
        CI = CI - DT * W(k) * U(:, m + k) * SIN(TWOPI * (T + k * DT / NC))
      END DO
      T = T + DT
      m = m + NC
    END DO
    VN = SQRT(SUM(CR * CR + CI * CI))
    IF (SUM(DR * DR + DI * DI) == 0.0D0) THEN
      S = VN
    ELSE
      S = SUM(CR * DR + CI * DI)
    END IF
    IF (S > 0.0D0 .AND. VN > 0.0D0) THEN
      DR = CR / VN
      DI = CI / VN
    END IF
    PAR(25) = S
  END IF
  ! PAR(26) falls through zero where the period passes PAR(27) times PAR(28), the first period
  ! of the first cycle run (the Hopf period; a run switched onto at a period doubling or branch
  ! point keeps its parent's, restarted with its PAR array), the own engine's period bound.
  IF (PAR(28) == 0.0D0 .AND. PAR(11) > 0.0D0 .AND. GETP('DTM', 1, U) > 0.0D0) PAR(28) = PAR(11)
  IF (PAR(28) > 0.0D0) THEN
    PAR(26) = PAR(27) * PAR(28) - PAR(11)
  ELSE
    PAR(26) = 1.0D0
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


#: AUTO's relative tolerance in locating a special point, in its own step measure. On equilibria
#: 1e-8: every HB, LP and BP then agrees with ours to 4e-9 in R (at 1e-6, to 8e-7), at no
#: measurable cost. On cycles 1e-6: 1e-8 there made the runs three times longer, and 1e-10
#: five, without moving a located point by more than 1e-8.
EPSS = {1: 1e-8, 2: 1e-6}


def constants(ndim: int, ips: int, irs: int, R_range: tuple[float, float], nmx: int, ds: float, dsmax: float,
              isw: int = 1, thu: dict[int, float] | None = None, second: tuple[int, float, float] | None = None,
              stop_at_hopf: bool = False, ntst: int = 50, period_stop: float | None = None,
              norm_max: float = 1.0e6) -> str:
    """fort.2 in AUTO's ``key= value`` form (``isw= -1``: switch branches at a branch point;
    ``isw= 2`` with ``second`` = (PAR index, lo, hi): continue the special point in R and that
    parameter; ``thu``: weights of the states in the arclength, by 1-based index;
    ``ntst``: the mesh intervals of a cycle; ``period_stop``: a cycle branch stops at that
    period (PAR(11)); ``stop_at_hopf``: a cycle branch stops where its cycle shrinks back onto an equilibrium,
    PVLS's PAR(22) = 0, or where its amplitude passes the bound, PAR(23) = 0, as the shooting
    continuation's does, or where it passes through a Hopf point, PAR(25) = 0, or its period
    passes the bound, PAR(26) = 0; else AUTO follows a family that joins two Hopf points round
    and round to NMX); ``norm_max``: a branch stops where the solution's L2 norm passes it (A1)."""
    icp = [1, 20, 21] if ips == 1 else [1, 11, 20, 21]
    lo, hi = R_range
    stops = {1: [lo, hi]}
    if stop_at_hopf:
        icp, stops[22], stops[23] = icp + [22, 23], 0.0, 0.0
        if ips == 2:
            icp, stops[25], stops[26] = icp + [25, 26, 28], 0.0, 0.0
    if period_stop is not None:
        stops[11] = [float(period_stop)]
    if second is not None:
        icp = [1, second[0]] + ([11] if ips == 2 else []) + [20, 21]
        stops[second[0]] = [second[1], second[2]]
    # NTST 50 mesh intervals of 4 collocation points by default: on the paper's cycles the folds
    # agree with the shooting to 1e-10 as with 100, in four fifths of the time (AUTO adapts the
    # mesh along the orbit); slow cycles with fast stretches get more (:func:`mesh_intervals`).
    return (f"NDIM= {ndim}, IPS= {ips}, IRS= {irs}, ILP= 1, ICP= {icp}, NTST= {int(ntst)}, NCOL= 4, IAD= 3, ISP= 2, "
            f"ISW= {isw}, IPLT= 0, NBC= 0, NINT= 0, NMX= {nmx}, RL0= {lo!r}, RL1= {hi!r}, A0= 0.0, A1= {float(norm_max)!r}, "
            f"NPR= 100000, MXBF= 0, IID= 0, ITMX= 8, ITNW= 7, NWTN= 3, JAC= 1, EPSL= 1e-08, EPSU= 1e-08, "
            f"EPSS= {EPSS[ips]!r}, DS= {ds!r}, DSMIN= 1e-07, DSMAX= {dsmax!r}, IADS= 1, NPAR= 50, "
            f"THL= {{11: 0.0, 20: 0.0, 21: 0.0, 22: 0.0, 23: 0.0, 25: 0.0, 26: 0.0, 28: 0.0}}, THU= {thu or {}}, UZSTOP= {stops}\n")


def mesh_intervals(rate_times_period: float, stiffness: float = 0.0, least: int = 50, most: int = 1600) -> int:
    """NTST for a cycle from two measures, within [``least``, ``most``]:

    - ``rate_times_period``: the fastest relative rate of change over the orbit, max of
      |f_i| / A_i (A_i the state's amplitude), times the period; 3 intervals per unit (a
      sinusoid has 2π; the paper's cycles, up to 18, agree with the shooting to 1e-10 at 50);
    - ``stiffness``: the period times the largest |eigenvalue| of the Jacobian on the orbit;
      10 sqrt of it. A slow cycle of a stiff system needs many more intervals than its rates say:
      on the PI example's cycles of period 220–490 (stiffness about 10^4) AUTO's torus point
      moved by 1e-4 from 400 to 800 intervals and by 2e-8 from 800 to 1600.
    """
    want = max(3.0 * rate_times_period, 10.0 * np.sqrt(max(stiffness, 0.0)))
    return int(np.clip(np.ceil(want), least, most))
