"""The Appendix G page (Wiener filter theory): its inputs and Chapter 8's design problem as the worked example.

Appendix G derives the realisable Wiener filter (Eqs G1-G8) that Chapter 8's design
rests on. The page checks each step on the textbook case of G8 (noise density
``textbook_noise``) and on Chapter 8's own problem, which it takes from
:class:`hoverlib.craft.design_problem.DesignProblem` at its own inputs (``plant_model``,
``beaufort``, ``noise_power``), with ``lam = 0`` as Table 8.3. The page has no ledger
rows of its own: the numbers it checks are Chapter 8's.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from hoverlib.craft.design_problem import DesignProblem
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = ["Inputs", "design_problem"]


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Appendix G page's inputs (``data/parameters.csv``, notebook ``appG_wiener``)."""

    NOTEBOOK: ClassVar[str] = "appG_wiener"
    beaufort: int
    noise_power: float
    plant_model: str
    textbook_noise: float


def design_problem(inputs: Inputs) -> DesignProblem:
    """Chapter 8's design problem at the page's inputs, at ``lam = 0`` (Table 8.3's column, Eq G8's optimum)."""
    return DesignProblem(inputs.plant_model, inputs.beaufort, inputs.noise_power, 0.0)
