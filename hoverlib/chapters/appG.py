"""The Appendix G page (Wiener filter theory): G8 against the realisable filter, on a textbook case and on Chapter 8.

Appendix G states the filtering problem of Chapter 8 (Eqs G1-G5) and gives as its
solution ``H = phi_p / (psi psi~)`` (G8). The page checks each step, and this module
computes the two comparisons it rests on:

* the **textbook case** of G8 (:func:`textbook_case`): a first-order signal
  ``phi_p = 1/(1 + w^2)`` in white noise of density ``N`` (parameter ``textbook_noise``),
  where G8 and the realisable optimum (:func:`hoverlib.wiener.optimal_h`) have closed
  forms; G4 of each by quadrature (:func:`textbook_g4`), and a brute-force search over
  stable first- and second-order filters (:func:`brute_force`);
* **Chapter 8's problem** (:func:`design_problem`: :class:`hoverlib.craft.design_problem.DesignProblem`
  at the page's ``plant_model``, ``beaufort`` and ``noise_power``, with ``lam = 0`` as
  Table 8.3): the mean square ``g^2`` of the realisable optimum, of G8's two-sided
  filter and of the zero-phase filter of Table 8.3's column C (:func:`ch8_filter_costs`).

The five ledger rows (``appG.g8.*``) are rebuilt only: Appendix G prints no number.
"""

from __future__ import annotations

import functools
import math
import warnings
from dataclasses import dataclass
from typing import ClassVar

import control
import numpy as np
import pandas as pd
from scipy import integrate
from scipy.linalg import solve_continuous_lyapunov
from scipy.optimize import minimize
from scipy.signal import BadCoefficients, tf2ss

from hoverlib import wiener
from hoverlib.craft.design_problem import DesignProblem
from hoverlib.ledger import Chapter
from hoverlib.ledger.claims import Claim
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = [
    "Inputs",
    "LEDGER",
    "compare",
    "CLAIMS",
    "KEY_ROWS",
    "design_problem",
    "TextbookCase",
    "textbook_case",
    "textbook_g4",
    "brute_force",
    "SpectralFactorCheck",
    "spectral_factor_check",
    "ch8_filter_costs",
]


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Appendix G page's inputs (``data/parameters.csv``, notebook ``appG_wiener``)."""

    NOTEBOOK: ClassVar[str] = "appG_wiener"
    beaufort: int
    noise_power: float
    plant_model: str
    textbook_noise: float


LEDGER = Chapter("appG", Inputs)
compare = LEDGER.compare


def design_problem(inputs: Inputs) -> DesignProblem:
    """Chapter 8's design problem at the page's inputs, at ``lam = 0`` (Table 8.3's column, Eq G8's optimum)."""
    return DesignProblem(inputs.plant_model, inputs.beaufort, inputs.noise_power, 0.0)


# --------------------------------------------------------------------------- the textbook case


@dataclass(frozen=True)
class TextbookCase:
    """G8 against the realisable Wiener filter for ``phi_p = 1/(1 + w^2)`` in white noise of density ``N``.

    ``beta = sqrt(1 + 1/N)``. ``H`` is :func:`hoverlib.wiener.optimal_h` (closed form
    ``(beta - 1)/(s + beta)``); ``g8_poles`` the poles of G8, ``1/(N (beta^2 - s^2))``,
    at ``+-beta``; ``g4_realisable`` and ``g4_two_sided`` are G4 of each by quadrature
    (:func:`textbook_g4`; closed forms ``N (beta - 1)`` and ``1/(2 beta)``).
    """

    N: float
    beta: float
    H: control.TransferFunction
    g8_poles: np.ndarray
    g4_realisable: float
    g4_two_sided: float


