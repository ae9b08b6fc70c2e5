"""The thesis's transfer functions (hoverlib.thesis.models) against the printed factors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from bad_input import NAN, Case, check

from hoverlib.thesis import models


def _sorted(x: np.ndarray) -> np.ndarray:
    return np.sort_complex(np.asarray(x, dtype=complex))


def test_g_alpha_poles_and_zero_eq_7_1() -> None:
    g = models.G_alpha()
    expected = np.concatenate([[-13.2, -156.2], np.roots([1, 95.74, 135590]), np.roots([1, 102.7, 44799])])
    np.testing.assert_allclose(_sorted(g.poles()), _sorted(expected), rtol=1e-10)
    np.testing.assert_allclose(g.zeros(), [-19.6], rtol=1e-12)
    # DC gain by hand: 19.6 / (13.2 * 156.2 * 135590 * 44799)
    assert g.dcgain() == pytest.approx(19.6 / (13.2 * 156.2 * 135590 * 44799), rel=1e-12)


def test_g_alphal_and_g_lc_eqs_7_2_7_3() -> None:
    np.testing.assert_allclose(_sorted(models.G_LC().poles()), _sorted(np.roots([1, 322.5, 9082.6])), rtol=1e-12)
    np.testing.assert_allclose(models.G_LC().zeros(), [-426.5])
    z = _sorted(models.G_alphaL().zeros())
    np.testing.assert_allclose(z, _sorted(np.concatenate([[-473.7], np.roots([1, 8916.7, 250936.4])])), rtol=1e-10)


def test_characteristic_polynomials() -> None:
    np.testing.assert_allclose(np.roots(models.C_7_10)[0], -1000.0)
    np.testing.assert_allclose(models.C_7_12, [1, 24, 520, 3800])


@pytest.mark.parametrize(
    ("quad", "zeta", "wn"),
    [
        (models.C_7_11, 10.92 / 52, 26.0),
        ([1, 14, 380], 14 / (2 * np.sqrt(380)), np.sqrt(380)),
        ([1, 9.6, 576], 0.2, 24.0),
    ],
)
def test_zeta_wn(quad: list[float], zeta: float, wn: float) -> None:
    z, w = models.zeta_wn(quad)
    assert z == pytest.approx(zeta) and w == pytest.approx(wn)


def test_zeta_wn_rejects_unstable() -> None:
    with pytest.raises(ValueError, match="not a stable"):
        models.zeta_wn([1, 2, -3])


def test_g_ch_section_7_1_6() -> None:
    z, w = models.zeta_wn(models.G_ch().den[0][0])
    assert (z, w) == pytest.approx((0.7, 75.0))
    assert models.G_ch().dcgain() == pytest.approx(1.0)


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("models.zeta_wn.wrong_length", lambda p: models.zeta_wn([1.0, 2.0]), r"quadratic .* 3 coefficients"),
    Case(
        "models.zeta_wn.unstable_constant",
        lambda p: models.zeta_wn([1.0, 2.0, -3.0]),
        r"not a stable monic second-order factor",
    ),
    Case("models.zeta_wn.nan", lambda p: models.zeta_wn([1.0, NAN, 4.0]), r"not finite"),
    Case("models.G_ch.zero_wn", lambda p: models.G_ch(wn=0.0), r"wn must be positive"),
    Case("models.G_ch.negative_zeta", lambda p: models.G_ch(zeta=-0.1), r"zeta must be .*non-negative"),
    Case("models.G_ch.nan", lambda p: models.G_ch(wn=NAN), r"wn must be positive and finite"),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
