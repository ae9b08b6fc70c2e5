"""What the Chapter 9 rebuild modules share: the two heave models, the Froude scaling, the full-scale sea.

The Chapter 9 rows are rebuilt by :mod:`hoverlib.chapters.ch9.iso1974` (the 1974
criteria and Fig 9.1), :mod:`hoverlib.chapters.ch9.ride_index` (Eqs 9.1-9.3: the transfer
chain, the ride discomfort index and Chapter 8's designs on the craft),
:mod:`hoverlib.chapters.ch9.iso1997` (the ISO 2631-1:1997 re-assessment) and
:mod:`hoverlib.chapters.ch9.fan` (§9.2.1, the fan as control input);
:mod:`hoverlib.chapters.ch9` gathers them for the page. This module holds what they
share: the cases and models, the model-to-full-scale scaling (and its two ledger
rows), the full-scale sea of Eq 8.15 and the transmissibility of a heave model, and the
page's table formatter.

The page's inputs are :class:`Inputs` (declared in ``data/parameters.csv`` for the
notebook ``ch09_system_synthesis``, Chapter 8's design problem among them: its own
``beaufort``, ``noise_power``, ``plant_model`` and ``lam_design``); every function that
depends on one takes them as its first argument and is cached on them. Constants that
are no parameter of the page are :func:`hoverlib.thesis.constants.get`.

Models used (and where they come from)
--------------------------------------
* Control off: the flat-plate heave model, Eq 7.11 with the numerator of the
  linear Eq 7.4 (:func:`hoverlib.craft.heave.flat_plate_heave`).
* Control on: Eq 7.12 read as the Chapter 7 surrogate reads it, the series
  ``10/(s+10) (14 s + 380)/(s^2 + 14 s + 380)``, built by the book's one loop
  builder :func:`hoverlib.craft.heave.closed_loop` (gain 0, the lag outside the loop
  around ``flat_plate_heave(QUADRATIC_7_12)``; see its Notes).
* Sea: the Pierson-Moskowitz spectrum of Eq 8.15 as printed,
  :func:`hoverlib.craft.sea.pierson_moskowitz`, at the wave heights of Table 8.1.
  ``A = 4.894`` is ``2 pi x 0.0081 g^2``: with ``omega`` in rad/s the spectrum
  is a density *per hertz*, m^2/Hz, and its significant wave height
  ``4 sqrt(m0)`` equals ``h_w`` (the convention settled in :mod:`hoverlib.craft.sea`;
  :func:`sea_psd_hz`).
* Optimal designs: Chapter 8's Wiener and LQG designs on the craft
  (:class:`hoverlib.craft.design_problem.DesignProblem`), in
  :mod:`hoverlib.chapters.ch9.ride_index`.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import ClassVar

import control
import numpy as np
import pandas as pd

from hoverlib import ride
from hoverlib.craft import heave, sea
from hoverlib.ledger import Chapter
from hoverlib.ledger.report import fmt_sig
from hoverlib.thesis import constants, data, models
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = [
    "Inputs",
    "LEDGER",
    "compare",
    "CASES",
    "open_loop",
    "closed_loop",
    "model",
    "scaling",
    "sea_psd_hz",
    "sea_frequency_grid",
    "significant_height",
    "cushion_average",
    "transmissibility",
    "full_scale_transmissibility",
    "beaufort_rows",
    "page_table",
]


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Chapter 9 page's inputs (``data/parameters.csv``, notebook ``ch09_system_synthesis``)."""

    NOTEBOOK: ClassVar[str] = "ch09_system_synthesis"
    exposure_h: float
    wave_height_cm: float
    n_waves_10ft: int
    cushion_pressure_op_kpa: float
    f_t_hz: float
    beaufort_example: int
    fan_alpha_op_deg: float
    fan_delta_alpha_deg: float
    fan_h_n_cm: float
    fan_gap_cm: float
    nu_air_m2_s: float
    cushion_averaging: bool
    beaufort: int
    noise_power: float
    lam_design: float
    plant_model: str


LEDGER = Chapter("ch9", Inputs)
compare = LEDGER.compare

#: The two cases the thesis compares (Figs 6.4, 9.1): system off and on.
CASES = ("control off (Eq 7.11)", "control on (Eq 7.12)")


# --------------------------------------------------------------------------- models


def open_loop() -> control.TransferFunction:
    """Control off: flat-plate heave ``h/h_w``, Eq 7.11 (``s^2 + 10.92 s + 676``), unit static gain."""
    return heave.flat_plate_heave()


