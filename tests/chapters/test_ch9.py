"""hoverlib.chapters.ch9: the scaling, the ride discomfort index, Chapter 8's designs on the craft, the fan."""

from __future__ import annotations

import math

import control
import matplotlib

matplotlib.use("Agg")

from pathlib import Path

import numpy as np
import pytest
from bad_input import NAN, UNSTABLE, Case, check
from matplotlib.figure import Figure

from hoverlib import ride, wiener
from hoverlib.chapters import ch9
from hoverlib.craft import sea
from hoverlib.thesis import data

INPUTS = ch9.Inputs.build()
_UNSTABLE = control.tf([1.0], [1.0, -1.0])  # a pole at s = +1


def _noise_level(inputs: ch9.Inputs) -> float:
    return math.sqrt(inputs.noise_power)


# --------------------------------------------------------------------------- the page's inputs


def test_the_page_has_its_own_design_inputs() -> None:
    """Chapter 9 reads Chapter 8's design problem from its own inputs, not from Chapter 8's page."""
    assert {"beaufort", "noise_power", "plant_model", "lam_design"} <= set(INPUTS.values())
    p = ch9.design_problem(INPUTS, 6)
    assert (p.plant_model, p.beaufort, p.noise_power, p.lam) == ("Eq 7.11", 6, 0.001, 0.01)
    noisy = INPUTS.replace(noise_power=0.01)
    assert ch9.ride_design(noisy, "Wiener", 4).C(1j) != ch9.ride_design(INPUTS, "Wiener", 4).C(1j)
    assert ch9.LEDGER.rebuild("ch9.eq9_3.D_i.b4.wiener", noisy) != ch9.LEDGER.rebuild("ch9.eq9_3.D_i.b4.wiener")


def test_the_page_rows_are_registered() -> None:
    assert set(ch9.LEDGER.registered_ids()) == set(ch9.LEDGER.ids())
    assert len(ch9.LEDGER.ids()) == 47


# --------------------------------------------------------------------------- Eq 9.3, the scaling


def test_ride_discomfort_index_does_not_depend_on_the_grid() -> None:
    """The corrected Eq 9.3 converges as the grid is refined; the printed form (root inside) does not."""

    def case(n: int) -> tuple[float, float]:
        f = np.geomspace(0.02, 10.0, n)
        s = ch9.sea_psd_hz(f, 2.0)
        g = ch9.full_scale_transmissibility(INPUTS, ch9.open_loop(), f)
        di = ride.ride_discomfort_index(f, g, s)
        integrand = ride.wk(f) ** 2 * g**2 * s
        sel = f >= 0.1
        printed = float(np.sum(np.sqrt(integrand[sel][:-1] * np.diff(f[sel]))))  # sum of [.. df]^(1/2)
        return di, printed

    (d1, p1), (d2, p2) = case(2000), case(8000)
    assert d2 == pytest.approx(d1, rel=1e-3)
    assert p2 / p1 == pytest.approx(2.0, rel=0.02)  # grows as sqrt(n): no limit


def test_sea_spectrum_convention_gives_the_significant_height() -> None:
    # A = 4.894 = 2 pi 0.0081 g^2: the printed Eq 8.15 is per hertz, and 4 sqrt(m0) = h_w
    for h in (1.1, 6.7, 15.5):
        assert ch9.significant_height(h) == pytest.approx(h, rel=2e-3)


def test_scaling_and_full_scale_heave_frequency() -> None:
    sc = ch9.scaling(INPUTS)
    assert 2.5 < sc.g_ratio < 3.5  # about 3 g from the hover balance
    assert ch9.LEDGER.rebuild("ch9.scaling.f_heave_full") == pytest.approx(26 / (2 * math.pi) * sc.frequency)
    heavier = INPUTS.replace(cushion_pressure_op_kpa=3.0)
    assert ch9.LEDGER.rebuild("ch9.scaling.g_model", heavier) == pytest.approx(1.5 * sc.g_model)


