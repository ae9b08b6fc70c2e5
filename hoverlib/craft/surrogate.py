"""Surrogate experiments for the identifications of Chapter 7.

The thesis's recorded traces were never printed. Each function here *simulates*
the experiment that section 7.1 describes from the thesis's own identified model,
adds seeded Gaussian measurement noise and returns an :class:`~hoverlib.ident.experiment.Experiment`.
Nothing here is measured data: every object, name and description says
"surrogate".

Choices that the thesis does not state (sampling rate, duration, input
bandwidth, wave-train length, arm speed, noise level) are stated in each
function's docstring and in the experiment's ``description``. The common noise
model: white Gaussian noise of standard deviation ``noise`` times the rms of the
noise-free trace, added to each recorded output independently; inputs are
taken as known exactly.

Every builder returns the book's one experiment type,
:class:`hoverlib.ident.experiment.Experiment`, whose ``description`` starts with
"surrogate". The noise-free traces are computed by the book's one simulator,
:func:`hoverlib.lti.simulate` (exact for the input under the experiment's
``hold``), or, for the non-linear release tests, by
:func:`hoverlib.craft.heave.nonlinear_heave`. The identifications use the same
simulator: a surrogate shows identifiability, never agreement with the thesis's
experiment.

Arguments use the book's vocabulary: ``noise`` (fraction of rms), ``dt``
(sampling interval, s), ``hold`` (``"zoh"``/``"foh"``), ``rng`` (a seed or a
:class:`numpy.random.Generator`).
"""

from __future__ import annotations

import control
import numpy as np
import scipy.signal as sig

from hoverlib import lti
from hoverlib.craft import heave
from hoverlib.ident.experiment import Experiment, as_array
from hoverlib.thesis import models

__all__ = [
    "NOISE",
    "normalised",
    "add_noise",
    "surrogate_experiment",
    "surrogate_g_alpha_random",
    "surrogate_inner_loop_step",
    "surrogate_cushion_pressure_step",
    "surrogate_release_test",
    "surrogate_release_tests",
    "RELEASE_OFFSETS_MM",
    "ZETA_RISE",
    "ZETA_DROP",
    "WN_RELEASE",
    "surrogate_waves_10ft",
    "surrogate_waves_3p3ft",
    "surrogate_cushion_craft_blade",
    "surrogate_cushion_craft_release",
]

#: Default measurement-noise level of every surrogate experiment: standard deviation
#: as a fraction of the rms of the noise-free trace (the thesis: whirling-arm data
#: "not corrupted badly by noise", section 3.2.1).
NOISE = 0.02

#: Surrogate release-test damping ratios (a choice, section 7.1.2): the rising value
#: "almost twice" the dropping one (ratio 1.93), mean 0.22 (the value quoted in 7.1.3).
ZETA_RISE = 0.29
ZETA_DROP = 0.15
#: Natural frequency of the surrogate release tests: ``sqrt(676) = 26`` rad/s of Eq 7.11.
WN_RELEASE = 26.0
#: Release offsets from equilibrium of the six surrogate transients (mm; negative =
#: locked below equilibrium, so the craft rises when released).
RELEASE_OFFSETS_MM = (-6.0, -4.0, -2.0, 2.0, 4.0, 6.0)


def normalised(sys: control.TransferFunction) -> control.TransferFunction:
    """``sys`` scaled to unit static gain, as in every surrogate (the thesis's figures are "Normalised")."""
    k = control.dcgain(sys)
    if not np.isfinite(k) or k == 0:
        raise ValueError(f"cannot normalise a system with static gain {k}")
    return sys * (1.0 / float(np.real(k)))


def _check(noise: float, dt: float, duration_s: float, hold: str = "zoh") -> None:
    if not noise >= 0:
        raise ValueError(f"noise level must be non-negative, got {noise}")
    if not dt > 0:
        raise ValueError(f"sampling interval dt must be positive, got {dt} s")
    if not duration_s > 0:
        raise ValueError(f"duration must be positive, got {duration_s} s")
    if not duration_s >= 3 * dt:
        raise ValueError(f"duration {duration_s} s holds fewer than 3 samples of dt = {dt} s")
    if hold not in lti.HOLDS:
        raise ValueError(f"hold must be 'zoh' or 'foh', got {hold!r}")


