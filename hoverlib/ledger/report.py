"""Formatting of thesis-vs-rebuilt tables and numbers for the book pages.

Portable outputs
----------------
Stored notebook outputs are compared by nbval on readers' machines, where
another CPU, BLAS kernel or SIMD path changes last bits, optimiser paths and
evaluation counts. So every number a page prints is rounded *at the source*
to the precision its own uncertainty supports, never more:

* :func:`fmt_unc` prints a value with its standard uncertainty (two
  significant figures of the uncertainty, the value to the same decimal);
* :func:`fmt_quantum` / :func:`quantum` print a value to the leading decade
  of its tolerance (a row with a 37 % tolerance prints one or two significant
  figures, not five);
* :func:`format_card` prints each ledger row's rebuilt value and error to the
  coarser of the thesis's significant figures plus one and its tolerance's
  leading decade.

Chaotic quantities (evaluation and iteration counts, timings, an error bucket
that an estimate can sit on) are not compared outputs: a page shows them in a
cell listed in ``tests/nbval_exclusions.csv`` and a test checks them with a
tolerance.
"""

from __future__ import annotations

import html
import math
import re

import pandas as pd

from hoverlib.ledger.markup import label_html, number_html, row_anchor

__all__ = [
    "sig_figs",
    "fmt_like",
    "fmt_sig",
    "quantum",
    "fmt_quantum",
    "fmt_unc",
    "fmt_bound",
    "fmt_count",
    "unit_tex",
    "CardTable",
    "format_card",
    "WideTable",
    "wide_table",
    "ScorecardView",
    "scorecard_view",
    "CountsTable",
    "counts_table",
]


def sig_figs(printed: str) -> int:
    """Significant figures of a number as printed (``"0.185"`` -> 3, ``"135590"`` -> 5)."""
    s = str(printed).strip().lstrip("+-")
    if not re.fullmatch(r"(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?", s):
        raise ValueError(f"{printed!r} is not a printed number (like '0.185', '135590', '2.568e-2')")
    if "e" in s.lower():
        s = s.lower().split("e")[0]
    digits = s.replace(".", "").lstrip("0")
    if "." not in s:
        digits = digits.rstrip("0") or digits
    return max(len(digits), 1)


def fmt_sig(x: float, n: int) -> str:
    """``x`` to ``n`` significant figures, plain notation where readable."""
    if n < 1:
        raise ValueError(f"fmt_sig: at least one significant figure, got n={n}")
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    if x == 0:
        return "0"
    mag = math.floor(math.log10(abs(x)))
    if -4 <= mag < 7:
        decimals = max(n - 1 - mag, 0)
        return f"{x:.{decimals}f}"
    return f"{x:.{n - 1}e}"


def fmt_like(x: float, printed: str, extra: int = 1) -> str:
    """``x`` formatted to the significant figures of ``printed`` plus ``extra``."""
    return fmt_sig(x, sig_figs(printed) + extra)


def quantum(uncertainty: float) -> float:
    """The leading decade of ``uncertainty`` (``0.93`` -> ``0.1``, ``718`` -> ``100``): the print resolution.

    A value printed to this resolution cannot claim more precision than its
    uncertainty, and a last-bit difference between machines moves it across a
    rounding boundary only with probability (difference / resolution).
    """
    u = abs(float(uncertainty))
    if not math.isfinite(u) or u == 0:
        raise ValueError(f"an uncertainty must be finite and non-zero to set a print resolution, got {uncertainty!r}")
    return 10.0 ** math.floor(math.log10(u))


def _decimals(q: float) -> int:
    return max(-int(round(math.log10(q))), 0)


def fmt_quantum(x: float, q: float) -> str:
    """``x`` rounded to a multiple of the power of ten ``q`` (from :func:`quantum`), as plain text.

    Values whose magnitude is below 1e-4 or at least 1e7 are printed in
    scientific notation with the same absolute resolution.
    """
    if not (math.isfinite(q) and q > 0):
        raise ValueError(f"fmt_quantum: the print resolution q must be finite and positive, got {q!r}")
    if x is None or not math.isfinite(x):
        return "—"
    r = round(x / q) * q
    if r == 0:
        return "0"
    mag = math.floor(math.log10(abs(r)))
    if -4 <= mag < 7:
        return f"{r:.{_decimals(q)}f}"
    n = max(mag - int(round(math.log10(q))), 0)
    return f"{r:.{n}e}"


