"""hoverlib.lti.factors (the factored form, roots) and hoverlib.lti.reference (extended-precision responses)."""

from __future__ import annotations

import control
import numpy as np
import pytest

from hoverlib.lti import factors, reference
from hoverlib.thesis import models


def test_zpk_printed_form_of_eq_7_1():
    pr = factors.ZPK.from_tf(models.G_alpha()).printed()
    np.testing.assert_allclose(pr.real_zeros, [19.6], rtol=1e-12)
    np.testing.assert_allclose(pr.real_poles, [13.2, 156.2], rtol=1e-12)
    np.testing.assert_allclose(pr.pole_quads, [(102.7, 44799), (95.74, 135590)], rtol=1e-12)
    z, p, k = factors.ZPK.from_tf(models.G_LC())
    assert k == 1.0 and z.size == 1 and p.size == 2


def test_roots_of_widely_scaled_coefficients():
    den = models.G_alpha().den[0][0]
    r = factors.roots(den)
    expected = np.concatenate([np.roots(f) for f in models.FACTORS["7.1"][1]])
    assert factors.pole_error(factors.ZPK([], r, 1.0), factors.ZPK([], expected, 1.0)) < 1e-12
    assert factors.roots([1.0, 0.0, 0.0]).tolist() == [0j, 0j]


def test_mp_reference_agrees_with_closed_forms():
    t = np.arange(50) * 0.1
    y = reference.mp_response([1.0], [1.0, 2.0, 1.0], 0.1, 50, "step")  # 1/(s+1)^2
    np.testing.assert_allclose(y, 1 - np.exp(-t) * (1 + t), rtol=0, atol=1e-15)
    yi = reference.mp_response([1.0], [1.0, 1.0], 0.1, 50, "impulse")
    np.testing.assert_allclose(yi, np.exp(-t), rtol=1e-14)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: factors.split_conjugates([-1 + 1j]), "no partner"),
        (lambda: factors.split_conjugates([np.nan]), "NaN"),
        (lambda: factors.ZPK([-1.0, -2.0], [-1.0], 1.0), "improper"),
        (lambda: factors.ZPK([], [-1.0], np.inf), "gain"),
        (lambda: factors.check_zpk([], [-1.0], "k"), "gain k"),
        (lambda: factors.zpk_data("G"), "TransferFunction"),
        (lambda: factors.siso_coefficients(control.tf([1, 0, 0], [1, 1])), "not proper"),
        (lambda: factors.siso_coefficients(control.tf([1], [1, 1], 0.1)), "continuous-time"),
        (lambda: factors.pole_error("G", models.G_LC()), "TransferFunction"),
    ],
)
def test_factors_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


T = np.arange(50) * 0.1


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: reference.mp_response([1.0], [1.0], 0.1, 5), "order at least 1"),
        (lambda: reference.mp_response([1.0, 0, 0], [1.0, 1.0], 0.1, 5), "proper"),
        (lambda: reference.mp_response([1.0], [1.0, 1.0], 0.1, 5, "ramp"), "input must be"),
        (lambda: reference.mp_response([1.0], [1.0, 1.0], 0.1, 5, "sampled"), "needs u"),
        (lambda: reference.mp_response([1.0], [1.0, 1.0], 0.1, 5, "sampled", np.ones(5), "cubic"), "hold"),
        (lambda: reference.extended_precision_response([[1, 2, 3, 4]], [[1, 1]], T), "not linear or quadratic"),
        (lambda: reference.extended_precision_response([], [[1, 1]], T, "ramp"), "input must be"),
    ],
)
def test_reference_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()
