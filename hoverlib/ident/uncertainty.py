"""The uncertainty of an identified model: Gauss-Newton covariance, Cramér-Rao bound and the delta method.

A fit's parameters ``x`` (:mod:`hoverlib.ident`) are in the parametrisation's log and
DC-gain form; the quantities a user reads are poles, zeros, factors and gains. This
module holds the covariance of ``x`` at an optimum, the Cramér-Rao bound of an
experiment at the true model, and the one delta-method helper that carries either
to any quantity of the model:

.. math::

    \\operatorname{cov} x = H^{-1} J^T \\Omega \\Sigma \\Omega J H^{-1}, \\qquad H = J^T \\Omega J,
    \\qquad \\operatorname{var} q(x) = g^T \\operatorname{cov} x \\, g, \\; g = \\partial q / \\partial x,

with ``J`` the Jacobian of the model outputs (central differences), ``Omega`` the
cost's weights and ``Sigma`` each trace's noise variance (estimated from the
residuals, or known for the Cramér-Rao bound, where ``Omega = Sigma^{-1}``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["Estimate", "delta_method", "jacobian", "covariance", "cramer_rao_cov"]


def _h_inverse(H: np.ndarray) -> np.ndarray:
    """``H^{-1}`` of a symmetric PSD matrix, eigenvalues floored at ``1e-14`` of the largest.

    A direction the data do not constrain gets a huge (never zero) variance.
    """
    lam, V = np.linalg.eigh(0.5 * (H + H.T))
    top = max(float(lam.max()), 1e-300)
    lam = np.maximum(lam, 1e-14 * top)
    return (V / lam) @ V.T


def _fd_jacobian(f: Callable[[np.ndarray], np.ndarray], x: np.ndarray) -> np.ndarray:
    """Central-difference Jacobian of ``f`` at ``x``, steps ``eps**(1/3) max(|x_i|, 1)``."""
    cols = []
    for i in range(x.size):
        h = np.finfo(float).eps ** (1 / 3) * max(abs(x[i]), 1.0)
        e = np.zeros_like(x)
        e[i] = h
        cols.append((f(x + e) - f(x - e)) / (2 * h))
    return np.column_stack(cols)


@dataclass(frozen=True)
class Estimate:
    """A parameter vector with its covariance, and the map from parameters to the model.

    Attributes
    ----------
    x : numpy.ndarray
        The parameters (in the fit's parametrisation).
    cov : numpy.ndarray
        Their covariance.
    model_at : callable
        ``model_at(x)``: the model (a :class:`~hoverlib.lti.factors.ZPK`, or a list of them for
        a chain) at parameters ``x``.
    """

    x: np.ndarray
    cov: np.ndarray
    model_at: Callable[[np.ndarray], Any]

    def value(self, quantity: Callable[[Any], float]) -> float:
        """``quantity`` of the model at :attr:`x`."""
        return float(quantity(self.model_at(self.x)))

    def sd(self, quantity: Callable[[Any], float]) -> float:
        """Standard deviation of ``quantity`` of the model, by the delta method
        (:func:`~hoverlib.ident.delta_method`)."""
        return delta_method(self, quantity)[1]


def delta_method(est: Any, quantity: Callable[[Any], float]) -> tuple[float, float]:
    """``(value, standard deviation)`` of ``quantity(model)``, by the delta method.

    ``sd^2 = g^T cov g`` with ``g`` the central-difference gradient of
    ``quantity(model_at(x))`` with respect to the fit's parameters ``x`` (which are in
    log and DC-gain form, not in the user's quantities). ``quantity`` takes the model
    (:class:`~hoverlib.lti.factors.ZPK`, or the list of block ZPKs of a chain), e.g.
    ``lambda m: m.printed().pole_quads[0][1]``.
    """
    e = est if isinstance(est, Estimate) else est.estimate  # an Estimate, or a fit result
    q0 = float(quantity(e.model_at(e.x)))
    g = jacobian(lambda x: np.array([float(quantity(e.model_at(x)))]), e.x)[0]
    var = float(g @ e.cov @ g)
    return q0, math.sqrt(max(var, 0.0))


def jacobian(f: Callable[[np.ndarray], np.ndarray], x: np.ndarray) -> np.ndarray:
    """Central-difference Jacobian of the vector function ``f`` at ``x`` (rows: outputs), steps ``1e-6 max(|x_i|, 1)``.

    The gradient of the delta method (:func:`~hoverlib.ident.delta_method`); a non-finite output gives a
    non-finite row.
    """
    cols = []
    for i in range(x.size):
        h = 1e-6 * max(abs(x[i]), 1.0)
        d = np.zeros_like(x)
        d[i] = h
        cols.append((np.asarray(f(x + d), dtype=float) - np.asarray(f(x - d), dtype=float)) / (2 * h))
    return np.column_stack(cols) if cols else np.zeros((0, 0))


def covariance(
    predict: Callable[[np.ndarray], list[np.ndarray]], traces: Sequence[Any], x: np.ndarray, n_extra: int = 0
) -> tuple[np.ndarray, np.ndarray]:
    """``(cov x, noise s.d. per trace)`` at ``x``, from the model outputs ``predict(x)``.

    ``traces`` have ``.y`` (samples), ``.w`` (the cost's weights) and ``.n_eff`` (samples of
    non-zero weight); ``n_extra`` counts nuisance parameters (an estimated initial state).
    """
    with np.errstate(all="ignore"):
        y_hat = predict(x)
        J = _fd_jacobian(lambda v: np.concatenate(predict(v)), x)
    n_all = sum(tr.n_eff for tr in traces)
    dof = max(n_all - x.size - n_extra, 1)
    sig2 = []
    for tr, yh in zip(traces, y_hat, strict=True):
        mask = tr.w > 0
        share = tr.n_eff / n_all
        s2 = float(np.sum((tr.y - yh)[mask] ** 2)) / max(tr.n_eff - share * (n_all - dof), 1.0)
        sig2.append(s2)
    w = np.concatenate([tr.w for tr in traces])
    s = np.concatenate([np.full(tr.y.size, s2) for tr, s2 in zip(traces, sig2, strict=True)])
    H = J.T @ (w[:, None] * J)
    S = J.T @ ((w * w * s)[:, None] * J)
    Hi = _h_inverse(H)
    return Hi @ S @ Hi, np.sqrt(np.array(sig2))


def cramer_rao_cov(predict, traces: Sequence[Any], x: np.ndarray, noise_sd: Sequence[float]) -> np.ndarray:
    """Cramér-Rao covariance at ``x`` for known noise s.d. per trace (unweighted Fisher information)."""
    with np.errstate(all="ignore"):
        J = _fd_jacobian(lambda v: np.concatenate(predict(v)), x)
    mask = np.concatenate([(tr.w > 0).astype(float) for tr in traces])
    inv_s2 = np.concatenate([np.full(tr.y.size, 1.0 / sd**2) for tr, sd in zip(traces, noise_sd, strict=True)])
    return _h_inverse(J.T @ ((mask * inv_s2)[:, None] * J))


