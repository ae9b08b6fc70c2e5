"""Tests of hoverlib.chapters.ch7 (Chapter 7): surrogate tolerances and identifiability, the loop, the height loss.

The slow cross-check (``HOVERLIB_SLOW=1``) repeats every Chapter 7 surrogate with 20
seeds and compares the seed-to-seed spread with the covariance the tolerances come from.
"""

from __future__ import annotations

import math
import os

import matplotlib

matplotlib.use("Agg")

from pathlib import Path

import control
import numpy as np
import pytest
from bad_input import NAN, Case, check

from hoverlib import ledger
from hoverlib.book import replication
from hoverlib.chapters import ch7
from hoverlib.craft import heave
from hoverlib.craft import lumped_parameter as lp
from hoverlib.thesis import models, parameters

INPUTS = ch7.Inputs.build()
LEDGER = ledger.load_ledger().set_index("id")
JUDGED = [r for r in ch7.ROWS if LEDGER.loc[r, "status"] in ("recovered (surrogate)", "not identifiable")]


# --------------------------------------------------------------------------- the package


def test_the_package_gathers_every_public_name_of_its_modules_once() -> None:
    modules = [ch7.inputs, ch7.surrogates, ch7.surrogate_rows, ch7.identification, ch7.loop, ch7.height_loss,
               ch7.claims, ch7.figures]  # fmt: skip
    names = [n for m in modules for n in m.__all__]
    assert len(names) == len(set(names)), sorted({n for n in names if names.count(n) > 1})
    for m in modules:
        for n in m.__all__:
            assert getattr(ch7, n) is getattr(m, n), n
    assert ch7.LEDGER.registered_ids() == sorted(ch7.LEDGER.ids())


def test_the_tau_ratio_rows_against_appendix_a_are_chapter_7s() -> None:
    """§7.1.1's "10 times": the identified P_c/alpha over Appendix A's model at rigid walls and ISA air."""
    m = lp.appendix_a_model("absolute", air_temperature_c=lp.ISA_TEMPERATURE_C, wall_compliance_ratio=0.0)
    assert ch7.LEDGER.rebuild("ch7.fig7_4.tau_ratio_appA") == lp.identified_rise_time() / m.rise_time
    assert ch7.appendix_a_rise_time("gauge") > ch7.appendix_a_rise_time()
    assert replication.page_of("ch7.fig7_4.tau_ratio_appA_gauge") is ch7.LEDGER


# --------------------------------------------------------------------------- surrogate rows


@pytest.mark.parametrize("row_id", JUDGED)
def test_stored_tolerance_is_the_covariance_at_99_percent(row_id: str) -> None:
    stored = float(LEDGER.loc[row_id, "rel_tol"])
    derived = ch7.tolerance(INPUTS, row_id, float(LEDGER.loc[row_id, "thesis_value"]))
    assert math.isclose(stored, derived, rel_tol=1e-9), (
        f"ledger row {row_id}: rel_tol {stored} but 2.576 x the covariance s.d. gives {derived}"
    )
    assert "99 % coverage" in LEDGER.loc[row_id, "tolerance_reason"]
    assert "Hz" in LEDGER.loc[row_id, "tolerance_reason"] and "input" in LEDGER.loc[row_id, "tolerance_reason"]


@pytest.mark.parametrize("row_id", [r for r in ch7.ROWS if ch7.ROWS[r].truth is not None])
def test_status_follows_the_cramer_rao_bound(row_id: str) -> None:
    rsd = ch7.cramer_rao_sd(INPUTS, row_id) / abs(ch7.true_value(INPUTS, row_id))
    status = LEDGER.loc[row_id, "status"]
    if status in ("recovered (surrogate)", "not identifiable"):
        assert (status == "not identifiable") == (rsd > ch7.IDENTIFIABLE_RSD), f"{row_id}: CR relative s.d. {rsd:.3g}"
    if status == "not identifiable":
        assert ch7.identifiable_noise(INPUTS, row_id) < INPUTS.surrogate_noise


def test_not_identifiable_list_is_the_ledgers() -> None:
    """NOT_IDENTIFIABLE, which the page tabulates, is the ledger's not-identifiable surrogate rows, in ledger order,
    but the one the page leaves out."""
    judged = [r for r in LEDGER.index if r in ch7.ROWS and LEDGER.loc[r, "status"] == "not identifiable"]
    assert ch7.NOT_IDENTIFIABLE == [r for r in judged if r != "ch7.eq7_2.zero_quad_s"]
    assert "ch7.eq7_2.zero_quad_s" in judged


