"""Dimensional analysis of the thesis's equations (hoverlib.thesis.dimensions)."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp
from bad_input import Case, X, Y, check

from hoverlib.thesis import dimensions

# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "dimensions.dimension.no_dimension", lambda p: dimensions.dimension(X, {}), r"symbol x has no dimension given"
    ),
    Case(
        "dimensions.dimension.not_a_dimension",
        lambda p: dimensions.dimension(X, {X: 3}),
        r"dimension of symbol x must be a sympy Dimension",
    ),
    Case(
        "dimensions.dimension.dims_not_mapping",
        lambda p: dimensions.dimension(X, [X]),
        r"dims must map each symbol to its Dimension, got list",
    ),
    Case(
        "dimensions.dimension.sum_of_dimensions",
        lambda p: dimensions.dimension(X + Y, {X: dimensions.LENGTH, Y: dimensions.TIME}),
        r"term x is L but term y is T",
        dimensions.DimensionError,
    ),
    Case(
        "dimensions.dimension.dimensioned_argument",
        lambda p: dimensions.dimension(sp.sinh(X), {X: dimensions.TIME}),
        r"the argument x of sinh has dimension T",
        dimensions.DimensionError,
    ),
    Case(
        "dimensions.dimension.nan",
        lambda p: dimensions.dimension(sp.nan * X, {X: dimensions.TIME}),
        r"non-finite number nan",
    ),
    Case("dimensions.dimension.malformed", lambda p: dimensions.dimension("1 +", {}), r"could not parse"),
    Case(
        "dimensions.fmt.unknown_base",
        lambda p: dimensions.fmt({"charge": 1}),
        r"unknown base dimension\(s\) \['charge'\]",
    ),
    Case("dimensions.fmt.not_mapping", lambda p: dimensions.fmt([1]), r"a dimension is a mapping"),
    Case(
        "dimensions.is_dimensionless.no_dimension",
        lambda p: dimensions.is_dimensionless(X * Y, {X: dimensions.TIME}),
        r"symbol y has no dimension given",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
