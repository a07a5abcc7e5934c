"""The report: rendered from a real (small) pipeline run, read back as a browser and a PDF
reader would, and re-rendered after a config change."""

from __future__ import annotations

import csv
import re
import shutil
from pathlib import Path

import pytest

from conftest import PIPELINE_CONFIG, ROOT, snakemake
from cutterdyn.report.collect import _equation_rows
from cutterdyn.report.equations import EquationError, render_equation


CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def run_dir(pipeline_run) -> Path:
    return pipeline_run


def _claim_rows(run_dir: Path) -> list[dict]:
    with open(run_dir / "results" / "claims.csv", newline="") as fh:
        return [r for r in csv.DictReader(fh) if r["scenario"] == "stated"]


def test_equation_svg_carries_escaped_source():
    svg = render_equation(r"\frac{a}{b} < c")
    assert svg.startswith("<svg") and 'class="eq"' in svg
    assert "<title>\\frac{a}{b} &lt; c</title>" in svg
    assert "<path" in svg


def test_a_step_with_an_abridged_form_is_typeset_abridged():
    full = r"\begin{aligned}\left[h\right]_{1} &= x + y + z \\ &\quad + w\end{aligned}"
    short = r"\begin{aligned}\left[h\right]_{1} &= x + y + z + \ldots\end{aligned}"
    rows = _equation_rows([{"key": "h", "latex": full, "abridged": {"latex": short, "terms": 4, "shown": 3}},
                           {"key": "J", "latex": "J = 1"}])
    assert rows[0]["svg"] == render_equation(short) and rows[0]["latex"] == full
    assert rows[0]["abridged"] == {"latex": short, "terms": 4, "shown": 3}
    assert rows[1]["svg"] == render_equation("J = 1") and rows[1]["abridged"] is None


def test_bad_latex_is_an_equation_error():
    with pytest.raises(EquationError, match="cannot typeset"):
        render_equation(r"\frac{a}{")


def test_html_lists_every_claim_with_its_verdict(run_dir):
    html = (run_dir / "results" / "report" / "report.html").read_text()
    for r in _claim_rows(run_dir):
        row = re.search(rf'<tr[^>]*id="claim-{re.escape(r["claim"])}-{r["variant"]}"[^>]*>(.*?)</tr>', html, re.S)
        assert row, f"claim {r['claim']} ({r['variant']}) missing from the HTML claims table"
        assert f"v-{r['verdict']}" in row.group(1)
        assert r["verdict"].replace("_", " ") in row.group(1)


def test_the_claims_added_from_the_paper_carry_verdicts_in_every_scenario(run_dir):
    from cutterdyn.claims.claims import VERDICTS

    with open(run_dir / "results" / "claims.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    scenarios = {r["scenario"] for r in rows}
    for cid in ("criticality_Kc1.5_Kn0.5", "criticality_Kc1.5_Kn10", "stable_area_larger"):
        mine = [r for r in rows if r["claim"] == cid]
        assert {(r["scenario"], r["variant"]) for r in mine} == {(s, v) for s in scenarios for v in ("derived", "printed")}
        assert all(r["verdict"] in VERDICTS for r in mine)
    html = (run_dir / "results" / "report" / "report.html").read_text()
    assert "On the paper's text: The text compares Kn = 10 with" in html


def test_config_markup_is_escaped(run_dir):
    html = (run_dir / "results" / "report" / "report.html").read_text()
    assert "Report test &lt;b&gt;not bold&lt;/b&gt; &amp; co" in html
    assert "<b>not bold</b>" not in html


def test_html_is_self_contained(run_dir):
    html = (run_dir / "results" / "report" / "report.html").read_text()
    # No script, stylesheet or image is fetched from anywhere: images are data: URIs.
    assert not re.search(r'(src|href)="(https?:)?//', html)
    assert re.findall(r'<img src="([^"]*)"', html) and all(
        s.startswith("data:image/png;base64,") for s in re.findall(r'<img src="([^"]*)"', html))


@pytest.mark.slow
def test_pdf_text_contains_the_claims_rows(run_dir):
    pypdf = pytest.importorskip("pypdf")
    from cutterdyn.report.collect import claim_sentence

    reader = pypdf.PdfReader(run_dir / "results" / "report" / "report.pdf")
    text = "".join(page.extract_text() for page in reader.pages)
    flat = re.sub(r"\s+", "", text)
    assert len(reader.pages) > 5
    for r in _claim_rows(run_dir):
        # Each claim is said as a sentence (its id is only an anchor, and a row of the appendix matrix).
        assert re.sub(r"\s+", "", claim_sentence(r))[:40] in flat, f"claim {r['claim']} missing from the PDF text"
        assert r["claim"] in flat
    for heading in ("Summary", "Claims", "Parameters", "Derivationaudit", "Linearstability",
                    "Nonlinearanalysis", "Simulations", "Continuation", "Provenance"):
        assert heading in flat


@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (Debian package 'chromium')")
@pytest.mark.slow
def test_html_renders_in_headless_chromium_without_console_errors(run_dir, tmp_path):
    sync_api = pytest.importorskip("playwright.sync_api")
    page_file = run_dir / "results" / "report" / "report.html"
    broken = tmp_path / "broken.html"
    broken.write_text('<html><body><img src="missing.png"><script>undefined_fn()</script></body></html>')

    def load(path: Path) -> tuple[list[str], list[str], Path]:
        errors, requests = [], []
        shot = tmp_path / f"{path.stem}.png"
        with sync_api.sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=[
                "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--no-first-run"])
            page = browser.new_page(viewport={"width": 1280, "height": 900})
            page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.on("requestfailed", lambda r: errors.append(f"failed: {r.url}"))
            page.on("request", lambda r: requests.append(r.url))
            page.goto(path.as_uri(), wait_until="load")
            page.screenshot(path=str(shot), full_page=False)
            browser.close()
        return errors, requests, shot

    # The check can fail: a page with a missing image and a script error is caught.
    errors, _, _ = load(broken)
    assert errors
    errors, requests, shot = load(page_file)
    assert errors == []
    assert all(u.startswith(("file:", "data:")) for u in requests), requests
    assert shot.stat().st_size > 10_000