def closed_loop() -> control.TransferFunction:
    """Control on: Eq 7.12's ``(s+10)(s^2+14s+380)``, series lag times the flat-plate quadratic.

    ``heave.closed_loop(flat_plate_heave(QUADRATIC_7_12), gain=0, lag_pole=10, lag_in_loop=False)``,
    the reading of Eq 7.12 the Chapter 7 surrogate of Fig 7.11 simulates; unit static gain.
    """
    return heave.closed_loop(
        heave.flat_plate_heave(heave.QUADRATIC_7_12), gain=0.0, lag_pole=heave.LAG_7_12, lag_in_loop=False
    )


def model(case: str) -> control.TransferFunction:
    """The heave model ``h/h_w`` of ``case`` (one of :data:`CASES`)."""
    if case == CASES[0]:
        return open_loop()
    if case == CASES[1]:
        return closed_loop()
    raise ValueError(f"unknown case {case!r}; use one of {CASES}")


@functools.cache
def scaling(inputs: Inputs) -> ride.FroudeScaling:
    """Model-to-full-scale Froude scaling at the thesis's 0.19, in the arm's field from the hover balance.

    ``g_model = P_c A_e / m`` with the operating cushion pressure (parameter
    ``cushion_pressure_op_kpa``, the 2.0 kPa mean chamber pressure of the
    cushion pressure simulator, §4.4.2), the cushion area 1.039 m^2 and the
    total craft mass 69.4 kg (§4.1): about 3 g.
    """
    return ride.FroudeScaling.from_lift_balance(
        constants.get("model_scale"),
        inputs.cushion_pressure_op_kpa,
        constants.get("cushion_area_m2"),
        constants.get("mass_total_kg"),
        constants.get("g_m_s2"),
    )


# --------------------------------------------------------------------------- sea spectra, D_i


def _frequencies(f_hz: object) -> np.ndarray:
    """``f_hz`` as a float array, non-empty, finite and positive (Hz), or a ``ValueError`` naming it."""
    f = np.asarray(f_hz, dtype=float)
    if f.size == 0:
        raise ValueError("f_hz is empty: give at least one frequency (Hz)")
    if not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise ValueError("f_hz must be finite and positive")
    return f


def sea_psd_hz(f_hz: object, h_w_m: float) -> np.ndarray:
    """Eq 8.15 (:func:`hoverlib.craft.sea.pierson_moskowitz`) at ``omega = 2 pi f``, in m^2/Hz.

    With ``A = 4.894 = 2 pi (0.0081 g^2)`` the printed spectrum is the
    Pierson-Moskowitz density per hertz: ``integral s df = A/(8 pi B) =
    h_w^2/16.0``, so ``4 sqrt(m0) = h_w`` (the significant wave height, in m;
    the "one-sided Hz" convention of :mod:`hoverlib.craft.sea`). ``f_hz`` in Hz (> 0).
    """
    f = _frequencies(f_hz)
    return sea.pierson_moskowitz(2 * np.pi * f, h_w_m)


def sea_frequency_grid(inputs: Inputs) -> np.ndarray:
    """Full-scale frequency grid of the sea-state integrals (Hz): 0.01 Hz to ``f_t_hz``, 4000 log-spaced points."""
    return np.geomspace(0.01, inputs.f_t_hz, 4000)


def significant_height(h_w_m: float) -> float:
    """``4 sqrt(m0)`` (m) of the per-hertz reading of Eq 8.15: the check that it equals ``h_w``.

    :func:`hoverlib.craft.sea.significant_wave_height` in its ``"one-sided Hz"`` convention.
    """
    return sea.significant_wave_height(lambda w: sea.pierson_moskowitz(w, h_w_m), "one-sided Hz")


def cushion_average(f_hz: object) -> np.ndarray:
    """``|sin(k L/2) / (k L/2)|``: the mean over the cushion length of a regular head-sea wave of frequency ``f``.

    Deep-water dispersion ``k = (2 pi f)^2 / g`` and the full-scale cushion
    length ``L = 1.435 m / 0.19`` (§4.1.2, §4.1.1). The heave models see the
    ground height under the cushion as one number (the whirling-arm waves of
    Appendix C enter through such a length average, ``C_hw1`` of Eq C15); a sea
    wave shorter than the cushion is averaged out. The thesis's Chapter 8
    applies the sea spectrum to the plant without it; parameter
    ``cushion_averaging`` switches it off to show what that does.
    """
    f = _frequencies(f_hz)
    length = constants.get("cushion_length_m") / constants.get("model_scale")
    k = (2 * np.pi * f) ** 2 / constants.get("g_m_s2")
    return np.abs(np.sinc(k * length / (2 * np.pi)))  # np.sinc(x) = sin(pi x)/(pi x)


