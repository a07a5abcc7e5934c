"""The report: collect results, render the jinja2 templates in ``report/`` to HTML and PDF."""

from .collect import collect_report, typeset_report
from .equations import preload_equations, render_equation
from .provenance import collect_provenance
from .render import render_html, render_pdf, write_report

__all__ = ["collect_report", "typeset_report", "preload_equations", "collect_provenance", "render_equation", "render_html", "render_pdf",
           "write_report"]
