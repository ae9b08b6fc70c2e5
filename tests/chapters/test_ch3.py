"""Tests of hoverlib.chapters.ch3 (Chapter 3): the searches on a surrogate Eq 7.1 record.

Evaluation counts of a search move with a platform's last bits, so the page shows them in a
cell excluded from nbval (``tests/nbval_exclusions.csv``). Here they are checked within a
factor of two of the values measured when the page was written (on x86-64 with numpy's
AVX2 kernels and with them disabled).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from bad_input import Case, check

from hoverlib.chapters import ch3

INPUTS = ch3.Inputs.build()


def _within(n: float, ref: float, factor: float = 2.0) -> bool:
    return ref / factor <= n <= ref * factor


COUNTS = [("powell", 3100), ("dfp", 6200), ("least_squares", 54), ("powell_thesis", 890)]


@pytest.mark.parametrize("method, ref", COUNTS)
def test_chapter_3_evaluation_counts_within_a_factor(method: str, ref: int) -> None:
    tab = ch3.method_table(INPUTS)
    assert _within(tab.loc[method, "evaluations"], ref), tab
    assert tab.loc[method, "converged"]
    assert tab["cost"].max() <= tab["cost"].min() * (1 + 1e-6)  # every search reaches the same minimum


def test_demo_record_follows_the_inputs() -> None:
    """The seed and the noise level of the surrogate record are the page's inputs."""
    e = ch3.demo_experiment(INPUTS)
    assert e.surrogate and e.noise == INPUTS.surrogate_noise
    other = ch3.demo_experiment(INPUTS.replace(identification_seed=INPUTS.identification_seed + 1))
    assert not np.allclose(other.y, e.y)
    quiet = ch3.demo_experiment(INPUTS.replace(surrogate_noise=0.0))
    np.testing.assert_array_equal(quiet.y, quiet.clean["y"])


def test_a_step_determines_every_factor_of_eq_7_1_less_well_than_the_random_input() -> None:
    """§3.1.2: the same length and noise, two inputs; the Cramér-Rao bound depends on the input, not the draw."""
    tab = ch3.input_design(INPUTS)
    assert (tab["ratio"] > 1.5).all(), tab
    fast = tab.loc["real pole (s+156.2)"]
    assert fast.iloc[0] < 2.0 < 8.0 < fast.iloc[1]  # percent: about 1.4 against 11
    other = ch3.input_design(INPUTS.replace(identification_seed=INPUTS.identification_seed + 7))
    step = tab.columns[1]  # the step is the same input under any seed: its bound does not depend on the noise drawn
    np.testing.assert_allclose(other[step].to_numpy(), tab[step].to_numpy(), rtol=1e-6)
    assert (other["ratio"] > 1.5).all()  # another random binary sequence: the same verdict


def test_the_page_has_no_rows_and_its_box_says_so() -> None:
    assert ch3.LEDGER.ids() == [] and ch3.KEY_ROWS == ()
    box = ch3.LEDGER.key_results(ch3.KEY_ROWS, INPUTS)
    assert "prints no number" in box._repr_html_() and "scorecard" not in box._repr_html_().lower()
    table = ch3.LEDGER.claims(ch3.CLAIMS, INPUTS)
    assert list(table["verdict"]) == [c.verdict for c in ch3.CLAIMS]


def test_the_flat_plate_is_eq_7_11_at_unit_gain() -> None:
    import control

    assert float(control.dcgain(ch3.FLAT_PLATE)) == pytest.approx(1.0)
    np.testing.assert_allclose(np.abs(control.poles(ch3.FLAT_PLATE)), 26.0, rtol=1e-12)


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("ch3.Inputs.noise", lambda p: ch3.Inputs.build(surrogate_noise=-0.1), r"surrogate_noise.*physical range"),
    Case("ch3.Inputs.seed", lambda p: ch3.Inputs.build(identification_seed=1.5), r"identification_seed.*an integer"),
    Case("ch3.Inputs.unknown", lambda p: ch3.Inputs.build(seed=1), r"unknown parameter 'seed'", KeyError),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
