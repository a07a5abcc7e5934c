"""The paper's claims as data, the verdict logic, and ``claims.csv``.

Claims live in ``data/claims.yaml`` (the only place the paper's reported numbers are
written). Each pipeline stage writes the values it computes as a ``claim_values``
JSON mapping ``{variant: {claim_id: {"value": ..., "note": ...}}}``; equation claims
are judged from the derivation audit. A claim no stage has computed is
``not_checkable`` with the reason, never absent.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from decimal import Decimal
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterable, Mapping, Sequence

import jsonschema
import yaml

from ..files import write_csv, write_text

if TYPE_CHECKING:  # the audit imports sympy, which the workflow's config check must not wait for
    from ..model.audit import AuditRow

__all__ = [
    "VERDICTS",
    "ClaimsError",
    "Claim",
    "ClaimResult",
    "load_claims",
    "judge_claim",
    "evaluate_claims",
    "read_claim_values",
    "write_claim_values",
    "write_claims_csv",
    "CLAIMS_COLUMNS",
]

VERDICTS = ("reproduced", "not_reproduced", "not_checkable")
CLAIMS_COLUMNS = ("claim", "section", "source", "quantity", "paper_value", "computed_value", "tolerance",
                  "verdict", "variant", "scenario", "fitted", "stage", "note", "remark")

_CLAIMS_PATH = Path(str(resources.files("cutterdyn") / "data" / "claims.yaml"))
_SCHEMA_PATH = Path(str(resources.files("cutterdyn") / "schemas" / "claims.schema.yaml"))


class ClaimsError(ValueError):
    """The claims data are invalid: one line naming the file, the claim and the field."""

    def __init__(self, claim: str, field: str, value: Any, problem: str, path: str | Path | None = None):
        self.claim, self.field, self.value, self.problem = claim, field, value, problem
        where = f"{path}: " if path is not None else ""
        super().__init__(f"claims error: {where}claim {claim!r}: {field} = {value!r}: {problem}")


@dataclass(frozen=True)
class Claim:
    """One claim of the paper.

    Attributes
    ----------
    id, source, quantity, kind, stage : str
    section : int
        Section of the paper the claim is made in (2 model, 3 original system, 4 control).
    paper_value : float, str, bool or None
        None for ``equation`` claims (the paper claims its equation follows).
    tolerance : dict
        ``{"abs": x}`` or ``{"rel": x}`` for numbers; empty otherwise.
    accept : tuple of str
        Outcomes accepted for a ``category`` claim (paper_value among them).
    audit : str
        Audit-label prefix for ``equation`` claims.
    measure : str
        What a stage computes for the claim (see :mod:`cutterdyn.claims.measures`).
    at : dict
        Where: system, gains, R, which eigenvalue. The paper's conditions, not results.
    remark : str
        What the reader of the claim should know of the paper's text: a typo and the reading
        taken, a symbol it never defines.
    """

    id: str
    section: int
    source: str
    quantity: str
    kind: str
    stage: str
    paper_value: Any = None
    tolerance: dict = field(default_factory=dict)
    accept: tuple[str, ...] = ()
    audit: str = ""
    measure: str = ""
    at: dict = field(default_factory=dict)
    remark: str = ""

    def abs_tolerance(self) -> float:
        """The absolute tolerance of a number claim."""
        if "abs" in self.tolerance:
            return float(self.tolerance["abs"])
        if "rel" in self.tolerance:
            return float(self.tolerance["rel"]) * abs(float(self.paper_value))
        # Half a unit in the last printed digit: the computed value must round to it.
        exponent = Decimal(repr(float(self.paper_value))).normalize().as_tuple().exponent
        return 0.5 * 10.0 ** exponent

    def tolerance_text(self) -> str:
        """The tolerance as shown in ``claims.csv``."""
        if self.kind == "number":
            if "rel" in self.tolerance:
                return f"rel {self.tolerance['rel']:g}"
            return f"abs {self.abs_tolerance():.3g}"
        if self.kind == "category" and self.accept:
            return "one of " + "|".join(self.accept)
        return "exact"

    def paper_text(self) -> str:
        """The paper's value as shown in ``claims.csv``."""
        if self.kind == "equation":
            return "follows"
        if isinstance(self.paper_value, bool):
            return str(self.paper_value).lower()
        return str(self.paper_value)


