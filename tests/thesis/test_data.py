"""Loaders of the transcribed thesis tables: happy paths and every kind of malformed file."""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from pathlib import Path

import pandas as pd
import pytest
from bad_input import Case, check, csv_copy, with_cell

from hoverlib import tables
from hoverlib.tables import DataValidationError
from hoverlib.thesis import constants, data

DATA = Path(__file__).resolve().parents[2] / "data"

# ------------------------------------------------------------------ helpers


def defect(tmp_path: Path, name: str, edit: Callable[[list[str]], list[str]]) -> Path:
    """A copy of data/<name> in tmp_path with ``edit`` applied to its lines."""
    lines = (DATA / name).read_text(encoding="utf-8").splitlines()
    out = tmp_path / name
    out.write_text("\n".join(edit(lines)) + "\n", encoding="utf-8")
    return out


def set_cell(line_no: int, column: str, value: str) -> Callable[[list[str]], list[str]]:
    """Edit: replace one cell (CSV line number, header = 1) of a file without quoted fields."""

    def edit(lines: list[str]) -> list[str]:
        header = lines[0].split(",")
        fields = lines[line_no - 1].split(",")
        fields[header.index(column)] = value
        lines[line_no - 1] = ",".join(fields)
        return lines

    return edit


def drop_column(column: str) -> Callable[[list[str]], list[str]]:
    def edit(lines: list[str]) -> list[str]:
        j = lines[0].split(",").index(column)
        return [",".join(f for k, f in enumerate(ln.split(",")) if k != j) for ln in lines]

    return edit


def raises_naming(fn: Callable[[], object], *parts: str) -> str:
    """Call fn, expect DataValidationError, and check the message names every part."""
    with pytest.raises(DataValidationError) as exc:
        fn()
    msg = str(exc.value)
    for part in parts:
        assert part in msg, f"{part!r} not in message {msg!r}"
    return msg


# ------------------------------------------------------------------ happy paths


def test_table_5_1_shape_dtypes_and_values() -> None:
    t = data.load_table_5_1()
    assert t.shape == (60, 7)
    assert list(t.columns) == ["h_n_cm", "alpha_deg", "P_f_kPa", "P_L_kPa", "P_c_kPa",
                               "Q_m3_s", "L_kN"]
    assert t["h_n_cm"].dtype == "int64" and t["alpha_deg"].dtype == "int64"
    assert all(t[c].dtype == "float64" for c in t.columns[2:])
    assert t["h_n_cm"].iloc[0] == 7 and t["h_n_cm"].iloc[-1] == -4
    assert list(t["alpha_deg"].iloc[:5]) == [0, 5, 10, 15, 20]
    cell = t.set_index(["h_n_cm", "alpha_deg"])
    assert cell.loc[(5, 20), "Q_m3_s"] == 0.185  # printed as such (suspect, see data/README.md)
    assert cell.loc[(0, 20), "Q_m3_s"] == 0.0
    assert cell.loc[(7, 0)].tolist() == [0.57, 0.49, 0.05, 0.32, 0.06]
    assert cell.loc[(-3, 20), "L_kN"] == 3.70
    assert t.attrs["source"] == "Table 5.1" and t.attrs["units"]["Q_m3_s"] == "m^3/s"


def test_table_5_1_with_decimals() -> None:
    t = data.load_table_5_1(with_decimals=True).set_index(["h_n_cm", "alpha_deg"])
    assert t["Q_m3_s_decimals"].dtype == "int64"
    assert t.loc[(5, 20), "Q_m3_s_decimals"] == 3  # 0.185
    assert t.loc[(5, 5), "P_L_kPa_decimals"] == 1  # 1.0
    assert t.loc[(0, 20), "Q_m3_s_decimals"] == 0  # 0
    assert t.loc[(-2, 0), "Q_m3_s_decimals"] == 3  # 0.069
    assert t.loc[(6, 15), "L_kN_decimals"] == 2  # 0.60
    assert {f"{c}_decimals" for c in ["P_f_kPa", "P_L_kPa", "P_c_kPa", "Q_m3_s", "L_kN"]} <= set(
        t.columns
    )


def test_the_shipped_tables_are_the_repository_data_folder() -> None:
    assert Path(str(tables.data_file("table_5_1.csv"))).read_bytes() == (DATA / "table_5_1.csv").read_bytes()
    pd.testing.assert_frame_equal(data.load_table_5_1(), data.load_table_5_1(DATA / "table_5_1.csv"))


