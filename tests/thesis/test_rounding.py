"""Rounding intervals of printed numbers (hoverlib.thesis.rounding)."""

from __future__ import annotations

from pathlib import Path

import pytest
from bad_input import NAN, Case, check

from hoverlib.thesis import rounding

# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("rounding.half_unit.text", lambda p: rounding.half_unit("abc"), r"'abc' is not a printed number"),
    Case("rounding.half_unit.empty", lambda p: rounding.half_unit(""), r"'' is not a printed number"),
    Case("rounding.half_unit.nan", lambda p: rounding.half_unit("nan"), r"'nan' is not a number"),
    Case("rounding.half_unit.not_text", lambda p: rounding.half_unit(0.0053), r"number as printed \(a str"),
    Case(
        "rounding.propagate.nan",
        lambda p: rounding.propagate(lambda a: a, {"a": NAN}, {}),
        r"input 'a' = nan is not finite",
    ),
    Case(
        "rounding.propagate.negative_half_unit",
        lambda p: rounding.propagate(lambda a: a, {"a": 1.0}, {"a": -0.1}),
        r"half unit of 'a' must be finite and non-negative",
    ),
    Case(
        "rounding.propagate.unknown_input",
        lambda p: rounding.propagate(lambda a: a, {"a": 1.0}, {"b": 0.1}),
        r"half unit given for 'b', which is not an input",
    ),
    Case(
        "rounding.propagate.nan_result",
        lambda p: rounding.propagate(lambda a: NAN, {"a": 1.0}, {}),
        r"formula returned nan",
    ),
    Case(
        "rounding.tolerance.negative_spread",
        lambda p: rounding.tolerance(-0.01, "0.1"),
        r"spread must be finite and non-negative, got -0.01",
    ),
    Case("rounding.tolerance.nan_spread", lambda p: rounding.tolerance(NAN, "0.1"), r"spread must be finite"),
    Case(
        "rounding.tolerance.not_a_number", lambda p: rounding.tolerance(0.01, "abc"), r"'abc' is not a printed number"
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