def test_eq_7_1_cramer_rao_matches_the_review():
    """The review's figures: Cramér-Rao 0.42 % for the s coefficient of the 135590 pair, 42 % for the -1000 pole."""
    rsd = ch7.cramer_rao_sd(INPUTS, "ch7.eq7_1.quad_1_s") / 95.74
    assert rsd == pytest.approx(0.0042, rel=0.05)
    assert ch7.cramer_rao_sd(INPUTS, "ch7.eq7_10.fig7_7a.pole_real") / 1000 == pytest.approx(0.42, rel=0.05)


def test_hold_sensitivity_of_eq_7_1():
    """Fitting the zoh surrogate with a linear-hold model moves Eq 7.1's factors by up to tens of per cent."""
    sens = ch7.hold_sensitivity(INPUTS)
    assert 0.1 < max(abs(v) for v in sens.values()) < 0.6


def test_inputs_reach_the_ledger_values():
    base = replication.rebuild("ch7.fig7_17.wn")
    seeded = INPUTS.replace(surrogate_seed=900)
    other = ch7.LEDGER.rebuild("ch7.fig7_17.wn", seeded)
    assert ch7.experiment(seeded, "fig7_17").description.endswith("seed 912")
    assert other != base
    assert replication.rebuild("ch7.fig7_17.wn") == base == ch7.LEDGER.rebuild("ch7.fig7_17.wn", INPUTS)


def test_cut_record_needs_the_initial_state():
    """§7.1.5: cutting the record at A fails from rest and works when the state at A is estimated."""
    b, c = ch7.quadratic_3p3ft(INPUTS, "A_cut_x0")
    assert b == pytest.approx(10.92, rel=0.05) and c == pytest.approx(676, rel=0.02)
    b0, c0 = ch7.quadratic_3p3ft(INPUTS, "A_cut")
    assert abs(c0 / 676 - 1) > 0.5
    assert set(ch7.FIG7_14_READINGS.values()) == {"start", "A", "A_cut", "A_cut_x0"}


def test_identifiability_defaults_to_the_pages_rows_and_writes_no_e_notation() -> None:
    idf = ch7.identifiability(INPUTS)
    assert idf.row_ids == tuple(ch7.NOT_IDENTIFIABLE)
    tab = idf.table()
    assert not tab["CR relative s.d."].str.contains("e").any()
    assert tab.loc["ch7.eq7_2.zero_quad_const", "identifiable below noise"] == "0.0094 %"


def test_the_flat_plate_on_the_fig_7_7_record_returns_eq_7_10s_pair() -> None:
    """§7.1.3 read as the same record: the flat plate fitted to the Eq 7.10 surrogate returns about 575, not 676."""
    rid = "ch7.eq7_11.same_record.quad_const"
    assert LEDGER.loc[rid, "evidence"] == "surrogate" and LEDGER.loc[rid, "status"] == "ambiguous"
    c = ch7.quantity(INPUTS, rid)
    assert c == pytest.approx(576, rel=0.005)
    assert (676 - c) / ch7.rebuilt_sd(INPUTS, rid) > 100  # far beyond the noise of the record
    assert math.isclose(float(LEDGER.loc[rid, "rel_tol"]), ch7.tolerance(INPUTS, rid, 676.0), rel_tol=1e-9)
    b, c1 = ch7.fit(INPUTS, "fig7_7_flat", "height").zpk.printed().pole_quadratics()[0]
    assert b == pytest.approx(9.6, rel=0.01) and c1 == c
    # not an artefact of the arm speed: the same at 40 ft/s
    from hoverlib import ident
    from hoverlib.craft import surrogate as S

    e = S.surrogate_waves_10ft("third_order", rng=707, speed_ft_s=40.0)["height"]
    q = ident.fit_tf(e, 1, 2, method=ch7.METHOD).zpk.printed().pole_quadratics()[0]
    assert q[1] == pytest.approx(576, rel=0.005)


def test_the_wrong_hold_absorbs_half_a_sample_of_lag() -> None:
    """Below the pairs of Eq 7.1 the other-hold fit's extra phase is the half-sample lag w dt / 2."""
    tab = ch7.hold_phase_lag(INPUTS, (100.0, 212.0))
    extra = -tab.iloc[:, 0].astype(float).to_numpy()
    half = tab.iloc[:, 1].astype(float).to_numpy()
    np.testing.assert_allclose(extra, half, rtol=0.1)
    assert list(ch7.hold_table(INPUTS).index) == [r.removeprefix("ch7.eq7_1.") for r in ch7.hold_sensitivity(INPUTS)]


