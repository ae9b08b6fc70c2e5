"""The replication across pages: every ledger row rebuilt by its page and judged, the scorecard and its counts.

``data/thesis_values.csv`` lists one row per thesis number (see
:mod:`hoverlib.ledger.rows` for its columns, evidence classes and statuses).
Each page's chapter module of :mod:`hoverlib.chapters` registers the functions
that rebuild its rows (:class:`hoverlib.ledger.Chapter`). This module loads a
row's chapter by the row's id prefix (``ch5.…`` -> :mod:`hoverlib.chapters.ch5`,
imported on first use, so a few rows need only their own pages), rebuilds the
rows from each page's default inputs and judges them (:func:`check_all`,
:func:`scorecard`), and counts them per evidence class and status
(:func:`summary`), which the scorecard page, ``make scorecard`` and the landing
page all call.

Run ``python -m hoverlib.replication`` for the scorecard; it exits non-zero
when a row fails its status, or when a row has no rebuild function.
"""

from __future__ import annotations

import importlib
import math
import pkgutil
import sys
from collections.abc import Iterable

import pandas as pd

from hoverlib.ledger import EVIDENCE, STATUSES, Chapter, Check, chapter, independent, load_ledger, record, registry
from hoverlib.ledger.report import format_card

__all__ = [
    "page_of",
    "load_chapters",
    "registered_ids",
    "rebuild",
    "check_all",
    "scorecard",
    "compare",
    "summary",
    "slips",
    "by_chapter",
    "by_chapter_groups",
    "main",
]


def page_of(row_id: str) -> Chapter:
    """The page that rebuilds ledger row ``row_id``: its chapter module is imported (once) for the id's prefix.

    Raises
    ------
    KeyError
        If no chapter module of :mod:`hoverlib.chapters` holds the id's prefix.
    """
    prefix = row_id.split(".", 1)[0]
    try:
        importlib.import_module(f"hoverlib.chapters.{prefix}")
    except ModuleNotFoundError:
        raise KeyError(f"ledger row {row_id!r}: no chapter module hoverlib.chapters.{prefix} for its prefix") from None
    return chapter(prefix)


def load_chapters() -> None:
    """Import every chapter module of :mod:`hoverlib.chapters`, so that all their rows are registered."""
    from hoverlib import chapters as pkg

    for mod in pkgutil.iter_modules(pkg.__path__):
        importlib.import_module(f"{pkg.__name__}.{mod.name}")


def registered_ids() -> list[str]:
    """Every ledger id that has a rebuild function (every chapter loaded)."""
    load_chapters()
    return registry.registered_ids()


def rebuild(row_id: str) -> float:
    """The rebuilt value of ledger row ``row_id`` from its page's default inputs."""
    try:
        page = page_of(row_id)
    except KeyError:
        raise KeyError(f"ledger row {row_id!r} has no rebuild function: no page holds its prefix") from None
    return page.rebuild(row_id)


def _judge(table: pd.DataFrame) -> tuple[pd.DataFrame, list[str]]:
    """Rebuild and judge the rows of ``table`` (in its order), each by its own page from its default inputs."""
    groups: dict[str, list[str]] = {}
    for rid in table["id"]:
        groups.setdefault(rid.split(".", 1)[0], []).append(rid)
    cards, failures = [], []
    for prefix, ids in groups.items():
        try:
            card, fails = page_of(ids[0]).card(ids, table=table)
        except KeyError:  # no page holds the prefix: every row fails
            rows = table[table["id"].isin(ids)]
            nan = math.nan
            card = pd.DataFrame.from_records(
                [record(r, Check(r["id"], nan, nan, nan, nan, False, False, "")) for _, r in rows.iterrows()]
            )
            fails = [f"ledger row {rid}: no rebuild function registered (no page has prefix {prefix!r})" for rid in ids]
        cards.append(card)
        failures += fails
    card = pd.concat(cards, ignore_index=True).set_index("id", drop=False).loc[list(table["id"])]
    return card.reset_index(drop=True), failures


def check_all(ledger: pd.DataFrame | None = None) -> tuple[pd.DataFrame, list[str]]:
    """Rebuild every ledger row (or each row of ``ledger``); return the scorecard and the list of failure messages.

    A row without a rebuild function, and a rebuild function without a row,
    are failures too.
    """
    table = load_ledger() if ledger is None else ledger
    load_chapters()
    card, failures = _judge(table)
    for rid in sorted(set(registry.registered_ids()) - set(table["id"])):
        failures.append(f"rebuild function registered for {rid!r}, which is not in the ledger")
    return card, failures


