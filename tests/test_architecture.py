"""The package's shape: a tree by subject whose layers import downwards, small modules, thin
front ends, and rules whose code inputs hold everything their front ends import.

The imports are read here with Python's own parser, independently of the workflow's fast
text scan (:mod:`cutterdyn.pipeline.sources`), which these tests check.
"""

import ast
import re
from pathlib import Path

import pytest

from cutterdyn.pipeline.package_map import LAYERS, package_map
from cutterdyn.pipeline.sources import PACKAGE_DIR, script_sources

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = ROOT / "workflow" / "scripts"

def _modules() -> list[Path]:
    return sorted(PACKAGE_DIR.rglob("*.py"))


def _name(path: Path) -> str:
    rel = path.relative_to(PACKAGE_DIR).with_suffix("")
    parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
    return ".".join(parts)


def _imports(path: Path) -> set[str]:
    """The package modules a file imports (relative or absolute from ``cutterdyn``, at any depth,
    ``from pkg import module`` counting the module), by dotted name within the package."""
    here = list(path.relative_to(PACKAGE_DIR).parts[:-1]) if PACKAGE_DIR in path.parents else []
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if not isinstance(node, ast.ImportFrom):
            continue
        if node.level:
            base = here[: len(here) - (node.level - 1)] if node.level > 1 else list(here)
            parts = base + (node.module.split(".") if node.module else [])
        elif node.module and node.module.split(".")[0] == "cutterdyn":
            parts = node.module.split(".")[1:]
        else:
            continue
        candidates = [parts] + [parts + [a.name] for a in node.names]
        for c in candidates:
            p = PACKAGE_DIR.joinpath(*c)
            if p.with_suffix(".py").is_file() or (p / "__init__.py").is_file():
                found.add(".".join(c))
    return found - {""}


def _graph() -> dict[str, set[str]]:
    return {_name(m): _imports(m) for m in _modules()}


def _layer(module: str) -> int:
    top = module.split(".")[0]
    return next(k for k, layer in enumerate(LAYERS) if top in layer)


def test_every_module_is_in_a_layer_and_imports_downwards_only():
    graph = _graph()
    wrong = [(m, d) for m, deps in graph.items() if m for d in deps if _layer(d) > _layer(m)]
    assert not wrong, f"upward imports: {wrong}"


def test_there_is_no_import_cycle():
    graph = _graph()
    state: dict[str, int] = {}

    def visit(m, path):
        state[m] = 1
        for d in sorted(graph.get(m, ())):
            if state.get(d) == 1:
                raise AssertionError("import cycle: " + " -> ".join(path + [m, d]))
            if d not in state:
                visit(d, path + [m])
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [])


def test_no_module_is_over_400_lines_and_few_sit_at_the_top():
    long = {m.relative_to(PACKAGE_DIR).as_posix(): n for m in _modules()
            if (n := len(m.read_text().splitlines())) > 400}
    assert not long
    top = sorted(p.name for p in PACKAGE_DIR.glob("*.py"))
    assert len(top) <= 8, top


def test_every_module_says_what_it_computes_and_exports():
    for m in _modules():
        if m.name.startswith("_"):
            continue  # kernel templates, read as text
        tree = ast.parse(m.read_text())
        assert ast.get_docstring(tree), m
        if m.name != "__init__.py":
            assert any(isinstance(n, ast.Assign) and any(getattr(t, "id", "") == "__all__" for t in n.targets)
                       for n in tree.body), f"{m} has no __all__"


def test_package_inits_import_nothing():
    # A package's __init__ that imported its modules would tie every rule using one of them to all.
    for init in PACKAGE_DIR.rglob("__init__.py"):
        assert not _imports(init), init


def _front_end(script: Path) -> str:
    found = re.findall(r"^from cutterdyn\.stages\.(\w+) import", script.read_text(), re.M)
    assert len(found) == 1, f"{script.name} calls {found}: an adapter calls one front end"
    return found[0]


@pytest.mark.parametrize("script", sorted(SCRIPTS.glob("*.py")), ids=lambda p: p.stem)
def test_each_adapter_calls_one_thin_front_end_named_after_it(script):
    front = PACKAGE_DIR / "stages" / f"{_front_end(script)}.py"
    assert front.stem == script.stem
    assert len(front.read_text().splitlines()) <= 150