def test_the_two_scalings_flip_the_loops_verdict_on_the_height_loss() -> None:
    """Earth-g Froude scaling puts the arm below the crossover (loop raises the loss), the 3 g field above it."""
    w_c = ch7.loop_crossover(INPUTS)
    assert ch7.encounter_frequency(INPUTS) < w_c < 24.0
    tab = ch7.scalings(INPUTS)
    ratios = {k: [float(x) for x in v.split("-")] for k, v in tab["loss with the loop / without"].items()}
    earth, arm = ratios["earth gravity"], ratios["the arm's field (hover balance)"]
    assert min(earth) > 1.0 > max(arm)
    assert tab.loc["the arm's field (hover balance)", "field (g)"] == "3.1"


def test_the_tables_and_figures_of_the_page() -> None:
    t = ch7.readings_3p3ft(INPUTS)
    assert list(t.index) == list(ch7.FIG7_14_READINGS) and t.loc["record cut at A, from rest", "c"] == "fails"
    assert len(ch7.release_fits(INPUTS)) == 6
    figures = [ch7.plot_fit(INPUTS, "fig7_2", residuals=True), ch7.plot_fit(INPUTS, "fig7_3"), ch7.plot_fig_7_4(INPUTS),
               ch7.plot_fig_7_5(INPUTS), ch7.plot_fig_7_6(INPUTS), ch7.plot_fig_7_7(INPUTS),
               ch7.plot_3p3ft(INPUTS, "7.14"), ch7.plot_g_ch(INPUTS, "fig7_17")]  # fmt: skip
    for axes in figures:
        assert axes[0].figure.get_size_inches()[0] == ch7.WIDTH_IN
    with pytest.raises(ValueError, match="figure must be"):
        ch7.plot_3p3ft(INPUTS, "7.16")
    import matplotlib.pyplot as plt

    plt.close("all")


def test_the_claims_cover_the_chapter_and_read_their_verdicts() -> None:
    table = ch7.LEDGER.claims(ch7.CLAIMS, INPUTS)
    assert len(table) == len(ch7.CLAIMS)
    verdict = dict(zip(table["claim"], table["verdict"], strict=True))
    locus = next(c.claim for c in ch7.CLAIMS if c.claim.startswith("the root locus"))
    assert "not reproduced (4)" in verdict[locus]
    same = next(c.claim for c in ch7.CLAIMS if "by the same procedure" in c.claim)
    assert "ambiguous (1)" in verdict[same]
    assert set(ch7.KEY_ROWS) <= set(ch7.LEDGER.ids()) and 3 <= len(ch7.KEY_ROWS) <= 8
    for rows in ch7.SECTION_ROWS.values():
        assert set(rows) <= set(ch7.LEDGER.ids()) and len(rows) <= 6


def test_identifiability_table_and_plot():
    ids = ["ch7.eq7_10.fig7_7a.pole_real", "ch7.eq7_2.pole_quad_const"]
    idf = ch7.identifiability(INPUTS, ids)
    tab = idf.table()
    assert list(tab.index) == ids and not tab["identifiable"].any()
    ax = idf.plot()
    assert len(ax.get_lines()) == len(ids) + 2
    assert idf.rsd[ids[0]] == ch7.cramer_rao_sd(INPUTS, ids[0]) / abs(ch7.true_value(INPUTS, ids[0]))


@pytest.mark.slow
@pytest.mark.skipif(os.environ.get("HOVERLIB_SLOW", "") in ("", "0"), reason="slow: set HOVERLIB_SLOW=1")
def test_covariance_against_20_seeds():
    """Seed-to-seed s.d. over 20 seeds agrees with the mean covariance s.d. (a factor 0.6-1.6: chi-square,
    19 degrees of freedom, plus the Gauss-Newton approximation); at 99 % coverage most seeds pass."""
    seeds = [1000 + 100 * k for k in range(20)]
    vals = {r: [] for r in JUDGED}
    sds = {r: [] for r in JUDGED}
    for s in seeds:
        seeded = INPUTS.replace(surrogate_seed=s)
        for r in JUDGED:
            vals[r].append(ch7.quantity(seeded, r))
            sds[r].append(ch7.rebuilt_sd(seeded, r))
    for r in JUDGED:
        if LEDGER.loc[r, "status"] != "recovered (surrogate)":
            continue
        v, s = np.array(vals[r]), np.array(sds[r])
        ratio = np.std(v, ddof=1) / np.mean(s)
        assert 0.6 < ratio < 1.6, f"{r}: seed-to-seed s.d. / covariance s.d. = {ratio:.2f}"
        thesis = float(LEDGER.loc[r, "thesis_value"])
        tol = float(LEDGER.loc[r, "rel_tol"]) * abs(thesis)
        inside = int(np.sum(np.abs(v - thesis) <= tol))
        assert inside >= 17, f"{r}: only {inside} of 20 seeds within the 99 % tolerance"


