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
        ("ch5.", "ch6.", "ch7.eq7_12", "ch7.fig7_12", "ch7.height_loss", "ch2.G_ch", "ch7.s7_1_4"),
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
        "stiffness of Table 5.1 gives {appC.static_wn} rad/s against the identified 26.0 rad/s (the thesis does not "
        "relate the two). In §2.3.1, with an "
        "unscaled atmosphere the model's adiabatic stiffness is n to the power {ch2.froude.C_B_error_exponent:+g} "
        "times the correctly scaled one (n the length scale), not n to the power -2: the printed exponent is that of "
        "the required scaling law. Either way the model's compressibility pole lies far out, as the thesis concludes.",
    ),
    Conclusion(
        "wiener",
        "Using the technique of Wiener optimal filtering theory, the results from the computer simulation are "
        "encouraging.",
        ("ch08_future_design", "appG_wiener"),
        ("ch8.", "appG."),
        "The controller the thesis reads off its Bode plot, C(s) = K s^2/(s + a)^4 with a = {ch8.eq8_17b.a} rad/s "
        "refitted (thesis: 1.4), brings the rms heave acceleration to {ch8.fig8_5.g_ratio} of the open loop at "
        "K = 100 without the actuator lag. With the lag 10/(s + 10) of Eq 7.12 the loop is unstable above "
        "K = {ch8.fig8_6.K_max}, so the K = 100 of Fig 8.6 is unstable; the best K then gives "
        "{ch8.fig8_6.ratio_opt}. The exact, realisable Wiener optimum gives {ch8.wiener.g_ratio_lam}: the technique "
        "is as encouraging as the thesis says, the printed design less so. Appendix G's solution G8 is the two-sided "
        "filter, which violates its own realisability condition G5; most misprints here are intermediate entries "
        "of Tables 8.1-8.3.",
    ),
    Conclusion(
        "ride",
        "This technique is capable of being taken further and applied to the specific problem of ride quality and "
        "passenger comfort.",
        ("ch09_system_synthesis",),
        ("ch9.",),
        "The thesis prints no ride number; these are the book's, under the assumptions of Chapter 9. At Beaufort 4 "
        "the ride discomfort index (Eq 9.3 corrected) is {ch9.eq9_3.D_i.b4.off} m/s^2 for the uncontrolled craft, "
        "{ch9.eq9_3.D_i.b4.on} m/s^2 with the thesis's controller and {ch9.eq9_3.D_i.b4.wiener} m/s^2 with the exact "
        "Wiener optimum. At model scale over the 10 ft waves the ISO 2631 (1974) fatigue-decreased-proficiency "
        "boundary allows {ch9.fig9_1.exposure.model.off} h of exposure with the control off and "
        "{ch9.fig9_1.exposure.model.on} h with it on. The chapter's one checkable number, the blade-section "
        "Reynolds number, is a misprint ({ch9.s9_2_1.reynolds} for the printed 10^6).",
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
    """:func:`flagged` grouped by conclusion and errata entry, as a MyST table linking each entry."""
    f = flagged(inputs).reset_index()
    lines = ["| conclusion | errata entry | status | rows |", "|---|---|---|---|"]
    for (key, errata), g in f.groupby(["conclusion", "errata"], sort=False):
        ids = list(g["id"])
        shown = ", ".join(f"`{i}`" for i in ids[:max_ids])
        if len(ids) > max_ids:
            shown += f" and {len(ids) - max_ids} more"
        entry = f"{{ref}}`{errata}`" if errata else "—"
        statuses = ", ".join(sorted(set(g["status"])))
        lines.append(f"| {key} | {entry} | {statuses} | {shown} |")
    return MarkdownText("\n".join(lines))
