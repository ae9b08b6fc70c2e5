"""The Appendix E page (Powell's method): the Powell procedure against SciPy's Powell, a Monte Carlo of the searches.

Appendix E prints a procedure and no numbers, so nothing here is a ledger row. The
studies run on test functions and on **surrogate** identifications (seeded); their
evaluation counts are chaotic quantities (they change with a platform's last bits),
so the Appendix E page shows them in cells excluded from nbval and
``tests/chapters/test_appE.py`` checks them within a factor. The page's Monte Carlo
(:func:`page_monte_carlo`) takes its seed and budget from :class:`Inputs`.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import control
import numpy as np
import pandas as pd
from scipy import optimize

from hoverlib.craft.surrogate import surrogate_experiment
from hoverlib.ident import fit_tf
from hoverlib.ident.experiment import random_binary_input
from hoverlib.ident.parametrisation import Parametrisation
from hoverlib.ident.search import minimize_powell_thesis
from hoverlib.ledger import Chapter
from hoverlib.ledger.claims import Claim, KeyResults
from hoverlib.ledger.report import fmt_bound, fmt_count, fmt_sig
from hoverlib.lti.factors import pole_error, siso_coefficients
from hoverlib.thesis import models
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = [
    "Inputs",
    "LEDGER",
    "perturbed_start",
    "monte_carlo",
    "monte_carlo_summary",
    "page_monte_carlo",
    "powell_test_scaling",
    "powell_comparison",
    "CLAIMS",
    "KEY_ROWS",
    "key_results_table",
    "key_results",
    "scaling_table",
    "scaling_counts",
    "comparison_table",
    "comparison_counts",
    "rosenbrock_paths",
]


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Appendix E page's inputs (``data/parameters.csv``, notebook ``appE_powell``)."""

    NOTEBOOK: ClassVar[str] = "appE_powell"
    monte_carlo_seed: int
    monte_carlo_budget: int


#: The page's ledger rows: none (Appendix E prints a procedure and no numbers).
LEDGER = Chapter("appE", Inputs)


def perturbed_start(sys: control.TransferFunction, scale: float, rng: object) -> control.TransferFunction:
    """``sys`` with every pole/zero parameter perturbed by a random factor ``exp(scale N(0,1))``.

    In the ``"poles_zeros"`` parametrisation: pole magnitudes ``a_i``, natural frequencies
    and damping ratios, zero time constants and the gain are each multiplied by an
    independent ``exp(scale * N(0, 1))`` (a start point for robustness tests). ``rng`` is a
    generator or a seed.

    Raises
    ------
    ValueError
        if ``scale`` is negative or not finite, or ``sys`` is not proper.
    """
    if not (isinstance(scale, (int, float, np.floating)) and np.isfinite(scale) and scale >= 0):
        raise ValueError(f"scale must be a finite number >= 0 (the spread of log-factors), got {scale!r}")
    rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    num, den = siso_coefficients(sys)
    nz, npl = np.trim_zeros(num, "f").size - 1, den.size - 1
    par = Parametrisation("poles_zeros", nz, npl, sys)
    x = par.x_start.copy()
    log_idx = par.log_indices()
    f = scale * rng.standard_normal(x.size)
    x = np.where(log_idx, x + f, x * np.exp(f))
    return par.to_tf(x)


