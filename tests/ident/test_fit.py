"""Tests of hoverlib.ident: the fits, the chain, the parametrisations and the start estimate (Chapter 3)."""

from __future__ import annotations

import warnings

import control
import numpy as np
import pytest

from hoverlib import ident, lti
from hoverlib.chapters.appE import perturbed_start
from hoverlib.craft.surrogate import surrogate_experiment
from hoverlib.ident import chain
from hoverlib.ident.experiment import Experiment, random_binary_input
from hoverlib.ident.parametrisation import Parametrisation
from hoverlib.lti.factors import pole_error
from hoverlib.thesis.models import C_7_11, G_alpha

FLAT = control.tf([676.0], C_7_11)  # flat-plate model, Eq 7.11, unit DC gain


def _data(sys, n=400, dt=0.004, inp="step", noise=0.0, seed=0, hold="zoh"):
    rng = np.random.default_rng(seed)
    t = np.arange(n) * dt
    u = np.ones(n) if inp == "step" else random_binary_input(n, rng, samples_per_level=5)
    return surrogate_experiment(sys, t, u, noise, rng, hold=hold)


# --------------------------------------------------------------------------- costs


def test_cost_eq_3_12_by_hand():
    assert ident.cost([1.0, 2.0, 3.0], [1.0, 1.0, 1.0]) == 5.0
    assert ident.cost([1.0, 2.0, 3.0], [1.0, 1.0, 1.0], [1.0, 2.0, 0.5]) == 4.0


def test_multi_trace_cost_eqs_3_13_3_14_by_hand():
    ye = [np.array([1.0, 2.0]), np.array([0.0, 3.0, 1.0])]
    ym = [np.array([1.0, 1.0]), np.array([1.0, 1.0, 1.0])]
    # eps_1 = 0 + 1 = 1, eps_2 = 1 + 4 + 0 = 5
    assert ident.multi_trace_cost(ye, ym) == 6.0
    assert ident.multi_trace_cost(ye, ym, [2.0, 0.5]) == 2.0 * 1 + 0.5 * 5
    sw = [np.array([1.0, 3.0]), np.array([0.0, 1.0, 1.0])]
    assert ident.multi_trace_cost(ye, ym, [1.0, 1.0], sw) == 3.0 + 4.0


# --------------------------------------------------------------------------- parametrisations


@pytest.mark.parametrize("kind", ["poles_zeros", "coefficients"])
def test_parametrisation_round_trip_eq_7_1(kind):
    g = G_alpha()
    par = Parametrisation(kind, 1, 6, g)
    back = par.to_tf(par.x_start)
    assert pole_error(back, g) < 1e-10
    assert np.isclose(control.dcgain(back), control.dcgain(g), rtol=1e-10)
    if kind == "poles_zeros":
        assert (par.n_rp, par.n_cp, par.n_rz) == (2, 2, 1)


def test_poles_zeros_parametrisation_is_stable_by_construction():
    par = Parametrisation("poles_zeros", 2, 5, control.tf(np.poly([-1, -2]), np.poly([-1, -2, -3, -4, -5])))
    rng = np.random.default_rng(3)
    for _ in range(50):
        _, poles, _ = par.zpk(par.x_start + 3 * rng.standard_normal(par.size))
        assert all(p.real < 0 for p in poles)


# --------------------------------------------------------------------------- searches


@pytest.mark.parametrize("method", ident.METHODS)
def test_exact_recovery_second_order_each_search(method):
    exp = _data(FLAT, n=300, inp="random")
    x0 = control.tf([500.0], [1.0, 8.0, 500.0])  # a start 15-25 % off
    res = ident.fit_tf(exp, 0, 2, method=method, x0=x0)
    assert res.method == method and res.nfev > 0
    assert pole_error(res.zpk, FLAT) < 1e-5
    assert np.isclose(res.zpk.static_gain, 1.0, rtol=1e-5)
    assert res.cost < 1e-8 * res.start_cost
    assert isinstance(res.sys, control.TransferFunction)


def test_coefficient_parametrisation_fit():
    exp = _data(FLAT, n=300, inp="random")
    res = ident.fit_tf(exp, 0, 2, x0=control.tf([500.0], [1.0, 8.0, 500.0]), parametrisation="coefficients",
                       method="least_squares")  # fmt: skip
    assert np.allclose(res.sys.den[0][0], C_7_11, rtol=1e-6)
    assert res.x.size == 3


