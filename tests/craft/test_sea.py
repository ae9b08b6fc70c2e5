"""hoverlib.craft.sea: the Pierson-Moskowitz spectrum of Eq 8.15 and the sea filters of Eqs 8.17a-8.19."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

from hoverlib import lti, wiener
from hoverlib.craft import sea
from hoverlib.thesis import data


def test_spectrum_is_eq_8_15_as_printed() -> None:
    w = np.array([0.3, 1.0, 2.5])
    h = 2.0
    expected = 4.894 / w**5 * np.exp(-(3.1094 / h**2) / w**4)
    np.testing.assert_allclose(sea.pierson_moskowitz(w, h), expected, rtol=1e-15)
    wp = sea.peak_frequency(h)
    eps = 1e-4
    left, mid, right = sea.pierson_moskowitz([wp - eps, wp, wp + eps], h)
    assert mid > left and mid > right


def test_a_is_two_pi_alpha_g_squared() -> None:
    """A = 4.894 is the per-hertz PM constant: 2 pi * 8.1e-3 * g^2 (g = 9.80665)."""
    assert sea.A_PM == pytest.approx(2 * math.pi * sea.PHILLIPS_ALPHA * 9.80665**2, rel=2e-4)


@pytest.mark.parametrize(
    ("convention", "ratio"),
    [("one-sided Hz", 1.0010), ("one-sided rad/s", 2.5092), ("two-sided G3", 1.4157), ("two-sided rad/s", 3.5485)],
)
def test_significant_height_per_convention(convention: str, ratio: float) -> None:
    h = 3.1
    analytic = 4 * math.sqrt(sea.spectral_variance(h, convention))
    numeric = sea.significant_wave_height(lambda w: sea.pierson_moskowitz(w, h), convention)
    assert analytic / h == pytest.approx(ratio, abs=2e-4)
    assert numeric == pytest.approx(analytic, rel=1e-8)


def test_g3_height_is_sqrt2_times_the_per_hertz_height() -> None:
    D = sea.sea_filter(6)
    assert sea.significant_wave_height(D, "two-sided G3") == pytest.approx(
        math.sqrt(2) * sea.significant_wave_height(D), rel=1e-10
    )


def test_significant_height_of_a_filter_is_its_spectral_integral() -> None:
    """The Gramian route for a filter agrees with quadrature of |D(jw)|^2 as a callable spectrum."""
    D = sea.sea_filter(4)
    num, den = D.num[0][0], D.den[0][0]

    def spec(w: np.ndarray) -> np.ndarray:
        return np.abs(np.polyval(num, 1j * w) / np.polyval(den, 1j * w)) ** 2

    assert sea.significant_wave_height(D, "two-sided G3") == pytest.approx(
        sea.significant_wave_height(spec, "two-sided G3"), rel=1e-7
    )


def test_sea_filter_is_table_8_1() -> None:
    t = data.load_table_8_1()
    for _, r in t.iterrows():
        D = sea.sea_filter(int(r["beaufort"]))
        assert isinstance(D, control.TransferFunction)
        np.testing.assert_array_equal(D.num[0][0], [r["K_s"], 0.0, 0.0])
        np.testing.assert_array_equal(D.den[0][0], [1.0, r["a_1"], r["a_2"], r["a_3"], r["a_4"]])
        assert np.all(control.poles(D).real < 0)


@pytest.mark.parametrize("h_w", [0.05, 1.1, 7.3, 40.0])
def test_fit_works_for_any_positive_height_and_beats_nearby_sets(h_w: float) -> None:
    fit = sea.fit_sea_filter(h_w)
    assert np.all(control.poles(fit.sys).real < 0)
    assert fit.coefficients.shape == (5,) and np.all(fit.coefficients > 0)
    assert fit.error == pytest.approx(sea.fit_error(fit.coefficients, h_w, fit.omega), rel=1e-9)
    rng = np.random.default_rng(7)
    for _ in range(5):
        other = fit.coefficients * np.exp(0.02 * rng.standard_normal(5))
        assert sea.fit_error(other, h_w, fit.omega) >= fit.error * (1 - 1e-9)


def test_fit_on_the_default_grid_is_self_similar() -> None:
    """Eq 8.15 is S(w; h) = c^-5 S(w/c; 1) with c = h^-1/2: on a grid scaled by c the fit scales exactly."""
    f1, f2 = sea.fit_sea_filter(1.0), sea.fit_sea_filter(4.0)
    c = 4.0**-0.5
    scale = np.array([c**-0.5, c, c**2, c**3, c**4])
    np.testing.assert_allclose(f2.coefficients, f1.coefficients * scale, rtol=1e-6)
    assert f2.relative_error == pytest.approx(f1.relative_error, rel=1e-6)


@pytest.mark.parametrize("form", ["s2", "s3"])
@pytest.mark.parametrize("criterion", ["power", "amplitude"])
def test_fit_both_forms_and_criteria(form: str, criterion: str) -> None:
    fit = sea.fit_sea_filter(2.0, form=form, criterion=criterion)
    assert fit.form == form and fit.criterion == criterion
    assert len(fit.sys.num[0][0]) == sea.FORMS[form] + 1
    assert 0 < fit.relative_error < 0.2
    assert np.all(fit.band(0.01) > 0)


def test_fit_from_a_given_start_reaches_the_same_optimum() -> None:
    base = sea.fit_sea_filter(1.1)
    again = sea.fit_sea_filter(1.1, x0=base.coefficients * 1.1)
    np.testing.assert_allclose(again.coefficients, base.coefficients, rtol=1e-6)


def test_printed_table_is_not_the_optimum_of_the_printed_criterion() -> None:
    """Table 8.1's Beaufort-4 row is a worse fit of Eq 8.17a (power) than the refit, on the same grid."""
    r = data.load_table_8_1().iloc[0]
    printed = [r["K_s"], r["a_1"], r["a_2"], r["a_3"], r["a_4"]]
    fit = sea.fit_sea_filter(1.1)
    assert sea.fit_error(printed, 1.1, fit.omega) > 1.5 * fit.error


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"h_w": 0.0}, "h_w"),
        ({"h_w": -1.0}, "h_w"),
        ({"h_w": math.nan}, "h_w"),
        ({"h_w": math.inf}, "h_w"),
        ({"h_w": "big"}, "h_w"),
        ({"h_w": 1.0, "form": "s4"}, "form"),
        ({"h_w": 1.0, "criterion": "log"}, "criterion"),
        ({"h_w": 1.0, "omega": np.linspace(0, 3, 50)}, "omega"),
        ({"h_w": 1.0, "omega": np.linspace(3, 0.1, 50)}, "increasing"),
        ({"h_w": 1.0, "omega": [0.5, 1.0, 2.0]}, "at least 8"),
        ({"h_w": 1.0, "omega": [1.0, np.nan] * 10}, "omega"),
    ],
)
def test_fit_bad_input(kwargs: dict, match: str) -> None:
    h = kwargs.pop("h_w")
    with pytest.raises(ValueError, match=match):
        sea.fit_sea_filter(h, **kwargs)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: sea.pierson_moskowitz([1.0], 0.0), "h_w"),
        (lambda: sea.pierson_moskowitz([0.0, 1.0], 1.0), "omega"),
        (lambda: sea.pierson_moskowitz([np.nan], 1.0), "omega"),
        (lambda: sea.pierson_moskowitz([], 1.0), "empty"),
        (lambda: sea.sea_filter(3), "beaufort"),
        (lambda: sea.sea_filter(4.0), "beaufort"),
        (lambda: sea.sea_filter(True), "beaufort"),
        (lambda: sea.spectral_variance(1.0, "per Hz"), "convention"),
        (lambda: sea.significant_wave_height(lambda w: -w), "non-negative"),
        (lambda: sea.significant_wave_height(control.tf([1], [1, -1, 1])), "right half-plane"),
        (lambda: sea.significant_wave_height(control.tf([1, 0], [1, 1])), "strictly proper"),
        (lambda: sea.significant_wave_height(3.0), "callable"),
        (lambda: sea.filter_tf([1.0, 2.0]), "5 finite"),
        (lambda: sea.fit_error([0.5, 1, 4, 2, 3], 1.1, criterion="abs"), "criterion"),
    ],
)
def test_bad_input(call, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        call()


# --------------------------------------------------------------------------- conventions and white noise


@pytest.mark.parametrize("convention", list(sea.CONVENTIONS))
def test_the_convention_changes_the_density_not_the_sea(convention: str) -> None:
    h = 2.5
    w = np.linspace(0.2, 4.0, 50)
    S = sea.pierson_moskowitz(w, h, convention=convention)
    c = sea.CONVENTIONS
    np.testing.assert_allclose(S, sea.pierson_moskowitz(w, h) * c["one-sided Hz"] / c[convention], rtol=1e-15)
    hs = sea.significant_wave_height(lambda x: sea.pierson_moskowitz(x, h, convention=convention), convention)
    assert hs == pytest.approx(1.001 * h, rel=5e-4)  # Eq 8.15's B makes h_w the height to 0.1 %


def test_the_textbook_constant_per_rad_s() -> None:
    """One-sided per rad/s, A = alpha g^2 = 0.779 (not the printed 4.894): the same spectrum / 2 pi."""
    w = 1.3
    S = float(sea.pierson_moskowitz(w, 1.1, convention="one-sided rad/s"))
    B = sea.B_PM / 1.1**2
    assert S * w**5 * math.exp(B / w**4) == pytest.approx(sea.PHILLIPS_ALPHA * 9.80665**2, rel=2e-4)


def test_default_is_the_thesis_reading_bit_for_bit() -> None:
    w = np.linspace(0.3, 3.0, 20)
    thesis = sea.pierson_moskowitz(w, 1.1, convention="one-sided Hz")
    np.testing.assert_array_equal(sea.pierson_moskowitz(w, 1.1), thesis)
    assert sea.pierson_moskowitz(w, 1.1)[5] == sea.A_PM / w[5] ** 5 * math.exp(-sea.B_PM / 1.1**2 / w[5] ** 4)


def _sampling_sd_of_hs(D: control.TransferFunction, convention: str, duration: float, hs: float) -> float:
    """s.d. of ``4 sqrt(mean x^2)`` over a record of ``duration`` s of the filter's Gaussian output.

    The sample mean square of a Gaussian stationary record has variance ``(2/T) integral R(tau)^2 dtau
    = (2/T) q^2 ||D^2||_2^2`` (Parseval, the output's two-sided spectrum ``q |D|^2``, ``q`` the noise
    intensity); ``H_s = 4 sqrt(m0)`` moves by ``H_s / 2`` times the relative error of ``m0``.
    """
    q = wiener.noise_intensity(convention)
    sd_m0 = math.sqrt(2.0 * q * q * wiener.h2_norm2(D * D) / duration)
    m0 = (hs / 4.0) ** 2
    return hs / 2.0 * sd_m0 / m0


@pytest.mark.parametrize("convention", ["one-sided Hz", "two-sided G3"])
def test_a_fitted_filter_driven_by_white_noise_of_its_convention_recovers_h_s(convention: str) -> None:
    """The sea filter and the white noise agree on H_s by construction.

    A filter fitted for H_s = 2.5 m, driven by ``white_noise`` in the fit's convention for
    10 000 s at dt = 0.05 s (the first 200 s, about 50 time constants of the slowest
    pole, left out), makes waves whose ``4 rms`` is the filter's H_s within 3 sampling
    s.d. (the s.d. from the spectrum, :func:`_sampling_sd_of_hs`: 0.034 m here, 1.3 %).
    The zero-order hold of the noise changes the variance by the noise's
    ``sinc^2(w dt / 2)`` at the sea's frequencies, below 0.1 % (``w < 2`` rad/s): well
    inside that. Driven by the default (unit G3) noise instead, the same filter in the
    thesis's convention would make waves sqrt(2) high, which the test shows is far outside.
    """
    fit = sea.fit_sea_filter(2.5, convention=convention)
    hs = fit.significant_wave_height()
    assert hs == pytest.approx(2.5, rel=3e-3)
    dt, n, skip = 0.05, 200_000, 4_000
    x = fit.waves(np.random.default_rng(11), n, dt)[skip:]
    sd = _sampling_sd_of_hs(fit.sys, convention, (n - skip) * dt, hs)
    assert 0.01 < sd / hs < 0.02  # the record is long enough to test H_s to 1.3 %
    hs_sim = 4.0 * math.sqrt(float(np.mean(x**2)))
    assert abs(hs_sim - hs) < 3 * sd
    # by hand, the same thing: the general noise with the fit's convention through the one simulator
    v = wiener.white_noise(np.random.default_rng(11), n, dt, convention=fit.convention)
    np.testing.assert_array_equal(lti.simulate(fit.sys, np.arange(n) * dt, v)[skip:], x)
    if convention == "one-sided Hz":  # the default noise is unit G3 density: sqrt(2) too high for this filter
        g3 = lti.simulate(fit.sys, np.arange(n) * dt, wiener.white_noise(np.random.default_rng(11), n, dt))[skip:]
        assert abs(4.0 * math.sqrt(float(np.mean(g3**2))) - math.sqrt(2) * hs) < 3 * math.sqrt(2) * sd
        assert abs(4.0 * math.sqrt(float(np.mean(g3**2))) - hs) > 10 * sd


def test_table_8_1_filters_make_their_waves_in_the_thesis_convention() -> None:
    D = sea.sea_filter(4)
    x = sea.waves(D, np.random.default_rng(5), 100_000, 0.05)[2_000:]
    hs = sea.significant_wave_height(D)
    assert abs(4 * math.sqrt(float(np.mean(x**2))) - hs) < 3 * _sampling_sd_of_hs(D, "one-sided Hz", 4900.0, hs)


def _jonswap(w: np.ndarray, hs: float = 2.5, tp: float = 8.0, gamma: float = 3.3) -> np.ndarray:
    """A JONSWAP spectrum (one-sided, per rad/s), significant height close to ``hs``."""
    wp = 2 * np.pi / tp
    sig = np.where(w <= wp, 0.07, 0.09)
    pm = 5 / 16 * hs**2 * wp**4 / w**5 * np.exp(-1.25 * (wp / w) ** 4)
    return pm * gamma ** np.exp(-0.5 * ((w - wp) / (sig * wp)) ** 2) * (1 - 0.287 * np.log(gamma))


def test_fit_sea_filter_accepts_any_spectrum_as_a_callable_or_arrays() -> None:
    fc = sea.fit_sea_filter(spectrum=_jonswap, convention="one-sided rad/s")
    assert fc.source == "spectrum" and fc.convention == "one-sided rad/s"
    assert fc.h_w == pytest.approx(sea.significant_wave_height(_jonswap, "one-sided rad/s"))
    assert fc.significant_wave_height() == pytest.approx(fc.h_w, rel=0.02)  # a fourth-order fit of a peaked sea
    w = np.linspace(0.05, 3.0, 300)
    fa = sea.fit_sea_filter(spectrum=(w, _jonswap(w)), convention="one-sided rad/s")
    np.testing.assert_array_equal(fa.omega, w)
    np.testing.assert_allclose(fa.spectrum, _jonswap(w))
    assert fa.significant_wave_height() == pytest.approx(fc.significant_wave_height(), rel=0.01)
    # Eq 8.15 given as a spectrum is the same fit as Eq 8.15 given by its height
    grid = sea.default_omega(1.1)
    by_height = sea.fit_sea_filter(1.1)
    by_spectrum = sea.fit_sea_filter(spectrum=lambda x: sea.pierson_moskowitz(x, 1.1), omega=grid)
    # (the starts differ, placed about the grid's peak or the analytic one; the fit is ill-conditioned)
    np.testing.assert_allclose(by_spectrum.coefficients, by_height.coefficients, rtol=1e-6)
    assert by_spectrum.error == pytest.approx(by_height.error, rel=1e-9)


# --------------------------------------------------------------------------- bad input
NAN = math.nan
_UNSTABLE = control.tf([1.0], [1.0, -1.0])  # a pole at s = +1
_IMPROPER = control.tf([1.0, 0.0, 0.0], [1.0, 1.0])  # numerator degree 2 over degree 1


#: Each bad input raises the error class and a message naming the problem (a key phrase of it).
BAD_INPUT = [
    pytest.param(lambda p: sea.pierson_moskowitz([1.0], 1.0, convention="per Hz"), ValueError,
                 r"convention must be one of", id="sea.pierson_moskowitz.convention"),  # fmt: skip
    pytest.param(lambda p: sea.fit_sea_filter(), ValueError, r"give the significant wave height h_w .* or a spectrum",
                 id="sea.fit_sea_filter.neither"),  # fmt: skip
    pytest.param(lambda p: sea.fit_sea_filter(1.0, spectrum=_jonswap), ValueError, r"one of the two",
                 id="sea.fit_sea_filter.both"),  # fmt: skip
    pytest.param(lambda p: sea.fit_sea_filter(spectrum=(np.linspace(0.1, 3, 50), -np.ones(50))), ValueError,
                 r"finite and non-negative", id="sea.fit_sea_filter.negative_spectrum"),  # fmt: skip
    pytest.param(lambda p: sea.fit_sea_filter(spectrum=(np.linspace(0.1, 3, 50), np.ones(49))), ValueError,
                 r"49 values for 50 frequencies", id="sea.fit_sea_filter.spectrum_shape"),  # fmt: skip
    pytest.param(lambda p: sea.fit_sea_filter(spectrum=(np.linspace(0.1, 3, 50), np.ones(50)), omega=[1.0]),
                 ValueError, r"omega is given by the spectrum", id="sea.fit_sea_filter.two_grids"),  # fmt: skip
    pytest.param(lambda p: sea.fit_sea_filter(spectrum=3.0), ValueError, r"callable of omega .* or a pair of arrays",
                 id="sea.fit_sea_filter.not_a_spectrum"),  # fmt: skip
    pytest.param(lambda p: sea.fit_sea_filter(1.0, convention="Hz"), ValueError, r"convention must be one of",
                 id="sea.fit_sea_filter.convention"),  # fmt: skip
    pytest.param(lambda p: sea.waves(_UNSTABLE, np.random.default_rng(1), 10, 0.1), ValueError,
                 r"pole in the closed right half-plane", id="sea.waves.unstable"),  # fmt: skip
    pytest.param(
        lambda p: sea.pierson_moskowitz([1.0, NAN], 1.0),
        ValueError,
        r"omega .* non-finite value",
        id="sea.pierson_moskowitz.nan",
    ),
    pytest.param(
        lambda p: sea.pierson_moskowitz([0.0, 1.0], 1.0),
        ValueError,
        r"omega \(rad/s\) must be positive",
        id="sea.pierson_moskowitz.zero_frequency",
    ),
    pytest.param(
        lambda p: sea.pierson_moskowitz([], 1.0),
        ValueError,
        r"omega \(rad/s\) is empty",
        id="sea.pierson_moskowitz.empty",
    ),
    pytest.param(
        lambda p: sea.pierson_moskowitz([1.0], 0.0),
        ValueError,
        r"h_w \(significant wave height, m\) must be positive and finite, got 0.0",
        id="sea.pierson_moskowitz.zero_height",
    ),
    pytest.param(
        lambda p: sea.peak_frequency(-1.0),
        ValueError,
        r"h_w .* must be positive",
        id="sea.peak_frequency.negative_height",
    ),
    pytest.param(
        lambda p: sea.spectral_variance(NAN),
        ValueError,
        r"h_w .* got nan",
        id="sea.spectral_variance.nan_height",
    ),
    pytest.param(
        lambda p: sea.spectral_variance(1.0, "per second"),
        ValueError,
        r"convention must be one of",
        id="sea.spectral_variance.convention",
    ),
    pytest.param(
        lambda p: sea.significant_wave_height(_UNSTABLE),
        ValueError,
        r"pole in the closed right half-plane",
        id="sea.significant_wave_height.unstable",
    ),
    pytest.param(
        lambda p: sea.significant_wave_height(_IMPROPER),
        ValueError,
        r"must be strictly proper",
        id="sea.significant_wave_height.improper",
    ),
    pytest.param(
        lambda p: sea.significant_wave_height(lambda w: -np.ones_like(w)),
        ValueError,
        r"a spectral density must be finite and non-negative",
        id="sea.significant_wave_height.negative_spectrum",
    ),
    pytest.param(
        lambda p: sea.significant_wave_height(3.0),
        ValueError,
        r"spectrum must be a callable of omega or a control.TransferFunction",
        id="sea.significant_wave_height.not_a_spectrum",
    ),
    pytest.param(
        lambda p: sea.sea_filter(3),
        ValueError,
        r"beaufort must be one of Table 8.1's",
        id="sea.sea_filter.beaufort_3",
    ),
    pytest.param(lambda p: sea.sea_filter(4.5), ValueError, r"got 4.5", id="sea.sea_filter.fraction"),
    pytest.param(
        lambda p: sea.filter_tf([1.0, 2.0]),
        ValueError,
        r"coefficients must be 5 finite numbers",
        id="sea.filter_tf.short",
    ),
    pytest.param(
        lambda p: sea.filter_tf([1.0, NAN, 1, 1, 1]),
        ValueError,
        r"coefficients must be 5 finite numbers",
        id="sea.filter_tf.nan",
    ),
    pytest.param(
        lambda p: sea.filter_tf([1.0, 1, 1, 1, 1], form="s5"),
        ValueError,
        r"form must be one of",
        id="sea.filter_tf.form",
    ),
    pytest.param(
        lambda p: sea.default_omega(0.0),
        ValueError,
        r"h_w .* must be positive",
        id="sea.default_omega.zero_height",
    ),
    pytest.param(
        lambda p: sea.fit_error([1.0, 1, 1, 1, 1], 1.0, [-1.0, 1.0]),
        ValueError,
        r"omega \(rad/s\) must be positive",
        id="sea.fit_error.negative_frequency",
    ),
    pytest.param(
        lambda p: sea.fit_error([1.0, 1, 1, 1, 1], 1.0, criterion="abs"),
        ValueError,
        r"criterion",
        id="sea.fit_error.criterion",
    ),
    pytest.param(
        lambda p: sea.fit_sea_filter(0.0),
        ValueError,
        r"h_w .* must be positive",
        id="sea.fit_sea_filter.zero_height",
    ),
    pytest.param(
        lambda p: sea.fit_sea_filter(1.0, x0=[1.0, -1.0, 1, 1, 1], multistart=False),
        ValueError,
        r"x0 .* is not a stable quartic with positive gain",
        id="sea.fit_sea_filter.unstable_x0",
    ),
    pytest.param(
        lambda p: sea.fit_sea_filter(1.0, omega=[]),
        ValueError,
        r"omega \(rad/s\) is empty",
        id="sea.fit_sea_filter.empty_omega",
    ),
    pytest.param(
        lambda p: sea.fit_sea_filter(1.0, multistart=False),
        ValueError,
        r"multistart=False needs a start x0",
        id="sea.fit_sea_filter.no_start",
    ),
]


@pytest.mark.parametrize(("call", "exc", "match"), BAD_INPUT)
def test_bad_input_names_the_problem(call, exc, match, tmp_path) -> None:  # noqa: ANN001
    with pytest.raises(exc, match=match):
        call(tmp_path)