def _grid(dt: float, duration_s: float) -> np.ndarray:
    n = int(round(duration_s / dt))
    return np.arange(n) * dt


def add_noise(y: np.ndarray, noise: float, rng: object) -> tuple[np.ndarray, float]:
    """The surrogate measurement-noise model: ``y`` plus white Gaussian noise.

    The standard deviation is ``noise`` times the rms of the noise-free ``y``; returns
    the noisy trace and that standard deviation. Every surrogate in the book uses this.
    ``rng`` is a :class:`numpy.random.Generator` (drawn from) or a seed.
    """
    if not noise >= 0:
        raise ValueError(f"noise level must be non-negative, got {noise}")
    y = as_array(y, "y")
    rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    sd = noise * _rms(y)
    return y + sd * rng.standard_normal(y.size), sd


def surrogate_experiment(
    sys: control.TransferFunction,
    t: object,
    u: object,
    noise: float,
    rng: object,
    *,
    name: str = "surrogate",
    hold: str = "zoh",
) -> Experiment:
    """A **surrogate** experiment: ``sys`` driven by ``u`` (under ``hold``) plus :func:`add_noise`.

    The output is computed by :func:`hoverlib.lti.simulate`. The experiment's name
    always contains "surrogate".
    """
    t = as_array(t, "t")
    u = as_array(u, "u")
    if t.size != u.size:
        raise ValueError(f"t and u have different lengths {t.size} and {u.size}")
    clean = lti.simulate(sys, t, u, hold)
    y, _ = add_noise(clean, noise, rng)
    if "surrogate" not in name:
        name = f"surrogate {name}"
    return Experiment(t, u, {"y": y}, hold=hold, name=name, clean={"y": clean}, true_model={"y": sys},
                      noise=noise, description=f"surrogate: {name}, noise {100 * noise:g} % of rms")  # fmt: skip


def _rms(y: np.ndarray) -> float:
    return float(np.sqrt(np.mean(y**2)))


def _experiment(
    name: str,
    *,
    t: np.ndarray,
    u: np.ndarray,
    clean: dict[str, np.ndarray],
    true_model: dict[str, object],
    noise: float,
    rng: np.random.Generator,
    seed: object,
    description: str,
    hold: str = "zoh",
    noise_free: dict[str, np.ndarray] | None = None,
    inputs: dict[str, np.ndarray] | None = None,
    events: dict[str, float] | None = None,
) -> Experiment:
    """Record each trace of ``clean`` with :func:`add_noise` (in order, from ``rng``) and build the experiment.

    ``noise_free`` adds clean-only components that are not recorded; the noise level,
    hold and seed are appended to ``description``.
    """
    traces = {k: add_noise(y, noise, rng)[0] for k, y in clean.items()}
    seed_text = f", seed {seed}" if isinstance(seed, int | np.integer) else ""
    return Experiment(
        t=t,
        u=u,
        traces=traces,
        inputs=inputs or {},
        hold=hold,
        name=name,
        description=f"{description}, input {hold}, noise {100 * noise:g} % of rms{seed_text}",
        clean={**clean, **(noise_free or {})},
        true_model=true_model,
        noise=noise,
        events=events or {},
    )


def _sim(sys: control.TransferFunction, t: np.ndarray, u: np.ndarray, hold: str) -> np.ndarray:
    return lti.simulate(sys, t, u, hold)


