"""Front end of rule ``claims``: every claim of the paper judged against the computed values,
per scenario and variant (``claims.csv``)."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

from ..claims.claims import evaluate_claims, load_claims, read_claim_values, write_claims_csv
from ..model.audit import read_audit_csv

__all__ = ["run_claims"]


def run_claims(audit_path: str | Path, scenarios: Sequence[str], variants: Sequence[str],
               value_patterns: Sequence[str], fitted: Mapping[str, Sequence[str]], out: str | Path) -> None:
    """Judge every claim for every scenario from the audit and the stages' claim values
    (``value_patterns``, each with ``{scenario}``); ``fitted``: each calibration's targets."""
    claims = load_claims()
    audit = read_audit_csv(audit_path)
    results = []
    for scenario in scenarios:
        files = [pattern.format(scenario=scenario) for pattern in value_patterns]
        results += evaluate_claims(claims, read_claim_values(files), audit, variants=variants, scenario=scenario,
                                   fitted=fitted.get(scenario, []))
    write_claims_csv(results, out)