def _browser(sync_api, p):
    return p.chromium.launch(executable_path=CHROMIUM, args=[
        "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--no-first-run"])


@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (Debian package 'chromium')")
@pytest.mark.slow
def test_html_has_no_horizontal_overflow_at_1280_px(run_dir, tmp_path):
    sync_api = pytest.importorskip("playwright.sync_api")
    wide = tmp_path / "wide.html"
    wide.write_text('<html><body><div style="width: 2000px">x</div></body></html>')
    measure = "[document.documentElement.scrollWidth, window.innerWidth]"
    with sync_api.sync_playwright() as p:
        browser = _browser(sync_api, p)
        page = browser.new_page(viewport={"width": 1280, "height": 900})
        page.goto(wide.as_uri())
        scroll, inner = page.evaluate(measure)
        assert scroll > inner  # the measure can fail
        page.goto((run_dir / "results" / "report" / "report.html").as_uri(), wait_until="load")
        scroll, inner = page.evaluate(measure)
        # Which elements stick out, should the check fail.
        culprits = page.evaluate("""Array.from(document.querySelectorAll('body *'))
            .filter(e => e.getBoundingClientRect().right > window.innerWidth + 1)
            .slice(0, 5).map(e => e.tagName + '.' + e.className + ' ' + (e.id || ''))""")
        browser.close()
    assert scroll <= inner, culprits


@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (Debian package 'chromium')")
@pytest.mark.slow
def test_the_claims_filter_shows_the_rows_asked_for(run_dir):
    """Playwright picks each filter and counts the visible rows against claims.csv."""
    sync_api = pytest.importorskip("playwright.sync_api")
    rows = _claim_rows(run_dir)
    expected = {
        (("verdict", "not_reproduced"),): sum(r["verdict"] == "not_reproduced" for r in rows),
        (("variant", "derived"),): sum(r["variant"] == "derived" for r in rows),
        (("section", "3"), ("variant", "printed")): sum(r["section"] == "3" and r["variant"] == "printed" for r in rows),
        (("fitted", "false"), ("verdict", "reproduced")): sum(r["fitted"] == "false" and r["verdict"] == "reproduced"
                                                             for r in rows),
    }
    with sync_api.sync_playwright() as p:
        browser = _browser(sync_api, p)
        page = browser.new_page(viewport={"width": 1280, "height": 900})
        page.goto((run_dir / "results" / "report" / "report.html").as_uri(), wait_until="load")
        visible = "#claims-table tr.claim:not([hidden])"
        assert page.locator(visible).count() == len(rows)
        for choice, n in expected.items():
            for key in ("verdict", "section", "variant", "fitted"):
                page.select_option(f'#claim-filter select[data-key="{key}"]', dict(choice).get(key, ""))
            assert page.locator(visible).count() == n, choice
            assert page.locator("#claim-count").inner_text() == f"{n} of {len(rows)} rows"
            # The rows left are the ones asked for.
            for key, value in choice:
                assert set(page.locator(visible).evaluate_all(f"rs => rs.map(r => r.dataset.{key})")) <= {value}
        browser.close()
    assert any(0 < n < len(rows) for n in expected.values())


