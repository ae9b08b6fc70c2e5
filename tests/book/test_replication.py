"""The replication across pages: each row rebuilt by its page, the counts, the command line (book.replication)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
from bad_input import Case, check

from hoverlib import ledger
from hoverlib.book import replication

HEADER = (
    "id,chapter,source,quantity,thesis_value,printed_as,unit,rel_tol,abs_tol,"
    "tolerance_reason,evidence,status,errata,note,follows_from\n"
)
GOOD = "x.1,5,Eq 5.1,Q,0.32,,m^3/s,,0.01,rounding of the printed value,printed data,reproduced,,,\n"


def _write(tmp_path: Path, body: str, header: str = HEADER) -> Path:
    p = tmp_path / "thesis_values.csv"
    p.write_text(header + body)
    return p


def test_summary_counts_every_row_once() -> None:
    led = ledger.load_ledger()
    counts = replication.summary(led)
    assert list(counts.index) == [*ledger.EVIDENCE, "all"]
    assert list(counts.columns) == [*ledger.STATUSES, "all"]
    assert counts.loc["all", "all"] == len(led)
    for ev in ledger.EVIDENCE:
        for st in ledger.STATUSES:
            n = int(((led["evidence"] == ev) & (led["status"] == st)).sum())
            assert counts.loc[ev, st] == n
    # surrogate rows are never counted as reproduced
    assert counts.loc["surrogate", "reproduced"] == 0


def test_missing_rebuild_function_is_a_failure(tmp_path: Path) -> None:
    led = ledger.load_ledger(_write(tmp_path, GOOD.replace("x.1", "no.such.row")))
    _, failures = replication.check_all(led)
    assert any("no.such.row" in f and "no rebuild function" in f for f in failures)
    with pytest.raises(KeyError, match="no.such.row"):
        replication.rebuild("no.such.row")


def test_main_exit_code_reflects_failures(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    assert replication.main() == 0
    real = ledger.load_ledger()

    def tampered(path: object = None) -> pd.DataFrame:
        df = real.copy()
        i = df.index[df["status"] == "reproduced"][0]
        df.loc[i, "thesis_value"] = str(float(df.loc[i, "thesis_value"]) * 3 + 1)
        return df

    monkeypatch.setattr(replication, "load_ledger", tampered)
    assert replication.main() == 1
    assert "out of tolerance" in capsys.readouterr().err


def test_landing_sentence_counts_only_judged_rows_as_thesis_numbers() -> None:
    """The landing page's sentence: rebuilt-only rows, coarse prints and restated inputs are counted apart."""
    import re

    from hoverlib.book import landing

    counts = replication.summary()
    text = landing.summary_sentence(counts, replication.slips())
    total = int(counts.loc["all", "all"])
    apart = {s: int(counts.loc["all", s]) for s in ("rebuilt only", "too coarse to check", "restated input")}
    assert text.startswith(f"{total} ledger rows. {total - sum(apart.values())} check a number the thesis prints: ")
    assert all(f"{n} {s}" in text for s, n in apart.items()) and "thesis numbers" not in text
    n, m = replication.slips()
    assert f"{n} independent slips in {m} rows" in text
    status = "|".join(map(re.escape, ledger.STATUSES))
    named = sum(int(n) for n, _ in re.findall(r"(\d+) (" + status + r") \(", text))
    assert named == total


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "replication.page_prefix.not_a_chapter", lambda p: ledger.page_prefix("intro"), r"'intro' is not a chapter"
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
    Case("replication.compare.unknown", lambda p: replication.compare(["ch99.nope"]), r"not in the ledger", KeyError),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
