"""hoverlib.ledger.report: thesis-vs-rebuilt tables, anchors, wide tables, the scorecard and its counts for a page."""

from __future__ import annotations

import re
from pathlib import Path

import pandas as pd
import pytest
from bad_input import NAN, Case, check

from hoverlib import ledger
from hoverlib.ledger import markup, report


def test_every_ledger_unit_renders_as_math() -> None:
    units = sorted(set(ledger.load_ledger()["unit"]))
    bad = []
    for u in units:
        try:
            report.unit_tex(u)
        except ValueError as exc:
            bad.append(f"{u!r}: {exc}")
    assert not bad, "ledger units that report.unit_tex cannot render:\n" + "\n".join(bad)


def _card(rows: list[dict]) -> pd.DataFrame:
    base = {"source": "Eq 7.1", "quantity": "a quantity <with> markup & a very long description " * 3,
            "unit": "rad/s", "printed": "19.6", "thesis": 19.6, "rebuilt": 19.61, "error": 0.0005,
            "tolerance": 0.045, "tol_kind": "rel", "evidence": "surrogate", "status": "recovered (surrogate)",
            "within": True, "ok": True, "errata": ""}  # fmt: skip
    return pd.DataFrame([{**base, **r} for r in rows])


def test_card_html_has_its_columns_and_escapes_text() -> None:
    card = _card([{"id": "a.one"}, {"id": "a.two", "evidence": "printed data", "status": "misprint", "ok": False}])
    html = report.format_card(card)._repr_html_()
    assert html.startswith('<div class="hoverlib-scroll"><table class="hoverlib-card mixed-evidence">')
    for col in ("quantity", "unit", "thesis", "rebuilt", "error", "tol.", "evidence", "status"):
        assert f">{col}</th>" in html
    assert "&lt;with&gt; markup &amp;" in html and "<with>" not in html
    assert '<span class="math notranslate nohighlight">\\(\\mathrm{rad}/\\mathrm{s}\\)</span>' in html
    assert 'class="s-fails"' in html and "misprint (FAILS)" in html
    assert " …" not in html, "a long quantity is shown in full (its full text is also in the tooltip)"


def test_one_evidence_class_drops_the_evidence_column() -> None:
    html = report.format_card(_card([{"id": "a.one"}]))._repr_html_()
    assert ">evidence</th>" not in html and "mixed-evidence" not in html
    assert html.count("<th ") == 7


def test_full_label_is_shown_with_its_maths_typeset() -> None:
    card = _card([{"id": "a.one", "quantity": "tau_C1 = v_1 tau_C of the pair s^2+9.6s+576, a long description"}])
    html = report.format_card(card)._repr_html_()
    assert "a long description" in html and "…" not in html, "the label is shown in full"
    assert "\\(\\tau_{C1}\\)" in html and "\\(v_{1}\\)" in html and "\\(s^{2}+9.6s+576\\)" in html
    assert "tau_C1" not in html.split('title="')[0], "no ASCII maths outside the tooltip"


def test_rows_carry_anchor_status_and_evidence() -> None:
    html = report.format_card(_card([{"id": "ch5.t5_1.Q.h+5.a20"}]))._repr_html_()
    assert 'id="row-ch5.t5_1.Q.h-p5.a20"' in html
    assert 'data-status="recovered (surrogate)"' in html and 'data-evidence="surrogate"' in html
    assert html.startswith('<div class="hoverlib-scroll">'), "the table sits in its scroll box"


def test_row_anchor_keeps_ids_apart() -> None:
    ids = list(ledger.load_ledger()["id"]) + ["Q.h+5.a20", "Q.h-5.a20", "a-p", "a+", "a b", "a-x002b"]
    anchors = [markup.row_anchor(i) for i in ids]
    assert len(set(anchors)) == len(set(ids)), "two ids share an anchor"
    assert markup.row_anchor("Q.h+5.a20") != markup.row_anchor("Q.h-5.a20")
    assert all(re.fullmatch(r"row-[A-Za-z0-9_.\-]+", a) for a in anchors), "an anchor needs no URL escaping"
    with pytest.raises(ValueError, match="non-empty string"):
        markup.row_anchor("")


def test_shortened_rebuilt_value_carries_its_tolerance() -> None:
    # 2.353 printed; the tolerance (15 %) supports one decimal: "2.4 ± 0.35", never a bare "2.4" beside "2.353"
    card = _card([{"id": "a.one", "printed": "2.353", "thesis": 2.353, "rebuilt": 2.41, "error": 0.024,
                   "tolerance": 0.15}])  # fmt: skip
    cell = report.format_card(card).loc["a.one", "rebuilt"]
    assert cell == "2.4 ± 0.35"
    # a rebuilt value printed to the thesis's own digits or more needs no tolerance beside it
    card = _card([{"id": "a.two", "printed": "19.6", "thesis": 19.6, "rebuilt": 19.61, "tolerance": 0.045}])
    assert "±" not in report.format_card(card).loc["a.two", "rebuilt"]


def test_one_notation_per_column() -> None:
    card = _card([{"id": "a.one", "printed": "0.00065", "thesis": 0.00065, "rebuilt": 0.00066},
                  {"id": "a.two", "printed": "4.44e-05", "thesis": 4.44e-05, "rebuilt": 4.45e-05}])  # fmt: skip
    html = report.format_card(card)._repr_html_()
    thesis = re.findall(r'<td class="c-thesis">(.*?)</td>', html)
    assert thesis == ["6.5×10<sup>−4</sup>", "4.44×10<sup>−5</sup>"]