G3 = control.tf([5.0, 50.0], np.polymul([1, 2], [1, 2, 26]))
HELD_OUT = {
    "first order": (control.tf([2.0], [0.5, 1.0]), 0, 1, 0.02, "step"),
    "second real": (control.tf([6.0], [1.0, 5.0, 6.0]), 0, 2, 0.01, "step"),
    "second complex (Eq 7.11)": (FLAT, 0, 2, 0.004, "step"),
    "third, zero": (G3, 1, 3, 0.01, "random"),
    "fourth, two zeros": (control.tf([0.25, -0.75, 25.0], np.polymul([1, 1, 25], [1, 4, 100])), 2, 4, 0.005, "random"),
}


@pytest.mark.parametrize("name", list(HELD_OUT))
def test_recovery_from_no_guess(name):
    """x0=None: SRIVC start then least squares; 1 % noise; poles within 2 %, gain 1 %."""
    sys, nz, npl, dt, inp = HELD_OUT[name]
    exp = _data(sys, n=500, dt=dt, inp=inp, noise=0.01, seed=7)
    res = ident.fit_tf(exp, nz, npl, method="least_squares")
    assert pole_error(res.zpk, sys) < 0.02
    assert np.isclose(res.zpk.static_gain, control.dcgain(sys), rtol=0.01)


def test_start_estimate_alone_recovers_eq_7_1_noiseless():
    from hoverlib.ident.start_estimate import start_estimate

    g = G_alpha() / control.dcgain(G_alpha())
    exp = _data(g, n=300, dt=0.003, inp="random")
    assert pole_error(start_estimate([exp], 1, 6), g) < 1e-6


def test_powell_from_no_guess_flat_plate_noisy():
    exp = _data(FLAT, n=500, inp="random", noise=0.02, seed=4)
    res = ident.fit_tf(exp, 0, 2, method="powell")
    assert res.success and pole_error(res.zpk, FLAT) < 0.01
    assert res.cost <= res.start_cost


def test_unstable_start_is_reflected():
    exp = _data(FLAT, n=300, inp="random")
    res = ident.fit_tf(exp, 0, 2, x0=control.tf([676.0], [1.0, -10.92, 676.0]))
    assert np.all(control.poles(res.start).real < 0)
    assert pole_error(res.zpk, FLAT) < 1e-5


def test_multi_experiment_fit_with_trace_weights():
    e1 = _data(FLAT, n=300, inp="step", noise=0.01, seed=1)
    e2 = _data(FLAT, n=300, inp="random", noise=0.01, seed=2)
    res = ident.fit_tf([e1, e2], 0, 2, trace_weights=[1.0, 2.0], method="least_squares")
    ym = [lti.simulate(res.sys, e.t, e.u) for e in (e1, e2)]
    assert np.isclose(res.cost, ident.multi_trace_cost([e1.y, e2.y], ym, [1.0, 2.0]), rtol=1e-9)
    assert pole_error(res.zpk, FLAT) < 0.01


def test_per_sample_weights_eq_3_12_and_window():
    e = _data(FLAT, n=300, inp="random", noise=0.01, seed=3)
    res = ident.fit_tf(e.weighted_from(0.0).window(stop=e.t[149]), 0, 2, method="least_squares")
    w = np.where(np.arange(300) < 150, 1.0, 0.0)  # only the first half counts
    ew = Experiment(e.t, e.u, e.y, weights={"y": w})
    res_w = ident.fit_tf(ew, 0, 2, method="least_squares")
    assert np.isclose(res_w.cost, ident.cost(e.y, lti.simulate(res_w.sys, e.t, e.u), w), rtol=1e-9)
    assert pole_error(res.zpk, res_w.zpk) < 1e-6


def test_zpk_is_the_factored_fit():
    e = _data(G3, n=500, dt=0.01, inp="random", noise=0.01, seed=7)
    res = ident.fit_tf(e, 1, 3, method="least_squares")
    z, p, k = res.zpk
    y = lti.simulate_zpk(z, p, k, e.t, e.u)
    assert lti.relative_error(y, lti.simulate(res.sys, e.t, e.u)) < 1e-9
    assert res.zpk.printed().pole_quads and res.zpk.printed().real_poles.size == 1


