"""Fast batched integration: the symbolic right-hand side compiled with numba, and many
trajectories integrated at once in parallel, each reduced on the fly to the window
statistics the outcome classification needs.

Fixed-step classical Runge–Kutta (RK4): the step is chosen for the model's fastest
eigenvalue, and its accuracy is measured against a tight ``solve_ivp`` reference in
``benchmarks/bench_simulate.py``. A trajectory stops when its deviation passes the
bound, as in :func:`cutterdyn.simulation.simulate`, and when it has decayed to 1e-12 of
its initial deviation (then classified ``decays``).
"""

from __future__ import annotations

import functools
import hashlib
import importlib.util
import os
import sys
from importlib import resources
from pathlib import Path
from typing import Callable

import numpy as np
import sympy as sp

from .io import write_text
from .model import StateModel, per_model
from .symbols import param
from .simulation import Trajectory

#: The model-independent kernel templates' sources, by name (the prefix of their cached module).
_TEMPLATES = {"kernels": (resources.files("cutterdyn") / "_kernel_template.py").read_text(),
              "shooting": (resources.files("cutterdyn") / "_shooting_template.py").read_text()}

__all__ = ["cache_dir", "compile_kernels", "compiled_rhs", "compiled_variational", "compile_rhs", "compile_variational", "integrate_batch", "integrate_trajectory", "BATCH_RTOL", "stable_step", "BatchStats"]


_FALLBACK: list[Path] = []  # the private folder used once the cache proved unusable


def cache_dir() -> Path:
    """The kernel cache folder: ``$CUTTERDYN_CACHE``, else ``$XDG_CACHE_HOME/cutterdyn/kernels``,
    else ``~/.cache/cutterdyn/kernels``.

    One that cannot be used (an empty ``CUTTERDYN_CACHE``, a file, read-only) gets a one-line
    warning, and the kernels are compiled into a private temporary folder instead, without a
    disk cache between jobs: never into the working directory.
    """
    if _FALLBACK:
        return _FALLBACK[0]
    env = os.environ.get("CUTTERDYN_CACHE")
    if env is not None:
        d = Path(env) if env.strip() else None
        why = "CUTTERDYN_CACHE is empty"
    else:
        xdg = os.environ.get("XDG_CACHE_HOME", "").strip()
        d = (Path(xdg) if xdg else Path.home() / ".cache") / "cutterdyn" / "kernels"
        why = ""
    if d is not None:
        try:
            d.mkdir(parents=True, exist_ok=True)
            probe = d / f".probe-{os.getpid()}"
            probe.write_text("")
            probe.unlink()
            return d
        except OSError as exc:
            why = f"{d} cannot be used ({exc.strerror or exc})"
    import tempfile

    print(f"warning: kernel cache: {why}; compiling without a disk cache", file=sys.stderr)
    _FALLBACK.append(Path(tempfile.mkdtemp(prefix="cutterdyn-kernels-")))
    return _FALLBACK[0]


def _load_cached_module(text: str, prefix: str = "model"):
    """Import generated kernel source from the cache folder (written once, named by its hash)."""
    digest = hashlib.sha256(text.encode()).hexdigest()[:20]
    path = cache_dir() / f"{prefix}_{digest}.py"
    if not path.exists():
        write_text(text, path)
    spec = importlib.util.spec_from_file_location(f"cutterdyn_kernels_{digest}", path)
    module = importlib.util.module_from_spec(spec)
    # Registered before running it: numba's cache looks the module up by name.
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


@functools.cache
def _kernels(template: str):
    """The model-independent kernels of one template, compiled (or loaded) once per process."""
    return _load_cached_module(_TEMPLATES[template], prefix=template)


def compile_kernels() -> dict[str, str]:
    """Compile (or load) every model-independent kernel into the cache folder.

    Returns
    -------
    dict
        ``{template: module}``, the cached module of each template (named by its source's hash).

    Notes
    -----
    A run compiles them in a job of its own beside the derivation, which leaves the second
    core idle: the jobs that integrate then load them (0.3 s) instead of compiling them
    (4 s), and two such jobs starting together no longer both compile them.
    """
    return {t: Path(_kernels(t).__file__).stem for t in _TEMPLATES}


def _on_first_call(bind: Callable[[], Callable]) -> Callable:
    """A function that builds its compiled target (``bind()``) when first called: a process
    that only evaluates a model's equations compiles or loads no kernel."""
    target: list[Callable] = []

    def call(*args):
        if not target:
            target.append(bind())
        return target[0](*args)

    return call


