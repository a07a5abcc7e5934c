"""Figures at print size: the layout check refuses what would be unreadable on A4, and the
report's width read back from a PNG is the size the figure was drawn at."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

import matplotlib.pyplot as plt

from cutterdyn.figures.style import HALF_WIDTH_IN, MIN_FONT_PT, PRINT_WIDTH_IN, FigureLayoutError, save_figure
from cutterdyn.figures.basins import plot_basins
from cutterdyn.figures.diagrams import plot_bifurcation_diagram
from cutterdyn.report.files import png_print_width


def test_text_below_the_minimum_font_is_refused(tmp_path):
    fig, ax = plt.subplots(figsize=(3.0, 2.0))
    ax.set_title("fine")
    ax.text(0.5, 0.5, "too small", fontsize=MIN_FONT_PT - 1)
    with pytest.raises(FigureLayoutError, match="too small.*below 7 pt"):
        save_figure(fig, [tmp_path / "f.png"])
    assert not (tmp_path / "f.png").exists()


def test_a_figure_wider_than_the_page_is_refused(tmp_path):
    fig, _ = plt.subplots(figsize=(PRINT_WIDTH_IN + 0.5, 2.0))
    with pytest.raises(FigureLayoutError, match="wider than the page"):
        save_figure(fig, [tmp_path / "f.png"])


def test_png_print_width_is_the_drawn_width(tmp_path):
    for width in (HALF_WIDTH_IN, PRINT_WIDTH_IN):
        fig, _ = plt.subplots(figsize=(width, 2.0))
        save_figure(fig, [tmp_path / "f.png"])
        assert_allclose(png_print_width((tmp_path / "f.png").read_bytes()), width, rtol=2e-3)
    with pytest.raises(ValueError, match="not a PNG"):
        png_print_width(b"GIF89a" + bytes(30))


def test_basins_are_framed_on_the_slice_not_on_the_cycle(tmp_path, monkeypatch):
    """A cycle whose projection spans +-80 must not set the axes: the slice's grid does."""
    captured = {}
    monkeypatch.setattr("cutterdyn.figures.basins.save_figure",
                        lambda fig, paths, rect=None: captured.update(ax=fig.axes[0]))
    a = b = np.linspace(-2.0, 2.0, 5)
    outcomes = np.full((5, 5), "decays", dtype=object)
    outcomes[0, 0] = "diverges"
    t = np.linspace(0, 2 * np.pi, 50)
    plot_basins(a, b, outcomes, [{"stable": False, "a": 80 * np.cos(t), "b": 80 * np.sin(t)}], {}, "t", [], "a", "b")
    ax = captured["ax"]
    assert_allclose(ax.get_xlim(), (-2.5, 2.5))
    assert_allclose(ax.get_ylim(), (-2.5, 2.5))


def test_a_uniform_basin_map_and_a_quiet_diagram_say_so_in_words(tmp_path, monkeypatch):
    texts = []
    for module in ("basins", "diagrams"):
        monkeypatch.setattr(f"cutterdyn.figures.{module}.save_figure",
                            lambda fig, paths, rect=None: texts.extend(t.get_text() for ax in fig.axes for t in ax.texts))
    a = b = np.linspace(-1.0, 1.0, 3)
    plot_basins(a, b, np.full((3, 3), "decays", dtype=object), [], {}, "t", [], "a", "b")
    assert any("every initial condition on the slice: decays" in t.replace("\n", " ") for t in texts)
    texts.clear()
    panel = {"label": "p", "variant": "derived", "special": [], "parameter": "mu", "xlabel": "mu", "ylabel": "amplitude of u",
             "branches": [{"kind": "equilibrium", "R": [0.1, 0.2], "amplitude": [0.0, 0.0], "stable": [True, True]}]}
    plot_bifurcation_diagram([panel], "t", [])
    assert any("no bifurcation in the mu range: 1 equilibrium branch stable throughout" in t.replace("\n", " ")
               for t in texts)


def test_each_file_draws_the_figure_once_and_the_layout_holds(tmp_path):
    def drawn(fig):
        events = []
        fig.canvas.mpl_connect("draw_event", lambda e: events.append(e))
        return events

    fig, ax = plt.subplots(figsize=(3.0, 2.0))
    ax.plot([0, 1], [0, 1])
    ax.set_xlabel("a long label that the layout must make room for")
    events = drawn(fig)
    save_figure(fig, [tmp_path / "f.png", tmp_path / "f.svg"])
    # One draw per file: tight_layout's placeholder engine would add a draw before each.
    assert len(events) == 2
    # And the layout is tight_layout's: the same as a figure laid out and saved by hand.
    ref, ax = plt.subplots(figsize=(3.0, 2.0))
    ax.plot([0, 1], [0, 1])
    ax.set_xlabel("a long label that the layout must make room for")
    ref.tight_layout()
    ref.savefig(tmp_path / "ref.png", dpi=120, metadata={"Software": None})
    assert (tmp_path / "f.png").read_bytes() == (tmp_path / "ref.png").read_bytes()


def test_labels_of_marks_close_together_are_stacked_not_overprinted():
    """Figs 9, 10 and 11 at nearly one point of the chart get three heights; a mark far away
    keeps the base height."""
    from cutterdyn.figures.chart import stacked_offsets

    assert stacked_offsets([(0.50, 0.50), (0.52, 0.51), (0.55, 0.49), (0.95, 0.10)]) == [0.0, 8.0, 16.0, 0.0]