def monte_carlo(
    systems: Mapping[str, tuple],
    *,
    noise_levels: Sequence[float] = (0.01, 0.05),
    n_starts: int = 4,
    methods: Sequence[str] = ("powell", "dfp", "least_squares"),
    rng: int = 2024,
    start_scale: float = 0.5,
    samples_per_level: int = 10,
    cost_rtol: float = 1e-3,
    options: Mapping[str, dict] | None = None,
) -> pd.DataFrame:
    """Seeded Monte Carlo of the searches over noise level and start point (surrogate data).

    For each system and noise level one surrogate experiment is drawn
    (:func:`hoverlib.craft.surrogate.surrogate_experiment`, random binary input
    :func:`hoverlib.ident.experiment.random_binary_input`); start
    point 0 is the automatic start (``x0=None``, :func:`start_estimate`) and starts
    ``1 .. n_starts-1`` are the true model perturbed by :func:`perturbed_start`
    (``start_scale``); every method runs from every start on the same data.

    Parameters
    ----------
    systems : dict
        ``{name: (sys, n_zeros, n_poles, t)}``.
    noise_levels : sequence of float
        Noise standard deviation as a fraction of the output rms.
    n_starts : int
        Start points per noise level (the first is automatic).
    methods : sequence of str
        Searches of :func:`fit_tf`.
    rng : int
        Seed of :func:`numpy.random.default_rng`.
    start_scale : float
        Spread of the perturbed starts.
    samples_per_level : int
        Samples per level of the random binary input.
    cost_rtol : float
        A fit is a *success* when its cost is within ``cost_rtol`` (relative) of the lowest
        cost any method reached from any start on the same data (the global minimum as
        far as can be told).
    options : dict, optional
        ``{method: options}`` passed to :func:`fit_tf`.

    Returns
    -------
    pandas.DataFrame
        One row per fit: ``system, noise, start, method, cost, nfev, pole_error,
        success`` (``start`` is ``"auto"`` or ``"perturbed k"``).

    Raises
    ------
    ValueError
        for no systems, no noise levels, a negative or NaN noise level, ``n_starts`` or
        ``samples_per_level`` below 1, no methods, or a negative ``start_scale`` or
        ``cost_rtol`` (checked before anything is fitted).
    """
    levels = np.asarray(noise_levels, dtype=float)
    problems = []
    if not len(systems):
        problems.append("no systems")
    if levels.ndim != 1 or levels.size == 0 or not np.all(np.isfinite(levels) & (levels >= 0)):
        problems.append(f"noise_levels must be non-empty, finite and >= 0, got {noise_levels!r}")
    for name, v in (("n_starts", n_starts), ("samples_per_level", samples_per_level)):
        if not (isinstance(v, (int, np.integer)) and v >= 1):
            problems.append(f"{name} must be an integer >= 1, got {v!r}")
    if isinstance(methods, str) or not len(methods):
        problems.append(f"methods must be a non-empty sequence of searches, got {methods!r}")
    for name, v in (("start_scale", start_scale), ("cost_rtol", cost_rtol)):
        if not (np.isfinite(v) and v >= 0):
            problems.append(f"{name} must be finite and >= 0, got {v!r}")
    if problems:
        raise ValueError("monte_carlo: " + "; ".join(problems))
    rng = np.random.default_rng(rng)
    rows = []
    options = dict(options or {})
    for name, (sys, nz, npl, t) in systems.items():
        t = np.asarray(t, dtype=float)
        for noise in noise_levels:
            u = random_binary_input(t.size, rng, samples_per_level=samples_per_level)
            exp = surrogate_experiment(sys, t, u, noise, rng, name=f"surrogate {name}")
            starts: list[Any] = [None] + [perturbed_start(sys, start_scale, rng) for _ in range(n_starts - 1)]
            block = []
            for si, x0 in enumerate(starts):
                for m in methods:
                    r = fit_tf([exp], nz, npl, method=m, x0=x0, options=options.get(m))
                    block.append(
                        {
                            "system": name,
                            "noise": noise,
                            "start": "auto" if si == 0 else f"perturbed {si}",
                            "method": m,
                            "cost": r.cost,
                            "start_cost": r.start_cost,
                            "nfev": r.nfev,
                            "pole_error": pole_error(r.sys, sys),
                        }
                    )
            best = min(b["cost"] for b in block)
            for b in block:
                b["success"] = bool(b["cost"] <= best * (1 + cost_rtol))
            rows += block
    return pd.DataFrame(rows)


# --------------------------------------------------------------------------- Appendix E studies


