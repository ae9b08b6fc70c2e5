"""Chapter 10: each conclusion of the thesis with the ledger rows that bear on it.

The conclusions are the thesis's own sentences (§10.0), with two modelling
conclusions of Chapters 2 and 7 that the appendices test; each names the book
pages and the ledger-id prefixes of the rows that support, qualify or
contradict it. Everything the Chapter 10 page prints is generated from
``data/thesis_values.csv`` when the page runs, so it stays true as rows are
added (the page is re-executed with the scorecard):

* :func:`evidence` counts each conclusion's rows by status;
* :func:`summary` writes each conclusion with its pages, its counts and the
  book's reading, whose numbers are the rebuilt values of named ledger rows
  (placeholders ``{row id}`` in :attr:`Conclusion.reading`, printed as
  :func:`hoverlib.ledger.report.compare` prints them);
* :func:`flagged_summary` lists the errata entries of the rows that qualify or
  contradict a conclusion;
* :func:`uncovered` names the ledger rows no conclusion claims (a test keeps it
  empty, so a chapter that lands must say which conclusion its rows bear on).

The page pattern's two opening tables come from here too: :data:`CLAIMS` (the
thesis's conclusions, each with the rows of any chapter that judge it) make
:func:`claims`, read from the whole book's checked card
(:func:`hoverlib.book.replication.check_all`), and :data:`KEY_ROWS` the
"Key results" box (:func:`key_results`). :func:`chapter_verdicts` gives the
book's verdict on each chapter and appendix with its rows' counts, and
:func:`ledger_sentence` the ledger's totals (:func:`hoverlib.book.replication.summary`,
:func:`~hoverlib.book.replication.slips`).

No ledger row of its own.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from typing import ClassVar

import pandas as pd

from hoverlib import ledger
from hoverlib.book import replication
from hoverlib.book.replication import by_chapter, by_chapter_groups
from hoverlib.ledger import claims as ledger_claims
from hoverlib.ledger.claims import Claim
from hoverlib.ledger.report import format_card
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = [
    "Inputs",
    "Conclusion",
    "CONCLUSIONS",
    "FLAGGING",
    "MarkdownText",
    "conclusion",
    "rows_for",
    "evidence",
    "flagged",
    "flagged_summary",
    "key_rows",
    "reading",
    "summary",
    "uncovered",
    "CLAIMS",
    "KEY_ROWS",
    "claims",
    "key_results",
    "CHAPTER_VERDICTS",
    "chapter_verdicts",
    "ledger_sentence",
    "by_chapter",
    "by_chapter_groups",
]


@dataclass(frozen=True)
class Conclusion:
    """One conclusion: its text, the pages that rebuild its evidence, the ledger-id prefixes, the book's reading.

    ``reading`` may name ledger rows as ``{row id}`` (``{ch7.fig7_4.tau_ratio_appA}``);
    :func:`reading` replaces each by the row's rebuilt value.
    """

    key: str
    text: str
    pages: tuple[str, ...]
    prefixes: tuple[str, ...]
    reading: str


CONCLUSIONS = (
    Conclusion(
        "system",
        "A heave control system, using an active-fan as its control element, for amphibious hovercraft has been "
        "developed. Tests on an experimental craft, conducted on the Cranfield Whirling-Arm facility, show that "
        "substantial reductions in the heave acceleration experienced over waves are possible and that this is "
        "achieved with a simultaneous reduction in craft drag.",
        ("ch05_static_measurements", "ch06_system_performance", "ch07_dynamic_analysis", "ch02_control_philosophy"),
        ("ch5.", "ch6.", "ch7.eq7_12", "ch7.fig7_12", "ch7.height_loss", "ch2.G_ch", "ch2.s2_2", "ch7.s7_1_4"),
        "The 40 % and the 22.4 % are measurements whose traces were never printed, so the book can test them only "
        "against the thesis's own models. The identified closed loop, Eq 7.12, has the damping ratio the thesis "
        "states ({ch7.eq7_12.zeta}), but no gain of the acceleration loop of Fig 7.10 reaches it: the nearest point "
        "of its root locus has a damping ratio of {ch7.fig7_12.accel_lag.zeta}. Over three 10 ft waves at 25 ft/s "
        "the loop nearest Eq 7.12 reduces the rms heave acceleration by {ch6.fig6_4.reduction.nearest} %, the loop "
        "with Eq 7.12's pair by {ch6.fig6_4.reduction.pair} % (negative: it amplifies), and only Eq 7.12 read as a "
        "series lag, which is not a loop, by {ch6.fig6_4.reduction.series} %. The nearest loop reaches 40 % between "
        "{ch6.fig6_4.band40_low.nearest:g} and {ch6.fig6_4.band40_high.nearest:g} ft/s; the arm speed is not printed. "
        "Once the cushion carries the craft, Eqs 6.4-6.5 explain {ch6.eq6_4.drag_reduction} % of the 22.4 % drag "
        "reduction: at a fixed weight the cushion pressure would have to rise {ch6.eq6_5.pc_ratio} times. The "
        "fan-craft system the tests rest on is the one of Chapter 5, whose static characteristics (Table 5.1) are "
        "among these rows.",
    ),
    Conclusion(
        "identification",
        "The extensive parameter identification of control sub-systems was used to construct a full mathematical "
        "model of the controlled craft.",
        ("ch03_parameter_identification", "ch07_dynamic_analysis", "appD_time_domain", "appE_powell"),
        ("ch3.", "ch7.eq7_", "ch7.fig7_", "appD.", "appE."),
        "Surrogate experiments (the thesis's own models simulated with seeded noise) recover most printed models "
        "from the experiments described, which shows that those models are identifiable, not that they agree with "
        "the measurements. Several fast factors of Eqs 7.2-7.3 and the 1000 rad/s pole of Eq 7.10 are not "
        "determined by the experiments described (the *not identifiable* rows).",
    ),
    Conclusion(
        "physics",
        "(§2.2.1, §7.1.1) Mathematical modelling of the inner loop proved inadequate: the lumped model is too fast "
        "and the transmission-line time lags are under-estimated, so the transfer functions were identified.",
        ("appA_lumped_parameter", "appB_transmission_line", "ch02_control_philosophy"),
        ("appA.", "appB.", "ch7.fig7_4"),
        "Evaluated in the rigid-wall limit with the absolute pressure in Eq A8, Appendix A's model is "
        "{ch7.fig7_4.tau_ratio_appA} times faster than the identified response (thesis: 10 times); a wall bulk "
        "modulus of {appA.beta_el_required} Pa, the order of the loop's inflation pressure, closes the gap, which "
        "supports the thesis's diagnosis that the unknown wall elasticity is what the model misses. Appendix B's "
        "first- and second-order models are lead networks with no lag at all, and its simple lumped model is "
        "{appB.time_lag.simple_ratio} times too fast. Table A's resistances are in kilogram-force units; its derived "
        "entries follow from its printed inputs entry by entry, with the misprints and near misses counted here.",
    ),
    Conclusion(
        "compressibility",
        "(§2.3.1, §7.1.3) The compressibility pole is far from the origin and has no significant effect; the "
        "flat-plate model is adequate for the 10 ft waves.",
        ("appC_heave_motion", "appF_modified_heave", "ch07_dynamic_analysis", "ch02_control_philosophy"),
        ("appC.", "appF.", "ch7.eq7_10", "ch7.eq7_11", "ch7.fig7_8", "ch2.froude"),
        "Eq 7.10 maps, through Eq F.1, onto a cushion volume of {appF.V_c.measured_area} m^3, against "
        "{appF.V_c.geometric_plus_loop} m^3 for the cushion plus plenum box and loop; but its 1000 rad/s pole is not "
        "identifiable from the experiments described, and with it neither is that volume. The static heave "
        "stiffness of Table 5.1 gives {appC.static_wn} rad/s over every printed height (Chapter 5's fit "
        "about the hover height reads a stiffer craft), against the identified 26.0 rad/s (the thesis does not "
        "relate them). Read as a fit to the same record, the thesis's flat-plate check of Eq 7.11 cannot hold: on a "
        "surrogate of Eq 7.10's record the flat plate returns a constant of {ch7.eq7_11.same_record.quad_const} "
        "rad^2/s^2 against Eq 7.11's 676 (judged *ambiguous*: the thesis may have fitted another run). In §2.3.1, "
        "with an unscaled atmosphere the model's adiabatic stiffness is n to the power "
        "{ch2.froude.C_B_error_exponent:+g} "
        "times the correctly scaled one (n the length scale), not n to the power -2: the printed exponent is that of "
        "the required scaling law. Either way the model's compressibility pole lies far out, as the thesis concludes.",
    ),
    Conclusion(
        "wiener",
        "Using the technique of Wiener optimal filtering theory, the results from the computer simulation are "
        "encouraging.",
        ("ch08_future_design", "appG_wiener"),
        ("ch8.", "appG."),
        "The design's output g is the heave displacement per unit wave height (the plant has unit gain at rest), "
        "not the acceleration. The controller the thesis reads off its Bode plot, C(s) = K s^2/(s + a)^4 with "
        "a = {ch8.eq8_17b.a} rad/s refitted (thesis: 1.4), brings the rms of g to {ch8.fig8_5.g_ratio} of the open "
        "loop at K = 100 without the actuator lag. With the lag 10/(s + 10) of Eq 7.12 the loop is unstable above "
        "K = {ch8.fig8_6.K_max}, so the K = 100 of Fig 8.6 is unstable; the best K then gives "
        "{ch8.fig8_6.ratio_opt}. The exact, realisable Wiener optimum gives {ch8.wiener.g_ratio_lam}, but it too "
        "leaves the lag out, and it puts the model-scale plant and the full-scale sea on one time axis. Appendix G's "
        "solution G8 is the two-sided filter, which violates its own realisability condition G5 (on Chapter 8's "
        "problem its error is {appG.g8.ch8.two_sided} against the realisable {appG.g8.ch8.realisable}); most "
        "misprints here are intermediate entries of Tables 8.1-8.3.",
    ),
    Conclusion(
        "ride",
        "This technique is capable of being taken further and applied to the specific problem of ride quality and "
        "passenger comfort.",
        ("ch09_system_synthesis",),
        ("ch9.",),
        "The thesis prints no ride number; these are the book's, under the assumptions of Chapter 9. At Beaufort 4 "
        "the ride discomfort index (Eq 9.3 corrected) is {ch9.eq9_3.D_i.b4.off} m/s^2 for the uncontrolled craft, "
        "{ch9.eq9_3.D_i.b4.on} m/s^2 with the thesis's controller (which carries the actuation lag of Eq 7.12) and "
        "{ch9.eq9_3.D_i.b4.wiener} m/s^2 with the exact Wiener optimum, which has no actuator. With the same lag in "
        "its loop the optimum's index is {ch9.eq9_3.lag.D_i.b4.wiener} m/s^2, worse than no control, and "
        "{ch9.eq9_3.lag.unstable_count:g} of its eight sea-state designs go unstable; its own measurement noise "
        "adds {ch9.eq9_3.lag.noise.b4.wiener} m/s^2 more. At model scale over the 10 ft waves the ISO 2631 (1974) "
        "fatigue-decreased-proficiency boundary allows {ch9.fig9_1.exposure.model.off} h of exposure with the "
        "control off and {ch9.fig9_1.exposure.model.on} h with it on (on levels mostly unverified). The chapter's "
        "one checkable number, the blade-section Reynolds number, is a misprint ({ch9.s9_2_1.reynolds} for the "
        "printed 10^6).",
    ),
    Conclusion(
        "scope",
        "The present research is confined to the longitudinal motion only; a full-scale system should include the "
        "dynamics in six degrees of freedom, with special attention to pitching, and possibly a compartmentalised "
        "cushion with synchronised fans.",
        ("ch07_dynamic_analysis", "ch04_model_and_rigs", "ch09_system_synthesis"),
        ("ch7.fig7_13", "ch7.fig7_15", "ch7.s7_1_5", "ch4.", "ch9.scaling"),
        "A recommendation rather than a result: the pitching transient over the 3.3 ft waves (Figs 7.13, 7.15) is "
        "the thesis's only evidence of motion outside heave. At full scale the 0.19-scale model is a "
        "{ch4.scale.full_mass} t craft whose flat-plate heave mode lies at {ch9.scaling.f_heave_full} Hz.",
    ),
)
"""The conclusions of Chapter 10, in the thesis's order, with the §2/§7 modelling conclusions added."""

