"""Chapter 9's claims and their verdicts, and the key results of its page (the page pattern).

:data:`CLAIMS` are the statements of the thesis's Chapter 9 (and the ride-comfort aim
of its Summary, which Chapter 9 is where the thesis would have to show it), each with
the ledger rows that judge it or, where no number settles it, the errata entry or page
section that argues it. :data:`KEY_ROWS` are the rows of the page's "Key results" box.
The page shows them with ``ch9.LEDGER.claims(ch9.CLAIMS, inputs)`` and
``ch9.LEDGER.key_results(ch9.KEY_ROWS, inputs)``.
"""

from __future__ import annotations

from hoverlib.ledger.claims import Claim

__all__ = ["CLAIMS", "KEY_ROWS"]

CLAIMS: tuple[Claim, ...] = (
    Claim(
        "Read into the ISO 2631 (1974) chart, the heave acceleration over the 10 ft waves (Fig 6.4) is lowered by "
        "the control, which so improves the ride (§9.1.2, Fig 9.1)",
        rows=("ch9.fig9_1.exposure.model.off", "ch9.fig9_1.exposure.model.on"),
        why="On the thesis's models at model scale the allowed exposure rises from about 18 min to about 1 h (on "
        "levels mostly unverified); at full scale the motion lies below 1 Hz, outside the 1974 curves",
        errata="errata-ch9-fig-9-1-scale",
    ),
    Claim(
        "The Output-to-Input criterion (Eqs 9.1-9.2) sets no acceptable level by itself: it must be used with an "
        "absolute standard (Fig 9.2)",
        verdict="rebuilt only",
        section="ch9-output-to-input",
        why="The transfer chain gives the response spectrum, whose rms is the D_i of Eq 9.3; only a limit makes it "
        "a verdict",
    ),
    Claim(
        "A ride discomfort index D_i (Eq 9.3), after the aircraft specification MIL-A-8892, can be the hovercraft's "
        "ride comfort specification (§9.1.3)",
        verdict="misprint",
        errata="errata-eq-9-3-form",
        why="As printed the root is inside the integral and the upper limit is f for f_t; corrected, it is the "
        "weighted rms of the response",
    ),
    Claim(
        "Table 9.2 gives the limits of the ride discomfort index",
        verdict="not reproduced",
        errata="errata-ch9-table-9-2",
        why="It prints exposure times and probabilities of exceeding a turbulence intensity, and no D_i value",
    ),
    Claim(
        "The optimum control of Chapter 8 improves ride comfort (Summary; §1.3.4)",
        rows=(
            "ch9.eq9_3.D_i.b4.on",
            "ch9.eq9_3.D_i.b4.wiener",
            "ch9.eq9_3.lag.D_i.b4.wiener",
            "ch9.eq9_3.lag.unstable_count",
            "ch9.eq9_3.noise.b4.wiener",
        ),
        section="ch9-lag",
        why="With no actuator it has a third of the thesis controller's D_i; with Eq 7.12's own actuation lag it is "
        "worse than no control, four of its eight sea-state designs go unstable, and its measurement noise "
        "outweighs the sea",
    ),
    Claim(
        "At 5200 rpm, against the design speed of 7000 rpm, the fan delivers much less air than planned (§9.2.1)",
        rows=("ch9.s9_2_1.flow_ratio", "ch9.s9_2_1.pressure_ratio"),
        why="By the fan laws, 26 % less flow and 45 % less pressure at the same blade angle",
    ),
    Claim(
        "About its 10-12 deg operating point the fan can lower the cushion pressure more than it can raise it "
        "(§9.2.1, Fig 9.6)",
        rows=("ch9.s9_2_1.asymmetry.height", "ch9.s9_2_1.asymmetry.gap"),
        why="In Table 5.1 a -5 deg step lowers P_c 1.8 times (fixed nominal height) and 1.3 times (fixed gap) as "
        "much as a +5 deg step raises it",
    ),
    Claim(
        "A faster fan, its operating point moved into the linear region at the same cushion pressure, would remove "
        "the asymmetry (§9.2.1)",
        verdict="rebuilt only",
        section="ch9-operating-point",
        why="Near 7 deg the authority would be more than twice as large and nearly symmetric, but only if the blade "
        "oscillation below 5 deg is also cured",
    ),
    Claim(
        "The blade-section test at 30.5 m/s on the 0.065 m chord ran at a Reynolds number of 10^6 (§9.2.1)",
        rows=("ch9.s9_2_1.reynolds",),
        errata="errata-ch9-reynolds",
        why="V c / nu is 1.4 x 10^5 at any air temperature",
    ),
)
"""The statements of Chapter 9, in the thesis's order, and where the book judges each."""

KEY_ROWS: tuple[str, ...] = (
    "ch9.fig9_1.exposure.model.off",
    "ch9.fig9_1.exposure.model.on",
    "ch9.eq9_3.D_i.b4.off",
    "ch9.eq9_3.D_i.b4.on",
    "ch9.eq9_3.D_i.b4.wiener",
    "ch9.eq9_3.lag.D_i.b4.wiener",
    "ch9.s9_2_1.asymmetry.height",
    "ch9.s9_2_1.reynolds",
)
"""The rows of the page's "Key results" box."""
