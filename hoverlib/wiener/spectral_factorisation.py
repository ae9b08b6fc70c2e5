"""Appendix G's mathematics: mean squares (Eq G3), spectral factorisation (Eqs G6-G7) and the causal part.

Wiener's solution of Appendix G factors the spectral density of signal plus noise,
``phi_r = psi(s) psi(-s)`` (Eqs G6-G7), with ``psi`` stable and minimum phase
(:func:`~hoverlib.wiener.spectral_factor`), and takes the causal part ``[.]_+`` of a rational function,
its part with the left-half-plane poles (:func:`~hoverlib.wiener.causal_part`). White noise has unit
two-sided spectral density in the convention of Eq G3, mean square =
``(1/2 pi) integral_-inf^inf phi(w) dw``; so a mean square is an H2 norm squared,
``||G||_2^2``, computed exactly from a Lyapunov equation (:func:`~hoverlib.wiener.h2_norm2`).

The Wiener design that uses them is :mod:`hoverlib.wiener`. Polynomials are
coefficient arrays in descending powers of ``s``.
"""

from __future__ import annotations

import math

import control
import numpy as np
import scipy.linalg

__all__ = [
    "h2_norm2",
    "spectral_factor",
    "causal_part",
]

#: Relative distance from the imaginary axis below which a root counts as on it.
AXIS_TOL = 1e-9


def mirror(p: np.ndarray) -> np.ndarray:
    """Coefficients of ``p(-s)``."""
    n = p.size - 1
    return p * (-1.0) ** (n - np.arange(p.size))


def poly_mul(*ps: np.ndarray) -> np.ndarray:
    out = np.array([1.0])
    for p in ps:
        out = np.polymul(out, p)
    return out


def poly_add(*ps: np.ndarray) -> np.ndarray:
    n = max(p.size for p in ps)
    out = np.zeros(n)
    for p in ps:
        out[n - p.size :] += p
    return out


# --------------------------------------------------------------------------- norms and factors


def _state_space(sys: object, name: str) -> control.StateSpace:
    """``sys`` (a continuous-time python-control system or a number) as a state model with finite matrices."""
    if isinstance(sys, (int, float, np.integer, np.floating)) and not isinstance(sys, bool):
        sys = control.tf([float(sys)], [1.0])
    if not isinstance(sys, control.LTI):
        raise ValueError(
            f"{name} must be a control.TransferFunction or StateSpace (or a number), got {type(sys).__name__}"
        )
    if not sys.isctime():
        raise ValueError(f"{name} must be continuous-time, got dt = {sys.dt}")
    ss = control.ss(sys)
    if not all(np.all(np.isfinite(np.asarray(m, dtype=float))) for m in (ss.A, ss.B, ss.C, ss.D)):
        raise ValueError(f"{name} has a NaN or infinite coefficient")
    return ss


def h2_norm2(sys: object) -> float:
    """``||G||_2^2 = (1/2 pi) integral |G(jw)|^2 dw``: the mean square of ``G`` driven by unit white noise (Eq G3).

    Exact, from the controllability Gramian of a state-space realisation. Returns
    ``inf`` for a system with direct feedthrough (its output has a white component).

    Raises
    ------
    ValueError
        If ``sys`` is not a continuous-time system (or a number), has a NaN or
        infinite coefficient, is improper, or is not stable (the mean square does
        not exist).
    """
    ss = _state_space(sys, "sys")
    if ss.nstates == 0 or np.allclose(ss.C, 0.0):
        return 0.0 if np.allclose(ss.D, 0.0) else math.inf
    if not np.allclose(ss.D, 0.0):
        return math.inf
    ev = np.linalg.eigvals(ss.A)
    if np.any(ev.real >= 0):
        raise ValueError(f"the system is not stable (pole(s) {np.round(ev[ev.real >= 0], 6).tolist()}): no mean square")
    X = scipy.linalg.solve_continuous_lyapunov(ss.A, -ss.B @ ss.B.T)
    return float(np.trace(ss.C @ X @ ss.C.T))


def spectral_factor(num: object, den: object) -> control.TransferFunction:
    """The stable, minimum-phase factor ``psi`` of a rational spectrum ``phi = psi(s) psi(-s)`` (Eq G7).

    Parameters
    ----------
    num, den : array_like
        Coefficients (descending powers of ``s``) of the numerator and denominator
        of ``phi(s)``, both even in ``s`` (``phi(s) = phi(-s)``), positive on the
        imaginary axis.

    Returns
    -------
    control.TransferFunction
        ``psi(s)`` with every pole and zero in the open left half-plane and
        ``|psi(jw)|^2 = phi(jw)``.

    Notes
    -----
    Each even polynomial is a polynomial in ``x = -s^2`` (``x = w^2`` on the axis);
    its roots ``x_k`` give the pairs ``s = +- sqrt(-x_k)``, of which the left one is
    kept. Halving the degree this way, after scaling ``s`` to the roots' geometric
    mean, keeps the factorisation accurate to about 1e-12 for the orders here.

    Raises
    ------
    ValueError
        If a polynomial is not even, or ``phi`` has a zero or pole on the
        imaginary axis, or is not positive there.
    """
    n_ = np.trim_zeros(np.atleast_1d(np.asarray(num, dtype=float)), "f")
    d_ = np.trim_zeros(np.atleast_1d(np.asarray(den, dtype=float)), "f")
    gn, rn = half_factor(n_, "numerator")
    gd, rd = half_factor(d_, "denominator")
    return control.tf(gn / gd * np.real(np.poly(rn)) if rn.size else np.array([gn / gd]),
                      np.real(np.poly(rd)) if rd.size else np.array([1.0]))  # fmt: skip


