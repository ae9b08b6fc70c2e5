"""Ledger rebuilds of Chapter 8's designs (§8.1.4): the thesis's controller against its gain, the exact designs.

* **The design problem** is :class:`hoverlib.craft.design_problem.DesignProblem` at the
  page's inputs (:func:`hoverlib.chapters.ch8.common.design_problem`: ``plant_model``,
  ``beaufort``, ``noise_power``), with the actuation lag of Fig 8.6 (:func:`actuator_lag`).
* **The thesis's controller** Eq 8.17b (:func:`thesis_c`) against its gain, with and
  without the lag: stability and the rms of ``g`` (:func:`gain_study`, Figs 8.5-8.6).
* **The exact designs**: the realisable Wiener optimum (:func:`wiener_design`) and the
  LQG controller (:func:`lqg_design`) of :mod:`hoverlib.wiener`, the trade-off over
  ``lam`` (Eqs 8.1-8.2, :func:`tradeoff`) and every controller on one cost
  (:func:`comparison`); Fig 8.2 redrawn with the exact controller (:func:`fig_8_2`).
* **Fig 8.1**, the loop of the design, redrawn (:func:`draw_feedback_system`).

The simulations of Figs 8.3-8.6 are :mod:`hoverlib.chapters.ch8.simulation`, the sea
states and the gain schedule :mod:`hoverlib.chapters.ch8.sea_states`.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import control
import numpy as np
import pandas as pd
from scipy.optimize import minimize_scalar

from hoverlib import wiener
from hoverlib.chapters.ch8.common import (
    LEDGER,
    MARKERS,
    Inputs,
    ax_or_current,
    axes_or_new,
    design_problem,
    mag,
)
from hoverlib.chapters.ch8.table8_3 import ControllerFit, fig_8_2_fit, table_8_3
from hoverlib.ledger.diagrams import Canvas

__all__ = [
    "actuator_lag",
    "thesis_c",
    "design_loop",
    "open_loop",
    "GainStudy",
    "gain_study",
    "wiener_design",
    "lqg_design",
    "TRADEOFF_LAMBDAS",
    "Tradeoff",
    "tradeoff",
    "controllers",
    "comparison",
    "lqg_wiener_difference",
    "Fig82",
    "fig_8_2",
    "draw_feedback_system",
]


def actuator_lag(inputs: Inputs) -> control.TransferFunction:
    """The first-order actuation lag of Fig 8.6, ``p / (s + p)`` with ``p`` = the page's ``lag_pole`` (Eq 7.12: 10)."""
    p = inputs.lag_pole
    return control.tf([p], [1.0, p])


def thesis_c(inputs: Inputs, gain: float) -> control.TransferFunction:
    """Eq 8.17b with the printed (or the reader's) fourfold pole ``controller_pole``: ``K s^2 / (s + a)^4``."""
    return wiener.thesis_controller(gain, inputs.controller_pole)


def design_loop(inputs: Inputs, C: object, lag: bool = False, beaufort: int | None = None) -> wiener.Loop:
    """The loop of Fig 8.1 on the design problem closed by ``C`` (with the lag; in the sea ``beaufort``)."""
    problem = design_problem(inputs)
    if beaufort is not None:
        problem = problem.replace(beaufort=beaufort)
    return problem.loop(C, actuator=actuator_lag(inputs) if lag else None)


def open_loop(inputs: Inputs) -> wiener.Loop:
    """The loop of Fig 8.1 with the controller off (``C = 0``)."""
    return design_problem(inputs).open_loop()


# --------------------------------------------------------------------------- stability and the gain K with the lag


