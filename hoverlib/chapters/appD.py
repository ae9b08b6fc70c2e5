"""The Appendix D page (time-domain response): Eq 7.1 realised, its inverse Laplace transform, the routes compared.

Appendix D realises Eq D.1 in the companion form D.9, integrates it by Runge-Kutta
(§D.1.2) and inverts its Laplace transform case by case: distinct real roots (D.17),
repeated real roots (D.21), complex pairs (D.25, D.27). The library holds the routes
(:mod:`hoverlib.lti`); this page compares them:

* :func:`partial_fraction_table`: the terms of a partial-fraction expansion by case;
* :func:`pole_case_responses`: the unit-step response of each pole case of
  :data:`POLE_CASES` by the inverse Laplace transform, Runge-Kutta and exact
  zero-order-hold discretisation against python-control (:class:`PoleCaseResponses`
  tabulates and draws them);
* :func:`conditioning_table`: the step response of Eq 7.1 and of the expanded product
  Eqs 7.3·7.2·7.1 by several routes against an 80-bit extended-precision reference of the
  printed factors (:func:`eq_7_1_reference`), and :func:`ill_conditioned_errors`, the two
  routes that fail;
* :func:`hold_table`: the input between samples (zoh, foh) against python-control;
* :func:`live_errors`: the routes the benchmark times (``benchmarks/bench_lti.py``), against
  the same reference.

Appendix D prints a method and no numbers, so nothing here is a ledger row: its claims
(:data:`CLAIMS`) carry verdicts argued on the page, and its key results
(:func:`key_results`) are the page's own checks of the methods. The one input a reader
may change is the sampling interval of the Eq 7.1 grids, ``conditioning_dt``
(:class:`Inputs`).
"""

from __future__ import annotations

import functools
import warnings
from dataclasses import dataclass
from typing import ClassVar

import control
import numpy as np
import pandas as pd
import scipy.linalg
import scipy.signal

from hoverlib import lti
from hoverlib.ledger import Chapter
from hoverlib.ledger.claims import Claim, KeyResults
from hoverlib.ledger.report import fmt_bound
from hoverlib.lti import reference
from hoverlib.lti.fractions import PartialFractions
from hoverlib.thesis import models
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = [
    "Inputs",
    "LEDGER",
    "GRID_SAMPLES",
    "conditioning_grid",
    "partial_fraction_table",
    "POLE_CASES",
    "ROUTES",
    "SHOWN",
    "PoleCaseResponses",
    "pole_case_responses",
    "eq_7_1_reference",
    "T_PRODUCT",
    "conditioning_table",
    "ill_conditioned_errors",
    "hold_table",
    "live_errors",
    "live_error_table",
    "CLAIMS",
    "KEY_ROWS",
    "key_results_table",
    "key_results",
]


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Appendix D page's inputs (``data/parameters.csv``, notebook ``appD_time_domain``)."""

    NOTEBOOK: ClassVar[str] = "appD_time_domain"
    conditioning_dt: float


#: The page's ledger rows: none (Appendix D prints a method and no numbers).
LEDGER = Chapter("appD", Inputs)

#: Samples of the Eq 7.1 grids of the conditioning study and the benchmark.
GRID_SAMPLES = 10_000


def conditioning_grid(inputs: Inputs) -> np.ndarray:
    """The Eq 7.1 time grid (s): :data:`GRID_SAMPLES` samples ``conditioning_dt`` apart from 0."""
    return np.arange(GRID_SAMPLES) * inputs.conditioning_dt


def partial_fraction_table(pf: PartialFractions) -> pd.DataFrame:
    """The terms of a partial-fraction expansion (:func:`hoverlib.lti.partial_fractions`), one row a pole.

    Columns ``case`` (the equation of Appendix D it follows), ``pole (1/s)`` (a pair as
    ``re ± im j``) and ``coefficients`` (4 figures; a pair's cosine and sine coefficients).
    """
    rows = []
    for r in pf.table():
        pole = r["pole"]
        coef = r.get("coefficients") or list(zip(r["cos coefficient A_1"], r["sin coefficient A"], strict=True))
        rows.append({
            "case": r["case"],
            "pole (1/s)": f"{pole.real:.2f}" + (f" ± {pole.imag:.2f}j" if np.iscomplexobj(pole) else ""),
            "coefficients": ", ".join(f"{c:.4g}" if np.isscalar(c) else f"cos {c[0]:.4g}, sin {c[1]:.4g}"
                                      for c in coef),
        })  # fmt: skip
    return pd.DataFrame(rows)


