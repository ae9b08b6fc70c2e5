"""The Chapter 6 page's claims and verdicts, key results and the rows each section compares."""

from __future__ import annotations

from hoverlib.ledger.claims import Claim

__all__ = [
    "CLAIMS",
    "KEY_ROWS",
    "SECTION_ROWS",
]


# --------------------------------------------------------------------------- the page's claims and key results

CLAIMS: tuple[Claim, ...] = (
    Claim(
        "with the cushion-pressure loop alone the blade angle moves from 12 to 7 degrees and the craft settles "
        "lower, h_L = h_E - h_B, because P_c = f(alpha, h) (§6.1.1, Eqs 6.1-6.2, Fig 6.2)",
        rows=("ch6.eq6_2.h_L.hE+2", "ch6.eq6_2.h_L.hE+4", "ch6.eq6_2.h_L.hE+6"),
        why="Table 5.1 gives a loss of 2.5-25 mm at the same pressure, the order of the hover gap; the thesis "
        "prints neither h_E nor h_L",
        section="ch6-inner-loop",
    ),
    Claim(
        "with the acceleration loop the heave acceleration over the 10 ft waves falls by up to 40 % rms "
        "(§6.1.2, Figs 6.3-6.4)",
        rows=(
            "ch6.fig6_4.reduction.nearest",
            "ch6.fig6_4.reduction.pair",
            "ch6.fig6_4.reduction.series",
            "ch6.fig6_4.reduction_field.nearest",
            "ch6.fig6_4.reduction_field.pair",
        ),  # fmt: skip
        why="the arm speed is not printed: the loops of Fig 7.10 give 40-50 % at the 39-45 ft/s of the arm's "
        "field, -11 to 7 % at the earth-gravity 22-26 ft/s; only the series reading, no loop, gives 40 % there",
        errata="errata-ch6-forty-percent",
    ),
    Claim(
        "the mean level of heave height dropped with the control on, possibly through a non-linear damping (§6.1.2)",
        verdict="rebuilt only",
        why="the damping of Eqs 7.6-7.8 deepens the loss where the loops hardly attenuate (below 33-35 ft/s) and "
        "reduces it where they reach 40 %: no speed gives both with a loop",
        section="ch6-mean-height",
    ),
    Claim(
        "D_aero depends on P_c, so at a constant Froude number the drag with the control on and off can be "
        "compared; the control cuts the drag by 22.4 % (§6.1.3, Eqs 6.4-6.5, Fig 6.6)",
        rows=("ch6.eq6_5.pc_ratio", "ch6.eq6_4.drag_reduction"),
        why="with the cushion carrying the craft (W = P_c A_e), D_aero is the profile drag and does not depend "
        "on P_c: Eqs 6.4-6.5 explain none of the 22.4 %",
        errata="errata-ch6-drag",
    ),
)

#: the rows of the page's "Key results" box
KEY_ROWS: tuple[str, ...] = (
    "ch6.eq6_2.h_L.hE+4",
    "ch6.fig6_4.reduction.nearest",
    "ch6.fig6_4.reduction.series",
    "ch6.fig6_4.reduction_field.nearest",
    "ch6.fig6_4.band40_low.nearest",
    "ch6.eq6_4.drag_reduction",
)

#: the few rows each section of the page compares
SECTION_ROWS: dict[str, tuple[str, ...]] = {
    "h_L": ("ch6.eq6_2.h_L.hE+2", "ch6.eq6_2.h_L.hE+4", "ch6.eq6_2.h_L.hE+6"),
    "forty": ("ch6.fig6_4.reduction.nearest", "ch6.fig6_4.reduction.pair", "ch6.fig6_4.reduction.series",
              "ch6.fig6_4.max.nearest", "ch6.fig6_4.band40_low.nearest", "ch6.fig6_4.band40_high.nearest"),
    "drag": ("ch6.eq6_5.pc_ratio", "ch6.eq6_4.drag_reduction"),
}  # fmt: skip
