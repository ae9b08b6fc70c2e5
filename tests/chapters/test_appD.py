"""Tests of hoverlib.chapters.appD (Appendix D): the routes to Eq 7.1's response compared."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

from pathlib import Path

import numpy as np
import pytest
from bad_input import Case, check

from hoverlib import lti
from hoverlib.chapters import appD
from hoverlib.thesis import models

INPUTS = appD.Inputs.build()


def test_conditioning_grid_follows_the_input() -> None:
    t = appD.conditioning_grid(INPUTS.replace(conditioning_dt=1e-3))
    assert t.size == appD.GRID_SAMPLES and t[1] == 1e-3 and t[0] == 0.0
    assert appD.eq_7_1_reference(INPUTS).shape == (appD.GRID_SAMPLES,)


def test_partial_fraction_table_has_a_row_per_pole_and_case() -> None:
    pf = lti.partial_fractions(models.G_alpha(), "step")
    tab = appD.partial_fraction_table(pf)
    assert list(tab.columns) == ["case", "pole (1/s)", "coefficients"]
    # Eq 7.1 / s: two real poles and the step's pole at 0 (D.17), two complex pairs (D.25 + D.27)
    assert tab["case"].tolist() == ["distinct real (D.17)"] * 3 + ["complex pair (D.25 + D.27)"] * 2
    assert tab["coefficients"].str.startswith("cos ").sum() == 2


def test_every_route_agrees_with_python_control_on_every_pole_case() -> None:
    cases = appD.pole_case_responses()
    assert set(cases.responses) == set(appD.POLE_CASES)
    for name, r in cases.responses.items():
        assert set(r) == {*appD.ROUTES, "python-control"}
        for label, y in r.items():
            assert lti.relative_error(y, r["python-control"]) < 1e-9, (name, label)
    assert (cases.table() == "< 1e-09").all().all()
    assert cases.plot().shape == (3, 2)


def test_conditioning_table_routes_are_accurate_and_the_ill_conditioned_ones_are_not() -> None:
    tab = appD.conditioning_table(INPUTS)
    assert len(tab) == 8 and tab["relative error of step response"].isin(["< 1e-12", "< 1e-09"]).all()
    bad = appD.ill_conditioned_errors(INPUTS)
    assert bad["c2d polynomial"] > 1.0 and bad["unbalanced expanded tf"] > 1e-8


def test_hold_table_and_live_errors() -> None:
    tab = appD.hold_table()
    assert tab.iloc[0, 1] == "< 1e-02"  # zoh and foh are different input models
    assert tab.iloc[1, 1] == "< 1e-04"  # ... that differ by half a sample of delay
    live = appD.live_errors(INPUTS)
    assert set(live) == {"ilt", "zoh", "foh", "rk (modal)", "rk (companion D.9)", "control.forced_response"}
    assert max(live.values()) < 1e-9
    assert live["ilt"] == pytest.approx(lti.relative_error(lti.step(models.G_alpha(), appD.conditioning_grid(INPUTS)),
                                                          appD.eq_7_1_reference(INPUTS)))  # fmt: skip
    assert np.isfinite(list(live.values())).all()


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "rebuild.appD.Inputs.build.zero_dt",
        lambda p: appD.Inputs.build(conditioning_dt=0.0),
        r"parameter 'conditioning_dt' .* outside its physical range",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)


def test_claims_carry_prose_verdicts_and_the_key_results_are_checks() -> None:
    t = appD.LEDGER.claims(appD.CLAIMS, INPUTS)
    assert len(t) == len(appD.CLAIMS) and appD.KEY_ROWS == ()
    assert all(c.verdict and not c.rows for c in appD.CLAIMS)
    k = appD.key_results_table(INPUTS)
    assert k.loc["Eq 7.1's step response with Eq D.25 alone (sine parts dropped)", "value"] == "43 % out"
    assert k["value"].iloc[0] == "transposed and reversed, exactly"
    assert "Scorecard holds no row" in appD.key_results(INPUTS)._repr_html_()


def test_live_error_table_pairs_live_and_recorded_errors() -> None:
    t = appD.live_error_table(INPUTS, {"ilt": 7.7e-16})
    assert t.loc["ilt", "relative error (benchmark)"] == "7.7e-16" and t.loc["zoh", "relative error (benchmark)"] == "—"
    assert (t["relative error (live)"] == "< 1e-09").all()
