"""The block diagrams of the heave control system, drawn: Figs 2.3, 2.5, 2.6, 7.1 and 7.10.

The thesis's figures are lost (captions only), so they are redrawn from the
text that describes them, block for block as
:mod:`hoverlib.craft.control_system` and :func:`hoverlib.craft.heave.closed_loop`
build them.
"""

from __future__ import annotations

from hoverlib.ledger.diagrams import Canvas

__all__ = ["DIAGRAMS", "block_diagram"]


#: The thesis figure each drawing of :func:`block_diagram` redraws.
DIAGRAMS = {
    "2.3": "the inner loop: servo command to cushion pressure, closed by the pressure transducer",
    "2.5": "the craft-cushion dynamics: cushion pressure from the blade angle and the waves, to heave acceleration",
    "2.6": "the overall heave control system: the inner loop plus heave-acceleration feedback",
    "7.1": "the open inner loop of §7.1.1: servo command to blade angle, loop and cushion pressure, no feedback",
    "7.10": "the simplified heave control system of §7.1.4: the flat plate (Eq 7.11) with acceleration "
    "feedback through the first-order actuation lag (hoverlib.craft.heave.closed_loop)",
}


def _inner_loop(c: Canvas, y: float, out_label: str, tap_x: float, out_to: float) -> None:
    """Fig 2.3's blocks: command junction, G_alpha, G_alphaL, G_LC, and the pressure feedback k_p G_T."""
    c.junction(1.0, y, [((-0.28, 0.2), "+"), ((0.25, -0.32), "−")])
    c.arrow((0.1, y), (0.83, y), "d")
    c.box(2.3, y, r"$G_\alpha(s)$")
    c.arrow((1.17, y), (1.65, y), "u")
    c.box(4.1, y, r"$G_{\alpha L}(s)$")
    c.arrow((2.95, y), (3.45, y), r"$\alpha$")
    c.box(5.9, y, r"$G_{LC}(s)$")
    c.arrow((4.75, y), (5.25, y), r"$P_L$")
    c.arrow((6.55, y), (out_to, y), out_label)
    c.box(5.9, y - 1.3, r"$k_p\,G_T(s)$")
    c.line((tap_x, y), (tap_x, y - 1.3), (6.55, y - 1.3))
    c.line((5.25, y - 1.3), (1.0, y - 1.3))
    c.arrow((1.0, y - 1.3), (1.0, y - 0.17))


def _craft_cushion(c: Canvas, x0: float, y: float, out_to: float) -> None:
    """Fig 2.5's blocks: the cushion-pressure junction fed by G_hc (waves), then G_ch to the heave acceleration."""
    c.junction(x0, y, [((-0.3, 0.22), "+"), ((0.22, 0.3), "+")])
    c.box(x0, y + 1.5, r"$G_{hc}(s)$")
    c.arrow((x0, y + 2.15), (x0, y + 1.85), r"$h_w$", where=(0.35, 0.0))
    c.arrow((x0, y + 1.15), (x0, y + 0.17), r"$P_{hc}$", where=(0.4, 0.0))
    c.box(x0 + 1.8, y, r"$G_{ch}(s)$")
    c.arrow((x0 + 0.17, y), (x0 + 1.15, y), r"$P_c$")
    c.arrow((x0 + 2.45, y), (out_to, y), r"$\ddot h$")


def _open_inner_loop(c: Canvas, y: float) -> None:
    """Fig 7.1: the forward path of Fig 2.3 with every identified signal taken off (§7.1.1)."""
    c.arrow((0.1, y), (0.95, y), "u")
    c.box(1.7, y, r"$G_\alpha(s)$" + "\n(Eq 7.1)", h=0.9)
    c.box(3.9, y, r"$G_{\alpha L}(s)$" + "\n(Eq 7.2)", h=0.9)
    c.arrow((2.35, y), (3.25, y), r"$\alpha$")
    c.box(6.1, y, r"$G_{LC}(s)$" + "\n(Eq 7.3)", h=0.9)
    c.arrow((4.55, y), (5.45, y), r"$P_L$")
    c.arrow((6.75, y), (7.7, y), r"$P_c$")
    for x, name in ((2.8, r"$\alpha$"), (5.0, r"$P_L$"), (7.2, r"$P_c$")):
        c.arrow((x, y), (x, y - 1.0))
        c.ax.text(x, y - 1.25, "record " + name, ha="center", fontsize=8)


