"""hoverlib.chapters.appG: the page's inputs, Chapter 8's design problem at them, G8 against the realisable filter."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hoverlib.chapters import appG, ch8
from hoverlib.craft.design_problem import DesignProblem

INPUTS = appG.Inputs.build()


def test_the_example_is_chapter_8s_problem_at_lambda_zero() -> None:
    p = appG.design_problem(INPUTS)
    assert p == DesignProblem("Eq 7.11", 4, 0.001, 0.0)
    assert p == ch8.design_problem(ch8.Inputs.build(), 0.0)
    assert p.design().g_var == ch8.wiener_design(ch8.Inputs.build(), 0.0).g_var


def test_the_page_inputs_reach_the_problem() -> None:
    p = appG.design_problem(INPUTS.replace(plant_model="Eq 7.9 (Eq 7.10)", beaufort=7, noise_power=0.01))
    assert (p.plant_model, p.beaufort, p.noise_power, p.lam) == ("Eq 7.9 (Eq 7.10)", 7, 0.01, 0.0)
    assert p.plant.den[0][0].size == 4  # the third-order model
    assert INPUTS.replace(textbook_noise=1.0).textbook_noise == 1.0


@pytest.mark.parametrize(
    ("values", "exc", "match"),
    [
        ({"textbook_noise": 0.0}, ValueError, r"'textbook_noise'.*outside its physical range"),
        ({"plant_model": "Eq 7.12"}, ValueError, r"not one of"),
        ({"lam": 0.1}, KeyError, r"unknown parameter 'lam'"),
    ],
)
def test_bad_input(values: dict, exc: type[BaseException], match: str) -> None:
    with pytest.raises(exc, match=match):
        appG.Inputs.build(**values)


# --------------------------------------------------------------------------- G8 against the realisable filter


def test_the_textbook_case_matches_its_closed_forms() -> None:
    tb = appG.textbook_case(INPUTS)
    N, beta = tb.N, tb.beta
    assert beta == pytest.approx(math.sqrt(1 + 1 / N))
    num, den = tb.H.num[0][0], tb.H.den[0][0]
    assert num[0] / den[0] == pytest.approx(beta - 1, rel=1e-9)
    assert den[1] / den[0] == pytest.approx(beta, rel=1e-9)
    np.testing.assert_allclose(tb.g8_poles, [-beta, beta], rtol=1e-12)  # G8 has a pole in the right half-plane
    assert tb.g4_realisable == pytest.approx(N * (beta - 1), rel=1e-7)
    assert tb.g4_two_sided == pytest.approx(1 / (2 * beta), rel=1e-7)
    assert tb.g4_two_sided < tb.g4_realisable  # the two-sided filter is a bound, not reachable
    other = appG.textbook_case(INPUTS.replace(textbook_noise=1.0))
    assert other.g4_realisable == pytest.approx(math.sqrt(2) - 1, rel=1e-7)


def test_nothing_stable_beats_the_realisable_filter() -> None:
    bf = appG.brute_force(INPUTS)
    best = bf.loc["optimal_h (Wiener, realisable)", "G4"]
    assert best == pytest.approx(appG.textbook_case(INPUTS).g4_realisable, rel=1e-7)
    assert (bf["G4"] >= best * (1 - 1e-6)).all()


def test_on_chapter_8_causality_triples_the_error() -> None:
    t = appG.ch8_filter_costs(INPUTS)
    exact = appG.LEDGER.rebuild("appG.g8.ch8.realisable")
    assert t.loc["realisable optimum (optimal_h)", "g²"] == pytest.approx(exact, rel=1e-5)  # quadrature vs Eq G3
    two = appG.LEDGER.rebuild("appG.g8.ch8.two_sided")
    col_c = appG.LEDGER.rebuild("appG.g8.ch8.column_c")
    assert two < col_c < exact < t.loc["no control (H = 0)", "g²"]
    assert 2.5 < exact / two < 3.5


def test_the_spectral_factor_of_chapter_8() -> None:
    sf = appG.spectral_factor_check(INPUTS)
    assert sf.max_rel_error < 1e-10 and sf.zeros_left and sf.poles_left


def test_the_claims_table_of_a_page_argued_in_prose() -> None:
    t = appG.LEDGER.claims(appG.CLAIMS, INPUTS)
    assert len(t) == len(appG.CLAIMS)
    assert list(t["verdict"]).count("misprint") == 3
    assert 'href="errata.html#errata-appg-g8"' in t._repr_html_()  # the id Sphinx gives the label
    assert set(appG.KEY_ROWS) <= set(appG.LEDGER.ids())
