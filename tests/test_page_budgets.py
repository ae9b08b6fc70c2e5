"""Each chapter and appendix page tells its story in a reader's budget of words.

Counted: the words of markdown cells and of text outputs (``text/markdown``,
``text/plain`` and ``text/html`` with its tags stripped), up to a heading named
"Method" (detail a reader may skip lives there or on a companion page).
Mathematics (``$...$``, ``$$...$$``, ``\\begin...\\end``) and code (fenced blocks
and inline code) do not count. A page's markdown stays at or under
:data:`MARKDOWN_WORDS`, markdown with outputs at or under :data:`ALL_WORDS`.
"""

from __future__ import annotations

import html
import re
from pathlib import Path

import nbformat
import pytest

BOOK = Path(__file__).resolve().parents[1] / "book"
MARKDOWN_WORDS = 4000
ALL_WORDS = 6000
PAGES = sorted(p for p in BOOK.glob("*.ipynb") if re.match(r"(ch\d\d|app[A-Z])_", p.name))

_FENCE = re.compile(r"^(```|~~~).*?^\1", re.S | re.M)
_MATH = re.compile(r"\$\$.*?\$\$|\\begin\{(\w+\*?)\}.*?\\end\{\1\}|(?<!\\)\$[^$\n]+?(?<!\\)\$", re.S)
_INLINE_CODE = re.compile(r"`[^`\n]*`")
_TAG = re.compile(r"<(script|style)\b.*?</\1>|<[^>]+>", re.S | re.I)
_WORD = re.compile(r"[^\s]*[A-Za-z0-9][^\s]*")
_METHOD = re.compile(r"^#{1,6}\s+(?:\d[\d.]*\s+)?Method\b", re.M)


def words(text: str) -> int:
    """Words of prose in ``text``: mathematics, code blocks, inline code and HTML tags left out."""
    for pattern in (_FENCE, _MATH, _INLINE_CODE):
        text = pattern.sub(" ", text)
    return len(_WORD.findall(html.unescape(_TAG.sub(" ", text))))


def _output_text(out: dict) -> str:
    if out.get("output_type") == "stream":
        return "".join(out.get("text", ""))
    data = out.get("data", {})
    for mime in ("text/markdown", "text/html", "text/plain"):
        if mime in data:
            value = data[mime]
            return "".join(value) if isinstance(value, list) else value
    return ""


def count(path: Path) -> tuple[int, int]:
    """``(markdown words, markdown and output words)`` of a page, up to its "Method" heading."""
    nb = nbformat.read(path, as_version=4)
    md = out = 0
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            m = _METHOD.search(cell.source)
            md += words(cell.source[: m.start()] if m else cell.source)
            if m:
                break
        elif cell.cell_type == "code":
            out += sum(words(_output_text(o)) for o in cell.get("outputs", []))
    return md, md + out


def test_the_counter_leaves_out_mathematics_and_code() -> None:
    text = "Two words $x = y + z$ then $$\\frac{a}{b}$$ and `code here`\n```python\nx = 1\n```\n<b>bold</b>"
    assert words(text) == 5  # Two words then and bold


@pytest.mark.parametrize("page", PAGES, ids=[p.stem for p in PAGES])
def test_the_page_keeps_its_word_budget(page: Path) -> None:
    md, total = count(page)
    assert md <= MARKDOWN_WORDS, f"{page.name}: {md} words of markdown before 'Method' (budget {MARKDOWN_WORDS})"
    assert total <= ALL_WORDS, f"{page.name}: {total} words of markdown and outputs (budget {ALL_WORDS})"