#: The pole cases of Eqs D.14-D.27 (and the cases around them), each a small model; Eq 7.1 last.
POLE_CASES = {
    "distinct real (D.17)": control.tf([3.0, 1.0], [1.0, 5.0, 6.0]),
    "double real (D.21)": control.tf([1.0, 3.0], np.poly([-2.0, -2.0, -5.0])),
    "triple real (D.21)": control.tf([4.0, 1.0], np.poly([-2.0, -2.0, -2.0])),
    "complex pair (D.25+D.27)": control.tf([1.0, 2.0], [1.0, 2.0, 26.0]),
    "complex pair + real": control.tf([2.0, 1.0, 3.0], np.polymul([1, 2, 26], [1, 4])),
    "biproper (D.1, d'=2)": control.tf([2.0, 3.0, 4.0], [1.0, 2.0, 26.0]),
    "integrator": control.tf([1.0], [1.0, 3.0, 0.0]),
    "unstable": control.tf([1.0], [1.0, -1.0, 9.0]),
    "Eq 7.1": models.G_alpha(),
}
#: The routes of :func:`hoverlib.lti.step` compared with python-control: label -> ``method``.
ROUTES = {"ILT": "ilt", "Runge-Kutta": "rk", "ZOH exact": "exact"}
#: The pole cases :meth:`PoleCaseResponses.plot` draws.
SHOWN = ("distinct real (D.17)", "triple real (D.21)", "complex pair (D.25+D.27)", "complex pair + real",
         "biproper (D.1, d'=2)", "Eq 7.1")  # fmt: skip


@dataclass(frozen=True)
class PoleCaseResponses:
    """Unit-step responses of each pole case by each route (:func:`pole_case_responses`).

    ``t[case]``: its time grid (s); ``responses[case][route]``: the response by each label of
    :data:`ROUTES` and by ``"python-control"`` (:func:`control.step_response`), the reference.
    """

    t: dict[str, np.ndarray]
    responses: dict[str, dict[str, np.ndarray]]

    def table(self) -> pd.DataFrame:
        """Relative error of each route against python-control, as a bound (``fmt_bound``, floor 1e-9)."""
        return pd.DataFrame({name: {label: fmt_bound(lti.relative_error(y, r["python-control"]), floor=1e-9)
                                    for label, y in r.items() if label != "python-control"}
                             for name, r in self.responses.items()}).T  # fmt: skip

    def plot(self, shown: tuple[str, ...] = SHOWN):
        """The responses of the cases ``shown`` (three rows of two panels), every route on each; returns the axes."""
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(3, 2, figsize=(7, 7), layout="constrained")
        styles = {"ILT": dict(lw=2.5, alpha=0.5), "Runge-Kutta": dict(ls="", marker="o", ms=3, markevery=20),
                  "ZOH exact": dict(ls="--", lw=1.2), "python-control": dict(ls=":", lw=1.5, color="k")}  # fmt: skip
        for ax, name in zip(axes.flat, shown, strict=False):
            for label, y in self.responses[name].items():
                ax.plot(self.t[name], y, label=label, **styles[label])
            ax.set_title(name, fontsize=10)
        for ax in axes[-1]:
            ax.set_xlabel("time t (s)")
        for ax in axes[:, 0]:
            ax.set_ylabel("step response y")
        axes[0, 0].legend(fontsize=8)
        return axes


@functools.cache
def pole_case_responses() -> PoleCaseResponses:
    """Each case of :data:`POLE_CASES` by each route of :data:`ROUTES` and python-control, 401 samples.

    Over 0-0.3 s for Eq 7.1, 0-4 s for the others.
    """
    t = {name: np.linspace(0, 0.3 if name == "Eq 7.1" else 4.0, 401) for name in POLE_CASES}
    resp = {name: {label: lti.step(g, t[name], m) for label, m in ROUTES.items()} for name, g in POLE_CASES.items()}
    for name, g in POLE_CASES.items():
        resp[name]["python-control"] = control.step_response(g, t[name]).outputs
    return PoleCaseResponses(t, resp)


@functools.cache
def eq_7_1_reference(inputs: Inputs) -> np.ndarray:
    """The unit-step response of Eq 7.1's printed factors on :func:`conditioning_grid`, in 80-bit precision."""
    return reference.extended_precision_response(*models.FACTORS["7.1"], conditioning_grid(inputs))


