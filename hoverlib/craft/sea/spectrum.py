"""The sea spectrum of Eq 8.15 (Pierson-Moskowitz), its spectral conventions and significant wave height."""

from __future__ import annotations

import math
from collections.abc import Callable

import control
import numpy as np
import pandas as pd
import scipy.integrate
import scipy.linalg

from hoverlib.thesis import constants, data
from hoverlib.wiener.noise import CONVENTIONS

__all__ = [
    "A_PM",
    "B_PM",
    "PHILLIPS_ALPHA",
    "CONVENTIONS",
    "THESIS_CONVENTION",
    "pierson_moskowitz",
    "peak_frequency",
    "spectral_variance",
    "significant_wave_height",
    "beaufort_table",
    "check_h_w",
    "check_omega",
    "check_choice",
    "filter_coefficients",
    "check_filter",
]

#: A of Eq 8.15 as printed (``data/constants.csv`` row ``pm_A``).
A_PM: float = float(constants.get("pm_A"))
#: Numerator of B = 3.1094 / h_w^2 in Eq 8.15 (``pm_B_numerator``).
B_PM: float = float(constants.get("pm_B_numerator"))
#: Phillips' constant of the standard PM spectrum (not printed in the thesis; ref. 77's value).
PHILLIPS_ALPHA: float = 8.1e-3

#: The convention of Eq 8.15 as printed (``A = 4.894``): one-sided, per hertz, written over ``w`` in rad/s.
THESIS_CONVENTION = "one-sided Hz"


# --------------------------------------------------------------------------- validation


def check_h_w(h_w: object) -> float:
    """``h_w`` as a positive finite float (a significant wave height, m); a ``ValueError`` otherwise."""
    try:
        h = float(h_w)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ValueError(f"h_w (significant wave height, m) must be a number, got {h_w!r}") from None
    if not math.isfinite(h) or h <= 0:
        raise ValueError(f"h_w (significant wave height, m) must be positive and finite, got {h_w!r}")
    return h


def check_omega(omega: object, name: str = "omega") -> np.ndarray:
    """``omega`` as an array of positive finite frequencies (rad/s); a ``ValueError`` naming ``name`` otherwise."""
    w = np.asarray(omega, dtype=float)
    if w.size == 0:
        raise ValueError(f"{name} (rad/s) is empty")
    if not np.all(np.isfinite(w)):
        raise ValueError(f"{name} (rad/s) has a non-finite value")
    if np.any(w <= 0):
        raise ValueError(f"{name} (rad/s) must be positive; smallest value {float(w.min())!r}")
    return w


def check_choice(value: str, choices: dict, what: str) -> None:
    """A ``ValueError`` naming ``what`` unless ``value`` is a key of ``choices``."""
    if value not in choices:
        raise ValueError(f"{what} must be one of {list(choices)}, got {value!r}")


def filter_coefficients(sys: control.TransferFunction) -> tuple[np.ndarray, np.ndarray]:
    """Numerator and denominator of a SISO filter, leading zeros trimmed."""
    tf = control.tf(sys)
    if tf.ninputs != 1 or tf.noutputs != 1:
        raise ValueError("a SISO transfer function is required")
    num = np.atleast_1d(np.asarray(tf.num[0][0], dtype=float))
    den = np.atleast_1d(np.asarray(tf.den[0][0], dtype=float))
    return np.trim_zeros(num, "f") if np.any(num) else np.zeros(1), np.trim_zeros(den, "f")


def check_filter(D: control.TransferFunction, name: str) -> None:
    """A ``ValueError`` unless ``D`` is a stable, strictly proper filter (an integrable ``|D(jw)|^2``)."""
    num, den = filter_coefficients(D)
    if len(num) >= len(den):
        raise ValueError(f"{name} must be strictly proper (its |D(jw)|^2 must be integrable)")
    if np.any(np.real(np.roots(den)) >= 0):
        raise ValueError(f"{name} has a pole in the closed right half-plane: not a stable sea filter")


