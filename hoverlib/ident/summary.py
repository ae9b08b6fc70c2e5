"""A fit in its user's terms: poles, zeros, natural frequencies, damping ratios and DC gain, with their uncertainty.

The searches work in a parametrisation chosen for the search (logarithms of decay rates,
DC-gain form: :mod:`hoverlib.ident.parametrisation`), and the covariance of a fit is in
those parameters. :func:`~hoverlib.ident.summary.summarise` carries it, by the delta method, to the quantities a
control engineer reads off a model, each with its standard deviation and a confidence
interval at a stated level, and their covariance as a table with named rows and columns
(:class:`~hoverlib.ident.FitSummary`). :meth:`hoverlib.ident.FitResult.summary` and
:meth:`hoverlib.ident.ChainFitResult.summary` call it.

The intervals are the normal (first-order) ones, ``value +/- z sd`` with ``z`` the
two-sided normal quantile of the level: they are as good as the linearisation of the
model about the optimum, which is good when each standard deviation is small against its
value.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd
from scipy import stats

from hoverlib.ident.uncertainty import Estimate, jacobian
from hoverlib.lti.factors import split_conjugates

__all__ = ["FitSummary", "model_quantities", "summarise", "format_uncertain"]


def _roots(values: Any, what: str) -> tuple[list[float], list[complex]]:
    """Real roots (ascending in magnitude) and upper-half-plane roots (ascending in magnitude)."""
    real, upper = split_conjugates(np.asarray(list(values), dtype=complex), what=what)
    return sorted(real.tolist(), key=abs), sorted(upper.tolist(), key=abs)


def model_quantities(model: Any, prefix: str = "") -> dict[str, tuple[float, str]]:
    """``{name: (value, unit)}``: the DC gain, each real pole and zero, and ``omega_n``, ``zeta`` of each pair.

    ``model`` has ``zeros``, ``poles`` and ``static_gain`` (a :class:`~hoverlib.lti.factors.ZPK`).
    Real roots are numbered by increasing magnitude, pairs by increasing natural frequency;
    ``prefix`` starts every name (a block of a chain).
    """
    out: dict[str, tuple[float, str]] = {f"{prefix}DC gain": (float(model.static_gain), "1")}
    for what, values in (("pole", model.poles), ("zero", model.zeros)):
        real, pairs = _roots(values, f"{what}s")
        for i, r in enumerate(real, start=1):
            out[f"{prefix}{what} {i}"] = (float(r), "rad/s")
        for k, p in enumerate(pairs, start=1):
            wn = abs(p)
            out[f"{prefix}{what} pair {k}: omega_n"] = (float(wn), "rad/s")
            out[f"{prefix}{what} pair {k}: zeta"] = (float(-p.real / wn), "1")
    return out


def format_uncertain(value: float, sd: float, digits: int = 2) -> tuple[str, int]:
    """``("value ± sd", decimals)``: the standard deviation to ``digits`` significant figures, the value to match.

    Very large or small values are written with a common power of ten,
    ``"(1.234 ± 0.012)e-05"``; ``decimals`` is the number of decimals of the mantissa.
    A standard deviation that is zero, not finite or unknown leaves the value at six
    significant figures.
    """
    if not math.isfinite(value):
        return f"{value}", 0
    scale = 0
    if value != 0 and (abs(value) >= 1e5 or abs(value) < 1e-3):
        scale = math.floor(math.log10(abs(value)))
    v, s = value / 10.0**scale, sd / 10.0**scale
    if not (math.isfinite(s) and s > 0):
        text = f"{v:.6g} ± {'?' if not math.isfinite(s) else 0}"
        return (f"({text})e{scale:+03d}" if scale else text), 6
    decimals = max(digits - 1 - math.floor(math.log10(s)), 0)
    text = f"{v:.{decimals}f} ± {s:.{decimals}f}"
    return (f"({text})e{scale:+03d}" if scale else text), decimals


def _interval(lo: float, hi: float, decimals: int, value: float) -> str:
    scale = 0
    if value != 0 and math.isfinite(value) and (abs(value) >= 1e5 or abs(value) < 1e-3):
        scale = math.floor(math.log10(abs(value)))
    a, b = lo / 10.0**scale, hi / 10.0**scale
    if not (math.isfinite(a) and math.isfinite(b)):
        return "[?]"
    text = f"[{a:.{decimals}f}, {b:.{decimals}f}]"
    return f"{text}e{scale:+03d}" if scale else text


@dataclass(frozen=True)
class FitSummary:
    """An identified model in its user's terms, with standard deviations and confidence intervals.

    Attributes
    ----------
    table : pandas.DataFrame
        One row per quantity (index: its name): ``unit``, ``value``, ``sd``, and ``lower``,
        ``upper``, the confidence interval at :attr:`level`.
    covariance : pandas.DataFrame
        The covariance of the quantities, rows and columns named as :attr:`table`.
    parameters : pandas.DataFrame
        The fit's own parameters (index: their names in the parametrisation): ``value`` and ``sd``.
    parameter_covariance : pandas.DataFrame
        Their covariance, rows and columns named.
    level : float
        Confidence level of the intervals (0.95: 95 %).
    success : bool
        The fit's ``success`` flag.
    message : str
        The search's message (why a fit is flagged).
    """

    table: pd.DataFrame = field(repr=False)
    covariance: pd.DataFrame = field(repr=False)
    parameters: pd.DataFrame = field(repr=False)
    parameter_covariance: pd.DataFrame = field(repr=False)
    level: float
    success: bool
    message: str

    def __str__(self) -> str:
        pct = f"{100 * self.level:g} %"
        rows = [("quantity", "value ± s.d.", f"{pct} interval")]
        for name, r in self.table.iterrows():
            label = f"{name} ({r['unit']})" if r["unit"] != "1" else str(name)
            text, dec = format_uncertain(r["value"], r["sd"])
            rows.append((label, text, _interval(r["lower"], r["upper"], dec, r["value"])))
        w = [max(len(r[i]) for r in rows) for i in range(3)]
        lines = [f"{a:<{w[0]}}  {b:<{w[1]}}  {c}" for a, b, c in rows]
        status = "converged" if self.success else f"FLAGGED: {self.message}"
        return "\n".join([f"fit: {status}", *lines])

    def __repr__(self) -> str:
        return str(self)


def summarise(
    est: Estimate,
    quantities: Callable[[Any], dict[str, tuple[float, str]]],
    names: Sequence[str],
    *,
    level: float = 0.95,
    success: bool = True,
    message: str = "",
) -> FitSummary:
    """The :class:`~hoverlib.ident.FitSummary` of an estimate: ``quantities(model)`` with their covariance by the
    delta method.

    Parameters
    ----------
    est : Estimate
        Parameters, covariance and the map to the model.
    quantities : callable
        ``quantities(model) -> {name: (value, unit)}`` (:func:`~hoverlib.ident.summary.model_quantities`).
    names : sequence of str
        The name of each parameter of ``est.x``.
    level : float
        Confidence level of the intervals, in (0, 1).
    success, message
        The fit's flag and message, shown with the table.

    Raises
    ------
    ValueError
        If ``level`` is not in (0, 1) or ``names`` does not name every parameter.
    """
    if not (0 < level < 1):
        raise ValueError(f"level must be a confidence level in (0, 1), e.g. 0.95; got {level!r}")
    names = list(names)
    if len(names) != est.x.size:
        raise ValueError(f"{len(names)} parameter names for {est.x.size} parameters")
    at_x = quantities(est.model_at(est.x))
    keys = list(at_x)

    def vector(x: np.ndarray) -> np.ndarray:
        q = quantities(est.model_at(x))
        return np.array([q[k][0] if k in q else math.nan for k in keys])

    G = jacobian(vector, est.x)
    cov = G @ est.cov @ G.T
    value = np.array([at_x[k][0] for k in keys])
    sd = np.sqrt(np.maximum(np.diag(cov), 0.0))
    z = float(stats.norm.ppf(0.5 + level / 2))
    table = pd.DataFrame(
        {"unit": [at_x[k][1] for k in keys], "value": value, "sd": sd,
         "lower": value - z * sd, "upper": value + z * sd},  # fmt: skip
        index=pd.Index(keys, name="quantity"),
    )
    psd = np.sqrt(np.maximum(np.diag(est.cov), 0.0))
    return FitSummary(
        table=table,
        covariance=pd.DataFrame(cov, index=keys, columns=keys),
        parameters=pd.DataFrame({"value": est.x, "sd": psd}, index=pd.Index(names, name="parameter")),
        parameter_covariance=pd.DataFrame(est.cov, index=names, columns=names),
        level=float(level),
        success=bool(success),
        message=message,
    )
