"""The errata pages speak the ledger's one vocabulary, and every ledger errata pointer resolves."""

from __future__ import annotations

import re
from pathlib import Path

from hoverlib import ledger

BOOK = Path(__file__).resolve().parents[2] / "book"
PAGES = [BOOK / "errata.md", *sorted((BOOK / "errata").glob("*.md"))]
STATUS_RE = "|".join(re.escape(s) for s in ledger.STATUSES)


def _headings() -> list[tuple[str, str]]:
    out = []
    for p in PAGES:
        for line in p.read_text(encoding="utf-8").splitlines():
            if line.startswith("### "):
                out.append((p.name, line[4:].strip()))
    return out


def test_every_errata_entry_ends_with_a_status_of_the_vocabulary() -> None:
    bad = [
        (page, h)
        for page, h in _headings()
        if not h.startswith("Pending") and not re.search(rf"— ({STATUS_RE})(\b|$)", h)
    ]
    assert not bad, f"errata headings without a status of {ledger.STATUSES}: {bad}"


def test_retired_words_are_not_statuses() -> None:
    for page, h in _headings():
        assert not re.search(r"— (inconsistent|typographical)", h), f"{page}: retired status word in {h!r}"


def test_every_ledger_errata_pointer_is_a_label() -> None:
    labels = set()
    for p in PAGES:
        labels |= set(re.findall(r"^\(([A-Za-z0-9_.:-]+)\)=\s*$", p.read_text(encoding="utf-8"), flags=re.M))
    led = ledger.load_ledger()
    missing = sorted({e for e in led["errata"] if e and e not in labels})
    assert not missing, f"ledger errata pointers with no (label)= in book/errata*: {missing}"


def test_every_fragment_is_included() -> None:
    page = (BOOK / "errata.md").read_text(encoding="utf-8")
    for p in sorted((BOOK / "errata").glob("*.md")):
        assert f"errata/{p.name}" in page, f"book/errata/{p.name} is not included in book/errata.md"


def test_book_sources_hold_no_control_characters() -> None:
    """A backslash escape lost in a Python string (``"\\approx"`` read as BEL + ``pprox``) breaks MathJax."""
    bad = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f]")
    sources = [*BOOK.glob("*.md"), *BOOK.glob("*.ipynb"), *(BOOK / "errata").glob("*.md")]
    found = [
        f"{p.name}:{n}"
        for p in sources
        for n, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1)
        if bad.search(line)
    ]
    assert not found, f"control characters (a lost backslash escape?) in {found}"
