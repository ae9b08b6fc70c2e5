"""Gain and phase margins of a feedback loop, from its loop transfer function (python-control).

For negative feedback around the loop transfer function ``L(s)`` (``u = -C y``, so
``L = C A P`` with an actuator ``A``), :func:`~hoverlib.wiener.margins` reads the margins of
:func:`control.stability_margins`: how much gain (a factor) or phase lag (degrees)
the loop can take before its closed loop reaches the stability boundary, at the
frequencies where they are measured. :class:`~hoverlib.wiener.Margins` draws the Bode plot of
``L`` with them marked.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import control
import numpy as np

__all__ = ["Margins", "margins"]


@dataclass(frozen=True)
class Margins:
    """The gain and phase margins of a loop transfer function ``L(s)`` (:func:`~hoverlib.wiener.margins`).

    Attributes
    ----------
    gain_margin : float
        The factor by which the loop gain may grow before the closed loop reaches the
        stability boundary, ``1 / |L(j w_pc)|`` (``inf`` when the phase never crosses
        -180 degrees).
    phase_margin : float
        Degrees of extra phase lag at the gain crossover, ``180 + arg L(j w_gc)``
        (``inf`` when ``|L|`` never crosses 1), as python-control reports it: wrapped to
        (-180, 180], so a crossover with a phase lead of 110 degrees reads -70 on a
        stable loop. :attr:`lag_margin` is the lag the loop can take.
    stability_margin : float
        The least distance of the Nyquist curve from -1, ``min |1 + L(jw)|``.
    phase_crossover, gain_crossover : float
        The frequencies (rad/s) where the phase crosses -180 degrees (the gain margin's)
        and where ``|L| = 1`` (the phase margin's); NaN where there is none.
    loop_gain : control.StateSpace
        ``L(s)``.
    """

    gain_margin: float
    phase_margin: float
    stability_margin: float
    phase_crossover: float
    gain_crossover: float
    loop_gain: control.StateSpace = field(repr=False)

    @property
    def gain_margin_db(self) -> float:
        """The gain margin in decibels, ``20 log10(gain_margin)``."""
        return 20.0 * math.log10(self.gain_margin) if self.gain_margin > 0 else -math.inf

    def _crossovers(self) -> list[tuple[float, float]]:
        """``[(phase lag in degrees the loop takes there before reaching -1, frequency)]`` at each ``|L| = 1``."""
        _, pms, _, _, wgcs, _ = control.stability_margins(self.loop_gain, returnall=True)
        return [
            (float(pm) % 360.0, float(w))
            for pm, w in zip(np.atleast_1d(pms), np.atleast_1d(wgcs), strict=True)
            if np.isfinite(pm) and np.isfinite(w) and w > 0
        ]

    @property
    def lag_margin(self) -> float:
        """Degrees of phase lag the loop takes at its worst gain crossover: ``(180 + arg L) mod 360``, the least.

        Unlike :attr:`phase_margin` it is never wrapped below zero (a crossover with a lead
        of 110 degrees can take 290 degrees of lag); ``inf`` when ``|L|`` never crosses 1.
        """
        lags = self._crossovers()
        return min(p for p, _ in lags) if lags else math.inf

    @property
    def delay_margin(self) -> float:
        """The least pure time delay (s) that uses up the lag margin at some gain crossover, ``min lag / w_c``."""
        lags = self._crossovers()
        return min(math.radians(p) / w for p, w in lags) if lags else math.inf

    def plot(self, axes=None, omega: object | None = None):
        """Bode plot of ``L(jw)`` (magnitude in dB, phase in degrees) with the margins marked; returns the two axes."""
        import matplotlib.pyplot as plt

        if axes is None:
            _, axes = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
        w = np.asarray(omega, dtype=float) if omega is not None else _grid(self)
        resp = control.frequency_response(self.loop_gain, w)
        mag = np.asarray(resp.magnitude).reshape(-1)
        phase = np.degrees(np.unwrap(np.asarray(resp.phase).reshape(-1)))
        ax_m, ax_p = axes
        ax_m.semilogx(w, 20 * np.log10(mag), "k-", lw=1.2, label="|L(jω)|")
        ax_m.axhline(0.0, color="0.5", lw=0.6, ls=":")
        ax_p.semilogx(w, phase, "k-", lw=1.2, label="arg L(jω)")
        ax_p.axhline(-180.0, color="0.5", lw=0.6, ls=":")
        if math.isfinite(self.gain_crossover):
            ax_p.plot([self.gain_crossover] * 2, [-180.0, -180.0 + self.phase_margin], "o--", ms=4, color="C0",
                      label=f"phase margin {self.phase_margin:.3g}°")  # fmt: skip
        if math.isfinite(self.phase_crossover):
            ax_m.plot([self.phase_crossover] * 2, [0.0, -self.gain_margin_db], "s-.", ms=4, color="C3",
                      label=f"gain margin {self.gain_margin_db:.3g} dB")  # fmt: skip
        ax_m.set_ylabel("|L| (dB)")
        ax_p.set_ylabel("phase (°)")
        ax_p.set_xlabel("ω (rad/s)")
        for ax in axes:
            ax.legend(fontsize=7, loc="best")
        return axes


def _grid(m: Margins) -> np.ndarray:
    poles = np.abs(control.poles(m.loop_gain))
    zeros = np.abs(control.zeros(m.loop_gain))
    marks = [v for v in (*poles, *zeros, m.gain_crossover, m.phase_crossover) if math.isfinite(v) and v > 0]
    lo, hi = (min(marks), max(marks)) if marks else (1.0, 1.0)
    return np.geomspace(lo / 30.0, hi * 30.0, 600)


def margins(loop_gain: object) -> Margins:
    """The gain and phase margins of the loop transfer function ``loop_gain`` under negative feedback.

    :func:`control.stability_margins` (its smallest margins); a margin with no crossover
    is ``inf`` and its frequency NaN.

    Examples
    --------
    >>> import control
    >>> from hoverlib import wiener
    >>> m = wiener.margins(control.tf([1.0], [1.0, 2.0, 1.0, 0.0]))  # 1 / (s (s + 1)^2)
    >>> round(m.gain_margin, 6), round(m.phase_crossover, 6)
    (2.0, 1.0)
    """
    L = loop_gain if isinstance(loop_gain, control.StateSpace) else control.ss(loop_gain)
    gm, pm, sm, wpc, wgc, _ = control.stability_margins(L)

    def freq(w: float) -> float:
        return float(w) if np.isfinite(w) else math.nan

    return Margins(float(gm), float(pm), float(sm), freq(wpc), freq(wgc), L)
