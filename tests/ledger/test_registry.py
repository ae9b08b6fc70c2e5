"""The registry of a page's rows (hoverlib.ledger.registry): one prefix per page, one membership rule."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar

import pytest
from bad_input import Case, check

from hoverlib import ledger
from hoverlib.chapters import ch4, ch5
from hoverlib.thesis.parameters import Inputs


def test_a_page_registers_only_its_own_prefix() -> None:
    with pytest.raises(ValueError, match="does not belong to page prefix 'ch5'"):
        ch5.LEDGER.register("ch4.test.only", lambda inputs: 1.0)
    ch5.LEDGER.register("ch5.test.only", lambda inputs: 1.0)
    try:
        with pytest.raises(ValueError, match="already has"):
            ch5.LEDGER.register("ch5.test.only", lambda inputs: 2.0)
    finally:
        ch5.LEDGER.unregister("ch5.test.only")


def test_a_prefix_has_one_page() -> None:
    @dataclass(frozen=True)
    class Other(Inputs):
        NOTEBOOK: ClassVar[str] = "ch05_static_measurements"

    with pytest.raises(ValueError, match="already held"):
        ledger.Chapter("ch5", Other)


def test_the_page_rows_follow_the_id_prefix() -> None:
    led = ledger.load_ledger()
    assert ch5.LEDGER.ids() == [r for r in led["id"] if r.startswith("ch5.")]
    assert "ch4.cushion_area.L_times_W" in ch4.LEDGER.ids() and "ch4.cushion_area.L_times_W" not in ch5.LEDGER.ids()
    assert ledger.page_rows("ch5") == ch5.LEDGER.ids()
    assert ledger.page_prefix("ch05_static_measurements") == "ch5"
    assert ledger.page_prefix("appD_time_domain") == "appD"
    with pytest.raises(ValueError, match="not a chapter"):
        ledger.page_prefix("intro")


def test_a_row_is_rebuilt_from_the_inputs_it_is_given() -> None:
    base = ch5.LEDGER.rebuild("ch5.eq5_1.A_o")
    assert ch5.LEDGER.rebuild("ch5.eq5_1.A_o", ch5.Inputs.build()) == base
    assert ch5.LEDGER.rebuild("ch5.eq5_1.A_o", ch5.Inputs.build(c_d=0.25)) == pytest.approx(2 * base, rel=1e-12)
    with pytest.raises(TypeError, match="needs Inputs"):
        ch5.LEDGER.rebuild("ch5.eq5_1.A_o", ch4.Inputs.build())
    with pytest.raises(KeyError, match="no rebuild function on page 'ch5'"):
        ch5.LEDGER.rebuild("ch5.no.such.row")


def test_compare_shows_only_the_page_rows() -> None:
    table = ch5.compare(["ch5.eq5_1.A_o"])
    assert list(table.index) == ["ch5.eq5_1.A_o"]
    with pytest.raises(KeyError, match="not rows of page 'ch5'"):
        ch5.compare(["ch4.cushion_area.L_times_W"])
    with pytest.raises(KeyError, match="not in the ledger"):
        ch5.compare(["ch5.no.such.row"])


def test_card_judges_as_the_scorecard_does() -> None:
    from hoverlib.book import replication

    card, failures = ch5.LEDGER.card()
    assert not failures
    assert card.equals(replication.scorecard(ch5.LEDGER.ids()))


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("registry.register.foreign", lambda p: ch5.LEDGER.register("ch4.x", lambda i: 1.0), r"does not belong"),
    Case("registry.rebuild.unknown", lambda p: ch5.LEDGER.rebuild("ch5.nope"), r"no rebuild function", KeyError),
    Case("registry.rebuild.inputs", lambda p: ch5.LEDGER.rebuild("ch5.eq5_1.A_o", {"c_d": 0.5}), r"Inputs", TypeError),
    Case("registry.compare.foreign", lambda p: ch5.compare(["ch4.conv.hull_length"]), r"not rows of page", KeyError),
    Case("registry.card.unknown", lambda p: ch5.LEDGER.card(["ch5.nope"]), r"not in the ledger", KeyError),
    Case("registry.chapter.unknown", lambda p: ledger.chapter("ch99"), r"no page registers .* 'ch99'", KeyError),
    Case("registry.page_prefix.stem", lambda p: ledger.page_prefix("scorecard"), r"not a chapter"),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
