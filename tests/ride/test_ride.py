"""hoverlib.ride: ISO 2631 (1974, 1997), the weightings, one-third octaves, Eqs 9.1-9.3, Froude scaling."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import control
import numpy as np
import pytest

from hoverlib import ride, tables

DATA = Path(__file__).resolve().parents[2] / "data"


def test_fdp_levels_and_shape() -> None:
    levels = ride.load_iso2631_1974_levels()
    assert list(levels["exposure"]) == ["24 h", "16 h", "8 h", "4 h", "2.5 h", "1 h", "25 min", "16 min", "1 min"]
    for _, r in levels.iterrows():
        flat = ride.iso2631_1974_fdp([4.0, 5.0, 6.3, 8.0], r.exposure_h)
        np.testing.assert_allclose(flat, r.a_flat_m_s2, rtol=1e-12)
        # 3 dB/octave below 4 Hz (a ~ f^-1/2), 6 dB/octave above 8 Hz (a ~ f)
        np.testing.assert_allclose(ride.iso2631_1974_fdp(1.0, r.exposure_h), 2 * r.a_flat_m_s2, rtol=1e-12)
        np.testing.assert_allclose(ride.iso2631_1974_fdp(80.0, r.exposure_h), 10 * r.a_flat_m_s2, rtol=1e-12)
        np.testing.assert_allclose(ride.iso2631_1974_fdp(16.0, r.exposure_h), 2 * r.a_flat_m_s2, rtol=1e-12)


def test_fdp_interpolates_log_log_between_exposures() -> None:
    # halfway in log T between 8 h and 4 h the level is the geometric mean of the two levels
    t = math.sqrt(8.0 * 4.0)
    assert float(ride.iso2631_1974_fdp(6.3, t)) == pytest.approx(math.sqrt(0.315 * 0.53), rel=1e-12)
    # and it is monotone in exposure
    ts = np.geomspace(1 / 60, 24, 200)
    assert np.all(np.diff(ride.iso2631_1974_fdp(2.0, ts)) < 0)


def test_exposure_limit_and_reduced_comfort() -> None:
    f = np.array([1.0, 3.15, 6.3, 31.5, 80.0])
    fdp = ride.iso2631_1974_fdp(f, 2.5)
    np.testing.assert_allclose(ride.iso2631_1974_exposure_limit(f, 2.5), 2 * fdp)
    np.testing.assert_allclose(ride.iso2631_1974_reduced_comfort(f, 2.5), fdp / 3.15)


def test_fdp_broadcasts() -> None:
    out = ride.iso2631_1974_fdp(np.array([[1.0], [8.0]]), np.array([24.0, 8.0, 1.0]))
    assert out.shape == (2, 3)


@pytest.mark.parametrize(
    ("f", "t", "match"),
    [
        (0.8, 8.0, "outside the ISO 2631:1974 curves"),
        (90.0, 8.0, "outside the ISO 2631:1974 curves"),
        (4.0, 30.0, "outside the ISO 2631:1974 exposure"),
        (4.0, 0.5 / 60, "outside the ISO 2631:1974 exposure"),
        (float("nan"), 8.0, "NaN"),
        (4.0, float("inf"), "NaN or inf"),
        (-1.0, 8.0, "positive"),
        ("abc", 8.0, "numeric"),
        ([], 8.0, "empty"),
    ],
)
def test_fdp_bad_input(f, t, match) -> None:  # noqa: ANN001
    with pytest.raises(ValueError, match=match):
        ride.iso2631_1974_fdp(f, t)


def test_allowable_exposure_inverts_the_boundary() -> None:
    f = np.array([1.0, 2.5, 5.0, 20.0])
    for t in (24.0, 10.0, 2.5, 0.7, 1 / 60 * 1.0001):
        a = ride.iso2631_1974_fdp(f, t) * np.array([1.0, 0.5, 0.9, 0.2])
        res = ride.allowable_exposure_1974(f, a)
        assert res.hours == pytest.approx(t, rel=1e-9)
        assert res.limiting_f_hz == 1.0
    res = ride.allowable_exposure_1974(f, ride.iso2631_1974_exposure_limit(f, 4.0), boundary="exposure limit")
    assert res.hours == pytest.approx(4.0, rel=1e-9)


def test_allowable_exposure_range_flags_and_excluded_bands() -> None:
    above = ride.allowable_exposure_1974([2.0], [0.01])
    assert above.above_range and above.hours == 24.0 and str(above) == "> 24 h"
    below = ride.allowable_exposure_1974([2.0], [50.0])
    assert below.below_range and str(below) == "< 1 min"
    rep = ride.allowable_exposure_1974([0.5, 2.0], [10.0, 0.2], outside="report")
    assert rep.excluded_f_hz == (0.5,)
    assert not rep.below_range  # the 0.5 Hz band is listed, not assessed


@pytest.mark.parametrize(
    ("kw", "match"),
    [
        (dict(f_hz=[1.0, 2.0], a_rms_m_s2=[0.1]), "bands"),
        (dict(f_hz=[2.0], a_rms_m_s2=[-0.1]), "negative"),
        (dict(f_hz=[0.5], a_rms_m_s2=[0.1]), "outside the 1974 curves"),
        (dict(f_hz=[2.0], a_rms_m_s2=[0.1], boundary="health"), "boundary must be"),
        (dict(f_hz=[2.0], a_rms_m_s2=[0.1], outside="drop"), "outside must be"),
        (dict(f_hz=[0.0], a_rms_m_s2=[0.1]), "positive"),
        (dict(f_hz=[2.0], a_rms_m_s2=[float("nan")]), "NaN"),
    ],
)
def test_allowable_exposure_bad_input(kw, match) -> None:  # noqa: ANN001
    with pytest.raises(ValueError, match=match):
        ride.allowable_exposure_1974(**kw)


def _printed_factors() -> list[tuple[str, float, str]]:
    with (DATA / "iso2631_1997_weighting_factors.csv").open(newline="") as fh:
        return [(r["weighting"], float(r["f_hz"]), r["factor_x1000"]) for r in csv.DictReader(fh)]


def _half_unit(printed: str) -> float:
    return 0.5 * 10.0 ** (-tables.printed_decimals(printed))


@pytest.mark.parametrize(("name", "func"), [("Wk", ride.wk), ("Wf", ride.wf)])
def test_weighting_reproduces_the_standards_table(name: str, func) -> None:  # noqa: ANN001
    """Annex A's filter at the nominal band frequencies gives every printed factor of Table 3 within rounding."""
    rows = [(f, p) for w, f, p in _printed_factors() if w == name]
    assert len(rows) == {"Wk": 37, "Wf": 24}[name]
    f = np.array([r[0] for r in rows])
    got = 1000 * func(f)
    beyond_half = []
    for (fi, printed), g in zip(rows, got, strict=True):
        err = abs(g - float(printed))
        # within one unit of the last printed digit everywhere ...
        assert err <= 2 * _half_unit(printed), f"{name} at {fi:g} Hz: Annex A gives {g:.4g}, Table 3 prints {printed}"
        if err > _half_unit(printed):
            beyond_half.append(fi)
    # ... and within half a unit (plain rounding) at all but W_k's 1.25 Hz (484.5 for 484) and 16 Hz (768.7 for 768)
    assert beyond_half == {"Wk": [1.25, 16.0], "Wf": []}[name]


