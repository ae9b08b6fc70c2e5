"""Identification of a chain of blocks with a trace after each block (Eqs 3.13-3.14, 7.1-7.3).

The thesis identifies ``G_alphaL`` (Eq 7.2) and ``G_LC`` (Eq 7.3) from one servo
step with blade angle, loop pressure and cushion pressure recorded together,
``G_alpha`` known (section 7.1.1). :func:`~hoverlib.ident.fit_chain` is that fit; it takes the
same :class:`~hoverlib.ident.experiment.Experiment` as :func:`hoverlib.ident.fit_tf`
and returns the same fields, with the block models and their covariance.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import control
import numpy as np

from hoverlib import lti
from hoverlib.ident.costs import check_trace_weights
from hoverlib.ident.experiment import Experiment
from hoverlib.ident.parametrisation import Parametrisation, check_orders
from hoverlib.ident.problem import (
    Trace,
    check_data,
    check_method,
    check_samples,
    flag_stability_bound,
    minimise,
    resolve_holds,
)
from hoverlib.ident.start_estimate import stabilise, start_estimate
from hoverlib.ident.summary import FitSummary, model_quantities, summarise
from hoverlib.ident.uncertainty import Estimate, covariance, cramer_rao_cov, delta_method
from hoverlib.lti.factors import ZPK

__all__ = ["ChainFitResult", "fit_chain"]


@dataclass
class ChainFitResult:
    """Result of :func:`~hoverlib.ident.fit_chain`.

    Attributes
    ----------
    blocks : list of control.TransferFunction
        Every block of the chain, known ones as given, unknown ones identified.
    zpks : list of ZPK
        Every block in factored form (read the factors from here).
    sys : control.TransferFunction
        The whole chain ``G_L ... G_2 G_1`` (input to the last trace).
    cost : float
        ``J`` of Eq 3.13 over the recorded traces.
    nfev, success, method, x, cov, noise_sd, x0, message, nit, raw
        As in :class:`~hoverlib.ident.FitResult`; ``x`` stacks the unknown blocks' parameters in block order.
    start_blocks : list of control.TransferFunction
        The start model of each block.
    start_cost : float
        ``J`` at the start.
    parametrisations : dict
        ``{block index: Parametrisation}`` of the unknown blocks.
    experiment : Experiment
        The experiment fitted; ``outputs`` names the trace after each block (None if not recorded).
    """

    blocks: list
    zpks: list
    sys: control.TransferFunction
    cost: float
    nfev: int
    success: bool
    method: str
    x: np.ndarray
    cov: np.ndarray
    noise_sd: np.ndarray
    x0: np.ndarray
    start_blocks: list
    start_cost: float
    parametrisations: dict
    experiment: Experiment | None = None
    outputs_of: list = field(default_factory=list)
    message: str = ""
    nit: int = 0
    raw: Any = None
    _model_at: Any = None
    _predict: Any = None
    _traces: Any = None

    @property
    def estimate(self) -> Estimate:
        """:class:`~hoverlib.ident.Estimate` of the fit; its model is the list of block ZPKs."""
        return Estimate(self.x, self.cov, self._model_at)

    def sd(self, quantity: Callable[[list], float]) -> float:
        """Standard deviation of ``quantity(list of block ZPKs)`` by the delta method."""
        return delta_method(self, quantity)[1]

    def outputs(self) -> list[np.ndarray]:
        """The model output after each recorded block."""
        return self._predict(self.x)

    def cramer_rao(self, truth: Sequence[control.TransferFunction], noise_sd: Sequence[float] | None = None
                   ) -> Estimate:  # fmt: skip
        """The Cramér-Rao bound at the true blocks ``truth`` (the unknown ones in the fit's structures)."""
        pars = {k: Parametrisation(p.kind, p.n_zeros, p.n_poles, stabilise(control.tf(truth[k])))
                for k, p in self.parametrisations.items()}  # fmt: skip
        xt = np.concatenate([pars[k].x_start for k in sorted(pars)])
        fixed = {k: _lazy(b) for k, b in enumerate(self.blocks) if k not in pars}
        model_at = _chain_model(pars, fixed, len(self.blocks))
        predict = _chain_predictor(self._traces, model_at, self._recorded)
        if noise_sd is None:
            noise_sd = [self.experiment.noise_sd[k] for k in self.outputs_of if k is not None]
        return Estimate(xt, cramer_rao_cov(predict, self._traces, xt, noise_sd), model_at)

    def block_name(self, b: int) -> str:
        """``"G_<b+1>"``, with the trace recorded after block ``b`` if any (``"G_2 (p_L)"``)."""
        k = self.outputs_of[b] if b < len(self.outputs_of) else None
        return f"G_{b + 1}" + (f" ({k})" if k is not None else "")

    @property
    def names(self) -> list[str]:
        """The name of each entry of ``x``: the block, then its parameter (``"G_2 (p_L): ln zeta_1"``)."""
        return [f"{self.block_name(b)}: {n}" for b in sorted(self.parametrisations)
                for n in self.parametrisations[b].names()]  # fmt: skip

    def summary(self, level: float = 0.95) -> FitSummary:
        """Each identified block in its user's terms, with s.d. and confidence intervals (as
        :meth:`~hoverlib.ident.FitResult.summary`).

        The quantities of every unknown block (DC gain, real poles and zeros, ``omega_n`` and
        ``zeta`` of each pair), named after the block; the known blocks are not estimated.
        """
        unknown = sorted(self.parametrisations)

        def quantities(blocks: list) -> dict:
            out: dict = {}
            for b in unknown:
                out.update(model_quantities(ZPK(*blocks[b]), prefix=f"{self.block_name(b)}: "))
            return out

        return summarise(self.estimate, quantities, self.names, level=level, success=self.success,
                         message=self.message)  # fmt: skip

    def residuals(self) -> list[np.ndarray]:
        """Measured minus model output after each recorded block (Eq 3.9)."""
        names = [k for k in self.outputs_of if k is not None]
        return [self.experiment.traces[k] - ym for k, ym in zip(names, self.outputs(), strict=True)]

    def plot(self, *, ax=None, title: str | None = None, residuals: bool = False):
        """The recorded traces (markers) and the identified chain's outputs (lines) on one axis.

        Each trace has its own marker and line style, so that the figure reads in greyscale.
        With ``residuals=True`` a second axis below shows each trace's residual (measured
        minus model, Eq 3.9); ``ax`` is then a pair of axes, and the pair is returned.
        """
        import matplotlib.pyplot as plt

        if ax is None:
            if residuals:
                _, ax = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
            else:
                _, ax = plt.subplots(figsize=(8, 4))
        main, res_ax = (ax[0], ax[1]) if residuals else (ax, None)
        e = self.experiment
        names = [k for k in self.outputs_of if k is not None]
        marks, styles = ".x+12", ["-", "--", "-.", ":", (0, (5, 1))]  # each trace its own: readable in greyscale
        for i, (k, ym) in enumerate(zip(names, self.outputs(), strict=True)):
            kind = "surrogate record" if e.surrogate else "record"
            main.plot(e.t, e.traces[k], marks[i % len(marks)], ms=2 if i == 0 else 3, markevery=1 if i == 0 else 5,
                      color=f"C{i}", alpha=0.5, label=f"{k}, {kind}")  # fmt: skip
            main.plot(e.t, ym, ls=styles[i % len(styles)], lw=1.2, color=f"C{i}", label=f"{k}, identified chain")
            if res_ax is not None:
                res_ax.plot(e.t, e.traces[k] - ym, marks[i % len(marks)], ms=2, markevery=1 if i == 0 else 5,
                            color=f"C{i}", label=f"{k}, residual")  # fmt: skip
        main.legend(fontsize=7, loc="best")
        if title:
            main.set_title(title)
        if res_ax is None:
            main.set_xlabel("time t (s)")
            return main
        res_ax.axhline(0.0, color="k", lw=0.6)
        res_ax.set_ylabel("residual")
        res_ax.set_xlabel("time t (s)")
        res_ax.legend(fontsize=7, loc="best")
        return ax

    _recorded: Any = None


def _chain_model(pars: Mapping[int, Parametrisation], fixed: Mapping[int, Any], n_blocks: int):
    sizes = [(k, pars[k].size) for k in sorted(pars)]

    def model_at(x: np.ndarray) -> list[ZPK]:
        out: list[Any] = [None] * n_blocks
        for k, z in fixed.items():
            out[k] = z
        i = 0
        for k, n in sizes:
            out[k] = _LazyZPK(*pars[k].zpk(x[i : i + n]))
            i += n
        return out

    return model_at


class _LazyZPK:
    """Zeros, poles and gain as lists (the fast path), convertible to :class:`~hoverlib.lti.factors.ZPK` on demand."""

    __slots__ = ("zeros", "poles", "gain")

    def __init__(self, z, p, k) -> None:
        self.zeros, self.poles, self.gain = z, p, k

    def __iter__(self):
        return iter((self.zeros, self.poles, self.gain))

    def printed(self):
        """The linear and quadratic factors (as :meth:`hoverlib.lti.factors.ZPK.printed`)."""
        return ZPK(*self).printed()

    @property
    def static_gain(self) -> float:
        """``G(0)``."""
        return ZPK(*self).static_gain


def _lazy(sys: control.TransferFunction) -> _LazyZPK:
    z, p, k = ZPK.from_tf(sys)
    return _LazyZPK(z.tolist(), p.tolist(), k)


def _chain_predictor(traces: Sequence[Trace], model_at, recorded: Sequence[int]):
    def predict(x: np.ndarray) -> list[np.ndarray]:
        blocks = model_at(x)
        z: list = []
        p: list = []
        k = 1.0
        out = []
        j = 0
        for b, blk in enumerate(blocks):
            z = z + blk.zeros
            p = p + blk.poles
            k *= blk.gain
            if b in recorded:
                out.append(traces[j].rec.response(z, p, k))
                j += 1
        return out

    return predict


def fit_chain(
    experiment: Experiment,
    orders: Sequence[Any],
    *,
    outputs: Sequence[str | None] | None = None,
    known: Mapping[int, control.TransferFunction] | None = None,
    method: str = "powell",
    x0: Mapping[int, control.TransferFunction] | None = None,
    parametrisation: str = "poles_zeros",
    trace_weights: Any = None,
    hold: str | None = None,
    options: dict | None = None,
) -> ChainFitResult:
    """Identify a chain of blocks from traces recorded after each block (Eqs 3.13, 7.1-7.3).

    The chain is ``u -> G_1 -> y_1 -> G_2 -> y_2 -> ... -> G_L -> y_L``: trace ``j`` is the
    model output ``y_j = G_j ... G_2 G_1 u``. This is how the thesis identifies
    ``G_alphaL`` (Eq 7.2) and ``G_LC`` (Eq 7.3) from one step of the servo motor with
    blade angle, loop pressure and cushion pressure recorded together, ``G_alpha`` being
    fixed at Eq 7.1 (section 7.1.1). The unknown blocks' parameters are stacked into one
    vector and the multi-trace cost of Eqs 3.13-3.14 is minimised over it. Each model
    trace is computed from ``u`` through the product of the blocks (exact under the hold
    on ``u``), never from a measured intermediate signal.

    Parameters
    ----------
    experiment : Experiment
        The record: the input ``u`` and the traces after the blocks.
    orders : sequence of (n_zeros, n_poles) or None
        Orders of each block (``None`` for a known block).
    outputs : sequence of str or None, optional
        The trace recorded after each block (``None``: not recorded); default the
        experiment's traces in order, one per block.
    known : dict, optional
        ``{block index: TransferFunction}`` of blocks held fixed (e.g. ``{0: G_alpha}``).
    method, parametrisation, trace_weights, hold, options
        As in :func:`~hoverlib.ident.fit_tf` (``trace_weights``: one per block).
    x0 : dict, optional
        ``{block index: TransferFunction}`` start models of unknown blocks. A block
        without one gets the SRIVC start from its own output trace, driven by the model
        output of the blocks before it.

    Returns
    -------
    ChainFitResult

    Examples
    --------
    Two blocks, the first known:

    >>> import control, numpy as np
    >>> from hoverlib import lti
    >>> from hoverlib.ident.experiment import Experiment
    >>> G1 = control.tf([10.0], [1.0, 10.0])
    >>> G2 = control.tf([676.0], [1.0, 10.92, 676.0])
    >>> t = np.arange(400) * 0.003
    >>> u = np.ones_like(t)
    >>> e = Experiment(t, u, {"y1": lti.simulate(G1, t, u), "y2": lti.simulate(G1 * G2, t, u)})
    >>> res = fit_chain(e, [None, (0, 2)], known={0: G1})
    >>> np.round(res.blocks[1].den[0][0], 2)
    array([  1.  ,  10.92, 676.  ])
    """
    if not isinstance(experiment, Experiment):
        raise ValueError(f"fit_chain needs an Experiment, got {type(experiment).__name__}")
    known = dict(known or {})
    x0 = dict(x0 or {})
    check_method(method, parametrisation)
    L = len(orders)
    if L == 0:
        raise ValueError("orders is empty: a chain needs at least one block")
    outputs = list(experiment.names) if outputs is None else list(outputs)
    if len(outputs) != L:
        raise ValueError(f"{len(outputs)} outputs for {L} blocks; name one trace (or None) per block")
    for k in list(known) + list(x0):
        if not (isinstance(k, int | np.integer) and 0 <= k < L):
            raise ValueError(f"block index {k!r} is not in 0..{L - 1}")
    if set(known) & set(x0):
        raise ValueError(f"blocks {sorted(set(known) & set(x0))} are both known and given x0")
    recorded = [b for b, k in enumerate(outputs) if k is not None]
    if not recorded:
        raise ValueError("no trace is recorded")
    unknown = [b for b in range(L) if b not in known]
    if not unknown:
        raise ValueError("every block is known: nothing to identify")
    nz_np = {}
    for b in unknown:
        if orders[b] is None:
            raise ValueError(f"block {b} is unknown but has no orders")
        nz_np[b] = check_orders(*orders[b])
    w = check_trace_weights(trace_weights, L)
    hold = experiment.hold if hold is None else resolve_holds([experiment], hold)[0]
    singles = {b: experiment[outputs[b]] for b in recorded}
    for b, e in singles.items():
        check_data(e, f"block {b} output")
    traces = [Trace(singles[b], w[b], hold) for b in recorded]
    check_samples(traces, sum(a + c + 1 for a, c in nz_np.values()))

    blocks: list[Any] = [None] * L
    for b, g in known.items():
        blocks[b] = control.tf(g)
    pars: dict[int, Parametrisation] = {}
    for b in range(L):
        if b in known:
            continue
        nz, npl = nz_np[b]
        if b in x0:
            start = stabilise(control.tf(x0[b]))
        else:
            if outputs[b] is None:
                raise ValueError(f"block {b} is unknown, its output is not recorded and no x0")
            e = singles[b]
            if b == 0:
                drive, hb = e.u, hold
            else:
                before = blocks[0]
                for g in blocks[1:b]:
                    before = g * before
                drive, hb = lti.simulate(before, e.t, experiment.u, hold), "foh"
            start = stabilise(start_estimate([Experiment(e.t, drive, e.y)], nz, npl, hold=hb))
        blocks[b] = start
        pars[b] = Parametrisation(parametrisation, nz, npl, start)
    start_blocks = list(blocks)
    xs = np.concatenate([pars[b].x_start for b in unknown])
    fixed = {b: _lazy(blocks[b]) for b in known}
    model_at = _chain_model(pars, fixed, L)
    predict = _chain_predictor(traces, model_at, recorded)
    J0 = sum(float(np.sum(tr.w * tr.y**2)) for tr in traces) or 1.0
    scale = 1.0 / math.sqrt(J0)

    def residuals(x: np.ndarray) -> np.ndarray:
        return np.concatenate([tr.sw * scale * (tr.y - ym) for tr, ym in zip(traces, predict(x), strict=True)])

    fit = minimise(method, residuals, xs, options, J0)
    bound, i, duration = [], 0, float(experiment.t[-1] - experiment.t[0])
    for b in unknown:
        n = pars[b].size
        bound += [f"block {b}: {m}" for m in pars[b].at_stability_bound(fit["x"][i : i + n], duration)]
        i += n
    flag_stability_bound(fit, bound)
    cov, sd = covariance(predict, traces, fit["x"])
    zpks = [ZPK(*m) for m in model_at(fit["x"])]
    blocks = [zp.tf() if b not in known else blocks[b] for b, zp in enumerate(zpks)]
    sys = blocks[0]
    for g in blocks[1:]:
        sys = g * sys
    res = ChainFitResult(blocks=blocks, zpks=zpks, sys=sys, cov=cov, noise_sd=sd, start_blocks=start_blocks,
                         parametrisations=pars, experiment=experiment, outputs_of=outputs, **fit)  # fmt: skip
    res._model_at, res._predict, res._traces, res._recorded = model_at, predict, traces, recorded
    return res