def surrogate_g_alpha_random(
    *,
    rng: int = 701,
    noise: float = NOISE,
    dt: float = 1e-3,
    hold: str = "zoh",
    duration_s: float = 1.0,
    bandwidth_hz: float = 100.0,
) -> Experiment:
    """Surrogate of Fig 7.2: blade-angle response of ``G_alpha`` (Eq 7.1) to a random input.

    Section 7.1.1: craft locked at a nominal height, fan at 5200 rpm, servo driven by
    a function generator. Choices: the "random" input is white Gaussian noise
    low-pass filtered by a 4th-order Butterworth at ``bandwidth_hz`` (100 Hz covers
    the 59 Hz pair of Eq 7.1), unit rms, held between samples; 1 s at 1 kHz. The
    model is Eq 7.1 normalised to unit static gain, as Fig 7.2 is "Normalized".
    """
    _check(noise, dt, duration_s, hold)
    if not 0 < bandwidth_hz < 0.5 / dt:
        raise ValueError(f"bandwidth {bandwidth_hz} Hz must lie below Nyquist {0.5 / dt:g} Hz")
    gen = np.random.default_rng(rng)
    t = _grid(dt, duration_s)
    b, a = sig.butter(4, bandwidth_hz * 2 * dt)
    u = sig.lfilter(b, a, gen.standard_normal(t.size))
    u /= np.sqrt(np.mean(u**2))
    g = normalised(models.G_alpha())
    return _experiment(
        "surrogate Fig 7.2",
        t=t,
        u=u,
        clean={"alpha": _sim(g, t, u, hold)},
        true_model={"alpha": g},
        noise=noise,
        rng=gen,
        seed=rng,
        hold=hold,
        description=f"surrogate: Eq 7.1 (unit static gain) driven by band-limited ({bandwidth_hz:g} Hz) "
        f"random voltage, {duration_s:g} s at {1 / dt:g} Hz",
    )


def surrogate_inner_loop_step(
    *, rng: int = 702, noise: float = NOISE, dt: float = 1e-3, hold: str = "zoh", duration_s: float = 0.6
) -> Experiment:
    """Surrogate of Fig 7.3: step on the servo torque motor, three recorded traces.

    Traces ``alpha`` (``G_alpha``), ``p_loop`` (``G_alpha G_alphaL``) and ``p_cushion``
    (``G_alpha G_alphaL G_LC``), Eqs 7.1-7.3, each normalised to unit final value
    ("Normalised step response to voltage input"). Choices: unit step at ``t = 0``,
    0.6 s (seven time constants of the slowest pole, 1/12.3 s) at 1 kHz.
    """
    _check(noise, dt, duration_s, hold)
    gen = np.random.default_rng(rng)
    t = _grid(dt, duration_s)
    u = np.ones_like(t)
    ga = normalised(models.G_alpha())
    gal = normalised(models.G_alphaL())
    glc = normalised(models.G_LC())
    true = {"alpha": ga, "p_loop": ga * gal, "p_cushion": ga * gal * glc}
    return _experiment(
        "surrogate Fig 7.3",
        t=t,
        u=u,
        clean={k: _sim(g, t, u, hold) for k, g in true.items()},
        true_model=true,
        noise=noise,
        rng=gen,
        seed=rng,
        hold=hold,
        description=f"surrogate: unit voltage step through Eqs 7.1-7.3 (each normalised), blade angle, "
        f"loop and cushion pressure, {duration_s:g} s at {1 / dt:g} Hz",
    )


def surrogate_cushion_pressure_step(
    *, rng: int = 703, noise: float = NOISE, dt: float = 1e-3, hold: str = "zoh", duration_s: float = 0.6
) -> Experiment:
    """Surrogate of Fig 7.4: cushion-pressure response to a step in blade angle.

    ``P_c / alpha = G_alphaL G_LC`` (Eqs 7.2-7.3), normalised. Choices: ideal unit
    blade-angle step at ``t = 0``, 0.6 s at 1 kHz.
    """
    _check(noise, dt, duration_s, hold)
    gen = np.random.default_rng(rng)
    t = _grid(dt, duration_s)
    u = np.ones_like(t)
    g = normalised(models.G_alphaL() * models.G_LC())
    return _experiment(
        "surrogate Fig 7.4",
        t=t,
        u=u,
        clean={"p_cushion": _sim(g, t, u, hold)},
        true_model={"p_cushion": g},
        noise=noise,
        rng=gen,
        seed=rng,
        hold=hold,
        description=f"surrogate: unit blade-angle step through Eqs 7.2-7.3 (normalised), {duration_s:g} s "
        f"at {1 / dt:g} Hz",
    )