def test_di_reduced_by_the_controller_and_the_inputs_reach_it() -> None:
    t = ch9.di_table(INPUTS)
    assert list(t.columns) == ["h_w (m)", *ch9.DESIGNS]
    assert t.notna().all().all()
    assert (t["thesis controller (Eq 7.12)"] < t["no control (Eq 7.11)"]).all()
    base = ch9.LEDGER.rebuild("ch9.eq9_3.D_i.b4.off")
    assert ch9.LEDGER.rebuild("ch9.eq9_3.D_i.b4.off", INPUTS.replace(cushion_averaging=False)) > 3 * base
    assert ch9.LEDGER.rebuild("ch9.eq9_3.D_i.b4.off") == base


# --------------------------------------------------------------------------- the Chapter 8 designs on the craft


def test_every_design_is_a_stable_proper_controller() -> None:
    st = ch9.design_stability(INPUTS)
    assert len(st) == 2 * 8 + 2
    assert st["stable"].all() and (st["controller order"] == 6).all()
    assert (st["max Re(pole) (1/s)"] < 0).all()
    for method in ("Wiener", "LQG"):
        for b in (4, 11):
            d = ch9.ride_design(INPUTS, method, b)
            # the characteristic roots are poles of the whole interconnection of Fig 8.1 too
            full = wiener.loop(d.plant, sea.sea_filter(b), _noise_level(INPUTS), d.C).poles
            for p in d.poles:
                assert np.min(np.abs(full - p)) < 1e-6 * max(1.0, abs(p))


def test_wiener_column_by_an_independent_route() -> None:
    """D_i of the Wiener optimum from H of Appendix G and from the loop's sea channel, not from control.feedback."""
    b = 6
    plant = ch9.design_plant_full(INPUTS)
    np.testing.assert_allclose(  # the Eq 7.11 of the no-control column, Froude-scaled, at the defaults
        plant(2j), ride.scale_frequency(ch9.open_loop(), ch9.scaling(INPUTS).frequency)(2j), rtol=1e-12)
    D, m, lam = sea.sea_filter(b), _noise_level(INPUTS), INPUTS.lam_design
    des = wiener.design(plant, D, m, lam)
    f = ch9.sea_frequency_grid(INPUTS)
    s = 2j * np.pi * f
    heave_h = (1 - np.asarray(des.H(s))) * np.asarray(plant(s))  # Eq 8.4 per unit D v
    loop = wiener.loop(plant, D, m, des.C)
    heave_loop = np.asarray(loop.g_v(s)).reshape(-1) / np.asarray(D(s))
    np.testing.assert_allclose(heave_loop, heave_h, rtol=1e-6)
    g = (2 * np.pi * f) ** 2 * np.abs(heave_h) * ch9.cushion_average(f)
    hw = float(data.load_table_8_1().set_index("beaufort").loc[b, "wave_height_m"])
    di = ride.ride_discomfort_index(f, g, ch9.sea_psd_hz(f, hw), f_low=0.1)
    assert ch9.LEDGER.rebuild(f"ch9.eq9_3.D_i.b{b}.wiener") == pytest.approx(di, rel=1e-6)


def test_lqg_is_the_wiener_optimum() -> None:
    """For lam > 0 both routes give one optimum (§8.0): equal D_i in every sea, and equal controllers."""
    t = ch9.di_table(INPUTS)
    np.testing.assert_allclose(t["LQG"], t["Wiener optimum"], rtol=1e-6)
    w = np.logspace(-2, 2, 50)
    for b in (4, 9):
        a, c = (np.asarray(control.evalfr(ch9.ride_design(INPUTS, k, b).C, 1j * w)).reshape(-1)
                for k in ("Wiener", "LQG"))  # fmt: skip
        np.testing.assert_allclose(c, a, rtol=1e-5)


