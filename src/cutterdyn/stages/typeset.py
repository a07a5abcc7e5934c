"""Front end of rule ``typeset``: the report's equations typeset ahead of the report."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

from ..report.collect import typeset_report

__all__ = ["run_typeset"]


def run_typeset(results: str | Path, focus: str, variants: Sequence[str], out: str | Path) -> None:
    """Typeset every equation the report shows (the derivation's and the focus scenario's
    multiple-scales steps) to ``equations.json``."""
    typeset_report(results, focus, variants, out)
