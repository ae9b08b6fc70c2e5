"""ISO 2631-1:1997: the frequency weightings, the weighted rms, the dose values and the comfort reactions.

The standard that replaced the 1974 curves of Fig 9.1 (:mod:`hoverlib.ride.iso2631_1974`),
built from its own definitions:

* the frequency weightings from its Annex A (band-limiting high- and low-pass,
  acceleration-velocity transition, upward step): :class:`~hoverlib.ride.Weighting`, :func:`~hoverlib.ride.wk`,
  :func:`~hoverlib.ride.wf`, :func:`~hoverlib.ride.wd` (magnitudes) and :func:`~hoverlib.ride.wk_tf`,
  :func:`~hoverlib.ride.wf_tf`, :func:`~hoverlib.ride.wd_tf`
  (``control.TransferFunction`` in rad/s). The parameters are in
  ``data/iso2631_1997_weighting_parameters.csv`` and the standard's tabulated
  one-third-octave factors (its Table 3) in ``data/iso2631_1997_weighting_factors.csv``;
  ``tests/ride/test_ride.py`` checks the one against the other;
* the frequency-weighted rms ``a_w`` of a spectrum (§6.4.2, :func:`~hoverlib.ride.weighted_rms`);
* the vibration dose value (§6.3.2, :func:`~hoverlib.ride.vdv`, :func:`~hoverlib.ride.vdv_gaussian`), the motion
  sickness dose value (:func:`~hoverlib.ride.msdv`, :func:`~hoverlib.ride.msdv_stationary`) and the motion sickness
  incidence of its Annex D (:func:`~hoverlib.ride.motion_sickness_incidence`);
* the likely comfort reactions of its Annex C (:func:`~hoverlib.ride.comfort_reactions`,
  ``data/iso2631_1997_comfort.csv``).

Units: frequencies in Hz (``f_hz``); accelerations in m/s^2 (rms where stated);
durations in seconds (``duration_s``); spectral densities one-sided per Hz.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from pathlib import Path

import control
import numpy as np
import pandas as pd

from hoverlib.ride.checks import check_array, check_grid, check_on_grid, check_positive, check_scalar
from hoverlib.tables import Column, Schema, load_schema

__all__ = [
    "MSI_KM",
    "load_iso2631_1997_parameters",
    "load_iso2631_1997_factors",
    "load_iso2631_1997_comfort",
    "Weighting",
    "weighting",
    "wk",
    "wd",
    "wf",
    "wk_tf",
    "wd_tf",
    "wf_tf",
    "weighted_rms",
    "vdv",
    "msdv",
    "vdv_gaussian",
    "msdv_stationary",
    "motion_sickness_incidence",
    "comfort_reactions",
]

# --------------------------------------------------------------------------- data files

#: ISO 2631-1:1997 Annex D: motion sickness incidence (% who may vomit) = K_m MSDV_z, K_m = 1/3
#: for a mixed population of unadapted adult men and women.
MSI_KM = 1.0 / 3.0


def _freq(name: str, allow_inf: bool = False) -> Column:
    return Column(name, "float", "Hz", 0.0, min_exclusive=True, allow_inf=allow_inf,
                  why="a corner frequency is positive (inf: stage absent)")


def _q(name: str) -> Column:
    return Column(name, "float", "-", 0.0, min_exclusive=True, why="a quality factor is positive")


_SCHEMA_1997_PARAMS = Schema(
    "iso2631_1997_weighting_parameters.csv",
    "ISO 2631-1:1997 Annex A, parameters of the frequency weightings",
    (
        Column("weighting", "str", ""),
        Column("use", "str", ""),
        _freq("f1_hz"), _q("Q1"), _freq("f2_hz"), _q("Q2"),
        _freq("f3_hz", allow_inf=True), _freq("f4_hz"), _q("Q4"),
        _freq("f5_hz", allow_inf=True), _q("Q5"), _freq("f6_hz", allow_inf=True), _q("Q6"),
        Column("K", "float", "-", 0.0, min_exclusive=True, why="a gain is positive"),
    ),
    key=("weighting",),
    n_rows=3,  # W_k, W_d, W_f
)

_SCHEMA_1997_FACTORS = Schema(
    "iso2631_1997_weighting_factors.csv",
    "ISO 2631-1:1997 Table 3, principal frequency weightings in one-third octaves (factor x 1000)",
    (
        Column("weighting", "str", ""),
        Column("band", "int", "-", -20, 30, why="one-third-octave band numbers 0.01 Hz .. 1 kHz"),
        Column("f_hz", "float", "Hz", 0.0, min_exclusive=True, why="a band centre is positive"),
        Column("factor_x1000", "float", "-", 0.0, 1100.0, min_exclusive=True, why="a weighting factor x 1000"),
    ),
    key=("weighting", "band"),
    n_rows=61,  # W_k in the 37 bands 0.1-400 Hz, W_f in the 24 bands 0.02-4 Hz
)

_SCHEMA_1997_COMFORT = Schema(
    "iso2631_1997_comfort.csv",
    "ISO 2631-1:1997 Annex C (C.2.3), likely comfort reactions to vibration in public transport",
    (
        Column("reaction", "str", ""),
        Column("lower_m_s2", "float", "m/s^2", 0.0, why="an rms acceleration"),
        Column("upper_m_s2", "float", "m/s^2", 0.0, min_exclusive=True, allow_inf=True, why="an rms acceleration"),
    ),
    key=("reaction",),
    n_rows=6,
)


def load_iso2631_1997_parameters(path: str | Path | None = None) -> pd.DataFrame:
    """Parameters of the ISO 2631-1:1997 weightings W_k, W_d, W_f (Annex A), one row each.

    ``f1_hz, Q1`` high-pass; ``f2_hz, Q2`` low-pass; ``f3_hz, f4_hz, Q4`` the
    acceleration-velocity transition; ``f5_hz, Q5, f6_hz, Q6`` the upward step;
    ``K`` the gain. ``inf`` means the stage is absent.

    Raises
    ------
    hoverlib.tables.DataValidationError
        If the file does not match its schema.
    """
    return load_schema(_SCHEMA_1997_PARAMS, path)


def load_iso2631_1997_factors(path: str | Path | None = None) -> pd.DataFrame:
    """The standard's tabulated one-third-octave weighting factors (x 1000) of W_k and W_f (Table 3).

    Columns ``weighting``, ``band`` (``f = 10**(band/10)`` Hz exactly),
    ``f_hz`` (the nominal centre of the standard's table) and ``factor_x1000`` (as the table gives it).

    Raises
    ------
    hoverlib.tables.DataValidationError
        If the file does not match its schema.
    """
    return load_schema(_SCHEMA_1997_FACTORS, path)


def load_iso2631_1997_comfort(path: str | Path | None = None) -> pd.DataFrame:
    """The likely comfort reactions of ISO 2631-1:1997 Annex C (overlapping ranges of a_w, m/s^2).

    Raises
    ------
    hoverlib.tables.DataValidationError
        If the file does not match its schema.
    """
    return load_schema(_SCHEMA_1997_COMFORT, path)


# --------------------------------------------------------------------------- the weightings (Annex A)


@dataclass(frozen=True)
class Weighting:
    """An ISO 2631-1:1997 frequency weighting from its Annex A definition.

    ``H(p) = K H_h(p) H_l(p) H_t(p) H_s(p)`` with ``p = j 2 pi f``:

    * band-limiting high-pass ``H_h = 1 / (1 + sqrt(2) w1/p + (w1/p)^2)`` (``Q1 = 1/sqrt(2)``);
    * band-limiting low-pass ``H_l = 1 / (1 + sqrt(2) p/w2 + (p/w2)^2)``;
    * acceleration-velocity transition ``H_t = (1 + p/w3) / (1 + p/(Q4 w4) + (p/w4)^2)``;
    * upward step ``H_s = (1 + p/(Q5 w5) + (p/w5)^2) / (1 + p/(Q6 w6) + (p/w6)^2) (w5/w6)^2``;

    ``w_i = 2 pi f_i``; an infinite ``f3`` drops the transition's numerator
    term, infinite ``f5, f6`` the whole step. Parameters from
    ``data/iso2631_1997_weighting_parameters.csv`` (:func:`~hoverlib.ride.weighting`).
    """

    name: str
    f1: float
    q1: float
    f2: float
    q2: float
    f3: float
    f4: float
    q4: float
    f5: float
    q5: float
    f6: float
    q6: float
    k: float = 1.0

    def __post_init__(self) -> None:
        for name in ("f1", "f2", "f4"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(
                    f"weighting {self.name!r}: {name} must be a positive, finite frequency (Hz), got {v!r}"
                )
        for name in ("f3", "f5", "f6"):  # inf drops the stage
            v = getattr(self, name)
            if math.isnan(v) or v <= 0:
                raise ValueError(f"weighting {self.name!r}: {name} must be a positive frequency (Hz) or inf, got {v!r}")
        if math.isinf(self.f5) != math.isinf(self.f6):
            raise ValueError(f"weighting {self.name!r}: f5 and f6 must both be finite or both inf (the upward step)")
        for name in ("q1", "q2", "q4", "q5", "q6", "k"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"weighting {self.name!r}: {name} must be positive and finite, got {v!r}")

    def tf(self) -> control.TransferFunction:
        """The weighting as a ``control.TransferFunction`` in rad/s (proper, stable, minimum phase)."""
        w1, w2, w3, w4 = (2 * np.pi * x for x in (self.f1, self.f2, self.f3, self.f4))
        hh = control.tf([1.0, 0.0, 0.0], [1.0, w1 / self.q1, w1**2])
        hl = control.tf([w2**2], [1.0, w2 / self.q2, w2**2])
        num_t = [w4**2] if math.isinf(w3) else [w4**2 / w3, w4**2]
        ht = control.tf(num_t, [1.0, w4 / self.q4, w4**2])
        sys = hh * hl * ht
        if not (math.isinf(self.f5) and math.isinf(self.f6)):
            w5, w6 = 2 * np.pi * self.f5, 2 * np.pi * self.f6
            # (1 + p/(Q5 w5) + p^2/w5^2) / (1 + p/(Q6 w6) + p^2/w6^2) (w5/w6)^2
            #   = (p^2 + w5 p/Q5 + w5^2) / (p^2 + w6 p/Q6 + w6^2)
            sys = sys * control.tf([1.0, w5 / self.q5, w5**2], [1.0, w6 / self.q6, w6**2])
        return self.k * sys

    def magnitude(self, f_hz: object) -> np.ndarray:
        """``|H(j 2 pi f)|`` at positive frequencies ``f_hz`` (any shape)."""
        f = check_positive("f_hz", f_hz)
        p = 2j * np.pi * f
        w1, w2, w3, w4 = (2 * np.pi * x for x in (self.f1, self.f2, self.f3, self.f4))
        h = p**2 / (p**2 + w1 * p / self.q1 + w1**2)
        h = h * w2**2 / (p**2 + w2 * p / self.q2 + w2**2)
        h = h * (1.0 if math.isinf(w3) else 1.0 + p / w3) / (1.0 + p / (self.q4 * w4) + (p / w4) ** 2)
        if not (math.isinf(self.f5) and math.isinf(self.f6)):
            w5, w6 = 2 * np.pi * self.f5, 2 * np.pi * self.f6
            h = h * (p**2 + w5 * p / self.q5 + w5**2) / (p**2 + w6 * p / self.q6 + w6**2)
        return self.k * np.abs(h)


@functools.cache
def weighting(name: str) -> Weighting:
    """The ISO 2631-1:1997 weighting ``name`` (``"Wk"``, ``"Wd"`` or ``"Wf"``) from its data row.

    Raises
    ------
    ValueError
        For an unknown name.
    """
    t = load_iso2631_1997_parameters().set_index("weighting")
    if name not in t.index:
        raise ValueError(f"unknown weighting {name!r}; known: {list(t.index)}")
    r = t.loc[name]
    return Weighting(
        name, r.f1_hz, r.Q1, r.f2_hz, r.Q2, r.f3_hz, r.f4_hz, r.Q4, r.f5_hz, r.Q5, r.f6_hz, r.Q6, r.K
    )


def wk(f_hz: object) -> np.ndarray:
    """ISO 2631-1:1997 weighting W_k (vertical: health, comfort, perception), magnitude at ``f_hz`` (Hz > 0)."""
    return weighting("Wk").magnitude(f_hz)


def wd(f_hz: object) -> np.ndarray:
    """ISO 2631-1:1997 weighting W_d (horizontal), magnitude at ``f_hz`` (Hz > 0)."""
    return weighting("Wd").magnitude(f_hz)


def wf(f_hz: object) -> np.ndarray:
    """ISO 2631-1:1997 weighting W_f (vertical, motion sickness, 0.1-0.5 Hz), magnitude at ``f_hz`` (Hz > 0)."""
    return weighting("Wf").magnitude(f_hz)


def wk_tf() -> control.TransferFunction:
    """W_k as a ``control.TransferFunction`` in rad/s: numerator degree 5, denominator 8
    (:meth:`~hoverlib.ride.Weighting.tf`)."""
    return weighting("Wk").tf()


def wd_tf() -> control.TransferFunction:
    """W_d as a ``control.TransferFunction`` in rad/s."""
    return weighting("Wd").tf()


def wf_tf() -> control.TransferFunction:
    """W_f as a ``control.TransferFunction`` in rad/s."""
    return weighting("Wf").tf()


_NAMED_WEIGHTINGS = {
    "vertical": "Wk",
    "wk": "Wk",
    "motion sickness": "Wf",
    "motion_sickness": "Wf",
    "wf": "Wf",
    "lateral": "Wd",
    "wd": "Wd",
}


def weight_values(f: np.ndarray, w: object) -> np.ndarray:
    """``|W(f)|`` on the grid from a name, a callable, an array on the grid, or ``"none"``."""
    if isinstance(w, str):
        key = w.lower()
        if key == "none":
            return np.ones_like(f)
        if key not in _NAMED_WEIGHTINGS:
            raise ValueError(f"unknown weighting {w!r}; use one of {sorted(_NAMED_WEIGHTINGS)}, 'none', "
                             "a callable of f_hz, or an array on the grid")
        return weighting(_NAMED_WEIGHTINGS[key]).magnitude(f)
    if callable(w):
        out = check_array("weighting(f_hz)", w(f))
    else:
        out = check_array("weighting", w)
    if out.shape != f.shape:
        raise ValueError(f"weighting has shape {out.shape} but the frequency grid has {f.shape}")
    if np.any(out < 0):
        raise ValueError("weighting magnitudes must not be negative")
    return out


# --------------------------------------------------------------------------- the weighted rms (§6.4.2)


def integrate_psd(f: np.ndarray, y: np.ndarray, lo: float, hi: float) -> float:
    """Trapezoidal integral of samples ``y(f)`` over ``[lo, hi]``, the ends linearly interpolated."""
    inner = (f > lo) & (f < hi)
    ff = np.concatenate([[lo], f[inner], [hi]])
    yy = np.concatenate([[np.interp(lo, f, y)], y[inner], [np.interp(hi, f, y)]])
    return float(np.trapezoid(yy, ff))


def weighted_rms(f_hz: object, psd: object, weighting: object = "vertical", *,
                 f_low: float | None = None, f_high: float | None = None) -> float:
    """Frequency-weighted rms ``a_w = [integral |W(f)|^2 S(f) df]^(1/2)`` (ISO 2631-1:1997 §6.4.2).

    Parameters
    ----------
    f_hz : array_like
        Strictly increasing positive frequency grid (Hz).
    psd : array_like
        One-sided acceleration spectral density on the grid ((m/s^2)^2/Hz), non-negative.
    weighting
        ``"vertical"``/``"wk"`` (W_k), ``"motion sickness"``/``"wf"`` (W_f),
        ``"lateral"``/``"wd"`` (W_d), ``"none"``, a callable of ``f_hz``, or an
        array of magnitudes on the grid.
    f_low, f_high : float, optional
        Integration limits inside the grid; default the whole grid.

    Raises
    ------
    ValueError
        On a bad grid, mismatched or negative spectra, or limits outside the grid.
    """
    f = check_grid("f_hz", f_hz)
    s = check_on_grid("psd", psd, f)
    lo = f[0] if f_low is None else float(f_low)
    hi = f[-1] if f_high is None else float(f_high)
    if not (f[0] <= lo < hi <= f[-1]):
        raise ValueError(f"integration limits [{lo:g}, {hi:g}] Hz must lie inside the grid [{f[0]:g}, {f[-1]:g}] Hz")
    return math.sqrt(integrate_psd(f, weight_values(f, weighting) ** 2 * s, lo, hi))


def _record(t_s: object, a: object) -> tuple[np.ndarray, np.ndarray]:
    t = check_array("t_s", t_s)
    x = check_array("a", a)
    if t.ndim != 1 or t.shape != x.shape or t.size < 2:
        raise ValueError(f"t_s and a must be 1-D of one length (>= 2), got {t.shape} and {x.shape}")
    if np.any(np.diff(t) <= 0):
        raise ValueError("t_s must be strictly increasing")
    return t, x


def vdv(t_s: object, a_w: object) -> float:
    """Vibration dose value ``(integral a_w(t)^4 dt)^(1/4)`` in m/s^1.75 (ISO 2631-1:1997 §6.3.2).

    ``a_w`` is the frequency-weighted acceleration record (m/s^2) at times ``t_s`` (trapezoidal rule).
    """
    t, x = _record(t_s, a_w)
    return float(np.trapezoid(x**4, t)) ** 0.25


def msdv(t_s: object, a_w: object) -> float:
    """Motion sickness dose value ``(integral a_w(t)^2 dt)^(1/2)`` in m/s^1.5 (ISO 2631-1:1997 §9.2, W_f-weighted)."""
    t, x = _record(t_s, a_w)
    return float(np.trapezoid(x**2, t)) ** 0.5


def _rms_and_duration(a_w_rms: float, duration_s: float) -> tuple[float, float]:
    return check_scalar("a_w_rms", a_w_rms), check_scalar("duration_s", duration_s, positive=True)


def vdv_gaussian(a_w_rms: float, duration_s: float) -> float:
    """VDV of a stationary Gaussian weighted acceleration of rms ``a_w_rms`` over ``duration_s``.

    ``E[a^4] = 3 sigma^4`` for a Gaussian signal, so ``VDV = (3 sigma^4 T)^(1/4)``
    (the estimated VDV of ISO 2631-1:1997 §6.3.2 uses 1.4 instead of 3^(1/4) = 1.32).
    """
    a, d = _rms_and_duration(a_w_rms, duration_s)
    return (3.0 * a**4 * d) ** 0.25


def msdv_stationary(a_w_rms: float, duration_s: float) -> float:
    """MSDV of a stationary W_f-weighted acceleration of rms ``a_w_rms`` over ``duration_s``: ``a_w T^(1/2)``."""
    a, d = _rms_and_duration(a_w_rms, duration_s)
    return a * math.sqrt(d)


def motion_sickness_incidence(msdv_m_s15: float) -> float:
    """Percentage of unadapted adults who may vomit, ``K_m MSDV_z`` with ``K_m = 1/3`` (ISO 2631-1:1997 Annex D).

    The formula is linear; a value above 100 % only says the exposure is far
    outside the range the relation was fitted to (it is not clipped).

    Raises
    ------
    ValueError
        For a negative or non-finite MSDV.
    """
    return MSI_KM * check_scalar("msdv", msdv_m_s15)


def comfort_reactions(a_w_rms: float) -> tuple[str, ...]:
    """The likely reactions of ISO 2631-1:1997 Annex C whose (overlapping) ranges contain ``a_w_rms`` (m/s^2).

    Raises
    ------
    ValueError
        For a negative or non-finite acceleration.
    """
    a = check_scalar("a_w_rms", a_w_rms)
    t = load_iso2631_1997_comfort()
    hit = t[(t["lower_m_s2"] <= a) & ((a < t["upper_m_s2"]) | np.isinf(t["upper_m_s2"]))]
    return tuple(hit["reaction"])