def test_weighting_tf_matches_magnitude_and_is_stable() -> None:
    f = np.geomspace(0.01, 500, 300)
    for tf, mag in ((ride.wk_tf(), ride.wk), (ride.wf_tf(), ride.wf), (ride.wd_tf(), ride.wd)):
        assert isinstance(tf, control.TransferFunction)
        np.testing.assert_allclose(np.abs(tf(2j * np.pi * f)), mag(f), rtol=1e-9)
        assert np.all(np.real(tf.poles()) < 0)
        num, den = np.squeeze(tf.num[0][0]), np.squeeze(tf.den[0][0])
        assert len(np.trim_zeros(num, "f")) <= len(den)


def test_wk_shape() -> None:
    # about 0.5 between 1 and 2 Hz, about 1 at 5-8 Hz (the upward step of 6 dB), falling above 12.5 Hz
    assert 0.47 < float(ride.wk(1.0)) < 0.5
    assert 1.0 < float(ride.wk(6.3)) < 1.06
    assert float(ride.wk(50.0)) < 0.3


@pytest.mark.parametrize("func", [ride.wk, ride.wf, ride.wd])
@pytest.mark.parametrize(
    ("f", "match"), [(0.0, "positive"), (-2.0, "positive"), (float("nan"), "NaN"), ("x", "numeric")]
)
def test_weighting_bad_input(func, f, match) -> None:  # noqa: ANN001
    with pytest.raises(ValueError, match=match):
        func(f)


def test_unknown_weighting_name() -> None:
    with pytest.raises(ValueError, match="unknown weighting"):
        ride.weighting("Wq")


def test_third_octave_spectrum_of_a_sinusoid() -> None:
    dt = 1e-3
    t = np.arange(0, 20.0, dt)
    a = 2.0 * np.sin(2 * np.pi * 5.0 * t)  # in the 5 Hz band, 100 whole periods
    spec = ride.third_octave_spectrum(t, a, f_min_hz=0.5, f_max_hz=50.0)
    i = int(np.argmax(spec.rms))
    assert spec.bands["nominal_hz"].iloc[i] == 5.0
    # the record is a sinusoid seen through a 20 s rectangular window: about 1 % of its mean square
    # leaks into the sidelobes outside the band
    assert spec.rms[i] == pytest.approx(2.0 / math.sqrt(2), rel=1e-2)
    assert math.sqrt(np.sum(spec.rms**2)) == pytest.approx(spec.total_rms, rel=2e-3)


