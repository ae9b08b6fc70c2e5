"""Realisations of a transfer function and their Runge-Kutta integration, Appendix D sections 1.1-1.2.

* :func:`~hoverlib.lti.companion`: the realisation of Eq 3.3 / D.9 exactly as the thesis writes it (the
  *observable* canonical form), and :func:`~hoverlib.lti.from_companion` back to Eq D.1;
* :func:`~hoverlib.lti.modal`: a real block-diagonal realisation of the partial fractions
  (:mod:`hoverlib.lti.fractions`), one block per pole, complex pair or cluster,
  as well conditioned as the poles are separated;
* :func:`~hoverlib.lti.realisation.rk_states`: adaptive Runge-Kutta (DOP853) integration of a realisation
  driven by a sampled input held between samples (section D.1.2: "the integration
  step is automatically changed in size to ensure the desirable accuracy").

:func:`hoverlib.lti.step`, ``impulse`` and ``simulate`` call these for
``method="rk"``.
"""

from __future__ import annotations

import control
import numpy as np
import scipy.integrate
import scipy.linalg

from hoverlib.lti.factors import siso_coefficients
from hoverlib.lti.fractions import PartialFractions, partial_fractions_zpk

__all__ = ["companion", "from_companion", "modal", "modal_matrices", "matrices", "rk_states"]


def companion(sys: object) -> control.StateSpace:
    """The companion (observable canonical) realisation of a transfer function, Eq 3.3 / D.9 as the thesis writes it.

    For ``G(s) = d' + (beta_1 s^(n-1) + ... + beta_n) / (s^n + alpha_1 s^(n-1) + ... + alpha_n)``
    (Eq D.1)::

        A = [[0, 0, ..., 0, -alpha_n  ],      B = [beta_n, ..., beta_1]^T
             [1, 0, ..., 0, -alpha_n-1],      C = [0, ..., 0, 1]
             ...                              D = d'
             [0, 0, ..., 1, -alpha_1  ]]

    (the state variables of Eq D.6: ``x_n = y``). This is the *observable*
    canonical form. It is exact algebra but numerically poor for models whose
    coefficients span many decades (Eq 7.1); the simulation routes of this
    book use the modal form (:func:`~hoverlib.lti.modal`) instead.

    Parameters
    ----------
    sys : control.TransferFunction or control.StateSpace
        SISO, continuous-time, proper, of order ``n >= 1``.

    Returns
    -------
    control.StateSpace
    """
    num, den = siso_coefficients(sys)
    n = den.size - 1
    if n == 0:
        raise ValueError("a static gain (order 0) has no companion realisation")
    alpha = den[1:] / den[0]
    b = np.concatenate([np.zeros(n + 1 - num.size), num]) / den[0]
    d = b[0]
    beta = b[1:] - d * alpha
    A = np.zeros((n, n))
    A[np.arange(1, n), np.arange(n - 1)] = 1.0
    A[:, -1] = -alpha[::-1]
    B = beta[::-1].reshape(n, 1)
    C = np.zeros((1, n))
    C[0, -1] = 1.0
    return control.ss(A, B, C, [[d]])


def from_companion(ss: control.StateSpace) -> control.TransferFunction:
    """Inverse of :func:`~hoverlib.lti.companion`: read Eq D.1 back from a D.9 realisation.

    ``alpha_i = -A[n-i, n-1]``, ``beta_i = B[n-i]``, ``d' = D``. Raises
    ``ValueError`` if ``ss`` is not in the companion form of Eq D.9.
    """
    if not isinstance(ss, control.StateSpace):
        raise ValueError(f"from_companion needs a control.StateSpace, got {type(ss).__name__}")
    A, B, C, D = (np.asarray(m, dtype=float) for m in (ss.A, ss.B, ss.C, ss.D))
    n = A.shape[0]
    if n == 0 or B.shape != (n, 1) or C.shape != (1, n) or D.shape != (1, 1):
        raise ValueError("from_companion needs a SISO state-space model with at least one state")
    shift = np.zeros((n, n))
    shift[np.arange(1, n), np.arange(n - 1)] = 1.0
    e_n = np.zeros((1, n))
    e_n[0, -1] = 1.0
    if not (np.array_equal(A[:, :-1], shift[:, :-1]) and np.array_equal(C, e_n)):
        raise ValueError(
            "ss is not in the companion form of Eq D.9 (ones below the diagonal, free last "
            "column, C = [0 ... 0 1])"
        )
    alpha = -A[::-1, -1]
    beta = B[::-1, 0]
    d = D[0, 0]
    den = np.concatenate([[1.0], alpha])
    num = d * den + np.concatenate([[0.0], beta])
    return control.tf(num, den)