def test_wide_table_groups_columns_and_splits_pairs() -> None:
    df = pd.DataFrame({f"c{i}": [f"{i}.1 | {i}.2", f"{i}.3 | {i}.4"] for i in range(7)}, index=["0.1", "0.25"])
    df.index.name = "ω (rad/s)"
    t = report.wide_table(df, max_columns=3, pair_sep=" | ")
    assert t.shape == (4, 7) and list(t.index[:2]) == [("0.1", "printed"), ("0.1", "rebuilt")]
    html = t._repr_html_()
    assert html.count("<table") == 3 and "(3/3)" in html and " | " not in html
    assert [g for g in t.hoverlib_groups] == [["c0", "c1", "c2"], ["c3", "c4", "c5"], ["c6"]]
    with pytest.raises(ValueError, match="exactly one group"):
        report.wide_table(df, groups=[["c0"]])
    with pytest.raises(ValueError, match="not 'printed | rebuilt'"):
        report.wide_table(pd.DataFrame({"a": ["1"]}), pair_sep=" | ")


def test_scorecard_view_groups_by_chapter_and_section() -> None:
    card = _card([{"id": "ch5.t5_1.Q.h+5.a20"}, {"id": "ch5.t5_1.Q.h-5.a20"}, {"id": "appB.x"}])
    card["chapter"] = ["5", "5", "B"]
    card["source"] = ["Table 5.1 h_n=+5 cm", "Table 5.1 h_n=-5 cm", "App B section 2 (B11)"]
    view = report.scorecard_view(card)
    assert view.groups() == [("5", [("Table 5.1", ["ch5.t5_1.Q.h+5.a20", "ch5.t5_1.Q.h-5.a20"])]),
                             ("B", [("App B", ["appB.x"])])]  # fmt: skip
    html = view._repr_html_()
    assert html.index("<h3>Chapter 5</h3>") < html.index("<h3>Appendix B</h3>")
    assert '<form class="hoverlib-filter" hidden>' in html and html.count('id="row-') == 3
    with pytest.raises(ValueError, match="no 'chapter' column"):
        report.scorecard_view(card.drop(columns="chapter"))


def test_counts_link_to_the_filtered_rows() -> None:
    counts = pd.DataFrame([[2, 0, 2], [1, 1, 2], [3, 1, 4]], index=["printed data", "surrogate", "all"],
                          columns=pd.Index(["reproduced", "misprint", "all"], name="status"))  # fmt: skip
    html = report.counts_table(counts)._repr_html_()
    assert 'href="scorecard.html?status=reproduced&amp;evidence=printed+data">2</a>' in html
    assert 'href="scorecard.html?status=misprint">1</a>' in html and ">0</td>" in html
    with pytest.raises(ValueError, match="rows must be"):
        report.counts_table(counts, rows="page")


@pytest.mark.parametrize(
    ("printed", "n"), [("0.185", 3), ("135590", 5), ("0.069", 2), ("1.0", 2), ("0", 1), ("26.0", 3), ("2.2e-6", 2)]
)
def test_sig_figs(printed: str, n: int) -> None:
    assert report.sig_figs(printed) == n


def test_fmt_sig() -> None:
    assert report.fmt_sig(0.48487, 3) == "0.485"
    assert report.fmt_sig(135590.4, 6) == "135590"
    assert report.fmt_sig(float("nan"), 3) == "—"
    assert report.fmt_sig(1.234e-9, 2) == "1.2e-09"


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("report.wide_table.no_columns", lambda p: report.wide_table(pd.DataFrame({"a": [1]}), max_columns=0),
         r"max_columns must be at least 1"),  # fmt: skip
    Case("report.wide_table.unknown_group", lambda p: report.wide_table(pd.DataFrame({"a": [1]}), groups=[["b"]]),
         r"columns \['b'\] that the table does not have"),  # fmt: skip
    Case("report.scorecard_view.no_chapter", lambda p: report.scorecard_view(pd.DataFrame({"id": ["x"]})),
         r"no 'chapter' column"),  # fmt: skip
    Case("report.counts_table.rows", lambda p: report.counts_table(pd.DataFrame(), rows="page"),
         r"rows must be 'evidence' or 'chapter'"),  # fmt: skip
    Case("report.sig_figs.text", lambda p: report.sig_figs("abc"), r"'abc' is not a printed number"),
    Case("report.sig_figs.empty", lambda p: report.sig_figs(""), r"'' is not a printed number"),
    Case("report.fmt_sig.zero_figures", lambda p: report.fmt_sig(1.5, 0), r"at least one significant figure"),
    Case("report.quantum.zero", lambda p: report.quantum(0.0), r"finite and non-zero"),
    Case("report.quantum.nan", lambda p: report.quantum(NAN), r"finite and non-zero"),
    Case("report.fmt_quantum.zero_step", lambda p: report.fmt_quantum(1.5, 0.0), r"print resolution .* positive"),
    Case("report.fmt_unc.negative_sd", lambda p: report.fmt_unc(1.0, -0.1), r"finite and positive"),
    Case("report.fmt_unc.nan_value", lambda p: report.fmt_unc(NAN, 0.1), r"value .* not finite"),
    Case("report.unit_tex.markup", lambda p: report.unit_tex("m<script>"), r"unit 'm<script>'"),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