def half_factor(p: np.ndarray, what: str) -> tuple[float, np.ndarray]:
    """``(g, roots)`` with ``p(s) = g^2 prod (s - r)(-s - r)``, ``roots`` in the left half-plane."""
    if p.size == 0 or not np.any(p):
        raise ValueError(f"the spectrum's {what} is zero")
    if (p.size - 1) % 2:
        raise ValueError(f"the spectrum's {what} has odd degree {p.size - 1}: not even in s")
    # coefficients of s^(2k), k = m..0, and the odd ones, which must vanish
    even, odd = p[::2], p[1::2]
    if odd.size and np.max(np.abs(odd)) > 1e-9 * np.max(np.abs(even)):
        raise ValueError(f"the spectrum's {what} is not even in s (phi(s) != phi(-s))")
    m = even.size - 1
    # q(x) = p(s) at s^2 = -x: coefficient of x^k is c_2k (-1)^k
    q = even * (-1.0) ** (m - np.arange(m + 1))
    if m == 0:
        c = q[0]
        if c <= 0:
            raise ValueError(f"the spectrum's {what} is not positive on the imaginary axis")
        return math.sqrt(c), np.array([], dtype=complex)
    xr = np.roots(q)
    scale = float(np.exp(np.mean(np.log(np.abs(xr))))) if np.all(xr != 0) else 1.0
    qs = q * scale ** (m - np.arange(m + 1))  # q(scale * y) in y
    xr = scale * np.roots(qs / qs[0])
    xr = np.array([_polish(q, x) for x in xr])
    r = np.sqrt(-xr.astype(complex))  # principal root: Re >= 0
    r = np.where(r.real > 0, -r, r)
    near_axis = np.abs(r.real) <= AXIS_TOL * np.maximum(1.0, np.abs(r))
    if np.any(near_axis):
        at = np.round(r[near_axis], 6).tolist()
        raise ValueError(f"the spectrum's {what} vanishes on the imaginary axis at s = {at}")
    # p(s) = c_2m s^2m + ... = g^2 (-1)^m prod (s^2 - r^2)
    c = float(q[0])  # leading coefficient in x: c_2m (-1)^m
    if c <= 0:
        raise ValueError(f"the spectrum's {what} is not positive on the imaginary axis")
    return math.sqrt(c), _conjugate_clean(r)


def _polish(q: np.ndarray, x: complex) -> complex:
    """Two Newton steps on the polynomial ``q`` from the root ``x``."""
    dq = np.polyder(q)
    for _ in range(2):
        d = np.polyval(dq, x)
        if d == 0:
            break
        x = x - np.polyval(q, x) / d
    return x


def _conjugate_clean(r: np.ndarray) -> np.ndarray:
    """Make near-real roots real and complex ones exact conjugate pairs."""
    r = np.asarray(r, dtype=complex)
    tol = 1e-10 * np.maximum(1.0, np.abs(r))
    real = r[np.abs(r.imag) <= tol].real
    upper = r[r.imag > tol]
    return np.concatenate([real.astype(complex), upper, upper.conj()])


def causal_part(sys: object) -> control.StateSpace:
    """The causal part ``[X]_+``: the stable, strictly proper part of ``X`` with no imaginary-axis poles.

    ``X = X_+ + X_-`` with ``X_+`` holding every left-half-plane pole and ``X_-`` every
    right-half-plane pole (the anticausal part); a direct feedthrough of ``X`` is
    assigned to ``X_+``. Computed by ordering the real Schur form of a state-space
    realisation (stable eigenvalues first) and decoupling the two blocks with a
    Sylvester equation.

    Raises
    ------
    ValueError
        If ``X`` is not a continuous-time system (or a number), has a NaN or
        infinite coefficient, is improper, or has a pole on the imaginary axis.
    """
    ss = _state_space(sys, "X")
    A, B, C, Dm = (np.asarray(m, dtype=float) for m in (ss.A, ss.B, ss.C, ss.D))
    if A.size == 0:
        return control.ss([], [], [], Dm)
    ev = np.linalg.eigvals(A)
    if np.any(np.abs(ev.real) <= AXIS_TOL * np.maximum(1.0, np.abs(ev))):
        raise ValueError("X has a pole on the imaginary axis: its causal part is not defined")
    T, Z, k = scipy.linalg.schur(A, output="real", sort="lhp")
    if k == 0:
        return control.ss(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), Dm)
    Bt, Ct = Z.T @ B, C @ Z
    A11, A12, A22 = T[:k, :k], T[:k, k:], T[k:, k:]
    if A22.size:
        # x1 = z1 + Y z2 decouples: A11 Y - Y A22 + A12 = 0
        Y = scipy.linalg.solve_sylvester(A11, -A22, -A12)
        B1 = Bt[:k] - Y @ Bt[k:]
    else:
        B1 = Bt[:k]
    return control.ss(A11, B1, Ct[:, :k], Dm)
