"""Which package source files a rule depends on.

The workflow lists them as each rule's inputs, so that changing the science code reruns
exactly the rules that use it: the modules its adapter script imports (its front end in
:mod:`cutterdyn.stages` among them), every package module those import (transitively, relative
and absolute imports at any depth, including imports inside functions) and the data files
those read. No module is special: the list comes from the import scan alone.
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

__all__ = ["module_sources", "script_sources", "PACKAGE_DIR", "PACKAGE_DATA"]

PACKAGE_DIR = Path(__file__).resolve().parents[1]

#: Files a module reads at run time (not imports), by the module's path in the package.
PACKAGE_DATA = {
    "simulation/kernels/compiled.py": ["simulation/kernels/_integrators.py", "simulation/kernels/_shooting.py"],
    "claims/claims.py": ["data/claims.yaml", "schemas/claims.schema.yaml"],
    "pipeline/config.py": ["schemas/config.schema.yaml"],
}

# An import statement of a package module, at any indentation (imports inside functions
# count): relative (its dots) or absolute (``cutterdyn``), its module and, for
# ``from . import a, b``, its names. Scanning the text for these is twenty times faster than
# parsing every module (the workflow does it at every start).
_IMPORT = re.compile(r"^[ \t]*from[ \t]+(\.+|cutterdyn\b\.?)([\w.]*)[ \t]+import[ \t]+(\([^)]*\)|[^\n#;]*)", re.M)


@lru_cache(maxsize=None)  # every rule asks again for the same modules; scan each once per process
def _imports(path: Path) -> tuple[Path, ...]:
    """Package source files one file imports."""
    found = []
    for dots, module, names in _IMPORT.findall(path.read_text()):
        if dots.startswith("cutterdyn"):
            base = PACKAGE_DIR
        else:
            base = path.parent
            for _ in range(len(dots) - 1):
                base = base.parent
        if module:
            targets = [base.joinpath(*module.split("."))]
        else:
            targets = [base / n.split()[0] for n in names.strip("()").replace("\\\n", " ").split(",") if n.strip()]
        for t in targets:
            for cand in (t.with_suffix(".py"), t / "__init__.py"):
                if cand.exists():
                    found.append(cand)
            # ``from pkg import module``: the module is imported too
            if module and t.is_dir():
                for n in names.strip("()").replace("\\\n", " ").split(","):
                    if n.strip() and (t / f"{n.split()[0]}.py").exists():
                        found.append(t / f"{n.split()[0]}.py")
    return tuple(found)


@lru_cache(maxsize=None)
def _reach(path: Path) -> frozenset[Path]:
    """The file and every package file it depends on (imports, the data it reads, the packages'
    __init__ files that importing it runs), once per file and process (the imports hold no cycle)."""
    deps: list[Path] = []
    if PACKAGE_DIR in path.parents:
        deps += [PACKAGE_DIR / d for d in PACKAGE_DATA.get(path.relative_to(PACKAGE_DIR).as_posix(), [])]
        # Importing a module runs its packages' __init__ files first.
        deps += [q / "__init__.py" for q in path.parents if (q == PACKAGE_DIR or PACKAGE_DIR in q.parents)
                 and (q / "__init__.py").is_file() and q / "__init__.py" != path]
    if path.suffix == ".py":
        deps += list(_imports(path))
    return frozenset({path}).union(*(_reach(d) for d in deps))


def _closure(todo: list[Path]) -> list[str]:
    seen: set[Path] = set()
    for p in todo:
        seen |= _reach(p)
    return sorted(str(p) for p in seen if PACKAGE_DIR in p.parents)


def module_sources(*names: str) -> list[str]:
    """Absolute paths of the named package files or folders and all they depend on.

    Parameters
    ----------
    *names : str
        Paths relative to the package folder (``"bifurcation/cycles.py"``, ``"report"``).
    """
    todo: list[Path] = []
    for name in names:
        p = PACKAGE_DIR / name
        if not p.exists():
            raise FileNotFoundError(f"no package source {name!r} in {PACKAGE_DIR}")
        todo += sorted(p.rglob("*.py")) if p.is_dir() else [p]
    return _closure(todo)


def script_sources(script: str | Path) -> list[str]:
    """Absolute paths of the package files a script outside the package (a rule's adapter)
    imports, and all they depend on (the script itself is not listed)."""
    script = Path(script)
    if not script.is_file():
        raise FileNotFoundError(f"no script {script}")
    return _closure(list(_imports(script.resolve())))
