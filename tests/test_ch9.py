"""hoverlib.chapters.ch9: the Chapter 9 designs, the ride index of Eq 9.3 at full scale, the fan."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

from hoverlib import ride, wiener
from hoverlib.chapters import ch8, ch9
from hoverlib.craft import sea
from hoverlib.thesis import data
from hoverlib.thesis import parameters as P


def test_ride_discomfort_index_does_not_depend_on_the_grid() -> None:
    """The corrected Eq 9.3 converges as the grid is refined; the printed form (root inside) does not."""
    def case(n: int) -> tuple[float, float]:
        f = np.geomspace(0.02, 10.0, n)
        s = ch9.sea_psd_hz(f, 2.0)
        g = ch9.full_scale_transmissibility(ch9.open_loop(), f)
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
    sc = ch9.scaling()
    assert 2.5 < sc.g_ratio < 3.5  # about 3 g from the hover balance
    assert replication_value("ch9.scaling.f_heave_full") == pytest.approx(26 / (2 * math.pi) * sc.frequency)


def replication_value(row_id: str) -> float:
    from hoverlib.book import replication

    return replication.rebuild(row_id)


def test_di_reduced_by_the_controller_and_override_reaches_it() -> None:
    t = ch9.di_table()
    assert list(t.columns) == ["h_w (m)", *ch9.DESIGNS]
    assert t.notna().all().all()
    assert (t["thesis controller (Eq 7.12)"] < t["no control (Eq 7.11)"]).all()
    base = replication_value("ch9.eq9_3.D_i.b4.off")
    with P.override(cushion_averaging=False):
        assert replication_value("ch9.eq9_3.D_i.b4.off") > 3 * base
    assert replication_value("ch9.eq9_3.D_i.b4.off") == base


def test_every_design_is_a_stable_proper_controller() -> None:
    st = ch9.design_stability()
    assert len(st) == 2 * 8 + 2
    assert st["stable"].all() and (st["controller order"] == 6).all()
    assert (st["max Re(pole) (1/s)"] < 0).all()
    for method in ("Wiener", "LQG"):
        for b in (4, 11):
            d = ch9.ride_design(method, b)
            # the characteristic roots are poles of the whole interconnection of Fig 8.1 too
            full = wiener.loop(d.plant, sea.sea_filter(b), ch8.noise_level(), d.C).poles
            for p in d.poles:
                assert np.min(np.abs(full - p)) < 1e-6 * max(1.0, abs(p))


def test_wiener_column_by_an_independent_route() -> None:
    """D_i of the Wiener optimum from H of Appendix G and from the loop's sea channel, not from control.feedback."""
    b = 6
    plant = ch9.design_plant_full()
    np.testing.assert_allclose(  # the Eq 7.11 of the no-control column, Froude-scaled, at the defaults
        plant(2j), ride.scale_frequency(ch9.open_loop(), ch9.scaling().frequency)(2j), rtol=1e-12)
    D, m, lam = sea.sea_filter(b), ch8.noise_level(), float(P.get("lam_design"))
    des = wiener.design(plant, D, m, lam)
    f = ch9.sea_frequency_grid()
    s = 2j * np.pi * f
    heave_h = (1 - np.asarray(des.H(s))) * np.asarray(plant(s))  # Eq 8.4 per unit D v
    loop = wiener.loop(plant, D, m, des.C)
    heave_loop = np.asarray(loop.g_v(s)).reshape(-1) / np.asarray(D(s))
    np.testing.assert_allclose(heave_loop, heave_h, rtol=1e-6)
    g = (2 * np.pi * f) ** 2 * np.abs(heave_h) * ch9.cushion_average(f)
    hw = float(data.load_table_8_1().set_index("beaufort").loc[b, "wave_height_m"])
    di = ride.ride_discomfort_index(f, g, ch9.sea_psd_hz(f, hw), f_low=0.1)
    assert replication_value(f"ch9.eq9_3.D_i.b{b}.wiener") == pytest.approx(di, rel=1e-6)


def test_lqg_is_the_wiener_optimum() -> None:
    """For lam > 0 both routes give one optimum (§8.0): equal D_i in every sea, and equal controllers."""
    t = ch9.di_table()
    np.testing.assert_allclose(t["LQG"], t["Wiener optimum"], rtol=1e-6)
    w = np.logspace(-2, 2, 50)
    for b in (4, 9):
        a, c = (np.asarray(control.evalfr(ch9.ride_design(k, b).C, 1j * w)).reshape(-1) for k in ("Wiener", "LQG"))
        np.testing.assert_allclose(c, a, rtol=1e-5)


def test_the_full_scale_optimum_beats_the_thesis_controller_on_di() -> None:
    t = ch9.di_table()
    assert (t["Wiener optimum"] < 0.5 * t["thesis controller (Eq 7.12)"]).all()
    d = ch9.di_design_sea_table()
    b0 = int(P.get("beaufort"))
    own, fixed = d["Wiener optimum (own sea)"], d[f"Wiener, Beaufort-{b0} design"]
    assert fixed.loc[b0] == pytest.approx(own.loc[b0], rel=1e-12)
    assert (own <= fixed * (1 + 1e-9)).all()  # each sea's own optimum is at least as good on ride too, here
    assert (fixed < d["thesis controller (Eq 7.12)"]).all()
    # Chapter 8's design as posed (model-scale plant on the sea's time axis) hardly changes the ride
    posed = d[f"Wiener, Beaufort-{b0}, Chapter 8 as posed"]
    assert (posed > d["thesis controller (Eq 7.12)"]).all() and (posed < d["no control (Eq 7.11)"]).all()


