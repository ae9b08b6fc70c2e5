"""hoverlib.chapters.ch8: Tables 8.1-8.3 rebuilt, the designs, the page's inputs and results that draw themselves."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest
from bad_input import NAN, Case, check

from hoverlib import ledger
from hoverlib.book import replication
from hoverlib.chapters import ch8
from hoverlib.craft import design_problem, sea

LEDGER = ledger.load_ledger().set_index("id")
INPUTS = ch8.Inputs.build()


def _ceil_sig(x: float, n: int = 2) -> float:
    e = math.floor(math.log10(abs(x))) - n + 1
    return math.ceil(x / 10**e - 1e-9) * 10**e


# --------------------------------------------------------------------------- Table 8.1


def test_inferred_range_reproduces_the_table() -> None:
    rr = ch8.inferred_range()
    assert 2.1 < rr.omega_max < 2.45 and 0 < rr.half_width < 0.3
    assert rr.rms < 0.6 * ch8.range_deviation("power").min()


def test_table_8_1_tolerances_follow_their_rule() -> None:
    tol = ch8.table_8_1_tolerances()
    for (b, name), t in tol.items():
        stored = float(LEDGER.loc[f"ch8.t8_1.B{b}.{name}", "rel_tol"])
        assert stored == pytest.approx(_ceil_sig(t.total), rel=1e-9), (b, name, stored, t)


def test_wave_height_tolerances_follow_their_rule() -> None:
    wh = ch8.wave_height_check().set_index("beaufort")
    for b, r in wh.iterrows():
        stored = float(LEDGER.loc[f"ch8.t8_1.B{b}.h_w", "abs_tol"])
        assert stored == pytest.approx(math.ceil((0.05 + abs(r["H_s refit"] - r["h_w"])) * 1000) / 1000, abs=1e-12)


def test_refit_beats_the_printed_rows_on_their_own_criterion() -> None:
    t = ch8.table_8_1_rebuilt().frame
    assert np.all(t["printed/optimum"] >= 1 - 1e-9)
    assert np.all(t["power printed/optimum"] > 1.3)


# --------------------------------------------------------------------------- Table 8.2


def test_table_8_2_d_tolerances_follow_their_rule() -> None:
    chk = ch8.table_8_2_d_check(INPUTS)
    for w, tol in zip(chk["omega_rad_s"], chk["rounding tolerance"], strict=True):
        stored = float(LEDGER.loc[f"ch8.t8_2.D.w{ch8.omega_id(w)}", "rel_tol"])
        assert stored == pytest.approx(_ceil_sig(tol), rel=1e-9)


def test_plant_reconstruction_reproduces_its_cells_within_rounding() -> None:
    rec = design_problem.plant_reconstruction()
    chk = ch8.table_8_2_p_check().set_index("omega_rad_s")
    for w in rec.cells:
        printed = chk.loc[w, "printed"]
        assert abs(chk.loc[w, "reconstruction"] - printed) <= 0.5 * 10 ** -(len(f"{printed}".split(".")[1]))
    assert 0.15 < rec.zeta < 0.17 and 25 < rec.wn < 27


def test_free_filter_cannot_reproduce_the_d_column() -> None:
    free = ch8.table_8_2_d_free_fit()
    assert (free["residual"].abs() > free["rounding"]).sum() >= 4


def test_design_sea_follows_the_input() -> None:
    assert ch8.design_problem(INPUTS).sea_filter.den[0][0].tolist() == sea.sea_filter(4).den[0][0].tolist()
    six = INPUTS.replace(beaufort=6)
    assert ch8.design_problem(six).sea_filter.den[0][0].tolist() == sea.sea_filter(6).den[0][0].tolist()
    assert ch8.abs_d(six, [1.0])[0] != ch8.abs_d(INPUTS, [1.0])[0]
    assert ch8.LEDGER.rebuild("ch8.t8_2.D.w1", six) != ch8.LEDGER.rebuild("ch8.t8_2.D.w1")


# --------------------------------------------------------------------------- Table 8.3, Fig 8.2


#: the two 5 rad/s cells that print |M|^2 alone for A + |M|^2 (errata-ch8-t8-3-w5)
A_DROPPED = ("ch8.t8_3.C_den_const.w5", "ch8.t8_3.phi_u_den_const.w5")


def test_table_8_3_tolerances_follow_their_rule() -> None:
    r = ch8.table_8_3_rebuilt(INPUTS).frame
    for _, c in r.iterrows():
        rid = ch8.t83_id(c["omega_rad_s"], c["column"])
        if rid in A_DROPPED:  # judged on half a unit of the print (their errata entry)
            assert float(LEDGER.loc[rid, "abs_tol"]) == 0.0005, rid
            continue
        col = "abs_tol" if c["column"] == "gain_dB" else "rel_tol"
        assert float(LEDGER.loc[rid, col]) == pytest.approx(_ceil_sig(c["tolerance"]), rel=1e-9), rid


def test_table_8_3_phi_u_is_abs_d_squared_at_lambda_zero() -> None:
    """With the table's formulas, phi_u = |D|^2 identically at lam = 0: the dB column is 20 log10 |D|."""
    d, p = np.array([1e-3, 0.2, 0.6]), np.array([1.0, 1.3, 0.4])
    f = ch8.table_8_3_formulas(d, p, 0.001)
    np.testing.assert_allclose(f["gain_dB"], 20 * np.log10(d), atol=1e-12)


