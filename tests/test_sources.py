"""The package sources each rule depends on."""

from pathlib import Path

import pytest

from cutterdyn.sources import PACKAGE_DIR, module_sources


def names(*modules):
    return {Path(p).relative_to(PACKAGE_DIR).as_posix() for p in module_sources(*modules)}


def test_imports_are_followed_transitively_with_the_data_they_read():
    deps = names("bifurcation/cycles.py")
    # cycles -> batch -> simulation, io, model, symbols; batch reads its kernel templates.
    assert {"bifurcation/cycles.py", "bifurcation/points.py", "batch.py", "_kernel_template.py",
            "_shooting_template.py", "simulation.py", "io.py", "model.py", "symbols.py", "linear.py",
            "lyapunov.py"} <= deps
    assert "claims.py" not in deps and "plotting.py" not in deps


def test_the_hub_is_not_followed():
    assert names("stages.py") == {"stages.py"}


def test_a_folder_means_all_its_modules_and_their_imports():
    deps = names("report")
    assert {"report/collect.py", "report/erratum.py", "audit.py", "claims.py", "data/claims.yaml"} <= deps


def test_unknown_source_is_an_error():
    with pytest.raises(FileNotFoundError, match="no package source 'nope.py'"):
        module_sources("nope.py")


def _imports_by_syntax_tree(path: Path) -> set[Path]:
    """The relative imports of a module from Python's own parser (the slow, exact route)."""
    import ast

    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if not isinstance(node, ast.ImportFrom) or node.level == 0:
            continue
        base = path.parent
        for _ in range(node.level - 1):
            base = base.parent
        targets = [base.joinpath(*node.module.split("."))] if node.module else [base / a.name for a in node.names]
        found |= {c for t in targets for c in (t.with_suffix(".py"), t / "__init__.py") if c.exists()}
    return found


def test_the_import_scan_finds_what_the_parser_finds_in_every_module():
    from cutterdyn.sources import _imports

    modules = sorted(PACKAGE_DIR.rglob("*.py"))
    assert len(modules) > 40
    for m in modules:
        assert set(_imports(m)) == _imports_by_syntax_tree(m), m.name


def test_the_scan_reads_every_form_of_relative_import(tmp_path):
    from cutterdyn.sources import _imports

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
