"""The scope list: every figure and table of the thesis, and what the book does with it.

Like the scope statement of a ReScience replication, ``data/scope.csv`` lists
every figure (Figs 1.1-9.6) and every table (Tables 5.1-9.2, A and B) of the
thesis, one row each, with its status and the page (and anchor) that rebuilds
it. The book's *Scope* page is generated from this file (the ``scope-table``
directive of ``book/_ext/hoverbook.py``), and ``tests/test_scope.py`` checks it
against the thesis's own list of figures, the ledger and the pages.

Columns
-------
``item``
    ``Fig 5.3a``, ``Table 8.2``, ``Table A`` (the thesis's numbering).
``chapter``
    ``1`` .. ``9``, or ``A`` / ``B`` for the appendix tables.
``caption``
    the thesis's own caption (its List of Figures, or the table title).
``status``
    one of :data:`STATUSES`.
``page``
    the book page (Sphinx docname, e.g. ``ch05_static_measurements``) that
    rebuilds the item, or will rebuild it (``planned``); empty for ``not
    rebuildable`` rows.
``anchor``
    the label of the figure on that page (``fig-5-1``, as
    :func:`hoverlib.ledger.plotting.thesis_figure` names it); empty while the page has
    no captioned figure for it.
``note``
    why an item cannot be rebuilt, or what a planned rebuild will use.

Statuses
--------
``rebuilt from thesis data``
    drawn from the thesis's printed tables, equations and stated results.
``rebuilt from a surrogate experiment``
    drawn from a simulated experiment (the thesis's own model plus seeded
    noise): shows identifiability, never measured data.
``redrawn diagram``
    a block diagram or sketch redrawn from the text.
``not rebuildable``
    a photograph, an engineering drawing, or a curve whose data the thesis
    does not give; ``note`` says which.
``planned``
    rebuildable, its page not yet written; ``note`` says from what.
"""

from __future__ import annotations

import csv
import json
import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from hoverlib.tables import data_file

__all__ = [
    "SCOPE_FILE",
    "STATUSES",
    "REBUILT",
    "ITEM_RE",
    "normalise_item",
    "item_label",
    "load_scope",
    "thesis_items",
    "Claim",
    "page_claims",
    "ledger_claims",
    "page_labels",
    "toc_pages",
]

SCOPE_FILE = "scope.csv"
"""The scope list among the shipped tables, ``data/scope.csv``."""

STATUSES = (
    "rebuilt from thesis data",
    "rebuilt from a surrogate experiment",
    "redrawn diagram",
    "not rebuildable",
    "planned",
)
"""The closed vocabulary of the scope list (see the module docstring)."""

REBUILT = STATUSES[:3]
"""The statuses that say a page shows the item."""

COLUMNS = ["item", "chapter", "caption", "status", "page", "anchor", "note"]

ITEM_RE = re.compile(r"^(Fig|Table) (\d+\.\d+[a-e]?|[AB])$|^§\d+(\.\d+)+$")
"""A normalised item: ``Fig 5.3a``, ``Table 8.1``, ``Table A``; or a section ``§6.1.2`` for a statement of the
text that rests on data the thesis does not print (its caption quotes the statement)."""

_MENTION = re.compile(r"\b(Figs?|Fig\.|Figure|Tables?|TABLE)\.? ?(\d+\.\d+[a-e]?|[AB]\b)", re.I)
_REBUILT_MENTION = re.compile(r"\bFig(?:ure)?\.? ?(\d+\.\d+[a-e]?) (?:rebuilt|redrawn)\b")
_FIGURE_DIRECTIVE = re.compile(r"```\{hoverlib-figure\}(.*?)```", re.S)
_OPTION = re.compile(r"^:(\w+):\s*(.*)$", re.M)


def normalise_item(text: str) -> str:
    """``"Fig.5.3a"``, ``"Figure 5.3a"``, ``"TABLE A"`` -> ``"Fig 5.3a"``, ``"Table A"``.

    Raises
    ------
    ValueError
        if ``text`` names no figure or table.
    """
    m = _MENTION.fullmatch(text.strip())
    if not m:
        raise ValueError(f"{text!r} is not a figure or table of the thesis (e.g. 'Fig 5.3a', 'Table A')")
    kind = "Table" if m.group(1).lower().startswith("tab") else "Fig"
    return f"{kind} {m.group(2)}"


