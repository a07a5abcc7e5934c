"""What every Snakemake adapter script shares: bad input ends it with one line, not a traceback."""

from __future__ import annotations

import sys
from contextlib import contextmanager
from typing import Iterator

from ..claims.claims import ClaimsError
from ..files import DiskFullError
from ..intermediates import IntermediateError
from ..linear.equilibria import EquilibriumError
from ..model.expressions import LawError
from .loader import ConfigError

__all__ = ["one_line_errors", "auto_runner"]


@contextmanager
def one_line_errors() -> Iterator[None]:
    """Run a stage adapter so that a damaged input file or a bad value ends it with its one
    line on stderr (the rule's log) and exit status 1, never a traceback; so does a full disk, and
    a model whose equilibrium cannot be found or analysed (an :class:`EquilibriumError`, saying where).
    The stage's progress lines (:mod:`cutterdyn.progress`) go to stderr too."""
    import numpy as np

    from ..progress import show_progress

    show_progress()  # a long stage's progress lines, in the rule's log
    try:
        # numpy's raw overflow warnings stay out of the logs: what overflowed is said, once, by
        # the check that finds it (a degenerate linearization, a diverging trajectory).
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            yield
    except (IntermediateError, ConfigError, LawError, ClaimsError, DiskFullError, EquilibriumError) as exc:
        print(str(exc), file=sys.stderr, flush=True)
        sys.exit(1)


def auto_runner(threads: int = 1):
    """The AUTO-07p runner of a stage's cross-check, on the job's ``threads``; where AUTO cannot
    be used, the log says why."""
    from ..bifurcation.auto.runner import AutoRunner

    runner = AutoRunner(threads=threads)
    if runner.reason:
        print(f"AUTO-07p cross-check skipped: {runner.reason}", file=sys.stderr)
    return runner
