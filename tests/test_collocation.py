"""Periodic orbits by collocation: the discretization, its condensation and the Floquet multipliers,
against closed forms (a circle of known period and multipliers, products of known eigenvalues) and
a dense solve of the same system."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from cutterdyn.bifurcation.collocation import CollocationProblem, Orbit, basis
from cutterdyn.bifurcation.condensation import CondensedJacobian, LocalCondensation
from cutterdyn.bifurcation.floquet import floquet_multipliers, product_eigenvalues
from cutterdyn.linear.numeric import LinearModel
from cutterdyn.model.configured import configured_model


def _circle_model(b: float):
    """x, y on the circle of radius sqrt(mu) with frequency w (a stable radial multiplier
    exp(-2 mu T)), and z' = b z decoupled (the multiplier exp(b T))."""
    spec = {"states": ["x", "y", "z"], "parameters": {"mu": 1.0, "w": 1.0, "b": b},
            "equations": {"x": "(mu - x**2 - y**2)*x - w*y", "y": "w*x + (mu - x**2 - y**2)*y", "z": "b*z"}}
    return LinearModel(configured_model("circle", spec))


def _solve(lm, p, N=40, m=4, phase_shift=0.3, radius=1.1, period=2 * np.pi * 1.05):
    tau = np.linspace(0, 1, N + 1)
    nodes = (tau[:-1, None] + np.diff(tau)[:, None] * (np.arange(m) / m)).ravel()
    X = np.c_[radius * np.cos(2 * np.pi * nodes + phase_shift), radius * np.sin(2 * np.pi * nodes + phase_shift),
              0 * nodes]
    orb = Orbit(tau, X, period, p[0])
    pr = CollocationProblem(lm, p)
    ref = pr.phase_reference(orb)
    pin = np.zeros(orb.X.size + 2)
    pin[-1] = 1.0  # λ held
    for _ in range(8):
        F, parts = pr.system(orb, ref)
        jac = CondensedJacobian(LocalCondensation(parts, m), parts.phase, pin)
        orb = orb.with_vector(orb.vector() + jac.solve(-np.append(F, 0.0)))
    return pr, orb, jac


def test_newton_converges_to_the_circle_with_its_period():
    lm = _circle_model(-1.0)
    pr, orb, _ = _solve(lm, np.array([1.0, 1.0, -1.0]))
    assert_allclose(orb.T, 2 * np.pi, rtol=1e-12)
    assert_allclose(np.hypot(orb.X[:, 0], orb.X[:, 1]), 1.0, rtol=1e-9)
    assert_allclose(orb.amplitude(), [1.0, 1.0, 0.0], atol=1e-9)
    F, _ = pr.system(orb, pr.phase_reference(orb), jacobian=False)
    assert np.max(np.abs(F)) < 1e-11


def test_multipliers_keep_the_small_and_the_huge_ones():
    """exp(-4 pi) = 3.5e-6 and exp(b T) = 1e30 at once, and the trivial one at 1: the product of the
    transfer matrices, formed, would lose the small one."""
    b = 30 * np.log(10) / (2 * np.pi)
    lm = _circle_model(b)
    _, orb, jac = _solve(lm, np.array([1.0, 1.0, b]))
    flow = lm.rhs_batch(orb.X[::orb.m], np.tile([1.0, 1.0, b], (orb.N, 1)))
    mu, trivial = floquet_multipliers(jac.transfers(), flow)
    mu = np.sort(np.abs(mu))
    assert_allclose(mu[0], np.exp(-4 * np.pi), rtol=1e-8)
    assert_allclose(mu[1], 1e30, rtol=5e-3)  # the discretization's error on exp(b h) per interval
    assert abs(trivial - 1.0) < 1e-10


def test_product_eigenvalues_are_relatively_accurate_across_sixty_decades():
    """M_j = S_{j+1} diag(d) S_j^-1: the product's eigenvalues are the powers of d, known
    exactly, from 1e-30 to 1e30."""
    rng = np.random.default_rng(1)
    N, k = 30, 3
    S = [np.linalg.qr(rng.normal(size=(k, k)))[0] @ np.diag(rng.uniform(0.5, 2.0, k)) for _ in range(N)]
    S.append(S[0])
    rates = np.array([10.0 ** (30 / N), 10.0 ** (-30 / N), 1.0])
    B = np.array([S[j + 1] @ np.diag(rates) @ np.linalg.inv(S[j]) for j in range(N)])
    w = np.sort(np.abs(product_eigenvalues(B)))
    assert_allclose(w, [1e-30, 1.0, 1e30], rtol=1e-8)


