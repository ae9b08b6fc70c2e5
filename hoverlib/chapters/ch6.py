"""Chapter 6, system performance: the inner-loop height loss, the 40 % and the 22.4 %, and their ledger rows.

* §6.1.1 (Fig 6.2, Eqs 6.1-6.2): with the cushion-pressure loop alone the blade
  angle moves from 12° to 7° at the equilibrium cushion pressure, and the craft
  settles lower by ``h_L = h_E - h_B``. Rebuilt from ``P_c = f(alpha, h)``, the
  Table 5.1 interpolant :class:`hoverlib.craft.static.PcMap` (read-only use): for each
  equilibrium height ``h_E``, ``P_ce = f(12°, h_E)`` and ``h_B`` solves
  ``f(7°, h_B) = P_ce``. The thesis prints no ``h_E`` or ``h_L``, so the rows are
  *rebuilt only*, at three heights.
* §6.1.2 (Figs 6.3-6.4): "up to 40 % rms" attenuation of the heave acceleration over
  the 10 ft waves. The open loop is Eq 7.11 (:func:`hoverlib.craft.heave.wave_acceleration`);
  the closed loop is read three ways (the loops of Fig 7.10 fitted to Eq 7.12 that Chapter 7
  draws in Fig 7.12, :mod:`hoverlib.craft.heave.nearest_loop`): the acceleration loop nearest
  Eq 7.12, the loop that puts Eq 7.12's pair exactly (its real pole then far from 10), and
  Eq 7.12's own poles with the series-lag numerator the Chapter 7 surrogate uses. The arm speed is not
  printed, so the reduction is a curve over speed (:func:`hoverlib.craft.heave.rms_reduction`).
  Fig 6.3's traces are simulated from the same models (:func:`wave_responses`, drawn by
  :meth:`WaveRuns.plot`): no noise, no surrogate identification, the printed models driven by the run.
* both Froude readings of the arm speed (:mod:`hoverlib.craft.arm_speed`): an assumed
  full-scale 30-35 kn in earth gravity (22-26 ft/s, where the surrogates' 25 ft/s lies) and
  in the arm's field from the hover balance (about 3 g, 39-45 ft/s); the reduction and the
  height-loss ratio at each (:func:`scaling_table`, :func:`reduction_in_field`).
* §6.1.3 (Eqs 6.3-6.5): the aerodynamic drag ``D_aero = W C_DC (S_F/A_e) K`` with
  ``K = (rho g / 2) Fr^2 / (P_c / L)``, and what the measured 22.4 % reduction implies.

Every input a reader may change (``alpha_open_deg``, ``alpha_closed_deg``,
``arm_speed_ft_s``, ``arm_speed_min_ft_s``, ``arm_speed_max_ft_s``, ``n_waves``,
``wavelength_ft``, ``lag_pole_rad_s``, ``c_rise_over_c_drop``, ``drag_reduction_pct``: the
parameters of ``ch06_system_performance`` in ``data/parameters.csv``) is a field of
:class:`Inputs`, which the functions that depend on it take as their first argument;
results are cached on it.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import ClassVar

import control
import numpy as np
import pandas as pd

from hoverlib import lti
from hoverlib.craft import arm_speed, heave, static
from hoverlib.ledger import Chapter, report
from hoverlib.ledger.claims import Claim
from hoverlib.thesis import constants, data
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = [
    "Inputs",
    "LEDGER",
    "compare",
    "pc_map",
    "HeightLossCurve",
    "height_loss_curve",
    "h_loss_mm",
    "READINGS",
    "closed_loop_reading",
    "open_loop",
    "ReductionCurves",
    "reduction_curves",
    "reduction_table",
    "height_loss_ratio",
    "LossRatios",
    "loss_ratios",
    "FROUDE_READINGS",
    "reduction_over",
    "reduction_in_field",
    "scaling_table",
    "reduction_at_arm",
    "wave_responses",
    "WaveRuns",
    "wave_runs",
    "aero_drag",
    "pc_ratio_for_drag_reduction",
    "drag_reduction_at_equilibrium",
    "CLAIMS",
    "KEY_ROWS",
    "SECTION_ROWS",
]


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Chapter 6 page's inputs (``data/parameters.csv``, notebook ``ch06_system_performance``)."""

    NOTEBOOK: ClassVar[str] = "ch06_system_performance"
    lag_pole_rad_s: float
    c_rise_over_c_drop: float
    arm_speed_ft_s: float
    wavelength_ft: float
    alpha_open_deg: float
    alpha_closed_deg: float
    arm_speed_min_ft_s: float
    arm_speed_max_ft_s: float
    n_waves: int
    drag_reduction_pct: float


