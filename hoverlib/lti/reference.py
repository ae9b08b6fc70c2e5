"""Reference responses in extended precision: the yardstick of :mod:`hoverlib.lti`.

Two references, each independent of every double-precision route of ``lti``:

* :func:`~hoverlib.lti.reference.extended_precision_response`: the inverse Laplace transform (Eqs D.16-D.17)
  of a model given by its linear and quadratic factors (the form in which the thesis
  writes Eqs 7.1-7.3), in 80-bit ``numpy.longdouble``. Distinct poles only.
* :func:`~hoverlib.lti.reference.mp_response`: the exact response of a model given by its *expanded*
  coefficients (which may have repeated or clustered roots), by the matrix
  exponential of its companion realisation in :mod:`mpmath` at 32 significant
  digits. For an input held between samples (zero- or first-order hold), the
  exact discretisation over one sample is computed once and the state is stepped
  sample by sample, all in that precision.

The coefficients are taken as exactly the binary numbers given: a polynomial
expanded in double precision from an exactly repeated root has slightly split
roots, and the reference is the response of *that* polynomial, not of the
intended one (the two agree to about the rounding of the coefficients, because
a response depends smoothly on the coefficients even where the roots do not).
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from fractions import Fraction

import mpmath
import numpy as np

__all__ = ["extended_precision_response", "mp_response"]

#: Working precision (significant decimal digits) of :func:`~hoverlib.lti.reference.mp_response`.
MP_DIGITS = 32
#: Fractional bits of the fixed-point state of :func:`~hoverlib.lti.reference.mp_response`.
FIX_BITS = 240


def _roots_extended(factors: Sequence[Sequence[float]]) -> np.ndarray:
    """Roots of monic linear/quadratic factors, in 80-bit extended precision."""
    out = []
    for f in factors:
        f = [np.longdouble(repr(float(c))) for c in f]
        if len(f) == 2:
            out.append(np.clongdouble(-f[1] / f[0]))
        elif len(f) == 3:
            a, b, c = f
            disc = b * b - 4 * a * c
            if disc < 0:
                re, im = -b / (2 * a), np.sqrt(-disc) / (2 * a)
                out += [np.clongdouble(complex(0, 1)) * im + re, re - np.clongdouble(1j) * im]
            else:
                q = -(b + np.copysign(np.sqrt(disc), b)) / 2
                out += [np.clongdouble(q / a), np.clongdouble(c / q)]
        else:
            raise ValueError(f"factor {f} is not linear or quadratic")
    return np.asarray(out, dtype=np.clongdouble)


def extended_precision_response(
    num_factors: Sequence[Sequence[float]],
    den_factors: Sequence[Sequence[float]],
    t: object,
    input: str = "step",
) -> np.ndarray:
    """Step or impulse response of a model given by its factors, by ILT in 80-bit extended precision.

    Poles by the quadratic formula on the linear/quadratic factors, residues
    by Eq D.16 and the sum of Eq D.17, all in ``numpy.longdouble`` (64-bit mantissa,
    eps = 1.1e-19). Distinct poles and strictly proper models only; the gain is 1
    (the product of the monic factors, as the thesis writes Eqs 7.1-7.3).
    """
    if input not in ("step", "impulse"):
        raise ValueError(f"input must be 'step' or 'impulse', got {input!r}")
    z = _roots_extended(num_factors)
    p = _roots_extended(den_factors)
    if z.size >= p.size:
        raise ValueError("extended_precision_response needs a strictly proper model")
    t = np.asarray(t, dtype=float).astype(np.longdouble)
    y = np.zeros(t.shape, dtype=np.longdouble)
    if input == "step":
        y += (np.prod(-z) / np.prod(-p)).real
    for i, pi in enumerate(p):
        res = np.prod(pi - z) / np.prod(pi - np.delete(p, i))
        if input == "step":
            res = res / pi
        y += (res * np.exp(pi * t)).real
    return y.astype(float)


def _mp_realisation(num: np.ndarray, den: np.ndarray, scale: int):
    """Controllable companion form of ``num/den`` with time scaled by ``2**scale``, in mpmath."""
    n = den.size - 1
    lead = mpmath.mpf(float(den[0]))
    sig = mpmath.mpf(2) ** scale  # s = sig s': exact
    a = [mpmath.mpf(float(c)) / lead / sig ** (k + 1) for k, c in enumerate(den[1:])]  # a_1..a_n
    b = [mpmath.mpf(0)] * (n + 1 - num.size) + [mpmath.mpf(float(c)) / lead for c in num]
    b = [c / sig**k for k, c in enumerate(b)]  # numerator in s' (times sig^-n overall, below)
    d = b[0]
    beta = [b[k + 1] - d * a[k] for k in range(n)]  # strictly proper part, beta_1..beta_n
    A = mpmath.zeros(n, n)
    for i in range(n - 1):
        A[i, i + 1] = 1
    for k in range(n):
        A[n - 1, k] = -a[n - 1 - k]
    B = mpmath.zeros(n, 1)
    B[n - 1] = 1
    C = mpmath.zeros(1, n)
    for k in range(n):
        C[0, k] = beta[n - 1 - k]
    return A, B, C, d


def mp_response(
    num: Sequence[float],
    den: Sequence[float],
    dt: float,
    n: int,
    input: str = "step",
    u: Sequence[float] | None = None,
    hold: str = "zoh",
) -> np.ndarray:
    """Exact response of ``num(s)/den(s)`` at ``t = k dt``, ``k = 0..n-1``, to 32 digits.

    Parameters
    ----------
    num, den : sequence of float
        Expanded coefficients, descending powers of ``s`` (proper, ``den[0] != 0``),
        taken as the exact binary numbers given.
    dt : float
        Sample interval (s).
    n : int
        Number of samples.
    input : {"step", "impulse", "sampled"}
        A unit step at ``t = 0`` (the right limit ``y(0+)`` at ``t = 0``), a unit impulse
        (without the ``d' delta(t)`` of a biproper model), or the sampled input ``u``
        held by ``hold``.
    u : sequence of float, optional
        Input samples for ``input="sampled"`` (length ``n``).
    hold : {"zoh", "foh"}
        The input between samples (``input="sampled"``).

    Returns
    -------
    numpy.ndarray
        ``y(k dt)`` rounded to double precision.
    """
    num = np.trim_zeros(np.atleast_1d(np.asarray(num, dtype=float)), "f")
    den = np.trim_zeros(np.atleast_1d(np.asarray(den, dtype=float)), "f")
    if den.size < 2 or num.size > den.size:
        raise ValueError("mp_response needs a proper model of order at least 1")
    if input not in ("step", "impulse", "sampled"):
        raise ValueError(f"input must be 'step', 'impulse' or 'sampled', got {input!r}")
    if input == "sampled":
        if u is None or len(u) != n:
            raise ValueError("input='sampled' needs u with n samples")
        if hold not in ("zoh", "foh"):
            raise ValueError(f"hold must be 'zoh' or 'foh', got {hold!r}")
    E, B, C, d, scale = _mp_sampled(tuple(num.tolist()), tuple(den.tolist()), float(dt))
    m = den.size - 1
    with mpmath.workdps(MP_DIGITS):
        # Step the state in fixed point on Python integers (2**-FIX_BITS absolute resolution,
        # exact integer products): as accurate as the 32-digit matrix exponential, and
        # two orders of magnitude faster than stepping mpmath numbers.
        one = 1 << FIX_BITS

        def fix(v) -> int:
            return int(mpmath.nint(v * one))

        Phi = [[fix(E[i, j]) for j in range(m)] for i in range(m)]
        g_tot = [fix(E[i, m]) for i in range(m)]
        g1 = [fix(E[i, m + 1]) for i in range(m)]
        c = [fix(C[0, j]) for j in range(m)]
        dd = fix(d)
        impulse0 = [fix(B[i] * mpmath.mpf(2) ** scale) for i in range(m)]  # delta(t) = 2^scale delta(t')
    out = []
    if input == "impulse":
        x = impulse0
        for _ in range(n):
            out.append(sum(a * b for a, b in zip(c, x, strict=True)) / (one * one))
            x = [sum(a * b for a, b in zip(row, x, strict=True)) >> FIX_BITS for row in Phi]
        return np.array(out, dtype=float)
    uu = [one] * n if input == "step" else [int(Fraction(float(v)) * one) for v in u]
    foh = input == "sampled" and hold == "foh"
    x = [0] * m
    for k in range(n):
        out.append((sum(a * b for a, b in zip(c, x, strict=True)) + dd * uu[k]) / (one * one))
        if k + 1 < n:
            du = uu[k + 1] - uu[k] if foh else 0
            x = [
                (sum(a * b for a, b in zip(Phi[i], x, strict=True)) + g_tot[i] * uu[k] + g1[i] * du) >> FIX_BITS
                for i in range(m)
            ]
    y = np.array(out, dtype=float)
    if input == "step":
        y[0] = dd / one  # right limit y(0+) = d'
    return y


@functools.lru_cache(maxsize=64)
def _mp_sampled(num: tuple, den: tuple, dt: float):
    """Exact one-sample discretisation of ``num/den`` (augmented matrix exponential), in mpmath."""
    num_a, den_a = np.array(num), np.array(den)
    with mpmath.workdps(MP_DIGITS):
        order = den_a.size - 1
        # time scale: a power of two near the geometric mean of the root magnitudes
        mean_mag = abs(float(den_a[-1] / den_a[0])) ** (1.0 / order) if den_a[-1] != 0 else 1.0
        scale = round(np.log2(mean_mag)) if mean_mag > 0 else 0
        A, B, C, d = _mp_realisation(num_a, den_a, scale)
        h = mpmath.mpf(float(dt)) * mpmath.mpf(2) ** scale  # the sample interval in scaled time
        m = order
        M = mpmath.zeros(m + 2, m + 2)
        for i in range(m):
            for j in range(m):
                M[i, j] = A[i, j] * h
            M[i, m] = B[i] * h
        M[m, m + 1] = 1
        E = mpmath.expm(M)
    return E, B, C, d, scale
