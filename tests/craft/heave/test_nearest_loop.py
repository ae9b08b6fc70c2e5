"""Tests of hoverlib.craft.heave.nearest_loop: the loops of Fig 7.10 fitted to Eq 7.12, from a lag pole."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from bad_input import NAN, Case, check

from hoverlib.craft import heave
from hoverlib.thesis import models

#: Eq 7.12's actuation lag, 10 rad/s: the default of the pages that use these loops
LAG = 10.0


def test_target_poles_are_the_roots_of_eq_7_12() -> None:
    t = heave.target_poles()
    np.testing.assert_allclose(np.poly(t), models.C_7_12, rtol=1e-12)
    np.testing.assert_array_equal(t, np.sort_complex(t))


def test_nearest_structure_is_acceleration_through_a_lag_in_the_loop() -> None:
    r = heave.nearest_structure(LAG)
    assert (r.feedback, r.lag_in_loop) == ("acceleration", True)
    assert 3.5 < r.residual < 4.0
    # no structure of the search reaches Eq 7.12
    search = heave.structure_search(LAG)
    assert len(search) == 12
    assert min(x.residual for x in search.values()) == r.residual > 1.0


def test_pair_only_places_the_pair_and_the_product_of_poles_fixes_the_real_pole() -> None:
    r = heave.pair_only(LAG)
    assert r.residual < 1e-8
    z, w = heave.pair_zeta_wn(r.poles)
    assert (z, w) == pytest.approx(models.zeta_wn([1, 14, 380]), rel=1e-8)
    real = float(-np.real(r.poles[np.argmin(np.abs(np.imag(r.poles)))]))
    assert real == pytest.approx(676 * r.lag_pole / 380, rel=1e-8)
    assert r.lag_pole == pytest.approx(296 / (14 * 676 / 380 - 10.92), rel=1e-8)


def test_acceleration_at_lag_holds_its_lag_and_real_pole_is_the_matched_one() -> None:
    for p in (LAG, 20.0):
        r = heave.acceleration_at_lag(p)
        assert r.lag_pole == p and (r.feedback, r.lag_in_loop) == ("acceleration", True)
    r = heave.acceleration_at_lag(LAG)
    i = int(np.argmin(np.abs(np.imag(r.target))))
    assert heave.real_pole(r) == -np.real(r.matched[i]) > 0


def test_pair_zeta_wn_reads_the_pair() -> None:
    z, w = heave.pair_zeta_wn(np.roots([1.0, 14.0, 380.0]))
    assert (z, w) == pytest.approx((14 / (2 * 380**0.5), 380**0.5), rel=1e-12)


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "heave.pair_zeta_wn.real",
        lambda p: heave.pair_zeta_wn(np.array([-1.0, -2.0, -3.0])),
        r"no complex pair among",
    ),
    Case("heave.pair_zeta_wn.empty", lambda p: heave.pair_zeta_wn(np.array([])), r"non-empty array"),
    Case(
        "heave.pair_zeta_wn.nan",
        lambda p: heave.pair_zeta_wn(np.array([complex(NAN, 1.0), complex(NAN, -1.0)])),
        r"non-empty array of finite numbers",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
