"""What Froude scaling in the whirling arm's field scales correctly and what it does not (§2.3.1, §4.1.2).

The model (length scale ``scale`` = l_m/l_f, 0.19) hovers against the chamber wall
in the arm's centrifugal field, ``g_ratio`` times earth gravity (§4.1.2). With the
same air density and Froude numbers equal, full scale over model: lengths
``1/scale``, masses ``1/scale^3``, pressures ``1/(scale g_ratio)``, times
``sqrt(g_ratio/scale)`` (:class:`hoverlib.ride.FroudeScaling`). Two things do not
follow the pressures:

* the atmosphere, which is not scaled, so the cushion's adiabatic stiffness
  ``C_B = gamma (P_c + P_A)/V_c`` is too large on the model
  (:func:`adiabatic_stiffness_error`);
* the skirt fabric, which is the full-scale fabric, so its strain under the
  cushion pressure is too small unless the field is ``1/scale^2``
  (:func:`elastic_field`, :func:`fabric_stiffness_error`).

:func:`hover_field` gives ``g_ratio`` from the hover balance ``m g_model = P_c A_e``:
the arm's radius and speed are not printed, so the field is inferred.
"""

from __future__ import annotations

import math

__all__ = ["hover_field", "adiabatic_stiffness_error", "elastic_field", "fabric_stiffness_error"]


def _positive(name: str, value: float) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"{name} must be finite and positive, got {value!r}")
    return v


def _scale(scale: float) -> float:
    s = _positive("scale", scale)
    if s > 1:
        raise ValueError(f"scale is the model's length over the full-scale length (at most 1), got {scale!r}")
    return s


def hover_field(pressure_kpa: float, area_m2: float, mass_kg: float, g: float = 9.80665) -> float:
    """The field the model hovers in, in units of ``g``: ``P_c A_e / (m g)`` (the hover balance).

    The same field as :meth:`hoverlib.ride.FroudeScaling.from_lift_balance`'s ``g_ratio``.

    Parameters
    ----------
    pressure_kpa
        The cushion pressure at which the model hovers (kPa).
    area_m2
        The area the pressure acts on (m^2).
    mass_kg
        The mass that heaves (kg).
    g
        Earth gravity (m/s^2).

    Raises
    ------
    ValueError
        For a non-positive or non-finite argument.
    """
    p, a, m = (_positive(n, v) for n, v in (("pressure_kpa", pressure_kpa), ("area_m2", area_m2), ("mass_kg", mass_kg)))
    return 1e3 * p * a / (m * _positive("g", g))


def adiabatic_stiffness_error(scale: float, g_ratio: float = 1.0) -> float:
    """The model's adiabatic stiffness ``C_B`` over its Froude-scaled value when ``P_A`` is not scaled.

    In Eq F.1 the terms ``m s^3/(C_B A_e)`` and ``A_e s`` keep their ratio only if
    ``C_B`` scales as ``m s^2/A_e^2``: full scale over model ``scale^2 / g_ratio``
    (``n^-2`` at earth gravity, ``n = 1/scale``). With the real atmosphere
    (``P_A >> P_c``) ``C_B`` scales as ``1/V_c``, i.e. ``scale^3``. The model's
    ``C_B`` is therefore ``1/(scale g_ratio)`` times the correctly scaled one:
    ``n`` at earth gravity (the exponent +1 of
    :func:`hoverlib.craft.compressible_heave.froude_exponents`), and 1 in a field
    of ``n`` g.

    Raises
    ------
    ValueError
        For a scale outside (0, 1] or a non-positive field.
    """
    return 1.0 / (_scale(scale) * _positive("g_ratio", g_ratio))


def elastic_field(scale: float) -> float:
    """The field (in ``g``) at which the full-scale skirt fabric strains as at full scale: ``1/scale^2``.

    A pressurised membrane of radius ``R`` carries the tension ``T = P R``; the
    same fabric (the same tensile stiffness) strains alike only if ``P R`` is the
    same on the model, i.e. the model's pressure is ``1/scale`` times the
    full-scale one. Froude scaling with the same air density gives the model
    ``g_ratio scale`` times the full-scale pressure, so the two agree at
    ``g_ratio = 1/scale^2``.

    Raises
    ------
    ValueError
        For a scale outside (0, 1].
    """
    return 1.0 / _scale(scale) ** 2


def fabric_stiffness_error(scale: float, g_ratio: float) -> float:
    """How many times too stiff the full-scale fabric is on the model: full-scale strain over model strain.

    ``elastic_field(scale) / g_ratio``: 1 at the elastic field, ``1/scale^2`` at
    earth gravity.

    Raises
    ------
    ValueError
        For a scale outside (0, 1] or a non-positive field.
    """
    return elastic_field(scale) / _positive("g_ratio", g_ratio)
