"""Tests of hoverlib.lti: companion form (Eq 3.3 / D.9), partial-fraction ILT (D.14-D.27),
Runge-Kutta (D.10) and exact sampled simulation, against python-control.

"Relative error" is ``max|y - y_ref| / max|y_ref|`` (``lti.relative_error``).
"""

from __future__ import annotations

import functools
import operator
import warnings

import control
import numpy as np
import pytest
import scipy.linalg
import scipy.signal

from hoverlib import lti
from hoverlib.lti import reference as R
from hoverlib.thesis import models as M

TOL = 1e-9


def unit_dc(charpoly: np.ndarray) -> control.TransferFunction:
    """Unit-DC-gain model with the given characteristic polynomial (Eqs 7.10-7.12)."""
    return control.tf([charpoly[-1]], charpoly)


# The pole cases of Appendix D, each with a time grid that shows its transient.
POLE_CASES = {
    "distinct real (D.17)": control.tf([3.0, 1.0], [1.0, 5.0, 6.0]),
    "double real (D.21)": control.tf([1.0, 3.0], np.poly([-2.0, -2.0, -5.0])),
    "triple real (D.21)": control.tf([4.0, 1.0], np.poly([-2.0, -2.0, -2.0])),
    "complex pair (D.25+D.27)": control.tf([1.0, 2.0], [1.0, 2.0, 26.0]),
    "complex pair, A1=0 (D.27)": control.tf([26.0], [1.0, 2.0, 26.0]),
    "complex pair + real": control.tf([2.0, 1.0, 3.0], np.polymul([1, 2, 26], [1, 4])),
    "biproper (D.1, d')": control.tf([2.0, 3.0, 4.0], [1.0, 2.0, 26.0]),
    "integrator": control.tf([1.0], [1.0, 3.0, 0.0]),
    "unstable": control.tf([1.0], [1.0, -1.0, 4.0]),
}
T_CASE = np.linspace(0.0, 5.0, 401)


def pc_step(sys, t):
    return control.step_response(sys, t).outputs


def pc_impulse(sys, t):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return control.impulse_response(sys, t).outputs


# --------------------------------------------------------------------------- companion form


def test_companion_is_eq_d9_as_printed():
    G = M.G_alpha()
    den = G.den[0][0]  # monic: 1, alpha_1 ... alpha_6
    S = lti.companion(G)
    n = 6
    assert S.A.shape == (n, n)
    np.testing.assert_array_equal(S.A[np.arange(1, n), np.arange(n - 1)], np.ones(n - 1))
    np.testing.assert_array_equal(S.A[:, -1], -den[1:][::-1])  # -alpha_n at the top
    assert np.count_nonzero(S.A[:, :-1]) == n - 1
    np.testing.assert_array_equal(S.B[:, 0], [19.6, 1.0, 0, 0, 0, 0])  # beta_n ... beta_1
    np.testing.assert_array_equal(S.C, [[0, 0, 0, 0, 0, 1]])
    assert S.D[0, 0] == 0


@pytest.mark.parametrize(
    "G", [M.G_alpha(), M.G_alphaL(), M.G_LC(), POLE_CASES["biproper (D.1, d')"]]
)
def test_companion_is_the_dual_of_python_control_realisation(G):
    """D.9 is python-control's (controllable) realisation transposed, states reversed."""
    S, P = lti.companion(G), control.ss(G)
    J = np.eye(S.nstates)[::-1]
    np.testing.assert_array_equal(S.A, J @ P.A.T @ J)
    np.testing.assert_allclose(S.B, J @ P.C.T, rtol=1e-15)
    np.testing.assert_allclose(S.C, P.B.T @ J, rtol=1e-15)
    np.testing.assert_array_equal(S.D, P.D)


@pytest.mark.parametrize("G", [M.G_alpha(), M.G_alphaL(), POLE_CASES["biproper (D.1, d')"]])
def test_companion_round_trip_and_same_model(G):
    back = lti.from_companion(lti.companion(G))
    den = G.den[0][0] / G.den[0][0][0]
    num = G.num[0][0] / G.den[0][0][0]
    np.testing.assert_allclose(back.den[0][0], den, rtol=1e-15)
    np.testing.assert_allclose(np.trim_zeros(back.num[0][0], "f"), num, rtol=1e-14)
    S = lti.companion(G)
    for s in (0.0, 1j, 10j, 100j, 1000j, -3 + 50j):
        np.testing.assert_allclose(S(s), G(s), rtol=1e-12)
    t = np.linspace(0, 1, 501)
    assert lti.relative_error(pc_step(S, t), pc_step(G, t)) < TOL


