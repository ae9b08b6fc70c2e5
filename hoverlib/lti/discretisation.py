"""The exact sampled response of a continuous model under a zero- or first-order hold input.

A route the thesis (Appendix D) did not have: the model is discretised exactly for an
input held constant (``"zoh"``) or linear (``"foh"``, the assumption of
:func:`control.forced_response`) between samples, pole by pole from its partial
fractions (:mod:`hoverlib.lti.fractions`), never from an expanded polynomial in ``z``.
:class:`~hoverlib.lti.Discretisation` is one model for many records sampled at one ``dt``;
:class:`~hoverlib.lti.SampledInput` is one record, checked once, for the responses of many models
(what an identification cost evaluated thousands of times needs).
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.signal

from hoverlib.lti.checks import check_finite_output, check_hold, check_t, check_u
from hoverlib.lti.factors import REAL_RTOL, check_zpk, zpk_data
from hoverlib.lti.fractions import CLUSTER_TOL, PartialFractions, partial_fractions_zpk

__all__ = ["Discretisation", "discretise", "discretise_zpk", "SampledInput", "sampled_response"]


_PHI_SMALL = 0.2
_PHI_TERMS = 14
#: Taylor coefficients ``(1/(n+1)!, 1/(n+2)!)``, highest power first (for Horner's rule).
_PHI_COEF = [(1.0 / math.factorial(n + 1), 1.0 / math.factorial(n + 2)) for n in range(_PHI_TERMS, -1, -1)]


def _phi(x: complex) -> tuple[complex, complex, complex]:
    """``(e^x, phi_1(x), phi_2(x))`` with ``phi_j(x) = sum_k x^k / (k + j)!``, for one number.

    ``phi_1 = (e^x - 1)/x``, ``phi_2 = (e^x - 1 - x)/x^2``: Taylor series for
    ``|x| < 0.2`` (no cancellation), closed form otherwise.
    """
    try:
        e = cmath.exp(x)
    except OverflowError:
        e = complex(math.inf, 0.0)
    if abs(x) >= _PHI_SMALL:
        return e, (e - 1.0) / x, (e - 1.0 - x) / (x * x)
    h1, h2 = 0j, 0j
    for c1, c2 in _PHI_COEF:
        h1, h2 = h1 * x + c1, h2 * x + c2
    return e, h1, h2


#: Below this ``|Im exp(p dt)|`` a complex pair is run as a complex first-order
#: recursion rather than a real second-order section (whose pole sensitivity
#: grows as ``1/Im exp(p dt)``).
_PAIR_SECTION_MIN_IMAG = 1e-3


@dataclass(frozen=True)
class Discretisation:
    """Exact sampled model of a continuous one, for a zero- or first-order hold input.

    Built by :func:`~hoverlib.lti.discretise` / :func:`~hoverlib.lti.discretise_zpk`; call it on a 1-D input
    array sampled every ``dt`` seconds (zero initial state at the first sample)
    to get the output at the same samples. Each simple pole is one first-order
    recursion ``v[k+1] = Phi v[k] + b1 u[k+1] + b0 u[k]`` with ``Phi = exp(p dt)``;
    a complex pair is run as one real second-order section (or, when
    oversampled, as a complex first-order recursion), a block of clustered or
    repeated poles as its exact sampled state-space model brought to triangular
    (Schur) form and run as a chain of first-order recursions, all by
    :func:`scipy.signal.lfilter`, and the outputs are added (parallel form). No
    polynomial in ``z`` of the whole model is ever formed, so the result is as
    accurate as the partial fractions.

    Holds: ``"zoh"`` (input constant from one sample to the next: ``b1 = 0``,
    ``b0 = r dt phi_1(p dt)``) and ``"foh"`` (input linear between samples:
    ``b1 = r dt phi_2(p dt)``, ``b0 = r dt (phi_1 - phi_2)``), the latter the
    assumption of :func:`control.forced_response`; ``r`` is the residue and
    ``phi_1(x) = (e^x - 1)/x``, ``phi_2(x) = (e^x - 1 - x)/x^2``.

    Attributes
    ----------
    dt : float
        Sample interval (s).
    hold : str
        ``"zoh"`` or ``"foh"``.
    sections : tuple
        ``(b, a, zi0)`` per simple pole or pair: ``lfilter(b, a, u, zi=zi0 * u[0])``
        is its zero-state output (real, or complex whose real part counts twice).
    chains : tuple
        ``(T, g1, g0, c, weight)`` per block: upper-triangular ``T`` of the sampled
        block, input vectors, output vector and 1 or 2 (a pair).
    direct : float
        ``d'`` of Eq D.1.
    poles : ndarray
        Poles of the model (for error messages).
    """

    dt: float
    hold: str
    sections: tuple
    chains: tuple
    direct: float
    poles: np.ndarray

    def __call__(self, u: object) -> np.ndarray:
        """Output samples for the input samples ``u`` (1-D, finite)."""
        u = np.asarray(u, dtype=float)
        if u.ndim != 1 or u.size == 0:
            raise ValueError(f"u must be a non-empty 1-D array, got shape {u.shape}")
        if not np.all(np.isfinite(u)):
            raise ValueError("u contains NaN or inf")
        return check_finite_output(self.run(u), self.poles)

    def run(self, u: np.ndarray) -> np.ndarray:
        """The output for the input samples ``u``, as a call does, unchecked (a non-finite output is returned)."""
        y = self.direct * u
        u0 = u[0]
        lfilter = scipy.signal.lfilter
        with np.errstate(over="ignore", invalid="ignore"):
            for b, a, zi0 in self.sections:
                if self.hold == "zoh":  # b[0] = 0 and zi0 = 0: no initial state to set
                    v = lfilter(b, a, u)
                else:
                    v, _ = lfilter(b, a, u, zi=zi0 * u0)
                y = y + (2.0 * v.real if np.iscomplexobj(v) else v)
            for T, g1, g0, c, weight in self.chains:
                m = T.shape[0]
                xs: list[np.ndarray | None] = [None] * m
                for j in range(m - 1, -1, -1):  # T upper triangular: last state first
                    f = g1[j] * u[1:] + g0[j] * u[:-1]
                    for i in range(j + 1, m):
                        f = f + T[j, i] * xs[i][:-1]
                    x = np.empty(u.size, complex)
                    x[0] = 0.0
                    x[1:] = lfilter([1.0], [1.0, -T[j, j]], f)
                    xs[j] = x
                y = y + weight * (c @ np.asarray(xs)).real
        return y


def _sections(pf: PartialFractions, dt: float, hold: str) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """lfilter sections of the simple blocks of ``pf``."""
    out = []
    for blk in pf.blocks:
        if blk.multiplicity != 1:
            continue
        p = blk.centre if blk.pair else complex(blk.centre.real, 0.0)
        r = complex(blk.numerator[0])
        ph, phi1, phi2 = _phi(p * dt)
        if hold == "zoh":
            c1, c0 = 0j, r * phi1 * dt
        else:
            c1, c0 = r * phi2 * dt, r * (phi1 - phi2) * dt
        if not blk.pair:
            out.append((np.array([c1.real, c0.real]), np.array([1.0, -ph.real]), np.array([-c1.real])))
        elif abs(ph.imag) >= _PAIR_SECTION_MIN_IMAG:
            # 2 Re[(b1 + b0 q) / (1 - Phi q)], q = z^-1, as one real second-order section
            pc = ph.conjugate()
            b = np.array([2 * c1.real, 2 * c0.real - 2 * (c1 * pc).real, -2 * (c0 * pc).real])
            a = np.array([1.0, -2 * ph.real, abs(ph) ** 2])
            out.append((b, a, np.array([-b[0], 2 * (c1 * pc).real])))
        else:
            out.append((np.array([c1, c0]), np.array([1.0, -ph]), np.array([-c1])))
    return out


def _chains(pf: PartialFractions, dt: float, hold: str) -> list[tuple]:
    """Triangular sampled models of the blocks of ``pf`` with more than one pole."""
    out = []
    for blk in pf.blocks:
        m = blk.multiplicity
        if m == 1:
            continue
        A, B, C = blk.state_space()
        nb = float(np.max(np.abs(B))) or 1.0  # B scaled to unit size: expm's error is relative to ||M||
        M = np.zeros((m + 2, m + 2), complex)
        M[:m, :m] = A * dt
        M[:m, m] = B * (dt / nb)
        M[m, m + 1] = 1.0
        E = scipy.linalg.expm(M)
        Phi, g_tot, g1 = E[:m, :m], E[:m, m] * nb, E[:m, m + 1] * nb
        if hold == "zoh":
            g1, g0 = np.zeros(m, complex), g_tot
        else:
            g0 = g_tot - g1
        T, Z = scipy.linalg.schur(Phi, output="complex")
        Zh = Z.conj().T
        out.append((T, Zh @ g1, Zh @ g0, C @ Z, 2.0 if blk.pair else 1.0))
    return out


def _discretise_pf(pf: PartialFractions, dt: float, hold: str, poles: np.ndarray) -> Discretisation:
    hold = check_hold(hold)
    if not (math.isfinite(dt) and dt > 0):
        raise ValueError(f"dt must be a positive finite sample interval, got {dt}")
    with np.errstate(over="ignore", invalid="ignore"):
        return Discretisation(
            dt=float(dt),
            hold=hold,
            sections=tuple(_sections(pf, dt, hold)),
            chains=tuple(_chains(pf, dt, hold)),
            direct=pf.direct,
            poles=poles,
        )


def discretise_zpk(z: object, p: object, k: float, dt: float, hold: str = "zoh") -> Discretisation:
    """Exact sampled form of ``k prod(s - z) / prod(s - p)`` (see :class:`~hoverlib.lti.Discretisation`)."""
    z, p, k = check_zpk(z, p, k)
    return _discretise_pf(partial_fractions_zpk(z, p, k), float(dt), hold, p)


def discretise(sys: object, dt: float, hold: str = "zoh") -> Discretisation:
    """Exact sampled form of ``sys`` for a ``hold`` = "zoh" or "foh" input sampled every ``dt``."""
    return discretise_zpk(*zpk_data(sys), dt, hold)


# --------------------------------------------------------------------------- the fast path


class SampledInput:
    """An input record checked once, for the responses of many models: the identification fast path.

    ``SampledInput(t, u, hold)`` validates the uniform times ``t``, the input ``u`` and
    the ``hold`` once; :meth:`response` then gives the exact zero-state response of a
    model ``(z, p, k)`` to that input with no further checks, which is what a cost
    function evaluated thousands of times needs. It computes the same numbers as
    :func:`~hoverlib.lti.simulate_zpk` (the same partial fractions and discretisation).

    Parameters
    ----------
    t : array_like
        Uniform sample times (s).
    u : array_like
        Input samples.
    hold : {"zoh", "foh"}
        The input between samples.

    Examples
    --------
    >>> import numpy as np
    >>> from hoverlib import lti
    >>> rec = lti.SampledInput(np.arange(5) * 0.1, np.ones(5))
    >>> y = rec.response([], [-1.0], 1.0)  # 1/(s+1), unit step
    >>> bool(np.allclose(y, 1 - np.exp(-np.arange(5) * 0.1)))
    True
    """

    def __init__(self, t: object, u: object, hold: str = "zoh") -> None:
        self.hold = check_hold(hold)
        self.t, self.dt = check_t(t, uniform=True, method="exact")
        self.u = check_u(u, self.t)

    def response(self, z: object, p: object, k: float) -> np.ndarray:
        """Response to the record of ``k prod(s - z)/prod(s - p)`` (conjugate-symmetric, proper; unchecked).

        Returns a non-finite array (never raises) for a model whose response overflows or
        whose zeros and poles are not finite, so a search can penalise it.
        """
        zl = np.asarray(z, dtype=complex).ravel().tolist()
        pl = np.asarray(p, dtype=complex).ravel().tolist()
        k = float(k)
        if not (math.isfinite(k) and all(cmath.isfinite(v) for v in zl + pl)):
            return np.full(self.u.size, np.nan)
        if not pl:
            return k * self.u
        with np.errstate(all="ignore"):
            return sampled_response(zl, pl, k, self.dt, self.hold, self.u)

    def filtered(self, p: object, powers: Sequence[int]) -> np.ndarray:
        """``s^k / prod(s - p_i)`` applied to the record for each ``k`` in ``powers`` (``0 <= k <= len(p)``).

        The state-variable filters of a continuous-time equation-error estimate (the start
        estimate of :mod:`hoverlib.ident.start_estimate`). With distinct poles the modal states
        ``1/(s - p_i)`` are run once and combined for every ``k``; otherwise each filter is
        one :meth:`response`. Rows in the order of ``powers``.
        """
        pl = np.asarray(p, dtype=complex).ravel().tolist()
        n = len(pl)
        out = np.empty((len(powers), self.u.size))
        simple = _simple_poles(pl) if pl else []
        with np.errstate(all="ignore"):
            if simple is None:
                for row, k in enumerate(powers):
                    out[row] = self.response([0.0] * int(k), pl, 1.0)
                return out
            dt, u, zoh = self.dt, self.u, self.hold == "zoh"
            states = []
            for c, _pair, _i in simple:
                ph, phi1, phi2 = _phi(c * dt)
                if zoh:
                    x = scipy.signal.lfilter([0.0, phi1 * dt], [1.0, -ph], u)
                else:
                    b = [phi2 * dt, (phi1 - phi2) * dt]
                    x = scipy.signal.lfilter(b, [1.0, -ph], u, zi=np.array([-b[0] * u[0]]))[0]
                states.append(x)
            for row, k in enumerate(powers):
                y = u.copy() if k == n else np.zeros(u.size)
                for (c, pair, i), x in zip(simple, states, strict=True):
                    r = c**k
                    for j, pj in enumerate(pl):
                        if j != i:
                            r /= c - pj
                    y += 2.0 * (r * x).real if pair else (r * x).real
                out[row] = y
        return out


def sampled_response(zl: list, pl: list, k: float, dt: float, hold: str, u: np.ndarray) -> np.ndarray:
    """Exact sampled response of ``k prod(s - z)/prod(s - p)`` (Python lists of complex); no checks."""
    simple = _simple_poles(pl) if pl else []
    if simple is None:  # a cluster: the general blocks of the partial fractions
        pz = np.array(pl, dtype=complex)
        pf = partial_fractions_zpk(np.array(zl, dtype=complex), pz, k)
        return _discretise_pf(pf, dt, hold, pz).run(u)
    zoh = hold == "zoh"
    lfilter = scipy.signal.lfilter
    y = k * u if len(zl) == len(pl) else np.zeros(u.size)
    for c, pair, i in simple:  # Eq D.16 residues, one recursion per pole or pair
        r = k
        for zj in zl:
            r *= c - zj
        for j, pj in enumerate(pl):
            if j != i:
                r /= c - pj
        ph, phi1, phi2 = _phi(c * dt)
        if zoh:
            c1, c0 = 0j, r * phi1 * dt
        else:
            c1, c0 = r * phi2 * dt, r * (phi1 - phi2) * dt
        if not pair:
            b, a, zi = [c1.real, c0.real], [1.0, -ph.real], [-c1.real]
        elif abs(ph.imag) >= _PAIR_SECTION_MIN_IMAG:
            # 2 Re[(b1 + b0 q) / (1 - Phi q)], q = z^-1, as one real second-order section
            pc = ph.conjugate()
            b = [2 * c1.real, 2 * c0.real - 2 * (c1 * pc).real, -2 * (c0 * pc).real]
            a = [1.0, -2 * ph.real, abs(ph) ** 2]
            zi = [-b[0], 2 * (c1 * pc).real]
        else:
            b, a, zi = [c1, c0], [1.0, -ph], [-c1]
        v = lfilter(b, a, u) if zoh else lfilter(b, a, u, zi=np.array(zi) * u[0])[0]
        y = y + (2.0 * v.real if np.iscomplexobj(v) else v)
    return y


def _simple_poles(pl: list) -> list[tuple[complex, bool, int]] | None:
    """``[(pole, pair, index in pl)]`` of the real and upper-half-plane poles when no two poles form a block, else None.

    The rule of :func:`hoverlib.lti.fractions.clusters`, on Python numbers (a handful of poles).
    """
    mags = [abs(v) for v in pl]
    floor = 1e-8 * max(mags)
    mags = [max(m, floor) for m in mags]
    n = len(pl)
    for i in range(n):
        for j in range(i):
            if abs(pl[i] - pl[j]) <= CLUSTER_TOL * max(mags[i], mags[j]):
                return None
    out = []
    for i, (v, m) in enumerate(zip(pl, mags, strict=True)):
        if abs(v.imag) <= REAL_RTOL * m:
            out.append((complex(v.real, 0.0), False, i))
        elif v.imag > 0:
            out.append((v, True, i))
    return out
