"""The fold search (cutterdyn.bifurcation.first_fold) against the continuation engine's branch."""

import pytest
from numpy.testing import assert_allclose

from cutterdyn.bifurcation.cycles import CycleSettings
from cutterdyn.bifurcation.first_fold import find_first_fold
from cutterdyn.bifurcation.hopf_cycles import branch_from_hopf
from cutterdyn.linear.numeric import LinearModel
from cutterdyn.model.derivation.results import build_state_model
from cutterdyn.nonlinear.lyapunov import MultilinearForms
from cutterdyn.parameters import parameter_vector
from cutterdyn.uncertainty.measures import boundary_hopf

# The printed model at the eigenvalue calibration's values (eig_T35), where the controlled system
# at Kc = 1.5 has its Bautin point near Kn = 1.04.
PARAMS = dict(R=0.09, L=2.3e-3, H=6.2e-5, K=3975.29147201015, J1=198.47518558003057, J2=198.75574355540382,
              psi_f=3.8, C=-9.872109299083832, kappa=0.0, gamma=-261.9904501354904, chi=10.0, T_L=0.0, u_d=0.0,
              u_q=0.0, Kc=0.0, Kn=0.0)
R_RANGE = (0.01, 0.2)


@pytest.fixture(scope="module")
def controlled():
    model = build_state_model("printed", "controlled")
    return LinearModel(model), MultilinearForms(model)


@pytest.mark.parametrize("Kn, changes", [(0.5, {}), (0.9, {}), (0.5, {"C": 1.3}), (0.5, {"K": 1.1}), (0.0, {}),
                                         (0.0, {"J1": 0.7}), (10.0, {})])
@pytest.mark.slow
def test_the_first_fold_is_the_engines_first_fold_of_cycles(controlled, Kn, changes):
    """On the same branch, the engine's (rtol 1e-10, every test function) and the fold search's
    (rtol 1e-8): the same first LPC to 1e-7 relative where the onset is subcritical, the same
    stability past it; where the engine's branch leaves the R range with no fold, so does the
    search; where the onset is supercritical, the engine's branch has no stable cycle at R > R0
    (no bistability), as the search says."""
    lm, forms = controlled
    q = dict(PARAMS, **{k: PARAMS[k] * f for k, f in changes.items()})
    p = parameter_vector(q, Kc=1.5, Kn=Kn)
    (h,) = boundary_hopf(lm, p[None], None, R_RANGE)
    got = find_first_fold(lm, forms, p, h.R0, h.omega0, h.x, R_RANGE)
    br, _ = branch_from_hopf(lm, forms, p, h.R0, h.omega0, h.x, R_range=R_RANGE, settings=CycleSettings())
    engine_bistable = any(pt.stable and pt.R > h.R0 for pt in br.points)
    assert got.bistable == engine_bistable
    if got.end == "supercritical":
        assert br.points[1].R < h.R0
        return
    lpc = [sp for sp in br.special if sp.type == "LPC"]
    if got.end == "no fold":
        assert got.note == br.end and br.end.startswith("left the R range") and not lpc
        return
    assert got.end == "fold" and lpc
    first = lpc[0]
    assert_allclose(got.R, first.R, rtol=1e-7)
    k = next(i for i, pt in enumerate(br.points) if pt.special and pt.R == first.R)
    assert got.stable_beyond == br.points[k + 1].stable
    assert got.R > h.R0


@pytest.mark.slow
def test_near_the_bautin_point_a_seed_past_the_fold_is_shrunk_and_the_fold_found(controlled):
    """Close to the Bautin point the fold sits at small amplitude, below the default seed: the
    search shrinks its seed and finds the fold the engine finds from a seed below it (R_LPC to
    1e-7, as above), the width falling toward the Bautin point."""
    lm, forms = controlled
    p0 = parameter_vector(PARAMS, Kc=1.5, Kn=0.0)
    (h,) = boundary_hopf(lm, p0[None], None, R_RANGE)
    widths = []
    for Kn in (1.0, 1.03):
        p = parameter_vector(PARAMS, Kc=1.5, Kn=Kn)
        got = find_first_fold(lm, forms, p, h.R0, h.omega0, h.x, R_RANGE)
        br, _ = branch_from_hopf(lm, forms, p, h.R0, h.omega0, h.x, R_range=R_RANGE, settings=CycleSettings(),
                                 seed_amplitude=0.02)
        first = next(sp for sp in br.special if sp.type == "LPC")
        assert got.bistable
        assert_allclose(got.R, first.R, rtol=1e-7)  # the widths, ~1e-7, to a few per cent
        widths.append(got.R - h.R0)
    assert widths[0] > widths[1] > 0