def test_companion_static_and_non_companion_rejected():
    with pytest.raises(ValueError, match="order 0"):
        lti.companion(control.tf([2.0], [1.0]))
    with pytest.raises(ValueError, match="not in the companion form"):
        lti.from_companion(lti.modal(M.G_LC()))
    with pytest.raises(ValueError, match="StateSpace"):
        lti.from_companion(M.G_LC())


# --------------------------------------------------------------------------- pole cases


@pytest.mark.parametrize("name", list(POLE_CASES))
@pytest.mark.parametrize("method", ["ilt", "exact", "rk"])
def test_step_pole_cases_match_python_control(name, method):
    G = POLE_CASES[name]
    y = lti.step(G, T_CASE, method)
    assert lti.relative_error(y, pc_step(G, T_CASE)) < TOL


@pytest.mark.parametrize("name", list(POLE_CASES))
@pytest.mark.parametrize("method", ["ilt", "rk"])
def test_impulse_pole_cases_match_python_control(name, method):
    G = POLE_CASES[name]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the biproper case warns about d' delta(t)
        y = lti.impulse(G, T_CASE, method)
    assert lti.relative_error(y, pc_impulse(G, T_CASE)) < TOL


@pytest.mark.parametrize("name", list(POLE_CASES))
def test_foh_matches_forced_response_and_zoh_matches_sampled_model(name):
    G = POLE_CASES[name]
    rng = np.random.default_rng(7)
    u = np.sin(3 * T_CASE) + 0.3 * rng.standard_normal(T_CASE.size)
    y_foh = lti.simulate(G, T_CASE, u, "foh")
    assert lti.relative_error(y_foh, control.forced_response(G, T_CASE, u).outputs) < TOL
    Gd = control.sample_system(control.ss(G), T_CASE[1] - T_CASE[0], method="zoh")
    y_zoh = lti.simulate(G, T_CASE, u, "zoh")
    assert lti.relative_error(y_zoh, control.forced_response(Gd, T_CASE, u).outputs) < TOL


def test_partial_fraction_cases_are_classified():
    cases = {
        "distinct real (D.17)": ["distinct real (D.17)"] * 2,
        "double real (D.21)": ["repeated real, gamma=2 (D.21)", "distinct real (D.17)"],
        "triple real (D.21)": ["repeated real, gamma=3 (D.21)"],
        "complex pair (D.25+D.27)": ["complex pair (D.25 + D.27)"],
    }
    for name, expected in cases.items():
        rows = lti.partial_fractions(POLE_CASES[name]).table()
        assert sorted(r["case"] for r in rows) == sorted(expected)


def test_distinct_residues_match_scipy_residue():
    G = POLE_CASES["complex pair + real"]
    r, p, _ = scipy.signal.residue(G.num[0][0], G.den[0][0])
    pf = lti.partial_fractions(G)
    for blk in pf:
        i = int(np.argmin(np.abs(p - blk.centre)))
        np.testing.assert_allclose(blk.coefficients()[0], r[i], rtol=1e-12)


def test_complex_pair_a1_zero_is_pure_sine_eq_d27():
    """(s+1)^2 + 5^2 with numerator 26: A_1 = 0, y = A e^{-t} sin 5t (Eq D.27)."""
    row = lti.partial_fractions(POLE_CASES["complex pair, A1=0 (D.27)"]).table()[0]
    assert abs(row["cos coefficient A_1"][0]) < 1e-14
    assert row["sin coefficient A"][0] == pytest.approx(26 / 5, rel=1e-14)


def test_repeated_complex_pair_beyond_appendix_d():
    G = control.tf([1.0], np.polymul([1, 2, 26], [1, 2, 26]))
    assert lti.partial_fractions(G).multiplicity.tolist() == [2]
    for method in ("ilt", "exact", "rk"):
        assert lti.relative_error(lti.step(G, T_CASE, method), pc_step(G, T_CASE)) < TOL


