"""The cutterdyn console script."""

import json
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose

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


@pytest.mark.slow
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


@pytest.mark.slow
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


EIG_T35 = ["--set", "K=3975.291472887015", "--set", "J1=198.47518558082447", "--set", "J2=198.75574364782648",
           "--set", "C=-9.872109240793861", "--set", "gamma=-261.99045013603154"]
CONTINUE = ["continue", "--config", str(ROOT / "config.yaml"), "--scenario", "stated", "--variant", "printed",
            "--system", "controlled", "--Kc", "1.5", "--Kn", "0.5", "--R-range", "0.01", "0.3"] + EIG_T35


@pytest.mark.slow
def test_continue_prints_special_points_and_branches(capsys):
    assert main(CONTINUE) == 0
    out = json.loads(capsys.readouterr().out)
    types = sorted({p["type"] for p in out["special_points"]})
    assert {"HB", "BP", "LPC"} <= set(types)
    assert all(set(p) == {"type", "R", "amplitude_omega1", "period", "branch"} for p in out["special_points"])
    cyc = [b for b in out["branches"] if b["branch"].startswith("PO")]
    assert cyc and all(set(b) == {"branch", "from", "end", "n_points"} for b in out["branches"])
    # The cycles of the boundary Hopf point end on the nontrivial equilibria's Hopf point.
    assert any(b["end"].startswith("arrival at the Hopf point") for b in cyc)


@pytest.mark.slow
def test_continue_engines_agree_on_the_fold(capsys):
    from cutterdyn.bifurcation.auto.fortran import auto_available

    if auto_available():
        pytest.skip(auto_available())
    main(CONTINUE)
    ours = [p for p in json.loads(capsys.readouterr().out)["special_points"] if p["type"] == "LPC"]
    assert main(CONTINUE + ["--engine", "auto"]) == 0
    theirs = [p for p in json.loads(capsys.readouterr().out)["special_points"] if p["type"] == "LPC"]
    first = min(ours, key=lambda p: -p["R"])
    match = min(theirs, key=lambda p: abs(p["R"] - first["R"]))
    assert match["R"] == pytest.approx(first["R"], rel=1e-4)
    assert match["amplitude_omega1"] == pytest.approx(first["amplitude_omega1"], rel=1e-3)


def test_continue_rejects_a_gain_on_the_original_system(capsys):
    rc = main(CONTINUE[:7] + ["--system", "original", "--Kn", "1", "--R-range", "0.01", "0.3"])
    assert rc == 2 and "--Kn" in capsys.readouterr().err


@pytest.mark.slow
def test_chart_prints_bautin_points_and_the_fold_curve(capsys):
    args = ["chart", "--config", str(ROOT / "config.yaml"), "--scenario", "stated", "--variant", "printed",
            "--system", "controlled", "--Kc", "1.5", "--R-range", "0.01", "0.2", "--y-range", "0", "2",
            "--n-y", "5"] + EIG_T35
    assert main(args) == 0
    out = json.loads(capsys.readouterr().out)
    (b,) = out["bautin"]
    assert set(b) == {"Kc", "R", "Kn", "omega0", "l2"} and 0 < b["Kn"] < 2 and b["l2"] < 0
    kn = [f["Kn"] for f in out["lpc_curve"]]
    assert kn == sorted(kn) and all(f["R"] > b["R"] for f in out["lpc_curve"])
    assert main(args[:-2] + ["--n-y", "1"]) == 2 and "--n-y" in capsys.readouterr().err
    assert main(args + ["--y", "Kc"]) == 2 and "config error: --y = 'Kc'" in capsys.readouterr().err


