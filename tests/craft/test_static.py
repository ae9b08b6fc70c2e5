"""Unit tests of hoverlib.craft.static (Chapter 5) against hand calculations."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from bad_input import NAN, T51, Case, check

from hoverlib.craft import static


def test_orifice_velocity_hand_value() -> None:
    # 1 kPa drop: sqrt(2 * 1000 / 1.225) = 40.406 m/s
    assert static.orifice_velocity(1.0, 1.225) == pytest.approx(40.4061, rel=1e-5)


def test_flow_rate_eq_5_1_hand_value() -> None:
    # Table 5.1 h_n=+5, alpha=20: P_L - P_c = 1.0 kPa; with A_o = 240 cm^2, C_D = 0.5
    q = static.flow_rate(1.9, 0.9, 0.024, c_d=0.5, rho=1.225)
    assert q == pytest.approx(0.5 * 0.024 * 40.4061, rel=1e-5)


def test_flow_rate_errors() -> None:
    with pytest.raises(ValueError, match="negative pressure drop"):
        static.flow_rate([1.0, 0.5], [0.9, 0.6], 0.02)
    with pytest.raises(ValueError, match="NaN"):
        static.flow_rate([1.0, np.nan], [0.9, 0.6], 0.02)
    with pytest.raises(ValueError, match="shape"):
        static.flow_rate([1.0, 1.1], [0.9], 0.02)
    with pytest.raises(ValueError, match="density"):
        static.orifice_velocity(1.0, rho=0.0)


def test_fit_orifice_area_recovers_exact_area() -> None:
    pl = np.array([0.5, 1.0, 1.5, 2.0])
    pc = np.array([0.1, 0.3, 0.9, 1.95])
    q = static.flow_rate(pl, pc, 0.0231)
    fit = static.fit_orifice_area(pl, pc, q)
    assert fit.area_m2 == pytest.approx(0.0231, rel=1e-12)
    assert fit.stderr_m2 == pytest.approx(0.0, abs=1e-12)
    assert fit.n == 4


def test_fit_orifice_area_scales_with_sqrt_rho() -> None:
    pl, pc, q = [0.5, 1.0, 1.5], [0.1, 0.3, 0.9], [0.2, 0.25, 0.18]
    a1 = static.fit_orifice_area(pl, pc, q, rho=1.0).area_m2
    a4 = static.fit_orifice_area(pl, pc, q, rho=4.0).area_m2
    assert a4 == pytest.approx(2 * a1, rel=1e-12)


def test_fit_orifice_area_errors() -> None:
    with pytest.raises(ValueError, match="1-D of one length"):
        static.fit_orifice_area([1.0, 2.0], [0.5, 0.5], [0.1])
    with pytest.raises(ValueError, match="at least two"):
        static.fit_orifice_area([1.0], [0.5], [0.1])


def test_flow_rate_bounds_bracket_the_value_and_clip_at_zero() -> None:
    lo, hi = static.flow_rate_bounds([1.9, 2.7], [0.9, 2.7], 0.024, pressure_decimals=2)
    mid = static.flow_rate([1.9, 2.7], [0.9, 2.7], 0.024)
    assert np.all(lo <= mid) and np.all(mid <= hi)
    # dP = 1.0 +- 0.01 kPa
    assert lo[0] == pytest.approx(static.flow_rate(1.89, 0.9, 0.024), rel=1e-12)
    assert lo[1] == 0.0  # a zero drop cannot go negative
    assert hi[1] == pytest.approx(static.flow_rate(0.01, 0.0, 0.024), rel=1e-12)


def _table() -> pd.DataFrame:
    pl = np.array([0.5, 1.0, 1.5, 2.0, 1.2])
    pc = np.array([0.1, 0.3, 0.9, 1.5, 0.2])
    q = np.round(static.flow_rate(pl, pc, 0.024), 2)
    q[4] = 0.1  # one wrong cell
    return pd.DataFrame({"h_n_cm": [1, 2, 3, 4, 5], "alpha_deg": [0] * 5, "P_L_kPa": pl, "P_c_kPa": pc, "Q_m3_s": q})


def test_flow_rate_check_flags_only_the_wrong_cell() -> None:
    chk = static.flow_rate_check(_table(), 0.024)
    assert chk["agrees"].tolist() == [True, True, True, True, False]
    assert np.all(chk["tol"] > 0)


def test_robust_fit_excludes_the_wrong_cell() -> None:
    fit, use = static.robust_orifice_fit(_table())
    assert use.tolist() == [True, True, True, True, False]
    assert fit.area_m2 == pytest.approx(0.024, rel=0.02)


def test_flow_rate_check_missing_column() -> None:
    with pytest.raises(ValueError, match="lacks column"):
        static.flow_rate_check(_table().drop(columns="P_L_kPa"), 0.024)


def test_effective_area_is_the_slope() -> None:
    pc = np.array([0.5, 1.0, 2.0, 3.0])
    fit = static.effective_area(pc, 1.2 * pc + 0.05)
    assert fit.area_m2 == pytest.approx(1.2)
    assert fit.intercept_kn == pytest.approx(0.05)
    with pytest.raises(ValueError, match="three points"):
        static.effective_area([1.0, 2.0], [1.0, 2.0])


def test_cushion_perimeter() -> None:
    assert static.cushion_perimeter(1.435, 0.722) == pytest.approx(4.314)
    with pytest.raises(ValueError):
        static.cushion_perimeter(-1, 0.7)


def test_hover_gap_eq_5_3_hand_value() -> None:
    # Q = 0.32 m^3/s, P_c = 0.05 kPa: v = sqrt(100/1.225) = 9.0351 m/s
    h = static.hover_gap(0.32, 0.05, 4.314, c_do=0.61, rho=1.225)
    assert h == pytest.approx(0.32 / (0.61 * 4.314 * 9.03508), rel=1e-5)
    with pytest.raises(ValueError, match="positive"):
        static.hover_gap(0.3, 0.0, 4.3)
    with pytest.raises(ValueError, match="non-negative"):
        static.hover_gap(-0.1, 1.0, 4.3)


def _grid() -> pd.DataFrame:
    rows = [(h, a, 2.0 + 0.05 * a - 0.2 * h) for h in (-2, 0, 2) for a in (0, 10, 20)]
    return pd.DataFrame(rows, columns=["h_n_cm", "alpha_deg", "P_c_kPa"])


def test_pc_map_interpolates_and_inverts() -> None:
    m = static.PcMap(_grid())
    assert float(m(10, 0)) == pytest.approx(2.5)
    assert float(m(5, 1)) == pytest.approx(2.0 + 0.25 - 0.2)  # linear data, exact
    h = m.height_for(5, 2.0)
    assert h == pytest.approx((2.25 - 2.0) / 0.2, rel=1e-9)


def test_pc_map_errors() -> None:
    m = static.PcMap(_grid())
    with pytest.raises(ValueError, match="outside Table 5.1"):
        m(25, 0)
    with pytest.raises(ValueError, match="no height"):
        m.height_for(0, 10.0)
    with pytest.raises(ValueError, match="incomplete"):
        static.PcMap(_grid().iloc[:-1])


def test_coefficients_default_to_the_thesis_and_take_explicit_values() -> None:
    from hoverlib.thesis import constants

    pl, pc, q = [0.5, 1.0, 1.5], [0.1, 0.3, 0.9], [0.2, 0.25, 0.18]
    base = static.fit_orifice_area(pl, pc, q).area_m2
    thesis = {"c_d": constants.get("C_D"), "rho": constants.get("rho_air_kg_m3")}
    assert base == static.fit_orifice_area(pl, pc, q, **thesis).area_m2
    gap = static.hover_gap(0.32, 0.05, 4.314)
    assert static.fit_orifice_area(pl, pc, q, c_d=0.6, rho=1.2).area_m2 == pytest.approx(
        base * 0.5 / 0.6 * (1.2 / 1.225) ** 0.5
    )
    expected = gap * 0.61 / 0.7 * (1.2 / 1.225) ** 0.5
    assert static.hover_gap(0.32, 0.05, 4.314, c_do=0.7, rho=1.2) == pytest.approx(expected)
    assert static.orifice_velocity(1.0, 1.2) == pytest.approx((2000 / 1.2) ** 0.5)


def test_the_pooled_effective_area_is_the_slope_over_table_5_1() -> None:
    from hoverlib.thesis import data

    t = data.load_table_5_1()
    fit = static.pooled_effective_area()
    assert fit == static.effective_area(t["P_c_kPa"], t["L_kN"]) and fit.n == 60
    assert fit.area_m2 == pytest.approx(1.16, abs=0.005)
    with pytest.raises(ValueError, match="lacks column"):
        static.pooled_effective_area(t.drop(columns="L_kN"))


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: static.flow_rate(1.0, 0.5, 0.02, c_d=0.0), "C_D must lie in"),
        (lambda: static.flow_rate(1.0, 0.5, 0.02, c_d=1.5), "C_D must lie in"),
        (lambda: static.flow_rate(1.0, 0.5, 0.02, c_d=float("nan")), "C_D must lie in"),
        (lambda: static.hover_gap(0.3, 1.0, 4.3, c_do=-0.6), "C_DO must lie in"),
        (lambda: static.orifice_velocity(1.0, rho=-1.2), "density must be positive"),
        (lambda: static.fit_orifice_area([1.0, 2.0], [0.5, 0.5], [0.1, 0.2], rho=float("nan")), "density"),
    ],
)
def test_bad_coefficients_are_refused(call, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        call()


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("static.orifice_velocity.nan", lambda p: static.orifice_velocity([0.5, NAN]), r"pressure drop contains NaN"),
    Case(
        "static.orifice_velocity.negative",
        lambda p: static.orifice_velocity([0.5, -0.1]),
        r"negative pressure drop at index \[1\]",
    ),
    Case(
        "static.orifice_velocity.zero_density",
        lambda p: static.orifice_velocity(0.5, rho=0.0),
        r"air density must be positive",
    ),
    Case(
        "static.orifice_velocity.nan_density",
        lambda p: static.orifice_velocity(0.5, rho=NAN),
        r"air density",
    ),
    Case(
        "static.flow_rate.shapes",
        lambda p: static.flow_rate([1.0, 2.0], [0.5], 0.01),
        r"P_L has shape \(2,\) but P_c has shape \(1,\)",
    ),
    Case(
        "static.flow_rate.negative_area",
        lambda p: static.flow_rate(1.0, 0.5, -0.01),
        r"orifice area A_o \(m\^2\) must be positive and finite, got -0.01",
    ),
    Case("static.flow_rate.zero_area", lambda p: static.flow_rate(1.0, 0.5, 0.0), r"orifice area .* got 0.0"),
    Case("static.flow_rate.nan_area", lambda p: static.flow_rate(1.0, 0.5, NAN), r"orifice area .* got nan"),
    Case(
        "static.flow_rate.zero_c_d",
        lambda p: static.flow_rate(1.0, 0.5, 0.01, c_d=0.0),
        r"c_d|discharge",
    ),
    Case("static.fit_orifice_area.empty", lambda p: static.fit_orifice_area([], [], []), r"at least two cells"),
    Case(
        "static.fit_orifice_area.shapes",
        lambda p: static.fit_orifice_area([1.0, 2.0], [0.5, 0.5], [0.1]),
        r"must be 1-D of one length",
    ),
    Case(
        "static.fit_orifice_area.2d",
        lambda p: static.fit_orifice_area([[1.0, 2.0]], [[0.5, 0.5]], [[0.1, 0.2]]),
        r"must be 1-D of one length",
    ),
    Case(
        "static.fit_orifice_area.nan",
        lambda p: static.fit_orifice_area([1.0, NAN], [0.5, 0.5], [0.1, 0.2]),
        r"P_L contains NaN",
    ),
    Case(
        "static.flow_rate_check.missing_column",
        lambda p: static.flow_rate_check(T51.drop(columns="Q_m3_s"), 0.01),
        r"lacks column\(s\) \['Q_m3_s'\]",
    ),
    Case("static.robust_orifice_fit.nan", lambda p: static.robust_orifice_fit(T51.assign(P_L_kPa=NAN)), r"NaN"),
    Case(
        "static.effective_area.too_few",
        lambda p: static.effective_area([1.0, 2.0], [1.0, 2.0]),
        r"at least three points",
    ),
    Case("static.effective_area.empty", lambda p: static.effective_area([], []), r"at least three points"),
    Case(
        "static.effective_area.shapes",
        lambda p: static.effective_area([1.0, 2.0, 3.0], [1.0, 2.0]),
        r"1-D of one length",
    ),
    Case(
        "static.effective_area.nan",
        lambda p: static.effective_area([1.0, 2.0, NAN], [1.0, 2.0, 3.0]),
        r"P_c contains NaN",
    ),
    Case("static.cushion_perimeter.negative", lambda p: static.cushion_perimeter(-1.0, 0.7), r"must be positive"),
    Case("static.cushion_perimeter.zero", lambda p: static.cushion_perimeter(1.4, 0.0), r"must be positive"),
    Case(
        "static.cushion_perimeter.nan",
        lambda p: static.cushion_perimeter(NAN, 0.7),
        r"cushion length \(m\) must be positive and finite, got nan",
    ),
    Case(
        "static.hover_gap.zero_pressure",
        lambda p: static.hover_gap([0.1], [0.0], 4.3),
        r"cushion pressure must be positive",
    ),
    Case(
        "static.hover_gap.negative_flow",
        lambda p: static.hover_gap([-0.1], [1.0], 4.3),
        r"flow rate must be non-negative",
    ),
    Case("static.hover_gap.shapes", lambda p: static.hover_gap([0.1, 0.2], [1.0], 4.3), r"Q has shape"),
    Case(
        "static.hover_gap.zero_perimeter",
        lambda p: static.hover_gap([0.1], [1.0], 0.0),
        r"cushion perimeter L_p \(m\) must be positive and finite, got 0.0",
    ),
    Case(
        "static.hover_gap.negative_perimeter",
        lambda p: static.hover_gap([0.1], [1.0], -4.3),
        r"cushion perimeter L_p .* got -4.3",
    ),
    Case("static.hover_gap.nan_perimeter", lambda p: static.hover_gap([0.1], [1.0], NAN), r"perimeter .* got nan"),
    Case(
        "static.flow_rate_bounds.shapes",
        lambda p: static.flow_rate_bounds([1.0, 2.0], [0.5], 0.024),
        r"P_L has shape \(2,\) but P_c has shape \(1,\)",
    ),
    Case(
        "static.flow_rate_bounds.decimals_shape",
        lambda p: static.flow_rate_bounds([1.0, 2.0], [0.5, 0.5], 0.024, pressure_decimals=[2, 2, 2]),
        r"pressure_decimals of shape \(3,\) does not match the pressures' \(2,\)",
    ),
    Case(
        "static.flow_rate_bounds.negative_drop",
        lambda p: static.flow_rate_bounds([1.0, 0.4], [0.5, 0.5], 0.024),
        r"negative pressure drop P_L - P_c beyond the rounding at index \[1\]",
    ),
    Case(
        "static.flow_rate_bounds.zero_area",
        lambda p: static.flow_rate_bounds([1.0], [0.5], 0.0),
        r"orifice area .* got 0.0",
    ),
    Case(
        "static.flow_rate_check.nan_q",
        lambda p: static.flow_rate_check(T51.assign(Q_m3_s=NAN), 0.024),
        r"Q contains NaN",
    ),
    Case(
        "static.robust_orifice_fit.missing_column",
        lambda p: static.robust_orifice_fit(T51.drop(columns="P_L_kPa")),
        r"lacks column\(s\) \['P_L_kPa'\]",
    ),
    Case(
        "static.robust_orifice_fit.no_flow",
        lambda p: static.robust_orifice_fit(T51.assign(P_L_kPa=T51.P_c_kPa)),
        r"no cell has a positive pressure drop",
    ),
    Case(
        "static.hover_gap.zero_c_do",
        lambda p: static.hover_gap([0.1], [1.0], 4.3, c_do=0.0),
        r"c_do|discharge",
    ),
    Case("static.PcMap.incomplete", lambda p: static.PcMap(T51.iloc[1:]), r"grid is incomplete"),
    Case("static.PcMap.outside", lambda p: static.PcMap(T51)(25.0, 0.0), r"outside Table 5.1"),
    Case("static.PcMap.nan", lambda p: static.PcMap(T51)(NAN, 0.0), r"alpha contains NaN"),
    Case(
        "static.PcMap.missing_column",
        lambda p: static.PcMap(T51.drop(columns="P_c_kPa")),
        r"lacks column\(s\) \['P_c_kPa'\]",
    ),
    Case("static.PcMap.nan_table", lambda p: static.PcMap(T51.assign(P_c_kPa=NAN)), r"P_c_kPa contains NaN"),
    Case(
        "static.PcMap.duplicate_cell",
        lambda p: static.PcMap(pd.concat([T51, T51.iloc[:1]])),
        r"lists the cell alpha = 0.* deg, h_n = 7.* cm twice",
    ),
    Case(
        "static.PcMap.height_for_nan",
        lambda p: static.PcMap(T51).height_for(10.0, NAN),
        r"P_c contains NaN",
    ),
    Case(
        "static.PcMap.height_for_unreachable",
        lambda p: static.PcMap(T51).height_for(10.0, 9.0),
        r"no height in Table 5.1 gives P_c = 9.0",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