def test_biproper_step_starts_at_d_and_impulse_warns():
    G = POLE_CASES["biproper (D.1, d')"]
    assert lti.step(G, [0.0])[0] == pytest.approx(2.0, rel=1e-14)
    with pytest.warns(UserWarning, match="biproper"):
        lti.impulse(G, T_CASE)


def test_state_space_input_accepted():
    G = POLE_CASES["complex pair + real"]
    y = lti.step(control.ss(G), T_CASE)
    assert lti.relative_error(y, lti.step(G, T_CASE)) < TOL


def test_modal_realisation_is_the_same_model():
    G = M.G_alpha()
    S = lti.modal(G)
    for s in (0.0, 1j, 100j, 400j):
        np.testing.assert_allclose(S(s), G(s), rtol=1e-12)


# --------------------------------------------------------------------------- thesis models

T_THESIS = np.linspace(0.0, 1.0, 2001)
MODEL = {"7.1": M.G_alpha, "7.2": M.G_alphaL, "7.3": M.G_LC}
THESIS = {"7.1": ("7.1",), "7.2*7.1": ("7.2", "7.1"), "7.3*7.2*7.1": ("7.3", "7.2", "7.1")}


def expanded_tf(name):
    """The product as one (expanded) transfer function."""
    return functools.reduce(operator.mul, [MODEL[eq]() for eq in THESIS[name]])


def pc_series(name):
    """python-control's own model of the product, as a series of the printed factors' ss."""
    return functools.reduce(operator.mul, [control.ss(MODEL[eq]()) for eq in THESIS[name]])


def reference(name, t, input="step"):
    """80-bit ILT of the product of the printed factors (``models.FACTORS``), Eq 7.1's first."""
    num = [f for eq in sorted(THESIS[name]) for f in M.FACTORS[eq][0]]
    den = [f for eq in sorted(THESIS[name]) for f in M.FACTORS[eq][1]]
    return R.extended_precision_response(num, den, t, input)


@pytest.mark.parametrize("name", list(THESIS))
@pytest.mark.parametrize("method", ["ilt", "exact", "rk"])
def test_thesis_models_step_to_1e9(name, method):
    y = lti.step(expanded_tf(name), T_THESIS, method)
    assert lti.relative_error(y, reference(name, T_THESIS)) < TOL
    assert lti.relative_error(y, pc_step(pc_series(name), T_THESIS)) < TOL


@pytest.mark.parametrize("name", list(THESIS))
def test_thesis_models_forced_and_impulse_to_1e9(name):
    G = expanded_tf(name)
    rng = np.random.default_rng(3)
    u = np.cumsum(rng.standard_normal(T_THESIS.size)) * 0.05
    fr = control.forced_response(pc_series(name), T_THESIS, u).outputs
    assert lti.relative_error(lti.simulate(G, T_THESIS, u, "foh"), fr) < TOL
    ref = reference(name, T_THESIS, "impulse")
    assert lti.relative_error(lti.impulse(G, T_THESIS), ref) < TOL


def test_python_control_expanded_tf_loses_digits_in_its_unbalanced_realisation():
    """python-control on the expanded 11th-order product misses by ~1e-7; the same polynomial balanced is fine.

    The loss is python-control's unbalanced companion realisation, not the expansion: from
    the same expanded polynomial, scipy.signal.step and a balanced realisation are accurate.
    """
    ref = reference("7.3*7.2*7.1", T_THESIS)
    G3 = expanded_tf("7.3*7.2*7.1")
    assert lti.relative_error(pc_step(G3, T_THESIS), ref) > 1e-8
    _, y_sp = scipy.signal.step((G3.num[0][0], G3.den[0][0]), T=T_THESIS)
    assert lti.relative_error(y_sp, ref) < 1e-12
    A, B, C, D = (np.asarray(m) for m in (control.ss(G3).A, control.ss(G3).B, control.ss(G3).C, control.ss(G3).D))
    Ab, T = scipy.linalg.matrix_balance(A, permute=False)
    bal = control.ss(Ab, np.linalg.solve(T, B), C @ T, D)
    assert lti.relative_error(pc_step(bal, T_THESIS), ref) < 1e-12


