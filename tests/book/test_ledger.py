"""The ledger test: every row of data/thesis_values.csv against its rebuild function.

A thesis value moved past its tolerance (or a rebuilt value that drifts) fails
here with a message naming the row.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from hoverlib import ledger
from hoverlib.book import replication
from hoverlib.chapters import ch5
from hoverlib.thesis import data

LEDGER = ledger.load_ledger()
IDS = LEDGER["id"].tolist()


@pytest.mark.parametrize("row_id", IDS)
def test_row_passes_its_status(row_id: str) -> None:
    row = LEDGER.set_index("id").loc[row_id].copy()
    row["id"] = row_id
    assert row_id in replication.registered_ids(), f"ledger row {row_id}: no rebuild function"
    card, failures = replication.page_of(row_id).card([row_id])
    assert bool(card.loc[0, "ok"]), failures


def test_every_rebuild_function_has_a_row() -> None:
    orphans = sorted(set(replication.registered_ids()) - set(IDS))
    assert not orphans, f"rebuild functions without a ledger row: {orphans}"


def _number_in_text(needle: str, text: str) -> bool:
    # the printed number must occur as a whole number token (not inside a longer number)
    pat = r"(?<![\d.])" + re.escape(needle) + r"(?![\d])"
    return re.search(pat, text) is not None


@pytest.mark.parametrize("row_id", IDS)
def test_thesis_value_is_printed_in_the_thesis(row_id: str, thesis_text: str) -> None:
    row = LEDGER.set_index("id").loc[row_id]
    if row["status"] == "rebuilt only":
        return
    needle = row["printed_as"] or row["thesis_value"]
    found = needle in thesis_text if row["printed_as"] else _number_in_text(needle, thesis_text)
    assert found, f"ledger row {row_id}: {needle!r} does not occur in the thesis text"


def test_table_5_1_rows_match_the_csv() -> None:
    t = data.load_table_5_1()
    led = LEDGER.set_index("id")
    for h, a, q in zip(t["h_n_cm"], t["alpha_deg"], t["Q_m3_s"], strict=True):
        rid = ch5.cell_id(h, a)
        assert rid in led.index, f"Table 5.1 cell h_n={h:+d} alpha={a}: no ledger row {rid}"
        assert float(led.loc[rid, "thesis_value"]) == q, (
            f"ledger row {rid}: thesis_value {led.loc[rid, 'thesis_value']} differs from data/table_5_1.csv Q = {q}"
        )


def test_table_5_1_tolerances_follow_the_rounding_rule() -> None:
    """The stored Q tolerances are the rounding rule of hoverlib.chapters.ch5, not hand-set."""
    chk = ch5.flow_check(ch5.Inputs.build(), "table").set_index("id")
    led = LEDGER.set_index("id")
    for rid, tol in chk["tol"].items():
        stored = float(led.loc[rid, "abs_tol"])
        expected = math.ceil(tol * 1e4) / 1e4
        assert np.isclose(stored, expected, atol=1e-12), (
            f"ledger row {rid}: abs_tol {stored} but the rounding rule gives {expected}"
        )
