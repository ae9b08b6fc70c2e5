"""The Chapter 7 page's claims and verdicts, its key results, and the rows each section shows.

:data:`CLAIMS` are the statements of thesis Chapter 7 in its order, each with the ledger
rows that judge it (the verdict is read from their statuses) or, for a statement no
number settles, the verdict argued in its errata entry. :data:`KEY_ROWS` are the rows of
the "Key results" box; :data:`SECTION_ROWS` the few rows each section of the page
compares. The page shows them with ``ch7.LEDGER.claims(ch7.CLAIMS, inputs)``,
``ch7.LEDGER.key_results(ch7.KEY_ROWS, inputs)`` and
``ch7.compare(ch7.SECTION_ROWS[...], inputs)``; every row is compared on the Scorecard.
"""

from __future__ import annotations

from hoverlib.ledger.claims import Claim

__all__ = ["CLAIMS", "KEY_ROWS", "SECTION_ROWS"]

_EQ7_1 = ("zero", "pole_real_1", "pole_real_2", "quad_1_s", "quad_1_const", "quad_2_s", "quad_2_const")
_EQ7_2_3 = (
    "eq7_2.pole_real", "eq7_2.zero_slow", "eq7_2.zero_real", "eq7_2.zero_quad_s", "eq7_2.zero_quad_const",
    "eq7_2.pole_quad_s", "eq7_2.pole_quad_const", "eq7_3.zero", "eq7_3.pole_quad_s", "eq7_3.pole_quad_const",
    "eq7_3.rise_time",
)  # fmt: skip
_EQ7_10 = tuple(
    f"eq7_10.{t}.{q}" for t in ("fig7_7a", "fig7_7b", "fig7_7c") for q in ("quad_s", "quad_const", "pole_real")
)


def _ids(*names: str) -> tuple[str, ...]:
    return tuple(f"ch7.{n}" for n in names)


CLAIMS: tuple[Claim, ...] = (
    Claim(
        "G_alpha (Eq 7.1), a 6th-order model after the UWIST servo model, matches the blade-angle trace (Fig 7.2)",
        rows=(*_ids(*(f"eq7_1.{q}" for q in _EQ7_1)), "ch7.eq7_1.order"),
        why="a random-input record determines all seven factors (errors of a few tenths of a per cent at "
        "2 % noise), for the stated hold",
    ),
    Claim(
        "G_alphaL and G_LC (Eqs 7.2-7.3) are identified from one servo step, three traces at once (Fig 7.3)",
        rows=_ids(*_EQ7_2_3),
        why="the step determines the slow pole 12.3, the slowest zero and the lag of G_LC; the fast factors "
        "change the traces by less than the noise",
        errata="errata-ch7-undetermined",
    ),
    Claim(
        "the lumped-parameter model of Appendix A is too fast: 10 times the time constant (Fig 7.4)",
        rows=_ids("fig7_4.tau_ratio_appA", "fig7_4.tau_ratio_appA_gauge", "fig7_4.tau_ratio"),
        why="Appendix A's model with rigid walls is 16 times faster (0.85 with Eq A8 as printed); "
        "Appendix B's simple lumped model is 47 times faster",
        errata="errata-fig-7-4-ten-times",
    ),
    Claim(
        "from six releases, zeta from C_rise is almost twice zeta from C_drop, omega_n unchanged (Fig 7.5)",
        rows=_ids("fig7_5.zeta_ratio", "fig7_5.wn_ratio"),
        why="holds for fits over each release's first swing (1.9); a linear fit to a whole record gives 1.25",
        errata="errata-fig-7-5-window",
    ),
    Claim(
        "this non-linearity leads to a loss of heave height over the waves (§7.1.2)",
        rows=_ids("height_loss.open_arm", "height_loss.open_resonance", "height_loss.harmonic_error"),
        why="an exact identity: the craft rides lower in proportion to C_rise - C_drop and to the mean gap speed",
        section="ch7-height-loss",
    ),
    Claim(
        "Eq 7.9 fitted to the heave displacement gives C(s) = (s+1000)(s^2+9.6s+576); pressure and "
        "acceleration give the same (Fig 7.7)",
        rows=_ids(*_EQ7_10),
        why="the pair is determined by each trace, the pole at 1000 by none; pressure and acceleration are "
        "the same evidence",
        errata="errata-eq-7-10-pole-1000",
    ),
    Claim(
        "the pole at s = -1000 has no significant effect (Fig 7.8)",
        rows=_ids("fig7_8.pole_effect", "fig7_8.phase_at_arm", "fig7_8.distance_ratio"),
        why="to first order in s/1000 Eq 7.9 with Eq 7.10 is the flat plate with the same pair",
        section="ch7-fig-7-8",
    ),
    Claim(
        "the flat plate, by the same procedure, gives s^2+10.92s+676 (Eq 7.11); the resemblance to Eq 7.10 "
        "proves it adequate (Fig 7.9)",
        rows=_ids("eq7_11.same_record.quad_const", "eq7_11.quad_s", "eq7_11.quad_const"),
        why="fitted to the record Eq 7.10 matches, the flat plate returns s^2+9.57s+575, not 676; a surrogate "
        "built from Eq 7.11 recovers Eq 7.11 and cannot see the gap",
        errata="errata-eq-7-11-same-record",
    ),
    Claim(
        "the damping ratio from Eq 7.11 is 0.22, in the middle of Fig 7.5's range",
        rows=("ch7.eq7_11.zeta",),
        why="10.92 / (2 x 26) = 0.21",
        errata="errata-eq-7-11-zeta",
    ),
    Claim(
        "over the 10 ft waves the craft-cushion dynamics are insignificant and drop out of the loop (§7.1.4)",
        verdict="ambiguous",
        why="|G_ch| is 1.000 at the encounter frequency, but its phase lag is 17 degrees",
        errata="errata-ch7-gch-insignificant",
    ),
    Claim(
        "the closed loop over the 10 ft waves is identified as (s+10.0)(s^2+14s+380) (Eq 7.12, Fig 7.11)",
        rows=_ids("eq7_12.lag_pole", "eq7_12.quad_s", "eq7_12.quad_const"),
        why="a surrogate simulated from Eq 7.12 (a series lag times a quadratic) returns it: identifiability only, "
        "for no loop of Fig 7.10 produces it (next claim)",
    ),
    Claim(
        "the root locus (Fig 7.12): the loop moves zeta from 0.22 to 0.36 and omega_n from 26.0 to 19.5 rad/s",
        rows=_ids("eq7_11.wn", "eq7_12.zeta", "eq7_12.wn", "fig7_12.accel_lag.zeta", "fig7_12.accel_lag.wn",
                  "fig7_12.accel_lag.real_pole", "fig7_12.pair_only.real_pole"),  # fmt: skip
        why="0.36 and 19.5 follow from Eq 7.12, and the loop does raise zeta and lower omega_n; but no gain or lag "
        "reaches Eq 7.12: its s coefficient 520 is below 676 + 10.92p for every lag p",
        errata="errata-fig-7-12-locus",
    ),
    Claim(
        "an increase in zeta would minimise the height loss, which justifies Fig 6.3 (§7.1.4)",
        verdict="not reproduced",
        why="only a symmetric added damping lowers the loss; scaled damping, a softer cushion and the loop of "
        "Fig 7.12 at 25 ft/s raise it",
        errata="errata-ch7-height-loss-zeta",
    ),
    Claim(
        "over the 3.3 ft waves the pitching spoils the start of the trace; sampling from A the flat plate "
        "matches (Figs 7.13-7.15)",
        rows=_ids("fig7_15.quad_s", "fig7_15.quad_const", "fig7_13.misfit_ratio"),
        why="summing the cost from A recovers Eq 7.11; so does the record cut at A if its initial state is "
        "estimated",
        errata="errata-fig-7-15-reading",
    ),
    Claim(
        "the pitching lasts L = 4.125 ft, which approximates to the cushion length (Fig 7.14)",
        rows=_ids("s7_1_5.L_vs_cushion_length", "s7_1_5.L_wavelengths"),
        why="the cushion is 4.71 ft long; 4.125 ft is exactly 1.25 wavelengths of the 3.3 ft train",
        errata="errata-ch7-pitch-distance",
    ),
    Claim(
        "G_ch is second order, omega_n 75.0 rad/s and zeta 0.7, from both experiments (Figs 7.16-7.17)",
        rows=_ids("fig7_16.wn", "fig7_16.zeta", "fig7_17.wn", "fig7_17.zeta"),
        why="both records determine the pair within 1 %",
    ),
)