@pytest.mark.parametrize("charpoly", [M.C_7_10, M.C_7_11, M.C_7_12], ids=["7.10", "7.11", "7.12"])
@pytest.mark.parametrize("method", ["ilt", "exact", "rk"])
def test_characteristic_equation_models(charpoly, method):
    G = unit_dc(charpoly)
    assert lti.relative_error(lti.step(G, T_THESIS, method), pc_step(G, T_THESIS)) < TOL


def test_naive_discrete_polynomial_is_ill_conditioned():
    """Eq 7.1 sampled at 1e-4 s as one polynomial in z loses everything; modal form does not."""
    G = M.G_alpha()
    t = np.linspace(0, 0.5, 5001)
    ref = reference("7.1", t)
    Gd = control.sample_system(G, t[1] - t[0], method="zoh")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        naive = scipy.signal.lfilter(Gd.num[0][0], Gd.den[0][0], np.ones(t.size))
    assert lti.relative_error(naive, ref) > 1e3
    assert lti.relative_error(lti.simulate(G, t, np.ones(t.size)), ref) < TOL


# --------------------------------------------------------------------------- interface


def test_simulate_zpk_and_reusable_discretisation():
    G = M.G_alpha()
    z, p, k = lti.zpk_data(G)
    t = np.linspace(0, 0.2, 1001)
    u = np.sin(40 * t)
    y = lti.simulate(G, t, u)
    np.testing.assert_allclose(lti.simulate_zpk(z, p, k, t, u), y, rtol=0, atol=1e-13 * abs(y).max())
    d = lti.discretise(G, t[1] - t[0], "foh")
    assert lti.relative_error(d(u), lti.simulate(G, t, u, "foh")) < 1e-13
    num_f, den_f = M.FACTORS["7.1"]
    printed_z, printed_p = (np.concatenate([np.roots(f) for f in fs]) for fs in (num_f, den_f))
    y2 = lti.simulate_zpk(printed_z, printed_p, 1.0, t, u)
    assert lti.relative_error(y2, y) < TOL


def test_zpk_pairs_in_any_order_and_to_rounding_accepted():
    """Conjugate pairs may come in any order and be conjugate only to rounding (as from np.roots)."""
    t = np.linspace(0, 2, 201)
    u = np.ones(t.size)
    ref = lti.simulate_zpk([-1.0], [-1 + 2j, -1 - 2j, -3.0], 4.0, t, u)
    y = lti.simulate_zpk([-1.0], [-1 - 2j, -3.0, -1 + 2j * (1 + 1e-13)], 4.0, t, u)
    assert lti.relative_error(y, ref) < TOL


def test_ilt_simulate_constant_input_and_start_time():
    G = POLE_CASES["complex pair + real"]
    t = np.linspace(2.0, 7.0, 401)
    y = lti.simulate(G, t, np.full(t.size, 3.0), method="ilt")
    np.testing.assert_allclose(y, 3.0 * lti.step(G, t - 2.0), rtol=1e-14, atol=1e-16)
    assert lti.relative_error(lti.simulate(G, t, np.full(t.size, 3.0), "zoh"), y) < TOL
    assert np.all(lti.simulate(G, t, np.zeros(t.size), method="ilt") == 0)


def test_step_at_arbitrary_times_ilt_and_rk():
    G = POLE_CASES["complex pair + real"]
    t = np.sort(np.random.default_rng(1).uniform(0.1, 5.0, 37))
    y = lti.step(G, t)
    y_rk = lti.step(G, t, "rk")
    assert lti.relative_error(y_rk, y) < TOL
    dense = np.linspace(0.0, 5.0, 50001)
    np.testing.assert_allclose(np.interp(t, dense, lti.step(G, dense)), y, atol=1e-6)


@pytest.mark.parametrize("hold", ["zoh", "foh"])
def test_rk_with_sampled_input_matches_exact_hold(hold):
    G = POLE_CASES["complex pair + real"]
    t = np.linspace(0, 2, 41)
    u = np.random.default_rng(5).standard_normal(t.size)
    y_rk = lti.simulate(G, t, u, hold, method="rk")
    assert lti.relative_error(y_rk, lti.simulate(G, t, u, hold)) < TOL


