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
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
