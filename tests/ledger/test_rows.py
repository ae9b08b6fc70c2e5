"""The ledger rows: data/thesis_values.csv validated, the vocabulary, the check rules (hoverlib.ledger.rows)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
from bad_input import Case, check, ledger_copy

from hoverlib import ledger

HEADER = (
    "id,chapter,source,quantity,thesis_value,printed_as,unit,rel_tol,abs_tol,"
    "tolerance_reason,evidence,status,errata,note,follows_from\n"
)
GOOD = "x.1,5,Eq 5.1,Q,0.32,,m^3/s,,0.01,rounding of the printed value,printed data,reproduced,,,\n"


def _write(tmp_path: Path, body: str, header: str = HEADER) -> Path:
    p = tmp_path / "thesis_values.csv"
    p.write_text(header + body)
    return p


def test_load_good(tmp_path: Path) -> None:
    df = ledger.load_ledger(_write(tmp_path, GOOD))
    assert df.loc[0, "id"] == "x.1"


@pytest.mark.parametrize(
    ("body", "header", "match"),
    [
        (GOOD, HEADER.replace("abs_tol", "abs_tolerance"), "missing column"),
        (GOOD + GOOD, HEADER, "duplicate id"),
        (GOOD.replace("reproduced", "fine"), HEADER, "status 'fine'"),
        (GOOD.replace("0.32", "0.3x"), HEADER, "'thesis_value' = '0.3x' is not a number"),
        (GOOD.replace(",,0.01,", ",0.1,0.01,"), HEADER, "exactly one of rel_tol and abs_tol"),
        (GOOD.replace(",,0.01,", ",,,"), HEADER, "exactly one of rel_tol and abs_tol"),
        (GOOD.replace("rounding of the printed value", ""), HEADER, "tolerance_reason"),
        (GOOD.replace(",,0.01,", ",,-0.01,"), HEADER, "negative"),
        (GOOD.replace("reproduced,,", "misprint,,"), HEADER, "errata"),
        (GOOD.replace("0.32", ""), HEADER, "thesis_value' is empty"),
        (GOOD.replace("x.1", ""), HEADER, "'id' is empty"),
        (GOOD.replace("printed data", "measured"), HEADER, "evidence 'measured'"),
        (GOOD.replace("printed data", ""), HEADER, "'evidence' is empty"),
        (GOOD.replace("printed data,reproduced", "surrogate,reproduced"), HEADER, "not allowed for evidence"),
        (
            GOOD.replace("printed data,reproduced", "printed data,recovered (surrogate)"),
            HEADER,
            "not allowed for evidence",
        ),
        (GOOD.replace("printed data,reproduced,,", "surrogate,not identifiable,e1,"), HEADER, "say why"),
        (GOOD.replace("printed data,reproduced,,", "surrogate,not identifiable,,why"), HEADER, "errata"),
    ],
)
def test_load_errors_name_row_and_column(tmp_path: Path, body: str, header: str, match: str) -> None:
    with pytest.raises(ValueError, match=match) as exc:
        ledger.load_ledger(_write(tmp_path, body, header))
    assert "thesis_values.csv" in str(exc.value)


def _row(status: str, thesis: str = "0.32", abs_tol: str = "0.01", rel_tol: str = "") -> pd.Series:
    return pd.Series(
        {
            "id": "x.1",
            "source": "Eq 5.1",
            "quantity": "Q",
            "unit": "m^3/s",
            "thesis_value": thesis,
            "abs_tol": abs_tol,
            "rel_tol": rel_tol,
            "status": status,
        }
    )


def test_check_row_reproduced() -> None:
    assert ledger.check_row(_row("reproduced"), 0.325).ok
    bad = ledger.check_row(_row("reproduced"), 0.35)
    assert not bad.ok and "x.1" in bad.message and "out of tolerance" in bad.message


def test_check_row_recovered_surrogate_is_judged() -> None:
    assert ledger.check_row(_row("recovered (surrogate)"), 0.325).ok
    bad = ledger.check_row(_row("recovered (surrogate)"), 0.35)
    assert not bad.ok and "out of tolerance" in bad.message


def test_check_row_not_identifiable_is_shown_not_judged() -> None:
    assert ledger.check_row(_row("not identifiable"), 5.0).ok
    assert not ledger.check_row(_row("not identifiable"), float("nan")).ok


def test_vocabulary_is_closed() -> None:
    """The statuses and evidence classes are exactly the ones every page and issue uses."""
    assert ledger.STATUSES == (
        "reproduced",
        "recovered (surrogate)",
        "explained (working precision)",
        "too coarse to check",
        "restated input",
        "not identifiable",
        "misprint",
        "ambiguous",
        "not reproduced",
        "rebuilt only",
    )
    assert ledger.EVIDENCE == ("printed data", "arithmetic", "surrogate")
    assert set(ledger.ALLOWED) == set(ledger.EVIDENCE)
    for allowed in ledger.ALLOWED.values():
        assert set(allowed) <= set(ledger.STATUSES)
    led = ledger.load_ledger()
    assert set(led["status"]) <= set(ledger.STATUSES)
    assert set(led["evidence"]) <= set(ledger.EVIDENCE)


def test_check_row_relative_tolerance() -> None:
    assert ledger.check_row(_row("reproduced", abs_tol="", rel_tol="0.05"), 0.33).ok
    assert not ledger.check_row(_row("reproduced", abs_tol="", rel_tol="0.01"), 0.33).ok


def test_check_row_misprint_must_disagree() -> None:
    assert ledger.check_row(_row("misprint"), 0.48).ok
    stale = ledger.check_row(_row("misprint"), 0.321)
    assert not stale.ok and "update the ledger" in stale.message


def test_check_row_nan_never_passes() -> None:
    assert not ledger.check_row(_row("reproduced"), float("nan")).ok
    assert not ledger.check_row(_row("misprint"), float("nan")).ok
    assert not ledger.check_row(_row("rebuilt only", thesis=""), float("nan")).ok


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "ledger.load_ledger.missing_column",
        lambda p: ledger.load_ledger(ledger_copy(p, lambda d: d.drop(columns="status"))),
        r"missing column\(s\) \['status'\]",
    ),
    Case(
        "ledger.load_ledger.duplicate_id",
        lambda p: ledger.load_ledger(ledger_copy(p, lambda d: pd.concat([d, d.iloc[:1]]))),
        r"duplicate id",
    ),
    Case(
        "ledger.load_ledger.unknown_status",
        lambda p: ledger.load_ledger(ledger_copy(p, lambda d: d.assign(status="fine"))),
        r"status 'fine' is not one of",
    ),
    Case(
        "ledger.load_ledger.nan_value",
        lambda p: ledger.load_ledger(ledger_copy(p, lambda d: d.assign(thesis_value="nan"))),
        r"column 'thesis_value' is not finite",
    ),
    Case(
        "ledger.load_ledger.text_value",
        lambda p: ledger.load_ledger(ledger_copy(p, lambda d: d.assign(thesis_value="abc"))),
        r"column 'thesis_value' = 'abc' is not a number",
    ),
    Case(
        "ledger.load_ledger.negative_tolerance",
        lambda p: ledger.load_ledger(
            ledger_copy(p, lambda d: d.assign(rel_tol=d.rel_tol.where(d.rel_tol == "", "-0.1")))
        ),
        r"column 'rel_tol' is negative",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)


def _tol_row(status: str, thesis: str, abs_tol: str, note: str = "", errata: str = "", follows: str = "") -> str:
    reason = "rounding of the printed value"
    return f"x.1,5,Eq 5.1,Q,{thesis},,m^3/s,,{abs_tol},{reason},printed data,{status},{errata},{note},{follows}\n"


def test_a_reproduced_row_must_be_able_to_fail(tmp_path: Path) -> None:
    """Half a unit on a one-digit print is exactly half the value: too coarse, on purpose."""
    with pytest.raises(ValueError, match="must be able to fail"):
        ledger.load_ledger(_write(tmp_path, _tol_row("reproduced", "0.001", "0.0005")))
    with pytest.raises(ValueError, match="must be able to fail"):
        ledger.load_ledger(_write(tmp_path, _tol_row("reproduced", "0.048", "0.049")))
    assert len(ledger.load_ledger(_write(tmp_path, _tol_row("reproduced", "0.0011", "0.00005")))) == 1
    assert len(ledger.load_ledger(_write(tmp_path, _tol_row("reproduced", "0", "0.005")))) == 1, "a printed 0 aside"
    coarse = ledger.load_ledger(_write(tmp_path, _tol_row("too coarse to check", "0.001", "0.0005")))
    assert coarse.loc[0, "status"] == "too coarse to check"
    with pytest.raises(ValueError, match="can be judged"):
        ledger.load_ledger(_write(tmp_path, _tol_row("too coarse to check", "0.32", "0.01")))


def test_every_reproduced_row_of_the_ledger_can_fail() -> None:
    led = ledger.load_ledger()
    judged = led[led["status"].isin(["reproduced", "recovered (surrogate)"])]
    for _, r in judged.iterrows():
        thesis = float(r["thesis_value"])
        tol = float(r["abs_tol"]) if r["abs_tol"] else float(r["rel_tol"]) * abs(thesis)
        assert thesis == 0 or tol < abs(thesis) / 2, f"{r['id']}: tolerance {tol:g} of {thesis:g}"


def test_restated_inputs_and_coarse_prints_are_no_checks(tmp_path: Path) -> None:
    assert "restated input" not in ledger.CHECKS and "too coarse to check" not in ledger.CHECKS
    with pytest.raises(ValueError, match="names the input"):
        ledger.load_ledger(_write(tmp_path, _tol_row("restated input", "0.001", "0.0005")))


def test_working_precision_is_judged_on_its_working_value() -> None:
    row = _row("explained (working precision)", thesis="0.0275", abs_tol="0.0001")
    assert ledger.check_row(row, 0.0281, 0.02756).ok
    assert "no working-precision value" in ledger.check_row(row, 0.0281).message
    assert "out of tolerance" in ledger.check_row(row, 0.0281, 0.0290).message
    assert "the exact value agrees" in ledger.check_row(row, 0.02752, 0.02756).message


def test_follows_from_names_a_slip_and_never_loops(tmp_path: Path) -> None:
    root = _tol_row("misprint", "0.32", "0.01", errata="e1").replace("x.1", "x.root")
    knock = _tol_row("misprint", "0.32", "0.01", errata="e1", follows="x.root").replace("x.1", "x.knock")
    led = ledger.load_ledger(_write(tmp_path, root + knock))
    assert ledger.independent(led) == 1
    with pytest.raises(ValueError, match="not a ledger row"):
        ledger.load_ledger(_write(tmp_path, knock))
    good = _tol_row("reproduced", "0.32", "0.01").replace("x.1", "x.good")
    with pytest.raises(ValueError, match="not a slip or a miss"):
        ledger.load_ledger(_write(tmp_path, good + knock.replace("x.root", "x.good")))
    a = _tol_row("misprint", "0.32", "0.01", errata="e1", follows="x.b").replace("x.1", "x.a")
    b = _tol_row("misprint", "0.32", "0.01", errata="e1", follows="x.a").replace("x.1", "x.b")
    with pytest.raises(ValueError, match="loops"):
        ledger.load_ledger(_write(tmp_path, a + b))
