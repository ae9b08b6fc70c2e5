"""The sea of Chapter 8 (§8.1.3): the Pierson-Moskowitz spectrum and its fourth-order filters.

Eq 8.15 as printed
------------------
The thesis models the sea by the Pierson-Moskowitz (PM) spectrum

    S(w) = A / w^5 * exp(-B / w^4),   A = 4.894,   B = 3.1094 / h_w^2,

with ``w`` in rad/s and ``h_w`` the significant wave height (metres: Table 8.1's
Beaufort 4 row has ``h_w = 1.1``). :func:`pierson_moskowitz` implements exactly
that.

Which convention gives A = 4.894
--------------------------------
The standard one-parameter PM spectrum of wave elevation, one-sided and per
rad/s (so that the elevation variance is ``m0 = integral_0^inf S dw``), is
``S(w) = alpha g^2 / w^5 exp(-B / w^4)`` with Phillips' ``alpha = 8.1e-3``:
``alpha g^2 = 0.779 m^2 s^-4`` (g = 9.80665 m/s^2), **not** 4.894. The printed
A is ``2 pi alpha g^2 = 4.8946``: it is the same spectrum *per hertz*, written
as a function of ``w`` (``S_f(f) = 2 pi S_w(2 pi f)``). Since
``integral_0^inf A w^-5 exp(-B w^-4) dw = A / (4 B)``, each convention gives a
different variance and a different significant height ``H_s = 4 sqrt(m0)`` for the
same printed spectrum (:data:`CONVENTIONS`, :func:`spectral_variance`):

=====================================  ===============  ========================
convention (variance = c x int_0^inf)   c                 H_s / h_w
=====================================  ===============  ========================
one-sided, per Hz (``"one-sided Hz"``)  1 / (2 pi)        1.001
one-sided, per rad/s                    1                 2.509
two-sided, per rad/s, 1/(2 pi) (G3)     1 / pi            1.416
two-sided, per rad/s, plain integral    2                 3.548
=====================================  ===============  ========================

Only the per-hertz reading makes ``h_w`` the significant wave height of the
spectrum (to 0.1 %: B = 3.1094/h_w^2 is within 0.2 % of ``4 alpha g^2 / h_w^2``,
the value that makes ``h_w = 4 sqrt(m0)`` exactly). But Appendix G's Eq G3 takes
mean squares as ``(1/2 pi) integral_-inf^inf phi dw`` of two-sided densities,
and §8.1.1 drives ``D(s)`` with white noise "with unit spectral density": a
filter whose ``|D(jw)|^2`` matches Eq 8.15 then produces waves of variance
``(1/pi) integral_0^inf S dw``, i.e. significant height ``sqrt(2) h_w``. To
simulate waves of significant height ``h_w`` through a Table 8.1 filter under
Eq G3, drive it with white noise of two-sided density 1/2 (rms ratios between
open and closed loop are unaffected).

Sea filters (Eqs 8.16a-8.19)
----------------------------
Eq 8.16a writes the spectrum as white noise through a filter,
``S(w) = |D(jw)|^2``, and Eq 8.17a fits ``D`` by minimising
``Delta S = sqrt(integral_0^w [S(w) - |D(jw)|^2]^2 dw)`` "for a range of
frequencies" (the range is not stated). Two forms are reported: Eq 8.18,
``K_s s^3 / (s^4 + a_1 s^3 + a_2 s^2 + a_3 s + a_4)`` (ref. 75), and Eq 8.19,
``K_s s^2 / (...)`` (ref. 78), whose coefficients Table 8.1 lists per Beaufort
number (:func:`sea_filter`). :func:`fit_sea_filter` refits either form for any
wave height, by Eq 8.17a as printed (``criterion="power"``) or by the error of
the amplitude ``sqrt(S) - |D|`` (``criterion="amplitude"``), which the Chapter 8
page shows is the criterion Table 8.1 actually follows.

The thesis numbers two different equations 8.16 and two 8.17; this book calls
them 8.16a/8.16b and 8.17a/8.17b in order of appearance (8.16a and 8.17a are the
ones of this module).
"""

from hoverlib.craft.sea.filters import (
    CRITERIA,
    FORMS,
    SeaFilterFit,
    default_omega,
    filter_tf,
    fit_error,
    fit_sea_filter,
    sea_filter,
    waves,
)
from hoverlib.craft.sea.spectrum import (
    A_PM,
    B_PM,
    CONVENTIONS,
    PHILLIPS_ALPHA,
    THESIS_CONVENTION,
    beaufort_table,
    peak_frequency,
    pierson_moskowitz,
    significant_wave_height,
    spectral_variance,
)

__all__ = [
    "A_PM",
    "B_PM",
    "PHILLIPS_ALPHA",
    "CONVENTIONS",
    "FORMS",
    "CRITERIA",
    "pierson_moskowitz",
    "peak_frequency",
    "spectral_variance",
    "significant_wave_height",
    "beaufort_table",
    "sea_filter",
    "filter_tf",
    "default_omega",
    "fit_error",
    "SeaFilterFit",
    "fit_sea_filter",
    "waves",
    "THESIS_CONVENTION",
]
