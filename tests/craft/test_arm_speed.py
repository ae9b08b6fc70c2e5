"""Tests of hoverlib.craft.arm_speed: the arm speed of a full-scale speed, in earth gravity and in the arm's field."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hoverlib.craft import arm_speed, heave


def test_the_hover_balance_gives_about_three_g() -> None:
    g_arm = arm_speed.hover_balance_field()
    assert g_arm == pytest.approx(2000.0 * 1.039 / 69.4, rel=1e-12)
    assert g_arm / 9.80665 == pytest.approx(3.05, abs=0.01)
    assert arm_speed.hover_balance_field(1.0) == pytest.approx(g_arm / 2, rel=1e-12)


def test_model_speed_is_froude_scaling_by_hand() -> None:
    """V_model = V_full sqrt(0.19 g_model / g): 30 kn is 22.1 ft/s in earth gravity and 38.6 ft/s in 3.05 g."""
    kn = 1852.0 / 3600.0
    for g_model in (9.80665, arm_speed.hover_balance_field()):
        expected = 30.0 * kn * math.sqrt(0.19 * g_model / 9.80665) / 0.3048
        assert arm_speed.model_speed_ft_s(30.0, g_model) == pytest.approx(expected, rel=1e-12)
    assert arm_speed.model_speed_ft_s(30.0) == pytest.approx(22.07, abs=0.01)
    np.testing.assert_allclose(arm_speed.model_speed_ft_s([30.0, 35.0], arm_speed.hover_balance_field()),
                               [38.57, 44.99], atol=0.01)  # fmt: skip


def test_the_surrogates_speed_lies_in_the_earth_g_range_only() -> None:
    t = arm_speed.arm_speeds()
    assert list(t.index) == ["earth g", "hover balance"]
    assert t.loc["earth g", "V_30"] < heave.ARM_SPEED_FT_S < t.loc["earth g", "V_35"]
    assert t.loc["hover balance", "V_30"] > 1.5 * heave.ARM_SPEED_FT_S
    assert t.loc["hover balance", "w_e_30"] == pytest.approx(2 * math.pi * t.loc["hover balance", "V_30"] / 10.0)
    assert 24.0 < t.loc["hover balance", "w_e_30"] < t.loc["hover balance", "w_e_35"] < 28.5


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: arm_speed.model_speed_ft_s(-30.0), "full_speed_kn must be positive"),
        (lambda: arm_speed.model_speed_ft_s(float("nan")), "full_speed_kn must be positive"),
        (lambda: arm_speed.model_speed_ft_s([]), "full_speed_kn must be positive"),
        (lambda: arm_speed.model_speed_ft_s(30.0, 0.0), "g_model must be positive"),
        (lambda: arm_speed.hover_balance_field(-2.0), "p_cushion_kpa must be finite and positive"),
    ],
)
def test_bad_input_names_the_problem(call, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        call()
