"""Tests of hoverlib.chapters.appA (Appendix A): the lumped inner-loop model under the page's inputs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from bad_input import Case, check

from hoverlib.chapters import appA
from hoverlib.craft import lumped_parameter as lp

INPUTS = appA.Inputs.build()


def test_app_a_readings_and_the_inputs() -> None:
    assert appA.model(INPUTS).rise_time < appA.model(INPUTS, "gauge").rise_time
    assert appA.model(INPUTS.replace(wall_compliance_ratio=10.0)).rise_time > 0.0056
    assert appA.model(INPUTS) == lp.appendix_a_model(
        air_temperature_c=INPUTS.air_temperature_c, wall_compliance_ratio=INPUTS.wall_compliance_ratio
    )
    warm = appA.model(INPUTS.replace(air_temperature_c=40.0))
    assert warm.L_h < appA.model(INPUTS).L_h  # thinner air, less inertance
    with pytest.raises(ValueError, match="reading"):
        appA.model(INPUTS, "relative")


def test_readings_table_ratio_is_the_identified_over_the_model() -> None:
    t = appA.readings_table(INPUTS)
    assert t.loc["Eq A8 with absolute pressure", "identified / model"] == pytest.approx(
        lp.identified_rise_time() / appA.model(INPUTS).rise_time, rel=1e-15
    )


def test_the_page_registers_only_its_own_rows() -> None:
    """The Chapter 7 ratios against this model are Chapter 7's rows (rebuilt there at rigid walls, ISA air)."""
    assert appA.LEDGER.registered_ids() == sorted(appA.LEDGER.ids())
    assert all(r.startswith("appA.") for r in appA.LEDGER.registered_ids())


def test_wall_modulus_required_matches_the_identified_response() -> None:
    beta = appA.beta_el_required(INPUTS)
    p_f, p_c = lp.operating_point()
    ratio = lp.air_bulk_modulus(p_f, p_c, p_atm_pa=101325.0) / beta
    slowed = appA.model(INPUTS.replace(wall_compliance_ratio=ratio))
    assert slowed.rise_time == pytest.approx(lp.identified_rise_time(), rel=1e-6)


def test_matched_walls_are_the_walls_of_the_required_modulus() -> None:
    p_f, p_c = lp.operating_point()
    ratio = lp.air_bulk_modulus(p_f, p_c, p_atm_pa=101325.0) / appA.beta_el_required(INPUTS)
    assert appA.matched_walls(INPUTS).wall_compliance_ratio == pytest.approx(ratio, rel=1e-12)


def test_dimension_table_flags_only_a4() -> None:
    t = appA.dimension_table()
    assert list(t.index[~t["consistent"]]) == ["A4 as printed"]


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "rebuild.appA.model.reading",
        lambda p: appA.model(appA.Inputs.build(), "absolut"),
        r"reading must be 'absolute' or 'gauge'",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)


def test_lag_split_places_the_identified_lag() -> None:
    t = appA.lag_split(INPUTS)
    rise = t["63 % rise time (s)"]
    assert rise.iloc[0] == pytest.approx(appA.model(INPUTS).rise_time)
    assert rise.iloc[-1] == pytest.approx(lp.identified_rise_time())
    # both factors are slower than the rigid-wall model; the loop-to-cushion one by about six times
    assert 5 < t["over Appendix A"].iloc[1] < 7 and t["over Appendix A"].iloc[2] > 7
    # the slower the response to match, the more compliant the wall it needs
    beta = t["beta_el to match (Pa)"]
    assert np.isnan(beta.iloc[0]) and beta.iloc[1] > beta.iloc[2] > beta.iloc[3]
    assert beta.iloc[3] == pytest.approx(appA.beta_el_required(INPUTS), rel=1e-6)


def test_wall_modulus_matching_solves_eq_a7() -> None:
    target = 0.03
    beta = lp.wall_modulus_matching(target, air_temperature_c=15.0)
    p_f, p_c = lp.operating_point()
    ratio = lp.air_bulk_modulus(p_f, p_c, p_atm_pa=101325.0) / beta
    assert appA.model(INPUTS.replace(wall_compliance_ratio=ratio)).rise_time == pytest.approx(target, rel=1e-6)
    with pytest.raises(ValueError, match="not slower than the rigid-wall model"):
        lp.wall_modulus_matching(1e-4, air_temperature_c=15.0)


def test_the_ten_times_claim_carries_chapter_7s_verdict() -> None:
    """§7.1.1's "10 times" is judged by Chapter 7's row; the claim on this page states that row's status."""
    from hoverlib.chapters import ch7

    card, _ = ch7.LEDGER.card([appA.TEN_TIMES_ROW])
    claim = next(c for c in appA.CLAIMS if c.errata == "errata-appA-ten-times")
    assert claim.verdict == card["status"].iloc[0]
