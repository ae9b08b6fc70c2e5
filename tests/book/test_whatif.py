"""The what-if run (hoverlib.book.whatif): checked input, the chapter's ledger rows, and book/ left alone."""

from __future__ import annotations

import hashlib
from pathlib import Path

import nbformat
import pandas as pd
import pytest
from bad_input import Case, check, main_error

from hoverlib import ledger
from hoverlib.book import replication, whatif

NB = "ch05_static_measurements"


def _tree_hash(root: Path) -> str:
    h = hashlib.sha256()
    for p in sorted(root.rglob("*")):
        if p.is_file():
            h.update(str(p.relative_to(root)).encode())
            h.update(p.read_bytes())
    return h.hexdigest()


@pytest.fixture
def book_unchanged():
    before = _tree_hash(whatif.book_dir())
    yield
    assert _tree_hash(whatif.book_dir()) == before, "a what-if run changed a file under book/"


@pytest.mark.parametrize(
    ("stem", "prefix"),
    [("ch05_static_measurements", "ch5"), ("ch10_conclusions", "ch10"), ("appD_time_domain", "appD")],
)
def test_page_prefix(stem: str, prefix: str) -> None:
    assert ledger.page_prefix(stem) == prefix


def test_ledger_rows_of_a_notebook_follow_the_id_prefix() -> None:
    led = ledger.load_ledger()
    ids = whatif.ledger_ids(NB)
    assert ids == [r for r in led["id"] if r.startswith("ch5.")]
    assert "ch4.cushion_area.L_times_W" not in ids
    every = [r for stem in whatif.chapter_notebooks() for r in whatif.ledger_ids(stem)]
    assert len(every) == len(set(every)), "a ledger row belongs to two notebooks"
    fake = pd.DataFrame({"id": ["ch6.x", "ch60.y", "appD.z", "ch6"]})
    assert whatif.ledger_ids("ch06_system_performance", fake) == ["ch6.x", "ch6"]


@pytest.mark.parametrize(
    ("call", "exc", "match"),
    [
        (lambda: whatif.notebook_path("ch05_static_measurments"), ValueError, "did you mean ch05_static_measurements"),
        (lambda: whatif.notebook_path("scorecard"), ValueError, "no chapter notebook 'scorecard'"),
        (lambda: whatif.ledger_ids("intro"), ValueError, "not a chapter"),
        (lambda: whatif.parse_assignments(NB, ["cd=0.6"]), KeyError, "did you mean 'c_d'"),
        (lambda: whatif.parse_assignments(NB, ["density=1.2"]), KeyError, "known: c_d, rho"),
        (lambda: whatif.parse_assignments(NB, ["c_d"]), ValueError, "is not name=value"),
        (lambda: whatif.parse_assignments(NB, ["c_d="]), ValueError, "is not name=value"),
        (lambda: whatif.parse_assignments(NB, ["c_d=0.6", "c_d=0.7"]), ValueError, "given twice"),
        (lambda: whatif.parse_assignments(NB, ["c_d=high"]), ValueError, "expected a number"),
        (lambda: whatif.parse_assignments(NB, ["rho=-1.2"]), ValueError, "outside its physical range"),
        (lambda: whatif.parse_assignments(NB, ["c_d=1.5"]), ValueError, r"range \(0, 1\]"),
        (lambda: whatif.parse_assignments("ch99_none", ["c_d=0.6"]), KeyError, "no parameters declared"),
        (lambda: whatif.execute(NB, {}, whatif.book_dir() / "out"), ValueError, "never writes into book/"),
    ],
)
def test_bad_input_is_refused_clearly(call, exc: type, match: str, book_unchanged) -> None:
    with pytest.raises(exc, match=match):
        call()


def test_parse_assignments_converts() -> None:
    assert whatif.parse_assignments(NB, ["c_d=0.6", " rho = 1.2"]) == {"c_d": 0.6, "rho": 1.2}


