"""AUTO-07p's own demos (tests/gallery/) through the own engine: every special point AUTO reports on
them found (parameter to 1e-5, period to 1e-4 relative), every point the engine reports there either
AUTO's or confirmed by an independent route (the Jacobian's eigenvalues; the multipliers by
segmented shooting), every branch ended as AUTO's does (homoclinic limits to 1e-3, the rest to 1e-4)
and none incomplete."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent / "gallery"))
import compare as gallery  # noqa: E402

REFERENCE = gallery.reference()


@pytest.mark.parametrize("demo", gallery.DEMOS)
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
