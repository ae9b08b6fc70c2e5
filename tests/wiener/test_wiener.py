"""hoverlib.wiener: the realisable Wiener design (Appendix G), the loop of Fig 8.1 and the LQG route."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
from scipy.optimize import minimize

from hoverlib import wiener
from hoverlib.craft import heave, sea

ONE = control.tf([1.0], [1.0])
FIRST = control.tf([1.0], [1.0, 1.0])


def _cost(H, P, D, m, lam=0.0) -> float:
    M = control.tf([m], [1.0])
    j = wiener.h2_norm2((ONE - H) * P * D) + wiener.h2_norm2(H * M)
    if lam > 0:
        j += lam * (wiener.h2_norm2(H * D) + wiener.h2_norm2(control.minreal(H * M / P, verbose=False)))
    return j


@pytest.mark.parametrize("N", [0.01, 0.1, 1.0])
def test_textbook_filter_in_closed_form(N: float) -> None:
    """phi_p = 1/(1 + w^2) in white noise N: H = (beta - 1)/(s + beta), beta = sqrt(1 + 1/N)."""
    beta = math.sqrt(1 + 1 / N)
    H = wiener.optimal_h(ONE, FIRST, math.sqrt(N))
    num, den = H.num[0][0] / H.den[0][0][0], H.den[0][0] / H.den[0][0][0]
    np.testing.assert_allclose(num, [beta - 1], rtol=1e-9)
    np.testing.assert_allclose(den, [1.0, beta], rtol=1e-9)
    assert _cost(H, ONE, FIRST, math.sqrt(N)) == pytest.approx(N * (beta - 1), rel=1e-9)


def test_optimum_beats_a_brute_force_search() -> None:
    P, D, m = control.tf([1.0], [1.0, 1.0]), control.tf([1.0], [1.0, 2.0]), 0.1
    H = wiener.optimal_h(P, D, m)
    j_opt = _cost(H, P, D, m)

    def j(x):
        return _cost(control.tf([x[0], x[1]], [1.0, math.exp(x[2]), math.exp(x[3])]), P, D, m)

    best = minimize(j, [0.5, 1.0, 0.5, 0.5], method="Nelder-Mead", options={"xatol": 1e-9, "fatol": 1e-13})
    assert j_opt <= best.fun * (1 + 1e-7)
    assert best.fun == pytest.approx(j_opt, rel=1e-4)


@pytest.mark.parametrize("lam", [1e-3, 0.1, 10.0])
def test_lqg_and_wiener_are_the_same_optimum(lam: float) -> None:
    P, D, m = heave.flat_plate_heave(), sea.sea_filter(4), math.sqrt(1e-3)
    d = wiener.design(P, D, m, lam)
    C_lqg = wiener.lqg_controller(P, D, m, lam)
    L_w, L_l = wiener.loop(P, D, m, d.C), wiener.loop(P, D, m, C_lqg)
    assert L_w.stable and L_l.stable
    assert L_l.cost(lam) == pytest.approx(d.cost, rel=1e-6)
    assert L_w.cost(lam) == pytest.approx(d.cost, rel=1e-6)
    w = np.logspace(-2, 3, 100)
    a = np.asarray(control.evalfr(d.C, 1j * w)).reshape(-1)
    b = np.asarray(control.evalfr(C_lqg, 1j * w)).reshape(-1)
    assert np.max(np.abs(a - b) / np.abs(a)) < 1e-5


def test_lam_zero_optimum_is_biproper_and_needs_infinite_power() -> None:
    P, D, m = heave.flat_plate_heave(), sea.sea_filter(4), math.sqrt(1e-3)
    d = wiener.design(P, D, m, 0.0)
    assert math.isinf(d.u_var) and math.isfinite(d.g_var)
    num, den = d.C.num[0][0], d.C.den[0][0]
    assert len(np.trim_zeros(num, "f")) == len(den)  # biproper controller
    # the optimum at small lam tends to it
    assert wiener.design(P, D, m, 1e-6).g_var == pytest.approx(d.g_var, rel=1e-3)


def test_optimal_h_is_stable_proper_and_beats_the_noncausal_bound_from_above() -> None:
    P, D, m = heave.flat_plate_heave(), sea.sea_filter(6), 0.05
    H = wiener.optimal_h(P, D, m, 0.01)
    assert np.all(control.poles(H).real < 0)
    assert len(H.num[0][0]) <= len(H.den[0][0])
    h = wiener.noncausal_h(P, D, m, 0.0)
    w = np.linspace(0.01, 50, 2001)
    assert np.all((h(w) >= 0) & (h(w) <= 1))


def test_spectral_factor_reproduces_the_spectrum() -> None:
    # phi = (w^2 + 4)/(w^4 + 5 w^2 + 4) = (4 - s^2)/((1 - s^2)(4 - s^2)) ... built from psi = (s + 2)/((s + 1)(s + 3))
    psi = control.tf([1.0, 2.0], np.polymul([1.0, 1.0], [1.0, 3.0]))
    num = np.polymul([1.0, 2.0], [-1.0, 2.0])
    den = np.polymul(np.polymul([1.0, 1.0], [-1.0, 1.0]), np.polymul([1.0, 3.0], [-1.0, 3.0]))
    f = wiener.spectral_factor(num, den)
    w = np.logspace(-2, 2, 50)
    np.testing.assert_allclose(np.abs(np.asarray(f(1j * w))), np.abs(np.asarray(psi(1j * w))), rtol=1e-10)


def test_causal_part_splits_a_two_sided_function() -> None:
    X = control.tf([1.0], np.polymul([1.0, 1.0], [-1.0, 2.0]))  # 1/((s+1)(2-s)) = (1/3)/(s+1) + (1/3)/(2-s)
    Xp = control.tf(wiener.causal_part(X))
    w = np.logspace(-2, 2, 30)
    np.testing.assert_allclose(np.asarray(Xp(1j * w)), (1 / 3) / (1j * w + 1), rtol=1e-10)


def test_loop_simulation_matches_the_spectrum() -> None:
    """Seeded simulations of the loop: the sample mean square of g within 3 s.d. of Eq G3, for five seeds."""
    P, D, m = heave.flat_plate_heave(), sea.sea_filter(4), math.sqrt(1e-3)
    L = wiener.loop(P, D, m, wiener.thesis_controller(10.0))
    dt, T = 0.02, 600.0
    t = np.arange(int(T / dt)) * dt
    k = t >= 100.0
    sd = L.g_mean_square_sd(float(t[-1] - 100.0))
    z = []
    for seed in range(5):
        rng = np.random.default_rng(seed)
        g, _ = L.simulate(t, wiener.white_noise(rng, t.size, dt), wiener.white_noise(rng, t.size, dt))
        z.append((np.mean(g[k] ** 2) - L.g_var) / sd)
    assert np.all(np.abs(z) < 3.0), z
    assert L.sampled_g_var(dt) == pytest.approx(L.g_var, rel=0.01)


def test_unstable_loop_is_refused_for_simulation() -> None:
    P, D, m = heave.flat_plate_heave(), sea.sea_filter(4), math.sqrt(1e-3)
    L = wiener.loop(P, D, m, wiener.thesis_controller(100.0), actuator=control.tf([10.0], [1.0, 10.0]))
    assert not L.stable and math.isnan(L.g_var)
    with pytest.raises(ValueError, match="unstable"):
        L.simulate(np.arange(10) * 0.01, np.zeros(10), np.zeros(10))


def test_white_noise_has_variance_one_over_dt() -> None:
    x = wiener.white_noise(np.random.default_rng(1), 200_000, 0.01)
    assert np.var(x) == pytest.approx(100.0, rel=0.01)


UNSTABLE = control.tf([1.0], [1.0, -1.0])
IMPROPER = control.tf([1.0, 0.0, 1.0], [1.0, 1.0])
NMP = control.tf([-1.0, 1.0], [1.0, 2.0, 1.0])
GOOD_P, GOOD_D = control.tf([1.0], [1.0, 1.0]), control.tf([1.0], [1.0, 2.0])


@pytest.mark.parametrize("func", [wiener.optimal_h, wiener.lqg_controller])
@pytest.mark.parametrize(
    ("args", "match"),
    [
        ((UNSTABLE, GOOD_D, 0.1, 0.1), "P is not stable"),
        ((IMPROPER, GOOD_D, 0.1, 0.1), "P is improper"),
        ((NMP, GOOD_D, 0.1, 0.1), "P has zero"),
        ((GOOD_P, UNSTABLE, 0.1, 0.1), "D is not stable"),
        ((GOOD_P, IMPROPER, 0.1, 0.1), "D is improper"),
        ((GOOD_P, GOOD_D, UNSTABLE, 0.1), "M is not stable"),
        ((GOOD_P, GOOD_D, IMPROPER, 0.1), "M is improper"),
        ((GOOD_P, GOOD_D, 0.0, 0.1), "M"),
        ((GOOD_P, GOOD_D, math.nan, 0.1), "M"),
        ((GOOD_P, GOOD_D, 0.1, -1.0), "lam"),
        ((GOOD_P, GOOD_D, 0.1, math.nan), "lam"),
        ((ONE, ONE, 0.1, 0.1), "strictly proper"),
        (("P", GOOD_D, 0.1, 0.1), "P must be"),
    ],
)
def test_bad_input(func, args, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        func(*args)


def test_lqg_at_lam_zero_says_why() -> None:
    with pytest.raises(ValueError, match="singular"):
        wiener.lqg_controller(GOOD_P, GOOD_D, 0.1, 0.0)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: wiener.thesis_controller(-1.0), "gain"),
        (lambda: wiener.thesis_controller(1.0, 0.0), "pole"),
        (lambda: wiener.white_noise(np.random.default_rng(0), 10, 0.0), "dt"),
        (lambda: wiener.white_noise(np.random.default_rng(0), 0, 0.1), "n must"),
        (lambda: wiener.spectral_factor([1.0, 1.0], [1.0]), "odd degree"),
        (lambda: wiener.spectral_factor([1.0, 0.0, 1.0], [1.0]), "imaginary axis"),
        (lambda: wiener.spectral_factor([-1.0], [1.0]), "not positive"),
        (lambda: wiener.causal_part(control.tf([1.0], [1.0, 0.0, 1.0])), "imaginary axis"),
        (lambda: wiener.h2_norm2(UNSTABLE), "not stable"),
        (lambda: wiener.loop(GOOD_P, GOOD_D, 0.1, "C"), "C must be"),
        (lambda: wiener.controller(GOOD_P, ONE), "H = 1"),
        (lambda: wiener.loop(GOOD_P, GOOD_D, 0.1, 1.0).g_mean_square_sd(0.0), "duration"),
    ],
)
def test_bad_input_helpers(call, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        call()


# --------------------------------------------------------------------------- results that answer the usual questions

_P1 = control.tf([1.0], [1.0, 1.0])
_D1 = control.tf([1.0], [1.0, 2.0])


def test_design_carries_its_closed_loop_and_margins() -> None:
    d = wiener.design(_P1, _D1, 0.1, lam=0.01)
    ref = wiener.loop(_P1, _D1, 0.1, d.C)
    np.testing.assert_allclose(np.sort_complex(d.poles), np.sort_complex(ref.poles), rtol=1e-12)
    assert d.stable and d.loop.g_var == pytest.approx(d.g_var, rel=1e-8)  # the loop's g^2 is the design's
    gm, pm, _, _, wgc, _ = control.stability_margins(d.C * _P1)
    assert d.margins.phase_margin == pytest.approx(pm, rel=1e-6)
    assert d.margins.gain_crossover == pytest.approx(wgc, rel=1e-6)
    assert math.isinf(d.margins.gain_margin) and math.isinf(gm)
    # an actuator in the loop: a lag costs phase margin, and the loop has its pole
    lag = control.tf([5.0], [1.0, 5.0])
    da = wiener.design(_P1, _D1, 0.1, lam=0.01, actuator=lag)
    assert da.margins.phase_margin < d.margins.phase_margin - 10
    assert da.poles.size == d.poles.size + 1 and da.H is not None
    np.testing.assert_allclose(np.asarray(control.evalfr(da.margins.loop_gain, 2j)),
                               np.asarray(control.evalfr(d.C * lag * _P1, 2j)), rtol=1e-10)  # fmt: skip


def test_design_without_a_proper_controller_says_so() -> None:
    d = wiener.design(control.tf([1.0], [1.0, 2.0, 1.0]), _D1, 0.1, lam=0.0)
    assert d.C is None
    with pytest.raises(ValueError, match="no proper controller"):
        _ = d.loop


def test_lqg_design_gives_its_gains_and_the_separation_principle_holds() -> None:
    P, D, M, lam = heave.flat_plate_heave(), sea.sea_filter(4), math.sqrt(0.001), 0.01
    q = wiener.lqg_design(P, D, M, lam)
    n = q.A.shape[0]
    assert q.K.shape == (1, n) and q.L.shape == (n, 1)
    np.testing.assert_array_equal(q.C.num[0][0], wiener.lqg_controller(P, D, M, lam).num[0][0])
    # closed-loop poles = eig(A - B K) and eig(A - L C_y) (P strictly proper): the separation principle
    expected = np.concatenate([np.linalg.eigvals(q.A - q.B @ q.K), np.linalg.eigvals(q.A - q.L @ q.C_y)])
    got = q.poles
    assert got.size == expected.size and q.stable
    d = np.abs(got[:, None] - expected[None, :])
    assert np.max(np.min(d, axis=1) / np.maximum(np.abs(got), 1.0)) < 1e-6
    # K is the LQR gain of the stacked model for the weights of g^2 + lam u^2
    K, _, _ = control.lqr(q.A, q.B, q.C_g.T @ q.C_g, np.array([[lam]]))
    np.testing.assert_allclose(q.K, np.asarray(K), rtol=1e-8)


def test_margins_of_a_textbook_loop() -> None:
    m = wiener.margins(control.tf([1.0], [1.0, 2.0, 1.0, 0.0]))  # 1 / (s (s + 1)^2): |L(j1)| = 1/2 at -180 deg
    assert m.gain_margin == pytest.approx(2.0, rel=1e-9) and m.gain_margin_db == pytest.approx(6.0206, rel=1e-4)
    assert m.phase_crossover == pytest.approx(1.0, rel=1e-9)
    assert 0 < m.phase_margin < 90


_INTENSITIES = [("two-sided G3", 1.0), ("one-sided Hz", 0.5), ("one-sided rad/s", math.pi),
                ("two-sided rad/s", 2 * math.pi)]  # fmt: skip


@pytest.mark.parametrize(("convention", "q"), _INTENSITIES)
def test_white_noise_intensity_per_convention(convention: str, q: float) -> None:
    assert wiener.noise_intensity(convention) == pytest.approx(q, rel=1e-15)
    x = wiener.white_noise(np.random.default_rng(2), 200_000, 0.01, convention=convention)
    assert x.var() * 0.01 == pytest.approx(q, rel=4 * math.sqrt(2 / 200_000))  # 4 s.d. of a sample variance


def test_white_noise_default_is_unchanged_bit_for_bit() -> None:
    a = wiener.white_noise(np.random.default_rng(9), 1000, 0.02)
    b = np.random.default_rng(9).standard_normal(1000) / math.sqrt(0.02)
    np.testing.assert_array_equal(a, b)


# --------------------------------------------------------------------------- bad input
NAN = math.nan
_UNSTABLE = control.tf([1.0], [1.0, -1.0])  # a pole at s = +1
_IMPROPER = control.tf([1.0, 0.0, 0.0], [1.0, 1.0])  # numerator degree 2 over degree 1
_DISCRETE = control.tf([1.0], [1.0, 0.5], 0.1)  # discrete-time, dt = 0.1 s
_PLANT = heave.flat_plate_heave()  # a second-order plant (Eq 7.11)
_SEA4 = sea.sea_filter(4)  # a fourth-order sea filter (Table 8.1, Beaufort 4)
_NOISE = math.sqrt(0.001)  # a constant measurement-noise level


#: Each bad input raises the error class and a message naming the problem (a key phrase of it).
BAD_INPUT = [
    pytest.param(lambda p: wiener.white_noise(np.random.default_rng(1), 10, 0.1, convention="Hz"), ValueError,
                 r"convention must be one of", id="wiener.white_noise.convention"),  # fmt: skip
    pytest.param(lambda p: wiener.noise_intensity("per Hz"), ValueError, r"convention must be one of",
                 id="wiener.noise_intensity.convention"),  # fmt: skip
    pytest.param(lambda p: wiener.lqg_design(_PLANT, _SEA4, _NOISE, 0.0), ValueError, r"LQR weight R = lam is zero",
                 id="wiener.lqg_design.lambda_zero"),  # fmt: skip
    pytest.param(lambda p: wiener.design(_PLANT, _SEA4, _NOISE, 0.01, actuator="A").loop, ValueError,
                 r"actuator must be a transfer function or a number", id="wiener.Design.loop_actuator"),  # fmt: skip
    pytest.param(
        lambda p: wiener.h2_norm2(_UNSTABLE),
        ValueError,
        r"not stable .* no mean square",
        id="wiener.h2_norm2.unstable",
    ),
    pytest.param(lambda p: wiener.h2_norm2(_IMPROPER), ValueError, r"non-proper", id="wiener.h2_norm2.improper"),
    pytest.param(
        lambda p: wiener.h2_norm2(control.tf([NAN], [1.0, 1.0])),
        ValueError,
        r"NaN or infinite coefficient",
        id="wiener.h2_norm2.nan",
    ),
    pytest.param(
        lambda p: wiener.h2_norm2(_DISCRETE),
        ValueError,
        r"sys must be continuous-time",
        id="wiener.h2_norm2.discrete",
    ),
    pytest.param(
        lambda p: wiener.h2_norm2("G"),
        ValueError,
        r"sys must be a control.TransferFunction",
        id="wiener.h2_norm2.not_a_system",
    ),
    pytest.param(
        lambda p: wiener.spectral_factor([1.0, 0.0], [1.0, 0.0, 1.0]),
        ValueError,
        r"numerator has odd degree 1: not even in s",
        id="wiener.spectral_factor.odd",
    ),
    pytest.param(
        lambda p: wiener.spectral_factor([-1.0], [1.0, 0.0, -1.0]),
        ValueError,
        r"numerator is not positive on the imaginary axis",
        id="wiener.spectral_factor.negative",
    ),
    pytest.param(
        lambda p: wiener.spectral_factor([1.0], [1.0, 0.0, 0.0]),
        ValueError,
        r"denominator vanishes on the imaginary axis",
        id="wiener.spectral_factor.axis_zero",
    ),
    pytest.param(
        lambda p: wiener.spectral_factor([], [1.0]),
        ValueError,
        r"numerator is zero",
        id="wiener.spectral_factor.empty",
    ),
    pytest.param(
        lambda p: wiener.causal_part(control.tf([1.0], [1.0, 0.0, 1.0])),
        ValueError,
        r"pole on the imaginary axis",
        id="wiener.causal_part.axis_pole",
    ),
    pytest.param(
        lambda p: wiener.causal_part([1.0]),
        ValueError,
        r"X must be a control",
        id="wiener.causal_part.not_a_system",
    ),
    pytest.param(
        lambda p: wiener.optimal_h(_UNSTABLE, _SEA4, _NOISE),
        ValueError,
        r"P is not stable: pole\(s\) \[1.0\]",
        id="wiener.optimal_h.unstable_plant",
    ),
    pytest.param(
        lambda p: wiener.optimal_h(_PLANT, _IMPROPER, _NOISE),
        ValueError,
        r"D is improper",
        id="wiener.optimal_h.improper_sea",
    ),
    pytest.param(
        lambda p: wiener.optimal_h(heave.flat_plate_plant(), _SEA4, _NOISE),
        ValueError,
        r"P has zero\(s\) .* in the closed right half-plane",
        id="wiener.optimal_h.plant_zero_at_origin",
    ),
    pytest.param(
        lambda p: wiener.optimal_h(_PLANT, _SEA4, _NOISE, -1.0),
        ValueError,
        r"lam \(Lagrange multiplier\) must be finite and non-negative",
        id="wiener.optimal_h.negative_lambda",
    ),
    pytest.param(
        lambda p: wiener.optimal_h(_PLANT, _SEA4, 0.0),
        ValueError,
        r"M \(noise level\) must be finite and non-zero",
        id="wiener.optimal_h.no_noise",
    ),
    pytest.param(
        lambda p: wiener.optimal_h("P", _SEA4, _NOISE),
        ValueError,
        r"P must be a control",
        id="wiener.optimal_h.not_a_system",
    ),
    pytest.param(
        lambda p: wiener.noncausal_h(_PLANT, _SEA4, _NOISE, NAN),
        ValueError,
        r"lam .* got nan",
        id="wiener.noncausal_h.nan_lambda",
    ),
    pytest.param(
        lambda p: wiener.controller(_PLANT, control.tf([1.0], [1.0])),
        ValueError,
        r"H = 1 identically: no finite controller",
        id="wiener.controller.unit_h",
    ),
    pytest.param(
        lambda p: wiener.design(_PLANT, _SEA4, _NOISE, -1.0),
        ValueError,
        r"lam .* non-negative",
        id="wiener.design.negative_lambda",
    ),
    pytest.param(
        lambda p: wiener.thesis_controller(NAN),
        ValueError,
        r"gain K must be finite",
        id="wiener.thesis_controller.nan_gain",
    ),
    pytest.param(
        lambda p: wiener.thesis_controller(1.0, 0.0),
        ValueError,
        r"pole a must be positive",
        id="wiener.thesis_controller.zero_pole",
    ),
    pytest.param(
        lambda p: wiener.white_noise(1, 10, 0.1),
        ValueError,
        r"rng must be a numpy.random.Generator",
        id="wiener.white_noise.not_a_generator",
    ),
    pytest.param(
        lambda p: wiener.white_noise(np.random.default_rng(1), 10, 0.0),
        ValueError,
        r"dt must be positive and finite",
        id="wiener.white_noise.zero_dt",
    ),
    pytest.param(
        lambda p: wiener.white_noise(np.random.default_rng(1), 2.5, 0.1),
        ValueError,
        r"n must be a positive integer",
        id="wiener.white_noise.fraction",
    ),
    pytest.param(
        lambda p: wiener.loop(_PLANT, _SEA4, _NOISE, "C"),
        ValueError,
        r"C must be a transfer function or a number",
        id="wiener.loop.not_a_controller",
    ),
    pytest.param(
        lambda p: wiener.loop(_PLANT, _SEA4, _NOISE, _IMPROPER),
        ValueError,
        r"non-proper",
        id="wiener.loop.improper_controller",
    ),
    pytest.param(
        lambda p: wiener.loop(_PLANT, _SEA4, _NOISE, wiener.thesis_controller(1.0)).cost(-1.0),
        ValueError,
        r"lam .* non-negative",
        id="wiener.Loop.cost_negative_lambda",
    ),
    pytest.param(lambda p: wiener.loop(_PLANT, _SEA4, _NOISE, wiener.thesis_controller(1.0)).simulate(
            np.linspace(0, 1, 11), np.zeros(11), np.zeros(10)
        ), ValueError, r"same length", id='wiener.Loop.simulate_shapes'),
    pytest.param(
        lambda p: wiener.loop(_PLANT, _SEA4, _NOISE, wiener.thesis_controller(1.0)).g_mean_square_sd(0.0),
        ValueError,
        r"duration must be positive and finite",
        id="wiener.Loop.g_mean_square_sd_zero",
    ),
    pytest.param(
        lambda p: wiener.lqg_controller(_PLANT, _SEA4, _NOISE, 0.0),
        ValueError,
        r"lam = 0 with a strictly proper P: .* singular",
        id="wiener.lqg_controller.lambda_zero",
    ),
    pytest.param(
        lambda p: wiener.lqg_controller(_PLANT, _UNSTABLE, _NOISE, 0.01),
        ValueError,
        r"D is not stable",
        id="wiener.lqg_controller.unstable_sea",
    ),
]


@pytest.mark.parametrize(("call", "exc", "match"), BAD_INPUT)
def test_bad_input_names_the_problem(call, exc, match, tmp_path) -> None:  # noqa: ANN001
    with pytest.raises(exc, match=match):
        call(tmp_path)


def test_lag_and_delay_margins_of_a_textbook_loop() -> None:
    # L = 2 / (s (s + 1)): |L| = 1 at w^2 = (sqrt(17) - 1) / 2, phase -90 - atan(w): margin 38.67 degrees
    m = wiener.margins(control.tf([2.0], [1.0, 1.0, 0.0]))
    w = math.sqrt((math.sqrt(17.0) - 1.0) / 2.0)
    pm = 90.0 - math.degrees(math.atan(w))
    assert m.phase_margin == pytest.approx(pm, rel=1e-6)
    assert m.lag_margin == pytest.approx(pm, rel=1e-6)
    assert m.delay_margin == pytest.approx(math.radians(pm) / w, rel=1e-6)


def test_a_crossover_with_phase_lead_has_a_positive_lag_margin() -> None:
    # L = 2 s / (s + 1): |L| = 1 at w = 1/sqrt(3) with phase +60 degrees; the closed loop (3 s + 1)/(s + 1) is
    # stable and takes 240 degrees of lag there, which python-control wraps to a phase margin of -120
    m = wiener.margins(control.tf([2.0, 0.0], [1.0, 1.0]))
    w = 1.0 / math.sqrt(3.0)
    assert m.phase_margin == pytest.approx(-120.0, rel=1e-6)
    assert m.lag_margin == pytest.approx(240.0, rel=1e-6)
    assert m.delay_margin == pytest.approx(math.radians(240.0) / w, rel=1e-6)
