"""Ledger rebuilds of Chapter 8's simulations (Figs 8.3-8.6): every controller of the page on the same records.

The thesis's controller Eq 8.17b at its three gains, with the lag of Fig 8.6 and at its
best gain, and the exact Wiener and LQG designs (:func:`hoverlib.chapters.ch8.design.controllers`)
close the loop of Fig 8.1 and are simulated on one pair of seeded white-noise records
(:func:`noise_records`, :func:`simulations`). An unstable loop is reported, not
simulated; the simulated rms ratios are checked against the exact ones from the
spectra, within their sampling standard deviation.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass

import numpy as np
import pandas as pd

from hoverlib import wiener
from hoverlib.chapters.ch8.common import LEDGER, Inputs, ax_or_current, fmt
from hoverlib.chapters.ch8.design import comparison, controllers, design_loop, open_loop
from hoverlib.ledger.report import fmt_unc

__all__ = [
    "Simulation",
    "Simulations",
    "noise_records",
    "simulations",
]


@dataclass(frozen=True)
class Simulation:
    """One seeded simulation of the loop of Fig 8.1 against the open loop (:func:`simulations`).

    ``stable`` is checked first: an unstable loop is not simulated (``g_closed`` is
    ``None`` and every closed-loop number ``nan``). ``ratio`` is the simulated rms of
    ``g`` over the open loop's, ``ratio_sd`` its sampling standard deviation (from
    the spectra, for the record length after warm-up), ``ratio_exact`` the ratio of
    the Eq G3 mean squares. ``ms_open`` / ``ms_open_exact`` / ``ms_open_sampled``:
    the open loop's simulated mean square, its Eq G3 integral and the exact mean
    square of the ZOH-sampled record; ``ms_open_sd`` the sampling s.d. of the first.
    ``u_rms``: simulated rms of the control signal.
    """

    label: str
    stable: bool
    max_re_pole: float
    t: np.ndarray
    g_open: np.ndarray
    g_closed: np.ndarray | None
    ratio: float
    ratio_sd: float
    ratio_exact: float
    ms_open: float
    ms_open_exact: float
    ms_open_sampled: float
    ms_open_sd: float
    u_rms: float

    def plot(self, ax=None, *, window: float = 30.0):  # noqa: ANN001, ANN201 (matplotlib)
        """Open- and closed-loop ``g`` over the first ``window`` s after the warm-up (an unstable loop: open only)."""
        if not (np.isfinite(window) and window > 0):
            raise ValueError(f"window must be a positive, finite duration (s), got {window!r}")
        ax = ax_or_current(ax)
        k = self.t <= self.t[0] + window
        ax.plot(self.t[k], self.g_open[k], "-", color="0.55", lw=1.0, label="open loop")
        if self.g_closed is not None:
            ax.plot(self.t[k], self.g_closed[k], "-", color="C0", lw=1.0, marker="o", markevery=100, ms=3,
                    label="closed loop")  # fmt: skip
            txt = f"rms ratio {self.ratio:.3f} ± {self.ratio_sd:.3f} (exact {self.ratio_exact:.3f})"
        else:
            txt = f"closed loop UNSTABLE (largest Re(pole) = {self.max_re_pole:+.3f} 1/s): not simulated"
        ax.text(0.01, 0.97, txt, transform=ax.transAxes, va="top", fontsize=8)
        ax.set(xlabel="t (s)", ylabel="heave g (m)")
        ax.legend(fontsize=7, loc="lower right")
        return ax


def _fmt_var(x: float) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "unstable"
    if math.isinf(x):
        return "∞ (white)"
    return fmt(x, 3)


@dataclass(frozen=True)
class Simulations(Mapping):
    """Every controller of the page simulated on the same records (:func:`simulations`): ``{label: Simulation}``.

    ``comparison``: the same controllers on the exact cost
    (:func:`hoverlib.chapters.ch8.design.comparison`), at ``lam_design``.
    """

    runs: dict[str, Simulation]
    comparison: pd.DataFrame
    lam_design: float

    def __getitem__(self, label: str) -> Simulation:
        return self.runs[label]

    def __iter__(self) -> Iterator[str]:
        return iter(self.runs)

    def __len__(self) -> int:
        return len(self.runs)

    def table(self) -> pd.DataFrame:
        """Stability, exact and simulated rms ratios, the powers and the cost of every controller, formatted."""
        rows = []
        for label, r in self.comparison.iterrows():
            s = self.runs[label]
            rows.append({
                "controller": label,
                "stable": "yes" if r["stable"] else f"NO (Re p = {r['max Re(pole)']:+.3f})",
                "rms g / open (exact)": "—" if not r["stable"] else f"{r['g ratio']:.4f}",
                "rms g / open (simulated)": "—" if not s.stable else fmt_unc(s.ratio, s.ratio_sd),
                "g² (Eq G3)": _fmt_var(r["g_var"]),
                "u² (Eq G3)": _fmt_var(r["u_var"]),
                f"Eq 8.2 at λ = {self.lam_design:g}": _fmt_var(r["cost at lam_design"]),
            })  # fmt: skip
        return pd.DataFrame(rows).set_index("controller")


def _freq_response(L: wiener.Loop, j: int, w: np.ndarray) -> np.ndarray:
    """``G(jw)`` of the channel from input ``j`` (0: v, 1: n) to ``g``, by the eigen-decomposition of ``A``."""
    lam, V = np.linalg.eig(L.A)
    cv = (L.Cg @ V).reshape(-1)
    vb = np.linalg.solve(V, L.B[:, j]).reshape(-1)
    return (cv * vb) @ (1.0 / (1j * w[None, :] - lam[:, None])) + L.Dg[0, j]


def _ratio_sd(Lc: wiener.Loop, Lo: wiener.Loop, duration: float) -> float:
    """S.d. of the rms ratio of two records driven by the same ``v`` (delta method on ``ln r``).

    ``Var(ln r) = (1/4) Var(m_c/Mc - m_o/Mo)`` for the sample mean squares ``m`` of
    Gaussian records of length ``T``, ``= (1/4)(2/T)(1/2 pi) integral
    [(Phi_c/Mc - Phi_o/Mo)^2 + 2 |G_cn|^2 |G_ov|^2/(Mc Mo)] dw``: written as a square
    and a positive term so that nearly equal loops do not cancel digits. The integral
    is a trapezoid rule on a fine logarithmic grid.
    """
    mc, mo = Lc.g_var, Lo.g_var
    w = np.logspace(-3, 3.5, 6001)
    gcv, gcn, gov = (_freq_response(L, j, w) for L, j in ((Lc, 0), (Lc, 1), (Lo, 0)))
    phi_c, phi_o = np.abs(gcv) ** 2 + np.abs(gcn) ** 2, np.abs(gov) ** 2
    f = (phi_c / mc - phi_o / mo) ** 2 + 2 * np.abs(gcn) ** 2 * phi_o / (mc * mo)
    integral = float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(w))) / math.pi  # (1/2 pi) over both half-axes
    var_ln = 0.25 * 2.0 / duration * integral
    return math.sqrt(var_ln) * math.sqrt(mc / mo)


@functools.cache
def noise_records(inputs: Inputs) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(t, v, n)``: the seeded unit white noises (:func:`hoverlib.wiener.white_noise`) shared by every simulation.

    ``sim_dt_s`` apart over ``sim_t_end_s``, from the seed ``sim_seed`` (the page's inputs).
    """
    dt, T = inputs.sim_dt_s, inputs.sim_t_end_s
    rng = np.random.default_rng(inputs.sim_seed)
    t = np.arange(int(round(T / dt)) + 1) * dt
    return t, wiener.white_noise(rng, t.size, dt), wiener.white_noise(rng, t.size, dt)


