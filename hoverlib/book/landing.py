"""The landing page's summary: the replication counts in words, as a chart, and the scope per chapter.

Every number here is read from :func:`hoverlib.book.replication.summary` (the
counts behind the scorecard) or from the scope list (:mod:`hoverlib.book.scope`);
nothing is counted twice in two ways.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from hoverlib import ledger
from hoverlib.book import replication, scope
from hoverlib.ledger import report

__all__ = ["Summary", "summary", "summary_sentence", "scope_by_chapter"]

#: one hatching per status, so that the stacked bars read in greyscale
HATCHES = {
    "reproduced": "",
    "recovered (surrogate)": "///",
    "explained (working precision)": "oo",
    "too coarse to check": "..",
    "restated input": "||",
    "not identifiable": "xx",
    "misprint": "\\\\\\",
    "ambiguous": "**",
    "not reproduced": "++",
    "rebuilt only": "--",
}


def _check_counts(counts: pd.DataFrame) -> None:
    if not isinstance(counts, pd.DataFrame) or "all" not in counts.index or "all" not in counts.columns:
        raise ValueError("expected the table of replication.summary() (with 'all' row and column)")


def summary_sentence(counts: pd.DataFrame, slips: tuple[int, int] | None = None) -> str:
    """``counts`` (from :func:`hoverlib.book.replication.summary`) in one sentence, status by status.

    The rows that check a number the thesis prints (:data:`hoverlib.ledger.CHECKS`,
    plus the *ambiguous* and *not identifiable* rows shown beside one) come first;
    the prints too coarse to check and the restated inputs are counted apart, and so
    are the *rebuilt only* rows (quantities the thesis does not print), so none of
    them is called a check. ``slips`` is ``(independent slips, misprint rows)``
    (:func:`hoverlib.ledger.independent`), said after the counts.
    """
    _check_counts(counts)
    total = int(counts.loc["all", "all"])

    def part(status: str) -> str:
        n = int(counts.loc["all", status])
        by = [f"{int(counts.loc[e, status])} {e}" for e in ledger.EVIDENCE if counts.loc[e, status]]
        split = f"({', '.join(by)})" if len(by) > 1 else f"(all {by[0].split(' ', 1)[1]})"
        return f"{n} {status} {split}"

    apart = ("too coarse to check", "restated input", "rebuilt only")
    judged = [s for s in ledger.STATUSES if s not in apart and int(counts.loc["all", s])]
    n_judged = sum(int(counts.loc["all", s]) for s in judged)
    text = f"{total} ledger rows. {n_judged} check a number the thesis prints: " + "; ".join(part(s) for s in judged)
    shown = [s for s in apart[:2] if int(counts.loc["all", s])]
    if shown:
        text += ". Shown beside the print but checking nothing: " + "; ".join(part(s) for s in shown)
    if int(counts.loc["all", "rebuilt only"]):
        text += f". {part('rebuilt only')}: quantities the thesis does not print, rebuilt for the record"
    if slips is not None:
        text += f". The misprints are {slips[0]} independent slips in {slips[1]} rows"
    return text + "."


@dataclass(frozen=True)
class Summary:
    """The replication counts of the landing page: as a table, in one sentence, and as a chart.

    ``counts`` is :func:`hoverlib.book.replication.summary`'s table; ``slips`` is
    ``(independent slips, misprint rows)`` (:func:`hoverlib.book.replication.slips`).
    """

    counts: pd.DataFrame
    slips: tuple[int, int] | None = None

    def __post_init__(self) -> None:
        _check_counts(self.counts)

    def table(self) -> report.CountsTable:
        """The counts, each linked to its rows on the Scorecard (:func:`~hoverlib.ledger.report.counts_table`)."""
        return report.counts_table(self.counts)

    def sentence(self) -> str:
        """The counts in one sentence (:func:`summary_sentence`)."""
        return summary_sentence(self.counts, self.slips)

    def plot(self) -> Figure:
        """Stacked horizontal bars: rows per evidence class, split by status (one hatching per status)."""
        fig = Figure(figsize=(7, 2.8))
        ax = fig.add_subplot()
        classes = list(ledger.EVIDENCE)
        left = np.zeros(len(classes))
        for status in ledger.STATUSES:
            n = self.counts.loc[classes, status].to_numpy(float)
            if not n.any():
                continue
            ax.barh(classes, n, left=left, hatch=HATCHES[status], edgecolor="0.2", facecolor="white", label=status)
            left += n
        ax.set_xlabel("ledger rows")
        ax.invert_yaxis()
        ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False, fontsize="small")
        fig.subplots_adjust(left=0.17, right=0.62, bottom=0.2, top=0.95)
        return fig


def summary() -> Summary:
    """The landing page's :class:`Summary` of the shipped ledger (every page's rows rebuilt and judged)."""
    return Summary(replication.summary(), replication.slips())


def scope_by_chapter() -> pd.DataFrame:
    """Per thesis chapter: its figures and tables by scope status, and its ledger rows.

    Columns: the statuses of :data:`hoverlib.book.scope.STATUSES` (counts of items),
    ``items``, ``ledger rows``. Rows: chapters 1-10 and the appendices, in the
    thesis's order; a chapter with neither items nor rows is left out.
    """
    df = scope.load_scope()
    led = ledger.load_ledger()
    items = pd.crosstab(df["chapter"], df["status"]).reindex(columns=list(scope.STATUSES), fill_value=0)
    items["items"] = items.sum(axis=1)
    rows = led["chapter"].value_counts().rename("ledger rows")
    out = items.join(rows, how="outer").fillna(0).astype(int)
    order = sorted(out.index, key=lambda c: (not str(c).isdigit(), int(c) if str(c).isdigit() else 0, str(c)))
    out = out.loc[order]
    out.index = [f"Ch. {c}" if str(c).isdigit() else f"App. {c}" for c in out.index]
    out.index.name = "thesis"
    return out