def textbook_g4(inputs: Inputs, h) -> float:  # noqa: ANN001 (a callable of omega)
    """G4 of a filter given by its frequency response ``h(omega)`` (rad/s), textbook signal and noise ``N``.

    ``(1/2 pi) integral over the real line of |1 - H|^2 phi_p + |H|^2 N``, as ``(1/pi)`` times
    the integral over ``omega > 0`` (the integrand is even).
    """
    N = inputs.textbook_noise

    def f(x: float) -> float:
        return (abs(1 - h(x)) ** 2 / (1 + x * x) + abs(h(x)) ** 2 * N) / math.pi

    return float(integrate.quad(f, 0, np.inf, limit=200)[0])


@functools.cache
def textbook_case(inputs: Inputs) -> TextbookCase:
    """The textbook case of G8 at ``N = textbook_noise`` (:class:`TextbookCase`)."""
    N = inputs.textbook_noise
    beta = math.sqrt(1 + 1 / N)
    one = control.tf([1.0], [1.0])
    H = wiener.optimal_h(one, control.tf([1.0], [1.0, 1.0]), math.sqrt(N))  # P = 1, D = 1/(s+1), M = sqrt(N)
    poles = np.sort(np.roots([-N, 0.0, N * beta**2]).real)  # the denominator N (beta^2 - s^2) of G8
    realisable = textbook_g4(inputs, lambda x: complex(H(1j * x)))
    two_sided = textbook_g4(inputs, lambda x: 1.0 / (N * (beta**2 + x * x)))
    return TextbookCase(N, beta, H, poles, realisable, two_sided)


def _h2(num: np.ndarray, den: np.ndarray) -> float:
    """``(1/2 pi) integral |num/den|^2 dw`` of a stable, strictly proper ``num/den`` (Lyapunov)."""
    with warnings.catch_warnings():  # a leading numerator coefficient near 0 is a valid trial filter
        warnings.simplefilter("ignore", BadCoefficients)
        A, B, C, _ = tf2ss(num, den)
    return float((C @ solve_continuous_lyapunov(A, -B @ B.T) @ C.T)[0, 0])


def _g4_tf(N: float, num: list[float], den: list[float]) -> float:
    """G4 of the filter ``num/den``: ``||(1 - H)/(s + 1)||^2 + N ||H||^2``; ``inf`` if it is not stable."""
    if np.any(np.roots(den).real >= 0):
        return math.inf
    return _h2(np.polysub(den, num), np.polymul(den, [1.0, 1.0])) + N * _h2(np.asarray(num), np.asarray(den))


@functools.cache
def brute_force(inputs: Inputs) -> pd.DataFrame:
    """G4 of the best stable first-order ``b/(s + a)`` and second-order filters (Nelder-Mead), beside the optimum.

    Nothing stable does better than :func:`hoverlib.wiener.optimal_h` (row "optimal_h").
    """
    N = inputs.textbook_noise
    first = minimize(lambda x: _g4_tf(N, [x[0]], [1.0, math.exp(x[1])]), [1.0, 1.0], method="Nelder-Mead",
                     options={"xatol": 1e-10, "fatol": 1e-14})  # fmt: skip
    second = minimize(lambda x: _g4_tf(N, [x[0], x[1]], [1.0, math.exp(x[2]), math.exp(x[3])]),
                      [0.0, 1.0, 1.0, 1.0], method="Nelder-Mead",
                      options={"xatol": 1e-10, "fatol": 1e-14, "maxiter": 20000})  # fmt: skip
    H = textbook_case(inputs).H
    rows = [
        {"filter": "best b/(s + a)", "G4": float(first.fun)},
        {"filter": "best second order", "G4": float(second.fun)},
        {"filter": "optimal_h (Wiener, realisable)", "G4": _g4_tf(N, list(H.num[0][0]), list(H.den[0][0]))},
    ]
    return pd.DataFrame(rows).set_index("filter")


# --------------------------------------------------------------------------- Chapter 8's problem


