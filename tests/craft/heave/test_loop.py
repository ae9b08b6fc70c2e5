"""Tests of hoverlib.craft.heave.loop (Fig 7.10): closed_loop, loop_transfer, closed_loop_poles, nearest_gain."""

from __future__ import annotations

from pathlib import Path

import control
import numpy as np
import pytest
from bad_input import DISCRETE, NAN, Case, check
from matplotlib.figure import Figure

from hoverlib.craft import heave
from hoverlib.thesis import models

P = heave.flat_plate_plant()  # s^2 / (s^2 + 10.92 s + 676)
A1, A0 = 10.92, 676.0
S_POINTS = np.array([0.3j, 2j, 7 + 11j, 26j, -3 + 40j, 150j])
F = {"acceleration": control.tf([1.0], [1.0]), "velocity": control.tf([1.0], [1.0, 0.0]),
     "displacement": control.tf([1.0], [1.0, 0.0, 0.0])}  # fmt: skip


def _den(sys: control.TransferFunction) -> np.ndarray:
    d = np.asarray(sys.den[0][0], dtype=float)
    return d / d[0]


def _at(sys: control.TransferFunction, s: np.ndarray) -> np.ndarray:
    return np.array([complex(sys(x)) for x in s])


def test_plant_is_eq_7_11_to_acceleration() -> None:
    np.testing.assert_allclose(_den(P), [1, A1, A0])
    np.testing.assert_allclose(np.asarray(P.num[0][0], float), [1, 0, 0])


@pytest.mark.parametrize("feedback", list(heave.FEEDBACKS))
@pytest.mark.parametrize("lag_in_loop", [True, False])
def test_gain_zero_leaves_the_plant(feedback: str, lag_in_loop: bool) -> None:
    g = heave.closed_loop(P, feedback=feedback, gain=0.0, lag_pole=10.0, lag_in_loop=lag_in_loop)
    expected = P if lag_in_loop else control.tf([10.0], [1.0, 10.0]) * P
    np.testing.assert_allclose(np.sort_complex(g.poles()), np.sort_complex(expected.poles()), atol=1e-9)
    np.testing.assert_allclose(_at(g, S_POINTS), _at(expected, S_POINTS), rtol=1e-12)
    # and without a lag the plant itself
    g0 = heave.closed_loop(P, feedback=feedback, gain=0.0)
    np.testing.assert_allclose(_den(g0), _den(P))


@pytest.mark.parametrize(
    ("feedback", "char"),
    [
        # hand derivation, no lag: u = -K f(h''), h'' = s^2 u / C(s) + ...
        ("acceleration", lambda k: [1 + k, A1, A0]),  # K adds K times the mass
        ("velocity", lambda k: [1, A1 + k, A0]),  # K adds damping
        ("displacement", lambda k: [1, A1, A0 + k]),  # K adds stiffness
    ],
)


def test_no_lag_characteristic_polynomials(feedback: str, char) -> None:
    for k in (0.3, 2.0, 25.0):
        g = heave.closed_loop(P, feedback=feedback, gain=k)
        c = np.asarray(char(k), float)
        np.testing.assert_allclose(_den(g), c / c[0], rtol=1e-12)
        np.testing.assert_allclose(heave.closed_loop_poles(P, feedback=feedback, gain=k), np.sort_complex(np.roots(c)))


@pytest.mark.parametrize("feedback", list(heave.FEEDBACKS))
def test_lag_in_loop_matches_python_control_feedback(feedback: str) -> None:
    k, p = 1.7, 12.0
    lag = control.tf([p], [1.0, p])
    ref = control.feedback(P, k * lag * F[feedback])  # P / (1 + K lag F P), no cancellation
    g = heave.closed_loop(P, feedback=feedback, gain=k, lag_pole=p)
    np.testing.assert_allclose(_at(g, S_POINTS), _at(ref, S_POINTS), rtol=1e-10)
    # characteristic polynomial by hand: (s + p) s^(2 - j) C(s) / s^(2-j) ... = (s+p) C(s) + K p s^(2 - n)
    n = heave.FEEDBACKS[feedback]
    char = np.polyadd(np.polymul([1, p], [1, A1, A0]), k * p * np.array([1.0] + [0.0] * (2 - n)))
    np.testing.assert_allclose(_den(g), char, rtol=1e-12)
    np.testing.assert_allclose(
        np.sort_complex(g.poles()), heave.closed_loop_poles(P, feedback=feedback, gain=k, lag_pole=p)
    )


@pytest.mark.parametrize("feedback", list(heave.FEEDBACKS))
def test_lag_outside_loop_is_a_series_filter(feedback: str) -> None:
    k, p = 0.8, 10.0
    lag = control.tf([p], [1.0, p])
    ref = lag * control.feedback(P, k * F[feedback])
    g = heave.closed_loop(P, feedback=feedback, gain=k, lag_pole=p, lag_in_loop=False)
    np.testing.assert_allclose(_at(g, S_POINTS), _at(ref, S_POINTS), rtol=1e-10)
    assert np.min(np.abs(g.poles() + p)) < 1e-9


