"""Tests of hoverlib.craft.control_system: the interconnections of Figs 2.3, 2.5 and 2.6."""

from __future__ import annotations

import math
from pathlib import Path

import control
import numpy as np
import pytest
from bad_input import NAN, TF1, Case, check

from hoverlib.craft import control_system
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


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "control_system.rigid_skirt_gain.zero_area",
        lambda p: control_system.rigid_skirt_gain(0.0, 69.4),
        r"need area > 0",
    ),
    Case(
        "control_system.rigid_skirt_gain.negative_skirt",
        lambda p: control_system.rigid_skirt_gain(1.039, 28.8, -1.0),
        r"skirt mass >= 0",
    ),
    Case(
        "control_system.rigid_skirt_gain.nan",
        lambda p: control_system.rigid_skirt_gain(NAN, 69.4),
        r"area_m2 must be finite",
    ),
    Case(
        "control_system.named.mimo",
        lambda p: control_system.named(control.tf([[[1.0], [1.0]]], [[[1.0, 1.0], [1.0, 2.0]]]), "G", "a", "b"),
        r"block 'G' must be SISO",
    ),
    Case(
        "control_system.named.not_a_system",
        lambda p: control_system.named(3.0, "G", "a", "b"),
        r"block 'G' must be a python-control system, got float",
    ),
    Case(
        "control_system.inner_loop.not_a_system",
        lambda p: control_system.inner_loop(1.0, TF1, TF1, k_p=1.0),
        r"g_alpha must be a python-control system",
    ),
    Case(
        "control_system.inner_loop.transducer_not_a_system",
        lambda p: control_system.inner_loop(TF1, TF1, TF1, k_p=1.0, g_t=3.0),
        r"g_t must be a python-control system",
    ),
    Case(
        "control_system.inner_loop.nan_gain",
        lambda p: control_system.inner_loop(TF1, TF1, TF1, k_p=NAN),
        r"k_p must be finite",
    ),
    Case(
        "control_system.inner_loop.non_proper",
        lambda p: control_system.inner_loop(control.tf([1.0, 1.0, 1.0], [1.0, 1.0]), TF1, TF1, k_p=1.0),
        r"non-proper",
    ),
    Case(
        "control_system.craft_cushion.not_a_system",
        lambda p: control_system.craft_cushion(TF1, "G_hc"),
        r"g_hc must be a python-control system, got str",
    ),
    Case(
        "control_system.heave_control_system.nan_gain",
        lambda p: control_system.heave_control_system(TF1, TF1, TF1, TF1, TF1, k_p=1.0, k_a=NAN),
        r"k_a must be finite",
    ),
    Case(
        "control_system.heave_control_system.accelerometer_not_a_system",
        lambda p: control_system.heave_control_system(TF1, TF1, TF1, TF1, TF1, k_p=1.0, k_a=1.0, g_a=2.0),
        r"g_a must be a python-control system",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
