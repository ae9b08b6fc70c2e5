"""The static heave stiffness from a locked-height lift table: interpolation in blade angle, the slope, bad input."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from hoverlib.craft import static_stiffness as ss


def _table(k_n_m: float = 40e3) -> pd.DataFrame:
    """A synthetic table: lift falls linearly with height at a slope proportional to the blade angle."""
    rows = []
    for a in (0, 5, 10):
        for h in range(-2, 6):
            k = k_n_m * (1 + a / 10)
            rows.append({"h_n_cm": h, "alpha_deg": a, "L_kN": 3.0 - k * h / 100 / 1e3, "h_cm": 0.1 + 0.05 * (h + 2)})
    return pd.DataFrame(rows)


def test_a_straight_line_gives_its_slope_and_sqrt_k_over_m() -> None:
    r = ss.heave_stiffness(_table(), 0, 50.0, (-2, 5))
    assert r.stiffness_n_m == pytest.approx(40e3, rel=1e-9)
    assert r.stderr_n_m == pytest.approx(0, abs=1e-6)
    assert r.natural_frequency == pytest.approx(math.sqrt(40e3 / 50.0), rel=1e-12)
    assert r.heights_cm == tuple(float(h) for h in range(-2, 6))


def test_a_blade_angle_between_the_printed_ones_is_interpolated() -> None:
    r = ss.heave_stiffness(_table(), 7.5, 50.0, (0, 4))
    assert r.stiffness_n_m == pytest.approx(40e3 * (1 + 0.75), rel=1e-9)  # halfway between 1.5 and 2.0
    d = ss.at_blade_angle(_table(), 2.0, ("L_kN", "h_cm"))
    assert list(d.index) == list(range(-2, 6)) and np.allclose(d["h_cm"], 0.1 + 0.05 * (d.index + 2))


def test_against_the_gap_the_slope_is_in_the_gaps_metres() -> None:
    r = ss.heave_stiffness(_table(), 0, 50.0, (-2, 5), coordinate="h_cm")
    assert r.stiffness_n_m == pytest.approx(40e3 * 1 / 0.05, rel=1e-9)  # lift per cm of height over gap per cm


def test_table_5_1_at_the_12_degree_trim() -> None:
    from hoverlib.thesis import data

    r = ss.heave_stiffness(data.load_table_5_1(), 12, 69.4, (0, 4))
    assert 30e3 < r.stiffness_n_m < 40e3 and 21 < r.natural_frequency < 24


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"coordinate": "gap"}, "coordinate"),
        ({"mass_kg": 0.0}, "mass_kg"),
        ({"heights_cm": (4, 5)}, "at least 3"),
        ({"alpha_deg": 25.0}, "outside the printed blade angles"),
        ({"alpha_deg": float("nan")}, "outside the printed blade angles"),
    ],
)
def test_bad_input_is_named(kwargs: dict, match: str) -> None:
    args = {"table": _table(), "alpha_deg": 5.0, "mass_kg": 50.0, "heights_cm": (-2, 5)} | kwargs
    with pytest.raises(ValueError, match=match):
        ss.heave_stiffness(**args)


def test_a_table_without_lift_or_a_rising_lift_is_refused() -> None:
    with pytest.raises(ValueError, match="lacks column"):
        ss.heave_stiffness(_table().drop(columns="L_kN"), 5.0, 50.0, (-2, 5))
    rising = _table().assign(L_kN=lambda d: 3.0 + d["h_n_cm"] / 10)
    with pytest.raises(ValueError, match="does not fall"):
        ss.heave_stiffness(rising, 5.0, 50.0, (-2, 5))
