"""Chapter 8's design problem (§8.1.1-8.1.4, Fig 8.1): the plant, the design sea, the noise level and ``lam``.

The loop of Fig 8.1 (:mod:`hoverlib.wiener`): the sea ``D(s) v`` enters at the
input of the heave plant ``P(s)``, the controller sees ``g`` plus the
measurement noise ``M n`` with a constant ``M = m``, and the design minimises
``g^2 + lam u^2`` (Eq 8.2). :class:`DesignProblem` binds the four to the
thesis's models:

* the plant of a ``plant_model`` (:data:`PLANT_MODELS`, :func:`design_plant`):
  §8.1.4 says "Eqn.7.9", and the book offers Eq 7.11 (the flat plate, default),
  the flat plate that reproduces Table 8.2's ``|P|`` column
  (:func:`plant_reconstruction`) and the third-order Eq 7.9 in the F.1 form
  (Eq 7.10); all have unit static gain, as Table 8.2's column;
* the sea filter of a Beaufort row of Table 8.1 (:func:`hoverlib.craft.sea.sea_filter`);
* the noise level ``m = sqrt(|M|^2)`` from the noise power ``|M|^2`` (Table 8.3: 0.001);
* the Lagrange multiplier ``lam`` of Eq 8.2.

The Chapter 8 page designs with it, Appendix G works its example and Chapter 9
closes its optimal designs on the craft.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass
from typing import Any

import control
import numpy as np
from scipy.optimize import least_squares

from hoverlib import tables, wiener
from hoverlib.craft import heave, sea
from hoverlib.thesis import data

__all__ = [
    "PLANT_MODELS",
    "RECONSTRUCTION_CELLS",
    "PlantReconstruction",
    "plant_reconstruction",
    "design_plant",
    "DesignProblem",
]

#: The heave models the design's plant may be (§8.1.4's "Eqn.7.9" read three ways).
PLANT_MODELS = ("Eq 7.11", "Table 8.2", "Eq 7.9 (Eq 7.10)")

#: Table 8.2 cells that a second-order model must match to say anything (the others are 1.0 at low w,
#: and 5 rad/s repeats the 10 rad/s value): the |P| reconstruction is fitted to these.
RECONSTRUCTION_CELLS = (2.5, 10.0, 26.0, 50.0)


@dataclass(frozen=True)
class PlantReconstruction:
    """The flat-plate model that reproduces Table 8.2's ``|P(jw)|`` column (:func:`plant_reconstruction`).

    ``P(s) = (2 zeta w_n s + w_n^2) / (s^2 + 2 zeta w_n s + w_n^2)`` (Eq 7.4's form)
    fitted to the cells ``cells`` (rad/s); ``zeta_sd``, ``wn_sd``: standard
    deviations from the printed cells' rounding (half a unit in the last digit,
    read as uniform); ``sys``: the model; ``zeta_resonance``: the damping
    ratio the 26 rad/s cell alone implies at Eq 7.11's ``w_n = 26``.
    """

    zeta: float
    wn: float
    zeta_sd: float
    wn_sd: float
    cells: tuple[float, ...]
    zeta_resonance: float
    sys: control.TransferFunction


def _flat_plate(zeta: float, wn: float) -> control.TransferFunction:
    return control.tf([2 * zeta * wn, wn * wn], [1.0, 2 * zeta * wn, wn * wn])


def _magnitude(sys: control.TransferFunction, omega: np.ndarray) -> np.ndarray:
    return np.abs(np.asarray(control.evalfr(sys, 1j * np.asarray(omega, dtype=float)))).reshape(-1)


@functools.cache  # printed data: depends on no input
def plant_reconstruction() -> PlantReconstruction:
    """Least squares ``(zeta, w_n)`` of the flat-plate form to Table 8.2's |P| at 2.5, 10, 26 and 50 rad/s."""
    t, tp = data.load_table_8_2(), data.load_printed("table_8_2")
    rows = [int(np.flatnonzero(np.isclose(t["omega_rad_s"], x))[0]) for x in RECONSTRUCTION_CELLS]
    w = np.array(RECONSTRUCTION_CELLS)
    y = t["abs_P"].to_numpy()[rows]
    half = np.array([0.5 * 10.0 ** -tables.printed_decimals(str(c)) for c in tp["abs_P"].iloc[rows]])
    sd = half / math.sqrt(3)  # rounding error read as uniform over +- half a unit

    def res(p: np.ndarray) -> np.ndarray:
        return (_magnitude(_flat_plate(p[0], p[1]), w) - y) / sd

    fit = least_squares(res, [0.16, 26.0], x_scale=[0.01, 1.0])
    cov = np.linalg.inv(fit.jac.T @ fit.jac)
    p26 = float(y[list(RECONSTRUCTION_CELLS).index(26.0)])
    zres = 1.0 / (2.0 * math.sqrt(p26**2 - 1.0))
    return PlantReconstruction(
        zeta=float(fit.x[0]), wn=float(fit.x[1]), zeta_sd=float(math.sqrt(cov[0, 0])),
        wn_sd=float(math.sqrt(cov[1, 1])), cells=tuple(float(x) for x in w), zeta_resonance=zres,
        sys=_flat_plate(float(fit.x[0]), float(fit.x[1])),
    )  # fmt: skip