@dataclass(frozen=True)
class GainStudy:
    """The thesis's controller against its gain ``K`` (:func:`gain_study`).

    ``k_max``: largest stable ``K`` with the actuation lag (the gain margin of
    ``C(s)/K * lag * P``); ``k_max_no_lag``: the same without the lag; ``k_opt``,
    ``ratio_opt``: the ``K`` that minimises the rms of ``g`` with the lag, and that
    rms over the open loop's; ``gains``, ``ratio_lag``, ``ratio_no_lag``: the rms ratio
    on a grid of gains (``nan`` where the loop is unstable). ``loop_gain`` is
    ``C(s)/K * lag * P`` (the root locus's), ``k_fig_8_6`` the gain of Fig 8.6 (the
    page's ``gain_large``) and ``lag_pole`` the lag's pole.
    """

    k_max: float
    k_max_no_lag: float
    k_opt: float
    ratio_opt: float
    gains: np.ndarray
    ratio_lag: np.ndarray
    ratio_no_lag: np.ndarray
    loop_gain: control.TransferFunction
    k_fig_8_6: float
    lag_pole: float

    def plot(self, axes=None):  # noqa: ANN001, ANN201 (matplotlib)
        """Root locus of Eq 8.17b with the lag, and the rms of ``g`` against ``K`` with and without it; the axes."""
        axes = axes_or_new(axes, 2, 1, (7, 8.4), hspace=0.35)
        L1 = self.loop_gain
        gains = np.concatenate([np.logspace(-2, math.log10(self.k_max), 150),
                                np.logspace(math.log10(self.k_max), 3, 60)])  # fmt: skip
        rl = control.root_locus_map(L1, gains)
        loci = np.asarray(rl.loci)
        for j in range(loci.shape[1]):
            axes[0].plot(loci[:, j].real, loci[:, j].imag, "-", color="C0", lw=1.0)
        axes[0].plot(np.asarray(rl.poles).real, np.asarray(rl.poles).imag, "x", color="k", ms=7,
                     label="open-loop poles")  # fmt: skip
        axes[0].plot(np.asarray(rl.zeros).real, np.asarray(rl.zeros).imag, "o", mfc="none", color="k", ms=7,
                     label="zeros")  # fmt: skip
        for K, mk, lab in ((self.k_max, "D", f"K_max = {self.k_max:.1f}"),
                           (self.k_opt, "s", f"K_opt = {self.k_opt:.1f}"),
                           (self.k_fig_8_6, "^", f"K = {self.k_fig_8_6:g} (Fig 8.6)")):  # fmt: skip
            p = np.roots(np.polyadd(np.polymul(L1.den[0][0], [1.0]), K * np.asarray(L1.num[0][0])))
            axes[0].plot(p.real, p.imag, mk, ms=6, mfc="none", label=lab)
        axes[0].axvline(0, color="0.5", lw=0.8)
        axes[0].set(xlim=(-30, 10), ylim=(-35, 35), xlabel="Re s (1/s)", ylabel="Im s (rad/s)",
                    title="root locus of K s²/(s+1.4)⁴ · lag · P")  # fmt: skip
        axes[0].legend(fontsize=7)
        axes[1].semilogx(self.gains, self.ratio_no_lag, "o-", ms=3, label="no lag (Figs 8.3-8.5)")
        lp = self.lag_pole
        axes[1].semilogx(self.gains, self.ratio_lag, "s-", ms=3, label=f"with the lag {lp:g}/(s+{lp:g})")
        axes[1].axvline(self.k_max, color="C1", lw=0.8, ls="--")
        axes[1].axvline(self.k_max_no_lag, color="C0", lw=0.8, ls="--")
        axes[1].plot([self.k_opt], [self.ratio_opt], "k*", ms=10, label=f"best K with lag: {self.k_opt:.1f}")
        axes[1].set(xlabel="controller gain K", ylabel="rms g closed / open", ylim=(0, 1.05),
                    title="rms heave response against K (dashed: largest stable K)")  # fmt: skip
        axes[1].legend(fontsize=7)
        return axes


def _ratio(inputs: Inputs, gain: float, lag: bool) -> float:
    L = design_loop(inputs, thesis_c(inputs, gain), lag)
    return math.sqrt(L.g_var / open_loop(inputs).g_var) if L.stable else math.nan


def _loop_gain(inputs: Inputs, lag: bool) -> control.TransferFunction:
    return thesis_c(inputs, 1.0) * design_problem(inputs).plant * (actuator_lag(inputs) if lag else 1)


