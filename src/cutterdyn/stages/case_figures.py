"""Front end of rule ``case_figures``: the figure of every case of one scenario, from its trajectories."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from ..figures.cases import plot_case
from ..intermediates import IntermediateError, read_table

__all__ = ["draw_case_figures"]


def draw_case_figures(summary_path: str | Path, trajectory_paths: Mapping[str, str | Path],
                      variants: Sequence[str], title: str, out_dir: str | Path) -> None:
    """Draw ``<case>_<variant>.png/svg`` in ``out_dir`` from the simulation stage's files.

    Parameters
    ----------
    summary_path : path
        ``summary.csv`` (each case's system, gains and outcome under each variant).
    trajectory_paths : mapping
        Each case's ``<case>.csv``.
    variants : sequence of str
    title : str
        Said in every figure's title (the scenario).
    out_dir : path

    Raises
    ------
    IntermediateError
        A file that is damaged, or lacks a case or variant the figures need.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = {(r["case"], r["variant"]): r for r in read_table(summary_path, "simulation_summary")}
    for name, path in trajectory_paths.items():
        table = read_table(path, "trajectory")
        names = [c for c in table[0] if c not in ("variant", "t")] if table else []
        for v in variants:
            case = rows.get((name, v))
            if case is None:
                raise IntermediateError(summary_path, f"no row for case {name} under the {v} model")
            mine = [r for r in table if r["variant"] == v]
            if not mine:
                raise IntermediateError(path, f"no trajectory under the {v} model")
            t = np.array([float(r["t"]) for r in mine])
            dx = np.array([[float(r[s]) for r in mine] for s in names])
            label = f"Fig. {case['figure']}" if case["figure"] else name
            gains = f", Kc = {float(case['Kc']):g}, Kn = {float(case['Kn']):g}" if case["system"] == "controlled" else ""
            plot_case(t, dx, names, f"{label}: {title}, {v} model, R = {float(case['R']):g}{gains}", case["outcome"],
                      [out_dir / f"{name}_{v}.png", out_dir / f"{name}_{v}.svg"])
