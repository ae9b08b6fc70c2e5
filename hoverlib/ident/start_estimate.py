"""A start model from the data alone, for the searches of Chapter 3 (SRIVC).

The thesis needed a hand-chosen start for its searches (for Eq 7.1, the sixth-order
model of its reference 64). This module finds one from the data: the simplified
refined instrumental-variable method for continuous-time models (SRIVC; Young and
Jakeman 1980, the initialiser of MATLAB's ``tfest``). The equation error
``A(s) y - B(s) u`` is made linear in the coefficients by state-variable
prefilters ``s^k / E(s)`` (:meth:`hoverlib.lti.SampledInput.filtered`, so the
one simulator computes them), then iterated with ``E = A`` and the auxiliary model
output ``B/A u`` as instrument, which removes the noise bias.
"""

from __future__ import annotations

from collections.abc import Sequence

import control
import numpy as np

from hoverlib import lti
from hoverlib.ident.experiment import Experiment
from hoverlib.ident.parametrisation import check_orders
from hoverlib.lti.factors import roots, siso_coefficients

__all__ = ["start_estimate", "srivc", "stabilise"]


def stabilise(sys: control.TransferFunction) -> control.TransferFunction:
    """Reflect the unstable poles of ``sys`` into the left half-plane, keeping its DC gain.

    A pole ``p`` with ``Re p >= 0`` becomes ``-|Re p| + j Im p`` (a pole at the origin
    becomes a slow stable pole at ``-1e-6`` times the largest pole magnitude).
    """
    num, den = siso_coefficients(sys)
    p = roots(den)
    if p.size == 0 or np.all(p.real < 0):
        return sys
    scale = max(1.0, float(np.max(np.abs(p))))
    p2 = -np.maximum(np.abs(p.real), 1e-6 * scale) + 1j * p.imag
    den2 = np.real(np.poly(p2)) * den[0]
    k = 1.0
    d0 = np.polyval(den, 0.0)
    g0_new = np.polyval(num, 0.0) / np.polyval(den2, 0.0)
    if d0 != 0 and g0_new != 0 and np.isfinite(np.polyval(num, 0.0) / d0):
        k = (np.polyval(num, 0.0) / d0) / g0_new
    return control.tf(num * k, den2)


def _butterworth_poles(n: int, wc: float) -> np.ndarray:
    k = np.arange(1, n + 1)
    return wc * np.exp(1j * np.pi * (2 * k + n - 1) / (2 * n))


def _reflect(poles: np.ndarray, floor: float) -> np.ndarray:
    return -np.maximum(np.abs(poles.real), floor) + 1j * poles.imag


class _Record:
    """One trace prepared for SRIVC: its input and output as checked records of the simulator."""

    def __init__(self, e: Experiment, weight: float, hold: str) -> None:
        self.u = lti.SampledInput(e.t, e.u, hold)
        self.y = lti.SampledInput(e.t, e.y, "foh")  # a measured output is a continuous signal
        self.yv = e.y
        self.sw = np.sqrt(weight * e.weights_of(e.names[0]))


def _srivc_step(recs: list[_Record], n_zeros: int, n_poles: int, fpoles: np.ndarray, aux) -> tuple:
    """One (S)RIVC regression with prefilter poles ``fpoles``; returns (num, den)."""
    n, m = n_poles, n_zeros
    rows_phi, rows_z, rhs = [], [], []
    for r in recs:
        yf = r.y.filtered(fpoles, range(n + 1))
        uf = r.u.filtered(fpoles, range(m + 1))
        phi = np.vstack([-yf[n - 1 :: -1], uf[::-1]])  # [-y^(n-1)..-y, u^(m)..u]
        if aux is None:
            zeta = phi
        else:
            xh = r.u.response(*aux)
            xf = lti.SampledInput(r.y.t, xh, "foh").filtered(fpoles, range(n))
            zeta = np.vstack([-xf[::-1], uf[::-1]])
        rows_phi.append(phi * r.sw)
        rows_z.append(zeta * r.sw)
        rhs.append(yf[n] * r.sw)
    P, Z, b = np.hstack(rows_phi), np.hstack(rows_z), np.concatenate(rhs)
    if not (np.all(np.isfinite(P)) and np.all(np.isfinite(Z))):
        raise np.linalg.LinAlgError("non-finite filtered signals")
    sc = np.sqrt(np.mean(P**2, axis=1))
    sc[sc == 0] = 1.0
    Ps, Zs = P / sc[:, None], Z / sc[:, None]
    theta = np.linalg.lstsq(Zs @ Ps.T, Zs @ b, rcond=None)[0] / sc
    return theta[n:], np.concatenate([[1.0], theta[:n]])