LEDGER = Chapter("ch6", Inputs)
compare = LEDGER.compare


# --------------------------------------------------------------------------- §6.1.1: h_L = h_E - h_B


@functools.cache  # printed data: depends on no parameter
def pc_map() -> static.PcMap:
    """``P_c = f(alpha, h_n)``, Eq 6.1: the piecewise-linear interpolant of Table 5.1."""
    return static.PcMap(data.load_table_5_1())


@dataclass(frozen=True)
class HeightLossCurve:
    """Eq 6.2 over the equilibrium height: ``h_E`` (cm), ``P_ce`` (kPa), ``h_B`` (cm), ``h_L`` (mm).

    ``h_E_min``: the lowest ``h_E`` for which the ``alpha_closed`` curve of Table 5.1 still
    reaches ``P_ce`` (below it ``h_B`` lies under the table's lowest height, -4 cm).
    """

    table: pd.DataFrame
    alpha_open: float
    alpha_closed: float
    h_E_min: float

    def plot_map(self, ax=None):
        """Fig 6.2: ``P_c`` against ``h_n`` at both blade angles from Table 5.1, with the points A, E, B.

        A to E with the inner loop open (``alpha_open``), E to B with it closed
        (``alpha_closed``, at the equilibrium cushion pressure). No title: the page's
        caption names the figure.
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7, 4.5))
        m = pc_map()
        h = np.linspace(m.h_n[0], m.h_n[-1], 221)
        ax.plot(h, m(np.full_like(h, self.alpha_open), h), "-", color="C0", label=f"α = {self.alpha_open:g}° (open)")
        ax.plot(h, m(np.full_like(h, self.alpha_closed), h), "--", color="C3",
                label=f"α = {self.alpha_closed:g}° (inner loop closed)")  # fmt: skip
        t = data.load_table_5_1()
        for a, mk in ((5, "v"), (10, "o"), (15, "^")):
            g = t[t.alpha_deg == a]
            ax.plot(g.h_n_cm, g.P_c_kPa, mk, color="0.5", mfc="none", ms=5, label=f"Table 5.1, α = {a}°")
        r = self.table.iloc[int(np.argmin(np.abs(self.table["h_E_cm"] - 4.0)))]
        h_a = r.h_E_cm + 1.0
        pts = {"A": (h_a, float(m(self.alpha_open, h_a))), "E": (r.h_E_cm, r.P_ce_kPa), "B": (r.h_B_cm, r.P_ce_kPa)}
        for name, (x, y) in pts.items():
            ax.plot(x, y, "ks", ms=6)
            ax.annotate(name, (x, y), textcoords="offset points", xytext=(6, 6))
        ax.annotate("", xy=pts["B"], xytext=pts["E"], arrowprops={"arrowstyle": "->", "color": "k"})
        ax.set(xlabel="nominal height $h_n$ (cm)", ylabel="cushion pressure $P_c$ (kPa)")
        ax.legend(fontsize=7)
        return ax

    def plot_loss(self, ax=None):
        """The height loss ``h_L = h_E - h_B`` of Eq 6.2 against the equilibrium height (shaded: undefined)."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7, 4.5))
        m = pc_map()
        ax.plot(self.table["h_E_cm"], self.table["h_L_mm"], "o-", color="C0", ms=3)
        ax.axvspan(m.h_n[0], self.h_E_min, color="0.9", label=f"h_B below the table (h_E < {self.h_E_min:.2g} cm)")
        ax.set(xlabel="equilibrium height $h_E$ (cm)", ylabel="height loss $h_L = h_E - h_B$ (mm)",
               xlim=(m.h_n[0], m.h_n[-1]), ylim=(0, None))  # fmt: skip
        ax.legend(fontsize=8)
        return ax


@functools.cache
def height_loss_curve(inputs: Inputs) -> HeightLossCurve:
    """``h_L`` of Eq 6.2 for ``h_E`` on a 0.25 cm grid over Table 5.1's heights, where it is defined."""
    m = pc_map()
    a_open, a_closed = inputs.alpha_open_deg, inputs.alpha_closed_deg
    rows, undefined = [], []
    for h_e in np.arange(m.h_n[0], m.h_n[-1] + 1e-9, 0.25):
        p_ce = float(m(a_open, h_e))
        try:
            h_b = m.height_for(a_closed, p_ce)
        except ValueError:
            undefined.append(h_e)
            continue
        rows.append({"h_E_cm": h_e, "P_ce_kPa": p_ce, "h_B_cm": h_b, "h_L_mm": 10.0 * (h_e - h_b)})
    h_min = max(undefined) + 0.25 if undefined else float(m.h_n[0])
    return HeightLossCurve(pd.DataFrame(rows), a_open, a_closed, h_min)


