"""Shared fixtures: the derivation is computed once per test session."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def derivation():
    from cutterdyn.derivation import derive_all

    return derive_all()


@pytest.fixture(scope="session")
def stated_parameters():
    from cutterdyn.config import load_config, resolve_scenario

    return resolve_scenario(load_config(ROOT / "config.yaml"), "stated").parameters
