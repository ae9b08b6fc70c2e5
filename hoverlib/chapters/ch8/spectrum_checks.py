"""Eq 8.15's printed constants against the Pierson-Moskowitz spectrum, and the shape of the sea filters' tails.

The thesis prints ``A = 4.894`` and ``B = 3.1094 / h_w^2`` (Eq 8.15). Phillips'
``alpha = 8.1e-3`` gives ``2 pi alpha g^2 = 4.8945`` (the per-hertz density over
rad/s) and ``4 alpha g^2 = 3.1159`` for the ``B`` that makes ``4 sqrt(m0) = h_w``
exactly (g = 9.80665 m/s^2). The tails: ``|D|^2`` of Eq 8.19 falls as ``w^-4``,
of Eq 8.18 as ``w^-2``, and Eq 8.15 as ``w^-5``. The refits of Table 8.1's
design row (Beaufort 4) show how far each form can follow the spectrum.
"""

from __future__ import annotations

import math

import control
import numpy as np

from hoverlib.chapters.ch8.common import LEDGER
from hoverlib.chapters.ch8.sea import printed_coefficients, refit_table_8_1
from hoverlib.craft import sea
from hoverlib.thesis import constants

__all__ = ["pm_constant_a", "pm_constant_b", "tail_slope", "spectrum_tail_slope"]


def pm_constant_a() -> float:
    """``2 pi alpha g^2``: Phillips' per-rad/s constant written per hertz, Eq 8.15's ``A`` (m^2 s^-4)."""
    return 2 * math.pi * sea.PHILLIPS_ALPHA * constants.get("g_m_s2") ** 2


def pm_constant_b() -> float:
    """``4 alpha g^2``: the numerator of Eq 8.15's ``B / h_w^2`` for which ``4 sqrt(m0) = h_w`` (s^-4 m^2)."""
    return 4 * sea.PHILLIPS_ALPHA * constants.get("g_m_s2") ** 2


def tail_slope(sys: control.TransferFunction) -> float:
    """High-frequency slope of ``|G(jw)|^2`` in decades per decade: twice the relative degree, negative."""
    num = np.trim_zeros(np.asarray(sys.num[0][0], dtype=float), "f")
    den = np.trim_zeros(np.asarray(sys.den[0][0], dtype=float), "f")
    return 2.0 * (num.size - den.size)


def spectrum_tail_slope(h_w: float = 1.1) -> float:
    """Slope of Eq 8.15's ``S(w)`` between 100 and 1000 rad/s (decades per decade) at wave height ``h_w``."""
    w = np.array([1e2, 1e3])
    s = sea.pierson_moskowitz(w, h_w)
    return float(np.log10(s[1] / s[0]))


LEDGER.register("ch8.eq8_15.A", lambda inputs: pm_constant_a())
LEDGER.register("ch8.eq8_15.B", lambda inputs: pm_constant_b())
LEDGER.register("ch8.eq8_19.tail_slope", lambda inputs: tail_slope(sea.filter_tf(printed_coefficients(4), "s2")))
LEDGER.register("ch8.eq8_18.tail_slope", lambda inputs: tail_slope(sea.filter_tf(printed_coefficients(4), "s3")))
LEDGER.register("ch8.eq8_15.tail_slope", lambda inputs: spectrum_tail_slope())
LEDGER.register("ch8.eq8_19.refit_error.B4", lambda inputs: 100 * refit_table_8_1("table", "s2")[4].relative_error)
LEDGER.register("ch8.eq8_18.refit_error.B4", lambda inputs: 100 * refit_table_8_1("table", "s3")[4].relative_error)