def h_loss_mm(inputs: Inputs, h_e_cm: float) -> float:
    """``h_L`` (mm) of Eq 6.2 at the equilibrium height ``h_e_cm``."""
    m = pc_map()
    p_ce = float(m(inputs.alpha_open_deg, h_e_cm))
    return 10.0 * (h_e_cm - m.height_for(inputs.alpha_closed_deg, p_ce))


for _h in (2, 4, 6):
    LEDGER.register(f"ch6.eq6_2.h_L.hE+{_h}", lambda inputs, _h=_h: h_loss_mm(inputs, float(_h)))


# --------------------------------------------------------------------------- §6.1.2: the 40 %

#: The closed-loop readings of §6.1.2 (Chapter 7's Fig 7.12 analysis), with their descriptions.
READINGS = {
    "nearest": "acceleration loop nearest Eq 7.12 (lag fitted, in the loop)",
    "pair": "acceleration loop with Eq 7.12's pair exactly (lag fitted, real pole far)",
    "series": "Eq 7.12's poles, series-lag numerator (the Chapter 7 surrogate)",
}


def open_loop() -> control.TransferFunction:
    """Heave acceleration per unit wave acceleration with the loop open: Eq 7.11 (Eq 7.4 numerator)."""
    return heave.wave_acceleration()


def closed_loop_reading(inputs: Inputs, name: str) -> control.TransferFunction:
    """Heave acceleration per unit wave acceleration with the loop closed, reading ``name`` of :data:`READINGS`.

    ``"nearest"`` and ``"pair"`` close :func:`hoverlib.craft.heave.closed_loop` around the flat
    plate with the wave as the disturbance (gain and lag of
    :func:`hoverlib.craft.heave.nearest_structure` / :func:`~hoverlib.craft.heave.pair_only`
    from the lag pole ``lag_pole_rad_s``); ``"series"`` is
    :func:`hoverlib.craft.heave.series_lag_7_12`, ``10/(s+10) (14 s + 380)/(s^2 + 14 s + 380)``,
    in which the wave passes through the actuation lag.
    """
    if name == "series":
        return heave.series_lag_7_12()
    if name in ("nearest", "pair"):
        p = inputs.lag_pole_rad_s
        r = heave.nearest_structure(p) if name == "nearest" else heave.pair_only(p)
        return heave.closed_loop(
            heave.flat_plate_plant(), gain=r.gain, lag_pole=r.lag_pole, disturbance=heave.wave_acceleration()
        )
    raise ValueError(f"reading must be one of {list(READINGS)}, got {name!r}")


