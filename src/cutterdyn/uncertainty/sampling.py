"""Distributions of a scenario's unstated parameters and the scrambled Sobol' design over them.

A distribution is one of ``{uniform: [lo, hi]}``, ``{normal: [mean, sd]}``,
``{log_uniform: [lo, hi]}`` or ``{tolerance: r}`` (uniform within ±r of the scenario's value,
relative). The design is SALib's Sobol' sample (Saltelli's scheme: N (D + 2) points, first-order
and total indices) on the unit cube, drawn by ``scipy.stats.qmc.Sobol`` scrambled with a fixed
seed, then mapped through each distribution's quantile function: reruns give the same samples.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

__all__ = ["Distribution", "SamplingError", "parse_distribution", "sobol_design", "KINDS"]

KINDS = ("uniform", "normal", "log_uniform", "tolerance")


class SamplingError(ValueError):
    """A distribution in the config is invalid; ``key`` names it, the message says why in one line."""

    def __init__(self, key: str, value, problem: str):
        self.key, self.value, self.problem = key, value, problem
        super().__init__(f"{key} = {value!r}: {problem}")


@dataclass(frozen=True)
class Distribution:
    """One parameter's distribution: ``kind`` and its two numbers (lo, hi or mean, sd)."""

    name: str
    kind: str
    a: float
    b: float

    def quantile(self, u: np.ndarray) -> np.ndarray:
        """The values at probabilities ``u`` (the inverse of the cumulative distribution)."""
        if self.kind == "normal":
            # Imported here: the config check parses distributions in Snakemake's main process,
            # where scipy.stats would cost every run, a no-change one included, seconds.
            from scipy import stats

            # Sobol' points may be exactly 0: clipped half a point inside, not to minus infinity.
            return stats.norm.ppf(np.clip(u, 1e-12, 1 - 1e-12), loc=self.a, scale=self.b)
        if self.kind == "log_uniform":
            return np.exp(np.log(self.a) + u * (np.log(self.b) - np.log(self.a)))
        return self.a + u * (self.b - self.a)

    def describe(self) -> str:
        """One line, as the report shows it."""
        if self.kind == "normal":
            return f"normal, mean {self.a:.6g}, sd {self.b:.3g}"
        return f"{self.kind.replace('_', '-')} on [{self.a:.6g}, {self.b:.6g}]"


def parse_distribution(name: str, spec: Mapping, base: float, key: str) -> Distribution:
    """A parameter's distribution from its config entry (``base``: the scenario's value).

    Raises
    ------
    SamplingError
        No known kind, a range with lo >= hi or one whose width overflows, a log-uniform
        range that is not positive, a negative sd or tolerance.
    """
    if not isinstance(spec, Mapping) or len(spec) != 1 or next(iter(spec)) not in KINDS:
        raise SamplingError(key, spec, "must be one of " + ", ".join(f"{{{k}: ...}}" for k in KINDS + ("from_fit",)))
    kind, v = next(iter(spec.items()))
    if kind == "tolerance":
        r = float(v)
        if not (np.isfinite(r) and 0 < r < 1):
            raise SamplingError(f"{key}.tolerance", v, "must be a relative tolerance in (0, 1)")
        lo, hi = sorted((base * (1 - r), base * (1 + r)))
        if lo == hi:
            raise SamplingError(f"{key}.tolerance", v, f"the scenario's value is 0, so ±{r:g} of it is no range "
                                                       "(give a uniform range)")
        return Distribution(name, "uniform", lo, hi)
    if not (isinstance(v, (list, tuple)) and len(v) == 2 and all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                                                  and np.isfinite(x) for x in v)):
        raise SamplingError(f"{key}.{kind}", v, "must be two finite numbers")
    a, b = float(v[0]), float(v[1])
    if kind == "normal" and not b > 0:
        raise SamplingError(f"{key}.normal", v, "the standard deviation must be positive")
    if kind in ("uniform", "log_uniform") and not a < b:
        raise SamplingError(f"{key}.{kind}", v, "must satisfy lo < hi")
    if kind == "uniform" and not np.isfinite(b - a):
        raise SamplingError(f"{key}.uniform", v, "its width hi - lo overflows a float: every sample would be "
                                                 "infinite (give a narrower range)")
    if kind == "log_uniform" and not a > 0:
        raise SamplingError(f"{key}.log_uniform", v, "a log-uniform range must be positive")
    return Distribution(name, kind, a, b)


