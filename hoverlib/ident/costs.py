"""The output-error costs of Chapter 3: one trace (Eq 3.12) and several traces at once (Eqs 3.13-3.14)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

__all__ = ["cost", "multi_trace_cost", "check_trace_weights"]


def cost(y_e: Any, y_m: Any, weights: Any = None) -> float:
    """Weighted least-squares cost of one trace, Eq 3.12.

    ``J = sum_i omega_i (y_e[i] - y_m[i])**2`` over all samples ``i = 0..I``
    (Eq 3.9: the error is measurement minus model), with ``omega_i = 1`` unless
    ``weights`` is given.

    Examples
    --------
    >>> cost([1.0, 2.0, 3.0], [1.0, 1.0, 1.0])
    5.0
    >>> cost([1.0, 2.0, 3.0], [1.0, 1.0, 1.0], weights=[1.0, 2.0, 0.5])
    4.0
    """
    ye, ym = np.asarray(y_e, dtype=float), np.asarray(y_m, dtype=float)
    if ye.shape != ym.shape:
        raise ValueError(f"y_e and y_m have different shapes {ye.shape} and {ym.shape}")
    for name, a in (("y_e", ye), ("y_m", ym)):
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{name} contains NaN or infinite values")
    e2 = (ye - ym) ** 2
    if weights is None:
        return float(np.sum(e2))
    w = np.asarray(weights, dtype=float)
    if w.shape != ye.shape:
        raise ValueError(f"weights has shape {w.shape}, the traces {ye.shape}")
    if not np.all(np.isfinite(w)) or np.any(w < 0):
        raise ValueError("weights must be finite and non-negative")
    return float(np.sum(w * e2))


def check_trace_weights(trace_weights: Any, n: int) -> np.ndarray:
    """The weights ``omega_j`` of Eq 3.13, one per trace (default 1), finite, non-negative and not all zero."""
    if trace_weights is None:
        return np.ones(n)
    w = np.asarray(trace_weights, dtype=float).ravel()
    if w.size != n:
        raise ValueError(f"trace_weights has {w.size} entries for {n} traces")
    if not np.all(np.isfinite(w)) or np.any(w < 0):
        raise ValueError("trace_weights must be finite and non-negative")
    if not np.any(w > 0):
        raise ValueError("trace_weights are all zero: no trace counts in the cost")
    return w


def multi_trace_cost(y_e: Sequence[Any], y_m: Sequence[Any], trace_weights: Any = None, weights: Any = None) -> float:
    """Cost of several traces fitted at once, Eqs 3.13-3.14.

    ``J = sum_j omega_j eps_j`` with ``eps_j = sum_i (Y_ej[i] - Y_mj[i])**2`` (Eq 3.14),
    optionally with per-sample weights ``weights[j]`` inside ``eps_j`` (Eq 3.12's
    ``omega_i``). Eq 3.14 prints the sum from ``i = 1``; every sample is summed here, as
    in Eq 3.12 (the same thing for a response starting from rest, where the first error
    is zero).

    Examples
    --------
    >>> multi_trace_cost([[1.0, 2.0], [0.0, 3.0]], [[1.0, 1.0], [1.0, 1.0]], [2.0, 0.5])
    4.5
    """
    if len(y_e) != len(y_m):
        raise ValueError(f"{len(y_e)} measured traces but {len(y_m)} model traces")
    w = check_trace_weights(trace_weights, len(y_e))
    sw = [None] * len(y_e) if weights is None else list(weights)
    if len(sw) != len(y_e):
        raise ValueError(f"weights has {len(sw)} entries for {len(y_e)} traces")
    return float(sum(wj * cost(a, b, s) for wj, a, b, s in zip(w, y_e, y_m, sw, strict=True)))