@dataclass(frozen=True)
class SpectralFactorCheck:
    """G7 on Chapter 8's problem (:func:`spectral_factor_check`).

    ``psi`` is :func:`hoverlib.wiener.spectral_factor` of ``phi_r = |PD|^2 + |M|^2``;
    ``max_rel_error`` the largest ``| |psi(jw)|^2 / phi_r(jw) - 1 |`` over 0.01-1000 rad/s;
    ``zeros_left`` and ``poles_left`` whether psi's zeros and poles lie in the open left half-plane.
    """

    psi: control.TransferFunction
    max_rel_error: float
    zeros_left: bool
    poles_left: bool


def _mirror(p: np.ndarray) -> np.ndarray:
    """The coefficients of ``p(-s)``."""
    return p * (-1.0) ** (len(p) - 1 - np.arange(len(p)))


@functools.cache
def spectral_factor_check(inputs: Inputs) -> SpectralFactorCheck:
    """Factorise G6-G7's ``phi_r`` of Chapter 8's problem (``lam = 0``) and check the factor on the axis."""
    problem = design_problem(inputs)
    P, D, m = problem.plant, problem.sea_filter, problem.noise_level
    num = np.polymul(P.num[0][0], D.num[0][0])
    den = np.polymul(P.den[0][0], D.den[0][0])
    phi_num = np.polyadd(np.polymul(num, _mirror(num)), m**2 * np.polymul(den, _mirror(den)))  # |PD|^2 + |M|^2
    phi_den = np.polymul(den, _mirror(den))
    psi = wiener.spectral_factor(phi_num, phi_den)
    w = np.logspace(-2, 3, 400)
    phi = np.abs(np.polyval(phi_num, 1j * w) / np.polyval(phi_den, 1j * w))
    err = float(np.max(np.abs(np.abs(np.asarray(psi(1j * w))) ** 2 / phi - 1)))
    return SpectralFactorCheck(psi, err, bool(np.all(control.zeros(psi).real < 0)),
                               bool(np.all(control.poles(psi).real < 0)))  # fmt: skip


def _ch8_cost(problem: DesignProblem, hfun) -> float:  # noqa: ANN001 (a callable of omega)
    """``g^2`` (Eq G3) of a filter ``hfun(omega)`` on Chapter 8's problem: G4, ``phi_p = |PD|^2``, ``phi_q = m^2``."""
    P, D, m = problem.plant, problem.sea_filter, problem.noise_level

    def f(x: float) -> float:
        pp = abs(complex(P(1j * x)) * complex(D(1j * x))) ** 2
        return (abs(1 - hfun(x)) ** 2 * pp + abs(hfun(x)) ** 2 * m**2) / math.pi

    pts = [0.5, 1.0, 1.5, 2.0, 5.0, 26.0]  # breakpoints at the sea's peak and the heave mode
    edges = [0.0, *pts, np.inf]
    return float(sum(integrate.quad(f, lo, hi, limit=400)[0] for lo, hi in zip(edges[:-1], edges[1:], strict=True)))


@functools.cache
def ch8_filter_costs(inputs: Inputs) -> pd.DataFrame:
    """``g^2`` on Chapter 8's problem (``lam = 0``) of the realisable optimum, G8, Table 8.3's column C, no control.

    Every row by the same quadrature of G4 (the realisable optimum's agrees with the
    exact Eq G3 mean square of :meth:`DesignProblem.design`, which its ledger row uses).
    """
    problem = design_problem(inputs)
    P, D, m = problem.plant, problem.sea_filter, problem.noise_level

    def phi_p(x: float) -> float:
        return abs(complex(P(1j * x)) * complex(D(1j * x))) ** 2

    opt = problem.design()
    filters = {
        "realisable optimum (optimal_h)": lambda x: complex(opt.H(1j * x)),
        "G8 and the first Eq 8.13: phi_p/phi_r (two-sided)": lambda x: phi_p(x) / (phi_p(x) + m**2),
        "Table 8.3's column C as |H|^2, zero phase (two-sided)": lambda x: math.sqrt(phi_p(x) / (phi_p(x) + m**2)),
        "no control (H = 0)": lambda x: 0.0,
    }
    rows = [{"filter": k, "g²": _ch8_cost(problem, h)} for k, h in filters.items()]
    return pd.DataFrame(rows).set_index("filter")


