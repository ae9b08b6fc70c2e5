"""Tests of hoverlib.craft.lumped_parameter: Appendix A's lumped inner-loop model, and its evaluation."""

from __future__ import annotations

import math
from pathlib import Path

import control
import pytest
from bad_input import LUMP, NAN, Case, check

from hoverlib.craft import lumped_parameter
from hoverlib.craft import lumped_parameter as lp
from hoverlib.thesis import models


def test_lumped_model_is_the_helmholtz_resonator() -> None:
    m = lp.lumped_model(r_h=2000.0, rho=1.225, length_m=1.43, area_m2=0.087, volume_m3=0.125, beta_ef_pa=1.4e5)
    c = math.sqrt(1.4e5 / 1.225)
    assert m.wn == pytest.approx(c * math.sqrt(0.087 / (1.43 * 0.125)))
    assert m.zeta == pytest.approx(0.5 * m.R_h * m.C_h * m.wn)
    # the 63 % rise time of a first-order system is its time constant
    assert lp.rise_time(control.tf([1.0], [0.01, 1.0])) == pytest.approx(0.01, rel=1e-6)


@pytest.mark.parametrize("zeta", [0.05, 0.2265, 0.7, 1.68])
def test_rise_time_is_the_closed_form_second_order_crossing(zeta: float) -> None:
    """The 63 % rise time of Eq A1's form against the textbook step response of a second-order system."""
    from scipy.optimize import brentq

    wn = 240.0
    target = 1 - math.exp(-1)
    if zeta < 1:
        wd = wn * math.sqrt(1 - zeta**2)

        def y(t: float) -> float:
            return 1 - math.exp(-zeta * wn * t) * (math.cos(wd * t) + zeta / math.sqrt(1 - zeta**2) * math.sin(wd * t))
    else:
        r1, r2 = (-zeta * wn + sign * wn * math.sqrt(zeta**2 - 1) for sign in (1, -1))

        def y(t: float) -> float:
            return 1 + (r2 * math.exp(r1 * t) - r1 * math.exp(r2 * t)) / (r1 - r2)

    # the first crossing lies before the first peak (t_p = pi / wd) for an underdamped system
    hi = math.pi / (wn * math.sqrt(1 - zeta**2)) if zeta < 1 else 10 / (zeta * wn - wn * math.sqrt(zeta**2 - 1))
    exact = brentq(lambda t: y(t) - target, 1e-9, hi, xtol=1e-15)
    sys = control.tf([1.0], [1 / wn**2, 2 * zeta / wn, 1.0])
    assert lp.rise_time(sys) == pytest.approx(exact, rel=1e-9)


