"""The static heave stiffness from a locked-height lift table (§5.1.6), and the heave frequency it implies.

In the static tests the hull is locked at a nominal height ``h_n`` over a flat
wall, so the lift of Table 5.1 is the cushion's force on the hull at that hull
position, with the fan running. Its slope ``k = -dL/dh_n`` at fixed blade angle
is the quasi-static heave stiffness the hull feels, and ``sqrt(k/m)`` the
undamped heave frequency of a mass ``m`` on it (the flat-plate model, Eq 7.11's
form, whose cushion follows the height quasi-statically). The same slope taken
against the hover gap ``h`` of Eq 5.3 (Fig 5.8b's abscissa) gives the stiffness
against the skirt tip's clearance instead, which the hull's motion does not
follow one for one (Fig 5.6).

A blade angle between the printed ones is read by linear interpolation of each
height's values between the two printed angles that bracket it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats

__all__ = ["HeaveStiffness", "at_blade_angle", "heave_stiffness"]

#: the abscissae a stiffness may be taken against: column name -> what it is
COORDINATES = {"h_n_cm": "nominal (hull) height h_n", "h_cm": "hover gap h (Eq 5.3)"}


@dataclass(frozen=True)
class HeaveStiffness:
    """A least-squares slope of lift on height at one blade angle, and the frequency it gives a mass."""

    alpha_deg: float
    coordinate: str
    stiffness_n_m: float
    stderr_n_m: float
    mass_kg: float
    heights_cm: tuple[float, ...]

    @property
    def natural_frequency(self) -> float:
        """``sqrt(k/m)`` (rad/s)."""
        return math.sqrt(self.stiffness_n_m / self.mass_kg)

    @property
    def frequency_stderr(self) -> float:
        """The standard error of :attr:`natural_frequency` from that of the slope (rad/s, first order)."""
        return 0.5 * self.natural_frequency * self.stderr_n_m / self.stiffness_n_m


def at_blade_angle(table: pd.DataFrame, alpha_deg: float, columns: tuple[str, ...] = ("L_kN",)) -> pd.DataFrame:
    """``columns`` of ``table`` at blade angle ``alpha_deg``, one row per nominal height (index ``h_n_cm``).

    Raises
    ------
    ValueError
        For a missing column, or a blade angle outside the printed ones.
    """
    need = {"h_n_cm", "alpha_deg", *columns}
    missing = sorted(need - set(table.columns))
    if missing:
        raise ValueError(f"the table lacks column(s) {missing}")
    a = float(alpha_deg)
    angles = np.sort(table["alpha_deg"].unique().astype(float))
    if not (math.isfinite(a) and angles[0] <= a <= angles[-1]):
        raise ValueError(f"alpha_deg {alpha_deg!r} is outside the printed blade angles {angles.tolist()}")
    hi = int(np.searchsorted(angles, a))
    lo_a, hi_a = (angles[hi], angles[hi]) if angles[hi] == a else (angles[hi - 1], angles[hi])
    w = 0.0 if hi_a == lo_a else (a - lo_a) / (hi_a - lo_a)
    lo = table[table["alpha_deg"] == lo_a].set_index("h_n_cm")[list(columns)]
    up = table[table["alpha_deg"] == hi_a].set_index("h_n_cm")[list(columns)]
    return ((1 - w) * lo + w * up).sort_index()


def heave_stiffness(
    table: pd.DataFrame,
    alpha_deg: float,
    mass_kg: float,
    heights_cm: tuple[float, float],
    coordinate: str = "h_n_cm",
) -> HeaveStiffness:
    """The slope ``-dL/d(coordinate)`` (N/m) at ``alpha_deg`` over the nominal heights in ``heights_cm``.

    Parameters
    ----------
    table
        Lift ``L_kN`` (and, for ``coordinate="h_cm"``, the hover gap ``h_cm``) by
        nominal height ``h_n_cm`` and blade angle ``alpha_deg``: Table 5.1's layout.
    alpha_deg
        The blade angle (deg), interpolated between the printed ones.
    mass_kg
        The mass that heaves on the stiffness (kg).
    heights_cm
        ``(lowest, highest)`` nominal height (cm), inclusive: the heights fitted.
    coordinate
        ``"h_n_cm"`` (the hull's height) or ``"h_cm"`` (the hover gap).

    Raises
    ------
    ValueError
        For an unknown coordinate, a non-positive mass, fewer than three heights
        in the range, or a slope that is not a stiffness (lift not falling with height).
    """
    if coordinate not in COORDINATES:
        raise ValueError(f"coordinate must be one of {sorted(COORDINATES)}, got {coordinate!r}")
    m = float(mass_kg)
    if not (math.isfinite(m) and m > 0):
        raise ValueError(f"mass_kg must be finite and positive, got {mass_kg!r}")
    lo, hi = (float(v) for v in heights_cm)
    cols = ("L_kN",) if coordinate == "h_n_cm" else ("L_kN", coordinate)
    d = at_blade_angle(table, alpha_deg, cols)
    d = d[(d.index >= lo) & (d.index <= hi)]
    if len(d) < 3:
        raise ValueError(f"heights_cm {heights_cm!r} holds {len(d)} nominal heights; a slope needs at least 3")
    x = (d.index.to_numpy(float) if coordinate == "h_n_cm" else d[coordinate].to_numpy(float)) / 100.0
    fit = stats.linregress(x, 1e3 * d["L_kN"].to_numpy(float))
    if not fit.slope < 0:
        raise ValueError(f"lift does not fall with {COORDINATES[coordinate]} over {heights_cm!r}: no stiffness")
    return HeaveStiffness(float(alpha_deg), coordinate, float(-fit.slope), float(fit.stderr), m,
                          tuple(float(v) for v in d.index))  # fmt: skip