def surrogate_release_test(
    offset_mm: float,
    *,
    rng: int = 705,
    noise: float = NOISE,
    dt: float = 2.5e-4,
    hold: str = "zoh",
    duration_s: float = 0.6,
    zeta_rise: float = ZETA_RISE,
    zeta_drop: float = ZETA_DROP,
    wn: float = WN_RELEASE,
) -> Experiment:
    """Surrogate of one release test of Figs 7.5-7.6 with the non-linear damping of Eqs 7.6-7.8.

    The craft is locked ``offset_mm`` from equilibrium (negative: below, so it rises
    first) and released from rest at ``t = 0``. Traces: ``p_cushion`` proportional to the
    heave acceleration (``A_e dP_c = m x''``), normalised by ``w_n^2 |x_0|``, and
    ``height``, the change of heave height since release, ``(x - x_0) / |x_0|``. Both are
    responses to a unit step "of heave height" (Fig 7.6): for the linear model ``x''`` is the step response of
    ``-sign(x_0) w_n^2 s^2 / (s^2 + 2 zeta w_n s + w_n^2)`` and ``(x - x_0)/|x_0|`` is
    the step response of ``-sign(x_0) w_n^2/(s^2 + 2 zeta w_n s + w_n^2)``.
    ``true_model`` holds the linear model valid up to the first velocity reversal.
    Choices: ``zeta_rise = 0.29``, ``zeta_drop = 0.15`` (ratio 1.93, mean 0.22),
    ``w_n = 26`` rad/s, 0.6 s at 4 kHz (at 1 kHz the damping ratio identified from
    the first swing scatters by about 0.05 between seeds at 2 % noise; 4 kHz makes the
    comparison of rise and drop informative). The piecewise-linear damping is positively
    homogeneous, so the offset only scales the trace.
    """
    _check(noise, dt, duration_s, hold)
    if offset_mm == 0:
        raise ValueError("a release test needs a non-zero offset from equilibrium")
    gen = np.random.default_rng(rng)
    t = _grid(dt, duration_s)
    sgn = float(np.sign(offset_mm))
    sol = heave.nonlinear_heave(
        t,
        sgn,
        wn=wn,
        c_rise=heave.damping_factor(zeta_rise, wn),
        c_drop=heave.damping_factor(zeta_drop, wn),
    )
    rising = offset_mm < 0
    den = [1.0, heave.damping_factor(zeta_rise if rising else zeta_drop, wn), wn**2]
    true = {
        "p_cushion": control.tf([-sgn, 0.0, 0.0], den),
        "height": control.tf([-sgn * wn**2], den),  # x - x0 for a unit step (x0 = sgn)
    }
    return _experiment(
        f"surrogate release {offset_mm:+g} mm",
        t=t,
        u=np.ones_like(t),
        clean={"p_cushion": sol.xddot / wn**2, "height": sol.x - sol.x[0]},
        true_model=true,
        noise=noise,
        rng=gen,
        seed=rng,
        hold=hold,
        description=f"surrogate: release from rest {abs(offset_mm):g} mm {'below' if rising else 'above'}"
        f" equilibrium ({'rising' if rising else 'dropping'} first), Eqs 7.6-7.8 with "
        f"zeta_rise={zeta_rise:g}, zeta_drop={zeta_drop:g}, w_n={wn:g} rad/s, {duration_s:g} s at "
        f"{1 / dt:g} Hz",
    )


def surrogate_release_tests(*, rng: int = 705, noise: float = NOISE, **kw) -> tuple[Experiment, ...]:
    """The six surrogate release tests of Fig 7.5 (offsets :data:`RELEASE_OFFSETS_MM`).

    Transient ``i`` uses the seed ``rng + i`` (``rng`` an integer here).
    """
    return tuple(
        surrogate_release_test(off, rng=rng + i, noise=noise, **kw) for i, off in enumerate(RELEASE_OFFSETS_MM)
    )


