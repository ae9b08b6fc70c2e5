"""The searches of Chapter 3: Powell's method as Appendix E states it, its Coggins line search, and DFP.

The thesis minimises the identification cost ``J`` (Eqs 3.12-3.14) with one of two
searches (section 3.2.2):

* **Powell's conjugate-direction method** (section 3.2.5, Appendix E), which needs no
  derivatives, with the "advanced Coggins unidimensional search" that brackets the
  minimum along each direction: :func:`~hoverlib.ident.search.minimize_powell_thesis` and
  :func:`~hoverlib.ident.search.coggins_line_search`;
* the **Davidon-Fletcher-Powell** quasi-Newton method (section 3.2.6), which builds up
  the inverse Hessian from gradients (here central finite differences):
  :func:`~hoverlib.ident.search.minimize_dfp`.

Both are *custom methods* for :func:`scipy.optimize.minimize`: pass
``method=minimize_powell_thesis`` or ``method=minimize_dfp`` and they return an
:class:`scipy.optimize.OptimizeResult` like any SciPy method. SciPy's own Powell
(Brent line searches) is the modern baseline to compare them with; SciPy
has no DFP.

DFP
---
The inverse-Hessian update is the DFP formula

.. math::

    H_{k+1} = H_k + \\frac{s s^T}{s^T y} - \\frac{H_k y y^T H_k}{y^T H_k y},
    \\qquad s = x_{k+1} - x_k, \\; y = g_{k+1} - g_k,

with a strong-Wolfe line search (:func:`scipy.optimize.line_search`, ``c2 = 0.1``) and
an Armijo backtracking fallback. Two standard safeguards, not in the 1963 paper, are
used: the first update is preceded by the Shanno-Phua scaling
``H_0 = (s^T y / y^T y) I`` and an update is skipped when the curvature ``s^T y`` is
not positive. The search stops on *relative* tolerances, which do not change when
``J`` is rescaled (a change of units of the traces; the same reason the Appendix E
test needs its square): the gradient test is
``max_i |g_i| max(|x_i|, 1) <= gtol |J|``, the change of ``J`` per relative change of
each parameter.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from typing import Any

import numpy as np
from scipy import optimize

__all__ = ["coggins_line_search", "minimize_powell_thesis", "minimize_dfp", "fd_gradient"]


def _check_x0(x0: object) -> np.ndarray:
    x = np.asarray(x0, dtype=float).ravel().copy()
    if x.size == 0 or not np.all(np.isfinite(x)):
        raise ValueError(f"x0 must be a non-empty vector of finite numbers, got {x0!r}")
    return x


def coggins_line_search(
    phi: Any,
    f0: float,
    step: float,
    *,
    tol: float = 1e-6,
    max_interp: int = 30,
) -> tuple[float, float, int]:
    """Minimise ``phi(lam)`` along a line: DSC bracketing then Powell/Coggins interpolation.

    The unidimensional search the thesis uses inside Powell's method (section 3.2.5,
    "the advanced Coggins unidimensional search ... has the ability to 'bracket' a range
    ... in which the position of the minimum ... is located"), in the DSC-Powell form:

    1. Davies-Swann-Campey bracketing: steps ``step, 2 step, 4 step, ...`` (reversed if
       the first step goes uphill) until ``phi`` increases;
    2. the mid-point of the last interval is evaluated; of the four equally spaced points
       the three around the lowest are kept and a quadratic through them gives
       ``lam* = b + D (f_a - f_c) / (2 (f_a - 2 f_b + f_c))``;
    3. Powell's (Coggins') quadratic interpolation through the best three points is
       repeated until ``lam*`` moves by less than ``tol (|lam| + tol)``.

    Parameters
    ----------
    phi : callable
        ``phi(lam) -> float``; ``phi(0) = f0``.
    f0 : float
        ``phi(0)``.
    step : float
        Initial step (non-zero).
    tol : float
        Relative tolerance on ``lam``.
    max_interp : int
        Maximum interpolation steps.

    Returns
    -------
    lam, f_lam, nfev : float, float, int
    """
    if not (math.isfinite(float(step)) and float(step) != 0):
        raise ValueError(f"the first step of a line search must be finite and non-zero, got {step!r}")
    nfev = 0

    def ev(lam: float) -> float:
        nonlocal nfev
        nfev += 1
        v = float(phi(lam))
        return v if np.isfinite(v) else np.inf

    pts = {0.0: f0}
    d = float(step)
    pts[d] = ev(d)
    bracketed = False
    if pts[d] > f0:
        pts[-d] = ev(-d)
        if pts[-d] >= f0:  # (-d, 0, d) already brackets the minimum
            a, b, c = -d, 0.0, d
            bracketed = True
        else:
            d = -d
    if not bracketed:  # DSC expansion: 0, d, 3d, 7d, ... until phi increases
        xs = [0.0, d]
        k = 1
        while True:
            xn = xs[-1] + 2**k * d
            pts[xn] = ev(xn)
            xs.append(xn)
            if pts[xn] > pts[xs[-2]]:
                break
            if nfev >= 60:  # no increase found: return the lowest point so far
                lam = min(pts, key=lambda v: pts[v])
                return lam, pts[lam], nfev
            k += 1
        x_km1, x_k, x_kp1 = xs[-3], xs[-2], xs[-1]
        xm = x_k + 0.5 * (x_kp1 - x_k)  # four equally spaced points x_km1, x_k, xm, x_kp1
        pts[xm] = ev(xm)
        if pts[xm] >= pts[x_k]:
            a, b, c = x_km1, x_k, xm
        else:
            a, b, c = x_k, xm, x_kp1
    fa, fb, fc = pts[a], pts[b], pts[c]
    den = fa - 2 * fb + fc
    D = b - a
    lam = b + D * (fa - fc) / (2 * den) if den > 0 and np.isfinite(den) else b
    if lam not in pts:
        pts[lam] = ev(lam)
    # Powell / Coggins quadratic interpolation on the best three points
    for _ in range(max_interp):
        xs = sorted(pts, key=lambda v: pts[v])
        xb = xs[0]
        three = sorted(xs[:3])
        if len(three) < 3:
            break
        (x1, x2, x3) = three
        g1, g2, g3 = pts[x1], pts[x2], pts[x3]
        num = (x2**2 - x3**2) * g1 + (x3**2 - x1**2) * g2 + (x1**2 - x2**2) * g3
        dd = (x2 - x3) * g1 + (x3 - x1) * g2 + (x1 - x2) * g3
        if dd == 0 or not np.isfinite(dd):
            break
        xn = 0.5 * num / dd
        # curvature must be positive (minimum, not maximum) and the step bounded
        span = x3 - x1
        if not np.isfinite(xn) or (g1 - g2) * (x3 - x2) + (g3 - g2) * (x2 - x1) <= 0:
            break
        xn = min(max(xn, x1 - span), x3 + span)
        if abs(xn - xb) <= tol * (abs(xb) + tol) or xn in pts:
            if xn not in pts:
                pts[xn] = ev(xn)
            break
        pts[xn] = ev(xn)
    lam = min(pts, key=lambda v: pts[v])
    return lam, pts[lam], nfev


def minimize_powell_thesis(
    fun: Any,
    x0: Any,
    args: tuple = (),
    callback: Any = None,
    xtol: float = 1e-8,
    ftol: float = 1e-14,
    maxiter: int | None = None,
    maxfev: int | None = None,
    step: float = 0.1,
    line_tol: float = 1e-6,
    test: str = "powell1964",
    tol: float | None = None,
    **unknown_options: Any,
) -> optimize.OptimizeResult:
    """Powell's conjugate-direction search as the thesis's Appendix E states it.

    A custom method for :func:`scipy.optimize.minimize` (``method=minimize_powell_thesis``).
    Each stage ``k`` (Appendix E):

    * **Step 1**: minimise ``J`` along each of the ``n`` directions in turn from the last
      point, with :func:`~hoverlib.ident.search.coggins_line_search`, giving ``z_1 .. z_n``;
    * **Step 2**: take the extra point ``2 z_n - z_0``;
    * **Step 3**: with ``Delta`` the largest single decrease (direction ``m``),
      ``J1 = J(z_0)``, ``J2 = J(z_n)``, ``J3 = J(2 z_n - z_0)``, test
      ``J3 >= J1`` or ``(J1 - 2 J2 + J3)(J1 - J2 - Delta)^2 >= 0.5 Delta (J1 - J3)^2``;
    * **Step 4**: if the test is *not* satisfied, search along ``s = z_n - z_0`` from
      ``z_n``, start the next stage there, and replace direction ``m`` by ``s``
      (``[s_1..s_(m-1), s_(m+1)..s_n, s]``); otherwise keep the directions and start the
      next stage from ``z_n``;
    * **Step 5**: stop when every parameter changed over the stage by less than
      ``xtol`` relative to its size (``|dz_i| < xtol max(|z_i|, 1)``; the ``max(., 1)``
      guard, not in the thesis, handles parameters near zero) or ``||z_n - z_0|| <= 0.1
      xtol``.

    Parameters
    ----------
    fun, x0, args, callback
        As for :func:`scipy.optimize.minimize`.
    xtol : float
        The ``epsilon`` of Step 5.
    ftol : float
        Also stop when a stage reduces ``J`` by less than ``ftol |J|`` (a guard, not in the
        thesis).
    maxiter, maxfev : int, optional
        Maximum stages (default ``100 n``) and function evaluations (default ``4000 n``).
    step : float
        Initial step of the line searches (later steps adapt to the previous ``lambda``).
    line_tol : float
        Relative tolerance of :func:`~hoverlib.ident.search.coggins_line_search`.
    test : {"powell1964", "printed"}
        ``"powell1964"`` uses ``(J1 - J2 - Delta)**2`` as in Powell (1964) and
        Himmelblau (1972); ``"printed"`` uses ``(J1 - J2 - Delta)`` without the square, as
        the thesis's Appendix E writes it (a slip: the two sides then differ in dimension).
    tol : float, optional
        From ``minimize(tol=...)``: sets ``xtol``.

    Returns
    -------
    scipy.optimize.OptimizeResult
        ``x, fun, nfev, nit, success, status, message, direc`` (final directions) and
        ``n_replaced`` (how many stages replaced a direction).
    """
    if tol is not None:
        xtol = tol
    if test not in ("powell1964", "printed"):
        raise ValueError(f"test must be 'powell1964' or 'printed', not {test!r}")
    x = _check_x0(x0)
    n = x.size
    maxiter = 100 * n if maxiter is None else maxiter
    maxfev = 4000 * n if maxfev is None else maxfev
    nfev = 0

    def f(z: np.ndarray) -> float:
        nonlocal nfev
        nfev += 1
        v = float(fun(z, *args))
        return v if np.isfinite(v) else np.inf

    def line(z: np.ndarray, fz: float, s: np.ndarray, d0: float) -> tuple[float, float]:
        nonlocal nfev
        lam, fl, k = coggins_line_search(lambda a: fun(z + a * s, *args), fz, d0, tol=line_tol)
        nfev += k
        return lam, fl

    direc = np.eye(n)
    steps = np.full(n, step)
    fx = f(x)
    status, message = 1, "Maximum number of stages exceeded."
    n_replaced = 0
    nit = 0
    for stage in range(1, maxiter + 1):
        nit = stage
        z0, J1 = x.copy(), fx
        decreases = np.zeros(n)
        for i in range(n):  # Step 1
            lam, fl = line(x, fx, direc[i], steps[i])
            decreases[i] = fx - fl
            if fl < fx:
                x = x + lam * direc[i]
                fx = fl
            steps[i] = min(max(2 * abs(lam), 1e-3 * line_tol), step) if lam != 0 else steps[i]
        zn, J2 = x.copy(), fx
        m = int(np.argmax(decreases))  # Step 3A
        delta = decreases[m]
        ze = 2 * zn - z0  # Step 2
        J3 = f(ze)
        if test == "powell1964":
            cond = (J1 - 2 * J2 + J3) * (J1 - J2 - delta) ** 2 >= 0.5 * delta * (J1 - J3) ** 2
        else:
            cond = (J1 - 2 * J2 + J3) * (J1 - J2 - delta) >= 0.5 * delta * (J1 - J3) ** 2
        s = zn - z0
        ns = float(np.linalg.norm(s))
        if not (J3 >= J1 or cond) and ns > 0:  # Step 4
            s = s / ns
            lam, fl = line(zn, J2, s, min(ns, step))
            if fl < fx:
                x, fx = zn + lam * s, fl
            direc = np.vstack([np.delete(direc, m, axis=0), s])
            steps = np.append(np.delete(steps, m), min(max(abs(lam), 1e-3 * line_tol), step))
            n_replaced += 1
        if callback is not None:
            callback(np.copy(x))
        dz = x - z0  # Step 5
        if np.all(np.abs(dz) < xtol * np.maximum(np.abs(z0), 1.0)) or ns <= 0.1 * xtol:
            status, message = 0, "Optimization terminated successfully (Step 5 criterion)."
            break
        if J1 - fx <= ftol * abs(J1):
            status, message = 0, "Optimization terminated successfully (no decrease in a stage)."
            break
        if nfev >= maxfev:
            status, message = 2, "Maximum number of function evaluations exceeded."
            break
    return optimize.OptimizeResult(
        x=x,
        fun=fx,
        nfev=nfev,
        nit=nit,
        status=status,
        success=status == 0,
        message=message,
        direc=direc,
        n_replaced=n_replaced,
    )


def fd_gradient(
    f: Callable[[np.ndarray], float],
    x: np.ndarray,
    f0: float | None = None,
    *,
    scheme: str = "central",
) -> np.ndarray:
    """Finite-difference gradient of ``f`` at ``x``.

    ``scheme="central"`` uses ``(f(x+h e_i) - f(x-h e_i)) / 2h`` with
    ``h = eps**(1/3) * max(1, |x_i|)``; ``"forward"`` uses ``(f(x+h e_i) - f0) / h``
    with ``h = sqrt(eps) * max(1, |x_i|)`` (``f0 = f(x)`` is evaluated if not given).
    """
    x = np.asarray(x, dtype=float)
    g = np.empty_like(x)
    if scheme == "central":
        hs = np.finfo(float).eps ** (1 / 3) * np.maximum(1.0, np.abs(x))
        for i, h in enumerate(hs):
            e = np.zeros_like(x)
            e[i] = h
            g[i] = (f(x + e) - f(x - e)) / (2 * h)
    elif scheme == "forward":
        if f0 is None:
            f0 = f(x)
        hs = np.sqrt(np.finfo(float).eps) * np.maximum(1.0, np.abs(x))
        for i, h in enumerate(hs):
            e = np.zeros_like(x)
            e[i] = h
            g[i] = (f(x + e) - f0) / h
    else:
        raise ValueError(f"fd scheme must be 'central' or 'forward', not {scheme!r}")
    return g


def minimize_dfp(
    fun: Callable,
    x0: np.ndarray,
    args: tuple = (),
    jac: Callable | None = None,
    callback: Callable | None = None,
    gtol: float = 1e-6,
    xtol: float = 1e-12,
    ftol: float = 0.0,
    maxiter: int | None = None,
    maxfev: int | None = None,
    fd: str = "central",
    c2: float = 0.1,
    tol: float | None = None,
    **unknown_options,
) -> optimize.OptimizeResult:
    """Minimise ``fun`` by the Davidon-Fletcher-Powell method (thesis section 3.2.6).

    A custom method for :func:`scipy.optimize.minimize`
    (``minimize(f, x0, method=minimize_dfp, options={...})``); it can also be
    called directly.

    Parameters
    ----------
    fun : callable
        ``fun(x, *args) -> float``.
    x0 : array_like
        Start point.
    args : tuple
        Extra arguments of ``fun`` and ``jac``.
    jac : callable, optional
        Gradient ``jac(x, *args)``. If omitted (or not callable) the gradient is
        estimated by finite differences (``fd`` scheme); those evaluations are
        counted in ``nfev``.
    callback : callable, optional
        Called as ``callback(xk)`` after each iteration.
    gtol : float
        Stop when ``max_i |g_i| max(|x_i|, 1) <= gtol |J|``: no parameter can change ``J``
        by more than the fraction ``gtol`` per unit relative change (scale-free in ``J``).
    xtol : float
        Stop when the step is below ``xtol * (1 + ||x||)``.
    ftol : float
        Stop when the relative decrease of ``fun`` in one iteration is below ``ftol``.
    maxiter : int, optional
        Maximum iterations (default ``200 * len(x0)``).
    maxfev : int, optional
        Maximum function evaluations (default unlimited).
    fd : {"central", "forward"}
        Finite-difference scheme when ``jac`` is not given.
    c2 : float
        Curvature constant of the strong Wolfe conditions. DFP, unlike BFGS, needs a
        fairly exact line search; the default 0.1 (not BFGS's 0.9) is what makes it
        converge on Rosenbrock's function in tens rather than hundreds of iterations.
    tol : float, optional
        Passed by :func:`scipy.optimize.minimize`'s ``tol``; sets ``gtol``.

    Returns
    -------
    scipy.optimize.OptimizeResult
        ``x, fun, jac, hess_inv, nfev, njev, nit, success, status, message``.

    Examples
    --------
    >>> from scipy.optimize import minimize, rosen
    >>> res = minimize(rosen, [-1.2, 1.0], method=minimize_dfp)
    >>> bool(res.success), [round(float(v), 4) for v in res.x]
    (True, [1.0, 1.0])
    """
    if tol is not None:
        gtol = tol
    if fd not in ("central", "forward"):
        raise ValueError(f"fd scheme must be 'central' or 'forward', not {fd!r}")
    x = _check_x0(x0)
    n = x.size
    if maxiter is None:
        maxiter = 200 * n
    counts = {"f": 0, "g": 0}

    def f(z: np.ndarray) -> float:
        counts["f"] += 1
        return float(fun(z, *args))

    if callable(jac):

        def grad(z: np.ndarray, fz: float | None = None) -> np.ndarray:
            counts["g"] += 1
            return np.asarray(jac(z, *args), dtype=float).ravel()

    else:

        def grad(z: np.ndarray, fz: float | None = None) -> np.ndarray:
            counts["g"] += 1
            return fd_gradient(f, z, fz, scheme=fd)

    fx = f(x)
    g = grad(x, fx)
    H = np.eye(n)
    old_old_fval = fx + np.linalg.norm(g) / 2  # as scipy BFGS: first step of length ~1
    status, message = 1, "Maximum number of iterations exceeded."
    nit = 0
    first = True
    for nit in range(1, maxiter + 1):
        if np.max(np.abs(g) * np.maximum(np.abs(x), 1.0)) <= gtol * abs(fx):
            status, message = 0, "Optimization terminated successfully (relative gradient below gtol)."
            nit -= 1
            break
        if maxfev is not None and counts["f"] >= maxfev:
            status, message = 2, "Maximum number of function evaluations exceeded."
            break
        p = -H @ g
        if g @ p >= 0:  # not a descent direction: restart with steepest descent
            H = np.eye(n)
            p = -g
        # Wolfe line search; its own gradient calls are counted by ``grad``. Its
        # "did not converge" warning is not shown: the Armijo fallback handles that case.
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message="The line search algorithm")
            alpha, _, _, f_new, _, g_new = optimize.line_search(
                f, lambda z: grad(z), x, p, gfk=g, old_fval=fx, old_old_fval=old_old_fval, c2=c2
            )
        if alpha is None or f_new is None or not np.isfinite(f_new):
            alpha, f_new = _armijo(f, x, p, fx, g @ p)
            if alpha is None:
                if not np.allclose(H, np.eye(n)):
                    H = np.eye(n)  # retry once from steepest descent
                    continue
                status, message = 3, "Line search failed to find a lower point."
                break
            g_new = None
        x_new = x + alpha * p
        if g_new is None:
            g_new = grad(x_new, f_new)
        g_new = np.asarray(g_new, dtype=float)
        s = x_new - x
        yv = g_new - g
        sy = s @ yv
        if sy > 1e-12 * np.linalg.norm(s) * np.linalg.norm(yv):
            if first:
                H = (sy / (yv @ yv)) * np.eye(n)
                first = False
            Hy = H @ yv
            H = H + np.outer(s, s) / sy - np.outer(Hy, Hy) / (yv @ Hy)
        old_old_fval, fx_old = fx, fx
        x, fx, g = x_new, f_new, g_new
        if callback is not None:
            callback(np.copy(x))
        if np.linalg.norm(s) <= xtol * (1 + np.linalg.norm(x)):
            status, message = 0, "Optimization terminated successfully (step below xtol)."
            break
        if ftol > 0 and fx_old - fx <= ftol * max(abs(fx_old), 1e-300):
            status, message = 0, "Optimization terminated successfully (decrease below ftol)."
            break
    return optimize.OptimizeResult(
        x=x,
        fun=fx,
        jac=g,
        hess_inv=H,
        nfev=counts["f"],
        njev=counts["g"],
        nit=nit,
        status=status,
        success=status == 0,
        message=message,
    )


def _armijo(
    f: Callable[[np.ndarray], float], x: np.ndarray, p: np.ndarray, f0: float, slope: float
) -> tuple[float | None, float | None]:
    """Backtracking Armijo line search (fallback when the Wolfe search fails)."""
    alpha = 1.0
    for _ in range(60):
        fa = f(x + alpha * p)
        if np.isfinite(fa) and fa <= f0 + 1e-4 * alpha * slope:
            return alpha, fa
        alpha *= 0.5
    return None, None
