"""Rebuilds of the Chapter 3 page: the identification of Eq 7.1 from data alone, by every search.

Chapter 3 prints a method and no numbers, so nothing here is a ledger row. The
demonstration runs on a **surrogate** record (Eq 7.1 at unit static gain, random binary
input, 250 samples at 4 ms) whose noise level and seed are the page's parameters
(``surrogate_noise``, ``identification_seed``: the fields of :class:`Inputs`, which the
functions take as their first argument). Evaluation counts are chaotic (they move with a
platform's last bits): the page shows them in a cell excluded from nbval, and
``tests/chapters/test_ch3.py`` checks them within a factor.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import ClassVar

import control
import numpy as np
import pandas as pd

from hoverlib import ident
from hoverlib.craft.surrogate import surrogate_experiment
from hoverlib.ident.experiment import Experiment, random_binary_input
from hoverlib.ledger import Chapter
from hoverlib.lti.factors import pole_error
from hoverlib.thesis import models
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = ["Inputs", "LEDGER", "G_ALPHA_UNIT", "demo_experiment", "method_fits", "method_table"]


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Chapter 3 page's inputs (``data/parameters.csv``, notebook ``ch03_parameter_identification``)."""

    NOTEBOOK: ClassVar[str] = "ch03_parameter_identification"
    surrogate_noise: float
    identification_seed: int


#: The page's ledger rows: none (Chapter 3 prints a method and no numbers).
LEDGER = Chapter("ch3", Inputs)

#: Eq 7.1 at unit static gain.
G_ALPHA_UNIT = models.G_alpha() / float(np.real(control.dcgain(models.G_alpha())))


@functools.cache
def demo_experiment(inputs: Inputs) -> Experiment:
    """The surrogate Eq 7.1 record: random binary input (5 samples a level), 250 samples at 4 ms.

    Seed ``identification_seed + 1``, noise ``surrogate_noise`` (fraction of the clean trace's rms).
    """
    rng = np.random.default_rng(int(inputs.identification_seed) + 1)
    t = np.arange(250) * 0.004
    u = random_binary_input(t.size, rng, samples_per_level=5)
    return surrogate_experiment(G_ALPHA_UNIT, t, u, float(inputs.surrogate_noise), rng,
                                name="surrogate Eq 7.1, random input")  # fmt: skip


@functools.cache
def method_fits(inputs: Inputs) -> dict[str, ident.FitResult]:
    """``fit_tf(demo_experiment(inputs), 1, 6, method=m)`` for every search ``m`` of :data:`hoverlib.ident.METHODS`."""
    e = demo_experiment(inputs)
    return {m: ident.fit_tf(e, 1, 6, method=m) for m in ident.METHODS}


def method_table(inputs: Inputs) -> pd.DataFrame:
    """Per search: cost, cost at the start, evaluations, converged, largest relative pole error."""
    rows = {}
    for m, r in method_fits(inputs).items():
        rows[m] = {"cost": r.cost, "start cost": r.start_cost, "evaluations": r.nfev, "converged": r.success,
                   "pole error": pole_error(r.zpk, G_ALPHA_UNIT)}  # fmt: skip
    return pd.DataFrame(rows).T
