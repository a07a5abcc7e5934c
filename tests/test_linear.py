"""Linear analysis against systems with known answers, and the two routes agreeing."""

import itertools

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from cutterdyn.linear.numeric import LinearModel
from cutterdyn.linear.crossings import find_crossings, split_eigenvalues
from cutterdyn.linear.equilibria import find_equilibria, scan_R
from cutterdyn.linear.hurwitz import (bialternate_product, hurwitz_determinant, hurwitz_determinants,
                                     hurwitz_determinants_batch, hurwitz_matrix, orlando_determinant)
from cutterdyn.parameters import parameter_vector
from cutterdyn.model.state_model import StateModel
from cutterdyn.model.symbols import param, state

RC, RS = 0.07, 0.15  # the analytic Hopf and static points of the test system


def analytic_model() -> StateModel:
    """A four-state system with a Hopf point at R = RC (omega(R) = 1 + 2R) and a
    static one at R = RS; its other eigenvalues are -1 and R - RS."""
    R = param("R")
    x, y, a, iq = state("omega1"), state("omega2"), state("alpha"), state("I_q")
    mu = RC - R  # stable for R > RC, as in the paper
    w = 1 + 2 * R
    rhs = sp.Matrix([
        (R - RS) * iq,                       # I_q: static crossing at RS
        -a,                                  # alpha
        mu * x - w * y - x * (x**2 + y**2),  # omega1
        w * x + mu * y - y * (x**2 + y**2),  # omega2
    ])
    return StateModel("derived", "controlled", rhs)


@pytest.fixture(scope="module")
def analytic():
    return LinearModel(analytic_model())


def test_hurwitz_matrix_layout_of_eq21():
    H = hurwitz_matrix([1.0, 2.0, 3.0, 4.0, 5.0])
    assert_allclose(H[:3, :3], [[1, 1, 0], [3, 2, 1], [5, 4, 3]])
    assert_allclose(H[4], [0, 0, 0, 0, 5])