def _gain_margin(inputs: Inputs, lag: bool) -> float:
    gm, _, _, _ = control.margin(_loop_gain(inputs, lag))
    return float(gm)


@functools.cache
def gain_study(inputs: Inputs, n: int = 41) -> GainStudy:
    """Stability and rms of ``g`` against the gain ``K`` of Eq 8.17b, with and without the Eq 7.12 lag.

    ``n`` gains (an integer >= 2) from 1e-4 to 1.5 times the larger gain margin; ``ValueError`` otherwise.
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"n (number of gains) must be an integer >= 2, got {n!r}")
    k_max, k_max0 = _gain_margin(inputs, True), _gain_margin(inputs, False)
    gains = np.logspace(-4, math.log10(max(k_max, k_max0) * 1.5), n)
    ratio_lag = np.array([_ratio(inputs, k, True) if k < k_max else math.nan for k in gains])
    ratio_no = np.array([_ratio(inputs, k, False) if k < k_max0 else math.nan for k in gains])
    res = minimize_scalar(lambda lk: _ratio(inputs, math.exp(lk), True),
                          bounds=(math.log(1e-2), math.log(0.999 * k_max)), method="bounded",
                          options={"xatol": 1e-4})  # fmt: skip
    return GainStudy(k_max=k_max, k_max_no_lag=k_max0, k_opt=float(math.exp(res.x)), ratio_opt=float(res.fun),
                     gains=gains, ratio_lag=ratio_lag, ratio_no_lag=ratio_no, loop_gain=_loop_gain(inputs, True),
                     k_fig_8_6=inputs.gain_large, lag_pole=inputs.lag_pole)  # fmt: skip


LEDGER.register("ch8.fig8_6.K_max", lambda inputs: gain_study(inputs).k_max)
LEDGER.register("ch8.fig8_6.K_opt", lambda inputs: gain_study(inputs).k_opt)
LEDGER.register("ch8.fig8_6.ratio_opt", lambda inputs: gain_study(inputs).ratio_opt)
LEDGER.register("ch8.fig8_5.K_max_no_lag", lambda inputs: gain_study(inputs).k_max_no_lag)


# --------------------------------------------------------------------------- the exact Wiener and LQG designs


def wiener_design(inputs: Inputs, lam: float) -> wiener.Design:
    """The exact Wiener design (:func:`hoverlib.wiener.design`) of the design problem at ``lam``."""
    return design_problem(inputs, lam).design()


def lqg_design(inputs: Inputs, lam: float) -> control.TransferFunction:
    """The LQG controller (:func:`hoverlib.wiener.lqg_controller`) of the design problem at ``lam`` (> 0)."""
    return design_problem(inputs, lam).lqg()


#: Lagrange multipliers of the trade-off sweep (Eq 8.1 against Eq 8.2).
TRADEOFF_LAMBDAS = tuple(float(x) for x in np.logspace(-6, 2, 17))


@dataclass(frozen=True)
class Tradeoff:
    """The optimum over a sweep of ``lam`` (:func:`tradeoff`), with the page's controllers on one cost.

    ``sweep``: ``lam``, ``g_var``, ``u_var``, ``cost`` (Eq 8.2), ``g ratio`` (rms/open)
    per :data:`TRADEOFF_LAMBDAS`; ``controllers``: :func:`comparison`.
    """

    sweep: pd.DataFrame
    controllers: pd.DataFrame

    def plot(self, ax=None):  # noqa: ANN001, ANN201 (matplotlib)
        """``g^2`` against ``u^2`` (Eqs 8.1-8.2) over ``lam``, with the thesis's controllers on it; the axes."""
        ax = ax_or_current(ax)
        tr = self.sweep
        ax.loglog(tr["u_var"], tr["g_var"], "o-", ms=4, label="exact Wiener optimum, λ from 1e-6 to 100")
        for lam in (1e-4, 1e-2, 1.0):
            r = tr.iloc[int(np.argmin(np.abs(np.log(tr["lam"] / lam))))]
            ax.annotate(f"λ = {r['lam']:g}", (r["u_var"], r["g_var"]), fontsize=7, xytext=(4, 4),
                        textcoords="offset points")  # fmt: skip
        for i, (label, r) in enumerate(self.controllers.iterrows()):
            if label.startswith("Eq 8.17b") and r["stable"] and r["u_var"] > 1e-8:
                ax.loglog([r["u_var"]], [r["g_var"]], MARKERS[(i + 1) % 8], ms=7, mfc="none", label=label)
        ax.set(xlabel="u² (control power, Eq 8.1)", ylabel="g² (Eq 8.2 with λ = 0)",
               title="power constraint against heave response")  # fmt: skip
        ax.legend(fontsize=7)
        return ax


