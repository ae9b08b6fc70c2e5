"""Appendices A, B, C/F and Chapters 2, 4, 10: the physics modules and their rebuilds."""

from __future__ import annotations

import math
from pathlib import Path

import control
import numpy as np
import pytest
import sympy as sp

from hoverlib import ledger
from hoverlib.book import conclusions as ch10
from hoverlib.book import replication
from hoverlib.chapters import appA, appF, ch2, ch4
from hoverlib.craft import compressible_heave as chv
from hoverlib.craft import control_system as cs
from hoverlib.craft import lumped_parameter as lp
from hoverlib.craft import transmission_line as tl
from hoverlib.thesis import dimensions as D
from hoverlib.thesis import models, rounding
from hoverlib.thesis import parameters as P

LEDGER = ledger.load_ledger().set_index("id")


# --------------------------------------------------------------------------- rounding, dimensions


def test_half_unit_and_propagation() -> None:
    assert rounding.half_unit("0.0053") == pytest.approx(5e-5)
    assert rounding.half_unit("7e-6") == pytest.approx(5e-7)
    v, spread = rounding.propagate(lambda a, b: a / b, {"a": 1.0, "b": 2.0}, {"a": 0.1, "b": 0.0})
    assert v == 0.5 and spread == pytest.approx(0.05)
    assert rounding.tolerance(0.0001234, "0.0053") == pytest.approx(0.00018)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: rounding.half_unit("abc"), "not a printed number"),
        (lambda: rounding.propagate(lambda a: a, {"a": math.nan}, {}), "not finite"),
        (lambda: rounding.propagate(lambda a: a, {"a": 1.0}, {"a": -1.0}), "non-negative"),
        (lambda: rounding.propagate(lambda a: a, {"a": 1.0}, {"b": 1.0}), "not an input"),
        (lambda: rounding.tolerance(math.inf, "1.0"), "spread must be finite and non-negative"),
    ],
)
def test_rounding_bad_input(call, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        call()


def test_dimensions_catch_a_mixed_sum_and_a_dimensioned_function() -> None:
    x, t = sp.symbols("x t")
    dims = {x: D.LENGTH, t: D.TIME}
    assert D.fmt(D.dimension(x / t, dims)) == "L T^-1"
    with pytest.raises(D.DimensionError, match="term"):
        D.dimension(x + t, dims)
    with pytest.raises(D.DimensionError, match="argument"):
        D.dimension(sp.sinh(t), dims)
    with pytest.raises(ValueError, match="no dimension"):
        D.dimension(x * sp.Symbol("y"), dims)


# --------------------------------------------------------------------------- Appendix A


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


def test_app_a_readings_and_the_ten_times_ratio() -> None:
    assert appA.model().rise_time < appA.model("gauge").rise_time
    assert appA.identified_rise_time() == pytest.approx(0.0889, abs=5e-5)
    with P.override(wall_compliance_ratio=10.0):
        assert appA.model().rise_time > 0.0056
    with pytest.raises(ValueError, match="reading"):
        appA.model("relative")


def test_dimension_table_flags_only_a4() -> None:
    t = appA.dimension_table()
    assert list(t.index[~t["consistent"]]) == ["A4 as printed"]


# --------------------------------------------------------------------------- Appendix B


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: tl.speed_of_sound(math.nan, 1e5, 1.2), "p_c_pa"),
        (lambda: tl.characteristic_impedance(1.2, 340.0, 0.0), "area_m2"),
        (lambda: tl.v1(491.3, 153.0, -152.9, 20.4), "r_f"),
        (lambda: tl.v2(491.3, 152.9, -1.0), "r_l"),
        (lambda: tl.exact_response([-1.0], 1.0, 1.0, 1.0, 0.004), "omega"),
        (lambda: tl.first_order_model(1.0, 1.0, 1.0, 0.0), "tau"),
        (lambda: tl.air_density(-300.0, 1e5), "temperature"),
    ],
)
def test_transmission_line_bad_input(call, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        call()


def test_first_order_model_is_the_low_frequency_limit_of_b1() -> None:
    w = np.array([1.0, 10.0])
    exact = tl.exact_response(w, 21.2, 1.27, 0.446, 0.0042)
    approx = tl.first_order_model(21.2, 1.27, 0.446, 0.0042)(1j * w)
    np.testing.assert_allclose(exact, approx, rtol=1e-4)


# --------------------------------------------------------------------------- Appendices C, F; Chapter 2


def test_derived_c26_is_f1_in_the_long_wave_limit() -> None:
    eq = chv.f1_from_c26()
    assert eq["difference"] == 0
    L, B_c = chv.SYMBOLS["L"], chv.SYMBOLS["B_c"]
    assert sp.simplify(eq["C_hw1_long_wave"] - 2 * (L + B_c)) == 0
    assert sp.simplify(eq["C_hw2_long_wave"] - L * B_c) == 0


def test_misprints_are_found_where_the_errata_say() -> None:
    m = chv.misprints()
    assert set(m.index[~m["agree"]]) == {"C13", "C23", "C15-C17", "C26, s^2"}


def test_physical_parameters_invert_eq_7_9() -> None:
    p = chv.physical_parameters(models.C_7_10, 1.039, 69.4)
    den = [1.0, -p.C_B * p.R, p.C_B * 1.039**2 / 69.4, p.C_B * 1.039 * p.G / 69.4]
    np.testing.assert_allclose(den, models.C_7_10, rtol=1e-12)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: chv.physical_parameters([1.0, 2.0, 3.0], 1.0, 1.0), "cubic"),
        (lambda: chv.physical_parameters([1.0, 2.0, -3.0, 4.0], 1.0, 1.0), "positive"),
        (lambda: chv.physical_parameters(models.C_7_10, 0.0, 1.0), "area_m2"),
        (lambda: chv.physical_parameters(models.C_7_10, 1.0, 1.0, form="7.11"), "form"),
        (lambda: chv.wave_factors(1.4, 0.7, -3.0), "wavelength_m"),
        (lambda: chv.cushion_volume(0.0, 1e3, 1e5), "c_b"),
        (lambda: cs.rigid_skirt_gain(1.0, 0.0), "hull mass"),
        (lambda: cs.inner_loop(models.G_alpha(), models.G_alphaL(), models.G_LC(), k_p=math.inf), "k_p"),
        (lambda: cs.named(control.tf([[[1.0], [1.0]]], [[[1.0, 1.0], [1.0, 2.0]]]), "x", "u", "y"), "SISO"),
        (lambda: cs.craft_cushion("G_ch", control.tf([1.0], [1.0])), "python-control"),
    ],
)
def test_heave_and_control_system_bad_input(call, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        call()


def test_froude_exponents() -> None:
    e = chv.froude_exponents()
    assert (e["required"], e["actual"], e["error"]) == (-2, -3, 1)
    assert chv.froude_exponents(atmosphere_scaled=True)["error"] == 0


def test_interconnection_closes_the_inner_loop() -> None:
    open_loop, closed = ch2.inner_loop(0.0), ch2.inner_loop(10.0)
    k = ch2.static_gains()["dP_c/dalpha"]
    g_open = float(np.real(control.dcgain(open_loop))[2, 0])
    g_closed = float(np.real(control.dcgain(closed))[2, 0])
    assert g_open == pytest.approx(k)
    assert g_closed == pytest.approx(k / (1 + 10.0 * k), rel=1e-6)
    full = ch2.system(10.0, 0.0)
    assert full.input_labels == ["d", "h_w"] and "accel" in full.output_labels


def test_cushion_volume_readings() -> None:
    v = appF.volumes()
    assert v["Eq 7.10, A_e measured, F.1"] == pytest.approx(0.2206, abs=2e-4)
    assert v["geometric + plenum and loop (Table B)"] == pytest.approx(0.2174, abs=1e-4)


# --------------------------------------------------------------------------- Chapters 4, 10


def test_ch4_tolerances_follow_the_rounding_rule() -> None:
    t = ch4.conversion_table()
    for rid, r in t.iterrows():
        assert float(LEDGER.loc[rid, "abs_tol"]) == pytest.approx(r["tolerance"]), rid


def test_ch10_counts_match_the_ledger() -> None:
    ev = ch10.evidence(ch10.Inputs.build())
    led = ledger.load_ledger()
    for c in ch10.CONCLUSIONS:
        assert ev.loc[c.key, "rows"] == int(led["id"].str.startswith(c.prefixes).sum())
    assert ev.loc["identification", "recovered (surrogate)"] > 0
    without = ch10.evidence(ch10.Inputs.build(count_surrogate_rows=False))
    assert without.loc["identification", "recovered (surrogate)"] == 0


def test_ch10_every_ledger_row_bears_on_a_conclusion() -> None:
    """A new chapter adds its id prefix to a conclusion of hoverlib.book.conclusions (or the page misses it)."""
    missing = ch10.uncovered()
    assert not missing, f"ledger rows no Chapter 10 conclusion claims (add their prefix to ch10.CONCLUSIONS): {missing}"


def test_ch10_pages_and_quoted_rows_exist() -> None:
    book = Path(__file__).resolve().parents[1] / "book"
    led = ledger.load_ledger().set_index("id")
    for c in ch10.CONCLUSIONS:
        for page in c.pages:
            assert (book / f"{page}.ipynb").exists() or (book / f"{page}.md").exists(), f"{c.key}: no page {page}"
        for rid in ch10.key_rows(c):
            assert rid in led.index, f"{c.key}: the reading quotes {rid!r}, which is not a ledger row"
            assert rid.startswith(c.prefixes), f"{c.key}: the reading quotes {rid}, a row of another conclusion"
        assert "{" not in ch10.reading(c), f"{c.key}: a placeholder was left in the reading"


def test_ch10_reading_prints_the_rebuilt_value() -> None:
    text = ch10.reading("physics")
    ratio = replication.rebuild("ch7.fig7_4.tau_ratio_appA")
    assert f"model is {ratio:.1f} times faster" in text