#: The grid of the expanded product Eqs 7.3·7.2·7.1 (s).
T_PRODUCT = np.linspace(0, 1, 2001)


def _product() -> tuple[control.TransferFunction, np.ndarray]:
    """The expanded product Eqs 7.3·7.2·7.1 and its step response from the printed factors (80-bit)."""
    g3 = models.G_LC() * models.G_alphaL() * models.G_alpha()
    num3, den3 = ([f for eq in ("7.1", "7.2", "7.3") for f in models.FACTORS[eq][i]] for i in (0, 1))
    return g3, reference.extended_precision_response(num3, den3, T_PRODUCT)


def conditioning_table(inputs: Inputs) -> pd.DataFrame:
    """The step response of Eq 7.1 and of Eqs 7.3·7.2·7.1 by each well-conditioned route, against the reference.

    Columns ``model``, ``route``, ``relative error of step response`` (a bound, :func:`fmt_bound`).
    """
    t = conditioning_grid(inputs)
    u = np.ones(t.size)
    g = models.G_alpha()
    ref = eq_7_1_reference(inputs)
    g3, ref3 = _product()
    t3 = T_PRODUCT
    series = control.ss(models.G_LC()) * control.ss(models.G_alphaL()) * control.ss(models.G_alpha())
    p3 = control.ss(g3)
    ab, tb = scipy.linalg.matrix_balance(p3.A, permute=False)
    balanced = control.ss(ab, np.linalg.solve(tb, p3.B), p3.C @ tb, p3.D)
    printed_poles = np.concatenate([np.roots(f) for eq in ("7.1", "7.2", "7.3") for f in models.FACTORS[eq][1]])
    pole_err = max(np.min(np.abs(np.roots(g3.den[0][0]) - p)) / abs(p) for p in printed_poles)
    rel = lti.relative_error
    return pd.DataFrame([
        ("Eq 7.1", "lti.simulate, zoh (modal form)", fmt_bound(rel(lti.simulate(g, t, u), ref), 1e-12)),
        ("Eq 7.1", "python-control step_response", fmt_bound(rel(control.step_response(g, t).outputs, ref), 1e-12)),
        ("7.3·7.2·7.1", "np.roots of the expanded denominator (largest relative pole error)",
         fmt_bound(pole_err, 1e-12)),
        ("7.3·7.2·7.1", "scipy.signal.step, expanded tf",
         fmt_bound(rel(scipy.signal.step((g3.num[0][0], g3.den[0][0]), T=t3)[1], ref3), 1e-12)),
        ("7.3·7.2·7.1", "python-control, expanded tf, realisation balanced",
         fmt_bound(rel(control.step_response(balanced, t3).outputs, ref3), 1e-12)),
        ("7.3·7.2·7.1", "python-control, series of factor ss",
         fmt_bound(rel(control.step_response(series, t3).outputs, ref3), 1e-9)),
        ("7.3·7.2·7.1", "lti.step (ILT, from zeros/poles)", fmt_bound(rel(lti.step(g3, t3), ref3), 1e-12)),
        ("7.3·7.2·7.1", "lti.simulate, foh (modal form)",
         fmt_bound(rel(lti.simulate(g3, t3, np.ones(t3.size), "foh"), ref3), 1e-12)),
    ], columns=["model", "route", "relative error of step response"])  # fmt: skip


def ill_conditioned_errors(inputs: Inputs) -> dict[str, float]:
    """Relative errors of the two ill-conditioned routes: amplified rounding noise, which moves with a platform.

    ``"c2d polynomial"``: Eq 7.1 discretised (zoh, ``conditioning_dt``) as a polynomial in
    ``z`` and run by :func:`scipy.signal.lfilter`; ``"unbalanced expanded tf"``: python-control
    on the expanded Eqs 7.3·7.2·7.1 without balancing.
    """
    t = conditioning_grid(inputs)
    gd = control.sample_system(models.G_alpha(), inputs.conditioning_dt, method="zoh")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scipy warns "Badly conditioned filter coefficients"
        naive = scipy.signal.lfilter(gd.num[0][0], gd.den[0][0], np.ones(t.size))
    g3, ref3 = _product()
    return {
        "c2d polynomial": lti.relative_error(naive, eq_7_1_reference(inputs)),
        "unbalanced expanded tf": lti.relative_error(control.step_response(g3, T_PRODUCT).outputs, ref3),
    }