def fmt_unc(x: float, sd: float, *, digits: int = 2) -> str:
    """``"x ± sd"`` with ``sd`` to ``digits`` significant figures and ``x`` to the same decimal.

    >>> fmt_unc(465.5873, 0.93)
    '465.59 ± 0.93'
    >>> fmt_unc(239.613, 0.3507, digits=1)
    '239.6 ± 0.4'
    """
    if not math.isfinite(sd) or sd <= 0:
        raise ValueError(f"a standard uncertainty must be finite and positive, got {sd!r}")
    if not math.isfinite(x):
        raise ValueError(f"fmt_unc: the value {x!r} is not finite (a failed estimate is not printed as a number)")
    q = quantum(sd) / 10 ** (digits - 1)
    return f"{fmt_quantum(x, q)} ± {fmt_quantum(sd, q)}"


def fmt_bound(x: float, floor: float = 1e-12) -> str:
    """An error as an upper bound, a power of ten: ``"< 1e-09"``; below ``floor``, ``"< floor"``.

    Choose ``floor`` above the platform-dependent scatter of the errors shown (rounding level
    for exact routes, the step tolerance for Runge-Kutta), so that no value sits on a
    bucket boundary.

    >>> fmt_bound(3.2e-15), fmt_bound(2.4e-10), fmt_bound(2.4e-10, floor=1e-9)
    ('< 1e-12', '< 1e-09', '< 1e-09')
    """
    if not math.isfinite(x) or x < 0:
        raise ValueError(f"an error bound needs a finite non-negative number, got {x!r}")
    if x < floor:
        return f"< {floor:.0e}"
    return f"< 1e{math.ceil(math.log10(x)):+03d}"


def fmt_count(n: float) -> str:
    """A count (evaluations, iterations) to two significant figures: ``2617 -> "2600"``.

    Counts of a search are chaotic (they move with a platform's last bits): show them in a
    cell excluded from nbval comparison.
    """
    return f"{float(f'{float(n):.2g}'):.0f}"


def format_card(card: pd.DataFrame, *, extra_digits: int = 1) -> pd.DataFrame:
    """A scorecard (rows of :func:`hoverlib.ledger.record`) formatted for a page: the thesis-vs-rebuilt table.

    Columns: source, quantity, unit, thesis (as printed), rebuilt (to the
    thesis's significant figures plus ``extra_digits``), working (where a row is
    *explained (working precision)*: the value at the thesis's working precision,
    which it is judged on; the column only when a row has one), error (of the
    judged value, relative in %
    or absolute, as the row's tolerance), tolerance, evidence, status; rows in
    the card's order, indexed by id.
    """
    rows = []
    for cr in card.to_dict("records"):
        printed = cr["printed"]
        if cr["status"] == "rebuilt only":
            rebuilt = fmt_sig(cr["rebuilt"], 3)
            err = tol = "—"
        else:
            rebuilt, err, tol = _judged_cells(cr, printed, extra_digits)
        working = cr.get("working", math.nan)
        working = fmt_like(working, printed, extra_digits) if _finite(working) else ""
        rows.append(
            {
                "source": cr["source"],
                "quantity": cr["quantity"],
                "unit": cr["unit"],
                "thesis": printed or "—",
                "rebuilt": rebuilt,
                "working": working,
                "error": err,
                "tolerance": tol,
                "evidence": cr.get("evidence", ""),
                "status": cr["status"] + ("" if cr["ok"] else " (FAILS)"),
            }
        )
    table = CardTable(rows, index=pd.Index(card["id"], name="id"))
    if not table["working"].any():  # the column only where a row is judged at working precision
        table = CardTable(table.drop(columns="working"))
    return table


def _finite(x: object) -> bool:
    return isinstance(x, float | int) and math.isfinite(x)


_UNIT_TOKEN = re.compile(r"([A-Za-z]+)(?:\^(-?\d+))?")


