"""The Chapter 7 page's figures, drawn for the book's 7-inch column.

Each function draws one figure of the page from its inputs and returns its axes; the
page adds the caption (:func:`hoverlib.ledger.plotting.thesis_figure`). The figures of
the loop and the height loss draw themselves (:meth:`~hoverlib.chapters.ch7.loop.LoopFits.plot`,
:meth:`~hoverlib.chapters.ch7.height_loss.ZetaWays.plot`, ...); these are the surrogate
records with their fits.
"""

from __future__ import annotations

import numpy as np

from hoverlib.chapters.ch7.identification import lumped_time_constants, release_prediction, release_table
from hoverlib.chapters.ch7.inputs import Inputs
from hoverlib.chapters.ch7.surrogates import experiment, fit, point_a_time, release_window
from hoverlib.craft import lumped_parameter as lp
from hoverlib.craft import surrogate as S
from hoverlib.lti import step

__all__ = [
    "WIDTH_IN",
    "plot_fit",
    "plot_fig_7_4",
    "plot_fig_7_5",
    "plot_fig_7_6",
    "plot_fig_7_7",
    "plot_3p3ft",
    "plot_g_ch",
]

#: the width every figure of the page is drawn at (the book's text column), inches
WIDTH_IN = 7.0


def _subplots(rows: int = 1, height: float = 2.6, **kw):
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(rows, 1, figsize=(WIDTH_IN, height * rows), squeeze=False, layout="constrained", **kw)
    return fig, list(axes[:, 0])