def test_the_full_scale_optimum_beats_the_thesis_controller_on_di() -> None:
    t = ch9.di_table(INPUTS)
    assert (t["Wiener optimum"] < 0.5 * t["thesis controller (Eq 7.12)"]).all()
    d = ch9.di_design_sea_table(INPUTS)
    b0 = INPUTS.beaufort
    own, fixed = d["Wiener optimum (own sea)"], d[f"Wiener, Beaufort-{b0} design"]
    assert fixed.loc[b0] == pytest.approx(own.loc[b0], rel=1e-12)
    assert (own <= fixed * (1 + 1e-9)).all()  # each sea's own optimum is at least as good on ride too, here
    assert (fixed < d["thesis controller (Eq 7.12)"]).all()
    # Chapter 8's design as posed (model-scale plant on the sea's time axis) hardly changes the ride
    posed = d[f"Wiener, Beaufort-{b0}, Chapter 8 as posed"]
    assert (posed > d["thesis controller (Eq 7.12)"]).all() and (posed < d["no control (Eq 7.11)"]).all()


def test_lam_design_reaches_the_wiener_rows() -> None:
    base = ch9.LEDGER.rebuild("ch9.eq9_3.D_i.b4.wiener")
    assert ch9.LEDGER.rebuild("ch9.eq9_3.D_i.b4.wiener", INPUTS.replace(lam_design=1.0)) > 1.5 * base
    assert ch9.LEDGER.rebuild("ch9.eq9_3.D_i.b4.wiener") == base


def test_noise_index_convention_and_size() -> None:
    d = ch9.ride_design(INPUTS, "Wiener", 4)
    f = np.geomspace(1e-4, 1e4, 40001)
    # a one-sided density of 2 per Hz for Eq G3's unit white noise: the mean square of the heave is ||H m||^2
    heave_ms = float(np.trapezoid(2 * np.abs(d.noise(2j * np.pi * f)) ** 2, f))
    assert heave_ms == pytest.approx(wiener.h2_norm2(d.noise), rel=1e-3)
    # the same index from the loop's noise channel and ride.weighted_rms
    fg = ch9.sea_frequency_grid(INPUTS)
    loop = wiener.loop(d.plant, sea.sea_filter(4), _noise_level(INPUTS), d.C)
    psd = 2 * (2 * np.pi * fg) ** 4 * np.abs(np.asarray(loop.g_n(2j * np.pi * fg)).reshape(-1)) ** 2
    assert ch9.noise_index(INPUTS, d) == pytest.approx(ride.weighted_rms(fg, psd, "vertical", f_low=0.1), rel=1e-9)
    # at Chapter 8's |M|^2 = 0.001 it dwarfs the sea-driven index, and grows with f_t (white acceleration)
    t = ch9.noise_table(INPUTS)
    assert (t["noise part"] > 100 * t["D_i, sea (Eq 9.3)"]).all()
    base = ch9.noise_index(INPUTS, d)
    wide = INPUTS.replace(f_t_hz=20.0)
    assert ch9.noise_index(wide, ch9.ride_design(wide, "Wiener", 4)) > 1.2 * base


def test_no_lambda_makes_the_optimum_beat_the_thesis_controller_with_its_noise() -> None:
    sw = ch9.lambda_sweep(INPUTS)
    assert np.all(np.diff(sw.sea) > 0) and np.all(np.diff(sw.noise) < 0)
    assert sw.sea[0] < sw.thesis < sw.no_control
    assert np.all(sw.combined > sw.thesis)
    better = sw.sea < sw.thesis  # where the optimum wins on D_i, its noise part is over 70 times the gain
    assert better[0] and np.all(sw.noise[better] > 70 * (sw.thesis - sw.sea[better]))
    assert sw.sea[-1] == pytest.approx(sw.no_control, rel=1e-2)  # control fades out at large lam