@pytest.mark.parametrize(
    ("status", "evidence", "within", "expected"),
    [
        ("reproduced", "printed data", True, "reproduced"),
        ("reproduced", "printed data", False, "not reproduced"),
        ("recovered (surrogate)", "surrogate", False, "not reproduced"),
        ("misprint", "printed data", True, "reproduced"),
        ("misprint", "printed data", False, "misprint"),
        ("not reproduced", "surrogate", True, "recovered (surrogate)"),
        ("ambiguous", "printed data", False, "ambiguous"),
        ("rebuilt only", "arithmetic", False, "rebuilt only"),
    ],
)
def test_implied_status(status: str, evidence: str, within: bool, expected: str) -> None:
    assert whatif.implied_status(status, evidence, within, 1.0) == expected
    assert whatif.implied_status(status, evidence, within, float("nan")) == "no value"


def test_c_d_scales_the_orifice_area_and_leaves_the_flow_rates() -> None:
    rows = whatif.compare(NB, c_d=0.6)
    assert list(rows.index) == whatif.ledger_ids(NB)
    for rid in ("ch5.eq5_1.A_o", "ch5.eq5_1.A_o_all"):
        ratio = rows.loc[rid, "whatif_value"] / rows.loc[rid, "default_value"]
        assert ratio == pytest.approx(0.5 / 0.6, rel=1e-12)
    q = rows[rows.index.str.startswith("ch5.t5_1.Q.")]
    assert len(q) == 60 and not q["changes"].any()
    assert (q["status"] == q["what-if status"]).all()
    pd.testing.assert_series_equal(q["default"], q["what-if"], check_names=False)
    again = whatif.compare(NB)
    pd.testing.assert_series_equal(again["whatif_value"], rows["default_value"], check_names=False)


def test_the_default_column_is_the_scorecard() -> None:
    rows = whatif.compare(NB)
    card = replication.scorecard(whatif.ledger_ids(NB)).set_index("id")
    pd.testing.assert_series_equal(rows["default_value"], card["rebuilt"], check_names=False)
    assert not rows["changes"].any()


def test_a_status_change_is_marked() -> None:
    # a cushion 1.75 m long: the perimeter of Eq 5.3 moves, no judged Chapter 5 row depends on it
    rows = whatif.compare(NB, cushion_length_m=1.75)
    assert rows.loc["ch5.eq5_3.L_p", "whatif_value"] == pytest.approx(2 * (1.75 + 0.722))
    assert not rows["changes"].any()
    fake = whatif.WhatIf(NB, {"c_d": 0.6}, rows.assign(changes=rows.index == "ch5.A_e.pooled"), None)
    text = fake.report()
    marked = [line for line in text.splitlines() if line.endswith("<- status changes")]
    assert len(marked) == 1 and marked[0].startswith("ch5.A_e.pooled ")
    assert "1 statuses would change" in text