def design_plant(plant_model: str) -> control.TransferFunction:
    """``P(s)`` of the design for ``plant_model`` (one of :data:`PLANT_MODELS`).

    ``"Eq 7.11"``: :func:`hoverlib.craft.heave.flat_plate_heave`; ``"Table 8.2"``: the
    flat plate that reproduces Table 8.2's ``|P|`` (:func:`plant_reconstruction`);
    ``"Eq 7.9 (Eq 7.10)"``: :func:`hoverlib.craft.heave.third_order_heave`. All have
    unit static gain, as Table 8.2's column.

    Raises
    ------
    ValueError
        For a ``plant_model`` not in :data:`PLANT_MODELS`.
    """
    if plant_model == "Eq 7.11":
        return heave.flat_plate_heave()
    if plant_model == "Table 8.2":
        return plant_reconstruction().sys
    if plant_model == "Eq 7.9 (Eq 7.10)":
        return heave.third_order_heave()
    raise ValueError(f"plant_model {plant_model!r} is not one of 'Eq 7.11', 'Table 8.2', 'Eq 7.9 (Eq 7.10)'")


def _non_negative(name: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise ValueError(f"{name} must be a number, got {value!r}")
    if not (math.isfinite(float(value)) and float(value) >= 0):
        raise ValueError(f"{name} must be finite and non-negative, got {value!r}")
    return float(value)


@dataclass(frozen=True)
class DesignProblem:
    """Chapter 8's design problem: the plant, the design sea, the noise power and the multiplier of Eq 8.2.

    The plant of ``plant_model``, the sea of Table 8.1's ``beaufort`` row, the
    noise power ``|M|^2 = noise_power`` and ``lam``. Frozen and compared by value, so
    the designs (:meth:`design`, :meth:`lqg`, :meth:`open_loop`) are computed once per
    problem.

    Raises
    ------
    ValueError
        For a ``plant_model`` not in :data:`PLANT_MODELS`, a ``beaufort`` not a row of
        Table 8.1, or a ``noise_power`` or ``lam`` that is not finite and non-negative.
    """

    plant_model: str
    beaufort: int
    noise_power: float
    lam: float

    def __post_init__(self) -> None:
        if self.plant_model not in PLANT_MODELS:
            design_plant(self.plant_model)  # its ValueError names the choices
        sea.sea_filter(self.beaufort)  # a row of Table 8.1, or its ValueError
        _non_negative("noise_power (|M|^2)", self.noise_power)
        _non_negative("lam", self.lam)

    def replace(self, **changes: Any) -> DesignProblem:
        """This problem with ``changes`` (``beaufort=6``, ``lam=0.1``): the same plant and noise in another sea, say."""
        return dataclasses.replace(self, **changes)

    @property
    def plant(self) -> control.TransferFunction:
        """``P(s)``: :func:`design_plant` of ``plant_model``."""
        return design_plant(self.plant_model)

    @property
    def sea_filter(self) -> control.TransferFunction:
        """``D(s)``: Table 8.1's filter of ``beaufort`` (Eq 8.19)."""
        return sea.sea_filter(int(self.beaufort))

    @property
    def noise_level(self) -> float:
        """``m = sqrt(|M|^2)``, the constant noise filter ``M`` of the design."""
        return math.sqrt(float(self.noise_power))

    def loop(self, C: object, actuator: control.TransferFunction | None = None) -> wiener.Loop:
        """The loop of Fig 8.1 of this problem closed by ``C`` (with the ``actuator`` lag, if given)."""
        return wiener.loop(self.plant, self.sea_filter, self.noise_level, C, actuator=actuator)

    def open_loop(self) -> wiener.Loop:
        """The loop of Fig 8.1 with the controller off (``C = 0``)."""
        return _open_loop(self)

    def design(self) -> wiener.Design:
        """The exact, realisable Wiener design of this problem (:func:`hoverlib.wiener.design`)."""
        return _design(self)

    def lqg(self) -> control.TransferFunction:
        """The LQG controller of this problem (:func:`hoverlib.wiener.lqg_controller`; ``lam > 0``)."""
        return _lqg(self)


@functools.cache
def _open_loop(problem: DesignProblem) -> wiener.Loop:
    return problem.loop(0.0)


@functools.cache
def _design(problem: DesignProblem) -> wiener.Design:
    return wiener.design(problem.plant, problem.sea_filter, problem.noise_level, problem.lam)


@functools.cache
def _lqg(problem: DesignProblem) -> control.TransferFunction:
    return wiener.lqg_controller(problem.plant, problem.sea_filter, problem.noise_level, problem.lam)
