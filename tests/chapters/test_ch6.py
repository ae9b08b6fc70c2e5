"""Tests of hoverlib.chapters.ch6 (Chapter 6): the inner-loop height loss, the 40 %, the 22.4 % drag reduction."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

from pathlib import Path

import numpy as np
import pytest
from bad_input import NAN, Case, check

from hoverlib.chapters import ch6
from hoverlib.craft import heave

INPUTS = ch6.Inputs.build()


def test_h_loss_at_plus_4_cm_by_hand() -> None:
    """Table 5.1, linear in alpha and h: P_c(12, 4) = 0.85 + 0.4 (1.05 - 0.85) = 0.93 kPa;
    P_c(7, 3) = 0.98 + 0.4 (1.21 - 0.98) = 1.072, P_c(7, 4) = 0.50 + 0.4 (0.85 - 0.50) = 0.64,
    so h_B = 3 + (1.072 - 0.93) / (1.072 - 0.64) and h_L = 10 (4 - h_B) mm."""
    h_b = 3 + (1.072 - 0.93) / (1.072 - 0.64)
    assert ch6.h_loss_mm(INPUTS, 4.0) == pytest.approx(10 * (4 - h_b), rel=1e-9)


def test_height_loss_curve_is_positive_and_vanishes_without_a_blade_change() -> None:
    c = ch6.height_loss_curve(INPUTS)
    assert (c.table["h_L_mm"] > 0).all()
    assert c.h_E_min == pytest.approx(0.75)
    same = ch6.height_loss_curve(INPUTS.replace(alpha_closed_deg=12.0))
    assert np.allclose(same.table["h_L_mm"], 0.0, atol=1e-9)
    assert ch6.LEDGER.rebuild("ch6.eq6_2.h_L.hE+4", INPUTS.replace(alpha_closed_deg=12.0)) == pytest.approx(0, abs=1e-9)


def test_series_reading_is_the_chapter_7_surrogate_model() -> None:
    from hoverlib.craft import surrogate

    g = ch6.closed_loop_reading(INPUTS, "series")
    ref = surrogate.surrogate_waves_10ft("closed_loop", noise=0.0).true_model["acceleration"]
    s = np.array([1j, 10j, 30j])
    np.testing.assert_allclose([complex(g(x)) for x in s], [complex(ref(x)) for x in s], rtol=1e-14)


@pytest.mark.parametrize("lag_pole", [10.0, 5.0])
def test_loop_readings_have_the_fitted_poles(lag_pole: float) -> None:
    """Readings 1 and 2 close the loops fitted to Eq 7.12 from the page's lag pole."""
    inputs = INPUTS.replace(lag_pole_rad_s=lag_pole)
    for name, r in (("nearest", heave.nearest_structure(lag_pole)), ("pair", heave.pair_only(lag_pole))):
        np.testing.assert_allclose(np.sort_complex(ch6.closed_loop_reading(inputs, name).poles()), r.poles, atol=1e-8)


def test_closed_loop_reading_bad_name() -> None:
    with pytest.raises(ValueError, match="reading"):
        ch6.closed_loop_reading(INPUTS, "thesis")


def test_reduction_bands_and_amplification_below_resonance() -> None:
    rc = ch6.reduction_curves(INPUTS)
    lo, hi = rc.band("nearest")
    assert 30 < lo < 45 < hi < 60  # around the open-loop resonance, 41 ft/s
    v = rc.speeds
    assert np.all(rc.run["nearest"][v < 20] < 0.05)  # no attenuation well below resonance
    assert np.isnan(rc.band("nearest", level=0.99)[0])
    assert rc.arm_speed_ft_s == INPUTS.arm_speed_ft_s


