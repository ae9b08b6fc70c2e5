"""The Chapter 4 page: the printed metric/imperial pairs and the full-scale sizes."""

from __future__ import annotations

from pathlib import Path

import pytest
from bad_input import Case, check

from hoverlib.chapters import ch4

# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "rebuild.ch4.conversion.unknown",
        lambda p: ch4.conversion("ch4.conv.hull_lenght"),
        r"no metric/imperial pair 'ch4.conv.hull_lenght'",
        KeyError,
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)


def test_the_model_at_full_scale_in_the_arms_field() -> None:
    """Times scale with sqrt(g_model/(scale g)): 4.0 in the hover-balance field of about 3 g, 2.29 at earth gravity."""
    inputs = ch4.Inputs.build()
    assert 3.0 < ch4.arm_field() < 3.1
    tab = ch4.full_scale(inputs)
    assert tab.loc["time, model at earth gravity", "full scale"] == pytest.approx(0.19**-0.5)
    assert ch4.LEDGER.rebuild("ch4.scale.time_factor", inputs) == pytest.approx((ch4.arm_field() / 0.19) ** 0.5)
    assert 3.9 < ch4.LEDGER.rebuild("ch4.scale.time_factor", inputs) < 4.1


def test_the_skirt_fabric_is_elastically_similar_only_in_a_28_g_field() -> None:
    inputs = ch4.Inputs.build()
    assert ch4.fabric_stiffness(inputs) == pytest.approx(1 / (0.19**2 * ch4.arm_field()), rel=1e-12)
    assert ch4.fabric_stiffness(inputs.replace(model_scale=0.5)) < ch4.fabric_stiffness(inputs)
    assert set(ch4.KEY_ROWS) <= set(ch4.LEDGER.ids())
    assert {r for c in ch4.CLAIMS for r in c.rows} <= set(ch4.LEDGER.ids())
