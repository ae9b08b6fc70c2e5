"""The feedback control system of Fig 8.1: its blocks, the loop closed around a controller, its mean squares.

The loop of Fig 8.1 (§8.1.1): the sea disturbance ``D v`` (``v`` unit white noise)
enters at the input of the plant ``P`` (heave dynamics), the controller ``C`` sees the
plant output ``g`` plus measurement noise ``M n`` (``n`` independent unit white noise)
and feeds back ``u = -C (g + M n)``, so that

    g = (1 - H) P D v - H M n,        u = -H D v - (H / P) M n,      H = C P / (1 + C P)

(Eqs 8.4-8.9). :func:`~hoverlib.wiener.loop` closes it around any controller (with an optional actuator
before the plant, the lag of Fig 8.6) as one state model (:class:`~hoverlib.wiener.Loop`), with its
poles, its mean squares ``g^2``, ``u^2`` (Eq G3) and the cost ``g^2 + lam u^2`` of
Eq 8.2; :meth:`~hoverlib.wiener.Loop.simulate` drives it with sampled white noise (:func:`hoverlib.wiener.white_noise`).

The blocks are checked here for the designs too (:mod:`hoverlib.wiener`,
:mod:`hoverlib.wiener.lqg`): ``P``, ``D`` and ``M`` are SISO continuous-time transfer
functions (or state-space systems), stable and proper; ``M`` may also be a constant
noise level ``m`` (then ``|M(jw)|^2 = m^2``: the thesis's ``|M|^2 = 0.001`` is
``m = sqrt(0.001)``). The controller's sign is the thesis's negative feedback,
``u = -C (g + M n)``.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import control
import numpy as np
import scipy.linalg

from hoverlib import lti
from hoverlib.lti.factors import siso_polys
from hoverlib.wiener.spectral_factorisation import AXIS_TOL, h2_norm2
from hoverlib.wiener.stability import Margins, margins

__all__ = [
    "Loop",
    "loop",
    "ClosedLoopResult",
]


# --------------------------------------------------------------------------- validation


def siso_num_den(sys: object, name: str) -> tuple[np.ndarray, np.ndarray]:
    """Numerator and denominator of a SISO continuous-time system, not zero, possibly improper."""
    return siso_polys(sys, name, proper=False, nonzero=True)


def _check_stable_proper(num: np.ndarray, den: np.ndarray, name: str) -> None:
    if num.size > den.size:
        raise ValueError(f"{name} is improper (numerator degree {num.size - 1} > denominator degree {den.size - 1})")
    poles = np.roots(den)
    if np.any(poles.real >= -AXIS_TOL * np.maximum(1.0, np.abs(poles))):
        raise ValueError(f"{name} is not stable: pole(s) {np.round(poles[poles.real >= 0], 6).tolist()} "
                         "in the closed right half-plane")  # fmt: skip


def _stable_proper(sys: object, name: str) -> tuple[np.ndarray, np.ndarray]:
    """:func:`siso_num_den` of a block that must be stable and proper."""
    num, den = siso_num_den(sys, name)
    _check_stable_proper(num, den, name)
    return num, den


def check_lam(lam: object) -> float:
    try:
        x = float(lam)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ValueError(f"lam (Lagrange multiplier) must be a number, got {lam!r}") from None
    if not math.isfinite(x) or x < 0:
        raise ValueError(f"lam (Lagrange multiplier) must be finite and non-negative, got {lam!r}")
    return x


def noise_spectrum(M: object) -> tuple[np.ndarray, np.ndarray]:
    """``M`` as (num, den): a constant level ``m`` is ``m / 1``."""
    if isinstance(M, control.LTI):
        return _stable_proper(M, "M")
    try:
        m = float(M)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ValueError(f"M must be a transfer function or a constant noise level, got {M!r}") from None
    if not math.isfinite(m) or m == 0:
        raise ValueError(f"M (noise level) must be finite and non-zero, got {M!r}: without measurement noise "
                         "the problem is singular (H = 1)")  # fmt: skip
    return np.array([abs(m)]), np.array([1.0])


def plant_and_sea_polys(P: object, D: object) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    nP, dP = _stable_proper(P, "P")
    zeros = np.roots(nP)
    if zeros.size and np.any(zeros.real >= -AXIS_TOL * np.maximum(1.0, np.abs(zeros))):
        raise ValueError(
            f"P has zero(s) {np.round(zeros[zeros.real >= 0], 6).tolist()} in the closed right half-plane: the "
            "design of Appendix G optimises H freely, and C = H/(P(1-H)) is then internally unstable"
        )
    nD, dD = _stable_proper(D, "D")
    if nP.size + nD.size >= dP.size + dD.size:
        raise ValueError("P D must be strictly proper: otherwise g has a white component (infinite variance)")
    return nP, dP, nD, dD


def noise_block(M: object) -> object:
    """``M`` as a block of the loop: the filter itself, or the constant noise level ``m`` (checked)."""
    return M if isinstance(M, control.LTI) else float(noise_spectrum(M)[0][0])


def _positive_finite(name: str, x: float) -> None:
    if not (x > 0 and math.isfinite(x)):
        raise ValueError(f"{name} must be positive and finite, got {x!r}")


# --------------------------------------------------------------------------- realisation of the blocks


def realise(sys: object) -> control.StateSpace:
    """The modal realisation (:func:`hoverlib.lti.modal`), checked; python-control's if that fails.

    A multiple pole found by ``np.roots`` of an expanded polynomial (the fourfold
    pole of Eq 8.17b) can defeat the modal form's clustering; the companion form is
    then well conditioned enough, and is used instead.
    """
    if isinstance(sys, control.StateSpace):
        return sys
    with np.errstate(divide="ignore", invalid="ignore"):
        try:
            m = lti.modal(sys)
        except (ValueError, np.linalg.LinAlgError):
            m = None
    if m is not None and all(np.all(np.isfinite(np.asarray(x))) for x in (m.A, m.B, m.C, m.D)):
        w = np.array([0.37, 3.1, 29.0])
        a = np.asarray(control.evalfr(m, 1j * w)).reshape(-1)
        b = np.asarray(control.evalfr(sys, 1j * w)).reshape(-1)
        if np.all(np.abs(a - b) <= 1e-8 * np.maximum(np.abs(b), 1e-300)):
            return m
    return control.ss(sys)


def ss_matrices(sys: object) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(A, B, C, D)`` of a SISO system in the real modal form of :func:`hoverlib.lti.modal`.

    The modal form is built from the poles and zeros, not from expanded polynomial
    coefficients, so it stays well conditioned for the widely spread poles here
    (Eq 7.10's pole at -1000 beside the sea's at -0.2).
    """
    ss = realise(sys)
    n = ss.nstates
    return (np.asarray(ss.A, dtype=float).reshape(n, n), np.asarray(ss.B, dtype=float).reshape(n, 1),
            np.asarray(ss.C, dtype=float).reshape(1, n), np.asarray(ss.D, dtype=float).reshape(1, 1))  # fmt: skip


