"""Compiled numerics of a state model: its right-hand side and variational equations generated
from the symbolic model (sympy's CSE and code printer) and compiled with numba, and the
model-independent integration and shooting kernels that take them as first-class functions.

The generated modules are written to the kernel cache (:func:`cache_dir`), named by the hash of
their text, so numba's disk cache serves every later process.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.util
import keyword
import re
import os
import sys
from importlib import resources
from pathlib import Path
from typing import Callable

import sympy as sp

from ...files import write_text
from ...model.state_model import StateModel, per_model

__all__ = ["cache_dir", "compile_kernels", "compile_variational", "compile_rhs", "compiled_rhs", "compiled_variational",
           "collocation_kernels"]


#: The model-independent kernel templates' sources, by name (the prefix of their cached module).
_TEMPLATES = {"kernels": (resources.files("cutterdyn.simulation.kernels") / "_integrators.py").read_text(),
              "shooting": (resources.files("cutterdyn.simulation.kernels") / "_shooting.py").read_text(),
              "collocation": (resources.files("cutterdyn.simulation.kernels") / "_collocation.py").read_text()}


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
    try:
        spec.loader.exec_module(module)
    except Exception as exc:
        # A damaged numba cache entry (a truncated or scrambled index or object file): removed,
        # and the module compiled afresh. Unpickling arbitrary bytes can raise nearly anything
        # (UnpicklingError, EOFError, MemoryError, SystemError, KeyError ...), so any failure
        # while entries exist counts; a failure that is not the cache's recurs below and is raised.
        stale = sorted((path.parent / "__pycache__").glob(f"{path.stem}.*.nb[ic]"))
        if not stale:
            raise
        print(f"warning: kernel cache: {path.name}'s compiled entries are unusable ({type(exc).__name__}); "
              f"removed {len(stale)} file(s) and compiling afresh", file=sys.stderr)
        for p in stale:
            p.unlink(missing_ok=True)
        module = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = module
        spec.loader.exec_module(module)
    return module


def collocation_kernels():
    """The model-independent collocation kernels (``assemble``, ``condense``), compiled or loaded."""
    return _kernels("collocation")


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


#: The generated code's own names (and Python's keywords), which a model's state or parameter may
#: not take there: a state named x would overwrite the state vector x.
_RESERVED = frozenset({"x", "p", "out", "y", "J", "fR", "acc", "a", "i", "j", "k", "np", "math", "numba", "range",
                       "rhs", "variational", "shoot", "_shoot"}) | frozenset(keyword.kwlist)
_GENERATED = re.compile(r"(c_|fR)[0-9]+")


def _renamed(model: StateModel) -> dict:
    """The model's symbols that clash with the generated code's names, each to one that cannot
    (a leading underscore, which no config name has); empty for the paper's model."""
    return {s: sp.Symbol("_" + s.name) for s in (*model.states, *model.parameters)
            if s.name in _RESERVED or _GENERATED.fullmatch(s.name)}


def _assignments(model: StateModel, renamed: dict) -> list[str]:
    return ([f"    {renamed.get(s, s)} = x[{i}]" for i, s in enumerate(model.states)]
            + [f"    {renamed.get(s, s)} = p[{i}]" for i, s in enumerate(model.parameters)])


def compile_variational(model: StateModel) -> Callable:
    """Compile the variational equations of ``x' = f(x; p)`` along a trajectory, for shooting.

    Returns ``variational(y, p, out)`` with ``y = [x, Phi (n x n, row-major), s]``:
    ``out = [f, J Phi, J s + df/dR]``, the monodromy and the sensitivity to R. One
    compiled call replaces three lambdified ones and the matrix algebra in Python. Its
    ``.shoot`` is the compiled Dormand–Prince integrator of ``_shooting.py``
    over those equations.
    """
    n = len(model.states)
    J = model.jacobian()
    fR = model.rhs.diff(model.parameters[0])  # the continuation parameter: R for the paper's model
    renamed = _renamed(model)
    exprs = [e.xreplace(renamed) for e in (*model.rhs, *(J[i, j] for i in range(n) for j in range(n)), *fR)]
    subs, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("c_"))
    lines = ["import math", "", "import numba", "import numpy as np", "", "",
             f"@numba.njit({_SIGNATURE}, cache=True)", "def variational(y, p, out):", "    x = y"]
    lines += _assignments(model, renamed)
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
    integration kernels of ``_integrators.py`` (compiled once for every model, with
    this function as their argument) as ``.integrate`` and ``.trajectory``.
    """
    renamed = _renamed(model)
    subs, exprs = sp.cse([e.xreplace(renamed) for e in model.rhs], symbols=sp.numbered_symbols("c_"))
    lines = [f"@numba.njit({_SIGNATURE}, cache=True)", "def rhs(x, p, out):"]
    lines += _assignments(model, renamed)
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