def item_label(item: str) -> str:
    """The anchor a page gives the rebuilt item: ``"Fig 5.3a"`` -> ``"fig-5-3a"``."""
    if not ITEM_RE.match(item):
        raise ValueError(f"{item!r} is not a normalised item (e.g. 'Fig 5.3a', 'Table A')")
    return item.lower().replace(" ", "-").replace(".", "-")


def load_scope(path: str | Path | None = None) -> pd.DataFrame:
    """Load and validate the scope list.

    Raises
    ------
    ValueError
        naming the file, line and column: a missing column, a malformed or
        duplicate item, an unknown status, a rebuilt or planned row without a
        page, an anchor without a page, a ``not rebuildable`` or ``planned``
        row without a note.
    """
    path = data_file(SCOPE_FILE) if path is None else Path(path)
    with path.open(newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
        header = list(rows[0].keys()) if rows else []
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise ValueError(f"{path.name} line 1: missing column(s) {missing}")
    seen: dict[str, int] = {}
    for i, row in enumerate(rows):
        where = f"{path.name} line {i + 2}"
        item = (row["item"] or "").strip()
        if not ITEM_RE.match(item):
            raise ValueError(
                f"{where}, column item: {item!r} is not like 'Fig 5.3a', 'Table 8.1', 'Table A' or '§6.1.2'"
            )
        if item in seen:
            raise ValueError(f"{where}, column item: {item} is listed twice (first on line {seen[item]})")
        seen[item] = i + 2
        status = row["status"]
        if status not in STATUSES:
            raise ValueError(f"{where} ({item}), column status: {status!r} is not one of {STATUSES}")
        if not row["caption"].strip():
            raise ValueError(f"{where} ({item}), column caption: empty")
        if status != "not rebuildable" and not row["page"].strip():
            raise ValueError(f"{where} ({item}), column page: a {status!r} row names its page")
        if row["anchor"].strip() and not row["page"].strip():
            raise ValueError(f"{where} ({item}), column anchor: an anchor needs a page")
        if status in ("not rebuildable", "planned") and not row["note"].strip():
            raise ValueError(f"{where} ({item}), column note: a {status!r} row says why (or from what)")
    df = pd.DataFrame(rows, columns=COLUMNS).fillna("")
    return df


def thesis_items(text: str) -> list[str]:
    """Every figure of the thesis's List of Figures and every table it prints, in order.

    Parses the "LIST OF FIGURES" of the thesis text (the entries ``- 1.1 ...``,
    and the unbulleted ``9.5 ...`` lines) and the table titles (``Table 5.1
    ...``, ``TABLE A ...``).
    """
    start = text.find("LIST OF FIGURES")
    end = text.find("NOTATION", start)
    if start < 0 or end < 0:
        raise ValueError("the thesis text has no 'LIST OF FIGURES' ... 'NOTATION' section")
    figs = re.findall(r"^(?:- )?(\d+\.\d+[ab]?) [A-Z]", text[start:end], re.M)
    tables = re.findall(r"^(?:Table|TABLE) (\d+\.\d+|[AB]) [A-Z]", text, re.M)
    out: list[str] = []
    for f in figs:
        if f"Fig {f}" not in out:
            out.append(f"Fig {f}")
    for t in tables:
        if f"Table {t}" not in out:
            out.append(f"Table {t}")
    return out


@dataclass(frozen=True)
class Claim:
    """A page's claim to rebuild an item: where, which item, under which anchor (or none), and how."""

    page: str
    item: str
    anchor: str
    how: str  # "figure" (a captioned hoverlib-figure output) or "text" (a 'Fig X rebuilt' phrase)


def _notebook_texts(path: Path) -> Iterable[tuple[str, str]]:
    nb = json.loads(path.read_text(encoding="utf-8"))
    for cell in nb.get("cells", []):
        yield "source", "".join(cell.get("source", ""))
        for out in cell.get("outputs", []):
            data = out.get("data", {})
            md = data.get("text/markdown")
            if md is not None:
                yield "markdown", "".join(md) if isinstance(md, list) else md


def page_claims(book: str | Path) -> list[Claim]:
    """What every page of ``book`` claims to rebuild.

    A captioned figure (a ``hoverlib-figure`` output with an ``:item:``, as
    :func:`hoverlib.ledger.plotting.thesis_figure` writes it) claims its item under its
    ``:name:``; a phrase "Fig. 7.12 rebuilt" or "Fig 2.3 redrawn" anywhere in a
    page's text or code claims the item without an anchor.
    """
    book = Path(book)
    claims: set[Claim] = set()
    for path in sorted(book.glob("*.ipynb")) + sorted(book.glob("*.md")):
        page = path.stem
        texts = _notebook_texts(path) if path.suffix == ".ipynb" else [("source", path.read_text(encoding="utf-8"))]
        for kind, text in texts:
            for block in _FIGURE_DIRECTIVE.findall(text):
                opts = dict(_OPTION.findall(block))
                if "item" in opts:
                    claims.add(Claim(page, normalise_item(opts["item"]), opts.get("name", ""), "figure"))
            if kind == "source":
                for num in _REBUILT_MENTION.findall(text):
                    claims.add(Claim(page, f"Fig {num}", "", "text"))
    return sorted(claims, key=lambda c: (c.page, c.item, c.anchor, c.how))


def ledger_claims(ledger: pd.DataFrame) -> dict[str, list[str]]:
    """Items named in the ledger's ``source`` column: item -> ledger ids.

    ``"Figs 5.5-5.7"`` names Figs 5.5, 5.6 and 5.7; ``"Figs 5.3a/b"`` both halves.
    """
    out: dict[str, list[str]] = {}
    for rid, src in zip(ledger["id"], ledger["source"], strict=True):
        for item in _items_in(src):
            out.setdefault(item, []).append(rid)
    return out


def _items_in(text: str) -> list[str]:
    items = []
    for m in re.finditer(r"\b(Figs?|Tables?)\.? ?(\d+)\.(\d+)([ab]?)(?:(/|[-–])(\d+\.)?(\d+|[ab]))?", text):
        kind = "Table" if m.group(1).lower().startswith("tab") else "Fig"
        ch, n, sub = m.group(2), int(m.group(3)), m.group(4)
        items.append(f"{kind} {ch}.{n}{sub}")
        if m.group(5) == "/" and m.group(7) in ("a", "b"):
            items.append(f"{kind} {ch}.{n}{m.group(7)}")
        elif m.group(5) and m.group(7) and m.group(7).isdigit():
            items.extend(f"{kind} {ch}.{k}" for k in range(n + 1, int(m.group(7)) + 1))
    for m in re.finditer(r"\bTable ([AB])\b", text):
        items.append(f"Table {m.group(1)}")
    return items


_MYST_TARGET = re.compile(r"^\(([\w\-.:]+)\)=\s*$", re.M)
_NAME_OPTION = re.compile(r"^:name:\s*(\S+)\s*$", re.M)


def page_labels(book: str | Path) -> dict[str, set[str]]:
    """The explicit labels each page defines: MyST targets ``(label)=``, ``:name:`` options.

    Includes the names of captioned figures in stored notebook outputs.
    """
    book = Path(book)
    labels: dict[str, set[str]] = {}
    for path in sorted(book.glob("*.ipynb")) + sorted(book.glob("*.md")):
        texts = [t for _, t in _notebook_texts(path)] if path.suffix == ".ipynb" else [path.read_text(encoding="utf-8")]
        found: set[str] = set()
        for text in texts:
            found.update(_MYST_TARGET.findall(text))
            found.update(_NAME_OPTION.findall(text))
        labels[path.stem] = found
    return labels


def toc_pages(book: str | Path) -> list[str]:
    """The pages of ``book/_toc.yml`` in its order, the root first (file stems, no suffix)."""
    import yaml

    toc = yaml.safe_load((Path(book) / "_toc.yml").read_text(encoding="utf-8"))
    pages = [str(toc["root"])]

    def walk(node: object) -> None:
        if isinstance(node, dict):
            if "file" in node:
                pages.append(str(node["file"]))
            for v in node.values():
                walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)

    walk(toc)
    return pages