@pytest.mark.parametrize(
    ("t", "a", "match"),
    [
        (np.array([0.0, 0.1, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]), np.zeros(8), "uniformly"),
        (np.arange(8) * 0.01, np.zeros(7), "one length"),
        (np.arange(4) * 0.01, np.zeros(4), "at least 8"),
        (np.arange(100) * 0.01, np.full(100, np.nan), "NaN"),
    ],
)
def test_third_octave_spectrum_bad_input(t, a, match) -> None:  # noqa: ANN001
    with pytest.raises(ValueError, match=match):
        ride.third_octave_spectrum(t, a, f_min_hz=1.0, f_max_hz=10.0)


def test_third_octave_spectrum_above_nyquist() -> None:
    with pytest.raises(ValueError, match="Nyquist"):
        ride.third_octave_spectrum(np.arange(100) * 0.01, np.zeros(100), f_min_hz=1.0, f_max_hz=80.0)


def test_dose_values_of_a_sinusoid_and_gaussian_noise() -> None:
    amp, dur = 1.5, 100.0
    t = np.linspace(0, dur, 200001)
    a = amp * np.sin(2 * np.pi * 0.3 * t)
    assert ride.vdv(t, a) == pytest.approx((3 / 8 * amp**4 * dur) ** 0.25, rel=1e-6)
    assert ride.msdv(t, a) == pytest.approx(amp * math.sqrt(dur / 2), rel=1e-6)
    rng = np.random.default_rng(9)
    x = rng.normal(0.0, 0.7, 400000)
    tt = np.arange(x.size) * 0.01
    assert ride.vdv(tt, x) == pytest.approx(ride.vdv_gaussian(0.7, tt[-1]), rel=0.02)
    assert ride.msdv_stationary(0.7, 100.0) == pytest.approx(7.0)
    assert ride.motion_sickness_incidence(30.0) == pytest.approx(10.0)


def test_comfort_reactions_overlap_as_printed() -> None:
    assert ride.comfort_reactions(0.1) == ("not uncomfortable",)
    assert ride.comfort_reactions(0.55) == ("a little uncomfortable", "fairly uncomfortable")
    assert ride.comfort_reactions(5.0) == ("extremely uncomfortable",)


@pytest.mark.parametrize(
    ("func", "args"),
    [
        (ride.vdv_gaussian, (-1.0, 10.0)),
        (ride.vdv_gaussian, (1.0, 0.0)),
        (ride.msdv_stationary, (float("nan"), 10.0)),
        (ride.motion_sickness_incidence, (-1.0,)),
        (ride.comfort_reactions, (float("inf"),)),
        (ride.vdv, ([0.0, 0.0], [1.0, 1.0])),
        (ride.msdv, ([0.0, 1.0], [1.0])),
    ],
)
def test_dose_bad_input(func, args) -> None:  # noqa: ANN001
    with pytest.raises(ValueError):
        func(*args)


def test_ride_discomfort_index_of_a_flat_spectrum() -> None:
    f = np.linspace(0.05, 5.0, 400)
    di = ride.ride_discomfort_index(f, np.full(f.size, 2.0), np.full(f.size, 0.01), weighting="none", f_t=4.0)
    assert di == pytest.approx(math.sqrt(4.0 * 0.01 * (4.0 - 0.1)), rel=1e-12)


def _bad(**kw):  # noqa: ANN202
    f = np.linspace(0.1, 2.0, 20)
    args = dict(f_hz=f, transmissibility=np.ones(20), sea_psd=np.ones(20))
    args.update(kw)
    return args


@pytest.mark.parametrize(
    ("kw", "match"),
    [
        (_bad(transmissibility=np.ones(19)), "grids must match"),
        (_bad(sea_psd=np.ones(21)), "grids must match"),
        (_bad(sea_psd=-np.ones(20)), "must not be negative"),
        (_bad(transmissibility=-np.ones(20)), "must not be negative"),
        (_bad(f_hz=np.linspace(2.0, 0.1, 20)), "strictly increasing"),
        (_bad(f_hz=np.r_[np.linspace(0.1, 1, 10), np.linspace(1, 2, 10)]), "strictly increasing"),
        (_bad(f_hz=np.linspace(0.0, 2.0, 20), f_low=0.5), "positive"),
        (_bad(f_low=0.05), "inside the frequency grid"),
        (_bad(f_t=3.0), "inside the frequency grid"),
        (_bad(f_t=0.1), "inside the frequency grid"),
        (_bad(sea_psd=np.full(20, np.nan)), "NaN"),
        (_bad(weighting="W_q"), "unknown weighting"),
        (_bad(weighting=np.ones(3)), "shape"),
        (_bad(weighting=lambda f: -f), "negative"),
    ],
)
def test_ride_discomfort_index_bad_input(kw, match) -> None:  # noqa: ANN001
    with pytest.raises(ValueError, match=match):
        ride.ride_discomfort_index(kw.pop("f_hz"), kw.pop("transmissibility"), kw.pop("sea_psd"), **kw)


