"""Render the report's jinja2 templates to HTML, and the same HTML to PDF with WeasyPrint."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Mapping

import jinja2
from markupsafe import Markup

from ..files import write_bytes, write_text
from .findings import format_number

__all__ = ["render_html", "render_pdf", "visible_glyphs", "write_report", "TEMPLATE"]

TEMPLATE = "report.html.j2"
_VERDICT_MARK = {"reproduced": "✓", "not_reproduced": "✗", "not_checkable": "?"}


def _verdict(v: str) -> Markup:
    # Colour for the eye, a mark and words for black-and-white print.
    label = v.replace("_", " ")
    return Markup('<span class="verdict v-{0}">{1} {2}</span>').format(v, _verdict_mark(v), label)


def _verdict_mark(v: str) -> str:
    return _VERDICT_MARK.get(v, "·")


def _environment(template_dir: str | Path) -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(template_dir)),
        # Every config string (a scenario title with markup in it) appears as text.
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters["num"] = format_number
    env.filters["verdict"] = _verdict
    env.filters["verdict_mark"] = _verdict_mark
    # Equation SVGs are produced by ziamath from our own LaTeX (the LaTeX itself is
    # escaped inside <title>), so they are trusted markup.
    env.filters["svg"] = Markup
    return env


def render_html(data: Mapping, template_dir: str | Path, template: str = TEMPLATE) -> str:
    """Render the report's HTML from the collected data (see :func:`collect_report`); ``template``:
    another of ``template_dir``'s (a study's report)."""
    return _environment(template_dir).get_template(template).render(**data)


#: Characters beyond the Basic Multilingual Plane (emoji and the like): the report's fonts have
#: no glyph for them, and WeasyPrint would draw an empty box.
_ASTRAL = re.compile("[\U00010000-\U0010FFFF]")


def visible_glyphs(html: str) -> str:
    """``html`` with each character the PDF's fonts cannot draw replaced visibly, as ``[U+1F600]``."""
    return _ASTRAL.sub(lambda m: f"[U+{ord(m.group()):04X}]", html)


def render_pdf(html: str, base_url: str | Path) -> bytes:
    """Typeset the report's HTML as PDF (print stylesheet of the same template); characters its
    fonts lack are shown by their code point (:func:`visible_glyphs`)."""
    import weasyprint  # imported here: it loads pango, which only this step needs

    return weasyprint.HTML(string=visible_glyphs(html), base_url=str(base_url)).write_pdf()


def write_report(data: Mapping, template_dir: str | Path, html_path: str | Path,
                 pdf_path: str | Path | None = None, template: str = TEMPLATE) -> None:
    """Render and write ``report.html`` and, if asked, ``report.pdf`` (each atomically)."""
    html = render_html(data, template_dir, template)
    write_text(html, html_path)
    if pdf_path is not None:
        write_bytes(render_pdf(html, template_dir), pdf_path)