#: the statuses that qualify or contradict a conclusion (each with an errata entry or a surrogate caveat)
FLAGGING = ("misprint", "not reproduced", "not identifiable", "ambiguous")

_PLACEHOLDER = re.compile(r"\{([A-Za-z][\w.+\-]*)(?::([^{}]+))?\}")


class MarkdownText(str):
    """Text that a notebook shows as MyST markdown (its plain-text form, for nbval, is the same text)."""

    def _repr_markdown_(self) -> str:
        return str(self)

    def __repr__(self) -> str:
        return str(self)


def conclusion(key: str) -> Conclusion:
    """The conclusion of :data:`CONCLUSIONS` named ``key`` (``"system"``, ``"wiener"``, ...).

    Raises
    ------
    KeyError
        for an unknown key (the message lists the known ones).
    """
    for c in CONCLUSIONS:
        if c.key == key:
            return c
    raise KeyError(f"no conclusion {key!r}; the conclusions are {[c.key for c in CONCLUSIONS]}")


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Chapter 10 page's inputs (``data/parameters.csv``, notebook ``ch10_conclusions``)."""

    NOTEBOOK: ClassVar[str] = "ch10_conclusions"
    count_surrogate_rows: bool


_LEDGER_COLUMNS = ["id", "source", "evidence", "status", "errata"]