#: the rows of the page's "Key results" box: what a reader should remember
KEY_ROWS: tuple[str, ...] = _ids(
    "eq7_10.fig7_7a.pole_real",
    "fig7_4.tau_ratio_appA",
    "fig7_5.zeta_ratio",
    "eq7_11.same_record.quad_const",
    "eq7_11.zeta",
    "eq7_12.quad_const",
    "fig7_12.accel_lag.zeta",
    "height_loss.proportional_ratio",
)

#: the few rows each section of the page compares (its argument's rows; the rest are on the Scorecard)
SECTION_ROWS: dict[str, tuple[str, ...]] = {
    "eq7_1": _ids("eq7_1.zero", "eq7_1.quad_1_s", "eq7_1.quad_1_const"),
    "eq7_2_3": _ids("eq7_2.pole_real", "eq7_2.zero_slow", "eq7_3.rise_time"),
    "fig7_4": _ids("fig7_4.tau_ratio_appA", "fig7_4.tau_ratio_appA_gauge", "fig7_4.tau_ratio"),
    "fig7_5": _ids("fig7_5.zeta_ratio", "fig7_5.wn_ratio", "fig7_5.zeta_ratio_whole"),
    "eq7_10": _ids("eq7_10.fig7_7a.quad_s", "eq7_10.fig7_7a.quad_const", "eq7_10.fig7_7a.pole_real"),
    "fig7_8": _ids("fig7_8.pair_wn", "fig7_8.pole_effect", "fig7_8.pole_drop_effect"),
    "eq7_11": _ids("eq7_11.quad_const", "eq7_11.same_record.quad_const", "eq7_11.zeta"),
    "eq7_12": _ids("eq7_12.quad_s", "eq7_12.quad_const", "fig7_12.accel_lag.zeta", "fig7_12.accel_lag.wn",
                   "fig7_12.pair_only.real_pole"),  # fmt: skip
    "height_loss": _ids("height_loss.proportional_ratio", "height_loss.symmetric_ratio", "height_loss.softer_ratio",
                        "height_loss.loop_ratio"),  # fmt: skip
    "fig7_15": _ids("fig7_15.quad_s", "fig7_15.quad_const", "fig7_13.quad_const_start"),
    "fig7_16_17": _ids("fig7_16.wn", "fig7_16.zeta", "fig7_17.wn", "fig7_17.zeta"),
}
