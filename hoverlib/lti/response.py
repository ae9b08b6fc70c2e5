"""Time responses of linear models: step, impulse and sampled-input responses, exact, with a start state.

Chapter 3 section 3.2.3 and Appendix D of the thesis produce the time response
of an identified transfer function (Eq 3.1 / D.1) in two ways:

* by **Runge-Kutta** integration of the state equations of the companion
  realisation (Eq 3.3 / D.9), with an automatically adapted step (section D.1.2);
* by the **inverse Laplace transform** (ILT, Eq 3.4 / D.13) of the output in
  partial fractions, for distinct real (D.14-D.17), repeated real (D.18-D.21)
  and complex-pair (D.22-D.27) poles.

This module implements both (the machinery is in :mod:`hoverlib.lti.realisation` and
:mod:`hoverlib.lti.fractions`), plus a third route the thesis did not have:
the *exact* discretisation of the model for an arbitrary sampled input under a
zero-order hold (input constant between samples) or first-order hold (input
linear between samples, as :func:`control.forced_response` assumes).
:class:`~hoverlib.lti.SampledInput` is the checked-once fast path of that route which the
identification cost functions call.

Numerical form
--------------
Every route works on the **partial-fraction (modal) form** of the model,
computed from its poles, zeros and gain, never on the expanded polynomial
coefficients: Eq 7.1 has denominator coefficients spanning thirteen decades,
and its polynomial (or companion, or discrete polynomial) forms lose digits.
Nearly repeated poles are kept together as blocks (see
:mod:`hoverlib.lti.fractions`), so the responses are accurate to about
1e-9 relative or better for repeated real and complex poles up to multiplicity
6, complex pairs arbitrarily close to the real axis and pole magnitudes from
1e-2 to 1e4, starting from expanded coefficients (``tests/lti/test_response.py`` checks
this against :func:`hoverlib.lti.reference.mp_response` over generated cases).

Conventions
-----------
Zero initial state; ``t[0]`` is the instant the input starts (for
:func:`~hoverlib.lti.simulate`) and the step/impulse is applied at ``t = 0`` (for
:func:`~hoverlib.lti.step` and :func:`~hoverlib.lti.impulse`). The step response at ``t = 0`` is the right
limit ``y(0+) = d'`` (as in python-control). The input hold is ``hold``
(``"zoh"`` or ``"foh"``) everywhere; "relative error" everywhere is
:func:`~hoverlib.lti.relative_error`: ``max|y - y_ref| / max|y_ref|``.

Unstable models (poles with positive real part) are simulated as they are:
their response grows; if it overflows double precision a ``ValueError`` says so.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence

import control
import numpy as np

from hoverlib.lti.checks import HOLDS, check_finite_output, check_hold, check_t, check_u
from hoverlib.lti.discretisation import sampled_response
from hoverlib.lti.factors import check_zpk, zpk_data
from hoverlib.lti.fractions import PartialFractions, partial_fractions_zpk
from hoverlib.lti.realisation import matrices, rk_states

__all__ = [
    "METHODS",
    "partial_fractions",
    "step",
    "impulse",
    "simulate",
    "simulate_zpk",
    "free_response",
    "relative_error",
]

#: What to do with a non-uniform grid, in the message of :func:`~hoverlib.lti.simulate` (``"exact"`` needs
#: uniform ``t``).
NONUNIFORM_HINT = (
    "resample the record onto a uniform grid, or use method='rk' (any spacing, the input held by `hold` "
    "between samples); method='ilt' also takes any spacing, but only for a constant input (a step)"
)

#: Methods of :func:`~hoverlib.lti.simulate`: the exact sampled response under the hold, the ILT (constant
#: input) and Runge-Kutta.
METHODS = ("exact", "ilt", "rk")


# --------------------------------------------------------------------------- partial fractions


def partial_fractions(sys: object, input: str = "impulse") -> PartialFractions:
    """Partial fractions of ``Y(s) = G(s) U(s)`` for a unit impulse or step (Eq D.12).

    Parameters
    ----------
    sys : control.TransferFunction or control.StateSpace
    input : {"impulse", "step"}
        ``U(s) = 1`` or ``1/s`` (Eq D.10).
    """
    z, p, k = zpk_data(sys)
    if input == "step":
        p = np.concatenate([p, [0.0]])
    elif input != "impulse":
        raise ValueError(f"input must be 'impulse' or 'step', got {input!r}")
    return partial_fractions_zpk(z, p, k)


# --------------------------------------------------------------------------- public responses


def _check_method(method: str, allowed: Sequence[str]) -> None:
    if method in HOLDS:
        raise ValueError(
            f"{method!r} is an input hold, not a method: pass hold={method!r} (the method is 'exact')"
        )
    if method not in allowed:
        raise ValueError(f"method must be one of {', '.join(map(repr, allowed))}; got {method!r}")


def _response(
    z: np.ndarray, p: np.ndarray, k: float, t: np.ndarray, dt: float, u: np.ndarray, method: str,
    hold: str, rtol: float, realisation: str, t_start: float,
) -> np.ndarray:  # fmt: skip
    """Zero-state response to the checked input ``u`` at the checked times ``t``.

    The input starts at ``t_start <= t[0]``; ``dt`` is the spacing of ``t`` (for
    ``"exact"``, which starts at ``t[0]``); for ``"ilt"`` ``u`` is the constant ``u[0]``.
    """
    if method == "exact":
        with np.errstate(all="ignore"):
            y = sampled_response(z.tolist(), p.tolist(), k, dt, hold, u)
        return check_finite_output(y, p)
    if method == "ilt":
        if u[0] == 0:
            return np.zeros(t.size)
        pf = partial_fractions_zpk(z, np.concatenate([p, [0.0]]), k)  # Y(s) = G(s) u0 / s
        return u[0] * check_finite_output(pf(t - t_start), p)
    A, B, C, D = matrices(z, p, k, realisation)
    X = rk_states(A, B, t, u, hold, t_start, rtol)
    return check_finite_output((C @ X)[0] + D[0, 0] * u, p)


def step(
    sys: object, t: object, method: str = "ilt", *, rtol: float = 1e-12, realisation: str = "modal"
) -> np.ndarray:
    """Unit-step response of ``sys`` at times ``t`` (Eq D.10: step applied at ``t = 0``).

    Parameters
    ----------
    sys : control.TransferFunction or control.StateSpace
        SISO, continuous-time, strictly proper or biproper (Eq D.1).
    t : array_like
        Increasing times (s), ``t[0] >= 0``, any spacing for ``"ilt"`` and ``"rk"``.
    method : {"ilt", "rk", "exact"}
        ``"ilt"``: partial fractions of ``G(s)/s`` (Eqs D.14-D.27), exact at any
        ``t``. ``"rk"``: adaptive Runge-Kutta (DOP853) on the ``realisation``
        (section D.1.2). ``"exact"``: exact discretisation (uniform ``t`` from 0;
        either hold gives the same for a step).
    rtol : float
        Relative tolerance of the Runge-Kutta step control.
    realisation : {"modal", "companion"}
        State equations integrated by ``"rk"``: the modal form (default) or
        the companion form of Eq D.9.

    Returns
    -------
    ndarray
        ``y(t)``, with ``y(0) = d'`` (right limit).

    Examples
    --------
    >>> import control, numpy as np
    >>> from hoverlib import lti
    >>> G = control.tf([9.0], [1.0, 1.2, 9.0])  # omega_n = 3 rad/s, zeta = 0.2
    >>> y = lti.step(G, np.linspace(0.0, 20.0, 5))
    >>> bool(abs(y[-1] - 1.0) < 1e-3)
    True
    """
    _check_method(method, METHODS)
    t, dt = check_t(t, uniform=method == "exact", nonneg=True, method=method,
                    hint="use method='ilt' (the default, exact at any times) or 'rk'")  # fmt: skip
    if method == "exact" and t[0] != 0:
        raise ValueError(f"step(method={method!r}) needs t[0] == 0; got t[0]={t[0]}")
    z, p, k = zpk_data(sys)
    return _response(z, p, k, t, dt, np.ones(t.size), method, "zoh", rtol, realisation, 0.0)


def impulse(
    sys: object, t: object, method: str = "ilt", *, rtol: float = 1e-13, realisation: str = "modal"
) -> np.ndarray:
    """Unit-impulse response of ``sys`` at times ``t >= 0``.

    ``"ilt"``: the partial fractions of ``G(s)`` (Eqs D.17, D.21, D.25, D.27).
    ``"rk"``: the time derivative of the Runge-Kutta step response, ``x_n'`` of
    Eq D.7 (section D.1.2), i.e. ``C (A x + B)`` along the step trajectory.
    For a biproper model the impulse ``d' delta(t)`` at ``t = 0`` cannot be
    sampled and is left out, with a warning (as python-control does).

    Parameters
    ----------
    sys : control.TransferFunction or control.StateSpace
        SISO, continuous-time, strictly proper or biproper.
    t : array_like
        Increasing times (s), ``t[0] >= 0``, any spacing.
    method : {"ilt", "rk"}
    rtol : float
        Relative tolerance of ``"rk"``; tighter than :func:`~hoverlib.lti.step`'s because
        differentiating the state costs digits on fast poles.
    realisation : {"modal", "companion"}
        State equations integrated by ``"rk"``.

    Returns
    -------
    ndarray
        ``g(t)`` for ``t >= 0`` (without ``d' delta(t)``).
    """
    _check_method(method, ("ilt", "rk"))
    t, _ = check_t(t, uniform=False, nonneg=True)
    z, p, k = zpk_data(sys)
    if z.size == p.size and k != 0:
        warnings.warn(
            f"sys is biproper (d' = {k:g}): the impulse d' delta(t) at t=0 is not in the sampled output",
            stacklevel=2,
        )
    if method == "ilt":
        return check_finite_output(partial_fractions_zpk(z, p, k)(t), p)
    A, B, C, _ = matrices(z, p, k, realisation)
    X = rk_states(A, B, t, np.ones(t.size), "zoh", 0.0, rtol)
    return check_finite_output((C @ (A @ X + B))[0], p)


def simulate_zpk(
    z: object, p: object, k: float, t: object, u: object, hold: str = "zoh", *,
    method: str = "exact", rtol: float = 1e-12, realisation: str = "modal",
) -> np.ndarray:  # fmt: skip
    """:func:`~hoverlib.lti.simulate` for a model given by zeros ``z``, poles ``p`` and gain ``k``.

    ``G(s) = k prod(s - z) / prod(s - p)``; complex zeros and poles must come in
    conjugate pairs. No polynomial is formed or factorised. For many models driven
    by one record use :class:`~hoverlib.lti.SampledInput`; for one model and many records sampled
    at the same ``dt``, build :func:`~hoverlib.lti.discretise_zpk` once.

    Examples
    --------
    >>> import numpy as np
    >>> from hoverlib import lti
    >>> t = np.arange(5) * 0.1
    >>> y = lti.simulate_zpk([], [-1.0], 1.0, t, np.ones(5))  # 1/(s+1), unit step
    >>> bool(np.allclose(y, 1 - np.exp(-t)))
    True
    """
    z, p, k = check_zpk(z, p, k)
    return _simulate(z, p, k, t, u, hold, method, rtol, realisation)


def _simulate(
    z: np.ndarray, p: np.ndarray, k: float, t: object, u: object, hold: str, method: str,
    rtol: float, realisation: str,
) -> np.ndarray:  # fmt: skip
    _check_method(method, METHODS)
    check_hold(hold)
    t, dt = check_t(t, uniform=method == "exact", method=method, hint=NONUNIFORM_HINT)
    u = check_u(u, t)
    if method == "ilt" and np.any(u != u[0]):
        raise ValueError(
            "method='ilt' needs a constant input (a step of height u[0] at t[0]); this u "
            "varies: use method='exact' or 'rk'"
        )
    return _response(z, p, k, t, dt, u, method, hold, rtol, realisation, t[0])


def simulate(
    sys: object, t: object, u: object, hold: str = "zoh", *,
    method: str = "exact", rtol: float = 1e-12, realisation: str = "modal", x0: object | None = None,
) -> np.ndarray:  # fmt: skip
    """Response to samples ``u(t)``, held constant between samples by default; python-control's is ``hold="foh"``.

    The default hold is the zero-order hold: the input is constant from one sample to
    the next, as a digital-to-analogue drive or a step is. :func:`control.forced_response`
    assumes the input linear between samples, which is ``hold="foh"`` here; the two differ
    by the hold, not by the accuracy (with ``"foh"`` both compute the same response).
    Zero initial state at ``t[0]``, unless ``x0`` is given.

    Parameters
    ----------
    sys : control.TransferFunction or control.StateSpace
        SISO, continuous-time, strictly proper or biproper (Eq D.1). Unstable
        models are allowed (the response grows; overflow raises ``ValueError``).
    t : array_like
        Strictly increasing sample times (s); uniform for ``"exact"``.
    u : array_like
        Input samples, same length as ``t``.
    hold : {"zoh", "foh"}
        The input between samples: ``"zoh"`` held constant (a sample-and-hold /
        digital-to-analogue drive, a step), ``"foh"`` linear (a smooth recorded
        signal; the assumption of :func:`control.forced_response`).
    method : {"exact", "ilt", "rk"}
        ``"exact"``: the exact sampled response under ``hold`` (uniform ``t``).
        ``"ilt"``: the partial-fraction ILT, for a constant input only (a step of height
        ``u[0]`` at ``t[0]``), any spacing. ``"rk"``: adaptive Runge-Kutta (section
        D.1.2), the input under ``hold``, any spacing; one integration per sample where
        the input changes, so slow for long random records.
    rtol : float
        Relative tolerance of ``"rk"``.
    realisation : {"modal", "companion"}
        State equations integrated by ``"rk"``.
    x0 : array_like, optional
        The state at ``t[0]``: in the states of ``sys`` for a ``StateSpace``, and of
        ``control.ss(sys)`` for a ``TransferFunction`` (as :func:`control.forced_response`
        reads its ``X0``). Its free response ``C e^{A (t - t[0])} x0`` is added to the
        forced one (computed exactly, by partial fractions, for every method).

    Returns
    -------
    ndarray
        Output samples ``y(t)``.

    Examples
    --------
    >>> import control, numpy as np
    >>> from hoverlib import lti
    >>> G = control.ss(control.tf([1.0], [1.0, 1.0]))
    >>> t = np.arange(5) * 0.1
    >>> y = lti.simulate(G, t, np.zeros(5), x0=[1.0])  # the free response from x(0) = 1
    >>> bool(np.allclose(y, (G.C[0, 0]) * np.exp(-t)))
    True
    """
    y = _simulate(*zpk_data(sys), t, u, hold, method, rtol, realisation)
    if x0 is None:
        return y
    return y + free_response(sys, np.asarray(t, dtype=float), x0)


def free_response(sys: object, t: np.ndarray, x0: object) -> np.ndarray:
    """``C e^{A (t - t[0])} x0``: the response of ``sys`` from the state ``x0`` at ``t[0]`` with no input.

    The states are those of ``sys`` for a ``StateSpace`` and of ``control.ss(sys)``
    otherwise. Computed as the impulse response of ``(A, x0, C, 0)`` by its partial
    fractions (:func:`~hoverlib.lti.impulse`), so exactly at any times.

    Raises
    ------
    ValueError
        If ``x0`` is not a finite vector with one entry per state.
    """
    ss = sys if isinstance(sys, control.StateSpace) else control.ss(sys)
    n = ss.nstates
    try:
        x = np.asarray(x0, dtype=float).reshape(-1)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"x0 must be a vector of {n} real numbers (one per state): {exc}") from exc
    if x.size != n:
        raise ValueError(f"x0 has {x.size} entries but sys has {n} states (x0 is in the states of "
                         f"{'sys' if isinstance(sys, control.StateSpace) else 'control.ss(sys)'})")  # fmt: skip
    if not np.all(np.isfinite(x)):
        raise ValueError("x0 contains NaN or inf")
    if n == 0 or not np.any(x):
        return np.zeros(t.size)
    free = control.ss(ss.A, x.reshape(n, 1), ss.C, np.zeros((1, 1)))
    return impulse(free, t - t[0])


def relative_error(y: object, y_ref: object) -> float:
    """``max|y - y_ref| / max|y_ref|``: the relative error used throughout this module."""
    y = np.asarray(y, dtype=float)
    y_ref = np.asarray(y_ref, dtype=float)
    if y.shape != y_ref.shape:
        raise ValueError(f"y and y_ref differ in shape: {y.shape} vs {y_ref.shape}")
    scale = float(np.max(np.abs(y_ref)))
    if scale == 0 or not math.isfinite(scale):
        raise ValueError("y_ref must be finite and not identically zero")
    return float(np.max(np.abs(y - y_ref)) / scale)
