"""The cutterdyn console script."""

import json
from pathlib import Path

import pytest

from cutterdyn.cli import main

ROOT = Path(__file__).resolve().parents[1]
BASE = ["hopf", "--config", str(ROOT / "config.yaml"), "--scenario", "stated", "--variant", "derived"]


def test_hopf_prints_crossings_as_json(capsys):
    rc = main(BASE + ["--system", "original", "--R-range", "0.01", "0.2", "--set", "C=-69", "--set",
                      "gamma=-259.8"])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    (c,) = out["crossings"]
    assert c["kind"] == "hopf" and 0.01 < c["R0"] < 0.2 and c["omega0"] > 0
    assert set(c) >= {"R0", "omega0", "kind", "dRe_dR", "dIm_dR"}


def test_hopf_controlled_system_uses_Kc(capsys):
    args = BASE + ["--system", "controlled", "--R-range", "0.01", "0.2", "--set", "C=-69", "--set", "gamma=-259.8"]
    main(args + ["--Kc", "0"])
    r0 = json.loads(capsys.readouterr().out)["crossings"][0]["R0"]
    main(args + ["--Kc", "1.5"])
    r15 = json.loads(capsys.readouterr().out)["crossings"][0]["R0"]
    assert r15 != pytest.approx(r0)


@pytest.mark.parametrize("extra, message", [
    (["--system", "original", "--R-range", "0.2", "0.01"], "config error: --R-range = [0.2, 0.01]"),
    (["--system", "original", "--R-range", "0.01", "0.2", "--set", "K=-3"], "config error: --set K = -3.0: must be > 0"),
    (["--system", "original", "--R-range", "0.01", "0.2", "--set", "Kx=3"], "config error: --set Kx: unknown parameter"),
    (["--system", "original", "--R-range", "0.01", "0.2", "--set", "K=stiff"], "config error: --set K = 'stiff'"),
    (["--system", "original", "--R-range", "0.01", "0.2", "--Kc", "1"], "config error: --Kc = 1.0"),
])
def test_bad_input_gets_one_line_and_exit_2(capsys, extra, message):
    assert main(BASE + extra) == 2
    err = capsys.readouterr().err
    assert err.startswith(message) and err.count("\n") == 1


def test_unknown_scenario_and_missing_fit(capsys, tmp_path):
    args = ["hopf", "--config", str(ROOT / "config.yaml"), "--variant", "printed", "--system", "original",
            "--R-range", "0.01", "0.2"]
    assert main(args + ["--scenario", "nope"]) == 2
    assert "unknown scenario" in capsys.readouterr().err
    assert main(args + ["--scenario", "eig_mechanical", "--results", str(tmp_path)]) == 2
    assert "does not exist" in capsys.readouterr().err


def test_lyapunov_prints_l1_psi_and_criticality(capsys):
    args = ["lyapunov", "--config", str(ROOT / "config.yaml"), "--scenario", "stated", "--variant", "derived",
            "--system", "controlled", "--Kc", "1.5", "--R-range", "0.01", "0.2",
            "--set", "C=-69", "--set", "gamma=-259.8"]
    assert main(args + ["--Kn", "0"]) == 0
    (h0,) = json.loads(capsys.readouterr().out)["hopf"]
    assert main(args + ["--Kn", "50"]) == 0
    (h1,) = json.loads(capsys.readouterr().out)["hopf"]
    assert h0["R0"] == pytest.approx(h1["R0"])  # Kn leaves the linearization alone
    for h in (h0, h1):
        assert h["psi"] == pytest.approx(-2 * h["omega0"] * h["l1"], rel=1e-9)
        assert h["criticality"] == ("supercritical" if h["l1"] < 0 else "subcritical")
    assert h1["l1"] != pytest.approx(h0["l1"])