def surrogate_waves_10ft(
    model: str = "third_order",
    *,
    rng: int = 707,
    noise: float = NOISE,
    dt: float = 1e-3,
    hold: str = "zoh",
    n_waves: int = 3,
    lead_s: float = 0.1,
    tail_s: float = 0.8,
    speed_ft_s: float = heave.ARM_SPEED_FT_S,
) -> Experiment:
    """Surrogate of the runs over the 10 ft waves: Figs 7.7 (a-c), 7.9 and 7.11.

    ``model`` is ``"third_order"`` (Eq 7.9 with ``C(s)`` of Eq 7.10),
    ``"flat_plate"`` (Eq 7.11) or ``"closed_loop"`` (Fig 7.10, ``C(s)`` of Eq 7.12),
    see :mod:`hoverlib.craft.heave` for the numerators. Traces: ``height`` (input the wave
    height ``h_w``), ``p_cushion`` and ``acceleration`` (both proportional to ``h''``,
    input the wave acceleration ``h_w''``; normalised, so the two clean traces are
    equal and differ only by their noise). Choices: ``n_waves = 3`` solid
    (1 - cos) waves of 10 ft met after ``lead_s`` of flat wall and followed by
    ``tail_s`` of flat wall, arm speed 25 ft/s (``w_e = 15.7`` rad/s), 1 kHz.
    """
    makers = {
        "third_order": heave.third_order_heave,
        "flat_plate": heave.flat_plate_heave,
        "closed_loop": heave.series_lag_7_12,
    }
    if model not in makers:
        raise ValueError(f"model must be one of {sorted(makers)}, got {model!r}")
    gen = np.random.default_rng(rng)
    dur = lead_s + n_waves * 10.0 / speed_ft_s + tail_s
    _check(noise, dt, dur, hold)
    t = _grid(dt, dur)
    w = heave.wave_train(t, 10.0, n_waves, speed_ft_s=speed_ft_s, t_start=lead_s)
    g = makers[model]()
    acc = _sim(g, t, w.ddh, hold)
    clean = {"height": _sim(g, t, w.h, hold), "p_cushion": acc, "acceleration": acc.copy()}
    return _experiment(
        f"surrogate 10 ft waves ({model})",
        t=t,
        u=w.h,
        clean=clean,
        true_model={k: g for k in clean},
        noise=noise,
        rng=gen,
        seed=rng,
        hold=hold,
        description=f"surrogate: {model.replace('_', '-')} heave model over {n_waves} solid 10 ft waves "
        f"at {speed_ft_s:g} ft/s, {dur:.2f} s at {1 / dt:g} Hz",
        inputs={"height": w.h, "p_cushion": w.ddh, "acceleration": w.ddh},
        events={"wave_start": w.t_start, "wave_end": w.t_end},
    )


def surrogate_waves_3p3ft(
    *,
    rng: int = 709,
    noise: float = NOISE,
    dt: float = 1e-3,
    hold: str = "zoh",
    n_waves: int = 8,
    lead_s: float = 0.05,
    tail_s: float = 0.6,
    pitch_amplitude: float = 1.0,
    speed_ft_s: float = heave.ARM_SPEED_FT_S,
) -> Experiment:
    """Surrogate of Figs 7.13-7.15: heave acceleration over the 3.3 ft waves with pitching.

    The flat-plate model (Eq 7.11) driven by the wave acceleration of ``n_waves`` solid
    3.3 ft waves, plus the pitching transient of :func:`hoverlib.craft.heave.pitching_transient`
    over the first cushion length ``L = 4.125`` ft (to point A, Fig 7.14). Choices:
    ``pitch_amplitude`` = 1.0 times the peak of the heave-acceleration response, 8 waves,
    25 ft/s (``w_e = 47.6`` rad/s, L travelled in 0.165 s), 1 kHz. ``true_model`` is the
    flat-plate model; the trace ``acceleration`` includes the pitching component,
    ``heave_only`` (in ``clean``) does not.
    """
    gen = np.random.default_rng(rng)
    dur = lead_s + n_waves * 3.3 / speed_ft_s + tail_s
    _check(noise, dt, dur, hold)
    t = _grid(dt, dur)
    w = heave.wave_train(t, 3.3, n_waves, speed_ft_s=speed_ft_s, t_start=lead_s)
    g = heave.flat_plate_heave()
    acc = _sim(g, t, w.ddh, hold)
    pitch = heave.pitching_transient(w, amplitude=pitch_amplitude * float(np.max(np.abs(acc))))
    return _experiment(
        "surrogate 3.3 ft waves",
        t=t,
        u=w.ddh,
        clean={"acceleration": acc + pitch},
        true_model={"acceleration": g},
        noise=noise,
        rng=gen,
        seed=rng,
        hold=hold,
        description=f"surrogate: flat-plate heave acceleration over {n_waves} solid 3.3 ft waves at "
        f"{speed_ft_s:g} ft/s plus a pitching transient over L = {heave.CUSHION_LENGTH_FT:g} ft, "
        f"{dur:.2f} s at {1 / dt:g} Hz",
        noise_free={"heave_only": acc, "pitching": pitch},
        inputs={"acceleration": w.ddh},
        events={
            "wave_start": w.t_start,
            "wave_end": w.t_end,
            "point_A": w.t_start + heave.CUSHION_LENGTH_FT / speed_ft_s,
        },
    )


