"""Every transcribed number in data/*.csv against the thesis text itself.

The thesis text (``../shared/thesis/*.txt`` beside the clone, or the folder in
the ``THESIS_DIR`` environment variable) prints the tables as markdown. This
module parses those tables independently of :mod:`hoverlib.thesis.data` and compares
each CSV cell with the printed cell, as printed strings (``2.568×10^{-2}`` and
``2.568e-2`` are the same printed number; ``1.0`` and ``1`` are not). A failure
names the table, the row and the column, e.g.
``Table 5.1 h_n=+5 alpha=20 Q: csv 0.186 != thesis 0.185``.

It also checks that each constant of ``data/constants.csv`` that cites a
thesis section is printed in that section.
"""

from __future__ import annotations

import re
import unicodedata
from pathlib import Path

import pytest

from hoverlib.thesis import data


def _thesis_file() -> Path:
    # the lookup of tests/conftest.py ($THESIS_DIR first, then ../shared/thesis): in a
    # reader's plain clone the whole module skips (said once at the end of the run);
    # under REQUIRE_THESIS=1 (CI) a missing text is an error, so this test can fail there
    from conftest import thesis_path

    return thesis_path()


THESIS = _thesis_file()
LINES: list[str] = THESIS.read_text(encoding="utf-8").splitlines()
TEXT = "\n".join(LINES)

# ------------------------------------------------------------------ number strings

# A printed number: a decimal, optionally times a power of ten, as the thesis writes it
# (``1.483×10^{-3}`` in Table 8.2, ``7.3 \times 10^{-4}`` inside Table 8.3's LaTeX).
_NUM = re.compile(r"[+-]?\d+(?:\.\d+)?(?:\s*(?:×|\\times)\s*10\^\{?([+-]?\d+)\}?)?")


def canon(s: str) -> str:
    """A printed number in canonical form: ``2.568×10^{-2}`` -> ``2.568e-2``; others unchanged."""
    s = s.strip().strip("$").strip()
    m = _NUM.fullmatch(s)
    if not m:
        m2 = re.fullmatch(r"([+-]?\d+(?:\.\d+)?)[eE]([+-]?\d+)", s)
        if m2:
            return f"{m2.group(1)}e{int(m2.group(2))}"
        return s
    mantissa = re.match(r"[+-]?\d+(?:\.\d+)?", s).group(0)  # type: ignore[union-attr]
    return f"{mantissa}e{int(m.group(1))}" if m.group(1) is not None else mantissa


def numbers_in(cell: str) -> list[str]:
    """All printed numbers of a (LaTeX) cell, canonicalised, in reading order."""
    return [canon(m.group(0)) for m in _NUM.finditer(cell)]


def cells(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip("|").split("|")]


def table_lines(title: str) -> list[list[str]]:
    """The rows (as cell lists) of the markdown table that follows a title line."""
    start = next(i for i, ln in enumerate(LINES) if ln.strip().startswith(title))
    rows: list[list[str]] = []
    for ln in LINES[start + 1 :]:
        if ln.startswith("|"):
            if not re.fullmatch(r"\|[\s|:-]+\|?", ln.strip()):  # skip |---| rules
                rows.append(cells(ln))
        elif rows:
            break
    return rows


def read_csv(name: str) -> list[dict[str, str]]:
    """The cells of ``data/<name>`` as the strings stored there (validated by the loader's schema)."""
    return data.load_printed(name.removesuffix(".csv")).to_dict("records")


Case = tuple[str, str, str]  # (label, csv string, thesis string)


# ------------------------------------------------------------------ Table 5.1

T51_QUANTITIES = [("P_f", "P_f_kPa"), ("P_L", "P_L_kPa"), ("P_c", "P_c_kPa"), ("Q", "Q_m3_s"),
                  ("L", "L_kN")]
ALPHAS = [0, 5, 10, 15, 20]


