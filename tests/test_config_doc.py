"""The config reference (workflow/docs/config.md, cutterdyn.pipeline.config_doc): generated from
the schema, every key described, and the committed document the one the schema gives today."""

from pathlib import Path

import yaml

from cutterdyn.pipeline.config import load_schema
from cutterdyn.pipeline.config_doc import config_reference, schema_rows

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "workflow" / "docs" / "config.md"


def test_the_committed_reference_is_the_schemas():
    assert DOC.read_text() == config_reference(), (
        "workflow/docs/config.md and the schema disagree: run "
        "`python -m cutterdyn.pipeline.config_doc > workflow/docs/config.md`")


def test_every_key_of_the_schema_is_described():
    assert [path for path, _, _, text in schema_rows(load_schema()) if not text] == []


def _paths(node, prefix=""):
    """The key paths of a config, a mapping under a free name written <name>, a list's items []."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield f"{prefix}.{k}" if prefix else k
            yield from _paths(v, f"{prefix}.{k}" if prefix else k)
    elif isinstance(node, list) and node and all(isinstance(v, dict) for v in node):
        for v in node:
            yield from _paths(v, f"{prefix}[]")


def _documented(path, rows):
    """Whether a config's key path is a row's, a free name matching <name>."""
    parts = path.replace("[]", ".[]").split(".")
    for row in rows:
        want = row.replace("[]", ".[]").split(".")
        if len(want) == len(parts) and all(w in (p, "<name>") for w, p in zip(want, parts)):
            return True
    return False


def test_every_key_the_shipped_configs_use_is_in_the_reference():
    """A second route to the same truth: the keys the default config and the examples use, read
    from the configs themselves, each one the reference has."""
    rows = {path for path, *_ in schema_rows(load_schema())}
    configs = [ROOT / "config.yaml", *sorted((ROOT / "workflow" / "examples").rglob("*.yaml"))]
    missing = {(c.name, p) for c in configs for p in _paths(yaml.safe_load(c.read_text()))
               if not _documented(p, rows)}
    # A scenario's parameters hold the paper's names, which the reference lists; a case's x0 is a list of numbers.
    assert not missing, sorted(missing)[:20]


def test_a_small_schema_gives_its_rows():
    schema = {"$defs": {"pos": {"type": "number", "exclusiveMinimum": 0, "description": "a positive number"}},
              "type": "object", "required": ["a"],
              "properties": {"a": {"type": "object", "description": "section a",
                                   "additionalProperties": {"$ref": "#/$defs/pos"}},
                             "b": {"type": "array", "minItems": 2, "maxItems": 2, "items": {"type": "number"},
                                   "description": "a | pair"},
                             "c": {"enum": ["x", "y"], "description": "a choice"}}}
    assert list(schema_rows(schema)) == [
        ("a", "object", True, "section a"),
        ("a.<name>", "number, > 0", False, "a positive number"),
        ("b", "list of 2 (number)", False, "a \\| pair"),
        ("c", "one of `x`, `y`", False, "a choice"),
    ]
    doc = config_reference(schema)
    assert "## `a`\n\nsection a\n" in doc and "| `a.<name>` | number, > 0 |  | a positive number |" in doc