@dataclass(frozen=True)
class ReductionCurves:
    """rms reduction of heave acceleration against arm speed, one curve per reading (fractions).

    ``run[name]``: over a run of ``n_waves`` solid waves (:func:`hoverlib.craft.heave.rms_reduction`);
    ``steady[name]``: for endless sinusoidal waves, ``1 - |T_closed(j w_e)| / |T_open(j w_e)|``.
    """

    speeds: np.ndarray
    run: dict[str, np.ndarray]
    steady: dict[str, np.ndarray]
    n_waves: int
    wavelength_ft: float
    arm_speed_ft_s: float
    #: ``((low, high), name)`` of the arm speeds (ft/s) of 30-35 kn under each Froude reading, shaded by :meth:`plot`
    froude_bands: tuple = ()

    def band(self, name: str, level: float = 0.40, steady: bool = False) -> tuple[float, float]:
        """Lowest and highest arm speed of the grid at which reading ``name`` reaches ``level``.

        NaN when it never does (then the page says so); the resolution is the grid step.
        """
        y = (self.steady if steady else self.run)[name]
        ok = self.speeds[y >= level]
        return (float(ok.min()), float(ok.max())) if ok.size else (float("nan"), float("nan"))

    def plot(self, ax=None, level: float = 0.40):
        """Fig 6.4 as a curve over arm speed (the thesis's run is one unknown speed of it).

        Solid markers: the run over ``n_waves`` waves; open markers, dotted: endless waves;
        shaded: the arm speeds of 30-35 kn under each Froude reading.
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7, 4))
        marks = {"nearest": ("-", "o"), "pair": ("--", "s"), "series": ("-.", "^")}
        short = {
            "nearest": "1: nearest loop",
            "pair": "2: loop with Eq 7.12's pair",
            "series": "3: series lag (surrogate)",
        }
        for name in READINGS:
            ls, mk = marks[name]
            (line,) = ax.plot(self.speeds, 100 * self.run[name], ls + mk, ms=3.5, markevery=4, lw=1.4,
                              label=f"{short[name]}, {self.n_waves} waves")  # fmt: skip
            ax.plot(self.speeds, 100 * self.steady[name], ":" + mk, color=line.get_color(), mfc="none", ms=3.5,
                    markevery=(2, 4), lw=1, label="  endless waves")  # fmt: skip
        for (lo, hi), name in self.froude_bands:
            ax.axvspan(lo, hi, color="0.9", zorder=0)
            ax.annotate(name, ((lo + hi) / 2, 0.56), xycoords=("data", "axes fraction"), ha="center", fontsize=8)
        ax.axhline(100 * level, color="k", lw=0.8)
        ax.axhline(0, color="0.6", lw=0.8)
        ax.axvline(self.arm_speed_ft_s, color="0.6", lw=0.8, ls=":")
        ax.set(xlabel=f"arm speed over {self.wavelength_ft:g} ft waves (ft/s)",
               ylabel="rms heave-acceleration reduction (%)", xlim=(self.speeds[0], self.speeds[-1]))  # fmt: skip
        ax.set_ylim(top=130)  # room above the curves for the legend
        ax.legend(fontsize=8, loc="upper left", ncol=2)
        return ax


@functools.cache
def reduction_curves(inputs: Inputs) -> ReductionCurves:
    """:class:`ReductionCurves` on 76 speeds from ``arm_speed_min_ft_s`` to ``arm_speed_max_ft_s``."""
    v = np.linspace(inputs.arm_speed_min_ft_s, inputs.arm_speed_max_ft_s, 76)
    lam, n = inputs.wavelength_ft, inputs.n_waves
    ol = open_loop()
    w = 2 * np.pi * v / lam
    run, steady = {}, {}
    for name in READINGS:
        cl = closed_loop_reading(inputs, name)
        run[name] = heave.rms_reduction(cl, ol, v, wavelength_ft=lam, n_waves=n)
        steady[name] = 1.0 - np.abs(cl(1j * w)) / np.abs(ol(1j * w))
    t = arm_speed.arm_speeds(wavelength_ft=lam)
    lo, hi = (f"V_{k:g}" for k in arm_speed.FULL_SCALE_SPEEDS_KN)
    bands = tuple(((float(t.loc[r, lo]), float(t.loc[r, hi])), {"earth g": "earth g", "hover balance": "3 g field"}[r])
                  for r in FROUDE_READINGS)  # fmt: skip
    return ReductionCurves(v, run, steady, n, lam, inputs.arm_speed_ft_s, bands)


def reduction_table(inputs: Inputs) -> pd.DataFrame:
    """Per reading: the reduction at ``arm_speed_ft_s``, the largest, and where 40 % is reached (page table)."""
    rc = reduction_curves(inputs)
    v0 = inputs.arm_speed_ft_s

    def band(name: str, steady: bool) -> str:
        lo, hi = rc.band(name, steady=steady)
        return "never" if np.isnan(lo) else f"{lo:.0f}-{hi:.0f}"

    rows = []
    for name, desc in READINGS.items():
        rows.append(
            {
                "closed loop": desc,
                f"reduction at {v0:g} ft/s (%)": f"{reduction_at_arm(inputs, name):.0f}",
                "largest (%)": f"{100 * np.max(rc.run[name]):.0f}",
                "40 % reached (ft/s), run": band(name, False),
                "40 % reached (ft/s), endless waves": band(name, True),
            }
        )
    return pd.DataFrame(rows).set_index("closed loop")


@functools.cache
def height_loss_ratio(inputs: Inputs) -> dict[str, np.ndarray]:
    """Mean height loss with the loop closed over that with it open, on the speeds of :func:`reduction_curves`.

    First-harmonic estimate (:func:`hoverlib.craft.heave.height_loss_harmonic`, within about 1 %
    of the exact integration, which the Chapter 7 page checks) with
    ``C_rise / C_drop = c_rise_over_c_drop`` about Eq 7.11's mean damping
    (:func:`hoverlib.craft.heave.damping_pair`), for the two physical loops (``"nearest"``,
    ``"pair"``); the series reading is not a loop.
    """
    v = reduction_curves(inputs).speeds
    w = 2 * np.pi * v / inputs.wavelength_ft
    cr, cd = heave.damping_pair(inputs.c_rise_over_c_drop)
    wn = heave.WN_7_11
    base = heave.height_loss_harmonic(w, wn=wn, c_rise=cr, c_drop=cd)
    out = {}
    p = inputs.lag_pole_rad_s
    for name, r in (("nearest", heave.nearest_structure(p)), ("pair", heave.pair_only(p))):
        out[name] = heave.height_loss_harmonic(w, wn=wn, c_rise=cr, c_drop=cd, gain=r.gain, lag_pole=r.lag_pole) / base
    return out


@dataclass(frozen=True)
class LossRatios:
    """Mean height loss with the loop closed over that with it open, against arm speed (:func:`loss_ratios`)."""

    speeds: np.ndarray
    ratio: dict[str, np.ndarray]
    c_rise_over_c_drop: float
    wavelength_ft: float

    def plot(self, ax=None):
        """The ratio of each physical loop against the arm speed, with 1 (no change) marked."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7, 3.6))
        for (name, ratio), style in zip(self.ratio.items(), ["-o", "--s"], strict=True):
            ax.plot(self.speeds, ratio, style, ms=3.5, markevery=4, label=READINGS[name])
        ax.axhline(1.0, color="0.6", lw=0.8)
        ax.set(xlabel=f"arm speed over {self.wavelength_ft:g} ft waves (ft/s)", ylabel="height loss, on / off")
        ax.legend(fontsize=8)
        return ax