def test_the_arm_field_puts_the_loops_at_forty_percent_and_flips_the_height_loss() -> None:
    """In earth gravity 30-35 kn is 22-26 ft/s (loops: almost no attenuation, deeper loss); in the 3 g field
    39-45 ft/s (loops: 40-50 %, shallower loss)."""
    from hoverlib.craft import arm_speed

    v = np.linspace(arm_speed.model_speed_ft_s(30.0, arm_speed.hover_balance_field()),
                    arm_speed.model_speed_ft_s(35.0, arm_speed.hover_balance_field()), 9)  # fmt: skip
    near = 100 * np.max(ch6.reduction_over(INPUTS, "nearest", v))
    assert near == pytest.approx(ch6.reduction_in_field(INPUTS, "nearest"))
    assert 39.5 < near < 45 and 45 < ch6.reduction_in_field(INPUTS, "pair") < 55
    t = ch6.scaling_table(INPUTS)
    assert list(t.index) == list(ch6.FROUDE_READINGS.values())
    lo, hi = (float(x) for x in t.iloc[0]["height loss on / off, 1"].split("-"))
    assert lo > 1.0 and hi > 1.0  # earth gravity: the loop deepens the loss
    lo, hi = (float(x) for x in t.iloc[1]["height loss on / off, 1"].split("-"))
    assert hi < 1.0  # the arm's field: it reduces it
    rc = ch6.reduction_curves(INPUTS)
    assert [name for _, name in rc.froude_bands] == ["earth g", "3 g field"]
    assert rc.froude_bands[0][0][0] < INPUTS.arm_speed_ft_s < rc.froude_bands[0][0][1]


def test_loss_ratios_draw_and_the_claims_read_the_ledger() -> None:
    lr = ch6.loss_ratios(INPUTS)
    assert set(lr.ratio) == {"nearest", "pair"} and len(lr.plot().get_lines()) == 3
    table = ch6.LEDGER.claims(ch6.CLAIMS, INPUTS)
    assert len(table) == len(ch6.CLAIMS) and "ambiguous (5)" in table["verdict"].iloc[1]
    assert set(ch6.KEY_ROWS) <= set(ch6.LEDGER.ids())
    assert all(set(rows) <= set(ch6.LEDGER.ids()) for rows in ch6.SECTION_ROWS.values())


def test_fig_6_3_traces_give_the_fig_6_4_reduction() -> None:
    """The traces of Fig 6.3 and the reduction of Fig 6.4 come from one run: rms on the waves agrees."""
    r = ch6.wave_responses(INPUTS)
    on = (r.index >= r.attrs["t_start"]) & (r.index <= r.attrs["t_end"])
    rms = {c: float(np.sqrt(np.mean(r.loc[on, c] ** 2))) for c in r.columns}
    for name in ch6.READINGS:
        assert 100 * (1 - rms[f"{name} h''"] / rms["off h''"]) == pytest.approx(
            ch6.reduction_at_arm(INPUTS, name), abs=1e-9
        )
    # the height trace is the response to the wave height: it settles back to the flat wall
    assert abs(r["off h"].iloc[-1]) < 0.1 * r["off h"].abs().max()
    assert r.attrs["speed_ft_s"] == INPUTS.arm_speed_ft_s


def test_wave_runs_are_at_the_arm_speed_and_the_best_speed() -> None:
    runs = ch6.wave_runs(INPUTS)
    rc = ch6.reduction_curves(INPUTS)
    assert runs.speeds == (INPUTS.arm_speed_ft_s, float(rc.speeds[np.argmax(rc.run["nearest"])]))
    assert [r.attrs["speed_ft_s"] for r in runs.runs] == list(runs.speeds)
    axes = runs.plot()
    assert axes.shape == (2, 2)
    import matplotlib.pyplot as plt

    plt.close("all")


@pytest.mark.parametrize("bad", [0.0, -5.0, float("nan")])
def test_wave_responses_bad_speed(bad: float) -> None:
    with pytest.raises(ValueError, match="speed_ft_s must be positive and finite"):
        ch6.wave_responses(INPUTS, bad)


