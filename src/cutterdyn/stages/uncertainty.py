"""A scenario's uncertainty samples gathered (rule ``uncertainty``): every sample at full
precision, the verdict probabilities, the Sobol' indices (:mod:`cutterdyn.uncertainty.analysis`),
a summary and the figures."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Mapping, Sequence

from ..files import write_csv, write_json
from ..model.state_model import StateModel
from ..pipeline.loader import ConfigError
from ..uncertainty.analysis import (SENSITIVITY_COLUMNS, VERDICT_COLUMNS, sample_verdicts, sensitivity_rows,
                                    verdict_rows)
from .uncertainty_chunk import measured_columns, scenario_plan

__all__ = ["run_uncertainty"]

def _read_rows(paths: Sequence[str | Path]) -> list[dict]:
    rows = []
    for path in paths:
        with open(path, newline="") as fh:
            rows += [{k: (int(v) if k == "sample" else float(v) if v not in ("", "None") else float("nan"))
                      for k, v in r.items()} for r in csv.DictReader(fh)]
    return sorted(rows, key=lambda r: r["sample"])


def run_uncertainty(models: Mapping[str, StateModel], params: Mapping[str, float], section: Mapping, name: str,
                    chunk_files: Sequence[str | Path], R_range: Sequence[float], temperature: Mapping | None,
                    fits: Mapping[str, Mapping], out_dir: str | Path) -> dict:
    """The chunks gathered: ``samples.csv``, ``verdicts.csv``, ``sensitivity.csv``,
    ``summary.json`` and the figures (``verdicts.png``, ``tornado.png``)."""
    from ..figures.uncertainty import plot_tornado, plot_verdict_probabilities

    out_dir = Path(out_dir)
    plan = scenario_plan(models, params, section, name, R_range, temperature, fits)
    dists, claims, settings, base_out = plan.inputs, plan.claims, plan.settings, plan.base
    rows = _read_rows(chunk_files)
    n_design = int(section["n"]) * (len(dists) + 2)
    if [r["sample"] for r in rows] != list(range(n_design)):
        raise ConfigError(f"uncertainty.scenarios.{name}", "chunks", f"the chunks hold {len(rows)} of the design's "
                          f"{n_design} samples: rerun the uncertainty_chunk jobs")
    names = [d.name for d in dists]
    write_csv(rows, ("sample", *names, *measured_columns(rows, names)), out_dir / "samples.csv")
    each = sample_verdicts(claims, rows)
    verdicts = verdict_rows(claims, rows, base_out, each)
    write_csv(verdicts, VERDICT_COLUMNS, out_dir / "verdicts.csv")
    # The indicator of each claim's verdict as a measure too: always defined, where a quantity
    # (a Hopf point that some samples lack) is not.
    for cid, vs in each.items():
        for r, v in zip(rows, vs):
            r[f"reproduced:{cid}"] = float(v == "reproduced")
    # The paper's R0 and ω0 (the original system's, in every sample), the controlled system's at
    # the nonlinear claims' Kc, its Kn threshold and l1, then each claim's verdict indicator.
    kc = f"Kc{settings.Kc_nf:g}"
    measures = ["R0_original", "omega0_original", f"R0_{kc}", f"omega0_{kc}", "kn_threshold", "l1_Kn0",
                *[f"reproduced:{c.claim.id}" for c in claims]]
    sens = sensitivity_rows(dists, rows, measures, int(section.get("seed", 0)))
    write_csv(sens, SENSITIVITY_COLUMNS, out_dir / "sensitivity.csv")
    summary = {"scenario": name, "n": int(section["n"]), "n_samples": len(rows), "seed": int(section.get("seed", 0)),
               "parameters": [{"name": d.name, "distribution": d.describe()} for d in dists],
               "base": base_out, "verdicts": verdicts,
               "most_sensitive": _most_sensitive(sens)}
    write_json(summary, out_dir / "summary.json")
    plot_verdict_probabilities(verdicts, f"Verdict probabilities over {len(rows)} samples ({name})",
                               [out_dir / "verdicts.png"])
    plot_tornado(sens, ["R0_original", "omega0_original", "kn_threshold", "l1_Kn0"], f"Total Sobol' indices ({name})",
                 [out_dir / "tornado.png"])
    return summary


def _most_sensitive(sens: Sequence[Mapping]) -> dict:
    """Per measure, the parameter of the largest total index (where the indices exist)."""
    out = {}
    for r in sens:
        if r["ST"] is None:
            continue
        if r["measure"] not in out or r["ST"] > out[r["measure"]]["ST"]:
            out[r["measure"]] = {"parameter": r["parameter"], "ST": r["ST"]}
    return out