def loss_ratios(inputs: Inputs) -> LossRatios:
    """:func:`height_loss_ratio` with its speeds, drawable (:meth:`LossRatios.plot`)."""
    return LossRatios(reduction_curves(inputs).speeds, height_loss_ratio(inputs), inputs.c_rise_over_c_drop,
                      inputs.wavelength_ft)  # fmt: skip


#: the two Froude readings of the arm speed (rows of :func:`hoverlib.craft.arm_speed.arm_speeds`), as named here
FROUDE_READINGS = {"earth g": "earth gravity", "hover balance": "the arm's field (hover balance)"}


def reduction_over(inputs: Inputs, name: str, speeds_ft_s: object) -> np.ndarray:
    """rms reduction (fraction) of reading ``name`` over runs of ``n_waves`` waves at each of ``speeds_ft_s``."""
    return heave.rms_reduction(closed_loop_reading(inputs, name), open_loop(), np.asarray(speeds_ft_s, dtype=float),
                               wavelength_ft=inputs.wavelength_ft, n_waves=inputs.n_waves)  # fmt: skip


def _field_speeds(inputs: Inputs, reading: str, n: int = 9) -> np.ndarray:
    t = arm_speed.arm_speeds(wavelength_ft=inputs.wavelength_ft)
    lo, hi = (f"V_{v:g}" for v in arm_speed.FULL_SCALE_SPEEDS_KN)
    return np.linspace(float(t.loc[reading, lo]), float(t.loc[reading, hi]), n)


def reduction_in_field(inputs: Inputs, name: str) -> float:
    """Largest rms reduction (%) of reading ``name`` at the arm speeds of 30-35 kn in the hover-balance field.

    The arm's field from the hover balance (:func:`hoverlib.craft.arm_speed.hover_balance_field`,
    about 3 g) maps the assumed full-scale 30-35 kn to 39-45 ft/s; "up to" reads as the
    largest reduction over that band.
    """
    return 100.0 * float(np.max(reduction_over(inputs, name, _field_speeds(inputs, "hover balance"))))


@functools.cache
def scaling_table(inputs: Inputs) -> report.WideTable:
    """Per Froude reading of the arm speed: the speeds, each reading's rms reduction, the height-loss ratio.

    Rows: earth gravity and the hover-balance field; columns: the arm speeds of 30-35 kn
    (ft/s), the rms reduction (%) of each closed-loop reading over that band, and the mean
    height loss on over off of the nearest loop (first harmonic, :func:`height_loss_ratio`'s
    model).
    """
    cr, cd = heave.damping_pair(inputs.c_rise_over_c_drop)
    near = heave.nearest_structure(inputs.lag_pole_rad_s)
    short = {"nearest": "1: nearest loop", "pair": "2: Eq 7.12's pair", "series": "3: series lag"}
    rows = []
    for reading, label in FROUDE_READINGS.items():
        v = _field_speeds(inputs, reading)
        row = {"Froude scaling": label, "arm speed (ft/s)": f"{v[0]:.0f}-{v[-1]:.0f}"}
        for name in READINGS:
            r = 100 * reduction_over(inputs, name, v)
            row[f"reduction, {short[name]} (%)"] = f"{int(round(r.min()))} to {int(round(r.max()))}"
        w = 2 * np.pi * v / inputs.wavelength_ft
        base = heave.height_loss_harmonic(w, wn=heave.WN_7_11, c_rise=cr, c_drop=cd)
        loop = heave.height_loss_harmonic(w, wn=heave.WN_7_11, c_rise=cr, c_drop=cd, gain=near.gain,
                                          lag_pole=near.lag_pole) / base  # fmt: skip
        row["height loss on / off, 1"] = f"{loop.min():.2f}-{loop.max():.2f}"
        rows.append(row)
    df = pd.DataFrame(rows).set_index("Froude scaling")
    cols = list(df.columns)
    return report.wide_table(df, groups=[cols[:3], cols[3:]])


