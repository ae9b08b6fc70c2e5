"""Chapter 7's closed loop: the Fig 7.12 root locus against Eq 7.12, and Fig 7.8 (Eq 7.10 in the s-plane).

The thesis draws the root locus of its heave control system (Fig 7.12) and
states that the loop moves the flat-plate pair of Eq 7.11 (zeta 0.22, w_n 26.0
rad/s) to the pair of Eq 7.12 (zeta 0.36, w_n 19.5 rad/s), with the closed-loop
characteristic equation ``(s + 10.0)(s^2 + 14s + 380)``. The figure is lost and
the loop structure is described only as "the 'flat plate' model and the first
order time-lag of the actuation system" (Fig 7.10). The loops fitted to Eq 7.12 are
craft (:mod:`hoverlib.craft.heave.nearest_loop`, shared with Chapter 6): every loop
structure (acceleration, velocity or displacement fed back; the lag in the loop or
outside it; the lag at the page's ``lag_pole_rad_s`` or fitted) searched for the gain
whose closed-loop poles lie nearest Eq 7.12 (:func:`hoverlib.craft.heave.nearest_gain`),
with the residual. This module tabulates them (:func:`structure_table`), draws the locus
(:meth:`LoopFits.plot`, :func:`hoverlib.craft.heave.loop_transfer` /
:func:`control.root_locus_map`) and registers their rows.

It also rebuilds Fig 7.8, the s-plane of Eq 7.10 (:func:`fig_7_8_poles`, drawn by
:meth:`Eq710Poles.plot`), and how much the pole at ``s = -1000`` matters. No row here is
a surrogate: the rows are arithmetic on the printed Eqs 7.10-7.12.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass

import control
import numpy as np
import pandas as pd
from scipy.optimize import linear_sum_assignment

from hoverlib.chapters.ch7.inputs import LEDGER, Inputs
from hoverlib.craft import heave
from hoverlib.thesis import models

__all__ = [
    "structure_table",
    "nearest",
    "acceleration_at_lag",
    "pair_only",
    "LoopFits",
    "loop_fits",
    "s_coefficient",
    "Eq710Poles",
    "fig_7_8_poles",
    "reduced_eq_7_10",
    "flat_plate_eq_7_10",
    "encounter_frequency",
    "pole_1000_effect",
]


# --------------------------------------------------------------------------- Fig 7.12: the locus


def structure_table(inputs: Inputs) -> pd.DataFrame:
    """:func:`hoverlib.craft.heave.structure_search` from ``lag_pole_rad_s`` as a page table, to 3 figures."""
    rows = []
    for (fb, inside, fit), r in heave.structure_search(inputs.lag_pole_rad_s).items():
        z, w = heave.pair_zeta_wn(r.matched)
        lag, real = f"{r.lag_pole:.3g}", f"{heave.real_pole(r):.3g}"
        if fit and not _lag_matters(r):
            # the residual is set by the pair alone: any lag near the optimum does as well
            lag, real = "fitted: not determined", "—"
        elif fit:
            lag = f"fitted {lag}"
        rows.append(
            {
                "fed back": fb,
                "lag": "in the loop" if inside else "outside the loop",
                "lag pole (rad/s)": lag,
                "gain K": f"{r.gain:.3g}",
                "pair ζ": f"{z:.3f}",
                "pair ω_n (rad/s)": f"{w:.3g}",
                "real pole (rad/s)": real,
                "residual (rad/s)": f"{r.residual:.3g}",
            }
        )
    return pd.DataFrame(rows)


def _lag_matters(r: heave.NearestGain, step: float = 1.05) -> bool:
    """Whether moving the fitted lag by 5 % either way (at the same gain) raises the residual."""
    t = r.target
    for p in (r.lag_pole * step, r.lag_pole / step):
        poles = heave.closed_loop_poles(
            r.plant, feedback=r.feedback, gain=r.gain, lag_pole=p, lag_in_loop=r.lag_in_loop
        )
        d = np.abs(t[:, None] - poles[None, :])
        i, j = linear_sum_assignment(d)
        if float(np.max(d[i, j])) <= r.residual + 1e-9:
            return False
    return True


def nearest(inputs: Inputs) -> heave.NearestGain:
    """The nearest structure to Eq 7.12 (any lag, any placement): :func:`hoverlib.craft.heave.nearest_structure`."""
    return heave.nearest_structure(inputs.lag_pole_rad_s)


def acceleration_at_lag(inputs: Inputs) -> heave.NearestGain:
    """Acceleration feedback through the lag ``lag_pole_rad_s`` in the loop: the thesis's Fig 7.10 as described."""
    return heave.acceleration_at_lag(inputs.lag_pole_rad_s)


