"""The package sources each rule depends on."""

from pathlib import Path

import pytest

from cutterdyn.pipeline.sources import PACKAGE_DIR, module_sources


def names(*modules):
    return {Path(p).relative_to(PACKAGE_DIR).as_posix() for p in module_sources(*modules)}


def test_imports_are_followed_transitively_with_the_data_they_read():
    deps = names("bifurcation/hopf_cycles.py")
    # hopf_cycles -> cycles -> shooting -> the compiled kernels, which read their templates;
    # -> files, the model; hopf_cycles -> the Lyapunov coefficient.
    assert {"bifurcation/hopf_cycles.py", "bifurcation/cycles.py", "bifurcation/points.py", "bifurcation/shooting.py",
            "simulation/kernels/compiled.py", "simulation/kernels/_integrators.py", "simulation/kernels/_shooting.py",
            "files.py", "model/state_model.py", "model/symbols.py", "linear/numeric.py",
            "nonlinear/lyapunov.py"} <= deps
    assert not any(d.startswith(("claims/", "figures/", "stages/")) for d in deps)


def test_a_front_end_brings_its_subjects_and_nothing_else():
    deps = names("stages/stability.py")
    assert {"claims/stability_measures.py", "claims/measures.py", "data/claims.yaml", "linear/analysis.py",
            "linear/maps.py", "figures/stability.py", "figures/style.py"} <= deps
    assert not any(d.startswith(("bifurcation/", "simulation/", "report/")) for d in deps)


def test_a_folder_means_all_its_modules_and_their_imports():
    deps = names("report")
    assert {"report/collect.py", "report/erratum.py", "model/audit.py", "claims/claims.py", "data/claims.yaml"} <= deps


def test_unknown_source_is_an_error():
    with pytest.raises(FileNotFoundError, match="no package source 'nope.py'"):
        module_sources("nope.py")


def _imports_by_syntax_tree(path: Path, package: Path = PACKAGE_DIR) -> set[Path]:
    """The package imports of a module from Python's own parser (the slow, exact route): relative,
    or absolute from ``cutterdyn``; ``from pkg import module`` imports the module too."""
    import ast

    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if not isinstance(node, ast.ImportFrom):
            continue
        if node.level:
            base = path.parent
            for _ in range(node.level - 1):
                base = base.parent
            module = node.module
        elif node.module and node.module.split(".")[0] == "cutterdyn":
            base, module = package, node.module.partition(".")[2]
        else:
            continue
        if module:
            t = base.joinpath(*module.split("."))
            found |= {c for c in (t.with_suffix(".py"), t / "__init__.py") if c.exists()}
            found |= {t / f"{a.name}.py" for a in node.names if (t / f"{a.name}.py").exists()}
        else:
            found |= {c for a in node.names for c in ((base / a.name).with_suffix(".py"), base / a.name / "__init__.py")
                      if c.exists()}
    return found


def test_the_import_scan_finds_what_the_parser_finds_in_every_module():
    from cutterdyn.pipeline.sources import _imports

    modules = sorted(PACKAGE_DIR.rglob("*.py"))
    assert len(modules) > 40
    for m in modules:
        assert set(_imports(m)) == _imports_by_syntax_tree(m), m.name


def test_the_scan_reads_every_form_of_relative_import(tmp_path):
    from cutterdyn.pipeline.sources import _imports

    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    for f in ("a.py", "b.py", "c.py", "d.py", "sub/__init__.py", "sub/e.py"):
        (pkg / f).write_text("")
    (pkg / "sub" / "m.py").write_text(
        "from ..a import x\n"
        "def f():\n"
        "    from .. import b, c as cc\n"
        "    from ..d import (y,\n                     z)\n"
        "from . import e\n"
        "import os  # from .nothing import here\n")
    got = {p.relative_to(pkg).as_posix() for p in _imports(pkg / "sub" / "m.py")}
    assert got == {"a.py", "b.py", "c.py", "d.py", "sub/e.py"}
    assert got == {p.relative_to(pkg).as_posix() for p in _imports_by_syntax_tree(pkg / "sub" / "m.py")}
