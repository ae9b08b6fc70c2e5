"""Tests of hoverlib.craft.control_system: the interconnections of Figs 2.3, 2.5 and 2.6."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

from hoverlib.craft import control_system as cs
from hoverlib.thesis import models


def test_rigid_skirt_gain_is_area_over_mass() -> None:
    assert cs.rigid_skirt_gain(1.039, 69.4) == pytest.approx(1.039 / 69.4, rel=1e-15)


def test_inner_loop_closes_the_pressure_feedback() -> None:
    """Static gains: P_c per servo command k_LC open, k_LC / (1 + k_p k_LC) closed (the blocks at unit static gain)."""
    g = [control.tf([1.0], [0.01, 1.0]), control.tf([2.0], [0.02, 1.0]), control.tf([0.5], [0.05, 1.0])]
    open_loop = cs.inner_loop(*g, k_p=0.0)
    closed = cs.inner_loop(*g, k_p=3.0)
    k = 2.0 * 0.5
    assert float(np.real(control.dcgain(open_loop))[2, 0]) == pytest.approx(k)
    assert float(np.real(control.dcgain(closed))[2, 0]) == pytest.approx(k / (1 + 3.0 * k), rel=1e-9)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: cs.rigid_skirt_gain(1.0, 0.0), "hull mass"),
        (lambda: cs.inner_loop(models.G_alpha(), models.G_alphaL(), models.G_LC(), k_p=math.inf), "k_p"),
        (lambda: cs.named(control.tf([[[1.0], [1.0]]], [[[1.0, 1.0], [1.0, 2.0]]]), "x", "u", "y"), "SISO"),
        (lambda: cs.craft_cushion("G_ch", control.tf([1.0], [1.0])), "python-control"),
    ],
)
def test_control_system_bad_input(call, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        call()
