"""The CSV schema and its validating loader (hoverlib.tables)."""

from __future__ import annotations

from pathlib import Path

import pytest
from bad_input import Case, check

from hoverlib import tables

# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("tables.printed_decimals.text", lambda p: tables.printed_decimals("abc"), r"'abc' is not a number"),
    Case("tables.printed_decimals.nan", lambda p: tables.printed_decimals("nan"), r"'nan' is not a number"),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
