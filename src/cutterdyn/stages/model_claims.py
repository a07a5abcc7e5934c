"""A study's claims judged against its scenarios' analyses (:mod:`cutterdyn.claims.study`),
written to ``claims.csv``."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

from ..claims.study import STUDY_CLAIM_COLUMNS, judge_study_claim
from ..files import write_csv

__all__ = ["run_model_claims"]


def run_model_claims(claims: Sequence[Mapping], analyses: Mapping[str, Mapping], out_csv: str | Path,
                     cases: Mapping[str, Mapping] | None = None) -> list[dict]:
    """Every study claim judged (:func:`judge_study_claim`) against the analyses and the simulated
    cases' summaries, written to ``claims.csv``."""
    rows = []
    for claim in claims:
        if claim["scenario"] not in analyses:
            rows.append({"id": claim["id"], "scenario": claim["scenario"], "measure": claim["measure"],
                         "claimed": claim["value"], "computed": None, "tolerance": "", "verdict": "not_checkable",
                         "note": "the scenario is not among run.scenarios"})
            continue
        rows.append(judge_study_claim(claim, analyses[claim["scenario"]], cases))
    write_csv(rows, STUDY_CLAIM_COLUMNS, out_csv)
    return rows
