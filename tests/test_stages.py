"""The stage runners' file hand-offs: what one stage writes, the next reads back unchanged."""

from __future__ import annotations

import numpy as np
import pytest

from cutterdyn.intermediates import IntermediateError, read_table
from cutterdyn.files import write_csv
from cutterdyn.figures.cases import plot_case
from cutterdyn.stages.case_figures import draw_case_figures

STATES = ("I_d", "I_q", "alpha", "omega1", "omega2")


def _case_files(tmp_path):
    """A decaying and a cycling trajectory under two variants, written as the simulation stage does."""
    t = np.linspace(0.0, 20.0, 401)
    dx = {"derived": np.array([np.exp(-0.1 * t) * np.cos((1 + k) * t) / 3 for k in range(5)]),
          "printed": np.array([0.2 * np.sin((1 + k) * t + 0.1) for k in range(5)])}
    rows = [{"variant": v, "t": float(tt), **{s: float(x) for s, x in zip(STATES, d[:, k])}}
            for v, d in dx.items() for k, tt in enumerate(t)]
    write_csv(rows, ["variant", "t", *STATES], tmp_path / "fig9.csv")
    summary = [{"case": "fig9", "figure": 9, "variant": v, "system": "controlled", "R": 0.0566, "Kc": 1.5, "Kn": 0.5,
                "outcome": outcome} for v, outcome in (("derived", "decays"), ("printed", "limit_cycle"))]
    write_csv(summary, ["case", "figure", "variant", "system", "R", "Kc", "Kn", "outcome", "amplitude_omega1"],
              tmp_path / "summary.csv")
    return t, dx


def test_case_figures_from_the_files_equal_those_drawn_from_the_trajectories(tmp_path):
    t, dx = _case_files(tmp_path)
    draw_case_figures(tmp_path / "summary.csv", {"fig9": tmp_path / "fig9.csv"}, ["derived", "printed"],
                      "scenario s", tmp_path / "out")
    for v, outcome in (("derived", "decays"), ("printed", "limit_cycle")):
        # The second route: the figure drawn straight from the arrays, as the stage drew it before.
        plot_case(t, dx[v], STATES, f"Fig. 9: scenario s, {v} model, R = 0.0566, Kc = 1.5, Kn = 0.5", outcome,
                  [tmp_path / f"direct_{v}.png", tmp_path / f"direct_{v}.svg"])
        for ext in ("png", "svg"):
            assert (tmp_path / "out" / f"fig9_{v}.{ext}").read_bytes() == (tmp_path / f"direct_{v}.{ext}").read_bytes()


def test_a_case_or_variant_missing_from_the_files_is_named(tmp_path):
    _case_files(tmp_path)
    summary = tmp_path / "summary.csv"
    lines = summary.read_text().splitlines()
    summary.write_text("\n".join(ln for ln in lines if ",printed," not in ln) + "\n")
    with pytest.raises(IntermediateError, match=r"summary.csv: no row for case fig9 under the printed model"):
        draw_case_figures(summary, {"fig9": tmp_path / "fig9.csv"}, ["derived", "printed"], "s", tmp_path / "out")
    _case_files(tmp_path)
    traj = tmp_path / "fig9.csv"
    traj.write_text("\n".join(ln for ln in traj.read_text().splitlines() if not ln.startswith("printed,")) + "\n")
    with pytest.raises(IntermediateError, match=r"fig9.csv: no trajectory under the printed model"):
        draw_case_figures(summary, {"fig9": traj}, ["derived", "printed"], "s", tmp_path / "out")


def test_a_damaged_trajectory_file_is_named(tmp_path):
    _case_files(tmp_path)
    p = tmp_path / "fig9.csv"
    lines = p.read_text().splitlines()
    lines[5] = lines[5].rsplit(",", 1)[0] + ",nan"
    p.write_text("\n".join(lines) + "\n")
    with pytest.raises(IntermediateError, match=r"fig9.csv: line 6: column omega2 = 'nan' is not a finite number"):
        read_table(p, "trajectory")
