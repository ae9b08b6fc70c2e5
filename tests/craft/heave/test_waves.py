"""Tests of hoverlib.craft.heave.waves: the whirling arm's solid waves, runs over them, the rms reduction."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from bad_input import IMPROPER, NAN, UNSTABLE, Case, check

from hoverlib.craft import heave


def test_wave_train_geometry() -> None:
    t = np.linspace(0, 2, 4001)
    w = heave.wave_train(t, 10.0, 3, speed_ft_s=25.0, t_start=0.1)
    assert w.encounter_frequency == pytest.approx(2 * np.pi * 2.5)
    assert w.t_end == pytest.approx(0.1 + 30 / 25)
    assert w.h.max() == pytest.approx(1.0, abs=1e-4) and w.h.min() == 0.0
    # derivatives consistent with the height
    np.testing.assert_allclose(np.gradient(w.h, t)[100:-100], w.dh[100:-100], atol=0.05)
    assert np.all(w.h[t > w.t_end + 1e-9] == 0)
    with pytest.raises(ValueError, match="n_waves"):
        heave.wave_train(t, 10.0, 0)


def test_pitching_transient_stops_after_one_cushion_length() -> None:
    t = np.linspace(0, 1, 2001)
    w = heave.wave_train(t, 3.3, 6, t_start=0.05)
    p = heave.pitching_transient(w, amplitude=2.0)
    t_a = 0.05 + heave.CUSHION_LENGTH_FT / heave.ARM_SPEED_FT_S
    assert np.all(p[t >= t_a] == 0) and np.all(p[t < 0.05] == 0)
    assert np.max(np.abs(p)) <= 2.0 and np.max(np.abs(p)) > 1.0


def test_rms_reduction_of_a_system_against_itself_is_zero_and_long_runs_tend_to_steady_state() -> None:
    g = heave.wave_acceleration()
    np.testing.assert_allclose(heave.rms_reduction(g, g, [10.0, 40.0]), 0.0, atol=1e-12)
    cl = heave.closed_loop(heave.flat_plate_plant(), gain=1.0, lag_pole=10.0, disturbance=g)
    v = 40.0
    w = heave.encounter_frequency(v)
    steady = 1 - abs(complex(cl(1j * w))) / abs(complex(g(1j * w)))
    run = heave.rms_reduction(cl, g, [v], n_waves=40)[0]
    assert run == pytest.approx(steady, abs=0.02)


@pytest.mark.parametrize(
    ("func", "args", "kw", "match"),
    [
        (heave.sinusoidal_ground, (0.0, 10.0), {}, "amplitude"),
        (heave.sinusoidal_ground, (1.0, -10.0), {}, "omega_e"),
        (heave.sinusoidal_ground, (float("nan"), 10.0), {}, "amplitude"),
        (heave.encounter_frequency, (0.0,), {}, "positive"),
        (heave.encounter_frequency, (25.0, -10.0), {}, "positive"),
        (heave.wave_run, (heave.wave_acceleration(), 0.0), {}, "speed"),
        (heave.wave_run, (heave.wave_acceleration(), 25.0), {"fs_hz": 0.0}, "fs_hz"),
        (heave.rms_reduction, (heave.wave_acceleration(), heave.wave_acceleration(), [25.0, -1.0]), {}, "speed"),
    ],
)


def test_wave_bad_input(func, args, kw, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        func(*args, **kw)


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "heave.wave_train.zero_wavelength",
        lambda p: heave.wave_train(np.linspace(0, 1, 11), 0.0, 1),
        r"must be positive",
    ),
    Case(
        "heave.wave_train.no_waves",
        lambda p: heave.wave_train(np.linspace(0, 1, 11), 10.0, 0),
        r"n_waves must be at least 1",
    ),
    Case(
        "heave.wave_train.zero_height",
        lambda p: heave.wave_train(np.linspace(0, 1, 11), 10.0, 1, height=0.0),
        r"height",
    ),
    Case(
        "heave.wave_train.nan_time",
        lambda p: heave.wave_train(np.array([0.0, NAN]), 10.0, 1),
        r"NaN|finite",
    ),
    Case(
        "heave.pitching_transient.zero_length",
        lambda p: heave.pitching_transient(
            heave.wave_train(np.linspace(0, 1, 11), 3.3, 2), amplitude=1.0, length_ft=0.0
        ),
        r"length_ft must be positive",
    ),
    Case(
        "heave.wave_train.negative_height",
        lambda p: heave.wave_train(np.linspace(0, 1, 11), 10.0, 1, height=-1.0),
        r"wave height must be finite and positive",
    ),
    Case("heave.wave_train.empty_time", lambda p: heave.wave_train(np.array([]), 10.0, 1), r"t is empty"),
    Case(
        "heave.wave_train.nan_speed",
        lambda p: heave.wave_train(np.linspace(0, 1, 11), 10.0, 1, speed_ft_s=NAN),
        r"speed_ft_s must be positive and finite",
    ),
    Case(
        "heave.pitching_transient.nan_amplitude",
        lambda p: heave.pitching_transient(heave.wave_train(np.linspace(0, 1, 11), 3.3, 2), amplitude=NAN),
        r"amplitude and phase must be finite",
    ),
    Case(
        "heave.pitching_transient.not_a_wave",
        lambda p: heave.pitching_transient("wave", amplitude=1.0),
        r"wave must be a WaveTrain",
    ),
    Case(
        "heave.sinusoidal_ground.zero_frequency",
        lambda p: heave.sinusoidal_ground(1.0, 0.0),
        r"omega_e must be positive and finite",
    ),
    Case(
        "heave.encounter_frequency.negative_wavelength",
        lambda p: heave.encounter_frequency(25.0, -1.0),
        r"speed and wavelength must be positive and finite",
    ),
    Case(
        "heave.wave_run.unstable",
        lambda p: heave.wave_run(UNSTABLE, 25.0),
        r"sys is not stable .* closed right half-plane",
    ),
    Case("heave.wave_run.improper", lambda p: heave.wave_run(IMPROPER, 25.0), r"sys is not proper"),
    Case("heave.wave_run.zero_speed", lambda p: heave.wave_run(heave.flat_plate_heave(), 0.0), r"speed_ft_s must be"),
    Case(
        "heave.wave_run.negative_lead",
        lambda p: heave.wave_run(heave.flat_plate_heave(), 25.0, lead_s=-1.0),
        r"lead_s and tail_s must be finite and non-negative",
    ),
    Case(
        "heave.rms_reduction.no_speeds",
        lambda p: heave.rms_reduction(heave.flat_plate_heave(), heave.flat_plate_heave(), []),
        r"speeds_ft_s is empty",
    ),
    Case(
        "heave.rms_reduction.unstable",
        lambda p: heave.rms_reduction(UNSTABLE, heave.flat_plate_heave(), [25.0]),
        r"sys is not stable",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