def test_the_lambda_sweep_is_the_page_at_each_lam_design() -> None:
    sw = ch9.lambda_sweep(INPUTS)
    i = list(ch9.LAMBDA_SWEEP).index(1.0)
    at = INPUTS.replace(lam_design=1.0)
    assert sw.sea[i] == ch9.di_design_sea_table(at).loc[INPUTS.beaufort, f"Wiener, Beaufort-{INPUTS.beaufort} design"]


def test_the_optimum_keeps_the_craft_level() -> None:
    """The optimum of Eq 8.2 (heave g) stops following the sea: the sea passes under the cushion."""
    r = ch9.relative_motion_table(INPUTS)
    assert (r["Wiener optimum"] > 0.9 * r["rms h_w"]).all()
    assert (r["no control (Eq 7.11)"] < 0.1 * r["rms h_w"]).all()
    assert (r["u / h_w, Wiener"] > 0.9).all()


# --------------------------------------------------------------------------- the optimum with the actuation lag


def test_the_froude_scaled_lag_is_the_thesis_controller_columns() -> None:
    """The thesis-controller column of D_i carries Eq 7.12's lag at the pole the lag module puts in the loop."""
    pole = ch9.lag_pole(INPUTS, "Froude-scaled")
    thesis = ride.scale_frequency(ch9.closed_loop(), ch9.scaling(INPUTS).frequency)
    assert np.min(np.abs(control.poles(thesis) + pole)) < 1e-9 * pole
    assert ch9.lag_pole(INPUTS, "unscaled") == 10.0
    heavier = INPUTS.replace(cushion_pressure_op_kpa=3.0)  # a stronger field: a slower full-scale lag
    assert ch9.lag_pole(heavier, "Froude-scaled") < pole


def test_lagged_loop_by_an_independent_route() -> None:
    """Stability, gain margin and D_i of the lagged Beaufort-4 optimum from control.feedback, not wiener.loop."""
    lagged = ch9.lagged_design(INPUTS, "Wiener", 4)
    d = ch9.ride_design(INPUTS, "Wiener", 4)
    lag = control.tf([lagged.pole], [1.0, lagged.pole])
    L = d.C * lag * d.plant
    gm = lagged.margins.gain_margin
    assert 1.5 < gm < 3.0
    for k, stable in ((0.99 * gm, True), (1.01 * gm, False), (0.5, True)):
        assert bool(np.all(control.poles(control.feedback(k * L, 1)).real < 0)) is stable
    f = ch9.sea_frequency_grid(INPUTS)
    h = np.asarray(d.plant(2j * np.pi * f)) / (1 + np.asarray(L(2j * np.pi * f)))
    g = (2 * np.pi * f) ** 2 * np.abs(h) * ch9.cushion_average(f)
    di = ride.ride_discomfort_index(f, g, ch9.sea_psd_hz(f, 1.1), f_low=0.1)
    assert ch9.LEDGER.rebuild("ch9.eq9_3.lag.D_i.b4.wiener") == pytest.approx(di, rel=1e-6)
    assert ch9.LEDGER.rebuild("ch9.eq9_3.lag.gain_margin.b4.wiener") == pytest.approx(gm)


def test_the_lag_reverses_the_ranking() -> None:
    """With Eq 7.12's own lag the optimum rides worse than no control; with a 10 rad/s lag it keeps its lead."""
    di = ch9.di_table(INPUTS)
    slow = ch9.LEDGER.rebuild("ch9.eq9_3.lag.D_i.b4.wiener")
    fast = ch9.LEDGER.rebuild("ch9.eq9_3.lag.D_i.b4.wiener_fast")
    assert slow > di.loc[4, "no control (Eq 7.11)"] > di.loc[4, "thesis controller (Eq 7.12)"]
    assert di.loc[4, "Wiener optimum"] < fast < di.loc[4, "thesis controller (Eq 7.12)"]
    stable = [ch9.lagged_design(INPUTS, "Wiener", b).stable for b in range(4, 12)]
    assert stable == [True] * 4 + [False] * 4
    assert ch9.LEDGER.rebuild("ch9.eq9_3.lag.unstable_count") == 4
    t = ch9.lag_di_table(INPUTS)
    assert (t.iloc[4:, 2] == "unstable").all()
    m = ch9.lag_margins_table(INPUTS)
    assert list(m["stable"]) == [True, True, True]
    assert m["stability margin"].iloc[1] < m["stability margin"].iloc[2] < m["stability margin"].iloc[0]
    # the lag filters the measurement noise, but it still outweighs the sea
    noise = ch9.LEDGER.rebuild("ch9.eq9_3.lag.noise.b4.wiener")
    assert 5 * slow < noise < ch9.LEDGER.rebuild("ch9.eq9_3.noise.b4.wiener")


