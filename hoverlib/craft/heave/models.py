"""Heave models of Chapter 7 and Appendices C and F: Eqs 7.9-7.12, the plant and disturbance of Fig 7.10.

The thesis prints the *characteristic equations* of its identified heave models
(Eqs 7.10-7.12) but not their numerators. The numerators used here follow from
the model structures the thesis states:

* **Third-order (compressible) model, Eq 7.9 / F.1.** Multiplying F.1 through by
  ``C_B A_e / m`` gives ``h/h_w = (a_1 s + a_0) / (s^3 + a_2 s^2 + a_1 s + a_0)``
  with ``a_1 = C_B A_e^2 / m`` and ``a_0 = C_B A_e G / m``: the numerator is the
  last two terms of the denominator (unit static gain, as a craft on a long wave
  follows the surface). Eq 7.9 as printed has ``C_B A_e / m`` for the ``s``
  coefficient, which is not what F.1 gives (a factor ``A_e`` is lost, see the
  errata entry ``errata-eq-7-9-ae``); the F.1 form is used.
* **Flat-plate model, Eq 7.11.** The linear case of Eq 7.4,
  ``h'' + 2 zeta w_n (h' - h_g') + w_n^2 (h - h_g) = 0``, gives
  ``h/h_g = (2 zeta w_n s + w_n^2) / (s^2 + 2 zeta w_n s + w_n^2)``: again the
  numerator is the last two terms of the characteristic equation.
* **Heave control system with first-order actuation lag, Eq 7.12 / Fig 7.10.**
  Section 7.1.4 says the model identified is "the flat plate model and the first
  order time-lag of the actuation system". The Chapter 7 surrogate reads it as the
  *series* ``p/(s+p) * (b_1 s + b_0)/(s^2 + b_1 s + b_0)`` with
  ``C(s) = (s+p)(s^2+b_1 s+b_0)``: :func:`hoverlib.craft.heave.loop.closed_loop` with
  gain 0 and the lag outside the loop around ``flat_plate_heave(QUADRATIC_7_12)``
  (:data:`LAG_7_12`, :data:`QUADRATIC_7_12`): :func:`series_lag_7_12`.

The loop of Fig 7.10 (:mod:`hoverlib.craft.heave.loop`) closes around the flat-plate
plant from blade-angle demand to heave acceleration (:func:`flat_plate_plant`,
``s^2 / C(s)`` of Eq 7.11) and rejects the wave acceleration entering at the plant
output (:func:`wave_acceleration`).
"""

from __future__ import annotations

import control
import numpy as np

from hoverlib.craft.heave.loop import closed_loop
from hoverlib.thesis import models

__all__ = [
    "heave_numerator",
    "third_order_heave",
    "flat_plate_heave",
    "flat_plate_plant",
    "wave_acceleration",
    "series_lag_7_12",
    "LAG_7_12",
    "QUADRATIC_7_12",
    "WN_7_11",
    "DAMPING_7_12",
    "WN_7_12",
]

#: Eq 7.12, ``C(s) = (s + 10.0)(s^2 + 14s + 380)`` (:data:`hoverlib.thesis.models.C_7_12`): the
#: actuation-lag pole ``p`` (rad/s) and the flat-plate quadratic ``s^2 + b_1 s + b_0``.
LAG_7_12 = 10.0
QUADRATIC_7_12 = np.polydiv(models.C_7_12, [1.0, LAG_7_12])[0]
#: Natural frequency of the printed Eq 7.11, ``sqrt(676)`` = 26 rad/s.
WN_7_11 = float(np.sqrt(models.C_7_11[2]))
#: Mean damping factor (1/s) and natural frequency (rad/s) of Eq 7.12's pair, ``s^2 + 14 s + 380``.
DAMPING_7_12, WN_7_12 = float(QUADRATIC_7_12[1]), float(np.sqrt(QUADRATIC_7_12[2]))


def heave_numerator(char_poly: np.ndarray | list[float]) -> np.ndarray:
    """Numerator ``a_1 s + a_0``: the last two coefficients of ``char_poly`` (unit static gain).

    This is the structure of Eq F.1 (hence Eq 7.9) and of the linear Eq 7.4.

    Raises
    ------
    ValueError
        If ``char_poly`` is not 1-D of degree >= 2, has a NaN or infinite coefficient,
        a zero leading coefficient, or non-positive last two terms (after
        normalising to monic).
    """
    c = np.asarray(char_poly, dtype=float)
    if c.ndim != 1 or c.size < 3:
        raise ValueError(f"characteristic polynomial {c.tolist()} must be 1-D of degree >= 2")
    if not np.all(np.isfinite(c)):
        raise ValueError(f"characteristic polynomial {c.tolist()} has a NaN or infinite coefficient")
    if c[0] == 0:
        raise ValueError("characteristic polynomial has a zero leading coefficient")
    c = c / c[0]
    if c[-1] <= 0 or c[-2] <= 0:
        raise ValueError(f"characteristic polynomial {c.tolist()} has non-positive last terms")
    return c[-2:].copy()