# --------------------------------------------------------------------------- the loop of Fig 8.1


@dataclass(frozen=True)
class Loop:
    """The loop of Fig 8.1 closed with a controller (:func:`~hoverlib.wiener.loop`).

    The closed loop is one state model with inputs ``(v, n)`` (sea and measurement
    noise) and outputs ``g`` (rows ``Cg``, ``Dg``) and ``u`` (``Cu``, ``Du``).

    Attributes
    ----------
    poles : ndarray
        Closed-loop poles (eigenvalues of the whole interconnection: internal stability).
    stable : bool
        Every pole in the open left half-plane.
    g_var, u_var : float
        ``g^2``, ``u^2`` (Eq G3 mean squares; ``inf`` for ``u`` when the controller
        passes white noise straight through; ``nan`` when the loop is unstable).
    loop_gain : control.StateSpace
        The loop transfer function ``L = C A P`` (controller, actuator, plant), whose
        negative feedback closes the loop; its margins are :attr:`margins`.
    """

    A: np.ndarray = field(repr=False)
    B: np.ndarray = field(repr=False)
    Cg: np.ndarray = field(repr=False)
    Dg: np.ndarray = field(repr=False)
    Cu: np.ndarray = field(repr=False)
    Du: np.ndarray = field(repr=False)
    poles: np.ndarray
    stable: bool
    g_var: float
    u_var: float
    loop_gain: control.StateSpace | None = field(default=None, repr=False)

    @property
    def margins(self) -> Margins:
        """Gain and phase margins of the loop (:func:`hoverlib.wiener.margins` of :attr:`loop_gain`)."""
        if self.loop_gain is None:
            raise ValueError("this loop was built without its loop transfer function: close it with loop()")
        return margins(self.loop_gain)

    def _ch(self, C: np.ndarray, D: np.ndarray, j: int) -> control.StateSpace:
        return control.ss(self.A, self.B[:, j : j + 1], C, D[:, j : j + 1])

    g_v = property(lambda self: self._ch(self.Cg, self.Dg, 0), doc="Channel from the sea noise ``v`` to ``g``.")
    g_n = property(lambda self: self._ch(self.Cg, self.Dg, 1), doc="Channel from the measurement noise ``n`` to ``g``.")
    u_v = property(lambda self: self._ch(self.Cu, self.Du, 0), doc="Channel from ``v`` to the control ``u``.")
    u_n = property(lambda self: self._ch(self.Cu, self.Du, 1), doc="Channel from ``n`` to ``u``.")

    def cost(self, lam: float) -> float:
        """``g^2 + lam u^2`` (Eq 8.2); ``u^2`` is not counted when ``lam = 0``."""
        lam = check_lam(lam)
        return self.g_var + (lam * self.u_var if lam > 0 else 0.0)

    def simulate(self, t: np.ndarray, v: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(g, u)`` for the sampled noises ``v``, ``n`` (zero-order hold, zero initial state; :mod:`hoverlib.lti`).

        Raises
        ------
        ValueError
            If the loop is unstable: its response is not a stationary record.
        """
        if not self.stable:
            raise ValueError(f"the loop is unstable (poles {np.round(self.poles[self.poles.real >= 0], 4).tolist()}): "
                             "not simulated")  # fmt: skip
        g = _sim(self.g_v, t, v) + _sim(self.g_n, t, n)
        u = _sim(self.u_v, t, v) + _sim(self.u_n, t, n)
        return g, u

    def sampled_g_var(self, dt: float) -> float:
        """Exact mean square of ``g`` at the samples of a zero-order-hold simulation with step ``dt``.

        Both noises held constant over each step at ``N(0, 1/dt)`` (:func:`hoverlib.wiener.white_noise`):
        the discrete Lyapunov equation of the exact ZOH discretisation. It tends to
        ``g_var`` (the Eq G3 integral) as ``dt -> 0``; the difference is the
        discretisation of the white noise, not of the simulation, which is exact.
        """
        _positive_finite("dt", dt)
        if not self.stable:
            return math.nan
        return _zoh_sampled_var(self.g_v, dt) + _zoh_sampled_var(self.g_n, dt)

    def g_mean_square_sd(self, duration: float) -> float:
        """Standard deviation of the sample mean square of ``g`` over a record of ``duration`` s.

        For a Gaussian stationary record, ``Var = (2/T) integral R(tau)^2 dtau =
        (2/T) (1/2 pi) integral phi^2 dw``; with ``phi = |G_v|^2 + |G_n|^2`` that is
        ``(2/T)(||G_v^2||^2 + 2 ||G_v G_n||^2 + ||G_n^2||^2)`` (H2 norms of products).
        """
        _positive_finite("duration", duration)
        if not self.stable:
            return math.nan
        gv, gn = self.g_v, self.g_n
        s = h2_norm2(gv * gv) + 2 * h2_norm2(gv * gn) + h2_norm2(gn * gn)
        return math.sqrt(2.0 * s / duration)


def _zoh_sampled_var(sys: control.StateSpace, dt: float) -> float:
    """Exact variance of ``sys``'s output at the samples when driven by ZOH-held ``N(0, 1/dt)`` noise."""
    A, B, C, Dm = (np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C, sys.D))
    d = float(Dm.reshape(-1)[0]) if Dm.size else 0.0
    n = A.shape[0]
    if n == 0:
        return d * d / dt
    E = scipy.linalg.expm(np.block([[A, B], [np.zeros((1, n + 1))]]) * dt)
    Ad, Bd = E[:n, :n], E[:n, n:]
    S = scipy.linalg.solve_discrete_lyapunov(Ad, Bd @ Bd.T / dt)
    return float((C @ S @ C.T)[0, 0] + d * d / dt)