@dataclass(frozen=True)
class ClaimResult:
    """A judged claim: one row of ``claims.csv``."""

    claim: Claim
    computed: str
    verdict: str
    note: str
    variant: str
    scenario: str
    fitted: bool = False

    def row(self) -> dict[str, str]:
        """The row as column name -> text."""
        c = self.claim
        return {
            "claim": c.id, "section": str(c.section), "source": c.source, "quantity": c.quantity, "paper_value": c.paper_text(),
            "computed_value": self.computed, "tolerance": c.tolerance_text(), "verdict": self.verdict,
            "variant": self.variant, "scenario": self.scenario, "fitted": "true" if self.fitted else "false",
            "stage": c.stage, "note": self.note, "remark": c.remark,
        }


def load_claims(path: str | Path | None = None) -> list[Claim]:
    """Load and validate the claims data.

    Parameters
    ----------
    path : path, optional
        A claims YAML file; by default the paper's claims shipped with the package.
    """
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml's parser where PyYAML has it
    path = Path(path or _CLAIMS_PATH)
    data = yaml.load(path.read_text(), Loader=loader)
    _check_schema(data, yaml.load(_SCHEMA_PATH.read_text(), Loader=loader), path)
    claims = []
    seen = set()
    for item in data["claims"]:
        if item["id"] in seen:
            raise ClaimsError(item["id"], "id", item["id"], "is the id of an earlier claim too", path)
        seen.add(item["id"])
        claims.append(Claim(
            id=item["id"], section=int(item["section"]), source=item["source"], quantity=item["quantity"], kind=item["kind"],
            stage=item["stage"], paper_value=item.get("paper_value"),
            tolerance=dict(item.get("tolerance", {})), accept=tuple(item.get("accept", ())),
            audit=item.get("audit", ""), measure=item.get("measure", ""), at=dict(item.get("at", {})),
            remark=item.get("remark", ""),
        ))
    return claims


def _check_schema(data: Any, schema: Mapping, path: Path) -> None:
    """The claims data against their schema: the first problem (the deepest, in a fixed order) as
    one :class:`ClaimsError` line naming the file, the claim and the field."""
    errors = []
    for e in jsonschema.Draft202012Validator(schema).iter_errors(data):
        errors.extend(e.context or [e])
    if not errors:
        return
    e = sorted(errors, key=lambda e: (-len(e.absolute_path), [str(k) for k in e.absolute_path], e.validator))[0]
    where = list(e.absolute_path)
    claim = "<file>"
    if len(where) >= 2 and where[0] == "claims" and isinstance(where[1], int):
        item = data["claims"][where[1]]
        claim = str(item.get("id", f"#{where[1] + 1}")) if isinstance(item, Mapping) else f"#{where[1] + 1}"
        where = where[2:]
    field_ = ".".join(str(k) for k in where) or "<claim>"
    problem = e.message if e.validator != "enum" else "must be one of " + ", ".join(map(str, e.validator_value))
    raise ClaimsError(claim, field_, e.instance if where else "...", problem, path)


def _format_number(x: float, tol: float) -> str:
    """Format a computed number with a precision that resolves its tolerance."""
    if not math.isfinite(x):
        return str(x)
    digits = max(0, -math.floor(math.log10(tol)) + 1) if tol > 0 else 6
    return f"{x:.{min(digits, 12)}f}" if abs(x) < 1e6 else f"{x:.6g}"