@pytest.mark.parametrize("script", sorted(SCRIPTS.glob("*.py")), ids=lambda p: p.stem)
@pytest.mark.slow
def test_a_rules_code_inputs_hold_everything_its_front_end_imports(script):
    """The rule's code inputs (the import scan of its adapter) against the transitive imports
    Python's parser finds: none missing."""
    listed = {Path(p).relative_to(PACKAGE_DIR).as_posix() for p in script_sources(script)}
    todo, seen = list(_imports_of_script(script)), set()
    while todo:
        m = todo.pop()
        if m in seen:
            continue
        seen.add(m)
        path = PACKAGE_DIR.joinpath(*m.split("."))
        path = path.with_suffix(".py") if path.with_suffix(".py").is_file() else path / "__init__.py"
        assert path.relative_to(PACKAGE_DIR).as_posix() in listed, f"{script.stem}: {m} is not among its inputs"
        todo += list(_imports(path))
    assert seen


def _imports_of_script(script: Path) -> set[str]:
    out = set()
    for node in ast.walk(ast.parse(script.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "cutterdyn":
            out.add(".".join(node.module.split(".")[1:]))
    return out


def test_every_rule_lists_its_adapters_sources():
    """Each rule with a script names that script's sources as its code input."""
    for smk in sorted((ROOT / "workflow" / "rules").glob("*.smk")):
        text = smk.read_text()
        for block in re.split(r"(?m)^\s*rule ", text)[1:]:
            script = re.search(r'script:\s*\n\s*"\.\./scripts/(\w+)\.py"', block)
            if script:
                assert f'code=rule_sources("{script.group(1)}")' in block, (smk.name, block.split(":")[0])


def test_every_rule_writes_a_benchmark_file():
    """Each rule times its job (bench_pipeline.py reads results/benchmarks/), a study's too."""
    for smk in sorted((ROOT / "workflow" / "rules").glob("*.smk")):
        for block in re.split(r"(?m)^rule ", smk.read_text())[1:]:
            assert re.search(r'benchmark:\s*\n\s*"results/benchmarks/', block), (smk.name, block.split(":")[0])


def test_the_package_map_is_the_docstrings_and_maps_every_subject():
    doc = (ROOT / "workflow" / "docs" / "package.md").read_text()
    assert doc == package_map(), ("workflow/docs/package.md and the docstrings disagree: run "
                                  "`python -m cutterdyn.pipeline.package_map > workflow/docs/package.md`")
    for pkg in sorted(p.parent.name for p in PACKAGE_DIR.glob("*/__init__.py")):
        assert f"## `{pkg}/`" in doc, f"the package map lacks {pkg}/"
    for m in PACKAGE_DIR.glob("*.py"):
        if m.name != "__init__.py":
            assert f"## `{m.name}`" in doc, f"the package map lacks {m.name}"


#: The paper's states and parameters (its built-in model's own names). Not R: the engine still
#: keys any continued parameter's values so inside (a point's ``R``, a row's ``R_from``), and the
#: files it writes name them after the model's own parameter.
PAPER_NAMES = {"I_q", "I_d", "alpha", "omega1", "omega2", "Kc", "Kn", "psi_f", "chi", "gamma", "kappa", "T_L"}
#: The modules of the engine folders that compute the paper's own stages on its built-in model
#: (its figure cases, its normal-form summary, its stability tables), which name its columns.
PAPER_MODULES = {"linear/analysis.py", "linear/maps.py", "linear/settings.py", "linear/temperature.py",
                 "nonlinear/analysis.py", "nonlinear/normal_form.py", "simulation/cases.py",
                 "simulation/chi_sweep.py", "figures/cases.py"}


def _named_strings(path: Path) -> set[str]:
    """The string constants of a module that are exactly a paper name (docstrings aside)."""
    tree = ast.parse(path.read_text())
    docs = {id(n.body[0].value) for n in ast.walk(tree)
            if isinstance(n, (ast.Module, ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)) and n.body
            and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant)}
    return {n.value for n in ast.walk(tree) if isinstance(n, ast.Constant) and isinstance(n.value, str)
            and id(n) not in docs and n.value in PAPER_NAMES}


@pytest.mark.parametrize("folder", ["bifurcation", "linear", "nonlinear", "simulation", "figures"])
def test_no_engine_module_names_the_papers_states_or_parameters(folder):
    """The analysis engine works for any model: its modules (but the paper's own stages, named
    above) hold no string that is one of the paper's state or parameter names."""
    named = {m.relative_to(PACKAGE_DIR).as_posix(): sorted(_named_strings(m))
             for m in sorted((PACKAGE_DIR / folder).rglob("*.py"))}
    assert {m for m in named if m in PAPER_MODULES and not named[m]} == set(), "listed but clean: drop it"
    assert {m: v for m, v in named.items() if v and m not in PAPER_MODULES} == {}
