"""Parameter identification by output-error minimisation, Chapter 3: the costs, the fits and their uncertainty.

The thesis (sections 3.2.2-3.2.7) fits a linear transfer function (Eq 3.1),
parametrised by its coefficients or by its poles and zeros
(:mod:`hoverlib.ident.parametrisation`), to recorded responses (an
:class:`~hoverlib.ident.experiment.Experiment`) by minimising the sum of squared errors
between the measured and the model output (Eq 3.12, or Eqs 3.13-3.14 for several
traces at once) with Powell's conjugate-direction search or the
Davidon-Fletcher-Powell search (:mod:`hoverlib.ident.search`).

This module provides the costs (:func:`~hoverlib.ident.cost`, :func:`~hoverlib.ident.multi_trace_cost`), the fits
(:func:`~hoverlib.ident.fit_tf` for one model and one or several traces, :func:`~hoverlib.ident.fit_chain` for a
chain of blocks with a trace after each, as the thesis identifies Eqs 7.2-7.3) and
their results, with the covariance of the estimate (:attr:`~hoverlib.ident.FitResult.cov`) and the
delta method to any quantity of the model (:func:`~hoverlib.ident.delta_method`).

Model outputs are the exact response of the model, from rest, to the experiment's
input under its hold (``"zoh"``: constant between samples; ``"foh"``: linear),
computed by :mod:`hoverlib.lti` through its checked-once fast path
(:class:`hoverlib.lti.SampledInput`). ``fit_tf(..., initial_state=True)`` also
estimates the state at the first sample (the free response is projected out of
the residuals).

Covariance
----------
At the optimum ``x`` the Gauss-Newton approximation gives

.. math::

    \\operatorname{cov} x = H^{-1} J^T \\Omega \\Sigma \\Omega J H^{-1}, \\qquad H = J^T \\Omega J,

with ``J`` the Jacobian of the model outputs (central differences), ``Omega`` the
cost's weights (``omega_j omega_i``) and ``Sigma`` each trace's noise variance
estimated from its residuals. When the weights are inverse noise variances this is
the usual ``sigma^2 (J^T J)^{-1}``; at the true model with the true noise it is the
Cramér-Rao bound (:meth:`~hoverlib.ident.FitResult.cramer_rao`).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import control
import numpy as np

from hoverlib.ident.costs import check_trace_weights
from hoverlib.ident.experiment import Experiment
from hoverlib.ident.parametrisation import Parametrisation, check_orders
from hoverlib.ident.problem import (
    Trace,
    UnstableDataWarning,
    check_data,
    check_method,
    check_samples,
    flag_stability_bound,
    minimise,
    resolve_holds,
)
from hoverlib.ident.start_estimate import srivc, stabilise
from hoverlib.ident.summary import FitSummary, model_quantities, summarise
from hoverlib.ident.uncertainty import Estimate, covariance, cramer_rao_cov, delta_method
from hoverlib.lti.factors import ZPK

__all__ = ["FitResult", "fit_tf"]


def _free_basis(poles: list[complex], t: np.ndarray) -> np.ndarray:
    """Free-response modes of the poles at ``t`` (columns): ``e^{pt}``, and ``Re, Im e^{pt}`` per pair."""
    cols = []
    for p in poles:
        if p.imag > 0:
            e = np.exp(p * t)
            cols += [e.real, e.imag]
        elif p.imag == 0:
            cols.append(np.exp(p.real * t))
    return np.column_stack(cols) if cols else np.zeros((t.size, 0))


def _as_experiments(experiments: Any) -> list[Experiment]:
    if isinstance(experiments, Experiment):
        return experiments.split()
    if isinstance(experiments, tuple) and len(experiments) == 3 and np.ndim(experiments[0]) == 1:
        return [Experiment(*experiments)]
    out: list[Experiment] = []
    for k, e in enumerate(experiments):
        if isinstance(e, Experiment):
            out += e.split()
        elif len(e) == 3:
            out.append(Experiment(*e, name=f"#{k}"))
        else:
            raise ValueError(f"experiment {k} must be an Experiment or a (t, u, y) triple")
    if not out:
        raise ValueError("no experiments given")
    return out


# --------------------------------------------------------------------------- results


@dataclass
class FitResult:
    """Result of :func:`~hoverlib.ident.fit_tf`.

    Attributes
    ----------
    sys : control.TransferFunction
        The identified model (expanded; read factors from :attr:`zpk`).
    cost : float
        The cost ``J`` of Eq 3.12 (one trace) or Eq 3.13 (several) at ``sys``.
    nfev : int
        Cost (model-simulation) evaluations of the search, finite differences included;
        the start estimate and the covariance are not counted.
    success : bool
        The search's own convergence flag (False also when the data look unstable).
    method : str
        The search used.
    x : numpy.ndarray
        Final parameter vector in ``parametrisation``.
    cov : numpy.ndarray
        Covariance of ``x`` (module docstring).
    noise_sd : numpy.ndarray
        Noise standard deviation of each trace, estimated from its residuals.
    x0, start, start_cost
        Start vector, (stabilised) start model and ``J`` there.
    parametrisation : Parametrisation
        The map between ``x`` and the model.
    experiments : list of Experiment
        The single-trace experiments fitted.
    hold : list of str
        The input hold assumed for each experiment.
    message, nit, raw
        The search's message, iterations (stages for Powell) and result object.
    """

    sys: control.TransferFunction
    cost: float
    nfev: int
    success: bool
    method: str
    x: np.ndarray
    cov: np.ndarray
    noise_sd: np.ndarray
    x0: np.ndarray
    start: control.TransferFunction
    start_cost: float
    parametrisation: Parametrisation
    experiments: list = field(default_factory=list)
    hold: list = field(default_factory=list)
    message: str = ""
    nit: int = 0
    raw: Any = None
    initial_state: bool = False
    _predict: Any = None

    @property
    def zpk(self) -> ZPK:
        """The fit in factored form (zeros, poles, gain), straight from the parameters."""
        return ZPK(*self.parametrisation.zpk(self.x))

    @property
    def poles(self) -> np.ndarray:
        """Poles of the identified model."""
        return self.zpk.poles

    @property
    def zeros(self) -> np.ndarray:
        """Zeros of the identified model."""
        return self.zpk.zeros

    @property
    def estimate(self) -> Estimate:
        """:class:`~hoverlib.ident.Estimate` of the fit (``x``, ``cov``, map to the model)."""
        return Estimate(self.x, self.cov, lambda v: ZPK(*self.parametrisation.zpk(v)))

    def sd(self, quantity: Callable[[ZPK], float]) -> float:
        """Standard deviation of ``quantity(zpk)`` by the delta method (:func:`~hoverlib.ident.delta_method`)."""
        return delta_method(self, quantity)[1]

    def outputs(self) -> list[np.ndarray]:
        """The model output for each experiment (with the estimated initial state, if any)."""
        return self._predict(self.x)

    def cramer_rao(self, truth: control.TransferFunction, noise_sd: Sequence[float] | None = None) -> Estimate:
        """The Cramér-Rao bound of this experiment design at the model ``truth`` (same orders and structure).

        ``noise_sd``: the true noise s.d. per experiment (default: each surrogate
        experiment's own ``noise_sd``). Returns an :class:`~hoverlib.ident.Estimate` at the true parameters.
        """
        par = Parametrisation(self.parametrisation.kind, self.parametrisation.n_zeros,
                              self.parametrisation.n_poles, stabilise(control.tf(truth)))  # fmt: skip
        if noise_sd is None:
            noise_sd = [e.noise_sd[e.names[0]] for e in self.experiments]
        traces = self._traces
        xt = par.x_start
        predict = _predictor(traces, par.zpk, self.initial_state)
        return Estimate(xt, cramer_rao_cov(predict, traces, xt, noise_sd), lambda v: ZPK(*par.zpk(v)))

    @property
    def names(self) -> list[str]:
        """The name of each entry of :attr:`x` (:meth:`~hoverlib.ident.parametrisation.Parametrisation.names`)."""
        return self.parametrisation.names()

    def summary(self, level: float = 0.95) -> FitSummary:
        """The model in its user's terms, each quantity with its s.d. and a confidence interval at ``level``.

        The DC gain, each real pole and zero (rad/s), and the natural frequency
        ``omega_n`` (rad/s) and damping ratio ``zeta`` of each complex pair, from the
        covariance :attr:`cov` by the delta method; with the covariance of those
        quantities and of the fit's own parameters as named tables
        (:class:`~hoverlib.ident.FitSummary`; ``print`` it for a table).

        Examples
        --------
        >>> import control, numpy as np
        >>> from hoverlib import ident, lti
        >>> t = np.arange(400) * 0.01
        >>> u = np.ones_like(t)
        >>> y = lti.simulate(control.tf([18.0], [1.0, 1.2, 9.0]), t, u)
        >>> y = y + np.random.default_rng(1).normal(0.0, 0.01, t.size)
        >>> s = ident.fit_tf((t, u, y), 0, 2).summary()
        >>> round(float(s.table.loc["pole pair 1: omega_n", "value"]), 2)
        3.0
        """
        return summarise(self.estimate, model_quantities, self.names, level=level, success=self.success,
                         message=self.message)  # fmt: skip

    def residuals(self) -> list[np.ndarray]:
        """Measured minus model output, one array per experiment (Eq 3.9)."""
        return [e.y - ym for e, ym in zip(self.experiments, self.outputs(), strict=True)]

    def plot(self, *, axes=None, title: str | None = None, normalise: bool = True, residuals: bool = False):
        """Each experiment's trace (dots) with the identified model's output (line), one axis per trace.

        With ``residuals=True`` each trace's axis is followed by one of its residuals
        (measured minus model, Eq 3.9, on the same scale), which should look like the noise:
        structure left in them is model error. Returns the list of axes.
        """
        import matplotlib.pyplot as plt

        n = len(self.experiments)
        rows = 2 * n if residuals else n
        if axes is None:
            ratios = [3, 1] * n if residuals else [1] * n
            _, axes = plt.subplots(rows, 1, figsize=(8, 2.2 + 1.6 * rows), sharex=True, squeeze=False,
                                   gridspec_kw={"height_ratios": ratios})  # fmt: skip
            axes = list(axes[:, 0])
        if len(axes) != rows:
            raise ValueError(f"axes has {len(axes)} axes; this plot needs {rows}")
        step = 2 if residuals else 1
        for j, (e, ym) in enumerate(zip(self.experiments, self.outputs(), strict=True)):
            ax = axes[step * j]
            k = e.names[0]
            ref = e.clean.get(k, e.y)
            scale = float(np.max(np.abs(ref))) if normalise else 1.0
            kind = "surrogate record" if e.surrogate else "record"
            ax.plot(e.t, e.y / scale, ".", ms=1.8, color="0.45", label=f"{k}, {kind}")
            ax.plot(e.t, ym / scale, "-", color="C3", lw=1.2, label="identified model")
            ax.set_ylabel("normalised" if normalise else k)
            ax.legend(fontsize=7, loc="best")
            if residuals:
                ra = axes[step * j + 1]
                ra.plot(e.t, (e.y - ym) / scale, ".", ms=1.5, color="0.3", label="residual (record - model)")
                ra.axhline(0.0, color="k", lw=0.6)
                ra.set_ylabel("residual")
                ra.legend(fontsize=7, loc="best")
        axes[-1].set_xlabel("time t (s)")
        if title:
            axes[0].set_title(title)
        return axes

    _traces: Any = None


def _predictor(traces: Sequence[Trace], zpk_of: Callable, initial_state: bool):
    """``predict(x)``: the model output of each trace (the free response projected in, if asked)."""

    def predict(x: np.ndarray) -> list[np.ndarray]:
        z, p, k = zpk_of(x)
        out = []
        for tr in traces:
            y = tr.rec.response(z, p, k)
            if initial_state:
                B = _free_basis(p, tr.exp.t)
                if B.shape[1] and np.all(np.isfinite(y)):
                    Bw = B * tr.sw[:, None]
                    beta = np.linalg.lstsq(Bw, (tr.y - y) * tr.sw, rcond=None)[0]
                    y = y + B @ beta
            out.append(y)
        return out

    return predict


def _proto_tf(n_zeros: int, n_poles: int) -> control.TransferFunction:
    den = np.array([1.0])
    for _ in range(n_poles // 2):
        den = np.polymul(den, [1.0, 1.0, 4.0])
    if n_poles % 2:
        den = np.polymul(den, [1.0, 3.0])
    num = np.array([1.0])
    for _ in range(n_zeros // 2):
        num = np.polymul(num, [1.0, 2.0, 16.0])
    if n_zeros % 2:
        num = np.polymul(num, [1.0, 5.0])
    return control.tf(num, den)


def _start(exps, w, n_zeros, n_poles, x0, kind, holds):
    """(Parametrisation, start vector, start model, unreflected start poles or None) from ``x0`` or the data."""
    if x0 is None:
        start, raw = srivc(exps, n_zeros, n_poles, trace_weights=w, hold=holds)
        start = stabilise(start)
        par = Parametrisation(kind, n_zeros, n_poles, start)
        return par, par.x_start.copy(), start, raw
    if isinstance(x0, control.TransferFunction | control.StateSpace):
        start = stabilise(control.tf(x0))
        par = Parametrisation(kind, n_zeros, n_poles, start)
        return par, par.x_start.copy(), start, None
    xv = np.asarray(x0, dtype=float).ravel()
    if xv.size != n_zeros + n_poles + 1:
        raise ValueError(f"x0 has {xv.size} parameters; this model has {n_zeros + n_poles + 1}")
    if not np.all(np.isfinite(xv)):
        raise ValueError("x0 contains NaN or infinite values")
    if kind == "coefficients":
        num = xv[: n_zeros + 1]
        start = control.tf(num if np.any(num) else [0.0], np.concatenate([[1.0], xv[n_zeros + 1 :]]))
        par = Parametrisation(kind, n_zeros, n_poles, start)
        return par, par.x_start.copy(), start, None
    par = Parametrisation(kind, n_zeros, n_poles, _proto_tf(n_zeros, n_poles))  # as many pairs as possible
    return par, xv, par.to_tf(xv), None


def _unstable_evidence(raw: np.ndarray | None, T: float) -> np.ndarray:
    """Poles of the unreflected start estimate whose mode grows by more than 10 over the record."""
    if raw is None:
        return np.zeros(0, complex)
    return raw[raw.real * T > math.log(10.0)]


def fit_tf(
    experiments: Any,
    n_zeros: int,
    n_poles: int,
    *,
    method: str = "powell",
    x0: Any = None,
    parametrisation: str = "poles_zeros",
    trace_weights: Any = None,
    hold: str | None = None,
    initial_state: bool = False,
    options: dict | None = None,
) -> FitResult:
    """Identify a transfer function from one or several responses (Chapter 3).

    Minimises the output-error cost of Eq 3.12 (one trace) or Eqs 3.13-3.14 (several
    traces sharing one model, weights ``omega_j``), the model output being the exact
    response to the input under the hold, from rest.

    Parameters
    ----------
    experiments : Experiment, sequence of Experiment, or (t, u, y)
        The responses; every trace of every experiment shares the model. Per-sample
        weights ``omega_i`` (Eq 3.12) come from ``Experiment.weights``.
    n_zeros, n_poles : int
        Orders of numerator and denominator (``n_zeros <= n_poles``).
    method : {"powell", "dfp", "least_squares", "powell_thesis"}
        The optimiser. ``"powell"``: :func:`scipy.optimize.minimize` ``method="Powell"``
        (section 3.2.5); ``"dfp"``: Davidon-Fletcher-Powell,
        :func:`hoverlib.ident.search.minimize_dfp` (section 3.2.6); ``"powell_thesis"``: the
        Appendix E procedure, :func:`hoverlib.ident.search.minimize_powell_thesis`;
        ``"least_squares"``: :func:`scipy.optimize.least_squares` (Levenberg-Marquardt)
        on the weighted residual vector, a modern baseline.
    x0 : control.TransferFunction or array_like, optional
        Start model. ``None`` (default): :func:`hoverlib.ident.start_estimate.start_estimate`
        (SRIVC) finds one from the data, so only the orders are needed. A transfer
        function is stabilised and fixes the real/complex structure. An array is the
        parameter vector itself.
    parametrisation : {"poles_zeros", "coefficients"}
        See :class:`hoverlib.ident.parametrisation.Parametrisation`.
    trace_weights : array_like, optional
        ``omega_j`` of Eq 3.13, one per trace (default 1).
    hold : {"zoh", "foh"}, optional
        The input between samples assumed by the model (default: each experiment's own).
    initial_state : bool
        Also estimate the state at the first sample (its free response is projected out of
        the residuals, so a record cut in mid-motion can be fitted).
    options : dict, optional
        Options of the search, overriding the defaults (tight tolerances).

    Returns
    -------
    FitResult
        ``.sys``, ``.zpk``, ``.cost``, ``.nfev``, ``.success``, ``.method``, ``.x``, ``.cov``
        and more.

    Raises
    ------
    ValueError
        NaN or infinite samples (naming the array), mismatched lengths, non-uniform ``t``,
        a zero input or output, all-zero weights, an improper model, too few samples,
        unknown method, parametrisation or hold.

    Warns
    -----
    UnstableDataWarning
        When the data look like an unstable plant's (the data-driven start has a mode
        growing more than tenfold over the record); ``success`` is then False. Only
        checked with ``x0=None``.

    A fit whose stability-constrained parameter ends at its bound (a real pole at the
    origin, a pair's damping ratio at zero: the data are best matched by a marginally
    stable or unstable model, which the stable parametrisation cannot reach) has
    ``success`` False and a ``message`` that names the parameter
    (:meth:`~hoverlib.ident.parametrisation.Parametrisation.at_stability_bound`); no warning.

    Examples
    --------
    >>> import control, numpy as np
    >>> from hoverlib import lti
    >>> G = control.tf([676.0], [1.0, 10.92, 676.0])  # flat-plate model, Eq 7.11
    >>> t = np.arange(300) * 0.004
    >>> u = np.ones_like(t)
    >>> res = fit_tf((t, u, lti.simulate(G, t, u)), 0, 2)
    >>> np.round(res.sys.den[0][0], 3)
    array([  1.  ,  10.92, 676.  ])
    """
    exps = _as_experiments(experiments)
    n_zeros, n_poles = check_orders(n_zeros, n_poles)
    check_method(method, parametrisation)
    w = check_trace_weights(trace_weights, len(exps))
    holds = resolve_holds(exps, hold)
    for i, e in enumerate(exps):
        check_data(e, f"experiment {e.name or i!r}")
    traces = [Trace(e, wj, hj) for e, wj, hj in zip(exps, w, holds, strict=True)]
    check_samples(traces, n_zeros + n_poles + 1)
    par, xs, start, raw = _start(exps, w, n_zeros, n_poles, x0, parametrisation, holds)
    J0 = sum(float(np.sum(tr.w * tr.y**2)) for tr in traces) or 1.0
    scale = 1.0 / math.sqrt(J0)
    predict = _predictor(traces, par.zpk, initial_state)

    def residuals(x: np.ndarray) -> np.ndarray:
        return np.concatenate([tr.sw * scale * (tr.y - ym) for tr, ym in zip(traces, predict(x), strict=True)])

    fit = minimise(method, residuals, xs, options, J0)
    n_free = (n_poles * len(traces)) if initial_state else 0
    cov, sd = covariance(predict, traces, fit["x"], n_free)
    grow = _unstable_evidence(raw, min(e.t[-1] - e.t[0] for e in exps))
    model_poles = np.array(par.zpk(fit["x"])[1], dtype=complex)
    if grow.size or np.any(model_poles.real > 0):
        bad = grow if grow.size else model_poles[model_poles.real > 0]
        warnings.warn(
            f"the data look like an unstable plant's (poles {np.round(bad, 4)} in the right half-plane); "
            "the fitted model cannot represent it",
            UnstableDataWarning,
            stacklevel=2,
        )
        fit["success"] = False
        fit["message"] = "unstable: " + fit["message"]
    flag_stability_bound(fit, par.at_stability_bound(fit["x"], min(e.t[-1] - e.t[0] for e in exps)))
    res = FitResult(sys=par.to_tf(fit["x"]), cov=cov, noise_sd=sd, start=start, parametrisation=par,
                    experiments=exps, hold=holds, initial_state=initial_state, **fit)  # fmt: skip
    res._predict = predict
    res._traces = traces
    return res