# --------------------------------------------------------------------------- spectrum


def pierson_moskowitz(omega: object, h_w: float, *, convention: str = THESIS_CONVENTION) -> np.ndarray:
    """The Pierson-Moskowitz spectrum of a sea of significant wave height ``h_w``, in a chosen convention (Eq 8.15).

    The one-parameter Pierson-Moskowitz spectrum of wave elevation, ``S(w) = A / w^5
    exp(-B / w^4)``, ``B = 3.1094 / h_w^2``, written as a function of the angular
    frequency ``w`` (rad/s). ``convention`` (:data:`~hoverlib.sea.CONVENTIONS`) says how the density is
    normalised; the same sea (the variance ``m0 = (h_w / 4)^2`` to 0.1 %) is returned in
    each. The default is the thesis's Eq 8.15 exactly as printed, ``A = 4.894``: the
    density per hertz (``"one-sided Hz"``). ``"one-sided rad/s"`` is the textbook form,
    ``A = alpha g^2 = 0.779`` (``A / 2 pi``), and ``"two-sided G3"`` the two-sided
    ``(1/2 pi) integral`` convention of Eq G3 (``A / 2``), the one a filter driven by unit
    white noise follows.

    Parameters
    ----------
    omega : array_like
        Angular frequency, rad/s (positive).
    h_w : float
        Significant wave height, m (positive).
    convention : str
        A key of :data:`~hoverlib.sea.CONVENTIONS`; default ``"one-sided Hz"``, the thesis's.

    Returns
    -------
    ndarray
        ``S(w)`` in ``convention`` (m^2 s, per the convention's unit of frequency).

    Examples
    --------
    >>> from hoverlib import sea
    >>> round(float(sea.pierson_moskowitz(1.2, 1.1)), 3)
    0.57
    >>> round(float(sea.pierson_moskowitz(1.2, 1.1, convention="one-sided rad/s")), 4)
    0.0907
    """
    check_choice(convention, CONVENTIONS, "convention")
    h = check_h_w(h_w)
    w = check_omega(omega)
    B = B_PM / h**2
    with np.errstate(under="ignore"):
        S = A_PM / w**5 * np.exp(-B / w**4)
    if convention == THESIS_CONVENTION:
        return S
    return S * (CONVENTIONS[THESIS_CONVENTION] / CONVENTIONS[convention])


def peak_frequency(h_w: float) -> float:
    """The frequency (rad/s) of the peak of Eq 8.15: ``(4 B / 5)^(1/4)``."""
    h = check_h_w(h_w)
    return (0.8 * B_PM / h**2) ** 0.25


def spectral_variance(h_w: float, convention: str = "one-sided Hz") -> float:
    """Variance ``m0`` (m^2) of the sea of Eq 8.15 in ``convention`` (:data:`~hoverlib.sea.CONVENTIONS`).

    ``integral_0^inf A w^-5 exp(-B w^-4) dw = A / (4 B)``, times the convention's
    factor. ``4 sqrt(m0)`` is the significant wave height the spectrum implies:
    ``1.001 h_w`` per hertz, ``2.509 h_w`` per rad/s (see the module docstring).
    """
    check_choice(convention, CONVENTIONS, "convention")
    h = check_h_w(h_w)
    return CONVENTIONS[convention] * A_PM * h**2 / (4.0 * B_PM)


