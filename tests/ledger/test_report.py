"""The pages' numbers and thesis-vs-rebuilt tables (hoverlib.ledger.report): every unit as math, the columns kept."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
from bad_input import NAN, Case, check

from hoverlib import ledger
from hoverlib.ledger import report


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
    assert html.startswith('<table class="hoverlib-card mixed-evidence">')
    for col in ("quantity", "unit", "thesis", "rebuilt", "error", "tol.", "evidence", "status"):
        assert f">{col}</th>" in html
    assert "&lt;with&gt; markup &amp;" in html and "<with>" not in html
    assert '<span class="math notranslate nohighlight">\\(\\mathrm{rad}/\\mathrm{s}\\)</span>' in html
    assert 'class="s-fails"' in html and "misprint (FAILS)" in html
    assert " …" in html, "a long quantity is shortened on the page (its full text is in the tooltip)"


def test_one_evidence_class_drops_the_evidence_column() -> None:
    html = report.format_card(_card([{"id": "a.one"}]))._repr_html_()
    assert ">evidence</th>" not in html and "mixed-evidence" not in html
    assert html.count("<th ") == 7


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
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
