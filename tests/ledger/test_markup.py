"""Ledger text as HTML: typeset ASCII maths, row anchors, powers of ten (hoverlib.ledger.markup)."""

from __future__ import annotations

from pathlib import Path

import pytest
from bad_input import Case, check

from hoverlib.ledger import markup


def test_row_anchor_keeps_signs_apart() -> None:
    assert markup.row_anchor("ch5.t5_1.Q.h+5.a20") != markup.row_anchor("ch5.t5_1.Q.h-5.a20")


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("markup.row_anchor.empty", lambda p: markup.row_anchor(""), r"non-empty string"),
    Case("markup.row_anchor.not_a_string", lambda p: markup.row_anchor(5), r"non-empty string, got 5"),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
