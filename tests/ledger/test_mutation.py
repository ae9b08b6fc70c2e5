"""Mutation check of the ledger: every judged row's check can fail, and fails exactly at its tolerance.

Over all ledger rows, without editing any file (each row is changed in memory
and judged again by :func:`hoverlib.ledger.check_row` against its real
rebuilt value):

* a ``reproduced`` or ``recovered (surrogate)`` row whose thesis value is moved
  just past its tolerance (on both sides where both exist) must fail, and
  moved to just inside it must still pass: the tolerance in the file is the
  one the check applies;
* a ``misprint`` or ``not reproduced`` row whose thesis value is moved onto its
  rebuilt value must fail (the status would be stale);
* rows that are not judged are exempt, and the test reports how many: rows
  without a thesis value (``rebuilt only``), and ``ambiguous`` and ``not
  identifiable`` rows (shown, not judged, by the vocabulary's definition).
"""

from __future__ import annotations

import math

import pandas as pd
import pytest

from hoverlib import ledger
from hoverlib.book import replication

EPS = 1e-9  # "just": a relative step far above rounding of the error (1e-16) and far below any tolerance


@pytest.fixture(scope="module")
def judged() -> tuple[pd.DataFrame, dict[str, float]]:
    """The ledger and each row's rebuilt value (one rebuild of everything; fits are cached per process)."""
    led = ledger.load_ledger()
    card, _ = replication.check_all(led)
    return led, dict(zip(card["id"], card["rebuilt"], strict=True))


def _with_thesis(row: pd.Series, value: float) -> pd.Series:
    row = row.copy()
    row["thesis_value"] = repr(float(value))
    return row


def _moved(row: pd.Series, rebuilt: float, factor: float) -> list[float]:
    """Thesis values whose error against ``rebuilt`` is ``factor`` times the row's tolerance (each side that exists)."""
    if row["abs_tol"] != "":
        k = float(row["abs_tol"]) * factor
        return [rebuilt + k, rebuilt - k]
    k = float(row["rel_tol"]) * factor
    if rebuilt == 0:
        return [1.0] if factor > 1 and float(row["rel_tol"]) < 1 else []
    values = [rebuilt / (1 + k)]  # (r - t) / t = k
    if k < 1:
        values.append(rebuilt / (1 - k))  # (t - r) / t = k
    return values


def _rows(led: pd.DataFrame, statuses: tuple[str, ...]) -> list[pd.Series]:
    return [r for _, r in led.iterrows() if r["status"] in statuses]


def test_reproduced_and_recovered_rows_fail_just_past_their_tolerance(judged) -> None:
    led, rebuilt = judged
    rows = _rows(led, ("reproduced", "recovered (surrogate)"))
    assert rows, "no reproduced or recovered row in the ledger"
    problems = []
    for row in rows:
        r = rebuilt[row["id"]]
        if not math.isfinite(r):
            problems.append(f"{row['id']}: rebuilt value {r} is not finite")
            continue
        if not ledger.check_row(row, r).ok:
            problems.append(f"{row['id']}: fails before any mutation")
        for t in _moved(row, r, 1 + EPS):
            if ledger.check_row(_with_thesis(row, t), r).ok:
                problems.append(
                    f"{row['id']} ({row['status']}): thesis value {t!r}, just past the tolerance, still passes"
                )
        for t in _moved(row, r, 1 - EPS):
            if not ledger.check_row(_with_thesis(row, t), r).ok:
                problems.append(f"{row['id']} ({row['status']}): thesis value {t!r}, just inside the tolerance, fails")
    assert not problems, f"{len(problems)} problem(s) in {len(rows)} rows:\n  " + "\n  ".join(problems)


def test_misprint_and_not_reproduced_rows_fail_when_the_thesis_agrees(judged) -> None:
    led, rebuilt = judged
    rows = _rows(led, ("misprint", "not reproduced"))
    assert rows, "no misprint or not reproduced row in the ledger"
    problems = []
    for row in rows:
        r = rebuilt[row["id"]]
        if not ledger.check_row(row, r).ok:
            problems.append(f"{row['id']}: fails before any mutation")
        if ledger.check_row(_with_thesis(row, r), r).ok:
            problems.append(f"{row['id']} ({row['status']}): thesis value moved onto the rebuilt {r!r}, still passes")
    assert not problems, f"{len(problems)} problem(s) in {len(rows)} rows:\n  " + "\n  ".join(problems)


def test_exempt_rows_are_counted(judged, capsys) -> None:
    ledger, _ = judged
    judged_statuses = ("reproduced", "recovered (surrogate)", "misprint", "not reproduced")
    no_value = ledger[ledger["thesis_value"] == ""]
    not_judged = ledger[(ledger["thesis_value"] != "") & ~ledger["status"].isin(judged_statuses)]
    mutated = ledger[ledger["status"].isin(judged_statuses)]
    assert len(no_value) + len(not_judged) + len(mutated) == len(ledger)
    assert set(no_value["status"]) <= {"rebuilt only"}, "a row without a thesis value must be 'rebuilt only'"
    with capsys.disabled():
        print(
            f"\nmutation check: {len(mutated)} of {len(ledger)} ledger rows mutated; exempt: "
            f"{len(no_value)} without a thesis value (rebuilt only), {len(not_judged)} shown but not judged "
            f"({', '.join(f'{n} {s}' for s, n in not_judged['status'].value_counts().items())})"
        )