def test_a_what_if_run_executes_the_chapter_outside_book(tmp_path: Path, book_unchanged, capsys) -> None:
    code = whatif.main([NB, "c_d=0.6", "rho=1.2", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "what-if ch05_static_measurements with c_d=0.6, rho=1.2" in out
    assert "0 statuses would change" in out
    nb = nbformat.read(tmp_path / f"{NB}.ipynb", as_version=4)
    injected = [c for c in nb.cells if "injected-parameters" in c.metadata.get("tags", [])]
    assert len(injected) == 1 and "c_d = 0.6" in injected[0].source
    texts = "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
    assert "what-if values: {'c_d': 0.6, 'rho': 1.2}" in texts
    assert not any(o.get("output_type") == "error" for c in nb.cells if c.cell_type == "code" for o in c.outputs)


def test_a_bad_name_on_the_command_line_writes_nothing(tmp_path: Path, book_unchanged, capsys) -> None:
    out_dir = tmp_path / "whatif"
    assert whatif.main([NB, "c_dd=0.6", "--out", str(out_dir)]) == 2
    err = capsys.readouterr().err
    assert "unknown parameter 'c_dd'" in err and "did you mean 'c_d'" in err
    assert not out_dir.exists()
    assert whatif.main(["ch5", "c_d=0.6", "--out", str(out_dir)]) == 2
    assert "no chapter notebook 'ch5'" in capsys.readouterr().err
    assert whatif.main([NB, "rho=-1", "--out", str(out_dir)]) == 2
    assert "outside its physical range" in capsys.readouterr().err
    assert not out_dir.exists()


def test_list_and_no_execute(tmp_path: Path, book_unchanged, capsys) -> None:
    assert whatif.main([NB, "--list"]) == 0
    assert "| c_d " in capsys.readouterr().out
    assert whatif.main([NB, "c_do=0.5", "--no-execute", "--out", str(tmp_path / "w")]) == 0
    out = capsys.readouterr().out
    assert "ch5.eq5_3.h_max" in out and "executed notebook" not in out
    assert not (tmp_path / "w").exists()


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case(
        "whatif.notebook_path.misspelt",
        lambda p: whatif.notebook_path("ch05_static_measurments"),
        r"no chapter notebook 'ch05_static_measurments' in book/; did you mean ch05_static_measurements",
    ),
    Case("whatif.ledger_ids.not_a_chapter", lambda p: whatif.ledger_ids("scorecard"), r"'scorecard' is not a chapter"),
    Case(
        "whatif.parse_assignments.malformed",
        lambda p: whatif.parse_assignments("ch05_static_measurements", ["c_d"]),
        r"'c_d' is not name=value",
    ),
    Case(
        "whatif.parse_assignments.empty_value",
        lambda p: whatif.parse_assignments("ch05_static_measurements", ["c_d="]),
        r"'c_d=' is not name=value",
    ),
    Case(
        "whatif.parse_assignments.twice",
        lambda p: whatif.parse_assignments("ch05_static_measurements", ["c_d=0.6", "c_d=0.7"]),
        r"parameter 'c_d' is given twice",
    ),
    Case(
        "whatif.parse_assignments.unknown",
        lambda p: whatif.parse_assignments("ch05_static_measurements", ["cd=0.6"]),
        r"unknown parameter 'cd' .* did you mean 'c_d'",
        KeyError,
    ),
    Case(
        "whatif.parse_assignments.nan",
        lambda p: whatif.parse_assignments("ch05_static_measurements", ["c_d=nan"]),
        r"'c_d' .*nan is not finite",
    ),
    Case(
        "whatif.parse_assignments.out_of_range",
        lambda p: whatif.parse_assignments("ch05_static_measurements", ["c_d=5"]),
        r"'c_d' .* outside its physical range",
    ),
    Case(
        "whatif.parse_assignments.no_parameters",
        lambda p: whatif.parse_assignments("scorecard", ["c_d=0.5"]),
        r"no parameters declared for notebook 'scorecard'",
        KeyError,
    ),
    Case(
        "whatif.implied_status.unknown_status",
        lambda p: whatif.implied_status("fine", "surrogate", True, 1.0),
        r"status 'fine' is not one of",
    ),
    Case(
        "whatif.implied_status.unknown_evidence",
        lambda p: whatif.implied_status("misprint", "guess", True, 1.0),
        r"evidence 'guess' is not one of",
    ),
    Case(
        "whatif.compare.unknown_notebook",
        lambda p: whatif.compare("ch99_nothing"),
        r"no chapter notebook 'ch99_nothing'",
    ),
    Case(
        "whatif.compare.out_of_range",
        lambda p: whatif.compare("ch05_static_measurements", c_d=5.0),
        r"'c_d' .* outside its physical range",
    ),
    Case(
        "whatif.execute.into_book",
        lambda p: whatif.execute("ch05_static_measurements", {}, whatif.book_dir()),
        r"a what-if run never writes into book/",
    ),
    Case(
        "whatif.run.unknown_notebook", lambda p: whatif.run("ch99_nothing", []), r"no chapter notebook 'ch99_nothing'"
    ),
    Case(
        "whatif.run.malformed",
        lambda p: whatif.run("ch05_static_measurements", ["c_d"], p, execute_notebook=False),
        r"'c_d' is not name=value",
    ),
    Case(
        "whatif.main.unknown_notebook",
        lambda p: main_error(["ch99_nothing", "--no-execute"]),
        r"exit 2: whatif: error: no chapter notebook 'ch99_nothing'",
    ),
    Case(
        "whatif.main.unknown_parameter",
        lambda p: main_error(["ch05_static_measurements", "rh=1.2", "--no-execute"]),
        r"exit 2: whatif: error: unknown parameter 'rh' .* did you mean 'rho'",
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
