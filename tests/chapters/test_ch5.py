"""The Chapter 5 page: one rounding rule for the flow rates, the A_e readings, the reach of its inputs."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from bad_input import NAN, Case, check

from hoverlib import ledger
from hoverlib.chapters import ch5

ROOT = Path(__file__).resolve().parents[2]
LEDGER = ledger.load_ledger().set_index("id")
I = ch5.Inputs.build()  # noqa: E741 (the page's inputs at their defaults)


def test_the_ledger_tolerance_is_the_rounding_interval() -> None:
    """|printed - rebuilt| <= abs_tol (the ledger) says the same as flow_rate_check's interval, cell by cell."""
    chk = ch5.flow_check(I, "table").set_index("id")
    for rid, r in chk.iterrows():
        within = abs(r["Q_printed"] - r["Q_rebuilt"]) <= float(LEDGER.loc[rid, "abs_tol"])
        assert within == bool(r["agrees"]), f"{rid}: ledger says within={within}, the interval says {r['agrees']}"
        judged_agreeing = LEDGER.loc[rid, "status"] in ("reproduced", "too coarse to check")
        assert judged_agreeing == bool(r["agrees"]) or rid in (
            ch5.cell_id(6, 5),  # ambiguous: agrees under the printed-precision reading only
        ), rid


def test_data_readme_item_2_quotes_the_rule() -> None:
    """data/README.md item 2 (h_n=-3, alpha=15) prints the interval of the one rule."""
    r = ch5.flow_check(I, "table").set_index("id").loc[ch5.cell_id(-3, 15)]
    text = (ROOT / "data" / "README.md").read_text(encoding="utf-8")
    item = text[text.index("2. **h_n = −3, α = 15") : text.index("3. h_n = 0, α = 20")]
    assert f"{r['Q_low']:.3f}–{r['Q_high']:.3f}" in item
    assert f"{r['Q_low'] - r['Q_half_unit']:.3f}–{r['Q_high'] + r['Q_half_unit']:.3f}" in item
    assert bool(r["agrees"]) and "0.14 is inside" in item


def test_weak_rows_are_noted_in_the_ledger() -> None:
    res = ch5.flow_rate_resolution(I)
    noted = {rid for rid in res.index if LEDGER.loc[rid, "note"].startswith("weak test")}
    coarse = {rid for rid in res.index if LEDGER.loc[rid, "status"] == "too coarse to check"}
    assert noted | coarse == set(res.index[res.weak]) and coarse == {ch5.cell_id(-3, 0)}
    assert set(res.index[res.weak]) == {ch5.cell_id(0, 20), ch5.cell_id(-3, 0), ch5.cell_id(-2, 0)}


def test_a_row_barely_pulls_the_area_it_is_judged_against() -> None:
    fit, _ = ch5.orifice_fit_robust(I)
    loo = ch5.leave_one_out_areas(I)
    assert loo.size == fit.n and np.max(np.abs(loo / fit.area_m2 - 1)) < 1e-3


def test_effective_area_arithmetic_of_the_errata() -> None:
    r = ch5.effective_area_readings()
    text = (ROOT / "book" / "errata" / "ch5_static_measurements.md").read_text(encoding="utf-8")
    assert LEDGER.loc["ch5.A_e.pooled", "status"] == "ambiguous"
    for shown in (
        f"{r['slope_m2']:.3f} \\pm {r['stderr_m2']:.3f}",
        f"{100 * r['excess']:.1f}",
        f"{r['z']:.1f} \\text{{ standard errors}}",
        f"{r['band_low_m2']:.3f}",
        f"{r['band_high_m2']:.3f}",
        f"{100 * r['shortfall']:.1f} % below",
    ):
        assert shown in text, f"errata entry on A_e does not show {shown!r}"
    assert r["excess"] > r["variation"] and r["cushion_area_m2"] < r["band_low_m2"]


def test_the_low_pressure_and_low_height_readings_point_opposite_ways() -> None:
    f = ch5.effective_area_fits()
    assert f["pooled_low"].area_m2 < f["pooled_high"].area_m2
    assert f["low_heights"].area_m2 > f["other_heights"].area_m2


