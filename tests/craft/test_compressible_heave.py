"""Tests of hoverlib.craft.compressible_heave: Appendix C's derivation, F.1 and Eq 7.9 inverted, Froude scaling."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from bad_input import NAN, Case, check

from hoverlib.craft import compressible_heave
from hoverlib.craft import compressible_heave as chv
from hoverlib.thesis import models


def test_derived_c26_is_f1_in_the_long_wave_limit() -> None:
    eq = chv.f1_from_c26()
    assert eq["difference"] == 0
    L, B_c = chv.SYMBOLS["L"], chv.SYMBOLS["B_c"]
    assert sp.simplify(eq["C_hw1_long_wave"] - 2 * (L + B_c)) == 0
    assert sp.simplify(eq["C_hw2_long_wave"] - L * B_c) == 0


def test_misprints_are_found_where_the_errata_say() -> None:
    m = chv.misprints()
    assert set(m.index[~m["agree"]]) == {"C13", "C23", "C15-C17", "C26, s^2"}


def test_the_blade_angle_channel_has_the_plants_poles_and_the_cushions_fill_time() -> None:
    ch = chv.blade_angle_channel()
    assert ch["same_denominator"] is True
    assert ch["difference"] == (0, 0)
    # numerically: with Eq 7.10's C_B, R, G the channel's poles are Eq 7.10's, and the held cushion's pole is C_B R
    p = chv.physical_parameters(models.C_7_10, 1.039, 69.4)
    S = chv.SYMBOLS
    vals = {S["C_B"]: p.C_B, S["R"]: p.R, S["G"]: p.G, S["A_e"]: 1.039, S["m"]: 69.4}
    den = sp.Poly(sp.fraction(sp.together(ch["heave_f1"].subs(vals)))[1], S["s"]).all_coeffs()
    np.testing.assert_allclose(np.array(den, dtype=float) / float(den[0]), models.C_7_10, rtol=1e-9)
    locked_den = sp.Poly(sp.fraction(sp.together(ch["locked_f1"].subs(vals)))[1], S["s"]).all_coeffs()
    assert float(locked_den[1] / locked_den[0]) == pytest.approx(models.C_7_10[1], rel=1e-12)  # -C_B R = p + 9.6


def test_physical_parameters_invert_eq_7_9() -> None:
    p = chv.physical_parameters(models.C_7_10, 1.039, 69.4)
    den = [1.0, -p.C_B * p.R, p.C_B * 1.039**2 / 69.4, p.C_B * 1.039 * p.G / 69.4]
    np.testing.assert_allclose(den, models.C_7_10, rtol=1e-12)


def test_froude_exponents() -> None:
    e = chv.froude_exponents()
    assert (e["required"], e["actual"], e["error"]) == (-2, -3, 1)
    assert chv.froude_exponents(atmosphere_scaled=True)["error"] == 0


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: chv.physical_parameters([1.0, 2.0, 3.0], 1.0, 1.0), "cubic"),
        (lambda: chv.physical_parameters([1.0, 2.0, -3.0, 4.0], 1.0, 1.0), "positive"),
        (lambda: chv.physical_parameters(models.C_7_10, 0.0, 1.0), "area_m2"),
        (lambda: chv.physical_parameters(models.C_7_10, 1.0, 1.0, form="7.11"), "form"),
        (lambda: chv.wave_factors(1.4, 0.7, -3.0), "wavelength_m"),
        (lambda: chv.cushion_volume(0.0, 1e3, 1e5), "c_b"),
    ],
)
def test_compressible_heave_bad_input(call, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        call()


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "compressible_heave.wave_factors.zero_wavelength",
        lambda p: compressible_heave.wave_factors(1.435, 0.722, 0.0),
        r"wavelength_m must be finite and positive",
    ),
    Case(
        "compressible_heave.wave_factors.nan",
        lambda p: compressible_heave.wave_factors(NAN, 0.722, 3.05),
        r"length_m must be finite and positive",
    ),
    Case(
        "compressible_heave.physical_parameters.shape",
        lambda p: compressible_heave.physical_parameters([1.0, 2.0, 3.0], 1.039, 69.4),
        r"four finite coefficients, got \[1.0, 2.0, 3.0\]",
    ),
    Case(
        "compressible_heave.physical_parameters.nan",
        lambda p: compressible_heave.physical_parameters([1.0, NAN, 3.0, 4.0], 1.039, 69.4),
        r"four finite coefficients",
    ),
    Case(
        "compressible_heave.physical_parameters.leading_zero",
        lambda p: compressible_heave.physical_parameters([0.0, 2.0, 3.0, 4.0], 1.039, 69.4),
        r"four finite coefficients",
    ),
    Case(
        "compressible_heave.physical_parameters.unstable",
        lambda p: compressible_heave.physical_parameters([1.0, 1009.6, -10176.0, 576000.0], 1.039, 69.4),
        r"the s and constant coefficients must be positive",
    ),
    Case(
        "compressible_heave.physical_parameters.text",
        lambda p: compressible_heave.physical_parameters("abcd", 1.039, 69.4),
        r"four finite coefficients, got 'abcd'",
    ),
    Case(
        "compressible_heave.physical_parameters.zero_area",
        lambda p: compressible_heave.physical_parameters(models.C_7_10, 0.0, 69.4),
        r"area_m2 must be finite and positive",
    ),
    Case(
        "compressible_heave.physical_parameters.form",
        lambda p: compressible_heave.physical_parameters(models.C_7_10, 1.039, 69.4, form="7.8"),
        r"form must be 'F.1' or '7.9'",
    ),
    Case(
        "compressible_heave.adiabatic_stiffness.zero_volume",
        lambda p: compressible_heave.adiabatic_stiffness(0.0, 1780.0, 101325.0),
        r"volume_m3 must be finite and positive",
    ),
    Case(
        "compressible_heave.cushion_volume.nan",
        lambda p: compressible_heave.cushion_volume(NAN, 1780.0, 101325.0),
        r"c_b must be finite and positive",
    ),
    Case(
        "compressible_heave.froude_exponents.not_bool",
        lambda p: compressible_heave.froude_exponents("no"),
        r"atmosphere_scaled must be True or False",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
