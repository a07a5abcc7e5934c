"""The sampling plan of one scenario: its design's inputs (each parameter's distribution, a fit's
principal directions), the claims a sample judges, where the measures are taken, and the
measuring of one row of inputs.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

from ..claims.claims import Claim
from ..linear.numeric import LinearModel
from ..linear.temperature import CopperLaw
from ..model.state_model import StateModel
from ..nonlinear.lyapunov import MultilinearForms
from .analysis import UncertaintyClaim
from .costly_measures import FigureCases, measure_bistability
from .measures import SampleSettings, measure_samples
from .sampling import Distribution, SamplingError, fit_modes, parse_distribution

__all__ = ["SamplingPlan", "uncertainty_claims", "plan_sampling"]


@dataclass
class SamplingPlan:
    """What one scenario's samples need.

    Attributes
    ----------
    inputs : list of Distribution
        The design's inputs, in its column order.
    claims : list of UncertaintyClaim
    settings : SampleSettings
    base : dict
        The measures at the scenario's own parameters.
    evaluate : callable
        Rows of inputs to, for each, the parameters they give and the sample's measures; with
        ``bistable=True`` also its bistable intervals (:func:`measure_bistability`), with
        ``figures=True`` its figure claims (:func:`measure_figure_cases`).
    base_bistable, base_figures : callable
        Those at the scenario's own parameters (measured when first asked: a chunk of the main
        design never needs them).
    figure_claims : list of Claim
        The figure claims a sample of the figure-case design judges.
    """

    inputs: list[Distribution]
    claims: list[UncertaintyClaim]
    settings: SampleSettings
    base: dict
    evaluate: Callable[..., list[dict]]
    base_bistable: Callable[[], dict]
    base_figures: Callable[[], dict]
    figure_claims: list[Claim]


def uncertainty_claims(claims: Sequence[Claim]) -> list[UncertaintyClaim]:
    """The claims whose measure one sample gives: the boundary Hopf points, the Kn threshold, the
    normal form's coefficients and the criticality of the controlled system at a claimed Kn."""
    out = []
    for c in claims:
        at = c.at or {}
        if c.measure == "hopf_point" and at.get("system") == "original":
            out.append(UncertaintyClaim(c, "R0_original"))
        elif c.measure == "hopf_point" and at.get("system") == "controlled":
            out.append(UncertaintyClaim(c, f"R0_Kc{float(at['Kc']):g}"))
        elif c.measure == "nf_kn_threshold":
            out.append(UncertaintyClaim(c, "kn_threshold"))
        elif c.measure == "nf_coefficient":
            out.append(UncertaintyClaim(c, f"nf_{at['coefficient']}_{'Kn' if at['term'] == 'Kn' else '0'}"))
        elif c.measure == "criticality" and at.get("system") == "controlled" and "Kn" in at:
            out.append(UncertaintyClaim(c, "l1", Kn=float(at["Kn"])))
    return out


def plan_sampling(models: Mapping[str, StateModel], params: Mapping[str, float], spec: Mapping, key: str,
                  claims: Sequence[Claim], R_range: Sequence[float], temperature: Mapping | None,
                  fits: Mapping[str, Mapping], Kn_bistable: Sequence[float] = (),
                  figure_cases: FigureCases | None = None) -> SamplingPlan:
    """The plan of one scenario (``spec``: its entry of ``uncertainty.scenarios``, named by ``key``).

    ``Kn_bistable``: the Kn values of the bistable intervals; ``figure_cases``: what the figure
    claims need (none: a sample judges none).

    Raises
    ------
    SamplingError
        A parameter the scenario lacks, a bad distribution, a fit that cannot give one.
    """
    dists, joint = [], {}
    pkey = f"{key}.parameters"
    for p, d in spec["parameters"].items():
        if p not in params:
            raise SamplingError(f"{pkey}.{p}", d, "is no parameter of the scenario")
        if isinstance(d, Mapping) and set(d) == {"from_fit"}:
            joint.setdefault(str(d["from_fit"]), []).append(p)
        else:
            dists.append(parse_distribution(p, d, float(params[p]), f"{pkey}.{p}"))
    modes = [fit_modes(cal, names, fits[cal], pkey) for cal, names in joint.items()]
    judged = uncertainty_claims(claims)
    kcs = tuple(sorted({float(c.claim.at["Kc"]) for c in judged if "Kc" in (c.claim.at or {})}))
    nonlinear = [c for c in judged if c.column in ("kn_threshold", "l1") or c.column.startswith("nf_")]
    Kc_nf = float(nonlinear[0].claim.at["Kc"]) if nonlinear else kcs[-1]
    law = CopperLaw.from_config(temperature) if temperature else None
    settings = SampleSettings(Kc_values=kcs, Kc_nf=Kc_nf, R_range=tuple(map(float, R_range)), law=law,
                              Kn_bistable=tuple(float(k) for k in Kn_bistable))
    lms = {s: LinearModel(models[s]) for s in ("original", "controlled")}
    forms = MultilinearForms(models["controlled"])
    base, guesses = measure_samples(lms, forms, [params], settings, {})

    @functools.cache
    def base_bistable() -> dict:
        return measure_bistability(lms["controlled"], forms, [params], settings, guesses)[0]

    @functools.cache
    def base_figures() -> dict:
        return figure_cases.measure([params])[0] if figure_cases else {}

    def evaluate(rows: Sequence[dict], bistable: bool = False, figures: bool = False) -> list[dict]:
        mapped = []
        for row in rows:
            values = {d.name: row[d.name] for d in dists}
            for m in modes:
                values.update(m.values([row[d.name] for d in m.inputs]))
            mapped.append(values)
        points = [{**params, **v} for v in mapped]
        measured, found = measure_samples(lms, forms, points, settings, guesses[0])
        if bistable:
            for out, extra in zip(measured, measure_bistability(lms["controlled"], forms, points, settings, found)):
                out.update(extra)
        if figures and figure_cases:
            for out, extra in zip(measured, figure_cases.measure(points)):
                out.update(extra)
        return [{**{k: v for k, v in values.items() if k not in row}, **out}
                for row, values, out in zip(rows, mapped, measured)]

    return SamplingPlan(dists + [d for m in modes for d in m.inputs], judged, settings, base[0], evaluate,
                        base_bistable, base_figures, list(figure_cases.claims) if figure_cases else [])