def start_estimate(
    experiments: Sequence[Experiment],
    n_zeros: int,
    n_poles: int,
    *,
    trace_weights: Sequence[float] | None = None,
    hold: str | Sequence[str] | None = None,
    n_bandwidths: int = 8,
    max_iter: int = 15,
) -> control.TransferFunction:
    """A stable start model from data alone (no guess), by SRIVC.

    The first filter bandwidth is chosen from a logarithmic grid between ``2/T`` and
    ``0.3 pi/dt`` by the output-error cost (Eq 3.13) of the resulting models; the best
    stabilised model over all iterates is returned (unstable poles reflected,
    :func:`~hoverlib.ident.start_estimate.stabilise`).

    Parameters
    ----------
    experiments : sequence of single-trace Experiment
    n_zeros, n_poles : int
        Model orders.
    trace_weights : sequence of float, optional
        ``omega_j`` of Eq 3.13.
    hold : {"zoh", "foh"} or one per experiment, optional
        Hold assumed for each input (default: each experiment's own ``hold``).
    n_bandwidths : int
        Number of first-filter bandwidths tried.
    max_iter : int
        SRIVC iterations from the best bandwidth.

    Returns
    -------
    control.TransferFunction
    """
    return srivc(experiments, n_zeros, n_poles, trace_weights=trace_weights, hold=hold,
                 n_bandwidths=n_bandwidths, max_iter=max_iter)[0]  # fmt: skip


def srivc(
    experiments: Sequence[Experiment],
    n_zeros: int,
    n_poles: int,
    *,
    trace_weights: Sequence[float] | None = None,
    hold: str | Sequence[str] | None = None,
    n_bandwidths: int = 8,
    max_iter: int = 15,
) -> tuple[control.TransferFunction, np.ndarray]:
    """:func:`~hoverlib.ident.start_estimate.start_estimate` and the poles of the best estimate *before* reflection.

    Poles in the right half-plane there are the data's evidence of an unstable plant.
    """
    exps = list(experiments)
    n_zeros, n_poles = check_orders(n_zeros, n_poles)
    w = np.ones(len(exps)) if trace_weights is None else np.asarray(trace_weights, dtype=float)
    holds = [e.hold for e in exps] if hold is None else ([hold] * len(exps) if isinstance(hold, str) else list(hold))
    recs = [_Record(e, wj, hj) for e, wj, hj in zip(exps, w, holds, strict=True)]
    T = min(e.t[-1] - e.t[0] for e in exps)
    dt = max(e.dt for e in exps)
    lo, hi = 2.0 / T, 0.3 * np.pi / dt
    floor = 0.1 / T

    def oe_cost(num: np.ndarray, den: np.ndarray):
        p = _reflect(roots(den), floor)
        den_s = np.real(np.poly(p))
        # keep the DC gain of the estimate when reflecting
        if abs(np.polyval(den, 0)) > 0 and np.polyval(den_s, 0) != 0:
            num = num * np.polyval(den_s, 0) / np.polyval(den, 0)
        nz = np.trim_zeros(num, "f")
        zpk = (roots(nz), p, float(nz[0])) if nz.size else ([], p, 0.0)
        J = 0.0
        for r in recs:
            ym = r.u.response(*zpk)
            J += float(np.sum(r.sw**2 * (r.yv - ym) ** 2))
        return (J if np.isfinite(J) else np.inf), num, p, zpk, den

    best = (np.inf, None, None, None, None)
    for wc in np.geomspace(lo, hi, n_bandwidths):
        fp = _butterworth_poles(n_poles, wc)
        try:
            num, den = _srivc_step(recs, n_zeros, n_poles, fp, None)
        except np.linalg.LinAlgError:
            continue
        for _ in range(3):
            cand = oe_cost(num, den)
            if cand[0] < best[0]:
                best = cand
            try:
                num, den = _srivc_step(recs, n_zeros, n_poles, cand[2], cand[3])
            except np.linalg.LinAlgError:
                break
    if best[1] is None:
        raise ValueError("start estimate failed: the data do not determine a model")
    J, num, p, zpk, raw = best
    for _ in range(max_iter):
        try:
            num2, den2 = _srivc_step(recs, n_zeros, n_poles, p, zpk)
        except np.linalg.LinAlgError:
            break
        J2, num2, p2, zpk2, raw2 = oe_cost(num2, den2)
        if not J2 < J:
            break
        converged = J - J2 <= 1e-10 * J
        J, num, p, zpk, raw = J2, num2, p2, zpk2, raw2
        if converged:
            break
    den = np.real(np.poly(p))
    num = np.trim_zeros(num, "f")
    return control.tf(num if num.size else [0.0], den), roots(raw)