def _warmup(inputs: Inputs, *loops: wiener.Loop) -> float:
    slow = min(float(np.min(np.abs(L.poles.real))) for L in loops if L.stable and L.poles.size)
    return min(10.0 / slow, 0.25 * inputs.sim_t_end_s)


@functools.cache
def simulations(inputs: Inputs) -> Simulations:
    """Every controller of :func:`~hoverlib.chapters.ch8.design.controllers` simulated on the same seeded records."""
    t, v, n = noise_records(inputs)
    Lo = open_loop(inputs)
    g_open, _ = Lo.simulate(t, v, n)
    loops = {label: design_loop(inputs, C, lag) for label, (C, lag) in controllers(inputs).items()}
    t0 = _warmup(inputs, Lo, *loops.values())  # one warm-up for every record: they share the open loop's window
    k = t >= t0
    dur = float(t[-1] - t0)
    ms_o = float(np.mean(g_open[k] ** 2))
    ms_o_sampled, ms_o_sd = Lo.sampled_g_var(inputs.sim_dt_s), Lo.g_mean_square_sd(dur)
    out = {}
    for label, L in loops.items():
        common = dict(label=label, stable=L.stable, max_re_pole=float(np.max(L.poles.real)), t=t[k],
                      g_open=g_open[k], ms_open=ms_o, ms_open_exact=Lo.g_var, ms_open_sampled=ms_o_sampled,
                      ms_open_sd=ms_o_sd)  # fmt: skip
        if not L.stable:
            out[label] = Simulation(**common, g_closed=None, ratio=math.nan, ratio_sd=math.nan,
                                    ratio_exact=math.nan, u_rms=math.nan)  # fmt: skip
            continue
        g, u = L.simulate(t, v, n)
        out[label] = Simulation(
            **common, g_closed=g[k], ratio=math.sqrt(float(np.mean(g[k] ** 2)) / ms_o),
            ratio_sd=_ratio_sd(L, Lo, dur), ratio_exact=math.sqrt(L.g_var / Lo.g_var),
            u_rms=float(np.sqrt(np.mean(u[k] ** 2))),
        )  # fmt: skip
    return Simulations(out, comparison(inputs), inputs.lam_design)


def _closed_loop(inputs: Inputs, i: int) -> wiener.Loop:
    return design_loop(inputs, *list(controllers(inputs).values())[i])


def _sim_ratio(i: int):
    return lambda inputs: math.sqrt(_closed_loop(inputs, i).g_var / open_loop(inputs).g_var)


LEDGER.register("ch8.fig8_3.g_ratio", _sim_ratio(0))
LEDGER.register("ch8.fig8_4.g_ratio", _sim_ratio(1))
LEDGER.register("ch8.fig8_5.g_ratio", _sim_ratio(2))
LEDGER.register("ch8.fig8_6.max_re_pole", lambda inputs: float(np.max(_closed_loop(inputs, 3).poles.real)))