def transmissibility(
    inputs: Inputs, sys_full: control.TransferFunction, f_hz: object, averaged: bool | None = None
) -> np.ndarray:
    """``|a/h_w|`` at full scale, (m/s^2)/m, of a full-scale heave model ``h/h_w``: ``(2 pi f)^2 |G(j 2 pi f)|``.

    With ``averaged`` (default: parameter ``cushion_averaging``) the sea
    elevation is first averaged over the cushion length (:func:`cushion_average`).

    Raises
    ------
    ValueError
        If ``sys_full`` is not a stable SISO continuous-time system, or ``f_hz`` is
        empty or not finite and positive.
    """
    if not isinstance(sys_full, control.LTI) or sys_full.ninputs != 1 or sys_full.noutputs != 1:
        raise ValueError(f"sys_full must be a SISO control.TransferFunction, got {type(sys_full).__name__}")
    if sys_full.dt not in (0, None):
        raise ValueError(f"sys_full must be continuous-time, got dt = {sys_full.dt}")
    poles = control.poles(sys_full)
    if np.any(poles.real >= 0):
        raise ValueError(
            f"sys_full is not stable (pole(s) {np.round(poles[poles.real >= 0], 6).tolist()}): a transmissibility "
            "needs a steady response"
        )
    f = _frequencies(f_hz)
    out = (2 * np.pi * f) ** 2 * np.abs(sys_full(2j * np.pi * f))
    if inputs.cushion_averaging if averaged is None else averaged:
        out = out * cushion_average(f)
    return out


def full_scale_transmissibility(
    inputs: Inputs, sys: control.TransferFunction, f_hz: object, averaged: bool | None = None
) -> np.ndarray:
    """``|a/h_w|`` at full scale, (m/s^2)/m: ``(2 pi f)^2 |G(j 2 pi f / k)|``, ``k`` the Froude frequency factor.

    ``G = h/h_w`` is dimensionless and keeps its value at corresponding
    frequencies, so the full-scale displacement response at ``f`` is the model's
    at ``f / k``; the acceleration per unit wave height is ``omega^2`` times it
    (:func:`transmissibility` of the Froude-scaled model).
    """
    return transmissibility(inputs, ride.scale_frequency(sys, scaling(inputs).frequency), f_hz, averaged)


def beaufort_rows() -> pd.DataFrame:
    """Table 8.1's Beaufort numbers and wave heights (columns ``beaufort``, ``wave_height_m``), as printed."""
    return data.load_table_8_1()[["beaufort", "wave_height_m"]]


@LEDGER.rebuilds("ch9.scaling.g_model")
def _g_model(inputs: Inputs) -> float:
    """Effective gravity of the arm's field from the hover balance (m/s^2)."""
    return scaling(inputs).g_model


@LEDGER.rebuilds("ch9.scaling.f_heave_full")
def _f_heave_full(inputs: Inputs) -> float:
    """Natural frequency of the flat-plate heave mode (Eq 7.11, 26 rad/s) at full scale (Hz)."""
    return math.sqrt(models.C_7_11[-1]) / (2 * math.pi) * scaling(inputs).frequency


def page_table(df: pd.DataFrame, sig: int = 3) -> pd.DataFrame:
    """``df`` with every float cell printed to ``sig`` significant figures (portable stored outputs).

    NaN becomes "n/a" (a design with no proper controller or an unstable loop), booleans become "yes"/"no";
    other cells are kept.
    """
    if not isinstance(df, pd.DataFrame):
        raise ValueError(f"df must be a pandas DataFrame, got {type(df).__name__}")

    def cell(x: object) -> object:
        if isinstance(x, bool | np.bool_):
            return "yes" if x else "no"
        if isinstance(x, float | np.floating):
            if math.isnan(x):
                return "n/a"
            if math.isinf(x):
                return "inf"
            return fmt_sig(float(x), sig)
        return x

    out = df.copy()
    for c in out.columns:
        out[c] = [cell(x) for x in out[c]]
    return out
