"""The config reference (``workflow/docs/config.md``), generated from the config schema's
descriptions: every key, its type and bounds, whether it is required, and what it means.

Run ``python -m cutterdyn.pipeline.config_doc > workflow/docs/config.md`` after editing the
schema; ``tests/test_config_doc.py`` fails while the two disagree.
"""

from __future__ import annotations

import json
import re
from typing import Any, Iterator, Mapping

__all__ = ["config_reference", "schema_rows"]

_HEADER = """<!-- Generated from src/cutterdyn/schemas/config.schema.yaml by
     `python -m cutterdyn.pipeline.config_doc > workflow/docs/config.md`: edit the schema, not this file. -->
# Config reference

Every key a config may hold, with its type, its bounds and what it means, as the schema
(`src/cutterdyn/schemas/config.schema.yaml`) gives them; `<name>` stands for a name of your
choice (a scenario's, a model's, a case's), `[]` for each item of a list. A bad value stops the
run before any job with one line naming the key. Checks a schema cannot express (a range's
lower bound below its upper, names that must refer to a defined scenario, a model's
equations) are made in `cutterdyn.pipeline.config`; `models.md` says how a model is written.
"""


def _resolve(node: Any, schema: Mapping) -> dict:
    """``node`` with its ``$ref`` (into ``$defs``) merged under its own keys."""
    if not isinstance(node, Mapping):
        return {}
    node = dict(node)
    while "$ref" in node:
        target = node.pop("$ref")
        name = target.rsplit("/", 1)[-1]
        node = {**schema["$defs"][name], **node}
    return node


def _text(s: Any) -> str:
    return re.sub(r"\s+", " ", str(s)).strip().replace("|", "\\|")


def _type(node: Mapping, schema: Mapping) -> str:
    """The node's type, in words: its JSON type or its choices, with its bounds."""
    if "const" in node:
        return f"`{json.dumps(node['const'])}`"
    if "enum" in node:
        return "one of " + ", ".join(f"`{v}`" for v in node["enum"])
    for comb in ("oneOf", "anyOf"):
        if comb in node and "type" not in node:
            return " or ".join(_type(_resolve(alt, schema), schema) for alt in node[comb])
    kind = node.get("type", "")
    kind = " or ".join(kind) if isinstance(kind, list) else kind
    if kind == "array":
        items = _resolve(node.get("items"), schema)
        inner = "objects" if items.get("properties") else (_type(items, schema) or "values")
        n = (node.get("minItems"), node.get("maxItems"))
        size = (f" of {n[0]}" if n[0] == n[1] and n[0] is not None
                else f" of {n[0]} or more" if n[0] and n[1] is None
                else f" of {n[0]} to {n[1]}" if n[0] is not None and n[1] is not None else "")
        kind = f"list{size} ({inner})"
    bounds = []
    for key, sign in (("exclusiveMinimum", ">"), ("minimum", "≥"), ("exclusiveMaximum", "<"), ("maximum", "≤")):
        if key in node:
            bounds.append(f"{sign} {node[key]:g}")
    if "pattern" in node and kind == "string":
        bounds.append("a name")
    return kind + (f", {', '.join(bounds)}" if bounds else "")


def schema_rows(schema: Mapping) -> Iterator[tuple[str, str, bool, str]]:
    """Each key of the schema, depth first in the schema's order: ``(path, type, required,
    description)``, a path once (its first description where several alternatives give it)."""
    seen: dict[str, int] = {}
    rows: list[list] = []

    def walk(node: Any, path: str, required: bool) -> None:
        node = _resolve(node, schema)
        if path in seen:
            row = rows[seen[path]]
            row[3] = row[3] or _text(node.get("description", ""))
        else:
            seen[path] = len(rows)
            rows.append([path, _type(node, schema), required, _text(node.get("description", ""))])
        req = set(node.get("required", []))
        for k, sub in (node.get("properties") or {}).items():
            walk(sub, f"{path}.{k}" if path else k, k in req)
        extra = node.get("additionalProperties")
        if isinstance(extra, Mapping) and _resolve(extra, schema):
            walk(extra, f"{path}.<name>", False)
        items = _resolve(node.get("items"), schema)
        if items.get("properties"):
            walk(items, f"{path}[]", False)
        for comb in ("oneOf", "anyOf", "allOf"):
            for alt in node.get(comb, []):
                alt = _resolve(alt, schema)
                for k, sub in (alt.get("properties") or {}).items():
                    walk(sub, f"{path}.{k}" if path else k, False)
                if "then" in alt:
                    walk_properties(alt["then"], path)
        if "then" in node:
            walk_properties(node["then"], path)

    def walk_properties(node: Any, path: str) -> None:
        for k, sub in (_resolve(node, schema).get("properties") or {}).items():
            if f"{path}.{k}" in seen:
                walk(sub, f"{path}.{k}", False)

    walk(schema, "", True)
    return (tuple(r) for r in rows[1:])


def config_reference(schema: Mapping | None = None) -> str:
    """The config reference in Markdown: a section per top-level key, a table of its keys."""
    if schema is None:
        from .config import load_schema

        schema = load_schema()
    out = [_HEADER]
    for path, kind, required, text in schema_rows(schema):
        top = "." not in path and "[" not in path
        if top:
            out.append(f"\n## `{path}`\n\n{text or '(no description)'}\n\n"
                       f"| key | type | required | meaning |\n|---|---|---|---|")
        out.append(f"| `{path}` | {kind} | {'yes' if required else ''} | {text} |")
    return "\n".join(out) + "\n"


if __name__ == "__main__":  # pragma: no cover
    import sys

    sys.stdout.write(config_reference())
