"""Captioned figures for the book pages: the one figure convention (CONTRIBUTING.md, "Figures").

A page shows a figure by ending its plotting cell with::

    plotting.thesis_figure(fig, "7.12", "Root locus plot of heave control system",
                           evidence="thesis data", note="from the characteristic equation Eq 7.12")

which displays the figure and, under it, its caption. In the built book the
``hoverlib-figure`` directive of ``book/_ext/hoverbook.py`` turns the two
outputs into one real captioned figure (``<figure>`` with ``<figcaption>``),
with the label ``fig-7-12`` for cross-references (``{ref}`fig-7-12```), the
caption as the image's alt text, and an entry the scope list test can check.
In Jupyter the caption shows as text under the image.

The caption names the thesis figure and how it was rebuilt:

``"thesis data"``
    "Fig. 5.1 rebuilt from the thesis's data: ..." (printed tables and equations);
``"surrogate"``
    "Fig. 7.2 rebuilt from a surrogate experiment: ..." (simulated traces);
``"diagram"``
    "Fig. 2.3 redrawn: ..." (a block diagram or sketch).

The figure itself carries no title naming the thesis figure (that is the
caption's job), and its lines must stay distinguishable in greyscale: lines
of one axes that share a marker and a line style must differ clearly in
lightness (:func:`greyscale_problems`). Either rule broken raises
``ValueError`` naming the axes and the lines.

Figures are saved for the width they are shown at: a PNG at :data:`DENSITY`
times the CSS pixel density (:data:`DPI` dots per inch, so that a figure of 7
inches is declared 672 CSS pixels wide and drawn with 1344), and no text below
:data:`MIN_FONT_PT` points at that size (smaller text is raised to it). The
page declares the drawn width (the book's extension reads it from the PNG) and
links the image to its full-size file. A figure wider than the text column
(:data:`COLUMN_INCHES`) is shrunk by the browser, and its text with it: draw it
narrower, or stack its panels.

Only text (the caption) and the PNG go into the notebook, so nbval compares
the caption and never the pixels.
"""

from __future__ import annotations

import base64
import io
import math
import re
import struct

from matplotlib.colors import to_rgb
from matplotlib.figure import Figure

__all__ = [
    "EVIDENCE",
    "DENSITY",
    "DPI",
    "MIN_FONT_PT",
    "COLUMN_INCHES",
    "caption_text",
    "greyscale_problems",
    "readable_text",
    "figure",
    "thesis_figure",
]

#: device pixels per CSS pixel of a saved PNG (a 2x, "retina", image)
DENSITY = 2
#: dots per inch of a saved PNG: CSS's 96 pixels per inch at DENSITY, so points in the figure are points on the page
DPI = 96 * DENSITY
#: the smallest text a figure may carry, in points at its drawn (declared) size
MIN_FONT_PT = 9.0
#: the width of the book's text column at a 1280 px window, in inches at 96 CSS px per inch (672 px)
COLUMN_INCHES = 7.0

EVIDENCE = {
    "thesis data": "rebuilt from the thesis's data",
    "surrogate": "rebuilt from a surrogate experiment",
    "diagram": "redrawn",
}
"""How a figure was rebuilt -> the words of its caption (and of the scope list's status)."""

_NUMBER = re.compile(r"^\d+\.\d+[a-e]?$")
_LABEL = re.compile(r"^[a-z][a-z0-9\-]*$")
_FIG_IN_TITLE = re.compile(r"\bFig(?:ure)?\.? ?\d+\.\d+", re.I)
#: two lines of one axes with the same marker and line style must differ at least this much in lightness (0..1)
MIN_LIGHTNESS_STEP = 0.12


def _lightness(colour: object) -> float:
    r, g, b = to_rgb(colour)
    return 0.299 * r + 0.587 * g + 0.114 * b  # luma, as a greyscale print renders it