def test_noise_power_reaches_table_8_3() -> None:
    base = ch8.LEDGER.rebuild("ch8.t8_3.B_lambda.w1")
    assert ch8.LEDGER.rebuild("ch8.t8_3.B_lambda.w1", INPUTS.replace(noise_power=0.01)) == pytest.approx(10 * base)
    assert ch8.noise_forms(INPUTS.replace(noise_power=0.01)).m2 == 0.01


def test_fig_8_2_tolerance_follows_its_rule_and_a_is_recovered() -> None:
    fit = ch8.fig_8_2_fit(INPUTS)
    assert float(LEDGER.loc["ch8.eq8_17b.a", "abs_tol"]) == pytest.approx(
        math.ceil((2 * fit.a_sd + 0.05) * 100) / 100, abs=1e-12
    )
    assert abs(fit.a - 1.4) < 2 * fit.a_sd + 0.05


# --------------------------------------------------------------------------- designs and simulations


def test_the_loop_of_fig_8_6_is_unstable_and_reported() -> None:
    gs = ch8.gain_study(INPUTS)
    assert gs.k_max < INPUTS.gain_large < gs.k_max_no_lag
    assert 0 < gs.k_opt < gs.k_max and gs.ratio_opt < 1
    sims = ch8.simulations(INPUTS)
    fig86 = [s for lab, s in sims.items() if lab.endswith(", lag") and "best" not in lab][0]
    assert not fig86.stable and fig86.g_closed is None and math.isnan(fig86.ratio)


def test_simulated_ratios_agree_with_the_spectra() -> None:
    for s in ch8.simulations(INPUTS).values():
        if s.stable and s.ratio_sd > 0:
            assert abs(s.ratio - s.ratio_exact) < 4 * s.ratio_sd, s.label
    assert ch8.lqg_wiener_difference(INPUTS) < 1e-5


def test_simulations_are_the_controllers_and_the_comparison() -> None:
    sims = ch8.simulations(INPUTS)
    assert list(sims) == list(ch8.controllers(INPUTS)) == list(sims.comparison.index)
    assert len(sims) == 8
    for label, s in sims.items():
        assert s.ratio_exact == pytest.approx(sims.comparison.loc[label, "g ratio"], rel=1e-12, nan_ok=True)


def test_plant_model_input_reaches_the_design() -> None:
    base = ch8.open_loop(INPUTS).g_var
    t82 = INPUTS.replace(plant_model="Table 8.2")
    rec = design_problem.plant_reconstruction()
    assert ch8.design_problem(t82).plant.den[0][0][1] == pytest.approx(2 * rec.zeta * rec.wn)
    assert ch8.open_loop(t82).g_var != base
    assert ch8.LEDGER.rebuild("ch8.fig8_6.K_max", t82) != ch8.LEDGER.rebuild("ch8.fig8_6.K_max")


def test_the_sea_states_and_the_schedule() -> None:
    ss = ch8.sea_states(INPUTS).frame
    assert list(ss.index) == list(range(4, 12))
    own = ss["rms own design (scheduled)"]
    assert (own <= ss["rms Beaufort-4 design"] * (1 + 1e-9)).all()
    best, regret = ch8.minimax_design(INPUTS)
    assert best in ss.index and regret >= 1
    g = ch8.gain_schedule(INPUTS)
    assert g.lam == INPUTS.lam_design and list(g.frame.index) == list(range(4, 12))


# --------------------------------------------------------------------------- the page: rows, tables, figures