def _ch8_row(inputs: Inputs, start: str) -> float:
    t = ch8_filter_costs(inputs)
    return float(t.loc[[i for i in t.index if i.startswith(start)][0], "g²"])


LEDGER.register("appG.g8.textbook.realisable", lambda inputs: textbook_case(inputs).g4_realisable)
LEDGER.register("appG.g8.textbook.two_sided", lambda inputs: textbook_case(inputs).g4_two_sided)
LEDGER.register("appG.g8.ch8.realisable", lambda inputs: design_problem(inputs).design().g_var)
LEDGER.register("appG.g8.ch8.two_sided", lambda inputs: _ch8_row(inputs, "G8"))
LEDGER.register("appG.g8.ch8.column_c", lambda inputs: _ch8_row(inputs, "Table 8.3"))


# --------------------------------------------------------------------------- the page's claims

CLAIMS: tuple[Claim, ...] = (
    Claim(
        "The mean-square error of a filter fed with signal plus independent noise is G4 (G1-G4)",
        verdict="rebuilt only",
        section="appG-g1-g5",
        why="Derived symbolically: the cross-spectra drop out only through the independence G1 states",
    ),
    Claim(
        "A physically realisable filter has its poles in the left half-plane (G5)",
        verdict="rebuilt only",
        section="appG-g1-g5",
        why="True; realisable also needs causal, which for a rational filter is stable and proper",
    ),
    Claim(
        "The spectrum of signal plus noise factorises as psi(s) psi(-s), psi with poles and zeros in the left "
        "half-plane (G6-G7)",
        verdict="rebuilt only",
        section="appG-g6-g7",
        why="Exists for every rational spectrum positive on the axis; on Chapter 8's problem it is computed to "
        "better than 1e-12",
    ),
    Claim(
        "The optimal realisable filter is H = phi_p / (psi(s) psi(-s)) (G8)",
        verdict="misprint",
        errata="errata-appG-g8",
        why="That is the two-sided filter, with right-half-plane poles against G5; the realisable optimum needs the "
        "causal part [phi_p / psi(-s)]_+ / psi(s)",
    ),
    Claim(
        "Chapter 8's loop gives g/v = (1 - H) D P, g/n = -H M and the control of Eq 8.9 (Eqs 8.4-8.9)",
        verdict="rebuilt only",
        section="appG-ch8",
        why="Solved symbolically from the loop of Fig 8.1: each residual is zero",
    ),
    Claim(
        "The equivalent noise spectrum of Chapter 8's problem is Eq 8.12",
        verdict="misprint",
        errata="errata-ch8-eq8-10-12-bracket",
        why="The multiplier lambda scales both |D|^2 and |M/P|^2, as Eq 8.14 writes it",
    ),
    Claim(
        "Eq 8.13: H = P P~ D D~ / (psi psi~), so |H|^2 = |P D / psi|^2",
        verdict="misprint",
        errata="errata-ch8-t8-3-formulas",
        why="The first form is real on the axis, so its square is |PD|^4/|psi|^4; neither form is realisable",
    ),
)
"""Appendix G's statements (and Chapter 8's use of them), in order, and where the page judges each."""

KEY_ROWS: tuple[str, ...] = (
    "appG.g8.textbook.realisable",
    "appG.g8.textbook.two_sided",
    "appG.g8.ch8.realisable",
    "appG.g8.ch8.two_sided",
    "appG.g8.ch8.column_c",
)
"""The rows of the page's "Key results" box: G8's two-sided filter against the realisable optimum."""