def unit_tex(unit: str) -> str:
    """A ledger unit as TeX for MathJax.

    ``"rad^2/s^2"`` -> ``"\\mathrm{rad}^{2}/\\mathrm{s}^{2}"``, ``"Pa s/m^3"`` ->
    ``"\\mathrm{Pa}\\,\\mathrm{s}/\\mathrm{m}^{3}"``, ``"kgf/m^2 per deg"`` keeps its words,
    ``"%"`` -> ``"\\%"``; a dimensionless ``"1"`` or ``"-"`` -> ``""``.

    Raises
    ------
    ValueError
        for anything but letters, digits, ``^`` powers, ``/``, ``*``, ``%``, ``.``,
        spaces and parentheses (markup is never passed through).
    """
    u = " ".join((unit or "").split())
    if u in ("", "1", "-"):
        return ""
    if not re.fullmatch(r"[A-Za-z0-9^/*.% ()\-]+", u):
        raise ValueError(f"unit {unit!r}: expected letters, ^powers, '/', '*' and '%' (like 'm^3/s')")
    tex = _UNIT_TOKEN.sub(lambda m: rf"\mathrm{{{m[1]}}}" + (f"^{{{m[2]}}}" if m[2] else ""), u)
    return tex.replace("%", r"\%").replace("*", r"\,").replace(" ", r"\,")


