"""The documents: the README short enough to read in five minutes, and every link of it and of
workflow/docs/*.md leading to a file that exists."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", *sorted((ROOT / "workflow" / "docs").glob("*.md"))]
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")


def test_the_readme_is_at_most_150_lines_and_opens_with_the_two_commands():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) <= 150
    blocks = re.findall(r"```bash\n(.*?)\n```", text, re.S)
    assert blocks[0].endswith("snakemake --cores 2") and "requirements.lock" in blocks[0]
    assert "requirements-test.lock" in blocks[1] and blocks[1].endswith("python -m pytest -q -n 2 --dist loadgroup")


def test_ci_runs_the_readmes_test_command():
    text = (ROOT / "README.md").read_text()
    command = re.findall(r"```bash\n(.*?)\n```", text, re.S)[1]
    assert command in (ROOT / ".ci" / "run").read_text()


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: p.name)
def test_every_link_leads_to_a_file(doc):
    targets = [t for t in LINK.findall(doc.read_text()) if not re.match(r"[a-z]+://|#|mailto:", t)]
    missing = [t for t in targets if not (doc.parent / t.split("#", 1)[0]).exists()]
    assert not missing, missing


def test_every_document_is_linked_from_the_readme():
    readme = (ROOT / "README.md").read_text()
    for doc in DOCS[1:]:
        assert f"(workflow/docs/{doc.name})" in readme, doc.name
