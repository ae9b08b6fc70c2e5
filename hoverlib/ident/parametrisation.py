"""The model parametrisations of Chapter 3: coefficients (Eq 3.1) or poles and zeros.

Section 3.2.2 estimates "the best possible set of coefficients or poles/zeros of
the model transfer function". :class:`~hoverlib.ident.parametrisation.Parametrisation` maps a parameter vector
``x`` to a model of given orders, in factored form ``(zeros, poles, gain)`` that
:class:`hoverlib.lti.SampledInput` simulates without expanding a polynomial.
"""

from __future__ import annotations

import math

import control
import numpy as np

from hoverlib.lti.factors import roots, siso_coefficients, split_conjugates

__all__ = ["KINDS", "Parametrisation", "check_orders"]

#: The parametrisations.
KINDS = ("poles_zeros", "coefficients")


def check_orders(n_zeros: object, n_poles: object) -> tuple[int, int]:
    """``(n_zeros, n_poles)`` as integers; ``ValueError`` unless ``0 <= n_zeros <= n_poles`` and ``n_poles >= 1``."""
    try:
        ok = int(n_poles) == n_poles and int(n_zeros) == n_zeros
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise ValueError(f"orders must be integers, got n_zeros={n_zeros!r}, n_poles={n_poles!r}")
    nz, npl = int(n_zeros), int(n_poles)
    if npl < 1:
        raise ValueError(f"n_poles must be at least 1, got {npl}")
    if nz < 0:
        raise ValueError(f"n_zeros must be non-negative, got {nz}")
    if nz > npl:
        raise ValueError(f"improper model: n_zeros={nz} > n_poles={npl}; Eq 3.1 needs n_zeros <= n_poles")
    return nz, npl


def _structure(r: np.ndarray, n: int) -> tuple[np.ndarray, list]:
    """Real roots (ascending) and upper-half-plane roots of a start model, by the one conjugate rule."""
    if r.size != n:
        raise ValueError(f"start model has {r.size} roots where {n} are needed")
    at_infinity = r[~np.isfinite(r)].real  # zeros at infinity: real factors with tau = 0
    r = r[np.isfinite(r)]
    try:
        real, upper = split_conjugates(r)
    except ValueError:  # unmatched complex roots: treat as real parts
        real, upper = r.real, []
    return np.sort(np.concatenate([real, at_infinity])), list(upper)


def _quad(q: complex | tuple) -> tuple[float, float]:
    if isinstance(q, tuple):
        return q
    return -2 * q.real, abs(q) ** 2


def _regroup(real: np.ndarray, upper: list, n_real: int, n_pair: int) -> tuple[np.ndarray, list]:
    """Re-split roots into ``n_real`` real ones and ``n_pair`` quadratic factors."""
    pairs: list = list(upper)
    real = list(np.sort(real))
    while len(pairs) < n_pair and len(real) >= 2:
        a, b = real.pop(), real.pop()  # two real roots -> one quadratic (1, -(a+b), ab)
        pairs.append((-(a + b), a * b))
    while len(pairs) > n_pair:
        q = pairs.pop()
        if isinstance(q, tuple):
            real += list(np.roots([1, *q]).real)
        else:
            real += [q.real, q.real]
    if len(real) != n_real:
        raise ValueError("cannot map the model onto this real/complex structure")
    return np.array(real), pairs


