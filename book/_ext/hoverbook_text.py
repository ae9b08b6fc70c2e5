"""TeX to plain text, for the places that cannot typeset mathematics.

A browser tab's title, a print header, the search index's titles and the
search snippets show text, not MathJax. :func:`tex_to_text` turns the small
TeX of the book's headings (Greek letters, sub- and superscripts, ``\\times``,
``\\frac``, accents) into Unicode: ``\\Delta P_c/\\Delta\\alpha`` -> ``ΔPc/Δα``,
``1.4\\times10^5`` -> ``1.4×10⁵``. It is for short titles, not a TeX engine:
an unknown command loses its backslash and keeps its name.
"""

from __future__ import annotations

import re
import unicodedata

__all__ = ["tex_to_text", "text_with_math"]

GREEK = {
    name: chr(code)
    for name, code in [
        ("alpha", 0x3B1), ("beta", 0x3B2), ("gamma", 0x3B3), ("delta", 0x3B4), ("epsilon", 0x3B5),
        ("varepsilon", 0x3B5), ("zeta", 0x3B6), ("eta", 0x3B7), ("theta", 0x3B8), ("iota", 0x3B9),
        ("kappa", 0x3BA), ("lambda", 0x3BB), ("mu", 0x3BC), ("nu", 0x3BD), ("xi", 0x3BE), ("pi", 0x3C0),
        ("rho", 0x3C1), ("sigma", 0x3C3), ("tau", 0x3C4), ("upsilon", 0x3C5), ("phi", 0x3C6),
        ("varphi", 0x3C6), ("chi", 0x3C7), ("psi", 0x3C8), ("omega", 0x3C9), ("Gamma", 0x393),
        ("Delta", 0x394), ("Theta", 0x398), ("Lambda", 0x39B), ("Xi", 0x39E), ("Pi", 0x3A0),
        ("Sigma", 0x3A3), ("Phi", 0x3A6), ("Psi", 0x3A8), ("Omega", 0x3A9),
    ]
}  # fmt: skip
SYMBOLS = {
    "times": "×", "cdot": "·", "le": "≤", "leq": "≤", "ge": "≥", "geq": "≥", "ne": "≠", "neq": "≠",
    "approx": "≈", "sim": "~", "pm": "±", "infty": "∞", "to": "→", "rightarrow": "→", "partial": "∂",
    "circ": "°", "deg": "°", "dots": "…", "ldots": "…", "cdots": "⋯", "lvert": "|", "rvert": "|",
    "vert": "|", "mid": "|", "quad": " ", "qquad": " ", "prime": "′", "sqrt": "√", "sum": "Σ",
    "int": "∫", "lbrace": "{", "rbrace": "}", "%": "%", ",": " ", ";": " ", "!": "", " ": " ",
}  # fmt: skip
ACCENTS = {"dot": "\u0307", "ddot": "\u0308", "bar": "\u0304", "overline": "\u0304", "hat": "\u0302",
           "tilde": "\u0303", "vec": "\u20d7", "underline": "\u0332"}  # fmt: skip
STYLES = {"mathrm", "mathit", "mathbf", "mathsf", "mathtt", "text", "textrm", "operatorname", "mathcal",
          "boldsymbol", "left", "right", "big", "Big", "bigl", "bigr", "displaystyle"}  # fmt: skip
SUPER = dict(zip("0123456789+-−=()niTt", "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁻⁼⁽⁾ⁿⁱᵀᵗ", strict=True))
SUB = dict(zip("0123456789+-=()aehijklmnoprstuvx", "₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓ", strict=True))


def _group(s: str, i: int) -> tuple[str, int]:
    """The argument at ``s[i]``: a braced group or one character (a command counts as one)."""
    while i < len(s) and s[i] == " ":
        i += 1
    if i >= len(s):
        return "", i
    if s[i] == "{":
        depth, j = 1, i + 1
        while j < len(s) and depth:
            depth += {"{": 1, "}": -1}.get(s[j], 0)
            j += 1
        return s[i + 1 : j - 1], j
    if s[i] == "\\":
        m = re.match(r"\\([A-Za-z]+|.)", s[i:])
        return m.group(0), i + len(m.group(0))
    return s[i], i + 1


def _script(text: str, table: dict[str, str], mark: str) -> str:
    if text and all(c in table for c in text):
        return "".join(table[c] for c in text)
    return text if len(text) == 1 else f"{mark}({text})" if mark == "^" else text


def tex_to_text(tex: str) -> str:
    """``tex`` (TeX maths, no delimiters) as plain Unicode text.

    >>> tex_to_text(r"\\Delta P_c/\\Delta\\alpha")
    'ΔPc/Δα'
    >>> tex_to_text(r"1.4\\times10^5"), tex_to_text(r"\\frac{a}{b}"), tex_to_text(r"\\dot X_1")
    ('1.4×10⁵', 'a/b', 'Ẋ₁')
    """
    out: list[str] = []
    i = 0
    while i < len(tex):
        c = tex[i]
        if c == "\\":
            m = re.match(r"\\([A-Za-z]+|.)", tex[i:])
            name = m.group(1)
            i += len(m.group(0))
            if name in GREEK:
                out.append(GREEK[name])
            elif name in SYMBOLS:
                out.append(SYMBOLS[name])
            elif name in ("frac", "tfrac", "dfrac"):
                num, i = _group(tex, i)
                den, i = _group(tex, i)
                n, d = tex_to_text(num), tex_to_text(den)
                out.append(f"{n}/{d}" if len(n) == 1 and len(d) <= 2 else f"({n})/({d})")
            elif name in ACCENTS:
                arg, i = _group(tex, i)
                text = tex_to_text(arg)
                out.append(text + ACCENTS[name] if len(text) == 1 else text)
            elif name in STYLES:
                continue
            else:
                out.append(name)
        elif c in "^_":
            arg, i = _group(tex, i + 1)
            out.append(_script(tex_to_text(arg), SUPER if c == "^" else SUB, c))
        elif c in "{}$":
            i += 1
        elif c == "~":
            out.append("\u00a0")
            i += 1
        else:
            out.append(c)
            i += 1
    return unicodedata.normalize("NFC", re.sub(r" {2,}", " ", "".join(out)))


_INLINE = re.compile(r"\\\((.+?)\\\)|\$([^$]+)\$")


def text_with_math(text: str) -> str:
    """``text`` with every ``\\(...\\)`` or ``$...$`` span replaced by :func:`tex_to_text` of it."""
    return _INLINE.sub(lambda m: tex_to_text(m.group(1) or m.group(2)), text)
