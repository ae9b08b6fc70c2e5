"""ISO 2631 (1974): the vertical ``a_z`` boundaries of Fig 9.1 and the exposure a spectrum allows.

The thesis (§9.1, Table 9.1) judges its controlled craft against the *Not-to-Exceed*
curves of ISO 2631 (1974, Fig 9.1). This module holds them as functions over arrays:
:func:`~hoverlib.ride.iso2631_1974_fdp` (the fatigue-decreased proficiency boundary),
:func:`~hoverlib.ride.iso2631_1974_exposure_limit` (twice it) and :func:`~hoverlib.ride.iso2631_1974_reduced_comfort`
(it divided by 3.15), 1-80 Hz and 1 min - 24 h, and :func:`~hoverlib.ride.allowable_exposure_1974`,
the exposure time a measured one-third-octave spectrum
(:func:`hoverlib.ride.third_octave_spectrum`) allows.

The curves are stored as their nine 4-8 Hz levels (``data/iso2631_1974_fdp_levels.csv``)
and the shape the standard gives them (flat 4-8 Hz, rising as ``f**-0.5`` below 4 Hz
and as ``f`` above 8 Hz). **Provenance:** no public copy of the 1974 standard's table
could be found (``data/README.md`` lists the searches); the levels are a
transcription of the standard's table and are unverified, except where the
``public_check`` column cites a document that states the level; a result that uses them
should say so. Below 1 Hz the 1974 curves do not apply; the
standard that replaced them is :mod:`hoverlib.ride.iso2631_1997`.

Units: frequencies in Hz (``f_hz``), accelerations in m/s^2 rms, exposures in hours
(``exposure_h``).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import pandas as pd

from hoverlib.ride.checks import check_array, check_positive
from hoverlib.ride.third_octave import ThirdOctaveSpectrum, third_octave_from_psd, third_octave_spectrum
from hoverlib.tables import Column, Schema, load_schema

__all__ = [
    "F_RANGE_1974_HZ",
    "EXPOSURE_RANGE_1974_H",
    "REDUCED_COMFORT_DIVISOR",
    "EXPOSURE_LIMIT_FACTOR",
    "load_iso2631_1974_levels",
    "iso2631_1974_fdp",
    "iso2631_1974_exposure_limit",
    "iso2631_1974_reduced_comfort",
    "AllowableExposure",
    "allowable_exposure_1974",
    "assess_1974",
]

#: Frequency range of the 1974 curves (Hz): one-third-octave centres 1 to 80 Hz.
F_RANGE_1974_HZ = (1.0, 80.0)
#: Exposure range of the 1974 curves (h): 1 min to 24 h.
EXPOSURE_RANGE_1974_H = (1.0 / 60.0, 24.0)
#: The reduced-comfort boundary is the fatigue-decreased proficiency boundary divided by 3.15 (-10 dB).
REDUCED_COMFORT_DIVISOR = 3.15
#: The exposure limit is twice the fatigue-decreased proficiency boundary (+6 dB).
EXPOSURE_LIMIT_FACTOR = 2.0

_REL = 1e-9  # float slack on range ends (1/60 h, 80 Hz)


def _check_decreasing_exposure(p) -> None:  # noqa: ANN001 (data._Parsed)
    t, a = p.column("exposure_h"), p.column("a_flat_m_s2")
    for i in range(1, len(t)):
        if not t[i] < t[i - 1]:
            p.fail(i, "exposure_h", f"{t[i]} h does not decrease on the previous row (24 h first, 1 min last)")
        if not a[i] > a[i - 1]:
            p.fail(i, "a_flat_m_s2", f"{a[i]} m/s^2 does not increase as the exposure shortens")


_SCHEMA_1974 = Schema(
    "iso2631_1974_fdp_levels.csv",
    "ISO 2631:1974 fatigue-decreased proficiency boundary, a_z, 4-8 Hz level per exposure time",
    (
        Column("exposure", "str", ""),
        Column("exposure_h", "float", "h", 0.0, 24.0, min_exclusive=True, why="the standard covers 1 min to 24 h"),
        Column("a_flat_m_s2", "float", "m/s^2", 0.0, 10.0, min_exclusive=True, why="an rms acceleration level"),
        Column("public_check", "str", ""),
    ),
    key=("exposure",),
    n_rows=9,
    checks=(_check_decreasing_exposure,),
)


def load_iso2631_1974_levels(path: str | Path | None = None) -> pd.DataFrame:
    """The 4-8 Hz levels of the ISO 2631:1974 fatigue-decreased proficiency boundary.

    Columns ``exposure`` (as the standard labels it, "24 h" .. "1 min"),
    ``exposure_h``, ``a_flat_m_s2`` (rms, vertical a_z) and ``public_check``
    (the document that states the level, or ``unverified``; see ``data/README.md``).

    Raises
    ------
    hoverlib.tables.DataValidationError
        If the file does not match its schema (nine rows, exposures decreasing,
        levels increasing).
    """
    return load_schema(_SCHEMA_1974, path)


@functools.cache
def _levels_1974() -> tuple[np.ndarray, np.ndarray]:
    t = load_iso2631_1974_levels()
    # ascending in exposure for np.interp
    return t["exposure_h"].to_numpy()[::-1].copy(), t["a_flat_m_s2"].to_numpy()[::-1].copy()


# --------------------------------------------------------------------------- the boundaries


def _shape_1974(f: np.ndarray) -> np.ndarray:
    """The 1974 curves relative to their 4-8 Hz level: ``sqrt(4/f)`` below 4 Hz, 1, ``f/8`` above 8 Hz."""
    return np.where(f < 4.0, np.sqrt(4.0 / np.maximum(f, 1e-300)), np.where(f > 8.0, f / 8.0, 1.0))


def _outside(x: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """Where ``x`` lies outside ``[lo, hi]`` by more than the float slack :data:`_REL`."""
    return (x < lo * (1 - _REL)) | (x > hi * (1 + _REL))


def _within(name: str, x: object, lo: float, hi: float, outside: str) -> np.ndarray:
    """``x`` positive and within ``[lo, hi]`` (clipped to it); else ``"<name> = <value> <outside>"``."""
    a = check_positive(name, x)
    bad = _outside(a, lo, hi)
    if np.any(bad):
        raise ValueError(f"{name} = {a[bad].ravel()[0]:g} {outside}")
    return np.clip(a, lo, hi)


def _check_f_1974(f_hz: object) -> np.ndarray:
    lo, hi = F_RANGE_1974_HZ
    return _within("f_hz", f_hz, lo, hi, f"Hz is outside the ISO 2631:1974 curves ({lo:g}-{hi:g} Hz); below 1 Hz "
                   "use the ISO 2631-1:1997 motion-sickness weighting W_f (hoverlib.ride.wf) instead")  # fmt: skip


def _check_exposure_1974(exposure_h: object) -> np.ndarray:
    lo, hi = EXPOSURE_RANGE_1974_H
    return _within("exposure_h", exposure_h, lo, hi,
                   f"h is outside the ISO 2631:1974 exposure times (1 min = {lo:.4g} h to {hi:g} h)")  # fmt: skip


def iso2631_1974_fdp(f_hz: object, exposure_h: object) -> np.ndarray:
    """ISO 2631:1974 fatigue-decreased proficiency boundary, vertical ``a_z``, in m/s^2 rms.

    The boundary (Fig 9.1 of the thesis) is flat between 4 and 8 Hz, rises as
    ``f**-0.5`` (3 dB per octave) below 4 Hz and as ``f`` (6 dB per octave)
    above 8 Hz. Its 4-8 Hz level is tabulated for the nine exposure times
    24 h, 16 h, 8 h, 4 h, 2.5 h, 1 h, 25 min, 16 min and 1 min
    (:func:`~hoverlib.ride.load_iso2631_1974_levels`); **between tabulated exposure times the
    level is interpolated log-log** (linear in ``log a`` against ``log T``), as
    the standard's curves are drawn on logarithmic axes.

    The levels are a transcription of the 1974 table, unverified except
    where ``public_check`` cites a document that states them (see the
    module docstring).

    Parameters
    ----------
    f_hz : array_like
        Frequency, 1 to 80 Hz (one-third-octave centres or anything between).
    exposure_h : array_like
        Exposure time in hours, 1/60 (1 min) to 24; broadcast against ``f_hz``.

    Returns
    -------
    ndarray
        rms acceleration of the boundary (m/s^2), shape of the broadcast inputs.

    Raises
    ------
    ValueError
        For a frequency outside 1-80 Hz (the 1974 curves do not apply below
        1 Hz; use :func:`hoverlib.ride.wf`), an exposure outside 1 min - 24 h, or NaN.

    Examples
    --------
    >>> from hoverlib import ride
    >>> float(ride.iso2631_1974_fdp(6.3, 8.0))
    0.315
    >>> float(ride.iso2631_1974_fdp(1.0, 8.0))  # twice the 4-8 Hz level at 1 Hz
    0.63
    """
    f = _check_f_1974(f_hz)
    t = _check_exposure_1974(exposure_h)
    f, t = np.broadcast_arrays(f, t)
    t_tab, a_tab = _levels_1974()
    level = np.exp(np.interp(np.log(t), np.log(t_tab), np.log(a_tab)))
    return level * _shape_1974(f)


def iso2631_1974_exposure_limit(f_hz: object, exposure_h: object) -> np.ndarray:
    """ISO 2631:1974 exposure limit: twice (+6 dB) the fatigue-decreased proficiency boundary (m/s^2 rms).

    Same arguments, ranges and errors as :func:`~hoverlib.ride.iso2631_1974_fdp`.
    """
    return EXPOSURE_LIMIT_FACTOR * iso2631_1974_fdp(f_hz, exposure_h)


def iso2631_1974_reduced_comfort(f_hz: object, exposure_h: object) -> np.ndarray:
    """ISO 2631:1974 reduced-comfort boundary: the fatigue-decreased proficiency boundary / 3.15 (-10 dB).

    Same arguments, ranges and errors as :func:`~hoverlib.ride.iso2631_1974_fdp`.
    """
    return iso2631_1974_fdp(f_hz, exposure_h) / REDUCED_COMFORT_DIVISOR


_BOUNDARY_FACTOR = {"fdp": 1.0, "exposure limit": EXPOSURE_LIMIT_FACTOR, "reduced comfort": 1 / REDUCED_COMFORT_DIVISOR}


@dataclass(frozen=True)
class AllowableExposure:
    """The exposure time a one-third-octave spectrum allows under an ISO 2631:1974 boundary.

    Attributes
    ----------
    hours : float
        The allowed exposure (h), limited to the standard's range: ``1/60`` when
        even the 1-min boundary is exceeded (``below_range``), ``24`` when the
        24-h boundary is not reached (``above_range``).
    limiting_f_hz : float
        Band that sets it (NaN if no band was assessed).
    boundary : str
        ``"fdp"``, ``"exposure limit"`` or ``"reduced comfort"``.
    bands : DataFrame
        Per assessed band: ``f_hz``, ``a_rms_m_s2``, ``hours`` (that band's own
        limit, NaN above range), ``below_range``, ``above_range``.
    excluded_f_hz : tuple of float
        Bands outside 1-80 Hz that the 1974 curves do not cover (never silently
        dropped: listed here).
    spectrum : ThirdOctaveSpectrum or None
        The one-third-octave spectrum assessed, when :func:`~hoverlib.ride.assess_1974` computed it.
    """

    hours: float
    limiting_f_hz: float
    below_range: bool
    above_range: bool
    boundary: str
    bands: pd.DataFrame = field(repr=False)
    excluded_f_hz: tuple[float, ...] = ()
    spectrum: ThirdOctaveSpectrum | None = field(default=None, repr=False)

    def plot(self, ax=None):  # noqa: ANN001, ANN201 (matplotlib)
        """The assessed band rms (markers) against the boundary at the allowed exposure (line); returns the axes."""
        import matplotlib.pyplot as plt

        ax = plt.gca() if ax is None else ax
        f = self.bands["f_hz"].to_numpy()
        a = self.bands["a_rms_m_s2"].to_numpy()
        keep = a > 0
        ax.loglog(f[keep], a[keep], "o", ms=4, color="0.2", label="band rms")
        if f.size and math.isfinite(self.hours):
            grid = np.geomspace(max(f.min(), F_RANGE_1974_HZ[0]), min(f.max(), F_RANGE_1974_HZ[1]), 200)
            curve = iso2631_1974_fdp(grid, self.hours) * _BOUNDARY_FACTOR[self.boundary]
            ax.loglog(grid, curve, "k--", lw=1.2, label=f"{self.boundary} boundary at {self}")
        ax.set(xlabel="frequency (Hz)", ylabel="rms acceleration (m/s²)")
        ax.legend(fontsize=7, loc="best")
        return ax

    def __str__(self) -> str:
        if self.below_range:
            return "< 1 min"
        if self.above_range:
            return "> 24 h"
        h = self.hours
        return f"{60 * h:.2g} min" if h < 1 else f"{h:.2g} h"


def allowable_exposure_1974(
    f_hz: object, a_rms_m_s2: object, *, boundary: str = "fdp", outside: str = "raise"
) -> AllowableExposure:
    """Longest exposure for which every band of a spectrum stays below an ISO 2631:1974 boundary.

    The 1974 standard assesses a one-third-octave spectrum band by band: the
    exposure allowed is set by the band that comes closest to its curve. For
    each band the boundary (:func:`~hoverlib.ride.iso2631_1974_fdp` times the factor of
    ``boundary``) is inverted for the exposure time by the same log-log
    interpolation between the tabulated times.

    Parameters
    ----------
    f_hz, a_rms_m_s2 : array_like
        One-third-octave centres (Hz) and the band rms accelerations (m/s^2), same shape.
    boundary : {"fdp", "exposure limit", "reduced comfort"}
    outside : {"raise", "report"}
        What to do with bands outside 1-80 Hz: raise a ``ValueError``, or leave
        them out of the assessment and list them in ``excluded_f_hz``.

    Raises
    ------
    ValueError
        On mismatched shapes, a negative or non-finite acceleration, a
        non-positive frequency, an unknown ``boundary``/``outside``, or (with
        ``outside="raise"``) a band outside 1-80 Hz.
    """
    if boundary not in _BOUNDARY_FACTOR:
        raise ValueError(f"boundary must be one of {list(_BOUNDARY_FACTOR)}, got {boundary!r}")
    if outside not in ("raise", "report"):
        raise ValueError(f"outside must be 'raise' or 'report', got {outside!r}")
    f = check_positive("f_hz", f_hz).ravel()
    a = check_array("a_rms_m_s2", a_rms_m_s2).ravel()
    if f.shape != a.shape:
        raise ValueError(f"f_hz has {f.size} bands but a_rms_m_s2 has {a.size}")
    if np.any(a < 0):
        raise ValueError("a_rms_m_s2 must not be negative")
    lo, hi = F_RANGE_1974_HZ
    inside = ~_outside(f, lo, hi)
    if outside == "raise" and not np.all(inside):
        raise ValueError(
            f"band(s) at {f[~inside].tolist()} Hz lie outside the 1974 curves ({lo:g}-{hi:g} Hz); "
            "pass outside='report' to assess the others and list these"
        )
    fi, ai = np.clip(f[inside], lo, hi), a[inside]
    t_tab, a_tab = _levels_1974()
    level = ai / (_shape_1974(fi) * _BOUNDARY_FACTOR[boundary])  # the 4-8 Hz level each band needs
    # invert the log-log interpolation: levels rise as exposure falls
    la, lt = np.log(a_tab[::-1]), np.log(t_tab[::-1])
    with np.errstate(divide="ignore"):
        ll = np.log(level)
    below = level > a_tab.max() * (1 + _REL)
    above = level < a_tab.min() * (1 - _REL)
    hours = np.where(below | above, np.nan, np.exp(np.interp(ll, la, lt)))
    bands = pd.DataFrame(
        {"f_hz": fi, "a_rms_m_s2": ai, "hours": hours, "below_range": below, "above_range": above}
    )
    excluded = tuple(float(x) for x in f[~inside])
    if fi.size == 0:
        return AllowableExposure(math.nan, math.nan, False, False, boundary, bands, excluded)
    if np.any(below):
        i = int(np.argmax(np.where(below, level, -np.inf)))
        return AllowableExposure(EXPOSURE_RANGE_1974_H[0], float(fi[i]), True, False, boundary, bands, excluded)
    if np.all(above):
        i = int(np.argmax(level))
        return AllowableExposure(EXPOSURE_RANGE_1974_H[1], float(fi[i]), False, True, boundary, bands, excluded)
    i = int(np.nanargmin(hours))
    return AllowableExposure(float(hours[i]), float(fi[i]), False, False, boundary, bands, excluded)


def assess_1974(
    *,
    psd: tuple[object, object] | None = None,
    record: tuple[object, object] | None = None,
    f_min_hz: float = F_RANGE_1974_HZ[0],
    f_max_hz: float = F_RANGE_1974_HZ[1],
    boundary: str = "fdp",
    resolution: int = 40,
) -> AllowableExposure:
    """The ISO 2631:1974 assessment of a vertical vibration in one call: the exposure time it allows.

    The one-third-octave band rms of the vibration (:func:`~hoverlib.ride.third_octave_from_psd` of a
    power spectral density, or :func:`~hoverlib.ride.third_octave_spectrum` of a record), assessed band
    by band against the boundary (:func:`~hoverlib.ride.allowable_exposure_1974`). The bands are those
    whose centres lie in ``[f_min_hz, f_max_hz]``, by default the whole range of the
    1974 curves (1-80 Hz); the data must cover them (a record sampled fast enough, a
    density whose grid reaches the bands' edges), else the error says which bands to keep.

    Parameters
    ----------
    psd : (f_hz, S), optional
        A one-sided acceleration spectral density ((m/s^2)^2/Hz) on a strictly increasing
        grid (Hz).
    record : (t_s, a), optional
        A uniformly sampled acceleration record (s, m/s^2). Give ``psd`` or ``record``.
    f_min_hz, f_max_hz : float
        The band centres assessed, inside 1-80 Hz.
    boundary : {"fdp", "exposure limit", "reduced comfort"}
    resolution : int
        Frequency bins per band for a record (:func:`~hoverlib.ride.third_octave_spectrum`).

    Returns
    -------
    AllowableExposure
        The allowed exposure, the limiting band and the spectrum assessed (``.spectrum``);
        ``.plot()`` draws the bands against the boundary.

    Raises
    ------
    ValueError
        If neither or both of ``psd`` and ``record`` are given, the band range is outside
        1-80 Hz or beyond the data, and as the functions it calls.

    Examples
    --------
    >>> import numpy as np
    >>> from hoverlib import ride
    >>> f = np.linspace(0.5, 100.0, 20000)
    >>> r = ride.assess_1974(psd=(f, np.full(f.size, 0.1)))  # 0.1 (m/s^2)^2/Hz, flat
    >>> print(r, "limited by the band at", round(r.limiting_f_hz, 1), "Hz")
    5.3 h limited by the band at 7.9 Hz
    """
    if (psd is None) == (record is None):
        raise ValueError("give the vibration as psd=(f_hz, S) or as record=(t_s, a), one of the two")
    lo, hi = F_RANGE_1974_HZ
    if _outside(np.array([f_min_hz, f_max_hz], dtype=float), lo, hi).any() or not f_min_hz <= f_max_hz:
        raise ValueError(f"f_min_hz = {f_min_hz:g}, f_max_hz = {f_max_hz:g} Hz: the 1974 curves cover {lo:g}-{hi:g} Hz")
    if psd is not None:
        f, S = psd
        spec = third_octave_from_psd(f, S, f_min_hz=f_min_hz, f_max_hz=f_max_hz)
    else:
        t, a = record
        spec = third_octave_spectrum(t, a, f_min_hz=f_min_hz, f_max_hz=f_max_hz, resolution=resolution)
    result = allowable_exposure_1974(spec.f_hz, spec.rms, boundary=boundary)
    return replace(result, spectrum=spec)