def wave_responses(inputs: Inputs, speed_ft_s: float | None = None) -> pd.DataFrame:
    """Fig 6.3's traces simulated: the run over the 10 ft waves with the control off and on.

    Heave height and acceleration of the open loop (Eq 7.11) and of each closed-loop
    reading of :data:`READINGS`, driven by one :func:`hoverlib.craft.heave.wave_run` at
    ``speed_ft_s`` (default ``arm_speed_ft_s``). Each system maps wave to heave (height
    per wave height and acceleration per wave acceleration are the same transfer
    function), so the height trace is the response to ``h_w`` and the acceleration
    trace the response to ``h_w''``. Units: wave heights (unit crest-to-trough
    height) and seconds. Columns ``wave``, ``off h``, ``off h''``, ``<reading> h``, ``<reading> h''``;
    index ``t`` (s), the craft on the waves from ``attrs["t_start"]`` to ``attrs["t_end"]``.

    Raises
    ------
    ValueError
        as :func:`hoverlib.craft.heave.wave_run` (a non-positive speed).
    """
    v = inputs.arm_speed_ft_s if speed_ft_s is None else float(speed_ft_s)
    lam, n = inputs.wavelength_ft, inputs.n_waves
    systems = {"off": open_loop(), **{name: closed_loop_reading(inputs, name) for name in READINGS}}
    cols: dict[str, np.ndarray] = {}
    for name, sys in systems.items():
        t, ddh, w = heave.wave_run(sys, v, wavelength_ft=lam, n_waves=n)
        cols.setdefault("wave", w.h)
        cols[f"{name} h"] = lti.simulate(sys, t, w.h)
        cols[f"{name} h''"] = ddh
    out = pd.DataFrame(cols, index=pd.Index(t, name="t"))
    out.attrs.update(t_start=w.t_start, t_end=w.t_end, speed_ft_s=v)
    return out


@dataclass(frozen=True)
class WaveRuns:
    """Fig 6.3 rebuilt: the traces of :func:`wave_responses` (``runs``) at each arm speed of ``speeds`` (ft/s)."""

    speeds: tuple[float, ...]
    runs: tuple[pd.DataFrame, ...]

    def plot(self):  # noqa: ANN201 (matplotlib)
        """Height (top) and acceleration (bottom), control off and on, one column per speed; returns the axes.

        Readings 1 (nearest loop) and 3 (series lag) are drawn; reading 2 lies close to 1.
        """
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(2, len(self.speeds), figsize=(3.5 * len(self.speeds), 5.6), sharex="col",
                                 squeeze=False)  # fmt: skip
        styles = {"off": ("k", "-", "control off (Eq 7.11)"), "nearest": ("C0", "--", "on: 1, nearest loop"),
                  "series": ("C3", "-.", "on: 3, series lag")}  # fmt: skip
        for j, (v, r) in enumerate(zip(self.speeds, self.runs, strict=True)):
            t = r.index.to_numpy()
            axes[0, j].plot(t, r["wave"], color="0.7", lw=2.5, label="wave $h_w$")
            for name, (c, ls, label) in styles.items():
                axes[0, j].plot(t, r[f"{name} h"], color=c, ls=ls, lw=1.2, label=label)
                axes[1, j].plot(t, r[f"{name} h''"], color=c, ls=ls, lw=1.2, label=label)
            for a in axes[:, j]:
                a.axvspan(r.attrs["t_start"], r.attrs["t_end"], color="0.93", zorder=0)
            axes[0, j].set_title(f"{v:.0f} ft/s", fontsize=10)
            axes[1, j].set_xlabel("time (s)")
        axes[0, 0].set_ylabel("heave height / wave height")
        axes[1, 0].set_ylabel("heave acceleration\n(wave heights / s²)")
        fig.tight_layout(rect=(0, 0.09, 1, 1))
        handles, labels = axes[0, 0].get_legend_handles_labels()
        fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=2)
        return axes


def wave_runs(inputs: Inputs, speeds_ft_s: tuple[float, ...] | None = None) -> WaveRuns:
    """:func:`wave_responses` at each of ``speeds_ft_s`` (Fig 6.3; :meth:`WaveRuns.plot` draws it).

    Default speeds: ``arm_speed_ft_s`` and the speed of the largest reduction of the
    nearest loop (:func:`reduction_curves`).
    """
    if speeds_ft_s is None:
        rc = reduction_curves(inputs)
        speeds_ft_s = (inputs.arm_speed_ft_s, float(rc.speeds[np.argmax(rc.run["nearest"])]))
    return WaveRuns(tuple(float(v) for v in speeds_ft_s), tuple(wave_responses(inputs, v) for v in speeds_ft_s))