def test_table_8_1() -> None:
    t = data.load_table_8_1()
    assert t.shape == (8, 7) and t["beaufort"].dtype == "int64"
    assert t["beaufort"].tolist() == list(range(4, 12))
    row4 = t.set_index("beaufort").loc[4]
    assert row4.tolist() == [1.1, 0.553, 1.364, 4.698, 2.353, 3.766]


def test_table_8_2() -> None:
    t = data.load_table_8_2()
    assert t.shape == (9, 3)
    r = t.set_index("omega_rad_s")
    assert r.loc[5.0, "abs_D"] == pytest.approx(0.02568, rel=0, abs=0)
    assert r.loc[26.0, "abs_P"] == 3.3


def test_table_8_3() -> None:
    t = data.load_table_8_3()
    assert t.shape == (9, 12)
    r = t.set_index("omega_rad_s")
    assert r.loc[1.0, "C_num"] == 0.0311  # as printed (suspect)
    assert r.loc[10.0, "B_lambda"] == 7.3e-4
    assert r.loc[26.0, "gain_dB"] == -61.0
    assert r.loc[50.0, "phi_u_den_lambda"] == 5.6e-3


def test_table_a_and_b() -> None:
    a = data.load_table_a()
    assert a.shape == (4, 16)
    assert a["P_c_kPa"].tolist() == [2.24, 1.78, 1.27, 2.55]
    assert a.set_index("P_c_kPa").loc[1.78, "R_f_kg_m2_per_m3_s"] == -2.4  # as printed
    assert (a["Z_c"] == 491.3).all() and (a["C_alpha"] == 9.48).all()
    b = data.load_table_b()
    assert b.iloc[0].tolist() == [0.125, 1.43, 0.087]


def test_table_9_2() -> None:
    t = data.load_table_9_2()
    assert t.shape == (4, 5)
    assert math.isinf(t["exposure_upper_h"].iloc[0])
    assert t["exposure_time"].iloc[1] == "From 1.5 to 3 Hours"
    assert t["probability"].tolist() == [0.20, 0.20, 0.20, 0.01]
    assert t["requirement"].tolist() == ["Long Term Requirement"] * 3 + ["Short Term Requirement"]
    assert pd.api.types.is_string_dtype(t["exposure_time"])


def test_load_printed_keeps_the_strings() -> None:
    t = data.load_printed("table_5_1")
    assert t["Q_m3_s"].iloc[14] == "0.185" and t["P_L_kPa"].iloc[11] == "1.0"
    assert data.load_printed("table_8_2")["abs_D"].iloc[5] == "2.568e-2"
    with pytest.raises(KeyError, match="unknown table"):
        data.load_printed("table_7_1")


@pytest.mark.parametrize(
    ("text", "decimals"),
    [("0.185", 3), ("1.0", 1), ("0", 0), ("+7", 0), ("-4", 0), ("2.568e-2", 5), ("1e6", 0),
     ("7.3e-4", 5), ("3.70", 2)],
)
def test_printed_decimals(text: str, decimals: int) -> None:
    assert tables.printed_decimals(text) == decimals


def test_printed_decimals_rejects_text() -> None:
    with pytest.raises(ValueError, match="not a number"):
        tables.printed_decimals("abc")


# ------------------------------------------------------------------ constants


def test_constants_table_and_module_names() -> None:
    t = data.load_constants()
    assert t["name"].is_unique and len(t) >= 60
    assert constants.CUSHION_AREA_M2 == 1.039
    assert constants.CUSHION_LENGTH_M == 1.435 and constants.CUSHION_WIDTH_M == 0.722
    assert constants.C_D == 0.5 and constants.C_DO == 0.61
    assert constants.FAN_SPEED_RPM == 5200.0 and constants.H_N_ZERO_CM == 8.89
    assert constants.MASS_TOTAL_KG == 69.4 and constants.MASS_HULL_KG == 28.8
    assert constants.GAMMA == 1.4
    assert constants.RHO_AIR_KG_M3 == 1.225 and constants.P_ATM_KPA == 101.325
    assert constants.G_M_S2 == 9.80665
    assert constants.get("actuator_bore_cm") == 1.78
    assert constants.ACTUATOR_BORE_CM == 1.78  # any constant as an upper-case attribute
    assert constants.unit("cushion_area_m2") == "m^2"
    assert constants.source("cushion_area_m2") == "§4.1.2"
    for isa in ("rho_air_kg_m3", "g_m_s2", "p_atm_kPa"):
        assert constants.source(isa) == "not stated in the thesis (ISA)"