def _as_conclusion(c: Conclusion | str) -> Conclusion:
    if isinstance(c, str):
        c = conclusion(c)
    if not isinstance(c, Conclusion):
        raise ValueError(f"expected a Conclusion or its key, got {type(c).__name__}")
    return c


def rows_for(c: Conclusion | str, rows: pd.DataFrame | None = None, *, inputs: Inputs | None = None) -> pd.DataFrame:
    """The ledger rows whose id starts with one of ``c.prefixes`` (surrogate rows only if ``inputs`` count them).

    ``c`` is a :class:`Conclusion` or its key; ``rows`` a ledger (default: the
    ledger); ``inputs`` the page's (default: :meth:`Inputs.build`). A row may bear
    on more than one conclusion.

    Raises
    ------
    KeyError
        for an unknown conclusion key.
    ValueError
        if ``c`` is neither, or ``rows`` lacks a column the page shows.
    """
    c = _as_conclusion(c)
    led = ledger.load_ledger() if rows is None else rows
    missing = [k for k in _LEDGER_COLUMNS if k not in led.columns]
    if missing:
        raise ValueError(f"the ledger lacks column(s) {missing}")
    keep = led["id"].str.startswith(c.prefixes)
    if not (Inputs.build() if inputs is None else inputs).count_surrogate_rows:
        keep &= led["evidence"] != "surrogate"
    return led.loc[keep, _LEDGER_COLUMNS]


