"""Simulations started on a family's largest cycle, against families whose stability is known."""

import numpy as np
from numpy.testing import assert_allclose

from cutterdyn.bifurcation.large_cycle import OFFSET, probe_large_cycles
from cutterdyn.bifurcation.picture import bifurcation_picture
from cutterdyn.nonlinear.lyapunov import MultilinearForms
from cutterdyn.parameters import parameter_vector
from cutterdyn.model.symbols import param

from test_bifurcation import oscillator


def _probe(lm, base_parameters, R_range):
    p = parameter_vector(base_parameters)
    pic = bifurcation_picture(lm, MultilinearForms(lm.model), p, R_range)
    return pic, probe_large_cycles(pic, lm, p)


def test_a_stable_family_has_a_stable_large_cycle_on_both_sides_of_its_end(base_parameters):
    """r' = (R - 0.07) r - r^3: stable cycles r^2 = R - 0.07 up to the window's end R = 0.2; a
    simulation started on the largest settles on the cycle of its own R on both sides."""
    pic, out = _probe(oscillator(param("R") - 0.07, -1, 0), base_parameters, (0.0, 0.2))
    (lc,) = out.values()
    assert lc["edge"]["type"] == "END" and lc["stable_anywhere"] and lc["stable_large_cycle"]
    for pr in lc["probes"]:
        assert pr["outcome"] == "limit_cycle"
        assert_allclose(pr["amplitude_omega1"], np.sqrt(pr["R"] - 0.07), rtol=1e-3)
    assert_allclose([pr["R"] for pr in lc["probes"]], [0.2 * (1 - OFFSET), 0.2 * (1 + OFFSET)])


def test_an_unstable_family_has_no_stable_large_cycle(base_parameters):
    """r' = 10 (R - 0.1) r + r^3: unstable cycles r^2 = 10 (0.1 - R) for R < 0.1 and nothing stable;
    started on the largest, a simulation leaves it (inward to the equilibrium, or outward)."""
    pic, out = _probe(oscillator(10 * (param("R") - 0.1), 1, 0), base_parameters, (0.05, 0.2))
    (lc,) = out.values()
    assert not lc["stable_anywhere"] and not lc["stable_large_cycle"]
    assert lc["probes"] and all(pr["outcome"] in ("decays", "diverges", "other") for pr in lc["probes"])
