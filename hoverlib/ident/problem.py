"""The fitting problem shared by :func:`~hoverlib.ident.fit_tf` and :func:`~hoverlib.ident.fit_chain`.

The checked traces of a fit, the checks of its arguments, and :func:`~hoverlib.ident.problem.minimise`, which runs
one of the searches (:data:`~hoverlib.ident.METHODS`) on a residual vector.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from scipy import optimize

from hoverlib import lti
from hoverlib.ident.experiment import Experiment
from hoverlib.ident.parametrisation import KINDS
from hoverlib.ident.search import minimize_dfp, minimize_powell_thesis

__all__ = [
    "METHODS",
    "UnstableDataWarning",
    "flag_stability_bound",
    "Trace",
    "check_data",
    "check_method",
    "check_samples",
    "minimise",
    "resolve_holds",
]

class UnstableDataWarning(UserWarning):
    """The data look like the response of an unstable plant; the fit is flagged ``success=False``."""


def flag_stability_bound(fit: dict[str, Any], bound: Sequence[str]) -> None:
    """Mark ``fit`` (the fields of :func:`minimise`) failed when its parameters sit at the stability bound.

    ``bound`` are the messages of
    :meth:`~hoverlib.ident.parametrisation.Parametrisation.at_stability_bound`, which name the
    parameters: they start the fit's ``message``, and ``success`` is False. Nothing happens
    when it is empty. (No warning: a search that runs into the bound from a poor start is an
    expected outcome of a multi-start study, and its result says so.)
    """
    if not bound:
        return
    fit["success"] = False
    fit["message"] = (
        "at the stability bound of the parametrisation: " + "; ".join(bound) + " (the data may come from a "
        "marginally stable or unstable system, which the stable model cannot represent); " + fit["message"]
    )


#: The searches of :func:`~hoverlib.ident.fit_tf` and :func:`~hoverlib.ident.fit_chain` (the optimiser is ``method``).
METHODS = ("powell", "dfp", "least_squares", "powell_thesis")


class Trace:
    """One recorded trace of a fit: its checked input record, output and weights."""

    def __init__(self, e: Experiment, trace_weight: float, hold: str) -> None:
        self.exp = e
        self.rec = lti.SampledInput(e.t, e.u, hold)
        self.y = e.y
        self.w = trace_weight * e.weights_of(e.names[0])
        self.sw = np.sqrt(self.w)
        self.n_eff = int(np.count_nonzero(self.w > 0))



def check_data(e: Experiment, what: str) -> None:
    """A ``ValueError`` naming the trace when its input, output or weights are zero everywhere."""
    name = e.names[0]
    if not np.any(e.u):
        raise ValueError(f"{what}: the input of trace {name!r} is zero everywhere; nothing excites the model")
    if not np.any(e.y):
        raise ValueError(f"{what}: the output trace {name!r} is zero everywhere; there is nothing to fit")
    if not np.any(e.weights_of(name) > 0):
        raise ValueError(f"{what}: the weights of trace {name!r} are all zero; no sample counts in the cost")


_PENALTY = 1e6
_SEARCH_DEFAULTS: dict[str, dict[str, Any]] = {
    "powell": {"xtol": 1e-8, "ftol": 1e-10, "maxfev": 20000},
    "dfp": {"gtol": 1e-6, "xtol": 1e-12, "ftol": 1e-12, "maxiter": 500, "maxfev": 20000},
    "powell_thesis": {"xtol": 1e-8, "ftol": 1e-10, "maxfev": 20000},
    "least_squares": {"method": "lm", "xtol": 1e-12, "ftol": 1e-12, "gtol": 1e-12},
}


def minimise(method: str, model_residuals, x0: np.ndarray, options: dict | None, J0: float) -> dict[str, Any]:
    """Run one of :data:`~hoverlib.ident.METHODS` on the residuals ``model_residuals(x)`` (weighted errors over
    ``sqrt(J0)``).

    A non-finite residual vector (an overflowing or rejected model) is replaced by a
    penalty of cost ``_PENALTY``. Returns the fields that :class:`~hoverlib.ident.FitResult` and
    :class:`~hoverlib.ident.ChainFitResult` share.
    """
    calls = 0

    def residuals(x: np.ndarray) -> np.ndarray:
        nonlocal calls
        calls += 1
        with np.errstate(all="ignore"):
            r = model_residuals(x)
        if not np.all(np.isfinite(r)):
            return np.full(r.size, np.sqrt(_PENALTY / r.size))
        return r

    def objective(x: np.ndarray) -> float:
        r = residuals(x)
        with np.errstate(over="ignore"):
            v = float(r @ r)
        return v if np.isfinite(v) else _PENALTY

    opts = dict(_SEARCH_DEFAULTS[method])
    opts.update(options or {})
    if method == "least_squares":
        res = optimize.least_squares(residuals, x0, **opts)
        nit = int(res.nfev)
    else:
        meth = {"powell": "Powell", "dfp": minimize_dfp, "powell_thesis": minimize_powell_thesis}[method]
        res = optimize.minimize(objective, x0, method=meth, options=opts)
        nit = int(res.get("nit", 0))
    nfev = calls  # before the two evaluations below
    return {
        "cost": objective(res.x) * J0,
        "nfev": nfev,
        "success": bool(res.success),
        "method": method,
        "x": np.asarray(res.x, dtype=float),
        "x0": x0,
        "start_cost": objective(x0) * J0,
        "message": str(res.message),
        "nit": nit,
        "raw": res,
    }


def check_method(method: str, parametrisation: str) -> None:
    """A ``ValueError`` for an unknown search or parametrisation."""
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, not {method!r}")
    if parametrisation not in KINDS:
        raise ValueError(f"parametrisation must be one of {KINDS}, not {parametrisation!r}")


def check_samples(traces: Sequence[Trace], n_params: int) -> None:
    """A ``ValueError`` when the traces hold fewer than ``2 n_params + 1`` weighted samples."""
    n = sum(tr.n_eff for tr in traces)
    if n < 2 * n_params + 1:
        raise ValueError(
            f"too few samples: {n} weighted samples for {n_params} parameters; at least {2 * n_params + 1} are needed"
        )


def resolve_holds(exps: Sequence[Experiment], hold: str | None) -> list[str]:
    """The hold of each experiment: its own, or ``hold`` for all (checked)."""
    if hold is None:
        return [e.hold for e in exps]
    if hold not in lti.HOLDS:
        raise ValueError(f"hold must be 'zoh' or 'foh', got {hold!r}")
    return [hold] * len(exps)
