"""A page's claims and verdicts and its key results (hoverlib.ledger.claims)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
from bad_input import Case, check

from hoverlib.ledger import claims
from hoverlib.ledger.claims import Claim

CARD = pd.DataFrame(
    {
        "id": ["ch7.a", "ch7.b", "ch7.c"],
        "status": ["reproduced", "misprint", "not reproduced (FAILS)"],
    }
)


def test_a_verdict_is_read_from_the_rows_never_typed() -> None:
    table = claims.claims_table([Claim("two rows", rows=("ch7.a", "ch7.b"), why="w")], CARD)
    assert table.loc[0, "verdict"] == "reproduced (1); misprint (1)"
    card = CARD.assign(status=["misprint", "misprint", "misprint"])
    assert claims.claims_table([Claim("two rows", rows=("ch7.a", "ch7.b"))], card).loc[0, "verdict"] == "misprint (2)"


def test_a_failing_row_shows_its_status_and_links_to_its_first_row() -> None:
    table = claims.claims_table([Claim("one row", rows=("ch7.c",))], CARD)
    assert table.loc[0, "verdict"] == "not reproduced"
    assert 'href="scorecard.html#row-ch7.c"' in table._repr_html_()


def test_a_claim_without_rows_links_to_where_it_is_argued() -> None:
    c = Claim("prose", verdict="ambiguous", errata="errata-eq-7-11-zeta")
    html = claims.claims_table([c], CARD)._repr_html_()
    assert 'href="errata.html#errata-eq-7-11-zeta"' in html
    html = claims.claims_table([Claim("prose", verdict="misprint", section="sec-x")], CARD)._repr_html_()
    assert 'href="#sec-x"' in html


def test_a_label_links_to_the_id_sphinx_gives_it() -> None:
    html = claims.claims_table([Claim("prose", verdict="misprint", errata="errata-appG-g8")], CARD)._repr_html_()
    assert 'href="errata.html#errata-appg-g8"' in html


def test_the_key_results_box_links_to_the_pages_scorecard_section() -> None:
    table = pd.DataFrame(
        {
            "source": ["s"],
            "quantity": ["q"],
            "unit": ["1"],
            "thesis": ["1"],
            "rebuilt": ["1.0"],
            "error": ["0 %"],
            "tolerance": ["5 %"],
            "status": ["reproduced"],
            "evidence": ["printed data"],
        },
        index=["ch7.a"],
    )
    html = claims.key_results(table, "7", 40)._repr_html_()
    assert 'href="scorecard.html#sc-7"' in html and "All 40 ledger rows of Chapter 7" in html
    assert "Appendix A" in claims.key_results(table, "A", 3)._repr_html_()


def test_a_chapter_judges_its_claims_from_its_inputs() -> None:
    from hoverlib.chapters import ch5

    ids = ch5.LEDGER.ids()[:2]
    table = ch5.LEDGER.claims([Claim("Table 5.1", rows=tuple(ids))])
    card, _ = ch5.LEDGER.card(ids)
    statuses = set(card["status"])
    assert all(s in table.loc[0, "verdict"] for s in statuses)
    with pytest.raises(KeyError, match="not rows of page 'ch5'"):
        ch5.LEDGER.claims([Claim("foreign", rows=("ch7.eq7_11.wn",))])


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("claims.Claim.empty", lambda p: Claim("  "), r"needs its claim"),
    Case(
        "claims.Claim.rows_string",
        lambda p: Claim("x", rows="ch7.a"),
        r"tuple of ledger ids, got the string",
        TypeError,
    ),
    Case(
        "claims.Claim.typed_verdict",
        lambda p: Claim("x", rows=("ch7.a",), verdict="reproduced"),
        r"takes its verdict from them",
    ),
    Case("claims.Claim.no_verdict", lambda p: Claim("x"), r"needs a verdict from"),
    Case(
        "claims.Claim.unknown_verdict", lambda p: Claim("x", verdict="confirmed", errata="e"), r"needs a verdict from"
    ),
    Case(
        "claims.Claim.checked_without_row",
        lambda p: Claim("x", verdict="reproduced", section="s"),
        r"a verdict that checks a number needs its row",
    ),
    Case("claims.Claim.unargued", lambda p: Claim("x", verdict="ambiguous"), r"names the errata entry or section"),
    Case(
        "claims.Claim.bad_label", lambda p: Claim("x", verdict="ambiguous", errata="#errata x"), r"is not a MyST label"
    ),
    Case("claims.claims_table.none", lambda p: claims.claims_table([], CARD), r"at least one claim"),
    Case(
        "claims.claims_table.unknown_row",
        lambda p: claims.claims_table([Claim("x", rows=("ch7.z",))], CARD),
        r"rows not in the checked card: \['ch7.z'\]",
        KeyError,
    ),
    Case(
        "claims.claims_table.no_status",
        lambda p: claims.claims_table([Claim("x", rows=("ch7.a",))], CARD[["id"]]),
        r"no 'status' column",
    ),
    Case("claims.key_results.too_few", lambda p: claims.key_results(CARD, "7", 1), r"at least the 3 rows shown"),
    Case("claims.scorecard_section.bad", lambda p: claims.scorecard_section("ch7"), r"number or an appendix letter"),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