def test_unknown_constant_names_close_matches() -> None:
    with pytest.raises(KeyError, match="cushion_area_m2"):
        constants.get("cushion_area")
    with pytest.raises(AttributeError):
        _ = constants.NO_SUCH_CONSTANT


# ------------------------------------------------------------------ malformed Table 5.1

T51 = "table_5_1.csv"


def test_non_numeric_cell_message_is_exact(tmp_path: Path) -> None:
    p = defect(tmp_path, T51, set_cell(16, "Q_m3_s", "abc"))
    msg = raises_naming(lambda: data.load_table_5_1(p))
    assert msg == (
        "table_5_1.csv line 16 (h_n_cm=+5, alpha_deg=20), column Q_m3_s: 'abc' is not a number"
    )


def test_missing_column(tmp_path: Path) -> None:
    p = defect(tmp_path, T51, drop_column("Q_m3_s"))
    raises_naming(lambda: data.load_table_5_1(p), "table_5_1.csv", "line 1", "column Q_m3_s",
                  "missing")


def test_renamed_column(tmp_path: Path) -> None:
    def rename(lines: list[str]) -> list[str]:
        lines[0] = lines[0].replace("P_c_kPa", "Pc_kPa")
        return lines

    p = defect(tmp_path, T51, rename)
    raises_naming(lambda: data.load_table_5_1(p), "table_5_1.csv", "line 1", "column P_c_kPa",
                  "Pc_kPa")


def test_unexpected_extra_column(tmp_path: Path) -> None:
    p = defect(tmp_path, T51, lambda ls: [ls[0] + ",extra"] + [ln + ",1" for ln in ls[1:]])
    raises_naming(lambda: data.load_table_5_1(p), "table_5_1.csv", "line 1", "column extra",
                  "unexpected")


@pytest.mark.parametrize(
    ("line", "column", "value", "problem"),
    [
        (2, "P_f_kPa", "", "empty cell"),
        (5, "L_kN", "NaN", "'NaN' is not a number"),
        (7, "P_L_kPa", "nan", "'nan' is not a number"),
        (9, "Q_m3_s", "inf", "not a finite number"),
        (10, "P_f_kPa", "1,5", "expected 7 fields"),
        (12, "h_n_cm", "5.5", "'5.5' is not an integer"),
        (20, "P_c_kPa", "-0.05", "-0.05 kPa is below the minimum 0 kPa"),
        (21, "Q_m3_s", "-0.2", "-0.2 m^3/s is below the minimum 0"),
        (22, "L_kN", "-1.0", "-1.0 kN is below the minimum 0"),
        (23, "alpha_deg", "25", "25 deg is above the maximum 20 deg"),
        (24, "alpha_deg", "-5", "-5 deg is below the minimum 0 deg"),
        (25, "P_f_kPa", "12.5", "above the maximum 10 kPa"),
    ],
)
def test_bad_cell(tmp_path: Path, line: int, column: str, value: str, problem: str) -> None:
    p = defect(tmp_path, T51, set_cell(line, column, value))
    col_part = "column (all)" if problem.startswith("expected") else f"column {column}"
    raises_naming(lambda: data.load_table_5_1(p), "table_5_1.csv", f"line {line}", col_part,
                  problem)


def test_duplicate_key(tmp_path: Path) -> None:
    p = defect(tmp_path, T51, set_cell(3, "alpha_deg", "0"))  # (+7, 5) -> (+7, 0) again
    raises_naming(lambda: data.load_table_5_1(p), "table_5_1.csv",
                  "line 3 (h_n_cm=+7, alpha_deg=0)", "column h_n_cm, alpha_deg",
                  "duplicate key, first seen on line 2")


def test_duplicate_key_written_differently(tmp_path: Path) -> None:
    p = defect(tmp_path, T51, set_cell(7, "h_n_cm", "+7"))  # (+6, 0) -> (+7, 0): same as line 2
    raises_naming(lambda: data.load_table_5_1(p), "line 7", "duplicate key")


@pytest.mark.parametrize("drop", [2, 61])
def test_wrong_row_count(tmp_path: Path, drop: int) -> None:
    p = defect(tmp_path, T51, lambda ls: ls[: drop - 1] + ls[drop:])
    raises_naming(lambda: data.load_table_5_1(p), "table_5_1.csv", "line ", "column (all)",
                  "expected 60 data rows", "found 59")


