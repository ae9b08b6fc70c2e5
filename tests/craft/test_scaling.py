"""The whirling-arm scaling factors: C_B's error and the skirt fabric's, at earth gravity and in the arm's field."""

from __future__ import annotations

import math

import pytest
import sympy as sp

from hoverlib.craft import compressible_heave as chv
from hoverlib.craft import scaling
from hoverlib.ride import FroudeScaling


def test_at_earth_gravity_the_stiffness_error_is_the_dimensional_analysis_exponent() -> None:
    n = 1 / 0.19
    e = chv.froude_exponents()["error"]
    assert e == sp.Integer(1)
    assert scaling.adiabatic_stiffness_error(0.19) == pytest.approx(n ** float(e), rel=1e-12)
    assert scaling.adiabatic_stiffness_error(0.19) == pytest.approx(5.263, abs=5e-4)


def test_a_field_of_n_g_scales_the_stiffness_correctly_and_n_squared_the_fabric() -> None:
    s = 0.19
    assert scaling.adiabatic_stiffness_error(s, 1 / s) == pytest.approx(1.0, rel=1e-12)
    assert scaling.elastic_field(s) == pytest.approx(27.70, abs=5e-3)
    assert scaling.fabric_stiffness_error(s, scaling.elastic_field(s)) == pytest.approx(1.0, rel=1e-12)
    assert scaling.fabric_stiffness_error(s, 1.0) == pytest.approx(1 / s**2, rel=1e-12)


def test_the_required_stiffness_law_follows_from_the_froude_factors() -> None:
    """C_B must scale as m omega^2 / A^2: full/model = scale^2/g_ratio, checked against FroudeScaling."""
    s, g = 0.19, 3.0
    f = FroudeScaling(s, g * 9.80665)
    required = (1 / s**3) * f.frequency**2 / (1 / s**2) ** 2  # full/model of m omega^2 / A^2
    actual = s**3  # full/model of 1/V_c with the same atmosphere
    assert actual / required == pytest.approx(1 / scaling.adiabatic_stiffness_error(s, g), rel=1e-12)


def test_the_hover_field_is_the_lift_balance() -> None:
    g = scaling.hover_field(2.0, 1.039, 69.4)
    assert g == pytest.approx(2000 * 1.039 / (69.4 * 9.80665), rel=1e-12)
    assert g == pytest.approx(FroudeScaling.from_lift_balance(0.19, 2.0, 1.039, 69.4).g_ratio, rel=1e-12)
    assert 3.0 < g < 3.1


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: scaling.adiabatic_stiffness_error(1.5), "at most 1"),
        (lambda: scaling.adiabatic_stiffness_error(0.19, 0.0), "g_ratio"),
        (lambda: scaling.elastic_field(float("nan")), "scale"),
        (lambda: scaling.fabric_stiffness_error(0.19, -1), "g_ratio"),
        (lambda: scaling.hover_field(2.0, 1.039, 0), "mass_kg"),
        (lambda: scaling.hover_field("x", 1.039, 69.4), "pressure_kpa"),
    ],
)
def test_bad_input_is_named(call, match) -> None:
    with pytest.raises(ValueError, match=match):
        call()
    assert math.isfinite(scaling.elastic_field(0.19))