def test_weighted_rms_named_and_callable_agree() -> None:
    f = np.geomspace(0.1, 50, 500)
    s = np.full(f.size, 0.02)
    assert ride.weighted_rms(f, s, "vertical") == pytest.approx(ride.weighted_rms(f, s, ride.wk))
    assert ride.weighted_rms(f, s, "none") == pytest.approx(math.sqrt(0.02 * (50 - 0.1)), rel=1e-9)
    with pytest.raises(ValueError, match="inside the grid"):
        ride.weighted_rms(f, s, "none", f_low=0.01)


def test_scale_frequency_and_chain() -> None:
    g = control.tf([676.0], [1.0, 10.92, 676.0])
    k = 0.25
    gk = ride.scale_frequency(g, k)
    w = np.array([1.0, 3.0, 26.0])
    np.testing.assert_allclose(gk(1j * k * w), g(1j * w), rtol=1e-12)
    chain = ride.TransferChain([("G", g), ("two", lambda f: np.full(np.shape(f), 2.0))])
    np.testing.assert_allclose(chain.magnitude([1.0]), 2 * np.abs(g(2j * np.pi)))
    np.testing.assert_allclose(chain.response_psd([1.0, 2.0], [1.0, 1.0]), chain.magnitude([1.0, 2.0]) ** 2)
    with pytest.raises(ValueError, match="modulus functions"):
        chain.total()
    assert ride.TransferChain([("a", g), ("b", g)]).total().poles().size == 4


@pytest.mark.parametrize(
    ("blocks", "match"),
    [([], "at least one block"), ([("x", 3.0)], "TransferFunction or a callable")],
)
def test_chain_bad_blocks(blocks, match) -> None:  # noqa: ANN001
    with pytest.raises(ValueError, match=match):
        ride.TransferChain(blocks)


def test_froude_scaling() -> None:
    s = ride.FroudeScaling.from_lift_balance(0.19, 2.0, 1.039, 69.4)
    assert s.g_model == pytest.approx(2000 * 1.039 / 69.4)
    assert s.time * s.frequency == pytest.approx(1.0)
    assert s.acceleration == pytest.approx(9.80665 / s.g_model)
    assert s.velocity == pytest.approx(s.length / s.time)  # V = L/t
    one_g = ride.FroudeScaling(0.19, 9.80665)
    assert one_g.frequency == pytest.approx(math.sqrt(0.19))
    with pytest.raises(ValueError, match="positive"):
        ride.FroudeScaling(0.0, 9.8)
    with pytest.raises(ValueError, match="positive"):
        ride.FroudeScaling.from_lift_balance(0.19, -2.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="positive"):
        ride.scale_frequency(control.tf([1.0], [1.0, 1.0]), 0.0)


def _copy_with(tmp_path: Path, name: str, old: str, new: str) -> Path:
    text = (DATA / name).read_text(encoding="utf-8")
    assert old in text
    p = tmp_path / name
    p.write_text(text.replace(old, new, 1), encoding="utf-8")
    return p


@pytest.mark.parametrize(
    ("name", "loader", "old", "new", "match"),
    [
        ("iso2631_1974_fdp_levels.csv", ride.load_iso2631_1974_levels, "8 h,8,0.315", "8 h,8,-0.315", "greater than 0"),
        ("iso2631_1974_fdp_levels.csv", ride.load_iso2631_1974_levels, "4 h,4,0.53", "4 h,4,0.2", "does not increase"),
        ("iso2631_1974_fdp_levels.csv", ride.load_iso2631_1974_levels, "16 h,16", "16 h,4", "does not decrease"),
        ("iso2631_1997_weighting_parameters.csv", ride.load_iso2631_1997_parameters, ",0.63,2.37", ",x,2.37",
         "not a number"),
        ("iso2631_1997_weighting_factors.csv", ride.load_iso2631_1997_factors, "Wk,-9,0.125", "Wk,-10,0.125",
         "duplicate key"),
        ("iso2631_1997_comfort.csv", ride.load_iso2631_1997_comfort, "uncomfortable,0.8,1.6",
         "uncomfortable,0.8,nan", "not a number"),
    ],
)
def test_iso_files_bad_cells(tmp_path: Path, name, loader, old, new, match) -> None:  # noqa: ANN001
    p = _copy_with(tmp_path, name, old, new)
    with pytest.raises(tables.DataValidationError, match=match):
        loader(p)