def test_hold_is_an_argument_and_changes_the_fit():
    g = G_alpha() / control.dcgain(G_alpha())
    e = _data(g, n=250, inp="random", noise=0.0, seed=5, hold="zoh")
    same = ident.fit_tf(e, 1, 6, method="least_squares")
    other = ident.fit_tf(e, 1, 6, method="least_squares", hold="foh")
    assert same.hold == ["zoh"] and other.hold == ["foh"]
    assert pole_error(same.zpk, g) < 1e-6
    assert pole_error(other.zpk, g) > 1e-3  # the wrong hold biases the fit


def test_initial_state_estimation_fits_a_record_cut_in_motion():
    e = _data(FLAT, n=600, dt=0.004, inp="random", noise=0.0, seed=2)
    cut = e.window(start=e.t[200])
    assert pole_error(ident.fit_tf(cut, 0, 2, method="least_squares").zpk, FLAT) > 1e-3
    res = ident.fit_tf(cut, 0, 2, method="least_squares", initial_state=True)
    assert pole_error(res.zpk, FLAT) < 1e-6


def test_covariance_matches_the_cramer_rao_bound():
    g = G_alpha() / control.dcgain(G_alpha())
    e = _data(g, n=250, inp="random", noise=0.02, seed=9)
    res = ident.fit_tf(e, 1, 6, method="least_squares")
    assert res.cov.shape == (8, 8) and np.all(np.isfinite(res.cov))
    assert np.allclose(res.cov, res.cov.T)
    q = lambda m: m.printed().pole_quads[1][1]  # noqa: E731
    sd_fit, sd_cr = res.sd(q), res.cramer_rao(g).sd(q)
    assert 0.7 < sd_fit / sd_cr < 1.4
    assert res.noise_sd[0] == pytest.approx(e.noise_sd["y"], rel=0.15)


def test_unstable_plant_data_is_flagged():
    g = control.tf([1.0], [1.0, -2.0])
    e = _data(g, n=200, dt=0.01, inp="step", noise=0.01, seed=1)
    with pytest.warns(ident.UnstableDataWarning, match="unstable"):
        res = ident.fit_tf(e, 0, 1, method="least_squares")
    assert not res.success


def test_a_fit_that_ends_at_the_stability_bound_is_flagged_naming_the_parameter():
    """Step data of 9/(s^2 - s + 9): the stable model's best fit is a pair on the imaginary axis (zeta -> 0)."""
    t = np.arange(4000) * 1e-3
    u = np.ones_like(t)
    y = lti.simulate(control.tf([9.0], [1.0, -1.0, 9.0]), t, u)
    res = ident.fit_tf([(t, u, y)], 0, 2)
    assert not res.success and res.message.startswith("at the stability bound")
    assert "'ln zeta_1'" in res.message and "damping ratio of pole pair 1" in res.message
    zeta = res.summary().table.loc["pole pair 1: zeta", "value"]
    assert zeta < 1e-6  # the bound the search ended on
    assert str(res.summary()).startswith("fit: FLAGGED: at the stability bound")


def test_a_chain_fit_that_ends_at_the_stability_bound_is_flagged():
    t = np.arange(3000) * 1e-3
    u = np.ones_like(t)
    g1, g2 = control.tf([10.0], [1.0, 10.0]), control.tf([9.0], [1.0, -1.0, 9.0])
    e = Experiment(t, u, {"y1": lti.simulate(g1, t, u), "y2": lti.simulate(g1 * g2, t, u)})
    res = ident.fit_chain(e, [None, (0, 2)], known={0: g1})
    assert not res.success and "block 1: parameter 'ln zeta_1'" in res.message


def test_a_lightly_damped_stable_fit_is_not_at_the_bound():
    """zeta = 0.02 over a 4 s record (decay zeta omega T = 0.24) is far from the bound of 1e-3."""
    t = np.arange(4000) * 1e-3
    u = np.ones_like(t)
    y = lti.simulate(control.tf([9.0], [1.0, 0.12, 9.0]), t, u)
    with warnings.catch_warnings():
        warnings.simplefilter("error", ident.UnstableDataWarning)
        res = ident.fit_tf([(t, u, y)], 0, 2)
    assert res.success and "stability bound" not in res.message