@pytest.mark.slow
def test_chart_over_another_parameter_names_it(capsys):
    # With Kn = 0.5, l1 = l1(Kn = 0.5, chi = 0) + c2 chi^2 (chi's friction enters l1 squared): the
    # Bautin points in chi sit at +-sqrt(-l1(0.5, 0) / c2), c2 = l1(Kn = 0, chi = 10) / 100.
    base = ["--config", str(ROOT / "config.yaml"), "--scenario", "stated", "--variant", "printed",
            "--system", "controlled", "--Kc", "1.5", "--R-range", "0.01", "0.2"] + EIG_T35

    def l1(Kn, chi):
        assert main(["lyapunov"] + base + ["--Kn", str(Kn), "--set", f"chi={chi}"]) == 0
        (h,) = [h for h in json.loads(capsys.readouterr().out)["hopf"] if abs(h["R0"] - 0.0565) < 1e-4]
        return h["l1"]

    chi_b = np.sqrt(-l1(0.5, 0.0) / (l1(0.0, 10.0) / 100.0))
    assert main(["chart"] + base + ["--y", "chi", "--y-range", "-100", "100", "--n-y", "5", "--set", "Kn=0.5"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [set(b) for b in out["bautin"]] == [{"Kc", "R", "chi", "omega0", "l2"}] * 2
    assert_allclose(sorted(b["chi"] for b in out["bautin"]), [-chi_b, chi_b], rtol=1e-6)
    assert out["lpc_curve"] and all(set(f) == {"chi", "R", "amplitude_omega1", "period"} for f in out["lpc_curve"])


@pytest.mark.parametrize("extra, flag", [(["--Kc", "nan"], "--Kc"), (["--set", "K=inf"], "--set K"),
                                         (["--n-grid", "100000000"], "--n-grid")])
def test_non_finite_and_unbounded_values_exit_2_naming_them(capsys, extra, flag):
    rc = main(BASE + ["--system", "controlled", "--R-range", "0.01", "0.2"] + extra)
    err = capsys.readouterr().err
    assert rc == 2 and err.startswith(f"config error: {flag}") and len(err.strip().splitlines()) == 1


def test_r_range_beyond_the_physical_window_exits_2(capsys):
    assert main(BASE + ["--system", "controlled", "--R-range", "0.01", "1e300"]) == 2
    assert "--R-range" in capsys.readouterr().err


@pytest.mark.slow
def test_a_range_over_decades_still_finds_the_crossing(capsys):
    args = BASE + ["--system", "original", "--set", "C=-69", "--set", "gamma=-259.8"]
    main(args + ["--R-range", "0.01", "0.2"])
    narrow = json.loads(capsys.readouterr().out)["crossings"]
    main(args + ["--R-range", "1e-6", "99"])
    wide = json.loads(capsys.readouterr().out)["crossings"]
    assert [c["kind"] for c in narrow] == [c["kind"] for c in wide if 0.01 < c["R0"] < 0.2]
    for a, b in zip(narrow, [c for c in wide if 0.01 < c["R0"] < 0.2]):
        assert b["R0"] == pytest.approx(a["R0"], rel=1e-10)


def test_chart_offers_no_dead_options(capsys):
    """The chart has one engine and does not use Kn as a gain (it steps its y axis): neither
    ``--engine`` nor ``--Kn`` is offered, and passing one is a usage error."""
    with pytest.raises(SystemExit):
        main(["chart", "--help"])
    usage = capsys.readouterr().out
    assert "--engine" not in usage and "--Kn" not in usage and "--y" in usage
    with pytest.raises(SystemExit) as exc:
        main(["chart"] + BASE[1:] + ["--system", "controlled", "--Kn", "1"])
    assert exc.value.code == 2


@pytest.mark.parametrize("extra, names", [
    (["--system", "controlled", "--Kc", "1e308"], "Kc = 1e+308"),         # a LinAlgError traceback before
    (["--system", "original", "--set", "J1=1e-300"], "J1 = 1e-300"),       # silent: no Hopf point, raw warnings
    (["--system", "original", "--set", "J1=1e-22"], "J1 = 1e-22"),         # finite, but cond(J) past 1e12
])
def test_degenerate_numbers_give_one_line_naming_the_parameters(capfd, extra, names):
    rc = main(["hopf", "--config", str(ROOT / "config.yaml"), "--scenario", "stated", "--variant", "printed",
               "--R-range", "0.01", "0.2"] + extra)
    err = capfd.readouterr().err
    assert rc == 1 and len(err.strip().splitlines()) == 1, err
    assert names in err and ("no stability verdict" in err or "too inaccurate" in err)
    assert "Warning" not in err and "Traceback" not in err


@pytest.mark.parametrize("content, says", [("{", "is not valid JSON"), ("[]", "not list"), ("null", "not NoneType"),
                                           ('{"name": "eig_T35"}', "lacks the key(s)")])
def test_a_damaged_fit_of_a_calibration_is_one_line_naming_it(capsys, tmp_path, content, says):
    fit = tmp_path / "calibration" / "eig_T35" / "printed" / "fit.json"
    fit.parent.mkdir(parents=True)
    fit.write_text(content)
    code = main(["hopf", "--config", str(ROOT / "config.yaml"), "--scenario", "eig_T35", "--variant", "printed",
                 "--system", "controlled", "--R-range", "0.01", "0.2", "--results", str(tmp_path)])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and str(fit) in err and says in err, err


def test_what_a_native_library_writes_to_stdout_goes_to_stderr(capfd, monkeypatch):
    """LAPACK's DLASCL lines (issue 47) go to file descriptor 1 from Fortran: while a command
    computes, that descriptor is stderr's, so stdout holds the JSON alone."""
    import os

    import cutterdyn.cli as cli

    def noisy(args):
        os.write(1, b" ** On entry to DLASCL parameter number  4 had an illegal value\n")
        print("a Python print too")
        return {"crossings": []}

    monkeypatch.setattr(cli, "_hopf", noisy)
    assert main(BASE + ["--system", "original"]) == 0
    out, err = capfd.readouterr()
    assert json.loads(out) == {"crossings": []}
    assert "DLASCL" in err and "a Python print too" in err


def test_chart_of_a_configured_scenario_follows_its_seeded_equilibrium(capsys):
    """Li et al.'s nontrivial scenario is seeded at ω = +sqrt(γ − 1): the chart's Hopf point is
    that branch's, γ_H = σ(σ + 4)/(σ − 2) (the multistart search alone found the origin's branch,
    which has none, and gave ``"hopf": null``)."""
    config = ROOT / "workflow" / "examples" / "pmsm_li2002" / "config.yaml"
    assert main(["chart", "--config", str(config), "--scenario", "nontrivial", "--over-range", "8", "20",
                 "--y", "sigma", "--y-range", "4", "8", "--n-y", "3"]) == 0
    out = json.loads(capsys.readouterr().out)
    sigma = 5.46
    assert out["hopf"]["value"] == pytest.approx(sigma * (sigma + 4) / (sigma - 2), rel=1e-9)