@functools.cache
def evidence(inputs: Inputs) -> pd.DataFrame:
    """Per conclusion: the number of ledger rows in each status (columns in the vocabulary's order)."""
    led = ledger.load_ledger()
    rows = {}
    for c in CONCLUSIONS:
        r = rows_for(c, led, inputs=inputs)
        counts = r["status"].value_counts()
        rows[c.key] = {s: int(counts.get(s, 0)) for s in ledger.STATUSES} | {"rows": len(r)}
    return pd.DataFrame(rows).T.rename_axis("conclusion")


def uncovered(rows: pd.DataFrame | None = None) -> list[str]:
    """Ledger ids that no conclusion's prefixes claim (whatever the surrogate parameter)."""
    led = ledger.load_ledger() if rows is None else rows
    prefixes = tuple(p for c in CONCLUSIONS for p in c.prefixes)
    return sorted(led.loc[~led["id"].str.startswith(prefixes), "id"])


def key_rows(c: Conclusion | str) -> list[str]:
    """The ledger ids that ``c``'s reading quotes, in order of appearance."""
    c = _as_conclusion(c)
    out: list[str] = []
    for rid, _ in _PLACEHOLDER.findall(c.reading):
        if rid not in out:
            out.append(rid)
    return out


def _value_text(rid: str, spec: str) -> str:
    """A quoted row's rebuilt value: to three significant figures, or with the format ``spec``."""
    import math

    from hoverlib.ledger import report

    v = float(replication.rebuild(rid))
    if spec:
        return format(v, spec)
    if v == 0 or not math.isfinite(v):
        return report.fmt_sig(v, 3)
    return report.fmt_quantum(v, 10.0 ** (math.floor(math.log10(abs(v))) - 2))


