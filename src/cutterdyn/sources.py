"""Which package source files a piece of the analysis depends on.

The workflow lists them as each rule's inputs, so that changing the science code reruns
exactly the rules that use it: the named modules, every package module they import
(transitively, relative imports at any depth, including imports inside functions) and
the data files those read.
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

__all__ = ["module_sources", "PACKAGE_DIR"]

PACKAGE_DIR = Path(__file__).resolve().parent

# Files a module reads at run time (not imports).
PACKAGE_DATA = {
    "batch.py": ["_kernel_template.py", "_shooting_template.py"],
    "claims.py": ["data/claims.yaml", "schemas/claims.schema.yaml"],
    "config.py": ["schemas/config.schema.yaml"],
}
# Hub modules whose imports are not followed: stages.py imports every stage module, and
# each rule names the stage modules it uses itself (following it would tie every rule
# to all the code).
PACKAGE_HUBS = {"stages.py"}


# A relative import statement, at any indentation (imports inside functions count): its dots,
# its module and, for ``from . import a, b``, its names. Scanning the text for these is
# twenty times faster than parsing every module (the workflow does it at every start).
_RELATIVE_IMPORT = re.compile(r"^[ \t]*from[ \t]+(\.+)([\w.]*)[ \t]+import[ \t]+(\([^)]*\)|[^\n#;]*)", re.M)


@lru_cache(maxsize=None)  # every rule asks again for the same modules; scan each once per process
def _imports(path: Path) -> tuple[Path, ...]:
    """Package source files one module imports."""
    found = []
    for dots, module, names in _RELATIVE_IMPORT.findall(path.read_text()):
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
    return tuple(found)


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
    seen: set[Path] = set()
    while todo:
        p = todo.pop()
        if p in seen:
            continue
        seen.add(p)
        rel = p.relative_to(PACKAGE_DIR).as_posix()
        todo += [PACKAGE_DIR / d for d in PACKAGE_DATA.get(rel, [])]
        if p.suffix == ".py" and rel not in PACKAGE_HUBS:
            todo += list(_imports(p))
    return sorted(str(p) for p in seen)
