"""Front end of rule ``report``: the results collected and rendered to HTML and PDF."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

from ..files import read_json
from ..report.collect import collect_report
from ..report.equations import preload_equations
from ..report.provenance import collect_provenance
from ..report.render import write_report

__all__ = ["run_report"]


def run_report(results: str | Path, config: Mapping, equations: str | Path, templates: str | Path,
               benchmarks: Sequence[str], html: str | Path, pdf: str | Path) -> None:
    """Render the report from ``results`` with the templates in ``templates`` (the project's
    ``report/`` folder): the typeset equations, the provenance (with each job's benchmark file),
    every section's data."""
    preload_equations(read_json(equations))
    templates = Path(templates)
    provenance = collect_provenance(config, templates.parent, benchmarks, Path(results) / "benchmarks")
    data = collect_report(results, config, provenance)
    write_report(data, templates, html, pdf)