# --------------------------------------------------------------------------- ride from a spectral density


def test_third_octave_from_psd_integrates_each_band() -> None:
    f = np.linspace(0.5, 20.0, 8000)
    S = 0.01 * (1 + f / 5)  # (m/s^2)^2/Hz
    s = ride.third_octave_from_psd(f, S, f_min_hz=1.0, f_max_hz=10.0)
    lo, hi = s.bands["lower_hz"].to_numpy(), s.bands["upper_hz"].to_numpy()
    exact = 0.01 * ((hi - lo) + (hi**2 - lo**2) / 10)  # integral of the straight line over each band
    np.testing.assert_allclose(s.rms**2, exact, rtol=1e-10)
    assert math.isnan(s.duration_s)
    assert s.total_rms == pytest.approx(math.sqrt(0.01 * (19.5 + (20.0**2 - 0.5**2) / 10)), rel=1e-12)


def test_third_octave_of_a_psd_agrees_with_that_of_a_record() -> None:
    """A white-noise record of s.d. sigma sampled at dt has the flat one-sided density 2 sigma^2 dt."""
    dt, sigma = 0.005, 0.3
    t = np.arange(400_000) * dt
    a = np.random.default_rng(4).normal(0.0, sigma, t.size)
    rec = ride.third_octave_spectrum(t, a, f_min_hz=1.0, f_max_hz=40.0)
    f = np.linspace(0.5, 50.0, 5000)
    psd = ride.third_octave_from_psd(f, np.full(f.size, 2 * sigma**2 * dt), f_min_hz=1.0, f_max_hz=40.0)
    # each band's mean square from 2000 s of record: relative s.d. 1/sqrt(B T), B the bandwidth: 2.3 % at 1 Hz
    rel = 1 / np.sqrt((psd.bands["upper_hz"] - psd.bands["lower_hz"]).to_numpy() * t[-1])
    assert np.all(np.abs(rec.rms**2 / psd.rms**2 - 1) < 4 * rel)


def test_assess_1974_in_one_call_from_a_psd_or_a_record() -> None:
    f = np.linspace(0.5, 100.0, 20000)
    S = np.full(f.size, 0.1)
    r = ride.assess_1974(psd=(f, S))
    bands = ride.third_octave_from_psd(f, S, f_min_hz=1.0, f_max_hz=80.0)
    by_hand = ride.allowable_exposure_1974(bands.f_hz, bands.rms)
    assert r.hours == by_hand.hours and r.limiting_f_hz == by_hand.limiting_f_hz
    np.testing.assert_array_equal(r.spectrum.rms, bands.rms)
    assert str(r) == "5.3 h"
    t = np.arange(200_000) * 0.005
    a = np.random.default_rng(4).normal(0.0, 1.0, t.size)
    rr = ride.assess_1974(record=(t, a), f_max_hz=63.0, boundary="reduced comfort")
    spec = ride.third_octave_spectrum(t, a, f_min_hz=1.0, f_max_hz=63.0)
    assert rr.hours == ride.allowable_exposure_1974(spec.f_hz, spec.rms, boundary="reduced comfort").hours


def test_assessment_draws_itself() -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    f = np.linspace(0.5, 100.0, 2000)
    r = ride.assess_1974(psd=(f, np.full(f.size, 0.1)))
    ax = r.plot()
    assert len(ax.get_lines()) == 2
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), r.bands["a_rms_m_s2"])
    plt.close("all")


# --------------------------------------------------------------------------- bad input
NAN = math.nan
_DISCRETE = control.tf([1.0], [1.0, 0.5], 0.1)  # discrete-time, dt = 0.1 s
_G2 = control.tf([676.0], [1.0, 10.92, 676.0])  # a second-order model
_F_GRID = np.geomspace(0.1, 10.0, 50)  # a frequency grid (Hz)
_T_REC = np.linspace(0.0, 2.0, 2001)  # a record of 2 s at 1 kHz


def _csv(tmp: Path, name: str, edit) -> Path:  # noqa: ANN001
    """A copy of data/<name> with its lines edited."""
    lines = (DATA / name).read_text().splitlines()
    out = tmp / name
    edited = edit(lines)
    out.write_text("\n".join(edited) + "\n" if edited else "")
    return out


def _cell(lines: list[str], row: int, col: int, value: str) -> list[str]:
    cells = lines[row].split(",")
    cells[col] = value
    return lines[:row] + [",".join(cells)] + lines[row + 1 :]