def test_the_lagged_optimum_still_cuts_motion_sickness() -> None:
    msi = ch9.iso1997_msi_table(INPUTS)
    lagged = msi.iloc[:, 3]
    assert (lagged < 0.5 * msi["thesis controller (Eq 7.12)"]).all()
    assert (msi["Wiener optimum"] <= lagged * (1 + 1e-9)).all()


def test_the_allowed_exposures_name_their_levels() -> None:
    assert ch9.levels_used(0.3) == "16 min (unverified), 25 min (unverified)"
    assert ch9.levels_used(1.0) == "1 h (RAE TR 76011, to two figures)"
    assert ch9.levels_used(1 / 60) == "1 min (RAE TR 76011)"
    assert ch9.levels_used(math.inf) == "24 h (unverified)"
    t = ch9.exposure_table(INPUTS)
    assert t.loc[("model scale", ch9.CASES[1]), "rests on levels"].startswith("1 h (RAE TR 76011")
    lv = ch9.levels_table()
    assert (lv["checked by"] == "unverified").sum() == 7


def test_chain_example_equals_eq_9_3() -> None:
    ex = ch9.chain_example(INPUTS)
    np.testing.assert_allclose(ex["rms of φ_q (m/s²)"], ex["D_i, Eq 9.3 (m/s²)"], rtol=1e-9)


# --------------------------------------------------------------------------- the fan (§9.2.1)


def test_fan_asymmetry_supports_the_thesis() -> None:
    """§9.2.1: more capability to decrease than to increase P_c about 10-12 deg, at most heights."""
    assert ch9.fan_authority(INPUTS, "height")["dP_down / dP_up"] > 1
    assert ch9.fan_authority(INPUTS, "gap")["dP_down / dP_up"] > 1
    assert (ch9.fan_authority_by_height(INPUTS)["dP_down / dP_up"] > 1).all()
    move = ch9.operating_point_move(INPUTS, "height")
    assert move.loc[12.0, "fan speed for the same P_c (rpm)"] == pytest.approx(5200.0)


def test_fan_inputs_reach_the_curves() -> None:
    c = ch9.fan_curves(INPUTS.replace(fan_gap_cm=0.5, fan_h_n_cm=2.0))
    assert (c.gap_cm, c.h_n_cm) == (0.5, 2.0)
    assert not np.allclose(c.at_gap, ch9.fan_curves(INPUTS).at_gap)


def test_reynolds_number() -> None:
    assert ch9.reynolds_number(INPUTS) == pytest.approx(30.5 * 0.065 / 1.46e-5)
    assert ch9.reynolds_number(INPUTS.replace(nu_air_m2_s=1.5e-5)) == pytest.approx(30.5 * 0.065 / 1.5e-5)


# --------------------------------------------------------------------------- bad input