#: The one signature of every generated ``rhs`` and ``variational``: the kernels take them as
#: first-class functions of this type.
_SIGNATURE = '"void(float64[::1], float64[::1], float64[::1])"'


def _assignments(model: StateModel) -> list[str]:
    return ([f"    {s} = x[{i}]" for i, s in enumerate(model.states)]
            + [f"    {s} = p[{i}]" for i, s in enumerate(model.parameters)])


def compile_variational(model: StateModel) -> Callable:
    """Compile the variational equations of ``x' = f(x; p)`` along a trajectory, for shooting.

    Returns ``variational(y, p, out)`` with ``y = [x, Phi (n x n, row-major), s]``:
    ``out = [f, J Phi, J s + df/dR]``, the monodromy and the sensitivity to R. One
    compiled call replaces three lambdified ones and the matrix algebra in Python. Its
    ``.shoot`` is the compiled Dormand–Prince integrator of ``_shooting_template.py``
    over those equations.
    """
    n = len(model.states)
    J = model.jacobian()
    fR = model.rhs.diff(param("R"))
    exprs = list(model.rhs) + [J[i, j] for i in range(n) for j in range(n)] + list(fR)
    subs, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("c_"))
    lines = ["import math", "", "import numba", "import numpy as np", "", "",
             f"@numba.njit({_SIGNATURE}, cache=True)", "def variational(y, p, out):", "    x = y"]
    lines += _assignments(model)
    lines += [f"    {s} = {sp.pycode(e)}" for s, e in subs]
    lines += [f"    out[{i}] = {sp.pycode(reduced[i])}" for i in range(n)]
    lines.append(f"    J = np.empty(({n}, {n}))")
    lines += [f"    J[{k // n}, {k % n}] = {sp.pycode(reduced[n + k])}" for k in range(n * n)]
    lines += [f"    fR{i} = {sp.pycode(reduced[n + n * n + i])}" for i in range(n)]
    lines += [f"    fR = np.array([{', '.join(f'fR{i}' for i in range(n))}])",
              f"    for i in range({n}):",
              "        acc = fR[i]",
              f"        for k in range({n}):",
              f"            acc += J[i, k] * y[{n} + {n * n} + k]",
              f"        out[{n} + {n * n} + i] = acc",
              f"        for j in range({n}):",
              "            a = 0.0",
              f"            for k in range({n}):",
              f"                a += J[i, k] * y[{n} + k * {n} + j]",
              f"            out[{n} + i * {n} + j] = a"]
    # A compiled caller of the shared kernel with this model's equations bound in: called
    # from Python with the function as an argument, numba resolves its address on every
    # call (30 us; a design chart shoots 15 000 times). Not cacheable (it links the shared
    # kernel's module), so compiled once per process, in 0.1 s.
    lines += ["", "", "@numba.njit", "def shoot(y0, p, T, rtol, atol, bound, n, y_out, lo, hi):",
              "    return _shoot(variational, y0, p, T, rtol, atol, bound, n, y_out, lo, hi)"]
    module = _load_cached_module("\n".join(lines) + "\n")

    def bind():
        module._shoot = _kernels("shooting").shoot  # read when the caller compiles
        return module.shoot

    fn = module.variational
    fn.shoot = _on_first_call(bind)
    return fn


def compile_rhs(model: StateModel) -> Callable:
    """Generate ``rhs(x, p, out)`` from the symbolic model and compile it with numba.

    The expressions go through common-subexpression elimination and sympy's Python
    code printer. The generated source is written to a module in the cache folder
    (:func:`cache_dir`), named by the hash of its text, so numba's disk cache serves every
    later process. The source is kept on the function as ``__source__`` for audit; the
    integration kernels of ``_kernel_template.py`` (compiled once for every model, with
    this function as their argument) as ``.integrate`` and ``.trajectory``.
    """
    subs, exprs = sp.cse(list(model.rhs), symbols=sp.numbered_symbols("c_"))
    lines = [f"@numba.njit({_SIGNATURE}, cache=True)", "def rhs(x, p, out):"]
    lines += _assignments(model)
    lines += [f"    {s} = {sp.pycode(e)}" for s, e in subs]
    lines += [f"    out[{i}] = {sp.pycode(e)}" for i, e in enumerate(exprs)]
    src = "\n".join(lines) + "\n"
    module = _load_cached_module("import math\n\nimport numba\nimport numpy as np\n\n\n" + src)
    fn = module.rhs
    fn.__source__ = src
    fn.integrate = _on_first_call(lambda: functools.partial(_kernels("kernels").integrate_adaptive, fn))
    fn.trajectory = _on_first_call(lambda: functools.partial(_kernels("kernels").trajectory, fn))
    return fn


