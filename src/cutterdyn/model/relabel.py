"""Two parameters of a model exchanged: an exact renaming of symbols, so that an analysis that
continues a model's first parameter (a crossing search, the design chart's x) runs in any of
the paper's built-in model's, whose parameter order is fixed (a configured model's are
reordered instead: :func:`cutterdyn.model.spec.continued_first`).
"""

from __future__ import annotations

import numpy as np

from .state_model import StateModel, per_model

__all__ = ["exchange_parameters"]


_exchanged = per_model(lambda model: {})  # each model's exchanged copies, by the pair


def exchange_parameters(model: StateModel, p: np.ndarray, a: str, b: str) -> tuple[StateModel, np.ndarray]:
    """The model and parameter vector with parameters ``a`` and ``b`` exchanged.

    An exact renaming of two symbols: a stage that works in the first parameter (a crossing
    search, the design chart's x) then works in any parameter, the result's values of the
    first being those of the other.
    """
    from dataclasses import replace

    names = list(model.parameter_names)
    for n in (a, b):
        if n not in names:
            raise ValueError(f"{n!r} is not a parameter of the model")
    if a == b:
        return model, np.array(p, dtype=float)
    # One exchanged model per model and pair, so that its numeric forms (linear_model, ...)
    # are built once however often a stage exchanges the same two parameters.
    swaps = _exchanged(model)
    if (a, b) not in swaps:
        A, B = model.parameters[names.index(a)], model.parameters[names.index(b)]
        swap = {A: B, B: A}
        cp = model.charpoly  # a model too large for its symbolic one has none (numeric coefficients)
        swaps[(a, b)] = replace(model, rhs=model.rhs.xreplace(swap),
                                charpoly=None if cp is None else tuple(c.xreplace(swap) for c in cp))
    swapped = swaps[(a, b)]
    q = np.array(p, dtype=float)
    ia, ib = names.index(a), names.index(b)
    q[[ia, ib]] = q[[ib, ia]]
    return swapped, q
