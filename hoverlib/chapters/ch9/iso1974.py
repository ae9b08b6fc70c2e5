"""Chapter 9, the Not-to-Exceed criterion (§9.1.2): Fig 9.1 rebuilt against ISO 2631 (1974).

The heave acceleration of both cases (:data:`hoverlib.chapters.ch9.common.CASES`) over
the train of 10 ft solid waves (:func:`wave_run`), its one-third-octave rms spectra at
model scale and Froude-scaled to full scale (:func:`fig_9_1`), and the exposure each
allows under the 1974 fatigue-decreased proficiency boundary (:func:`allowable_exposures`,
ledger rows ``ch9.fig9_1.exposure.model.*``).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from hoverlib import lti, ride
from hoverlib.chapters.ch9.common import CASES, LEDGER, Inputs, model, scaling
from hoverlib.craft import heave
from hoverlib.ledger.report import fmt_sig
from hoverlib.thesis import constants

__all__ = [
    "WaveRun",
    "wave_run",
    "Fig91",
    "fig_9_1",
    "allowable_exposures",
    "levels_used",
    "levels_table",
    "exposure_table",
]


@dataclass(frozen=True)
class WaveRun:
    """Heave acceleration of one case over the train of 10 ft solid waves (model scale).

    ``t`` (s), ``a`` (m/s^2, in the arm's field), the passage window
    ``[t_on, t_off]`` over which the rms spectra are taken, and the wave train.
    """

    case: str
    t: np.ndarray
    a: np.ndarray
    t_on: float
    t_off: float
    wave: heave.WaveTrain = field(repr=False)

    def window(self) -> tuple[np.ndarray, np.ndarray]:
        """``(t, a)`` during the passage over the waves."""
        sel = (self.t >= self.t_on) & (self.t < self.t_off)
        return self.t[sel], self.a[sel]


_DT = 1e-3  # model-scale sampling (s): 1 kHz keeps the 80 Hz band well below Nyquist
_LEAD_S = 0.5


@functools.cache
def wave_run(inputs: Inputs, case: str) -> WaveRun:
    """Simulate ``case`` over ``n_waves_10ft`` solid (1 - cos) 10 ft waves of height ``wave_height_cm``.

    The Chapter 6/7 wave input (:func:`hoverlib.craft.heave.wave_train`) at the arm
    speed :data:`hoverlib.craft.heave.ARM_SPEED_FT_S`; the acceleration is the model's
    response to the wave acceleration ``h_w''`` (Eq 7.5 written for ``h''``),
    through :func:`hoverlib.lti.simulate` (exact for an input linear between the
    1 ms samples). The thesis prints neither the wave height nor the number of
    waves: both are parameters.
    """
    height_ft = inputs.wave_height_cm / 100.0 / heave.FT_M
    n = inputs.n_waves_10ft
    speed = heave.ARM_SPEED_FT_S
    wavelength = constants.get("wave_length_long_ft")
    dur = _LEAD_S + n * wavelength / speed + 1.0
    t = np.arange(0.0, dur, _DT)
    w = heave.wave_train(t, wavelength, n, speed_ft_s=speed, t_start=_LEAD_S, height=height_ft)
    a_ft = lti.simulate(model(case), t, w.ddh, "foh")
    return WaveRun(case, t, a_ft * heave.FT_M, w.t_start, w.t_end, w)


_F_MODEL = (0.1, 80.0)  # one-third-octave range of the spectra at model scale (Hz)
# frequency bins per one-third octave at the narrowest (0.1 Hz) band; the energy spectrum of a record
# of about 1 s varies on a scale of 1 Hz, so 10 bins resolve it
_BINS = 10


@dataclass(frozen=True)
class Fig91:
    """Fig 9.1 rebuilt: one-third-octave rms spectra of the heave acceleration, off and on, against ISO 2631:1974.

    ``model[case]`` and ``full[case]`` are :class:`hoverlib.ride.ThirdOctaveSpectrum`
    at model scale (in the arm's field) and at full scale (Froude-scaled by
    ``scaling``).
    """

    model: dict[str, ride.ThirdOctaveSpectrum]
    full: dict[str, ride.ThirdOctaveSpectrum]
    scaling: ride.FroudeScaling
    exposure_h: float

    def plot(self, view: str = "full", ax=None):  # noqa: ANN001, ANN201 (matplotlib)
        """Draw the spectra of ``view`` ("model" or "full") on the ISO 2631:1974 chart; returns the axes."""
        import matplotlib.pyplot as plt

        if view not in ("model", "full"):
            raise ValueError(f"view must be 'model' or 'full', got {view!r}")
        ax = plt.gca() if ax is None else ax
        spectra = self.model if view == "model" else self.full
        f_iso = np.geomspace(*ride.F_RANGE_1974_HZ, 200)
        for k, (label, h) in enumerate([("24 h", 24), ("8 h", 8), ("2.5 h", 2.5), ("1 h", 1),
                                        ("16 min", 16 / 60), ("1 min", 1 / 60)]):
            a = ride.iso2631_1974_fdp(f_iso, h)
            ax.loglog(f_iso, a, color="0.45", ls="-" if k % 2 else "--", lw=1,
                      label="ISO 2631:1974 FDP boundary (labelled by exposure)" if k == 0 else None)
            ax.text(f_iso[-1] * 1.05, a[-1], label, fontsize=7, va="center", color="0.3")
        ax.loglog(f_iso, ride.iso2631_1974_reduced_comfort(f_iso, self.exposure_h), color="0.7", lw=2,
                  label=f"reduced comfort boundary, {self.exposure_h:g} h")
        for (case, spec), mk, col in zip(spectra.items(), ("o", "s"), ("C3", "C0"), strict=True):
            spec.plot(ax, marker=mk, color=col, lw=1.5, label=case)
        ax.axvspan(spectra[CASES[0]].f_hz.min() / 1.2, ride.F_RANGE_1974_HZ[0], color="0.92", zorder=0)
        ax.text(0.02, 0.97, "below 1 Hz the 1974 curves\ndo not apply (see W_f)", transform=ax.transAxes,
                va="top", fontsize=8)
        scale = "model scale, in the arm's field" if view == "model" else "full scale (Froude, 0.19)"
        ax.set(xlabel="one-third-octave centre frequency (Hz)", ylabel="rms acceleration a_z (m/s²)",
               title=f"heave acceleration over the 10 ft waves, {scale}")
        ax.set_xlim(right=200)
        ax.legend(fontsize=7, loc="lower left")
        return ax


@functools.cache
def fig_9_1(inputs: Inputs) -> Fig91:
    """The spectra of Fig 9.1 for both cases, at model and full scale (rms over the passage)."""
    sc = scaling(inputs)
    model_s, full_s = {}, {}
    for case in CASES:
        t, a = wave_run(inputs, case).window()
        model_s[case] = ride.third_octave_spectrum(
            t, a, f_min_hz=_F_MODEL[0], f_max_hz=_F_MODEL[1], resolution=_BINS, label=case
        )
        t_full, a_full = t * sc.time, a * sc.acceleration
        f_hi = min(_F_MODEL[1], 0.45 / (_DT * sc.time) / 10 ** (1 / 20))
        full_s[case] = ride.third_octave_spectrum(
            t_full, a_full, f_min_hz=_F_MODEL[0], f_max_hz=f_hi, resolution=_BINS, label=case
        )
    return Fig91(model_s, full_s, sc, inputs.exposure_h)


def _check_word(public_check: str) -> str:
    """``"unverified"``, or the document that states a level (its first words), from ``public_check``."""
    if public_check.strip() == "unverified":
        return "unverified"
    doc = "RAE TR 76011" if "RAE TR 76011" in public_check else public_check.split(":")[0]
    return f"{doc}, to two figures" if "two figures" in public_check else doc


def levels_table() -> pd.DataFrame:
    """The nine tabulated 1974 levels (4-8 Hz, m/s^2 rms) by exposure, with the document that checks each.

    Column "checked by": the document whose text states the level, or "unverified"
    (``public_check`` of ``data/iso2631_1974_fdp_levels.csv``; the searches are in ``data/README.md``).
    """
    levels = ride.load_iso2631_1974_levels()
    return pd.DataFrame({
        "exposure": levels["exposure"],
        "level, 4-8 Hz (m/s²)": [f"{x:g}" for x in levels["a_flat_m_s2"]],
        "checked by": [_check_word(c) for c in levels["public_check"]],
    }).set_index("exposure")  # fmt: skip


def levels_used(hours: float) -> str:
    """The tabulated 1974 levels an allowed exposure of ``hours`` rests on, with what checks each.

    The exposure is interpolated log-log between the two tabulated exposure times
    around it (:func:`hoverlib.ride.allowable_exposure_1974`); an exposure beyond the
    table rests on its end. Each level is named with its ``public_check``: the
    document that states it, or "unverified" (``data/README.md``).
    """
    levels = ride.load_iso2631_1974_levels().sort_values("exposure_h")
    t = levels["exposure_h"].to_numpy()
    if not np.isfinite(hours) or hours >= t[-1]:
        idx = [len(t) - 1]
    elif hours <= t[0]:
        idx = [0]
    else:
        j = int(np.searchsorted(t, hours))
        idx = [j] if np.isclose(t[j], hours) else [j - 1, j]
    return ", ".join(
        f"{levels['exposure'].iloc[i]} ({_check_word(levels['public_check'].iloc[i])})" for i in idx
    )


@functools.cache
def allowable_exposures(inputs: Inputs) -> pd.DataFrame:
    """Allowed exposure under the 1974 FDP boundary, off and on, for both views (bands below 1 Hz listed, not used).

    The column "rests on levels" names the tabulated levels each exposure is
    interpolated from, with the document that checks each (:func:`levels_used`).
    """
    fig = fig_9_1(inputs)
    rows = []
    for view, spectra in (("model scale", fig.model), ("full scale", fig.full)):
        for case, spec in spectra.items():
            res = ride.allowable_exposure_1974(spec.f_hz, spec.rms, outside="report")
            low = spec.f_hz < ride.F_RANGE_1974_HZ[0]
            share = float(np.sum(spec.rms[low] ** 2) / np.sum(spec.rms**2))
            rows.append({
                "view": view,
                "case": case,
                "allowed exposure (FDP)": str(res),
                "rests on levels": levels_used(math.inf if res.above_range else res.hours),
                "hours": res.hours,
                "limiting band (Hz)": res.limiting_f_hz,
                "mean square below 1 Hz (not assessed)": f"{100 * share:.0f} %",
                "_result": res,
            })
    return pd.DataFrame(rows)


def exposure_table(inputs: Inputs) -> pd.DataFrame:
    """:func:`allowable_exposures` for the page: by view and case, the limiting band to two figures (Hz)."""
    t = allowable_exposures(inputs).drop(columns=["_result", "hours"]).set_index(["view", "case"])
    t["limiting band (Hz)"] = [fmt_sig(x, 2) for x in t["limiting band (Hz)"]]
    return t


def _exposure(inputs: Inputs, view: str, case: str) -> float:
    t = allowable_exposures(inputs)
    res = t[(t.view == view) & (t.case == case)]["_result"].iloc[0]
    if res.below_range or res.above_range:
        raise ValueError(f"{view}, {case}: the allowed exposure is {res}, outside the 1974 range")
    return float(res.hours)


LEDGER.register("ch9.fig9_1.exposure.model.off", lambda inputs: _exposure(inputs, "model scale", CASES[0]))
LEDGER.register("ch9.fig9_1.exposure.model.on", lambda inputs: _exposure(inputs, "model scale", CASES[1]))