def hold_table() -> pd.DataFrame:
    """The flat plate (Eq 7.11, unit static gain) driven by a sine plus a square wave at 1 ms: the holds compared.

    zoh against foh (different input models), and zoh against foh delayed by half a
    sample (a staircase through the samples is, at low frequencies, the sampled signal
    delayed by ``dt/2``: the mechanism of their difference); each hold against
    python-control's route for the same hold; Runge-Kutta with the linear hold against the
    exact foh.
    """
    g = control.tf([676.0], models.C_7_11)
    t = np.arange(0, 2, 1e-3)
    u = np.sin(2 * np.pi * 1.5 * t) + 0.3 * np.sign(np.sin(2 * np.pi * 0.4 * t))
    y_zoh, y_foh = lti.simulate(g, t, u, "zoh"), lti.simulate(g, t, u, "foh")
    y_foh_late = lti.simulate(g, t, np.interp(t - 0.5e-3, t, u, left=0.0), "foh")
    pc_foh = control.forced_response(g, t, u).outputs
    pc_zoh = control.forced_response(control.sample_system(control.ss(g), 1e-3, "zoh"), t, u).outputs
    rk = lti.simulate(g, t[:400], u[:400], "foh", method="rk")
    return pd.DataFrame([
        ("zoh vs foh (different input models)", fmt_bound(lti.relative_error(y_zoh, y_foh))),
        ("zoh vs foh of the input delayed by dt/2", fmt_bound(lti.relative_error(y_zoh, y_foh_late))),
        ("foh vs control.forced_response (both linear hold)", fmt_bound(lti.relative_error(y_foh, pc_foh))),
        ("zoh vs control.sample_system(zoh) + forced_response", fmt_bound(lti.relative_error(y_zoh, pc_zoh))),
        ("rk, hold='foh' vs foh", fmt_bound(lti.relative_error(rk, y_foh[:400]), 1e-9)),
    ], columns=["comparison (Eq 7.11, dt = 1 ms)", "relative error"])  # fmt: skip


def live_errors(inputs: Inputs) -> dict[str, float]:
    """Relative error of each route the benchmark times, for Eq 7.1's unit step on :func:`conditioning_grid`."""
    g = models.G_alpha()
    t = conditioning_grid(inputs)
    u = np.ones(t.size)
    live = {
        "ilt": lti.step(g, t),
        "zoh": lti.simulate(g, t, u),
        "foh": lti.simulate(g, t, u, "foh"),
        "rk (modal)": lti.step(g, t, "rk"),
        "rk (companion D.9)": lti.step(g, t, "rk", realisation="companion"),
        "control.forced_response": control.forced_response(g, t, u).outputs,
    }
    ref = eq_7_1_reference(inputs)
    return {k: lti.relative_error(y, ref) for k, y in live.items()}


def live_error_table(inputs: Inputs, recorded: dict[str, float]) -> pd.DataFrame:
    """:func:`live_errors` as bounds (floor 1e-9) beside the errors a benchmark ``recorded`` (``{method: error}``)."""
    live = live_errors(inputs)
    return pd.DataFrame({
        "relative error (live)": {k: fmt_bound(v, 1e-9) for k, v in live.items()},
        "relative error (benchmark)": {k: f"{recorded[k]:.1e}" if k in recorded else "—" for k in live},
    })  # fmt: skip


# --------------------------------------------------------------------------- claims and key results

