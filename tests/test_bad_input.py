"""Bad input to the public hoverlib functions gets an error that names the problem.

One table, one row per case: the call, the exception type and a pattern the
message must match (so the error *names* the problem: the argument, the row,
the value). Nothing may be silently dropped, clipped or returned as NaN.

``lti`` and ``ident`` have their own tables (their issue); every other module
is here. To add rows for your module, append ``Case(...)`` entries to
``CASES`` (keep them grouped by module); ``call`` receives a temporary folder
for CSV cases.

A case that shows a defect in a module owned by someone else right now is
kept in the table, marked ``defect="<owner>: <what>"``: it runs as a strict
``xfail``, so the table documents the defect and fails (XPASS) the day the
function is fixed, when the mark must go.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import control
import numpy as np
import pandas as pd
import pytest
import sympy as sp
from matplotlib.figure import Figure

from hoverlib import ledger, ride, tables, wiener
from hoverlib.book import conclusions as ch10
from hoverlib.book import landing, replication, scope, whatif
from hoverlib.chapters import appA, appB, appC, appE, appF, ch2, ch4, ch5, ch6, ch7, ch8, ch9
from hoverlib.chapters.ch7 import loop as ch7_loop
from hoverlib.craft import (
    compressible_heave,
    control_system,
    heave,
    lumped_parameter,
    sea,
    static,
    transmission_line,
)
from hoverlib.ledger import block_diagrams, diagrams, markup, plotting, report
from hoverlib.thesis import constants, data, dimensions, models, parameters, rounding

NAN = math.nan
DATA = Path(__file__).resolve().parents[1] / "data"
_X, _Y = sp.symbols("x y")
_TF1 = control.tf([1.0], [1.0, 1.0])
#: Appendix A's flow path (Table B) and an air bulk modulus, for the lumped-model rows
_LUMP = dict(r_h=2e3, rho=1.225, length_m=1.43, area_m2=0.087, volume_m3=0.125, beta_ef_pa=1.4e5)

_UNSTABLE = control.tf([1.0], [1.0, -1.0])  # a pole at s = +1
_IMPROPER = control.tf([1.0, 0.0, 0.0], [1.0, 1.0])  # numerator degree 2 over degree 1
_DISCRETE = control.tf([1.0], [1.0, 0.5], 0.1)  # discrete-time, dt = 0.1 s
_PLANT = heave.flat_plate_heave()  # Chapter 8's design plant, Eq 7.11
_SEA4 = sea.sea_filter(4)  # the Beaufort-4 filter of Table 8.1
_NOISE = math.sqrt(0.001)  # |M| of Table 8.3
_F_GRID = np.geomspace(0.1, 10.0, 50)  # a frequency grid (Hz)
_T_REC = np.linspace(0.0, 2.0, 2001)  # a record of 2 s at 1 kHz


@dataclass(frozen=True)
class Case:
    """One bad input: ``call(tmp_path)`` must raise ``exc`` with a message matching ``match``."""

    id: str
    call: Callable[[Path], object]
    match: str
    exc: type[BaseException] = ValueError
    defect: str = ""  # "<owner>: <what is wrong>" for a known defect in someone else's module


def _csv(tmp: Path, name: str, edit: Callable[[list[str]], list[str]]) -> Path:
    """A copy of data/<name> with its lines edited."""
    lines = (DATA / name).read_text().splitlines()
    out = tmp / name
    edited = edit(lines)
    out.write_text("\n".join(edited) + "\n" if edited else "")
    return out


def _cell(lines: list[str], row: int, col: int, value: str) -> list[str]:
    cells = lines[row].split(",")
    cells[col] = value
    return lines[:row] + [",".join(cells)] + lines[row + 1 :]


T51 = data.load_table_5_1()
GOOD_LEDGER = DATA / "thesis_values.csv"


def _ledger(tmp: Path, edit: Callable[[pd.DataFrame], pd.DataFrame]) -> Path:
    df = pd.read_csv(GOOD_LEDGER, dtype=str, keep_default_na=False)
    out = tmp / "thesis_values.csv"
    edit(df).to_csv(out, index=False)
    return out


def _fig_lines(colours: list[str], marker: str = "") -> Figure:
    fig = Figure()
    ax = fig.add_subplot()
    for i, c in enumerate(colours):
        ax.plot([0, 1], [i, i + 1], color=c, marker=marker or None, label=f"line {i}")
    return fig


_MC_COLUMNS = pd.DataFrame(columns=["system", "method", "start", "success", "nfev", "pole_error"])
_MC_ROW = pd.DataFrame(
    {"system": ["x"], "method": ["powell"], "start": ["auto"], "success": [True], "nfev": [10], "pole_error": [0.1]}
)


def _main_error(argv: list[str]) -> None:
    """Run ``python -m hoverlib.whatif argv``: a non-zero exit raises ValueError with its stderr."""
    import contextlib
    import io

    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        rc = whatif.main(argv)
    if rc:
        raise ValueError(f"exit {rc}: {err.getvalue().strip()}")


def _fig_titled(title: str) -> Figure:
    fig = Figure()
    ax = fig.add_subplot()
    ax.plot([0, 1], [0, 1])
    ax.set_title(title)
    return fig


CASES: list[Case] = [
    # ------------------------------------------------------------------ data (malformed CSV)
    Case(
        "data.table_5_1.empty_file",
        lambda p: data.load_table_5_1(_csv(p, "table_5_1.csv", lambda L: [])),
        r"file is empty",
    ),
    Case(
        "data.table_5_1.header_only",
        lambda p: data.load_table_5_1(_csv(p, "table_5_1.csv", lambda L: L[:1])),
        r"expected 60 data rows",
    ),
    Case(
        "data.table_5_1.nan_cell",
        lambda p: data.load_table_5_1(_csv(p, "table_5_1.csv", lambda L: _cell(L, 3, 5, "nan"))),
        r"line 4 .*column Q_m3_s: 'nan' is not a number",
    ),
    Case(
        "data.table_5_1.text_cell",
        lambda p: data.load_table_5_1(_csv(p, "table_5_1.csv", lambda L: _cell(L, 2, 2, "abc"))),
        r"column P_f_kPa: 'abc' is not a number",
    ),
    Case(
        "data.table_5_1.empty_cell",
        lambda p: data.load_table_5_1(_csv(p, "table_5_1.csv", lambda L: _cell(L, 2, 4, ""))),
        r"column P_c_kPa: empty cell",
    ),
    Case(
        "data.table_5_1.negative_flow",
        lambda p: data.load_table_5_1(_csv(p, "table_5_1.csv", lambda L: _cell(L, 2, 5, "-0.1"))),
        r"column Q_m3_s: -0.1 m\^3/s is below the minimum",
    ),
    Case(
        "data.table_5_1.wrong_shape_row",
        lambda p: data.load_table_5_1(_csv(p, "table_5_1.csv", lambda L: L[:2] + [L[2] + ",9"] + L[3:])),
        r"line 3, column \(all\): expected 7 fields, found 8",
    ),
    Case(
        "data.table_5_1.missing_column",
        lambda p: data.load_table_5_1(_csv(p, "table_5_1.csv", lambda L: [",".join(x.split(",")[:-1]) for x in L])),
        r"column L_kN: missing from the header",
    ),
    Case(
        "data.table_5_1.duplicate_key",
        lambda p: data.load_table_5_1(_csv(p, "table_5_1.csv", lambda L: L[:2] + [L[1]] + L[3:])),
        r"duplicate key",
    ),
    Case(
        "data.table_8_2.zero_frequency",
        lambda p: data.load_table_8_2(_csv(p, "table_8_2.csv", lambda L: _cell(L, 1, 0, "0"))),
        r"column omega_rad_s: 0 rad/s must be greater than 0",
    ),
    Case(
        "data.table_8_2.negative_frequency",
        lambda p: data.load_table_8_2(_csv(p, "table_8_2.csv", lambda L: _cell(L, 1, 0, "-0.1"))),
        r"column omega_rad_s: -0.1 rad/s must be greater than 0",
    ),
    Case(
        "data.table_8_1.zero_wave_height",
        lambda p: data.load_table_8_1(_csv(p, "table_8_1.csv", lambda L: _cell(L, 1, 1, "0"))),
        r"column wave_height_m: 0 m must be greater than 0",
    ),
    Case(
        "data.table_8_1.negative_wave_height",
        lambda p: data.load_table_8_1(_csv(p, "table_8_1.csv", lambda L: _cell(L, 1, 1, "-1.1"))),
        r"column wave_height_m: -1.1 m must be greater than 0",
    ),
    Case(
        "data.load_printed.unknown_table",
        lambda p: data.load_printed("table_9_9"),
        r"unknown table 'table_9_9'",
        KeyError,
    ),
    Case("tables.printed_decimals.text", lambda p: tables.printed_decimals("abc"), r"'abc' is not a number"),
    Case("tables.printed_decimals.nan", lambda p: tables.printed_decimals("nan"), r"'nan' is not a number"),
    Case(
        "data.constants.duplicate_name",
        lambda p: data.load_constants(_csv(p, "constants.csv", lambda L: L + [L[1]])),
        r"duplicate key",
    ),
    # ------------------------------------------------------------------ constants
    Case(
        "constants.get.unknown",
        lambda p: constants.get("cushion_aera_m2"),
        r"no constant named 'cushion_aera_m2'.*cushion_area_m2",
        KeyError,
    ),
    Case("constants.unit.unknown", lambda p: constants.unit("nope"), r"no constant named 'nope'", KeyError),
    Case("constants.source.unknown", lambda p: constants.source("nope"), r"no constant named 'nope'", KeyError),
    # ------------------------------------------------------------------ static (Chapter 5)
    Case("static.orifice_velocity.nan", lambda p: static.orifice_velocity([0.5, NAN]), r"pressure drop contains NaN"),
    Case(
        "static.orifice_velocity.negative",
        lambda p: static.orifice_velocity([0.5, -0.1]),
        r"negative pressure drop at index \[1\]",
    ),
    Case(
        "static.orifice_velocity.zero_density",
        lambda p: static.orifice_velocity(0.5, rho=0.0),
        r"air density must be positive",
    ),
    Case(
        "static.orifice_velocity.nan_density",
        lambda p: static.orifice_velocity(0.5, rho=NAN),
        r"air density",
    ),
    Case(
        "static.flow_rate.shapes",
        lambda p: static.flow_rate([1.0, 2.0], [0.5], 0.01),
        r"P_L has shape \(2,\) but P_c has shape \(1,\)",
    ),
    Case(
        "static.flow_rate.negative_area",
        lambda p: static.flow_rate(1.0, 0.5, -0.01),
        r"orifice area A_o \(m\^2\) must be positive and finite, got -0.01",
    ),
    Case("static.flow_rate.zero_area", lambda p: static.flow_rate(1.0, 0.5, 0.0), r"orifice area .* got 0.0"),
    Case("static.flow_rate.nan_area", lambda p: static.flow_rate(1.0, 0.5, NAN), r"orifice area .* got nan"),
    Case(
        "static.flow_rate.zero_c_d",
        lambda p: static.flow_rate(1.0, 0.5, 0.01, c_d=0.0),
        r"c_d|discharge",
    ),
    Case("static.fit_orifice_area.empty", lambda p: static.fit_orifice_area([], [], []), r"at least two cells"),
    Case(
        "static.fit_orifice_area.shapes",
        lambda p: static.fit_orifice_area([1.0, 2.0], [0.5, 0.5], [0.1]),
        r"must be 1-D of one length",
    ),
    Case(
        "static.fit_orifice_area.2d",
        lambda p: static.fit_orifice_area([[1.0, 2.0]], [[0.5, 0.5]], [[0.1, 0.2]]),
        r"must be 1-D of one length",
    ),
    Case(
        "static.fit_orifice_area.nan",
        lambda p: static.fit_orifice_area([1.0, NAN], [0.5, 0.5], [0.1, 0.2]),
        r"P_L contains NaN",
    ),
    Case(
        "static.flow_rate_check.missing_column",
        lambda p: static.flow_rate_check(T51.drop(columns="Q_m3_s"), 0.01),
        r"lacks column\(s\) \['Q_m3_s'\]",
    ),
    Case("static.robust_orifice_fit.nan", lambda p: static.robust_orifice_fit(T51.assign(P_L_kPa=NAN)), r"NaN"),
    Case(
        "static.effective_area.too_few",
        lambda p: static.effective_area([1.0, 2.0], [1.0, 2.0]),
        r"at least three points",
    ),
    Case("static.effective_area.empty", lambda p: static.effective_area([], []), r"at least three points"),
    Case(
        "static.effective_area.shapes",
        lambda p: static.effective_area([1.0, 2.0, 3.0], [1.0, 2.0]),
        r"1-D of one length",
    ),
    Case(
        "static.effective_area.nan",
        lambda p: static.effective_area([1.0, 2.0, NAN], [1.0, 2.0, 3.0]),
        r"P_c contains NaN",
    ),
    Case("static.cushion_perimeter.negative", lambda p: static.cushion_perimeter(-1.0, 0.7), r"must be positive"),
    Case("static.cushion_perimeter.zero", lambda p: static.cushion_perimeter(1.4, 0.0), r"must be positive"),
    Case(
        "static.cushion_perimeter.nan",
        lambda p: static.cushion_perimeter(NAN, 0.7),
        r"cushion length \(m\) must be positive and finite, got nan",
    ),
    Case(
        "static.hover_gap.zero_pressure",
        lambda p: static.hover_gap([0.1], [0.0], 4.3),
        r"cushion pressure must be positive",
    ),
    Case(
        "static.hover_gap.negative_flow",
        lambda p: static.hover_gap([-0.1], [1.0], 4.3),
        r"flow rate must be non-negative",
    ),
    Case("static.hover_gap.shapes", lambda p: static.hover_gap([0.1, 0.2], [1.0], 4.3), r"Q has shape"),
    Case(
        "static.hover_gap.zero_perimeter",
        lambda p: static.hover_gap([0.1], [1.0], 0.0),
        r"cushion perimeter L_p \(m\) must be positive and finite, got 0.0",
    ),
    Case(
        "static.hover_gap.negative_perimeter",
        lambda p: static.hover_gap([0.1], [1.0], -4.3),
        r"cushion perimeter L_p .* got -4.3",
    ),
    Case("static.hover_gap.nan_perimeter", lambda p: static.hover_gap([0.1], [1.0], NAN), r"perimeter .* got nan"),
    Case(
        "static.flow_rate_bounds.shapes",
        lambda p: static.flow_rate_bounds([1.0, 2.0], [0.5], 0.024),
        r"P_L has shape \(2,\) but P_c has shape \(1,\)",
    ),
    Case(
        "static.flow_rate_bounds.decimals_shape",
        lambda p: static.flow_rate_bounds([1.0, 2.0], [0.5, 0.5], 0.024, pressure_decimals=[2, 2, 2]),
        r"pressure_decimals of shape \(3,\) does not match the pressures' \(2,\)",
    ),
    Case(
        "static.flow_rate_bounds.negative_drop",
        lambda p: static.flow_rate_bounds([1.0, 0.4], [0.5, 0.5], 0.024),
        r"negative pressure drop P_L - P_c beyond the rounding at index \[1\]",
    ),
    Case(
        "static.flow_rate_bounds.zero_area",
        lambda p: static.flow_rate_bounds([1.0], [0.5], 0.0),
        r"orifice area .* got 0.0",
    ),
    Case(
        "static.flow_rate_check.nan_q",
        lambda p: static.flow_rate_check(T51.assign(Q_m3_s=NAN), 0.024),
        r"Q contains NaN",
    ),
    Case(
        "static.robust_orifice_fit.missing_column",
        lambda p: static.robust_orifice_fit(T51.drop(columns="P_L_kPa")),
        r"lacks column\(s\) \['P_L_kPa'\]",
    ),
    Case(
        "static.robust_orifice_fit.no_flow",
        lambda p: static.robust_orifice_fit(T51.assign(P_L_kPa=T51.P_c_kPa)),
        r"no cell has a positive pressure drop",
    ),
    Case(
        "static.hover_gap.zero_c_do",
        lambda p: static.hover_gap([0.1], [1.0], 4.3, c_do=0.0),
        r"c_do|discharge",
    ),
    Case("static.PcMap.incomplete", lambda p: static.PcMap(T51.iloc[1:]), r"grid is incomplete"),
    Case("static.PcMap.outside", lambda p: static.PcMap(T51)(25.0, 0.0), r"outside Table 5.1"),
    Case("static.PcMap.nan", lambda p: static.PcMap(T51)(NAN, 0.0), r"alpha contains NaN"),
    Case(
        "static.PcMap.missing_column",
        lambda p: static.PcMap(T51.drop(columns="P_c_kPa")),
        r"lacks column\(s\) \['P_c_kPa'\]",
    ),
    Case("static.PcMap.nan_table", lambda p: static.PcMap(T51.assign(P_c_kPa=NAN)), r"P_c_kPa contains NaN"),
    Case(
        "static.PcMap.duplicate_cell",
        lambda p: static.PcMap(pd.concat([T51, T51.iloc[:1]])),
        r"lists the cell alpha = 0.* deg, h_n = 7.* cm twice",
    ),
    Case(
        "static.PcMap.height_for_nan",
        lambda p: static.PcMap(T51).height_for(10.0, NAN),
        r"P_c contains NaN",
    ),
    Case(
        "static.PcMap.height_for_unreachable",
        lambda p: static.PcMap(T51).height_for(10.0, 9.0),
        r"no height in Table 5.1 gives P_c = 9.0",
    ),
    # ------------------------------------------------------------------ models
    Case("models.zeta_wn.wrong_length", lambda p: models.zeta_wn([1.0, 2.0]), r"quadratic .* 3 coefficients"),
    Case(
        "models.zeta_wn.unstable_constant",
        lambda p: models.zeta_wn([1.0, 2.0, -3.0]),
        r"not a stable monic second-order factor",
    ),
    Case("models.zeta_wn.nan", lambda p: models.zeta_wn([1.0, NAN, 4.0]), r"not finite"),
    Case("models.G_ch.zero_wn", lambda p: models.G_ch(wn=0.0), r"wn must be positive"),
    Case("models.G_ch.negative_zeta", lambda p: models.G_ch(zeta=-0.1), r"zeta must be .*non-negative"),
    Case("models.G_ch.nan", lambda p: models.G_ch(wn=NAN), r"wn must be positive and finite"),
    # ------------------------------------------------------------------ heave (Chapter 7 loop and waves)
    Case("heave.heave_numerator.degree", lambda p: heave.heave_numerator([1.0]), r"degree >= 2"),
    Case(
        "heave.heave_numerator.leading_zero",
        lambda p: heave.heave_numerator([0.0, 1.0, 2.0]),
        r"zero leading coefficient",
    ),
    Case(
        "heave.heave_numerator.unstable", lambda p: heave.heave_numerator([1.0, 2.0, -3.0]), r"non-positive last terms"
    ),
    Case(
        "heave.heave_numerator.nan",
        lambda p: heave.heave_numerator([1.0, NAN, 4.0]),
        r"NaN|finite",
    ),
    Case(
        "heave.third_order_heave.shape", lambda p: heave.third_order_heave([1.0, 2.0, 3.0]), r"expected 4 coefficients"
    ),
    Case(
        "heave.flat_plate_heave.unstable",
        lambda p: heave.flat_plate_heave([1.0, -1.0, 4.0]),
        r"closed right half-plane",
    ),
    Case(
        "heave.closed_loop.zero_lag",
        lambda p: heave.closed_loop(heave.flat_plate_plant(), gain=1.0, lag_pole=0.0),
        r"lag_pole must be positive and finite",
    ),
    Case(
        "heave.closed_loop.nan_gain",
        lambda p: heave.closed_loop(heave.flat_plate_plant(), gain=NAN),
        r"gain must be finite",
    ),
    Case(
        "heave.closed_loop.feedback",
        lambda p: heave.closed_loop(heave.flat_plate_plant(), gain=1.0, feedback="jerk"),
        r"feedback must be one of",
    ),
    Case(
        "heave.damping_factor.zero_wn",
        lambda p: heave.damping_factor(0.2, 0.0),
        r"wn",
    ),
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
        "heave.nonlinear_heave.one_sample",
        lambda p: heave.nonlinear_heave(np.array([0.0]), 0.01, wn=26.0, c_rise=5.0, c_drop=10.0),
        r"1-D increasing array of at least two samples",
    ),
    Case(
        "heave.nonlinear_heave.zero_wn",
        lambda p: heave.nonlinear_heave(np.linspace(0, 1, 11), 0.01, wn=0.0, c_rise=5.0, c_drop=10.0),
        r"need wn > 0",
    ),
    Case(
        "heave.third_order_heave.nan",
        lambda p: heave.third_order_heave([1.0, NAN, 576.0, 1000.0]),
        r"Eq 7.9 denominator: .* NaN or infinite coefficient",
    ),
    Case(
        "heave.flat_plate_plant.nan",
        lambda p: heave.flat_plate_plant([1.0, NAN, 676.0]),
        r"NaN or infinite coefficient",
    ),
    Case(
        "heave.wave_acceleration.unstable",
        lambda p: heave.wave_acceleration([1.0, -1.0, 4.0]),
        r"root in the closed right half-plane",
    ),
    Case(
        "heave.loop_transfer.discrete",
        lambda p: heave.loop_transfer(_DISCRETE),
        r"plant must be continuous-time",
    ),
    Case(
        "heave.loop_transfer.not_a_system",
        lambda p: heave.loop_transfer("P"),
        r"plant must be a control.TransferFunction or control.StateSpace",
    ),
    Case(
        "heave.closed_loop_poles.nan_gain",
        lambda p: heave.closed_loop_poles(heave.flat_plate_plant(), gain=NAN),
        r"gain must be finite",
    ),
    Case(
        "heave.nearest_gain.nan_target",
        lambda p: heave.nearest_gain(heave.flat_plate_plant(), [NAN, -1.0]),
        r"target_poles must be a non-empty 1-D array of finite poles",
    ),
    Case(
        "heave.nearest_gain.empty_target",
        lambda p: heave.nearest_gain(heave.flat_plate_plant(), []),
        r"target_poles must be a non-empty",
    ),
    Case(
        "heave.nearest_gain.text_target",
        lambda p: heave.nearest_gain(heave.flat_plate_plant(), ["a"]),
        r"target_poles must be numbers",
    ),
    Case(
        "heave.nearest_gain.gain_range",
        lambda p: heave.nearest_gain(heave.flat_plate_plant(), [-10.0], gain_range=(10.0, 1.0)),
        r"gain_range must be finite with 0 <= low < high",
    ),
    Case(
        "heave.NearestGain.plot_nan_gains",
        lambda p: heave.nearest_gain(heave.flat_plate_plant(), [-10.0, -7 + 17j, -7 - 17j], lag_pole=10.0).plot(
            ax=Figure().add_subplot(), gains=np.array([NAN])
        ),
        r"gains must be a non-empty 1-D array of finite gains",
    ),
    Case(
        "heave.damping_factor.negative_zeta",
        lambda p: heave.damping_factor(-0.2, 26.0),
        r"zeta must be finite and non-negative",
    ),
    Case("heave.damping_factor.nan_wn", lambda p: heave.damping_factor(0.2, NAN), r"wn must be finite and positive"),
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
        "heave.nonlinear_heave.nan_time",
        lambda p: heave.nonlinear_heave(np.array([0.0, NAN, 1.0]), 0.01, wn=26.0, c_rise=5.0, c_drop=10.0),
        r"t must be a 1-D increasing array .* all finite",
    ),
    Case(
        "heave.nonlinear_heave.nan_x0",
        lambda p: heave.nonlinear_heave(np.linspace(0, 1, 11), NAN, wn=26.0, c_rise=5.0, c_drop=10.0),
        r"initial state x0 must be finite",
    ),
    Case(
        "heave.nonlinear_heave.forcing",
        lambda p: heave.nonlinear_heave(np.linspace(0, 1, 11), 0.01, wn=26.0, c_rise=5.0, c_drop=10.0, forcing=3.0),
        r"forcing must be a callable",
    ),
    Case(
        "heave.nonlinear_heave.negative_damping",
        lambda p: heave.nonlinear_heave(np.linspace(0, 1, 11), 0.01, wn=26.0, c_rise=-5.0, c_drop=10.0),
        r"non-negative damping",
    ),
    Case(
        "heave.relative_motion.zero_frequency",
        lambda p: heave.relative_motion([0.0], wn=26.0, c=10.0),
        r"omega_e must be positive and finite",
    ),
    Case("heave.relative_motion.empty", lambda p: heave.relative_motion([], wn=26.0, c=10.0), r"omega_e is empty"),
    Case(
        "heave.height_loss_harmonic.negative_amplitude",
        lambda p: heave.height_loss_harmonic([10.0], wn=26.0, c_rise=5.0, c_drop=10.0, amplitude=-1.0),
        r"amplitude must be positive and finite",
    ),
    Case(
        "heave.height_loss.zero_frequency",
        lambda p: heave.height_loss(0.0, wn=26.0, c_rise=5.0, c_drop=10.0),
        r"omega_e must be positive and finite",
    ),
    Case(
        "heave.height_loss.samples",
        lambda p: heave.height_loss(10.0, wn=26.0, c_rise=5.0, c_drop=10.0, samples_per_period=0),
        r"samples_per_period must be an integer >= 8",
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
        lambda p: heave.wave_run(_UNSTABLE, 25.0),
        r"sys is not stable .* closed right half-plane",
    ),
    Case("heave.wave_run.improper", lambda p: heave.wave_run(_IMPROPER, 25.0), r"sys is not proper"),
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
        lambda p: heave.rms_reduction(_UNSTABLE, heave.flat_plate_heave(), [25.0]),
        r"sys is not stable",
    ),
    # ------------------------------------------------------------------ sea (Chapter 8: Eq 8.15, Table 8.1 filters)
    Case("sea.pierson_moskowitz.nan", lambda p: sea.pierson_moskowitz([1.0, NAN], 1.0), r"omega .* non-finite value"),
    Case(
        "sea.pierson_moskowitz.zero_frequency",
        lambda p: sea.pierson_moskowitz([0.0, 1.0], 1.0),
        r"omega \(rad/s\) must be positive",
    ),
    Case("sea.pierson_moskowitz.empty", lambda p: sea.pierson_moskowitz([], 1.0), r"omega \(rad/s\) is empty"),
    Case(
        "sea.pierson_moskowitz.zero_height",
        lambda p: sea.pierson_moskowitz([1.0], 0.0),
        r"h_w \(significant wave height, m\) must be positive and finite, got 0.0",
    ),
    Case("sea.peak_frequency.negative_height", lambda p: sea.peak_frequency(-1.0), r"h_w .* must be positive"),
    Case("sea.spectral_variance.nan_height", lambda p: sea.spectral_variance(NAN), r"h_w .* got nan"),
    Case(
        "sea.spectral_variance.convention",
        lambda p: sea.spectral_variance(1.0, "per second"),
        r"convention must be one of",
    ),
    Case(
        "sea.significant_wave_height.unstable",
        lambda p: sea.significant_wave_height(_UNSTABLE),
        r"pole in the closed right half-plane",
    ),
    Case(
        "sea.significant_wave_height.improper",
        lambda p: sea.significant_wave_height(_IMPROPER),
        r"must be strictly proper",
    ),
    Case(
        "sea.significant_wave_height.negative_spectrum",
        lambda p: sea.significant_wave_height(lambda w: -np.ones_like(w)),
        r"a spectral density must be finite and non-negative",
    ),
    Case(
        "sea.significant_wave_height.not_a_spectrum",
        lambda p: sea.significant_wave_height(3.0),
        r"spectrum must be a callable of omega or a control.TransferFunction",
    ),
    Case("sea.sea_filter.beaufort_3", lambda p: sea.sea_filter(3), r"beaufort must be one of Table 8.1's"),
    Case("sea.sea_filter.fraction", lambda p: sea.sea_filter(4.5), r"got 4.5"),
    Case("sea.filter_tf.short", lambda p: sea.filter_tf([1.0, 2.0]), r"coefficients must be 5 finite numbers"),
    Case("sea.filter_tf.nan", lambda p: sea.filter_tf([1.0, NAN, 1, 1, 1]), r"coefficients must be 5 finite numbers"),
    Case("sea.filter_tf.form", lambda p: sea.filter_tf([1.0, 1, 1, 1, 1], form="s5"), r"form must be one of"),
    Case("sea.default_omega.zero_height", lambda p: sea.default_omega(0.0), r"h_w .* must be positive"),
    Case(
        "sea.fit_error.negative_frequency",
        lambda p: sea.fit_error([1.0, 1, 1, 1, 1], 1.0, [-1.0, 1.0]),
        r"omega \(rad/s\) must be positive",
    ),
    Case("sea.fit_error.criterion", lambda p: sea.fit_error([1.0, 1, 1, 1, 1], 1.0, criterion="abs"), r"criterion"),
    Case("sea.fit_sea_filter.zero_height", lambda p: sea.fit_sea_filter(0.0), r"h_w .* must be positive"),
    Case(
        "sea.fit_sea_filter.unstable_x0",
        lambda p: sea.fit_sea_filter(1.0, x0=[1.0, -1.0, 1, 1, 1], multistart=False),
        r"x0 .* is not a stable quartic with positive gain",
    ),
    Case("sea.fit_sea_filter.empty_omega", lambda p: sea.fit_sea_filter(1.0, omega=[]), r"omega \(rad/s\) is empty"),
    Case(
        "sea.fit_sea_filter.no_start",
        lambda p: sea.fit_sea_filter(1.0, multistart=False),
        r"multistart=False needs a start x0",
    ),
    # ------------------------------------------------------------------ wiener (Appendix G, Chapter 8's designs)
    Case("wiener.h2_norm2.unstable", lambda p: wiener.h2_norm2(_UNSTABLE), r"not stable .* no mean square"),
    Case("wiener.h2_norm2.improper", lambda p: wiener.h2_norm2(_IMPROPER), r"non-proper"),
    Case(
        "wiener.h2_norm2.nan", lambda p: wiener.h2_norm2(control.tf([NAN], [1.0, 1.0])), r"NaN or infinite coefficient"
    ),
    Case("wiener.h2_norm2.discrete", lambda p: wiener.h2_norm2(_DISCRETE), r"sys must be continuous-time"),
    Case("wiener.h2_norm2.not_a_system", lambda p: wiener.h2_norm2("G"), r"sys must be a control.TransferFunction"),
    Case(
        "wiener.spectral_factor.odd",
        lambda p: wiener.spectral_factor([1.0, 0.0], [1.0, 0.0, 1.0]),
        r"numerator has odd degree 1: not even in s",
    ),
    Case(
        "wiener.spectral_factor.negative",
        lambda p: wiener.spectral_factor([-1.0], [1.0, 0.0, -1.0]),
        r"numerator is not positive on the imaginary axis",
    ),
    Case(
        "wiener.spectral_factor.axis_zero",
        lambda p: wiener.spectral_factor([1.0], [1.0, 0.0, 0.0]),
        r"denominator vanishes on the imaginary axis",
    ),
    Case("wiener.spectral_factor.empty", lambda p: wiener.spectral_factor([], [1.0]), r"numerator is zero"),
    Case(
        "wiener.causal_part.axis_pole",
        lambda p: wiener.causal_part(control.tf([1.0], [1.0, 0.0, 1.0])),
        r"pole on the imaginary axis",
    ),
    Case("wiener.causal_part.not_a_system", lambda p: wiener.causal_part([1.0]), r"X must be a control"),
    Case(
        "wiener.optimal_h.unstable_plant",
        lambda p: wiener.optimal_h(_UNSTABLE, _SEA4, _NOISE),
        r"P is not stable: pole\(s\) \[1.0\]",
    ),
    Case(
        "wiener.optimal_h.improper_sea",
        lambda p: wiener.optimal_h(_PLANT, _IMPROPER, _NOISE),
        r"D is improper",
    ),
    Case(
        "wiener.optimal_h.plant_zero_at_origin",
        lambda p: wiener.optimal_h(heave.flat_plate_plant(), _SEA4, _NOISE),
        r"P has zero\(s\) .* in the closed right half-plane",
    ),
    Case(
        "wiener.optimal_h.negative_lambda",
        lambda p: wiener.optimal_h(_PLANT, _SEA4, _NOISE, -1.0),
        r"lam \(Lagrange multiplier\) must be finite and non-negative",
    ),
    Case(
        "wiener.optimal_h.no_noise",
        lambda p: wiener.optimal_h(_PLANT, _SEA4, 0.0),
        r"M \(noise level\) must be finite and non-zero",
    ),
    Case("wiener.optimal_h.not_a_system", lambda p: wiener.optimal_h("P", _SEA4, _NOISE), r"P must be a control"),
    Case("wiener.noncausal_h.nan_lambda", lambda p: wiener.noncausal_h(_PLANT, _SEA4, _NOISE, NAN), r"lam .* got nan"),
    Case(
        "wiener.controller.unit_h",
        lambda p: wiener.controller(_PLANT, control.tf([1.0], [1.0])),
        r"H = 1 identically: no finite controller",
    ),
    Case("wiener.design.negative_lambda", lambda p: wiener.design(_PLANT, _SEA4, _NOISE, -1.0), r"lam .* non-negative"),
    Case("wiener.thesis_controller.nan_gain", lambda p: wiener.thesis_controller(NAN), r"gain K must be finite"),
    Case(
        "wiener.thesis_controller.zero_pole", lambda p: wiener.thesis_controller(1.0, 0.0), r"pole a must be positive"
    ),
    Case(
        "wiener.white_noise.not_a_generator",
        lambda p: wiener.white_noise(1, 10, 0.1),
        r"rng must be a numpy.random.Generator",
    ),
    Case(
        "wiener.white_noise.zero_dt",
        lambda p: wiener.white_noise(np.random.default_rng(1), 10, 0.0),
        r"dt must be positive and finite",
    ),
    Case(
        "wiener.white_noise.fraction",
        lambda p: wiener.white_noise(np.random.default_rng(1), 2.5, 0.1),
        r"n must be a positive integer",
    ),
    Case(
        "wiener.loop.not_a_controller",
        lambda p: wiener.loop(_PLANT, _SEA4, _NOISE, "C"),
        r"C must be a transfer function or a number",
    ),
    Case("wiener.loop.improper_controller", lambda p: wiener.loop(_PLANT, _SEA4, _NOISE, _IMPROPER), r"non-proper"),
    Case(
        "wiener.Loop.cost_negative_lambda",
        lambda p: wiener.loop(_PLANT, _SEA4, _NOISE, wiener.thesis_controller(1.0)).cost(-1.0),
        r"lam .* non-negative",
    ),
    Case(
        "wiener.Loop.simulate_shapes",
        lambda p: wiener.loop(_PLANT, _SEA4, _NOISE, wiener.thesis_controller(1.0)).simulate(
            np.linspace(0, 1, 11), np.zeros(11), np.zeros(10)
        ),
        r"same length",
    ),
    Case(
        "wiener.Loop.g_mean_square_sd_zero",
        lambda p: wiener.loop(_PLANT, _SEA4, _NOISE, wiener.thesis_controller(1.0)).g_mean_square_sd(0.0),
        r"duration must be positive and finite",
    ),
    Case(
        "wiener.lqg_controller.lambda_zero",
        lambda p: wiener.lqg_controller(_PLANT, _SEA4, _NOISE, 0.0),
        r"lam = 0 with a strictly proper P: .* singular",
    ),
    Case(
        "wiener.lqg_controller.unstable_sea",
        lambda p: wiener.lqg_controller(_PLANT, _UNSTABLE, _NOISE, 0.01),
        r"D is not stable",
    ),
    # ------------------------------------------------------------------ ride (Chapter 9: ISO 2631, Eqs 9.1-9.3)
    Case(
        "ride.load_iso2631_1974_levels.header_only",
        lambda p: ride.load_iso2631_1974_levels(_csv(p, "iso2631_1974_fdp_levels.csv", lambda L: L[:1])),
        r"expected 9 data rows",
    ),
    Case(
        "ride.load_iso2631_1974_levels.nan",
        lambda p: ride.load_iso2631_1974_levels(
            _csv(p, "iso2631_1974_fdp_levels.csv", lambda L: _cell(L, 1, 2, "nan"))
        ),
        r"line 2 .*column a_flat_m_s2: 'nan' is not a number",
    ),
    Case(
        "ride.load_iso2631_1997_parameters.header_only",
        lambda p: ride.load_iso2631_1997_parameters(_csv(p, "iso2631_1997_weighting_parameters.csv", lambda L: L[:1])),
        r"expected 3 data rows",
    ),
    Case(
        "ride.load_iso2631_1997_factors.header_only",
        lambda p: ride.load_iso2631_1997_factors(_csv(p, "iso2631_1997_weighting_factors.csv", lambda L: L[:1])),
        r"expected 61 data rows",
    ),
    Case(
        "ride.load_iso2631_1997_factors.negative",
        lambda p: ride.load_iso2631_1997_factors(
            _csv(p, "iso2631_1997_weighting_factors.csv", lambda L: _cell(L, 1, 3, "-5"))
        ),
        r"column factor_x1000: -5 must be greater than 0",
    ),
    Case(
        "ride.load_iso2631_1997_comfort.text",
        lambda p: ride.load_iso2631_1997_comfort(_csv(p, "iso2631_1997_comfort.csv", lambda L: _cell(L, 1, 1, "abc"))),
        r"column lower_m_s2: 'abc' is not a number",
    ),
    Case("ride.iso2631_1974_fdp.nan", lambda p: ride.iso2631_1974_fdp([1.0, NAN], 8), r"f_hz contains NaN or inf"),
    Case(
        "ride.iso2631_1974_fdp.below_1_hz",
        lambda p: ride.iso2631_1974_fdp([0.5], 8),
        r"f_hz = 0.5 Hz is outside the ISO 2631:1974 curves \(1-80 Hz\)",
    ),
    Case(
        "ride.iso2631_1974_fdp.zero_exposure",
        lambda p: ride.iso2631_1974_fdp([4.0], 0.0),
        r"exposure_h must be positive",
    ),
    Case(
        "ride.iso2631_1974_fdp.long_exposure",
        lambda p: ride.iso2631_1974_fdp([4.0], 48),
        r"exposure_h = 48 h is outside the ISO 2631:1974 exposure times",
    ),
    Case("ride.iso2631_1974_exposure_limit.empty", lambda p: ride.iso2631_1974_exposure_limit([], 8), r"f_hz is empty"),
    Case(
        "ride.iso2631_1974_reduced_comfort.nan_exposure",
        lambda p: ride.iso2631_1974_reduced_comfort([4.0], NAN),
        r"exposure_h contains NaN",
    ),
    Case(
        "ride.allowable_exposure_1974.shapes",
        lambda p: ride.allowable_exposure_1974([1.0, 2.0], [0.1]),
        r"f_hz has 2 bands but a_rms_m_s2 has 1",
    ),
    Case(
        "ride.allowable_exposure_1974.negative",
        lambda p: ride.allowable_exposure_1974([1.0, 2.0], [0.1, -0.1]),
        r"a_rms_m_s2 must not be negative",
    ),
    Case(
        "ride.allowable_exposure_1974.below_range",
        lambda p: ride.allowable_exposure_1974([0.5, 4.0], [0.1, 0.1]),
        r"band\(s\) at \[0.5\] Hz lie outside the 1974 curves",
    ),
    Case(
        "ride.allowable_exposure_1974.boundary",
        lambda p: ride.allowable_exposure_1974([4.0], [0.1], boundary="x"),
        r"boundary must be one of",
    ),
    Case("ride.weighting.unknown", lambda p: ride.weighting("Wz"), r"unknown weighting 'Wz'", ValueError),
    Case(
        "ride.Weighting.negative_frequency",
        lambda p: ride.Weighting("x", -1, 0.7, 100, 0.7, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91),
        r"f1 must be a positive, finite frequency",
    ),
    Case(
        "ride.Weighting.half_step",
        lambda p: ride.Weighting("x", 0.4, 0.7, 100, 0.7, 12.5, 12.5, 0.63, 2.37, 0.91, math.inf, 0.91),
        r"f5 and f6 must both be finite or both inf",
    ),
    Case("ride.wk.zero_frequency", lambda p: ride.wk([0.0]), r"f_hz must be positive, got a minimum of 0"),
    Case("ride.wf.nan", lambda p: ride.wf([NAN]), r"f_hz contains NaN"),
    Case(
        "ride.weighted_rms.shapes",
        lambda p: ride.weighted_rms(_F_GRID, np.ones(49)),
        r"psd has shape \(49,\) but f_hz has \(50,\)",
    ),
    Case(
        "ride.weighted_rms.decreasing_grid",
        lambda p: ride.weighted_rms(_F_GRID[::-1], np.ones(50)),
        r"f_hz must be strictly increasing",
    ),
    Case(
        "ride.weighted_rms.limits",
        lambda p: ride.weighted_rms(_F_GRID, np.ones(50), f_low=20.0),
        r"integration limits \[20, 10\] Hz must lie inside the grid",
    ),
    Case(
        "ride.weighted_rms.weighting",
        lambda p: ride.weighted_rms(_F_GRID, np.ones(50), "sideways"),
        r"unknown weighting 'sideways'",
    ),
    Case("ride.vdv.shapes", lambda p: ride.vdv([0.0, 1.0, 2.0], [0.0, 1.0]), r"t_s and a must be 1-D of one length"),
    Case("ride.vdv.empty", lambda p: ride.vdv([], []), r"t_s is empty"),
    Case("ride.msdv.nan_time", lambda p: ride.msdv([0.0, NAN, 2.0], [0.0, 1.0, 0.0]), r"t_s contains NaN"),
    Case(
        "ride.vdv_gaussian.negative",
        lambda p: ride.vdv_gaussian(-1.0, 10.0),
        r"a_w_rms must be finite and non-negative",
    ),
    Case("ride.msdv_stationary.zero_duration", lambda p: ride.msdv_stationary(1.0, 0.0), r"duration_s must be finite"),
    Case("ride.motion_sickness_incidence.nan", lambda p: ride.motion_sickness_incidence(NAN), r"msdv must be finite"),
    Case("ride.comfort_reactions.negative", lambda p: ride.comfort_reactions(-0.1), r"a_w_rms must be finite"),
    Case("ride.third_octave_bands.reversed", lambda p: ride.third_octave_bands(10.0, 1.0), r"f_min_hz = 10 is above"),
    Case("ride.third_octave_bands.zero", lambda p: ride.third_octave_bands(0.0, 1.0), r"band limits must be positive"),
    Case(
        "ride.third_octave_spectrum.resolution",
        lambda p: ride.third_octave_spectrum(_T_REC, np.sin(_T_REC), f_min_hz=1, f_max_hz=10, resolution=0),
        r"resolution \(frequency bins per band\) must be a positive integer",
    ),
    Case(
        "ride.third_octave_spectrum.nyquist",
        lambda p: ride.third_octave_spectrum(_T_REC, np.sin(_T_REC), f_min_hz=1, f_max_hz=1000),
        r"beyond the Nyquist frequency",
    ),
    Case(
        "ride.third_octave_spectrum.uneven",
        lambda p: ride.third_octave_spectrum(np.r_[_T_REC[:10], _T_REC[11:]], np.zeros(2000), f_min_hz=1, f_max_hz=10),
        r"t_s must be uniformly spaced and increasing",
    ),
    Case(
        "ride.third_octave_spectrum.nan",
        lambda p: ride.third_octave_spectrum(_T_REC, np.full(2001, NAN), f_min_hz=1, f_max_hz=10),
        r"a contains NaN",
    ),
    Case(
        "ride.scale_frequency.zero",
        lambda p: ride.scale_frequency(heave.flat_plate_heave(), 0.0),
        r"factor must be finite and positive",
    ),
    Case("ride.scale_frequency.not_a_system", lambda p: ride.scale_frequency("G", 2.0), r"sys must be a control"),
    Case("ride.scale_frequency.discrete", lambda p: ride.scale_frequency(_DISCRETE, 2.0), r"must be continuous-time"),
    Case(
        "ride.FroudeScaling.zero_scale", lambda p: ride.FroudeScaling(0.0, 9.81), r"scale must be finite and positive"
    ),
    Case(
        "ride.FroudeScaling.from_lift_balance_nan_area",
        lambda p: ride.FroudeScaling.from_lift_balance(0.19, 2.0, NAN, 69.4, 9.81),
        r"area_m2 must be finite and positive",
    ),
    Case(
        "ride.ride_discomfort_index.shapes",
        lambda p: ride.ride_discomfort_index(_F_GRID, np.ones(49), np.ones(50)),
        r"transmissibility has shape \(49,\) but f_hz has \(50,\)",
    ),
    Case(
        "ride.ride_discomfort_index.negative_sea",
        lambda p: ride.ride_discomfort_index(_F_GRID, np.ones(50), -np.ones(50)),
        r"sea_psd must not be negative",
    ),
    Case(
        "ride.ride_discomfort_index.limits",
        lambda p: ride.ride_discomfort_index(_F_GRID, np.ones(50), np.ones(50), f_low=5, f_t=2),
        r"limits f_low = 5 Hz, f_t = 2 Hz must satisfy",
    ),
    Case(
        "ride.ride_discomfort_index.nan",
        lambda p: ride.ride_discomfort_index(_F_GRID, np.full(50, NAN), np.ones(50)),
        r"transmissibility contains NaN",
    ),
    Case("ride.TransferChain.empty", lambda p: ride.TransferChain([]), r"needs at least one block"),
    Case(
        "ride.TransferChain.not_a_block",
        lambda p: ride.TransferChain([("a", 3.0)]),
        r"block 'a' must be a control.TransferFunction or a callable",
    ),
    Case(
        "ride.TransferChain.discrete",
        lambda p: ride.TransferChain([("a", _DISCRETE)]),
        r"block 'a' must be continuous-time",
    ),
    Case(
        "ride.TransferChain.negative_modulus",
        lambda p: ride.TransferChain([("a", lambda f: -f)]).magnitude([1.0]),
        r"block 'a' must return one non-negative modulus per frequency",
    ),
    Case(
        "ride.TransferChain.total_of_modulus",
        lambda p: ride.TransferChain([("a", lambda f: f)]).total(),
        r"are modulus functions: the chain has no rational G\(s\)",
    ),
    Case(
        "ride.TransferChain.response_shapes",
        lambda p: ride.TransferChain([("a", control.tf([1.0], [1.0, 1.0]))]).response_psd(_F_GRID, np.ones(49)),
        r"input_psd has shape \(49,\) but f_hz has \(50,\)",
    ),
    # ------------------------------------------------------------------ rebuild.ch5 (Chapter 5 rows)
    Case(
        "rebuild.ch5.cell_id.fraction", lambda p: ch5.cell_id(2.5, 5), r"h_n_cm = 2.5 is not on the grid of Table 5.1"
    ),
    Case("rebuild.ch5.cell_id.nan", lambda p: ch5.cell_id(NAN, 5), r"h_n_cm = nan is not on the grid"),
    Case("rebuild.ch5.cell_id.off_grid", lambda p: ch5.cell_id(3, 7), r"alpha_deg = 7 is not on the grid"),
    Case("rebuild.ch5.cell_id.text", lambda p: ch5.cell_id("x", 5), r"h_n_cm must be a number, got 'x'"),
    Case(
        "rebuild.ch5.flow_check.reading",
        lambda p: ch5.flow_check("exact"),
        r"reading must be 'table' or 'printed', got 'exact'",
    ),
    # ------------------------------------------------------------------ rebuild.ch6 (Chapter 6)
    Case("rebuild.ch6.h_loss_mm.nan", lambda p: ch6.h_loss_mm(NAN), r"h_n contains NaN"),
    Case("rebuild.ch6.h_loss_mm.outside", lambda p: ch6.h_loss_mm(9.0), r"outside Table 5.1"),
    Case("rebuild.ch6.h_loss_mm.below_table", lambda p: ch6.h_loss_mm(-3.0), r"no height in Table 5.1 gives P_c"),
    Case(
        "rebuild.ch6.closed_loop_reading.unknown",
        lambda p: ch6.closed_loop_reading("parallel"),
        r"reading must be one of \['nearest', 'pair', 'series'\], got 'parallel'",
    ),
    Case(
        "rebuild.ch6.aero_drag.zero_pressure",
        lambda p: ch6.aero_drag(1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0),
        r"positive finite inputs; bad: p_c_pa=0.0",
    ),
    Case(
        "rebuild.ch6.aero_drag.nan_weight",
        lambda p: ch6.aero_drag(NAN, 1.0, 1.0, 1.0, 1.0, 1000.0, 1.0),
        r"bad: weight_n=nan",
    ),
    Case(
        "rebuild.ch6.pc_ratio_for_drag_reduction.hundred",
        lambda p: ch6.pc_ratio_for_drag_reduction(100.0),
        r"reduction must be in \[0, 100\) %, got 100.0",
    ),
    Case(
        "rebuild.ch6.pc_ratio_for_drag_reduction.nan",
        lambda p: ch6.pc_ratio_for_drag_reduction(NAN),
        r"reduction must be in \[0, 100\) %, got nan",
    ),
    Case(
        "rebuild.ch6.drag_reduction_at_equilibrium.zero",
        lambda p: ch6.drag_reduction_at_equilibrium(0.0),
        r"positive finite inputs; bad: weight_n=0.0, p_c_pa=0.0",
    ),
    # ------------------------------------------------------------------ rebuild.ch7 (Chapter 7 surrogates)
    Case(
        "rebuild.ch7.experiment.unknown",
        lambda p: ch7.experiment("fig7_99"),
        r"no surrogate experiment 'fig7_99'",
        KeyError,
    ),
    Case(
        "rebuild.ch7.experiment.release_index",
        lambda p: ch7.experiment("release", 9),
        r"release index must be an integer 0..5 .*, got 9",
    ),
    Case("rebuild.ch7.experiment.release_none", lambda p: ch7.experiment("release"), r"release index .* got None"),
    Case("rebuild.ch7.fit.unknown", lambda p: ch7.fit("fig7_99"), r"no Chapter 7 fit 'fig7_99'", KeyError),
    Case("rebuild.ch7.fit.missing_trace", lambda p: ch7.fit("fig7_7"), r"fit\('fig7_7'\) needs the trace"),
    Case("rebuild.ch7.fit.unknown_trace", lambda p: ch7.fit("fig7_7", "speed"), r"no trace 'speed'", KeyError),
    Case("rebuild.ch7.fit.reading", lambda p: ch7.fit("fig7_14", "B"), r"reading must be 'start', 'A', .* got 'B'"),
    Case("rebuild.ch7.zeta_of.negative_constant", lambda p: ch7.zeta_of((1.0, -4.0)), r"needs finite b and c > 0"),
    Case("rebuild.ch7.zeta_of.nan", lambda p: ch7.zeta_of((NAN, 4.0)), r"needs finite b and c > 0.*nan"),
    Case("rebuild.ch7.zeta_of.wrong_length", lambda p: ch7.zeta_of((1.0,)), r"given as \(b, c\), got \(1.0,\)"),
    Case(
        "rebuild.ch7.quantity.unknown",
        lambda p: ch7.quantity("ch7.eq7_1.zeros"),
        r"'ch7.eq7_1.zeros' is not a Chapter 7 surrogate ledger row; did you mean ch7.eq7_1.zero",
        KeyError,
    ),
    Case(
        "rebuild.ch7.rebuilt_sd.unknown", lambda p: ch7.rebuilt_sd("ch7.nope"), r"not a Chapter 7 surrogate", KeyError
    ),
    Case("rebuild.ch7.tolerance.unknown", lambda p: ch7.tolerance("ch7.nope", 1.0), r"not a Chapter 7", KeyError),
    Case(
        "rebuild.ch7.tolerance.zero_thesis_value",
        lambda p: ch7.tolerance("ch7.eq7_1.zero", 0.0),
        r"finite non-zero thesis value, got 0.0",
    ),
    Case(
        "rebuild.ch7.tolerance.nan", lambda p: ch7.tolerance("ch7.eq7_1.zero", NAN), r"non-zero thesis value, got nan"
    ),
    Case("rebuild.ch7.cramer_rao_sd.unknown", lambda p: ch7.cramer_rao_sd("ch7.nope"), r"not a Chapter 7", KeyError),
    Case(
        "rebuild.ch7.cramer_rao_sd.no_truth",
        lambda p: ch7.cramer_rao_sd("ch7.fig7_15.quad_s"),
        r"has no true model of the fit's structure",
    ),
    Case("rebuild.ch7.true_value.no_truth", lambda p: ch7.true_value("ch7.fig7_15.quad_s"), r"has no true model"),
    Case("rebuild.ch7.identifiable_noise.unknown", lambda p: ch7.identifiable_noise("x"), r"not a Chapter 7", KeyError),
    Case(
        "rebuild.ch7.identifiability_table.empty", lambda p: ch7.identifiability_table([]), r"needs a list of row ids"
    ),
    Case(
        "rebuild.ch7.identifiability_table.string",
        lambda p: ch7.identifiability_table("ch7.eq7_3.zero"),
        r"needs a list of row ids, got 'ch7.eq7_3.zero'",
    ),
    Case("rebuild.ch7.plot_identifiability.empty", lambda p: ch7.plot_identifiability([]), r"needs a list of row ids"),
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
    Case("rebuild.ch7.release_window.negative", lambda p: ch7.release_window(-1), r"release index .* got -1"),
    Case("rebuild.ch7.release_prediction.index", lambda p: ch7.release_prediction(6), r"release index .* got 6"),
    Case("rebuild.ch7.release_ratio_sd.which", lambda p: ch7.release_ratio_sd("gain"), r"'zeta' or 'wn', got 'gain'"),
    Case(
        "rebuild.ch7.cost_profile_real_pole.negative",
        lambda p: ch7.cost_profile_real_pole("height", (-5.0,)),
        r"positive finite magnitudes \(rad/s\), got \(-5.0,\)",
    ),
    Case(
        "rebuild.ch7.cost_profile_real_pole.empty",
        lambda p: ch7.cost_profile_real_pole("height", ()),
        r"non-empty sequence of positive finite magnitudes",
    ),
    Case("rebuild.ch7.profile_table.trace", lambda p: ch7.profile_table("speed"), r"no trace 'speed'", KeyError),
    Case("rebuild.ch7.quadratic_3p3ft.reading", lambda p: ch7.quadratic_3p3ft("B"), r"reading must be .* got 'B'"),
    # ------------------------------------------------------------------ rebuild.ch7_loop (Figs 7.8, 7.12, height loss)
    Case(
        "rebuild.ch7_loop.pair_zeta_wn.real",
        lambda p: ch7_loop.pair_zeta_wn(np.array([-1.0, -2.0, -3.0])),
        r"no complex pair among",
    ),
    Case("rebuild.ch7_loop.pair_zeta_wn.empty", lambda p: ch7_loop.pair_zeta_wn(np.array([])), r"non-empty array"),
    Case(
        "rebuild.ch7_loop.pair_zeta_wn.nan",
        lambda p: ch7_loop.pair_zeta_wn(np.array([complex(NAN, 1.0), complex(NAN, -1.0)])),
        r"non-empty array of finite numbers",
    ),
    Case(
        "rebuild.ch7_loop.s_coefficient.negative",
        lambda p: ch7_loop.s_coefficient(-1.0),
        r"lag_pole must be finite and >= 0 \(rad/s\), got -1.0",
    ),
    Case("rebuild.ch7_loop.s_coefficient.nan", lambda p: ch7_loop.s_coefficient(NAN), r"lag_pole .* got nan"),
    Case(
        "rebuild.ch7_loop.pole_1000_effect.against",
        lambda p: ch7_loop.pole_1000_effect("nothing"),
        r"against must be one of \['flat_plate', 'dropped'\], got 'nothing'",
    ),
    Case("rebuild.ch7_loop.damping_pair.ratio", lambda p: ch7_loop.damping_pair(0.5), r"must be at least 1, got 0.5"),
    Case("rebuild.ch7_loop.damping_pair.nan", lambda p: ch7_loop.damping_pair(NAN), r"must be at least 1, got nan"),
    Case(
        "rebuild.ch7_loop.damping_pair.negative_mean",
        lambda p: ch7_loop.damping_pair(2.0, -1.0),
        r"c_mean must be positive and finite \(1/s\), got -1.0",
    ),
    Case(
        "rebuild.ch7_loop.loss_at.zero_frequency",
        lambda p: ch7_loop.loss_at(0.0, c_mean=10.92, wn=26.0),
        r"omega_e must be positive and finite \(rad/s\), got 0.0",
    ),
    Case(
        "rebuild.ch7_loop.loss_at.negative_frequency",
        lambda p: ch7_loop.loss_at(-1.0, c_mean=10.92, wn=26.0),
        r"omega_e must be positive .* got -1.0",
    ),
    Case("rebuild.ch7_loop.loss_at.zero_wn", lambda p: ch7_loop.loss_at(15.0, c_mean=10.92, wn=0.0), r"need wn > 0"),
    Case("rebuild.ch7_loop.zeta_ways.zero", lambda p: ch7_loop.zeta_ways(0.0), r"omega_e must be positive and finite"),
    Case("rebuild.ch7_loop.zeta_ways.nan", lambda p: ch7_loop.zeta_ways(NAN), r"omega_e must be positive and finite"),
    # ------------------------------------------------------------------ rebuild.appE (Appendix E studies)
    Case(
        "rebuild.appE.perturbed_start.negative_scale",
        lambda p: appE.perturbed_start(control.tf([1.0], [1.0, 1.0]), -0.5, 1),
        r"scale must be a finite number >= 0 .*, got -0.5",
    ),
    Case(
        "rebuild.appE.perturbed_start.nan_scale",
        lambda p: appE.perturbed_start(control.tf([1.0], [1.0, 1.0]), NAN, 1),
        r"scale must be a finite number >= 0 .*, got nan",
    ),
    Case(
        "rebuild.appE.perturbed_start.improper",
        lambda p: appE.perturbed_start(control.tf([1.0, 1.0, 1.0], [1.0, 1.0]), 0.5, 1),
        r"not proper",
    ),
    Case(
        "rebuild.appE.monte_carlo.no_systems",
        lambda p: appE.monte_carlo({}),
        r"monte_carlo: no systems",
    ),
    Case(
        "rebuild.appE.monte_carlo.negative_noise",
        lambda p: appE.monte_carlo(
            {"x": (control.tf([1.0], [1.0, 1.0]), 0, 1, np.arange(50) * 0.01)}, noise_levels=(-0.01,)
        ),
        r"noise_levels must be non-empty, finite and >= 0, got \(-0.01,\)",
    ),
    Case(
        "rebuild.appE.monte_carlo.no_starts",
        lambda p: appE.monte_carlo({"x": (control.tf([1.0], [1.0, 1.0]), 0, 1, np.arange(50) * 0.01)}, n_starts=0),
        r"n_starts must be an integer >= 1, got 0",
    ),
    Case(
        "rebuild.appE.powell_test_scaling.zero_scale",
        lambda p: appE.powell_test_scaling(scales=(0.0,)),
        r"scales must be a non-empty sequence of positive finite factors, got \(0.0,\)",
    ),
    Case(
        "rebuild.appE.powell_test_scaling.empty",
        lambda p: appE.powell_test_scaling(scales=()),
        r"scales must be a non-empty sequence",
    ),
    Case(
        "rebuild.appE.powell_test_scaling.x0_shape",
        lambda p: appE.powell_test_scaling(scales=(1.0,), x0=(1.0,)),
        r"x0 must be two finite numbers, got \(1.0,\)",
    ),
    Case(
        "rebuild.appE.powell_comparison.method",
        lambda p: appE.powell_comparison(("newton",)),
        r"methods must be a non-empty sequence of 'powell_thesis' and 'powell', got \('newton',\)",
    ),
    Case(
        "rebuild.appE.monte_carlo_summary.columns",
        lambda p: appE.monte_carlo_summary(pd.DataFrame({"x": [1]}), 1000),
        r"mc lacks column\(s\) \['system', 'method'",
    ),
    Case(
        "rebuild.appE.monte_carlo_summary.empty",
        lambda p: appE.monte_carlo_summary(_MC_COLUMNS, 1000),
        r"mc has no rows",
    ),
    Case(
        "rebuild.appE.monte_carlo_summary.budget",
        lambda p: appE.monte_carlo_summary(_MC_ROW, 0),
        r"budget must be a positive integer number of evaluations, got 0",
    ),
    # ------------------------------------------------------------------ rebuild.ch8 (Chapter 8 and Appendix G pages)
    Case(
        "rebuild.ch8.compare.unknown",
        lambda p: ch8.compare(["ch8.nope"]),
        r"'ch8.nope' is not a Chapter 8 ledger row",
        KeyError,
    ),
    Case("rebuild.ch8.printed_coefficients.beaufort_3", lambda p: ch8.printed_coefficients(3), r"no Beaufort 3 row"),
    Case("rebuild.ch8.range_grid.zero", lambda p: ch8.range_grid(0.0), r"omega_max must be positive and finite"),
    Case("rebuild.ch8.range_scan.criterion", lambda p: ch8.range_scan("x"), r"criterion must be one of"),
    Case("rebuild.ch8.refit_table_8_1.reading", lambda p: ch8.refit_table_8_1("x"), r"reading must be 'table'"),
    Case("rebuild.ch8.abs_d.zero_frequency", lambda p: ch8.abs_d([0.0]), r"omega must be a non-empty array of finite"),
    Case("rebuild.ch8.abs_d.nan", lambda p: ch8.abs_d([NAN]), r"omega must be a non-empty array of finite"),
    Case("rebuild.ch8.abs_d_tolerance.off_table", lambda p: ch8.abs_d_tolerance(3.0), r"no row at omega = 3.0 rad/s"),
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
    Case("rebuild.ch8.fig_8_2_fit.source", lambda p: ch8.fig_8_2_fit("x"), r"source must be 'printed' or 'rebuilt'"),
    Case("rebuild.ch8.thesis_c.negative", lambda p: ch8.thesis_c(-1.0), r"gain K must be finite and non-negative"),
    Case("rebuild.ch8.gain_study.one_gain", lambda p: ch8.gain_study(1), r"n \(number of gains\) must be an integer"),
    Case("rebuild.ch8.wiener_design.negative", lambda p: ch8.wiener_design(-1.0), r"lam .* non-negative"),
    Case("rebuild.ch8.lqg_design.zero", lambda p: ch8.lqg_design(0.0), r"LQG problem is singular"),
    Case(
        "rebuild.ch8.lqg_wiener_difference.none",
        lambda p: ch8.lqg_wiener_difference(0),
        r"n \(number of frequencies\) must be a positive integer",
    ),
    # ------------------------------------------------------------------ rebuild.ch9 (Chapter 9 page)
    Case("rebuild.ch9.model.unknown", lambda p: ch9.model("on"), r"unknown case 'on'"),
    Case("rebuild.ch9.wave_run.unknown", lambda p: ch9.wave_run("x"), r"unknown case 'x'"),
    Case("rebuild.ch9.transfer_chain.unknown", lambda p: ch9.transfer_chain("x"), r"unknown case 'x'"),
    Case("rebuild.ch9.sea_psd_hz.zero", lambda p: ch9.sea_psd_hz([0.0], 1.0), r"f_hz must be finite and positive"),
    Case("rebuild.ch9.sea_psd_hz.zero_height", lambda p: ch9.sea_psd_hz([1.0], 0.0), r"h_w .* must be positive"),
    Case("rebuild.ch9.cushion_average.nan", lambda p: ch9.cushion_average([NAN]), r"f_hz must be finite and positive"),
    Case("rebuild.ch9.cushion_average.empty", lambda p: ch9.cushion_average([]), r"f_hz is empty"),
    Case(
        "rebuild.ch9.transmissibility.unstable",
        lambda p: ch9.transmissibility(_UNSTABLE, [1.0]),
        r"sys_full is not stable",
    ),
    Case(
        "rebuild.ch9.transmissibility.not_a_system",
        lambda p: ch9.transmissibility("G", [1.0]),
        r"sys_full must be a SISO control.TransferFunction",
    ),
    Case(
        "rebuild.ch9.full_scale_transmissibility.negative_frequency",
        lambda p: ch9.full_scale_transmissibility(ch9.open_loop(), [-1.0]),
        r"f_hz must be finite and positive",
    ),
    Case("rebuild.ch9.page_table.not_a_frame", lambda p: ch9.page_table([1.0]), r"df must be a pandas DataFrame"),
    Case("rebuild.ch9.Fig91.plot_view", lambda p: ch9.fig_9_1().plot("x"), r"view must be 'model' or 'full'"),
    Case(
        "rebuild.ch9.draw_design_loop.part",
        lambda p: ch9.draw_design_loop(Figure().add_subplot(), "c"),
        r"part must be one of \('a', 'b'\)",
    ),
    Case("rebuild.ch9.ride_design.method", lambda p: ch9.ride_design("H2", 4), r"method must be one of"),
    Case(
        "rebuild.ch9.ride_design.reading",
        lambda p: ch9.ride_design("Wiener", 4, "half scale"),
        r"reading must be one of",
    ),
    Case(
        "rebuild.ch9.ride_design.beaufort_12", lambda p: ch9.ride_design("Wiener", 12), r"Table 8.1's Beaufort numbers"
    ),
    Case("rebuild.ch9.design_cases.beaufort_3", lambda p: ch9.design_cases(3), r"Table 8.1's Beaufort numbers"),
    Case(
        "rebuild.ch9.noise_index.as_posed",
        lambda p: ch9.noise_index(ch9.ride_design("Wiener", 4, "Chapter 8 as posed")),
        r"no noise channel",
    ),
    Case("rebuild.ch9.noise_index.not_a_design", lambda p: ch9.noise_index("d"), r"design must be a RideDesign"),
    Case(
        "rebuild.ch9.FanCurves.pc_which", lambda p: ch9.fan_curves().pc(10.0, "x"), r"which must be 'height' or 'gap'"
    ),
    Case("rebuild.ch9.FanCurves.pc_outside", lambda p: ch9.fan_curves().pc(25.0), r"alpha outside Table 5.1"),
    Case("rebuild.ch9.FanCurves.pc_nan", lambda p: ch9.fan_curves().pc(NAN), r"alpha must be finite blade angles"),
    Case(
        "rebuild.ch9.fan_authority.zero_step",
        lambda p: ch9.fan_authority("height", 12.0, 0.0),
        r"delta must be a positive, finite blade-angle step",
    ),
    Case(
        "rebuild.ch9.fan_authority.nan_operating_point",
        lambda p: ch9.fan_authority("height", NAN, 5.0),
        r"alpha_op must be a finite blade angle",
    ),
    Case("rebuild.ch9.operating_point_move.which", lambda p: ch9.operating_point_move("x"), r"which must be 'height'"),
    # ------------------------------------------------------------------ whatif (a chapter with other parameters)
    Case(
        "whatif.notebook_path.misspelt",
        lambda p: whatif.notebook_path("ch05_static_measurments"),
        r"no chapter notebook 'ch05_static_measurments' in book/; did you mean ch05_static_measurements",
    ),
    Case(
        "whatif.notebook_prefix.not_a_chapter", lambda p: whatif.notebook_prefix("intro"), r"'intro' is not a chapter"
    ),
    Case("whatif.ledger_ids.not_a_chapter", lambda p: whatif.ledger_ids("scorecard"), r"'scorecard' is not a chapter"),
    Case(
        "whatif.parse_assignments.malformed",
        lambda p: whatif.parse_assignments("ch05_static_measurements", ["c_d"]),
        r"'c_d' is not name=value",
    ),
    Case(
        "whatif.parse_assignments.empty_value",
        lambda p: whatif.parse_assignments("ch05_static_measurements", ["c_d="]),
        r"'c_d=' is not name=value",
    ),
    Case(
        "whatif.parse_assignments.twice",
        lambda p: whatif.parse_assignments("ch05_static_measurements", ["c_d=0.6", "c_d=0.7"]),
        r"parameter 'c_d' is given twice",
    ),
    Case(
        "whatif.parse_assignments.unknown",
        lambda p: whatif.parse_assignments("ch05_static_measurements", ["cd=0.6"]),
        r"unknown parameter 'cd' .* did you mean 'c_d'",
        KeyError,
    ),
    Case(
        "whatif.parse_assignments.nan",
        lambda p: whatif.parse_assignments("ch05_static_measurements", ["c_d=nan"]),
        r"'c_d' .*nan is not finite",
    ),
    Case(
        "whatif.parse_assignments.out_of_range",
        lambda p: whatif.parse_assignments("ch05_static_measurements", ["c_d=5"]),
        r"'c_d' .* outside its physical range",
    ),
    Case(
        "whatif.parse_assignments.no_parameters",
        lambda p: whatif.parse_assignments("scorecard", ["c_d=0.5"]),
        r"no parameters declared for notebook 'scorecard'",
        KeyError,
    ),
    Case(
        "whatif.implied_status.unknown_status",
        lambda p: whatif.implied_status("fine", "surrogate", True, 1.0),
        r"status 'fine' is not one of",
    ),
    Case(
        "whatif.implied_status.unknown_evidence",
        lambda p: whatif.implied_status("misprint", "guess", True, 1.0),
        r"evidence 'guess' is not one of",
    ),
    Case(
        "whatif.compare.unknown_notebook",
        lambda p: whatif.compare("ch99_nothing"),
        r"no chapter notebook 'ch99_nothing'",
    ),
    Case(
        "whatif.compare.out_of_range",
        lambda p: whatif.compare("ch05_static_measurements", c_d=5.0),
        r"'c_d' .* outside its physical range",
    ),
    Case(
        "whatif.execute.into_book",
        lambda p: whatif.execute("ch05_static_measurements", {}, whatif.book_dir()),
        r"a what-if run never writes into book/",
    ),
    Case(
        "whatif.run.unknown_notebook", lambda p: whatif.run("ch99_nothing", []), r"no chapter notebook 'ch99_nothing'"
    ),
    Case(
        "whatif.run.malformed",
        lambda p: whatif.run("ch05_static_measurements", ["c_d"], p, execute_notebook=False),
        r"'c_d' is not name=value",
    ),
    Case(
        "whatif.main.unknown_notebook",
        lambda p: _main_error(["ch99_nothing", "--no-execute"]),
        r"exit 2: whatif: error: no chapter notebook 'ch99_nothing'",
    ),
    Case(
        "whatif.main.unknown_parameter",
        lambda p: _main_error(["ch05_static_measurements", "rh=1.2", "--no-execute"]),
        r"exit 2: whatif: error: unknown parameter 'rh' .* did you mean 'rho'",
    ),
    # ------------------------------------------------------------------ parameters
    Case("parameters.spec.unknown", lambda p: parameters.spec("c_dd"), r"c_dd", KeyError),
    Case("parameters.check.out_of_range", lambda p: parameters.check("ch05_static_measurements", c_d=5.0), r"c_d"),
    Case("parameters.check.nan", lambda p: parameters.check("ch05_static_measurements", c_d=NAN), r"not finite"),
    Case(
        "parameters.check.text",
        lambda p: parameters.check("ch05_static_measurements", c_d="half"),
        r"expected a number",
    ),
    Case(
        "parameters.defaults.unknown_notebook",
        lambda p: parameters.defaults("ch99"),
        r"no parameters declared for notebook 'ch99'",
        KeyError,
    ),
    # ------------------------------------------------------------------ replication (the ledger)
    Case(
        "ledger.load_ledger.missing_column",
        lambda p: ledger.load_ledger(_ledger(p, lambda d: d.drop(columns="status"))),
        r"missing column\(s\) \['status'\]",
    ),
    Case(
        "ledger.load_ledger.duplicate_id",
        lambda p: ledger.load_ledger(_ledger(p, lambda d: pd.concat([d, d.iloc[:1]]))),
        r"duplicate id",
    ),
    Case(
        "ledger.load_ledger.unknown_status",
        lambda p: ledger.load_ledger(_ledger(p, lambda d: d.assign(status="fine"))),
        r"status 'fine' is not one of",
    ),
    Case(
        "ledger.load_ledger.nan_value",
        lambda p: ledger.load_ledger(_ledger(p, lambda d: d.assign(thesis_value="nan"))),
        r"column 'thesis_value' is not finite",
    ),
    Case(
        "ledger.load_ledger.text_value",
        lambda p: ledger.load_ledger(_ledger(p, lambda d: d.assign(thesis_value="abc"))),
        r"column 'thesis_value' = 'abc' is not a number",
    ),
    Case(
        "ledger.load_ledger.negative_tolerance",
        lambda p: ledger.load_ledger(
            _ledger(p, lambda d: d.assign(rel_tol=d.rel_tol.where(d.rel_tol == "", "-0.1")))
        ),
        r"column 'rel_tol' is negative",
    ),
    Case(
        "replication.rebuild.unknown",
        lambda p: replication.rebuild("ch99.nope"),
        r"ledger row 'ch99.nope' has no rebuild function",
        KeyError,
    ),
    Case(
        "replication.scorecard.unknown", lambda p: replication.scorecard(["ch99.nope"]), r"not in the ledger", KeyError
    ),
    Case(
        "replication.summary.not_a_card",
        lambda p: replication.summary(pd.DataFrame({"x": [1]})),
        r"needs the columns \['evidence', 'status'\]",
    ),
    # ------------------------------------------------------------------ report
    Case("report.sig_figs.text", lambda p: report.sig_figs("abc"), r"'abc' is not a printed number"),
    Case("report.sig_figs.empty", lambda p: report.sig_figs(""), r"'' is not a printed number"),
    Case("report.fmt_sig.zero_figures", lambda p: report.fmt_sig(1.5, 0), r"at least one significant figure"),
    Case("report.quantum.zero", lambda p: report.quantum(0.0), r"finite and non-zero"),
    Case("report.quantum.nan", lambda p: report.quantum(NAN), r"finite and non-zero"),
    Case("report.fmt_quantum.zero_step", lambda p: report.fmt_quantum(1.5, 0.0), r"print resolution .* positive"),
    Case("report.fmt_unc.negative_sd", lambda p: report.fmt_unc(1.0, -0.1), r"finite and positive"),
    Case("report.fmt_unc.nan_value", lambda p: report.fmt_unc(NAN, 0.1), r"value .* not finite"),
    Case("report.unit_tex.markup", lambda p: report.unit_tex("m<script>"), r"unit 'm<script>'"),
    Case("report.compare.unknown", lambda p: report.compare(["ch99.nope"]), r"not in the ledger", KeyError),
    Case("report.wide_table.no_columns", lambda p: report.wide_table(pd.DataFrame({"a": [1]}), max_columns=0),
         r"max_columns must be at least 1"),  # fmt: skip
    Case("report.wide_table.unknown_group", lambda p: report.wide_table(pd.DataFrame({"a": [1]}), groups=[["b"]]),
         r"columns \['b'\] that the table does not have"),  # fmt: skip
    Case("report.scorecard_view.no_chapter", lambda p: report.scorecard_view(pd.DataFrame({"id": ["x"]})),
         r"no 'chapter' column"),  # fmt: skip
    Case("report.counts_table.rows", lambda p: report.counts_table(pd.DataFrame(), rows="page"),
         r"rows must be 'evidence' or 'chapter'"),  # fmt: skip
    Case("markup.row_anchor.empty", lambda p: markup.row_anchor(""), r"non-empty string"),
    Case("markup.row_anchor.not_a_string", lambda p: markup.row_anchor(5), r"non-empty string, got 5"),
    # ------------------------------------------------------------------ plotting, scope, landing (the book's apparatus)
    Case(
        "plotting.thesis_figure.bad_number", lambda p: plotting.caption_text("7", "x", "surrogate"), r"not like '7.12'"
    ),
    Case(
        "plotting.thesis_figure.bad_evidence",
        lambda p: plotting.caption_text("7.12", "x", "measured"),
        r"evidence 'measured'",
    ),
    Case(
        "plotting.thesis_figure.empty_title",
        lambda p: plotting.caption_text("7.12", " ", "surrogate"),
        r"needs a title",
    ),
    Case(
        "plotting.figure.not_a_figure",
        lambda p: plotting.figure("fig", "caption", name="fig-x"),
        r"expected a matplotlib Figure",
    ),
    Case("plotting.figure.no_axes", lambda p: plotting.figure(Figure(), "caption", name="fig-x"), r"no axes"),
    Case(
        "plotting.figure.title_names_figure",
        lambda p: plotting.figure(_fig_titled("Fig. 7.12 rebuilt"), "c", name="fig-x"),
        r"names a thesis figure: put it in the caption",
    ),
    Case(
        "plotting.figure.hue_only",
        lambda p: plotting.figure(_fig_lines(["C0", "C3"]), "c", name="fig-x"),
        r"differ only in hue",
    ),
    Case(
        "plotting.figure.bad_label",
        lambda p: plotting.figure(_fig_lines(["k"]), "c", name="Fig 7.12"),
        r"figure label 'Fig 7.12'",
    ),
    Case(
        "scope.normalise_item.nonsense", lambda p: scope.normalise_item("Eq 7.1"), r"'Eq 7.1' is not a figure or table"
    ),
    Case("scope.item_label.unnormalised", lambda p: scope.item_label("fig 7.12"), r"not a normalised item"),
    Case(
        "scope.load_scope.duplicate",
        lambda p: scope.load_scope(_csv(p, "scope.csv", lambda L: L + [L[1]])),
        r"Fig 1.1 is listed twice",
    ),
    Case(
        "scope.load_scope.status",
        lambda p: scope.load_scope(_csv(p, "scope.csv", lambda L: [L[0], L[1].replace("not rebuildable", "lost")])),
        r"column status: 'lost' is not one of",
    ),
    Case("scope.thesis_items.no_list", lambda p: scope.thesis_items("no list here"), r"no 'LIST OF FIGURES'"),
    Case(
        "landing.summary_sentence.not_counts",
        lambda p: landing.summary_sentence(pd.DataFrame({"x": [1]})),
        r"expected the table of replication.summary\(\)",
    ),  # ------------------------------------------------------------------ dimensions (sympy dimensional analysis)
    Case(
        "dimensions.dimension.no_dimension", lambda p: dimensions.dimension(_X, {}), r"symbol x has no dimension given"
    ),
    Case(
        "dimensions.dimension.not_a_dimension",
        lambda p: dimensions.dimension(_X, {_X: 3}),
        r"dimension of symbol x must be a sympy Dimension",
    ),
    Case(
        "dimensions.dimension.dims_not_mapping",
        lambda p: dimensions.dimension(_X, [_X]),
        r"dims must map each symbol to its Dimension, got list",
    ),
    Case(
        "dimensions.dimension.sum_of_dimensions",
        lambda p: dimensions.dimension(_X + _Y, {_X: dimensions.LENGTH, _Y: dimensions.TIME}),
        r"term x is L but term y is T",
        dimensions.DimensionError,
    ),
    Case(
        "dimensions.dimension.dimensioned_argument",
        lambda p: dimensions.dimension(sp.sinh(_X), {_X: dimensions.TIME}),
        r"the argument x of sinh has dimension T",
        dimensions.DimensionError,
    ),
    Case(
        "dimensions.dimension.nan",
        lambda p: dimensions.dimension(sp.nan * _X, {_X: dimensions.TIME}),
        r"non-finite number nan",
    ),
    Case("dimensions.dimension.malformed", lambda p: dimensions.dimension("1 +", {}), r"could not parse"),
    Case(
        "dimensions.fmt.unknown_base",
        lambda p: dimensions.fmt({"charge": 1}),
        r"unknown base dimension\(s\) \['charge'\]",
    ),
    Case("dimensions.fmt.not_mapping", lambda p: dimensions.fmt([1]), r"a dimension is a mapping"),
    Case(
        "dimensions.is_dimensionless.no_dimension",
        lambda p: dimensions.is_dimensionless(_X * _Y, {_X: dimensions.TIME}),
        r"symbol y has no dimension given",
    ),
    # ------------------------------------------------------------------ lumped_parameter (Appendix A)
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
        lambda p: lumped_parameter.lumped_model(**_LUMP, beta_el_pa=-1.0),
        r"beta_el_pa must be positive",
    ),
    Case(
        "lumped_parameter.wall_modulus_for.nan",
        lambda p: lumped_parameter.wall_modulus_for(NAN, **_LUMP),
        r"target_rise_time_s must be finite and positive",
    ),
    Case(
        "lumped_parameter.wall_modulus_for.too_fast",
        lambda p: lumped_parameter.wall_modulus_for(1e-6, **_LUMP),
        r"not slower than the rigid-wall model",
    ),
    # ------------------------------------------------------------------ transmission_line (Appendix B)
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
    # ------------------------------------------------------------------ rounding (intervals of printed numbers)
    Case("rounding.half_unit.text", lambda p: rounding.half_unit("abc"), r"'abc' is not a printed number"),
    Case("rounding.half_unit.empty", lambda p: rounding.half_unit(""), r"'' is not a printed number"),
    Case("rounding.half_unit.nan", lambda p: rounding.half_unit("nan"), r"'nan' is not a number"),
    Case("rounding.half_unit.not_text", lambda p: rounding.half_unit(0.0053), r"number as printed \(a str"),
    Case(
        "rounding.propagate.nan",
        lambda p: rounding.propagate(lambda a: a, {"a": NAN}, {}),
        r"input 'a' = nan is not finite",
    ),
    Case(
        "rounding.propagate.negative_half_unit",
        lambda p: rounding.propagate(lambda a: a, {"a": 1.0}, {"a": -0.1}),
        r"half unit of 'a' must be finite and non-negative",
    ),
    Case(
        "rounding.propagate.unknown_input",
        lambda p: rounding.propagate(lambda a: a, {"a": 1.0}, {"b": 0.1}),
        r"half unit given for 'b', which is not an input",
    ),
    Case(
        "rounding.propagate.nan_result",
        lambda p: rounding.propagate(lambda a: NAN, {"a": 1.0}, {}),
        r"formula returned nan",
    ),
    Case(
        "rounding.tolerance.negative_spread",
        lambda p: rounding.tolerance(-0.01, "0.1"),
        r"spread must be finite and non-negative, got -0.01",
    ),
    Case("rounding.tolerance.nan_spread", lambda p: rounding.tolerance(NAN, "0.1"), r"spread must be finite"),
    Case(
        "rounding.tolerance.not_a_number", lambda p: rounding.tolerance(0.01, "abc"), r"'abc' is not a printed number"
    ),
    # ------------------------------------------------------------------ compressible_heave (Appendices C, F; Eq 7.9)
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
    # ------------------------------------------------------------------ control_system (Chapter 2's diagrams)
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
        lambda p: control_system.inner_loop(1.0, _TF1, _TF1, k_p=1.0),
        r"g_alpha must be a python-control system",
    ),
    Case(
        "control_system.inner_loop.transducer_not_a_system",
        lambda p: control_system.inner_loop(_TF1, _TF1, _TF1, k_p=1.0, g_t=3.0),
        r"g_t must be a python-control system",
    ),
    Case(
        "control_system.inner_loop.nan_gain",
        lambda p: control_system.inner_loop(_TF1, _TF1, _TF1, k_p=NAN),
        r"k_p must be finite",
    ),
    Case(
        "control_system.inner_loop.non_proper",
        lambda p: control_system.inner_loop(control.tf([1.0, 1.0, 1.0], [1.0, 1.0]), _TF1, _TF1, k_p=1.0),
        r"non-proper",
    ),
    Case(
        "control_system.craft_cushion.not_a_system",
        lambda p: control_system.craft_cushion(_TF1, "G_hc"),
        r"g_hc must be a python-control system, got str",
    ),
    Case(
        "control_system.heave_control_system.nan_gain",
        lambda p: control_system.heave_control_system(_TF1, _TF1, _TF1, _TF1, _TF1, k_p=1.0, k_a=NAN),
        r"k_a must be finite",
    ),
    Case(
        "control_system.heave_control_system.accelerometer_not_a_system",
        lambda p: control_system.heave_control_system(_TF1, _TF1, _TF1, _TF1, _TF1, k_p=1.0, k_a=1.0, g_a=2.0),
        r"g_a must be a python-control system",
    ),
    Case(
        "control_system.block_diagram.unknown_part",
        lambda p: block_diagrams.block_diagram(part="2.4"),
        r"part must be one of \['2.3', '2.5', '2.6', '7.1', '7.10'\]",
    ),
    Case(
        "diagrams.draw.unknown_figure",
        lambda p: diagrams.draw("3.2"),
        r"figure must be one of \['1.6', '3.1', '3.3', '8.7a', '8.7b', '8.7c'\]",
    ),
    # ------------------------------------------------------------------ rebuild modules of these pages
    Case("rebuild.ch2.inner_loop.nan_gain", lambda p: ch2.inner_loop(NAN), r"k_p must be finite"),
    Case("rebuild.ch2.system.nan_gain", lambda p: ch2.system(k_a=NAN), r"k_a must be finite"),
    Case(
        "rebuild.ch4.conversion.unknown",
        lambda p: ch4.conversion("ch4.conv.hull_lenght"),
        r"no metric/imperial pair 'ch4.conv.hull_lenght'",
        KeyError,
    ),
    Case("rebuild.ch10.conclusion.unknown", lambda p: ch10.conclusion("drag"), r"no conclusion 'drag'", KeyError),
    Case(
        "rebuild.ch10.rows_for.ledger_columns",
        lambda p: ch10.rows_for("system", pd.DataFrame({"id": ["ch2.x"]})),
        r"the ledger lacks column\(s\) \['source', 'evidence', 'status', 'errata'\]",
    ),
    Case("rebuild.ch10.rows_for.not_a_conclusion", lambda p: ch10.rows_for(7), r"expected a Conclusion or its key"),
    Case("rebuild.appA.model.reading", lambda p: appA.model("absolut"), r"reading must be 'absolute' or 'gauge'"),
    Case("rebuild.appB.column.unknown", lambda p: appB.column("1.80"), r"Table A has no column '1.80'"),
    Case(
        "rebuild.appB.rebuild_entry.unknown",
        lambda p: appB.rebuild_entry("v_3", "1.78"),
        r"no formula for Table A entry 'v_3'",
    ),
    Case("rebuild.appB.row_id.column", lambda p: appB.row_id("v_1", "1.80"), r"Table A has no column '1.80'"),
    Case("rebuild.appB.row_id.entry", lambda p: appB.row_id("v_3", "1.78"), r"Table A entry 'v_3' is not rebuilt"),
    Case("rebuild.appB.b11_model.column", lambda p: appB.b11_model("9"), r"Table A has no column '9'"),
    Case("rebuild.appC.lift_at.nan", lambda p: appC.lift_at(NAN), r"alpha_deg must lie in \[0, 20\], got nan"),
    Case("rebuild.appC.lift_at.outside", lambda p: appC.lift_at(25.0), r"alpha_deg must lie in \[0, 20\], got 25"),
    Case(
        "rebuild.appF.parameters_7_10.reading",
        lambda p: appF.parameters_7_10("estimated"),
        r"reading must be 'measured' or 'lift slope'",
    ),
    Case(
        "rebuild.appF.parameters_7_10.form",
        lambda p: appF.parameters_7_10("measured", "7.8"),
        r"form must be 'F.1' or '7.9'",
    ),
]


def _params() -> list[object]:
    out = []
    for c in CASES:
        marks = [pytest.mark.xfail(strict=True, reason=c.defect)] if c.defect else []
        out.append(pytest.param(c, id=c.id, marks=marks))
    return out


def test_case_ids_are_unique() -> None:
    ids = [c.id for c in CASES]
    assert len(ids) == len(set(ids)), sorted({i for i in ids if ids.count(i) > 1})


@pytest.mark.parametrize("case", _params())
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    with pytest.raises(case.exc, match=case.match):
        case.call(tmp_path)


#: modules with bad-input tables of their own (their issue's): not repeated here
OWN_TABLES = {
    "lti", "ident", "dfp", "search", "surrogate",
    # the modules lti and ident were split into (core)
    "chain", "experiment", "factors", "parametrisation", "partial_fractions", "realisation", "reference",
    "start_estimate", "uncertainty",
}  # fmt: skip
#: modules that landed after this table was written, whose owners are to add their rows here
#: (module -> owner); a module in neither CASES nor PENDING fails the test below
PENDING: dict[str, str] = {}


#: modules split out of heave, ride and wiener (issue 11 §3), whose functions the rows of the module that
#: gathers them call (module -> gathering module)
GATHERED_BY = {
    "heave_models": "heave", "heave_loop": "heave", "nonlinear_damping": "heave", "solid_waves": "heave",
    "iso2631_1974": "ride", "iso2631_1997": "ride", "third_octave": "ride", "froude_scaling": "ride",
    "ride_checks": "ride", "spectral_factorisation": "wiener", "feedback_system": "wiener", "lqg": "wiener",
}  # fmt: skip


#: the prefix of the case ids of each module (package gatherers and facades share their members' rows)
LEAF_TO_ID = {
    "book.conclusions": "rebuild",
    "book.landing": "landing",
    "book.replication": "replication",
    "book.scope": "scope",
    "book.whatif": "whatif",
    "chapters.appA": "rebuild",
    "chapters.appB": "rebuild",
    "chapters.appC": "rebuild",
    "chapters.appE": "rebuild",
    "chapters.appF": "rebuild",
    "chapters.ch2": "rebuild",
    "chapters.ch3": "rebuild",
    "chapters.ch4": "rebuild",
    "chapters.ch5": "rebuild",
    "chapters.ch6": "rebuild",
    "chapters.ch7.identification": "rebuild",
    "chapters.ch7.loop": "rebuild",
    "chapters.ch8": "rebuild",
    "chapters.ch8.common": "rebuild",
    "chapters.ch8.design": "rebuild",
    "chapters.ch8.sea": "rebuild",
    "chapters.ch8.table8_2": "rebuild",
    "chapters.ch8.table8_3": "rebuild",
    "chapters.ch9": "rebuild",
    "chapters.ch9.common": "rebuild",
    "chapters.ch9.fan": "rebuild",
    "chapters.ch9.iso1974": "rebuild",
    "chapters.ch9.iso1997": "rebuild",
    "chapters.ch9.ride_index": "rebuild",
    "craft.compressible_heave": "compressible_heave",
    "craft.control_system": "control_system",
    "craft.heave": "heave",
    "craft.heave.damping": "nonlinear_damping",
    "craft.heave.loop": "heave_loop",
    "craft.heave.models": "heave_models",
    "craft.heave.waves": "solid_waves",
    "craft.lumped_parameter": "lumped_parameter",
    "craft.sea": "sea",
    "craft.static": "static",
    "craft.surrogate": "surrogate",
    "craft.transmission_line": "transmission_line",
    "heave": "heave",
    "ident.chain": "chain",
    "ident.experiment": "experiment",
    "ident.fit": "ident",
    "ident.parametrisation": "parametrisation",
    "ident.search": "search",
    "ident.start_estimate": "start_estimate",
    "ident.uncertainty": "uncertainty",
    "ledger.block_diagrams": "control_system",
    "ledger.diagrams": "diagrams",
    "ledger.markup": "markup",
    "ledger.plotting": "plotting",
    "ledger.registry": "replication",
    "ledger.report": "report",
    "ledger.rows": "replication",
    "lti.factors": "factors",
    "lti.fractions": "partial_fractions",
    "lti.realisation": "realisation",
    "lti.reference": "reference",
    "lti.response": "lti",
    "parameters": "parameters",
    "replication": "replication",
    "ride.checks": "ride_checks",
    "ride.discomfort": "ride",
    "ride.froude_scaling": "froude_scaling",
    "ride.iso2631_1974": "iso2631_1974",
    "ride.iso2631_1997": "iso2631_1997",
    "ride.third_octave": "third_octave",
    "sea": "sea",
    "tables.schema": "data",
    "thesis.constants": "constants",
    "thesis.data": "data",
    "thesis.dimensions": "dimensions",
    "thesis.models": "models",
    "thesis.parameters": "parameters",
    "thesis.rounding": "rounding",
    "whatif": "whatif",
    "wiener.feedback_system": "feedback_system",
    "wiener.lqg": "lqg",
    "wiener.optimal": "wiener",
    "wiener.spectral_factorisation": "spectral_factorisation",
    "tables": "tables",
    "lti": "lti",
    "ident": "ident",
    "wiener": "wiener",
    "ride": "ride",
    "thesis": "data",
    "craft": "static",
    "ledger": "replication",
    "chapters": "rebuild",
    "chapters.ch7": "rebuild",
    "book": "replication",
    "datafiles": "data",
}


def test_every_public_module_outside_lti_and_ident_has_rows(capsys) -> None:
    """A module added to hoverlib gets its rows here (or in its own table, as lti and ident)."""
    import pkgutil

    import hoverlib

    leaves = [m.name.removeprefix("hoverlib.") for m in pkgutil.walk_packages(hoverlib.__path__, "hoverlib.")]
    old = [LEAF_TO_ID.get(n) for n in leaves]
    unmapped = [n for n, o in zip(leaves, old, strict=True) if o is None]
    assert not unmapped, f"modules without a bad-input prefix: {unmapped}"
    modules = {GATHERED_BY.get(m, m) for m in old}
    modules = modules - {"rebuild"} - OWN_TABLES
    covered = {c.id.split(".")[0] for c in CASES}
    missing = sorted(modules - covered - set(PENDING))
    stale = sorted(set(PENDING) & covered)
    assert not missing, f"no bad-input rows for hoverlib module(s) {missing}: add Case rows to tests/test_bad_input.py"
    assert not stale, f"{stale} have rows now: remove them from PENDING"
    pending = sorted(set(PENDING) & modules)
    if pending:
        with capsys.disabled():
            print(f"\nbad input: rows still to add for {', '.join(f'{m} ({PENDING[m]})' for m in pending)}")