@functools.cache
def tradeoff(inputs: Inputs) -> Tradeoff:
    """The optimum over :data:`TRADEOFF_LAMBDAS` (Eqs 8.1-8.2), with :func:`comparison` of the page's controllers."""
    g0 = open_loop(inputs).g_var
    rows = []
    for lam in TRADEOFF_LAMBDAS:
        d = wiener_design(inputs, lam)
        rows.append({"lam": lam, "g_var": d.g_var, "u_var": d.u_var, "cost": d.cost,
                     "g ratio": math.sqrt(d.g_var / g0)})  # fmt: skip
    return Tradeoff(pd.DataFrame(rows), comparison(inputs))


@functools.cache
def controllers(inputs: Inputs) -> dict[str, tuple[control.TransferFunction, bool]]:
    """The controllers compared on this page: ``{label: (C(s), with the actuator lag)}``."""
    gs = gain_study(inputs)
    lam, lam_d = inputs.lam, inputs.lam_design
    small, unit, large = inputs.gain_small, inputs.gain_unit, inputs.gain_large
    out = {
        f"Eq 8.17b, K = {small:g}": (thesis_c(inputs, small), False),
        f"Eq 8.17b, K = {unit:g}": (thesis_c(inputs, unit), False),
        f"Eq 8.17b, K = {large:g}": (thesis_c(inputs, large), False),
        f"Eq 8.17b, K = {large:g}, lag": (thesis_c(inputs, large), True),
        f"Eq 8.17b, K = {gs.k_opt:.3g} (best), lag": (thesis_c(inputs, gs.k_opt), True),
        f"Wiener, λ = {lam:g}": (wiener_design(inputs, lam).C, False),
        f"Wiener, λ = {lam_d:g}": (wiener_design(inputs, lam_d).C, False),
        f"LQG, λ = {lam_d:g}": (lqg_design(inputs, lam_d), False),
    }
    # an improper optimal controller (lam = 0 with a plant of relative degree >= 2) cannot close a loop
    return {k: v for k, v in out.items() if v[0] is not None}


@functools.cache
def comparison(inputs: Inputs) -> pd.DataFrame:
    """Every controller of :func:`controllers` on one cost: stability, ``g^2``, ``u^2``, Eq 8.2 at ``lam_design``."""
    lam_d = inputs.lam_design
    g0 = open_loop(inputs).g_var
    rows = []
    for label, (C, lag) in controllers(inputs).items():
        L = design_loop(inputs, C, lag)
        rows.append({
            "controller": label, "stable": L.stable, "max Re(pole)": float(np.max(L.poles.real)),
            "g_var": L.g_var, "g ratio": math.sqrt(L.g_var / g0) if L.stable else math.nan, "u_var": L.u_var,
            "cost at lam_design": L.cost(lam_d) if L.stable else math.nan,
        })  # fmt: skip
    return pd.DataFrame(rows).set_index("controller")


