"""Tests of hoverlib.craft.heave.damping: the direction-dependent damping of Eqs 7.6-7.8 and the loss of height."""

from __future__ import annotations

from pathlib import Path

import control
import numpy as np
import pytest
from bad_input import NAN, Case, check

from hoverlib.craft import heave

WN = 26.0
C_MEAN = 10.92


def _pair(ratio: float, c_mean: float = C_MEAN) -> tuple[float, float]:
    return 2 * c_mean * ratio / (ratio + 1), 2 * c_mean / (ratio + 1)


def test_damping_pair_has_the_ratio_and_the_mean() -> None:
    cr, cd = heave.damping_pair(2.0)
    assert cr / cd == pytest.approx(2.0) and (cr + cd) / 2 == pytest.approx(10.92)
    assert heave.damping_pair(3.0, 5.0) == pytest.approx(_pair(3.0, 5.0), rel=1e-15)
    with pytest.raises(ValueError, match="C_rise"):
        heave.damping_pair(0.5)


def test_linear_damping_equals_python_control() -> None:
    t = np.linspace(0, 1, 501)
    wn, c = 26.0, heave.damping_factor(0.22, 26.0)
    r = heave.nonlinear_heave(t, 1.0, wn=wn, c_rise=c, c_drop=c)
    # release from x0 = 1 at rest: X(s) = (s + c) / (s^2 + c s + wn^2)
    _, y = control.impulse_response(control.tf([1, c], [1, c, wn**2]), t)
    np.testing.assert_allclose(r.x, y, atol=1e-7)
    np.testing.assert_allclose(r.xddot, -c * r.xdot - wn**2 * r.x)


def test_first_swing_follows_its_own_damping() -> None:
    """Released below equilibrium: the first swing (rising) is the linear C_rise solution."""
    wn, zr, zd = 26.0, 0.29, 0.15
    t = np.linspace(0, 0.6, 1201)
    r = heave.nonlinear_heave(t, -1.0, wn=wn, c_rise=2 * zr * wn, c_drop=2 * zd * wn)
    wd = wn * np.sqrt(1 - zr**2)
    # hand calculation: first velocity reversal at pi / w_d, overshoot exp(-zeta pi / sqrt(1-zeta^2))
    assert r.switch_times[0] == pytest.approx(np.pi / wd, rel=1e-6)
    x1 = np.exp(-zr * np.pi / np.sqrt(1 - zr**2))
    i = np.argmax(r.x)
    assert r.x[i] == pytest.approx(x1, rel=2e-3)
    # second swing (dropping) decays with zeta_drop: next minimum -x1 * exp(-zd pi / sqrt(1-zd^2))
    assert r.switch_times[1] - r.switch_times[0] == pytest.approx(np.pi / (wn * np.sqrt(1 - zd**2)), rel=1e-6)
    after = t > r.switch_times[0]
    x2 = -x1 * np.exp(-zd * np.pi / np.sqrt(1 - zd**2))
    assert r.x[after].min() == pytest.approx(x2, rel=2e-3)


def test_nonlinear_heave_is_homogeneous_and_loses_height_under_forcing() -> None:
    t = np.linspace(0, 0.5, 251)
    kw = dict(wn=26.0, c_rise=15.0, c_drop=8.0)
    a = heave.nonlinear_heave(t, -1.0, **kw)
    b = heave.nonlinear_heave(t, -3.0, **kw)
    np.testing.assert_allclose(3 * a.x, b.x, atol=1e-8)
    # periodic forcing with C_rise > C_drop: mean displacement drops (loss of hover height, 7.1.2)
    t = np.linspace(0, 4, 2001)
    f = heave.nonlinear_heave(t, 0.0, forcing=lambda s: 300 * np.sin(20 * s), **kw)
    assert np.mean(f.x[t > 2]) < 0


def test_nonlinear_heave_bad_input() -> None:
    with pytest.raises(ValueError, match="increasing"):
        heave.nonlinear_heave(np.array([0.0, 0.0, 1.0]), 1.0, wn=1, c_rise=1, c_drop=1)
    with pytest.raises(ValueError, match="wn > 0"):
        heave.nonlinear_heave(np.linspace(0, 1, 5), 1.0, wn=0, c_rise=1, c_drop=1)


@pytest.mark.parametrize(("gain", "lag"), [(0.0, None), (1.2, None), (1.175, 10.5), (0.5, 25.0)])
def test_linear_damping_matches_the_closed_loop_frequency_response(gain: float, lag: float | None) -> None:
    """With C_rise = C_drop the loop is linear: no loss, and h'' follows closed_loop's disturbance response."""
    w = 18.0
    r = heave.height_loss(w, wn=WN, c_rise=C_MEAN, c_drop=C_MEAN, gain=gain, lag_pole=lag)
    assert abs(r.mean_x) < 1e-6
    t_d = heave.closed_loop(
        heave.flat_plate_plant([1, C_MEAN, WN**2]), gain=gain, lag_pole=lag,
        disturbance=heave.wave_acceleration([1, C_MEAN, WN**2]),
    )  # fmt: skip
    expected = abs(complex(t_d(1j * w))) * w**2 / np.sqrt(2)  # rms of h'' for h_g = sin(w t)
    assert r.rms_hddot == pytest.approx(expected, rel=1e-4)


