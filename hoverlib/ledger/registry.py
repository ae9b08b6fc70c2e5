"""The registry of rebuild functions: each page's ledger rows and the functions that rebuild them from its inputs.

A page's chapter module declares one :class:`Chapter` for its id prefix and
inputs class, and registers the function of each of its rows with
:meth:`Chapter.rebuilds` (a decorator) or :meth:`Chapter.register`. A rebuild
function takes the page's inputs (:class:`hoverlib.thesis.parameters.Inputs`)
and returns a float in the row's unit; the page, the ledger test, the scorecard
and a what-if run call the same function, each with its own inputs.

Which rows belong to a page is one rule, :func:`page_prefix` and
:meth:`Chapter.ids`: a page's rows are the ledger rows whose id starts with its
prefix (``ch05_static_measurements`` -> ``ch5.``, ``appA_...`` -> ``appA.``),
and only that page's chapter module may register them.
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Callable, Iterable
from typing import Any

import pandas as pd

from hoverlib.ledger.claims import Claim, ClaimsTable, KeyResults, claims_table, key_results, rows_of
from hoverlib.ledger.report import format_card
from hoverlib.ledger.rows import Check, check_row, load_ledger, record

__all__ = ["Chapter", "chapter", "chapters", "page_prefix", "page_rows", "registered_ids"]

Rebuild = Callable[[Any], float]

_CHAPTERS: dict[str, Chapter] = {}
_PAGE = re.compile(r"^(?:ch(?P<ch>\d+)|app(?P<app>[A-Z]))_\w+$")


def page_prefix(notebook: str) -> str:
    """The ledger-id prefix of a page: ``ch05_static_measurements`` -> ``"ch5"``, ``appD_time_domain`` -> ``"appD"``.

    Raises
    ------
    ValueError
        If ``notebook`` is not a chapter (``chNN_...``) or appendix (``appX_...``) notebook stem.
    """
    m = _PAGE.match(notebook)
    if not m:
        raise ValueError(f"{notebook!r} is not a chapter (chNN_...) or appendix (appX_...) notebook stem")
    return f"ch{int(m['ch'])}" if m["ch"] else f"app{m['app']}"


@functools.cache
def _ledger() -> pd.DataFrame:
    return load_ledger()


def page_rows(prefix: str, table: pd.DataFrame | None = None) -> list[str]:
    """The ledger rows of the page with id prefix ``prefix``, in ledger order (of ``table``, default the ledger).

    The one rule for which rows belong to a page: the part of the id before its
    first dot is the page's prefix (``ch5.t5_1.Q.h+7.a0`` is Chapter 5's).
    """
    ids = (_ledger() if table is None else table)["id"]
    return [rid for rid in ids if rid.split(".", 1)[0] == prefix]


class Chapter:
    """The ledger rows of one page: their rebuild functions, and the inputs they are rebuilt from.

    Parameters
    ----------
    prefix : str
        The page's id prefix (``"ch5"``): only ids ``prefix.*`` may be registered here.
    inputs : type
        The page's :class:`hoverlib.thesis.parameters.Inputs` subclass; a row
        rebuilt without inputs gets ``inputs.build()`` (every parameter at its default).

    Raises
    ------
    ValueError
        If another :class:`Chapter` already holds ``prefix``.
    """

    def __init__(self, prefix: str, inputs: type) -> None:
        if prefix in _CHAPTERS:
            raise ValueError(f"ledger prefix {prefix!r} is already held by {_CHAPTERS[prefix].inputs.__module__}")
        self.prefix = prefix
        self.inputs = inputs
        self._rows: dict[str, Rebuild] = {}
        self._working: dict[str, Rebuild] = {}
        _CHAPTERS[prefix] = self

    def __repr__(self) -> str:
        return f"Chapter({self.prefix!r}, {len(self._rows)} rows)"

    def register(self, row_id: str, func: Rebuild) -> None:
        """Register ``func`` (the page's inputs -> a float in the row's unit) for ``row_id``.

        Raises
        ------
        ValueError
            If ``row_id`` is not this page's (its prefix differs), or already has another function.
        """
        if not row_id.startswith(self.prefix + "."):
            raise ValueError(f"ledger id {row_id!r} does not belong to page prefix {self.prefix!r}")
        if row_id in self._rows and self._rows[row_id] is not func:
            raise ValueError(f"ledger id {row_id!r} already has a rebuild function")
        self._rows[row_id] = func

    def rebuilds(self, *row_ids: str) -> Callable[[Rebuild], Rebuild]:
        """Decorator: register the decorated function of the page's inputs for each of ``row_ids``."""

        def deco(func: Rebuild) -> Rebuild:
            for rid in row_ids:
                self.register(rid, func)
            return func

        return deco

    def working(self, *row_ids: str) -> Callable[[Rebuild], Rebuild]:
        """Decorator: register the decorated function as the working-precision value of ``row_ids``.

        The value the row's arithmetic gives at the thesis's own working precision
        (its rounded or truncated intermediates), which an ``explained (working
        precision)`` row is judged on; the exact rebuild stays registered with
        :meth:`rebuilds`.
        """

        def deco(func: Rebuild) -> Rebuild:
            for rid in row_ids:
                if not rid.startswith(self.prefix + "."):
                    raise ValueError(f"ledger id {rid!r} does not belong to page prefix {self.prefix!r}")
                self._working[rid] = func
            return func

        return deco

    def unregister(self, row_id: str) -> None:
        """Remove ``row_id``'s function (for tests that register a temporary row)."""
        del self._rows[row_id]

    def registered_ids(self) -> list[str]:
        """The ids that have a rebuild function here, sorted."""
        return sorted(self._rows)

    def ids(self) -> list[str]:
        """The page's ledger rows, in ledger order: the rows whose id starts with ``prefix.``."""
        return page_rows(self.prefix)

    def rebuild(self, row_id: str, inputs: Any = None) -> float:
        """The rebuilt value of ``row_id`` from ``inputs`` (default: the page's inputs at their defaults).

        Raises
        ------
        KeyError
            If ``row_id`` has no rebuild function on this page.
        TypeError
            If ``inputs`` is not an instance of the page's inputs class.
        """
        try:
            func = self._rows[row_id]
        except KeyError:
            raise KeyError(f"ledger row {row_id!r} has no rebuild function on page {self.prefix!r}") from None
        return float(func(self._inputs(inputs)))

    def _inputs(self, inputs: Any) -> Any:
        if inputs is None:
            return self.inputs.build()
        if not isinstance(inputs, self.inputs):
            raise TypeError(f"page {self.prefix!r} needs {self.inputs.__qualname__}, got {type(inputs).__name__}")
        return inputs

    def card(
        self, ids: Iterable[str] | None = None, inputs: Any = None, *, table: pd.DataFrame | None = None
    ) -> tuple[pd.DataFrame, list[str]]:
        """Rebuild and judge the page's rows (or ``ids``) from ``inputs``: the scorecard rows and the failures.

        The rows are read from ``table`` (a ledger, :func:`hoverlib.ledger.load_ledger`;
        default the shipped one). A row without a rebuild function, and a rebuild that
        raises, are failures.

        Raises
        ------
        KeyError
            For an id that is not in the ledger.
        """
        led = (_ledger() if table is None else table).set_index("id", drop=False)
        ids = self.ids() if ids is None else list(ids)
        unknown = [r for r in ids if r not in led.index]
        if unknown:
            raise KeyError(f"not in the ledger: {unknown}")
        inputs = self._inputs(inputs)
        records, failures = [], []
        for rid in ids:
            row = led.loc[rid]
            if rid not in self._rows:
                failures.append(f"ledger row {rid}: no rebuild function registered on page {self.prefix!r}")
                chk = Check(rid, math.nan, math.nan, math.nan, math.nan, False, False, "")
            else:
                try:
                    rebuilt = float(self._rows[rid](inputs))
                    working = float(self._working[rid](inputs)) if rid in self._working else math.nan
                except Exception as exc:  # report, do not hide: the row fails
                    failures.append(f"ledger row {rid}: rebuild raised {type(exc).__name__}: {exc}")
                    rebuilt = working = math.nan
                chk = check_row(row, rebuilt, working)
                if chk.message:
                    failures.append(chk.message)
            records.append(record(row, chk))
        return pd.DataFrame.from_records(records), failures

    def compare(self, ids: Iterable[str], inputs: Any = None, *, extra_digits: int = 1) -> pd.DataFrame:
        """The thesis-vs-rebuilt table of the page's rows ``ids`` from ``inputs`` (:func:`~.report.format_card`).

        Raises
        ------
        KeyError
            For an id that is not in the ledger, or not this page's.
        """
        ids = list(ids)
        foreign = [r for r in ids if not r.startswith(self.prefix + ".")]
        if foreign:
            raise KeyError(f"not rows of page {self.prefix!r}: {foreign}")
        card, _ = self.card(ids, inputs)
        return format_card(card, extra_digits=extra_digits)


    @property
    def chapter(self) -> str:
        """The thesis chapter of the page: ``"7"`` for ``ch7``, ``"A"`` for ``appA``."""
        return self.prefix.removeprefix("ch").removeprefix("app")

    def claims(self, claims: Iterable[Claim], inputs: Any = None) -> ClaimsTable:
        """The page's claims-and-verdicts table (:func:`~.claims.claims_table`), its rows judged from ``inputs``."""
        claims = list(claims)
        ids = rows_of(claims)
        foreign = [r for r in ids if not r.startswith(self.prefix + ".")]
        if foreign:
            raise KeyError(f"not rows of page {self.prefix!r}: {foreign}")
        card = self.card(ids, inputs)[0] if ids else pd.DataFrame(columns=["id", "status"])  # prose verdicts only
        return claims_table(claims, card)

    def key_results(self, ids: Iterable[str], inputs: Any = None, *, extra_digits: int = 1) -> KeyResults:
        """The page's "Key results" box (:func:`~.claims.key_results`): rows ``ids`` and a link to the rest."""
        ids = list(ids)
        table = self.compare(ids, inputs, extra_digits=extra_digits) if ids else pd.DataFrame()
        return key_results(table, self.chapter, len(self.ids()))


def chapter(prefix: str) -> Chapter:
    """The :class:`Chapter` of id prefix ``prefix``; a ``KeyError`` if its chapter module is not imported."""
    try:
        return _CHAPTERS[prefix]
    except KeyError:
        raise KeyError(f"no page registers ledger prefix {prefix!r} (import hoverlib.chapters.{prefix})") from None


def chapters() -> dict[str, Chapter]:
    """Every :class:`Chapter` registered so far, by prefix."""
    return dict(_CHAPTERS)


def registered_ids() -> list[str]:
    """Every ledger id registered so far, over all pages, sorted."""
    return sorted(r for c in _CHAPTERS.values() for r in c.registered_ids())
