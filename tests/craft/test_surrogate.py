"""Tests of hoverlib.craft.surrogate: shapes, seeds, stated noise level, labelled "surrogate"."""

from __future__ import annotations

import inspect

import control
import numpy as np
import pytest

from hoverlib.craft import surrogate as S
from hoverlib.ident.experiment import Experiment

GENERATORS = [
    S.surrogate_g_alpha_random,
    S.surrogate_inner_loop_step,
    S.surrogate_cushion_pressure_step,
    lambda **kw: S.surrogate_release_test(-4.0, **kw),
    lambda **kw: S.surrogate_waves_10ft("third_order", **kw),
    lambda **kw: S.surrogate_waves_10ft("flat_plate", **kw),
    lambda **kw: S.surrogate_waves_10ft("closed_loop", **kw),
    S.surrogate_waves_3p3ft,
    S.surrogate_cushion_craft_blade,
    S.surrogate_cushion_craft_release,
]


@pytest.fixture(scope="module", params=range(len(GENERATORS)))
def exp(request) -> Experiment:
    return GENERATORS[request.param]()


def test_every_public_function_says_surrogate() -> None:
    for name in S.__all__:
        obj = getattr(S, name)
        if inspect.isfunction(obj) and name.startswith("surrogate_"):
            assert "surrogate" in (obj.__doc__ or "").lower(), name
    assert "surrogate" in S.__doc__.lower()


def test_labelled_surrogate(exp: Experiment) -> None:
    assert exp.surrogate
    assert "surrogate" in exp.name and exp.description.startswith("surrogate")


def test_shapes_and_sampling(exp: Experiment) -> None:
    n = exp.t.size
    assert 100 <= n <= 5000
    np.testing.assert_allclose(np.diff(exp.t), exp.dt, rtol=1e-9)
    assert exp.u.shape == (n,)
    for k, y in exp.traces.items():
        assert y.shape == (n,) and exp.clean[k].shape == (n,)
        assert exp.input_of(k).shape == (n,)
        t, u, yy = exp[k]
        assert t.shape == u.shape == yy.shape == (n,)
        assert isinstance(exp.true_model[k], control.TransferFunction)


def test_noise_level_as_stated(exp: Experiment) -> None:
    for k, y in exp.traces.items():
        rms = np.sqrt(np.mean(exp.clean[k] ** 2))
        assert exp.noise_sd[k] == pytest.approx(exp.noise * rms)
        resid = y - exp.clean[k]
        # sample standard deviation within 4 standard errors of the stated one
        assert np.std(resid) == pytest.approx(exp.noise_sd[k], rel=4 / np.sqrt(2 * y.size))


def test_sampling_rate_and_noise_sd_follow_from_the_record() -> None:
    assert S.surrogate_release_test(-4.0).dt == pytest.approx(2.5e-4)
    assert S.surrogate_g_alpha_random(dt=2e-3, bandwidth_hz=100.0).dt == pytest.approx(2e-3)
    e = S.surrogate_waves_3p3ft()
    # clean-only components (heave without pitching, the pitching itself) are not recorded
    assert set(e.noise_sd) == set(e.traces) == {"acceleration"}
    assert {"heave_only", "pitching"} <= set(e.clean)
    np.testing.assert_allclose(e.clean["heave_only"] + e.clean["pitching"], e.clean["acceleration"])
    assert "noise 5 % of rms" in S.surrogate_g_alpha_random(noise=0.05).description


def test_seed_reproducible_and_distinct() -> None:
    a, b = S.surrogate_g_alpha_random(rng=5), S.surrogate_g_alpha_random(rng=5)
    c = S.surrogate_g_alpha_random(rng=6)
    np.testing.assert_array_equal(a.y, b.y)
    np.testing.assert_array_equal(a.u, b.u)
    assert not np.allclose(a.y, c.y)
    w1, w2 = S.surrogate_waves_10ft(rng=1), S.surrogate_waves_10ft(rng=1)
    np.testing.assert_array_equal(w1.traces["acceleration"], w2.traces["acceleration"])


def test_noise_free_trace_is_the_true_model() -> None:
    e = S.surrogate_inner_loop_step(noise=0.0)
    for k, g in e.true_model.items():
        _, y = control.step_response(g, e.t)
        np.testing.assert_allclose(e.clean[k], y, atol=1e-6)
        assert e.clean[k][-1] == pytest.approx(1.0, abs=1e-2)  # normalised


def test_release_first_swing_is_the_linear_model() -> None:
    for off in (-4.0, 4.0):
        e = S.surrogate_release_test(off, noise=0.0)
        zeta = S.ZETA_RISE if off < 0 else S.ZETA_DROP
        first = e.t < np.pi / (S.WN_RELEASE * np.sqrt(1 - zeta**2)) - 0.001
        for k in ("p_cushion", "height"):
            _, y = control.step_response(e.true_model[k], e.t)
            np.testing.assert_allclose(e.clean[k][first], y[first], atol=1e-6)


def test_releases_are_six_with_distinct_seeds() -> None:
    rel = S.surrogate_release_tests()
    assert len(rel) == 6 and len({r.description.rsplit("seed ", 1)[1] for r in rel}) == 6
    assert [r.name for r in rel][0] == "surrogate release -6 mm"


def test_hold_is_the_experiments_input_hold() -> None:
    z, f = S.surrogate_g_alpha_random(hold="zoh"), S.surrogate_g_alpha_random(hold="foh")
    assert (z.hold, f.hold) == ("zoh", "foh")
    assert np.array_equal(z.u, f.u) and not np.allclose(z.clean["alpha"], f.clean["alpha"])


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: S.surrogate_g_alpha_random(noise=-0.1), "noise"),
        (lambda: S.surrogate_g_alpha_random(bandwidth_hz=600), "Nyquist"),
        (lambda: S.surrogate_g_alpha_random(dt=0.0), "dt"),
        (lambda: S.surrogate_g_alpha_random(hold="cubic"), "hold"),
        (lambda: S.surrogate_g_alpha_random(duration_s=-1.0), "duration"),
        (lambda: S.surrogate_waves_10ft("fourth_order"), "model must be"),
        (lambda: S.surrogate_release_test(0.0), "non-zero offset"),
        (lambda: S.add_noise(np.ones(3), -1.0, 0), "noise"),
        (lambda: S.add_noise([1.0, np.nan], 0.1, 0), "NaN"),
        (lambda: S.surrogate_experiment(S.models.G_LC(), np.arange(5.0), np.ones(4), 0.1, 0), "lengths"),
        (lambda: S.normalised(S.control.tf([1.0], [1.0, 0.0])), "normalise"),
    ],
)
def test_bad_input_names_the_problem(call, match) -> None:
    with pytest.raises(ValueError, match=match):
        call()


def test_unknown_trace_is_a_key_error() -> None:
    with pytest.raises(KeyError, match="no trace"):
        S.surrogate_g_alpha_random().input_of("p_cushion")


def test_surrogate_closed_loop_model_is_the_series_lag_reading() -> None:
    """The Chapter 7 surrogate of Fig 7.11 simulates 10/(s+10) (14s+380)/(s^2+14s+380)."""
    e = S.surrogate_waves_10ft("closed_loop", noise=0.0)
    g = e.true_model["height"]
    ref = control.tf([10.0], [1.0, 10.0]) * control.tf([14.0, 380.0], [1.0, 14.0, 380.0])
    s = np.array([1j, 10j, 30j, 2.0 + 5j])
    np.testing.assert_allclose([complex(g(x)) for x in s], [complex(ref(x)) for x in s], rtol=1e-13)