def test_extra_row(tmp_path: Path) -> None:
    p = defect(tmp_path, T51, lambda ls: ls + ["-5,0,1.3,1.25,1.15,0.15,1.32"])
    raises_naming(lambda: data.load_table_5_1(p), "table_5_1.csv", "line 62", "column h_n_cm")


def test_rows_out_of_printed_order(tmp_path: Path) -> None:
    def swap(ls: list[str]) -> list[str]:
        ls[1], ls[2] = ls[2], ls[1]
        return ls

    p = defect(tmp_path, T51, swap)
    raises_naming(lambda: data.load_table_5_1(p), "table_5_1.csv", "line 2 (h_n_cm=+7, alpha_deg=5)",
                  "column alpha_deg", "expected h_n_cm=+7, alpha_deg=0")


def test_error_is_a_value_error(tmp_path: Path) -> None:
    assert issubclass(DataValidationError, ValueError)
    p = defect(tmp_path, T51, set_cell(2, "Q_m3_s", "x"))
    with pytest.raises(ValueError):
        data.load_table_5_1(p)


# ------------------------------------------------------------------ malformed other tables


@pytest.mark.parametrize(
    ("name", "loader", "line", "column", "value", "problem"),
    [
        ("table_8_1.csv", data.load_table_8_1, 2, "a_4", "-3.766", "must be greater than 0"),
        ("table_8_1.csv", data.load_table_8_1, 3, "wave_height_m", "0", "must be greater than 0"),
        ("table_8_1.csv", data.load_table_8_1, 4, "beaufort", "13", "above the maximum 12"),
        ("table_8_2.csv", data.load_table_8_2, 3, "abs_D", "9.12x10^-3", "is not a number"),
        ("table_8_2.csv", data.load_table_8_2, 4, "omega_rad_s", "0.1", "duplicate key"),
        ("table_8_3.csv", data.load_table_8_3, 5, "C_den_const", "0", "must be greater than 0"),
        ("table_8_3.csv", data.load_table_8_3, 6, "D", "", "empty cell"),
        ("table_8_3.csv", data.load_table_8_3, 7, "A", "1e400", "overflows to infinity"),
        ("table_a.csv", data.load_table_a, 3, "R_f_kg_m2_per_m3_s", "2.4", "above the maximum 0"),
        ("table_a.csv", data.load_table_a, 4, "tau_C2_s", "-0.0042", "must be greater than 0"),
        ("table_b.csv", data.load_table_b, 2, "A_m2", "abc", "'abc' is not a number"),
        ("table_9_2.csv", data.load_table_9_2, 2, "probability", "1.5", "above the maximum 1"),
        ("table_9_2.csv", data.load_table_9_2, 3, "exposure_upper_h", "1", "not above lower"),
    ],
)
def test_other_tables_bad_cell(
    tmp_path: Path, name: str, loader: Callable[[Path], pd.DataFrame], line: int, column: str,
    value: str, problem: str,
) -> None:
    p = defect(tmp_path, name, set_cell(line, column, value))
    key_column = data.SCHEMAS[name.removesuffix(".csv")].key[0]
    col_part = f"column {key_column}" if problem == "duplicate key" else f"column {column}"
    raises_naming(lambda: loader(p), name, f"line {line}", col_part, problem)


@pytest.mark.parametrize(
    ("name", "loader", "column"),
    [
        ("table_8_1.csv", data.load_table_8_1, "K_s"),
        ("table_8_2.csv", data.load_table_8_2, "abs_P"),
        ("table_8_3.csv", data.load_table_8_3, "gain_dB"),
        ("table_a.csv", data.load_table_a, "Z_c"),
        ("table_b.csv", data.load_table_b, "V_m3"),
        ("table_9_2.csv", data.load_table_9_2, "probability"),
    ],
)
def test_other_tables_missing_column(
    tmp_path: Path, name: str, loader: Callable[[Path], pd.DataFrame], column: str
) -> None:
    p = defect(tmp_path, name, drop_column(column))
    raises_naming(lambda: loader(p), name, "line 1", f"column {column}", "missing")


def test_other_tables_row_count(tmp_path: Path) -> None:
    p = defect(tmp_path, "table_8_2.csv", lambda ls: ls[:-1])
    raises_naming(lambda: data.load_table_8_2(p), "table_8_2.csv", "expected 9 data rows")