def sobol_design(dists: list[Distribution], n: int, seed: int) -> np.ndarray:
    """SALib's Sobol' design (N (D + 2) rows, first-order and total indices) over the
    distributions, scrambled with ``seed``: the parameters' values, one row per sample."""
    from SALib.sample import sobol

    problem = {"num_vars": len(dists), "names": [d.name for d in dists], "bounds": [[0.0, 1.0]] * len(dists)}
    U = sobol.sample(problem, int(n), calc_second_order=False, scramble=True, seed=int(seed))
    return np.column_stack([d.quantile(U[:, j]) for j, d in enumerate(dists)])


@dataclass(frozen=True)
class FitModes:
    """Parameters sampled jointly from a calibration's fit: ``from_fit: <calibration>``.

    The fit's linearized covariance of the relative changes (its residual Jacobian with one
    tolerance per target, :func:`cutterdyn.claims.calibration._conditioning`), restricted to
    these parameters, is split into its principal directions; each is one independent standard
    normal input of the design (named after the calibration, its rank and the parameter that
    dominates it), so that the Sobol' indices stay defined for correlated parameters.
    """

    calibration: str
    names: tuple[str, ...]
    base: np.ndarray
    directions: np.ndarray    # (len(names), modes): the relative change per unit of each input

    @property
    def inputs(self) -> list[Distribution]:
        """One standard normal input per principal direction."""
        labels = []
        for k in range(self.directions.shape[1]):
            top = self.names[int(np.argmax(np.abs(self.directions[:, k])))]
            labels.append(f"{self.calibration} mode {k + 1} ({top})")
        return [Distribution(label, "normal", 0.0, 1.0) for label in labels]

    def values(self, xi: np.ndarray) -> dict[str, float]:
        """The parameters at the inputs ``xi`` (one value per direction)."""
        v = self.base * (1.0 + self.directions @ np.asarray(xi, dtype=float))
        return dict(zip(self.names, map(float, v)))


def fit_modes(calibration: str, names: list[str], fit: dict, key: str) -> FitModes:
    """The joint distribution of ``names`` from a calibration's ``fit.json``.

    Raises
    ------
    SamplingError
        A parameter the calibration did not fit, or a fit that leaves a direction undetermined
        (no covariance).
    """
    cov = (fit.get("conditioning") or {}).get("relative_covariance")
    fitted = fit.get("fitted") or {}
    for n in names:
        if n not in fitted:
            raise SamplingError(f"{key}.{n}.from_fit", calibration, f"does not fit {n} (it fits "
                                                                   f"{', '.join(sorted(fitted))})")
    if cov is None:
        raise SamplingError(f"{key}.{names[0]}.from_fit", calibration, "the fit leaves a direction of its parameters "
                                                                 "undetermined (no covariance): give them their own "
                                                                 "distributions")
    idx = [cov["names"].index(n) for n in names]
    S = np.asarray(cov["matrix"], dtype=float)[np.ix_(idx, idx)]
    w, U = np.linalg.eigh(S)
    order = np.argsort(w)[::-1]
    w, U = np.clip(w[order], 0.0, None), U[:, order]
    U = U * np.sign(U[np.argmax(np.abs(U), axis=0), range(U.shape[1])])  # each direction's largest entry positive
    return FitModes(calibration, tuple(names), np.array([float(fitted[n]) for n in names]), U * np.sqrt(w))


__all__ += ["FitModes", "fit_modes"]
