"""Direction-dependent damping and the loss of hover height over waves, Eqs 7.4-7.8 (§§7.1.2, 7.1.4).

Section 7.1.2 writes the heave motion over ground of height ``h_g`` (Eq 7.5) for the
gap ``x = h - h_g`` as

    x'' + f(x') + w_n^2 x = g(t),     g = -h_g''                              (Eq 7.6)

with a damping force that depends on the direction of ``x'``: ``f = C_rise x'`` while
the gap opens and ``C_drop x'`` while it closes (Eqs 7.7-7.8; Fig 7.5 finds
``C_rise / 2 w_n`` almost twice ``C_drop / 2 w_n``). The thesis concludes that this
non-linearity "will lead to loss in heave height as the craft travels across the
waves", and that the loop of Fig 7.10, by raising the damping ratio, "would minimise
the height loss" (§7.1.4).

:func:`nonlinear_heave` integrates Eqs 7.6-7.8 exactly (a restart at each velocity
reversal), optionally with the acceleration-feedback loop of Fig 7.10;
:func:`height_loss` runs it to the periodic state over sinusoidal ground
(:func:`hoverlib.craft.heave.waves.sinusoidal_ground`) and averages; and
:func:`height_loss_harmonic` is the first-harmonic (describing-function) estimate
from the linear loop (:func:`relative_motion`, built with
:func:`hoverlib.craft.heave.loop.closed_loop`).
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np
from scipy.integrate import solve_ivp

from hoverlib.craft.heave.loop import check_lag_pole, check_loop_gain, closed_loop, closed_loop_poles
from hoverlib.craft.heave.models import flat_plate_plant, wave_acceleration
from hoverlib.craft.heave.waves import sinusoidal_ground
from hoverlib.thesis import models

__all__ = [
    "damping_factor",
    "damping_pair",
    "NonlinearRelease",
    "nonlinear_heave",
    "HeightLoss",
    "relative_motion",
    "height_loss_harmonic",
    "height_loss",
]


def damping_factor(zeta: float, wn: float) -> float:
    """``C = 2 zeta w_n`` of Eqs 7.7-7.8 (so ``zeta = C / 2 w_n``).

    Raises
    ------
    ValueError
        If ``wn`` is not finite and positive, or ``zeta`` not finite and non-negative.
    """
    if not (np.isfinite(wn) and wn > 0):
        raise ValueError(f"wn must be finite and positive (rad/s), got {wn!r}")
    if not (np.isfinite(zeta) and zeta >= 0):
        raise ValueError(f"zeta must be finite and non-negative, got {zeta!r}")
    return 2.0 * zeta * wn


def damping_pair(ratio: float, c_mean: float | None = None) -> tuple[float, float]:
    """``(C_rise, C_drop)`` of Eqs 7.7-7.8 with ``C_rise / C_drop = ratio`` and mean ``c_mean``.

    ``c_mean`` defaults to Eq 7.11's ``2 zeta w_n`` = 10.92 1/s; §7.1.2 finds the ratio
    "almost twice" (Fig 7.5).

    Raises
    ------
    ValueError
        if ``ratio`` is below 1 or not finite, or ``c_mean`` is not positive and finite.
    """
    if not (np.isfinite(ratio) and ratio >= 1):
        raise ValueError(f"C_rise / C_drop must be at least 1, got {ratio!r}")
    c = float(models.C_7_11[1]) if c_mean is None else float(c_mean)
    if not (np.isfinite(c) and c > 0):
        raise ValueError(f"the mean damping factor c_mean must be positive and finite (1/s), got {c_mean!r}")
    return 2 * c * ratio / (ratio + 1), 2 * c / (ratio + 1)


def _check_damping(wn: float, c_rise: float, c_drop: float) -> None:
    if not (np.isfinite(wn) and np.isfinite(c_rise) and np.isfinite(c_drop)):
        raise ValueError(f"wn, c_rise and c_drop must be finite, got {wn}, {c_rise}, {c_drop}")
    if wn <= 0 or c_rise < 0 or c_drop < 0:
        raise ValueError(f"need wn > 0 and non-negative damping, got wn={wn}, {c_rise}, {c_drop}")


@dataclass(frozen=True)
class NonlinearRelease:
    """Solution of Eqs 7.6-7.8 on a time grid: ``x = h - h_g`` and its derivatives.

    ``hddot`` is the craft's heave acceleration ``h'' = x'' - g`` (``g = -h_g''``) and ``u``
    the control force per unit mass of the acceleration-feedback loop (zero without one).
    """

    t: np.ndarray
    x: np.ndarray
    xdot: np.ndarray
    xddot: np.ndarray
    switch_times: np.ndarray
    hddot: np.ndarray | None = None
    u: np.ndarray | None = None


def nonlinear_heave(
    t: np.ndarray,
    x0: float,
    *,
    wn: float,
    c_rise: float,
    c_drop: float,
    xdot0: float = 0.0,
    forcing=None,
    gain: float = 0.0,
    lag_pole: float | None = None,
    u0: float = 0.0,
    rtol: float = 1e-9,
    atol: float = 1e-12,
) -> NonlinearRelease:
    """Integrate ``x'' + f(x') + w_n^2 x = g(t) + u`` with direction-dependent damping, Eqs 7.6-7.8.

    ``f(x') = C_rise x'`` for ``x' > 0`` and ``C_drop x'`` for ``x' < 0``. The sign switch is
    handled exactly with :func:`scipy.integrate.solve_ivp` terminal events on ``x' = 0``: each
    segment is a linear ODE with one damping factor, restarted at each velocity reversal
    (the damping force is zero there, so the switch is continuous in ``x''``).

    ``u`` is the control force (per unit mass) of the loop of Fig 7.10 with acceleration
    feedback (:func:`closed_loop` with ``feedback="acceleration"`` around
    :func:`flat_plate_plant`): ``u = -K lag(s) h''`` on the craft's heave acceleration
    ``h'' = x'' - g``. With ``lag_pole = p`` the lag ``p/(s+p)`` adds the state ``u``,
    ``u' = p (-K h'' - u)``; without it ``u = -K h''`` and the equation is
    ``(1 + K) h'' = -f(x') - w_n^2 x``. ``gain = 0`` (default) is the open loop.

    Parameters
    ----------
    t
        increasing sample times (s), starting at the release instant ``t[0]``.
    x0, xdot0
        initial displacement from equilibrium and velocity (a release from rest: ``xdot0 = 0``).
    wn
        natural frequency (rad/s), ``c_rise``, ``c_drop`` the damping factors (1/s), e.g.
        ``2 zeta w_n`` from :func:`damping_factor`.
    forcing
        ``g(t) = -h_g''(t)`` (Eq 7.5) as a callable of a float, or ``None`` for the free release.
    gain, lag_pole, u0
        the acceleration-feedback loop (``K >= 0``, ``p > 0`` or ``None``) and the initial
        lag state.

    Returns
    -------
    NonlinearRelease
        ``x``, ``x'``, ``x''``, ``h''`` and ``u`` on ``t`` and the velocity-reversal times.
    """
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 2 or not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise ValueError("t must be a 1-D increasing array of at least two samples, all finite")
    for name, v in (("x0", x0), ("xdot0", xdot0), ("u0", u0)):
        if not np.isfinite(v):
            raise ValueError(f"initial state {name} must be finite, got {v!r}")
    if forcing is not None and not callable(forcing):
        raise ValueError(f"forcing must be a callable g(t) (or None), got {type(forcing).__name__}")
    _check_damping(wn, c_rise, c_drop)
    k = check_loop_gain(gain)
    if k < 0:
        raise ValueError(f"gain must be non-negative (a gain that opposes the motion), got {gain}")
    p = check_lag_pole(lag_pole)
    g = (lambda _t: 0.0) if forcing is None else forcing
    wn2 = wn**2

    def rhs_of(c: float):
        if p is None:

            def rhs(tau, y):
                hdd = (-c * y[1] - wn2 * y[0]) / (1.0 + k)
                return [y[1], g(tau) + hdd]

        else:

            def rhs(tau, y):
                hdd = -c * y[1] - wn2 * y[0] + y[2]
                return [y[1], g(tau) + hdd, p * (-k * hdd - y[2])]

        return rhs

    def direction(tt: float, y: np.ndarray) -> float:
        if y[1] != 0.0:
            return float(np.sign(y[1]))
        a = rhs_of(0.0)(tt, y)[1]  # x' = 0: the damping force is zero
        return float(np.sign(a)) if a != 0.0 else 1.0

    t_end = t[-1]
    state = np.array([x0, xdot0] + ([] if p is None else [u0]), dtype=float)
    tt = t[0]
    ys = np.empty((state.size, t.size))
    cs = np.empty_like(t)
    switches: list[float] = []
    filled = 0
    while tt < t_end and filled < t.size:
        d = direction(tt, state)
        c = c_rise if d > 0 else c_drop

        def reversal(tau, y):
            return y[1]

        reversal.terminal = True
        reversal.direction = -d  # only a crossing away from the current direction
        sol = solve_ivp(
            rhs_of(c),
            (tt, t_end),
            state,
            events=reversal,
            dense_output=True,
            rtol=rtol,
            atol=atol,
            method="DOP853",
        )
        seg_end = sol.t[-1]
        # samples in [tt, seg_end] (the last segment includes t_end)
        idx = np.nonzero((t >= tt) & ((t < seg_end) | (seg_end >= t_end)))[0]
        idx = idx[idx >= filled]
        if idx.size:
            ys[:, idx] = sol.sol(t[idx])
            cs[idx] = c
            filled = idx[-1] + 1
        if sol.status == 1:  # event: velocity reversal
            switches.append(seg_end)
            state = sol.y[:, -1].copy()
            state[1] = 0.0
            if abs(seg_end - tt) < 1e-12:  # at rest at equilibrium: nothing more happens
                break
            tt = seg_end
        else:
            break
    if filled < t.size:  # at rest (x'' = 0, x' = 0): stays put
        ys[:, filled:] = state[:, None]
        ys[1, filled:] = 0.0
        cs[filled:] = c_drop
    xs, vs = ys[0], ys[1]
    us = ys[2] if p is not None else None
    gs = np.array([g(tt_) for tt_ in t]) if forcing is not None else np.zeros_like(t)
    if p is None:
        hdd = (-cs * vs - wn2 * xs) / (1.0 + k)
        us = -k * hdd
    else:
        hdd = -cs * vs - wn2 * xs + us
    return NonlinearRelease(t, xs, vs, gs + hdd, np.array(switches), hdd, us)


# --------------------------------------------------------------------------- height loss over waves (7.1.2, 7.1.4)


@dataclass(frozen=True)
class HeightLoss:
    """Periodic steady state of Eqs 7.6-7.8 over sinusoidal waves (:func:`height_loss`).

    Attributes
    ----------
    omega_e, amplitude, wn, c_rise, c_drop, gain, lag_pole
        the run.
    mean_x
        mean of ``x = h - h_g`` over whole periods in the steady state (m, or the unit of
        ``amplitude``); negative is a loss of hover height.
    mean_abs_xdot
        mean of ``|x'|``, the relative (gap) velocity.
    rms_hddot
        rms heave acceleration of the craft.
    drift
        change of ``mean_x`` between the last two averaging windows (a convergence check).
    """

    omega_e: float
    amplitude: float
    wn: float
    c_rise: float
    c_drop: float
    gain: float
    lag_pole: float | None
    mean_x: float
    mean_abs_xdot: float
    rms_hddot: float
    drift: float

    @property
    def loss(self) -> float:
        """Mean loss of hover height, ``-mean(x)`` (positive: the craft rides lower)."""
        return -self.mean_x

    @property
    def loss_from_velocity(self) -> float:
        """``(C_rise - C_drop) mean|x'| / (2 w_n^2)``: the loss the time average of Eq 7.6 implies.

        Over one period of a periodic state ``x''`` and (with the loop) ``u`` average to zero
        (``u`` follows ``h''`` through a lag), and ``x'`` averages to zero, so
        ``w_n^2 mean(x) = -mean f(x') = -(C_rise - C_drop) mean|x'| / 2``: the loss is set by
        the asymmetry of the damping and by the mean gap velocity alone.
        """
        return (self.c_rise - self.c_drop) * self.mean_abs_xdot / (2.0 * self.wn**2)


def _flat_loop(wn: float, c: float, gain: float, lag_pole: float | None) -> control.TransferFunction:
    """``h/h_g`` (= ``h''/h_g''``) of the flat plate with damping factor ``c`` and the acceleration loop."""
    quad = [1.0, c, wn**2]
    return closed_loop(flat_plate_plant(quad), gain=gain, lag_pole=lag_pole, disturbance=wave_acceleration(quad))


def relative_motion(
    omega_e: object, *, wn: float, c: float, gain: float = 0.0, lag_pole: float | None = None
) -> np.ndarray:
    """Complex amplitude of ``x = h - h_g`` per unit wave amplitude, linear flat plate (Eq 7.5), loop closed.

    ``X / a = T(j omega_e) - 1`` with ``T = h/h_g`` of :func:`closed_loop` (acceleration
    feedback, ``disturbance`` = :func:`wave_acceleration`) around the flat plate with
    damping factor ``c``; ``gain = 0`` is the open loop, ``-s^2 / (s^2 + c s + w_n^2)``.
    """
    w = np.asarray(omega_e, dtype=float)
    if w.size == 0:
        raise ValueError("omega_e is empty: give at least one encounter frequency (rad/s)")
    if not (np.all(np.isfinite(w)) and np.all(w > 0)):
        raise ValueError("omega_e must be positive and finite (rad/s)")
    tf = _flat_loop(wn, c, gain, lag_pole)
    return np.asarray(tf(1j * w), dtype=complex) - 1.0


def height_loss_harmonic(
    omega_e: object,
    *,
    wn: float,
    c_rise: float,
    c_drop: float,
    amplitude: float = 1.0,
    gain: float = 0.0,
    lag_pole: float | None = None,
) -> np.ndarray:
    """Mean height loss of Eqs 7.6-7.8 over sinusoidal waves, first-harmonic (describing-function) estimate.

    The describing function of ``f(x')`` (Eqs 7.7-7.8) for a sinusoidal ``x'`` is the mean
    damping ``(C_rise + C_drop) / 2`` plus a constant; with the relative motion ``X`` of that
    linear system (:func:`relative_motion`), ``mean|x'| = (2/pi) omega_e |X|`` and the exact
    time-average identity of :attr:`HeightLoss.loss_from_velocity` gives

    ``loss = (C_rise - C_drop) omega_e |X| / (pi w_n^2)``;

    in the open loop, with ``Omega = omega_e / w_n`` and mean damping ratio ``zeta``,
    ``loss / a = (2/pi) (zeta_rise - zeta_drop) Omega^3 / sqrt((1 - Omega^2)^2 + (2 zeta Omega)^2)``.
    :func:`height_loss` integrates the non-linear equations exactly to check it.
    """
    w = np.asarray(omega_e, dtype=float)
    if not (np.isfinite(amplitude) and amplitude > 0):
        raise ValueError(f"amplitude must be positive and finite, got {amplitude!r}")
    _check_damping(wn, c_rise, c_drop)
    x = relative_motion(w, wn=wn, c=0.5 * (c_rise + c_drop), gain=gain, lag_pole=lag_pole)
    return (c_rise - c_drop) * w * np.abs(x) * amplitude / (np.pi * wn**2)


def _slowest_decay(wn: float, c: float, gain: float, lag_pole: float | None) -> float:
    """Decay rate (1/s) of the slowest mode of the linear loop with damping factor ``c``."""
    plant = control.tf([1.0, 0.0, 0.0], [1.0, c, wn**2])
    poles = closed_loop_poles(plant, gain=gain, lag_pole=lag_pole) if gain else np.roots([1.0, c, wn**2])
    return float(-np.max(np.real(poles)))


def height_loss(
    omega_e: float,
    *,
    wn: float,
    c_rise: float,
    c_drop: float,
    amplitude: float = 1.0,
    gain: float = 0.0,
    lag_pole: float | None = None,
    samples_per_period: int = 128,
    settle_time_constants: float = 6.0,
    periods: int = 2,
    rtol: float = 1e-7,
) -> HeightLoss:
    """Mean loss of hover height over sinusoidal waves with direction-dependent damping (§§7.1.2, 7.1.4).

    Integrates Eqs 7.6-7.8 (:func:`nonlinear_heave`, optionally with the acceleration
    loop) under ``h_g = amplitude sin(omega_e t)`` (:func:`sinusoidal_ground`), starting on
    the first-harmonic periodic state of :func:`height_loss_harmonic` (whose error is a
    fraction of a per cent), until the slowest linear mode has decayed by
    ``settle_time_constants`` time constants (``e^-6``, with at least two periods), then
    averages over ``periods`` whole periods,
    ``samples_per_period`` samples each, and once more over the ``periods`` before for
    the ``drift``. The equations are positively homogeneous, so the loss scales with
    ``amplitude``.

    Raises
    ------
    ValueError
        for a non-positive ``omega_e`` or ``amplitude``, bad damping or loop arguments, or
        an unstable linearised loop.
    """
    g = sinusoidal_ground(amplitude, omega_e)
    if isinstance(periods, bool) or int(periods) != periods or periods < 1:
        raise ValueError(f"periods must be a positive integer, got {periods!r}")
    if isinstance(samples_per_period, bool) or int(samples_per_period) != samples_per_period or samples_per_period < 8:
        raise ValueError(f"samples_per_period must be an integer >= 8, got {samples_per_period!r}")
    _check_damping(wn, c_rise, c_drop)
    decay = min(_slowest_decay(wn, c, gain, lag_pole) for c in (c_rise, c_drop))
    if not decay > 0:
        raise ValueError(f"the linearised loop does not decay (rate {decay:g} 1/s): no steady state")
    period = 2.0 * np.pi / omega_e
    n_settle = max(int(np.ceil(settle_time_constants / decay / period)), 2)
    n = int(samples_per_period)
    n_tot = (n_settle + 2 * periods) * n
    t = np.arange(n_tot + 1) * (period / n)
    # start on the first-harmonic periodic state (h_g = Im a e^{jwt}), so only its small error decays
    tf = _flat_loop(wn, 0.5 * (c_rise + c_drop), gain, lag_pole)
    big_t = complex(tf(1j * omega_e))
    x_amp = amplitude * (big_t - 1.0)
    x_mean = -float(height_loss_harmonic(omega_e, wn=wn, c_rise=c_rise, c_drop=c_drop, amplitude=amplitude,
                                         gain=gain, lag_pole=lag_pole))  # fmt: skip
    p = check_lag_pole(lag_pole)
    u0 = 0.0
    if p is not None and gain:
        u0 = float(np.imag(-gain * p / (1j * omega_e + p) * (-(omega_e**2) * amplitude * big_t)))
    r = nonlinear_heave(
        t, float(np.imag(x_amp)) + x_mean, wn=wn, c_rise=c_rise, c_drop=c_drop,
        xdot0=float(np.real(x_amp)) * omega_e, forcing=g, gain=gain, lag_pole=lag_pole, u0=u0,
        rtol=rtol, atol=1e-12 * amplitude,
    )  # fmt: skip
    last = slice(n_tot - periods * n, n_tot)
    before = slice(n_tot - 2 * periods * n, n_tot - periods * n)
    return HeightLoss(
        omega_e=float(omega_e),
        amplitude=float(amplitude),
        wn=float(wn),
        c_rise=float(c_rise),
        c_drop=float(c_drop),
        gain=float(gain),
        lag_pole=lag_pole,
        mean_x=float(np.mean(r.x[last])),
        mean_abs_xdot=float(np.mean(np.abs(r.xdot[last]))),
        rms_hddot=float(np.sqrt(np.mean(r.hddot[last] ** 2))),
        drift=float(np.mean(r.x[last]) - np.mean(r.x[before])),
    )