def cases_5_1() -> list[Case]:
    rows = [r for r in table_lines("Table 5.1") if re.fullmatch(r"[+-]?\d+", r[0])]
    assert len(rows) == 12, f"Table 5.1: parsed {len(rows)} h_n rows from the thesis, expected 12"
    csv_rows = {(r["h_n_cm"], r["alpha_deg"]): r for r in read_csv("table_5_1.csv")}
    out: list[Case] = []
    for r in rows:
        assert len(r) == 26, f"Table 5.1 h_n={r[0]}: {len(r)} cells"
        for k, alpha in enumerate(ALPHAS):
            row = csv_rows.get((r[0], str(alpha)), {})
            for q, (sym, col) in enumerate(T51_QUANTITIES):
                label = f"Table 5.1 h_n={r[0]} alpha={alpha} {sym}"
                out.append((label, row.get(col, "<missing row>"), r[1 + 5 * k + q]))
    return out


# ------------------------------------------------------------------ Tables 8.1, 8.2

def cases_8_1() -> list[Case]:
    rows = [r for r in table_lines("Table 8.1") if re.fullmatch(r"\d+", r[0])]
    assert len(rows) == 8
    cols = ["beaufort", "wave_height_m", "K_s", "a_1", "a_2", "a_3", "a_4"]
    csv_rows = {r["beaufort"]: r for r in read_csv("table_8_1.csv")}
    return [
        (f"Table 8.1 Beaufort={r[0]} {c}", csv_rows.get(r[0], {}).get(c, "<missing row>"), v)
        for r in rows
        for c, v in zip(cols, r, strict=True)
    ]


def cases_8_2() -> list[Case]:
    rows = [r for r in table_lines("Table 8.2") if re.fullmatch(r"\d+(\.\d+)?", r[0])]
    assert len(rows) == 9
    cols = ["omega_rad_s", "abs_D", "abs_P"]
    csv_rows = {r["omega_rad_s"]: r for r in read_csv("table_8_2.csv")}
    return [
        (f"Table 8.2 omega={r[0]} {c}", csv_rows.get(r[0], {}).get(c, "<missing row>"), v)
        for r in rows
        for c, v in zip(cols, r, strict=True)
    ]


# ------------------------------------------------------------------ Table 8.3

T83_GROUPS = [
    ["omega_rad_s"],
    ["A"],
    ["B_const", "B_lambda"],
    ["C_num", "C_den_const", "C_den_lambda"],
    ["D"],
    ["phi_u_num", "phi_u_den_const", "phi_u_den_lambda"],
    ["gain_dB"],
]


def cases_8_3() -> list[Case]:
    rows = [r for r in table_lines("Table 8.3") if re.fullmatch(r"\d+(\.\d+)?", r[0])]
    assert len(rows) == 9
    csv_rows = {r["omega_rad_s"]: r for r in read_csv("table_8_3.csv")}
    out: list[Case] = []
    for r in rows:
        assert len(r) == len(T83_GROUPS), f"Table 8.3 omega={r[0]}: {len(r)} cells"
        row = csv_rows.get(r[0], {})
        for cell, group in zip(r, T83_GROUPS, strict=True):
            nums = numbers_in(cell)
            assert len(nums) == len(group), f"Table 8.3 omega={r[0]}: cell {cell!r} -> {nums}"
            for col, v in zip(group, nums, strict=True):
                out.append((f"Table 8.3 omega={r[0]} {col}", row.get(col, "<missing row>"), v))
    return out


# ------------------------------------------------------------------ Tables A, B

# Row labels of Table A as printed (spaces, braces and underscores removed), in order.
TA_ROWS = [
    ("Rf", "R_f_kg_m2_per_m3_s"),
    ('RL"', "R_L_kg_m2_per_m3_s"),
    ('RL1"', "R_L1_kg_m2_per_m3_s"),
    ('RS"', "R_S_kg_m2_per_m3_s"),
    ('RC"', "R_C_kg_m2_per_m3_s"),
    ("v1", "v_1"),
    ("v2", "v_2"),
    ("KC", "K_C"),
    ("τC1", "tau_C1_s"),
    ("τC2", "tau_C2_s"),
    ("KS", "K_S"),
    ("τS", "tau_S_s"),
    ("Cα", "C_alpha"),
    ("τC", "tau_C_s"),
    ("zC", "Z_c"),
]