def _simplified_heave_loop(c: Canvas, y: float) -> None:
    """Fig 7.10: ``u = r - K lag f(y)`` around the flat plate, the waves entering as Eq 7.4's forcing."""
    c.junction(1.0, y, [((-0.28, 0.2), "+"), ((0.25, -0.32), "−")])
    c.arrow((0.1, y), (0.83, y), "r")
    c.junction(3.2, y, [((-0.28, 0.2), "+"), ((0.22, 0.3), "+")])
    c.arrow((1.17, y), (3.03, y), "u")
    c.box(3.2, y + 1.5, r"$2\zeta\omega_n s + \omega_n^2$", w=1.9)
    c.arrow((3.2, y + 2.25), (3.2, y + 1.85), r"$h_w$", where=(0.35, 0.0))
    c.arrow((3.2, y + 1.15), (3.2, y + 0.17))
    # a fraction and its caption as two texts, one above the other: as one two-line text they overlapped
    c.box(5.3, y, "", w=2.6, h=1.3)
    plate = r"$\dfrac{s^2}{s^2 + 2\zeta\omega_n s + \omega_n^2}$"
    c.ax.text(5.3, y + 0.2, plate, ha="center", va="center", fontsize=10)
    c.text(5.3, y - 0.43, "flat plate (Eq 7.11)", fontsize=9)
    c.arrow((3.37, y), (4.0, y))
    c.arrow((6.6, y), (8.2, y), r"$\ddot h$")
    c.box(5.3, y - 1.6, "", w=2.2, h=1.2)
    c.ax.text(5.3, y - 1.42, r"$K\,\dfrac{p}{s + p}$", ha="center", va="center", fontsize=10)
    c.text(5.3, y - 1.98, "gain, actuation lag", fontsize=9)
    c.line((7.5, y), (7.5, y - 1.6), (6.4, y - 1.6))
    c.line((4.2, y - 1.6), (1.0, y - 1.6))
    c.arrow((1.0, y - 1.6), (1.0, y - 0.17))


def block_diagram(ax=None, *, part: str = "2.6", title: str = ""):
    """Draw the block diagram of Fig 2.3, 2.5, 2.6, 7.1 or 7.10 (``part``) with matplotlib; returns the axes.

    Boxes are the blocks of :func:`hoverlib.craft.control_system.inner_loop`,
    :func:`~hoverlib.craft.control_system.craft_cushion` and
    :func:`~hoverlib.craft.control_system.heave_control_system`; circles are summing junctions (a minus sign
    marks negative feedback). Fig 2.6 outlines the two sub-diagrams it contains
    with dashed (Fig 2.3) and dotted (Fig 2.5) frames, readable in greyscale.
    Fig 7.1 is the open forward path of Fig 2.3 whose signals §7.1.1 records;
    Fig 7.10 is the loop of :func:`hoverlib.craft.heave.closed_loop` (the lag in the
    feedback path, ``u = r - K p/(s+p) h''``), with the waves ``h_w`` entering
    as the forcing of Eq 7.4. Both thesis figures are lost (captions only), so
    they are redrawn from the text.
    The drawing has no title by default: the page's caption names the thesis
    figure (:func:`hoverlib.ledger.plotting.thesis_figure`).

    Raises
    ------
    ValueError
        for a ``part`` that is not one of :data:`DIAGRAMS`.
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    if part not in DIAGRAMS:
        raise ValueError(f"part must be one of {sorted(DIAGRAMS)} (the thesis figure), got {part!r}")
    width = {"2.3": 8.0, "2.5": 6.0, "2.6": 12.2, "7.1": 8.0, "7.10": 8.6}[part]
    height = {"2.5": 3.4, "7.1": 2.8}.get(part, 4.2)
    if ax is None:
        _, ax = plt.subplots(figsize=(11 * width / 12.2, height))
    c = Canvas(ax, fontsize=10, box_size=(1.3, 0.7))
    ax.set_aspect("equal")
    ax.axis("off")
    y = 3.0
    if part == "2.3":
        ax.set_xlim(0, width)
        ax.set_ylim(1.0, 4.0)
        _inner_loop(c, y, r"$P_c$", tap_x=7.0, out_to=7.8)
    elif part == "7.1":
        ax.set_xlim(0, width)
        ax.set_ylim(1.4, 3.7)
        _open_inner_loop(c, y)
    elif part == "7.10":
        ax.set_xlim(0, width)
        ax.set_ylim(0.7, 5.5)
        _simplified_heave_loop(c, y)
    elif part == "2.5":
        ax.set_xlim(0, width)
        ax.set_ylim(2.3, 5.4)
        c.arrow((0.2, y), (1.33, y), r"$P_{c\alpha}$")
        _craft_cushion(c, 1.5, y, out_to=5.6)
    else:
        ax.set_xlim(0, width)
        ax.set_ylim(-0.2, 5.2)
        _inner_loop(c, y, r"$P_{c\alpha}$", tap_x=8.1, out_to=7.23)
        _craft_cushion(c, 7.4, y, out_to=11.6)
        # acceleration feedback
        c.box(5.9, 0.5, r"$k_a\,G_A(s)$")
        c.line((10.9, y), (10.9, 0.5), (6.55, 0.5))
        c.line((5.25, 0.5), (0.6, 0.5), (0.6, 2.2), (0.88, 2.2))
        c.arrow((0.88, 2.2), (0.92, 2.85))
        ax.text(0.35, 2.3, "−", fontsize=9)
        ax.add_patch(Rectangle((0.45, 1.25), 7.3, 2.3, fill=False, ls="--", lw=0.8))
        ax.text(0.5, 3.62, "inner loop (Fig. 2.3)", fontsize=8)
        ax.add_patch(Rectangle((6.85, 2.45), 3.2, 2.6, fill=False, ls=":", lw=1.0))
        ax.text(8.5, 2.55, "craft-cushion (Fig. 2.5)", fontsize=8, ha="center")
    if title:
        ax.set_title(title, fontsize=11)
    return ax
