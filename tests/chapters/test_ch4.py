"""The Chapter 4 page: the printed metric/imperial pairs and the full-scale sizes."""

from __future__ import annotations

from pathlib import Path

import pytest
from bad_input import Case, check

from hoverlib.chapters import ch4

# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "rebuild.ch4.conversion.unknown",
        lambda p: ch4.conversion("ch4.conv.hull_lenght"),
        r"no metric/imperial pair 'ch4.conv.hull_lenght'",
        KeyError,
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