def surrogate_cushion_craft_blade(
    *,
    rng: int = 711,
    noise: float = NOISE,
    dt: float = 1e-3,
    hold: str = "zoh",
    duration_s: float = 1.0,
    square_hz: float = 4.0,
) -> Experiment:
    """Surrogate of Fig 7.16, experiment (I): blade angle oscillated by a function generator.

    Craft running over the flat wall; the servo is driven by a ``square_hz`` square wave
    (a function-generator waveform, a choice), the cushion pressure follows the inner-loop
    chain ``G_alpha G_alphaL G_LC`` (Eqs 7.1-7.3, normalised) and the heave acceleration is
    ``G_ch(s) P_c`` with ``G_ch`` second order, ``w_n = 75`` rad/s, ``zeta = 0.7``
    (section 7.1.6, unit static gain). The input of the identification is the recorded
    cushion pressure, taken as noise-free; the acceleration carries the noise. 1 s at 1 kHz.
    """
    _check(noise, dt, duration_s, hold)
    gen = np.random.default_rng(rng)
    t = _grid(dt, duration_s)
    v = sig.square(2 * np.pi * square_hz * t)
    chain = normalised(models.G_alpha() * models.G_alphaL() * models.G_LC())
    pc = _sim(chain, t, v, hold)
    g = models.G_ch()
    return _experiment(
        "surrogate Fig 7.16",
        t=t,
        u=pc,
        clean={"acceleration": _sim(g, t, pc, hold)},
        true_model={"acceleration": g},
        noise=noise,
        rng=gen,
        seed=rng,
        hold=hold,
        description=f"surrogate: {square_hz:g} Hz square-wave servo voltage through Eqs 7.1-7.3 gives P_c, "
        f"acceleration = G_ch P_c (w_n 75 rad/s, zeta 0.7), {duration_s:g} s at {1 / dt:g} Hz",
    )


def surrogate_cushion_craft_release(
    *,
    rng: int = 712,
    noise: float = NOISE,
    dt: float = 1e-3,
    hold: str = "zoh",
    duration_s: float = 0.6,
    offset_mm: float = -4.0,
) -> Experiment:
    """Surrogate of Fig 7.17, experiment (II): release from a nominal height.

    The cushion-pressure transient of a release test (as :func:`surrogate_release_test`,
    noise-free, the input) drives ``G_ch(s)`` (section 7.1.6) to give the recorded heave
    acceleration. Choices: released 4 mm below equilibrium, 0.6 s at 1 kHz.
    The release-test defaults otherwise (``zeta_rise``, ``zeta_drop``, ``w_n = 26`` rad/s).
    """
    _check(noise, dt, duration_s, hold)
    gen = np.random.default_rng(rng)
    rel = surrogate_release_test(offset_mm, rng=rng, noise=0.0, dt=dt, duration_s=duration_s)
    t, pc = rel.t, rel.clean["p_cushion"]
    g = models.G_ch()
    return _experiment(
        "surrogate Fig 7.17",
        t=t,
        u=pc,
        clean={"acceleration": _sim(g, t, pc, hold)},
        true_model={"acceleration": g},
        noise=noise,
        rng=gen,
        seed=rng,
        hold=hold,
        description=f"surrogate: cushion pressure of a release {abs(offset_mm):g} mm "
        f"{'below' if offset_mm < 0 else 'above'} equilibrium drives G_ch (w_n 75 rad/s, zeta 0.7), "
        f"{duration_s:g} s at {1 / dt:g} Hz",
    )