def test_k_of_eq_6_5_is_dynamic_over_cushion_pressure() -> None:
    rho, g, length, v, p_c = 1.225, 9.80665, 1.435, 7.6, 650.0
    fr = v / np.sqrt(g * length)
    d = ch6.aero_drag(1.0, 1.0, 1.0, 1.0, fr, p_c, length, rho=rho, g=g)  # W C_DC S_F / A_e = 1
    assert d == pytest.approx(rho * v**2 / (2 * p_c), rel=1e-12)


def test_drag_readings() -> None:
    assert ch6.pc_ratio_for_drag_reduction(22.4) == pytest.approx(1 / (1 - 0.224), rel=1e-12)
    for ratio in (0.5, 1.289, 3.0):
        assert abs(ch6.drag_reduction_at_equilibrium(ratio)) < 1e-9
    assert ch6.LEDGER.rebuild("ch6.eq6_5.pc_ratio", INPUTS.replace(drag_reduction_pct=50.0)) == pytest.approx(2.0)


@pytest.mark.parametrize(
    ("kw", "match"),
    [({"weight_n": 0.0}, "weight_n"), ({"p_c_pa": -1.0}, "p_c_pa"), ({"froude": float("nan")}, "froude"),
     ({"rho": 0.0}, "rho")],
)  # fmt: skip
def test_aero_drag_bad_input(kw: dict, match: str) -> None:
    args = {"weight_n": 700.0, "c_dc": 0.5, "s_f_m2": 0.3, "a_e_m2": 1.039, "froude": 1.0, "p_c_pa": 650.0,
            "length_m": 1.435} | kw  # fmt: skip
    with pytest.raises(ValueError, match=match):
        ch6.aero_drag(**args)


@pytest.mark.parametrize("bad", [-1.0, 100.0, float("nan")])
def test_pc_ratio_bad_input(bad: float) -> None:
    with pytest.raises(ValueError, match="reduction"):
        ch6.pc_ratio_for_drag_reduction(bad)


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("rebuild.ch6.h_loss_mm.nan", lambda p: ch6.h_loss_mm(ch6.Inputs.build(), NAN), r"h_n contains NaN"),
    Case("rebuild.ch6.h_loss_mm.outside", lambda p: ch6.h_loss_mm(ch6.Inputs.build(), 9.0), r"outside Table 5.1"),
    Case(
        "rebuild.ch6.h_loss_mm.below_table",
        lambda p: ch6.h_loss_mm(ch6.Inputs.build(), -3.0),
        r"no height in Table 5.1 gives P_c",
    ),
    Case(
        "rebuild.ch6.closed_loop_reading.unknown",
        lambda p: ch6.closed_loop_reading(ch6.Inputs.build(), "parallel"),
        r"reading must be one of \['nearest', 'pair', 'series'\], got 'parallel'",
    ),
    Case(
        "rebuild.ch6.aero_drag.zero_pressure",
        lambda p: ch6.aero_drag(1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0),
        r"positive finite inputs; bad: p_c_pa=0.0",
    ),
    Case(
        "rebuild.ch6.aero_drag.nan_weight",
        lambda p: ch6.aero_drag(NAN, 1.0, 1.0, 1.0, 1.0, 1000.0, 1.0),
        r"bad: weight_n=nan",
    ),
    Case(
        "rebuild.ch6.pc_ratio_for_drag_reduction.hundred",
        lambda p: ch6.pc_ratio_for_drag_reduction(100.0),
        r"reduction must be in \[0, 100\) %, got 100.0",
    ),
    Case(
        "rebuild.ch6.pc_ratio_for_drag_reduction.nan",
        lambda p: ch6.pc_ratio_for_drag_reduction(NAN),
        r"reduction must be in \[0, 100\) %, got nan",
    ),
    Case(
        "rebuild.ch6.drag_reduction_at_equilibrium.zero",
        lambda p: ch6.drag_reduction_at_equilibrium(0.0),
        r"positive finite inputs; bad: weight_n=0.0, p_c_pa=0.0",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