def test_every_figure_is_shown_at_its_print_size(run_dir):
    """Figures are drawn at print size; the HTML shows each at that width, two to a row only
    when each fits half the page, so no font shrinks below the size it was drawn at."""
    from cutterdyn.figures.style import HALF_WIDTH_IN, PRINT_WIDTH_IN

    html = (run_dir / "results" / "report" / "report.html").read_text()
    imgs = re.findall(r'<img[^>]*style="width: ([0-9.]+)in"', html)
    assert imgs and len(imgs) == len(re.findall(r"<img ", html))
    assert max(map(float, imgs)) <= PRINT_WIDTH_IN + 0.01
    for cell in re.findall(r'<table class="figures">(.*?)</table>', html, re.S):
        widths = [float(w) for w in re.findall(r'style="width: ([0-9.]+)in"', cell)]
        assert all(w <= HALF_WIDTH_IN + 0.01 for w in widths), widths


@pytest.mark.slow
def test_the_main_body_fits_the_page_budget(run_dir):
    """At most 25 A4 pages before the appendices begin, and the contents list the appendices."""
    pypdf = pytest.importorskip("pypdf")
    reader = pypdf.PdfReader(run_dir / "results" / "report" / "report.pdf")
    flat = [re.sub(r"\s+", "", p.extract_text()) for p in reader.pages]
    first_appendix = next(i for i, t in enumerate(flat) if t.startswith("AppendixA.Everyscenario"))
    assert first_appendix <= 25, f"main body runs to {first_appendix} pages"
    assert "Appendices" in flat[1] and "H.Provenance" in flat[1]


@pytest.mark.slow
def test_changing_a_caption_reruns_only_the_report(run_dir, tmp_path):
    # On a copy of the run, so that the shared run stays as the default config made it.
    run_dir = shutil.copytree(run_dir, tmp_path / "run", symlinks=True)
    # A no-change rerun does nothing.
    proc = snakemake(run_dir, "-n")
    assert proc.returncode == 0 and "Nothing to be done" in proc.stdout + proc.stderr, proc.stdout[-3000:]
    override = tmp_path / "caption.yaml"
    override.write_text('simulation:\n  cases:\n    fig3: {caption: "A changed caption for Fig 3"}\n')
    dry = snakemake(run_dir, "--configfile", str(PIPELINE_CONFIG), str(override), "-n")
    assert dry.returncode == 0, dry.stderr[-3000:]
    jobs = set(re.findall(r"^rule (\w+):", dry.stdout + dry.stderr, re.M))
    # Only the report shows captions: nothing else reruns.
    assert jobs - {"all"} == {"report"}, jobs
    run = snakemake(run_dir, "--configfile", str(PIPELINE_CONFIG), str(override))
    assert run.returncode == 0, run.stderr[-3000:]
    html = (run_dir / "results" / "report" / "report.html").read_text()
    assert "A changed caption for Fig 3" in html


def test_erratum_findings_say_stable_or_unstable_from_the_scan():
    from cutterdyn.report.findings import _erratum_findings

    data = {
        "variants": ["derived", "printed"],
        "erratum": {"differences": [{"equation": "(17)", "state": "omega1"}],
                    "consequences": {"scenarios": [{"scenario": "a", "printed_only": ["R0"], "derived_only": []}]},
                    "reachability": []},
        "temperature": {"rows": {"a": [{"variant": "printed"}], "b": []}},
        "max_re": {"a": {"derived": (-2.0, -0.5), "printed": (-1.0, 1.0)},
                   "b": {"derived": (-2.0, -0.1), "printed": (0.2, 3.0)}},
    }
    text = " ".join(_erratum_findings(data))
    assert "differ only in the omega1 equation of (17)" in text
    assert "Derived model: no crossing" in text and "in a, b the equilibrium is stable throughout" in text
    assert "at most -0.1 1/s" in text
    assert "Printed model: no crossing of the imaginary axis in the searched range of R in scenario(s) b" in text
    assert "in b it is unstable throughout" in text
    assert "1 claim holds only under the paper's printed model" in text