# --------------------------------------------------------------------------- Figs 7.8, 7.12


def test_s_coefficient_is_gain_independent() -> None:
    for p in (1.0, 10.0, 30.0):
        for k in (0.0, 2.0):
            c = np.polyadd(np.polymul([1, p], models.C_7_11), [k * p, 0, 0])
            assert c[2] == pytest.approx(ch7.s_coefficient(p))


def test_structure_table_flags_undetermined_lags() -> None:
    t = ch7.structure_table(INPUTS)
    assert len(t) == 12
    assert t["lag pole (rad/s)"].str.contains("not determined").sum() == 5


def test_loop_fits_are_the_three_loops_and_draw_fig_7_12() -> None:
    f = ch7.loop_fits(INPUTS)
    assert f.at_lag is ch7.acceleration_at_lag(INPUTS) and f.nearest is ch7.nearest(INPUTS)
    assert f.pair_only is ch7.pair_only(INPUTS) and f.lag_pole == INPUTS.lag_pole_rad_s
    assert len(f.plot()) == 3


def test_fig_7_8_numbers_and_reduced_model() -> None:
    f = ch7.fig_7_8_poles()
    assert f.real_pole == pytest.approx(1000.0) and f.pair_wn == pytest.approx(24.0)
    assert f.pair_zeta == pytest.approx(9.6 / 48) and f.distance_ratio == pytest.approx(1000 / 24)
    assert len(f.plot()) == 2
    red = ch7.reduced_eq_7_10()
    assert float(np.real(control.dcgain(red))) == pytest.approx(
        float(np.real(control.dcgain(heave.third_order_heave())))
    )
    assert 0.0 < ch7.pole_1000_effect(INPUTS) < ch7.pole_1000_effect(INPUTS, "dropped") < 0.05
    with pytest.raises(ValueError, match="against"):
        ch7.pole_1000_effect(INPUTS, "none")


def test_arm_speed_parameter_is_the_surrogates_choice() -> None:
    assert parameters.spec("arm_speed_ft_s").default == heave.ARM_SPEED_FT_S


def test_chapter_7_loop_results_follow_the_inputs() -> None:
    assert ch7.acceleration_at_lag(INPUTS.replace(lag_pole_rad_s=20.0)).lag_pole == 20.0
    assert ch7.acceleration_at_lag(INPUTS).lag_pole == 10.0
    assert ch7.LEDGER.rebuild("ch7.fig7_12.accel_lag.residual", INPUTS.replace(lag_pole_rad_s=20.0)) != (
        ch7.LEDGER.rebuild("ch7.fig7_12.accel_lag.residual", INPUTS)
    )


# --------------------------------------------------------------------------- the height loss