def test_the_inputs_reach_every_chapter_5_number() -> None:
    a0, gap0, lp0 = ch5.area_robust(I), ch5.hover_gap_max(I), ch5.perimeter(I)
    q0 = ch5.flow_check(I, "table")["Q_rebuilt"].to_numpy()
    c_d = I.replace(c_d=0.6)
    assert ch5.area_robust(c_d) == pytest.approx(a0 * 0.5 / 0.6, rel=1e-12)
    assert ch5.area_all(c_d) == pytest.approx(ch5.LEDGER.rebuild("ch5.eq5_1.A_o_all", c_d), rel=0)
    np.testing.assert_allclose(ch5.flow_check(c_d, "table")["Q_rebuilt"], q0, rtol=1e-12)
    assert ch5.hover_gap_max(c_d) == gap0
    rho = I.replace(rho=1.2)
    assert ch5.area_robust(rho) == pytest.approx(a0 * math.sqrt(1.2 / 1.225), rel=1e-12)
    assert ch5.hover_gap_max(rho) == pytest.approx(gap0 * math.sqrt(1.2 / 1.225), rel=1e-12)
    leak = I.replace(c_do=0.5, cushion_length_m=1.5)
    assert ch5.perimeter(leak) == pytest.approx(2 * (1.5 + 0.722))
    assert ch5.hover_gap_max(leak) == pytest.approx(gap0 * 0.61 / 0.5 * lp0 / ch5.perimeter(leak), rel=1e-12)
    assert ch5.area_robust(I) == a0 and ch5.perimeter(I) == lp0


def test_the_eq_5_3_erratum_arithmetic() -> None:
    text = (ROOT / "book" / "errata" / "ch5_static_measurements.md").read_text(encoding="utf-8")
    v2 = 2 * 50 / 1.225  # 2 P_c / rho at P_c = 0.05 kPa, m^2/s^2
    right = 0.32 / (0.61 * 4.314 * math.sqrt(v2))
    printed = 0.32 / math.sqrt(0.61 * 4.314 * v2)
    assert f"{right:.4f}" in text and f"{printed:.3f}" in text
    assert re.search(r"\(errata-ch5-eq5-3-root\)=\n### Eq 5.3.* — misprint", text)


def test_the_static_heave_stiffness_rows() -> None:
    """Against the hull height the 12 deg lift gives the heave mode near Eq 7.10's 24 rad/s; against the gap ~10x."""
    hull, gap = ch5.heave_stiffness(I, "h_n_cm"), ch5.heave_stiffness(I, "h_cm")
    assert hull.stiffness_n_m == pytest.approx(35.5e3, rel=1e-3)  # (0.6 L_10 + 0.4 L_15) over h_n 0..+4 cm
    assert abs(hull.natural_frequency - 24.0) < 2 and gap.stiffness_n_m > 8 * hull.stiffness_n_m
    assert ch5.LEDGER.rebuild("ch5.s5_1_6.wn_hull", I) == hull.natural_frequency
    for heights in ((0, 5), (1, 4), (-1, 5)):  # the choice of heights moves it by under about 1 rad/s
        from hoverlib.craft import static_stiffness

        other = static_stiffness.heave_stiffness(ch5.table(), 12, 69.4, heights)
        assert abs(other.natural_frequency - hull.natural_frequency) < 1.1
    assert set(ch5.KEY_ROWS) <= set(ch5.LEDGER.ids()) and len(ch5.FLOW_IDS) == 60


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "rebuild.ch5.cell_id.fraction", lambda p: ch5.cell_id(2.5, 5), r"h_n_cm = 2.5 is not on the grid of Table 5.1"
    ),
    Case("rebuild.ch5.cell_id.nan", lambda p: ch5.cell_id(NAN, 5), r"h_n_cm = nan is not on the grid"),
    Case("rebuild.ch5.cell_id.off_grid", lambda p: ch5.cell_id(3, 7), r"alpha_deg = 7 is not on the grid"),
    Case("rebuild.ch5.cell_id.text", lambda p: ch5.cell_id("x", 5), r"h_n_cm must be a number, got 'x'"),
    Case(
        "rebuild.ch5.flow_check.reading",
        lambda p: ch5.flow_check(ch5.Inputs.build(), "exact"),
        r"reading must be 'table' or 'printed', got 'exact'",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)


def test_figures_draw_every_blade_angle_and_mark_the_misprinted_cell() -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    inputs = ch5.Inputs.build()
    fig = ch5.pressure_flow_figure(inputs, (15, 20))
    lines = fig.axes[0].lines
    assert len(lines) == 2 * 3 + 6  # two angles x three pressures, then the cell at its printed Q and at Eq 5.1
    c = ch5.flow_check(inputs, "table").set_index("id").loc[ch5.cell_id(5, 20)]
    assert {float(ln.get_xdata()[0]) for ln in lines[6:]} == {float(c.Q_printed), float(c.Q_rebuilt)}
    gap = ch5.gap_figure(inputs, "h_cm", "L_kN", joined=False, xlabel="h", ylabel="L")
    assert [ln.get_label() for ln in gap.axes[0].lines] == [f"α={a}°" for a in ch5.ALPHAS]
    plt.close("all")
