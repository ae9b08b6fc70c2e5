"""The factored form of a transfer function: zeros, poles and gain, as the thesis prints Eqs 7.1-7.3.

The thesis prints its identified models as products of linear factors ``(s + a)``
and quadratics ``(s^2 + b s + c)`` (Eqs 7.1-7.3, 7.10-7.12). This module holds
that form once:

* :func:`~hoverlib.lti.factors.split_conjugates`, the one rule that sorts a conjugate-symmetric set of
  roots into real roots and upper-half-plane roots (used by :mod:`hoverlib.lti`,
  and the parametrisations alike);
* :class:`~hoverlib.lti.factors.ZPK`, zeros, poles and gain of ``k prod(s - z) / prod(s - p)``: what a
  fit returns as ``FitResult.zpk`` (python-control 0.10 has no zpk type, so
  ``.sys`` stays a ``TransferFunction``), from which the factors are read, never from
  expanded coefficients;
* :class:`~hoverlib.lti.factors.Printed`, the factors ``(s + a)`` and ``(s^2 + b s + c)``, the form in which
  the thesis writes its models.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np

__all__ = [
    "REAL_RTOL",
    "split_conjugates",
    "quadratic_of",
    "roots",
    "siso_coefficients",
    "siso_polys",
    "zpk_data",
    "check_zpk",
    "ZPK",
    "Printed",
    "pole_error",
]

#: A root ``r`` is real when ``|Im r| <= REAL_RTOL |r|``; a complex root's partner must
#: match its conjugate to ``1e3 REAL_RTOL |r|``.
REAL_RTOL = 1e-9


def split_conjugates(roots: object, *, what: str = "roots") -> tuple[np.ndarray, np.ndarray]:
    """Real roots and upper-half-plane roots of a conjugate-symmetric set.

    Parameters
    ----------
    roots : array_like of complex
        Zeros or poles of a real-coefficient model.
    what : str
        Name used in the error message.

    Returns
    -------
    real : numpy.ndarray of float
        The real roots (``|Im r| <= REAL_RTOL |r|``), in the order given.
    upper : numpy.ndarray of complex
        One root of each complex pair, the one with positive imaginary part.

    Raises
    ------
    ValueError
        If a complex root has no conjugate partner.

    Examples
    --------
    >>> real, upper = split_conjugates([-1.0, -2 + 3j, -2 - 3j])
    >>> real.tolist(), upper.tolist()
    ([-1.0], [(-2+3j)])
    """
    r = np.asarray(roots, dtype=complex).ravel()
    if not np.all(np.isfinite(r)):
        raise ValueError(f"{what} contain NaN or inf: {r}")
    vals = r.tolist()
    isreal = [abs(v.imag) <= REAL_RTOL * abs(v) for v in vals]
    upper = [v for v, re in zip(vals, isreal, strict=True) if not re and v.imag > 0]
    lower = [v for v, re in zip(vals, isreal, strict=True) if not re and v.imag < 0]
    for v in upper:
        d = [abs(w - v.conjugate()) for w in lower]
        if not d or min(d) > 1e3 * REAL_RTOL * max(abs(v), 1e-300):
            raise ValueError(f"{what} must be real or complex-conjugate pairs; {v} has no partner")
        lower.pop(d.index(min(d)))
    if lower:
        raise ValueError(f"{what} must be real or complex-conjugate pairs; {lower[0]} has no partner")
    real = np.array([v.real for v, re in zip(vals, isreal, strict=True) if re], dtype=float)
    return real, np.array(upper, dtype=complex)


def roots(coeffs: object) -> np.ndarray:
    """Roots of a polynomial (descending powers), by :func:`numpy.roots` after scaling ``s`` by a power of two.

    The scale brings the geometric mean of the root magnitudes near 1, so that coefficients
    spanning many decades (Eq 7.1: 1 to 1.25e13) do not lose digits in the companion
    eigenvalue problem; a power of two makes the scaling exact.
    """
    c = np.trim_zeros(np.atleast_1d(np.asarray(coeffs, dtype=float)), "f")
    if c.size <= 1:
        return np.zeros(0, complex)
    n_zero = c.size - np.trim_zeros(c, "b").size
    c = np.trim_zeros(c, "b")
    n = c.size - 1
    out = [np.zeros(n_zero, complex)]
    if n > 0:
        mean = abs(c[-1] / c[0]) ** (1.0 / n)
        e = int(round(math.log2(mean))) if mean > 0 else 0
        sc = c / c[0] * np.ldexp(1.0, -e) ** np.arange(n + 1)
        out.insert(0, np.roots(sc).astype(complex) * math.ldexp(1.0, e))
    return np.concatenate(out)


def siso_polys(
    sys: object, name: str = "sys", *, proper: bool = True, nonzero: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    """Numerator and denominator of a continuous-time SISO model, leading zeros stripped.

    The one validation of a SISO model in the library (``name`` is the argument's name in
    the messages). ``proper=False`` admits an improper model (a controller being
    checked for properness); ``nonzero=True`` rejects an identically zero numerator.

    Raises ``ValueError`` naming the problem for anything else (not a python-control
    system, MIMO, discrete-time, NaN or inf coefficients, a zero denominator, a
    non-proper model when ``proper``).
    """
    if not isinstance(sys, (control.TransferFunction, control.StateSpace)):
        raise ValueError(f"{name} must be a control.TransferFunction or control.StateSpace, got {type(sys).__name__}")
    if sys.ninputs != 1 or sys.noutputs != 1:
        raise ValueError(
            f"{name} must be SISO (one input, one output); it has {sys.ninputs} inputs and "
            f"{sys.noutputs} outputs: pass one channel, e.g. {name}[0, 0]"
        )
    if control.isdtime(sys, strict=True):
        raise ValueError(f"{name} must be continuous-time; it is discrete-time with dt={sys.dt}")
    if isinstance(sys, control.StateSpace):
        for m in "ABCD":
            if not np.all(np.isfinite(getattr(sys, m))):
                raise ValueError(f"{name}.{m} contains NaN or inf")
        sys = control.ss2tf(sys)
    num = np.atleast_1d(np.asarray(sys.num[0][0], dtype=float))
    den = np.atleast_1d(np.asarray(sys.den[0][0], dtype=float))
    if not (np.all(np.isfinite(num)) and np.all(np.isfinite(den))):
        raise ValueError(f"{name} has NaN or inf coefficients: num={num}, den={den}")
    den = np.trim_zeros(den, "f")
    if den.size == 0:
        raise ValueError(f"{name} has a zero denominator")
    num = np.trim_zeros(num, "f")
    if num.size == 0:
        if nonzero:
            raise ValueError(f"{name} is identically zero")
        num = np.zeros(1)
    if proper and num.size > den.size:
        raise ValueError(
            f"{name} is not proper: numerator degree {num.size - 1} exceeds denominator degree "
            f"{den.size - 1}; only strictly proper or biproper models (Eq D.1) have a response "
            "to a bounded input"
        )
    return num, den


def siso_coefficients(sys: object) -> tuple[np.ndarray, np.ndarray]:
    """Numerator and denominator of a continuous-time, proper SISO model (:func:`~hoverlib.lti.factors.siso_polys`)."""
    return siso_polys(sys)


def zpk_data(sys: object) -> tuple[np.ndarray, np.ndarray, float]:
    """Zeros, poles and gain of a SISO continuous-time model: ``G(s) = k prod(s - z) / prod(s - p)``.

    Roots by :func:`~hoverlib.lti.factors.roots`. Raises ``ValueError`` for a MIMO, discrete-time or non-proper model.
    """
    num, den = siso_coefficients(sys)
    if not np.any(num):
        return np.zeros(0, complex), roots(den), 0.0
    return roots(num), roots(den), float(num[0] / den[0])


def check_zpk(z: object, p: object, k: object) -> tuple[np.ndarray, np.ndarray, float]:
    """Validated ``(zeros, poles, gain)``: finite, conjugate-symmetric, proper; a zero gain drops the zeros."""
    z = np.asarray(z, dtype=complex).ravel()
    p = np.asarray(p, dtype=complex).ravel()
    try:
        k = float(k)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"gain k must be a real number, got {k!r}") from exc
    split_conjugates(z, what="zeros")
    split_conjugates(p, what="poles")
    if not math.isfinite(k):
        raise ValueError(f"gain k is not finite: {k}")
    if z.size > p.size:
        raise ValueError(
            f"model is not proper: {z.size} zeros but {p.size} poles; only strictly proper or "
            "biproper models (Eq D.1) are supported"
        )
    if k == 0:
        z = z[:0]
    return z, p, k


def quadratic_of(a: complex, b: complex | None = None) -> tuple[float, float]:
    """``(b, c)`` of the monic quadratic ``s^2 + b s + c`` with roots ``a`` and ``b``.

    With one argument, ``a`` is one root of a complex pair (its conjugate is the other).

    >>> quadratic_of(-2 + 3j)
    (4.0, 13.0)
    >>> quadratic_of(-1.0, -4.0)
    (5.0, 4.0)
    """
    if b is None:
        b = complex(a).conjugate()
    a, b = complex(a), complex(b)
    return float((-(a + b)).real), float((a * b).real)


@dataclass(frozen=True)
class Printed:
    """A model as linear and quadratic factors, ``K prod(s + a) prod(s^2 + b s + c) / ...`` (as the thesis writes them).

    Attributes
    ----------
    real_zeros, real_poles : numpy.ndarray
        The ``a`` of each real factor ``(s + a)``, ascending.
    zero_quads, pole_quads : list of (float, float)
        ``(b, c)`` of each quadratic ``s^2 + b s + c`` with complex roots, ascending in ``c``.
    static_gain : float
        ``G(0)`` (inf for a pole at the origin).
    """

    real_zeros: np.ndarray
    zero_quads: list[tuple[float, float]]
    real_poles: np.ndarray
    pole_quads: list[tuple[float, float]]
    static_gain: float

    def pole_quadratics(self, n_real_kept: int = 0) -> list[tuple[float, float]]:
        """Complex pole pairs, plus the real poles beyond the slowest ``n_real_kept`` paired into quadratics.

        A fit may return two nearby real poles where the thesis prints a lightly damped
        quadratic (or the reverse); pairing the remaining real poles, slowest with fastest,
        gives the quadratic ``(s + a_1)(s + a_2)`` to compare with a quadratic of another model.
        Ascending in ``c``.
        """
        quads = list(self.pole_quads)
        extra = list(self.real_poles[n_real_kept:])
        while len(extra) >= 2:
            a1, a2 = extra.pop(0), extra.pop(-1)
            quads.append((a1 + a2, a1 * a2))
        return sorted(quads, key=lambda q: q[1])


@dataclass(frozen=True)
class ZPK:
    """``G(s) = gain * prod(s - zeros) / prod(s - poles)``: the factored form of a SISO model.

    Unpacks like a tuple, ``z, p, k = zpk``. Complex zeros and poles come in conjugate
    pairs (checked).

    Attributes
    ----------
    zeros, poles : numpy.ndarray of complex
    gain : float
        The high-frequency gain ``k`` (not the static gain; see :attr:`static_gain`).
    """

    zeros: np.ndarray
    poles: np.ndarray
    gain: float

    def __post_init__(self) -> None:
        z = np.asarray(self.zeros, dtype=complex).ravel()
        p = np.asarray(self.poles, dtype=complex).ravel()
        split_conjugates(z, what="zeros")
        split_conjugates(p, what="poles")
        k = float(self.gain)
        if not np.isfinite(k):
            raise ValueError(f"gain is not finite: {self.gain}")
        if z.size > p.size:
            raise ValueError(f"improper model: {z.size} zeros but {p.size} poles")
        object.__setattr__(self, "zeros", z)
        object.__setattr__(self, "poles", p)
        object.__setattr__(self, "gain", k)

    def __iter__(self):
        return iter((self.zeros, self.poles, self.gain))

    @classmethod
    def from_tf(cls, sys: object) -> ZPK:
        """The factored form of a python-control SISO model (roots by :func:`~hoverlib.lti.zpk_data`)."""
        return cls(*zpk_data(sys))

    def tf(self) -> control.TransferFunction:
        """The expanded ``control.TransferFunction`` (for plotting and python-control only)."""
        num = self.gain * np.real(np.poly(self.zeros)) if self.gain != 0 else np.zeros(1)
        return control.tf(num, np.real(np.poly(self.poles)))

    @property
    def static_gain(self) -> float:
        """``G(0) = k prod(-z) / prod(-p)`` (inf for a pole at the origin)."""
        den = np.prod(-self.poles)
        if den == 0:
            return float("inf")
        return float((self.gain * np.prod(-self.zeros) / den).real)

    def printed(self) -> Printed:
        """The linear and quadratic factors (:class:`~hoverlib.lti.factors.Printed`), as the thesis writes models."""
        zr, zu = split_conjugates(self.zeros, what="zeros")
        pr, pu = split_conjugates(self.poles, what="poles")

        def real_factors(r: np.ndarray) -> np.ndarray:
            return np.sort(-r)

        def quads(u: np.ndarray) -> list[tuple[float, float]]:
            return sorted((quadratic_of(v) for v in u), key=lambda q: q[1])

        return Printed(real_factors(zr), quads(zu), real_factors(pr), quads(pu), self.static_gain)


def pole_error(model: object, true: object) -> float:
    """Largest relative pole error, ``max_i |p_i - p_i,true| / |p_i,true|``.

    ``model`` and ``true`` are python-control models or :class:`~hoverlib.lti.factors.ZPK`. Poles are matched one
    to one by minimum total distance (:func:`scipy.optimize.linear_sum_assignment`); a
    different pole count gives ``inf``.
    """
    from scipy.optimize import linear_sum_assignment

    p = model.poles if isinstance(model, ZPK) else zpk_data(model)[1]
    q = true.poles if isinstance(true, ZPK) else zpk_data(true)[1]
    if p.size != q.size:
        return math.inf
    c = np.abs(p[:, None] - q[None, :])
    r, k = linear_sum_assignment(c)
    return float(np.max(c[r, k] / np.abs(q[k])))
