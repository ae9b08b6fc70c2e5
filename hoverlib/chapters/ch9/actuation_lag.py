"""Chapter 9: Chapter 8's optimal designs with the actuation lag of Eq 7.12 in their loop.

The column "thesis controller (Eq 7.12)" of the ride discomfort index carries the
blade-angle actuation lag ``10/(s + 10)`` of Eq 7.12, Froude-scaled with the rest of
the model. Chapter 8's Wiener and LQG designs (:func:`hoverlib.chapters.ch9.ride_index.ride_design`)
have no actuator: their control ``u`` enters the plant directly, ``g = P (u + D v)``
(Fig 8.1). This module puts a first-order lag ``A = a/(s + a)`` between the controller and
the plant, ``g = P (A u + D v)`` (:func:`hoverlib.wiener.loop` with ``actuator=A``), in two
readings (:data:`LAG_READINGS`):

* ``"Froude-scaled"``: the model's 10 rad/s times the Froude frequency factor (about
  2.5 rad/s at full scale): the actuator the thesis-controller column assumes, so the
  comparison with that column is like for like;
* ``"unscaled"``: 10 rad/s at full scale, an actuator as fast in seconds as the model's.

The controllers are not redesigned: this is the lag-free optimum run on a craft that has
the lag. Each loop is checked for internal stability; a stable one gets its gain margin
and stability (modulus) margin ``min |1 + L(j w)|`` (:func:`hoverlib.wiener.margins`), its
ride discomfort index (Eq 9.3, as :func:`hoverlib.chapters.ch9.ride_index.di_table`) and the
acceleration it makes from its measurement noise (as :func:`~hoverlib.chapters.ch9.ride_index.noise_index`).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import control
import numpy as np
import pandas as pd

from hoverlib import ride, wiener
from hoverlib.chapters.ch9.common import LEDGER, Inputs, beaufort_rows, scaling, sea_frequency_grid, sea_psd_hz
from hoverlib.chapters.ch9.ride_index import (
    DESIGNS,
    RideDesign,
    design_problem,
    di_table,
    discomfort_index,
    noise_index,
    ride_design,
)
from hoverlib.craft import heave
from hoverlib.ledger.report import fmt_sig
from hoverlib.thesis import constants

__all__ = [
    "LAG_READINGS",
    "lag_pole",
    "LaggedDesign",
    "lagged_design",
    "lag_di_table",
    "lag_margins_table",
]

#: The two readings of the actuation lag at full scale (:func:`lag_pole`).
LAG_READINGS = ("Froude-scaled", "unscaled")


def lag_pole(inputs: Inputs, reading: str) -> float:
    """The pole (rad/s, full scale) of the actuation lag of Eq 7.12 in ``reading`` (one of :data:`LAG_READINGS`).

    Raises
    ------
    ValueError
        For an unknown ``reading``.
    """
    if reading == LAG_READINGS[0]:
        return heave.LAG_7_12 * scaling(inputs).frequency
    if reading == LAG_READINGS[1]:
        return float(heave.LAG_7_12)
    raise ValueError(f"reading must be one of {LAG_READINGS}, got {reading!r}")


@dataclass(frozen=True)
class LaggedDesign:
    """A full-scale Chapter 8 design closed on the craft through the actuation lag (:func:`lagged_design`).

    ``design`` is the lag-free design (:class:`~hoverlib.chapters.ch9.ride_index.RideDesign`),
    ``reading`` and ``pole`` the lag (rad/s, full scale), ``loop`` the loop of Fig 8.1 with
    the lag as its actuator (:func:`hoverlib.wiener.loop`), ``stable`` its internal
    stability. For a stable loop: ``margins`` (:class:`hoverlib.wiener.Margins` of
    ``L = C A P``), ``heave`` the full-scale ``h/h_w = P/(1 + C A P)`` and ``noise`` the
    heave per unit white measurement noise, ``m C A P/(1 + C A P)``; all ``None`` otherwise.
    """

    design: RideDesign = field(repr=False)
    reading: str
    pole: float
    loop: wiener.Loop = field(repr=False)
    stable: bool
    margins: wiener.Margins | None = field(repr=False)
    heave: control.TransferFunction | None = field(repr=False)
    noise: control.TransferFunction | None = field(repr=False)


def lagged_design(inputs: Inputs, method: str, design_beaufort: int, reading: str = LAG_READINGS[0]) -> LaggedDesign:
    """Chapter 8's full-scale optimum for the sea ``design_beaufort`` with the actuation lag ``reading`` in its loop.

    Raises
    ------
    ValueError
        For an unknown ``method`` or ``reading``, a ``design_beaufort`` not in Table 8.1,
        or a design with no proper controller (there is no loop to put the lag in).
    """
    return _lagged_design(inputs, method, int(design_beaufort), reading)


@functools.cache
def _lagged_design(inputs: Inputs, method: str, design_beaufort: int, reading: str) -> LaggedDesign:
    pole = lag_pole(inputs, reading)
    d = ride_design(inputs, method, design_beaufort)
    if d.C is None:
        raise ValueError(f"{method}, Beaufort {design_beaufort}: the optimum has no proper controller: no loop")
    problem = design_problem(inputs, design_beaufort)
    lag = control.tf([pole], [1.0, pole])
    loop = wiener.loop(d.plant, problem.sea_filter, problem.noise_level, d.C, actuator=lag)
    if not loop.stable:
        return LaggedDesign(d, reading, pole, loop, False, None, None, None)
    forward = d.C * lag * d.plant
    return LaggedDesign(
        d, reading, pole, loop, True, loop.margins, control.feedback(d.plant, d.C * lag),
        problem.noise_level * control.feedback(forward, 1),
    )  # fmt: skip


def _sea(b: int) -> float:
    return float(beaufort_rows().set_index("beaufort").loc[b, "wave_height_m"])


def _lag_di(inputs: Inputs, design_beaufort: int, sea_beaufort: int, reading: str) -> float:
    """D_i (Eq 9.3, m/s^2) of the Wiener design of ``design_beaufort`` with the lag, in the sea ``sea_beaufort``.

    NaN when the loop with the lag is unstable. The lag is inside the loop and the sea
    outside it, so the loop is the design's in every sea.
    """
    lagged = lagged_design(inputs, "Wiener", design_beaufort, reading)
    if not lagged.stable:
        return math.nan
    f = sea_frequency_grid(inputs)
    return discomfort_index(inputs, lagged.heave, f, sea_psd_hz(f, _sea(sea_beaufort)), None)


def _noise(inputs: Inputs, lagged: LaggedDesign) -> float:
    """W_k-weighted rms (m/s^2) of the heave acceleration from the measurement noise, as ``noise_index``."""
    f = sea_frequency_grid(inputs)
    a = (2 * np.pi * f) ** 2 * np.abs(lagged.noise(2j * np.pi * f))
    return ride.ride_discomfort_index(f, a, np.full_like(f, 2.0), weighting="vertical",
                                      f_low=constants.get("ride_index_lower_frequency_hz"))  # fmt: skip


@functools.cache
def lag_di_table(inputs: Inputs) -> pd.DataFrame:
    """D_i (Eq 9.3, m/s^2 rms) per Beaufort number of the Wiener designs with the actuation lag in the loop.

    Columns: the thesis's controller (Eq 7.12, with its Froude-scaled lag) and each
    sea's own Wiener optimum without a lag (both from :func:`di_table`); each sea's own
    optimum with the Froude-scaled lag; the design sea's (parameter ``beaufort``)
    optimum with it; each sea's own optimum with the unscaled 10 rad/s lag. A design
    whose loop the lag makes unstable is ``"unstable"``; other cells are floats.
    """
    own = di_table(inputs)
    b0 = inputs.beaufort
    slow, fast = (f"lag {fmt_sig(lag_pole(inputs, r), 2)} rad/s" for r in LAG_READINGS)
    rows = []
    for b in beaufort_rows().beaufort:
        b = int(b)
        row: dict[str, object] = {"Beaufort": b, DESIGNS[1]: own.loc[b, DESIGNS[1]],
                                  "Wiener, no lag": own.loc[b, DESIGNS[2]]}  # fmt: skip
        for label, design_b, reading in (
            (f"Wiener, {slow}", b, LAG_READINGS[0]),
            (f"Wiener, Beaufort-{b0} design, {slow}", b0, LAG_READINGS[0]),
            (f"Wiener, {fast}", b, LAG_READINGS[1]),
        ):
            di = _lag_di(inputs, design_b, b, reading)
            row[label] = "unstable" if math.isnan(di) else di
        rows.append(row)
    return pd.DataFrame(rows).set_index("Beaufort")


@functools.cache
def lag_margins_table(inputs: Inputs) -> pd.DataFrame:
    """The design sea's (parameter ``beaufort``) Wiener optimum without and with the actuation lag.

    Per lag (none, Froude-scaled, unscaled): the lag's pole (rad/s, full scale),
    stability, the gain margin (factor), the stability margin ``min |1 + L(j w)|``, the
    D_i of Eq 9.3 in the design sea and the noise part (W_k rms of the acceleration
    from the measurement noise), m/s^2.
    """
    b0 = inputs.beaufort
    d = ride_design(inputs, "Wiener", b0)
    problem = design_problem(inputs, b0)
    base = wiener.loop(d.plant, problem.sea_filter, problem.noise_level, d.C)
    rows = [{
        "actuation lag": "none (Chapter 8's design)", "pole (rad/s)": math.inf, "stable": base.stable,
        "gain margin": base.margins.gain_margin, "stability margin": base.margins.stability_margin,
        "D_i, sea (m/s²)": di_table(inputs).loc[b0, DESIGNS[2]],
        "noise part (m/s²)": noise_index(inputs, d),
    }]  # fmt: skip
    for reading in LAG_READINGS:
        lagged = lagged_design(inputs, "Wiener", b0, reading)
        ok = lagged.stable
        rows.append({
            "actuation lag": f"Eq 7.12's, {reading}", "pole (rad/s)": lagged.pole, "stable": ok,
            "gain margin": lagged.margins.gain_margin if ok else math.nan,
            "stability margin": lagged.margins.stability_margin if ok else math.nan,
            "D_i, sea (m/s²)": _lag_di(inputs, b0, b0, reading),
            "noise part (m/s²)": _noise(inputs, lagged) if ok else math.nan,
        })  # fmt: skip
    return pd.DataFrame(rows).set_index("actuation lag")


def _unstable_count(inputs: Inputs) -> float:
    """How many of the eight sea states' own Wiener optima the Froude-scaled lag makes unstable."""
    return float(sum(not lagged_design(inputs, "Wiener", int(b), LAG_READINGS[0]).stable
                     for b in beaufort_rows().beaufort))  # fmt: skip


LEDGER.register("ch9.eq9_3.lag.D_i.b4.wiener", lambda inputs: _lag_di(inputs, 4, 4, LAG_READINGS[0]))
LEDGER.register("ch9.eq9_3.lag.D_i.b4.wiener_fast", lambda inputs: _lag_di(inputs, 4, 4, LAG_READINGS[1]))
LEDGER.register(
    "ch9.eq9_3.lag.gain_margin.b4.wiener",
    lambda inputs: lagged_design(inputs, "Wiener", 4, LAG_READINGS[0]).margins.gain_margin,
)
LEDGER.register(
    "ch9.eq9_3.lag.noise.b4.wiener", lambda inputs: _noise(inputs, lagged_design(inputs, "Wiener", 4, LAG_READINGS[0]))
)
LEDGER.register("ch9.eq9_3.lag.unstable_count", _unstable_count)