def reading(c: Conclusion | str) -> str:
    """``c.reading`` with each ``{row id}`` replaced by the row's rebuilt value.

    A placeholder ``{row id}`` prints three significant figures; ``{row id:spec}``
    applies the Python format ``spec`` (``{ch2.froude.C_B_error_exponent:+g}``).

    Raises
    ------
    KeyError
        if a quoted row has no rebuild function.
    """
    c = _as_conclusion(c)
    return _PLACEHOLDER.sub(lambda m: _value_text(m.group(1), m.group(2) or ""), c.reading)


def _counts_sentence(counts: pd.Series) -> str:
    parts = [f"{int(counts[s])} *{s}*" for s in ledger.STATUSES if counts.get(s, 0)]
    return f"{int(counts['rows'])} ledger rows: " + ", ".join(parts) + "."


def summary(inputs: Inputs) -> MarkdownText:
    """Each conclusion as MyST markdown: the thesis's words, its pages, its row counts and the book's reading."""
    ev = evidence(inputs)
    blocks = []
    for i, c in enumerate(CONCLUSIONS, 1):
        pages = ", ".join(f"{{doc}}`{p}`" for p in c.pages)
        prefixes = ", ".join(f"`{p}*`" for p in c.prefixes)
        blocks.append(
            f"**{i}. {c.text}**\n\n"
            f"*Pages:* {pages}. *Rows* {prefixes}: {_counts_sentence(ev.loc[c.key])}\n\n"
            f"*Reading:* {reading(c)}"
        )
    return MarkdownText("\n\n".join(blocks))


def flagged(inputs: Inputs) -> pd.DataFrame:
    """The rows that qualify or contradict a conclusion (:data:`FLAGGING` statuses), with their errata entries."""
    led = ledger.load_ledger()
    out = []
    for c in CONCLUSIONS:
        r = rows_for(c, led, inputs=inputs)
        r = r[r["status"].isin(FLAGGING)]
        out.extend(
            {"conclusion": c.key, "id": i, "status": s, "errata": e}
            for i, s, e in zip(r.id, r.status, r.errata, strict=True)
        )
    return pd.DataFrame(out, columns=["conclusion", "id", "status", "errata"]).set_index(["conclusion", "id"])


def flagged_summary(inputs: Inputs, max_ids: int = 3) -> MarkdownText:
    """:func:`flagged` by conclusion, each a MyST table of its errata entries, their statuses and rows (linked)."""
    f = flagged(inputs).reset_index()
    lines: list[str] = []
    for key, c in f.groupby("conclusion", sort=False):
        lines += ["", f"**{key}**", "", "| errata entry | status | rows |", "|---|---|---|"]
        for errata, g in c.groupby("errata", sort=False):
            ids = list(g["id"])
            shown = ", ".join(f"{{row}}`{i}`" for i in ids[:max_ids])  # each linked to its Scorecard row
            if len(ids) > max_ids:
                shown += f" and {len(ids) - max_ids} more"
            entry = f"{{ref}}`{errata}`" if errata else "—"
            lines.append(f"| {entry} | {', '.join(sorted(set(g['status'])))} | {shown} |")
    return MarkdownText("\n".join(lines).strip())


# --------------------------------------------------------------------------- the page pattern: claims, key results

