"""Front end of rule ``compare_models``: two configured models of one system set side by side
(a config's ``comparisons:``), the study's counterpart of the paper's erratum.

The second model's state equations are audited against the first's (:func:`cutterdyn.model.audit.audit_models`:
each difference simplified and read in words), and every crossing and criticality claim of
either scenario is judged on both scenarios' analyses: what each model says of it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from ..claims.study import judge_study_claim
from ..files import write_csv, write_json
from ..model.audit import audit_models
from ..model.state_model import load_model_record
from ..uncertainty.model_samples import SAMPLED_MEASURES

__all__ = ["COMPARISON_COLUMNS", "run_compare_models"]

COMPARISON_COLUMNS = ("claim", "scenario", "measure", "claimed", "computed_first", "verdict_first",
                      "computed_second", "verdict_second", "note_second")


def run_compare_models(config: Mapping, name: str, records: Sequence[str | Path], analyses: Sequence[Mapping],
                       out_dir: str | Path) -> dict:
    """Comparison ``name`` (``comparisons.<name>``, its two scenarios) written to ``out_dir``:
    ``<name>_audit.csv`` (each state equation of the second model against the first's),
    ``<name>_claims.csv`` (each claim under both) and ``<name>.json``."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    spec = config["comparisons"][name]
    first, second = spec["scenarios"]
    models = [config["scenarios"][s]["model"] for s in (first, second)]
    a, b = (load_model_record(r) for r in records)
    rows = audit_models(a, b, f"model {models[0]}", np.random.default_rng(0))
    write_csv([vars(r) for r in rows], ["equation", "status", "difference", "note"], out_dir / f"{name}_audit.csv")
    by = dict(zip((first, second), analyses))
    judged = []
    for c in config.get("claims", []):
        if c["scenario"] not in by or c["measure"] not in SAMPLED_MEASURES:
            continue
        one, two = (judge_study_claim(c, by[s]) for s in (first, second))
        judged.append({"claim": c["id"], "scenario": c["scenario"], "measure": c["measure"], "claimed": c["value"],
                       "computed_first": one["computed"], "verdict_first": one["verdict"],
                       "computed_second": two["computed"], "verdict_second": two["verdict"],
                       "note_second": two["note"]})
    write_csv(judged, COMPARISON_COLUMNS, out_dir / f"{name}_claims.csv")
    summary = {"comparison": name, "title": spec.get("title", name), "scenarios": [first, second], "models": models,
               "audit": [vars(r) for r in rows], "claims": judged,
               "differs": sum(r.status == "differs" for r in rows),
               "verdicts_turned": sum(j["verdict_first"] != j["verdict_second"] for j in judged)}
    write_json(summary, out_dir / f"{name}.json")
    return summary