def greyscale_problems(fig: Figure) -> list[str]:
    """Why ``fig`` would not read in greyscale: pairs of labelled lines told apart only by hue.

    Two lines of one axes, both with a legend label, that share marker and line
    style and whose lightness differs by less than :data:`MIN_LIGHTNESS_STEP`
    are indistinguishable once printed in grey. Returns one message per pair.
    """
    problems = []
    for k, ax in enumerate(fig.axes):
        lines = [ln for ln in ax.get_lines() if not ln.get_label().startswith("_")]
        for i, a in enumerate(lines):
            for b in lines[i + 1 :]:
                same_style = a.get_marker() == b.get_marker() and a.get_linestyle() == b.get_linestyle()
                if same_style and abs(_lightness(a.get_color()) - _lightness(b.get_color())) < MIN_LIGHTNESS_STEP:
                    problems.append(
                        f"axes {k}: lines {a.get_label()!r} and {b.get_label()!r} differ only in hue "
                        f"(same marker {a.get_marker()!r}, line style {a.get_linestyle()!r}): give each its own marker "
                        "or line style"
                    )
    return problems


def readable_text(fig: Figure, min_pt: float = MIN_FONT_PT) -> float:
    """Raise every visible text of ``fig`` below ``min_pt`` points to ``min_pt``; return the smallest size left."""
    from matplotlib.text import Text

    sizes = []
    for t in fig.findobj(Text):
        if not t.get_visible() or not t.get_text().strip():
            continue
        if t.get_fontsize() < min_pt:
            t.set_fontsize(min_pt)
        sizes.append(float(t.get_fontsize()))
    return min(sizes) if sizes else min_pt


#: the PNG text chunk that records the smallest text of a drawing, in points (the book's extension reads it)
FONT_KEY = "hoverlib:min-font-pt"


def _png(fig: Figure, smallest: float | None = None) -> bytes:
    buf = io.BytesIO()
    # the smallest text goes into the PNG (never compared by nbval), not into the compared caption text
    meta = {FONT_KEY: f"{math.floor(10 * smallest + 1e-6) / 10:.1f}"} if smallest else None
    fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight", metadata=meta)  # tight, as the inline backend
    return buf.getvalue()


def _drawn(fig: Figure) -> tuple[bytes, float]:
    """The PNG of ``fig`` with no text below what reads at 9 pt as shown, and its smallest text (pt).

    A figure up to a third wider than the column is shown shrunk to it (still above
    three quarters of its drawn width), so its text is drawn larger by as much;
    larger text can widen the drawing, so the width is measured again.
    """
    smallest = readable_text(fig)
    png = _png(fig)
    for _ in range(3):
        width_in = struct.unpack(">I", png[16:20])[0] / DPI
        # rounded up to a tenth of a point, so that the text shown is never a rounding below MIN_FONT_PT
        need = math.ceil(10 * MIN_FONT_PT * min(max(width_in / COLUMN_INCHES, 1.0), 4 / 3)) / 10
        if smallest >= need:
            break
        smallest = readable_text(fig, need)
        png = _png(fig)
    return _png(fig, smallest), smallest


def _check_figure(fig: Figure) -> None:
    if not isinstance(fig, Figure):
        raise ValueError(f"expected a matplotlib Figure, got {type(fig).__name__}")
    if not fig.axes:
        raise ValueError("the figure has no axes: nothing to show")
    titles = [fig.get_suptitle()] + [ax.get_title() for ax in fig.axes]
    for t in titles:
        if _FIG_IN_TITLE.search(t or ""):
            raise ValueError(
                f"the plot title {t!r} names a thesis figure: put it in the caption (thesis_figure), not in the plot"
            )
    problems = greyscale_problems(fig)
    if problems:
        raise ValueError("the figure does not read in greyscale: " + "; ".join(problems))


