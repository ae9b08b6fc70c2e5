"""The transmission-line model of Appendix B (hoverlib.craft.transmission_line)."""

from __future__ import annotations

from pathlib import Path

import pytest
from bad_input import NAN, Case, check

from hoverlib.craft import transmission_line

# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "transmission_line.air_density.below_absolute_zero",
        lambda p: transmission_line.air_density(-300.0, 101325.0),
        r"absolute temperature must be finite and positive",
    ),
    Case(
        "transmission_line.air_density.nan",
        lambda p: transmission_line.air_density(NAN, 101325.0),
        r"temperature_c must be finite",
    ),
    Case(
        "transmission_line.speed_of_sound.negative_absolute_pressure",
        lambda p: transmission_line.speed_of_sound(-2e5, 101325.0, 1.225),
        r"P_c \+ P_A must be finite and positive",
    ),
    Case(
        "transmission_line.characteristic_impedance.zero_c",
        lambda p: transmission_line.characteristic_impedance(1.225, 0.0, 0.087),
        r"c must be finite and positive",
    ),
    Case(
        "transmission_line.line_delay.zero_length",
        lambda p: transmission_line.line_delay(0.0, 343.0),
        r"length_m must be finite and positive",
    ),
    Case("transmission_line.v1.negative_r_l", lambda p: transmission_line.v1(49.0, 255.0, 214.0, -1.0), r"r_l must be"),
    Case("transmission_line.v1.nan", lambda p: transmission_line.v1(NAN, 255.0, 214.0, 10.0), r"z_c must be finite"),
    Case("transmission_line.v2.nan_r_l", lambda p: transmission_line.v2(49.0, 214.0, NAN), r"r_l must be finite"),
    Case(
        "transmission_line.v2.zero_r_f",
        lambda p: transmission_line.v2(49.0, 0.0, 10.0),
        r"r_f must be finite and positive",
    ),
    Case(
        "transmission_line.static_gain.negative_r_l",
        lambda p: transmission_line.static_gain(9.48, 255.0, -1.0, 214.0),
        r"r_l must be non-negative",
    ),
    Case(
        "transmission_line.static_gain.nan",
        lambda p: transmission_line.static_gain(NAN, 255.0, 10.0, 214.0),
        r"c_alpha must be finite",
    ),
    Case(
        "transmission_line.simple_lumped_gain.zero_r_c",
        lambda p: transmission_line.simple_lumped_gain(0.0, 9.48, 214.0),
        r"r_c must be finite and positive",
    ),
    Case(
        "transmission_line.simple_lumped_time_constant.zero_volume",
        lambda p: transmission_line.simple_lumped_time_constant(0.0, 2200.0, 1.4e5),
        r"volume_m3 must be finite and positive",
    ),
    Case(
        "transmission_line.exact_response.negative_frequency",
        lambda p: transmission_line.exact_response([-1.0], 21.2, 1.27, 0.446, 0.0042),
        r"omega must be finite and non-negative",
    ),
    Case(
        "transmission_line.exact_response.empty",
        lambda p: transmission_line.exact_response([], 21.2, 1.27, 0.446, 0.0042),
        r"omega is empty",
    ),
    Case(
        "transmission_line.exact_response.nan_v1",
        lambda p: transmission_line.exact_response([10.0], 21.2, NAN, 0.446, 0.0042),
        r"v_1 must be finite and positive",
    ),
    Case(
        "transmission_line.first_order_model.nan_gain",
        lambda p: transmission_line.first_order_model(NAN, 1.27, 0.446, 0.0042),
        r"gain must be finite",
    ),
    Case(
        "transmission_line.second_order_model.nan_gain",
        lambda p: transmission_line.second_order_model(NAN, 1.27, 0.446, 0.0042),
        r"gain must be finite",
    ),
    Case(
        "transmission_line.first_order_model.zero_v2",
        lambda p: transmission_line.first_order_model(21.2, 1.27, 0.0, 0.0042),
        r"v_2 must be finite and positive",
    ),
    Case(
        "transmission_line.simple_lumped_model.zero_tau",
        lambda p: transmission_line.simple_lumped_model(22.6, 0.0),
        r"tau_s must be finite and positive",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