@pytest.mark.parametrize("w", [8.0, 26.0, 45.0])
@pytest.mark.parametrize(("gain", "lag"), [(0.0, None), (1.175, 10.5)])
def test_time_average_identity(w: float, gain: float, lag: float | None) -> None:
    """w_n^2 mean(x) = -mean f(x') = -(C_rise - C_drop) mean|x'| / 2 in the periodic state."""
    cr, cd = _pair(2.0)
    r = heave.height_loss(w, wn=WN, c_rise=cr, c_drop=cd, gain=gain, lag_pole=lag)
    assert r.loss > 0
    assert r.loss == pytest.approx(r.loss_from_velocity, rel=2e-4)
    assert abs(r.drift) < 1e-4 * r.loss


def test_loss_is_homogeneous_in_the_wave_amplitude() -> None:
    cr, cd = _pair(2.0)
    a = heave.height_loss(20.0, wn=WN, c_rise=cr, c_drop=cd, amplitude=1.0)
    b = heave.height_loss(20.0, wn=WN, c_rise=cr, c_drop=cd, amplitude=0.03)
    assert b.loss == pytest.approx(0.03 * a.loss, rel=1e-5)


def test_first_harmonic_closed_form_and_resonance_value() -> None:
    cr, cd = _pair(2.0)
    w = np.array([5.0, 15.7, 26.0, 60.0])
    om, z = w / WN, C_MEAN / (2 * WN)
    dz = (cr - cd) / (2 * WN)
    closed_form = 2 / np.pi * dz * om**3 / np.sqrt((1 - om**2) ** 2 + (2 * z * om) ** 2)
    np.testing.assert_allclose(heave.height_loss_harmonic(w, wn=WN, c_rise=cr, c_drop=cd), closed_form, rtol=1e-12)
    # at resonance (2/pi)(r-1)/(r+1), whatever the mean damping
    for c_mean in (5.0, 10.92, 20.0):
        cr2, cd2 = _pair(2.0, c_mean)
        val = float(heave.height_loss_harmonic(WN, wn=WN, c_rise=cr2, c_drop=cd2))
        assert val == pytest.approx(2 / np.pi / 3, rel=1e-12)


@pytest.mark.parametrize("w", [10.0, 26.0, 50.0])
def test_first_harmonic_is_close_to_the_exact_loss(w: float) -> None:
    cr, cd = _pair(2.0)
    exact = heave.height_loss(w, wn=WN, c_rise=cr, c_drop=cd).loss
    assert float(heave.height_loss_harmonic(w, wn=WN, c_rise=cr, c_drop=cd)) == pytest.approx(exact, rel=0.02)


def test_raising_zeta_proportionally_raises_the_loss_symmetrically_lowers_it() -> None:
    """The §7.1.4 claim holds for a symmetric damping increase only (exact runs at 15.7 rad/s)."""
    w = 15.7
    cr, cd = _pair(2.0)
    base = heave.height_loss(w, wn=WN, c_rise=cr, c_drop=cd).loss
    c_hi = 2 * 0.36 * WN
    crp, cdp = _pair(2.0, c_hi)
    prop = heave.height_loss(w, wn=WN, c_rise=crp, c_drop=cdp).loss
    dc = cr - cd
    sym = heave.height_loss(w, wn=WN, c_rise=c_hi + dc / 2, c_drop=c_hi - dc / 2).loss
    assert prop > 1.2 * base
    assert sym < 0.95 * base


def test_nonlinear_heave_loop_without_lag_is_added_mass() -> None:
    """u = -K h'' without a lag: (1 + K) h'' = -f - w_n^2 x, i.e. w_n and C divided by (1 + K)."""
    t = np.linspace(0, 1.0, 2001)
    k = 0.8
    a = heave.nonlinear_heave(t, 1.0, wn=WN, c_rise=12.0, c_drop=6.0, gain=k)
    b = heave.nonlinear_heave(t, 1.0, wn=WN / np.sqrt(1 + k), c_rise=12.0 / (1 + k), c_drop=6.0 / (1 + k))
    np.testing.assert_allclose(a.x, b.x, atol=1e-7)
    np.testing.assert_allclose(a.u, -k * a.hddot, rtol=1e-12)


@pytest.mark.parametrize(
    ("kw", "match"),
    [
        ({"gain": -1.0}, "gain"),
        ({"gain": float("nan")}, "gain"),
        ({"gain": 1.0, "lag_pole": 0.0}, "lag_pole"),
        ({"wn": float("nan")}, "finite"),
        ({"c_rise": -1.0}, "damping"),
    ],
)


def test_nonlinear_heave_bad_loop_input(kw: dict, match: str) -> None:
    args = {"wn": WN, "c_rise": 10.0, "c_drop": 5.0} | kw
    with pytest.raises(ValueError, match=match):
        heave.nonlinear_heave(np.linspace(0, 1, 11), 1.0, **args)


