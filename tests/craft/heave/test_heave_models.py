"""Tests of hoverlib.craft.heave.models: the heave models of Eqs 7.9-7.12 and the plant of Fig 7.10."""

from __future__ import annotations

from pathlib import Path

import control
import numpy as np
import pytest
from bad_input import NAN, Case, check

from hoverlib.craft import heave
from hoverlib.thesis import models


def _den(sys: control.TransferFunction) -> np.ndarray:
    d = np.asarray(sys.den[0][0], dtype=float)
    return d / d[0]


def test_third_order_characteristic_polynomial_is_eq_7_10() -> None:
    g = heave.third_order_heave()
    np.testing.assert_allclose(_den(g), np.polymul([1, 1000], [1, 9.6, 576]))
    np.testing.assert_allclose(sorted(np.abs(g.poles())), sorted([1000, 24, 24]), rtol=1e-9)


def test_flat_plate_characteristic_polynomial_is_eq_7_11() -> None:
    np.testing.assert_allclose(_den(heave.flat_plate_heave()), [1, 10.92, 676])


def test_closed_loop_characteristic_polynomial_is_eq_7_12() -> None:
    np.testing.assert_allclose(_den(heave.series_lag_7_12()), models.C_7_12)
    # the printed factors (s + 10.0)(s^2 + 14s + 380), split exactly from models.C_7_12
    assert heave.LAG_7_12 == 10.0
    np.testing.assert_array_equal(heave.QUADRATIC_7_12, [1.0, 14.0, 380.0])


def test_series_lag_is_the_lag_times_the_flat_plate() -> None:
    """10/(s+10) (14s+380)/(s^2+14s+380), the reading the Fig 7.11 surrogate simulates."""
    g = heave.series_lag_7_12()
    ref = control.tf([10.0], [1.0, 10.0]) * control.tf([14.0, 380.0], [1.0, 14.0, 380.0])
    np.testing.assert_allclose(_den(g), _den(ref), rtol=1e-14)
    np.testing.assert_allclose(np.asarray(g.num[0][0], float), np.asarray(ref.num[0][0], float), rtol=1e-14)


def test_pair_constants_of_eqs_7_11_and_7_12() -> None:
    assert heave.WN_7_11 == 26.0
    assert heave.DAMPING_7_12 == 14.0 and heave.WN_7_12 == pytest.approx(380**0.5, rel=1e-15)


@pytest.mark.parametrize("maker", [heave.third_order_heave, heave.flat_plate_heave, heave.series_lag_7_12])
def test_heave_models_have_unit_static_gain(maker) -> None:
    assert float(np.real(control.dcgain(maker()))) == pytest.approx(1.0)


def test_flat_plate_is_the_linear_eq_7_4() -> None:
    # h'' + 2 zeta wn (h' - hg') + wn^2 (h - hg) = 0  =>  h/hg = (2 zeta wn s + wn^2)/(...)
    g = heave.flat_plate_heave()
    np.testing.assert_allclose(np.asarray(g.num[0][0], dtype=float), [10.92, 676])


def test_bad_polynomials_raise() -> None:
    with pytest.raises(ValueError, match="right half-plane"):
        heave.flat_plate_heave([1, -1, 4])
    with pytest.raises(ValueError, match="expected 4"):
        heave.third_order_heave([1, 2, 3])


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("heave.heave_numerator.degree", lambda p: heave.heave_numerator([1.0]), r"degree >= 2"),
    Case(
        "heave.heave_numerator.leading_zero",
        lambda p: heave.heave_numerator([0.0, 1.0, 2.0]),
        r"zero leading coefficient",
    ),
    Case(
        "heave.heave_numerator.unstable", lambda p: heave.heave_numerator([1.0, 2.0, -3.0]), r"non-positive last terms"
    ),
    Case(
        "heave.heave_numerator.nan",
        lambda p: heave.heave_numerator([1.0, NAN, 4.0]),
        r"NaN|finite",
    ),
    Case(
        "heave.third_order_heave.shape", lambda p: heave.third_order_heave([1.0, 2.0, 3.0]), r"expected 4 coefficients"
    ),
    Case(
        "heave.flat_plate_heave.unstable",
        lambda p: heave.flat_plate_heave([1.0, -1.0, 4.0]),
        r"closed right half-plane",
    ),
    Case(
        "heave.third_order_heave.nan",
        lambda p: heave.third_order_heave([1.0, NAN, 576.0, 1000.0]),
        r"Eq 7.9 denominator: .* NaN or infinite coefficient",
    ),
    Case(
        "heave.flat_plate_plant.nan",
        lambda p: heave.flat_plate_plant([1.0, NAN, 676.0]),
        r"NaN or infinite coefficient",
    ),
    Case(
        "heave.wave_acceleration.unstable",
        lambda p: heave.wave_acceleration([1.0, -1.0, 4.0]),
        r"root in the closed right half-plane",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
