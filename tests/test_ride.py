"""hoverlib.ride (ISO 2631 criteria, weightings, Eq 9.3)."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import control
import numpy as np
import pytest

from hoverlib import ride, tables

DATA = Path(__file__).resolve().parents[1] / "data"

# --------------------------------------------------------------------------- ISO 2631:1974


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


# --------------------------------------------------------------------------- ISO 2631-1:1997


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


# --------------------------------------------------------------------------- Eq 9.3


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


# --------------------------------------------------------------------------- Eqs 9.1-9.2 and scaling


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


# --------------------------------------------------------------------------- data files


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