def plot_fit(inputs: Inputs, name: str, *args, residuals: bool = False):
    """A surrogate record with the model identified from it (:func:`~hoverlib.chapters.ch7.surrogates.fit`).

    One axis per trace (with its residual below when ``residuals``); the chain fit of
    Fig 7.3 draws its three traces on one axis. Returns the axes.
    """
    f = fit(inputs, name, *args)
    if name == "fig7_3":
        _, (ax,) = _subplots(1, 4.0)
        return [f.plot(ax=ax)]
    n = len(f.experiments) * (2 if residuals else 1)
    ratios = [3, 1] * (n // 2) if residuals else [1] * n
    _, axes = _subplots(n, 2.6 if not residuals else 1.5, sharex=True, gridspec_kw={"height_ratios": ratios})
    return f.plot(axes=axes, residuals=residuals)


def plot_fig_7_4(inputs: Inputs):
    """Fig 7.4: the surrogate cushion-pressure step, its first-order fit, and the lumped models it is compared with.

    Appendix A's model (Eq A1, rigid walls, ISA air) with Eq A8 in absolute pressure and as
    printed (gauge), and Appendix B's simple lumped time constant at Table A's 1.78 kPa.
    """
    f = fit(inputs, "fig7_4")
    e = f.experiments[0]
    _, (ax,) = _subplots(1, 4.0)
    ax.plot(e.t, e.y, ".", ms=2, color="0.55", label="cushion pressure, surrogate record")
    ax.plot(e.t, f.outputs()[0], color="C3", lw=1.6, label="first-order model fitted to it")
    for reading, ls, what in (("absolute", "--", "Eq A8 in absolute pressure"), ("gauge", "-.", "Eq A8 as printed")):
        m = lp.appendix_a_model(reading, air_temperature_c=lp.ISA_TEMPERATURE_C, wall_compliance_ratio=0.0)
        ax.plot(e.t, step(m.tf(), e.t), ls=ls, color="C0" if reading == "absolute" else "C2", lw=1.3,
                label=f"Appendix A, rigid walls, {what}")  # fmt: skip
    lt = lumped_time_constants()
    i = int(np.argmin(np.abs(lt["P_c_kPa"] - 1.78)))
    tau = float(lt["tau_S"][i])
    ax.plot(e.t, 1 - np.exp(-e.t / tau), ":", color="k", lw=1.3, label=f"Appendix B, τ_S = {tau:g} s (1.78 kPa)")
    ax.set(xlim=(0, 0.4), xlabel="time (s)", ylabel="cushion pressure (normalised)")
    ax.legend(fontsize=8, loc="lower right")
    return [ax]


def plot_fig_7_5(inputs: Inputs):
    """Fig 7.5: damping ratio (top) and natural frequency (bottom) of the six surrogate releases."""
    zeta, wn = release_table(inputs)
    zeta_w, _ = release_table(inputs, whole=True)
    off = np.array(S.RELEASE_OFFSETS_MM)
    up = off < 0
    _, ax = _subplots(2, 2.6, sharex=True)
    ax[0].plot(off[up], zeta[up], "^", color="C0", ms=8, label="rising first, first swing")
    ax[0].plot(off[~up], zeta[~up], "v", color="C3", ms=8, label="dropping first, first swing")
    ax[0].plot(off, zeta_w, "x", color="0.4", ms=7, label="one fit to the whole record")
    for v, c in ((S.ZETA_RISE, "C0"), (S.ZETA_DROP, "C3")):
        ax[0].axhline(v, color=c, lw=0.8, ls="--")
    ax[0].set_ylabel("damping ratio")
    ax[0].legend(fontsize=8, loc="center right")
    ax[1].plot(off, wn, "o", color="C2", label="identified natural frequency")
    ax[1].axhline(S.WN_RELEASE, color="C2", lw=0.8, ls="--", label=f"surrogate's {S.WN_RELEASE:g} rad/s")
    ax[1].set(ylim=(24, 28), xlabel="release offset from equilibrium (mm)", ylabel="ω_n (rad/s)")
    ax[1].legend(fontsize=8)
    return ax


def plot_fig_7_6(inputs: Inputs, releases: tuple[int, ...] = (1, 4)):
    """Fig 7.6: two releases' cushion-pressure records with the first-swing model, one axis each."""
    _, axes = _subplots(len(releases), 2.6, sharex=True)
    for a, i in zip(axes, releases, strict=True):
        e = experiment(inputs, "release", i)
        a.plot(e.t, e.traces["p_cushion"], ".", ms=1.5, color="0.5", label="cushion pressure, surrogate record")
        a.plot(e.t, release_prediction(inputs, i), color="C3", lw=1.2, label="first-swing model")
        a.axvline(release_window(inputs, i), color="k", lw=0.8, ls=":", label="end of the first swing")
        a.set_ylabel("normalised")
        a.set_title(f"release from {S.RELEASE_OFFSETS_MM[i]:+g} mm", fontsize=10)
    axes[0].legend(fontsize=8, loc="upper right")
    axes[-1].set_xlabel("time after release (s)")
    return axes


def plot_fig_7_7(inputs: Inputs):
    """Fig 7.7 (a-c): the three 10 ft-wave records, each with the third-order model fitted to it alone."""
    _, axes = _subplots(3, 2.3, sharex=True)
    for a, (k, tag) in zip(axes, [("height", "a"), ("p_cushion", "b"), ("acceleration", "c")], strict=True):
        fit(inputs, "fig7_7", k).plot(axes=[a])
        a.set_title(f"({tag})", loc="left", fontsize=10)
    return axes


def plot_3p3ft(inputs: Inputs, figure: str):
    """Figs 7.13-7.15: the 3.3 ft-wave record with the fit from the start, the pitching and A, or the fit from A."""
    if figure not in ("7.13", "7.14", "7.15"):
        raise ValueError(f"figure must be '7.13', '7.14' or '7.15', got {figure!r}")
    e = experiment(inputs, "fig7_14")
    t, _, y = e["acceleration"]
    scale = float(np.max(np.abs(e.clean["heave_only"])))
    t_a = point_a_time(inputs)
    _, (ax,) = _subplots(1, 2.8)
    ax.plot(t, y / scale, ".", ms=1.5, color="0.5", label="surrogate record")
    if figure == "7.13":
        ax.plot(t, fit(inputs, "fig7_14", "start").outputs()[0] / scale, color="C3", lw=1.1,
                label="flat plate fitted from the start")  # fmt: skip
    elif figure == "7.14":
        ax.plot(t, e.clean["pitching"] / scale, color="C1", lw=1.1, label="pitching component")
        ax.axvline(t_a, color="k", ls=":", lw=1)
        ax.annotate("A", (t_a, 1.05), fontsize=11)
    else:
        ax.plot(t, fit(inputs, "fig7_14", "A").outputs()[0] / scale, color="C2", ls="--", lw=1.1,
                label="flat plate, cost summed from A")  # fmt: skip
        ax.axvspan(0, t_a, color="0.9")
    ax.set(xlabel="time (s)", ylabel="normalised")
    ax.legend(fontsize=8, loc="upper right")
    return [ax]


def plot_g_ch(inputs: Inputs, name: str):
    """Figs 7.16 (``"fig7_16"``) and 7.17 (``"fig7_17"``): pressure in, acceleration out, and the G_ch identified."""
    f = fit(inputs, name)
    e = f.experiments[0]
    _, (ax,) = _subplots(1, 3.2)
    ax.plot(e.t, e.u, color="C0", lw=0.9, label="cushion pressure (input)")
    ax.plot(e.t, e.y, ".", ms=1.5, color="0.5", label="acceleration, surrogate record")
    ax.plot(e.t, f.outputs()[0], color="C3", ls="--", lw=1.2, label="G_ch identified")
    ax.set(xlabel="time (s)", ylabel="normalised")
    if name == "fig7_16":
        ax.set_xlim(0, 0.6)
    ax.legend(fontsize=8, loc="lower left" if name == "fig7_16" else "upper right")
    return [ax]
