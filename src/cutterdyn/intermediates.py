"""Validated reading of the intermediate files one stage hands to the next.

Every result file a stage reads goes through :func:`read_table` (CSV) or
:func:`read_document` (JSON), which check it against its kind's own schema: the columns,
that the file is not empty where emptiness cannot be legitimate (a table always has its
header; a stage that finds nothing writes the header alone, which says so), that key
cells are present and numbers finite. A damaged file is one :class:`IntermediateError`
line naming the file and what is wrong, never a traceback or a silently different result.
"""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path
from typing import Any, Mapping

from .names import PARAMETER_NAMES

__all__ = ["IntermediateError", "read_table", "read_document", "TABLES", "DOCUMENTS"]


class IntermediateError(ValueError):
    """An intermediate file is missing, empty, truncated or malformed."""

    def __init__(self, path: str | Path, problem: str):
        self.path, self.problem = str(path), problem
        super().__init__(f"damaged intermediate file: {path}: {problem}")


#: CSV kinds: (columns that must be present, columns whose cells must be finite numbers,
#: columns whose cells must be non-empty).
TABLES: dict[str, tuple[tuple[str, ...], tuple[str, ...], tuple[str, ...]]] = {
    "hopf_points": (("variant", "system", "Kc", "R0", "omega0", "kind", "boundary"), ("Kc", "R0"),
                    ("variant", "system", "kind", "boundary")),
    "gain_crossings": (("variant", "gain", "R", "value", "kind", "omega0", "direction", "eig_agrees"), ("R",),
                       ("variant", "gain", "kind")),
    "simulation_summary": (("case", "variant", "system", "R", "Kc", "Kn", "outcome", "amplitude_omega1"),
                           ("R", "Kc", "Kn"), ("case", "variant", "system", "outcome")),
    # A case's trajectories (a controller law adds its own states' columns).
    "trajectory": (("variant", "t", "alpha", "omega1", "omega2"), ("t", "alpha", "omega1", "omega2"), ("variant",)),
    "lyapunov": (("variant", "system", "Kc", "R0", "omega0", "boundary", "l1_expression"), ("Kc", "R0", "omega0"),
                 ("variant", "system", "boundary", "l1_expression")),
    "branch": (("variant", "system", "Kc", "Kn", "branch", "kind", "R", "amplitude_omega1", "period", "stable"),
               ("Kc", "Kn", "R", "amplitude_omega1"), ("variant", "system", "branch", "kind", "stable")),
}

#: JSON kinds: the keys a document must have.
DOCUMENTS: dict[str, tuple[str, ...]] = {
    "parameters": ("parameters", "provenance", "title"),
    "fit": ("name", "variant", "fitted", "free", "targets", "held_out", "admissible"),
    "normal_form": (),
    "claim_values": (),
    "model": ("variant", "system", "states", "parameters", "rhs"),
    # A study's model record (cutterdyn.stages.model_record).
    "study_model": ("model", "form", "state_model", "steps", "balance_residual", "balanced", "singular_factors"),
}


def _finite(cell: str) -> bool:
    try:
        return math.isfinite(float(cell))
    except ValueError:
        return False


def _text(path: Path, empty_hint: str = "") -> str:
    """The file's text; unreadable or empty is an error naming it."""
    try:
        text = path.read_text()
    except OSError as exc:
        raise IntermediateError(path, f"cannot be read ({exc.strerror or exc})") from None
    if not text.strip():
        raise IntermediateError(path, "is empty" + empty_hint)
    return text


def read_table(path: str | Path, kind: str) -> list[dict[str, str]]:
    """Rows of a CSV intermediate of ``kind`` (see :data:`TABLES`), checked."""
    columns, numeric, required = TABLES[kind]
    path = Path(path)
    text = _text(path, " (a stage that finds nothing still writes the header)")
    try:
        rows = list(csv.DictReader(io.StringIO(text, newline="")))
        header = next(csv.reader(io.StringIO(text, newline="")))
    except csv.Error as exc:
        raise IntermediateError(path, f"is not valid CSV ({exc})") from None
    missing = [c for c in columns if c not in header]
    if missing:
        raise IntermediateError(path, f"lacks the column(s) {', '.join(missing)} of a {kind} table")
    for i, r in enumerate(rows, start=2):
        if None in r or any(v is None for v in r.values()):
            raise IntermediateError(path, f"line {i} has {len(header) + len(r.get(None) or [])} cells or fewer "
                                          f"than the {len(header)} columns (truncated?)")
        for c in required:
            if r[c] == "":
                raise IntermediateError(path, f"line {i}: column {c} is empty")
        for c in numeric:
            if not _finite(r[c]):
                raise IntermediateError(path, f"line {i}: column {c} = {r[c]!r} is not a finite number")
    return rows


def read_document(path: str | Path, kind: str) -> Any:
    """A JSON intermediate of ``kind`` (see :data:`DOCUMENTS`), checked."""
    path = Path(path)
    text = _text(path)
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise IntermediateError(path, f"is not valid JSON at line {exc.lineno} (truncated?)") from None
    keys = DOCUMENTS[kind]
    if not isinstance(data, Mapping):
        raise IntermediateError(path, f"must hold a JSON object, not {type(data).__name__}")
    missing = [k for k in keys if k not in data]
    if missing:
        raise IntermediateError(path, f"lacks the key(s) {', '.join(missing)} of a {kind} document")
    if kind == "parameters":
        params = data["parameters"]
        # The paper's parameters, and any a scenario's laws add.
        for name in list(PARAMETER_NAMES) + sorted(set(params) - set(PARAMETER_NAMES) if isinstance(params, Mapping) else []):
            v = params.get(name) if isinstance(params, Mapping) else None
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
                raise IntermediateError(path, f"parameters.{name} = {v!r} is not a finite number")
    if kind == "fit":
        for name, v in (data["fitted"] or {}).items():
            if not isinstance(v, (int, float)) or not math.isfinite(v):
                raise IntermediateError(path, f"fitted.{name} = {v!r} is not a finite number")
    return data
