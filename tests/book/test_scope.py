"""The scope list (data/scope.csv) is complete, true to the pages, and points only at what exists.

* it lists exactly the thesis's figures (its List of Figures) and tables, with
  their captions as printed;
* every page it names is in the table of contents, every anchor a label that
  page defines;
* every figure the ledger cites (its ``source`` column) is listed and not
  "not rebuildable";
* every figure a published page (one in ``book/_toc.yml``) claims ("Fig. 7.12
  rebuilt" in its text, or a captioned ``hoverlib.ledger.plotting.thesis_figure``) is
  listed as rebuilt on that page, and a captioned one under the figure's own
  label;
* every figure the list says is rebuilt is claimed by the page it names.

Pages come and go as the chapters land: the checks read whatever ``book/``
holds.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from bad_input import Case, check, csv_copy

from hoverlib import ledger
from hoverlib.book import scope

REPO = Path(__file__).resolve().parents[2]
BOOK = REPO / "book"


@pytest.fixture(scope="module")
def table():
    return scope.load_scope()


def _toc_files() -> set[str]:
    return set(scope.toc_pages(BOOK))


def _resolve(item: str, listed: set[str]) -> str:
    """``Fig 7.7a`` names a part of ``Fig 7.7`` when only the whole figure is in the thesis's list."""
    if item in listed:
        return item
    if item[-1] in "abc" and item[:-1] in listed:
        return item[:-1]
    return item


def test_scope_lists_every_thesis_figure_and_table(table, thesis_text) -> None:
    expected = scope.thesis_items(thesis_text)
    listed = [i for i in table["item"] if not i.startswith("§")]  # statements of the text, not figures or tables
    missing = [i for i in expected if i not in listed]
    extra = [i for i in listed if i not in expected]
    assert not missing, f"data/scope.csv misses {missing}"
    assert not extra, f"data/scope.csv lists {extra}, which the thesis does not have"
    assert len(expected) == 91, f"the thesis has 83 figures and 8 tables; parsed {len(expected)}"


def test_captions_are_the_thesis_own(table, thesis_text) -> None:
    text = " ".join(thesis_text.split()).lower()
    bad = [(r.item, r.caption) for r in table.itertuples() if " ".join(r.caption.split()).lower() not in text]
    assert not bad, f"captions not found in the thesis text: {bad}"


def test_pages_and_anchors_exist(table) -> None:
    toc = _toc_files()
    labels = scope.page_labels(BOOK)
    problems = []
    for r in table.itertuples():
        if not r.page:
            continue
        if r.page not in toc:
            problems.append(f"{r.item}: page {r.page!r} is not in book/_toc.yml")
        elif not any((BOOK / f"{r.page}{ext}").exists() for ext in (".md", ".ipynb")):
            problems.append(f"{r.item}: page {r.page!r} has no book/{r.page}.md or .ipynb")
        if r.anchor and r.anchor not in labels.get(r.page, set()):
            problems.append(f"{r.item}: anchor {r.anchor!r} is not a label of {r.page}")
    assert not problems, "\n".join(problems)


def test_ledger_figures_are_listed(table) -> None:
    listed = set(table["item"])
    status = dict(zip(table["item"], table["status"], strict=True))
    problems = []
    for item, ids in scope.ledger_claims(ledger.load_ledger()).items():
        it = _resolve(item, listed)
        if it not in listed:
            problems.append(f"{item} (ledger rows {ids[:3]}) is not in data/scope.csv")
        elif status[it] == "not rebuildable":
            problems.append(f"{item} is cited by ledger rows {ids[:3]} but the scope list says 'not rebuildable'")
    assert not problems, "\n".join(problems)


def _published_claims() -> list[scope.Claim]:
    """Claims of the pages in the table of contents (a staging notebook outside it is not published)."""
    toc = _toc_files()
    return [c for c in scope.page_claims(BOOK) if c.page in toc]


def test_page_claims_match_the_list(table) -> None:
    listed = set(table["item"])
    rows = {r.item: r for r in table.itertuples()}
    claims = _published_claims()
    problems = []
    for c in claims:
        it = _resolve(c.item, listed)
        if it not in listed:
            problems.append(f"{c.page} claims {c.item}, which is not in data/scope.csv")
            continue
        r = rows[it]
        pages = {x.page for x in claims if _resolve(x.item, listed) == it}
        if r.status not in scope.REBUILT:
            problems.append(f"{c.page} rebuilds {c.item} but data/scope.csv says {r.status!r}")
        elif r.page not in pages:
            problems.append(f"{c.page} rebuilds {c.item} but data/scope.csv points at {r.page!r}")
        anchors = {x.anchor for x in claims if _resolve(x.item, listed) == it and x.how == "figure"}
        if anchors and r.anchor not in anchors:
            problems.append(
                f"{c.page} shows {c.item} as the captioned figure {sorted(anchors)}; "
                f"data/scope.csv anchor is {r.anchor!r}"
            )
    assert not problems, "\n".join(sorted(set(problems)))


def test_rebuilt_figures_are_claimed_by_their_page(table, capsys) -> None:
    claimed = {(c.page, c.item) for c in _published_claims()}
    claimed |= {(p, re.sub(r"[abc]$", "", i)) for p, i in claimed}
    figs = table[table["item"].str.startswith("Fig") & table["status"].isin(scope.REBUILT)]
    unclaimed = [f"{r.item} on {r.page}" for r in figs.itertuples() if (r.page, r.item) not in claimed]
    assert not unclaimed, f"data/scope.csv says these are rebuilt, but their pages do not show them: {unclaimed}"
    no_anchor = figs[figs["anchor"] == ""]
    with capsys.disabled():
        print(
            f"\nscope: {len(figs)} rebuilt figures, {len(no_anchor)} still without a captioned-figure anchor "
            f"(pages to convert to hoverlib.ledger.plotting.thesis_figure: {sorted(set(no_anchor['page']))})"
        )


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "scope.normalise_item.nonsense", lambda p: scope.normalise_item("Eq 7.1"), r"'Eq 7.1' is not a figure or table"
    ),
    Case("scope.item_label.unnormalised", lambda p: scope.item_label("fig 7.12"), r"not a normalised item"),
    Case(
        "scope.load_scope.duplicate",
        lambda p: scope.load_scope(csv_copy(p, "scope.csv", lambda L: L + [L[1]])),
        r"Fig 1.1 is listed twice",
    ),
    Case(
        "scope.load_scope.status",
        lambda p: scope.load_scope(csv_copy(p, "scope.csv", lambda L: [L[0], L[1].replace("not rebuildable", "lost")])),
        r"column status: 'lost' is not one of",
    ),
    Case("scope.thesis_items.no_list", lambda p: scope.thesis_items("no list here"), r"no 'LIST OF FIGURES'"),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
