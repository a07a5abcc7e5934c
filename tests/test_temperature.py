"""The copper law and the critical winding temperatures."""

import numpy as np
from numpy.testing import assert_allclose

from cutterdyn.linear.temperature import CopperLaw, critical_temperatures

LAW = CopperLaw(R_ref=0.05, T_ref=20.0, alpha_Cu=0.00393)


def test_temperature_and_resistance_round_trip():
    T = np.linspace(-50.0, 250.0, 31)
    assert_allclose([LAW.temperature(LAW.resistance(t)) for t in T], T, rtol=0, atol=1e-10)
    R = np.linspace(0.01, 0.2, 20)
    assert_allclose([LAW.resistance(LAW.temperature(r)) for r in R], R, rtol=1e-14)


def test_copper_law_known_points():
    assert LAW.resistance(20.0) == 0.05
    # R doubles 1/alpha kelvin above the reference.
    assert_allclose(LAW.temperature(0.10), 20.0 + 1 / 0.00393)


def test_critical_temperatures_of_hopf_rows():
    rows = [{"variant": "printed", "system": "controlled", "Kc": "1.5", "kind": "hopf", "R0": "0.0565",
             "boundary": "true", "loses_stability": "true"},
            {"variant": "printed", "system": "original", "Kc": "0.0", "kind": "hopf", "R0": "0.0001",
             "boundary": "false", "loses_stability": "false"}]
    out = critical_temperatures(rows, LAW)
    assert_allclose(out[0]["T_crit"], 20.0 + (0.0565 / 0.05 - 1) / 0.00393)
    assert out[0]["boundary"] and out[0]["physical"]
    # 0.0001 ohm would need a winding near -234 deg C: flagged, not hidden.
    assert out[1]["T_crit"] < -200 and not out[1]["physical"]