def powell_test_scaling(scales: Sequence[float] = (1e-3, 1.0, 1e3), x0: Sequence[float] = (-1.2, 1.0)) -> pd.DataFrame:
    """Appendix E's direction-replacement test, as printed and as Powell (1964), vs cost scale.

    Runs :func:`minimize_powell_thesis` on Rosenbrock's function multiplied by each of
    ``scales`` (a change of units of ``J``), with ``test="printed"`` (``J1 - J2 - Delta``
    unsquared) and ``test="powell1964"`` (squared). A test that is consistent in dimension
    gives the same search at every scale.

    Returns
    -------
    pandas.DataFrame
        ``test, scale, nfev, stages, replaced, J/scale, |x - x*|``.

    Raises
    ------
    ValueError
        if ``scales`` is empty or holds a scale that is not positive and finite, or
        ``x0`` is not two finite numbers (Rosenbrock's valley in the plane).
    """
    sc_arr, z0 = np.asarray(scales, dtype=float), np.asarray(x0, dtype=float)
    if sc_arr.ndim != 1 or sc_arr.size == 0 or not np.all(np.isfinite(sc_arr) & (sc_arr > 0)):
        raise ValueError(f"scales must be a non-empty sequence of positive finite factors, got {scales!r}")
    if z0.shape != (2,) or not np.all(np.isfinite(z0)):
        raise ValueError(f"x0 must be two finite numbers, got {x0!r}")
    return _scaling(tuple(float(v) for v in sc_arr), tuple(float(v) for v in z0)).copy()


@functools.cache
def _scaling(scales: tuple[float, ...], x0: tuple[float, ...]) -> pd.DataFrame:
    rows = []
    for test in ("powell1964", "printed"):
        for sc in scales:
            r = minimize_powell_thesis(lambda x, sc=sc: sc * optimize.rosen(x), np.asarray(x0, float), test=test)
            rows.append(
                {
                    "test": test,
                    "scale": sc,
                    "nfev": r.nfev,
                    "stages": r.nit,
                    "replaced": r.n_replaced,
                    "J/scale": r.fun / sc,
                    "|x - x*|": float(np.linalg.norm(r.x - 1.0)),
                }
            )
    return pd.DataFrame(rows)


def powell_comparison(methods: Sequence[str] = ("powell_thesis", "powell"), *, rng: int = 3) -> pd.DataFrame:
    """The Appendix E Powell procedure against SciPy's Powell on the same problems.

    Problems: Rosenbrock's function from ``(-1.2, 1)``; an ill-conditioned quadratic in
    four variables (Hessian eigenvalues 1 to 1e4 along seeded random axes, from the
    origin, minimum at ``(1, 1, 1, 1)``); and two
    identifications on **surrogate** data (random binary input, 1 % noise, seeded): the
    flat-plate model (Eq. 7.11 denominator, unit DC gain, 500 samples at 4 ms) and Eq. 7.1
    normalised to unit DC gain (250 samples at 4 ms), each from the true model perturbed
    by :func:`perturbed_start` (scale 0.3). Function minimisers are called through
    :func:`scipy.optimize.minimize`; the fits through :func:`fit_tf`.

    Returns
    -------
    pandas.DataFrame
        ``problem, method, nfev, cost, error``: ``error`` is ``|x - x*|`` for the test
        functions and the largest relative pole error (:func:`pole_error`) for the fits.

    Raises
    ------
    ValueError
        if ``methods`` is empty or names another search than ``"powell_thesis"`` and
        ``"powell"`` (the two Powell procedures this comparison is about).
    """
    if isinstance(methods, str) or not len(methods) or any(m not in ("powell_thesis", "powell") for m in methods):
        raise ValueError(f"methods must be a non-empty sequence of 'powell_thesis' and 'powell', got {methods!r}")
    return _comparison(tuple(methods), int(rng)).copy()