#: The claims of Appendix D (and of §3.2.3 about it). Appendix D prints no number, so each verdict is argued
#: in the errata entry or the section of the page it names.
CLAIMS: tuple[Claim, ...] = (
    Claim(
        "§D.1.1, Eq D.9: every proper rational transfer function is realised by the companion form D.9 "
        "(after Chen)",
        verdict="rebuilt only",
        section="appd-realisation",
        why="D.9 built as printed is python-control's realisation transposed with its states reversed, exactly",
    ),
    Claim(
        "Eqs D.6-D.8: the state variables of D.6 and their derivatives lead to D.9",
        verdict="misprint",
        errata="errata-eq-d-7-dots",
        why="D.7 dots its left sides and the last term of D.8 is left underived (errata); D.9 itself is right",
    ),
    Claim(
        "§D.1.2: Runge-Kutta with an automatically changed step integrates D.9; the impulse response is the "
        "time derivative of the step response",
        verdict="rebuilt only",
        section="appd-pole-cases",
        why="adaptive Runge-Kutta (DOP853) on D.9 agrees with python-control to 1e-9 on every pole case",
    ),
    Claim(
        "§D.1.2, Eq D.11: in the case of an improper transfer function (D.1), the step response adds d'u",
        verdict="misprint",
        errata="errata-eq-d-11-improper",
        why="D.1 is proper (biproper), not improper; an improper transfer function has no realisation of form D.2",
    ),
    Claim(
        "§D.1.5, Eqs D.18-D.21: a repeated real root contributes a polynomial in t times its exponential",
        verdict="misprint",
        errata="errata-eq-d-18-indices",
        why="the distinct roots are numbered two ways; with one numbering the double and triple roots agree with "
        "python-control to 1e-9",
    ),
    Claim(
        "§D.1.6, Eqs D.22-D.27: a complex pair inverts to a cosine term (D.25) or, when A_1 = 0, a sine term (D.27)",
        verdict="misprint",
        errata="errata-eq-d-25-complex-pair",
        why="a general pair needs both terms; with D.25 alone the step response of Eq 7.1 is 43 % out",
    ),
    Claim(
        "§3.2.3: Runge-Kutta is a long and expensive process, which the ILT speeds up",
        verdict="rebuilt only",
        section="appd-speed",
        why="measured: for Eq 7.1 the ILT is about two orders of magnitude faster than adaptive Runge-Kutta",
    ),
    Claim(
        "§3.2.3: with random input signals the Runge-Kutta subroutine must be used",
        verdict="not reproduced",
        section="appd-holds",
        why="a sampled input has no Laplace transform, but with its hold stated (zoh or foh) an exact "
        "discretisation is exact to rounding, and about 100 times faster than forced_response",
    ),
)

#: Appendix D prints no numbers, so the page has no ledger rows; its key results are :func:`key_results_table`.
KEY_ROWS: tuple[str, ...] = ()



def key_results_table(inputs: Inputs) -> pd.DataFrame:
    """The page's own checks of Appendix D's methods: ``result`` (index), ``value`` and ``where`` (the section)."""
    pf = lti.partial_fractions(models.G_alpha(), "step")
    t = np.linspace(0, 1, 10001)
    cases = pole_case_responses()
    worst = max(lti.relative_error(y, r["python-control"]) for r in cases.responses.values()
                for label, y in r.items() if label != "python-control")  # fmt: skip
    hold = hold_table().set_index("comparison (Eq 7.11, dt = 1 ms)")["relative error"]
    pc = control.ss(models.G_alpha())
    S = lti.companion(models.G_alpha())
    J = np.eye(S.A.shape[0])[::-1]
    same = np.array_equal(S.A, J @ pc.A.T @ J) and np.array_equal(S.B, J @ pc.C.T) and np.array_equal(S.C, pc.B.T @ J)
    rows = [
        ("Eq D.9 for Eq 7.1 against python-control's realisation", "transposed and reversed, exactly" if same
         else "differs", "D.1.1"),
        ("ILT, Runge-Kutta and exact ZOH against python-control, nine models", fmt_bound(worst, 1e-9), "D.1.2-D.1.6"),
        ("Eq 7.1's step response with Eq D.25 alone (sine parts dropped)",
         f"{100 * lti.relative_error(pf.cosine_terms_only()(t), pf(t)):.0f} % out", "D.1.6"),
        ("zoh against foh, the same samples (Eq 7.11, 1 ms)", hold.iloc[0], "§3.2.3"),
        ("zoh against foh of the input delayed by half a sample", hold.iloc[1], "§3.2.3"),
    ]  # fmt: skip
    return pd.DataFrame(rows, columns=["result", "value", "where"]).set_index("result")


def key_results(inputs: Inputs) -> KeyResults:
    """The "Key results" box of the page: :func:`key_results_table` (the Scorecard holds no Appendix D row)."""
    import html

    table = key_results_table(inputs)
    body = table.to_html(classes=["hoverlib-wide", "dataframe"], border=0, escape=True)
    out = KeyResults(table)
    out.hoverlib_html = (
        '<div class="admonition hoverlib-key-results"><p class="admonition-title">Key results</p>'
        f'<div class="hoverlib-scroll">{body}</div><p class="hoverlib-more">{html.escape(_NO_ROWS)}</p></div>'
    )
    return out


_NO_ROWS = ("Appendix D prints no numbers, so the Scorecard holds no row of it: these are this page's own checks of "
            "its methods, relative errors as bounds.")  # fmt: skip
