"""hoverlib.chapters.ch8.assumptions and claims: what the Chapter 8 optimum assumes, tested, and the page's claims."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

from hoverlib import ledger, wiener
from hoverlib.chapters import ch8
from hoverlib.ledger.claims import Claim
from hoverlib.ledger.report import WideTable

INPUTS = ch8.Inputs.build()


def _problem(lam: float | None = None):
    return ch8.design_problem(INPUTS, INPUTS.lam_design if lam is None else lam)


# --------------------------------------------------------------------------- margins


def test_loop_margins_of_a_textbook_loop() -> None:
    # L = 8 / (s + 1)^3: the phase crosses -180 degrees at sqrt(3) rad/s, where |L| = 1, so the gain margin is 1;
    # at gain 2 / (s + 1)^3, |L(j sqrt 3)| = 1/4: gain margin 4
    P = control.tf([1.0], [1.0, 1.0])
    D = control.tf([1.0], [1.0, 2.0])
    L = wiener.loop(P, D, 0.1, control.tf([2.0], [1.0, 2.0, 1.0]))
    m = ch8.loop_margins(L)
    assert m.stable
    assert m.gain_margin == pytest.approx(4.0, rel=1e-6)
    gm, pm, _, _, wgc, _ = control.stability_margins(L.loop_gain, returnall=True)
    assert m.phase_margin == pytest.approx(float(np.min(np.mod(pm, 360.0))), rel=1e-9)
    assert m.delay_margin == pytest.approx(math.radians(m.phase_margin) / m.gain_crossover, rel=1e-9)


def _with_delay(design: wiener.Design, delay: float) -> bool:
    """Whether the design's loop with the lag stays stable with a further time delay (8th-order Pade)."""
    num, den = control.pade(delay, 8)
    return wiener.loop(design.P, design.D, design.M, design.C,
                       actuator=design.actuator * control.tf(num, den)).stable  # fmt: skip


def test_the_delay_margin_is_the_delay_that_destabilises_the_loop() -> None:
    p = _problem()
    d = wiener.design(p.plant, p.sea_filter, p.noise_level, INPUTS.lam_design, actuator=ch8.actuator_lag(INPUTS))
    m = ch8.loop_margins(d.loop)
    assert m.stable and 0.05 < m.delay_margin < 1.0
    assert _with_delay(d, 0.9 * m.delay_margin)
    assert not _with_delay(d, 1.1 * m.delay_margin)


def test_a_crossover_with_phase_lead_is_not_a_negative_margin() -> None:
    # the optimum's loop crosses |L| = 1 near 0.33 rad/s with about +110 degrees: python-control wraps the margin
    # there to about -70 degrees; the loop can take about 290 degrees of lag at that crossover
    d = _problem().design()
    _, pms, _, _, wgcs, _ = control.stability_margins(d.loop.loop_gain, returnall=True)
    low = int(np.argmin(wgcs))
    assert wgcs[low] < 1.0 and pms[low] < 0
    assert d.stable
    assert ch8.loop_margins(d.loop).phase_margin > 0


# --------------------------------------------------------------------------- what g asks of the craft


def test_gap_demand_bounds() -> None:
    gd = ch8.gap_demand(INPUTS)
    wave_rms = gd.wave_hs / 4
    # open loop: g = P D v with P ~ 1 in the sea's band, so g ~ the wave and the clearance hardly changes
    assert gd.g_open == pytest.approx(wave_rms, rel=0.02)
    assert gd.gap_open < 0.02 * gd.g_open
    # the gap g - D v obeys the triangle inequality of rms values
    assert abs(wave_rms - gd.g_optimum) - 1e-9 <= gd.gap_optimum <= wave_rms + gd.g_optimum + 1e-9
    assert gd.g_optimum < 0.25 * gd.g_open and gd.gap_optimum > 0.9 * wave_rms
    assert gd.hull_clearance_m == pytest.approx(0.0889)
    assert gd.table().shape == (2, 2)


# --------------------------------------------------------------------------- the control channel


@pytest.mark.parametrize("plant_model", ["Eq 7.11", "Eq 7.9 (Eq 7.10)"])
def test_force_channel_carries_the_same_sea(plant_model: str) -> None:
    inputs = INPUTS.replace(plant_model=plant_model)
    Gf, Df = ch8.force_channel(inputs), ch8.force_channel_sea(inputs)
    p = ch8.design_problem(inputs)
    w = np.array([0.1, 1.0, 3.0, 26.0, 200.0])
    assert abs(complex(control.evalfr(Gf, 0.0))) == pytest.approx(1.0, rel=1e-12)
    a = np.asarray(control.evalfr(Gf * Df, 1j * w)).reshape(-1)
    b = np.asarray(control.evalfr(p.plant * p.sea_filter, 1j * w)).reshape(-1)
    assert np.allclose(a, b, rtol=1e-9, atol=0)
    assert control.zeros(Gf).size == 0  # a force on the craft: no zero, relative degree of the denominator