class Parametrisation:
    """Map between a parameter vector ``x`` and a transfer function of given orders.

    ``kind="poles_zeros"`` (default) writes the model in DC-gain form

    .. math::

        G(s) = K \\frac{\\prod_i (\\tau_i s + 1)
                       \\prod_k (s^2/\\Omega_k^2 + 2 Z_k s/\\Omega_k + 1)}
                      {\\prod_i (s/a_i + 1)
                       \\prod_k (s^2/\\omega_k^2 + 2 \\zeta_k s/\\omega_k + 1)}

    with ``x = [K, tau_i..., (ln Omega_k, Z_k)..., ln a_i..., (ln omega_k, ln zeta_k)...]``.
    Every pole factor has positive coefficients for every real ``x``, so the model is
    **stable by construction** (log-parametrised decay rates); zeros are free (real zero
    ``-1/tau``, including non-minimum-phase ones). The split into real poles (zeros) and
    complex pairs is taken from the start model's roots, so the user gives only orders. A
    zero exactly at the origin is not representable (use ``"coefficients"``).

    ``kind="coefficients"`` is Eq 3.1: ``G(s) = (beta ... ) / (s^n + alpha_1 s^(n-1) + ...
    + alpha_n)`` with the ``n_zeros + 1`` non-zero ``beta`` and the ``n`` ``alpha``. The
    search works on the coefficients divided by their start values (a diagonal scaling,
    since e.g. ``alpha_n`` of Eq 7.1 is ~1e12 and ``alpha_1`` ~400); stability is not
    enforced.

    Parameters
    ----------
    kind : {"poles_zeros", "coefficients"}
    n_zeros, n_poles : int
        Orders of numerator and denominator.
    start : control.TransferFunction
        The start model; fixes the real/complex structure and the coefficient scaling.
    """

    def __init__(self, kind: str, n_zeros: int, n_poles: int, start: control.TransferFunction) -> None:
        if kind not in KINDS:
            raise ValueError(f"parametrisation must be one of {KINDS}, not {kind!r}")
        self.kind = kind
        self.n_zeros, self.n_poles = check_orders(n_zeros, n_poles)
        num, den = siso_coefficients(start)
        num = np.trim_zeros(num, "f")
        if num.size == 0:
            num = np.array([1.0])
        if num.size - 1 > self.n_zeros or den.size - 1 != self.n_poles:
            raise ValueError(
                f"start model has {num.size - 1} zeros and {den.size - 1} poles; "
                f"expected at most {self.n_zeros} zeros and exactly {self.n_poles} poles"
            )
        num = np.concatenate([np.zeros(self.n_zeros + 1 - num.size), num])
        if kind == "poles_zeros":
            zeros = roots(num) if np.any(num[:-1]) else np.array([])
            # missing zeros (leading coefficients zero) are zeros at infinity: tau = 0
            self.zr, self.zc = _structure(
                np.concatenate([zeros, np.full(self.n_zeros - zeros.size, -np.inf)]), self.n_zeros
            )
            self.pr, self.pc = _structure(roots(den), self.n_poles)
            self.n_rz, self.n_cz = self.zr.size, len(self.zc)
            self.n_rp, self.n_cp = self.pr.size, len(self.pc)
            self.x_start = self.pack(start)
        else:
            c = np.concatenate([num, den[1:]]) / den[0]
            self.scale = np.where(np.abs(c) > 1e-300, np.abs(c), 1.0)
            self.x_start = c / self.scale

    @property
    def size(self) -> int:
        """Number of free parameters (``n_zeros + n_poles + 1``)."""
        return self.n_zeros + self.n_poles + 1

    def describe(self) -> str:
        """Short description of the structure, e.g. ``"K, 1 real zero(s), 2 real pole(s), ..."``."""
        if self.kind == "coefficients":
            return f"Eq. 3.1 coefficients: {self.n_zeros + 1} beta, {self.n_poles} alpha"
        return (
            f"K, {self.n_rz} real zero(s), {self.n_cz} complex zero pair(s), "
            f"{self.n_rp} real pole(s), {self.n_cp} complex pole pair(s)"
        )

    def names(self) -> list[str]:
        """The name of each entry of ``x``, in order.

        ``"poles_zeros"``: ``K`` (DC gain), ``tau_i`` (real zeros), ``ln Omega_k`` and ``Z_k``
        (complex zero pairs), ``ln a_i`` (real poles), ``ln omega_k`` and ``ln zeta_k``
        (complex pole pairs). ``"coefficients"``: ``beta_0 .. beta_m`` (numerator, highest
        power first) and ``alpha_1 .. alpha_n`` (Eq 3.1), each divided by its start value.
        """
        if self.kind == "coefficients":
            return [f"beta_{i}" for i in range(self.n_zeros + 1)] + [f"alpha_{i}" for i in range(1, self.n_poles + 1)]
        out = ["K"] + [f"tau_{i}" for i in range(1, self.n_rz + 1)]
        for k in range(1, self.n_cz + 1):
            out += [f"ln Omega_{k}", f"Z_{k}"]
        out += [f"ln a_{i}" for i in range(1, self.n_rp + 1)]
        for k in range(1, self.n_cp + 1):
            out += [f"ln omega_{k}", f"ln zeta_{k}"]
        return out

    def at_stability_bound(self, x: np.ndarray, duration: float, tol: float = 1e-3) -> list[str]:
        """The stability-constrained parameters of ``x`` that sit at their bound, as messages naming them.

        In the ``"poles_zeros"`` form every pole is stable for every finite ``x``: a real
        pole ``-a`` and a pair's damping ``zeta`` are log-parametrised, so the stability
        boundary (``a = 0``, a pole at the origin; ``zeta = 0``, a pair on the imaginary
        axis) lies at ``ln a`` or ``ln zeta`` going to minus infinity. A search whose data
        are best matched on or beyond that boundary ends there. A pole counts as at the
        bound when its decay over the record, ``a T`` or ``zeta omega T``, is below ``tol``
        (by default 0.1 %: over the record the mode cannot be told from an undamped one).
        The ``"coefficients"`` form has no such constraint (an empty list).
        """
        if self.kind == "coefficients":
            return []
        x = np.asarray(x, dtype=float)
        i = 1 + self.n_rz + 2 * self.n_cz
        out = []
        for k in range(1, self.n_rp + 1):
            a = math.exp(min(x[i], 700.0))
            if a * duration < tol:
                out.append(f"parameter 'ln a_{k}' (real pole {k}) is at its bound: the pole is at {-a:.3g} "
                           "rad/s, a pole at the origin")  # fmt: skip
            i += 1
        for k in range(1, self.n_cp + 1):
            om, zt = math.exp(min(x[i], 700.0)), math.exp(min(x[i + 1], 700.0))
            if zt * om * duration < tol:
                out.append(f"parameter 'ln zeta_{k}' (damping ratio of pole pair {k}, omega_n = {om:.4g} rad/s) is at "
                           f"its bound: zeta = {zt:.3g}, a pair on the imaginary axis")  # fmt: skip
            i += 2
        return out

    def log_indices(self) -> np.ndarray:
        """Which entries of ``x`` are logarithms (of a rate, frequency or damping ratio)."""
        if self.kind == "coefficients":
            return np.zeros(self.size, bool)
        m = [False] + [False] * self.n_rz + [True, False] * self.n_cz
        m += [True] * self.n_rp + [True, True] * self.n_cp
        return np.array(m)

    def pack(self, sys: control.TransferFunction) -> np.ndarray:
        """Parameter vector of ``sys`` (which must have this structure's orders; stable poles for poles_zeros)."""
        num, den = siso_coefficients(sys)
        num = np.trim_zeros(num, "f")
        if self.kind == "coefficients":
            num = np.concatenate([np.zeros(self.n_zeros + 1 - num.size), num])
            return np.concatenate([num, den[1:]]) / den[0] / self.scale
        zeros = roots(num) if num.size > 1 else np.array([])
        zeros = np.concatenate([zeros, np.full(self.n_zeros - zeros.size, -np.inf)])
        poles = roots(den)
        if np.any(poles.real >= 0):
            raise ValueError(f"model has unstable poles {poles[poles.real >= 0]}; stabilise first")
        zr, zc = _structure(zeros, self.n_zeros)
        pr, pc = _structure(poles, self.n_poles)
        if (zr.size, len(zc), pr.size, len(pc)) != (self.n_rz, self.n_cz, self.n_rp, self.n_cp):
            # different real/complex split: pair real roots into quadratics where needed
            zr, zc = _regroup(zr, zc, self.n_rz, self.n_cz)
            pr, pc = _regroup(pr, pc, self.n_rp, self.n_cp)
        dc = float(np.real(control.dcgain(sys)))
        x = [dc]
        x += [(-1.0 / z if np.isfinite(z) and z != 0 else 0.0) for z in zr]
        for q in zc:  # q: quadratic coefficients (b, c) of the pair, or a complex root
            b, c = _quad(q)
            om = math.sqrt(c)
            x += [math.log(om), b / (2 * om)]
        x += [math.log(-p) for p in pr]
        for q in pc:
            b, c = _quad(q)
            om = math.sqrt(c)
            x += [math.log(om), math.log(b / (2 * om))]
        return np.array(x, dtype=float)

    def zpk(self, x: np.ndarray) -> tuple[list[complex], list[complex], float]:
        """``(zeros, poles, gain)`` of parameter vector ``x`` as Python lists (the simulator's fast input)."""
        x = np.asarray(x, dtype=float)
        if self.kind == "coefficients":
            c = x * self.scale
            num, den = c[: self.n_zeros + 1], np.concatenate([[1.0], c[self.n_zeros + 1 :]])
            nz = np.trim_zeros(num, "f")
            if nz.size == 0 or not np.all(np.isfinite(c)):
                return [], roots(den).tolist() if np.all(np.isfinite(den)) else [complex("nan")], 0.0
            return roots(nz).tolist(), roots(den).tolist(), float(nz[0])
        xs = x.tolist()
        i = 1
        gain = xs[0]
        zeros: list[complex] = []
        for _ in range(self.n_rz):
            tau = xs[i]
            if tau != 0.0:
                zeros.append(complex(-1.0 / tau, 0.0))
                gain *= tau
            i += 1
        for _ in range(self.n_cz):
            om, zt = math.exp(min(xs[i], 700.0)), xs[i + 1]
            zeros += _quadratic_roots(2 * zt * om, om * om)
            gain /= om * om
            i += 2
        poles: list[complex] = []
        for _ in range(self.n_rp):
            a = math.exp(min(xs[i], 700.0))
            poles.append(complex(-a, 0.0))
            gain *= a
            i += 1
        for _ in range(self.n_cp):
            om, zt = math.exp(min(xs[i], 700.0)), math.exp(min(xs[i + 1], 700.0))
            if zt < 1:
                wd = om * math.sqrt(1 - zt * zt)
                poles += [complex(-zt * om, wd), complex(-zt * om, -wd)]
            else:  # overdamped pair: two real poles (stable for every x)
                r = om * math.sqrt(zt * zt - 1)
                slow = -om / (zt + math.sqrt(zt * zt - 1))  # -zt om + r without cancellation
                poles += [complex(slow, 0.0), complex(-zt * om - r, 0.0)]
            gain *= om * om
            i += 2
        return zeros, poles, gain

    def to_tf(self, x: np.ndarray) -> control.TransferFunction:
        """The transfer function of parameter vector ``x``."""
        z, p, k = self.zpk(x)
        num = k * np.real(np.poly(z)) if k != 0 else np.zeros(1)
        return control.tf(num, np.real(np.poly(p)))


def _quadratic_roots(b: float, c: float) -> list[complex]:
    """Roots of ``s^2 + b s + c`` without cancellation."""
    disc = b * b - 4 * c
    if disc < 0:
        im = math.sqrt(-disc) / 2
        return [complex(-b / 2, im), complex(-b / 2, -im)]
    q = -(b + math.copysign(math.sqrt(disc), b)) / 2
    if q == 0:
        return [0j, 0j]
    return [complex(q, 0.0), complex(c / q, 0.0)]
