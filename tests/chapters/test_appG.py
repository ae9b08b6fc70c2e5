"""hoverlib.chapters.appG: the page's inputs and Chapter 8's design problem at them."""

from __future__ import annotations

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