def significant_wave_height(
    spectrum: Callable[[np.ndarray], np.ndarray] | control.TransferFunction,
    convention: str = "one-sided Hz",
) -> float:
    """Significant wave height ``4 sqrt(m0)`` (m) of a spectrum, integrated numerically.

    Parameters
    ----------
    spectrum : callable or control.TransferFunction
        Either a function of ``w`` (rad/s, positive array) returning the spectral
        density (for example ``lambda w: pierson_moskowitz(w, 2.0)``), or a sea
        filter ``D(s)`` (:func:`~hoverlib.sea.sea_filter`), whose ``|D(jw)|^2`` is the
        spectrum of the white noise it shapes (Eq 8.16a); its integral is then
        exact, ``pi ||D||_2^2`` from the controllability Gramian.
    convention : str
        How the density is normalised (:data:`~hoverlib.sea.CONVENTIONS`): the default,
        ``"one-sided Hz"``, is the one in which Eq 8.15's ``h_w`` is the
        significant height; ``"two-sided G3"`` is the ``(1/2 pi)`` two-sided
        convention of Eq G3, which a simulation driven by unit white noise
        follows (it gives ``sqrt(2)`` times the height of ``"one-sided Hz"``).

    Returns
    -------
    float
        ``4 sqrt(c integral_0^inf S(w) dw)``, ``c`` from :data:`~hoverlib.sea.CONVENTIONS`.

    Raises
    ------
    ValueError
        For an unknown convention, an unstable or improper filter, a spectrum
        that is negative or not finite, or an integral that does not converge.

    Examples
    --------
    >>> from hoverlib import sea
    >>> round(sea.significant_wave_height(lambda w: sea.pierson_moskowitz(w, 1.1)), 3)
    1.101
    """
    check_choice(convention, CONVENTIONS, "convention")
    if isinstance(spectrum, control.LTI):
        check_filter(spectrum, "spectrum")
        # integral_0^inf |D(jw)|^2 dw = pi ||D||_2^2, the H2 norm from the controllability Gramian
        ss = control.ss(spectrum)
        X = scipy.linalg.solve_continuous_lyapunov(ss.A, -ss.B @ ss.B.T)
        m0 = CONVENTIONS[convention] * math.pi * float((ss.C @ X @ ss.C.T)[0, 0])
        return 4.0 * math.sqrt(m0)
    if callable(spectrum):

        def func(w: float) -> float:
            v = np.asarray(spectrum(np.array([w])), dtype=float).reshape(-1)[0]
            if not math.isfinite(v) or v < 0:
                raise ValueError(f"spectrum({w!r}) = {v!r}: a spectral density must be finite and non-negative")
            return float(v)

        scale = 1.0
    else:
        raise ValueError(f"spectrum must be a callable of omega or a control.TransferFunction, got {type(spectrum)}")
    pieces = [0.0, 0.5 * scale, scale, 2 * scale, 5 * scale, 20 * scale]
    total = 0.0
    for lo, hi in zip(pieces[:-1], pieces[1:], strict=True):
        total += scipy.integrate.quad(func, lo, hi, limit=200, epsabs=0.0, epsrel=1e-10)[0]
    tail, err = scipy.integrate.quad(func, pieces[-1], np.inf, limit=200, epsabs=0.0, epsrel=1e-10)
    if not math.isfinite(tail) or (tail > 0 and err > 1e-6 * (total + tail)):
        raise ValueError("the spectrum's integral does not converge (does it fall faster than 1/w at high w?)")
    m0 = CONVENTIONS[convention] * (total + tail)
    return 4.0 * math.sqrt(m0)


def beaufort_table() -> pd.DataFrame:
    """Table 8.1's Beaufort numbers and wave heights, with the PM peak frequency and implied heights.

    Columns: ``beaufort``, ``wave_height_m`` (as printed), ``peak_rad_s``
    (:func:`~hoverlib.sea.peak_frequency`), and ``H_s`` of Eq 8.15 in each convention of
    :data:`~hoverlib.sea.CONVENTIONS` (``H_s one-sided Hz`` etc., m).
    """
    t = data.load_table_8_1()[["beaufort", "wave_height_m"]].copy()
    t["peak_rad_s"] = [peak_frequency(h) for h in t["wave_height_m"]]
    for c in CONVENTIONS:
        t[f"H_s {c}"] = [4.0 * math.sqrt(spectral_variance(h, c)) for h in t["wave_height_m"]]
    return t