@functools.cache
def _comparison(methods: tuple[str, ...], seed: int) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    rows = []
    q, _ = np.linalg.qr(rng.standard_normal((4, 4)))  # a seeded rotation
    A = q @ np.diag([1.0, 1e2, 1e3, 1e4]) @ q.T
    funcs = {
        "Rosenbrock (2 variables)": (optimize.rosen, np.array([-1.2, 1.0]), np.ones(2)),
        "quadratic (4 variables, cond. 1e4)": (
            lambda x: float((x - 1) @ A @ (x - 1)),
            np.zeros(4),
            np.ones(4),
        ),
    }
    opts = {"powell": {"xtol": 1e-8, "ftol": 1e-12, "maxfev": 20000}, "powell_thesis": {}}
    for name, (f, x0, xstar) in funcs.items():
        for m in methods:
            meth = "Powell" if m == "powell" else minimize_powell_thesis
            r = optimize.minimize(f, x0, method=meth, options=opts.get(m, {}))
            rows.append(
                {
                    "problem": name,
                    "method": m,
                    "nfev": int(r.nfev),
                    "cost": float(r.fun),
                    "error": float(np.linalg.norm(r.x - xstar)),
                }
            )
    ga = models.G_alpha() / float(np.real(control.dcgain(models.G_alpha())))
    fits = {
        "flat plate, surrogate": (control.tf([676.0], models.C_7_11), 0, 2, np.arange(500) * 0.004),
        "Eq. 7.1, surrogate": (ga, 1, 6, np.arange(250) * 0.004),
    }
    for name, (g, nz, npl, t) in fits.items():
        u = random_binary_input(t.size, rng, samples_per_level=5)
        exp = surrogate_experiment(g, t, u, 0.01, rng, name=name)
        x0 = perturbed_start(g, 0.3, rng)
        for m in methods:
            r = fit_tf([exp], nz, npl, method=m, x0=x0)
            rows.append(
                {
                    "problem": name,
                    "method": m,
                    "nfev": r.nfev,
                    "cost": r.cost,
                    "error": pole_error(r.sys, g),
                }
            )
    return pd.DataFrame(rows)


def monte_carlo_summary(mc: pd.DataFrame, budget: int) -> pd.DataFrame:
    """Per system and search: successes, successes from the automatic start, fits at the budget,
    median evaluations (two figures) and median pole error of the successes.

    Raises
    ------
    ValueError
        if ``mc`` lacks a column of :func:`monte_carlo`'s table or has no rows, or
        ``budget`` is not a positive integer.
    """
    need = ["system", "method", "start", "success", "nfev", "pole_error"]
    missing = [c for c in need if c not in getattr(mc, "columns", [])]
    if missing:
        raise ValueError(f"mc lacks column(s) {missing} of the monte_carlo() table")
    if len(mc) == 0:
        raise ValueError("mc has no rows: nothing to summarise")
    if not (isinstance(budget, (int, np.integer)) and not isinstance(budget, bool) and budget > 0):
        raise ValueError(f"budget must be a positive integer number of evaluations, got {budget!r}")

    def two(n: float) -> str:
        return f"{float(f'{n:.2g}'):.0f}"

    rows = {}
    for (system, method), d in mc.groupby(["system", "method"], sort=False):
        auto = d[d.start == "auto"]
        rows[(system, method)] = {
            "success": f"{int(d.success.sum())}/{len(d)}",
            "success, auto start": f"{int(auto.success.sum())}/{len(auto)}",
            "at budget": f"{int((d.nfev >= budget).sum())}",
            "median evaluations": two(d.nfev.median()),
            "median pole error (successes)": f"{100 * d[d.success].pole_error.median():.1f} %",
        }
    return pd.DataFrame(rows).T


@functools.cache
def page_monte_carlo(inputs: Inputs) -> pd.DataFrame:
    """The Monte Carlo of the Appendix E page: Eq 7.1 (250 samples at 4 ms) and the flat plate (500 samples),
    1 % and 5 % noise, four starts, Powell, DFP and least squares, seed ``monte_carlo_seed``, Powell and DFP
    limited to ``monte_carlo_budget`` evaluations."""
    g_a = models.G_alpha() / float(np.real(control.dcgain(models.G_alpha())))
    flat = control.tf([676.0], models.C_7_11)
    systems = {"Eq 7.1": (g_a, 1, 6, np.arange(250) * 0.004), "flat plate": (flat, 0, 2, np.arange(500) * 0.004)}
    budget = int(inputs.monte_carlo_budget)
    return monte_carlo(systems, noise_levels=(0.01, 0.05), n_starts=4, methods=("powell", "dfp", "least_squares"),
                       rng=int(inputs.monte_carlo_seed), samples_per_level=5,
                       options={"powell": {"maxfev": budget}, "dfp": {"maxfev": budget}})  # fmt: skip