def test_channel_comparison() -> None:
    f = ch8.channel_comparison(INPUTS).frame
    assert list(f.index) == list(ch8.CHANNEL_LAMBDAS)
    assert math.isinf(f.loc[0.0, "P: u_var"]) and math.isnan(f.loc[0.0, "force: u_var"])
    small = [lam for lam in ch8.CHANNEL_LAMBDAS if 0 < lam <= 0.01]
    for lam in small:
        assert f.loc[lam, "force: g ratio"] == pytest.approx(f.loc[lam, "P: g ratio"], rel=0.05)
        assert f.loc[lam, "force: stable with lag"]
    # control above the heave mode costs more through the force channel's 1/s^2
    assert f.loc[small[0], "force: u_var"] > 1.5 * f.loc[small[0], "P: u_var"]
    assert ch8.channel_comparison(INPUTS).table().loc["0", "force channel: u²"] == "no proper C"


# --------------------------------------------------------------------------- the noise floor


def test_noise_floor_rises_with_the_noise_and_holds_the_page_value() -> None:
    nf = ch8.noise_floor(INPUTS)
    f = nf.frame
    assert INPUTS.noise_power in f.index
    assert np.all(np.diff(f["g_var"].to_numpy()) > 0)
    assert f.loc[INPUTS.noise_power, "g_var"] == pytest.approx(_problem(0.0).design().g_var, rel=1e-12)
    seas = ch8.sea_states(INPUTS).frame
    assert f.loc[INPUTS.noise_power, "regret B4 at B11"] == pytest.approx(
        seas.loc[11, "regret Beaufort-4 design"], rel=1e-9
    )
    assert "(Table 8.3)" in " ".join(nf.table().index)


# --------------------------------------------------------------------------- the actuation lag


def test_lag_test() -> None:
    lt = ch8.lag_test(INPUTS)
    f = lt.frame
    k100 = f"Eq 8.17b, K = {INPUTS.gain_large:.3g}"
    assert not f.loc[k100, "lag: stable"] and f.loc[k100, "no lag: stable"]
    assert f.loc[k100, "lag: gain margin"] == pytest.approx(ch8.gain_study(INPUTS).k_max / INPUTS.gain_large,
                                                            rel=1e-6)  # fmt: skip
    wien, lqg = f"Wiener, λ = {INPUTS.lam_design:g}", f"LQG, λ = {INPUTS.lam_design:g}"
    assert f.loc[wien, "lag: stable"] and f.loc[wien, "lag: phase margin"] > 30
    for col in ("lag: gain margin", "lag: phase margin", "lag: delay margin", "lag: cost"):
        assert f.loc[lqg, col] == pytest.approx(f.loc[wien, col], rel=1e-4), col
    # the lag costs the lag-blind optimum; designing with it costs less
    aware = f"Wiener with the lag in its model, λ = {INPUTS.lam_design:g}"
    assert f.loc[wien, "lag: cost"] > f.loc[wien, "no lag: cost"]
    assert f.loc[aware, "lag: cost"] < f.loc[wien, "lag: cost"]
    assert math.isnan(f.loc[aware, "no lag: stable"])
    t = lt.table()
    assert isinstance(t, WideTable) and len(t.hoverlib_groups) == 2
    assert t.loc[k100].tolist().count("unstable") == 4


def test_lag_aware_design_is_optimal_in_its_loop() -> None:
    d = ch8.lag_aware_design(INPUTS, INPUTS.lam_design)
    L = d.loop
    assert L.stable
    assert L.g_var == pytest.approx(d.g_var, rel=1e-6)
    assert L.u_var == pytest.approx(d.u_var, rel=1e-6)
    # no controller through the lag does better than the design that knows it: the lag-blind optimum costs more
    p = _problem()
    blind = wiener.loop(p.plant, p.sea_filter, p.noise_level, p.design().C, actuator=ch8.actuator_lag(INPUTS))
    assert L.cost(INPUTS.lam_design) < blind.cost(INPUTS.lam_design)


# --------------------------------------------------------------------------- the page's claims and tables


def test_claims_are_the_pages_rows_and_judge() -> None:
    ids = set(ch8.LEDGER.ids())
    assert all(isinstance(c, Claim) for c in ch8.CLAIMS)
    assert {r for c in ch8.CLAIMS for r in c.rows} <= ids
    assert 3 <= len(ch8.KEY_ROWS) <= 8 and set(ch8.KEY_ROWS) <= ids
    t = ch8.LEDGER.claims(ch8.CLAIMS, INPUTS)
    assert len(t) == len(ch8.CLAIMS)
    time_axis = next(c for c in ch8.CLAIMS if c.errata == "errata-ch8-time-axis")
    assert time_axis.verdict == "ambiguous" and "one time axis" in time_axis.why
    led = ledger.load_ledger().set_index("id")
    assert all(led.loc[r, "status"] in ledger.STATUSES for r in ch8.KEY_ROWS)


def test_page_tables_fit_the_column() -> None:
    tables = [
        ch8.table_8_1_rebuilt().coefficient_table(),
        ch8.table_8_1_rebuilt().error_table(),
        ch8.table_8_2_rebuilt(INPUTS).page_table(),
        ch8.table_8_3_rebuilt(INPUTS).page_table(),
        ch8.table_8_3_local_check(INPUTS).page_table(),
        ch8.sea_states(INPUTS).page_table(),
    ]
    for t in tables:
        assert isinstance(t, WideTable)
        groups = t.hoverlib_groups
        assert all(len(g) <= 6 for g in groups)
        assert sorted(c for g in groups for c in g) == sorted(t.columns)
    # printed and rebuilt on two rows, never one string
    assert not any(" | " in str(x) for x in tables[0].to_numpy().ravel())
    assert not any(" | " in str(x) for x in tables[3].to_numpy().ravel())