def modal_matrices(pf: PartialFractions) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Real block-diagonal ``(A, B, C, D)`` of a partial-fraction form, one block per block of ``pf``.

    A real block is its own state-space model; a complex block ``(A_b, B_b, C_b)`` standing
    for a pair becomes the real ``[[Re A_b, -Im A_b], [Im A_b, Re A_b]]`` with output
    ``2 Re(C_b x)``.
    """
    blocks, bs, cs = [], [], []
    for b in pf.blocks:
        A, B, C = b.state_space()
        if not b.pair:
            blocks.append(A.real)
            bs.append(B.real)
            cs.append(C)
        else:
            blocks.append(np.block([[A.real, -A.imag], [A.imag, A.real]]))
            bs.append(np.concatenate([B.real, B.imag]))
            cs.append(np.concatenate([2 * C, np.zeros(C.size)]))
    if not blocks:
        return np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.array([[pf.direct]])
    A = scipy.linalg.block_diag(*blocks)
    B = np.concatenate(bs).reshape(-1, 1)
    C = np.concatenate(cs).reshape(1, -1)
    return A, B, C, np.array([[pf.direct]])


def modal(sys: object) -> control.StateSpace:
    """Real modal realisation of ``sys``: one block per pole, complex pair or cluster
    (:func:`~hoverlib.lti.realisation.modal_matrices`).

    A real pole ``p`` gives ``x' = p x + r u``; a pair ``s +/- j w`` the block
    ``[[s, -w], [w, s]]``; a repeated pole or a cluster its companion block. The input
    vector holds the partial-fraction coefficients (Eqs D.16, D.19, D.23), so the
    realisation is as well conditioned as the poles are separated. Same transfer
    function as ``sys`` (and as :func:`~hoverlib.lti.companion`).
    """
    from hoverlib.lti.factors import zpk_data

    return control.ss(*modal_matrices(partial_fractions_zpk(*zpk_data(sys))))


def _state_scale(A: np.ndarray, B: np.ndarray, t_span: float) -> np.ndarray:
    """Typical magnitude of each state per unit input: max over a few frequencies of |(sI-A)^-1 B|."""
    n = A.shape[0]
    ev = np.linalg.eigvals(A)
    freqs = np.unique(np.concatenate([[1.0 / t_span], np.abs(ev), np.abs(ev.imag)]))
    freqs = freqs[freqs > 0]
    scale = np.zeros(n)
    for w in freqs:
        try:
            x = np.linalg.solve(1j * w * np.eye(n) - A, B[:, 0])
        except np.linalg.LinAlgError:
            continue
        scale = np.maximum(scale, np.abs(x))
    return np.where(scale > 0, scale, 1.0)


def _rk_pieces(t: np.ndarray, u: np.ndarray, hold: str) -> list[tuple[int, int]]:
    """Index ranges [i, j] over which the held input is one smooth (constant/linear) piece."""
    n = t.size
    if n == 1:
        return [(0, 0)]
    if hold == "zoh":
        change = u[1:-1] != u[:-2]  # u held on [t_k, t_k+1) changes at sample k
    else:
        slope = np.diff(u) / np.diff(t)
        change = ~np.isclose(slope[1:], slope[:-1], rtol=1e-12, atol=0.0)
    breaks = np.concatenate([[0], np.flatnonzero(change) + 1, [n - 1]])
    return [(int(a), int(b)) for a, b in zip(breaks[:-1], breaks[1:], strict=True)]


def rk_states(
    A: np.ndarray,
    B: np.ndarray,
    t: np.ndarray,
    u: np.ndarray,
    hold: str,
    t_start: float,
    rtol: float,
) -> np.ndarray:
    """States at ``t`` of ``x' = A x + B u(t)``, ``x(t_start) = 0``, by adaptive Runge-Kutta (DOP853), Eq D.10."""
    n = A.shape[0]
    b = B[:, 0]
    x = np.zeros(n)
    span = max(t[-1] - t_start, t[1] - t[0] if t.size > 1 else 1.0, 1e-300)
    umax = max(float(np.max(np.abs(u))), 1e-300)
    atol = 1e-3 * rtol * umax * _state_scale(A, B, span)
    X = np.empty((n, t.size))
    if t_start < t[0]:  # the step starts at 0, before the first requested sample
        sol = scipy.integrate.solve_ivp(
            lambda _s, xx: A @ xx + b * u[0], (t_start, t[0]), x,
            method="DOP853", rtol=rtol, atol=atol,
        )  # fmt: skip
        if not sol.success:
            raise ValueError(f"Runge-Kutta integration failed: {sol.message}")
        x = sol.y[:, -1]
    X[:, 0] = x
    for i, j in _rk_pieces(t, u, hold):
        if j == i:
            continue
        ti, ui = t[i], u[i]
        if hold == "zoh":
            def fun(_s, xx, ui=ui):
                return A @ xx + b * ui
        else:
            si = (u[i + 1] - u[i]) / (t[i + 1] - t[i])

            def fun(s, xx, ti=ti, ui=ui, si=si):
                return A @ xx + b * (ui + si * (s - ti))

        sol = scipy.integrate.solve_ivp(
            fun, (t[i], t[j]), X[:, i], method="DOP853", t_eval=t[i + 1 : j + 1],
            rtol=rtol, atol=atol,
        )  # fmt: skip
        if not sol.success:
            raise ValueError(f"Runge-Kutta integration failed: {sol.message}")
        X[:, i + 1 : j + 1] = sol.y
    return X


def matrices(z: np.ndarray, p: np.ndarray, k: float, realisation: str) -> tuple:
    """``(A, B, C, D)`` of the checked model ``(z, p, k)``: ``"modal"`` or ``"companion"`` (Eq D.9)."""
    if realisation == "modal":
        return modal_matrices(partial_fractions_zpk(z, p, k))
    if realisation == "companion":
        num = k * np.real(np.poly(z)) if k != 0 else np.zeros(1)
        den = np.real(np.poly(p))
        sys = companion(control.tf(num, den))
        return sys.A, sys.B, sys.C, sys.D
    raise ValueError(f"realisation must be 'modal' or 'companion', got {realisation!r}")