def test_the_page_table_is_the_scorecard() -> None:
    """ch8.compare (the page's rows only) formats exactly what the scorecard across pages does."""
    ids = [*ch8.TABLE_8_2_ROWS, "ch8.eq8_17b.a", "ch8.eq8_17b.K", *ch8.TABLE_8_1_ROWS[-6:]]
    assert ch8.compare(ids, INPUTS).equals(replication.compare(ids))
    assert set(ch8.LEDGER.registered_ids()) == set(ch8.LEDGER.ids())


def test_section_rows_are_the_ledger_rows_in_ledger_order() -> None:
    ids = ch8.LEDGER.ids()
    for rows, prefix in ((ch8.TABLE_8_1_ROWS, "ch8.t8_1."), (ch8.TABLE_8_2_ROWS, "ch8.t8_2."),
                         (ch8.TABLE_8_3_ROWS, "ch8.t8_3.")):  # fmt: skip
        assert list(rows) == [r for r in ids if r.startswith(prefix)]


def test_page_tables_are_formatted_frames() -> None:
    tables = {
        "beaufort": ch8.beaufort_seas().table(),
        "t81": ch8.table_8_1_rebuilt().table(),
        "forms": ch8.form_comparison().table(),
        "t82": ch8.table_8_2_rebuilt(INPUTS).table(),
        "noise": ch8.noise_forms(INPUTS).table(),
        "t83": ch8.table_8_3_rebuilt(INPUTS).table(),
        "local": ch8.table_8_3_local_check(INPUTS).table(),
        "sims": ch8.simulations(INPUTS).table(),
        "seas": ch8.sea_states(INPUTS).table(),
        "schedule": ch8.gain_schedule(INPUTS).table(),
    }
    for name, t in tables.items():
        assert isinstance(t, pd.DataFrame) and len(t) > 0, name
    assert len(tables["beaufort"]) == len(tables["t81"]) == len(tables["forms"]) == 8
    assert len(tables["t82"]) == len(tables["t83"]) == len(tables["local"]) == 9
    assert set(tables["local"].stack()) <= {"✓", "✗"}
    assert tables["sims"].index.tolist() == list(ch8.controllers(INPUTS))


@pytest.mark.parametrize(
    ("draw", "panels", "lines"),
    [
        (lambda: ch8.beaufort_seas().plot(plt.figure().add_subplot()), 1, [16]),
        (lambda: ch8.range_dependence().plot(), 3, [3, 12, 12]),
        (lambda: ch8.table_8_1_rebuilt().plot(), 8, [5] * 8),
        (lambda: ch8.fig_8_2(INPUTS).plot(plt.figure().add_subplot()), 1, [5]),
        (lambda: ch8.tradeoff(INPUTS).plot(plt.figure().add_subplot()), 1, [4]),
        (lambda: ch8.sea_states(INPUTS).plot(plt.figure().add_subplot()), 1, [5]),
    ],
)
def test_results_draw_themselves(draw, panels: int, lines: list[int]) -> None:  # noqa: ANN001
    axes = np.ravel(draw())
    try:
        assert len(axes) == panels
        assert [len(ax.get_lines()) for ax in axes] == lines
    finally:
        plt.close("all")


def test_gain_study_draws_the_locus_and_the_ratios() -> None:
    axes = ch8.gain_study(INPUTS).plot()
    try:
        assert len(axes) == 2 and len(axes[1].get_lines()) == 5
        # seven loci (C: 4 poles, P: 2, the lag: 1), the poles, the zeros, three marked gains, the imaginary axis
        assert len(axes[0].get_lines()) == 7 + 2 + 3 + 1
    finally:
        plt.close("all")


# --------------------------------------------------------------------------- bad input


# more bad-input rows of the page's functions: tests/test_bad_input.py
@pytest.mark.parametrize(
    ("call", "exc", "match"),
    [
        (lambda: ch8.fig_8_2_fit(INPUTS, "guess"), ValueError, r"source"),
        (lambda: ch8.printed_coefficients(3), ValueError, r"Beaufort"),
        (lambda: ch8.range_grid(0.0), ValueError, r"omega_max"),
        (lambda: ch8.range_grid(math.nan), ValueError, r"omega_max"),
        (lambda: ch8.abs_d_tolerance(INPUTS, 0.3), ValueError, r"no row"),
        (lambda: ch8.refit_table_8_1("both"), ValueError, r"reading"),
        (lambda: ch8.compare(["ch9.scaling.g_model"], INPUTS), KeyError, r"not rows of page 'ch8'"),
        (lambda: ch8.simulations(INPUTS)["Eq 8.17b, K = 1"].plot(window=0.0), ValueError, r"window must be a positive"),
        (lambda: ch8.Inputs.build(beaufort=3), ValueError, r"'beaufort'.*outside its physical range"),
        (lambda: ch8.Inputs.build(plant_model="Eq 7.12"), ValueError, r"not one of"),
        (lambda: ch8.LEDGER.rebuild("ch8.t8_2.D.w1", object()), TypeError, r"page 'ch8' needs Inputs"),
    ],
)
def test_bad_input(call, exc: type[BaseException], match: str) -> None:  # noqa: ANN001
    with pytest.raises(exc, match=match):
        call()


