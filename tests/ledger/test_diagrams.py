"""hoverlib.ledger.diagrams: the redrawn identification and adaptive-control diagrams (Figs 1.6, 3.1, 3.3, 8.7)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

from pathlib import Path

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402
from bad_input import Case, check

from hoverlib.ledger import diagrams  # noqa: E402


@pytest.mark.parametrize("figure", sorted(diagrams.FIGURES))
def test_every_figure_draws_inside_its_axes(figure: str) -> None:
    ax = diagrams.draw(figure)
    try:
        assert ax.patches, f"Fig {figure}: no boxes drawn"
        x0, x1 = ax.get_xlim()
        y0, y1 = ax.get_ylim()
        for patch in ax.patches:
            box = patch.get_extents().transformed(ax.transData.inverted())
            assert x0 - 1e-6 <= box.x0 and box.x1 <= x1 + 1e-6, f"Fig {figure}: a box leaves the axes in x"
            assert y0 - 1e-6 <= box.y0 and box.y1 <= y1 + 1e-6, f"Fig {figure}: a box leaves the axes in y"
        assert not ax.get_title(), "the caption names the thesis figure, not a title inside the plot"
    finally:
        plt.close(ax.figure)


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "diagrams.draw.unknown_figure",
        lambda p: diagrams.draw("3.2"),
        r"figure must be one of \['1.6', '3.1', '3.3', '8.7a', '8.7b', '8.7c'\]",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
