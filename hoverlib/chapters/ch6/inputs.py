"""The Chapter 6 page's inputs (``data/parameters.csv``) and its ledger rows' registry."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from hoverlib.ledger import Chapter
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = [
    "Inputs",
    "LEDGER",
    "compare",
]


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Chapter 6 page's inputs (``data/parameters.csv``, notebook ``ch06_system_performance``)."""

    NOTEBOOK: ClassVar[str] = "ch06_system_performance"
    lag_pole_rad_s: float
    c_rise_over_c_drop: float
    arm_speed_ft_s: float
    wavelength_ft: float
    alpha_open_deg: float
    alpha_closed_deg: float
    arm_speed_min_ft_s: float
    arm_speed_max_ft_s: float
    n_waves: int
    drag_reduction_pct: float


LEDGER = Chapter("ch6", Inputs)
compare = LEDGER.compare