def judge_claim(claim: Claim, value: Mapping[str, Any] | None, audit_rows: Sequence[AuditRow] = ()
                ) -> tuple[str, str, str]:
    """Judge one claim.

    Parameters
    ----------
    claim : Claim
    value : mapping or None
        ``{"value": ..., "note": ...}`` from a stage, or None if no stage computed it;
        ``{"absent": true, "note": ...}`` when the stage found the quantity does not exist.
    audit_rows : sequence of AuditRow
        Used by ``equation`` claims.

    Returns
    -------
    (computed_text, verdict, note)
    """
    if claim.kind == "equation":
        rows = [r for r in audit_rows if r.equation == claim.audit
                or r.equation.startswith(claim.audit + " ")]
        if not rows:
            return "", "not_checkable", f"the audit has no row for {claim.audit}"
        bad = [r for r in rows if r.status != "agrees"]
        if not bad:
            return "agrees", "reproduced", rows[0].note
        return "differs", "not_reproduced", "; ".join(f"{r.equation}: {r.note}" for r in bad)
    if value is not None and value.get("absent"):
        # The stage computed that the quantity does not exist (e.g. no Hopf point).
        return "none", "not_reproduced", value.get("note", "")
    if value is None or value.get("value") is None:
        reason = (value or {}).get("note") or f"not computed: the {claim.stage} stage has not produced this value"
        return "", "not_checkable", reason
    v, note = value["value"], value.get("note", "")
    if claim.kind == "number":
        x = float(v)
        tol = claim.abs_tolerance()
        ok = math.isfinite(x) and abs(x - float(claim.paper_value)) <= tol
        return _format_number(x, tol), "reproduced" if ok else "not_reproduced", note
    if claim.kind == "category":
        accepted = claim.accept or (claim.paper_value,)
        return str(v), "reproduced" if str(v) in accepted else "not_reproduced", note
    if claim.kind == "boolean":
        b = bool(v)
        return str(b).lower(), "reproduced" if b == bool(claim.paper_value) else "not_reproduced", note
    raise ValueError(f"claim {claim.id}: unknown kind {claim.kind!r}")


def evaluate_claims(claims: Iterable[Claim], values: Mapping[str, Mapping[str, Mapping]],
                    audit_rows: Sequence[AuditRow], variants: Sequence[str], scenario: str,
                    fitted: Iterable[str] = ()) -> list[ClaimResult]:
    """Judge every claim for every variant.

    Parameters
    ----------
    values : mapping
        ``{variant: {claim_id: {"value": ..., "note": ...}}}``, merged from all stages.
    fitted : iterable of str
        Claims the scenario's parameters were fitted to: their verdicts are marked
        ``fitted`` (a fitted number reproduced is no independent evidence).
    """
    fitted = set(fitted)
    out = []
    for claim in claims:
        for variant in variants:
            computed, verdict, note = judge_claim(claim, values.get(variant, {}).get(claim.id), audit_rows)
            is_fit = claim.id in fitted
            if is_fit:
                note = f"fitted target of this scenario's calibration; {note}" if note else \
                    "fitted target of this scenario's calibration"
            out.append(ClaimResult(claim, computed, verdict, note, variant, scenario, is_fit))
    return out


def read_claim_values(paths: Iterable[str | Path]) -> dict[str, dict[str, dict]]:
    """Merge stage ``claim_values`` JSON files; a claim computed twice is an error."""
    from ..intermediates import IntermediateError, read_document

    merged: dict[str, dict[str, dict]] = {}
    for p in paths:
        for variant, vals in read_document(p, "claim_values").items():
            if not isinstance(vals, Mapping) or not all(isinstance(v, Mapping) for v in vals.values()):
                raise IntermediateError(p, f"{variant}: must map claim ids to value objects")
            target = merged.setdefault(variant, {})
            for cid, v in vals.items():
                if cid in target:
                    raise ValueError(f"claim {cid!r} ({variant}) is computed by two stages (again in {p})")
                target[cid] = v
    return merged


def write_claim_values(values: Mapping[str, Mapping[str, Mapping]], path: str | Path) -> None:
    """Write a stage's claim values (sorted keys, for byte-identical reruns)."""
    write_text(json.dumps(values, indent=1, sort_keys=True, allow_nan=True) + "\n", path)


def write_claims_csv(results: Sequence[ClaimResult], path: str | Path) -> None:
    """Write ``claims.csv``."""
    write_csv([r.row() for r in results], CLAIMS_COLUMNS, path)