def test_stable_noisy_data_is_not_flagged():
    e = _data(FLAT, n=500, inp="random", noise=0.05, seed=4)
    with warnings.catch_warnings():
        warnings.simplefilter("error", ident.UnstableDataWarning)
        assert ident.fit_tf(e, 0, 2, method="least_squares").success


# --------------------------------------------------------------------------- chains


def test_fit_chain_two_blocks_both_unknown():
    g1 = control.tf([10.0], [1.0, 10.0])
    t = np.arange(400) * 0.003
    u = random_binary_input(t.size, 0, samples_per_level=8)
    e = Experiment(t, u, {"y1": lti.simulate(g1, t, u), "y2": lti.simulate(g1 * FLAT, t, u)})
    res = chain.fit_chain(e, [(0, 1), (0, 2)], method="least_squares")
    assert pole_error(res.zpks[0], g1) < 1e-6 and pole_error(res.zpks[1], FLAT) < 1e-6
    assert res.cost < 1e-12
    assert pole_error(res.sys, g1 * FLAT) < 1e-6


def test_fit_chain_known_first_block_cost_and_covariance():
    g1 = control.tf([10.0], [1.0, 10.0])
    rng = np.random.default_rng(5)
    t = np.arange(400) * 0.003
    u = np.ones_like(t)
    y1, y2 = (surrogate_experiment(g, t, u, 0.01, rng).y for g in (g1, g1 * FLAT))
    e = Experiment(t, u, {"y1": y1, "y2": y2})
    res = chain.fit_chain(e, [None, (0, 2)], known={0: g1}, trace_weights=[1.0, 3.0])
    assert pole_error(res.zpks[0], g1) == 0 and pole_error(res.zpks[1], FLAT) < 0.01
    ym = [lti.simulate(g1, t, u), lti.simulate(res.sys, t, u)]
    assert np.isclose(res.cost, ident.multi_trace_cost([y1, y2], ym, [1.0, 3.0]), rtol=1e-6)
    assert res.cov.shape == (3, 3) and np.all(np.isfinite(res.cov))
    assert ident.fit_chain is chain.fit_chain


# --------------------------------------------------------------------------- bad input, one table per public function

T = np.arange(50) * 0.01
U = np.ones(50)
Y = 1 - np.exp(-T)


def _bad(a, i=3):
    a = a.copy()
    a[i] = np.nan
    return a


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: ident.fit_tf((T, U, Y[:-1]), 0, 1), "samples but t has"),
        (lambda: ident.fit_tf((T, U, _bad(Y)), 0, 1), r"trace 'y' contains 1 NaN"),
        (lambda: ident.fit_tf((T, _bad(U), Y), 0, 1), r"u contains 1 NaN"),
        (lambda: ident.fit_tf((T, U * np.inf, Y), 0, 1), "infinite"),
        (lambda: ident.fit_tf((T + np.r_[0, 0.003, np.zeros(48)], U, Y), 0, 1), "uniformly spaced"),
        (lambda: ident.fit_tf((T, U * 0, Y), 0, 1), "input .* is zero"),
        (lambda: ident.fit_tf((T, U, Y * 0), 0, 1), "output trace .* is zero"),
        (lambda: ident.fit_tf(Experiment(T, U, Y, weights={"y": 0 * U}), 0, 1), "weights .* are all zero"),
        (lambda: ident.fit_tf((T, U, Y), 0, 1, trace_weights=[0.0]), "all zero"),
        (lambda: ident.fit_tf((T, U, Y), 3, 2), "improper"),
        (lambda: ident.fit_tf((T[:6], U[:6], Y[:6]), 1, 2), "too few samples"),
        (lambda: ident.fit_tf((T, U, Y), 0, 1, method="newton"), "method"),
        (lambda: ident.fit_tf((T, U, Y), 0, 1, parametrisation="poles"), "parametrisation"),
        (lambda: ident.fit_tf((T, U, Y), 0, 1, hold="cubic"), "hold"),
        (lambda: ident.fit_tf((T, U, Y), 0, 1, trace_weights=[1.0, 1.0]), "trace_weights"),
        (lambda: ident.fit_tf((T, U, Y), 0, 0), "n_poles"),
        (lambda: ident.fit_tf((T, U, Y), 0.5, 1), "integers"),
        (lambda: ident.fit_tf((T, U, Y), 0, 1, x0=[1.0, 2.0, 3.0]), "x0 has"),
        (lambda: ident.fit_tf((T, U, Y), 0, 1, x0=[1.0, np.nan]), "x0 contains"),
        (lambda: ident.cost([1.0, 2.0], [1.0]), "shapes"),
        (lambda: ident.cost([1.0, np.nan], [1.0, 1.0]), "y_e contains NaN"),
        (lambda: ident.cost([1.0, 2.0], [1.0, 1.0], [1.0, -1.0]), "non-negative"),
        (lambda: ident.multi_trace_cost([Y], [Y], [1.0, 2.0]), "trace_weights"),
        (lambda: ident.multi_trace_cost([Y], [Y, Y]), "model traces"),
    ],
)
def test_fit_tf_and_costs_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


