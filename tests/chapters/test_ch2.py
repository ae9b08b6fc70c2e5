"""Tests of hoverlib.chapters.ch2 (Chapter 2): the rigid-skirt gain, the block diagrams as interconnections."""

from __future__ import annotations

from pathlib import Path

import control
import numpy as np
import pytest
from bad_input import NAN, Case, check

from hoverlib.chapters import ch2
from hoverlib.craft import static
from hoverlib.thesis import constants

INPUTS = ch2.Inputs.build()


def test_interconnection_closes_the_inner_loop() -> None:
    open_loop, closed = ch2.inner_loop(INPUTS, 0.0), ch2.inner_loop(INPUTS, 10.0)
    k = ch2.static_gains()["dP_c/dalpha"]
    g_open = float(np.real(control.dcgain(open_loop))[2, 0])
    g_closed = float(np.real(control.dcgain(closed))[2, 0])
    assert g_open == pytest.approx(k)
    assert g_closed == pytest.approx(k / (1 + 10.0 * k), rel=1e-6)
    full = ch2.system(INPUTS, 10.0, 0.0)
    assert full.input_labels == ["d", "h_w"] and "accel" in full.output_labels


def test_loop_gains_default_to_the_inputs() -> None:
    other = INPUTS.replace(inner_loop_gain=3.0, acceleration_gain=1.5)
    s = np.array([2j, 20j])
    for a, b in ((ch2.inner_loop(other), ch2.inner_loop(INPUTS, 3.0)),
                 (ch2.system(other), ch2.system(INPUTS, 3.0, 1.5))):  # fmt: skip
        np.testing.assert_allclose([a(x) for x in s], [b(x) for x in s], rtol=1e-12)


def test_effective_area_input_reaches_the_measured_reading_only() -> None:
    """A_e of the measured reading (and of the blocks) is the input; the Table 5.1 slope is printed data."""
    wider = INPUTS.replace(effective_area_m2=1.2)
    base, new = ch2.rigid_skirt_table(INPUTS), ch2.rigid_skirt_table(wider)
    measured, slope = ch2.AREAS
    np.testing.assert_allclose(new[measured] / base[measured], 1.2 / constants.CUSHION_AREA_M2, rtol=1e-12)
    np.testing.assert_array_equal(new[slope], base[slope])
    assert ch2.areas(INPUTS)[slope] == static.pooled_effective_area().area_m2
    g_ch = ch2.blocks(wider)["G_ch"]
    assert float(np.real(control.dcgain(g_ch))) == pytest.approx(1e3 * 1.2 / constants.MASS_TOTAL_KG, rel=1e-12)


def test_rigid_skirt_rows_are_the_table() -> None:
    tab = ch2.rigid_skirt_table(INPUTS)
    for rid, (mass, area) in ch2.G_CH_IDS.items():
        assert ch2.LEDGER.rebuild(rid, INPUTS) == tab.loc[ch2.MASSES[mass][0], area]
    froude = {"ch2.froude.C_B_error_exponent", "ch2.froude.C_B_required_exponent", "ch2.froude.C_B_error_factor"}
    assert set(ch2.G_CH_IDS) | froude | {"ch2.s2_2.dPc_dalpha"} == set(ch2.LEDGER.ids())


def test_with_the_rigid_skirt_acceleration_feedback_is_pressure_feedback() -> None:
    """h'' = G_ch P_c: Fig 2.6 with (k_p, k_a) is Fig 2.6 with (k_p + k_a G_ch, 0); not so for the flexible skirt."""
    k = ch2.equivalent_pressure_gain(INPUTS)
    assert k == pytest.approx(INPUTS.inner_loop_gain + INPUTS.acceleration_gain * 1e3 * 1.039 / 69.4, rel=1e-9)
    s = np.array([1j, 10j, 24j, 100j])
    a, b = ch2.system(INPUTS), ch2.system(INPUTS, k, 0.0)
    np.testing.assert_allclose([a(x) for x in s], [b(x) for x in s], rtol=1e-9, atol=1e-12)
    af, bf = ch2.system(INPUTS, flexible=True), ch2.system(INPUTS, k, 0.0, flexible=True)
    assert np.max(np.abs(af(s[2]) - bf(s[2]))) > 1.0


def test_as_drawn_the_loops_are_a_sensitivity_that_cannot_move_the_heave_mode() -> None:
    w = np.array([1.0, 10.0, 50.0])
    r = ch2.sensitivity(INPUTS, w)
    assert r[0] < 0.5 and r[1] < 1.0 < r[2]  # attenuation below the heave mode, the waterbed above
    for k_p, k_a in ((0.0, 0.0), (10.0, 0.5), (50.0, 3.0)):  # the heave pair of G_hc (Eq 7.10) at every gain
        poles = control.poles(ch2.system(INPUTS, k_p, k_a))
        assert np.min(np.abs(poles - complex(-4.8, 23.515))) < 0.01


def test_compressibility_error_in_the_arms_field() -> None:
    f = ch2.compressibility_factors(INPUTS)
    assert f["model C_B / scaled C_B"].iloc[0] == pytest.approx(1 / 0.19, rel=1e-12)
    assert 3.0 < ch2.arm_field(INPUTS) < 3.1
    assert ch2.LEDGER.rebuild("ch2.froude.C_B_error_factor", INPUTS) == pytest.approx(
        1 / (0.19 * ch2.arm_field(INPUTS)), rel=1e-12
    )
    assert f["model C_B / scaled C_B"].iloc[2] == pytest.approx(1.0, rel=1e-12)


def test_the_static_authority_row_is_the_median_slope() -> None:
    assert ch2.LEDGER.rebuild("ch2.s2_2.dPc_dalpha", INPUTS) == pytest.approx(0.088, abs=5e-4)
    assert set(ch2.KEY_ROWS) <= set(ch2.LEDGER.ids())


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("rebuild.ch2.inner_loop.nan_gain", lambda p: ch2.inner_loop(ch2.Inputs.build(), NAN), r"k_p must be finite"),
    Case("rebuild.ch2.system.nan_gain", lambda p: ch2.system(ch2.Inputs.build(), k_a=NAN), r"k_a must be finite"),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)


def test_heave_mode_is_eq_7_10s_pair() -> None:
    assert ch2.heave_mode(ch2.Inputs.build()) == pytest.approx(576**0.5, rel=1e-9)
