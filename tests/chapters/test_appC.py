"""Tests of hoverlib.chapters.appC (Appendix C): the wave factors and the static heave stiffness."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from bad_input import NAN, Case, check

from hoverlib.chapters import appC

INPUTS = appC.Inputs.build()


def test_wave_factor_rows_are_the_table() -> None:
    """Over 10 ft waves the factors lie between 0 and 1 (1 is the long-wave limit); the 3.3 ft waves reduce them."""
    t = appC.wave_factor_table()
    long, short = t.iloc[0], t.iloc[1]
    assert 0 < long["C_hw1 / perimeter"] < 1 and 0 < long["C_hw2 / (L B_c)"] < 1
    assert short["C_hw2 / (L B_c)"] < long["C_hw2 / (L B_c)"]
    assert appC.LEDGER.rebuild("appC.C_hw2_ratio.10ft") == long["C_hw2 / (L B_c)"]
    assert appC.LEDGER.rebuild("appC.C_hw1_ratio.3_3ft") == short["C_hw1 / perimeter"]


def test_static_stiffness_is_the_slope_at_the_input_angle() -> None:
    k, sk = appC.static_stiffness(INPUTS)
    assert k > 0 and 0 < sk < k
    at_10 = appC.static_stiffness(INPUTS.replace(static_blade_angle_deg=10.0))[0]
    assert appC.static_table(INPUTS).loc["α = 10°", "k (kN/m)"] == pytest.approx(at_10 / 1e3, rel=1e-12)


def test_natural_frequency_scales_with_the_input_mass() -> None:
    w, _ = appC.static_wn(INPUTS)
    w2, _ = appC.static_wn(INPUTS.replace(craft_mass_kg=INPUTS.craft_mass_kg / 4))
    assert w2 == pytest.approx(2 * w, rel=1e-12)
    assert w == pytest.approx(math.sqrt(appC.static_stiffness(INPUTS)[0] / INPUTS.craft_mass_kg), rel=1e-15)
    local = appC.local_static_wn(INPUTS.replace(craft_mass_kg=INPUTS.craft_mass_kg / 4))
    np.testing.assert_allclose(local.to_numpy(), 2 * appC.local_static_wn(INPUTS).to_numpy(), rtol=1e-12)


def test_lift_at_a_printed_angle_is_the_table() -> None:
    d = appC.lift_at(10.0)
    assert len(d) == 12 and d["h_n_cm"].is_monotonic_increasing


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("rebuild.appC.lift_at.nan", lambda p: appC.lift_at(NAN), r"alpha_deg must lie in \[0, 20\], got nan"),
    Case("rebuild.appC.lift_at.outside", lambda p: appC.lift_at(25.0), r"alpha_deg must lie in \[0, 20\], got 25"),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)


def test_stiffness_table_is_the_mass_times_the_printed_pairs() -> None:
    t = appC.stiffness_table(INPUTS)
    assert t["k (kN/m)"].iloc[0] == pytest.approx(appC.static_stiffness(INPUTS)[0] / 1e3)
    assert t["omega_n (rad/s)"].iloc[1] == pytest.approx(24.0) and t["omega_n (rad/s)"].iloc[2] == pytest.approx(26.0)
    assert t["omega_n (rad/s)"].iloc[0] == pytest.approx(appC.static_wn(INPUTS)[0])
    assert 1.4 < t["k / static"].iloc[1] < t["k / static"].iloc[2] < 1.8
    heavy = appC.stiffness_table(INPUTS.replace(craft_mass_kg=2 * INPUTS.craft_mass_kg))
    assert heavy["k (kN/m)"].iloc[1] == pytest.approx(2 * t["k (kN/m)"].iloc[1])


def test_locked_cushion_lag_is_the_s2_coefficient() -> None:
    t = appC.locked_cushion_lag()
    assert t["-C_B R (rad/s)"].iloc[1] == pytest.approx(1009.6)
    assert t["time constant (ms)"].iloc[0] == pytest.approx(1e3 / 209.6)
    with pytest.raises(ValueError, match="positive and finite"):
        appC.locked_cushion_lag((0.0,))