def _sim(sys: control.StateSpace, t: np.ndarray, x: np.ndarray) -> np.ndarray:
    if sys.nstates == 0 or np.allclose(sys.C, 0.0):
        return float(np.asarray(sys.D)[0, 0]) * x
    return lti.simulate(sys, t, x)


def _block(sys: object, name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """``(A, B, C, d)`` of a SISO block (a constant is a gain with no states)."""
    if isinstance(sys, control.LTI):
        siso_num_den(sys, name)
        A, B, C, Dm = ss_matrices(sys)
        return A, B, C, float(Dm[0, 0])
    try:
        x = float(sys)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a transfer function or a number, got {sys!r}") from None
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite, got {sys!r}")
    return np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), x


def _ms(A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray) -> float:
    """Mean square of ``C x + D w`` for unit white ``w`` (all inputs): inf with feedthrough."""
    if np.any(D != 0):
        return math.inf
    if A.size == 0:
        return 0.0
    X = scipy.linalg.solve_continuous_lyapunov(A, -B @ B.T)
    return float((C @ X @ C.T)[0, 0])


def loop(P: object, D: object, M: object, C: object, *, actuator: object | None = None) -> Loop:
    """Close the loop of Fig 8.1: ``g = P (A u + D v)``, ``u = -C (g + M n)``, ``A`` the actuator (default 1).

    The disturbance enters at the plant input after the actuator; the measurement noise
    at the controller input. ``C = 0`` (a constant) gives the open loop. ``P``, ``D``
    and ``M`` are validated as for :func:`~hoverlib.wiener.optimal_h` (stable, proper; ``M`` may be a
    constant level); ``C`` and ``actuator`` may be any proper SISO systems.

    Returns
    -------
    Loop
        The closed-loop state model, its poles, stability, the mean squares ``g^2``, ``u^2``
        and the loop transfer function with its gain and phase margins (:attr:`~hoverlib.wiener.Loop.margins`).

    Raises
    ------
    ValueError
        For invalid blocks, or an algebraic loop with ``1 + d_P d_A d_C = 0``.
    """
    _stable_proper(P, "P")
    _stable_proper(D, "D")
    blocks = [_block(P, "P"), _block(D, "D"), _block(noise_block(M), "M"), _block(C, "C"),
              _block(1.0 if actuator is None else actuator, "actuator")]  # fmt: skip
    sizes = [b[0].shape[0] for b in blocks]
    nx = sum(sizes)
    off = np.cumsum([0, *sizes])
    (Ap, Bp, Cp, dp), (Ad, Bd, Cd, dd), (Am, Bm, Cm, dm), (Ac, Bc, Cc, dc), (Aa, Ba, Ca, da) = blocks

    def row(k: int, Cb: np.ndarray) -> np.ndarray:
        r = np.zeros(nx + 2)
        r[off[k] : off[k + 1]] = Cb.reshape(-1)
        return r

    # signals as rows over (x, v, n)
    d_sig = row(1, Cd)
    d_sig[nx] = dd
    yn = row(2, Cm)
    yn[nx + 1] = dm
    kappa = 1.0 + dp * da * dc
    if abs(kappa) < 1e-12:
        raise ValueError("the loop has an ill-posed algebraic loop (1 + d_P d_A d_C = 0)")
    g = (row(0, Cp) + dp * row(4, Ca) + dp * d_sig - dp * da * row(3, Cc) - dp * da * dc * yn) / kappa
    u = -row(3, Cc) - dc * g - dc * yn
    a = row(4, Ca) + da * u
    w = a + d_sig
    e = g + yn
    A = np.zeros((nx, nx))
    B = np.zeros((nx, 2))

    def state(k: int, Ab: np.ndarray, Bb: np.ndarray, inp: np.ndarray | None, ext: int | None = None) -> None:
        sl = slice(off[k], off[k + 1])
        if sizes[k] == 0:
            return
        A[sl, sl] += Ab
        if inp is not None:
            A[sl, :] += Bb @ inp[None, :nx]
            B[sl, :] += Bb @ inp[None, nx:]
        if ext is not None:
            B[sl, ext : ext + 1] += Bb

    state(0, Ap, Bp, w)
    state(1, Ad, Bd, None, ext=0)
    state(2, Am, Bm, None, ext=1)
    state(3, Ac, Bc, e)
    state(4, Aa, Ba, u)
    poles = np.linalg.eigvals(A) if nx else np.array([])
    stable = bool(np.all(poles.real < 0))
    Cg, Dg = g[None, :nx], g[None, nx:]
    Cu, Du = u[None, :nx], u[None, nx:]
    if stable:
        g_var, u_var = _ms(A, B, Cg, Dg), _ms(A, B, Cu, Du)
    else:
        g_var = u_var = math.nan
    L = _as_ss(C) * _as_ss(1.0 if actuator is None else actuator) * _as_ss(P)
    return Loop(A=A, B=B, Cg=Cg, Dg=Dg, Cu=Cu, Du=Du, poles=poles, stable=stable, g_var=g_var, u_var=u_var,
                loop_gain=L)  # fmt: skip