def lqg_wiener_difference(inputs: Inputs, n: int = 200) -> float:
    """Largest relative difference of the LQG and Wiener controllers' frequency responses at ``lam_design``.

    Over ``n`` (an integer >= 1) log-spaced frequencies from 0.01 to 1000 rad/s; ``ValueError`` otherwise.
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"n (number of frequencies) must be a positive integer, got {n!r}")
    lam_d = inputs.lam_design
    w = np.logspace(-2, 3, n)
    cw, cl = wiener_design(inputs, lam_d).C, lqg_design(inputs, lam_d)
    a, b = (np.asarray(control.evalfr(c, 1j * w)).reshape(-1) for c in (cw, cl))
    return float(np.max(np.abs(a - b) / np.abs(a)))


def _g_ratio(inputs: Inputs, lam: float) -> float:
    """rms of ``g`` under the exact Wiener design at ``lam`` over the open loop's."""
    return math.sqrt(wiener_design(inputs, lam).g_var / open_loop(inputs).g_var)


LEDGER.register("ch8.wiener.g_ratio_lam", lambda inputs: _g_ratio(inputs, inputs.lam))
LEDGER.register("ch8.wiener.g_ratio_lam_design", lambda inputs: _g_ratio(inputs, inputs.lam_design))


# --------------------------------------------------------------------------- Fig 8.2 with the exact design


def _bode_mag(sys: control.TransferFunction, w: np.ndarray) -> np.ndarray:
    return 20 * np.log10(mag(sys, w))


@dataclass(frozen=True)
class Fig82:
    """Fig 8.2 rebuilt (:func:`fig_8_2`): Table 8.3's dB column, Eq 8.17b fitted to it, ``|D|`` and the exact optimum.

    ``fit``: :func:`hoverlib.chapters.ch8.table8_3.fig_8_2_fit`; ``omega``,
    ``column_db``: the printed column; ``printed``: Eq 8.17b as printed at ``K = 1``
    with the pole ``controller_pole``; ``sea_filter``: ``D(s)`` of the design sea
    ``beaufort``; ``optimum``: the exact optimal controller at ``lam`` (``None`` if
    improper).
    """

    fit: ControllerFit
    omega: np.ndarray
    column_db: np.ndarray
    printed: control.TransferFunction
    controller_pole: float
    sea_filter: control.TransferFunction
    beaufort: int
    optimum: control.TransferFunction | None
    lam: float

    def plot(self, ax=None):  # noqa: ANN001, ANN201 (matplotlib)
        """The dB column, the fitted and printed Eq 8.17b, ``|D(jw)|`` and the exact optimal controller; the axes."""
        ax = ax_or_current(ax)
        fit = self.fit
        w = np.logspace(-1.3, 2, 400)
        ax.semilogx(self.omega, self.column_db, "ks", ms=6, mfc="none", label="Table 8.3, λ = 0 column (as printed)")
        ax.semilogx(w, _bode_mag(fit.sys, w), "-", color="C0", lw=1.6,
                    label=f"fit K s²/(s+a)⁴: K = {fit.K:.2f}, a = {fit.a:.2f} rad/s")  # fmt: skip
        ax.semilogx(w, _bode_mag(self.printed, w), ":", color="C0",
                    label=f"Eq 8.17b as printed, a = {self.controller_pole:g}, K = 1")  # fmt: skip
        ax.semilogx(w, _bode_mag(self.sea_filter, w), "--", color="C1", marker="^", markevery=40, ms=4,
                    label=f"|D(jω)|, Beaufort {self.beaufort} (Table 8.1)")  # fmt: skip
        if self.optimum is not None:
            ax.semilogx(w, _bode_mag(self.optimum, w), "-.", color="C2", marker="o", markevery=40, ms=4,
                        label=f"exact optimal controller H/(P(1−H)), λ = {self.lam:g}")  # fmt: skip
        ax.set(xlabel="ω (rad/s)", ylabel="gain (dB)", ylim=(-90, 60))
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=7, loc="lower left")
        return ax


def fig_8_2(inputs: Inputs) -> Fig82:
    """Fig 8.2: the controller read off Table 8.3's dB column, beside ``|D|`` and the exact optimum at ``lam``."""
    t = table_8_3()
    problem = design_problem(inputs)
    return Fig82(fit=fig_8_2_fit(inputs), omega=t["omega_rad_s"].to_numpy(), column_db=t["gain_dB"].to_numpy(),
                 printed=thesis_c(inputs, 1.0), controller_pole=inputs.controller_pole,
                 sea_filter=problem.sea_filter, beaufort=inputs.beaufort,
                 optimum=wiener_design(inputs, inputs.lam).C, lam=inputs.lam)  # fmt: skip


