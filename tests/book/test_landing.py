"""The landing page's summary (hoverlib.book.landing)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
from bad_input import Case, check

from hoverlib.book import landing

# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "landing.summary_sentence.not_counts",
        lambda p: landing.summary_sentence(pd.DataFrame({"x": [1]})),
        r"expected the table of replication.summary\(\)",
    ),
    Case(
        "landing.Summary.not_counts",
        lambda p: landing.Summary(pd.DataFrame({"x": [1]})),
        r"expected the table of replication.summary\(\)",
    ),
]


def test_the_summary_draws_every_status_it_counts() -> None:
    s = landing.summary()
    fig = s.plot()
    labels = set(fig.axes[0].get_legend_handles_labels()[1])
    shown = {c for c in s.counts.columns if c != "all" and int(s.counts.loc["all", c])}
    assert labels == shown
    assert str(int(s.counts.loc["all", "all"])) in s.sentence()


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
