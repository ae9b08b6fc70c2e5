"""The solid waves of the whirling arm (Chapters 6-7, Appendix C): wave trains, runs over them, their rms.

The whirling-arm model meets solid waves fixed to the chamber wall: trains of 10 ft
waves (§§6.1.2, 7.1.3) and of steep 3.3 ft waves (§7.1.5), and, for the height-loss
analysis, sinusoidal ground met at the encounter frequency ``w_e = 2 pi V / lambda``
(Appendix C, "as for Whirling Arm", Eq C16). The thesis gives the wavelengths but not
the arm speed (:data:`ARM_SPEED_FT_S`).

:func:`wave_train` is the height under the craft and its derivatives (the input of the
acceleration models is ``h_w''``); :func:`pitching_transient` the extra acceleration
while the craft pitches onto the 3.3 ft waves (Fig 7.14); :func:`sinusoidal_ground`
the forcing ``g(t) = -h_g''`` of Eq 7.5; :func:`wave_run` the response of a model to a
run over a train, and :func:`rms_reduction` the rms reduction of §6.1.2 over such runs.

Distances are in feet where the thesis gives feet (the wave trains, ``L``); times in
seconds, frequencies in rad/s.
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np

__all__ = [
    "FT_M",
    "ARM_SPEED_FT_S",
    "CUSHION_LENGTH_FT",
    "WaveTrain",
    "wave_train",
    "pitching_transient",
    "sinusoidal_ground",
    "encounter_frequency",
    "wave_run",
    "rms_reduction",
]

#: one foot in metres.
FT_M = 0.3048
#: Whirling-arm speed used for the surrogate wave runs (a choice: the thesis text does
#: not state it). Froude-scaling an assumed full-scale 30-35 kn to the 0.19-scale model in
#: earth gravity gives 30..35 kn * 0.514 * sqrt(0.19) = 6.7..7.8 m/s; 25 ft/s = 7.6 m/s lies in
#: that range. In the arm's field from the hover balance (about 3 g) the same speeds are
#: 39-45 ft/s (:func:`hoverlib.craft.arm_speed.arm_speeds`).
ARM_SPEED_FT_S = 25.0
#: Distance ``L`` of the pitching transient over the 3.3 ft waves, section 7.1.5 / Fig 7.14.
CUSHION_LENGTH_FT = 4.125


@dataclass(frozen=True)
class WaveTrain:
    """A solid wave train met by the craft: height and its time derivatives (normalised)."""

    t: np.ndarray
    h: np.ndarray
    dh: np.ndarray
    ddh: np.ndarray
    wavelength_ft: float
    n_waves: int
    speed_ft_s: float
    t_start: float

    @property
    def encounter_frequency(self) -> float:
        """``w_e = 2 pi V / lambda`` in rad/s (Appendix C, "as for Whirling Arm"; :func:`encounter_frequency`)."""
        return encounter_frequency(self.speed_ft_s, self.wavelength_ft)

    @property
    def t_end(self) -> float:
        """Time at which the craft leaves the train."""
        return self.t_start + self.n_waves * self.wavelength_ft / self.speed_ft_s


def wave_train(
    t: np.ndarray,
    wavelength_ft: float,
    n_waves: int,
    *,
    speed_ft_s: float = ARM_SPEED_FT_S,
    t_start: float = 0.0,
    height: float = 1.0,
) -> WaveTrain:
    """Height under the craft of ``n_waves`` solid (1 - cos) humps on the flat wall.

    ``h_w = height/2 * (1 - cos(2 pi x / lambda))`` for ``0 <= x <= n lambda`` with
    ``x = V (t - t_start)``, zero elsewhere: the train rises from and returns to the
    flat wall with zero slope, so ``h_w`` and ``h_w'`` are continuous and ``h_w''``
    is bounded (the input of the acceleration models). ``height`` is crest-to-trough
    (the thesis's graphs are normalised, so 1 by default). The thesis gives the
    wavelengths (10 ft, 3.3 ft) but not the arm speed; see :data:`ARM_SPEED_FT_S`.

    Raises
    ------
    ValueError
        On empty, NaN or infinite times, a non-positive or non-finite wavelength, speed or
        height, fewer than one wave, or a non-finite ``t_start``.
    """
    t = np.asarray(t, dtype=float)
    if t.size == 0:
        raise ValueError("t is empty: give the sample times (s)")
    if not np.all(np.isfinite(t)):
        raise ValueError("t contains NaN or inf: the times must be finite")
    if not (np.isfinite(wavelength_ft) and np.isfinite(speed_ft_s)) or wavelength_ft <= 0 or speed_ft_s <= 0:
        raise ValueError(
            f"wavelength_ft and speed_ft_s must be positive and finite, got {wavelength_ft!r}, {speed_ft_s!r}"
        )
    if n_waves < 1:
        raise ValueError(f"n_waves must be at least 1, got {n_waves}")
    if not (np.isfinite(height) and height > 0):
        raise ValueError(f"wave height must be finite and positive (crest to trough), got {height!r}")
    if not np.isfinite(t_start):
        raise ValueError(f"t_start must be finite, got {t_start!r}")
    k = 2 * np.pi / wavelength_ft
    x = speed_ft_s * (t - t_start)
    on = (x >= 0) & (x <= n_waves * wavelength_ft)
    w = k * speed_ft_s
    h = np.where(on, 0.5 * height * (1 - np.cos(k * x)), 0.0)
    dh = np.where(on, 0.5 * height * w * np.sin(k * x), 0.0)
    ddh = np.where(on, 0.5 * height * w**2 * np.cos(k * x), 0.0)
    return WaveTrain(t, h, dh, ddh, wavelength_ft, n_waves, speed_ft_s, t_start)


def pitching_transient(
    wave: WaveTrain,
    *,
    amplitude: float,
    length_ft: float = CUSHION_LENGTH_FT,
    phase: float = np.pi / 2,
) -> np.ndarray:
    """Extra acceleration seen by the accelerometer while the craft pitches onto the waves.

    Section 7.1.5: over the steep 3.3 ft waves the craft pitches until "the whole
    craft is physically on top of the waves", i.e. for about one cushion length
    ``L = 4.125 ft`` of travel (to point A of Fig 7.14). The thesis gives no model
    of it; the surrogate uses a wave-frequency component whose amplitude falls
    linearly from ``amplitude`` to zero over ``length_ft`` of travel:
    ``amplitude * (1 - x/L) * sin(w_e (t - t_start) + phase)`` for ``0 <= x < L``.

    Raises
    ------
    ValueError
        If ``wave`` is not a :class:`WaveTrain`, ``length_ft`` is not positive and
        finite, or ``amplitude`` or ``phase`` is not finite.
    """
    if not isinstance(wave, WaveTrain):
        raise ValueError(f"wave must be a WaveTrain (from wave_train), got {type(wave).__name__}")
    if not (np.isfinite(length_ft) and length_ft > 0):
        raise ValueError(f"length_ft must be positive and finite, got {length_ft}")
    if not (np.isfinite(amplitude) and np.isfinite(phase)):
        raise ValueError(f"amplitude and phase must be finite, got {amplitude!r}, {phase!r}")
    x = wave.speed_ft_s * (wave.t - wave.t_start)
    on = (x >= 0) & (x < length_ft)
    env = np.where(on, 1.0 - x / length_ft, 0.0)
    return amplitude * env * np.sin(wave.encounter_frequency * (wave.t - wave.t_start) + phase)


def sinusoidal_ground(amplitude: float, omega_e: float):
    """Forcing ``g(t) = -h_g''`` of Eq 7.5 for the ground ``h_g = amplitude sin(omega_e t)``.

    The solid sinusoidal waves of the whirling arm met at the encounter frequency
    ``omega_e = 2 pi V / lambda`` (Appendix C, "as for Whirling Arm", Eq C16).
    """
    if not (np.isfinite(amplitude) and amplitude > 0):
        raise ValueError(f"amplitude must be positive and finite, got {amplitude!r}")
    if not (np.isfinite(omega_e) and omega_e > 0):
        raise ValueError(f"omega_e must be positive and finite (rad/s), got {omega_e!r}")
    a2 = amplitude * omega_e**2

    def g(t: float) -> float:
        return a2 * np.sin(omega_e * t)

    return g


def encounter_frequency(speed_ft_s: float, wavelength_ft: float = 10.0) -> float:
    """``omega_e = 2 pi V / lambda`` (rad/s) of the whirling arm (Appendix C), feet and seconds."""
    if not (np.isfinite(speed_ft_s) and speed_ft_s > 0 and np.isfinite(wavelength_ft) and wavelength_ft > 0):
        raise ValueError(f"speed and wavelength must be positive and finite, got {speed_ft_s!r}, {wavelength_ft!r}")
    return 2.0 * np.pi * speed_ft_s / wavelength_ft


# --------------------------------------------------------------------------- rms over a run of solid waves (6.1.2)


def wave_run(
    sys: object,
    speed_ft_s: float,
    *,
    wavelength_ft: float = 10.0,
    n_waves: int = 3,
    fs_hz: float = 1000.0,
    lead_s: float = 0.1,
    tail_s: float = 0.5,
) -> tuple[np.ndarray, np.ndarray, WaveTrain]:
    """Response of ``sys`` (input: wave acceleration ``h_w''``) to a run over ``n_waves`` solid waves.

    The whirling-arm run of §6.1.2: ``lead_s`` of flat wall, ``n_waves`` (1 - cos) waves of
    ``wavelength_ft`` met at ``speed_ft_s`` (:func:`wave_train`, unit crest-to-trough height),
    ``tail_s`` of flat wall, simulated with :func:`hoverlib.lti.simulate` (exact for the
    input held between samples at ``fs_hz``). Returns ``(t, y, wave)``.

    Raises
    ------
    ValueError
        If ``sys`` is not a stable python-control system, or ``speed_ft_s``, ``fs_hz``,
        ``lead_s``, ``tail_s`` or the wave train's arguments are out of range.
    """
    from hoverlib import lti

    if not (np.isfinite(speed_ft_s) and speed_ft_s > 0):
        raise ValueError(f"speed_ft_s must be positive and finite, got {speed_ft_s!r}")
    if not (np.isfinite(fs_hz) and fs_hz > 0):
        raise ValueError(f"fs_hz must be positive and finite, got {fs_hz!r}")
    if not (np.isfinite(lead_s) and lead_s >= 0 and np.isfinite(tail_s) and tail_s >= 0):
        raise ValueError(f"lead_s and tail_s must be finite and non-negative, got {lead_s!r}, {tail_s!r}")
    if isinstance(sys, control.LTI):
        poles = control.poles(sys)
        if np.any(poles.real >= 0):
            raise ValueError(
                f"sys is not stable (pole(s) {np.round(poles[poles.real >= 0], 6).tolist()} in the closed right "
                "half-plane): its run over the waves has no steady rms"
            )
    dur = lead_s + n_waves * wavelength_ft / speed_ft_s + tail_s
    t = np.arange(int(np.ceil(dur * fs_hz)) + 1) / fs_hz
    w = wave_train(t, wavelength_ft, n_waves, speed_ft_s=speed_ft_s, t_start=lead_s)
    return t, lti.simulate(sys, t, w.ddh), w


def rms_reduction(
    closed: object,
    open_: object,
    speeds_ft_s: object,
    *,
    wavelength_ft: float = 10.0,
    n_waves: int = 3,
    fs_hz: float = 1000.0,
) -> np.ndarray:
    """Reduction of the rms heave acceleration, ``1 - rms(closed) / rms(open)``, over solid-wave runs.

    For each arm speed, both systems (wave acceleration to heave acceleration) are driven by
    the same :func:`wave_run`; the rms is taken while the craft is on the waves (from
    meeting the first to leaving the last). A negative value is an amplification.

    Raises
    ------
    ValueError
        For no speeds, and as :func:`wave_run` (an unstable system, a non-positive speed).
    """
    v = np.atleast_1d(np.asarray(speeds_ft_s, dtype=float))
    if v.size == 0:
        raise ValueError("speeds_ft_s is empty: give at least one arm speed (ft/s)")
    out = np.empty(v.size)
    for i, s in enumerate(v):
        t, yc, w = wave_run(closed, s, wavelength_ft=wavelength_ft, n_waves=n_waves, fs_hz=fs_hz)
        _, yo, _ = wave_run(open_, s, wavelength_ft=wavelength_ft, n_waves=n_waves, fs_hz=fs_hz)
        on = (t >= w.t_start) & (t <= w.t_end)
        out[i] = 1.0 - np.sqrt(np.mean(yc[on] ** 2)) / np.sqrt(np.mean(yo[on] ** 2))
    return out