def test_every_verdict_sentence_carries_the_number_of_the_file_it_cites(run_dir):
    """Page 1: each sentence's number is read here from the result file it names (not typed in)."""
    from cutterdyn.report.findings import format_number
    from cutterdyn.report.verdict import resolve_number, verdict_sentences

    results = run_dir / "results"
    sentences = verdict_sentences(results, "stated", ["stated"], ["derived", "printed"])
    assert sentences
    for s in sentences:
        value = resolve_number(results, s)
        assert value == pytest.approx(s["value"], rel=1e-12, abs=0.0), s["text"]
        assert format_number(value, s["digits"]) in s["text"], s["text"]
        assert s["anchor"].startswith("#") and s["source"].startswith("results/")


def test_the_pdf_opens_with_the_verdict(run_dir):
    pypdf = pytest.importorskip("pypdf")
    from cutterdyn.report.verdict import verdict_sentences

    first = pypdf.PdfReader(run_dir / "results" / "report" / "report.pdf").pages[0].extract_text()
    flat = re.sub(r"\s+", "", first)
    assert "Theverdictinbrief" in flat
    for s in verdict_sentences(run_dir / "results", "stated", ["stated"], ["derived", "printed"])[:2]:
        assert re.sub(r"\s+", "", s["text"])[:40] in flat


def test_the_provenance_lists_every_job_of_the_run(run_dir):
    """Each benchmark file the run wrote (one per job; the report's own is written after it
    renders) has its row in the provenance table."""
    html = (run_dir / "results" / "report" / "report.html").read_text()
    table = html[html.index("Duration per job"):]
    table = table[:table.index("</table>")]
    listed = set(re.findall(r"<tr><td>([^<]+)</td>", table))
    root = run_dir / "results" / "benchmarks"
    written = {p.relative_to(root).with_suffix("").as_posix() for p in root.rglob("*.tsv")} - {"report"}
    assert written and written == listed, (written - listed, listed - written)


@pytest.mark.slow
def test_a_long_unbroken_word_wraps_and_stays_whole_in_the_pdf(tmp_path):
    """A 20,000-character word in a paragraph, under the report's stylesheet: every character of
    it is in the PDF's text (it ran off the page edge and was cut before), and the provenance's
    config dump shows such a value abridged with its length."""
    weasyprint = pytest.importorskip("weasyprint")
    pypdf = pytest.importorskip("pypdf")
    from cutterdyn.report.provenance import abridge_long_values

    word = "".join("abcdefghij"[i % 10] for i in range(20000))
    html = f"<html><body><h1>{word[:3000]}</h1><p>{word}</p></body></html>"
    css = weasyprint.CSS(filename=str(ROOT / "report" / "style.css"))
    weasyprint.HTML(string=html).write_pdf(tmp_path / "long.pdf", stylesheets=[css])
    text = "".join(page.extract_text() for page in pypdf.PdfReader(tmp_path / "long.pdf").pages)
    assert sum(text.count(c) for c in "abcdefghij") == 20000 + 3000  # none cut at the edge
    shown = abridge_long_values({"title": word, "n": 1, "cases": [{"caption": word}]})
    assert shown["title"].endswith("(20000 characters)") and len(shown["title"]) < 200
    assert shown["cases"][0]["caption"] == shown["title"] and shown["n"] == 1


def test_the_contents_number_the_sections_as_their_headings_do(run_dir):
    """One numbering: the n-th entry of the contents' list is the section whose heading reads n."""
    import re

    html = (run_dir / "results" / "report" / "report.html").read_text()
    toc = html[html.index('<nav class="toc">'):html.index("</nav>")]
    main = toc[toc.index("<ol>"):toc.index("</ol>")]
    ids = re.findall(r'href="#([\w-]+)"', main)
    assert len(ids) >= 9
    for n, id_ in enumerate(ids, start=1):
        heading = re.search(rf'<h2 id="{id_}"[^>]*>([^<]*)</h2>', html)
        assert heading and heading.group(1).startswith(f"{n}. "), (id_, heading and heading.group(1))


def test_a_glyph_the_pdf_fonts_lack_is_shown_by_its_code_point(tmp_path):
    """An emoji in a title: the HTML keeps it, the PDF shows "[U+1F600]" where it drew an empty box."""
    pypdf = pytest.importorskip("pypdf")
    pytest.importorskip("weasyprint")
    from cutterdyn.report.render import render_pdf, visible_glyphs

    assert visible_glyphs("drive \U0001F600 test é") == "drive [U+1F600] test é"
    (tmp_path / "e.pdf").write_bytes(render_pdf("<html><body><h1>drive \U0001F600</h1></body></html>", tmp_path))
    assert "[U+1F600]" in pypdf.PdfReader(tmp_path / "e.pdf").pages[0].extract_text()