def scorecard(ids: Iterable[str] | None = None) -> pd.DataFrame:
    """The scorecard of the whole ledger (or of ``ids``, loading only their pages), one row per ledger row."""
    table = load_ledger()
    if ids is None:
        return check_all(table)[0]
    ids = list(ids)
    unknown = sorted(set(ids) - set(table["id"]))
    if unknown:
        raise KeyError(f"not in the ledger: {unknown}")
    return _judge(table.set_index("id").loc[ids].reset_index())[0]


def compare(ids: Iterable[str], *, extra_digits: int = 1) -> pd.DataFrame:
    """Thesis-vs-rebuilt table of ledger rows ``ids`` of any pages (a page's own rows: its ``compare``)."""
    return format_card(scorecard(ids), extra_digits=extra_digits)


def summary(card: pd.DataFrame | None = None) -> pd.DataFrame:
    """Counts of ledger rows per evidence class (rows) and status (columns), with totals.

    Parameters
    ----------
    card : DataFrame, optional
        A scorecard or the ledger itself (anything with ``evidence`` and
        ``status`` columns); by default the ledger is loaded. Counting needs no
        rebuild, so this is cheap.

    Returns
    -------
    DataFrame
        Index: the evidence classes of :data:`hoverlib.ledger.EVIDENCE` then ``"all"``;
        columns: the statuses of :data:`hoverlib.ledger.STATUSES` then ``"all"``. Every
        class and status appears, with 0 where no row has it.
    """
    card = load_ledger() if card is None else card
    missing = [c for c in ("evidence", "status") if c not in card.columns]
    if missing:
        raise ValueError(
            f"summary() needs the columns ['evidence', 'status'] of a scorecard or the ledger; missing {missing}"
        )
    counts = pd.crosstab(card["evidence"], card["status"])
    counts = counts.reindex(index=list(EVIDENCE), columns=list(STATUSES), fill_value=0)
    counts["all"] = counts.sum(axis=1)
    counts.loc["all"] = counts.sum(axis=0)
    counts.index.name = "evidence"
    counts.columns.name = "status"
    return counts.astype(int)


def slips(table: pd.DataFrame | None = None) -> tuple[int, int]:
    """``(independent slips, misprint rows)`` of the ledger: each misprint counted once through ``follows_from``."""
    table = load_ledger() if table is None else table
    rows = table[table["status"] == "misprint"]
    return independent(rows, table), len(rows)


def by_chapter(rows: pd.DataFrame | None = None) -> pd.DataFrame:
    """The ledger's rows by chapter (the book's order, then "all") and status (the vocabulary's order, then "all")."""
    led = load_ledger() if rows is None else rows
    chapters = sorted(led["chapter"].astype(str).unique(),
                      key=lambda c: (not c.isdigit(), int(c) if c.isdigit() else 0, c))  # fmt: skip
    xt = pd.crosstab(pd.Categorical(led["chapter"].astype(str), chapters, ordered=True), led["status"],
                     margins=True, margins_name="all")  # fmt: skip
    cols = [c for c in STATUSES if c in xt.columns] + ["all"]
    return xt[cols].rename_axis(index="chapter", columns="status")


#: the column groups of :func:`by_chapter_groups`: checks that hold (and too coarse), then the rest and the total
_GROUPS = (
    ("reproduced", "recovered (surrogate)", "explained (working precision)", "restated input", "too coarse to check"),
    ("not identifiable", "misprint", "ambiguous", "not reproduced", "rebuilt only", "all"),
)


def by_chapter_groups(rows: pd.DataFrame | None = None) -> list[pd.DataFrame]:
    """:func:`by_chapter` in two tables of columns that fit the text column (the chapters repeated in each)."""
    xt = by_chapter(rows)
    return [xt[[c for c in group if c in xt.columns]] for group in _GROUPS]


def main(argv: list[str] | None = None) -> int:
    """Print the scorecard; return 1 when any row fails (see the module docstring)."""
    card, failures = check_all()
    with pd.option_context("display.max_rows", None, "display.width", 200):
        cols = ["id", "thesis", "rebuilt", "error", "tolerance", "tol_kind", "evidence", "status", "ok"]
        print(card[cols].to_string(index=False, float_format=lambda x: f"{x:.4g}"))
        print("\nrows per evidence class and status:")
        print(summary(card).to_string())
        n, m = slips()
        print(f"\nthe misprints: {n} independent slips in {m} rows")
    if failures:
        print(f"\n{len(failures)} failure(s):", file=sys.stderr)
        for f in failures:
            print("  " + f, file=sys.stderr)
        return 1
    print(f"\nall {len(card)} ledger rows pass their status")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