def test_constants_duplicate_and_bad_name(tmp_path: Path) -> None:
    dup = defect(tmp_path, "constants.csv", lambda ls: ls + ["C_D,0.6,-,§5.1.2,"])
    msg = raises_naming(lambda: data.load_constants(dup), "constants.csv", "(name=C_D)",
                        "column name", "duplicate key")
    assert re.search(r"line \d+ \(name=C_D\)", msg)
    bad = defect(tmp_path, "constants.csv", lambda ls: ls + ["2bad,1,-,§5.1.2,"])
    raises_naming(lambda: data.load_constants(bad), "column name", "not a valid Python identifier")
    nan = defect(tmp_path, "constants.csv", lambda ls: ls + ["new_one,NaN,-,§5.1.2,"])
    raises_naming(lambda: data.load_constants(nan), "(name=new_one)", "column value",
                  "'NaN' is not a number")


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "data.table_5_1.empty_file",
        lambda p: data.load_table_5_1(csv_copy(p, "table_5_1.csv", lambda L: [])),
        r"file is empty",
    ),
    Case(
        "data.table_5_1.header_only",
        lambda p: data.load_table_5_1(csv_copy(p, "table_5_1.csv", lambda L: L[:1])),
        r"expected 60 data rows",
    ),
    Case(
        "data.table_5_1.nan_cell",
        lambda p: data.load_table_5_1(csv_copy(p, "table_5_1.csv", lambda L: with_cell(L, 3, 5, "nan"))),
        r"line 4 .*column Q_m3_s: 'nan' is not a number",
    ),
    Case(
        "data.table_5_1.text_cell",
        lambda p: data.load_table_5_1(csv_copy(p, "table_5_1.csv", lambda L: with_cell(L, 2, 2, "abc"))),
        r"column P_f_kPa: 'abc' is not a number",
    ),
    Case(
        "data.table_5_1.empty_cell",
        lambda p: data.load_table_5_1(csv_copy(p, "table_5_1.csv", lambda L: with_cell(L, 2, 4, ""))),
        r"column P_c_kPa: empty cell",
    ),
    Case(
        "data.table_5_1.negative_flow",
        lambda p: data.load_table_5_1(csv_copy(p, "table_5_1.csv", lambda L: with_cell(L, 2, 5, "-0.1"))),
        r"column Q_m3_s: -0.1 m\^3/s is below the minimum",
    ),
    Case(
        "data.table_5_1.wrong_shape_row",
        lambda p: data.load_table_5_1(csv_copy(p, "table_5_1.csv", lambda L: L[:2] + [L[2] + ",9"] + L[3:])),
        r"line 3, column \(all\): expected 7 fields, found 8",
    ),
    Case(
        "data.table_5_1.missing_column",
        lambda p: data.load_table_5_1(csv_copy(p, "table_5_1.csv", lambda L: [",".join(x.split(",")[:-1]) for x in L])),
        r"column L_kN: missing from the header",
    ),
    Case(
        "data.table_5_1.duplicate_key",
        lambda p: data.load_table_5_1(csv_copy(p, "table_5_1.csv", lambda L: L[:2] + [L[1]] + L[3:])),
        r"duplicate key",
    ),
    Case(
        "data.table_8_2.zero_frequency",
        lambda p: data.load_table_8_2(csv_copy(p, "table_8_2.csv", lambda L: with_cell(L, 1, 0, "0"))),
        r"column omega_rad_s: 0 rad/s must be greater than 0",
    ),
    Case(
        "data.table_8_2.negative_frequency",
        lambda p: data.load_table_8_2(csv_copy(p, "table_8_2.csv", lambda L: with_cell(L, 1, 0, "-0.1"))),
        r"column omega_rad_s: -0.1 rad/s must be greater than 0",
    ),
    Case(
        "data.table_8_1.zero_wave_height",
        lambda p: data.load_table_8_1(csv_copy(p, "table_8_1.csv", lambda L: with_cell(L, 1, 1, "0"))),
        r"column wave_height_m: 0 m must be greater than 0",
    ),
    Case(
        "data.table_8_1.negative_wave_height",
        lambda p: data.load_table_8_1(csv_copy(p, "table_8_1.csv", lambda L: with_cell(L, 1, 1, "-1.1"))),
        r"column wave_height_m: -1.1 m must be greater than 0",
    ),
    Case(
        "data.load_printed.unknown_table",
        lambda p: data.load_printed("table_9_9"),
        r"unknown table 'table_9_9'",
        KeyError,
    ),
    Case(
        "data.constants.duplicate_name",
        lambda p: data.load_constants(csv_copy(p, "constants.csv", lambda L: L + [L[1]])),
        r"duplicate key",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
