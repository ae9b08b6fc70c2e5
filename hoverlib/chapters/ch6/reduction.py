"""§6.1.2 (Figs 6.3-6.4): the "up to 40 % rms" reduction of the heave acceleration, at both Froude scalings."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import control
import numpy as np
import pandas as pd

from hoverlib import lti
from hoverlib.chapters.ch6.inputs import LEDGER, Inputs
from hoverlib.craft import arm_speed, heave
from hoverlib.ledger import report

__all__ = [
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
]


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
