"""What Chapter 8's optimum assumes, tested: the output ``g``, the control channel, the noise floor and the lag.

The design of §§8.1.1-8.1.4 (:func:`hoverlib.chapters.ch8.common.design_problem`) makes four
choices that decide what its optimum means for a craft:

* **the output.** ``P(s)`` is the heave model ``h/h_w`` of Eq 7.11 with ``P(0) = 1`` and
  ``D(s) v`` the wave elevation (Eq 8.19 fitted to the elevation spectrum Eq 8.15), so
  ``g = P (u + D v)`` is the heave *displacement*. Making it small holds the craft level
  while the waves pass under it: :func:`gap_demand` gives the rms of the gap variation
  ``g - D v`` that asks of the cushion;
* **the control channel.** ``u`` enters through ``P``, the path of the waves. Chapter 7
  models a control force on the craft (Eq 7.4 with a force term, the loop of Fig 7.10),
  whose displacement response is ``1/Delta(s)``: :func:`force_channel` (scaled to unit static
  gain) and :func:`channel_comparison` design with it;
* **the noise floor.** ``|M|^2 = 0.001`` (Table 8.3) sets how far the optimum can go:
  :func:`noise_floor` repeats the design over other noise powers;
* **the actuation lag.** The designs leave out the lag ``10/(s + 10)`` of Eq 7.12 that makes
  the thesis's ``K = 100`` unstable: :func:`lag_test` puts it in every loop and reports the
  gain, phase and delay margins and the cost, beside a design that includes it
  (:func:`lag_aware_design`).

None of these checks a printed number (the thesis prints none for them), so none is a
ledger row.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import control
import numpy as np
import pandas as pd

from hoverlib import wiener
from hoverlib.chapters.ch8.common import Inputs, design_problem, fmt
from hoverlib.chapters.ch8.design import actuator_lag, gain_study, thesis_c
from hoverlib.ledger import report
from hoverlib.thesis import constants

__all__ = [
    "LoopMargins",
    "loop_margins",
    "GapDemand",
    "gap_demand",
    "force_channel",
    "force_channel_sea",
    "CHANNEL_LAMBDAS",
    "ChannelComparison",
    "channel_comparison",
    "NOISE_POWERS",
    "NoiseFloor",
    "noise_floor",
    "lag_aware_design",
    "LagTest",
    "lag_test",
]


# --------------------------------------------------------------------------- margins that a lag can use up


@dataclass(frozen=True)
class LoopMargins:
    """How much a closed loop can take before it goes unstable (:func:`loop_margins`).

    Attributes
    ----------
    stable : bool
        The closed loop is internally stable.
    gain_margin : float
        The factor by which the loop gain may grow (:attr:`hoverlib.wiener.Margins.gain_margin`;
        ``inf`` when the phase never crosses -180 degrees).
    phase_margin : float
        Degrees of extra phase *lag* the loop takes at its worst gain crossover before the
        Nyquist curve reaches -1: ``(180 + arg L) mod 360`` at each frequency where
        ``|L| = 1``, the least of them. python-control's ``stability_margins`` wraps that
        angle to (-180, 180], which reads a crossover with a phase lead of +110 degrees
        (a loop that can take 290 degrees more lag there) as a margin of -70 degrees.
    gain_crossover : float
        The frequency (rad/s) of that crossover; NaN when ``|L|`` never crosses 1.
    delay_margin : float
        The least time delay (s) that uses up the phase margin at some crossover,
        ``min (phase margin in rad) / w_c`` over the gain crossovers.
    stability_margin : float
        ``min |1 + L(jw)|``, the least distance of the Nyquist curve from -1.
    """

    stable: bool
    gain_margin: float
    phase_margin: float
    gain_crossover: float
    delay_margin: float
    stability_margin: float


def loop_margins(loop: wiener.Loop) -> LoopMargins:
    """The margins of a closed loop of Fig 8.1 (:func:`hoverlib.wiener.loop`, or a design's ``.loop``).

    The margins are :attr:`hoverlib.wiener.Loop.margins`, with its lag and delay margins
    (:attr:`hoverlib.wiener.Margins.lag_margin`, :attr:`~hoverlib.wiener.Margins.delay_margin`)
    as the phase and delay margins.
    """
    m = loop.margins
    wgc = min(m._crossovers(), default=(math.inf, math.nan))[1]
    return LoopMargins(stable=loop.stable, gain_margin=float(m.gain_margin), phase_margin=m.lag_margin,
                       gain_crossover=wgc, delay_margin=m.delay_margin,
                       stability_margin=float(m.stability_margin))  # fmt: skip


# --------------------------------------------------------------------------- what holding g small asks of the craft


@dataclass(frozen=True)
class GapDemand:
    """What making ``g`` small asks of the craft (:func:`gap_demand`), in the design sea.

    ``g`` is the heave displacement and ``D v`` the wave elevation, so ``g - D v`` is the
    change of the craft's clearance over the surface. Attributes (metres, Eq G3 mean
    squares of the simulated sea): ``wave_hs`` = ``4 rms(D v)``, the significant height
    of the simulated sea; ``g_open``, ``gap_open``: rms of ``g`` and of the gap change with
    the loop open (the craft contours the waves); ``g_optimum``, ``gap_optimum``: the same
    under the exact Wiener optimum at ``lam`` (the page's ``lam_design``);
    ``hull_clearance_m``: the model's hull-to-surface height at ``h_n = 0`` (§5.1.3, 8.89 cm).
    """

    wave_hs: float
    g_open: float
    gap_open: float
    g_optimum: float
    gap_optimum: float
    lam: float
    hull_clearance_m: float

    def table(self) -> pd.DataFrame:
        """rms of ``g`` and of the gap change, open and optimal, in centimetres (two figures)."""
        return pd.DataFrame(
            {"rms heave g (cm)": [fmt(100 * self.g_open, 2), fmt(100 * self.g_optimum, 2)],
             "rms gap change g − Dv (cm)": [fmt(100 * self.gap_open, 2), fmt(100 * self.gap_optimum, 2)]},
            index=pd.Index(["loop open", f"Wiener optimum, λ = {self.lam:g}"], name="Beaufort-4 sea"),
        )  # fmt: skip


def _gap_rms(loop: wiener.Loop, D: control.TransferFunction) -> tuple[float, float]:
    """rms of ``g`` and of ``g - D v`` of a stable loop (``v``, ``n`` independent unit white noises)."""
    gv, gn = loop.g_v, loop.g_n
    gap_v = gv - control.ss(D)
    return math.sqrt(loop.g_var), math.sqrt(wiener.h2_norm2(gap_v) + wiener.h2_norm2(gn))


@functools.cache
def gap_demand(inputs: Inputs) -> GapDemand:
    """rms of ``g`` and of the clearance change ``g - D v``, open loop and under the optimum at ``lam_design``."""
    problem = design_problem(inputs, inputs.lam_design)
    D = problem.sea_filter
    g_open, gap_open = _gap_rms(problem.open_loop(), D)
    g_opt, gap_opt = _gap_rms(problem.design().loop, D)
    return GapDemand(wave_hs=4.0 * math.sqrt(wiener.h2_norm2(D)), g_open=g_open, gap_open=gap_open,
                     g_optimum=g_opt, gap_optimum=gap_opt, lam=inputs.lam_design,
                     hull_clearance_m=constants.get("h_n_zero_cm") / 100.0)  # fmt: skip


# --------------------------------------------------------------------------- the control channel of Chapter 7


def force_channel(inputs: Inputs) -> control.TransferFunction:
    """Chapter 7's control channel to the heave displacement, ``Delta(0)/Delta(s)``, ``Delta`` the plant's denominator.

    Eq 7.4 with a control force ``f`` per unit mass (``Delta(s)`` is Eq 7.11's characteristic
    polynomial, which the thesis calls ``C(s)``), ``h'' + 2 zeta w_n (h' - h_w') + w_n^2 (h - h_w) = f``,
    gives ``h = P h_w + f / Delta(s)`` (the force acts on the craft, not through the cushion's
    following of the surface, which is ``P``). Written for ``u = f / Delta(0)``, the force per
    unit of static displacement, the channel has unit static gain like ``P``:
    ``h = P h_w + [Delta(0)/Delta(s)] u``. The gain from blade angle to force is not printed.
    """
    den = np.asarray(design_problem(inputs).plant.den[0][0], dtype=float)
    den = den / den[0]
    return control.tf([den[-1]], den)


def force_channel_sea(inputs: Inputs) -> control.TransferFunction:
    """The sea filter seen at the force channel's input: ``P D / G_f`` (``G_f`` = :func:`force_channel`).

    So that ``g = G_f (u + D' v)`` is the same heave response to the same sea as
    ``g = P (u + D v)``; ``D' = P D / G_f`` is proper because ``G_f`` has no zeros.
    """
    problem = design_problem(inputs)
    P, D = problem.plant, problem.sea_filter
    Gf = force_channel(inputs)
    num = np.polymul(np.polymul(P.num[0][0], D.num[0][0]), Gf.den[0][0])
    den = np.polymul(np.polymul(P.den[0][0], D.den[0][0]), Gf.num[0][0])
    return control.minreal(control.tf(num, den), verbose=False)


#: Lagrange multipliers of the channel comparison (0: the thesis's; the others bracket ``lam_design``)
CHANNEL_LAMBDAS = (0.0, 1e-4, 1e-2, 1.0)


@dataclass(frozen=True)
class ChannelComparison:
    """The optimum with ``u`` through ``P`` and through Chapter 7's force channel (:func:`channel_comparison`).

    ``frame``, per ``lam``: ``P: g ratio``, ``P: u_var`` (the design as posed), ``force: g ratio``,
    ``force: u_var`` (the same sea, noise and cost with :func:`force_channel`; ``nan`` where the
    optimum has no proper controller), ``force: stable with lag`` (its loop with the lag
    of Eq 7.12). ``g ratio`` is the rms of ``g`` over the open loop's.
    """

    frame: pd.DataFrame

    def table(self) -> pd.DataFrame:
        """The comparison to three figures; "∞" for a white control signal, "no proper C" where there is none."""
        f = self.frame

        def u(x: float) -> str:
            return "∞ (white)" if math.isinf(x) else fmt(x, 3)

        return pd.DataFrame(
            {
                "u through P: rms g / open": [fmt(x, 3) for x in f["P: g ratio"]],
                "u through P: u²": [u(x) for x in f["P: u_var"]],
                "force channel: rms g / open": [fmt(x, 3) for x in f["force: g ratio"]],
                "force channel: u²": ["no proper C" if math.isnan(x) else u(x) for x in f["force: u_var"]],
            },
            index=pd.Index([f"{x:g}" for x in f.index], name="λ"),
        )


@functools.cache
def channel_comparison(inputs: Inputs) -> ChannelComparison:
    """The Wiener optimum at :data:`CHANNEL_LAMBDAS` with ``u`` through ``P`` and through :func:`force_channel`."""
    problem = design_problem(inputs)
    m = problem.noise_level
    g0 = problem.open_loop().g_var
    Gf, Df = force_channel(inputs), force_channel_sea(inputs)
    lag = actuator_lag(inputs)
    rows = []
    for lam in CHANNEL_LAMBDAS:
        dp = problem.replace(lam=lam).design()
        df = wiener.design(Gf, Df, m, lam, actuator=lag)
        has_c = df.C is not None
        rows.append({
            "lam": lam, "P: g ratio": math.sqrt(dp.g_var / g0), "P: u_var": dp.u_var,
            "force: g ratio": math.sqrt(df.g_var / g0), "force: u_var": df.u_var if has_c else math.nan,
            "force: stable with lag": bool(df.loop.stable) if has_c else False,
        })  # fmt: skip
    return ChannelComparison(pd.DataFrame(rows).set_index("lam"))


# --------------------------------------------------------------------------- the noise floor


#: Noise powers ``|M|^2`` of the floor study (0.001 is Table 8.3's; 1e-6 the "0.001 mV" read as an amplitude)
NOISE_POWERS = (1e-6, 1e-4, 1e-3, 1e-2, 1e-1)


@dataclass(frozen=True)
class NoiseFloor:
    """The optimum against the noise power ``|M|^2`` (:func:`noise_floor`).

    ``frame``, per noise power: ``g_var`` (the optimum's ``g^2`` at ``lam = 0``), ``g ratio``
    (its rms over the open loop's), ``g_var lam_design`` and ``regret B4 at B11`` (the cost of
    the Beaufort-4 design at ``lam_design`` in the Beaufort-11 sea over that sea's own optimum);
    ``noise_power`` is the page's.
    """

    frame: pd.DataFrame
    noise_power: float
    lam: float

    def table(self) -> pd.DataFrame:
        """The floor to two figures, the page's noise power marked."""
        f = self.frame
        idx = [f"{x:g}" + (" (Table 8.3)" if math.isclose(x, self.noise_power) else "") for x in f.index]
        return pd.DataFrame(
            {
                "optimum g² (λ = 0)": [fmt(x, 2) for x in f["g_var"]],
                "rms g / open (λ = 0)": [fmt(x, 2) for x in f["g ratio"]],
                f"regret of the Beaufort-4 design at Beaufort 11 (λ = {self.lam:g})":
                    [fmt(x, 2) for x in f["regret B4 at B11"]],
            },
            index=pd.Index(idx, name="|M|²"),
        )  # fmt: skip


@functools.cache
def noise_floor(inputs: Inputs) -> NoiseFloor:
    """The optimum's ``g^2`` and the Beaufort-4 design's regret at Beaufort 11 for each of :data:`NOISE_POWERS`."""
    base = design_problem(inputs)
    powers = sorted({*NOISE_POWERS, float(inputs.noise_power)})
    lam = inputs.lam_design
    top = 11
    rows = []
    for npow in powers:
        prob = base.replace(noise_power=npow, lam=0.0)
        d0 = prob.design()
        g0 = prob.open_loop().g_var
        b4 = prob.replace(lam=lam).design()
        own = prob.replace(lam=lam, beaufort=top).design()
        at_top = prob.replace(beaufort=top).loop(b4.C)
        rows.append({"noise_power": npow, "g_var": d0.g_var, "g ratio": math.sqrt(d0.g_var / g0),
                     "regret B4 at B11": at_top.cost(lam) / own.cost})  # fmt: skip
    return NoiseFloor(pd.DataFrame(rows).set_index("noise_power"), float(inputs.noise_power), lam)


# --------------------------------------------------------------------------- the optimum against the actuation lag


def lag_aware_design(inputs: Inputs, lam: float) -> wiener.Design:
    """The Wiener optimum with the actuation lag ``A`` in the design model, closed through the lag.

    With the lag between controller and plant, ``g = P (A u + D v) = (P A)(u + (D / A) v)``:
    the same problem for the plant ``P A`` (stable, minimum-phase) and the sea filter
    ``D / A`` (proper, as ``D`` has relative degree 2). Its loop (``.loop``) is the loop of
    Fig 8.1 with the lag.
    """
    problem = design_problem(inputs, lam)
    P, D, A = problem.plant, problem.sea_filter, actuator_lag(inputs)
    d = wiener.design(P * A, control.minreal(D / A, verbose=False), problem.noise_level, lam)
    return wiener.Design(lam=d.lam, H=d.H, C=d.C, g_var=d.g_var, u_var=d.u_var, cost=d.cost, P=P, D=D,
                         M=problem.noise_level, actuator=A)  # fmt: skip


@dataclass(frozen=True)
class LagTest:
    """The page's controllers with and without the actuation lag (:func:`lag_test`).

    ``frame``, per controller: ``no lag: <x>`` and ``lag: <x>`` for ``stable``, ``gain margin``,
    ``phase margin``, ``delay margin`` (:class:`LoopMargins`), ``g ratio`` (rms of ``g`` over the
    open loop's) and ``cost`` (``g^2 + lam u^2`` at ``lam``); ``designed with the lag`` marks
    the design that includes it (its no-lag columns are ``nan``: it has no loop without it).
    """

    frame: pd.DataFrame
    lam: float
    lag_pole: float

    def table(self) -> report.WideTable:
        """The test, formatted, in two column groups that fit the page (:func:`hoverlib.ledger.report.wide_table`).

        An unstable loop shows its gain margin (below 1: the factor the gain must fall by)
        and "unstable" for everything that needs a stationary response.
        """
        f = self.frame
        lp = f"{self.lag_pole:g}"
        cols = {
            "no lag: delay margin (s)": ("no lag", "delay margin", "s"),
            "no lag: rms g / open": ("no lag", "g ratio", "ratio"),
            f"lag {lp}/(s+{lp}): stable": ("lag", "stable", "bool"),
            "gain margin": ("lag", "gain margin", "gm"),
            "phase margin (°)": ("lag", "phase margin", "deg"),
            "delay margin (s)": ("lag", "delay margin", "s"),
            "rms g / open": ("lag", "g ratio", "ratio"),
            f"g² + λu², λ = {self.lam:g}": ("lag", "cost", "cost"),
        }
        out = {}
        for name, (key, what, kind) in cols.items():
            stable = f[f"{key}: stable"]
            out[name] = [_cell(x, kind, s) for x, s in zip(f[f"{key}: {what}"], stable, strict=True)]
        names = list(cols)
        return report.wide_table(pd.DataFrame(out, index=f.index), groups=[names[:4], names[4:]])


def _cell(x: object, kind: str, stable: object) -> str:
    """One cell of :meth:`LagTest.table`: ``stable`` is the loop's (NaN where there is no such loop)."""
    if isinstance(stable, float) and math.isnan(stable):
        return "—"
    if kind == "bool":
        return "yes" if x else "NO"
    if not stable and kind != "gm":
        return "unstable"
    x = float(x)  # type: ignore[arg-type]
    if math.isinf(x):
        return "∞ (white)" if kind == "cost" else "∞"
    if kind == "gm":
        return "≥ 1000" if x >= 1000 else fmt(x, 3)
    if kind == "deg":
        return f"{x:.0f}"
    return fmt(x, 2)


_LAG_COLUMNS = ("stable", "gain margin", "phase margin", "delay margin", "g ratio", "cost")


def _row(label: str, loop_no_lag: wiener.Loop | None, loop_lag: wiener.Loop, lam: float, g0: float) -> dict:
    rec: dict[str, object] = {"controller": label}
    for key, L in (("no lag", loop_no_lag), ("lag", loop_lag)):
        if L is None:
            rec |= {f"{key}: {what}": math.nan for what in _LAG_COLUMNS}
            continue
        mg = loop_margins(L)
        rec |= {
            f"{key}: stable": bool(L.stable), f"{key}: gain margin": mg.gain_margin,
            f"{key}: phase margin": mg.phase_margin, f"{key}: delay margin": mg.delay_margin,
            f"{key}: g ratio": math.sqrt(L.g_var / g0) if L.stable else math.nan,
            f"{key}: cost": L.cost(lam) if L.stable else math.nan,
        }  # fmt: skip
    return rec


@functools.cache
def lag_test(inputs: Inputs) -> LagTest:
    """Eq 8.17b at ``gain_large`` and at its best gain, the Wiener optima at ``lam`` and ``lam_design`` and LQG,
    each with and without the lag ``lag_pole/(s + lag_pole)``, and the optimum designed with the lag."""
    lam_d = inputs.lam_design
    problem = design_problem(inputs, lam_d)
    P, D, m, A = problem.plant, problem.sea_filter, problem.noise_level, actuator_lag(inputs)
    g0 = problem.open_loop().g_var
    k_opt = gain_study(inputs).k_opt
    rows = []
    for K, note in ((inputs.gain_large, ""), (k_opt, " (best with the lag)")):
        C = thesis_c(inputs, K)
        rows.append(_row(f"Eq 8.17b, K = {K:.3g}{note}", problem.loop(C), problem.loop(C, actuator=A), lam_d, g0))
    for lam in dict.fromkeys((inputs.lam, lam_d)):
        d = wiener.design(P, D, m, lam, actuator=A)
        if d.C is None:
            continue
        rows.append(_row(f"Wiener, λ = {lam:g}", problem.loop(d.C), d.loop, lam_d, g0))
    lq = wiener.lqg_design(P, D, m, lam_d, actuator=A)
    rows.append(_row(f"LQG, λ = {lam_d:g}", problem.loop(lq.C), lq.loop, lam_d, g0))
    aware = lag_aware_design(inputs, lam_d)
    rows.append(_row(f"Wiener with the lag in its model, λ = {lam_d:g}", None, aware.loop, lam_d, g0))
    return LagTest(pd.DataFrame(rows).set_index("controller"), lam_d, inputs.lag_pole)
