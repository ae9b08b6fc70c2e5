"""What the Chapter 8 modules share: the page's inputs and ledger rows, its design problem and drawing helpers.

The Chapter 8 rows are rebuilt by :mod:`hoverlib.chapters.ch8.sea` (the sea, Table
8.1), :mod:`hoverlib.chapters.ch8.table8_2` (Table 8.2), :mod:`hoverlib.chapters.ch8.table8_3`
(Table 8.3 and Fig 8.2), :mod:`hoverlib.chapters.ch8.design` (the designs),
:mod:`hoverlib.chapters.ch8.simulation` (Figs 8.3-8.6) and
:mod:`hoverlib.chapters.ch8.sea_states` (the sea states and the gain schedule). Each
registers its rows with the page's :data:`LEDGER`; :mod:`hoverlib.chapters.ch8` gathers
all of them for the page.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import ClassVar

import control
import numpy as np
import pandas as pd

from hoverlib import tables
from hoverlib.craft.design_problem import DesignProblem
from hoverlib.ledger import Chapter
from hoverlib.ledger.report import fmt_sig
from hoverlib.thesis import data
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = [
    "Inputs",
    "LEDGER",
    "compare",
    "design_problem",
    "printed",
    "half",
    "halves",
    "mag",
    "omega_id",
    "fmt",
    "MARKERS",
    "ax_or_current",
    "axes_or_new",
]


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Chapter 8 page's inputs (``data/parameters.csv``, notebook ``ch08_future_design``)."""

    NOTEBOOK: ClassVar[str] = "ch08_future_design"
    beaufort: int
    lam: float
    noise_power: float
    controller_pole: float
    gain_small: float
    gain_unit: float
    gain_large: float
    lag_pole: float
    lam_design: float
    sim_seed: int
    sim_t_end_s: float
    sim_dt_s: float
    plant_model: str


LEDGER = Chapter("ch8", Inputs)
compare = LEDGER.compare


def design_problem(inputs: Inputs, lam: float | None = None) -> DesignProblem:
    """The page's design problem: plant ``plant_model``, sea ``beaufort``, noise ``noise_power``, and ``lam``.

    ``lam`` defaults to the page's ``lam`` (the multiplier of Table 8.3).
    """
    return DesignProblem(inputs.plant_model, inputs.beaufort, inputs.noise_power, inputs.lam if lam is None else lam)


@functools.cache
def printed(table: str) -> pd.DataFrame:
    """The printed text of every cell of thesis table ``table`` (:func:`hoverlib.thesis.data.load_printed`)."""
    return data.load_printed(table)


def half(cell: object) -> float:
    """Half a unit of the last digit of a printed cell (its rounding)."""
    return 0.5 * 10.0 ** -tables.printed_decimals(str(cell))


def halves(cells: object) -> np.ndarray:
    """:func:`half` of each printed cell."""
    return np.array([half(c) for c in cells])


def mag(sys: control.TransferFunction, omega: np.ndarray) -> np.ndarray:
    """``|sys(jw)|`` at the frequencies ``omega`` (rad/s), a flat array."""
    return np.abs(np.asarray(control.evalfr(sys, 1j * np.asarray(omega, dtype=float)))).reshape(-1)


def omega_id(w: float) -> str:
    """A frequency as it appears in a ledger id: ``0.25`` -> ``"0p25"``."""
    return f"{w:g}".replace(".", "p")


def fmt(x: float, n: int = 4) -> str:
    """``x`` to ``n`` significant figures (:func:`hoverlib.ledger.report.fmt_sig`)."""
    return fmt_sig(float(x), n)


#: Markers of the page's figures, in order, so that lines stay apart in grey.
MARKERS = ("o", "s", "^", "v", "D", "P", "X", "*")


def ax_or_current(ax):  # noqa: ANN001, ANN201 (matplotlib)
    """``ax``, or the current axes."""
    import matplotlib.pyplot as plt

    return plt.gca() if ax is None else ax


def axes_or_new(axes, nrows: int, ncols: int, figsize: tuple[float, float], **space):  # noqa: ANN001, ANN201
    """``axes``, or those of a new ``nrows x ncols`` figure spaced by ``space`` (``subplots_adjust``)."""
    if axes is None:
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(nrows, ncols, figsize=figsize)
        fig.subplots_adjust(**space)
    return axes
