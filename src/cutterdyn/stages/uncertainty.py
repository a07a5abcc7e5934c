"""The uncertainty stage's front ends: one chunk of samples (``uncertainty_chunk``), and the
gathered samples with their verdict probabilities, Sobol' indices and figures (``uncertainty``).
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Mapping, Sequence

from ..claims.claims import Claim, load_claims
from ..files import write_csv, write_json
from ..linear.numeric import LinearModel
from ..linear.temperature import CopperLaw
from ..model.state_model import StateModel
from ..nonlinear.lyapunov import MultilinearForms
from ..pipeline.loader import ConfigError
from ..uncertainty.analysis import (SENSITIVITY_COLUMNS, VERDICT_COLUMNS, UncertaintyClaim, chunk_rows,
                                    sensitivity_rows, verdict_rows)
from ..uncertainty.measures import SampleSettings, measure_sample
from ..uncertainty.sampling import SamplingError, fit_modes, parse_distribution, sobol_design

__all__ = ["uncertainty_claims", "run_uncertainty_chunk", "run_uncertainty"]


def uncertainty_claims(claims: Sequence[Claim]) -> list[UncertaintyClaim]:
    """The claims whose measure one sample gives: the boundary Hopf points, the Kn threshold and
    the criticality of the controlled system at a claimed Kn."""
    out = []
    for c in claims:
        at = c.at or {}
        if c.measure == "hopf_point" and at.get("system") == "original":
            out.append(UncertaintyClaim(c, "R0_original"))
        elif c.measure == "hopf_point" and at.get("system") == "controlled":
            out.append(UncertaintyClaim(c, f"R0_Kc{float(at['Kc']):g}"))
        elif c.measure == "nf_kn_threshold":
            out.append(UncertaintyClaim(c, "kn_threshold"))
        elif c.measure == "criticality" and at.get("system") == "controlled" and "Kn" in at:
            out.append(UncertaintyClaim(c, "l1", Kn=float(at["Kn"])))
    return out


def _setup(models: Mapping[str, StateModel], params: Mapping[str, float], section: Mapping, name: str,
           R_range: Sequence[float], temperature: Mapping | None, fits: Mapping[str, Mapping]):
    """The design's inputs, the claims, the settings, the measures at the scenario's own
    parameters, and the function that measures one row of inputs."""
    spec = section["scenarios"][name]
    key = f"uncertainty.scenarios.{name}.parameters"
    dists, joint = [], {}
    try:
        for p, d in spec["parameters"].items():
            if p not in params:
                raise ConfigError(key, p, "is no parameter of the scenario (its parameters: "
                                  + ", ".join(sorted(params)) + ")")
            if isinstance(d, Mapping) and set(d) == {"from_fit"}:
                joint.setdefault(str(d["from_fit"]), []).append(p)
            else:
                dists.append(parse_distribution(p, d, float(params[p]), f"{key}.{p}"))
        modes = [fit_modes(cal, names, fits[cal], key) for cal, names in joint.items()]
    except SamplingError as exc:
        raise ConfigError(exc.key, exc.value, exc.problem) from None
    inputs = dists + [d for m in modes for d in m.inputs]
    claims = uncertainty_claims(load_claims())
    kcs = tuple(sorted({float(c.claim.at["Kc"]) for c in claims if "Kc" in (c.claim.at or {})}))
    Kc_nf = next((float(c.claim.at["Kc"]) for c in claims if c.column in ("kn_threshold", "l1")), kcs[-1])
    law = CopperLaw.from_config(temperature) if temperature else None
    settings = SampleSettings(Kc_values=kcs, Kc_nf=Kc_nf, R_range=tuple(map(float, R_range)), law=law)
    lms = {s: LinearModel(models[s]) for s in ("original", "controlled")}
    forms = MultilinearForms(models["controlled"])
    base_out, guesses = measure_sample(lms, forms, params, settings, {})

    def evaluate(row: dict) -> dict:
        values = {d.name: row[d.name] for d in dists}
        for m in modes:
            values.update(m.values([row[d.name] for d in m.inputs]))
        mapped = {k: v for k, v in values.items() if k not in row}
        return {**mapped, **measure_sample(lms, forms, {**params, **values}, settings, guesses)[0]}

    return inputs, claims, settings, base_out, evaluate


def run_uncertainty_chunk(models: Mapping[str, StateModel], params: Mapping[str, float], section: Mapping, name: str,
                          chunk: int, R_range: Sequence[float], temperature: Mapping | None, fits: Mapping[str, Mapping],
                          out: str | Path) -> int:
    """Rows ``chunk::chunks`` of the scenario's design, measured, written to ``out`` (CSV)."""
    dists, _, _, _, evaluate = _setup(models, params, section, name, R_range, temperature, fits)
    design = sobol_design(dists, int(section["n"]), int(section.get("seed", 0)))
    names = [d.name for d in dists]
    rows = chunk_rows(design, names, int(chunk), int(section["chunks"]), evaluate)
    write_csv(rows, ("sample", *names, *_measures(rows, names)), out)
    return len(rows)


def _measures(rows: Sequence[Mapping], names: Sequence[str]) -> list[str]:
    return [k for k in (rows[0] if rows else {}) if k not in ("sample", *names)]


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
    dists, claims, settings, base_out, _ = _setup(models, params, section, name, R_range, temperature, fits)
    rows = _read_rows(chunk_files)
    n_design = int(section["n"]) * (len(dists) + 2)
    if [r["sample"] for r in rows] != list(range(n_design)):
        raise ConfigError(f"uncertainty.scenarios.{name}", "chunks", f"the chunks hold {len(rows)} of the design's "
                          f"{n_design} samples: rerun the uncertainty_chunk jobs")
    names = [d.name for d in dists]
    write_csv(rows, ("sample", *names, *_measures(rows, names)), out_dir / "samples.csv")
    verdicts = verdict_rows(claims, rows, base_out)
    write_csv(verdicts, VERDICT_COLUMNS, out_dir / "verdicts.csv")
    # The indicator of each claim's verdict as a measure too: always defined, where a quantity
    # (a Hopf point that some samples lack) is not.
    from ..claims.claims import judge_claim
    from ..uncertainty.analysis import claim_value

    for c in claims:
        for r in rows:
            r[f"reproduced:{c.claim.id}"] = float(judge_claim(c.claim, claim_value(c, r))[1] == "reproduced")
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