def pair_only(inputs: Inputs) -> heave.NearestGain:
    """Acceleration feedback through a lag fitted from ``lag_pole_rad_s``, matched to Eq 7.12's pair only."""
    return heave.pair_only(inputs.lag_pole_rad_s)


_SYSTEM_NAME = re.compile(r"^sys\[\d+\]$")


@dataclass(frozen=True)
class LoopFits:
    """The three loops of Fig 7.12 (:func:`loop_fits`): the lag at its pole, the nearest structure, the pair placed."""

    at_lag: heave.NearestGain
    nearest: heave.NearestGain
    pair_only: heave.NearestGain
    lag_pole: float

    def plot(self, axes=None):
        """Fig 7.12: the root locus of the loop of Fig 7.10 around Eq 7.11, three ways, stacked.

        Top, the lag at ``lag_pole``; middle, the lag fitted (the nearest structure); bottom,
        the lag that places Eq 7.12's pair exactly. Each panel is
        :meth:`hoverlib.craft.heave.NearestGain.plot`. The branches of one locus share its
        line; all but the first are left out of the legend (python-control labels each with
        the system's automatic name). No figure title: the page's caption names the figure.
        Returns the three axes.
        """
        import matplotlib.pyplot as plt

        if axes is None:
            _, axes = plt.subplots(3, 1, figsize=(7, 9), layout="constrained")
        titles = [f"lag at p = {self.lag_pole:g} rad/s", "lag fitted: the nearest structure",
                  "lag fitted to place Eq 7.12's pair exactly"]  # fmt: skip
        for ax, fit, title in zip(axes, [self.at_lag, self.nearest, self.pair_only], titles, strict=True):
            fit.plot(ax, title=title)
            for line in ax.get_lines():
                if _SYSTEM_NAME.match(line.get_label()):
                    line.set_label("_" + line.get_label())
        return axes


def loop_fits(inputs: Inputs) -> LoopFits:
    """:func:`acceleration_at_lag`, :func:`nearest` and :func:`pair_only` together (Fig 7.12, :meth:`LoopFits.plot`)."""
    return LoopFits(acceleration_at_lag(inputs), nearest(inputs), pair_only(inputs), inputs.lag_pole_rad_s)


def s_coefficient(lag_pole: float) -> float:
    """The ``s`` coefficient of ``(s + p)(s^2 + 10.92 s + 676) + K p s^2``: ``676 + 10.92 p`` for every ``K``.

    Raises
    ------
    ValueError
        if the lag pole ``p`` is negative (an unstable lag) or not finite. ``p = 0`` is
        allowed: the limit of ``p -> 0``, the infimum of the coefficient over every lag.
    """
    if not (isinstance(lag_pole, (int, float, np.floating)) and np.isfinite(lag_pole) and lag_pole >= 0):
        raise ValueError(f"lag_pole must be finite and >= 0 (rad/s), got {lag_pole!r}")
    c = np.polymul([1.0, lag_pole], models.C_7_11)
    return float(c[2])


def _pair_only_real_pole(inputs: Inputs) -> float:
    poles = pair_only(inputs).poles
    return float(-np.real(poles[np.argmin(np.abs(np.imag(poles)))]))