# --------------------------------------------------------------------------- Fig 8.1


def draw_feedback_system(ax=None):  # noqa: ANN001, ANN201 (matplotlib)
    """Fig 8.1 redrawn from §8.1.1 and Eqs 8.4-8.9 (the figure is lost): the loop of the Wiener design.

    The sea ``D(s) v`` (``v`` unit white noise) enters at the plant input, ``g = P (u + D v)``;
    the controller sees the system error ``d - (g + y)`` with the command ``d`` taken as
    zero and the measurement noise ``y = M(s) n``, and ``u = C(s) [d - (g + y)]``.
    """
    ax = ax_or_current(ax)
    ax.set_xlim(0, 12)
    ax.set_ylim(0, 6)
    ax.set_aspect("equal")
    ax.axis("off")
    c = Canvas(ax, fontsize=9, lw=1.2, pad=0.04, box_size=(1.6, 0.9))
    box, line = c.box, c.path

    def junction(x: float, y: float) -> None:
        c.junction(x, y, r=0.22)

    top, bottom = 4.5, 1.6
    ax.text(0.2, top, "v", ha="center", va="center", fontsize=10)
    line((0.4, top), (1.3, top))
    box(2.1, top, "D(s)\nsea")
    line((2.9, top), (4.08, top))
    junction(4.3, top)
    ax.text(3.85, top + 0.3, "+", fontsize=9)
    line((4.52, top), (5.6, top))
    box(6.4, top, "P(s)\nheave")
    line((7.2, top), (10.6, top))
    ax.text(10.8, top, "g", ha="left", va="center", fontsize=10)
    ax.plot([8.6], [top], "ko", ms=4)
    line((8.6, top), (8.6, bottom + 0.22))
    junction(8.6, bottom)
    ax.text(8.75, bottom + 0.35, "+", fontsize=9)
    ax.text(11.5, bottom, "n", ha="center", va="center", fontsize=10)
    line((11.3, bottom), (10.9, bottom))
    box(10.1, bottom, "M(s)\nnoise", w=1.4)
    line((9.4, bottom), (8.82, bottom))
    ax.text(9.05, bottom + 0.15, "y", fontsize=9)
    ax.text(8.9, bottom - 0.5, "+", fontsize=9)
    line((8.38, bottom), (6.92, bottom))
    ax.text(7.1, bottom + 0.3, "−", fontsize=11)
    junction(6.7, bottom)
    ax.text(6.7, 0.35, "d = 0", ha="center", va="center", fontsize=9)
    line((6.7, 0.55), (6.7, bottom - 0.22))
    ax.text(6.85, bottom - 0.55, "+", fontsize=9)
    line((6.48, bottom), (5.3, bottom))
    box(4.5, bottom, "C(s)\ncontroller")
    line((3.7, bottom), (3.2, bottom), (3.2, 3.2), (4.3, 3.2), (4.3, top - 0.22))
    ax.text(3.0, 2.4, "u", ha="right", va="center", fontsize=10)
    ax.text(4.45, top - 0.65, "+", fontsize=9)
    return ax


def _tradeoff_end(inputs: Inputs, end: int, column: str) -> float:
    return float(tradeoff(inputs).sweep.iloc[end][column])


LEDGER.register("ch8.wiener.tradeoff.g_ratio_lam_min", lambda inputs: _tradeoff_end(inputs, 0, "g ratio"))
LEDGER.register("ch8.wiener.tradeoff.u_var_lam_min", lambda inputs: _tradeoff_end(inputs, 0, "u_var"))
LEDGER.register("ch8.wiener.tradeoff.g_ratio_lam_max", lambda inputs: _tradeoff_end(inputs, -1, "g ratio"))
LEDGER.register("ch8.wiener.tradeoff.u_var_lam_max", lambda inputs: _tradeoff_end(inputs, -1, "u_var"))
