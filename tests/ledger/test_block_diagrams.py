"""The block diagrams of Figs 2.3-2.6, 7.1 and 7.10 (hoverlib.ledger.block_diagrams)."""

from __future__ import annotations

from pathlib import Path

import pytest
from bad_input import Case, check

from hoverlib.ledger import block_diagrams

# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "control_system.block_diagram.unknown_part",
        lambda p: block_diagrams.block_diagram(part="2.4"),
        r"part must be one of \['2.3', '2.5', '2.6', '7.1', '7.10'\]",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