@pytest.mark.parametrize(
    ("func", "args", "kw", "match"),
    [
        (heave.height_loss, (0.0,), {"wn": WN, "c_rise": 10.0, "c_drop": 5.0}, "omega_e"),
        (heave.height_loss, (10.0,), {"wn": WN, "c_rise": 10.0, "c_drop": 5.0, "amplitude": -1.0}, "amplitude"),
        (heave.height_loss, (10.0,), {"wn": WN, "c_rise": 10.0, "c_drop": 5.0, "periods": 0}, "periods"),
        (heave.height_loss, (10.0,), {"wn": WN, "c_rise": 10.0, "c_drop": 5.0, "samples_per_period": 4}, "samples"),
        (heave.height_loss, (10.0,), {"wn": WN, "c_rise": 0.0, "c_drop": 0.0}, "decay"),
        (heave.height_loss, (10.0,), {"wn": -1.0, "c_rise": 10.0, "c_drop": 5.0}, "wn"),
        (heave.relative_motion, ([10.0, -1.0],), {"wn": WN, "c": 10.0}, "omega_e"),
        (heave.height_loss_harmonic, (10.0,), {"wn": WN, "c_rise": 10.0, "c_drop": 5.0, "amplitude": 0.0}, "amplitude"),
        (heave.height_loss_harmonic, (10.0,), {"wn": WN, "c_rise": float("inf"), "c_drop": 5.0}, "finite"),
    ],
)


def test_height_loss_bad_input(func, args, kw, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        func(*args, **kw)


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "heave.damping_factor.zero_wn",
        lambda p: heave.damping_factor(0.2, 0.0),
        r"wn",
    ),
    Case(
        "heave.nonlinear_heave.one_sample",
        lambda p: heave.nonlinear_heave(np.array([0.0]), 0.01, wn=26.0, c_rise=5.0, c_drop=10.0),
        r"1-D increasing array of at least two samples",
    ),
    Case(
        "heave.nonlinear_heave.zero_wn",
        lambda p: heave.nonlinear_heave(np.linspace(0, 1, 11), 0.01, wn=0.0, c_rise=5.0, c_drop=10.0),
        r"need wn > 0",
    ),
    Case(
        "heave.damping_factor.negative_zeta",
        lambda p: heave.damping_factor(-0.2, 26.0),
        r"zeta must be finite and non-negative",
    ),
    Case("heave.damping_factor.nan_wn", lambda p: heave.damping_factor(0.2, NAN), r"wn must be finite and positive"),
    Case(
        "heave.nonlinear_heave.nan_time",
        lambda p: heave.nonlinear_heave(np.array([0.0, NAN, 1.0]), 0.01, wn=26.0, c_rise=5.0, c_drop=10.0),
        r"t must be a 1-D increasing array .* all finite",
    ),
    Case(
        "heave.nonlinear_heave.nan_x0",
        lambda p: heave.nonlinear_heave(np.linspace(0, 1, 11), NAN, wn=26.0, c_rise=5.0, c_drop=10.0),
        r"initial state x0 must be finite",
    ),
    Case(
        "heave.nonlinear_heave.forcing",
        lambda p: heave.nonlinear_heave(np.linspace(0, 1, 11), 0.01, wn=26.0, c_rise=5.0, c_drop=10.0, forcing=3.0),
        r"forcing must be a callable",
    ),
    Case(
        "heave.nonlinear_heave.negative_damping",
        lambda p: heave.nonlinear_heave(np.linspace(0, 1, 11), 0.01, wn=26.0, c_rise=-5.0, c_drop=10.0),
        r"non-negative damping",
    ),
    Case(
        "heave.relative_motion.zero_frequency",
        lambda p: heave.relative_motion([0.0], wn=26.0, c=10.0),
        r"omega_e must be positive and finite",
    ),
    Case("heave.relative_motion.empty", lambda p: heave.relative_motion([], wn=26.0, c=10.0), r"omega_e is empty"),
    Case(
        "heave.height_loss_harmonic.negative_amplitude",
        lambda p: heave.height_loss_harmonic([10.0], wn=26.0, c_rise=5.0, c_drop=10.0, amplitude=-1.0),
        r"amplitude must be positive and finite",
    ),
    Case(
        "heave.height_loss.zero_frequency",
        lambda p: heave.height_loss(0.0, wn=26.0, c_rise=5.0, c_drop=10.0),
        r"omega_e must be positive and finite",
    ),
    Case(
        "heave.height_loss.samples",
        lambda p: heave.height_loss(10.0, wn=26.0, c_rise=5.0, c_drop=10.0, samples_per_period=0),
        r"samples_per_period must be an integer >= 8",
    ),
    Case("heave.damping_pair.ratio", lambda p: heave.damping_pair(0.5), r"must be at least 1, got 0.5"),
    Case("heave.damping_pair.nan", lambda p: heave.damping_pair(NAN), r"must be at least 1, got nan"),
    Case(
        "heave.damping_pair.negative_mean",
        lambda p: heave.damping_pair(2.0, -1.0),
        r"c_mean must be positive and finite \(1/s\), got -1.0",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