# more bad-input rows of the page's functions: tests/test_bad_input.py
@pytest.mark.parametrize(
    ("call", "exc", "match"),
    [
        (lambda: ch9.ride_design(INPUTS, "PID", 4), ValueError, r"method must be one of"),
        (lambda: ch9.ride_design(INPUTS, "Wiener", 4, "model scale"), ValueError, r"reading must be one of"),
        (lambda: ch9.ride_design(INPUTS, "LQG", 3), ValueError, r"Table 8.1's Beaufort numbers"),
        (lambda: ch9.design_cases(INPUTS, 12), ValueError, r"Table 8.1's Beaufort numbers"),
        (lambda: ch9.noise_index(INPUTS, ch9.ride_design(INPUTS, "Wiener", 4, "Chapter 8 as posed")), ValueError,
         r"no noise channel"),
        (lambda: ch9.transmissibility(INPUTS, ch9.open_loop(), [0.0, 1.0]), ValueError, r"finite and positive"),
        (lambda: ch9.transmissibility(INPUTS, ch9.open_loop(), [math.nan]), ValueError, r"finite and positive"),
        (lambda: ch9.transmissibility(INPUTS, np.array([1.0]), [1.0]), ValueError, r"SISO"),
        (lambda: ch9.transmissibility(INPUTS, control.tf([1.0], [1.0, 1.0], 0.1), [1.0]), ValueError,
         r"continuous-time"),
        (lambda: ch9.fan_curves(INPUTS).pc(25.0), ValueError, r"outside Table 5.1"),
        (lambda: ch9.fan_curves(INPUTS).pc(10.0, "speed"), ValueError, r"which must be"),
        (lambda: ch9.model("autopilot"), ValueError, r"unknown case"),
        (lambda: ch9.Inputs.build(beaufort_example=3), ValueError, r"outside its physical range"),
        (lambda: ch9.Inputs.build(lam=0.1), KeyError, r"unknown parameter 'lam'"),
        (lambda: ch9.compare(["ch8.eq8_17b.a"], INPUTS), KeyError, r"not rows of page 'ch9'"),
    ],
)
def test_bad_input(call, exc: type[BaseException], match: str) -> None:  # noqa: ANN001
    with pytest.raises(exc, match=match):
        call()


