"""AUTO-07p's own demos (tests/gallery/) through the own engine: every special point AUTO reports on
them found (parameter to 1e-5, period to 1e-4 relative), every point the engine reports there either
AUTO's or confirmed by an independent route (the Jacobian's eigenvalues; the multipliers by
segmented shooting), every branch ended as AUTO's does (homoclinic limits to 1e-3, the rest to 1e-4)
and none incomplete."""

import sys
from pathlib import Path

import pytest

from cutterdyn.bifurcation.auto.fortran import auto_available

sys.path.insert(0, str(Path(__file__).parent / "gallery"))
import compare as gallery  # noqa: E402

REFERENCE = gallery.reference()


@pytest.mark.parametrize("demo", gallery.DEMOS)
@pytest.mark.slow
def test_the_demo_gives_autos_points_and_ends(demo):
    pic = gallery.picture(demo)
    result = gallery.compare(demo, pic, REFERENCE[demo], gallery.shooting_verifier(demo))
    assert not result.missing, result.missing
    assert not result.extra, result.extra
    assert not result.incomplete, result.incomplete
    assert result.ends and all(e[-1] for e in result.ends), result.ends
    assert result.agree


def test_the_comparison_catches_a_missing_and_a_spurious_point():
    """The comparison itself: a reference point the picture lacks is missing, a point the picture
    has that neither the reference nor shooting confirms is extra, and a wrong end disagrees."""
    pic = gallery.picture("ab")
    ref = {"equilibria": [{"type": "HB", "value": 0.1650420453}, {"type": "LP", "value": 0.2}],
           "cycles": [{"hopf": 0.1650420453, "points": [], "end": {"type": "homoclinic", "value": 0.2}}]}
    result = gallery.compare("ab", pic, ref, lambda branch, point: False)
    assert ("equilibrium", "LP", 0.2) in result.missing
    assert [e[1:3] for e in result.extra] == [("LPC", pic.cycles[0].special[0].R)]
    assert not result.ends[0][-1]


AUTO_REASON = auto_available()


@pytest.mark.skipif(bool(AUTO_REASON), reason=AUTO_REASON or "AUTO available")
@pytest.mark.parametrize("demo", ["abc", "lrz", "plp", "ppp", "pp3"])
@pytest.mark.slow
def test_autos_driver_gives_the_demos_points_and_ends(demo):
    """AUTO-07p through cutterdyn's driver (what ``--engine auto`` and the cross-check run) on the
    demos whose families end at Hopf points or a homoclinic orbit: every reference point, no point
    the reference lacks (the fold and branch point AUTO reports beside each Hopf point, where the
    cycle vanishes, cleared), each family ended where the reference's does (abc's and pp3's at the
    other Hopf point, not round the family to NMX; lrz's at the period bound near its homoclinic)."""
    auto = gallery.auto_picture(demo)[1]()
    result = gallery.compare_auto(demo, auto, REFERENCE[demo])
    assert not auto.errors, auto.errors
    assert not result.missing, result.missing
    assert not result.extra, result.extra
    assert result.ends and all(e[-1] for e in result.ends), result.ends


@pytest.mark.skipif(bool(AUTO_REASON), reason=AUTO_REASON or "AUTO available")
@pytest.mark.slow
def test_autos_driver_keeps_the_two_symmetric_hopf_points_of_lorenz_apart():
    """Lorenz's C+ and C- lose stability at the same rho: two Hopf points, two cycle branches, each
    found from its own equilibrium's state."""
    eqs, run = gallery.auto_picture("lrz")
    auto = run()
    (h1, b1), (h2, b2) = auto.cycle_branches()
    assert b1 is not b2 and abs(h1.R - h2.R) < 1e-9 * h1.R
    hb = [sp for b in eqs for sp in b.special if sp.type == "HB"]
    assert len(hb) == 2
    for sp in hb:
        mine = auto.cycles_from(sp.R, 1e-6, dict(enumerate(sp.x)))
        other = b2 if mine is b1 else b1
        x0 = dict(enumerate(sp.x))
        own = h1 if mine is b1 else h2
        assert own.at_state(x0) and not (h2 if mine is b1 else h1).at_state(x0)
        assert other is not mine


@pytest.mark.skipif(bool(AUTO_REASON), reason=AUTO_REASON or "AUTO available")
def test_a_failed_auto_run_is_named_not_a_silent_partial_result(monkeypatch, capsys):
    """One AUTO run failing (the cycle runs timing out): the picture names it, the cross-check's
    rows without a counterpart are ``auto_failed``, and ``cutterdyn continue --engine auto`` says
    so in one line and exits non-zero, instead of printing the branches that did run."""
    from cutterdyn.bifurcation.auto import executable
    from cutterdyn.cli import main

    real = executable.AutoExecutable._exec

    def timing_out(self, d):
        if "IPS= 2" in (d / "fort.2").read_text():
            raise RuntimeError(f"./eqs.exe timed out after {self.timeout:g} s")
        real(self, d)

    monkeypatch.setattr(executable.AutoExecutable, "_exec", timing_out)
    auto = gallery.auto_picture("abc")[1]()
    assert auto.equilibria and not auto.cycles
    assert len(auto.errors) == 4 and auto.errors[0].startswith("cycles from the Hopf point at 0.204185: ")
    code = main(["continue", "--config", str(gallery.HERE / "abc.yaml"), "--scenario", "abc", "--over-range", "0", "0.4",
                 "--engine", "auto"])
    captured = capsys.readouterr()
    assert code == 1 and captured.out == ""
    (line,) = captured.err.strip().splitlines()
    assert line.startswith("no result: AUTO-07p failed: cycles from the Hopf point at 0.204185: ./eqs.exe timed out")
    assert line.endswith("(and 3 more of its runs)")
