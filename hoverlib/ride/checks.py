"""Argument checks shared by the ride-quality modules.

Numeric arrays that must be finite, positive values, strictly increasing frequency
grids, spectra on such a grid, and finite scalars: each raises a ``ValueError`` that
names the argument (:mod:`hoverlib.ride.iso2631_1974`, :mod:`hoverlib.ride.iso2631_1997`,
:mod:`hoverlib.ride.third_octave`, :mod:`hoverlib.ride.froude_scaling`, :mod:`hoverlib.ride.discomfort`).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["check_array", "check_positive", "check_grid", "check_on_grid", "check_scalar"]


def check_array(name: str, x: object) -> np.ndarray:
    """``x`` as a non-empty float array of finite numbers; a ``ValueError`` naming ``name`` otherwise."""
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be numeric, got {x!r}") from None
    if a.size == 0:
        raise ValueError(f"{name} is empty")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} contains NaN or inf")
    return a


def check_positive(name: str, x: object) -> np.ndarray:
    """:func:`~hoverlib.ride.checks.check_array`, every value above zero."""
    a = check_array(name, x)
    if np.any(a <= 0):
        raise ValueError(f"{name} must be positive, got a minimum of {a.min():g}")
    return a


def check_grid(name: str, f: object) -> np.ndarray:
    """A 1-D grid of at least two positive, strictly increasing frequencies."""
    a = check_positive(name, f)
    if a.ndim != 1 or a.size < 2:
        raise ValueError(f"{name} must be a 1-D grid of at least two frequencies, got shape {a.shape}")
    if np.any(np.diff(a) <= 0):
        i = int(np.flatnonzero(np.diff(a) <= 0)[0])
        raise ValueError(f"{name} must be strictly increasing: {a[i + 1]:g} follows {a[i]:g} at index {i + 1}")
    return a


def check_on_grid(name: str, x: object, f: np.ndarray) -> np.ndarray:
    """A non-negative spectrum ``x`` with one value per frequency of the grid ``f``."""
    s = check_array(name, x)
    if s.shape != f.shape:
        raise ValueError(f"{name} has shape {s.shape} but f_hz has {f.shape}")
    if np.any(s < 0):
        raise ValueError(f"{name} must not be negative")
    return s


def check_scalar(name: str, x: object, *, positive: bool = False) -> float:
    """``float(x)``, finite and non-negative (``positive``: > 0)."""
    v = float(x)  # type: ignore[arg-type]
    if not (math.isfinite(v) and (v > 0 if positive else v >= 0)):
        raise ValueError(f"{name} must be finite and {'positive' if positive else 'non-negative'}, got {x!r}")
    return v