E2 = Experiment(T, U, {"a": Y, "b": Y})


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: chain.fit_chain((T, U, Y), [(0, 1)]), "needs an Experiment"),
        (lambda: chain.fit_chain(E2, []), "orders is empty"),
        (lambda: chain.fit_chain(E2, [(0, 1)]), "outputs for 1 blocks"),
        (lambda: chain.fit_chain(E2, [None, None], known={0: FLAT, 1: FLAT}), "every block is known"),
        (lambda: chain.fit_chain(E2, [(0, 1), (0, 1)], outputs=[None, "b"]), "not recorded"),
        (lambda: chain.fit_chain(E2, [(0, 1), (0, 1)], known={3: FLAT}), "block index"),
        (lambda: chain.fit_chain(E2, [(0, 1), (0, 1)], known={0: FLAT}, x0={0: FLAT}), "both known"),
        (lambda: chain.fit_chain(E2, [(0, 1), None]), "no orders"),
        (lambda: chain.fit_chain(E2, [(0, 1), (0, 1)], outputs=[None, None]), "no trace"),
        (lambda: chain.fit_chain(E2, [(0, 1), (0, 1)], method="newton"), "method"),
        (lambda: chain.fit_chain(Experiment(T, U, {"a": Y, "b": 0 * Y}), [(0, 1), (0, 1)]), "zero"),
    ],
)
def test_fit_chain_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: Parametrisation("poles", 0, 1, FLAT), "parametrisation"),
        (lambda: Parametrisation("poles_zeros", 0, 1, FLAT), "expected"),
        (lambda: Parametrisation("poles_zeros", 0, 2, FLAT).pack(control.tf([1.0], [1.0, -1.0, 4.0])), "unstable"),
        (lambda: Parametrisation("poles_zeros", -1, 2, FLAT), "non-negative"),
        (lambda: perturbed_start("G", 0.1, 0), "TransferFunction"),
    ],
)
def test_parametrisation_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


# --------------------------------------------------------------------------- summaries in the user's terms

#: A model with a real zero and a complex pole pair: DC gain 2, zero at -4, omega_n = 3 rad/s, zeta = 0.2
TRUTH = control.tf([4.5, 18.0], [1.0, 1.2, 9.0])


def _noisy(sys, seed: int, noise: float = 0.01):
    t = np.arange(600) * 0.01
    u = np.ones_like(t)
    rng = np.random.default_rng(seed)
    return Experiment(t, u, lti.simulate(sys, t, u) + rng.normal(0.0, noise, t.size))


