"""Front end of rule ``compile_kernels``: the model-independent kernels, compiled into the kernel cache."""

from __future__ import annotations

from pathlib import Path

from ..files import write_json
from ..simulation.kernels.compiled import compile_kernels

__all__ = ["run_compile_kernels"]


def run_compile_kernels(out: str | Path) -> None:
    """Compile (or load) every model-independent kernel and write the record ``kernels.json``."""
    write_json(compile_kernels(), out)