def test_orlando_formula():
    """Δ_{n-1} = (-1)^{n(n-1)/2} Π_{i<j} (λi + λj) for a monic polynomial."""
    roots = np.array([-1.0, -2.5, -0.3 + 2j, -0.3 - 2j, -4.0])
    p = np.real(np.poly(roots))[1:]
    n = len(roots)
    prod = np.prod([roots[i] + roots[j] for i, j in itertools.combinations(range(n), 2)])
    assert_allclose(hurwitz_determinants(p)[n - 2], (-1) ** (n * (n - 1) // 2) * prod.real, rtol=1e-10)
    assert np.all(hurwitz_determinants(p) > 0)  # all roots stable


def test_finds_the_analytic_hopf_and_static_points(base_parameters, analytic):
    crossings, _ = find_crossings(analytic, parameter_vector(base_parameters), (0.01, 0.3), 100)
    kinds = {c.kind: c for c in crossings}
    assert set(kinds) == {"hopf", "static"}
    h = kinds["hopf"]
    assert_allclose(h.value, RC, rtol=1e-12)
    assert_allclose(h.omega0, 1 + 2 * RC, rtol=1e-10)
    assert_allclose(h.dRe, -1.0, rtol=1e-8)
    assert_allclose(h.dIm, 2.0, rtol=1e-8)
    assert h.loses_stability  # the others (-1, RC - RS < 0) are stable
    s = kinds["static"]
    assert_allclose(s.value, RS, rtol=1e-12)
    assert_allclose(s.dRe, 1.0, rtol=1e-8)
    assert s.loses_stability  # at RS > RC the pair is stable (Re = RC - RS), so is -1


def test_equilibria_known_and_unique(base_parameters, analytic):
    eqs = find_equilibria(analytic, parameter_vector(base_parameters, R=0.2))
    assert len(eqs) == 1 and np.allclose(eqs[0], 0)


def test_equilibria_not_unique_reported(base_parameters):
    """x' = x (1 - x^2)-type speed equation: three equilibria, all found."""
    w1, w2 = state("omega1"), state("omega2")
    rhs = sp.Matrix([-state("I_q"), -state("alpha"), w2 - w1, w1 * (1 - w1**2) - 0 * w2])
    lm = LinearModel(StateModel("derived", "controlled", rhs))
    eqs = find_equilibria(lm, parameter_vector(base_parameters), omega_range=(-5, 5))
    assert_allclose(sorted(e[2] for e in eqs), [-1.0, 0.0, 1.0], atol=1e-10)


def test_split_eigenvalues_orders_as_the_paper():
    pair, others = split_eigenvalues(np.array([-0.0056, 6.1268j, -6.1268j, -26.4589]))
    assert pair == pytest.approx(6.1268j)
    assert_allclose(others.real, [-26.4589, -0.0056])


@pytest.fixture(scope="module")
def fitted_printed():
    """The printed controlled model at parameters where it has a Hopf point near 0.0565."""

    from cutterdyn.model.derivation.results import derive_all

    d = derive_all()
    lm = LinearModel(d.models[("printed", "controlled")])
    p = dict(R=0.0565, L=2.3e-3, H=6.2e-5, K=6533.67, J1=200.921, J2=956.987, psi_f=3.8, C=156.175,
             kappa=0.0, gamma=-266.288, chi=10.0, T_L=0.0, u_d=0.0, u_q=0.0, Kc=1.5, Kn=0.0)
    return lm, p


@pytest.mark.slow
def test_transversality_matches_finite_differences(fitted_printed):
    lm, p = fitted_printed
    crossings, _ = find_crossings(lm, parameter_vector(p), (0.03, 0.1), 200)
    hopf = [c for c in crossings if c.kind == "hopf"]
    assert hopf
    for c in hopf:
        h = 1e-7
        lam = []
        for R in (c.value - h, c.value + h):
            eig = np.linalg.eigvals(lm.jacobian(np.zeros(4), parameter_vector(p, R=R)))
            lam.append(eig[np.argmin(np.abs(eig - 1j * c.omega0))])
        fd = (lam[1] - lam[0]) / (2 * h)
        assert_allclose([c.dRe, c.dIm], [fd.real, fd.imag], rtol=1e-5)


def test_hurwitz_and_eigenvalue_routes_agree(fitted_printed):
    """At each Hurwitz root the eigenvalues cross: a pure imaginary pair (Hopf) or a
    zero eigenvalue (static), and the count of unstable eigenvalues changes by 2 or 1."""
    lm, p = fitted_printed
    crossings, _ = find_crossings(lm, parameter_vector(p), (0.02, 0.12), 300)
    assert {c.kind for c in crossings} == {"hopf", "static"}
    for c in crossings:
        eig = np.linalg.eigvals(lm.jacobian(np.zeros(4), parameter_vector(p, R=c.value)))
        crit = eig[np.argmin(np.abs(eig - 1j * c.omega0))]
        assert abs(crit.real) < 1e-8 * np.max(np.abs(eig))
        counts = [int(np.sum(np.linalg.eigvals(lm.jacobian(np.zeros(4), parameter_vector(p, R=R))).real > 0))
                  for R in (c.value * (1 - 1e-6), c.value * (1 + 1e-6))]
        assert abs(counts[0] - counts[1]) == (2 if c.kind == "hopf" else 1)


def test_batched_hurwitz_determinants_equal_the_one_at_a_time_route():
    rng = np.random.default_rng(3)
    P = rng.normal(size=(7, 5))
    assert_allclose(hurwitz_determinants_batch(P), [hurwitz_determinants(p) for p in P], rtol=1e-12, atol=1e-12)


def test_one_hurwitz_minor_is_that_of_all_minors_bit_for_bit():
    rng = np.random.default_rng(4)
    for n in (2, 3, 5, 6):
        p = rng.normal(size=n)
        H = np.zeros((n, n))  # eq (21) entry by entry, the route hurwitz_matrix replaced
        for i, j in itertools.product(range(1, n + 1), repeat=2):
            if 0 <= 2 * i - j <= n:
                H[i - 1, j - 1] = np.concatenate([[1.0], p])[2 * i - j]
        assert np.array_equal(hurwitz_matrix(p), H)
        assert [hurwitz_determinant(p, k) for k in range(1, n + 1)] == list(hurwitz_determinants(p))


def test_scalar_evaluation_is_bit_for_bit_that_of_arrays(analytic, base_parameters, fitted_printed):
    """rhs, Jacobian, ∂f/∂R and the charpoly evaluate on Python floats (faster): the same bits
    as the lambdified expressions on numpy arrays, for the analytic model and for the paper's
    (square roots, powers, quotients)."""
    rng = np.random.default_rng(5)
    lm_paper, p_paper = fitted_printed
    for lm, p0 in ((analytic, parameter_vector(base_parameters)), (lm_paper, parameter_vector(p_paper))):
        for _ in range(50):
            x = rng.normal(scale=100.0, size=lm.n)
            p = p0 * rng.uniform(0.5, 1.5, size=p0.size)
            for fast, raw in ((lm.rhs, lm._f), (lm.jacobian, lm._J), (lm.rhs_R, lm._fR),
                              (lm.charpoly, lm._charpoly)):
                assert np.array_equal(fast(x, p), np.asarray(raw(x, p), dtype=float))


def test_batched_scan_follows_the_branch_as_point_by_point_newton(fitted_printed):
    """The chunked, batched scan against the plain route: Newton from the previous point."""
    lm, p = fitted_printed
    q = dict(p, T_L=50.0)  # a load moves the equilibrium off the origin, so Newton has work
    pv = parameter_vector(q, R=0.02)
    x0 = find_equilibria(lm, pv)[0]
    R = np.linspace(0.02, 0.045, 57)  # the branch folds near R = 0.0486 at this load
    scan = scan_R(lm, parameter_vector(q), R, x0)
    x = x0
    for k, r in enumerate(R):
        x = lm.newton(x, parameter_vector(q, R=r))
        assert_allclose(scan.equilibria[k], x, rtol=1e-9, atol=1e-12)
        c = lm.charpoly(x, parameter_vector(q, R=r))
        assert_allclose(scan.p[k], c, rtol=1e-9)
        assert_allclose(np.sort_complex(scan.eig[k]), np.sort_complex(np.linalg.eigvals(lm.jacobian(x, parameter_vector(q, R=r)))),
                        rtol=1e-8, atol=1e-10)
    assert np.ptp(scan.equilibria[:, lm.model.state_names.index("I_q")]) > 0


def test_exchanging_two_parameters_renames_them_exactly_and_once_per_model(base_parameters):
    from cutterdyn.model.relabel import exchange_parameters
    from cutterdyn.linear.crossings import find_crossings_in

    m = analytic_model()
    p = parameter_vector(base_parameters, R=0.1, Kc=0.3)
    swapped, q = exchange_parameters(m, p, "R", "Kc")
    R, Kc = param("R"), param("Kc")
    assert swapped.rhs == m.rhs.xreplace({R: Kc, Kc: R})
    assert q[list(m.parameter_names).index("R")] == 0.3 and q[list(m.parameter_names).index("Kc")] == 0.1
    # The same pair again, at other values: the same model, so its numeric forms are reused.
    again, q2 = exchange_parameters(m, parameter_vector(base_parameters, R=0.2), "R", "Kc")
    assert again is swapped and q2[list(m.parameter_names).index("Kc")] == 0.2
    # Kc is absent from this model, R enters it: scanning "Kc" in R's place finds no
    # crossing, and scanning R itself through the exchange back finds the analytic Hopf point.
    assert find_crossings_in(m, p, "Kc", (0.0, 1.0)) == []
    back = find_crossings_in(swapped, q, "Kc", (0.01, 0.3))
    assert_allclose(sorted(c.value for c in back), [RC, RS], rtol=1e-9)


def test_the_bialternate_product_has_the_pair_sums_and_gives_the_hurwitz_minor():
    """2A ⊙ I against its defining property (eigenvalues λ_i + λ_j, i < j), and Orlando's
    Δ_{n-1} from A against the Hurwitz minor of A's characteristic polynomial, for n = 2..6."""
    rng = np.random.default_rng(7)
    for n in range(2, 7):
        A = rng.normal(size=(3, n, n))
        B = bialternate_product(A)
        for a, b in zip(A, B):
            lam = np.linalg.eigvals(a)
            sums = [lam[i] + lam[j] for i in range(n) for j in range(i)]
            mu = np.linalg.eigvals(b)
            # Each pair sum is an eigenvalue (matched one to one: equal real parts defeat sorting).
            left = list(mu)
            for z in sums:
                k = int(np.argmin(np.abs(np.array(left) - z)))
                assert abs(left.pop(k) - z) < 1e-9
            p = np.poly(a)[1:]
            assert_allclose(orlando_determinant(a), hurwitz_determinant(p, n - 1), rtol=1e-9, atol=1e-12)
        assert_allclose(orlando_determinant(A), [orlando_determinant(a) for a in A], rtol=1e-14)
