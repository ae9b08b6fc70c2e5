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
    assert set(ch2.G_CH_IDS) | {"ch2.froude.C_B_error_exponent", "ch2.froude.C_B_required_exponent"} == set(
        ch2.LEDGER.ids()
    )


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("rebuild.ch2.inner_loop.nan_gain", lambda p: ch2.inner_loop(ch2.Inputs.build(), NAN), r"k_p must be finite"),
    Case("rebuild.ch2.system.nan_gain", lambda p: ch2.system(ch2.Inputs.build(), k_a=NAN), r"k_a must be finite"),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
