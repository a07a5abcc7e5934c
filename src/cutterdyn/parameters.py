"""Parameter vectors: a scenario's parameters in a model's order, and values set by name.

A model's vector holds :data:`cutterdyn.names.PARAMETER_NAMES` in order, then a scenario's law
parameters sorted by name (the order of ``StateModel.parameter_names``). Every analysis builds
its vectors with :func:`parameter_vector` and changes them with :func:`with_parameters`, so a
parameter's place is computed in one place.
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from .names import PARAMETER_INDEX, PARAMETER_NAMES

__all__ = ["parameter_vector", "with_parameters", "with_continued"]


def parameter_vector(params: Mapping[str, float], **overrides: float) -> np.ndarray:
    """Parameters in :data:`PARAMETER_NAMES` order, then a scenario's law parameters sorted by
    name (the order of :attr:`StateModel.parameter_names`), with overrides."""
    d = dict(params)
    d.update(overrides)
    extra = sorted(set(d) - set(PARAMETER_NAMES))
    return np.array([float(d[n]) for n in (*PARAMETER_NAMES, *extra)])


def with_parameters(p: np.ndarray, names: Sequence[str] | None = None, **values: float) -> np.ndarray:
    """A copy of the parameter vector ``p`` with the named parameters set.

    Parameters
    ----------
    p : array
        A parameter vector.
    names : sequence of str, optional
        The vector's parameter names (a model's ``parameter_names``); by default the paper's,
        which every vector begins with.
    **values : float
        The values to set, by name.
    """
    q = np.array(p, dtype=float)
    for name, value in values.items():
        q[PARAMETER_INDEX[name] if names is None else list(names).index(name)] = value
    return q


def with_continued(p: np.ndarray, value: float) -> np.ndarray:
    """A copy of the parameter vector ``p`` with the continued parameter set to ``value``: the
    vector's first, which every analysis continues in (a model's first parameter; R for the
    paper's)."""
    q = np.array(p, dtype=float)
    q[0] = value
    return q