@pytest.mark.parametrize("lag_in_loop", [True, False])
def test_disturbance_response_is_disturbance_times_sensitivity(lag_in_loop: bool) -> None:
    k, p = 1.1, 10.0
    d = heave.wave_acceleration()
    g = heave.closed_loop(P, gain=k, lag_pole=p, lag_in_loop=lag_in_loop, disturbance=d)
    loop = heave.loop_transfer(P, lag_pole=p, lag_in_loop=lag_in_loop)
    ref = _at(d, S_POINTS) / (1 + k * _at(loop, S_POINTS))
    np.testing.assert_allclose(_at(g, S_POINTS), ref, rtol=1e-10)
    # the plant denominator cancels: one pole per loop state only
    assert len(g.poles()) == (3 if lag_in_loop else 2)
    # a disturbance with another denominator is not cancelled but still right
    d2 = control.tf([5.0], [1.0, 5.0])
    g2 = heave.closed_loop(P, gain=k, lag_pole=p, lag_in_loop=lag_in_loop, disturbance=d2)
    np.testing.assert_allclose(_at(g2, S_POINTS), _at(d2, S_POINTS) / (1 + k * _at(loop, S_POINTS)), rtol=1e-10)


def test_loop_transfer_root_locus_gives_closed_loop_poles() -> None:
    loop = heave.loop_transfer(P, lag_pole=10.0)
    gains = np.array([0.5, 1.0, 4.0])
    rl = control.root_locus_map(loop, gains=gains)
    for i, k in enumerate(gains):
        np.testing.assert_allclose(
            np.sort_complex(rl.loci[i]), heave.closed_loop_poles(P, gain=k, lag_pole=10.0), atol=1e-8
        )


def test_state_space_plant_accepted() -> None:
    g_tf = heave.closed_loop(P, gain=0.5, lag_pole=10.0)
    g_ss = heave.closed_loop(control.ss(P), gain=0.5, lag_pole=10.0)
    np.testing.assert_allclose(_at(g_ss, S_POINTS), _at(g_tf, S_POINTS), rtol=1e-9)


@pytest.mark.parametrize("lag_in_loop", [True, False])
def test_nearest_gain_recovers_a_gain_it_made(lag_in_loop: bool) -> None:
    target = heave.closed_loop_poles(P, gain=0.65, lag_pole=10.0, lag_in_loop=lag_in_loop)
    r = heave.nearest_gain(P, target, lag_pole=10.0, lag_in_loop=lag_in_loop)
    assert r.gain == pytest.approx(0.65, rel=1e-6)
    assert r.residual < 1e-5
    np.testing.assert_allclose(np.sort_complex(r.matched), np.sort_complex(target), atol=1e-5)


def test_nearest_gain_fits_the_lag() -> None:
    target = heave.closed_loop_poles(P, gain=2.5, lag_pole=17.0)
    r = heave.nearest_gain(P, target, lag_pole=10.0, fit_lag=True)
    assert r.gain == pytest.approx(2.5, rel=1e-4)
    assert r.lag_pole == pytest.approx(17.0, rel=1e-4)
    assert r.residual < 1e-3


def test_nearest_gain_residual_is_the_largest_matched_distance() -> None:
    target = np.roots(models.C_7_12)
    r = heave.nearest_gain(P, target, lag_pole=10.0)
    d = np.abs(r.target - r.matched)
    assert r.residual == pytest.approx(float(d.max()))
    # no other gain of a fine grid does better (the search found the minimum)
    for k in np.linspace(0.0, 5.0, 501):
        poles = heave.closed_loop_poles(P, gain=k, lag_pole=10.0)
        best = min(max(abs(t - q) for t, q in zip(target, perm, strict=True)) for perm in _perms(poles))
        assert best >= r.residual - 1e-9


def _perms(poles: np.ndarray):
    from itertools import permutations

    return permutations(poles)


def test_eq_7_12_is_out_of_reach_of_acceleration_feedback_through_a_lag() -> None:
    """(s+p)(s^2+10.92s+676) + K p s^2 keeps s-coefficient 676 + 10.92 p > 520 (Eq 7.12's)."""
    for p in (2.0, 10.0, 40.0):
        for k in (0.0, 1.0, 10.0):
            c = np.polyadd(np.polymul([1, p], [1, A1, A0]), [k * p, 0, 0])
            assert c[2] == pytest.approx(A0 + A1 * p) and c[2] > models.C_7_12[2]
    r = heave.nearest_gain(P, np.roots(models.C_7_12), lag_pole=10.0, fit_lag=True)
    assert r.residual > 3.0  # it never gets near


BAD_LOOP_ARGS = [
    ({"lag_pole": 0.0}, "lag_pole"),
    ({"lag_pole": -10.0}, "lag_pole"),
    ({"lag_pole": float("nan")}, "lag_pole"),
    ({"lag_pole": float("inf")}, "lag_pole"),
    ({"lag_pole": "10"}, "lag_pole"),
    ({"feedback": "jerk"}, "feedback"),
]