def test_loss_curves_and_zeta_ways_follow_the_ratio() -> None:
    lc = ch7.loss_curves(INPUTS)
    assert lc.ratio == INPUTS.c_rise_over_c_drop and lc.omega_arm == ch7.encounter_frequency(INPUTS)
    assert lc.harmonic_error < 0.02
    sym = ch7.loss_curves(INPUTS.replace(c_rise_over_c_drop=1.0))
    np.testing.assert_allclose(sym.exact, 0.0, atol=1e-6)  # symmetric damping: no loss
    zw = ch7.zeta_ways(INPUTS)
    assert zw.omega_e == ch7.encounter_frequency(INPUTS) and zw.open > 0
    assert len(lc.plot().get_lines()) > 4 and zw.plot() is not None


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "rebuild.ch7.experiment.unknown",
        lambda p: ch7.experiment(ch7.Inputs.build(), "fig7_99"),
        r"no surrogate experiment 'fig7_99'",
        KeyError,
    ),
    Case(
        "rebuild.ch7.experiment.release_index",
        lambda p: ch7.experiment(ch7.Inputs.build(), "release", 9),
        r"release index must be an integer 0..5 .*, got 9",
    ),
    Case(
        "rebuild.ch7.experiment.release_none",
        lambda p: ch7.experiment(ch7.Inputs.build(), "release"),
        r"release index .* got None",
    ),
    Case(
        "rebuild.ch7.fit.unknown",
        lambda p: ch7.fit(ch7.Inputs.build(), "fig7_99"),
        r"no Chapter 7 fit 'fig7_99'",
        KeyError,
    ),
    Case(
        "rebuild.ch7.fit.missing_trace",
        lambda p: ch7.fit(ch7.Inputs.build(), "fig7_7"),
        r"fit\('fig7_7'\) needs the trace",
    ),
    Case(
        "rebuild.ch7.fit.unknown_trace",
        lambda p: ch7.fit(ch7.Inputs.build(), "fig7_7", "speed"),
        r"no trace 'speed'",
        KeyError,
    ),
    Case(
        "rebuild.ch7.fit.reading",
        lambda p: ch7.fit(ch7.Inputs.build(), "fig7_14", "B"),
        r"reading must be 'start', 'A', .* got 'B'",
    ),
    Case("rebuild.ch7.zeta_of.negative_constant", lambda p: ch7.zeta_of((1.0, -4.0)), r"needs finite b and c > 0"),
    Case("rebuild.ch7.zeta_of.nan", lambda p: ch7.zeta_of((NAN, 4.0)), r"needs finite b and c > 0.*nan"),
    Case("rebuild.ch7.zeta_of.wrong_length", lambda p: ch7.zeta_of((1.0,)), r"given as \(b, c\), got \(1.0,\)"),
    Case(
        "rebuild.ch7.quantity.unknown",
        lambda p: ch7.quantity(ch7.Inputs.build(), "ch7.eq7_1.zeros"),
        r"'ch7.eq7_1.zeros' is not a Chapter 7 surrogate ledger row; did you mean ch7.eq7_1.zero",
        KeyError,
    ),
    Case(
        "rebuild.ch7.rebuilt_sd.unknown",
        lambda p: ch7.rebuilt_sd(ch7.Inputs.build(), "ch7.nope"),
        r"not a Chapter 7 surrogate",
        KeyError,
    ),
    Case(
        "rebuild.ch7.tolerance.unknown",
        lambda p: ch7.tolerance(ch7.Inputs.build(), "ch7.nope", 1.0),
        r"not a Chapter 7",
        KeyError,
    ),
    Case(
        "rebuild.ch7.tolerance.zero_thesis_value",
        lambda p: ch7.tolerance(ch7.Inputs.build(), "ch7.eq7_1.zero", 0.0),
        r"finite non-zero thesis value, got 0.0",
    ),
    Case(
        "rebuild.ch7.tolerance.nan",
        lambda p: ch7.tolerance(ch7.Inputs.build(), "ch7.eq7_1.zero", NAN),
        r"non-zero thesis value, got nan",
    ),
    Case(
        "rebuild.ch7.cramer_rao_sd.unknown",
        lambda p: ch7.cramer_rao_sd(ch7.Inputs.build(), "ch7.nope"),
        r"not a Chapter 7",
        KeyError,
    ),
    Case(
        "rebuild.ch7.cramer_rao_sd.no_truth",
        lambda p: ch7.cramer_rao_sd(ch7.Inputs.build(), "ch7.fig7_15.quad_s"),
        r"has no true model of the fit's structure",
    ),
    Case(
        "rebuild.ch7.true_value.no_truth",
        lambda p: ch7.true_value(ch7.Inputs.build(), "ch7.fig7_15.quad_s"),
        r"has no true model",
    ),
    Case(
        "rebuild.ch7.identifiable_noise.unknown",
        lambda p: ch7.identifiable_noise(ch7.Inputs.build(), "x"),
        r"not a Chapter 7",
        KeyError,
    ),
    Case(
        "rebuild.ch7.identifiability.empty",
        lambda p: ch7.identifiability(ch7.Inputs.build(), []),
        r"needs a list of row ids",
    ),
    Case(
        "rebuild.ch7.identifiability.string",
        lambda p: ch7.identifiability(ch7.Inputs.build(), "ch7.eq7_3.zero"),
        r"needs a list of row ids, got 'ch7.eq7_3.zero'",
    ),
    Case(
        "rebuild.ch7.identifiability.unknown_row",
        lambda p: ch7.identifiability(ch7.Inputs.build(), ["ch7.eq7_3.zeros"]),
        r"'ch7.eq7_3.zeros' is not a Chapter 7 surrogate ledger row",
        KeyError,
    ),
    Case(
        "rebuild.ch7.rise_time_63.unstable",
        lambda p: ch7.rise_time_63(control.tf([1.0], [1.0, -1.0])),
        r"not asymptotically stable",
    ),
    Case(
        "rebuild.ch7.rise_time_63.zero_gain",
        lambda p: ch7.rise_time_63(control.tf([1.0, 0.0], [1.0, 1.0])),
        r"static gain 0.0",
    ),
    Case(
        "rebuild.ch7.rise_time_63.negative_t_max",
        lambda p: ch7.rise_time_63(control.tf([1.0], [1.0, 1.0]), t_max=-1.0),
        r"t_max must be positive and finite \(s\), got -1.0",
    ),
    Case(
        "rebuild.ch7.rise_time_63.one_sample",
        lambda p: ch7.rise_time_63(control.tf([1.0], [1.0, 1.0]), n=1),
        r"n must be an integer of at least 2 samples, got 1",
    ),
    Case(
        "rebuild.ch7.rise_time_63.too_slow",
        lambda p: ch7.rise_time_63(control.tf([1.0], [100.0, 1.0]), t_max=1.0),
        r"does not reach 63.2 % of 1 within 1.0 s",
    ),
    Case(
        "rebuild.ch7.release_window.negative",
        lambda p: ch7.release_window(ch7.Inputs.build(), -1),
        r"release index .* got -1",
    ),
    Case(
        "rebuild.ch7.release_prediction.index",
        lambda p: ch7.release_prediction(ch7.Inputs.build(), 6),
        r"release index .* got 6",
    ),
    Case(
        "rebuild.ch7.release_ratio_sd.which",
        lambda p: ch7.release_ratio_sd(ch7.Inputs.build(), "gain"),
        r"'zeta' or 'wn', got 'gain'",
    ),
    Case(
        "rebuild.ch7.cost_profile_real_pole.negative",
        lambda p: ch7.cost_profile_real_pole(ch7.Inputs.build(), "height", (-5.0,)),
        r"positive finite magnitudes \(rad/s\), got \(-5.0,\)",
    ),
    Case(
        "rebuild.ch7.cost_profile_real_pole.empty",
        lambda p: ch7.cost_profile_real_pole(ch7.Inputs.build(), "height", ()),
        r"non-empty sequence of positive finite magnitudes",
    ),
    Case(
        "rebuild.ch7.profile_table.trace",
        lambda p: ch7.profile_table(ch7.Inputs.build(), "speed"),
        r"no trace 'speed'",
        KeyError,
    ),
    Case(
        "rebuild.ch7.quadratic_3p3ft.reading",
        lambda p: ch7.quadratic_3p3ft(ch7.Inputs.build(), "B"),
        r"reading must be .* got 'B'",
    ),
    Case(
        "rebuild.ch7.s_coefficient.negative",
        lambda p: ch7.s_coefficient(-1.0),
        r"lag_pole must be finite and >= 0 \(rad/s\), got -1.0",
    ),
    Case("rebuild.ch7.s_coefficient.nan", lambda p: ch7.s_coefficient(NAN), r"lag_pole .* got nan"),
    Case(
        "rebuild.ch7.pole_1000_effect.against",
        lambda p: ch7.pole_1000_effect(ch7.Inputs.build(), "nothing"),
        r"against must be one of \['flat_plate', 'dropped'\], got 'nothing'",
    ),
    Case(
        "rebuild.ch7.loss_at.zero_frequency",
        lambda p: ch7.loss_at(ch7.Inputs.build(), 0.0, c_mean=10.92, wn=26.0),
        r"omega_e must be positive and finite \(rad/s\), got 0.0",
    ),
    Case(
        "rebuild.ch7.loss_at.negative_frequency",
        lambda p: ch7.loss_at(ch7.Inputs.build(), -1.0, c_mean=10.92, wn=26.0),
        r"omega_e must be positive .* got -1.0",
    ),
    Case(
        "rebuild.ch7.loss_at.zero_wn",
        lambda p: ch7.loss_at(ch7.Inputs.build(), 15.0, c_mean=10.92, wn=0.0),
        r"need wn > 0",
    ),
    Case(
        "rebuild.ch7.zeta_ways.zero",
        lambda p: ch7.zeta_ways(ch7.Inputs.build(), 0.0),
        r"omega_e must be positive and finite",
    ),
    Case(
        "rebuild.ch7.zeta_ways.nan",
        lambda p: ch7.zeta_ways(ch7.Inputs.build(), NAN),
        r"omega_e must be positive and finite",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
