"""Model to full scale: Froude scaling in the whirling arm's effective gravity (§4.1.2), and of a transfer function.

:class:`~hoverlib.ride.FroudeScaling` gives the time, frequency, acceleration and velocity factors of
a Froude-scaled model in an effective gravity field (the whirling-arm model hovers in
the arm's centrifugal field, §4.1.2); :func:`~hoverlib.ride.scale_frequency` moves a model-scale
transfer function to full scale with its frequency factor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np
import pandas as pd

from hoverlib.ride.checks import check_scalar

__all__ = [
    "scale_frequency",
    "FroudeScaling",
]


def scale_frequency(sys: control.TransferFunction, factor: float) -> control.TransferFunction:
    """``G(s / factor)``: the same transfer function with every frequency multiplied by ``factor``.

    A model-scale transfer function becomes full scale with the Froude
    frequency factor (:attr:`~hoverlib.ride.FroudeScaling.frequency`); gain and damping
    ratios are unchanged.

    Raises
    ------
    ValueError
        For a non-positive or non-finite factor, or a system that is not a SISO
        continuous-time ``control.TransferFunction`` (a ``StateSpace`` is converted).
    """
    k = check_scalar("factor", factor, positive=True)
    if not isinstance(sys, control.LTI):
        raise ValueError(f"sys must be a control.TransferFunction, got {type(sys).__name__}")
    if sys.ninputs != 1 or sys.noutputs != 1:
        raise ValueError("scale_frequency takes a SISO transfer function")
    if not sys.isctime():
        raise ValueError(f"sys must be continuous-time, got dt = {sys.dt}")
    if not isinstance(sys, control.TransferFunction):
        sys = control.tf(sys)
    num = np.atleast_1d(np.squeeze(sys.num[0][0])).astype(float)
    den = np.atleast_1d(np.squeeze(sys.den[0][0])).astype(float)
    n = max(num.size, den.size) - 1
    # c_i s^i -> c_i (s/k)^i; multiply through by k^n to keep the leading coefficients tidy
    def sub(c: np.ndarray) -> np.ndarray:
        deg = np.arange(c.size - 1, -1, -1)
        return c * k ** (n - deg)
    return control.tf(sub(num), sub(den))


@dataclass(frozen=True)
class FroudeScaling:
    """Froude scaling of a model of length scale ``scale`` tested in an effective gravity ``g_model``.

    Equal Froude numbers ``V / sqrt(g L)`` give, full scale over model, with
    ``lambda = scale`` (model/full length) and ``g_model`` the field the model
    hovers in:

    * length ``1/lambda``;
    * time ``sqrt(g_model / (lambda g_full))``;
    * frequency ``sqrt(lambda g_full / g_model)`` (the inverse);
    * acceleration ``g_full / g_model`` (accelerations scale with gravity);
    * velocity ``sqrt(g_full / (lambda g_model))``.

    The whirling-arm model hovers against the chamber wall, in the arm's
    centrifugal field ("the correct Froude number is maintained through the
    gravity field (centrifugal acceleration)", §4.1.2); the arm radius and
    speed are not given, so ``g_model`` is an assumption
    (:meth:`from_lift_balance`).
    """

    scale: float
    g_model: float
    g_full: float = 9.80665

    def __post_init__(self) -> None:
        for name in ("scale", "g_model", "g_full"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be finite and positive, got {v!r}")

    @classmethod
    def from_lift_balance(
        cls, scale: float, p_cushion_kpa: float, area_m2: float, mass_kg: float, g_full: float = 9.80665
    ) -> FroudeScaling:
        """Effective gravity from the hover balance ``m g_model = P_c A_e`` (the model weighs its lift)."""
        for name, v in (("p_cushion_kpa", p_cushion_kpa), ("area_m2", area_m2), ("mass_kg", mass_kg)):
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be finite and positive, got {v!r}")
        return cls(scale, 1e3 * p_cushion_kpa * area_m2 / mass_kg, g_full)

    @property
    def g_ratio(self) -> float:
        """``g_model / g_full``, the model's field in units of g."""
        return self.g_model / self.g_full

    @property
    def length(self) -> float:
        """Full-scale / model length."""
        return 1.0 / self.scale

    @property
    def time(self) -> float:
        """Full-scale / model time."""
        return math.sqrt(self.g_model / (self.scale * self.g_full))

    @property
    def frequency(self) -> float:
        """Full-scale / model frequency."""
        return 1.0 / self.time

    @property
    def acceleration(self) -> float:
        """Full-scale / model acceleration."""
        return self.g_full / self.g_model

    @property
    def velocity(self) -> float:
        """Full-scale / model velocity."""
        return math.sqrt(self.g_full / (self.scale * self.g_model))

    def table(self) -> pd.DataFrame:
        """The factors as a table (full scale / model)."""
        return pd.DataFrame(
            {
                "law": ["L", "t ∝ (L/g)^½", "f ∝ (g/L)^½", "a ∝ g", "V ∝ (gL)^½"],
                "full / model": [self.length, self.time, self.frequency, self.acceleration, self.velocity],
            },
            index=pd.Index(["length", "time", "frequency", "acceleration", "velocity"], name="quantity"),
        )
