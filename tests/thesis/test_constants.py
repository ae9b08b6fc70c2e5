"""The named constants of data/constants.csv (hoverlib.thesis.constants)."""

from __future__ import annotations

from pathlib import Path

import pytest
from bad_input import Case, check

from hoverlib.thesis import constants

# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "constants.get.unknown",
        lambda p: constants.get("cushion_aera_m2"),
        r"no constant named 'cushion_aera_m2'.*cushion_area_m2",
        KeyError,
    ),
    Case("constants.unit.unknown", lambda p: constants.unit("nope"), r"no constant named 'nope'", KeyError),
    Case("constants.source.unknown", lambda p: constants.source("nope"), r"no constant named 'nope'", KeyError),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
