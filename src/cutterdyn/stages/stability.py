"""Front end of rule ``stability``: crossings, Hopf points over R and over each gain,
transversality, the Hurwitz scan, the equilibria and the stability map of one scenario."""

from __future__ import annotations

import sys
from typing import Mapping, Sequence

import numpy as np

from ..claims import stability_measures  # noqa: F401 - registers the measures of the stability claims
from ..claims.claims import load_claims, write_claim_values
from ..claims.measures import claim_values
from ..figures.stability import plot_stability_map
from ..files import write_csv, write_json
from ..linear.analysis import HOPF_COLUMNS, StabilityAnalysis
from ..linear.settings import StabilitySettings
from ..linear.gains import GAIN_COLUMNS, gain_search_rows
from ..linear.maps import MAP_COLUMNS, equilibria_report, map_rows, scan_columns, scan_rows, stability_map
from ..linear.numeric import linear_model
from ..model.state_model import StateModel

__all__ = ["run_stability"]


def run_stability(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float],
                  provenance: Mapping[str, dict], variants: Sequence[str], stability: Mapping,
                  title: str, out: Mapping[str, str]) -> None:
    """Run the stability stage for one scenario.

    Parameters
    ----------
    models : mapping
        ``{(variant, system): StateModel}``.
    params, provenance : mapping
        The scenario's parameters and their origins.
    variants : sequence of str
    stability : mapping
        The config's ``stability`` section.
    title : str
        The scenario's title, stored with its parameters.
    out : mapping
        Paths: ``hopf``, ``claims``, ``equilibria``, ``scan``, ``parameters``, ``gains`` and
        the patterns ``map_csv``, ``map_png``, ``map_svg`` with ``{variant}``.
    """
    settings = StabilitySettings.from_config(stability)
    Kc_values = list(settings.Kc_values)
    sa = StabilityAnalysis({k: linear_model(m) for k, m in models.items()}, params, settings)

    write_json({"parameters": params, "provenance": provenance, "title": title}, out["parameters"])
    rows = sa.hopf_rows(variants, Kc_values)
    write_csv(rows, HOPF_COLUMNS, out["hopf"])
    write_claim_values(claim_values(load_claims(), "stability", sa, variants), out["claims"])
    write_json(equilibria_report(sa, variants, Kc_values), out["equilibria"])
    write_csv(scan_rows(sa, variants, Kc_values, 200), scan_columns(max(m.rhs.shape[0] for m in models.values())),
              out["scan"])

    # The Hopf search over each gain of stability.gain_search, at each of its R (the
    # scenario's R by default), the other parameters at the scenario's values.
    gain_rows, skipped = gain_search_rows(sa, variants, dict(stability.get("gain_search", {})), settings.n_grid,
                                          params["R"])
    for gain in skipped:
        print(f"stability.gain_search: {gain} is not a parameter of this scenario's controlled model: "
              "not searched", file=sys.stderr)
    write_csv(gain_rows, GAIN_COLUMNS, out["gains"])

    R_grid = np.linspace(*settings.R_range, settings.n_R)
    Kc_grid = np.linspace(*settings.Kc_window, settings.n_Kc)
    for v in variants:
        data = stability_map(sa.lms[(v, "controlled")], params, R_grid, Kc_grid)
        write_csv(map_rows(R_grid, Kc_grid, data), MAP_COLUMNS, out["map_csv"].format(variant=v))
        mine = [r for r in rows if r["variant"] == v and r["system"] == "controlled"]
        plot_stability_map(
            R_grid, Kc_grid, data,
            hopf=[(r["R0"], r["Kc"]) for r in mine if r["kind"] == "hopf" and r["loses_stability"]],
            static=[(r["R0"], r["Kc"]) for r in mine if r["kind"] == "static"],
            title=f"{v} model, controlled system",
            paths=[out["map_png"].format(variant=v), out["map_svg"].format(variant=v)])