def reduction_at_arm(inputs: Inputs, name: str) -> float:
    """rms reduction (%) of reading ``name`` over the run at ``arm_speed_ft_s``."""
    lam, n = inputs.wavelength_ft, inputs.n_waves
    return 100.0 * float(
        heave.rms_reduction(
            closed_loop_reading(inputs, name), open_loop(), inputs.arm_speed_ft_s, wavelength_ft=lam, n_waves=n
        )[0]  # fmt: skip
    )


for _name in READINGS:
    LEDGER.register(f"ch6.fig6_4.reduction.{_name}", lambda inputs, _name=_name: reduction_at_arm(inputs, _name))
    LEDGER.register(f"ch6.fig6_4.max.{_name}",
                    lambda inputs, _name=_name: 100.0 * float(np.max(reduction_curves(inputs).run[_name])))  # fmt: skip
LEDGER.register("ch6.fig6_4.band40_low.nearest", lambda inputs: reduction_curves(inputs).band("nearest")[0])
LEDGER.register("ch6.fig6_4.band40_high.nearest", lambda inputs: reduction_curves(inputs).band("nearest")[1])
LEDGER.register("ch6.fig6_4.band40_low.series", lambda inputs: reduction_curves(inputs).band("series")[0])
for _name in ("nearest", "pair"):
    LEDGER.register(f"ch6.fig6_4.reduction_field.{_name}", lambda inputs, n=_name: reduction_in_field(inputs, n))


# --------------------------------------------------------------------------- §6.1.3: drag, Eqs 6.3-6.5


def aero_drag(
    weight_n: float, c_dc: float, s_f_m2: float, a_e_m2: float, froude: float, p_c_pa: float, length_m: float,
    *, rho: float | None = None, g: float | None = None,
) -> float:  # fmt: skip
    """Aerodynamic profile drag, Eqs 6.4-6.5: ``D_aero = W C_DC (S_F / A_e) K``, ``K = (rho g/2) Fr^2 / (P_c/L)``.

    SI units (N, m^2, Pa, m); ``rho`` and ``g`` default to ``data/constants.csv``
    (not stated in the thesis). ``K`` is dimensionless: with ``Fr = V / sqrt(g L)`` it is
    ``rho V^2 / (2 P_c)``, the dynamic pressure over the cushion pressure.
    """
    rho = constants.get("rho_air_kg_m3") if rho is None else rho
    g = constants.get("g_m_s2") if g is None else g
    vals = {"weight_n": weight_n, "c_dc": c_dc, "s_f_m2": s_f_m2, "a_e_m2": a_e_m2, "froude": froude,
            "p_c_pa": p_c_pa, "length_m": length_m, "rho": rho, "g": g}  # fmt: skip
    bad = [k for k, x in vals.items() if not (np.isfinite(x) and x > 0)]
    if bad:
        raise ValueError(f"Eqs 6.4-6.5 need positive finite inputs; bad: {', '.join(f'{k}={vals[k]!r}' for k in bad)}")
    k = 0.5 * rho * g * froude**2 / (p_c_pa / length_m)
    return weight_n * c_dc * (s_f_m2 / a_e_m2) * k


def pc_ratio_for_drag_reduction(reduction_pct: float) -> float:
    """``P_c(on) / P_c(off)`` that gives ``reduction_pct`` of D_aero at fixed W and Fr: ``1 / (1 - r)``.

    Reading (a) of Eqs 6.4-6.5: the weight held fixed and ``P_c`` free, so ``D_aero`` is
    proportional to ``1 / P_c``. The page's reduction is the ``drag_reduction_pct`` input
    (22.4 %, §6.1.3).
    """
    r = reduction_pct
    if not (np.isfinite(r) and 0 <= r < 100):
        raise ValueError(f"reduction must be in [0, 100) %, got {r!r}")
    base = dict(c_dc=1.0, s_f_m2=1.0, a_e_m2=1.0, froude=1.0, length_m=1.0, weight_n=1.0)
    d_off = aero_drag(p_c_pa=1.0, **base)
    # D_aero(P_c) = d_off / P_c: solve d_off / x = (1 - r) d_off
    return float(d_off / ((1 - r / 100.0) * d_off))


