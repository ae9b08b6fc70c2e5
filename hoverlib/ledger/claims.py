"""A page's claims and verdicts, and its key results: the two tables every chapter page opens with.

A :class:`Claim` is one statement of the thesis chapter and where the book judges
it: its ledger rows, or (for a statement no number settles) a verdict from the
status vocabulary argued in an errata entry or a section of the page. The verdict
of a claim with rows is never typed: :func:`claims_table` reads it from the rows'
checked statuses, so a re-judged row changes the page's table with it.

:func:`key_results` shows a few rows as a compact thesis-vs-rebuilt table in a
"Key results" box that links to the page's section of the Scorecard, where
every row is shown and compared.
"""

from __future__ import annotations

import html
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import pandas as pd

from hoverlib.ledger.markup import label_html, row_anchor
from hoverlib.ledger.report import card_html
from hoverlib.ledger.rows import STATUSES

__all__ = [
    "Claim",
    "ClaimsTable",
    "claims_table",
    "KeyResults",
    "key_results",
    "scorecard_section",
    "rows_of",
    "PROSE_VERDICTS",
]

#: where the Scorecard and the Errata are, seen from a book page
SCORECARD = "scorecard.html"
ERRATA = "errata.html"


#: the verdicts a claim may carry without ledger rows: a check that could fail needs the row that fails
PROSE_VERDICTS = tuple(
    s
    for s in STATUSES
    if s not in ("reproduced", "recovered (surrogate)", "explained (working precision)", "restated input")
)


@dataclass(frozen=True)
class Claim:
    """One claim of a thesis chapter and where the book judges it.

    Parameters
    ----------
    claim
        What the thesis says, in one sentence (ASCII maths such as ``omega_n`` or
        ``s^2`` is typeset, as in ledger labels).
    rows
        The ledger ids that check it. The verdict is read from their statuses.
    why
        One line: why the verdict is what it is.
    verdict
        Only for a claim with no rows: a status from :data:`PROSE_VERDICTS`
        (*rebuilt only* for a statement the page rebuilds and no printed number
        checks), argued where ``errata`` or ``section`` points.
    errata
        The label of the errata entry that argues it (``errata-eq-7-11-zeta``).
    section
        The label of the part of the page that argues it (a MyST target).
    """

    claim: str
    rows: tuple[str, ...] = ()
    why: str = ""
    verdict: str | None = None
    errata: str | None = None
    section: str | None = None

    def __post_init__(self) -> None:
        if not str(self.claim).strip():
            raise ValueError("a Claim needs its claim: what the thesis says")
        if isinstance(self.rows, str):
            raise TypeError(f"Claim.rows is a tuple of ledger ids, got the string {self.rows!r}")
        object.__setattr__(self, "rows", tuple(self.rows))
        if self.rows and self.verdict is not None:
            raise ValueError(
                f"claim {self.claim!r}: a claim with ledger rows takes its verdict from them; "
                f"drop verdict={self.verdict!r}"
            )
        if not self.rows:
            if self.verdict not in PROSE_VERDICTS:
                raise ValueError(
                    f"claim {self.claim!r} has no ledger rows, so it needs a verdict from {PROSE_VERDICTS} "
                    f"(a verdict that checks a number needs its row), got {self.verdict!r}"
                )
            if not (self.errata or self.section):
                raise ValueError(
                    f"claim {self.claim!r}: a verdict without rows names the errata entry or section that argues it"
                )
        for label in (self.errata, self.section):
            if label is not None and (not label or any(c.isspace() or c == "#" for c in label)):
                raise ValueError(f"claim {self.claim!r}: {label!r} is not a MyST label (no spaces, no '#')")


def _verdicts(claim: Claim, status: pd.Series) -> list[tuple[str, int, str]]:
    """``[(status, number of rows, first row id)]`` of a claim's rows, in the vocabulary's order."""
    missing = [r for r in claim.rows if r not in status.index]
    if missing:
        raise KeyError(f"claim {claim.claim!r}: rows not in the checked card: {missing}")
    found: dict[str, list[str]] = {}
    for rid in claim.rows:
        found.setdefault(str(status[rid]).removesuffix(" (FAILS)"), []).append(rid)
    order = {s: i for i, s in enumerate(STATUSES)}
    return [(s, len(ids), ids[0]) for s, ids in sorted(found.items(), key=lambda kv: order.get(kv[0], len(order)))]


def _css(status: str) -> str:
    return "".join(c if c.isalnum() else "-" for c in status.lower()).strip("-").replace("--", "-")


def html_id(label: str) -> str:
    """The HTML id Sphinx gives the MyST target ``(label)=``: docutils' ``make_id`` (lower case, ``-`` joins).

    >>> html_id("errata-appG-g8")
    'errata-appg-g8'
    """
    out = re.sub(r"[^a-z0-9]+", "-", " ".join(label.lower().split()))
    return re.sub(r"^[-0-9]+|-+$", "", out)


def _link(href: str, text: str, css: str) -> str:
    return f'<a class="{css}" href="{html.escape(href, quote=True)}">{html.escape(text)}</a>'


class ClaimsTable(pd.DataFrame):
    """Claims and verdicts (:func:`claims_table`): a DataFrame (claim, verdict, why) whose HTML links each verdict.

    A verdict links to its first row on the Scorecard (``scorecard.html#row-...``),
    or to the errata entry or page section that argues it.
    """

    _metadata = ["hoverlib_html"]

    @property
    def _constructor(self):
        return pd.DataFrame

    def __repr__(self) -> str:
        return pd.DataFrame(self).to_string(index=False)

    def _repr_html_(self) -> str:
        return self.hoverlib_html


