"""The sea filters of Eqs 8.16a-8.19: white noise shaped to the spectrum, Table 8.1, and their fit (Eq 8.17a)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import control
import numpy as np
from scipy.optimize import least_squares

from hoverlib import lti
from hoverlib.craft.sea.spectrum import (
    THESIS_CONVENTION,
    check_choice,
    check_filter,
    check_h_w,
    check_omega,
    filter_coefficients,
    peak_frequency,
    pierson_moskowitz,
    significant_wave_height,
)
from hoverlib.thesis import data
from hoverlib.wiener.noise import CONVENTIONS, white_noise

__all__ = [
    "FORMS",
    "CRITERIA",
    "filter_tf",
    "sea_filter",
    "default_omega",
    "fit_error",
    "SeaFilterFit",
    "fit_sea_filter",
    "waves",
]

#: Filter forms: ``"s2"`` is Eq 8.19 (Table 8.1), ``"s3"`` is Eq 8.18; the value is the numerator power.
FORMS: dict[str, int] = {"s2": 2, "s3": 3}
#: Fit criteria: ``"power"`` is Eq 8.17a as printed, ``[S - |D|^2]^2``; ``"amplitude"`` is ``[sqrt(S) - |D|]^2``.
CRITERIA: dict[str, int] = {"power": 2, "amplitude": 1}


def filter_tf(coefficients: object, form: str = "s2") -> control.TransferFunction:
    """``K_s s^n / (s^4 + a_1 s^3 + a_2 s^2 + a_3 s + a_4)`` from ``(K_s, a_1, a_2, a_3, a_4)``.

    ``form="s2"`` (``n = 2``) is Eq 8.19, ``"s3"`` (``n = 3``) is Eq 8.18.
    """
    check_choice(form, FORMS, "form")
    c = np.asarray(coefficients, dtype=float)
    if c.shape != (5,) or not np.all(np.isfinite(c)):
        raise ValueError(f"coefficients must be 5 finite numbers (K_s, a_1 .. a_4), got {coefficients!r}")
    num = np.zeros(FORMS[form] + 1)
    num[0] = c[0]
    return control.tf(num, np.r_[1.0, c[1:]])


def sea_filter(beaufort: int) -> control.TransferFunction:
    """The Table 8.1 filter of Beaufort number ``beaufort`` (4..11), Eq 8.19, as printed.

    ``D(s) = K_s s^2 / (s^4 + a_1 s^3 + a_2 s^2 + a_3 s + a_4)``.

    Raises
    ------
    ValueError
        If ``beaufort`` is not one of Table 8.1's rows (4, 5, ..., 11).

    Examples
    --------
    >>> from hoverlib import sea
    >>> sea.sea_filter(4).den[0][0].tolist()
    [1.0, 1.364, 4.698, 2.353, 3.766]
    """
    t = data.load_table_8_1()
    rows = [int(b) for b in t["beaufort"]]
    if isinstance(beaufort, bool) or not isinstance(beaufort, int | np.integer) or int(beaufort) not in rows:
        raise ValueError(f"beaufort must be one of Table 8.1's Beaufort numbers {rows}, got {beaufort!r}")
    r = t[t["beaufort"] == int(beaufort)].iloc[0]
    return filter_tf([r["K_s"], r["a_1"], r["a_2"], r["a_3"], r["a_4"]], "s2")


# --------------------------------------------------------------------------- fitting (Eq 8.17a)

#: points of the default frequency grid and its upper end in multiples of the peak frequency
_N_GRID = 400
_GRID_PEAKS = 6.0


def default_omega(h_w: float) -> np.ndarray:
    """The default grid of :func:`~hoverlib.sea.fit_sea_filter`: 400 points, uniform on ``(0, 6 w_p]``.

    ``w_p`` is :func:`~hoverlib.sea.peak_frequency`. At ``6 w_p`` Eq 8.15 has fallen to 0.05 % of
    its peak; with the printed criterion (Eq 8.17a) the fitted coefficients no
    longer change (to four figures) once the range passes about 4 ``w_p``.
    """
    w_max = _GRID_PEAKS * peak_frequency(h_w)
    return np.linspace(w_max / _N_GRID, w_max, _N_GRID)


def _weights(w: np.ndarray) -> np.ndarray:
    """Trapezoid weights of the grid ``w`` (integral from ``w[0]`` to ``w[-1]``)."""
    if w.size < 8:
        raise ValueError(f"omega needs at least 8 frequencies for the error integral, got {w.size}")
    if np.any(np.diff(w) <= 0):
        raise ValueError("omega must be strictly increasing")
    g = np.empty_like(w)
    d = np.diff(w)
    g[0], g[-1] = d[0] / 2, d[-1] / 2
    g[1:-1] = (d[:-1] + d[1:]) / 2
    return g


def _model(theta: np.ndarray, w: np.ndarray, n: int, p: int) -> tuple[np.ndarray, np.ndarray]:
    """``|D(jw)|^p`` and ``d log|D|^p / d theta`` for ``theta = log(K, w1, w2, z1, z2)``.

    ``D = K s^n / ((s^2 + 2 z1 w1 s + w1^2)(s^2 + 2 z2 w2 s + w2^2))``.
    """
    lk, lw1, lw2, lz1, lz2 = theta
    ww = w * w
    jac = np.empty((w.size, 5))
    jac[:, 0] = p
    log_den = np.zeros_like(w)
    for i, (lwi, lzi) in enumerate(((lw1, lz1), (lw2, lz2))):
        wi2 = math.exp(2 * lwi)
        zi = math.exp(lzi)
        re = wi2 - ww
        im2 = 4.0 * zi * zi * wi2 * ww
        q2 = re * re + im2
        log_den += np.log(q2)
        jac[:, 1 + i] = -0.5 * p * (4.0 * re * wi2 + 2.0 * im2) / q2
        jac[:, 3 + i] = -0.5 * p * 2.0 * im2 / q2
    logm = p * (lk + n * np.log(w)) - 0.5 * p * log_den
    return np.exp(logm), jac


def _theta_to_coeffs(theta: np.ndarray) -> np.ndarray:
    k, w1, w2, z1, z2 = np.exp(theta)
    q = np.polymul([1.0, 2 * z1 * w1, w1 * w1], [1.0, 2 * z2 * w2, w2 * w2])
    return np.r_[k, q[1:]]


def _coeff_jacobian(theta: np.ndarray) -> np.ndarray:
    """``d (K_s, a_1..a_4) / d theta`` (5 x 5)."""
    k, w1, w2, z1, z2 = np.exp(theta)
    b1, c1, b2, c2 = 2 * z1 * w1, w1 * w1, 2 * z2 * w2, w2 * w2
    # a = (b1 + b2, c1 + c2 + b1 b2, b1 c2 + b2 c1, c1 c2)
    da_db1 = np.array([1.0, b2, c2, 0.0])
    da_dc1 = np.array([0.0, 1.0, b2, c2])
    da_db2 = np.array([1.0, b1, c1, 0.0])
    da_dc2 = np.array([0.0, 1.0, b1, c1])
    G = np.zeros((5, 5))
    G[0, 0] = k
    G[1:, 1] = da_db1 * b1 + da_dc1 * 2 * c1  # d/d log w1
    G[1:, 2] = da_db2 * b2 + da_dc2 * 2 * c2
    G[1:, 3] = da_db1 * b1  # d/d log z1
    G[1:, 4] = da_db2 * b2
    return G


def _coeffs_to_theta(coefficients: np.ndarray) -> np.ndarray | None:
    """Log parametrisation of a coefficient set (``None`` if its quartic has no stable quadratic split)."""
    if coefficients.shape != (5,) or not np.all(np.isfinite(coefficients)) or coefficients[0] <= 0:
        return None
    roots = np.roots(np.r_[1.0, coefficients[1:]])
    if np.any(roots.real >= 0):
        return None
    roots = roots[np.argsort(np.abs(roots))]
    quads: list[tuple[float, float]] = []
    cplx = [r for r in roots if r.imag > 1e-12 * abs(r)]
    real = sorted(r.real for r in roots if abs(r.imag) <= 1e-12 * abs(r))
    for r in cplx:
        quads.append((abs(r), -r.real / abs(r)))
    while len(real) >= 2:
        a, b = real.pop(0), real.pop(0)
        wn = math.sqrt(a * b)
        quads.append((wn, -(a + b) / (2 * wn)))
    (w1, z1), (w2, z2) = sorted(quads)
    return np.log([coefficients[0], w1, w2, z1, z2])


def fit_error(
    coefficients: object,
    h_w: float,
    omega: object | None = None,
    *,
    form: str = "s2",
    criterion: str = "power",
) -> float:
    """The error ``Delta S`` of Eq 8.17a of any coefficient set, on the grid ``omega``.

    ``sqrt(integral [S - |D|^2]^2 dw)`` (``criterion="power"``, as printed) or
    ``sqrt(integral [sqrt(S) - |D|]^2 dw)`` (``"amplitude"``), by the trapezoid
    rule on ``omega`` (default :func:`~hoverlib.sea.default_omega`). Used to score Table 8.1's
    printed coefficients on the same grid as a refit.
    """
    check_choice(form, FORMS, "form")
    check_choice(criterion, CRITERIA, "criterion")
    h = check_h_w(h_w)
    w = default_omega(h) if omega is None else check_omega(omega)
    g = _weights(w)
    D = filter_tf(coefficients, form)
    num, den = filter_coefficients(D)
    mag = np.abs(np.polyval(num, 1j * w) / np.polyval(den, 1j * w))
    p = CRITERIA[criterion]
    target = pierson_moskowitz(w, h) ** (p / 2)
    return float(math.sqrt(np.sum(g * (target - mag**p) ** 2)))


@dataclass(frozen=True)
class SeaFilterFit:
    """A fourth-order filter fitted to a sea spectrum, ``|D(jw)|^2 ~ S(w)`` (:func:`~hoverlib.sea.fit_sea_filter`,
    Eq 8.17a).

    Attributes
    ----------
    h_w : float
        Significant wave height of the fitted spectrum, m (for a spectrum given by its
        samples, ``4 sqrt(m0)`` of the samples on the grid).
    form, criterion : str
        ``"s2"`` (Eq 8.19) or ``"s3"`` (Eq 8.18); ``"power"`` (Eq 8.17a as
        printed) or ``"amplitude"``.
    omega : ndarray
        The frequency grid of the error integral, rad/s.
    coefficients : ndarray
        ``(K_s, a_1, a_2, a_3, a_4)``.
    sys : control.TransferFunction
        The fitted ``D(s)``.
    error : float
        ``Delta S`` of the criterion on ``omega`` (:func:`~hoverlib.sea.fit_error`).
    relative_error : float
        ``error`` over the same norm of the target (``S`` or ``sqrt(S)``).
    condition : float
        Condition number of the residual Jacobian in the log parametrisation
        ``log(K_s, w_1, w_2, zeta_1, zeta_2)`` (the factors of the quartic);
        large means the coefficients are poorly determined.
    n_starts, nfev : int
        Start points tried and total residual evaluations (they depend on the
        platform's arithmetic; not a result).
    convention : str
        The convention of the fitted spectrum (:data:`hoverlib.sea.CONVENTIONS`):
        the one in which ``|D(jw)|^2`` is the sea's spectrum, and so the one of the white
        noise that drives it (:meth:`~hoverlib.sea.waves`).
    spectrum : ndarray or None
        The fitted spectrum on :attr:`omega` when it was given (None: Eq 8.15 at :attr:`h_w`).
    source : str
        What was fitted: ``"Eq 8.15"`` (Pierson-Moskowitz) or ``"spectrum"`` (given).
    """

    h_w: float
    form: str
    criterion: str
    omega: np.ndarray = field(repr=False)
    coefficients: np.ndarray
    sys: control.TransferFunction = field(repr=False)
    error: float
    relative_error: float
    condition: float
    n_starts: int
    nfev: int
    _theta: np.ndarray = field(repr=False)
    _jtj: np.ndarray = field(repr=False)
    _cost: float = field(repr=False)
    convention: str = THESIS_CONVENTION
    spectrum: np.ndarray | None = field(default=None, repr=False)
    source: str = "Eq 8.15"

    def significant_wave_height(self) -> float:
        """``4 sqrt(m0)`` of the fitted filter's spectrum ``|D(jw)|^2`` in its :attr:`convention` (exact, m)."""
        return significant_wave_height(self.sys, self.convention)

    def waves(self, rng: np.random.Generator, n: int, dt: float) -> np.ndarray:
        """``n`` samples, every ``dt`` s, of the waves this filter makes: :func:`~hoverlib.sea.waves` in its
        :attr:`convention`."""
        return waves(self.sys, rng, n, dt, convention=self.convention)

    def magnitude(self, omega: object) -> np.ndarray:
        """``|D(jw)|`` of the fitted filter at ``omega`` (rad/s)."""
        w = check_omega(omega)
        num, den = filter_coefficients(self.sys)
        return np.abs(np.polyval(num, 1j * w) / np.polyval(den, 1j * w))

    def band(self, rel_increase: float = 0.01) -> np.ndarray:
        """Half-widths of ``(K_s, a_1..a_4)`` within which the error's square rises by ``rel_increase``.

        From the Gauss-Newton model of the cost about the optimum: the largest
        change of each coefficient, along the valley, that raises ``error^2``
        by the fraction ``rel_increase``. A measure of how ill-conditioned the
        fit is (a wide band means many coefficient sets fit almost equally well).
        """
        if not (rel_increase > 0 and math.isfinite(rel_increase)):
            raise ValueError(f"rel_increase must be positive and finite, got {rel_increase!r}")
        G = _coeff_jacobian(self._theta)
        cov = np.linalg.pinv(self._jtj)
        delta = 2.0 * rel_increase * self._cost
        return np.sqrt(delta * np.einsum("ij,jk,ik->i", G, cov, G))

    def plot(self, ax=None, *, label: str | None = None, **kw):
        """Draw ``|D(jw)|^2`` (power) or ``|D(jw)|`` (amplitude) against the spectrum on ``self.omega``."""
        import matplotlib.pyplot as plt

        ax = plt.gca() if ax is None else ax
        p = CRITERIA[self.criterion]
        target = pierson_moskowitz(self.omega, self.h_w) if self.spectrum is None else self.spectrum
        S = target ** (p / 2)
        ax.plot(self.omega, S, "k-", lw=1.2, label=f"{self.source}, h_w = {self.h_w:.3g} m" if self.spectrum is not None
                else f"Eq 8.15, h_w = {self.h_w:g} m")  # fmt: skip
        ax.plot(self.omega, self.magnitude(self.omega) ** p, "--", label=label or f"fit ({self.form})", **kw)
        ax.set(xlabel="ω (rad/s)", ylabel="S(ω)" if p == 2 else "√S(ω)")
        return ax


def _starts(w_p: float) -> list[np.ndarray]:
    starts = []
    for r1, r2 in ((0.9, 1.5), (0.8, 1.2), (1.0, 2.0)):
        for z1, z2 in ((0.15, 0.35), (0.3, 0.6)):
            starts.append(np.log([1.0, r1 * w_p, r2 * w_p, z1, z2]))
    return starts


def waves(
    D: control.TransferFunction, rng: np.random.Generator, n: int, dt: float, *, convention: str = THESIS_CONVENTION
) -> np.ndarray:
    """``n`` samples, every ``dt`` s from rest, of the sea a filter ``D(s)`` shapes from white noise (Eq 8.16a).

    ``D`` is driven by :func:`hoverlib.wiener.white_noise` of the same ``convention`` as
    the spectrum ``|D(jw)|^2`` it was fitted to (default ``"one-sided Hz"``, that of
    Eq 8.15, of :func:`~hoverlib.sea.fit_sea_filter` and of Table 8.1's filters), held over each step
    (:func:`hoverlib.lti.simulate`), so the record's variance is the spectrum's
    ``m0`` and ``4 x.std()`` tends to its significant wave height. The first samples
    carry the filter's start from rest: leave out a few of its time constants.

    Raises
    ------
    ValueError
        For a filter that is not stable and strictly proper, and as
        :func:`hoverlib.wiener.white_noise`.
    """
    check_filter(D, "D")
    v = white_noise(rng, n, dt, convention=convention)
    return lti.simulate(D, np.arange(n) * float(dt), v)


def _target(spectrum: object, omega: object | None) -> tuple[np.ndarray, np.ndarray, Callable | None]:
    """``(omega, S, callable or None)`` of a spectrum given as a callable of ``w`` or as ``(omega, S)`` arrays."""
    if callable(spectrum):
        if omega is None:
            probe = np.geomspace(1e-3, 1e3, 2001)
            vals = np.asarray(spectrum(probe), dtype=float)
            if vals.shape != probe.shape or not np.all(np.isfinite(vals)):
                raise ValueError("spectrum(omega) must return one finite value per frequency")
            w_max = _GRID_PEAKS * float(probe[int(np.argmax(vals))])
            omega = np.linspace(w_max / _N_GRID, w_max, _N_GRID)
        w = check_omega(omega)
        S = np.asarray(spectrum(w), dtype=float)
        fn = spectrum
    else:
        try:
            w_in, S = spectrum  # type: ignore[misc]
        except (TypeError, ValueError):
            raise ValueError("spectrum must be a callable of omega (rad/s) or a pair of arrays (omega, S)") from None
        if omega is not None:
            raise ValueError("omega is given by the spectrum's arrays (omega, S): do not pass it as well")
        w = check_omega(w_in)
        S = np.asarray(S, dtype=float)
        fn = None
    if S.shape != w.shape:
        raise ValueError(f"the spectrum has {S.size} values for {w.size} frequencies")
    if not np.all(np.isfinite(S)) or np.any(S < 0):
        raise ValueError("the spectrum must be finite and non-negative at every frequency of omega")
    if not np.any(S > 0):
        raise ValueError("the spectrum is zero at every frequency of omega: nothing to fit")
    return w, S, fn


def fit_sea_filter(
    h_w: float | None = None,
    *,
    form: str = "s2",
    omega: object | None = None,
    criterion: str = "power",
    x0: object | None = None,
    multistart: bool = True,
    spectrum: object | None = None,
    convention: str = THESIS_CONVENTION,
) -> SeaFilterFit:
    """Fit a fourth-order filter ``D(s)`` whose ``|D(jw)|^2`` matches a sea spectrum (Eqs 8.16a-8.19).

    White noise through ``D`` then makes the sea (:func:`~hoverlib.sea.waves`). The spectrum is the
    Pierson-Moskowitz one of a significant wave height ``h_w`` (Eq 8.15), or any
    ``spectrum`` (JONSWAP, a measured one) given as a function of ``w`` or as samples.
    The error minimised is Eq 8.17a, ``integral [S - |D|^2]^2 dw`` (or that of the
    amplitudes).

    Parameters
    ----------
    h_w : float, optional
        Significant wave height (m), any positive value: fit Eq 8.15 at that height in
        ``convention``. Give either ``h_w`` or ``spectrum``.
    form : {"s2", "s3"}
        ``"s2"``: ``K_s s^2 / quartic`` (Eq 8.19, Table 8.1); ``"s3"``:
        ``K_s s^3 / quartic`` (Eq 8.18).
    omega : array_like, optional
        Strictly increasing positive grid (rad/s) of the error integral; its
        ends are the range of the fit, which the thesis does not state. Default
        :func:`~hoverlib.sea.default_omega` (400 points on ``(0, 6 w_p]``).
    criterion : {"power", "amplitude"}
        ``"power"`` minimises Eq 8.17a as printed, ``integral [S - |D|^2]^2``;
        ``"amplitude"`` minimises ``integral [sqrt(S) - |D|]^2``.
    x0 : array_like, optional
        A start ``(K_s, a_1, a_2, a_3, a_4)`` tried besides the built-in ones
        (for example the solution at a neighbouring grid, in a scan).
    multistart : bool
        Try the six built-in starts (default). ``False`` starts from ``x0``
        only: a continuation step of a scan, about six times faster.
    spectrum : callable or (array_like, array_like), optional
        Any spectrum to fit instead of Eq 8.15: a function of ``w`` (rad/s, an array)
        returning the density, or the pair ``(omega, S)`` of its samples (then the grid
        is ``omega``). Without ``omega``, a callable is fitted on 400 points up to six
        times the frequency of its peak.
    convention : str
        The convention (:data:`hoverlib.sea.CONVENTIONS`) of the spectrum, and so
        of the fitted ``|D(jw)|^2``: default ``"one-sided Hz"``, Eq 8.15's. The fit keeps
        it (:attr:`~hoverlib.sea.SeaFilterFit.convention`) for the white noise that drives the filter.

    Returns
    -------
    SeaFilterFit
        With ``.coefficients``, ``.sys``, ``.error`` (see :class:`~hoverlib.sea.SeaFilterFit`).

    Notes
    -----
    The fit is ill-conditioned in the polynomial coefficients, so it is solved
    in the log of the quartic's factors, ``(s^2 + 2 zeta_1 w_1 s + w_1^2)
    (s^2 + 2 zeta_2 w_2 s + w_2^2)`` and of ``K_s`` (always stable, positive
    gain), by Levenberg-Marquardt with an analytic Jacobian
    (:func:`scipy.optimize.least_squares`) from six start points placed
    about the spectral peak (and ``x0``); the lowest error wins.

    Raises
    ------
    ValueError
        If ``h_w`` is not positive and finite, neither or both of ``h_w`` and
        ``spectrum`` are given, ``form`` / ``criterion`` / ``convention`` is unknown,
        ``omega`` is not a strictly increasing positive grid of at least 8 points, or
        the spectrum is negative, not finite or zero everywhere.

    Examples
    --------
    >>> from hoverlib import sea
    >>> fit = sea.fit_sea_filter(1.1)
    >>> fit.coefficients.round(2).tolist()
    [0.77, 1.85, 4.95, 3.14, 3.72]
    """
    check_choice(form, FORMS, "form")
    check_choice(criterion, CRITERIA, "criterion")
    check_choice(convention, CONVENTIONS, "convention")
    if (h_w is None) == (spectrum is None):
        raise ValueError("give the significant wave height h_w (Eq 8.15) or a spectrum, one of the two")
    n, p = FORMS[form], CRITERIA[criterion]
    if spectrum is None:
        h = check_h_w(h_w)
        w = default_omega(h) if omega is None else check_omega(omega)
        g = _weights(w)
        S = pierson_moskowitz(w, h, convention=convention)
        target = S ** (p / 2)
        w_p = peak_frequency(h)
        given = None
    else:
        w, S, fn = _target(spectrum, omega)
        g = _weights(w)
        target = S ** (p / 2)
        w_p = float(w[int(np.argmax(S))])
        m0 = CONVENTIONS[convention] * float(np.sum(g * S))
        h = significant_wave_height(fn, convention) if fn is not None else 4.0 * math.sqrt(m0)
        given = S
    sg = np.sqrt(g)

    memo: dict[bytes, tuple[np.ndarray, np.ndarray]] = {}

    def model(theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        key = theta.tobytes()
        if key not in memo:
            memo.clear()  # least_squares asks for the residual and the Jacobian at the same point
            memo[key] = _model(theta, w, n, p)
        return memo[key]

    def resid(theta: np.ndarray) -> np.ndarray:
        return (target - model(theta)[0]) * sg

    def jac(theta: np.ndarray) -> np.ndarray:
        m, dl = model(theta)
        return -(m * sg)[:, None] * dl

    i_peak = int(np.argmax(target))
    starts = []
    if not multistart and x0 is None:
        raise ValueError("multistart=False needs a start x0")
    for theta0 in _starts(w_p) if multistart else []:
        m0, _ = _model(theta0, w[i_peak : i_peak + 1], n, p)
        theta0[0] += math.log(target[i_peak] / m0[0]) / p  # K_s to match the peak height
        starts.append(theta0)
    if x0 is not None:
        t0 = _coeffs_to_theta(np.asarray(x0, dtype=float))
        if t0 is None:
            if not multistart:
                raise ValueError(f"x0 {x0!r} is not a stable quartic with positive gain")
        else:
            starts.insert(0, t0)
    best = None
    nfev = 0
    for theta0 in starts:
        with np.errstate(over="ignore", invalid="ignore"):
            res = least_squares(resid, theta0, jac=jac, method="lm", xtol=1e-12, ftol=1e-12, gtol=1e-12)
        nfev += int(res.nfev)
        if np.all(np.isfinite(res.x)) and (best is None or res.cost < best.cost):
            best = res
    assert best is not None
    theta = best.x
    J = jac(theta)
    coeffs = _theta_to_coeffs(theta)
    err = float(math.sqrt(2.0 * best.cost))
    norm = float(math.sqrt(np.sum(g * target**2)))
    return SeaFilterFit(
        h_w=h,
        form=form,
        criterion=criterion,
        omega=w,
        coefficients=coeffs,
        sys=filter_tf(coeffs, form),
        error=err,
        relative_error=err / norm,
        condition=float(np.linalg.cond(J)),
        n_starts=len(starts),
        nfev=nfev,
        _theta=theta,
        _jtj=J.T @ J,
        _cost=float(best.cost),
        convention=convention,
        spectrum=given,
        source="Eq 8.15" if given is None else "spectrum",
    )
