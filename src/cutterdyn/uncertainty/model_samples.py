"""A configured model's claims under sampled parameters: a study's uncertainty stage.

Each sample of the scrambled Sobol' design over a scenario's sampled parameters
(:func:`cutterdyn.uncertainty.sampling.sobol_design`) is analysed as the scenario itself is: every
crossing in the continuation parameter over the scenario's range
(:func:`cutterdyn.linear.crossings.find_crossings`, eqs (19)–(22) on the study's model) with l1 at
each Hopf point (eq (36)); each of the scenario's ``crossing`` and ``criticality`` claims is judged
on it (:func:`cutterdyn.claims.study.judge_study_claim`). Per claim: P(reproduced) with its Wilson
interval and the samples that turn the scenario's own verdict; per measure (each claim's computed
number, the first Hopf point and its l1): Saltelli's first-order and total Sobol' indices.
"""

from __future__ import annotations

import sys
from typing import Mapping, Sequence

import numpy as np

from ..claims.model_sweep import judged_row
from ..claims.study import judge_study_claim
from ..linear.numeric import LinearModel
from ..nonlinear.lyapunov import MultilinearForms, analyse_crossings
from .analysis import wilson_interval
from .sampling import Distribution, SamplingError, parse_distribution

__all__ = ["SAMPLED_MEASURES", "model_distributions", "sampled_claims", "sample_rows", "measure_names",
           "model_verdict_rows"]

#: The study claims a sample can be judged on (an outcome claim needs its case simulated).
SAMPLED_MEASURES = ("crossing", "criticality")


def model_distributions(spec: Mapping, key: str, parameter_names: Sequence[str], values: np.ndarray
                        ) -> list[Distribution]:
    """The distributions of a configured model's scenario's sampled parameters (``spec``, its
    ``uncertainty.scenarios`` entry at ``key``; ``values`` the scenario's parameter vector in
    ``parameter_names``' order, the continuation parameter first).

    Raises
    ------
    SamplingError
        A parameter the model lacks, the continuation parameter (every sample scans it over the
        range), a ``from_fit`` (a study has no calibration), a ``variant``, a bad distribution.
    """
    names = list(parameter_names)
    if "variant" in spec:
        raise SamplingError(f"{key}.variant", spec["variant"], "a configured model has no variants")
    out = []
    for p, d in spec["parameters"].items():
        pkey = f"{key}.parameters.{p}"
        if p not in names:
            raise SamplingError(pkey, d, "is no parameter of the scenario's model (it has " + ", ".join(names) + ")")
        if p == names[0]:
            raise SamplingError(pkey, d, f"is the scenario's continuation parameter: every sample scans {p} over "
                                         "the scenario's range")
        if isinstance(d, Mapping) and "from_fit" in d:
            raise SamplingError(f"{pkey}.from_fit", d["from_fit"], "a configured model's scenario has no calibration "
                                                                    "to take a fit from: give a distribution")
        out.append(parse_distribution(p, d, float(values[names.index(p)]), pkey))
    return out


def sampled_claims(claims: Sequence[Mapping], scenario: str) -> list[Mapping]:
    """The study's claims on ``scenario`` that each sample is judged on."""
    return [c for c in claims if c["scenario"] == scenario and c["measure"] in SAMPLED_MEASURES]


def measure_names(claims: Sequence[Mapping], parameter: str) -> list[str]:
    """The numeric measures of a sample's row: the first Hopf point in ``parameter`` and its l1,
    each claim's computed number (its crossing's value, or l1 at its Hopf point), then each
    claim's verdict as an indicator (1 reproduced, else 0: defined in every sample, where a
    crossing that some samples lack is not)."""
    return ([f"hopf:{parameter}", "hopf:l1"] + [f"value:{c['id']}" for c in claims]
            + [f"reproduced:{c['id']}" for c in claims])


def sample_rows(lm: LinearModel, forms: MultilinearForms, p: np.ndarray, names: Sequence[str], design: np.ndarray,
                window: tuple[float, float], seed: np.ndarray | None, claims: Sequence[Mapping],
                n_grid: int = 400, label: str = "") -> list[dict]:
    """Every sample's row: ``sample``, the sampled values, the measures, each claim's verdict.

    ``p`` is the scenario's parameter vector (the model's order, the continuation parameter
    first); ``names`` the sampled parameters, the columns of ``design``. One progress line per
    tenth of the samples goes to stderr, headed ``label``.
    """
    parameter = lm.model.parameter_names[0]
    index = [list(lm.model.parameter_names).index(n) for n in names]
    rows, step = [], max(1, len(design) // 10)
    for i, x in enumerate(design):
        q = np.array(p, dtype=float)
        q[index] = x
        analysis = analyse_crossings(lm, forms, q, window, parameter, seed, n_grid)
        rows.append({"sample": i, **dict(zip(names, map(float, x))), **judged_row(analysis, claims)})
        if (i + 1) % step == 0 or i + 1 == len(design):
            print(f"{label}: {i + 1} of {len(design)} samples", file=sys.stderr, flush=True)
    return rows


def model_verdict_rows(claims: Sequence[Mapping], rows: Sequence[Mapping], base: Mapping) -> list[dict]:
    """One row per claim: P(reproduced) over the samples with its 95 % Wilson interval, the
    verdict at the scenario's own parameters (``base``, its analysis) and how many samples turn it."""
    out = []
    for c in claims:
        verdicts = [r[f"verdict:{c['id']}"] for r in rows]
        own = judge_study_claim(c, base)["verdict"]
        k = sum(v == "reproduced" for v in verdicts)
        lo, hi = wilson_interval(k, len(verdicts))
        flips = sum(v != own for v in verdicts)
        out.append({"claim": c["id"], "measure": c["measure"], "paper_value": c["value"],
                    "tolerance": c.get("tolerance", ""), "n_samples": len(verdicts), "n_reproduced": k,
                    "p_reproduced": k / len(verdicts) if verdicts else None, "p_low": lo, "p_high": hi,
                    "base_verdict": own, "flips": flips > 0,
                    "note": f"{flips} of {len(verdicts)} samples give another verdict than the scenario's own"})
    return out