def test_summary_names_the_users_quantities_with_sd_and_intervals():
    res = ident.fit_tf(_noisy(TRUTH, 3), 1, 2)
    s = res.summary()
    tab = s.table
    assert list(tab.index) == ["DC gain", "pole pair 1: omega_n", "pole pair 1: zeta", "zero 1"]
    truth = {"DC gain": 2.0, "pole pair 1: omega_n": 3.0, "pole pair 1: zeta": 0.2, "zero 1": -4.0}
    for name, value in truth.items():
        r = tab.loc[name]
        assert r["sd"] > 0
        assert abs(r["value"] - value) < 4 * r["sd"], name  # the truth within 4 s.d.
        z = (r["upper"] - r["value"]) / r["sd"]
        assert z == pytest.approx(1.959964, rel=1e-5) and r["lower"] < r["value"] < r["upper"]
    # the covariance of the quantities and of the parameters, named, consistent with the s.d.
    assert list(s.covariance.index) == list(tab.index) == list(s.covariance.columns)
    np.testing.assert_allclose(np.sqrt(np.diag(s.covariance)), tab["sd"], rtol=1e-12)
    np.testing.assert_allclose(s.covariance, s.covariance.T, rtol=1e-12)
    assert list(s.parameters.index) == res.names == ["K", "tau_1", "ln omega_1", "ln zeta_1"]
    np.testing.assert_array_equal(s.parameter_covariance.to_numpy(), res.cov)
    # the same s.d. as the delta method on the factored form (the idiom it replaces)
    sd_wn = res.sd(lambda m: m.printed().pole_quadratics()[0][1] ** 0.5)
    assert tab.loc["pole pair 1: omega_n", "sd"] == pytest.approx(sd_wn, rel=1e-6)
    wide = res.summary(level=0.99).table
    assert (wide["upper"] - wide["value"]).iloc[0] / tab["sd"].iloc[0] == pytest.approx(2.575829, rel=1e-5)
    text = str(s)
    assert text.splitlines()[0] == "fit: converged" and "95 % interval" in text and "pole pair 1: zeta" in text


def test_summary_sd_matches_the_spread_over_noise_realisations():
    """The summary's s.d. of omega_n is the scatter of omega_n over independent noisy records (to sampling error)."""
    key = "pole pair 1: omega_n"
    wn = [ident.fit_tf(_noisy(TRUTH, seed, 0.03), 1, 2).summary().table.loc[key] for seed in range(40)]
    spread = np.std([r["value"] for r in wn], ddof=1)
    predicted = np.mean([r["sd"] for r in wn])
    assert spread == pytest.approx(predicted, rel=0.35)  # 40 samples: the s.d. of a sample s.d. is about 11 %


def test_summary_of_a_chain_fit_names_each_block():
    t = np.arange(400) * 0.003
    u = np.ones_like(t)
    g1, g2 = control.tf([10.0], [1.0, 10.0]), control.tf([676.0], [1.0, 10.92, 676.0])
    rng = np.random.default_rng(2)
    e = Experiment(t, u, {"y1": lti.simulate(g1, t, u) + rng.normal(0, 0.005, t.size),
                          "y2": lti.simulate(g1 * g2, t, u) + rng.normal(0, 0.005, t.size)})  # fmt: skip
    res = ident.fit_chain(e, [(0, 1), (0, 2)])
    tab = res.summary().table
    assert list(tab.index) == ["G_1 (y1): DC gain", "G_1 (y1): pole 1", "G_2 (y2): DC gain",
                               "G_2 (y2): pole pair 1: omega_n", "G_2 (y2): pole pair 1: zeta"]  # fmt: skip
    wn = tab.loc["G_2 (y2): pole pair 1: omega_n"]
    assert abs(wn["value"] - 26.0) < 4 * wn["sd"]
    assert res.names[0] == "G_1 (y1): K"


def test_summary_bad_level():
    res = ident.fit_tf(_noisy(TRUTH, 3), 1, 2)
    with pytest.raises(ValueError, match="level must be a confidence level"):
        res.summary(level=95)


def test_plots_with_residuals():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    res = ident.fit_tf([_noisy(TRUTH, 3), _noisy(TRUTH, 4)], 1, 2)
    axes = res.plot(residuals=True)
    assert len(axes) == 4
    line = axes[1].get_lines()[0]
    np.testing.assert_allclose(line.get_ydata() * np.max(np.abs(res.experiments[0].y)), res.residuals()[0])
    assert len(res.plot()) == 2
    with pytest.raises(ValueError, match="this plot needs 4"):
        res.plot(axes=axes[:2], residuals=True)
    plt.close("all")
    t = np.arange(300) * 0.004
    u = np.ones_like(t)
    g1, g2 = control.tf([10.0], [1.0, 10.0]), control.tf([676.0], [1.0, 10.92, 676.0])
    e = Experiment(t, u, {"y1": lti.simulate(g1, t, u), "y2": lti.simulate(g1 * g2, t, u)})
    ch = ident.fit_chain(e, [None, (0, 2)], known={0: g1})
    main, res_ax = ch.plot(residuals=True)
    assert len(res_ax.get_lines()) == 3  # two residuals and the zero line
    np.testing.assert_allclose(res_ax.get_lines()[1].get_ydata(), ch.residuals()[1])
    plt.close("all")
