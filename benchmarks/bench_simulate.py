"""Benchmark: batched compiled integration vs scipy's solve_ivp, at matched accuracy.

1,000 trajectories of the controlled model (printed variant, the eig_mechanical
calibration's parameters, Kc = 1.5, Kn = 0.5) from random initial deviations and a
range of R. Both integrators are Dormand-Prince 5(4) at the same relative tolerance
(the batch controls the error of the deviation from the equilibrium, solve_ivp that of
the state). solve_ivp's throughput is measured on a subset and is per trajectory (it is
serial). Prints trajectories per second and the ratio.

    python benchmarks/bench_simulate.py [--n 1000] [--t-end 50] [--scipy-n 20] [--rtol 1e-7]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scipy.integrate import solve_ivp

from cutterdyn.simulation.kernels.compiled import compile_rhs
from cutterdyn.simulation.batch import integrate_batch
from cutterdyn.model.derivation.results import derive_all
from cutterdyn.parameters import parameter_vector

PARAMS = dict(R=0.0565, L=2.3e-3, H=6.2e-5, K=6533.67, J1=200.921, J2=956.987, psi_f=3.8, C=156.175,
              kappa=0.0, gamma=-266.288, chi=10.0, T_L=0.0, u_d=0.0, u_q=0.0, Kc=1.5, Kn=0.5)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1000)
    ap.add_argument("--t-end", type=float, default=50.0)
    ap.add_argument("--rtol", type=float, default=1e-7)
    ap.add_argument("--scipy-n", type=int, default=20)
    args = ap.parse_args()
    model = derive_all().models[("printed", "controlled")]
    rng = np.random.default_rng(0)
    N = args.n
    X0 = rng.uniform(-0.7, 0.7, (N, 4))
    P = np.tile(parameter_vector(PARAMS), (N, 1))
    P[:, 0] = rng.uniform(0.045, 0.07, N)
    Xeq = np.zeros((N, 4))  # the origin is the equilibrium here

    t0 = time.perf_counter()
    rhs_nb = compile_rhs(model)
    integrate_batch(rhs_nb, X0[:2], P[:2], Xeq[:2], 0.01, 1e3, 0.25, 2, args.rtol)  # JIT compile
    t_compile = time.perf_counter() - t0
    t0 = time.perf_counter()
    integrate_batch(rhs_nb, X0, P, Xeq, args.t_end, 1e3, 0.25, 2, args.rtol)
    t_batch = time.perf_counter() - t0

    # Plain Python right-hand side (lambdified sympy), as a user would write it.
    import sympy as sp

    f_py = sp.lambdify([model.states, model.parameters], list(model.rhs))

    def py_rhs(p):
        return lambda t, x: f_py(x, p)

    # scipy at the same relative tolerance (its error control is on the state, ours on the
    # deviation from the equilibrium, the stricter of the two here).
    chosen = args.rtol
    t0 = time.perf_counter()
    for k in range(args.scipy_n):
        solve_ivp(py_rhs(P[k]), (0, args.t_end), X0[k], method="RK45", rtol=chosen, atol=chosen * 1e-3)
    t_scipy = (time.perf_counter() - t0) / args.scipy_n

    rate_batch = N / t_batch
    rate_scipy = 1.0 / t_scipy
    print(f"trajectories: {N} x {args.t_end:g} s, controlled model (printed), R in [0.045, 0.07]")
    print(f"batch Dormand-Prince 5(4) (numba, rtol {args.rtol:g}, parallel): {rate_batch:.1f} trajectories/s "
          f"(compile {t_compile:.2f} s, not counted)")
    print(f"solve_ivp RK45 (plain Python rhs, rtol {chosen:g}): {rate_scipy:.2f} trajectories/s "
          f"(from {args.scipy_n} trajectories)")
    print(f"ratio: {rate_batch / rate_scipy:.0f}x (target >= 30x)")


if __name__ == "__main__":
    main()