def _label(s: str) -> str:
    return re.sub(r"[\s{}_]", "", unicodedata.normalize("NFKC", s))


def cases_a() -> list[Case]:
    rows = table_lines("TABLE A")
    header, body = rows[0], rows[1:]
    conditions = [re.search(r"(\d+\.\d+)\s*KPa", c).group(1) for c in header[1:]]  # type: ignore[union-attr]
    assert len(conditions) == 4 and len(body) == len(TA_ROWS)
    csv_rows = read_csv("table_a.csv")
    out: list[Case] = [
        (f"Table A condition {j + 1} P_c", csv_rows[j]["P_c_kPa"] if j < len(csv_rows) else "-", c)
        for j, c in enumerate(conditions)
    ]
    for r, (lab, col) in zip(body, TA_ROWS, strict=True):
        assert _label(r[0]).startswith(lab), f"Table A row {r[0]!r} is not {lab}"
        for j, v in enumerate(r[1:]):
            got = csv_rows[j][col] if j < len(csv_rows) else "<missing row>"
            out.append((f"Table A P_c={conditions[j]} {col}", got, v))
    return out


def cases_b() -> list[Case]:
    rows = table_lines("TABLE B")
    assert len(rows) == 2
    csv_row = read_csv("table_b.csv")[0]
    return [
        (f"Table B {c}", csv_row[c], v)
        for c, v in zip(["V_m3", "L_m", "A_m2"], rows[1], strict=True)
    ]


# ------------------------------------------------------------------ Table 9.2

def _exposure_bounds(text: str) -> tuple[str, str]:
    if m := re.fullmatch(r"Over (\S+) Hours?", text):
        return m.group(1), "inf"
    if m := re.fullmatch(r"From (\S+) to (\S+) Hours?", text):
        return m.group(1), m.group(2)
    if m := re.fullmatch(r"Less than (\S+) Hours?", text):
        return "0", m.group(1)
    raise AssertionError(f"Table 9.2: cannot read exposure time {text!r}")


def cases_9_2() -> list[Case]:
    rows = table_lines("Table 9.2")[1:]
    csv_rows = read_csv("table_9_2.csv")
    assert len(rows) == 4 and len(csv_rows) == 4
    out: list[Case] = []
    requirement = ""
    for r, c in zip(rows, csv_rows, strict=True):
        requirement = r[0] or requirement  # the merged cell spans the blank ones below it
        lo, hi = _exposure_bounds(r[1])
        lab = f"Table 9.2 exposure={r[1]!r}"
        out += [
            (f"{lab} requirement", c["requirement"], requirement),
            (f"{lab} exposure_time", c["exposure_time"], r[1]),
            (f"{lab} exposure_lower_h", c["exposure_lower_h"], lo),
            (f"{lab} exposure_upper_h", c["exposure_upper_h"], hi),
            (f"{lab} probability", c["probability"], r[2]),
        ]
    return out


# ------------------------------------------------------------------ collection

def _collect() -> list[Case]:
    out: list[Case] = []
    for f in (cases_5_1, cases_8_1, cases_8_2, cases_8_3, cases_a, cases_b, cases_9_2):
        out += f()
    return out


CASES = _collect()


def test_every_table_was_parsed() -> None:
    counts: dict[str, int] = {}
    for label, _, _ in CASES:
        key = label.split(" ")[0] + " " + label.split(" ")[1]
        counts[key] = counts.get(key, 0) + 1
    assert counts == {
        "Table 5.1": 300,
        "Table 8.1": 56,
        "Table 8.2": 27,
        "Table 8.3": 108,
        "Table A": 64,
        "Table B": 3,
        "Table 9.2": 20,
    }


