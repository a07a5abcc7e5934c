"""The package map (``workflow/docs/package.md``), generated from the module docstrings: each
subject's folder in its layer, lowest first, with what its docstring says and, per module, the
first line of the module's own docstring.

Run ``python -m cutterdyn.pipeline.package_map > workflow/docs/package.md`` after adding or
renaming a module; ``tests/test_architecture.py`` fails while the two disagree, and checks
that every module imports only from its own layer or lower ones (:data:`LAYERS`).
"""

from __future__ import annotations

import ast
from pathlib import Path

__all__ = ["LAYERS", "package_map"]

#: The layers, lowest first: a module imports only from its own layer or lower ones.
LAYERS = (
    ("names", "parameters", "files", "intermediates", "progress"),
    ("figures",),          # draws plain arrays and mappings: it needs no analysis
    ("model",),
    ("linear",),
    ("nonlinear",),
    ("simulation",),
    ("bifurcation",),
    ("claims",),
    ("uncertainty",),      # samples the claims' measures
    ("pipeline",),
    ("report",),
    ("stages", "cli", "cli_models"),
)

_HEADER = """<!-- Generated from the module docstrings by
     `python -m cutterdyn.pipeline.package_map > workflow/docs/package.md`: edit the docstrings, not this file. -->
# The package, by subject

| path | what |
|---|---|
| `Snakefile`, `workflow/rules/*.smk` | the workflow: one file per stage's rules; `common.smk` validates the config and holds the input functions, `startup.smk` the checks before any job, `priorities.smk` the job priorities, `report_inputs.smk` what the report reads |
| `workflow/scripts/` | thin adapters from Snakemake to the package: each calls one front end in `cutterdyn.stages` |
| `src/cutterdyn/schemas/config.schema.yaml` | the config schema, the one source of [config.md](config.md) (`workflow/schemas/` links to it) |
| `src/cutterdyn/` | the science, usable as a library (it never imports snakemake) |
| `src/cutterdyn/data/claims.yaml` | the paper's claims: the only place its numbers live |
| `report/` | the report's jinja2 templates and stylesheet |
| `results/` | generated; not committed |
| `tests/` | `pytest` tests; `tests/config/ci.yaml` is CI's small pipeline config |

Each folder of `src/cutterdyn/` computes one step of the paper; each module's docstring names the
equations it computes. The folders are listed by layer, lowest first: a module imports only from
its own layer or lower ones (`tests/test_architecture.py` checks it, and that no import cycle
exists). A rule's code inputs come from the import scan of its adapter script alone
(`cutterdyn.pipeline.sources.script_sources`), so changing a module reruns exactly the rules whose
front ends import it; package `__init__` files import nothing, so no module is a hub.
"""


def _summary(path: Path, first_line: bool) -> str:
    doc = ast.get_docstring(ast.parse(path.read_text())) or ""
    para = doc.split("\n\n", 1)[0]
    text = " ".join(para.split())
    if first_line:
        # The summary sentence: up to the first full stop that ends a sentence.
        for i, ch in enumerate(text):
            if ch == "." and (i + 1 == len(text) or text[i + 1] == " "):
                return text[: i + 1].replace("|", "\\|")
    return text.replace("|", "\\|")


def package_map(package_dir: Path | None = None) -> str:
    """The package map in Markdown: a section per layer's folders, a table of their modules."""
    if package_dir is None:
        package_dir = Path(__file__).resolve().parents[1]
    out = [_HEADER]
    for k, layer in enumerate(LAYERS, start=1):
        for name in layer:
            folder, module = package_dir / name, package_dir / f"{name}.py"
            if module.is_file():
                out.append(f"\n## `{name}.py` (layer {k})\n\n{_summary(module, False)}")
                continue
            out.append(f"\n## `{name}/` (layer {k})\n\n{_summary(folder / '__init__.py', False)}\n\n"
                       "| module | what it computes |\n|---|---|")
            for m in sorted(folder.rglob("*.py")):
                if m.name == "__init__.py" and m.parent == folder or m.name.startswith("_") and m.name != "__init__.py":
                    continue
                rel = m.relative_to(folder)
                shown = rel.parent.as_posix() + "/" if m.name == "__init__.py" else rel.with_suffix("").as_posix()
                out.append(f"| `{shown}` | {_summary(m, True)} |")
    return "\n".join(out) + "\n"


if __name__ == "__main__":  # pragma: no cover
    import sys

    sys.stdout.write(package_map())
