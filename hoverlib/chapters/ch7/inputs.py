"""The Chapter 7 page's inputs and ledger: one :class:`Inputs` for the surrogate experiments and the loop.

Every input a reader may change is a field of :class:`Inputs` (the parameters of
``ch07_dynamic_analysis`` in ``data/parameters.csv``): the surrogates' noise, sampling
interval, record length, input hold and seed; the loop's actuation-lag pole; the damping
asymmetry ``C_rise / C_drop``; and the arm speed and wavelength of the single-speed
results. The functions of the page take it as their first argument and are cached on it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from hoverlib.ledger import Chapter
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = ["Inputs", "LEDGER", "compare"]


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Chapter 7 page's inputs (``data/parameters.csv``, notebook ``ch07_dynamic_analysis``)."""

    NOTEBOOK: ClassVar[str] = "ch07_dynamic_analysis"
    lag_pole_rad_s: float
    c_rise_over_c_drop: float
    arm_speed_ft_s: float
    wavelength_ft: float
    surrogate_noise: float
    surrogate_dt: float
    surrogate_record_scale: float
    surrogate_hold: str
    surrogate_seed: int


LEDGER = Chapter("ch7", Inputs)
compare = LEDGER.compare
