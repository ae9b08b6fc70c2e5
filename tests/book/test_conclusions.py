"""Chapter 10: each conclusion with the ledger rows that bear on it (hoverlib.book.conclusions)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
from bad_input import Case, check

from hoverlib.book import conclusions as ch10

# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("rebuild.ch10.conclusion.unknown", lambda p: ch10.conclusion("drag"), r"no conclusion 'drag'", KeyError),
    Case(
        "rebuild.ch10.rows_for.ledger_columns",
        lambda p: ch10.rows_for("system", pd.DataFrame({"id": ["ch2.x"]})),
        r"the ledger lacks column\(s\) \['source', 'evidence', 'status', 'errata'\]",
    ),
    Case("rebuild.ch10.rows_for.not_a_conclusion", lambda p: ch10.rows_for(7), r"expected a Conclusion or its key"),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
