"""hoverlib.craft.static on Table 5.1: the flow rates of Eq 5.1 at the consistent A_o, and the Eq 5.3 gaps from them."""

from __future__ import annotations

import numpy as np
import pytest

from hoverlib.chapters import ch5
from hoverlib.craft import static
from hoverlib.thesis import constants, data

T51 = data.load_table_5_1(with_decimals=True)
PERIMETER = static.cushion_perimeter(constants.get("cushion_length_m"), constants.get("cushion_width_m"))


def test_the_flow_rates_are_chapter_5s() -> None:
    """At the thesis's values and at another C_D: the same numbers as the Chapter 5 page's Eq 5.1 check."""
    for c_d in (None, 0.6):
        inputs = ch5.Inputs.build() if c_d is None else ch5.Inputs.build(c_d=c_d)
        q = static.consistent_flow_rates(T51, c_d=c_d)
        np.testing.assert_array_equal(q, ch5.flow_check(inputs, "table")["Q_rebuilt"].to_numpy())


def test_the_misprinted_cell_is_replaced_and_the_gaps_follow() -> None:
    q = static.consistent_flow_rates(T51)
    cell = (T51["h_n_cm"] == 5) & (T51["alpha_deg"] == 20)
    assert float(T51.loc[cell, "Q_m3_s"].iloc[0]) == pytest.approx(0.185)
    assert 0.4 < float(q[cell.to_numpy()][0]) < 0.55
    gaps = static.consistent_hover_gaps(T51, PERIMETER)
    assert list(gaps.columns) == ["h_n_cm", "alpha_deg", "P_c_kPa", "h_cm"]
    expected = 100 * static.hover_gap(q, T51["P_c_kPa"].to_numpy(), PERIMETER)
    np.testing.assert_array_equal(gaps["h_cm"].to_numpy(), expected)
    wider = static.consistent_hover_gaps(T51, PERIMETER, c_do=0.5)
    np.testing.assert_allclose(wider["h_cm"], gaps["h_cm"] * 0.61 / 0.5, rtol=1e-12)


def test_printed_q_decimals_read_a_zero_at_the_table_resolution() -> None:
    dec = static.printed_q_decimals(T51)
    assert dec.min() >= 2 and dec.size == len(T51)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: static.printed_q_decimals(data.load_table_5_1()), r"lacks column\(s\) \['Q_m3_s_decimals'\]"),
        (lambda: static.consistent_flow_rates(T51.drop(columns="P_L_kPa")), r"lacks column"),
        (lambda: static.consistent_flow_rates(T51, c_d=0.0), r"discharge coefficient C_D must lie in \(0, 1\]"),
        (lambda: static.consistent_hover_gaps(T51, 0.0), r"cushion perimeter L_p \(m\) must be positive"),
        (lambda: static.consistent_hover_gaps(T51, PERIMETER, c_do=2.0), r"C_DO must lie in \(0, 1\]"),
    ],
)
def test_bad_input(call, match: str) -> None:  # noqa: ANN001
    with pytest.raises(ValueError, match=match):
        call()