# --------------------------------------------------------------------------- claims and key results

#: The claims of Appendix E (and of §3.2.5-§3.2.6 about it). Appendix E prints no number, so each verdict is
#: argued in the errata entry or the section of the page it names.
CLAIMS: tuple[Claim, ...] = (
    Claim(
        "§3.2.5: Powell's method needs no derivatives of the minimised function, which makes it attractive for "
        "the sum-of-squares cost J",
        verdict="rebuilt only",
        section="appe-comparison",
        why="rebuilt as printed (minimize_powell_thesis), it reaches the same minimum as SciPy's Powell on four "
        "problems, two of them surrogate identifications",
    ),
    Claim(
        "Steps 1-5: the conjugate-direction procedure, with Step 3C's test for replacing a direction",
        verdict="misprint",
        errata="errata-appE-powell-test",
        why="Step 3C drops the square of Powell's (1964) test, so its sides scale differently with J and it fails "
        "on a rescaled cost; Steps 2A and 4B carry two index slips",
    ),
    Claim(
        "§3.2.5: the advanced Coggins unidimensional search brackets the minimum in each search direction",
        verdict="rebuilt only",
        section="appe-procedure",
        why="Davies-Swann-Campey bracketing, then Powell's quadratic interpolation: on a parabola it lands on the "
        "minimum",
    ),
    Claim(
        "Step 5: stop when every variable changes by less than the accuracy relative to itself",
        verdict="ambiguous",
        section="appe-implementation",
        why="relative to z_i the test cannot end at a parameter near zero; the implementation divides by "
        "max(|z_i|, 1)",
    ),
    Claim(
        "§3.2.6: the Davidon-Fletcher-Powell algorithm is an alternative choice",
        verdict="rebuilt only",
        section="appe-monte-carlo",
        why="on surrogate fits of Eq 7.1 from perturbed starts DFP, like Powell, creeps and uses up its budget; "
        "least squares from the same starts does not",
    ),
)

#: Appendix E prints no numbers, so the page has no ledger rows; its key results are :func:`key_results_table`.
KEY_ROWS: tuple[str, ...] = ()



def key_results_table(inputs: Inputs) -> pd.DataFrame:
    """The page's checks of Appendix E's procedure that do not move with a platform: ``result``, ``value``, ``where``.

    Evaluation and stage counts are left out (they are chaotic); convergence within 200
    stages and the final costs are not.
    """
    lam, _, _ = _line_search_demo()
    sc = powell_test_scaling()
    conv = sc.assign(ok=sc["stages"] < 200).groupby("test", sort=False)["ok"].agg(["sum", "size"])
    cmp = powell_comparison()
    costs = cmp.pivot(index="problem", columns="method", values="cost")
    same = ((costs["powell_thesis"] - costs["powell"]).abs() <= 1e-3 * costs.abs().max(axis=1) + 1e-12).sum()
    rows = [
        ("Coggins line search on (λ − 3.7)² + 1 from 0", f"λ* = {lam:.6f}", "Steps 1-5"),
        ("Step 3C with the square, Rosenbrock's J times 10⁻³, 1, 10³",
         f"converges at {conv.loc['powell1964', 'sum']} of {conv.loc['powell1964', 'size']} scales", "Step 3C"),
        ("Step 3C as printed, the same runs",
         f"converges at {conv.loc['printed', 'sum']} of {conv.loc['printed', 'size']} scales", "Step 3C"),
        ("Appendix E procedure and SciPy's Powell, the same problems",
         f"the same minimum on {same} of {len(costs)}", "comparison"),
    ]  # fmt: skip
    return pd.DataFrame(rows, columns=["result", "value", "where"]).set_index("result")


