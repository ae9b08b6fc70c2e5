"""Sea spectra and sea filters: the Pierson-Moskowitz spectrum (Eq 8.15), filters fitted to any spectrum, their waves.

A sea state is described by the spectral density of its wave elevation; white noise
through a filter ``D(s)`` whose ``|D(jw)|^2`` matches it makes the sea in a simulation
(Eq 8.16a). This package holds the one-parameter Pierson-Moskowitz spectrum
(:func:`~hoverlib.sea.pierson_moskowitz`), the significant wave height ``H_s = 4 sqrt(m0)``
of any spectrum or filter (:func:`~hoverlib.sea.significant_wave_height`), the fit of a
fourth-order filter to Eq 8.15 or to any spectrum (:func:`~hoverlib.sea.fit_sea_filter`),
the thesis's Table 8.1 filters (:func:`~hoverlib.sea.sea_filter`) and the waves a filter
makes (:func:`~hoverlib.sea.waves`).

Spectral conventions
--------------------
A density written over ``w`` (rad/s) may be one- or two-sided, per hertz or per rad/s
(:data:`hoverlib.wiener.CONVENTIONS`: the variance is ``c integral_0^inf S dw``). The
spectrum, the fitted filter and the white noise that drives it must agree on one, or the
simulated sea has the wrong height. Here they do by construction: every function takes a
keyword ``convention`` whose default is the thesis's, a fit keeps the convention of its
spectrum (:attr:`~hoverlib.sea.SeaFilterFit.convention`), and :func:`~hoverlib.sea.waves`
drives the filter with :func:`hoverlib.wiener.white_noise` of that convention.

Eq 8.15 as printed
------------------
The thesis writes ``S(w) = A / w^5 exp(-B / w^4)`` with ``A = 4.894``,
``B = 3.1094 / h_w^2``, ``w`` in rad/s and ``h_w`` the significant wave height. The
standard one-sided per-rad/s spectrum has ``A = alpha g^2 = 0.779 m^2 s^-4`` (Phillips'
``alpha = 8.1e-3``); the printed ``A = 2 pi alpha g^2`` is the same spectrum per hertz
written over ``w`` (``S_f(f) = 2 pi S_w(2 pi f)``). Since
``integral_0^inf A w^-5 exp(-B w^-4) dw = A / (4 B)``, reading the printed numbers in each
convention gives a different height (:func:`~hoverlib.sea.spectral_variance`):

======================================  ============  ===========
printed spectrum read as                ``c``         ``H_s / h_w``
======================================  ============  ===========
one-sided, per Hz (``"one-sided Hz"``)  1 / (2 pi)    1.001
one-sided, per rad/s                    1             2.509
two-sided, ``(1/2 pi) integral`` (G3)   1 / pi        1.416
two-sided, plain integral               2             3.548
======================================  ============  ===========

Only the per-hertz reading makes ``h_w`` the significant wave height (to 0.1 %), so it is
the default. Appendix G takes mean squares by Eq G3 and §8.1.1 drives ``D(s)`` with white
noise "with unit spectral density", which is ``white_noise``'s default (``"two-sided
G3"``): a per-hertz filter driven by it makes waves ``sqrt(2)`` times too high (rms
ratios between open and closed loop are unaffected).

Sea filters (Eqs 8.16a-8.19)
----------------------------
Eq 8.17a fits ``D`` by minimising ``Delta S = sqrt(integral_0^w [S(w) - |D(jw)|^2]^2
dw)`` "for a range of frequencies" (the range is not stated). Two forms are reported:
Eq 8.18, ``K_s s^3 / (s^4 + a_1 s^3 + a_2 s^2 + a_3 s + a_4)`` (ref. 75), and Eq 8.19,
``K_s s^2 / (...)`` (ref. 78), whose coefficients Table 8.1 lists per Beaufort number.
:func:`~hoverlib.sea.fit_sea_filter` fits either form, by Eq 8.17a (``criterion="power"``)
or by the error of the amplitude ``sqrt(S) - |D|`` (``criterion="amplitude"``). The
thesis numbers two different equations 8.16 and two 8.17; this library calls them
8.16a/8.16b and 8.17a/8.17b in order of appearance (8.16a and 8.17a are the ones here).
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
