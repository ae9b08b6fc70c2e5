"""One-third-octave band spectra of a record or of a spectral density (base-ten bands, IEC 61260, as ISO 2631 uses).

The ISO 2631:1974 boundaries (:mod:`hoverlib.ride.iso2631_1974`) assess a spectrum band by
band in one-third octaves: :func:`~hoverlib.ride.third_octave_bands` are the bands whose centres lie
in a range, :func:`~hoverlib.ride.third_octave_spectrum` the band rms of a uniformly sampled record and
:func:`~hoverlib.ride.third_octave_from_psd` those of a one-sided power spectral density
(:class:`~hoverlib.ride.ThirdOctaveSpectrum`, which draws itself). Frequencies in Hz.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from hoverlib.ride.checks import check_array, check_grid, check_on_grid, check_positive
from hoverlib.ride.iso2631_1997 import integrate_psd

__all__ = [
    "third_octave_bands",
    "ThirdOctaveSpectrum",
    "third_octave_spectrum",
    "third_octave_from_psd",
]

_NOMINAL = (1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0)


def third_octave_bands(f_min_hz: float, f_max_hz: float) -> pd.DataFrame:
    """The base-10 one-third-octave bands whose centres lie in ``[f_min_hz, f_max_hz]``.

    Band ``n`` has exact centre ``10**(n/10)`` Hz and edges ``centre * 10**(-+1/20)``
    (IEC 61260 base-ten bands, as ISO 2631 uses); ``nominal_hz`` is the
    preferred-number label the standards print (1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8 per decade).

    Raises
    ------
    ValueError
        Unless ``0 < f_min_hz <= f_max_hz`` (finite).
    """
    lo, hi = (float(x) for x in check_positive("band limits", [f_min_hz, f_max_hz]))
    if lo > hi:
        raise ValueError(f"f_min_hz = {lo:g} is above f_max_hz = {hi:g}")
    # a nominal label (0.8, 6.3, ...) lies within 1.2 % of its exact centre: 0.05 of a band
    n = np.arange(math.ceil(10 * math.log10(lo) - 0.05), math.floor(10 * math.log10(hi) + 0.05) + 1)
    centre = 10.0 ** (n / 10)
    nominal = [_NOMINAL[k % 10] * 10.0 ** (k // 10) for k in n]
    return pd.DataFrame(
        {"band": n, "nominal_hz": nominal, "centre_hz": centre,
         "lower_hz": centre * 10 ** (-1 / 20), "upper_hz": centre * 10 ** (1 / 20)}
    )


@dataclass(frozen=True)
class ThirdOctaveSpectrum:
    """Band rms of a record in base-10 one-third octaves; ``sum(rms**2)`` is the record's mean square in range.

    Attributes
    ----------
    bands : DataFrame
        :func:`~hoverlib.ride.third_octave_bands` plus ``rms`` (in the record's unit).
    duration_s : float
        Averaging time of the rms (the record length); NaN for a spectrum computed from
        a spectral density (:func:`~hoverlib.ride.third_octave_from_psd`), which is an expectation.
    total_rms : float
        rms of the whole record (all frequencies), or of the spectral density over its grid.
    label : str
    """

    bands: pd.DataFrame
    duration_s: float
    total_rms: float
    label: str = ""

    @property
    def f_hz(self) -> np.ndarray:
        """Exact band centres (Hz)."""
        return self.bands["centre_hz"].to_numpy()

    @property
    def rms(self) -> np.ndarray:
        """Band rms values."""
        return self.bands["rms"].to_numpy()

    def plot(self, ax=None, **kw):  # noqa: ANN001, ANN201 (matplotlib)
        """Draw the band rms as a step line with markers on log-log axes; returns the axes."""
        import matplotlib.pyplot as plt

        ax = plt.gca() if ax is None else ax
        kw.setdefault("marker", "o")
        kw.setdefault("label", self.label or None)
        keep = self.rms > 0
        ax.loglog(self.f_hz[keep], self.rms[keep], **kw)
        return ax


def third_octave_spectrum(
    t_s: object, a: object, *, f_min_hz: float, f_max_hz: float, resolution: int = 40, label: str = ""
) -> ThirdOctaveSpectrum:
    """One-third-octave band rms of a uniformly sampled record, from its energy spectrum.

    The record (length ``T``) is Fourier transformed with enough zero padding
    that every band holds at least ``resolution`` frequency bins; the energy in
    each band divided by ``T`` is the band's mean square (Parseval: the band
    mean squares of all frequencies add up to the record's mean square). This
    is the rms a bank of ideal one-third-octave filters would average over the
    record.

    Raises
    ------
    ValueError
        For a non-uniform or non-increasing time grid, mismatched lengths, NaN,
        fewer than 8 samples, a ``resolution`` that is not a positive integer, or
        band limits beyond the Nyquist frequency.
    """
    t = check_array("t_s", t_s)
    x = check_array("a", a)
    if t.ndim != 1 or t.shape != x.shape:
        raise ValueError(f"t_s and a must be 1-D of one length, got {t.shape} and {x.shape}")
    if isinstance(resolution, bool) or not isinstance(resolution, (int, np.integer)) or resolution < 1:
        raise ValueError(f"resolution (frequency bins per band) must be a positive integer, got {resolution!r}")
    if t.size < 8:
        raise ValueError("a record of at least 8 samples is needed")
    dt = np.diff(t)
    if np.any(dt <= 0) or not np.allclose(dt, dt[0], rtol=1e-6, atol=0):
        raise ValueError("t_s must be uniformly spaced and increasing")
    dt0 = float(dt.mean())
    duration = dt0 * t.size
    if f_max_hz * 10 ** (1 / 20) > 0.5 / dt0:
        raise ValueError(f"f_max_hz = {f_max_hz:g} Hz: its band reaches beyond the Nyquist frequency {0.5 / dt0:g} Hz")
    bands = third_octave_bands(f_min_hz, f_max_hz)
    width = float((bands["upper_hz"] - bands["lower_hz"]).min())
    n_fft = max(t.size, int(2 ** math.ceil(math.log2(resolution / (width * dt0)))))
    spec = np.fft.rfft(x, n_fft) * dt0  # continuous-time Fourier transform samples
    f = np.fft.rfftfreq(n_fft, dt0)
    esd = 2.0 * np.abs(spec) ** 2  # one-sided energy spectral density (unit^2 s / Hz)
    df = f[1] - f[0]
    ms = []
    for lo, hi in zip(bands["lower_hz"], bands["upper_hz"], strict=True):
        sel = (f >= lo) & (f < hi)
        ms.append(esd[sel].sum() * df / duration)
    out = bands.copy()
    out["rms"] = np.sqrt(ms)
    return ThirdOctaveSpectrum(out, duration, float(np.sqrt(np.mean(x**2))), label)


def third_octave_from_psd(
    f_hz: object, psd: object, *, f_min_hz: float, f_max_hz: float, label: str = ""
) -> ThirdOctaveSpectrum:
    """One-third-octave band rms of a one-sided power spectral density: ``rms^2 = integral_band S(f) df``.

    The density is integrated over each band's edges by the trapezoidal rule on its
    grid, the band edges linearly interpolated (as
    :func:`hoverlib.ride.weighted_rms` integrates). The grid should resolve
    each band (several frequencies per band): a coarser one is integrated as the
    straight lines between its points.

    Parameters
    ----------
    f_hz : array_like
        Strictly increasing positive frequencies (Hz).
    psd : array_like
        One-sided power spectral density on ``f_hz`` (unit^2/Hz), non-negative.
    f_min_hz, f_max_hz : float
        The bands whose centres lie in this range (:func:`~hoverlib.ride.third_octave_bands`); every band
        must lie inside the grid.
    label : str

    Raises
    ------
    ValueError
        For a bad grid, a mismatched, negative or non-finite density, or a band that
        reaches beyond the grid (the message names the band and the grid).

    Examples
    --------
    >>> import numpy as np
    >>> from hoverlib import ride
    >>> f = np.linspace(0.5, 20.0, 4000)
    >>> s = ride.third_octave_from_psd(f, np.full(f.size, 0.01), f_min_hz=1.0, f_max_hz=10.0)
    >>> round(float(s.rms[s.bands["nominal_hz"] == 4.0][0] ** 2), 5)  # 0.01 (m/s^2)^2/Hz x 0.919 Hz
    0.00919
    """
    f = check_grid("f_hz", f_hz)
    S = check_on_grid("psd", psd, f)
    bands = third_octave_bands(f_min_hz, f_max_hz)
    lo, hi = float(bands["lower_hz"].iloc[0]), float(bands["upper_hz"].iloc[-1])
    if lo < f[0] * (1 - 1e-12) or hi > f[-1] * (1 + 1e-12):
        raise ValueError(
            f"the bands {bands['nominal_hz'].iloc[0]:g}-{bands['nominal_hz'].iloc[-1]:g} Hz reach from {lo:.4g} to "
            f"{hi:.4g} Hz, beyond the density's grid [{f[0]:.4g}, {f[-1]:.4g}] Hz: narrow f_min_hz/f_max_hz or "
            "extend the grid"
        )
    ms = [integrate_psd(f, S, max(a, f[0]), min(b, f[-1])) for a, b in zip(bands["lower_hz"], bands["upper_hz"],
                                                                          strict=True)]  # fmt: skip
    out = bands.copy()
    out["rms"] = np.sqrt(ms)
    total = math.sqrt(integrate_psd(f, S, f[0], f[-1]))
    return ThirdOctaveSpectrum(out, math.nan, total, label)