def test_a_what_if_reaches_the_page_rows() -> None:
    from hoverlib.book import whatif

    rows = whatif.compare("ch08_future_design", lag_pole=20.0)
    moved = rows.index[rows["whatif_value"] != rows["default_value"]].tolist()
    assert "ch8.fig8_6.K_max" in moved and not any(r.startswith("ch8.t8_") for r in moved)


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "rebuild.ch8.compare.unknown",
        lambda p: ch8.compare(["ch8.nope"], ch8.Inputs.build()),
        r"not in the ledger: \['ch8.nope'\]",
        KeyError,
    ),
    Case("rebuild.ch8.printed_coefficients.beaufort_3", lambda p: ch8.printed_coefficients(3), r"no Beaufort 3 row"),
    Case("rebuild.ch8.range_grid.zero", lambda p: ch8.range_grid(0.0), r"omega_max must be positive and finite"),
    Case("rebuild.ch8.range_scan.criterion", lambda p: ch8.range_scan("x"), r"criterion must be one of"),
    Case("rebuild.ch8.refit_table_8_1.reading", lambda p: ch8.refit_table_8_1("x"), r"reading must be 'table'"),
    Case(
        "rebuild.ch8.abs_d.zero_frequency",
        lambda p: ch8.abs_d(ch8.Inputs.build(), [0.0]),
        r"omega must be a non-empty array of finite",
    ),
    Case(
        "rebuild.ch8.abs_d.nan",
        lambda p: ch8.abs_d(ch8.Inputs.build(), [NAN]),
        r"omega must be a non-empty array of finite",
    ),
    Case(
        "rebuild.ch8.abs_d_tolerance.off_table",
        lambda p: ch8.abs_d_tolerance(ch8.Inputs.build(), 3.0),
        r"no row at omega = 3.0 rad/s",
    ),
    Case(
        "rebuild.ch8.table_8_3_formulas.shapes",
        lambda p: ch8.table_8_3_formulas([1.0, 2.0], [1.0], 0.001),
        r"must be non-empty and of one shape",
    ),
    Case(
        "rebuild.ch8.table_8_3_formulas.zero_plant",
        lambda p: ch8.table_8_3_formulas([1.0], [0.0], 0.001),
        r"\|P\| positive",
    ),
    Case(
        "rebuild.ch8.table_8_3_formulas.negative_noise",
        lambda p: ch8.table_8_3_formulas([1.0], [1.0], -0.001),
        r"m2 .* must be finite and non-negative",
    ),
    Case(
        "rebuild.ch8.fig_8_2_fit.source",
        lambda p: ch8.fig_8_2_fit(ch8.Inputs.build(), "x"),
        r"source must be 'printed' or 'rebuilt'",
    ),
    Case(
        "rebuild.ch8.thesis_c.negative",
        lambda p: ch8.thesis_c(ch8.Inputs.build(), -1.0),
        r"gain K must be finite and non-negative",
    ),
    Case(
        "rebuild.ch8.gain_study.one_gain",
        lambda p: ch8.gain_study(ch8.Inputs.build(), 1),
        r"n \(number of gains\) must be an integer",
    ),
    Case(
        "rebuild.ch8.wiener_design.negative",
        lambda p: ch8.wiener_design(ch8.Inputs.build(), -1.0),
        r"lam .* non-negative",
    ),
    Case("rebuild.ch8.lqg_design.zero", lambda p: ch8.lqg_design(ch8.Inputs.build(), 0.0), r"LQG problem is singular"),
    Case(
        "rebuild.ch8.lqg_wiener_difference.none",
        lambda p: ch8.lqg_wiener_difference(ch8.Inputs.build(), 0),
        r"n \(number of frequencies\) must be a positive integer",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
