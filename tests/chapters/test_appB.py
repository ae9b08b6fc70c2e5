"""hoverlib.chapters.appB: Table A rebuilt within the rounding rule, the kgf reading, the page's input."""

from __future__ import annotations

from pathlib import Path

import pytest
from bad_input import Case, check

from hoverlib import ledger
from hoverlib.chapters import appB
from hoverlib.craft import transmission_line as tl
from hoverlib.thesis import rounding

LEDGER = ledger.load_ledger().set_index("id")
INPUTS = appB.Inputs.build()


def test_table_a_tolerances_follow_the_rounding_rule() -> None:
    chk = appB.table_a_check(INPUTS)
    for rid, r in chk.iterrows():
        assert float(LEDGER.loc[rid, "abs_tol"]) == pytest.approx(r["tolerance"]), rid
    for rid, (f, printed) in appB.MODEL_ROWS.items():
        _, spread = appB.rebuild_entry(INPUTS, f, appB.MODEL_COLUMN)
        assert float(LEDGER.loc[rid, "abs_tol"]) == pytest.approx(rounding.tolerance(spread, printed)), rid


def test_kgf_reading_is_what_reconciles_tau_s() -> None:
    si, _ = appB.rebuild_entry(INPUTS, "tau_S_SI", "1.78")
    kgf, _ = appB.rebuild_entry(INPUTS, "tau_S", "1.78")
    assert kgf / si == pytest.approx(tl.G_KGF)


def test_the_page_rows_are_registered() -> None:
    assert set(appB.LEDGER.registered_ids()) == set(appB.LEDGER.ids())
    assert appB.compare(list(appB.MODEL_ROWS), INPUTS).index.tolist() == list(appB.MODEL_ROWS)


def test_air_temperature_reaches_the_rows() -> None:
    """Z_c = rho c A / g: the air density and the speed of sound follow the temperature, the line delay with c."""
    warm = INPUTS.replace(air_temperature_c=35.0)
    assert appB.air(warm)["rho"] < appB.air(INPUTS)["rho"]
    assert appB.LEDGER.rebuild("appB.tA.tau_C.1.78", warm) != appB.LEDGER.rebuild("appB.tA.tau_C.1.78")
    assert appB.LEDGER.rebuild("appB.tA.Z_c.1.78", warm) != appB.LEDGER.rebuild("appB.tA.Z_c.1.78")
    # the rows read from Table 5.1 alone do not depend on it
    assert appB.LEDGER.rebuild("appB.C_alpha.table5_1", warm) == appB.LEDGER.rebuild("appB.C_alpha.table5_1")


def test_the_models_are_built_from_the_rebuilt_entries() -> None:
    k, v1, v2, tau = appB.model_inputs(INPUTS)
    assert k == appB.rebuild_entry(INPUTS, "K_C", appB.MODEL_COLUMN)[0]
    b11 = appB.b11_model(INPUTS)
    assert b11.num[0][0].tolist() == pytest.approx([k * v1 * tau, k])
    assert b11.den[0][0].tolist() == pytest.approx([v2 * tau, 1.0])


@pytest.mark.parametrize(
    ("call", "exc", "match"),
    [
        (lambda: appB.column("9.99"), ValueError, r"no column"),
        (lambda: appB.Inputs.build(air_temperature_c=80.0), ValueError, r"outside its physical range"),
        (lambda: appB.compare(["appA.x"], INPUTS), KeyError, r"not rows of page 'appB'"),
    ],
)
def test_bad_input(call, exc: type[BaseException], match: str) -> None:  # noqa: ANN001
    with pytest.raises(exc, match=match):
        call()


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("rebuild.appB.column.unknown", lambda p: appB.column("1.80"), r"Table A has no column '1.80'"),
    Case(
        "rebuild.appB.rebuild_entry.unknown",
        lambda p: appB.rebuild_entry(appB.Inputs.build(), "v_3", "1.78"),
        r"no formula for Table A entry 'v_3'",
    ),
    Case("rebuild.appB.row_id.column", lambda p: appB.row_id("v_1", "1.80"), r"Table A has no column '1.80'"),
    Case("rebuild.appB.row_id.entry", lambda p: appB.row_id("v_3", "1.78"), r"Table A entry 'v_3' is not rebuilt"),
    Case(
        "rebuild.appB.b11_model.column",
        lambda p: appB.b11_model(appB.Inputs.build(), "9"),
        r"Table A has no column '9'",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)


def test_table_a_rows_are_every_entry_and_the_si_reading() -> None:
    assert set(appB.TABLE_A_ROWS) == set(appB.table_a_check(INPUTS).index) | {"appB.tA.tau_S_SI.1.78"}
    assert set(appB.TABLE_A_ROWS) <= set(appB.LEDGER.ids())


def test_the_line_is_short_at_heave_frequencies() -> None:
    line = appB.line_at_heave_frequencies(INPUTS)
    assert line["omega tau_C"] == pytest.approx(25 * 0.0042)
    assert line["B12 resonance (rad/s)"] == pytest.approx(3.14159265 / (2 * 0.0042))
    assert 1.0 < line["|B1| / K_C"] < 1.01  # a lead, within 1 % of the static gain
    assert appB.line_at_heave_frequencies(INPUTS, omega=1e-3)["|B1| / K_C"] == pytest.approx(1.0, abs=1e-6)


def test_compliant_walls_match_the_identified_lag() -> None:
    from hoverlib.craft import lumped_parameter as lp

    t = appB.compliant_walls(INPUTS)
    rigid, matched = t["rigid walls"], t["matching the identified lag"]
    assert matched["tau_S (ms)"] == pytest.approx(1e3 * lp.identified_rise_time())
    assert rigid["tau_S (ms)"] == pytest.approx(1e3 * appB.rebuild_entry(INPUTS, "tau_S", "1.78")[0])
    assert rigid["c (m/s)"] == pytest.approx(343.3, abs=0.1)
    assert matched["beta_e (kPa)"] == pytest.approx(rigid["beta_e (kPa)"] / appB.time_lag_table(INPUTS).iloc[0, 1])
    # the simple lumped model's resistance is Appendix A's R_h within 1 %
    assert rigid["R_L1 g (Pa s/m³)"] == pytest.approx(rigid["R_h of Appendix A (Pa s/m³)"], rel=0.01)


def test_working_rows_are_the_explained_ones() -> None:
    card, _ = appB.LEDGER.card(list(appB.TABLE_A_ROWS), INPUTS)
    explained = set(card.loc[card["status"] == "explained (working precision)", "id"])
    assert explained == set(appB.WORKING_ROWS)
    assert set(appB.TABLE_A_EXACT_ROWS) | set(appB.WORKING_ROWS) == set(appB.TABLE_A_ROWS)
    t = appB.working_precision_table(INPUTS)
    assert list(t.index) == ["R_L1, 2.55 kPa", "K_S, 1.27 kPa", "Z_c, 2.55 kPa"]
    assert t.loc["R_L1, 2.55 kPa", "working precision"] == "428.1"


def test_claims_link_the_errata_at_the_anchors_sphinx_writes() -> None:
    html_text = appB.LEDGER.claims(appB.CLAIMS, INPUTS).hoverlib_html
    assert 'href="errata.html#errata-appb-units"' in html_text and "errata-appB" not in html_text
