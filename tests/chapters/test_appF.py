"""Tests of hoverlib.chapters.appF (Appendix F): Eq 7.10 mapped onto C_B, R, G, and the cushion volumes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from bad_input import Case, check

from hoverlib.chapters import appF
from hoverlib.craft import static

INPUTS = appF.Inputs.build()


def test_cushion_volume_readings() -> None:
    v = appF.volumes(INPUTS)
    assert v["Eq 7.10, A_e measured, F.1"] == pytest.approx(0.2206, abs=2e-4)
    assert v["geometric + plenum and loop (Table B)"] == pytest.approx(0.2174, abs=1e-4)


def test_area_readings_are_the_input_and_the_table_5_1_slope() -> None:
    assert appF.parameters_7_10(INPUTS).area_m2 == INPUTS.effective_area_m2
    assert appF.parameters_7_10(INPUTS, "lift slope").area_m2 == static.pooled_effective_area().area_m2


def test_inputs_reach_the_rows() -> None:
    """In the F.1 form C_B A_e^2 / m is fixed by Eq 7.10: C_B scales as m / A_e^2."""
    heavier = INPUTS.replace(craft_mass_kg=2 * INPUTS.craft_mass_kg)
    assert appF.LEDGER.rebuild("appF.eq7_10.C_B", heavier) == pytest.approx(
        2 * appF.LEDGER.rebuild("appF.eq7_10.C_B", INPUTS), rel=1e-12
    )
    wider = INPUTS.replace(effective_area_m2=1.2)
    assert appF.volumes(wider)["geometric: A_e x 8.89 cm"] == pytest.approx(
        appF.volumes(INPUTS)["geometric: A_e x 8.89 cm"] * 1.2 / INPUTS.effective_area_m2, rel=1e-12
    )


@pytest.mark.parametrize(("args", "match"), [(("estimated",), "reading"), (("measured", "7.8"), "form")])
def test_parameters_7_10_bad_reading(args: tuple, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        appF.parameters_7_10(INPUTS, *args)


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "rebuild.appF.parameters_7_10.reading",
        lambda p: appF.parameters_7_10(appF.Inputs.build(), "estimated"),
        r"reading must be 'measured' or 'lift slope'",
    ),
    Case(
        "rebuild.appF.parameters_7_10.form",
        lambda p: appF.parameters_7_10(appF.Inputs.build(), "measured", "7.8"),
        r"form must be 'F.1' or '7.9'",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)


def test_eq_7_10s_pair_is_the_flat_plate_to_first_order() -> None:
    t = appF.flat_plate_limit(INPUTS)
    assert list(t["Eq 7.10"]) == pytest.approx([9.6, 576.0])
    # the constant's ratio is exactly (p + 9.6)/p: b = C_B A_e G/(m p) and -C_B R = p + 9.6
    assert t["ratio"].iloc[1] == pytest.approx(1009.6 / 1000.0, rel=1e-12)
    assert abs(t["ratio"].iloc[0] - 1) < 0.06


def test_the_pole_claim_carries_chapter_7s_verdict() -> None:
    """§7.1.3's far pole is judged by Chapter 7's rows; the claim on this page states that status."""
    from hoverlib.chapters import ch7

    card, _ = ch7.LEDGER.card([appF.POLE_ROW])
    claim = next(c for c in appF.CLAIMS if c.errata == "errata-eq-7-10-pole-1000")
    assert claim.verdict == card["status"].iloc[0]


def test_volume_for_pole_scales_as_one_over_576_plus_9_6_p() -> None:
    inputs = appF.Inputs.build()
    p = np.array([200.0, 1000.0, 5000.0])
    v = appF.volume_for_pole(inputs, p)
    assert v[1] == pytest.approx(appF.volumes(inputs)["Eq 7.10, A_e measured, F.1"], rel=1e-12)
    assert v * (576 + 9.6 * p) == pytest.approx(np.full(3, v[1] * (576 + 9.6e3)), rel=1e-12)
