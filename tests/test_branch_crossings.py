"""Every crossing on every branch the continuation reaches, against Lorenz's closed forms: from
the origin the scan meets only the pitchfork at rho = 1; the Hopf points of C+ and C-, at
rho_H = sigma (sigma + b + 3) / (sigma - b - 1) with omega^2 = b (rho_H + sigma), lie on the
branches switched onto there."""

import json
from pathlib import Path

import numpy as np
from numpy.testing import assert_allclose

from cutterdyn.bifurcation.branch_crossings import crossings_on_branches
from cutterdyn.cli import main
from cutterdyn.model.configured import configured_model, configured_parameters
from cutterdyn.linear.numeric import LinearModel

LRZ = Path(__file__).parent / "gallery" / "lrz.yaml"
SIGMA, B = 10.0, 8.0 / 3.0
RHO_H = SIGMA * (SIGMA + B + 3) / (SIGMA - B - 1)


def _lorenz():
    spec = {"states": ["x", "y", "z"], "parameters": {"rho": 0.0, "beta": B, "sigma": SIGMA},
            "equations": {"x": "sigma*(y - x)", "y": "rho*x - y - x*z", "z": "x*y - beta*z"}}
    m = configured_model("lrz", spec, "rho")
    return LinearModel(m), configured_parameters(m, spec["parameters"], {}, "rho")


def test_the_hopf_points_of_both_switched_branches_are_found():
    lm, p = _lorenz()
    out = crossings_on_branches(lm, p, (0.0, 30.0), 400, seed=np.zeros(3))
    static = [c for c in out if c.kind == "static"]
    hopf = [c for c in out if c.kind == "hopf"]
    assert len(static) == 1 and abs(static[0].value - 1.0) < 1e-9
    assert len(hopf) == 2
    c = np.sqrt(B * (RHO_H - 1))
    for h in hopf:
        assert_allclose(h.value, RHO_H, rtol=1e-12)
        assert_allclose(h.omega0, np.sqrt(B * (RHO_H + SIGMA)), rtol=1e-10)
        assert h.loses_stability and h.dRe > 0  # C+- lose stability as rho grows
    assert_allclose(sorted(h.equilibrium[0] for h in hopf), [-c, c], rtol=1e-10)
    assert_allclose([h.equilibrium[2] for h in hopf], [RHO_H - 1] * 2, rtol=1e-10)


def test_hopf_and_lyapunov_report_them(capsys):
    argv = ["--config", str(LRZ), "--scenario", "lrz", "--over-range", "0", "30"]
    assert main(["hopf"] + argv) == 0
    crossings = json.loads(capsys.readouterr().out)["crossings"]
    assert [c["kind"] for c in crossings] == ["static", "hopf", "hopf"]
    assert main(["lyapunov"] + argv) == 0
    rows = json.loads(capsys.readouterr().out)["hopf"]
    # Lorenz's Hopf bifurcation at these values is subcritical (the cycles are unstable and
    # exist below rho_H), l1 the same at C+ and C- by the symmetry (x, y, z) -> (-x, -y, z).
    assert [r["criticality"] for r in rows] == ["subcritical", "subcritical"]
    assert rows[0]["l1"] > 0 and abs(rows[0]["l1"] - rows[1]["l1"]) < 1e-12 * abs(rows[0]["l1"])