def drag_reduction_at_equilibrium(pc_ratio: float) -> float:
    """D_aero reduction (%) when ``P_c`` changes by ``pc_ratio`` with the weight carried: ``W = P_c A_e``.

    Reading (b): in the steady state the cushion carries the craft (§5.1.4), so ``W`` and
    ``P_c`` change together and ``D_aero = C_DC S_F rho V^2 / 2`` at constant Fr, whatever
    ``P_c`` is: the reduction is zero. The page's ratio is that of reading (a),
    :func:`pc_ratio_for_drag_reduction`.
    """
    ratio = pc_ratio
    a_e, length, fr = constants.get("cushion_area_m2"), constants.get("cushion_length_m"), 1.0
    p_off = 1000.0
    d = [aero_drag(p * a_e, 1.0, 1.0, a_e, fr, p, length) for p in (p_off, ratio * p_off)]
    return float(100.0 * (1.0 - d[1] / d[0]))


LEDGER.register("ch6.eq6_5.pc_ratio", lambda inputs: pc_ratio_for_drag_reduction(inputs.drag_reduction_pct))
LEDGER.register(
    "ch6.eq6_4.drag_reduction",
    lambda inputs: drag_reduction_at_equilibrium(pc_ratio_for_drag_reduction(inputs.drag_reduction_pct)),
)


# --------------------------------------------------------------------------- the page's claims and key results

CLAIMS: tuple[Claim, ...] = (
    Claim(
        "with the cushion-pressure loop alone the blade angle moves from 12 to 7 degrees and the craft settles "
        "lower, h_L = h_E - h_B, because P_c = f(alpha, h) (§6.1.1, Eqs 6.1-6.2, Fig 6.2)",
        rows=("ch6.eq6_2.h_L.hE+2", "ch6.eq6_2.h_L.hE+4", "ch6.eq6_2.h_L.hE+6"),
        why="Table 5.1 gives a loss of 2.5-25 mm at the same pressure, the order of the hover gap; the thesis "
        "prints neither h_E nor h_L",
        section="ch6-inner-loop",
    ),
    Claim(
        "with the acceleration loop the heave acceleration over the 10 ft waves falls by up to 40 % rms "
        "(§6.1.2, Figs 6.3-6.4)",
        rows=("ch6.fig6_4.reduction.nearest", "ch6.fig6_4.reduction.pair", "ch6.fig6_4.reduction.series",
              "ch6.fig6_4.reduction_field.nearest", "ch6.fig6_4.reduction_field.pair"),  # fmt: skip
        why="the arm speed is not printed: the loops of Fig 7.10 give 40-50 % at the 39-45 ft/s of the arm's "
        "field, -11 to 7 % at the earth-gravity 22-26 ft/s; only the series reading, no loop, gives 40 % there",
        errata="errata-ch6-forty-percent",
    ),
    Claim(
        "the mean level of heave height dropped with the control on, possibly through a non-linear damping "
        "(§6.1.2)",
        verdict="rebuilt only",
        why="the damping of Eqs 7.6-7.8 deepens the loss where the loops hardly attenuate (below 33-35 ft/s) and "
        "reduces it where they reach 40 %: no speed gives both with a loop",
        section="ch6-mean-height",
    ),
    Claim(
        "D_aero depends on P_c, so at a constant Froude number the drag with the control on and off can be "
        "compared; the control cuts the drag by 22.4 % (§6.1.3, Eqs 6.4-6.5, Fig 6.6)",
        rows=("ch6.eq6_5.pc_ratio", "ch6.eq6_4.drag_reduction"),
        why="with the cushion carrying the craft (W = P_c A_e), D_aero is the profile drag and does not depend "
        "on P_c: Eqs 6.4-6.5 explain none of the 22.4 %",
        errata="errata-ch6-drag",
    ),
)

#: the rows of the page's "Key results" box
KEY_ROWS: tuple[str, ...] = (
    "ch6.eq6_2.h_L.hE+4",
    "ch6.fig6_4.reduction.nearest",
    "ch6.fig6_4.reduction.series",
    "ch6.fig6_4.reduction_field.nearest",
    "ch6.fig6_4.band40_low.nearest",
    "ch6.eq6_4.drag_reduction",
)

#: the few rows each section of the page compares
SECTION_ROWS: dict[str, tuple[str, ...]] = {
    "h_L": ("ch6.eq6_2.h_L.hE+2", "ch6.eq6_2.h_L.hE+4", "ch6.eq6_2.h_L.hE+6"),
    "forty": ("ch6.fig6_4.reduction.nearest", "ch6.fig6_4.reduction.pair", "ch6.fig6_4.reduction.series",
              "ch6.fig6_4.max.nearest", "ch6.fig6_4.band40_low.nearest", "ch6.fig6_4.band40_high.nearest"),
    "drag": ("ch6.eq6_5.pc_ratio", "ch6.eq6_4.drag_reduction"),
}  # fmt: skip