def _line_search_demo() -> tuple[float, float, int]:
    """The Coggins line search of the page on ``(lambda - 3.7)^2 + 1`` from 0, first step 0.1."""
    from hoverlib.ident.search import coggins_line_search

    return coggins_line_search(lambda a: (a - 3.7) ** 2 + 1.0, 3.7**2 + 1.0, step=0.1)


def key_results(inputs: Inputs) -> KeyResults:
    """The "Key results" box of the page: :func:`key_results_table` (the Scorecard holds no Appendix E row)."""
    import html

    table = key_results_table(inputs)
    body = table.to_html(classes=["hoverlib-wide", "dataframe"], border=0, escape=True)
    out = KeyResults(table)
    out.hoverlib_html = (
        '<div class="admonition hoverlib-key-results"><p class="admonition-title">Key results</p>'
        f'<div class="hoverlib-scroll">{body}</div><p class="hoverlib-more">{html.escape(_NO_ROWS)}</p></div>'
    )
    return out


_NO_ROWS = ("Appendix E prints no numbers, so the Scorecard holds no row of it: these are this page's own checks "
            "of its procedure (evaluation counts, which move with a platform's last bits, are left out).")  # fmt: skip


# --------------------------------------------------------------------------- the page's tables of the studies


def scaling_table(sc: pd.DataFrame) -> pd.DataFrame:
    """:func:`powell_test_scaling` as the page shows it: test, scale of J, converged (within 200 stages), distance."""
    return pd.DataFrame({"test": sc["test"], "scale of J": sc["scale"].map(lambda v: f"{v:g}"),
                         "converged": sc["stages"] < 200,
                         "|z - z*|": sc["|x - x*|"].map(lambda v: fmt_bound(v, 1e-6))})  # fmt: skip


def scaling_counts(sc: pd.DataFrame) -> pd.DataFrame:
    """The chaotic counts of :func:`powell_test_scaling`: stages, directions replaced, evaluations (two figures)."""
    return pd.DataFrame({"test": sc["test"], "scale of J": sc["scale"].map(lambda v: f"{v:g}"), "stages": sc["stages"],
                         "directions replaced": sc["replaced"], "evaluations": sc["nfev"].map(fmt_count)})  # fmt: skip


def comparison_table(cmp: pd.DataFrame) -> pd.DataFrame:
    """:func:`powell_comparison` as the page shows it: final cost (4 figures) and error (2 figures), floored."""
    return pd.DataFrame({"problem": cmp["problem"], "method": cmp["method"],
                         "final cost": cmp["cost"].map(lambda v: fmt_sig(v, 4) if v > 1e-12 else "< 1e-12"),
                         "error": cmp["error"].map(lambda v: fmt_sig(v, 2) if v > 1e-8 else "< 1e-8")})  # fmt: skip


def comparison_counts(cmp: pd.DataFrame) -> pd.DataFrame:
    """The chaotic evaluation counts of :func:`powell_comparison` (two figures)."""
    return pd.DataFrame({"problem": cmp["problem"], "method": cmp["method"], "evaluations": cmp["nfev"].map(fmt_count)})


def rosenbrock_paths(x0: Sequence[float] = (-1.2, 1.0)) -> dict[str, tuple[np.ndarray, Any]]:
    """The Appendix E procedure and SciPy's Powell on Rosenbrock's function: ``{name: (points per stage, result)}``.

    One point per stage (the ``callback`` of :func:`scipy.optimize.minimize`), the start first.
    """
    paths = {}
    for name, meth in (("Appendix E procedure", minimize_powell_thesis), ("SciPy Powell", "Powell")):
        pts = [np.asarray(x0, dtype=float)]
        opts = {"xtol": 1e-8} | ({"ftol": 1e-12, "maxfev": 20000} if meth == "Powell" else {})
        r = optimize.minimize(optimize.rosen, pts[0], method=meth, options=opts,
                              callback=lambda xk, *a, pts=pts: pts.append(np.copy(getattr(xk, "x", xk))))  # fmt: skip
        paths[name] = (np.array(pts), r)
    return paths
