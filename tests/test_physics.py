"""Rounding and dimensions, Appendix B and Chapters 4, 10: the physics modules and their rebuilds."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from hoverlib import ledger
from hoverlib.book import conclusions as ch10
from hoverlib.book import replication
from hoverlib.chapters import ch4
from hoverlib.craft import transmission_line as tl
from hoverlib.thesis import dimensions as D
from hoverlib.thesis import rounding

LEDGER = ledger.load_ledger().set_index("id")


# --------------------------------------------------------------------------- rounding, dimensions


def test_half_unit_and_propagation() -> None:
    assert rounding.half_unit("0.0053") == pytest.approx(5e-5)
    assert rounding.half_unit("7e-6") == pytest.approx(5e-7)
    v, spread = rounding.propagate(lambda a, b: a / b, {"a": 1.0, "b": 2.0}, {"a": 0.1, "b": 0.0})
    assert v == 0.5 and spread == pytest.approx(0.05)
    assert rounding.tolerance(0.0001234, "0.0053") == pytest.approx(0.00018)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: rounding.half_unit("abc"), "not a printed number"),
        (lambda: rounding.propagate(lambda a: a, {"a": math.nan}, {}), "not finite"),
        (lambda: rounding.propagate(lambda a: a, {"a": 1.0}, {"a": -1.0}), "non-negative"),
        (lambda: rounding.propagate(lambda a: a, {"a": 1.0}, {"b": 1.0}), "not an input"),
        (lambda: rounding.tolerance(math.inf, "1.0"), "spread must be finite and non-negative"),
    ],
)
def test_rounding_bad_input(call, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        call()


def test_dimensions_catch_a_mixed_sum_and_a_dimensioned_function() -> None:
    x, t = sp.symbols("x t")
    dims = {x: D.LENGTH, t: D.TIME}
    assert D.fmt(D.dimension(x / t, dims)) == "L T^-1"
    with pytest.raises(D.DimensionError, match="term"):
        D.dimension(x + t, dims)
    with pytest.raises(D.DimensionError, match="argument"):
        D.dimension(sp.sinh(t), dims)
    with pytest.raises(ValueError, match="no dimension"):
        D.dimension(x * sp.Symbol("y"), dims)


# --------------------------------------------------------------------------- Appendix B


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: tl.speed_of_sound(math.nan, 1e5, 1.2), "p_c_pa"),
        (lambda: tl.characteristic_impedance(1.2, 340.0, 0.0), "area_m2"),
        (lambda: tl.v1(491.3, 153.0, -152.9, 20.4), "r_f"),
        (lambda: tl.v2(491.3, 152.9, -1.0), "r_l"),
        (lambda: tl.exact_response([-1.0], 1.0, 1.0, 1.0, 0.004), "omega"),
        (lambda: tl.first_order_model(1.0, 1.0, 1.0, 0.0), "tau"),
        (lambda: tl.air_density(-300.0, 1e5), "temperature"),
    ],
)
def test_transmission_line_bad_input(call, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        call()


def test_first_order_model_is_the_low_frequency_limit_of_b1() -> None:
    w = np.array([1.0, 10.0])
    exact = tl.exact_response(w, 21.2, 1.27, 0.446, 0.0042)
    approx = tl.first_order_model(21.2, 1.27, 0.446, 0.0042)(1j * w)
    np.testing.assert_allclose(exact, approx, rtol=1e-4)




# --------------------------------------------------------------------------- Chapters 4, 10


def test_ch4_tolerances_follow_the_rounding_rule() -> None:
    t = ch4.conversion_table()
    for rid, r in t.iterrows():
        assert float(LEDGER.loc[rid, "abs_tol"]) == pytest.approx(r["tolerance"]), rid


def test_ch10_counts_match_the_ledger() -> None:
    ev = ch10.evidence(ch10.Inputs.build())
    led = ledger.load_ledger()
    for c in ch10.CONCLUSIONS:
        assert ev.loc[c.key, "rows"] == int(led["id"].str.startswith(c.prefixes).sum())
    assert ev.loc["identification", "recovered (surrogate)"] > 0
    without = ch10.evidence(ch10.Inputs.build(count_surrogate_rows=False))
    assert without.loc["identification", "recovered (surrogate)"] == 0


def test_ch10_every_ledger_row_bears_on_a_conclusion() -> None:
    """A new chapter adds its id prefix to a conclusion of hoverlib.book.conclusions (or the page misses it)."""
    missing = ch10.uncovered()
    assert not missing, f"ledger rows no Chapter 10 conclusion claims (add their prefix to ch10.CONCLUSIONS): {missing}"


def test_ch10_pages_and_quoted_rows_exist() -> None:
    book = Path(__file__).resolve().parents[1] / "book"
    led = ledger.load_ledger().set_index("id")
    for c in ch10.CONCLUSIONS:
        for page in c.pages:
            assert (book / f"{page}.ipynb").exists() or (book / f"{page}.md").exists(), f"{c.key}: no page {page}"
        for rid in ch10.key_rows(c):
            assert rid in led.index, f"{c.key}: the reading quotes {rid!r}, which is not a ledger row"
            assert rid.startswith(c.prefixes), f"{c.key}: the reading quotes {rid}, a row of another conclusion"
        assert "{" not in ch10.reading(c), f"{c.key}: a placeholder was left in the reading"


def test_ch10_reading_prints_the_rebuilt_value() -> None:
    text = ch10.reading("physics")
    ratio = replication.rebuild("ch7.fig7_4.tau_ratio_appA")
    assert f"model is {ratio:.1f} times faster" in text
