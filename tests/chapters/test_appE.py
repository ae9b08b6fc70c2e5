"""Tests of hoverlib.chapters.appE (Appendix E): the Powell studies and the Monte Carlo of the searches.

Evaluation and stage counts of a search move with a platform's last bits, so the page
shows them in cells excluded from nbval (``tests/nbval_exclusions.csv``). Here they are
checked within a factor of two of the values measured when the page was written (on
x86-64 with numpy's AVX2 kernels and with them disabled), or with tolerances.
"""

from __future__ import annotations

from pathlib import Path

import control
import numpy as np
import pandas as pd
import pytest
from bad_input import MC_COLUMNS, MC_ROW, NAN, Case, check

from hoverlib.chapters import appE

INPUTS = appE.Inputs.build()


def _within(n: float, ref: float, factor: float = 2.0) -> bool:
    return ref / factor <= n <= ref * factor


def test_powell_step3_scaling_counts() -> None:
    sc = appE.powell_test_scaling().set_index(["test", "scale"])
    for s in (1e-3, 1.0, 1e3):
        assert _within(sc.loc[("powell1964", s), "stages"], 13)
        assert _within(sc.loc[("powell1964", s), "nfev"], 365)
    assert sc.loc[("printed", 1e-3), "stages"] == 200 and sc.loc[("printed", 1.0), "stages"] == 200
    assert _within(sc.loc[("printed", 1e3), "stages"], 13)


@pytest.mark.parametrize(
    "problem, method, ref",
    [
        ("Rosenbrock (2 variables)", "powell_thesis", 360),
        ("Rosenbrock (2 variables)", "powell", 790),
        ("quadratic (4 variables, cond. 1e4)", "powell_thesis", 150),
        ("quadratic (4 variables, cond. 1e4)", "powell", 4400),
        ("flat plate, surrogate", "powell_thesis", 130),
        ("flat plate, surrogate", "powell", 470),
        ("Eq. 7.1, surrogate", "powell_thesis", 1500),
        ("Eq. 7.1, surrogate", "powell", 3400),
    ],
)
def test_powell_comparison_counts(problem: str, method: str, ref: int) -> None:
    cmp = appE.powell_comparison().set_index(["problem", "method"])
    assert _within(cmp.loc[(problem, method), "nfev"], ref)


