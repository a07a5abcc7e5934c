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