def caption_text(number: str, title: str, evidence: str, note: str = "") -> str:
    """The caption of a rebuilt thesis figure: ``"Fig. 7.2 rebuilt from a surrogate experiment: <title>. <note>"``."""
    if not _NUMBER.match(str(number)):
        raise ValueError(f"thesis figure number {number!r} is not like '7.12' or '5.3a'")
    if evidence not in EVIDENCE:
        raise ValueError(f"evidence {evidence!r} is not one of {sorted(EVIDENCE)}")
    title = (title or "").strip().rstrip(".")
    if not title:
        raise ValueError("a figure caption needs a title (the thesis's caption of the figure)")
    text = f"Fig. {number} {EVIDENCE[evidence]}: {title}."
    if note.strip():
        text += " " + note.strip()
    return text


def _show(fig: Figure, caption: str, name: str, alt: str | None, item: str | None, evidence: str | None) -> None:
    import matplotlib.pyplot as plt
    from IPython.display import display

    if not _LABEL.match(name):
        raise ValueError(f"figure label {name!r}: use lower case letters, digits and '-', e.g. 'fig-7-12'")
    if "\n" in caption or "```" in caption:
        raise ValueError("a caption is one paragraph without code fences")
    alt = (alt or re.sub(r"[*_`$\\{}]", "", caption)).replace("\n", " ")
    png_bytes, _ = _drawn(fig)
    options = [f":name: {name}", f":alt: {alt}", f":density: {DENSITY}"]
    if item:
        options.insert(1, f":item: {item}")
        options.insert(2, f":evidence: {evidence}")
    directive = "```{hoverlib-figure}\n" + "\n".join(options) + "\n" + caption + "\n```"
    png = base64.b64encode(png_bytes).decode("ascii")
    display({"image/png": png, "text/plain": repr(fig)}, raw=True)
    plt.close(fig)  # shown once, here; the inline backend would show it again at the end of the cell
    display({"text/markdown": directive, "text/plain": caption}, raw=True)


def figure(fig: Figure, caption: str, *, name: str, alt: str | None = None) -> None:
    """Show ``fig`` with ``caption`` under it, as a captioned figure labelled ``name`` (not a thesis figure).

    Parameters
    ----------
    fig : matplotlib Figure
    caption : str
        One paragraph of MyST markdown (math allowed).
    name : str
        The label for ``{ref}`` cross-references (lower case, digits, ``-``).
    alt : str, optional
        Alternative text of the image; default the caption without markup.

    Raises
    ------
    ValueError
        if the figure has no axes, a plot title names a thesis figure, lines
        differ only in hue, or the label or caption is malformed.
    """
    _check_figure(fig)
    if not caption.strip():
        raise ValueError("a figure needs a caption")
    _show(fig, caption.strip(), name, alt, None, None)


def thesis_figure(
    fig: Figure,
    number: str,
    title: str,
    *,
    evidence: str,
    note: str = "",
    name: str | None = None,
    alt: str | None = None,
) -> None:
    """Show ``fig`` as the rebuild of thesis figure ``number``, captioned and labelled ``fig-<number>``.

    Parameters
    ----------
    fig : matplotlib Figure
    number : str
        The thesis's figure number, ``"7.12"``, ``"5.3a"``.
    title : str
        The thesis's caption of that figure (or a shortened form of it).
    evidence : {"thesis data", "surrogate", "diagram"}
        How it was rebuilt (see :data:`EVIDENCE`); also the scope list's status.
    note : str, optional
        A sentence after the title: what differs from the thesis's figure, what
        the markers are.
    name : str, optional
        The label; default ``fig-7-12`` (``fig-5-3a``).
    alt : str, optional
        Alternative text of the image; default the caption.

    Raises
    ------
    ValueError
        as :func:`figure`, or for a malformed number or an unknown evidence.
    """
    _check_figure(fig)
    caption = caption_text(number, title, evidence, note)
    label = name or "fig-" + str(number).replace(".", "-")
    _show(fig, caption, label, alt, f"Fig {number}", evidence)
