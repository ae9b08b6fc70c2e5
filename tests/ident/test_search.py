"""Tests of hoverlib.ident.search: the Appendix E Powell procedure, its Coggins line search, and DFP (section 3.2.6)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import optimize

from hoverlib.ident import search


def test_dfp_rosenbrock_vs_bfgs():
    for x0 in ([-1.2, 1.0], [2.0, -1.0, 3.0], np.zeros(5)):
        r = optimize.minimize(optimize.rosen, x0, method=search.minimize_dfp)
        b = optimize.minimize(optimize.rosen, x0, method="BFGS")
        assert r.success and b.success
        assert np.allclose(r.x, 1.0, atol=1e-5) and np.allclose(r.x, b.x, atol=1e-4)
        for key in ("x", "fun", "jac", "hess_inv", "nfev", "njev", "nit", "message"):
            assert key in r
    r = optimize.minimize(optimize.rosen, [-1.2, 1.0], jac=optimize.rosen_der, method=search.minimize_dfp)
    assert np.allclose(r.x, 1.0, atol=1e-6)


def test_dfp_inverse_hessian_on_quadratic():
    A = np.array([[3.0, 1.0], [1.0, 2.0]])
    r = search.minimize_dfp(lambda x: 0.5 * x @ A @ x + 1.0, [1.0, 1.0], jac=lambda x: A @ x)
    assert np.allclose(r.x, 0.0, atol=1e-6)
    assert np.allclose(r.hess_inv, np.linalg.inv(A), atol=1e-5)


@pytest.mark.parametrize("scale", [1e-6, 1.0, 1e6])
def test_dfp_stops_on_a_relative_tolerance(scale):
    """The same search, and the same stop, whatever the units of J (the gradient test is relative)."""
    A = np.diag([1.0, 10.0])
    f = lambda x: scale * (1.0 + (x - 1) @ A @ (x - 1))  # noqa: E731
    r = search.minimize_dfp(f, [0.0, 0.0], gtol=1e-6)
    assert r.success and "relative gradient" in r.message
    assert np.allclose(r.x, 1.0, atol=1e-5)
    ref = search.minimize_dfp(lambda x: 1.0 + (x - 1) @ A @ (x - 1), [0.0, 0.0], gtol=1e-6)
    assert r.nit == ref.nit


def test_powell_thesis_rosenbrock_and_quadratic():
    r = optimize.minimize(optimize.rosen, [-1.2, 1.0], method=search.minimize_powell_thesis)
    assert r.success and np.allclose(r.x, 1.0, atol=1e-4)
    A = np.diag([1.0, 10.0, 100.0])
    q = optimize.minimize(lambda x: (x - 1) @ A @ (x - 1), np.zeros(3), method=search.minimize_powell_thesis)
    assert np.allclose(q.x, 1.0, atol=1e-6)


def test_powell_thesis_printed_test_depends_on_the_scale_of_j():
    """Appendix E's printed Step 3C (unsquared) changes the search with the units of J; Powell's does not."""
    runs = {
        (test, sc): search.minimize_powell_thesis(lambda x, sc=sc: sc * optimize.rosen(x), [-1.2, 1.0], test=test)
        for test in ("powell1964", "printed")
        for sc in (1e-3, 1.0)
    }
    assert runs["powell1964", 1e-3].nit == runs["powell1964", 1.0].nit
    assert runs["powell1964", 1e-3].success and runs["powell1964", 1.0].success
    assert runs["printed", 1e-3].n_replaced < runs["powell1964", 1e-3].n_replaced / 2
    assert runs["printed", 1e-3].nit > 5 * runs["powell1964", 1e-3].nit


def test_coggins_line_search_parabola():
    lam, f, nfev = search.coggins_line_search(lambda a: (a - 3.7) ** 2 + 1, 3.7**2 + 1, 0.1)
    assert abs(lam - 3.7) < 1e-8 and abs(f - 1) < 1e-12 and nfev < 20
    lam, f, _ = search.coggins_line_search(lambda a: (a + 0.3) ** 2, 0.09, 1.0)  # minimum behind
    assert abs(lam + 0.3) < 1e-8


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: search.minimize_powell_thesis(optimize.rosen, [0.0, 0.0], test="other"), "test"),
        (lambda: search.minimize_powell_thesis(optimize.rosen, [0.0, np.nan]), "x0"),
        (lambda: search.minimize_dfp(optimize.rosen, [np.inf, 0.0]), "x0"),
        (lambda: search.minimize_dfp(optimize.rosen, [0.0, 0.0], fd="upwind"), "fd scheme"),
        (lambda: search.coggins_line_search(lambda a: a * a, 0.0, 0.0), "step"),
        (lambda: search.fd_gradient(optimize.rosen, np.zeros(2), scheme="upwind"), "fd scheme"),
    ],
)
def test_search_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()
