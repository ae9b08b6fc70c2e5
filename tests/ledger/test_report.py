"""Number formatting of the pages (hoverlib.ledger.report)."""

from __future__ import annotations

import pytest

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