def test_lam_design_reaches_the_wiener_rows() -> None:
    base = replication_value("ch9.eq9_3.D_i.b4.wiener")
    with P.override(lam_design=1.0):
        assert replication_value("ch9.eq9_3.D_i.b4.wiener") > 1.5 * base
    assert replication_value("ch9.eq9_3.D_i.b4.wiener") == base


def test_noise_index_convention_and_size() -> None:
    d = ch9.ride_design("Wiener", 4)
    f = np.geomspace(1e-4, 1e4, 40001)
    # a one-sided density of 2 per Hz for Eq G3's unit white noise: the mean square of the heave is ||H m||^2
    heave_ms = float(np.trapezoid(2 * np.abs(d.noise(2j * np.pi * f)) ** 2, f))
    assert heave_ms == pytest.approx(wiener.h2_norm2(d.noise), rel=1e-3)
    # the same index from the loop's noise channel and ride.weighted_rms
    fg = ch9.sea_frequency_grid()
    loop = wiener.loop(d.plant, sea.sea_filter(4), ch8.noise_level(), d.C)
    psd = 2 * (2 * np.pi * fg) ** 4 * np.abs(np.asarray(loop.g_n(2j * np.pi * fg)).reshape(-1)) ** 2
    assert ch9.noise_index(d) == pytest.approx(ride.weighted_rms(fg, psd, "vertical", f_low=0.1), rel=1e-9)
    # at Chapter 8's |M|^2 = 0.001 it dwarfs the sea-driven index, and grows with f_t (white acceleration)
    t = ch9.noise_table()
    assert (t["noise part"] > 100 * t["D_i, sea (Eq 9.3)"]).all()
    base = ch9.noise_index(d)
    with P.override(f_t_hz=20.0):
        assert ch9.noise_index(ch9.ride_design("Wiener", 4)) > 1.2 * base


def test_no_lambda_makes_the_optimum_beat_the_thesis_controller_with_its_noise() -> None:
    sw = ch9.lambda_sweep()
    assert np.all(np.diff(sw.sea) > 0) and np.all(np.diff(sw.noise) < 0)
    assert sw.sea[0] < sw.thesis < sw.no_control
    assert np.all(sw.combined > sw.thesis)
    better = sw.sea < sw.thesis  # where the optimum wins on D_i, its noise part is over 70 times the gain
    assert better[0] and np.all(sw.noise[better] > 70 * (sw.thesis - sw.sea[better]))
    assert sw.sea[-1] == pytest.approx(sw.no_control, rel=1e-2)  # control fades out at large lam


def test_the_optimum_keeps_the_craft_level() -> None:
    """The optimum of Eq 8.2 (heave g) stops following the sea: the sea passes under the cushion."""
    r = ch9.relative_motion_table()
    assert (r["Wiener optimum"] > 0.9 * r["rms h_w"]).all()
    assert (r["no control (Eq 7.11)"] < 0.1 * r["rms h_w"]).all()
    assert (r["u / h_w, Wiener"] > 0.9).all()


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: ch9.ride_design("PID", 4), "method must be one of"),
        (lambda: ch9.ride_design("Wiener", 4, "model scale"), "reading must be one of"),
        (lambda: ch9.ride_design("LQG", 3), "Table 8.1's Beaufort numbers"),
        (lambda: ch9.design_cases(12), "Table 8.1's Beaufort numbers"),
        (lambda: ch9.noise_index(ch9.ride_design("Wiener", 4, "Chapter 8 as posed")), "no noise channel"),
        (lambda: ch9.transmissibility(ch9.open_loop(), [0.0, 1.0]), "finite and positive"),
        (lambda: ch9.transmissibility(ch9.open_loop(), [np.nan]), "finite and positive"),
        (lambda: ch9.transmissibility(np.array([1.0]), [1.0]), "SISO"),
        (lambda: ch9.transmissibility(control.tf([1.0], [1.0, 1.0], 0.1), [1.0]), "continuous-time"),
    ],
)
def test_design_bad_input(call, match) -> None:  # noqa: ANN001
    with pytest.raises(ValueError, match=match):
        call()


def test_chain_example_equals_eq_9_3() -> None:
    ex = ch9.chain_example()
    np.testing.assert_allclose(ex["rms of φ_q (m/s²)"], ex["D_i, Eq 9.3 (m/s²)"], rtol=1e-9)


def test_fan_asymmetry_supports_the_thesis() -> None:
    """§9.2.1: more capability to decrease than to increase P_c about 10-12 deg, at most heights."""
    assert ch9.fan_authority("height")["dP_down / dP_up"] > 1
    assert ch9.fan_authority("gap")["dP_down / dP_up"] > 1
    assert (ch9.fan_authority_by_height()["dP_down / dP_up"] > 1).all()
    move = ch9.operating_point_move("height")
    assert move.loc[12.0, "fan speed for the same P_c (rpm)"] == pytest.approx(5200.0)


def test_fan_bad_input() -> None:
    c = ch9.fan_curves()
    with pytest.raises(ValueError, match="outside Table 5.1"):
        c.pc(25.0)
    with pytest.raises(ValueError, match="which must be"):
        c.pc(10.0, "speed")
    with pytest.raises(ValueError, match="unknown case"):
        ch9.model("autopilot")


def test_reynolds_number() -> None:
    assert ch9.reynolds_number() == pytest.approx(30.5 * 0.065 / 1.46e-5)
