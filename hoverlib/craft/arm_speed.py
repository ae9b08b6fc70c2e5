"""The whirling-arm speed that stands for a full-scale speed: Froude scaling in earth gravity or in the arm's field.

The thesis gives the solid wavelengths of the whirling arm (10 ft and 3.3 ft) but not
the arm speed, so the encounter frequency ``w_e = 2 pi V / lambda`` of every wave run
rests on a choice. Equal Froude numbers ``V / sqrt(g L)`` at the 0.19 scale of §4.1.1
map a full-scale speed to a model speed, and the answer depends on the gravity the
model hovers in:

* in earth gravity (the surrogates' :data:`hoverlib.craft.heave.ARM_SPEED_FT_S`): an
  assumed full-scale 30-35 kn becomes 22-26 ft/s;
* in the arm's centrifugal field ("the correct Froude number is maintained through the
  gravity field", §4.1.2), estimated from the hover balance ``m g_arm = P_c A_e``
  (:meth:`hoverlib.ride.FroudeScaling.from_lift_balance`, the estimate the Chapter 9
  page uses): about 3 g, and 30-35 kn becomes 39-45 ft/s.

:func:`hover_balance_field` gives that field from the thesis's constants,
:func:`model_speed_ft_s` the model speed of a full-scale speed in a given field, and
:func:`arm_speeds` both readings side by side with their encounter frequencies.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from hoverlib.craft.heave.waves import FT_M, encounter_frequency
from hoverlib.ride import FroudeScaling
from hoverlib.thesis import constants

__all__ = ["KNOT_M_S", "FULL_SCALE_SPEEDS_KN", "hover_balance_field", "model_speed_ft_s", "arm_speeds"]

#: one international knot in m/s (1852 m per hour)
KNOT_M_S = 1852.0 / 3600.0
#: the full-scale speeds the book assumes for the craft (not printed in the thesis), kn
FULL_SCALE_SPEEDS_KN = (30.0, 35.0)


def hover_balance_field(
    p_cushion_kpa: float | None = None, *, area_m2: float | None = None, mass_kg: float | None = None
) -> float:
    """The arm's effective gravity from the hover balance ``m g_arm = P_c A_e`` (m/s^2).

    Defaults: the 2.0 kPa mean chamber pressure of the cushion pressure simulator
    (§4.4.2, the operating pressure the Chapter 9 page uses), the cushion area
    1.039 m^2 (§4.1.2) and the total craft mass 69.4 kg (§4.1.1): about 29.9 m/s^2, 3.05 g.

    Raises
    ------
    ValueError
        for a pressure, area or mass that is not positive and finite.
    """
    p = constants.get("simulator_mean_pressure_kPa") if p_cushion_kpa is None else p_cushion_kpa
    a = constants.get("cushion_area_m2") if area_m2 is None else area_m2
    m = constants.get("mass_total_kg") if mass_kg is None else mass_kg
    return FroudeScaling.from_lift_balance(constants.get("model_scale"), p, a, m, constants.get("g_m_s2")).g_model


def model_speed_ft_s(full_speed_kn: object, g_model: float | None = None) -> np.ndarray | float:
    """Model (arm) speed in ft/s of the full-scale speed ``full_speed_kn`` at equal Froude number.

    ``V_model = V_full sqrt(scale g_model / g)`` with the 0.19 scale of §4.1.1;
    ``g_model`` is the field the model hovers in (m/s^2; default earth gravity).

    Raises
    ------
    ValueError
        for a speed that is not positive and finite, or a field that is not.
    """
    v = np.asarray(full_speed_kn, dtype=float)
    if v.size == 0 or not np.all(np.isfinite(v) & (v > 0)):
        raise ValueError(f"full_speed_kn must be positive and finite (kn), got {full_speed_kn!r}")
    g = constants.get("g_m_s2")
    if g_model is None:
        g_model = g
    if not (isinstance(g_model, (int, float, np.floating)) and math.isfinite(g_model) and g_model > 0):
        raise ValueError(f"g_model must be positive and finite (m/s^2), got {g_model!r}")
    scaling = FroudeScaling(constants.get("model_scale"), float(g_model), g)
    out = v * KNOT_M_S / scaling.velocity / FT_M
    return float(out) if out.ndim == 0 else out


def arm_speeds(
    full_speeds_kn: tuple[float, ...] = FULL_SCALE_SPEEDS_KN, *, wavelength_ft: float = 10.0
) -> pd.DataFrame:
    """The two Froude readings of the arm speed: earth gravity and the hover-balance field.

    One row per reading (``"earth g"``, ``"hover balance"``), one column group per
    full-scale speed: the field in g (``g_ratio``), and for each speed the model speed
    (``V_<kn>``, ft/s) and the encounter frequency over ``wavelength_ft`` waves
    (``w_e_<kn>``, rad/s).
    """
    g = constants.get("g_m_s2")
    fields = {"earth g": g, "hover balance": hover_balance_field()}
    rows = []
    for name, g_model in fields.items():
        row: dict[str, float | str] = {"reading": name, "g_ratio": g_model / g}
        for kn in full_speeds_kn:
            v = float(model_speed_ft_s(kn, g_model))
            row[f"V_{kn:g}"] = v
            row[f"w_e_{kn:g}"] = float(encounter_frequency(v, wavelength_ft))
        rows.append(row)
    return pd.DataFrame(rows).set_index("reading")
