"""AUTO-07p's executable for one model: its equations compiled and linked against the Debian
package's objects once per model into the kernel cache (checked against a checksum sidecar), a run
in a working folder (``fort.2`` in, ``fort.7`` and ``fort.8`` out) with its timeout, and the
starting point file the equations' STPNT reads.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from ...model.state_model import StateModel
from .fortran import _LINK_OBJECTS, AUTO_LIB, _equations_source, _fnum, auto_available

__all__ = ["AutoExecError", "AutoExecutable"]


class AutoExecError(RuntimeError):
    """The AUTO-07p executable could not be started (damaged): compiled again once."""


def _file_digest(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


class AutoExecutable:
    """A model's AUTO-07p executable in working folders (base of :class:`AutoRunner`).

    Parameters
    ----------
    workdir : path, optional
        Where the equations, executable and fort.* files go (default: a fresh temporary folder).
    timeout : float
        Seconds one AUTO run may take.
    threads : int
        AUTO's OpenMP threads: the cores the job holds (its results do not depend on them).
    """

    def __init__(self, workdir: str | Path | None = None, timeout: float = 120.0, threads: int = 1):
        self.reason = auto_available()
        self.workdir = Path(workdir) if workdir else None
        self.timeout = timeout
        self.threads = max(1, int(threads))

    def _folder(self) -> Path:
        return Path(tempfile.mkdtemp(prefix="cutterdyn-auto-", dir=self.workdir))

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
    def _start(d: Path, start: tuple[np.ndarray, float], p: np.ndarray, amplitude_max: float = np.inf,
               period_max_factor: float = np.inf) -> None:
        """``start.dat`` for STPNT: the parameters (in the model's order), the starting R, the
        starting equilibrium, the cycles' amplitude bound (PAR(24)) and period bound in Hopf
        periods (PAR(27))."""
        x0, R0 = start
        (d / "start.dat").write_text(" ".join(_fnum(v) for v in p) + "\n" + f"{float(R0)!r}\n"
                                     + " ".join(repr(float(v)) for v in x0) + "\n"
                                     + _fnum(min(float(amplitude_max), 1e300)) + "\n"
                                     + _fnum(min(float(period_max_factor), 1e300)) + "\n")

    def _run(self, cmd: list[str], cwd: Path) -> None:
        # As many OpenMP threads as the job holds cores (one by default): a second costs CPU on
        # the paper's drive (its cycle runs: 13.5 CPU-seconds in 6.9 s on two threads, 11.0 s on
        # one) and saves wall time on a larger model (18 states: 32 s on two, 48 s on one, every
        # number AUTO gives the same).
        env = {**os.environ, "OMP_NUM_THREADS": str(self.threads)}
        try:
            r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=self.timeout, env=env)
        except subprocess.TimeoutExpired as e:
            raise RuntimeError(f"{cmd[0]} timed out after {self.timeout:g} s") from e
        except OSError as e:  # not an executable at all (a truncated file: "Exec format error")
            raise AutoExecError(f"{cmd[0]} cannot be run: {e.strerror or e}") from e
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd[:2])} failed: {(r.stderr or r.stdout).strip()[-400:]}")
