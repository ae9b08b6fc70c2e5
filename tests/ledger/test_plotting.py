"""hoverlib.ledger.plotting writes the caption directive the book's extension and the scope test read."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import IPython.display
import pytest
from bad_input import Case, check, fig_lines, fig_titled
from matplotlib.figure import Figure

from hoverlib.book import scope
from hoverlib.ledger import plotting


def _fig() -> Figure:
    fig = Figure()
    ax = fig.add_subplot()
    ax.plot([0, 1], [0, 1], "o-", color="C0", label="surrogate record")
    ax.plot([0, 1], [0, 2], "s--", color="C1", label="identified model")
    ax.legend()
    return fig


@pytest.fixture
def shown(monkeypatch):
    out = []
    monkeypatch.setattr(IPython.display, "display", lambda obj, raw=False: out.append(obj))
    return out


def test_thesis_figure_shows_png_then_caption_directive(shown) -> None:
    plotting.thesis_figure(_fig(), "7.12", "Root locus plot of heave control system", evidence="thesis data",
                           note="From Eq 7.12.")  # fmt: skip
    png, caption = shown
    assert set(png) == {"image/png", "text/plain"} and len(png["image/png"]) > 1000
    md = caption["text/markdown"]
    assert md.startswith("```{hoverlib-figure}\n:name: fig-7-12\n:item: Fig 7.12\n:evidence: thesis data\n:alt: ")
    assert "Fig. 7.12 rebuilt from the thesis's data: Root locus plot of heave control system. From Eq 7.12." in md
    assert caption["text/plain"].startswith("Fig. 7.12 rebuilt from the thesis's data")


def test_the_scope_list_reads_the_figure_back(shown, tmp_path) -> None:
    plotting.thesis_figure(_fig(), "5.3a", "Lift vs cushion pressure characteristics", evidence="thesis data")
    cell = {"cell_type": "code", "source": "", "metadata": {}, "outputs": [
        {"output_type": "display_data", "data": shown[1], "metadata": {}}]}  # fmt: skip
    (tmp_path / "ch05_static_measurements.ipynb").write_text(json.dumps({"cells": [cell], "metadata": {}}))
    (claim,) = scope.page_claims(tmp_path)
    expected = ("ch05_static_measurements", "Fig 5.3a", "fig-5-3a", "figure")
    assert (claim.page, claim.item, claim.anchor, claim.how) == expected
    assert "fig-5-3a" in scope.page_labels(tmp_path)["ch05_static_measurements"]


def test_surrogate_and_diagram_captions() -> None:
    assert plotting.caption_text("7.2", "Blade angle response to random input", "surrogate").startswith(
        "Fig. 7.2 rebuilt from a surrogate experiment: Blade angle"
    )
    assert plotting.caption_text("2.3", "Inner loop", "diagram") == "Fig. 2.3 redrawn: Inner loop."


def test_greyscale_lines_with_distinct_markers_pass() -> None:
    assert plotting.greyscale_problems(_fig()) == []


def test_png_is_drawn_at_twice_the_css_density_with_readable_text(shown) -> None:
    import base64
    import struct

    fig = _fig()
    fig.set_size_inches(6, 3)
    fig.axes[0].legend(fontsize=6)
    plotting.thesis_figure(fig, "7.12", "Root locus plot of heave control system", evidence="thesis data")
    png, caption = shown
    width = struct.unpack(">I", base64.b64decode(png["image/png"])[16:20])[0]
    # the drawing is 6 in at 192 dpi, less the margins bbox_inches="tight" trims (at 100 dpi it would be 600 px)
    assert 0.7 * 6 * plotting.DPI < width <= 6 * plotting.DPI + 10
    assert f":density: {plotting.DENSITY}\n" in caption["text/markdown"]
    # the smallest text is recorded in the PNG (nbval never compares pixels), not in the compared caption
    assert b"hoverlib:min-font-pt\x009.0" in base64.b64decode(png["image/png"]), "the 6 pt legend was raised to 9 pt"


def test_readable_text_leaves_larger_text_alone() -> None:
    fig = _fig()
    fig.axes[0].set_xlabel("x", fontsize=12)
    smallest = plotting.readable_text(fig, min_pt=9)
    assert smallest >= 9 and fig.axes[0].xaxis.label.get_fontsize() == 12


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "plotting.thesis_figure.bad_number", lambda p: plotting.caption_text("7", "x", "surrogate"), r"not like '7.12'"
    ),
    Case(
        "plotting.thesis_figure.bad_evidence",
        lambda p: plotting.caption_text("7.12", "x", "measured"),
        r"evidence 'measured'",
    ),
    Case(
        "plotting.thesis_figure.empty_title",
        lambda p: plotting.caption_text("7.12", " ", "surrogate"),
        r"needs a title",
    ),
    Case(
        "plotting.figure.not_a_figure",
        lambda p: plotting.figure("fig", "caption", name="fig-x"),
        r"expected a matplotlib Figure",
    ),
    Case("plotting.figure.no_axes", lambda p: plotting.figure(Figure(), "caption", name="fig-x"), r"no axes"),
    Case(
        "plotting.figure.title_names_figure",
        lambda p: plotting.figure(fig_titled("Fig. 7.12 rebuilt"), "c", name="fig-x"),
        r"names a thesis figure: put it in the caption",
    ),
    Case(
        "plotting.figure.hue_only",
        lambda p: plotting.figure(fig_lines(["C0", "C3"]), "c", name="fig-x"),
        r"differ only in hue",
    ),
    Case(
        "plotting.figure.bad_label",
        lambda p: plotting.figure(fig_lines(["k"]), "c", name="Fig 7.12"),
        r"figure label 'Fig 7.12'",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