CLAIMS: tuple[Claim, ...] = (
    Claim(
        "Tests on the whirling arm show that the active-fan system substantially reduces the heave acceleration "
        "over waves (§10.0; 'up to 40 % rms', §6.1.2)",
        rows=(
            "ch6.fig6_4.reduction.series",
            "ch6.fig6_4.reduction.nearest",
            "ch6.fig6_4.reduction.pair",
            "ch7.fig7_12.accel_lag.zeta",
        ),
        errata="errata-ch6-forty-percent",
        why="The records are lost; on the thesis's models only Eq 7.12 read as a series lag gives the 40 %, and no "
        "gain of the loop of Fig 7.10 reaches Eq 7.12's damping",
    ),
    Claim(
        "... with a simultaneous reduction in craft drag (§10.0; 22.4 %, §6.1.3)",
        rows=("ch6.eq6_4.drag_reduction",),
        errata="errata-ch6-drag",
        why="Eqs 6.4-6.5 explain none of the 22.4 % once the cushion carries the craft",
    ),
    Claim(
        "The results are not optimum, and even greater reductions in heave acceleration are possible (§10.0)",
        rows=("ch8.fig8_6.K_max", "ch9.eq9_3.D_i.b4.wiener", "ch9.eq9_3.lag.D_i.b4.wiener"),
        why="The printed K = 100 is unstable with the actuator lag; Chapter 8's optimum improves the ride index only "
        "with an actuator faster than Eq 7.12's, which makes it worse than no control",
    ),
    Claim(
        "Parameter identification of the sub-systems gave a full mathematical model of the controlled craft (§10.0)",
        rows=(
            "ch7.eq7_12.lag_pole",
            "ch7.eq7_12.quad_const",
            "ch7.eq7_2.zero_real",
            "ch7.eq7_10.fig7_7a.pole_real",
            "ch7.eq7_11.zeta",
        ),
        errata="errata-ch7-undetermined",
        why="Surrogate experiments show the printed models identifiable from the experiments described, never that "
        "they fit the lost records; fast factors and the 1000 rad/s pole are not determined",
    ),
    Claim(
        "(§2.2.1, §7.1.1) Physical models of the inner loop are inadequate: the lumped model too fast, the "
        "transmission-line lags under-estimated",
        rows=("ch7.fig7_4.tau_ratio_appA", "appB.time_lag.simple_ratio", "appA.beta_el_required"),
        errata="errata-fig-7-4-ten-times",
        why="Too fast by 16 (rigid walls), not 10; Appendix B's models are lead networks with no lag; a compliant "
        "fabric wall closes the gap, as the thesis suspects",
    ),
    Claim(
        "(§2.3.1, §7.1.3) The compressibility pole is far out and of no significant effect; the flat plate is "
        "adequate over the 10 ft waves",
        rows=("ch2.froude.C_B_error_exponent", "ch7.eq7_10.fig7_7b.pole_real", "appF.V_c.measured_area",
              "ch7.eq7_11.same_record.quad_const"),
        errata="errata-eq-7-10-pole-1000",
        why="The pole lies far out, but the experiment cannot say where; §2.3.1's exponent is the scaling law's, "
        "not the error's; fitted to the same record, the flat plate returns Eq 7.10's pair, not Eq 7.11",
    ),
    Claim(
        "Wiener optimal filtering gives encouraging results in the computer simulation (§10.0)",
        rows=("ch8.fig8_5.g_ratio", "ch8.wiener.g_ratio_lam", "appG.g8.ch8.two_sided"),
        errata="errata-ch8-time-axis",
        why="The exact optimum of Chapter 8's problem does better than the printed design, but the problem "
        "minimises the heave displacement, leaves out the actuator lag and mixes two time axes; G8 is two-sided",
    ),
    Claim(
        "The technique can be taken further, to ride quality and passenger comfort (§10.0)",
        rows=(
            "ch9.eq9_3.D_i.b4.off",
            "ch9.eq9_3.D_i.b4.on",
            "ch9.eq9_3.lag.D_i.b4.wiener",
            "ch9.eq9_3.lag.noise.b4.wiener",
            "ch9.s9_2_1.reynolds",
        ),
        why="No ride number is printed; in the book's rebuild the thesis's controller lowers the ride index by a "
        "fifth, and Chapter 8's optimum, with its lag and noise, raises it",
    ),
    Claim(
        "The research covers the longitudinal motion only; a full-scale system needs six degrees of freedom (pitch "
        "above all) and perhaps a compartmentalised cushion with synchronised fans (§10.0)",
        rows=("ch7.fig7_13.misfit_ratio", "ch9.scaling.f_heave_full"),
        why="A recommendation: the pitching transient over the 3.3 ft waves is the thesis's only evidence outside "
        "heave, and no evidence bears on the compartments",
    ),
)
"""The conclusions of §10.0 in the thesis's order (with the §2/§7 modelling conclusions), and the rows judging each."""

