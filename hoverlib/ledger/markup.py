"""Ledger text and numbers as HTML for the book's pages: typeset ASCII maths, row anchors, numbers.

:func:`label_html` turns the ASCII maths of ledger text (``P_c``, ``tau_C1``,
``s^2``) into spans MathJax typesets; :func:`row_anchor` is the scorecard's
anchor of a ledger row (an injective mapping of ids); :func:`number_html`
shows scientific notation as a power of ten. :mod:`hoverlib.ledger.report`
re-exports the first two.
"""

from __future__ import annotations

import html
import re

__all__ = ["label_html", "row_anchor", "number_html"]

_GREEK = ("alpha beta gamma delta epsilon zeta eta theta lambda mu nu xi pi rho sigma tau phi chi psi omega "
          "Gamma Delta Theta Lambda Sigma Phi Psi Omega").split()  # fmt: skip
_GREEK_RE = "|".join(sorted(_GREEK, key=len, reverse=True))
#: ASCII maths in ledger text: a Greek name or symbol with a subscript (P_c, tau_C1, G_alphaL), a power
#: (s^2, |M|^2), or a Greek name alone
_SUBSCRIPT = rf"d?(?:{_GREEK_RE}|[A-Za-z])_[A-Za-z0-9]+"
#: a polynomial in s as the ledger writes it: "s^2+95.74s+135590", "(s+13.2)"
_POLY = r"s\^\d(?:[+\-]\d[\d.]*s(?:\^\d)?)*(?:[+\-]\d[\d.]*)?(?![\w.])|\(s[+\-]\d[\d.]*\)"
_ASCII_MATH = re.compile(
    rf"(?<![A-Za-z\\])(?:{_POLY}|\((?:[^()]*?{_SUBSCRIPT}[^()]*?)\)\^-?\d+(?:/\d+)?|{_SUBSCRIPT}"
    rf"|(?:\|[A-Za-z ]+\||[A-Za-z0-9.]*[A-Za-z)])\^-?\d+(?:/\d+)?|d?(?:{_GREEK_RE}))(?![A-Za-z0-9])"
)


def _tex_of(token: str) -> str:
    def greek(t: str) -> str:
        return re.sub(rf"({_GREEK_RE})", r"\\\1 ", t).strip()

    if re.fullmatch(_POLY, token):
        return re.sub(r"\^(\d)", r"^{\1}", token)
    m = re.fullmatch(r"\((.*)\)\^(-?\d+(?:/\d+)?)", token)
    if m:  # a bracketed product with a power: "(L_h C_h)^-1/2"
        inner = re.sub(_SUBSCRIPT, lambda s: _tex_of(s.group(0)), m[1]).replace(" ", r"\,")
        return rf"\left({inner}\right)^{{{m[2]}}}"
    m = re.fullmatch(r"(.+?)_([A-Za-z0-9]+)", token)
    if m:
        sub = m[2] if m[2] in _GREEK else greek(m[2])
        if sub.isalpha() and len(sub) > 2 and "\\" not in sub:
            sub = rf"\mathrm{{{sub}}}"  # a word: "dP_down"
        return f"{greek(m[1])}_{{{sub if m[2] not in _GREEK else greek(m[2])}}}"
    m = re.fullmatch(r"(.+)\^(-?\d+(?:/\d+)?)", token)
    if m:
        return f"{greek(m[1])}^{{{m[2]}}}"
    return greek(token)


def label_html(text: str) -> str:
    """Ledger text (a quantity, a source) as HTML, its ASCII maths typeset by MathJax.

    ``"tau_C1 = v_1 tau_C"`` -> ``\\(\\tau_{C1}\\) = \\(v_{1}\\) \\(\\tau_{C}\\)``, each span of
    class ``math`` (the book's pages typeset it); the rest of the text is escaped.

    >>> label_html("P_c < 1").replace("math notranslate nohighlight", "math")
    '<span class="math">\\\\(P_{c}\\\\)</span> &lt; 1'
    """
    out, last = [], 0
    text = " ".join(str(text).split())
    for m in _ASCII_MATH.finditer(text):
        out.append(html.escape(text[last : m.start()]))
        out.append(f'<span class="math notranslate nohighlight">\\({html.escape(_tex_of(m.group(0)))}\\)</span>')
        last = m.end()
    out.append(html.escape(text[last:]))
    return "".join(out)


def row_anchor(row_id: str) -> str:
    """The scorecard's HTML anchor of ledger row ``row_id``: ``scorecard.html#<anchor>`` lands on the row.

    Letters, digits, ``_`` and ``.`` stand for themselves; ``-`` is ``-m``, ``+`` is ``-p`` and any
    other character ``-x`` and its four hex digits, so the mapping is injective (one anchor, one id):

    >>> row_anchor("ch5.t5_1.Q.h+5.a20"), row_anchor("ch5.t5_1.Q.h-5.a20")
    ('row-ch5.t5_1.Q.h-p5.a20', 'row-ch5.t5_1.Q.h-m5.a20')
    """
    if not isinstance(row_id, str) or not row_id:
        raise ValueError(f"a ledger row id is a non-empty string, got {row_id!r}")

    def esc(c: str) -> str:
        if re.fullmatch(r"[A-Za-z0-9_.]", c):
            return c
        return {"-": "-m", "+": "-p"}.get(c, f"-x{ord(c):04x}")

    return "row-" + "".join(esc(c) for c in row_id)


def number_html(cell: str) -> str:
    """A number for the page: scientific notation as ``4.44×10⁻⁵`` (in a ``<sup>``), the tolerance set apart."""
    value, sep, pm = cell.partition(" ± ")

    def sci(v: str) -> str:
        m = re.fullmatch(r"([-+−]?[\d.]+)[eE]([-+]?)0*(\d+)", v)
        if not m:
            return html.escape(v)
        sign = "−" if m[2] == "-" else ""
        return f"{m[1]}×10<sup>{sign}{m[3]}</sup>"

    out = sci(value)
    if sep:
        out += f'<span class="pm"> ± {sci(pm)}</span>'
    return out
