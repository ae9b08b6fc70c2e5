"""Every chapter and appendix page follows the page pattern (CONTRIBUTING.md, "The page pattern").

The page opens with the thesis's claims and their verdicts and a key-results box,
tells the chapter in the thesis's order, closes with what it means for a
heave-control design, and keeps method detail under a "Method" heading at the
end. The claims are data of the page's chapter module (``CLAIMS``, ``KEY_ROWS``),
so their verdicts are read from the ledger; here their links are checked
against the errata and the page.
"""

from __future__ import annotations

import importlib
import re

import nbformat
import pytest

from hoverlib.book.whatif import book_dir, chapter_notebooks
from hoverlib.ledger import page_prefix
from hoverlib.ledger.claims import Claim

BOOK = book_dir()
PAGES = chapter_notebooks()
DESIGN = "What this means for a heave-control design"
_HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*$", re.M)
_LABEL = re.compile(r"^\(([^()\s]+)\)=\s*$", re.M)
#: a code cell that only sets up (imports, notebook configuration): hidden from the reader
_SETUP = re.compile(r"^\s*(?:#.*|import\s.*|from\s+\S+\s+import\s.*|%\w.*|plt\.rcParams.*|)$")
_HIDDEN = {"hide-input", "remove-input", "hide-cell", "remove-cell"}


def _module(stem: str):
    if stem.startswith("ch10"):
        return importlib.import_module("hoverlib.book.conclusions")
    return importlib.import_module(f"hoverlib.chapters.{page_prefix(stem)}")


def _cells(stem: str) -> list:
    return nbformat.read(BOOK / f"{stem}.ipynb", as_version=4).cells


def _errata_labels() -> set[str]:
    return {m for f in (BOOK / "errata").glob("*.md") for m in _LABEL.findall(f.read_text(encoding="utf-8"))}


def _headings(cells: list) -> list[tuple[int, int, str]]:
    """``[(cell index, level, text)]`` of the page's markdown headings."""
    return [
        (i, len(m[1]), m[2])
        for i, c in enumerate(cells)
        if c.cell_type == "markdown"
        for m in _HEADING.finditer(c.source)
    ]


@pytest.mark.parametrize("stem", PAGES)
def test_the_page_opens_with_claims_and_key_results_and_closes_with_the_design(stem: str) -> None:
    cells = _cells(stem)
    heads = _headings(cells)
    h2 = [(i, t) for i, lv, t in heads if lv == 2]
    assert h2, f"{stem}: no sections"
    assert h2[0][1] == "Claims and verdicts", f"{stem}: the first section is {h2[0][1]!r}, not 'Claims and verdicts'"
    start, end = h2[0][0], h2[1][0] if len(h2) > 1 else len(cells)
    opening = [c.source for c in cells[start:end] if c.cell_type == "code"]
    assert any(".claims(" in s for s in opening), f"{stem}: 'Claims and verdicts' shows no claims table (.claims(...))"
    assert any(".key_results(" in s for s in opening), f"{stem}: the opening shows no key-results box"
    names = [t for _, t in h2]
    assert DESIGN in names, f"{stem}: no section {DESIGN!r}"
    after = names[names.index(DESIGN) + 1 :]
    assert all(t.startswith("Method") for t in after), f"{stem}: after the design section only 'Method': {after}"


@pytest.mark.parametrize("stem", PAGES)
def test_the_claims_are_the_modules_and_their_links_resolve(stem: str) -> None:
    mod = _module(stem)
    claims = getattr(mod, "CLAIMS", None)
    assert claims, f"{mod.__name__} declares no CLAIMS (a tuple of hoverlib.ledger.claims.Claim)"
    assert all(isinstance(c, Claim) for c in claims)
    page_labels = {m for c in _cells(stem) if c.cell_type == "markdown" for m in _LABEL.findall(c.source)}
    errata = _errata_labels()
    for c in claims:
        assert c.errata is None or c.errata in errata, f"{stem}: claim {c.claim!r} names no errata entry {c.errata!r}"
        assert c.section is None or c.section in page_labels, (
            f"{stem}: claim {c.claim!r}: no label ({c.section})= on the page"
        )
    key = getattr(mod, "KEY_ROWS", None)
    assert key is not None, f"{mod.__name__} declares no KEY_ROWS (the key-results box's ledger ids)"
    if hasattr(mod, "LEDGER"):
        foreign = [r for r in [*key, *(r for c in claims for r in c.rows)] if r not in mod.LEDGER.ids()]
        assert not foreign, f"{stem}: ids not in the page's ledger rows: {foreign}"


@pytest.mark.parametrize("stem", PAGES)
def test_setup_cells_are_hidden_and_no_output_is_a_bare_dict(stem: str) -> None:
    for i, c in enumerate(_cells(stem)):
        if c.cell_type != "code":
            continue
        tags = set(c.get("metadata", {}).get("tags", []))
        lines = c.source.splitlines()
        if lines and "parameters" not in tags and all(_SETUP.match(line) for line in lines):
            assert tags & _HIDDEN, f"{stem} cell {i}: a setup cell (imports, configuration) is shown: tag it hide-input"
        for out in c.get("outputs", []):
            data = out.get("data", {})
            text = "".join(data.get("text/plain", ""))
            if "text/html" not in data and re.fullmatch(r"\{.*\}", text.strip(), re.S):
                raise AssertionError(f"{stem} cell {i}: a dict as output ({text[:40]!r}): show a table or a sentence")