LEDGER.register("ch7.fig7_12.accel_lag.zeta", lambda inputs: heave.pair_zeta_wn(acceleration_at_lag(inputs).matched)[0])
LEDGER.register("ch7.fig7_12.accel_lag.wn", lambda inputs: heave.pair_zeta_wn(acceleration_at_lag(inputs).matched)[1])
LEDGER.register("ch7.fig7_12.accel_lag.real_pole", lambda inputs: heave.real_pole(acceleration_at_lag(inputs)))
LEDGER.register("ch7.fig7_12.accel_lag.gain", lambda inputs: acceleration_at_lag(inputs).gain)
LEDGER.register("ch7.fig7_12.accel_lag.residual", lambda inputs: acceleration_at_lag(inputs).residual)
LEDGER.register("ch7.fig7_12.nearest.residual", lambda inputs: nearest(inputs).residual)
LEDGER.register("ch7.fig7_12.nearest.gain", lambda inputs: nearest(inputs).gain)
LEDGER.register("ch7.fig7_12.nearest.lag_pole", lambda inputs: nearest(inputs).lag_pole)
LEDGER.register("ch7.fig7_12.pair_only.lag_pole", lambda inputs: pair_only(inputs).lag_pole)
LEDGER.register("ch7.fig7_12.pair_only.gain", lambda inputs: pair_only(inputs).gain)
LEDGER.register("ch7.fig7_12.pair_only.real_pole", _pair_only_real_pole)
LEDGER.register("ch7.fig7_12.s_coefficient_min", lambda inputs: s_coefficient(0.0))


# --------------------------------------------------------------------------- Fig 7.8: Eq 7.10 in the s-plane


@dataclass(frozen=True)
class Eq710Poles:
    """Poles of Eq 7.10 (:func:`fig_7_8_poles`): the real pole, the pair's ``w_n`` and ``zeta`` (rad/s, -)."""

    real_pole: float
    pair_wn: float
    pair_zeta: float

    @property
    def distance_ratio(self) -> float:
        """Distance of the real pole from the origin over the pair's (``real_pole / pair_wn``)."""
        return self.real_pole / self.pair_wn

    def plot(self, axes=None):
        """Fig 7.8: the s-plane of Eq 7.10 (top, whole) and near the origin (bottom, with Eq 7.11).

        The panels carry descriptive titles only; the page's caption names the thesis figure.
        Returns the two axes.
        """
        import matplotlib.pyplot as plt

        if axes is None:
            _, axes = plt.subplots(2, 1, figsize=(7, 5.6), layout="constrained")
        g = heave.third_order_heave()
        for ax, (xl, yl) in zip(axes, [((-1100, 60), (-60, 60)), ((-70, 5), (-32, 32))], strict=True):
            control.pole_zero_plot(g, ax=ax, xlim=xl, ylim=yl, title="", label="Eq 7.9 with Eq 7.10")
            ax.axhline(0, color="0.7", lw=0.6)
            ax.axvline(0, color="0.7", lw=0.6)
            ax.set(xlabel="real part (rad/s)", ylabel="imaginary part (rad/s)")
        flat = np.roots(models.C_7_11)
        axes[1].plot(flat.real, flat.imag, "^", mfc="none", mec="k", ms=8, label="Eq 7.11 (flat plate)")
        axes[0].annotate(f"pole s = -{self.real_pole:.0f}", (-self.real_pole, 0), textcoords="offset points",
                         xytext=(10, 12))  # fmt: skip
        axes[0].annotate(f"pair |s| = {self.pair_wn:.0f} and zero", (0, 0), textcoords="offset points",
                         xytext=(-150, 30), arrowprops={"arrowstyle": "->", "color": "0.3"})  # fmt: skip
        axes[0].set_title("Eq 7.9 with Eq 7.10: the whole s-plane", fontsize=10)
        axes[1].set_title("near the origin: Eq 7.10's pair and zero, Eq 7.11's pair", fontsize=10)
        axes[1].legend(fontsize=8, loc="lower left")
        return axes


def fig_7_8_poles() -> Eq710Poles:
    """Poles of Eq 7.10: the real pole, the pair's ``w_n`` and ``zeta`` (:class:`Eq710Poles`, which draws Fig 7.8)."""
    roots = np.roots(models.C_7_10)
    real = float(-np.real(roots[np.argmin(np.abs(np.imag(roots)))]))
    z, w = heave.pair_zeta_wn(roots)
    return Eq710Poles(real, w, z)


