"""The realisable Wiener design of Chapter 8 and Appendix G, and the modules of the whole Chapter 8 design.

The problem (§§8.1.1-8.1.2)
---------------------------
The loop of Fig 8.1 (:mod:`hoverlib.wiener.feedback_system`): the sea disturbance ``D v``
(``v`` unit white noise) enters at the input of the plant ``P`` (heave dynamics), the
controller ``C`` sees the plant output ``g`` plus measurement noise ``M n`` and feeds
back ``u = -C (g + M n)``, so that::

    g = (1 - H) P D v - H M n,        u = -H D v - (H / P) M n,      H = C P / (1 + C P)

(Eqs 8.4-8.9). A mean square is an H2 norm squared in the convention of Eq G3
(:func:`~hoverlib.wiener.h2_norm2`). The design minimises ``e^2 = g^2 + lam u^2`` (Eq 8.2)::

    e^2 = (1/2 pi) integral |1 - H|^2 phi_p + |H|^2 phi_q dw,
    phi_p = |P D|^2 (Eq 8.11),   phi_q = |M|^2 + lam (|D|^2 + |M/P|^2)    (Eq 8.14 - psi's).

Eq 8.12 as the thesis writes it, ``|M|^2 + lam |D|^2 + |M/P|^2``, misplaces the bracket of the
``lam`` term (Eq 8.9 gives ``lam |H|^2 (|D|^2 + |M/P|^2)``; Eq 8.14 has it right).

The realisable optimum (Appendix G)
-----------------------------------
Wiener's solution factors ``phi_r = phi_p + phi_q = psi(s) psi(-s)`` (Eqs G6-G7),
``psi`` with all poles and zeros in the left half-plane (:func:`~hoverlib.wiener.spectral_factor`), and
takes the causal part ``[.]_+`` of ``phi_p / psi(-s)`` (:func:`~hoverlib.wiener.causal_part`; both in
:mod:`hoverlib.wiener.spectral_factorisation`), computed by :func:`~hoverlib.wiener.optimal_h`::

    H(s) = [ phi_p(s) / psi(-s) ]_+ / psi(s)

Eq G8 as the thesis writes it, ``H = phi_p / (psi(s) psi(-s))``, drops the causal part: it is the
*unrealisable* (two-sided) Wiener filter, whose poles include the mirror images of
``psi``'s zeros, so it violates G5 (:func:`~hoverlib.wiener.noncausal_h` evaluates it on the jw axis).
The controller follows from Eq 8.5, ``C = H / (P (1 - H))`` (:func:`~hoverlib.wiener.controller`), and
:func:`~hoverlib.wiener.design` gives ``H``, ``C`` and the costs at once.

The LQG alternative (§8.0)
--------------------------
:func:`~hoverlib.wiener.lqg_controller` (:mod:`hoverlib.wiener.lqg`): Kalman filter plus state feedback, the
separation principle §8.0 names; for ``lam > 0`` the same optimum by another route.

Blocks and signs
----------------
``P``, ``D`` and ``M`` are SISO continuous-time transfer functions (or state-space
systems); ``M`` may also be a constant noise level ``m`` (then ``|M(jw)|^2 = m^2``:
the thesis's ``|M|^2 = 0.001`` is ``m = sqrt(0.001)``). The controller's sign is the
thesis's negative feedback, ``u = -C (g + M n)``.

"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import control
import numpy as np
import scipy.linalg
import scipy.signal

from hoverlib.wiener.feedback_system import (
    ClosedLoopResult,
    check_lam,
    noise_block,
    noise_spectrum,
    plant_and_sea_polys,
    realise,
    siso_num_den,
)
from hoverlib.wiener.spectral_factorisation import h2_norm2, half_factor, mirror, poly_add, poly_mul

__all__ = ["optimal_h", "noncausal_h", "controller", "Design", "design", "thesis_controller"]


# --------------------------------------------------------------------------- the Wiener design


def _spectra(P: object, D: object, M: object, lam: float) -> dict[str, np.ndarray]:
    """Polynomials of ``phi_r = N(s) / (Q(s) Q(-s))`` and of ``phi_p`` (Eqs 8.11, 8.14)."""
    nP, dP, nD, dD = plant_and_sea_polys(P, D)
    nM, dM = noise_spectrum(M)
    nPm, dPm, nDm, dDm, nMm, dMm = (mirror(p) for p in (nP, dP, nD, dD, nM, dM))
    PP = poly_mul(nP, nPm) if lam > 0 else np.array([1.0])  # the |P|^2 of |M/P|^2, only when lam > 0
    terms = [
        poly_mul(nP, nPm, nD, nDm, dM, dMm, PP),  # |P D|^2
        poly_mul(nM, nMm, dP, dPm, dD, dDm, PP),  # |M|^2
    ]
    if lam > 0:
        terms.append(lam * poly_mul(nD, nDm, dP, dPm, dM, dMm, nP, nPm))  # lam |D|^2
        terms.append(lam * poly_mul(nM, nMm, dP, dPm, dP, dPm, dD, dDm))  # lam |M/P|^2
    N = np.trim_zeros(poly_add(*terms), "f")
    if (N.size - 1) % 2:
        raise ArithmeticError("the spectrum's numerator has odd degree (numerical failure)")
    odd = N[1::2]
    if odd.size and np.max(np.abs(odd)) > 1e-8 * np.max(np.abs(N)):
        raise ArithmeticError("the spectrum's numerator is not even in s (numerical failure)")
    N[1::2] = 0.0  # an even polynomial: odd powers cancel exactly, drop their round-off
    Q = poly_mul(dP, dD, dM, nP if lam > 0 else np.array([1.0]))
    return {"N": N, "Q": Q, "nP": nP, "dP": dP, "nD": nD, "dD": dD, "nM": nM, "dM": dM}


@dataclass(frozen=True)
class _Factor:
    psi_num: np.ndarray  # psi = psi_num / Q
    Q: np.ndarray
    parts: dict[str, np.ndarray] = field(repr=False)


def _factor(P: object, D: object, M: object, lam: float) -> _Factor:
    sp = _spectra(P, D, M, lam)
    # psi psi~ = N / (Q Q~): the denominator factor is Q itself (stable by validation)
    g, roots = half_factor(sp["N"], "numerator")
    psi_num = g * np.real(np.poly(roots)) if roots.size else np.array([g])
    return _Factor(psi_num=psi_num, Q=sp["Q"], parts=sp)


def optimal_h(P: object, D: object, M: object, lam: float = 0.0) -> control.TransferFunction:
    """The physically realisable closed loop ``H(s)`` that minimises ``g^2 + lam u^2`` (Eq 8.2).

    ``H = [phi_p / psi(-s)]_+ / psi(s)`` with ``phi_p = |P D|^2`` (Eq 8.11) and
    ``psi psi~ = phi_p + |M|^2 + lam (|D|^2 + |M/P|^2)`` (Eq 8.14): Wiener's solution
    (Appendix G) by spectral factorisation of the rational spectra and the causal
    part, not by reading a Bode plot.

    Parameters
    ----------
    P : control.TransferFunction
        Plant (heave dynamics), stable, proper, minimum phase.
    D : control.TransferFunction
        Sea filter, stable and proper, with ``P D`` strictly proper.
    M : control.TransferFunction or float
        Measurement-noise filter, stable and proper, or a constant level ``m``
        (``|M|^2 = m^2``), non-zero.
    lam : float
        Lagrange multiplier, ``>= 0`` (``0``: no power constraint, the thesis's choice).

    Returns
    -------
    control.TransferFunction
        ``H(s)``, stable and proper (strictly proper for a strictly proper ``P D``).

    Raises
    ------
    ValueError
        For an unstable, improper or non-minimum-phase ``P``, an unstable or improper
        ``D`` or ``M``, a zero noise level, or a negative ``lam``.

    Examples
    --------
    >>> import control
    >>> from hoverlib import wiener
    >>> H = wiener.optimal_h(control.tf([1], [1, 1]), control.tf([1], [1, 2]), 0.1)
    >>> bool(all(control.poles(H).real < 0))
    True
    """
    lam = check_lam(lam)
    f = _factor(P, D, M, lam)
    sp = f.parts
    nPD, dPD = poly_mul(sp["nP"], sp["nD"]), poly_mul(sp["dP"], sp["dD"])
    R = poly_mul(sp["dM"], sp["nP"] if lam > 0 else np.array([1.0]))  # Q = dPD R
    # X = phi_p / psi~ = [nPD / dPD] * [nPD~ R~ / psi_num~]  (stable factor times antistable factor)
    A1, B1, C1, _ = scipy.signal.tf2ss(nPD / dPD[0], dPD / dPD[0])
    n2, d2 = poly_mul(mirror(nPD), mirror(R)), mirror(f.psi_num)
    A2, B2, C2, D2 = scipy.signal.tf2ss(n2 / d2[0], d2 / d2[0])
    B1 = np.atleast_2d(B1)
    if A2.size:
        Y = scipy.linalg.solve_sylvester(A1, -A2, -B1 @ C2)
        Bp = B1 @ D2 - Y @ B2
    else:
        Bp = B1 @ D2
    # X_+ = C1 (sI - A1)^-1 Bp = N_+ / monic(dPD);  H = X_+ Q / psi_num = N_+ R / psi_num
    num_plus, den_plus = scipy.signal.ss2tf(A1, Bp, C1, np.zeros((1, 1)))
    num_plus = np.trim_zeros(np.atleast_1d(num_plus[0]), "f")
    H_num = poly_mul(num_plus, R) * dPD[0] / den_plus[0]
    H = control.tf(H_num, f.psi_num)
    if np.any(control.poles(H).real >= 0):  # cannot happen for valid input: psi is minimum phase
        raise ArithmeticError("optimal_h: the computed H is not stable (numerical failure)")
    return H


def noncausal_h(P: object, D: object, M: object, lam: float = 0.0) -> Callable[[np.ndarray], np.ndarray]:
    """The unrealisable (two-sided) Wiener filter ``H = phi_p / (psi psi~)`` on the jw axis (Eq G8 / the first Eq 8.13).

    The unrealisable (two-sided) Wiener filter: real and between 0 and 1 on the jw
    axis, ``phi_p / (phi_p + phi_q)``. As a rational function of ``s`` its poles are
    the zeros of ``psi(s) psi(-s)``, half of them in the right half-plane, so it
    violates G5; its cost is a lower bound of the realisable optimum.
    """
    lam = check_lam(lam)
    f = _factor(P, D, M, lam)
    sp = f.parts

    def h(omega: np.ndarray) -> np.ndarray:
        s = 1j * np.asarray(omega, dtype=float)
        pd = np.polyval(poly_mul(sp["nP"], sp["nD"]), s) / np.polyval(poly_mul(sp["dP"], sp["dD"]), s)
        phi_p = np.abs(pd) ** 2
        phi_r = np.abs(np.polyval(f.psi_num, s) / np.polyval(f.Q, s)) ** 2
        return phi_p / phi_r

    return h


def controller(P: object, H: object) -> control.TransferFunction:
    """``C(s) = H / (P (1 - H))``, the controller that closes the loop of Eq 8.5 to ``H``.

    Common factors are cancelled (``control.minreal``: a zero within ``1.5e-5 |z|`` of a pole).

    Raises
    ------
    ValueError
        If ``P`` or ``H`` is not a SISO system, or ``H`` is 1 at infinity
        (biproper ``1 - H`` with no gain: ``C`` improper).
    """
    nP, dP = siso_num_den(P, "P")
    nH, dH = siso_num_den(H, "H")
    one_minus = poly_add(dH, -nH)
    num = poly_mul(nH, dP)
    den = poly_mul(nP, one_minus)
    den = np.trim_zeros(den, "f")
    if den.size == 0 or not np.any(den):
        raise ValueError("H = 1 identically: no finite controller")
    if num.size > den.size:
        raise ValueError("C = H/(P(1-H)) is improper: H has a smaller relative degree than P")
    return control.minreal(control.tf(num, den), verbose=False)


# --------------------------------------------------------------------------- designs


@dataclass(frozen=True)
class Design(ClosedLoopResult):
    """A Wiener design (:func:`~hoverlib.wiener.design`): the optimal closed loop ``H``, its controller ``C``, the
    costs, the loop.

    ``g_var``, ``u_var`` are the mean squares of Eq G3 under the optimal ``H``
    (``u_var`` is ``inf`` when the optimum passes white measurement noise to ``u``,
    as it does at ``lam = 0``); ``cost`` = ``g_var + lam u_var`` (Eq 8.2). ``C`` is
    ``None`` when ``H / (P (1 - H))`` is improper (at ``lam = 0`` with a plant of
    relative degree 2 or more the optimum is not realisable by any proper
    controller).

    The design carries its blocks, so its closed loop is at hand: :attr:`~hoverlib.wiener.loop` is the
    loop of ``P``, ``D``, ``M`` closed by ``C`` (with the ``actuator`` between controller
    and plant, if one was given to :func:`~hoverlib.wiener.design`: the design itself assumes none),
    with its poles, stability, mean squares and gain and phase margins
    (:attr:`poles`, :attr:`stable`, :attr:`margins`).
    """

    lam: float
    H: control.TransferFunction = field(repr=False)
    C: control.TransferFunction | None = field(repr=False)
    g_var: float
    u_var: float
    cost: float
    P: object = field(default=None, repr=False, compare=False)
    D: object = field(default=None, repr=False, compare=False)
    M: object = field(default=None, repr=False, compare=False)
    actuator: object = field(default=None, repr=False, compare=False)


def _modal(sys: object) -> control.StateSpace:
    return realise(sys) if isinstance(sys, control.LTI) else control.ss([], [], [], [[float(sys)]])  # type: ignore[arg-type]


def design(P: object, D: object, M: object, lam: float = 0.0, *, actuator: object | None = None) -> Design:
    """The optimal (Wiener) feedback design for ``g^2 + lam u^2``: ``H``, the controller ``C``, costs and loop.

    :func:`~hoverlib.wiener.optimal_h` and :func:`~hoverlib.wiener.controller` (Eqs 8.11-8.14). The mean squares
    come from
    ``H`` directly: ``g = (1 - H) P D v - H M n`` and ``u = -H D v - (H / P) M n``
    (Eqs 8.4-8.9), each channel a series connection of modal realisations (no
    polynomial products). ``actuator`` (a proper SISO system, optional) is not part of
    the optimisation; it sits between controller and plant in :attr:`~hoverlib.wiener.Design.loop`, whose
    poles, stability and margins then show what it does to the design.

    Examples
    --------
    >>> import control
    >>> from hoverlib import wiener
    >>> d = wiener.design(control.tf([1.0], [1.0, 1.0]), control.tf([1.0], [1.0, 2.0]), 0.1, lam=0.01)
    >>> d.stable, round(d.margins.phase_margin) > 45
    (True, True)
    """
    lam = check_lam(lam)
    H = optimal_h(P, D, M, lam)
    try:
        C = controller(P, H)
    except ValueError:
        C = None
    Hs, Ps, Ds = _modal(H), _modal(P), _modal(D)
    Ms = _modal(noise_block(M))
    one = control.ss([], [], [], [[1.0]])
    g_var = h2_norm2((one - Hs) * Ps * Ds) + h2_norm2(Hs * Ms)
    nH, dH = siso_num_den(H, "H")
    nP, dP = siso_num_den(P, "P")
    nM, dM = noise_spectrum(M)
    hmp = control.minreal(control.tf(poly_mul(nH, dP, nM), poly_mul(dH, nP, dM)), verbose=False)  # H M / P
    u_var = h2_norm2(Hs * Ds) + (h2_norm2(_modal(hmp)) if _proper(hmp) else math.inf)
    cost = g_var + (lam * u_var if lam > 0 else 0.0)
    return Design(lam=lam, H=H, C=C, g_var=g_var, u_var=u_var, cost=cost, P=P, D=D, M=M, actuator=actuator)


def _proper(sys: control.TransferFunction) -> bool:
    num, den = siso_num_den(sys, "system")
    return num.size <= den.size


def thesis_controller(gain: float, pole: float = 1.4) -> control.TransferFunction:
    """The thesis's controller, Eq 8.17b: ``C(s) = K s^2 / (s + a)^4`` (the thesis's ``a = 1.4`` rad/s).

    Raises
    ------
    ValueError
        If ``gain`` is negative or not finite, or ``pole`` is not positive and finite.
    """
    if not (math.isfinite(gain) and gain >= 0):
        raise ValueError(f"gain K must be finite and non-negative, got {gain!r}")
    if not (math.isfinite(pole) and pole > 0):
        raise ValueError(f"pole a must be positive and finite, got {pole!r}")
    return control.tf([gain, 0.0, 0.0], np.poly([-pole] * 4))
