"""Rebuilds of the Chapter 3 page: the identification of Eq 7.1 from data alone, by every search.

Chapter 3 prints a method and no numbers, so nothing here is a ledger row: the
page's claims (:data:`CLAIMS`) carry verdicts argued on the page, and its
key-results box (:data:`KEY_ROWS`, empty) says so. The demonstration runs on a
**surrogate** record (Eq 7.1 at unit static gain, random binary input, 250 samples at
4 ms) whose noise level and seed are the page's parameters (``surrogate_noise``,
``identification_seed``: the fields of :class:`Inputs`, which the functions take as
their first argument). Evaluation counts are chaotic (they move with a
platform's last bits): the page shows them in a cell excluded from nbval, and
``tests/chapters/test_ch3.py`` checks them within a factor. :func:`input_design` sets the
same record's random binary input beside a step of the same length and noise: the
Cramér-Rao bound of each factor of Eq 7.1 under either input (§3.1.2).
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
from hoverlib.ledger.claims import Claim
from hoverlib.lti.factors import pole_error
from hoverlib.thesis import models
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = [
    "Inputs",
    "LEDGER",
    "CLAIMS",
    "KEY_ROWS",
    "G_ALPHA_UNIT",
    "FLAT_PLATE",
    "demo_experiment",
    "method_fits",
    "method_table",
    "step_experiment",
    "input_design",
]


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

#: The flat-plate heave model, Eq 7.11's denominator at unit static gain.
FLAT_PLATE = control.tf([float(models.C_7_11[-1])], [float(c) for c in models.C_7_11])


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


@functools.cache
def step_experiment(inputs: Inputs) -> Experiment:
    """A surrogate step of Eq 7.1 with the demonstration record's length, sampling and noise (seed ``+ 2``)."""
    rng = np.random.default_rng(int(inputs.identification_seed) + 2)
    t = np.arange(250) * 0.004
    return surrogate_experiment(G_ALPHA_UNIT, t, np.ones_like(t), float(inputs.surrogate_noise), rng,
                                name="surrogate Eq 7.1, step")  # fmt: skip


#: The factors of Eq 7.1 that :func:`input_design` reports: label -> value of a ZPK (rad/s or -).
def _factors() -> dict[str, object]:
    def pole(k: int):
        return lambda m: float(abs(sorted(m.poles, key=lambda v: (abs(v), v.imag))[k]))

    def zeta(k: int):
        return lambda m: float(-sorted(m.poles, key=lambda v: (abs(v), v.imag))[k].real / pole(k)(m))

    return {"zero (s+19.6)": lambda m: float(abs(m.zeros[0])), "real pole (s+13.2)": pole(0),
            "real pole (s+156.2)": pole(1), "pair 1: omega_n 211.7": pole(2), "pair 1: zeta 0.243": zeta(2),
            "pair 2: omega_n 368.2": pole(4), "pair 2: zeta 0.130": zeta(4)}  # fmt: skip


def input_design(inputs: Inputs) -> pd.DataFrame:
    """§3.1.2: the Cramér-Rao bound (s.d. in % of the value) of each factor of Eq 7.1, random binary input vs step.

    Both records have 250 samples at 4 ms and the page's noise; the bound is the
    local, asymptotic lower bound on the standard deviation of an unbiased
    estimate, at the true model, so it depends on the input and the noise level,
    not on the noise drawn. The step is fitted (least squares from the SRIVC
    start) only to obtain the experiment's structure.
    """
    out = {}
    for label, fit in (("random binary input", method_fits(inputs)["least_squares"]),
                       ("step", ident.fit_tf(step_experiment(inputs), 1, 6, method="least_squares"))):  # fmt: skip
        cr = fit.cramer_rao(G_ALPHA_UNIT)
        col = {}
        for name, q in _factors().items():
            v, sd = ident.delta_method(cr, q)
            col[name] = 100 * sd / v
        out[f"{label}: s.d. (%)"] = col
    tab = pd.DataFrame(out)
    tab["ratio"] = tab.iloc[:, 1] / tab.iloc[:, 0]
    tab.index.name = "factor of Eq 7.1"
    return tab


#: The chapter's claims: Chapter 3 prints a method and no number, so each verdict is argued on the page.
CLAIMS = (
    Claim(
        "§3.2.1: the whirling-arm data were 'not corrupted badly by noise', so a deterministic approach is adequate",
        verdict="rebuilt only",
        section="ch3-deterministic",
        why="least squares on the output error is the maximum-likelihood estimate under white measurement noise; "
        "what it leaves out is process noise and the parameters' uncertainty, and the thesis states no noise level",
    ),
    Claim(
        "§3.2.3, Eq 3.2: Eq 3.1 converts into an equivalent 'time-variant' state form with constant matrices",
        verdict="misprint",
        errata="errata-eq-3-2-time-invariant",
        why="constant matrices make it time-invariant, as Appendix D says; the companion form of Eq 3.3 realises "
        "Eq 3.1 exactly",
    ),
    Claim(
        "Eqs 3.13-3.14: the cost of several responses fitted at once",
        verdict="misprint",
        errata="errata-eq-3-14-index",
        why="Eq 3.14 indexes the model trace by the sample i where the trace j is meant",
    ),
    Claim(
        "§3.2.5: Powell's method, needing no derivatives, is 'a very attractive one' for a sum-of-squares cost",
        verdict="rebuilt only",
        section="ch3-searches",
        why="on a surrogate of Eq 7.1 all four searches reach the same minimum, but Powell needs tens of times the "
        "model simulations of Levenberg-Marquardt, which uses the sum-of-squares structure Powell ignores",
    ),
    Claim(
        "§3.2.4, §3.2.7: the minimum of J found by the programme gives the parameters of the heave dynamics and its "
        "associated systems (Chapter 7)",
        verdict="not identifiable",
        section="ch3-identifiability",
        why="only where the experiment excites them: with the same length and noise a step determines Eq 7.1's fast "
        "real pole to 11 %, a random binary input to 1.4 %; the thesis reports no uncertainty that would show which",
    ),
)

#: Chapter 3 prints no number to check, so its key-results box holds no rows (and says so).
KEY_ROWS: tuple[str, ...] = ()