def test_a_complex_pair_keeps_its_conjugate_beside_multipliers_at_zero():
    """A pair 1.82 exp(+/-2.46i) beside multipliers 0.2, 1e-400 and 1e-480: the roots of the two
    below what the product's rounding resolves, at random angles, once dropped the pair's conjugate
    (a torus point of a stiff family was missed)."""
    rng = np.random.default_rng(2)
    N, k = 40, 5
    S = [np.linalg.qr(rng.normal(size=(k, k)))[0] @ np.diag(rng.uniform(0.5, 2.0, k)) for _ in range(N)]
    S.append(S[0])
    r, th = 1.82 ** (1 / N), -2.46 / N
    D = np.zeros((k, k))
    D[:2, :2] = r * np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
    D[2, 2], D[3, 3], D[4, 4] = 0.2 ** (1 / N), 1e-10, 1e-12
    B = np.array([S[j + 1] @ D @ np.linalg.inv(S[j]) for j in range(N)])
    mu = product_eigenvalues(B)
    pair = 1.82 * np.exp(2.46j)
    assert_allclose(np.sort_complex(mu[np.abs(mu) > 0.1]), np.sort_complex([pair.conjugate(), 0.2, pair]), rtol=1e-8)
    assert np.sum(np.abs(mu) < 1e-300) == 2


def test_a_multiplier_far_below_rounding_costs_the_others_no_accuracy():
    """640 factors whose product has eigenvalues 0.97 exp(+/-1.1i), 0.15 and e^-5500 (a stiff
    state over a long period): grouping by the full spread, 640 groups, gave 1e235 for 0.97."""
    rng = np.random.default_rng(3)
    N, k = 640, 4
    S = [np.linalg.qr(rng.normal(size=(k, k)))[0] @ np.diag(rng.uniform(0.5, 2.0, k)) for _ in range(N)]
    S.append(S[0])
    r, th = 0.97 ** (1 / N), 1.1 / N
    D = np.zeros((k, k))
    D[:2, :2] = r * np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
    D[2, 2], D[3, 3] = 0.15 ** (1 / N), np.exp(-5500 / N)
    B = np.array([S[j + 1] @ D @ np.linalg.inv(S[j]) for j in range(N)])
    mu = product_eigenvalues(B)
    assert_allclose(np.sort(np.abs(mu))[1:], [0.15, 0.97, 0.97], rtol=1e-8)
    assert np.min(np.abs(mu)) < 1e-300


def test_condensed_solve_equals_the_dense_bordered_solve():
    lm = _circle_model(-0.5)
    pr, orb, _ = _solve(lm, np.array([1.0, 1.0, -0.5]), N=7, m=3)
    F, parts = pr.system(orb, pr.phase_reference(orb))
    rng = np.random.default_rng(2)
    row = rng.normal(size=orb.X.size + 2)
    jac = CondensedJacobian(LocalCondensation(parts, orb.m), parts.phase, row)
    # The same matrix, dense: each interval's rows on its nodes (wrapping), (T, λ), then the borders.
    N, m, n = orb.N, orb.m, 3
    A = np.zeros((N * m * n + 2, N * m * n + 2))
    for j in range(N):
        for i in range(m + 1):
            node = (j * m + i) % (N * m)
            A[j * m * n:(j + 1) * m * n, node * n:(node + 1) * n] += parts.blocks[j][:, i * n:(i + 1) * n]
        A[j * m * n:(j + 1) * m * n, -2:] = parts.pcols[j]
    A[-2, :-2] = parts.phase.ravel()
    A[-1] = row
    rhs = rng.normal(size=A.shape[0])
    assert_allclose(jac.solve(rhs), np.linalg.solve(A, rhs), rtol=1e-9, atol=1e-11)


@pytest.mark.parametrize("m", [2, 3, 4, 5])
def test_the_basis_interpolates_polynomials_of_its_degree_exactly(m):
    b = basis(m)
    s = np.linspace(0, 1, 11)
    poly = np.polynomial.Polynomial(np.arange(1, m + 2))  # degree m
    nodes = np.arange(m + 1) / m
    assert_allclose(b.values(s) @ poly(nodes), poly(s), rtol=1e-12)
    assert_allclose(b.D @ poly(nodes), poly.deriv()(b.z), rtol=1e-11)


def test_an_adapted_mesh_keeps_the_orbit_and_gathers_where_it_bends():
    """A relaxation-like profile (fast jumps): the adapted mesh puts more intervals at the jumps, and
    the orbit interpolated onto it is the same curve."""
    lm = _circle_model(-1.0)
    N, m = 40, 4
    tau = np.linspace(0, 1, N + 1)
    nodes = (tau[:-1, None] + np.diff(tau)[:, None] * (np.arange(m) / m)).ravel()
    x = np.tanh(20 * np.sin(2 * np.pi * nodes))
    orb = Orbit(tau, np.c_[x, np.cos(2 * np.pi * nodes), 0 * x], 1.0, 1.0)
    new, _ = orb.adapted(np.array([1.0, 1.0, 1.0]))
    h = np.diff(new.tau)
    near_jump = (np.abs(new.tau[:-1] - 0.5) < 0.05) | (new.tau[:-1] < 0.05) | (new.tau[:-1] > 0.95)
    assert h[near_jump].mean() < 0.5 * h[~near_jump].mean()
    t = np.linspace(0, 1, 37, endpoint=False)
    assert_allclose(new.at(t)[:, 1], orb.at(t)[:, 1], atol=1e-4)  # (degree 4 on the wider flat intervals)
    del lm