KEY_ROWS: tuple[str, ...] = (
    "ch6.fig6_4.reduction.series",
    "ch7.fig7_12.accel_lag.zeta",
    "ch6.eq6_4.drag_reduction",
    "ch7.fig7_4.tau_ratio_appA",
    "ch8.fig8_6.K_max",
    "ch8.wiener.g_ratio_lam",
    "ch9.eq9_3.lag.D_i.b4.wiener",
)
"""The book's headline rows, from the chapters whose conclusions they decide (the "Key results" box)."""


@functools.cache
def _card() -> pd.DataFrame:
    card, failures = replication.check_all()
    if failures:
        raise ValueError(f"the ledger does not pass: {failures[:3]}")
    return card


def claims(inputs: Inputs) -> ledger_claims.ClaimsTable:
    """The claims-and-verdicts table of Chapter 10 (:data:`CLAIMS`), verdicts read from the whole book's card.

    It does not depend on ``count_surrogate_rows``: a surrogate row's verdict is never *reproduced*.
    """
    return ledger_claims.claims_table(CLAIMS, _card())


def key_results(inputs: Inputs) -> ledger_claims.KeyResults:
    """The "Key results" box of Chapter 10: :data:`KEY_ROWS` from several chapters, and a link to the Scorecard.

    :func:`hoverlib.ledger.claims.key_results`; Chapter 10 has no rows of its own, so the
    box links to the whole Scorecard (not a chapter's section) and counts every row.
    """
    card = _card()
    table = format_card(card.set_index("id", drop=False).loc[list(KEY_ROWS)].reset_index(drop=True))
    box = ledger_claims.key_results(table, "10", len(card))
    box.hoverlib_html = box.hoverlib_html.replace(
        f'href="{ledger_claims.scorecard_section("10")}"', f'href="{ledger_claims.SCORECARD}"'
    ).replace("ledger rows of Chapter 10 on the Scorecard", "ledger rows of the book on the Scorecard")
    return box


# --------------------------------------------------------------------------- the book's verdict per chapter

