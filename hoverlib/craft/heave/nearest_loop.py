"""The loops of Fig 7.10 nearest Eq 7.12: every structure searched, the nearest, the lag at its pole, the pair placed.

Section 7.1.4 identifies the closed loop of Fig 7.10 as Eq 7.12, ``(s + 10.0)(s^2 + 14s +
380)``, and describes the loop only as "the 'flat plate' model and the first order
time-lag of the actuation system". These functions close the loop of
:func:`hoverlib.craft.heave.loop.closed_loop` around the flat-plate plant of Eq 7.11
(:func:`hoverlib.craft.heave.models.flat_plate_plant`) and find, with
:func:`hoverlib.craft.heave.loop.nearest_gain`, the gain (and lag) whose closed-loop
poles lie nearest Eq 7.12's: for every structure (:func:`structure_search`), the nearest
of them (:func:`nearest_structure`), acceleration feedback through the lag at a given
pole (:func:`acceleration_at_lag`) and the lag that places Eq 7.12's pair exactly
(:func:`pair_only`).

Chapter 7 draws Fig 7.12 from these loops; Chapter 6 reads the "40 %" of §6.1.2 through
them. Each takes the actuation-lag pole ``lag_pole`` (rad/s; fixed, or the start of a
lag fit) as its argument and is cached on it. Gains are non-negative (they oppose the
motion).
"""

from __future__ import annotations

import functools

import numpy as np

from hoverlib.craft.heave.loop import FEEDBACKS, NearestGain, nearest_gain
from hoverlib.craft.heave.models import flat_plate_plant
from hoverlib.thesis import models

__all__ = [
    "target_poles",
    "pair_zeta_wn",
    "real_pole",
    "structure_search",
    "nearest_structure",
    "acceleration_at_lag",
    "pair_only",
]


def target_poles() -> np.ndarray:
    """The roots of Eq 7.12, ``(s + 10.0)(s^2 + 14s + 380)``: the identified closed-loop poles, sorted."""
    return np.sort_complex(np.roots(models.C_7_12))


def pair_zeta_wn(poles: np.ndarray) -> tuple[float, float]:
    """``(zeta, w_n)`` of the complex pair among ``poles`` (the one with the largest imaginary part).

    Raises
    ------
    ValueError
        if ``poles`` is empty, holds NaN or inf, or has no complex pair.
    """
    poles = np.asarray(poles, dtype=complex)
    if poles.size == 0 or not np.all(np.isfinite(poles)):
        raise ValueError(f"poles must be a non-empty array of finite numbers, got {poles!r}")
    q = poles[int(np.argmax(np.imag(poles)))]
    if not np.imag(q) > 0:
        raise ValueError(f"no complex pair among {poles}")
    return float(-np.real(q) / abs(q)), float(abs(q))


def real_pole(r: NearestGain) -> float:
    """Magnitude of the real closed-loop pole of ``r`` matched to Eq 7.12's ``s = -10``."""
    i = int(np.argmin(np.abs(np.imag(r.target))))
    return float(-np.real(r.matched[i]))


@functools.cache
def structure_search(lag_pole: float) -> dict[tuple[str, bool, bool], NearestGain]:
    """:func:`~hoverlib.craft.heave.loop.nearest_gain` of every structure: ``{(feedback, lag_in_loop, fit_lag): fit}``.

    Acceleration, velocity or displacement fed back; the lag in the loop or outside it;
    the lag held at ``lag_pole`` or fitted from it.
    """
    out = {}
    for fb in FEEDBACKS:
        for inside in (True, False):
            for fit in (False, True):
                out[(fb, inside, fit)] = nearest_gain(
                    flat_plate_plant(), target_poles(), feedback=fb, lag_pole=lag_pole, lag_in_loop=inside, fit_lag=fit
                )
    return out


def nearest_structure(lag_pole: float) -> NearestGain:
    """The structure of :func:`structure_search` with the smallest residual (any lag, any placement)."""
    return min(structure_search(lag_pole).values(), key=lambda r: r.residual)


@functools.cache
def acceleration_at_lag(lag_pole: float) -> NearestGain:
    """Acceleration feedback through the lag ``lag_pole`` in the loop: Fig 7.10 as the thesis describes it."""
    return nearest_gain(flat_plate_plant(), target_poles(), lag_pole=lag_pole)


@functools.cache
def pair_only(lag_pole: float) -> NearestGain:
    """Acceleration feedback through a lag fitted from ``lag_pole``, in the loop, matched to Eq 7.12's pair only."""
    t = target_poles()
    return nearest_gain(flat_plate_plant(), t[np.abs(np.imag(t)) > 0], lag_pole=lag_pole, fit_lag=True)
