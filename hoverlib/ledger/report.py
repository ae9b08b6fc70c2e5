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
    thesis's significant figures plus ``extra_digits``), error (relative in %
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
        rows.append(
            {
                "source": cr["source"],
                "quantity": cr["quantity"],
                "unit": cr["unit"],
                "thesis": printed or "—",
                "rebuilt": rebuilt,
                "error": err,
                "tolerance": tol,
                "evidence": cr.get("evidence", ""),
                "status": cr["status"] + ("" if cr["ok"] else " (FAILS)"),
            }
        )
    table = CardTable(rows, index=pd.Index(card["id"], name="id"))
    return table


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


def _short(text: str, limit: int = 56) -> str:
    text = " ".join(text.split())
    if len(text) <= limit:
        return text
    cut = text[:limit].rsplit(" ", 1)[0].rstrip(",;:")
    return cut + " …"


class CardTable(pd.DataFrame):
    """A formatted scorecard (the columns of :func:`compare`) that renders as a table fitting a page column.

    It is a plain :class:`pandas.DataFrame` for code and for its text form. Its
    HTML form (``_repr_html_``, what a notebook page shows) keeps the verdict in
    view: the source and a shortened quantity in the first column (the full
    description, the ledger id and the evidence class in a tooltip), the unit
    as math, then thesis, rebuilt, error, tolerance and status. The evidence
    column appears only when the rows mix evidence classes. Widths come from
    ``book/_static/hoverlib.css`` (class ``hoverlib-card``).
    """

    @property
    def _constructor(self):
        return pd.DataFrame

    def _repr_html_(self) -> str:
        mixed = self["evidence"].nunique() > 1 if "evidence" in self else False
        cols = ["quantity", "unit", "thesis", "rebuilt", "error", "tolerance"] + (["evidence"] if mixed else [])
        cols.append("status")
        heads = {"tolerance": "tol.", "evidence": "evidence"}
        out = ['<table class="hoverlib-card' + (" mixed-evidence" if mixed else "") + '">', "<thead><tr>"]
        out += [f'<th class="c-{c}">{heads.get(c, c)}</th>' for c in cols]
        out.append("</tr></thead><tbody>")
        for rid, r in zip(self.index, self.to_dict("records"), strict=True):
            status = str(r["status"])
            css = "fails" if status.endswith("(FAILS)") else re.sub(r"[^a-z]+", "-", status.lower()).strip("-")
            tip = f"{rid} · {r['source']} · {' '.join(str(r['quantity']).split())} · evidence: {r['evidence']}"
            out.append(f'<tr class="s-{css}">')
            for c in cols:
                if c == "quantity":
                    cell = (
                        f'<span class="src">{html.escape(str(r["source"]))}</span> '
                        f'<span class="q">{html.escape(_short(str(r["quantity"])))}</span>'
                    )
                    out.append(f'<td class="c-quantity" title="{html.escape(tip, quote=True)}">{cell}</td>')
                elif c == "unit":
                    tex = unit_tex(str(r["unit"]))
                    # class "math": MathJax typesets it inside the book's tex2jax_ignore sections, as Sphinx's own math
                    math = '<span class="math notranslate nohighlight">\\(' + tex + "\\)</span>" if tex else ""
                    out.append(f'<td class="c-unit">{math}</td>')
                else:
                    out.append(f'<td class="c-{c}">{html.escape(str(r[c]))}</td>')
            out.append("</tr>")
        out.append("</tbody></table>")
        return "".join(out)


def _judged_cells(cr: dict, printed: str, extra_digits: int) -> tuple[str, str, str]:
    """Rebuilt value, error and tolerance of a judged row, each to the precision its tolerance supports."""
    thesis, rebuilt, tol = cr["thesis"], cr["rebuilt"], cr["tolerance"]
    if cr["tol_kind"] == "rel":
        tol_abs = tol * abs(thesis) if thesis != 0 else tol
        q_err = min(quantum(100 * tol), 10.0) if tol > 0 else 0.1
        err = f"{fmt_quantum(100 * cr['error'], q_err)} %"
        tol_s = f"{100 * tol:g} %"
    else:
        tol_abs = tol
        err = fmt_quantum(cr["error"], quantum(tol)) if tol > 0 else fmt_sig(cr["error"], 2)
        tol_s = f"{tol:g}"
    if not math.isfinite(rebuilt):
        return "—", "—", tol_s
    by_figures = fmt_like(rebuilt, printed, extra_digits)
    if tol_abs > 0 and rebuilt != 0:
        q_tol = min(quantum(tol_abs), quantum(rebuilt))  # never fewer than one significant figure
        q_fig = 10.0 ** (math.floor(math.log10(abs(rebuilt))) - (sig_figs(printed) + extra_digits) + 1)
        if q_tol > q_fig:
            return fmt_quantum(rebuilt, q_tol), err, tol_s
    return by_figures, err, tol_s
