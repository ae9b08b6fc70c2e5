"""The LQG route of §8.0: Kalman filter plus state feedback for the cost of Eq 8.2 (the separation principle).

The thesis names Kalman filtering with the separation principle as the other route to
the optimum of Chapter 8 (§8.0). :func:`~hoverlib.wiener.lqg_controller` builds it from ``control.lqe``
(the Kalman filter of the plant, sea and noise states of Fig 8.1,
:mod:`hoverlib.wiener.feedback_system`) and ``control.lqr`` (the state feedback for the same
cost): the separation principle exactly as §8.0 describes it, with no dependency beyond
python-control (``control.h2syn`` would need slycot). For ``lam > 0`` it is the same
optimum as :func:`hoverlib.wiener.optimal_h` by a different route, a check of both.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import control
import numpy as np

from hoverlib.wiener.feedback_system import (
    ClosedLoopResult,
    check_lam,
    noise_spectrum,
    plant_and_sea_polys,
    ss_matrices,
)

__all__ = ["LQGDesign", "lqg_design", "lqg_controller"]


@dataclass(frozen=True)
class LQGDesign(ClosedLoopResult):
    """An LQG design (:func:`~hoverlib.wiener.lqg_design`): the Kalman and state-feedback gains, the controller,
    the loop.

    The plant, sea and noise filters stacked into one model ``x' = A x + B u + G (v, n)``,
    ``g = C_g x + d_P u``, ``y = C_y x + d_P u + H_w (v, n)``; the controller is
    ``u = -K x_hat`` with the Kalman filter ``x_hat' = A x_hat + B u + L (y - C_y x_hat - d_P u)``.

    Attributes
    ----------
    lam : float
        The Lagrange multiplier of ``g^2 + lam u^2`` (Eq 8.2).
    K : ndarray
        State-feedback gain (1 x n), :func:`control.lqr`.
    L : ndarray
        Kalman gain (n x 1), :func:`control.lqe` (with the process/measurement
        cross-covariance removed first).
    C : control.TransferFunction
        ``C(s) = K (sI - A + B K + L C_y - L d_P K)^-1 L``, in the sign of Fig 8.1
        (``u = -C (g + M n)``); :func:`~hoverlib.wiener.lqg_controller` returns it.
    A, B, C_g, C_y : ndarray
        The stacked model (states of ``P``, then ``D``, then ``M``).
    controller_ss : control.StateSpace
        ``C(s)`` as the observer-based state model it is built as.
    """

    lam: float
    K: np.ndarray = field(repr=False)
    L: np.ndarray = field(repr=False)
    C: control.TransferFunction = field(repr=False)
    A: np.ndarray = field(repr=False)
    B: np.ndarray = field(repr=False)
    C_g: np.ndarray = field(repr=False)
    C_y: np.ndarray = field(repr=False)
    controller_ss: control.StateSpace = field(repr=False)
    P: object = field(default=None, repr=False, compare=False)
    D: object = field(default=None, repr=False, compare=False)
    M: object = field(default=None, repr=False, compare=False)
    actuator: object = field(default=None, repr=False, compare=False)


def lqg_controller(P: object, D: object, M: object, lam: float = 0.0) -> control.TransferFunction:
    """The LQG controller ``C(s)`` for ``g^2 + lam u^2`` (:func:`~hoverlib.wiener.lqg_design`, whose
    :attr:`~hoverlib.wiener.LQGDesign.C` it is).

    Parameters
    ----------
    P, D, M, lam
        As :func:`~hoverlib.wiener.lqg_design`.

    Returns
    -------
    control.TransferFunction
        ``C(s)``, in the sign convention of Fig 8.1 (``u = -C (g + M n)``).
    """
    return lqg_design(P, D, M, lam).C




def lqg_design(P: object, D: object, M: object, lam: float = 0.0, *, actuator: object | None = None) -> LQGDesign:
    """The LQG design for ``g^2 + lam u^2``: Kalman filter plus state feedback (the separation principle, §8.0).

    The plant, sea and noise filters are stacked into one state model, ``x = (x_P, x_D,
    x_M)``; ``control.lqe`` gives the stationary Kalman gain ``L`` for the unit white
    noises ``v``, ``n`` (a process/measurement cross-covariance, present when ``M`` is
    a biproper filter, is removed by the standard change of variables first) and
    ``control.lqr`` the state feedback ``K`` for the weights
    ``Q = C_g^T C_g``, ``R = lam + D_P^2``, ``N = C_g^T D_P`` (``g = C_g x + D_P u``).
    The controller is ``u = -C(s) y`` with ``C = K (sI - A + B K + L C_y - L D_P K)^-1 L``.

    Parameters
    ----------
    P, D, M, lam
        As :func:`hoverlib.wiener.optimal_h`; ``M`` must have a white component (a constant, or a
        biproper filter) for the Kalman filter to be regular.

    actuator : control.TransferFunction, optional
        Not part of the design; placed between controller and plant in
        :attr:`~hoverlib.wiener.LQGDesign.loop` (poles, stability, margins).

    Returns
    -------
    LQGDesign
        The gains ``K`` and ``L``, the controller ``C(s)`` (sign convention of Fig 8.1,
        ``u = -C (g + M n)``) and its loop.

    Raises
    ------
    ValueError
        As :func:`hoverlib.wiener.optimal_h`, and for ``R = lam + D_P^2 = 0`` (``lam = 0`` with a
        strictly proper plant): the LQR problem is then singular, its optimum is
        reached only in the limit ``lam -> 0`` (where the optimal controller is
        biproper, which an observer-based controller cannot be), and
        :func:`hoverlib.wiener.optimal_h` with :func:`hoverlib.wiener.controller` solves it instead.
    """
    lam = check_lam(lam)
    plant_and_sea_polys(P, D)
    M_given = M
    if not isinstance(M, control.LTI):
        M = control.tf([float(noise_spectrum(M)[0][0])], [1.0])
    else:
        noise_spectrum(M)
    Ap, Bp, Cp, Dp = ss_matrices(P)
    Ad, Bd, Cd, Dd = ss_matrices(D)
    Am, Bm, Cm, Dm = ss_matrices(M)
    dp, dd, dm = float(Dp[0, 0]), float(Dd[0, 0]), float(Dm[0, 0])
    if dm == 0:
        raise ValueError("M has no white component (strictly proper): the Kalman filter is singular")
    R = lam + dp * dp
    if R <= 0:
        raise ValueError(
            "lam = 0 with a strictly proper P: the LQR weight R = lam is zero and the LQG problem is singular; "
            "use optimal_h and controller (the LQG controller tends to that optimum as lam -> 0)"
        )
    n_p, n_d, n_m = Ap.shape[0], Ad.shape[0], Am.shape[0]
    n = n_p + n_d + n_m
    A = np.zeros((n, n))
    A[:n_p, :n_p] = Ap
    A[:n_p, n_p : n_p + n_d] = Bp @ Cd
    A[n_p : n_p + n_d, n_p : n_p + n_d] = Ad
    A[n_p + n_d :, n_p + n_d :] = Am
    B = np.zeros((n, 1))
    B[:n_p] = Bp
    G = np.zeros((n, 2))  # process noise inputs (v, n)
    G[:n_p, 0:1] = Bp * dd
    G[n_p : n_p + n_d, 0:1] = Bd
    G[n_p + n_d :, 1:2] = Bm
    Cg = np.zeros((1, n))  # g = Cg x + dp u  (+ dp dd v, zero: P D strictly proper)
    Cg[:, :n_p] = Cp
    Cg[:, n_p : n_p + n_d] = dp * Cd
    Cy = Cg.copy()
    Cy[:, n_p + n_d :] = Cm
    Hw = np.array([[dp * dd, dm]])  # y = Cy x + dp u + Hw (v, n)
    K, _, _ = control.lqr(A, B, Cg.T @ Cg, np.array([[R]]), Cg.T * dp)
    # Kalman filter with the cross-covariance S = G Hw^T removed by the usual change of variables
    # (python-control's lqe does not take it): A' = A - S V^-1 Cy, Q' = G G^T - S V^-1 S^T, L = L' + S V^-1
    V = float((Hw @ Hw.T)[0, 0])
    S = G @ Hw.T
    Lp, _, _ = control.lqe(A - S @ Cy / V, np.eye(n), Cy, G @ G.T - S @ S.T / V, np.array([[V]]))
    L = np.asarray(Lp).reshape(n, 1) + S / V
    K = np.asarray(K).reshape(1, n)
    Ac = A - B @ K - L @ Cy + L * dp @ K
    css = control.ss(Ac, L, K, np.zeros((1, 1)))
    return LQGDesign(lam=lam, K=K, L=L, C=control.ss2tf(css), A=A, B=B, C_g=Cg, C_y=Cy, controller_ss=css,
                     P=P, D=D, M=M_given, actuator=actuator)  # fmt: skip