CHAPTER_VERDICTS: tuple[tuple[str, str, str], ...] = (
    ("1", "ch01_introduction", "States the aims; no number to check. Each aim is judged where it is rebuilt."),
    ("2", "ch02_control_philosophy", "The block structure holds with the identified blocks; §2.3.1's error of "
     "an unscaled atmosphere goes as the length scale to the power {ch2.froude.C_B_error_exponent:+g}, not -2."),
    ("3", "ch03_parameter_identification", "A method without numbers: rebuilt as hoverlib.ident, it recovers "
     "Eq 7.1 from a surrogate record; two misprints in its equations."),
    ("4", "ch04_model_and_rigs", "The dimensions and unit pairs check, with three misprints."),
    ("5", "ch05_static_measurements", "Table 5.1 agrees with Eq 5.1 cell by cell but for one misprinted flow; "
     "the effective area is ambiguous."),
    ("6", "ch06_system_performance", "The height loss follows from Table 5.1; the 40 % and 22.4 % rest on lost "
     "records, and the thesis's models give the 40 % only with Eq 7.12 read as a series lag "
     "({ch6.fig6_4.reduction.series} %), the drag reduction not at all."),
    ("7", "ch07_dynamic_analysis", "The printed models are identifiable from the experiments described "
     "(surrogate), their fast factors not; no gain of Fig 7.12's loop reaches Eq 7.12 (damping "
     "{ch7.fig7_12.accel_lag.zeta} at the nearest point)."),
    ("8", "ch08_future_design", "Tables 8.1-8.3 follow their headers, with misprints; Fig 8.2 is the control "
     "signal's Bode plot, not a controller; the design minimises displacement, mixes two time axes and leaves out "
     "the actuator lag, with which K = 100 is unstable (limit {ch8.fig8_6.K_max})."),
    ("9", "ch09_system_synthesis", "On the thesis's models the control improves the ride at model scale; Eq 9.3 "
     "is misprinted, Table 9.2 has no limits; with Eq 7.12's lag Chapter 8's optimum rides worse than no control."),
    ("A", "appA_lumped_parameter", "Evaluable only with stated assumptions: with rigid walls "
     "{ch7.fig7_4.tau_ratio_appA} times too fast, not 10."),
    ("B", "appB_transmission_line", "Table A's derived entries follow from its inputs (kilogram-force units), "
     "with four misprints; its models have no lag, as the thesis says."),
    ("C", "appC_heave_motion", "The derivation holds step by step; the identified 26 rad/s is not the static "
     "stiffness's {appC.static_wn} rad/s over every printed height (stiffer about the hover height), "
     "which the thesis does not relate."),
    ("D", "appD_time_domain", "The transformations are right (misprints in the equations); the realisation's form "
     "decides the numerics. No numbers to check."),
    ("E", "appE_powell", "Step 3's test lacks the square of Powell's; no numbers to check."),
    ("F", "appF_modified_heave", "Eq 7.10 maps onto a cushion volume of {appF.V_c.measured_area} m^3, cushion "
     "plus plenum and loop, through a pole the experiment cannot fix."),
    ("G", "appG_wiener", "G1-G7 hold; G8 is the two-sided filter, not the realisable one."),
)
"""Per chapter or appendix: its ledger ``chapter``, its page, the book's verdict in a line (with placeholders)."""

#: the statuses of checks that hold (the verdict table's "hold"; "flagged" is FLAGGING)
_HOLD = ("reproduced", "recovered (surrogate)", "explained (working precision)", "restated input")


def chapter_verdicts(inputs: Inputs) -> MarkdownText:
    """The book's verdict on each chapter and appendix (:data:`CHAPTER_VERDICTS`), with its rows' counts.

    The chapter's ledger rows that hold (reproduced, recovered, explained, restated), that are
    flagged (:data:`FLAGGING`) and the rest (rebuilt only, too coarse); placeholders filled.
    """
    led = ledger.load_ledger()
    if not inputs.count_surrogate_rows:
        led = led[led["evidence"] != "surrogate"]
    lines = ["| chapter | the book's verdict | hold | flagged | other |", "|---|---|---|---|---|"]
    for chapter, page, text in CHAPTER_VERDICTS:
        st = led.loc[led["chapter"].astype(str) == chapter, "status"]
        hold, flag = int(st.isin(_HOLD).sum()), int(st.isin(FLAGGING).sum())
        counts = (hold, flag, len(st) - hold - flag) if len(st) else ("—", "—", "—")
        verdict = _PLACEHOLDER.sub(lambda m: _value_text(m.group(1), m.group(2) or ""), text)
        lines.append(f"| {{doc}}`{page}` | {verdict} | {counts[0]} | {counts[1]} | {counts[2]} |")
    return MarkdownText("\n".join(lines))


def ledger_sentence() -> MarkdownText:
    """The ledger's totals in a sentence: rows by status (:func:`replication.summary`) and the slips (:func:`slips`)."""
    total = replication.summary().loc["all"]
    n_slips, n_misprint = replication.slips()
    parts = [f"{int(total[s])} *{s}*" for s in ledger.STATUSES if int(total[s])]
    return MarkdownText(
        f"The ledger holds {int(total['all'])} rows: " + ", ".join(parts) + f". Its {n_misprint} *misprint* rows are "
        f"{n_slips} independent slips of the thesis (a row that follows from another's slip is counted once)."
    )
