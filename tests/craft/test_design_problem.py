"""hoverlib.craft.design_problem: Chapter 8's design problem, its plants and designs, computed once per problem."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

from hoverlib import wiener
from hoverlib.craft import design_problem as dp
from hoverlib.craft import heave, sea

PROBLEM = dp.DesignProblem("Eq 7.11", 4, 0.001, 0.01)


def test_the_problem_binds_the_thesis_models() -> None:
    assert PROBLEM.plant.den[0][0].tolist() == heave.flat_plate_heave().den[0][0].tolist()
    assert PROBLEM.sea_filter.den[0][0].tolist() == sea.sea_filter(4).den[0][0].tolist()
    assert PROBLEM.noise_level == math.sqrt(0.001)
    assert dp.design_plant("Eq 7.9 (Eq 7.10)").den[0][0].tolist() == heave.third_order_heave().den[0][0].tolist()


@pytest.mark.parametrize("name", dp.PLANT_MODELS)
def test_every_plant_has_unit_static_gain(name: str) -> None:
    assert abs(complex(dp.design_plant(name)(0.0))) == pytest.approx(1.0, rel=1e-12)


def test_the_designs_are_hoverlib_wiener_on_the_problem() -> None:
    P, D, m = PROBLEM.plant, PROBLEM.sea_filter, PROBLEM.noise_level
    d = PROBLEM.design()
    ref = wiener.design(P, D, m, 0.01)
    assert (d.g_var, d.u_var, d.cost) == (ref.g_var, ref.u_var, ref.cost)
    w = 1j * np.logspace(-2, 2, 20)
    np.testing.assert_allclose(np.asarray(PROBLEM.lqg()(w)), np.asarray(wiener.lqg_controller(P, D, m, 0.01)(w)))
    assert PROBLEM.open_loop().g_var == wiener.loop(P, D, m, 0.0).g_var


def test_equal_problems_share_one_design() -> None:
    same = dp.DesignProblem("Eq 7.11", 4, 0.001, 0.01)
    assert same == PROBLEM and same.design() is PROBLEM.design()
    other = PROBLEM.replace(beaufort=6)
    assert other.sea_filter.den[0][0].tolist() == sea.sea_filter(6).den[0][0].tolist()
    assert other.design() is not PROBLEM.design() and other.design().g_var != PROBLEM.design().g_var


def test_a_loop_with_the_lag() -> None:
    lag = heave.LAG_7_12
    L = PROBLEM.loop(wiener.thesis_controller(100.0), actuator=control.tf([lag], [1.0, lag]))
    assert not L.stable  # Fig 8.6: K = 100 with the lag is unstable
    assert PROBLEM.loop(wiener.thesis_controller(100.0)).stable


def test_plant_reconstruction_matches_table_8_2() -> None:
    rec = dp.plant_reconstruction()
    assert rec.cells == dp.RECONSTRUCTION_CELLS
    assert 0.15 < rec.zeta < 0.17 and 25 < rec.wn < 27 and rec.zeta_sd > 0 and rec.wn_sd > 0
    assert dp.design_plant("Table 8.2") is rec.sys


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: dp.DesignProblem("Eq 7.12", 4, 0.001, 0.0), r"plant_model 'Eq 7.12' is not one of"),
        (lambda: dp.design_plant("flat"), r"plant_model 'flat' is not one of"),
        (lambda: dp.DesignProblem("Eq 7.11", 3, 0.001, 0.0), r"Table 8.1's Beaufort numbers"),
        (lambda: dp.DesignProblem("Eq 7.11", 4.0, 0.001, 0.0), r"Table 8.1's Beaufort numbers"),
        (lambda: dp.DesignProblem("Eq 7.11", 4, -0.001, 0.0), r"noise_power .* finite and non-negative"),
        (lambda: dp.DesignProblem("Eq 7.11", 4, math.nan, 0.0), r"noise_power .* finite and non-negative"),
        (lambda: dp.DesignProblem("Eq 7.11", 4, 0.001, -1.0), r"lam must be finite and non-negative"),
        (lambda: dp.DesignProblem("Eq 7.11", 4, "0.001", 0.0), r"noise_power .* must be a number"),
        (lambda: PROBLEM.replace(beaufort=12), r"Table 8.1's Beaufort numbers"),
        (lambda: PROBLEM.replace(lam=0.0).lqg(), r"LQG problem is singular"),
    ],
)
def test_bad_input(call, match: str) -> None:  # noqa: ANN001
    with pytest.raises(ValueError, match=match):
        call()