def claims_table(claims: Sequence[Claim], card: pd.DataFrame) -> ClaimsTable:
    """The claims-and-verdicts table of a page from its checked ``card`` (``Chapter.card``: ``id`` and ``status``).

    Raises
    ------
    KeyError
        When a claim names a row the card does not hold.
    ValueError
        When there are no claims, or the card lacks its ``id`` or ``status`` column.
    """
    claims = list(claims)
    if not claims:
        raise ValueError("claims_table: a page states at least one claim")
    if not all(isinstance(c, Claim) for c in claims):
        raise TypeError("claims_table: every claim is a hoverlib.ledger.claims.Claim")
    for col in ("id", "status"):
        if col not in card:
            raise ValueError(f"claims_table: the card has no {col!r} column (pass Chapter.card(...)[0])")
    status = pd.Series(list(card["status"]), index=list(card["id"]))
    records, rows_html = [], []
    for c in claims:
        links = []
        if c.rows:
            parts = _verdicts(c, status)
            text = "; ".join(s if len(c.rows) == 1 else f"{s} ({n})" for s, n, _ in parts)
            for s, n, first in parts:
                label = s if len(c.rows) == 1 else f"{s} ({n})"
                href = f"{SCORECARD}#{row_anchor(first)}"
                links.append(_link(href, label, f"verdict v-{_css(s)}"))
        else:
            text = str(c.verdict)
            href = f"{ERRATA}#{html_id(c.errata)}" if c.errata else f"#{html_id(str(c.section))}"
            links.append(_link(href, text, f"verdict v-{_css(text)}"))
        if c.rows and c.errata:
            links.append(_link(f"{ERRATA}#{html_id(c.errata)}", "errata", "see"))
        if c.rows and c.section:
            links.append(_link(f"#{html_id(c.section)}", "on this page", "see"))
        records.append({"claim": " ".join(c.claim.split()), "verdict": text, "why": " ".join(c.why.split())})
        rows_html.append(
            f'<tr><td class="c-claim">{label_html(c.claim)}</td><td class="c-verdict">{"<br>".join(links)}</td>'
            f'<td class="c-why">{label_html(c.why)}</td></tr>'
        )
    out = ClaimsTable.from_records(records, columns=["claim", "verdict", "why"])
    out = ClaimsTable(out)
    out.hoverlib_html = (
        '<div class="hoverlib-scroll"><table class="hoverlib-claims"><thead><tr><th>the thesis says</th>'
        "<th>verdict</th><th>why</th></tr></thead><tbody>" + "".join(rows_html) + "</tbody></table></div>"
    )
    return out


def scorecard_section(chapter: str) -> str:
    """The address of chapter ``chapter``'s section of the Scorecard (``"7"``, ``"A"``)."""
    chapter = str(chapter)
    if not (chapter.isdigit() or (len(chapter) == 1 and chapter.isupper())):
        raise ValueError(f"scorecard_section: a chapter is a number or an appendix letter, got {chapter!r}")
    return f"{SCORECARD}#sc-{row_anchor(chapter).removeprefix('row-')}"


class KeyResults(pd.DataFrame):
    """A page's key results (:func:`key_results`): the formatted rows, shown in a box that links to the Scorecard."""

    _metadata = ["hoverlib_html", "hoverlib_text"]

    @property
    def _constructor(self):
        return pd.DataFrame

    def __repr__(self) -> str:
        return getattr(self, "hoverlib_text", None) or pd.DataFrame(self).__repr__()

    def _repr_html_(self) -> str:
        return self.hoverlib_html


def key_results(table: pd.DataFrame, chapter: str, n_rows: int, *, title: str = "Key results") -> KeyResults:
    """A "Key results" box: ``table`` (formatted rows, :func:`~.report.format_card`) and a link to the Scorecard.

    ``chapter`` names the Scorecard's section (``"7"``, ``"A"``) and ``n_rows`` is
    how many rows the page has there, so the link says how much more it holds.
    A chapter with no rows (``n_rows`` 0: it prints no number to check) gets a
    box that says so, with no link.
    """
    if not isinstance(n_rows, int) or n_rows < len(table):
        raise ValueError(f"key_results: the page has at least the {len(table)} rows shown, got n_rows={n_rows!r}")
    name = f"Chapter {chapter}" if str(chapter).isdigit() else f"Appendix {chapter}"
    href = scorecard_section(chapter)
    out = KeyResults(table)
    if n_rows == 0:  # a chapter that prints no number to check: say so, link nowhere
        out.hoverlib_text = f"{name} prints no number a ledger row could check; its claims are judged on this page."
        out.hoverlib_html = (
            f'<div class="admonition hoverlib-key-results"><p class="admonition-title">{html.escape(title)}</p>'
            f"<p>{html.escape(out.hoverlib_text)}</p></div>"
        )
        return out
    out.hoverlib_html = (
        f'<div class="admonition hoverlib-key-results"><p class="admonition-title">{html.escape(title)}</p>'
        + card_html(table, anchors=False)
        + f'<p class="hoverlib-more"><a href="{html.escape(href, quote=True)}">All {n_rows} ledger rows of '
        f"{name} on the Scorecard</a>, each compared with the thesis.</p></div>"
    )
    return out


def rows_of(claims: Iterable[Claim]) -> list[str]:
    """Every ledger id the claims name, once, in order."""
    return list(dict.fromkeys(r for c in claims for r in c.rows))