#: Each model's compiled right-hand side and variational equations, built once per model object.
compiled_rhs = per_model(compile_rhs)
compiled_variational = per_model(compile_variational)


class BatchStats:
    """Per-trajectory statistics (arrays of length N) from :func:`integrate_batch`."""

    def __init__(self, raw: np.ndarray, names: tuple[str, ...]):
        self.raw = raw
        self.names = names

    def __getattr__(self, name):
        if name in ("raw", "names"):
            raise AttributeError(name)
        return self.raw[:, self.names.index(name)]


_FIELDS = ("t_diverge", "size0", "r1", "r2", "amp1", "amp2", "amp_w1", "period", "n_cross")


#: Relative tolerance of :func:`integrate_batch` on the deviation from the equilibrium.
BATCH_RTOL = 1e-7


def integrate_batch(rhs: Callable, X0: np.ndarray, P: np.ndarray, Xeq: np.ndarray, t_end: float,
                    bound: float, window: float, i_omega1: int, rtol: float = BATCH_RTOL) -> BatchStats:
    """Integrate N trajectories in parallel and return their classification statistics.

    The Dormand–Prince 5(4) pair with error control on the deviation from the equilibrium
    (relative ``rtol``, absolute 1e-12 of the initial deviation); extrema and crossings come
    from each step's Hermite interpolant.

    Parameters
    ----------
    rhs : compiled function from :func:`compile_rhs`
    X0, Xeq : arrays (N, n)
        Initial states and the equilibria deviations are taken from.
    P : array (N, n_params)
    t_end, bound, window : float
    i_omega1 : int
        Index of omega1 (for the amplitude and period).
    rtol : float
        Relative tolerance on the deviation.

    Returns
    -------
    BatchStats
        ``t_diverge`` (nan where none), ``size0``, ``r1``/``r2`` (largest deviation in the
        last two windows), ``amp1``/``amp2`` (largest half peak-to-peak), ``amp_w1``,
        ``period``, ``n_cross``.
    """
    if not (0.0 < rtol < 1.0):
        raise ValueError(f"integrate_batch: rtol = {rtol!r} must lie in (0, 1)")
    X0 = np.ascontiguousarray(X0, dtype=np.float64)
    P = np.ascontiguousarray(P, dtype=np.float64)
    Xeq = np.ascontiguousarray(Xeq, dtype=np.float64)
    out = np.empty((X0.shape[0], len(_FIELDS)))
    rhs.integrate(X0, P, Xeq, float(t_end), float(rtol), float(bound), float(window), int(i_omega1), out)
    return BatchStats(out, _FIELDS)


def stable_step(jacobian: np.ndarray, h: float) -> float:
    """The RK4 step to use near an equilibrium: ``h``, or less where the fastest
    eigenvalue would make it inaccurate (``h |lambda|_max <= 0.5``, well inside RK4's
    stability limit of about 2.8)."""
    rho = float(np.max(np.abs(np.linalg.eigvals(jacobian)))) if jacobian.size else 0.0
    return min(float(h), 0.5 / rho) if rho > 0 else float(h)


def integrate_trajectory(rhs: Callable, x0: np.ndarray, p: np.ndarray, x_eq: np.ndarray, t_end: float,
                         h: float, bound: float, n_out: int) -> Trajectory:
    """Integrate one trajectory (RK4, fixed step ``h``) and sample it about ``n_out`` times.

    Parameters
    ----------
    rhs : compiled function from :func:`compile_rhs`
    x0, x_eq : arrays (n,)
        Initial state and the equilibrium the deviations are taken from.
    p : array (n_params,)
    t_end, h, bound : float
        Span, step, and the deviation at which the trajectory has diverged (it stops).
    n_out : int
        Approximate number of samples.
    """
    args = tuple(np.ascontiguousarray(a, dtype=float) for a in (x0, p, x_eq))  # the kernel's exact types
    span = float(t_end)
    while True:
        n_steps = int(np.ceil(span / h))
        every = max(1, n_steps // n_out)
        out = np.empty((n_steps // every + 1, len(x0)))
        rows, t_div = rhs.trajectory(*args, span, float(h), float(bound), int(every), out)
        # A trajectory that diverged early is integrated again up to its divergence, so
        # that it too is sampled about n_out times (same steps, so the same states).
        if np.isnan(t_div) or rows >= n_out // 2 or every == 1:
            break
        span = float(t_div) + float(h)  # one step past it, so it diverges again
    t = np.arange(rows) * every * h
    return Trajectory(t=t, dx=out[:rows].T.copy(), t_diverge=None if np.isnan(t_div) else float(t_div))