def _as_ss(sys: object) -> control.StateSpace:
    """A block (a system or a constant gain) as a state model, in the modal form of :func:`realise`."""
    if isinstance(sys, control.LTI):
        return realise(sys)
    return control.ss(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), [[float(sys)]])


class ClosedLoopResult:
    """What a design knows of its closed loop: the loop of its blocks ``P``, ``D``, ``M`` closed by its ``C``.

    For a result (a dataclass) with the attributes ``P``, ``D``, ``M``, ``C`` and
    ``actuator``: :attr:`loop` (:func:`loop`, the actuator between controller and plant),
    its :attr:`poles`, :attr:`stable`, :attr:`margins`, and :meth:`plot`, the Bode plot of
    the loop transfer function with its margins.
    """

    @functools.cached_property
    def loop(self) -> Loop:
        """The loop closed by ``C`` (:func:`hoverlib.wiener.loop`), with the actuator if one was given."""
        if self.C is None:  # type: ignore[attr-defined]
            raise ValueError(f"the optimum at lam = {self.lam:g} has no proper controller C: there is no loop "  # type: ignore[attr-defined]
                             "to close")  # fmt: skip
        if self.P is None:  # type: ignore[attr-defined]
            raise ValueError("this result was made without its blocks P, D, M: build it with design() or lqg_design()")
        return loop(self.P, self.D, self.M, self.C, actuator=self.actuator)  # type: ignore[attr-defined]

    @property
    def poles(self) -> np.ndarray:
        """Poles of the closed loop (:attr:`loop`)."""
        return self.loop.poles

    @property
    def stable(self) -> bool:
        """Whether the closed loop (:attr:`loop`) is internally stable."""
        return self.loop.stable

    @property
    def margins(self) -> Margins:
        """Gain and phase margins of the loop ``C A P`` (:class:`~hoverlib.wiener.Margins`)."""
        return self.loop.margins

    def plot(self, axes=None):
        """Bode plot of the loop transfer function with its margins (:meth:`~hoverlib.wiener.Margins.plot`)."""
        return self.margins.plot(axes)
