"""The Chapter 8 page's claims and verdicts and its key results (CONTRIBUTING, "The page pattern").

:data:`CLAIMS` lists what §§8.0-8.1.4 state, in the thesis's order, each with the ledger
rows that judge it (the verdict is read from their statuses) or, for a statement no
printed number settles, a verdict argued in an errata entry or a labelled section of
the page. :data:`KEY_ROWS` are the rows of the page's "Key results" box.
"""

from __future__ import annotations

from hoverlib.chapters.ch8.sea import TABLE_8_1_ROWS
from hoverlib.chapters.ch8.table8_2 import TABLE_8_2_ROWS
from hoverlib.chapters.ch8.table8_3 import TABLE_8_3_ROWS
from hoverlib.ledger.claims import Claim

__all__ = ["CLAIMS", "KEY_ROWS"]

CLAIMS: tuple[Claim, ...] = (
    Claim(
        "The design minimises the mean-square heave acceleration g (§8.0).",
        verdict="not reproduced",
        errata="errata-ch8-g-displacement",
        why="P(s) is h/h_w with P(0) = 1 and D v is the wave elevation, so g = P(u + D v) is the heave "
        "displacement; an acceleration output would have zero gain at DC.",
    ),
    Claim(
        "The control optimisation is Wiener's filter problem with phi_p = |PD|² and the noise spectrum of "
        "Eq 8.12 (§8.1.2).",
        verdict="misprint",
        errata="errata-ch8-eq8-10-12-bracket",
        why="Eqs 8.10 and 8.12 misplace the bracket of the λ term; Eq 8.14 and Table 8.3 have it right.",
    ),
    Claim(
        "The optimal closed loop is H = PP*DD*/(ψψ*) (Eq 8.13, Eq G8).",
        verdict="misprint",
        errata="errata-ch8-t8-3-formulas",
        why="Its two forms disagree, and the first is Eq G8, the unrealisable two-sided filter; the realisable "
        "optimum takes the causal part.",
    ),
    Claim(
        "The sea is the Pierson–Moskowitz spectrum with A = 4.894 and B = 3.1094/h_w² (Eq 8.15).",
        rows=("ch8.eq8_15.A", "ch8.eq8_15.B"),
        errata="errata-ch8-eq8-15-convention",
        why="A is 2πα g_n², the per-hertz constant; B is 0.2 % off the value that makes h_w the "
        "significant height.",
    ),
    Claim(
        "Table 8.1 lists the Eq 8.19 filter fitted to Eq 8.15 by Eq 8.17a, Beaufort 4-11 (§8.1.3).",
        rows=TABLE_8_1_ROWS,
        errata="errata-ch8-eq8-17a-criterion",
        why="Refitted by the amplitude error over 0-2.27 rad/s, Beaufort 4-10 agree; Eq 8.17a as printed never "
        "comes within 9 %; Beaufort 11 is off.",
    ),
    Claim(
        "Table 8.2 gives |D(jω)| of the Beaufort-4 sea and |P(jω)| of Eq 7.9 (§8.1.4).",
        rows=TABLE_8_2_ROWS,
        errata="errata-ch8-table8-2-p",
        why="|D| follows Eq 8.19 to about 1 %; |P| is a flat plate with ζ = 0.16, lighter than any damping "
        "the thesis prints.",
    ),
    Claim(
        "The controller is designed for a Beaufort-4 sea with Eq 7.9 as the plant (§8.1.4).",
        verdict="ambiguous",
        errata="errata-ch8-time-axis",
        why="The design puts the model-scale plant (heave mode 26 rad/s) and the full-scale sea (peak 1.2 rad/s) "
        "on one time axis, and says so nowhere.",
    ),
    Claim(
        "Table 8.3 computes |H|², phi_u and the controller gain in dB (§8.1.4).",
        rows=TABLE_8_3_ROWS,
        errata="errata-ch8-t8-3-formulas",
        why="Each column follows its printed header, with slips in single cells and rounded working values.",
    ),
    Claim(
        "A Bode plot of Table 8.3's dB column (Fig 8.2) gives the controller (§8.1.4).",
        verdict="not reproduced",
        errata="errata-ch8-fig8-2",
        why="At λ = 0 the column is 20 log₁₀|D(jω)| identically: the Bode plot of the sea filter, the "
        "spectrum of u, not a controller.",
    ),
    Claim(
        "From that plot, C(s) = Ks²/(s + 1.4)⁴ (Eq 8.17b).",
        rows=("ch8.eq8_17b.a",),
        errata="errata-ch8-fig8-2",
        why="A least-squares fit of the form to the printed column gives a = 1.3 ± 0.2 rad/s, but misses its peak "
        "by 14 dB.",
    ),
    Claim(
        "With K = 0.0001 the controller has little effect, with K = 1 g is greatly reduced, with K = 100 "
        "further: the design is effective and sound (Figs 8.3-8.5).",
        rows=("ch8.fig8_3.g_ratio", "ch8.fig8_4.g_ratio", "ch8.fig8_5.g_ratio"),
        section="ch8-simulations",
        why="The rms of g falls by 0 %, 10 % and 66 %: K = 1 is no great reduction, and the exact optimum "
        "removes 82 %.",
    ),
    Claim(
        "With the actuator lag the responses are influenced, but adjusting k can improve them (Fig 8.6).",
        verdict="not reproduced",
        errata="errata-ch8-fig8-6",
        why="With the lag 10/(s + 10) the loop at K = 100 is unstable (largest stable K 79.6); K = 35 is the best, "
        "leaving 30 % of the rms.",
    ),
    Claim(
        "The transducer noise is 0.001 mV (§8.1.4).",
        verdict="ambiguous",
        errata="errata-ch8-m-noise",
        why="Table 8.3 uses it as the power |M|² = 0.001 in no unit of g; it sets the optimum's floor.",
    ),
    Claim(
        "Design for a worst case and use that controller over a range of sea states (§8.1.4).",
        verdict="rebuilt only",
        section="ch8-sea-states",
        why="The Beaufort-11 design carries across Beaufort 4-11 within 46 % of each optimum; but Beaufort 11 is "
        "far outside an amphibious craft's operating envelope.",
    ),
    Claim(
        "Gain scheduling, model-reference and self-tuning control may suit the problem better (Fig 8.7).",
        verdict="rebuilt only",
        section="ch8-adaptive",
        why="Described in words only; the book redraws the three schemes and builds the gain schedule.",
    ),
)

#: The rows of the page's "Key results" box.
KEY_ROWS: tuple[str, ...] = (
    "ch8.eq8_15.A",
    "ch8.t8_2.D.w1",
    "ch8.t8_2.P.w26",
    "ch8.t8_3.gain_dB.w1",
    "ch8.eq8_17b.a",
    "ch8.fig8_6.K_max",
    "ch8.wiener.g_ratio_lam",
)
