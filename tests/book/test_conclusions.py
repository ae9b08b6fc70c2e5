"""Chapter 10: each conclusion with the ledger rows that bear on it (hoverlib.book.conclusions)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
from bad_input import Case, check

from hoverlib import ledger
from hoverlib.book import conclusions as ch10
from hoverlib.book import replication, whatif

# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("rebuild.ch10.conclusion.unknown", lambda p: ch10.conclusion("drag"), r"no conclusion 'drag'", KeyError),
    Case(
        "rebuild.ch10.rows_for.ledger_columns",
        lambda p: ch10.rows_for("system", pd.DataFrame({"id": ["ch2.x"]})),
        r"the ledger lacks column\(s\) \['source', 'evidence', 'status', 'errata'\]",
    ),
    Case("rebuild.ch10.rows_for.not_a_conclusion", lambda p: ch10.rows_for(7), r"expected a Conclusion or its key"),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)


# --------------------------------------------------------------------------- claims, key results, verdicts

INPUTS = ch10.Inputs.build()


def test_the_claims_name_rows_of_the_ledger_and_read_their_verdicts() -> None:
    led = ledger.load_ledger().set_index("id")
    for c in ch10.CLAIMS:
        assert set(c.rows) <= set(led.index), c.claim
    t = ch10.claims(INPUTS)
    assert len(t) == len(ch10.CLAIMS)
    drag = t[t["claim"].str.contains("drag")].iloc[0]
    assert drag["verdict"] == led.loc["ch6.eq6_4.drag_reduction", "status"]
    assert 'href="scorecard.html#row-ch6.eq6_4.drag_reduction"' in t._repr_html_()


def test_the_key_results_link_the_whole_scorecard() -> None:
    box = ch10.key_results(INPUTS)
    assert list(box.index if box.index.name == "id" else box["id"]) == list(ch10.KEY_ROWS)
    html = box._repr_html_()
    n = len(ledger.load_ledger())
    assert f'<a href="scorecard.html">All {n} ledger rows of the book on the Scorecard</a>' in html
    assert "sc-10" not in html


def test_the_chapter_verdicts_count_the_ledger() -> None:
    led = ledger.load_ledger()
    text = str(ch10.chapter_verdicts(INPUTS))
    lines = text.splitlines()[2:]
    assert len(lines) == len(ch10.CHAPTER_VERDICTS)
    total = 0
    for line, (chapter, page, _) in zip(lines, ch10.CHAPTER_VERDICTS, strict=True):
        cells = [c.strip() for c in line.strip("|").split("|")]
        assert cells[0] == f"{{doc}}`{page}`"
        assert "{" not in cells[1], f"unfilled placeholder in {cells[1]!r}"
        n = int((led["chapter"].astype(str) == chapter).sum())
        if n:
            assert sum(int(x) for x in cells[2:]) == n
            total += n
        else:
            assert cells[2:] == ["—", "—", "—"]
    assert total == len(led)
    pages = set(whatif.chapter_notebooks()) | {"ch01_introduction"}
    assert {p for _, p, _ in ch10.CHAPTER_VERDICTS} <= pages


def test_the_ledger_sentence_is_the_replication_summary() -> None:
    total = replication.summary().loc["all"]
    n_slips, n_misprint = replication.slips()
    text = str(ch10.ledger_sentence())
    assert f"The ledger holds {int(total['all'])} rows" in text
    assert f"{int(total['reproduced'])} *reproduced*" in text
    assert f"Its {n_misprint} *misprint* rows are {n_slips} independent slips" in text


def test_by_chapter_orders_chapters_and_statuses() -> None:
    xt = ch10.by_chapter()
    assert list(xt.index)[:2] == ["2", "4"] and list(xt.index)[-1] == "all"
    assert list(xt.columns)[0] == "reproduced" and list(xt.columns)[-1] == "all"
    assert int(xt.loc["all", "all"]) == len(ledger.load_ledger())


def test_the_design_readings_call_g_the_displacement() -> None:
    text = ch10.reading("wiener")
    assert "heave displacement" in text and "rms heave acceleration to" not in text
    assert "lag" in ch10.reading("ride")


def test_the_two_count_tables_hold_every_status_once() -> None:
    a, b = ch10.by_chapter_groups()
    xt = ch10.by_chapter()
    assert sorted([*a.columns, *b.columns]) == sorted(xt.columns)
    assert list(a.index) == list(b.index) == list(xt.index)