def test_rk_companion_realisation_of_eq_d9():
    G = M.G_LC()
    t = np.linspace(0, 0.2, 201)
    y = lti.step(G, t, "rk", realisation="companion")
    assert lti.relative_error(y, pc_step(G, t)) < TOL


def test_rk_accepts_non_uniform_t():
    G = POLE_CASES["complex pair (D.25+D.27)"]
    t = np.array([0.0, 0.1, 0.15, 0.4, 0.45, 1.0, 2.5])
    u = np.ones(t.size)
    assert lti.relative_error(lti.simulate(G, t, u, method="rk"), lti.step(G, t)) < TOL


# --------------------------------------------------------------------------- errors

G0 = POLE_CASES["complex pair + real"]
T0 = np.linspace(0, 1, 11)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: lti.step(control.tf([1, 0, 0], [1, 1]), T0), "not proper"),
        (lambda: lti.simulate(control.tf([[[1], [1]]], [[[1, 1], [1, 2]]]), T0, T0), "SISO"),
        (lambda: lti.step(control.tf([1], [1, 1], 0.1), T0), "continuous-time"),
        (lambda: lti.step("G", T0), "TransferFunction"),
        (lambda: lti.step(control.tf([np.nan], [1, 1]), T0), "NaN"),
        (lambda: lti.simulate(G0, np.r_[0, 0.1, 0.3], np.ones(3)), "uniformly spaced"),
        (lambda: lti.simulate(G0, np.r_[0, 0.1, 0.3], np.ones(3), "foh"), "uniformly spaced"),
        (lambda: lti.simulate(G0, T0, np.ones(10)), "same length"),
        (lambda: lti.simulate(G0, T0, np.r_[np.ones(10), np.nan]), "NaN"),
        (lambda: lti.simulate(G0, np.r_[T0[:-1], np.inf], np.ones(11)), "NaN or inf"),
        (lambda: lti.simulate(G0, T0, np.ones((11, 1))), "1-D"),
        (lambda: lti.step(G0, T0[::-1]), "strictly increasing"),
        (lambda: lti.step(G0, T0 - 0.5), "t=0"),
        (lambda: lti.step(G0, T0 + 0.5, "exact"), r"t\[0\] == 0"),
        (lambda: lti.simulate(G0, T0, np.ones(11), method="euler"), "method must be"),
        (lambda: lti.simulate(G0, T0, np.ones(11), method="zoh"), "is an input hold"),
        (lambda: lti.impulse(G0, T0, "exact"), "method must be"),
        (lambda: lti.simulate(G0, T0, T0, method="ilt"), "constant input"),
        (lambda: lti.simulate(G0, T0, T0, "cubic", method="rk"), "hold"),
        (lambda: lti.simulate(G0, T0, T0, "cubic"), "hold"),
        (lambda: lti.simulate(G0, T0, T0, method="rk", realisation="x"), "realisation"),
        (lambda: lti.SampledInput(np.r_[0, 0.1, 0.3], np.ones(3)), "uniformly spaced"),
        (lambda: lti.SampledInput(T0, np.r_[np.ones(10), np.nan]), "NaN"),
        (lambda: lti.SampledInput(T0, np.ones(11), "cubic"), "hold"),
        (lambda: lti.partial_fractions(G0, "ramp"), "input must be"),
        (lambda: lti.simulate_zpk([], [-1 + 1j], 1.0, T0, T0), "conjugate"),
        (lambda: lti.simulate_zpk([], [-1 - 1j, -2.0], 1.0, T0, T0), "conjugate"),
        (lambda: lti.simulate_zpk([], [-1 + 1j, -1 - 1.1j], 1.0, T0, T0), "conjugate"),
        (lambda: lti.simulate_zpk([-1, -2], [-1], 1.0, T0, T0), "not proper"),
        (lambda: lti.simulate_zpk([], [-1], np.nan, T0, T0), "gain"),
        (lambda: lti.discretise(G0, 0.0), "dt"),
        (lambda: lti.discretise(G0, 0.1, "cubic"), "hold"),
        (lambda: lti.relative_error(np.ones(3), np.zeros(3)), "zero"),
    ],
)
def test_bad_input_raises_value_error(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_unstable_model_overflow_is_reported_not_silent():
    G = control.tf([1.0], [1.0, -50.0])
    t = np.linspace(0, 20, 201)
    for method in ("ilt", "exact"):
        with pytest.raises(ValueError, match="overflowed.*unstable"):
            lti.step(G, t, method)
    y = lti.step(G, t[:5])  # a short record of a growing response is fine
    assert np.all(np.isfinite(y)) and y[-1] > 1e6


# --------------------------------------------------------------------------- hard inputs, property test


def _generated_cases(n: int, seed: int = 2026):
    """Seeded cases: near-coincident complex pairs (|Im p|/|p| 1e-12..1e-2), repeated real and complex
    poles (multiplicity 2..6, complex damping ratio 0.1..0.9), magnitudes 1e-2..1e4, from expanded coefficients."""
    rng = np.random.default_rng(seed)
    kinds = ["pair", "real", "complex"]
    for i in range(n):
        kind = kinds[i % 3]
        mag = 10 ** rng.uniform(-2, 4)
        if kind == "pair":
            th = np.arcsin(10 ** rng.uniform(-12, -2))
            p = -mag * np.exp(1j * th)
            poles, m = [p, np.conj(p)], 1
        elif kind == "real":
            m = int(rng.integers(2, 7))
            poles = [-mag] * m
        else:
            m = int(rng.integers(2, 7))
            zeta = rng.uniform(0.1, 0.9)
            p = mag * (-zeta + 1j * np.sqrt(1 - zeta**2))
            poles = [p, np.conj(p)] * m
        if rng.random() < 0.5:
            poles.append(-mag * 10 ** rng.uniform(-1, 1))
        den = np.real(np.poly(poles))
        nz = int(rng.integers(0, len(poles)))
        num = np.real(np.poly(-mag * 10 ** rng.uniform(-1, 1, nz))) * mag ** (len(poles) - nz)
        yield f"{kind}-m{m}-{mag:.2g}", num, den, 12 * m / float(np.min(np.abs(np.real(poles))))


CASES = list(_generated_cases(24))


@pytest.mark.parametrize("name, num, den, T", CASES, ids=[c[0] for c in CASES])
def test_hard_inputs_to_1e9_against_mpmath(name, num, den, T):
    G = control.tf(num, den)
    n = 240
    dt = T / (n - 1)
    t = np.arange(n) * dt
    u = np.random.default_rng(1).standard_normal(n)
    assert lti.relative_error(lti.step(G, t), R.mp_response(num, den, dt, n, "step")) < TOL
    assert lti.relative_error(lti.impulse(G, t), R.mp_response(num, den, dt, n, "impulse")) < TOL
    for hold in ("zoh", "foh"):
        ref = R.mp_response(num, den, dt, n, "sampled", u, hold)
        assert lti.relative_error(lti.simulate(G, t, u, hold), ref) < TOL
        assert lti.relative_error(lti.SampledInput(t, u, hold).response(*lti.zpk_data(G)), ref) < TOL


def test_reported_failures_are_fixed():
    t = np.linspace(0, 20, 2001)
    G = control.tf([1], [1, 2, 1 + 6.4e-9])  # near-real pair: used to overflow
    ref = R.mp_response([1.0], [1, 2, 1 + 6.4e-9], t[1], t.size, "step")
    assert lti.relative_error(lti.step(G, t), ref) < 1e-12
    den4 = np.poly([-3.0] * 4)  # fourfold pole: was 5e-6
    ref4 = R.mp_response([1.0], den4, t[1], t.size, "step")
    assert lti.relative_error(lti.step(control.tf([1.0], den4), t), ref4) < 1e-12


def test_sampled_input_is_the_simulator():
    G = M.G_alpha()
    t = np.arange(250) * 0.004
    u = np.random.default_rng(0).standard_normal(250)
    for hold in ("zoh", "foh"):
        rec = lti.SampledInput(t, u, hold)
        assert lti.relative_error(rec.response(*lti.zpk_data(G)), lti.simulate(G, t, u, hold)) < 1e-13
    assert np.all(np.isnan(rec.response([], [np.nan, -1.0], 1.0)))
    f = lti.SampledInput(t, u).filtered([-10.0, -2 + 3j, -2 - 3j], [0, 1, 3])
    for row, k in zip(f, [0, 1, 3], strict=True):
        ref = lti.simulate_zpk([0.0] * k, [-10.0, -2 + 3j, -2 - 3j], 1.0, t, u)
        assert lti.relative_error(row, ref) < 1e-12


# --------------------------------------------------------------------------- start state, hold, grids


@pytest.mark.parametrize("as_ss", [False, True], ids=["tf", "ss"])
def test_x0_is_the_start_state_as_forced_response_reads_it(as_ss):
    G = control.tf([2.0, 9.0], [1.0, 1.2, 9.0, 3.0])
    sys = control.ss(G) if as_ss else G
    t = np.linspace(0.0, 5.0, 501)
    u = np.sin(3.0 * t)
    x0 = [0.3, -1.0, 2.0]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # python-control: X0 of a TF is in its own realisation
        ref = control.forced_response(sys, t, u, X0=x0).outputs
    for method in ("exact", "rk"):
        y = lti.simulate(sys, t, u, "foh", method=method, x0=x0)
        assert lti.relative_error(y, ref) < 1e-11, method
    free = lti.simulate(sys, t, np.zeros_like(t), x0=x0)
    assert free[0] == pytest.approx(float((control.ss(G).C @ np.array(x0))[0]), rel=1e-12)
    np.testing.assert_array_equal(lti.simulate(sys, t, u, x0=None), lti.simulate(sys, t, u))
    np.testing.assert_array_equal(lti.simulate(sys, t, u, x0=[0, 0, 0]), lti.simulate(sys, t, u))


@pytest.mark.parametrize(
    "x0, match",
    [([1.0, 2.0], "x0 has 2 entries but sys has 3 states"), ([1.0, np.nan, 0.0], "x0 contains NaN"),
     (["a", 1, 2], "x0 must be a vector")],
)  # fmt: skip
def test_x0_bad_input(x0, match):
    G = control.tf([1.0], [1.0, 2.0, 2.0, 1.0])
    with pytest.raises(ValueError, match=match):
        lti.simulate(G, np.arange(5) * 0.1, np.ones(5), x0=x0)


def test_the_first_docstring_line_says_the_default_hold_and_how_python_control_differs():
    first = lti.simulate.__doc__.splitlines()[0]
    assert "held constant between samples by default" in first and "python-control" in first and '"foh"' in first
    # and it is true: the default is the zero-order hold, python-control's forced_response is "foh"
    G = control.tf([1.0], [1.0, 1.0])
    t = np.arange(50) * 0.1
    u = np.random.default_rng(0).standard_normal(50)
    ref = control.forced_response(G, t, u).outputs
    assert lti.relative_error(lti.simulate(G, t, u, "foh"), ref) < 1e-13
    assert lti.relative_error(lti.simulate(G, t, u), ref) > 1e-3


def test_the_non_uniform_grid_hint_names_what_each_method_accepts():
    G = control.tf([1.0], [1.0, 1.0])
    t = np.array([0.0, 0.1, 0.3, 0.35, 0.6])
    u = np.array([0.0, 1.0, -1.0, 0.5, 0.2])
    with pytest.raises(ValueError, match="uniformly spaced") as err:
        lti.simulate(G, t, u)
    msg = str(err.value)
    assert "method='rk' (any spacing" in msg and "method='ilt'" in msg and "only for a constant input" in msg
    # the hint is right: rk takes this grid with this input, ilt takes it with a constant one
    y = lti.simulate(G, t, u, method="rk")
    fine = np.arange(13) * 0.05  # every t is on this uniform grid; the input held as on the coarse one
    held = u[np.searchsorted(t, fine + 1e-12, side="right") - 1]
    exact = lti.simulate(G, fine, held)
    np.testing.assert_allclose(y, exact[np.round(t / 0.05).astype(int)], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(lti.simulate(G, t, np.ones(5), method="ilt"), 1 - np.exp(-t), rtol=1e-12)
    with pytest.raises(ValueError, match="only for a constant input|needs a constant input"):
        lti.simulate(G, t, u, method="ilt")
    with pytest.raises(ValueError, match="use method='ilt'"):
        lti.step(G, t, method="exact")