#: Each bad input raises the error class and a message naming the problem (a key phrase of it).
BAD_INPUT = [
    pytest.param(lambda p: ride.third_octave_from_psd(_F_GRID, np.ones(50), f_min_hz=0.1, f_max_hz=10.0), ValueError,
                 r"beyond the density's grid", id="ride.third_octave_from_psd.beyond_grid"),  # fmt: skip
    pytest.param(lambda p: ride.third_octave_from_psd(_F_GRID, -np.ones(50), f_min_hz=1.0, f_max_hz=5.0), ValueError,
                 r"psd must not be negative", id="ride.third_octave_from_psd.negative"),  # fmt: skip
    pytest.param(lambda p: ride.assess_1974(), ValueError, r"give the vibration as", id="ride.assess_1974.neither"),
    pytest.param(lambda p: ride.assess_1974(psd=(_F_GRID, np.ones(50)), record=(_T_REC, np.sin(_T_REC))), ValueError,
                 r"one of the two", id="ride.assess_1974.both"),  # fmt: skip
    pytest.param(lambda p: ride.assess_1974(psd=(_F_GRID, np.ones(50)), f_min_hz=0.5), ValueError,
                 r"the 1974 curves cover 1-80 Hz", id="ride.assess_1974.below_1_hz"),  # fmt: skip
    pytest.param(lambda p: ride.assess_1974(psd=(_F_GRID, np.ones(50))), ValueError, r"beyond the density's grid",
                 id="ride.assess_1974.grid_too_short"),  # fmt: skip
    pytest.param(
        lambda p: ride.load_iso2631_1974_levels(_csv(p, "iso2631_1974_fdp_levels.csv", lambda L: L[:1])),
        ValueError,
        r"expected 9 data rows",
        id="ride.load_iso2631_1974_levels.header_only",
    ),
    pytest.param(lambda p: ride.load_iso2631_1974_levels(
            _csv(p, "iso2631_1974_fdp_levels.csv", lambda L: _cell(L, 1, 2, "nan"))
        ), ValueError, r"line 2 .*column a_flat_m_s2: 'nan' is not a number", id='ride.load_iso2631_1974_levels.nan'),
    pytest.param(
        lambda p: ride.load_iso2631_1997_parameters(_csv(p, "iso2631_1997_weighting_parameters.csv", lambda L: L[:1])),
        ValueError,
        r"expected 3 data rows",
        id="ride.load_iso2631_1997_parameters.header_only",
    ),
    pytest.param(
        lambda p: ride.load_iso2631_1997_factors(_csv(p, "iso2631_1997_weighting_factors.csv", lambda L: L[:1])),
        ValueError,
        r"expected 61 data rows",
        id="ride.load_iso2631_1997_factors.header_only",
    ),
    pytest.param(lambda p: ride.load_iso2631_1997_factors(
            _csv(p, "iso2631_1997_weighting_factors.csv", lambda L: _cell(L, 1, 3, "-5"))
        ), ValueError, r"column factor_x1000: -5 must be greater than 0", id='ride.load_iso2631_1997_factors.negative'),
    pytest.param(
        lambda p: ride.load_iso2631_1997_comfort(_csv(p, "iso2631_1997_comfort.csv", lambda L: _cell(L, 1, 1, "abc"))),
        ValueError,
        r"column lower_m_s2: 'abc' is not a number",
        id="ride.load_iso2631_1997_comfort.text",
    ),
    pytest.param(
        lambda p: ride.iso2631_1974_fdp([1.0, NAN], 8),
        ValueError,
        r"f_hz contains NaN or inf",
        id="ride.iso2631_1974_fdp.nan",
    ),
    pytest.param(
        lambda p: ride.iso2631_1974_fdp([0.5], 8),
        ValueError,
        r"f_hz = 0.5 Hz is outside the ISO 2631:1974 curves \(1-80 Hz\)",
        id="ride.iso2631_1974_fdp.below_1_hz",
    ),
    pytest.param(
        lambda p: ride.iso2631_1974_fdp([4.0], 0.0),
        ValueError,
        r"exposure_h must be positive",
        id="ride.iso2631_1974_fdp.zero_exposure",
    ),
    pytest.param(
        lambda p: ride.iso2631_1974_fdp([4.0], 48),
        ValueError,
        r"exposure_h = 48 h is outside the ISO 2631:1974 exposure times",
        id="ride.iso2631_1974_fdp.long_exposure",
    ),
    pytest.param(
        lambda p: ride.iso2631_1974_exposure_limit([], 8),
        ValueError,
        r"f_hz is empty",
        id="ride.iso2631_1974_exposure_limit.empty",
    ),
    pytest.param(
        lambda p: ride.iso2631_1974_reduced_comfort([4.0], NAN),
        ValueError,
        r"exposure_h contains NaN",
        id="ride.iso2631_1974_reduced_comfort.nan_exposure",
    ),
    pytest.param(
        lambda p: ride.allowable_exposure_1974([1.0, 2.0], [0.1]),
        ValueError,
        r"f_hz has 2 bands but a_rms_m_s2 has 1",
        id="ride.allowable_exposure_1974.shapes",
    ),
    pytest.param(
        lambda p: ride.allowable_exposure_1974([1.0, 2.0], [0.1, -0.1]),
        ValueError,
        r"a_rms_m_s2 must not be negative",
        id="ride.allowable_exposure_1974.negative",
    ),
    pytest.param(
        lambda p: ride.allowable_exposure_1974([0.5, 4.0], [0.1, 0.1]),
        ValueError,
        r"band\(s\) at \[0.5\] Hz lie outside the 1974 curves",
        id="ride.allowable_exposure_1974.below_range",
    ),
    pytest.param(
        lambda p: ride.allowable_exposure_1974([4.0], [0.1], boundary="x"),
        ValueError,
        r"boundary must be one of",
        id="ride.allowable_exposure_1974.boundary",
    ),
    pytest.param(lambda p: ride.weighting("Wz"), ValueError, r"unknown weighting 'Wz'", id="ride.weighting.unknown"),
    pytest.param(
        lambda p: ride.Weighting("x", -1, 0.7, 100, 0.7, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91),
        ValueError,
        r"f1 must be a positive, finite frequency",
        id="ride.Weighting.negative_frequency",
    ),
    pytest.param(
        lambda p: ride.Weighting("x", 0.4, 0.7, 100, 0.7, 12.5, 12.5, 0.63, 2.37, 0.91, math.inf, 0.91),
        ValueError,
        r"f5 and f6 must both be finite or both inf",
        id="ride.Weighting.half_step",
    ),
    pytest.param(
        lambda p: ride.wk([0.0]),
        ValueError,
        r"f_hz must be positive, got a minimum of 0",
        id="ride.wk.zero_frequency",
    ),
    pytest.param(lambda p: ride.wf([NAN]), ValueError, r"f_hz contains NaN", id="ride.wf.nan"),
    pytest.param(
        lambda p: ride.weighted_rms(_F_GRID, np.ones(49)),
        ValueError,
        r"psd has shape \(49,\) but f_hz has \(50,\)",
        id="ride.weighted_rms.shapes",
    ),
    pytest.param(
        lambda p: ride.weighted_rms(_F_GRID[::-1], np.ones(50)),
        ValueError,
        r"f_hz must be strictly increasing",
        id="ride.weighted_rms.decreasing_grid",
    ),
    pytest.param(
        lambda p: ride.weighted_rms(_F_GRID, np.ones(50), f_low=20.0),
        ValueError,
        r"integration limits \[20, 10\] Hz must lie inside the grid",
        id="ride.weighted_rms.limits",
    ),
    pytest.param(
        lambda p: ride.weighted_rms(_F_GRID, np.ones(50), "sideways"),
        ValueError,
        r"unknown weighting 'sideways'",
        id="ride.weighted_rms.weighting",
    ),
    pytest.param(
        lambda p: ride.vdv([0.0, 1.0, 2.0], [0.0, 1.0]),
        ValueError,
        r"t_s and a must be 1-D of one length",
        id="ride.vdv.shapes",
    ),
    pytest.param(lambda p: ride.vdv([], []), ValueError, r"t_s is empty", id="ride.vdv.empty"),
    pytest.param(
        lambda p: ride.msdv([0.0, NAN, 2.0], [0.0, 1.0, 0.0]),
        ValueError,
        r"t_s contains NaN",
        id="ride.msdv.nan_time",
    ),
    pytest.param(
        lambda p: ride.vdv_gaussian(-1.0, 10.0),
        ValueError,
        r"a_w_rms must be finite and non-negative",
        id="ride.vdv_gaussian.negative",
    ),
    pytest.param(
        lambda p: ride.msdv_stationary(1.0, 0.0),
        ValueError,
        r"duration_s must be finite",
        id="ride.msdv_stationary.zero_duration",
    ),
    pytest.param(
        lambda p: ride.motion_sickness_incidence(NAN),
        ValueError,
        r"msdv must be finite",
        id="ride.motion_sickness_incidence.nan",
    ),
    pytest.param(
        lambda p: ride.comfort_reactions(-0.1),
        ValueError,
        r"a_w_rms must be finite",
        id="ride.comfort_reactions.negative",
    ),
    pytest.param(
        lambda p: ride.third_octave_bands(10.0, 1.0),
        ValueError,
        r"f_min_hz = 10 is above",
        id="ride.third_octave_bands.reversed",
    ),
    pytest.param(
        lambda p: ride.third_octave_bands(0.0, 1.0),
        ValueError,
        r"band limits must be positive",
        id="ride.third_octave_bands.zero",
    ),
    pytest.param(
        lambda p: ride.third_octave_spectrum(_T_REC, np.sin(_T_REC), f_min_hz=1, f_max_hz=10, resolution=0),
        ValueError,
        r"resolution \(frequency bins per band\) must be a positive integer",
        id="ride.third_octave_spectrum.resolution",
    ),
    pytest.param(
        lambda p: ride.third_octave_spectrum(_T_REC, np.sin(_T_REC), f_min_hz=1, f_max_hz=1000),
        ValueError,
        r"beyond the Nyquist frequency",
        id="ride.third_octave_spectrum.nyquist",
    ),
    pytest.param(
        lambda p: ride.third_octave_spectrum(np.r_[_T_REC[:10], _T_REC[11:]], np.zeros(2000), f_min_hz=1, f_max_hz=10),
        ValueError,
        r"t_s must be uniformly spaced and increasing",
        id="ride.third_octave_spectrum.uneven",
    ),
    pytest.param(
        lambda p: ride.third_octave_spectrum(_T_REC, np.full(2001, NAN), f_min_hz=1, f_max_hz=10),
        ValueError,
        r"a contains NaN",
        id="ride.third_octave_spectrum.nan",
    ),
    pytest.param(
        lambda p: ride.scale_frequency(_G2, 0.0),
        ValueError,
        r"factor must be finite and positive",
        id="ride.scale_frequency.zero",
    ),
    pytest.param(
        lambda p: ride.scale_frequency("G", 2.0),
        ValueError,
        r"sys must be a control",
        id="ride.scale_frequency.not_a_system",
    ),
    pytest.param(
        lambda p: ride.scale_frequency(_DISCRETE, 2.0),
        ValueError,
        r"must be continuous-time",
        id="ride.scale_frequency.discrete",
    ),
    pytest.param(
        lambda p: ride.FroudeScaling(0.0, 9.81),
        ValueError,
        r"scale must be finite and positive",
        id="ride.FroudeScaling.zero_scale",
    ),
    pytest.param(
        lambda p: ride.FroudeScaling.from_lift_balance(0.19, 2.0, NAN, 69.4, 9.81),
        ValueError,
        r"area_m2 must be finite and positive",
        id="ride.FroudeScaling.from_lift_balance_nan_area",
    ),
    pytest.param(
        lambda p: ride.ride_discomfort_index(_F_GRID, np.ones(49), np.ones(50)),
        ValueError,
        r"transmissibility has shape \(49,\) but f_hz has \(50,\)",
        id="ride.ride_discomfort_index.shapes",
    ),
    pytest.param(
        lambda p: ride.ride_discomfort_index(_F_GRID, np.ones(50), -np.ones(50)),
        ValueError,
        r"sea_psd must not be negative",
        id="ride.ride_discomfort_index.negative_sea",
    ),
    pytest.param(
        lambda p: ride.ride_discomfort_index(_F_GRID, np.ones(50), np.ones(50), f_low=5, f_t=2),
        ValueError,
        r"limits f_low = 5 Hz, f_t = 2 Hz must satisfy",
        id="ride.ride_discomfort_index.limits",
    ),
    pytest.param(
        lambda p: ride.ride_discomfort_index(_F_GRID, np.full(50, NAN), np.ones(50)),
        ValueError,
        r"transmissibility contains NaN",
        id="ride.ride_discomfort_index.nan",
    ),
    pytest.param(
        lambda p: ride.TransferChain([]),
        ValueError,
        r"needs at least one block",
        id="ride.TransferChain.empty",
    ),
    pytest.param(
        lambda p: ride.TransferChain([("a", 3.0)]),
        ValueError,
        r"block 'a' must be a control.TransferFunction or a callable",
        id="ride.TransferChain.not_a_block",
    ),
    pytest.param(
        lambda p: ride.TransferChain([("a", _DISCRETE)]),
        ValueError,
        r"block 'a' must be continuous-time",
        id="ride.TransferChain.discrete",
    ),
    pytest.param(
        lambda p: ride.TransferChain([("a", lambda f: -f)]).magnitude([1.0]),
        ValueError,
        r"block 'a' must return one non-negative modulus per frequency",
        id="ride.TransferChain.negative_modulus",
    ),
    pytest.param(
        lambda p: ride.TransferChain([("a", lambda f: f)]).total(),
        ValueError,
        r"are modulus functions: the chain has no rational G\(s\)",
        id="ride.TransferChain.total_of_modulus",
    ),
    pytest.param(
        lambda p: ride.TransferChain([("a", control.tf([1.0], [1.0, 1.0]))]).response_psd(_F_GRID, np.ones(49)),
        ValueError,
        r"input_psd has shape \(49,\) but f_hz has \(50,\)",
        id="ride.TransferChain.response_shapes",
    ),
]


@pytest.mark.parametrize(("call", "exc", "match"), BAD_INPUT)
def test_bad_input_names_the_problem(call, exc, match, tmp_path) -> None:  # noqa: ANN001
    with pytest.raises(exc, match=match):
        call(tmp_path)