def test_monte_carlo_summary_within_tolerances() -> None:
    mc = appE.page_monte_carlo(INPUTS)
    budget = INPUTS.monte_carlo_budget
    g = mc.groupby(["system", "method"])
    assert g.success.sum()[("flat plate", "least_squares")] == 8
    assert g.success.sum()[("flat plate", "powell")] >= 7 and g.success.sum()[("flat plate", "dfp")] >= 7
    assert g.success.sum()[("Eq 7.1", "least_squares")] >= 7
    assert g.success.sum()[("Eq 7.1", "powell")] <= 5  # Powell and DFP run out of budget from poor starts
    med = g.nfev.median()
    assert _within(med[("flat plate", "least_squares")], 36)
    assert _within(med[("Eq 7.1", "least_squares")], 150)
    assert med[("Eq 7.1", "powell")] >= budget / 2
    assert (mc.nfev[mc.method != "least_squares"] <= 1.25 * budget).all()  # DFP checks its budget per iteration


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "rebuild.appE.perturbed_start.negative_scale",
        lambda p: appE.perturbed_start(control.tf([1.0], [1.0, 1.0]), -0.5, 1),
        r"scale must be a finite number >= 0 .*, got -0.5",
    ),
    Case(
        "rebuild.appE.perturbed_start.nan_scale",
        lambda p: appE.perturbed_start(control.tf([1.0], [1.0, 1.0]), NAN, 1),
        r"scale must be a finite number >= 0 .*, got nan",
    ),
    Case(
        "rebuild.appE.perturbed_start.improper",
        lambda p: appE.perturbed_start(control.tf([1.0, 1.0, 1.0], [1.0, 1.0]), 0.5, 1),
        r"not proper",
    ),
    Case(
        "rebuild.appE.monte_carlo.no_systems",
        lambda p: appE.monte_carlo({}),
        r"monte_carlo: no systems",
    ),
    Case(
        "rebuild.appE.monte_carlo.negative_noise",
        lambda p: appE.monte_carlo(
            {"x": (control.tf([1.0], [1.0, 1.0]), 0, 1, np.arange(50) * 0.01)}, noise_levels=(-0.01,)
        ),
        r"noise_levels must be non-empty, finite and >= 0, got \(-0.01,\)",
    ),
    Case(
        "rebuild.appE.monte_carlo.no_starts",
        lambda p: appE.monte_carlo({"x": (control.tf([1.0], [1.0, 1.0]), 0, 1, np.arange(50) * 0.01)}, n_starts=0),
        r"n_starts must be an integer >= 1, got 0",
    ),
    Case(
        "rebuild.appE.powell_test_scaling.zero_scale",
        lambda p: appE.powell_test_scaling(scales=(0.0,)),
        r"scales must be a non-empty sequence of positive finite factors, got \(0.0,\)",
    ),
    Case(
        "rebuild.appE.powell_test_scaling.empty",
        lambda p: appE.powell_test_scaling(scales=()),
        r"scales must be a non-empty sequence",
    ),
    Case(
        "rebuild.appE.powell_test_scaling.x0_shape",
        lambda p: appE.powell_test_scaling(scales=(1.0,), x0=(1.0,)),
        r"x0 must be two finite numbers, got \(1.0,\)",
    ),
    Case(
        "rebuild.appE.powell_comparison.method",
        lambda p: appE.powell_comparison(("newton",)),
        r"methods must be a non-empty sequence of 'powell_thesis' and 'powell', got \('newton',\)",
    ),
    Case(
        "rebuild.appE.monte_carlo_summary.columns",
        lambda p: appE.monte_carlo_summary(pd.DataFrame({"x": [1]}), 1000),
        r"mc lacks column\(s\) \['system', 'method'",
    ),
    Case(
        "rebuild.appE.monte_carlo_summary.empty",
        lambda p: appE.monte_carlo_summary(MC_COLUMNS, 1000),
        r"mc has no rows",
    ),
    Case(
        "rebuild.appE.monte_carlo_summary.budget",
        lambda p: appE.monte_carlo_summary(MC_ROW, 0),
        r"budget must be a positive integer number of evaluations, got 0",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)


def test_claims_carry_prose_verdicts_and_the_key_results_are_robust_checks() -> None:
    t = appE.LEDGER.claims(appE.CLAIMS, appE.Inputs.build())
    assert len(t) == len(appE.CLAIMS) and appE.KEY_ROWS == ()
    assert all(c.verdict and not c.rows for c in appE.CLAIMS)
    k = appE.key_results_table(appE.Inputs.build())["value"]
    assert list(k) == ["λ* = 3.700000", "converges at 3 of 3 scales", "converges at 1 of 3 scales",
                       "the same minimum on 4 of 4"]
    assert "Scorecard holds no row" in appE.key_results(appE.Inputs.build())._repr_html_()


def test_the_studies_are_cached_but_return_fresh_frames() -> None:
    a, b = appE.powell_test_scaling(), appE.powell_test_scaling([1e-3, 1.0, 1e3])
    assert a.equals(b) and a is not b
    a.loc[0, "nfev"] = -1
    assert appE.powell_test_scaling().loc[0, "nfev"] != -1


def test_the_page_tables_and_the_rosenbrock_paths() -> None:
    sc = appE.powell_test_scaling()
    assert list(appE.scaling_table(sc).columns) == ["test", "scale of J", "converged", "|z - z*|"]
    assert list(appE.scaling_counts(sc).columns)[2:] == ["stages", "directions replaced", "evaluations"]
    cmp = appE.powell_comparison()
    assert list(appE.comparison_table(cmp)["final cost"][:4]) == ["< 1e-12"] * 4
    assert list(appE.comparison_counts(cmp).columns) == ["problem", "method", "evaluations"]
    paths = appE.rosenbrock_paths()
    for pts, r in paths.values():
        assert np.allclose(pts[0], [-1.2, 1.0]) and np.allclose(pts[-1], 1.0, atol=1e-6) and r.success