def test_a_what_if_reaches_the_page_rows_through_its_own_inputs() -> None:
    from hoverlib.book import whatif

    rows = whatif.compare("ch09_system_synthesis", noise_power=0.01)
    assert rows.loc["ch9.eq9_3.D_i.b4.wiener", "whatif_value"] != rows.loc["ch9.eq9_3.D_i.b4.wiener", "default_value"]
    assert rows.loc["ch9.eq9_3.D_i.b4.off", "whatif_value"] == rows.loc["ch9.eq9_3.D_i.b4.off", "default_value"]


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("rebuild.ch9.model.unknown", lambda p: ch9.model("on"), r"unknown case 'on'"),
    Case("rebuild.ch9.wave_run.unknown", lambda p: ch9.wave_run(ch9.Inputs.build(), "x"), r"unknown case 'x'"),
    Case(
        "rebuild.ch9.transfer_chain.unknown",
        lambda p: ch9.transfer_chain(ch9.Inputs.build(), "x"),
        r"unknown case 'x'",
    ),
    Case("rebuild.ch9.sea_psd_hz.zero", lambda p: ch9.sea_psd_hz([0.0], 1.0), r"f_hz must be finite and positive"),
    Case("rebuild.ch9.sea_psd_hz.zero_height", lambda p: ch9.sea_psd_hz([1.0], 0.0), r"h_w .* must be positive"),
    Case("rebuild.ch9.cushion_average.nan", lambda p: ch9.cushion_average([NAN]), r"f_hz must be finite and positive"),
    Case("rebuild.ch9.cushion_average.empty", lambda p: ch9.cushion_average([]), r"f_hz is empty"),
    Case(
        "rebuild.ch9.transmissibility.unstable",
        lambda p: ch9.transmissibility(ch9.Inputs.build(), UNSTABLE, [1.0]),
        r"sys_full is not stable",
    ),
    Case(
        "rebuild.ch9.transmissibility.not_a_system",
        lambda p: ch9.transmissibility(ch9.Inputs.build(), "G", [1.0]),
        r"sys_full must be a SISO control.TransferFunction",
    ),
    Case(
        "rebuild.ch9.full_scale_transmissibility.negative_frequency",
        lambda p: ch9.full_scale_transmissibility(ch9.Inputs.build(), ch9.open_loop(), [-1.0]),
        r"f_hz must be finite and positive",
    ),
    Case("rebuild.ch9.page_table.not_a_frame", lambda p: ch9.page_table([1.0]), r"df must be a pandas DataFrame"),
    Case(
        "rebuild.ch9.Fig91.plot_view",
        lambda p: ch9.fig_9_1(ch9.Inputs.build()).plot("x"),
        r"view must be 'model' or 'full'",
    ),
    Case(
        "rebuild.ch9.draw_design_loop.part",
        lambda p: ch9.draw_design_loop(Figure().add_subplot(), "c"),
        r"part must be one of \('a', 'b'\)",
    ),
    Case(
        "rebuild.ch9.ride_design.method",
        lambda p: ch9.ride_design(ch9.Inputs.build(), "H2", 4),
        r"method must be one of",
    ),
    Case(
        "rebuild.ch9.ride_design.reading",
        lambda p: ch9.ride_design(ch9.Inputs.build(), "Wiener", 4, "half scale"),
        r"reading must be one of",
    ),
    Case(
        "rebuild.ch9.ride_design.beaufort_12",
        lambda p: ch9.ride_design(ch9.Inputs.build(), "Wiener", 12),
        r"Table 8.1's Beaufort numbers",
    ),
    Case(
        "rebuild.ch9.design_cases.beaufort_3",
        lambda p: ch9.design_cases(ch9.Inputs.build(), 3),
        r"Table 8.1's Beaufort numbers",
    ),
    Case(
        "rebuild.ch9.noise_index.as_posed",
        lambda p: ch9.noise_index(
            ch9.Inputs.build(), ch9.ride_design(ch9.Inputs.build(), "Wiener", 4, "Chapter 8 as posed")
        ),
        r"no noise channel",
    ),
    Case(
        "rebuild.ch9.noise_index.not_a_design",
        lambda p: ch9.noise_index(ch9.Inputs.build(), "d"),
        r"design must be a RideDesign",
    ),
    Case(
        "rebuild.ch9.lag_pole.reading",
        lambda p: ch9.lag_pole(ch9.Inputs.build(), "half"),
        r"reading must be one of \('Froude-scaled', 'unscaled'\)",
    ),
    Case(
        "rebuild.ch9.lagged_design.method",
        lambda p: ch9.lagged_design(ch9.Inputs.build(), "PID", 4),
        r"method must be one of",
    ),
    Case(
        "rebuild.ch9.FanCurves.pc_which",
        lambda p: ch9.fan_curves(ch9.Inputs.build()).pc(10.0, "x"),
        r"which must be 'height' or 'gap'",
    ),
    Case(
        "rebuild.ch9.FanCurves.pc_outside",
        lambda p: ch9.fan_curves(ch9.Inputs.build()).pc(25.0),
        r"alpha outside Table 5.1",
    ),
    Case(
        "rebuild.ch9.FanCurves.pc_nan",
        lambda p: ch9.fan_curves(ch9.Inputs.build()).pc(NAN),
        r"alpha must be finite blade angles",
    ),
    Case(
        "rebuild.ch9.fan_authority.zero_step",
        lambda p: ch9.fan_authority(ch9.Inputs.build(), "height", 12.0, 0.0),
        r"delta must be a positive, finite blade-angle step",
    ),
    Case(
        "rebuild.ch9.fan_authority.nan_operating_point",
        lambda p: ch9.fan_authority(ch9.Inputs.build(), "height", NAN, 5.0),
        r"alpha_op must be a finite blade angle",
    ),
    Case(
        "rebuild.ch9.operating_point_move.which",
        lambda p: ch9.operating_point_move(ch9.Inputs.build(), "x"),
        r"which must be 'height'",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