_NUM = re.compile(r"[-+−]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def _one_notation(cells: list[str]) -> list[str]:
    """A column's plain numbers in one notation: all scientific when any is, else as given."""
    plain = [bool(_NUM.fullmatch(c)) for c in cells]
    sci = [p and "e" in c.lower() for p, c in zip(plain, cells, strict=True)]
    if not any(sci) or all(s for s, p in zip(sci, plain, strict=True) if p):
        return cells
    out = []
    for c, p, e in zip(cells, plain, sci, strict=True):
        if p and not e and float(c) != 0:
            out.append(f"{float(c):.{sig_figs(c.lstrip('-+−')) - 1}e}")
        else:
            out.append(c)
    return out


class CardTable(pd.DataFrame):
    """A formatted scorecard (the columns of :func:`compare`) that renders as a table fitting a page column.

    It is a plain :class:`pandas.DataFrame` for code and for its text form. Its
    HTML form (``_repr_html_``, what a notebook page shows) keeps the verdict in
    view: the source and the full quantity in the first column (wrapped, its
    ASCII maths typeset; the ledger id and evidence class also in a tooltip),
    the unit as math, then thesis, rebuilt, error, tolerance and status, the
    numbers never broken and each column in one notation. The evidence column
    appears only when the rows mix evidence classes. Each row carries the
    anchor :func:`row_anchor` of its id and its status and evidence as data
    attributes (the scorecard's filter). Styles: ``book/_static/hoverlib.css``
    (class ``hoverlib-card``); on a narrow screen the table scrolls in its box
    with the first column in view.
    """

    @property
    def _constructor(self):
        return pd.DataFrame

    def _repr_html_(self) -> str:
        return card_html(self)


_NUMERIC = ("thesis", "rebuilt", "error")


def card_html(table: pd.DataFrame, *, anchors: bool = True) -> str:
    """The HTML of a formatted card (:func:`format_card`), in its scroll box; see :class:`CardTable`."""
    mixed = table["evidence"].nunique() > 1 if "evidence" in table else False
    cols = ["quantity", "unit", "thesis", "rebuilt", "error", "tolerance"] + (["evidence"] if mixed else [])
    cols.append("status")
    heads = {"tolerance": "tol.", "evidence": "evidence"}
    records = table.to_dict("records")
    shown = {c: _one_notation([str(r[c]) for r in records]) for c in _NUMERIC}
    out = ['<div class="hoverlib-scroll"><table class="hoverlib-card' + (" mixed-evidence" if mixed else "") + '">']
    out.append("<thead><tr>" + "".join(f'<th class="c-{c}">{heads.get(c, c)}</th>' for c in cols))
    out.append("</tr></thead><tbody>")
    for i, (rid, r) in enumerate(zip(table.index, records, strict=True)):
        status = str(r["status"])
        css = "fails" if status.endswith("(FAILS)") else re.sub(r"[^a-z]+", "-", status.lower()).strip("-")
        tip = f"{rid} · {r['source']} · {' '.join(str(r['quantity']).split())} · evidence: {r['evidence']}"
        attrs = f' id="{row_anchor(str(rid))}"' if anchors else ""
        plain_status = status.removesuffix(" (FAILS)")
        attrs += f' data-status="{html.escape(plain_status)}" data-evidence="{html.escape(str(r["evidence"]))}"'
        out.append(f'<tr class="s-{css}"{attrs}>')
        for c in cols:
            if c == "quantity":
                src, q = label_html(r["source"]), label_html(r["quantity"])
                cell = f'<span class="src">{src}</span> <span class="q">{q}</span>'
                out.append(f'<td class="c-quantity" title="{html.escape(tip, quote=True)}">{cell}</td>')
            elif c == "unit":
                tex = unit_tex(str(r["unit"]))
                # class "math": MathJax typesets it inside the book's tex2jax_ignore sections, as Sphinx's own math
                math = '<span class="math notranslate nohighlight">\\(' + tex + "\\)</span>" if tex else ""
                out.append(f'<td class="c-unit">{math}</td>')
            elif c in _NUMERIC:
                cell = number_html(shown[c][i])
                if c == "rebuilt" and r.get("working"):
                    cell += f'<br><span class="wp">working precision: {number_html(str(r["working"]))}</span>'
                out.append(f'<td class="c-{c}">{cell}</td>')
            else:
                out.append(f'<td class="c-{c}">{html.escape(str(r[c]))}</td>')
        out.append("</tr>")
    out.append("</tbody></table></div>")
    return "".join(out)


def _judged_cells(cr: dict, printed: str, extra_digits: int) -> tuple[str, str, str]:
    """Rebuilt value, error and tolerance of a judged row, each to the precision its tolerance supports."""
    thesis, rebuilt, tol = cr["thesis"], cr["rebuilt"], cr["tolerance"]
    if cr["tol_kind"] == "rel":
        tol_abs = tol * abs(thesis) if thesis != 0 else tol
        q_err = min(quantum(100 * tol), 10.0) if tol > 0 else 0.1
        err = f"{_error_text(100 * cr['error'], q_err)} %"
        tol_s = f"{100 * tol:g} %"
    else:
        tol_abs = tol
        err = _error_text(cr["error"], quantum(tol)) if tol > 0 else fmt_sig(cr["error"], 2)
        tol_s = f"{tol:g}"
    if not math.isfinite(rebuilt):
        return "—", "—", tol_s
    by_figures = fmt_like(rebuilt, printed, extra_digits)
    if tol_abs > 0 and rebuilt != 0:
        q_tol = min(quantum(tol_abs), quantum(rebuilt))  # never fewer than one significant figure
        q_fig = 10.0 ** (math.floor(math.log10(abs(rebuilt))) - (sig_figs(printed) + extra_digits) + 1)
        if q_tol > q_fig:
            shown = fmt_quantum(rebuilt, q_tol)
            if thesis != 0 and q_tol > _printed_quantum(thesis, printed):
                # fewer digits than the thesis prints: the tolerance beside it says why ("2.3 ± 0.35")
                shown += f" ± {fmt_sig(tol_abs, 2)}"
            return shown, err, tol_s
    return by_figures, err, tol_s


def _error_text(error: float, q: float) -> str:
    """An error to the resolution ``q``; one that rounds to zero but is not zero reads ``< q/2`` (never "0")."""
    text = fmt_quantum(error, q)
    if text == "0" and math.isfinite(error) and error != 0:
        return f"< {q / 2:g}"
    return text


def _printed_quantum(value: float, printed: str) -> float:
    """The last printed digit's place of ``printed`` (the thesis's resolution)."""
    return 10.0 ** (math.floor(math.log10(abs(value))) - sig_figs(printed) + 1)


# --------------------------------------------------------------------------- wide tables


class WideTable(pd.DataFrame):
    """A table too wide for the text column, shown as column groups that each fit (:func:`wide_table`).

    A plain :class:`pandas.DataFrame` for code and for its text form; its HTML
    shows the columns in groups of at most ``max_columns`` (or the groups
    given), each a table of its own that repeats the index as its first column,
    with a caption naming the columns it holds; no cell is cut short ("...").
    """

    _metadata = ["hoverlib_groups"]

    @property
    def _constructor(self):
        return pd.DataFrame

    def _repr_html_(self) -> str:
        groups = self.hoverlib_groups
        out = []
        for k, cols in enumerate(groups):
            part = pd.DataFrame(self[cols])
            if len(groups) > 1:
                names = ", ".join(str(c) for c in cols)
                out.append(f'<p class="hoverlib-wide-caption">({k + 1}/{len(groups)}) {label_html(names)}</p>')
            with pd.option_context("display.max_colwidth", None):  # labels in full, never "..."
                body = part.to_html(classes=["hoverlib-wide", "dataframe"], border=0, na_rep="—", escape=True)
            out.append(f'<div class="hoverlib-scroll">{body}</div>')
        return "".join(out)


def wide_table(
    df: pd.DataFrame,
    *,
    max_columns: int = 5,
    groups: list[list[str]] | None = None,
    pair_sep: str | None = None,
    pair_names: tuple[str, str] = ("printed", "rebuilt"),
) -> WideTable:
    """``df`` shown so that it fits the text column: column groups, and printed/rebuilt pairs on two rows.

    Parameters
    ----------
    df : DataFrame
        The table (its index is repeated as the first column of every group).
    max_columns : int
        Columns per group when ``groups`` is not given (the column holds about
        five numeric columns beside a label at a desktop width).
    groups : list of lists of column names, optional
        Explicit groups (every column exactly once).
    pair_sep : str, optional
        Cells holding ``"printed<sep>rebuilt"`` (such as ``"0.553 | 0.556"``) are split
        into two rows, ``pair_names``, under each index entry, so that no cell
        holds two numbers.

    Raises
    ------
    ValueError
        for a group naming an unknown column, a column in no or two groups,
        ``max_columns < 1``, or a paired cell without ``pair_sep``.
    """
    if max_columns < 1:
        raise ValueError(f"wide_table: max_columns must be at least 1, got {max_columns}")
    if pair_sep is not None:
        df = _split_pairs(df, pair_sep, pair_names)
    cols = list(df.columns)
    if groups is None:
        groups = [cols[i : i + max_columns] for i in range(0, len(cols), max_columns)]
    flat = [c for g in groups for c in g]
    unknown = [c for c in flat if c not in cols]
    if unknown:
        raise ValueError(f"wide_table: groups name columns {unknown} that the table does not have")
    if sorted(map(str, flat)) != sorted(map(str, cols)):
        raise ValueError(f"wide_table: every column must be in exactly one group; groups {groups}, columns {cols}")
    out = WideTable(df)
    out.hoverlib_groups = [list(g) for g in groups]
    return out


def _split_pairs(df: pd.DataFrame, sep: str, names: tuple[str, str]) -> pd.DataFrame:
    rows, index = [], []
    for key, r in df.iterrows():
        first, second = {}, {}
        for c, v in r.items():
            parts = str(v).split(sep)
            if len(parts) != 2:
                raise ValueError(f"wide_table: cell {key!r}/{c!r} = {v!r} is not 'printed{sep}rebuilt'")
            first[c], second[c] = parts[0].strip(), parts[1].strip()
        rows += [first, second]
        index += [(key, names[0]), (key, names[1])]
    out = pd.DataFrame(rows, columns=df.columns)
    out.index = pd.MultiIndex.from_tuples(index, names=[df.index.name, ""])
    return out


# --------------------------------------------------------------------------- the scorecard, navigable

_SECTION = re.compile(r"(?:Tables?|Eqs?|Figs?|App|§)\s?[A-G]?[\d.]*\d[a-z]?|App [A-G]|§[\d.]+")


def _section(source: str) -> str:
    m = _SECTION.search(str(source))
    return m.group(0).rstrip(".") if m else "other"


def _chapter_name(chapter: str) -> str:
    c = str(chapter)
    return f"Chapter {c}" if c.isdigit() else f"Appendix {c}"


def _chapter_short(chapter: str) -> str:
    c = str(chapter)
    return f"Ch. {c}" if c.isdigit() else f"App. {c}"


def _group_id(*parts: str) -> str:
    return "sc-" + row_anchor("/".join(parts)).removeprefix("row-")


class ScorecardView:
    """Every ledger row, grouped by chapter and section, with anchors and a status/evidence filter.

    The HTML (``_repr_html_``) is an index of the chapters, a filter form
    (``book/_static/hoverlib.js`` fills and shows it; ``?status=...&evidence=...``
    preselects) and per chapter a heading, per section a sub-heading and one
    :class:`CardTable`; every row has the anchor :func:`row_anchor` of its id.
    The text form is the formatted card.
    """

    def __init__(self, card: pd.DataFrame, table: pd.DataFrame) -> None:
        self.card, self.table = card, table

    def __repr__(self) -> str:
        return repr(pd.DataFrame(self.table))

    def groups(self) -> list[tuple[str, list[tuple[str, list[str]]]]]:
        """``[(chapter, [(section, [row ids])])]`` in the card's order of chapters and first appearance."""
        chapters: dict[str, dict[str, list[str]]] = {}
        for rid, chapter, source in zip(self.card["id"], self.card["chapter"], self.card["source"], strict=True):
            chapters.setdefault(str(chapter), {}).setdefault(_section(source), []).append(rid)
        order = sorted(chapters, key=lambda c: (not c.isdigit(), int(c) if c.isdigit() else 0, c))
        return [(c, list(chapters[c].items())) for c in order]

    def _repr_html_(self) -> str:
        groups = self.groups()
        out = ['<div class="hoverlib-scorecard">']
        out.append(
            '<form class="hoverlib-filter" hidden><label>status <select name="status"><option value="">all'
            '</option></select></label> <label>evidence <select name="evidence"><option value="">all</option>'
            '</select></label> <button type="reset">show every row</button> <output></output></form>'
        )
        out.append('<ul class="hoverlib-scorecard-index">')
        for chapter, sections in groups:
            n = sum(len(ids) for _, ids in sections)
            out.append(f'<li><a href="#{_group_id(chapter)}">{_chapter_name(chapter)}</a> ({n})</li>')
        out.append("</ul>")
        for chapter, sections in groups:
            out.append(f'<section data-group="" id="{_group_id(chapter)}"><h3>{_chapter_name(chapter)}</h3>')
            for section, ids in sections:
                out.append(f'<div data-group="" id="{_group_id(chapter, section)}">')
                out.append(f"<h4>{html.escape(section)} <small>({len(ids)} rows)</small></h4>")
                out.append(card_html(self.table.loc[ids]))
                out.append("</div>")
            out.append("</section>")
        out.append("</div>")
        return "".join(out)


def scorecard_view(card: pd.DataFrame, *, extra_digits: int = 1) -> ScorecardView:
    """The whole scorecard for a page: :class:`ScorecardView` of ``card`` (from ``replication.check_all``)."""
    for col in ("id", "chapter", "source"):
        if col not in card:
            raise ValueError(f"scorecard_view: the card has no {col!r} column (pass replication.check_all()[0])")
    return ScorecardView(card, format_card(card, extra_digits=extra_digits))


class CountsTable(pd.DataFrame):
    """Replication counts (:func:`counts_table`): a plain DataFrame whose HTML links each count to its rows."""

    _metadata = ["hoverlib_link", "hoverlib_rows"]

    @property
    def _constructor(self):
        return pd.DataFrame

    def _repr_html_(self) -> str:
        return _counts_html(pd.DataFrame(self), self.hoverlib_link, self.hoverlib_rows)


def counts_table(counts: pd.DataFrame, *, link: str | None = "scorecard.html", rows: str = "evidence") -> CountsTable:
    """Counts (``replication.summary()``, or a chapter-by-status crosstab) for a page, each count linked to its rows.

    In the HTML of the evidence-by-status summary, statuses are the rows (so the
    table is narrow) and evidence classes the columns; a chapter-by-status
    crosstab (``rows="chapter"``) keeps a chapter per row. With ``link`` (the
    scorecard's address, ``""`` on the scorecard itself) a count links to
    ``<link>?status=...&evidence=...`` (the scorecard's filter), a chapter's
    count to that chapter's heading there.
    """
    if rows not in ("evidence", "chapter"):
        raise ValueError(f"counts_table: rows must be 'evidence' or 'chapter', got {rows!r}")
    out = CountsTable(counts)
    out.hoverlib_link, out.hoverlib_rows = link, rows
    return out


def _counts_html(counts: pd.DataFrame, link: str | None, rows: str) -> str:
    from urllib.parse import urlencode

    t = counts.T if rows == "evidence" else counts
    corner = "status" if rows == "evidence" else "chapter"
    out = [f'<div class="hoverlib-scroll"><table class="hoverlib-counts dataframe"><thead><tr><th>{corner}</th>']
    out += [f"<th>{html.escape(str(c))}</th>" for c in t]
    out.append("</tr></thead><tbody>")
    for key, r in t.iterrows():
        name = _chapter_short(key) if rows == "chapter" and key != "all" else str(key)
        out.append(f"<tr><th>{html.escape(name)}</th>")
        for other, n in r.items():
            status, col = (key, other) if rows == "evidence" else (other, key)
            text = f"{int(n)}"
            if link is not None and int(n):
                q = {} if status == "all" else {"status": status}
                if rows == "evidence" and col != "all":
                    q["evidence"] = col
                anchor = f"#{_group_id(str(col))}" if rows == "chapter" and col != "all" else ""
                url = f"{link}?{urlencode(q)}{anchor}" if q else f"{link}{anchor or '#'}"
                text = f'<a href="{html.escape(url, quote=True)}">{text}</a>'
            out.append(f'<td class="num">{text}</td>')
        out.append("</tr>")
    out.append("</tbody></table></div>")
    return "".join(out)
