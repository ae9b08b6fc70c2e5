"""Spectral-density conventions, and sampled white noise that matches a filter's spectrum in a chosen one.

A spectral density written as a function of angular frequency ``w`` (rad/s) can be
one-sided or two-sided, per rad/s or per hertz; the variance of the process it
describes is ``c * integral_0^inf S(w) dw``, with ``c`` from :data:`~hoverlib.sea.CONVENTIONS`:

=====================  ==============  ==============================================
convention             ``c``           variance
=====================  ==============  ==============================================
``"one-sided Hz"``     ``1 / (2 pi)``  ``integral_0^inf S_f df``, ``S_f(f) = S(2 pi f)``
``"one-sided rad/s"``  ``1``           ``integral_0^inf S dw``
``"two-sided G3"``     ``1 / pi``      ``(1/2 pi) integral_-inf^inf S dw`` (Eq G3)
``"two-sided rad/s"``  ``2``           ``integral_-inf^inf S dw``
=====================  ==============  ==============================================

A filter ``D(s)`` driven by continuous white noise of two-sided intensity ``q``
(``E[w(t) w(t + tau)] = q delta(tau)``) has an output of variance
``(q / 2 pi) integral_-inf^inf |D(jw)|^2 dw``, so its ``|D(jw)|^2`` is the output's
spectrum in ``convention`` exactly when ``q = pi c`` (:func:`~hoverlib.wiener.noise_intensity`).
:func:`~hoverlib.wiener.white_noise` draws the samples of that noise for a zero-order-hold simulation,
so that a filter fitted to a spectrum in a convention, driven by the noise of the same
convention, reproduces the spectrum's variance (and so its significant wave height).
The default, ``"two-sided G3"`` (``q = 1``), is the unit white noise of Appendix G.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["CONVENTIONS", "check_convention", "noise_intensity", "white_noise"]

#: ``{convention: c}`` such that the variance of the process is ``c * integral_0^inf S(w) dw``
#: for a spectrum ``S`` written as a function of ``w`` (rad/s) in that convention.
CONVENTIONS: dict[str, float] = {
    "one-sided Hz": 1.0 / (2.0 * math.pi),
    "one-sided rad/s": 1.0,
    "two-sided G3": 1.0 / math.pi,
    "two-sided rad/s": 2.0,
}


def check_convention(convention: object) -> str:
    """``convention`` if it is a key of :data:`~hoverlib.sea.CONVENTIONS`; a ``ValueError`` listing them otherwise."""
    if convention not in CONVENTIONS:
        raise ValueError(f"convention must be one of {list(CONVENTIONS)}, got {convention!r}")
    return str(convention)


def noise_intensity(convention: str = "two-sided G3") -> float:
    """Intensity ``q = pi c`` of the white noise that makes ``|D(jw)|^2`` the output spectrum in ``convention``.

    ``1/2`` for ``"one-sided Hz"``, ``pi`` for ``"one-sided rad/s"``, ``1`` for
    ``"two-sided G3"`` and ``2 pi`` for ``"two-sided rad/s"``.

    Examples
    --------
    >>> from hoverlib import wiener
    >>> wiener.noise_intensity("one-sided Hz")
    0.5
    """
    return math.pi * CONVENTIONS[check_convention(convention)]


def white_noise(rng: np.random.Generator, n: int, dt: float, *, convention: str = "two-sided G3") -> np.ndarray:
    """``n`` samples of white noise for a zero-order-hold simulation with step ``dt``, spectrum 1 in ``convention``.

    A continuous white noise of intensity ``q`` averaged over each interval ``dt`` has
    variance ``q / dt``, so the samples are ``N(0, q / dt)`` with ``q`` the
    :func:`~hoverlib.wiener.noise_intensity` of ``convention``: a filter ``D(s)`` driven by them has an
    output whose spectrum in ``convention`` is ``|D(jw)|^2``. The default is unit
    two-sided density in the convention of Eq G3 (``(1/2 pi) integral``), ``N(0, 1/dt)``;
    pass the convention of the spectrum a filter was fitted to (a sea filter's is
    ``"one-sided Hz"``, :mod:`hoverlib.sea`) to reproduce that spectrum's variance.

    Raises
    ------
    ValueError
        If ``rng`` is not a numpy Generator, ``n`` not a positive integer, ``dt``
        not positive and finite, or ``convention`` unknown.

    Examples
    --------
    >>> import numpy as np
    >>> from hoverlib import wiener
    >>> x = wiener.white_noise(np.random.default_rng(1), 100_000, 0.01, convention="one-sided Hz")
    >>> round(float(x.var() * 0.01), 2)  # the intensity 1/2
    0.5
    """
    if not isinstance(rng, np.random.Generator):
        raise ValueError(
            f"rng must be a numpy.random.Generator (np.random.default_rng(seed)), got {type(rng).__name__}"
        )
    if not (dt > 0 and math.isfinite(dt)):
        raise ValueError(f"dt must be positive and finite, got {dt!r}")
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"n must be a positive integer, got {n!r}")
    q = noise_intensity(convention)
    return rng.standard_normal(n) * math.sqrt(q) / math.sqrt(dt)