def _check_monic(c: np.ndarray, degree: int, what: str) -> np.ndarray:
    c = np.asarray(c, dtype=float)
    if c.shape != (degree + 1,):
        raise ValueError(f"{what}: expected {degree + 1} coefficients, got {c.tolist()}")
    if not np.all(np.isfinite(c)):
        raise ValueError(f"{what}: {c.tolist()} has a NaN or infinite coefficient")
    if c[0] == 0:
        raise ValueError(f"{what}: {c.tolist()} has a zero leading coefficient")
    if np.any(np.real(np.roots(c)) >= 0):
        raise ValueError(f"{what}: {c.tolist()} has a root in the closed right half-plane")
    return c / c[0]


def third_order_heave(char_poly: np.ndarray | list[float] | None = None) -> control.TransferFunction:
    """Third-order (compressible) heave model ``h/h_w``, Eq 7.9 in the F.1 form.

    Parameters
    ----------
    char_poly
        monic cubic ``s^3 + a_2 s^2 + a_1 s + a_0``; default Eq 7.10,
        ``(s+1000)(s^2+9.6s+576)``.

    Returns
    -------
    control.TransferFunction
        ``(a_1 s + a_0) / (s^3 + a_2 s^2 + a_1 s + a_0)``.
    """
    c = _check_monic(models.C_7_10 if char_poly is None else char_poly, 3, "Eq 7.9 denominator")
    return control.tf(heave_numerator(c), c)


def flat_plate_heave(char_poly: np.ndarray | list[float] | None = None) -> control.TransferFunction:
    """Flat-plate heave model ``h/h_w`` (rigid skirt, ref 23), Eq 7.11 with the Eq 7.4 numerator.

    Parameters
    ----------
    char_poly
        monic quadratic ``s^2 + 2 zeta w_n s + w_n^2``; default Eq 7.11, ``s^2+10.92s+676``.
    """
    c = _check_monic(models.C_7_11 if char_poly is None else char_poly, 2, "Eq 7.11")
    return control.tf(heave_numerator(c), c)


# --------------------------------------------------------------------------- the plant and disturbance of Fig 7.10


def flat_plate_plant(char_poly: np.ndarray | list[float] | None = None) -> control.TransferFunction:
    """Heave acceleration per unit control force of the flat-plate model, ``s^2 / (s^2 + 2 zeta w_n s + w_n^2)``.

    Eq 7.4 with a control force ``u`` (per unit mass) on the craft,
    ``h'' + 2 zeta w_n (h' - h_g') + w_n^2 (h - h_g) = u``, gives
    ``h''/u = s^2 / C(s)`` with ``C(s)`` of Eq 7.11: the plant of the loop of Fig 7.10
    from the blade-angle demand (through the cushion pressure, ``A_e dP_c = m h''``,
    Appendix C section 6) to the heave acceleration. The gain from blade angle to force
    is not printed, so the plant has unit high-frequency gain and a loop gain is
    dimensionless: acceleration feedback of gain ``K`` without lag adds ``K`` times the
    craft's mass (``(1 + K) s^2 + 2 zeta w_n s + w_n^2``).

    Parameters
    ----------
    char_poly
        monic quadratic ``C(s)``; default Eq 7.11, ``s^2 + 10.92 s + 676``.
    """
    c = _check_monic(models.C_7_11 if char_poly is None else char_poly, 2, "Eq 7.11")
    return control.tf([1.0, 0.0, 0.0], c)


def wave_acceleration(char_poly: np.ndarray | list[float] | None = None) -> control.TransferFunction:
    """Heave acceleration per unit wave acceleration of the flat-plate model, ``(a_1 s + a_0) / C(s)``.

    The Eq 7.4 response ``h/h_w`` of :func:`flat_plate_heave` written for ``h''/h_w''``
    (proper, so a wave-acceleration record can drive it): the disturbance that the loop
    of Fig 7.10 rejects, entering at the plant output (see ``disturbance`` of
    :func:`hoverlib.craft.heave.loop.closed_loop`).
    """
    return flat_plate_heave(char_poly)


def series_lag_7_12() -> control.TransferFunction:
    """Eq 7.12 read as a series lag times the flat plate, ``10/(s+10) (14 s + 380)/(s^2 + 14 s + 380)``.

    :func:`hoverlib.craft.heave.loop.closed_loop` at gain 0 with the lag :data:`LAG_7_12`
    outside the loop, around ``flat_plate_heave(QUADRATIC_7_12)``: the model the Chapter 7
    surrogate of Fig 7.11 simulates, in which the wave passes through the actuation lag.
    """
    return closed_loop(flat_plate_heave(QUADRATIC_7_12), gain=0.0, lag_pole=LAG_7_12, lag_in_loop=False)