def test_wall_compliance_slows_the_model_to_the_target() -> None:
    kw = dict(r_h=2000.0, rho=1.225, length_m=1.43, area_m2=0.087, volume_m3=0.125, beta_ef_pa=1.4e5)
    beta_el = lp.wall_modulus_for(0.05, **kw)
    assert lp.lumped_model(**kw, beta_el_pa=beta_el).rise_time == pytest.approx(0.05, rel=1e-6)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: lp.inertance(-1.0, 1.0, 1.0), "rho"),
        (lambda: lp.capacitance(1.0, 0.0), "beta_pa"),
        (lambda: lp.air_bulk_modulus(1.0, 1.0, p_atm_pa=-1.0), "p_atm_pa"),
        (lambda: lp.air_bulk_modulus(math.nan, 1.0, p_atm_pa=0.0), "p_f_pa"),
        (lambda: lp.effective_bulk_modulus(1e5, 0.0), "beta_el_pa"),
        (lambda: lp.flow_resistance([1.0, 2.0], [1.0]), "one length"),
        (lambda: lp.flow_resistance([1.0], [0.0]), "zero"),
        (lambda: lp.flow_resistance([math.nan], [1.0]), "finite"),
        (lambda: lp.rise_time(control.tf([1.0], [1.0, -1.0])), "stable"),
        (lambda: lp.rise_time(control.tf([1.0], [1.0, 1.0]), fraction=1.5), "fraction"),
        (
            lambda: lp.wall_modulus_for(
                1e-6, r_h=2e3, rho=1.2, length_m=1.4, area_m2=0.09, volume_m3=0.1, beta_ef_pa=1.4e5
            ),
            "not slower",
        ),
    ],
)
def test_lumped_parameter_bad_input(call, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        call()


def _isa(reading: str = "absolute", ratio: float = 0.0) -> lp.LumpedModel:
    return lp.appendix_a_model(reading, air_temperature_c=lp.ISA_TEMPERATURE_C, wall_compliance_ratio=ratio)


def test_appendix_a_model_readings_and_the_identified_rise_time() -> None:
    """Rigid walls and absolute pressure are the fastest reading; the identified response is 10-20 times slower."""
    assert _isa().rise_time < _isa("gauge").rise_time
    assert 10 < lp.identified_rise_time() / _isa().rise_time < 20
    assert lp.identified_rise_time() == pytest.approx(0.0889, abs=5e-5)
    assert lp.identified_rise_time() == lp.rise_time(models.G_alphaL() * models.G_LC())
    assert _isa(ratio=10.0).rise_time > 0.0056
    assert lp.operating_point()[1] == 1e3 * lp.OPERATING_P_C_KPA


def test_appendix_a_model_is_the_lumped_model_of_table_b() -> None:
    """The evaluation assembles Eqs A5-A9 from Table B's path, Table 5.1's R_h and the air at the given temperature."""
    from hoverlib.craft.transmission_line import air_density

    p_f, p_c = lp.operating_point()
    rho = air_density(lp.ISA_TEMPERATURE_C, 101325.0)
    ref = lp.lumped_model(r_h=lp.table_5_1_resistance(), rho=rho, length_m=1.43, area_m2=0.087, volume_m3=0.125,
                          beta_ef_pa=lp.air_bulk_modulus(p_f, p_c, p_atm_pa=101325.0))  # fmt: skip
    m = _isa()
    assert (m.R_h, m.L_h, m.C_h) == pytest.approx((ref.R_h, ref.L_h, ref.C_h), rel=1e-12)
    warm = lp.appendix_a_model(air_temperature_c=40.0, wall_compliance_ratio=0.0)
    assert warm.L_h / m.L_h == pytest.approx((15.0 + 273.15) / (40.0 + 273.15), rel=1e-12)  # rho ~ 1/T


def test_wall_modulus_required_closes_the_gap() -> None:
    beta = lp.wall_modulus_required(air_temperature_c=lp.ISA_TEMPERATURE_C)
    p_f, p_c = lp.operating_point()
    ratio = lp.air_bulk_modulus(p_f, p_c, p_atm_pa=101325.0) / beta
    assert _isa(ratio=ratio).rise_time == pytest.approx(lp.identified_rise_time(), rel=1e-6)


@pytest.mark.parametrize(
    ("kw", "match"),
    [({"reading": "relative"}, "reading must be 'absolute' or 'gauge'"),
     ({"wall_compliance_ratio": -1.0}, "wall_compliance_ratio"),
     ({"wall_compliance_ratio": math.nan}, "wall_compliance_ratio"),
     ({"air_temperature_c": -300.0}, "temperature")],
)  # fmt: skip
def test_appendix_a_model_bad_input(kw: dict, match: str) -> None:
    args = {"reading": "absolute", "air_temperature_c": 15.0, "wall_compliance_ratio": 0.0} | kw
    with pytest.raises(ValueError, match=match):
        lp.appendix_a_model(args.pop("reading"), **args)


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "lumped_parameter.inertance.nan", lambda p: lumped_parameter.inertance(NAN, 1.43, 0.087), r"rho must be finite"
    ),
    Case(
        "lumped_parameter.inertance.zero_area",
        lambda p: lumped_parameter.inertance(1.2, 1.43, 0.0),
        r"area_m2 must be finite and positive",
    ),
    Case(
        "lumped_parameter.capacitance.zero_volume",
        lambda p: lumped_parameter.capacitance(0.0, 1.4e5),
        r"volume_m3 must be finite and positive",
    ),
    Case(
        "lumped_parameter.air_bulk_modulus.negative_atmosphere",
        lambda p: lumped_parameter.air_bulk_modulus(1960.0, 1780.0, p_atm_pa=-1.0),
        r"p_atm_pa must be non-negative",
    ),
    Case(
        "lumped_parameter.air_bulk_modulus.nan",
        lambda p: lumped_parameter.air_bulk_modulus(NAN, 1780.0, p_atm_pa=101325.0),
        r"p_f_pa must be finite",
    ),
    Case(
        "lumped_parameter.air_bulk_modulus.negative_result",
        lambda p: lumped_parameter.air_bulk_modulus(-5.0, -5.0, p_atm_pa=0.0),
        r"bulk modulus .* must be finite and positive, got -7",
    ),
    Case(
        "lumped_parameter.effective_bulk_modulus.zero_wall",
        lambda p: lumped_parameter.effective_bulk_modulus(1.4e5, 0.0),
        r"beta_el_pa must be positive \(inf for rigid walls\)",
    ),
    Case(
        "lumped_parameter.effective_bulk_modulus.nan_wall",
        lambda p: lumped_parameter.effective_bulk_modulus(1.4e5, NAN),
        r"beta_el_pa must be positive",
    ),
    Case(
        "lumped_parameter.flow_resistance.empty",
        lambda p: lumped_parameter.flow_resistance([], []),
        r"empty: need at least one \(pressure drop, flow\) pair",
    ),
    Case(
        "lumped_parameter.flow_resistance.shapes",
        lambda p: lumped_parameter.flow_resistance([1.0, 2.0], [1.0]),
        r"1-D of one length, got shapes \(2,\) and \(1,\)",
    ),
    Case(
        "lumped_parameter.flow_resistance.2d",
        lambda p: lumped_parameter.flow_resistance([[1.0]], [[1.0]]),
        r"1-D of one length",
    ),
    Case("lumped_parameter.flow_resistance.nan", lambda p: lumped_parameter.flow_resistance([NAN], [1.0]), r"finite"),
    Case(
        "lumped_parameter.flow_resistance.text",
        lambda p: lumped_parameter.flow_resistance(["a"], [1.0]),
        r"arrays of numbers",
    ),
    Case(
        "lumped_parameter.flow_resistance.zero_flow",
        lambda p: lumped_parameter.flow_resistance([1.0], [0.0]),
        r"every flow rate is zero",
    ),
    Case(
        "lumped_parameter.rise_time.unstable",
        lambda p: lumped_parameter.rise_time(control.tf([1.0], [1.0, -1.0])),
        r"needs a stable system",
    ),
    Case(
        "lumped_parameter.rise_time.marginal",
        lambda p: lumped_parameter.rise_time(control.tf([1.0], [1.0, 0.0, 1.0])),
        r"needs a stable system",
    ),
    Case(
        "lumped_parameter.rise_time.non_proper",
        lambda p: lumped_parameter.rise_time(control.tf([1.0, 2.0, 3.0], [1.0, 1.0])),
        r"not proper",
    ),
    Case(
        "lumped_parameter.rise_time.zero_gain",
        lambda p: lumped_parameter.rise_time(control.tf([1.0, 0.0], [1.0, 1.0])),
        r"static gain is 0",
    ),
    Case(
        "lumped_parameter.rise_time.nan_coefficient",
        lambda p: lumped_parameter.rise_time(control.tf([1.0], [1.0, NAN])),
        r"non-finite \(NaN or infinite\) coefficients",
    ),
    Case(
        "lumped_parameter.rise_time.mimo",
        lambda p: lumped_parameter.rise_time(control.tf([[[1.0], [1.0]]], [[[1.0, 1.0], [1.0, 2.0]]])),
        r"needs a SISO system",
    ),
    Case(
        "lumped_parameter.rise_time.not_a_system",
        lambda p: lumped_parameter.rise_time([1.0, 2.0]),
        r"needs a python-control system, got list",
    ),
    Case(
        "lumped_parameter.rise_time.fraction",
        lambda p: lumped_parameter.rise_time(control.tf([1.0], [1.0, 1.0]), fraction=NAN),
        r"fraction must lie in \(0, 1\)",
    ),
    Case(
        "lumped_parameter.LumpedModel.negative",
        lambda p: lumped_parameter.LumpedModel(R_h=-1.0, L_h=20.0, C_h=1e-6),
        r"R_h must be finite and positive",
    ),
    Case(
        "lumped_parameter.LumpedModel.nan",
        lambda p: lumped_parameter.LumpedModel(R_h=2e3, L_h=NAN, C_h=1e-6),
        r"L_h must be finite and positive",
    ),
    Case(
        "lumped_parameter.lumped_model.negative_wall",
        lambda p: lumped_parameter.lumped_model(**LUMP, beta_el_pa=-1.0),
        r"beta_el_pa must be positive",
    ),
    Case(
        "lumped_parameter.wall_modulus_for.nan",
        lambda p: lumped_parameter.wall_modulus_for(NAN, **LUMP),
        r"target_rise_time_s must be finite and positive",
    ),
    Case(
        "lumped_parameter.wall_modulus_for.too_fast",
        lambda p: lumped_parameter.wall_modulus_for(1e-6, **LUMP),
        r"not slower than the rigid-wall model",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