def reduced_eq_7_10() -> control.TransferFunction:
    """Eq 7.9 / 7.10 with the pole at ``s = -1000`` dropped at unchanged static gain.

    ``h/h_w = (a_1 s + a_0) / ((s + 1000)(s^2 + 9.6 s + 576))`` becomes
    ``(a_1 s + a_0) / (1000 (s^2 + 9.6 s + 576))``: numerator ``10.176 s + 576``, so not
    quite the flat-plate form ``9.6 s + 576`` of Eq 7.4.
    """
    num = np.asarray(heave.third_order_heave().num[0][0], dtype=float)
    real = fig_7_8_poles().real_pole
    quad, rem = np.polydiv(models.C_7_10, [1.0, real])
    if np.max(np.abs(rem)) > 1e-9 * np.max(np.abs(models.C_7_10)):
        raise ValueError(f"Eq 7.10 does not factor as (s + {real:g}) times a quadratic")
    return control.tf(num / real, quad)


def encounter_frequency(inputs: Inputs) -> float:
    """``w_e = 2 pi V / lambda`` (rad/s) at ``arm_speed_ft_s`` over ``wavelength_ft`` waves (Appendix C)."""
    return heave.encounter_frequency(inputs.arm_speed_ft_s, inputs.wavelength_ft)


def flat_plate_eq_7_10() -> control.TransferFunction:
    """The flat-plate form (Eq 7.4) with Eq 7.10's pair: ``(9.6 s + 576) / (s^2 + 9.6 s + 576)``.

    To first order in ``s / 1000`` this *is* Eq 7.9 with Eq 7.10: ``(10.176 s + 576)(1 - s/1000)
    = 576 + 9.6 s + O(s^2)``, the pole at -1000 cancelling the extra numerator term.
    """
    quad = np.polydiv(models.C_7_10, [1.0, fig_7_8_poles().real_pole])[0]
    return heave.flat_plate_heave(quad)


@functools.cache
def pole_1000_effect(inputs: Inputs, against: str = "flat_plate") -> float:
    """Largest difference of the heave-acceleration responses of Eq 7.9/7.10 and a second-order model.

    ``against="flat_plate"``: :func:`flat_plate_eq_7_10`; ``"dropped"``: :func:`reduced_eq_7_10`
    (the pole dropped, the numerator kept). Both models are driven by the wave acceleration
    of three solid ``wavelength_ft`` waves at ``arm_speed_ft_s`` (:func:`hoverlib.craft.heave.wave_run`,
    1 kHz, :func:`hoverlib.lti.simulate`); the result is relative to the peak response.
    """
    second = {"flat_plate": flat_plate_eq_7_10, "dropped": reduced_eq_7_10}
    if against not in second:
        raise ValueError(f"against must be one of {list(second)}, got {against!r}")
    v, lam = inputs.arm_speed_ft_s, inputs.wavelength_ft
    _, full, _ = heave.wave_run(heave.third_order_heave(), v, wavelength_ft=lam, n_waves=3, tail_s=0.8)
    _, red, _ = heave.wave_run(second[against](), v, wavelength_ft=lam, n_waves=3, tail_s=0.8)
    return float(np.max(np.abs(full - red)) / np.max(np.abs(full)))


LEDGER.register("ch7.fig7_8.distance_ratio", lambda inputs: fig_7_8_poles().distance_ratio)
LEDGER.register("ch7.fig7_8.pair_wn", lambda inputs: fig_7_8_poles().pair_wn)
LEDGER.register("ch7.fig7_8.pair_zeta", lambda inputs: fig_7_8_poles().pair_zeta)
LEDGER.register(
    "ch7.fig7_8.phase_at_arm",
    lambda inputs: float(np.arctan(encounter_frequency(inputs) / fig_7_8_poles().real_pole)),
)
LEDGER.register("ch7.fig7_8.pole_effect", pole_1000_effect)
LEDGER.register("ch7.fig7_8.pole_drop_effect", lambda inputs: pole_1000_effect(inputs, "dropped"))