@pytest.mark.parametrize(("label", "csv_value", "thesis_value"), CASES, ids=[c[0] for c in CASES])
def test_cell_as_printed(label: str, csv_value: str, thesis_value: str) -> None:
    assert canon(csv_value) == canon(thesis_value), (
        f"{label}: csv {csv_value} != thesis {thesis_value}"
    )


# ------------------------------------------------------------------ constants

_HEADING = re.compile(r"^(\d+(?:\.\d+)+)\.?\s+\S")


def _body_end() -> int:
    return next(i for i, ln in enumerate(LINES) if ln.strip() == "APPENDIX A")


def section_text(ref: str) -> str:
    """Text of a thesis section ``4.1.2`` (up to the next heading) or appendix ``App B``."""
    if m := re.fullmatch(r"App ([A-G])", ref):
        letter = m.group(1)
        start = next(i for i, ln in enumerate(LINES) if ln.strip() == f"APPENDIX {letter}")
        nxt = f"APPENDIX {chr(ord(letter) + 1)}"
        end = next((i for i, ln in enumerate(LINES) if ln.strip() == nxt), len(LINES))
        return "\n".join(LINES[start:end])
    sec = ref.lstrip("§")
    body = LINES[: _body_end()]
    start = next(
        (i for i, ln in enumerate(body) if (h := _HEADING.match(ln)) and h.group(1) == sec), None
    )
    assert start is not None, f"no section {ref} in the thesis"
    end = next(
        (
            i
            for i in range(start + 1, len(body))
            if _HEADING.match(body[i]) or re.match(r"Chapter \d+\s*$", body[i])
        ),
        len(body),
    )
    return "\n".join(body[start:end])


def _constants() -> list[dict[str, str]]:
    return read_csv("constants.csv")


CONSTANTS = [c for c in _constants() if not c["source"].startswith("not stated")]


@pytest.mark.parametrize("row", CONSTANTS, ids=[c["name"] for c in CONSTANTS])
def test_constant_is_printed_in_its_section(row: dict[str, str]) -> None:
    refs = re.findall(r"§\d+(?:\.\d+)+|App [A-G]", row["source"])
    assert refs, f"constant {row['name']}: source {row['source']!r} names no thesis section"
    m = re.search(r'printed as "([^"]+)"', row["note"])
    printed = m.group(1) if m else row["value"]
    for ref in refs:
        text = section_text(ref)
        assert printed in text, (
            f"constant {row['name']}: {printed!r} is not printed in {ref} of the thesis"
        )


def _printed_values(printed: str) -> set[float]:
    """The numbers a printed phrase states: ``(10-12 degrees)`` -> {10, 12}, ``10^6`` -> {1e6}."""
    p = re.sub(r"(?<![\d.])10\^\{?([+-]?\d+)\}?", r"1e\1", printed)
    vals = {float(x) for x in re.findall(r"\d+(?:\.\d+)?(?:e[+-]?\d+)?", p)}
    words = {"ten": 10.0, "six": 6.0}
    return vals | {v for w, v in words.items() if re.search(rf"\b{w}\b", printed)}


def test_printed_as_carries_the_value() -> None:
    """Where a note gives the printed form, the stored value is a number stated in it."""
    for row in CONSTANTS:
        m = re.search(r'printed as "([^"]+)"', row["note"])
        if m:
            assert float(row["value"]) in _printed_values(m.group(1)), (
                f"constant {row['name']}: value {row['value']} is not in its printed form "
                f"{m.group(1)!r}"
            )


def test_not_stated_constants_say_so() -> None:
    others = [c for c in _constants() if c["source"].startswith("not stated")]
    assert {c["name"] for c in others} == {"rho_air_kg_m3", "g_m_s2", "p_atm_kPa"}
    assert all(c["source"] == "not stated in the thesis (ISA)" for c in others)