@pytest.mark.parametrize(("kw", "match"), [*BAD_LOOP_ARGS, ({"gain": float("nan")}, "gain"),
                                           ({"gain": float("inf")}, "gain"), ({"gain": None}, "gain")])  # fmt: skip


def test_closed_loop_bad_input(kw: dict, match: str) -> None:
    args = {"gain": 1.0, "lag_pole": 10.0} | kw
    with pytest.raises(ValueError, match=match):
        heave.closed_loop(P, **args)


@pytest.mark.parametrize(
    ("plant", "match"),
    [
        (control.ss(np.eye(2), np.eye(2), np.eye(2), np.zeros((2, 2))), "SISO"),
        (control.tf([1.0], [1.0, 1.0], dt=0.1), "continuous"),
        ("s^2/(s^2+1)", "TransferFunction"),
        (control.tf([0.0], [1.0]), "zero"),
        (control.tf([1.0, 0.0, 0.0, 1.0], [1.0, 1.0]), "plant is not proper"),
    ],
)


def test_bad_plants(plant, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        heave.closed_loop(plant, gain=1.0)
    with pytest.raises(ValueError, match=match):
        heave.loop_transfer(plant)
    with pytest.raises(ValueError, match=match):
        heave.nearest_gain(plant, [-1.0])


def test_bad_disturbance() -> None:
    with pytest.raises(ValueError, match="disturbance"):
        heave.closed_loop(P, gain=1.0, disturbance=control.ss(np.eye(2), np.eye(2), np.eye(2), np.zeros((2, 2))))


@pytest.mark.parametrize(("kw", "match"), BAD_LOOP_ARGS)
def test_loop_transfer_and_poles_bad_input(kw: dict, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        heave.loop_transfer(P, **({"lag_pole": 10.0} | kw))
    with pytest.raises(ValueError, match=match):
        heave.closed_loop_poles(P, **({"gain": 1.0, "lag_pole": 10.0} | kw))


@pytest.mark.parametrize(
    ("target", "kw", "match"),
    [
        ([np.nan], {}, "target_poles"),
        ([], {}, "target_poles"),
        ([-1, -2, -3, -4], {"lag_pole": 10.0}, "closed-loop poles"),
        ([-1.0], {"fit_lag": True}, "fit_lag"),
        ([-1.0], {"gain_range": (-1.0, 2.0)}, "gain_range"),
        ([-1.0], {"gain_range": (0.0, float("inf"))}, "gain_range"),
        ([-1.0], {"lag_pole": 10.0, "fit_lag": True, "lag_range": (0.0, 5.0)}, "lag_range"),
        *[([-1.0], kw, m) for kw, m in BAD_LOOP_ARGS],
    ],
)


def test_nearest_gain_bad_input(target, kw: dict, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        heave.nearest_gain(P, target, **kw)


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "heave.closed_loop.zero_lag",
        lambda p: heave.closed_loop(heave.flat_plate_plant(), gain=1.0, lag_pole=0.0),
        r"lag_pole must be positive and finite",
    ),
    Case(
        "heave.closed_loop.nan_gain",
        lambda p: heave.closed_loop(heave.flat_plate_plant(), gain=NAN),
        r"gain must be finite",
    ),
    Case(
        "heave.closed_loop.feedback",
        lambda p: heave.closed_loop(heave.flat_plate_plant(), gain=1.0, feedback="jerk"),
        r"feedback must be one of",
    ),
    Case(
        "heave.loop_transfer.discrete",
        lambda p: heave.loop_transfer(DISCRETE),
        r"plant must be continuous-time",
    ),
    Case(
        "heave.loop_transfer.not_a_system",
        lambda p: heave.loop_transfer("P"),
        r"plant must be a control.TransferFunction or control.StateSpace",
    ),
    Case(
        "heave.closed_loop_poles.nan_gain",
        lambda p: heave.closed_loop_poles(heave.flat_plate_plant(), gain=NAN),
        r"gain must be finite",
    ),
    Case(
        "heave.nearest_gain.nan_target",
        lambda p: heave.nearest_gain(heave.flat_plate_plant(), [NAN, -1.0]),
        r"target_poles must be a non-empty 1-D array of finite poles",
    ),
    Case(
        "heave.nearest_gain.empty_target",
        lambda p: heave.nearest_gain(heave.flat_plate_plant(), []),
        r"target_poles must be a non-empty",
    ),
    Case(
        "heave.nearest_gain.text_target",
        lambda p: heave.nearest_gain(heave.flat_plate_plant(), ["a"]),
        r"target_poles must be numbers",
    ),
    Case(
        "heave.nearest_gain.gain_range",
        lambda p: heave.nearest_gain(heave.flat_plate_plant(), [-10.0], gain_range=(10.0, 1.0)),
        r"gain_range must be finite with 0 <= low < high",
    ),
    Case(
        "heave.NearestGain.plot_nan_gains",
        lambda p: heave.nearest_gain(heave.flat_plate_plant(), [-10.0, -7 + 17j, -7 - 17j], lag_pole=10.0).plot(
            ax=Figure().add_subplot(), gains=np.array([NAN])
        ),
        r"gains must be a non-empty 1-D array of finite gains",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
