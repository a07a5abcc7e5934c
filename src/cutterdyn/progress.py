"""Progress of long computations: one line per stage or branch, through :mod:`logging` (the
``cutterdyn`` logger), which the front ends (the workflow's stage adapters, the CLI) show on
stderr, so that a run of minutes says what it is doing and a library user chooses for themself."""

from __future__ import annotations

import logging
import sys
import time
from contextlib import contextmanager
from typing import Iterator

__all__ = ["LOG", "timed_stage", "show_progress"]

#: The logger every progress line goes to.
LOG = logging.getLogger("cutterdyn")


@contextmanager
def timed_stage(what: str) -> Iterator[None]:
    """Log that ``what`` starts, and when it has ended, in how many seconds."""
    t = time.perf_counter()
    LOG.info("%s ...", what)
    yield
    LOG.info("%s: done in %.1f s", what, time.perf_counter() - t)


def show_progress(stream=None) -> None:
    """Show the progress lines, bare, on ``stream`` (default stderr); once per process."""
    if any(getattr(h, "_cutterdyn_progress", False) for h in LOG.handlers):
        return
    handler = logging.StreamHandler(stream or sys.stderr)
    handler.setFormatter(logging.Formatter("%(message)s"))
    handler._cutterdyn_progress = True
    LOG.addHandler(handler)
    LOG.setLevel(logging.INFO)
