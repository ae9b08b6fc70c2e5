"""hoverlib.ident.experiment (the one experiment type) and hoverlib.ident.start_estimate (SRIVC)."""

from __future__ import annotations

import control
import numpy as np
import pytest

from hoverlib import lti
from hoverlib.ident import start_estimate
from hoverlib.ident.experiment import Experiment, as_array, random_binary_input

T = np.arange(20) * 0.01


U = np.ones(20)


def test_experiment_unpacks_windows_and_weights():
    e = Experiment(T, U, {"a": T, "b": 2 * T}, inputs={"b": 2 * U}, hold="foh", name="x")
    t, u, y = e["b"]
    assert np.array_equal(u, 2 * U) and np.array_equal(y, 2 * T) and e["b"].hold == "foh"
    w = e.window(start=0.05)
    assert w.t[0] == 0 and w.t.size == 15 and np.allclose(w.traces["a"], T[5:])
    assert np.all(e.weighted_from(0.05).weights_of("a")[:5] == 0)
    assert e.dt == pytest.approx(0.01) and not e.surrogate
    with pytest.raises(ValueError, match="pick one"):
        t, u, y = e
    assert random_binary_input(25, 3, samples_per_level=10).size == 25


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: Experiment(T, U, T[:-1]), "samples but t has"),
        (lambda: Experiment(T[:2], U[:2], T[:2]), "at least 3"),
        (lambda: Experiment(T[::-1], U, T), "uniformly spaced"),
        (lambda: Experiment(T, U, {"a": T}, inputs={"b": U}), "unknown trace"),
        (lambda: Experiment(T, U, {"a": T}, weights={"a": -U}), "non-negative"),
        (lambda: Experiment(T, U, T, hold="cubic"), "hold"),
        (lambda: Experiment(T, U, T, noise=-1.0), "noise"),
        (lambda: Experiment(T, U, {}), "no trace"),
        (lambda: Experiment(T, U, T).window(start=1.0), "fewer than 3"),
        (lambda: Experiment(T, U, T).noise_sd, "not a surrogate"),
        (lambda: as_array(np.ones((2, 2)), "x"), "one-dimensional"),
        (lambda: as_array(["a"], "x"), "real numbers"),
        (lambda: random_binary_input(0, 1), "positive integers"),
        (lambda: random_binary_input(5, 1, samples_per_level=0), "positive integers"),
    ],
)
def test_experiment_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: start_estimate.start_estimate([Experiment(T, U, 1 - np.exp(-T))], 2, 1), "improper"),
        (lambda: start_estimate.stabilise("G"), "TransferFunction"),
    ],
)
def test_start_estimate_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_stabilise_reflects_and_keeps_dc_gain():
    g = start_estimate.stabilise(control.tf([2.0], [1.0, -1.0, 4.0]))
    assert np.all(lti.zpk_data(g)[1].real < 0)
    assert control.dcgain(g) == pytest.approx(0.5)
