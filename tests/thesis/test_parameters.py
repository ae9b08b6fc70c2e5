"""The parameter registry and the page inputs built from it (hoverlib.thesis.parameters)."""

from __future__ import annotations

import functools
from dataclasses import FrozenInstanceError, dataclass
from pathlib import Path
from typing import ClassVar

import pytest
from bad_input import NAN, Case, check

from hoverlib.thesis import constants, parameters
from hoverlib.thesis import parameters as params


def test_defaults_come_from_the_linked_constants() -> None:
    d = params.defaults("ch05_static_measurements")
    assert d["c_d"] == constants.get("C_D") == 0.5
    assert params.spec("rho").unit == constants.unit("rho_air_kg_m3")


@dataclass(frozen=True)
class Ch5(params.Inputs):
    NOTEBOOK: ClassVar[str] = "ch05_static_measurements"
    c_d: float
    rho: float
    c_do: float
    cushion_length_m: float
    cushion_width_m: float


def test_inputs_are_built_from_the_registry_and_validated() -> None:
    base = Ch5.build()
    assert base.values() == params.defaults("ch05_static_measurements")
    assert base.changed() == {}
    other = Ch5.build(c_d=0.6)
    assert other.c_d == 0.6 and other.changed() == {"c_d": 0.6}
    assert other.replace(c_d=0.5) == base, "equal values are equal inputs (one cache entry)"
    assert hash(other.replace(c_d=0.5)) == hash(base)
    assert other.table().loc["c_d", "value"] == 0.6 and base.table().loc["c_d", "value"] == 0.5
    with pytest.raises(FrozenInstanceError):
        base.c_d = 0.7  # type: ignore[misc]
    assert constants.get("C_D") == 0.5, "a page's inputs never change a constant"


@pytest.mark.parametrize(
    ("values", "exc", "match"),
    [
        ({"c_dd": 0.6}, KeyError, "did you mean 'c_d'"),
        ({"rho": -1.2}, ValueError, "outside its physical range"),
        ({"rho": float("nan")}, ValueError, "not finite"),
        ({"c_d": "0.6"}, ValueError, "expected a number"),
        ({"c_d": True}, ValueError, "expected a number"),
        ({"lam": 1.0}, KeyError, "for notebook 'ch05_static_measurements'"),
    ],
)
def test_bad_values_are_refused_with_a_clear_error(values: dict, exc: type, match: str) -> None:
    with pytest.raises(exc, match=match):
        Ch5.build(**values)


def test_an_inputs_class_must_declare_exactly_the_page_parameters() -> None:
    @dataclass(frozen=True)
    class Short(params.Inputs):
        NOTEBOOK: ClassVar[str] = "ch05_static_measurements"
        c_d: float

    with pytest.raises(TypeError, match="declares"):
        Short.build()


def test_a_cached_function_of_the_inputs_recomputes_for_other_values_only() -> None:
    calls = []

    @functools.cache
    def f(inputs: Ch5) -> float:
        calls.append(inputs.c_d)
        return 2.0 * inputs.c_d

    assert f(Ch5.build()) == 1.0 and f(Ch5.build()) == 1.0
    assert f(Ch5.build(c_d=0.6)) == pytest.approx(1.2)
    assert f(Ch5.build(c_d=0.6).replace(c_d=0.5)) == 1.0
    assert calls == [0.5, 0.6]


def _param(**kw) -> params.Parameter:
    base = dict(
        name="noise",
        notebooks=("chXX_demo",),
        constant="",
        default=0.02,
        type="float",
        unit="-",
        thesis_value="not stated",
        min=0.0,
        max=1.0,
        choices=(),
        source="a choice of this book",
        label="surrogate noise",
        description="surrogate noise fraction",
    )
    return params.Parameter(**{**base, **kw})


def test_exclusive_bounds_refuse_the_bound_itself() -> None:
    p = _param(max_open=True)
    assert p.range_text() == "[0, 1)"
    assert p.validate(0.0) == 0.0 and p.validate(0.999) == 0.999
    with pytest.raises(ValueError, match=r"outside its physical range \[0, 1\)"):
        p.validate(1.0)
    with pytest.raises(ValueError, match="outside its physical range"):
        _param(min_open=True).validate(0.0)
    assert params.spec("c_d").range_text() == "(0, 1]"


_HEADER = "name,notebooks,constant,default,type,unit,thesis_value,min,max,choices,source,label,description\n"


@pytest.mark.parametrize(
    ("row", "match"),
    [
        ("x,nb,,0.5,float,-,0.5,a,1,,src,lbl,desc", "'min' = 'a' is not a number"),
        ("x,nb,,0.5,float,-,0.5,0,1,,src,,desc", "'label', 'description' and 'source' are required"),
        ("x,nb,,0.5,float,-,0.5,0,1,,src," + "a" * 45 + ",desc", "longer than 44 characters"),
        ("x,nb,,0.5,float,-,0.5,1,0,,src,lbl,desc", "is not below max"),
        ("x,nb,,0.5,float,-,0.5,>0,<inf,,src,lbl,desc", "not finite"),
        ("x,nb,,1.5,float,-,0.5,0,<1,,src,lbl,desc", "its default is not allowed"),
        ("1x,nb,,0.5,float,-,0.5,0,1,,src,lbl,desc", "not a Python identifier"),
        ("x,nb,,0.5,complex,-,0.5,0,1,,src,lbl,desc", "type 'complex'"),
        ("x,,,0.5,float,-,0.5,0,1,,src,lbl,desc", "'notebooks' is empty"),
        ("x,nb,C_D,0.5,float,-,0.5,0,1,,src,lbl,desc", "leave 'default' and 'unit' empty"),
    ],
)
def test_malformed_registry_rows_are_refused(tmp_path, row: str, match: str) -> None:
    path = tmp_path / "parameters.csv"
    path.write_text(_HEADER + row + "\n", encoding="utf-8")
    with pytest.raises(ValueError, match=match):
        params._load(path)


def test_the_registry_parses_exclusive_bounds(tmp_path) -> None:
    path = tmp_path / "parameters.csv"
    path.write_text(_HEADER + "noise,nb,,0.02,float,-,0.02,0,<1,,src,lbl,desc\n", encoding="utf-8")
    p = params._load(path)["noise"]
    assert (p.min, p.max, p.min_open, p.max_open) == (0.0, 1.0, False, True)


@pytest.mark.parametrize(
    ("name", "text", "expected"),
    [("c_d", "0.6", 0.6), ("c_d", " 1 ", 1.0), ("rho", "1.2e0", 1.2)],
)
def test_parse_converts_text_to_the_declared_type(name: str, text: str, expected: float) -> None:
    value = params.parse(name, text)
    assert value == expected and isinstance(value, float)


@pytest.mark.parametrize(
    ("name", "text", "exc", "match"),
    [
        ("c_d", "abc", ValueError, "expected a number"),
        ("c_d", "", ValueError, "expected a number"),
        ("c_d", "nan", ValueError, "not finite"),
        ("c_d", "0", ValueError, r"outside its physical range \(0, 1\]"),
        ("rho", "-1.2", ValueError, "outside its physical range"),
        ("rhoo", "1.2", KeyError, "did you mean 'rho'"),
    ],
)
def test_parse_refuses_bad_text(name: str, text: str, exc: type, match: str) -> None:
    with pytest.raises(exc, match=match):
        params.parse(name, text)


def test_the_generated_cell_reads_back_as_the_registry() -> None:
    nb = "ch05_static_measurements"
    cell = params.read_cell(params.cell_source(nb))
    assert {k: v for k, (v, _) in cell.items()} == params.defaults(nb)
    for name, (_, comment) in cell.items():
        p = params.spec(name)
        assert comment == f"[{p.unit}] {p.label}"


@pytest.mark.parametrize(
    ("source", "match"),
    [
        ("c_d = 0.5\nprint(c_d)", "not an assignment to one name"),
        ("c_d = rho = 0.5", "not an assignment to one name"),
        ("c_d = 1 / 2", "does not assign a literal"),
        ("c_d = 0.5\nc_d = 0.6", "assigned twice"),
        ("c_d = (\n 0.5)", "must fit on one line"),
    ],
)
def test_read_cell_refuses_anything_but_literal_assignments(source: str, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        params.read_cell(source)


def test_table_shows_the_values_given() -> None:
    nb = "ch05_static_measurements"
    assert list(params.table(nb).index) == params.names(nb)
    assert params.table(nb, {"c_d": 0.6}).loc["c_d", "value"] == 0.6
    assert params.table(nb).loc["c_d", "value"] == 0.5
    header = [h.strip() for h in params.markdown(nb).splitlines()[0].strip("|").split("|")]
    assert header[0] == "name" and "value" not in header and "thesis value" in header
    with pytest.raises(KeyError, match="no parameters declared"):
        params.table("ch99_nothing")


def test_every_registry_notebook_is_a_page_of_the_book() -> None:
    """A registry notebook is a page of book/ (its notebook, or the placeholder it will replace): no typos."""
    from hoverlib.book.whatif import book_dir

    BOOK = book_dir()

    missing = [nb for nb in params.notebooks() if not any((BOOK / f"{nb}{ext}").exists() for ext in (".ipynb", ".md"))]
    assert not missing, f"data/parameters.csv names notebooks that are not pages of book/: {missing}"


# --------------------------------------------------------------------------- bad input: an error that names the problem

BAD_INPUT = [
    Case("parameters.spec.unknown", lambda p: parameters.spec("c_dd"), r"c_dd", KeyError),
    Case("parameters.check.out_of_range", lambda p: parameters.check("ch05_static_measurements", c_d=5.0), r"c_d"),
    Case("parameters.check.nan", lambda p: parameters.check("ch05_static_measurements", c_d=NAN), r"not finite"),
    Case(
        "parameters.check.text",
        lambda p: parameters.check("ch05_static_measurements", c_d="half"),
        r"expected a number",
    ),
    Case(
        "parameters.defaults.unknown_notebook",
        lambda p: parameters.defaults("ch99"),
        r"no parameters declared for notebook 'ch99'",
        KeyError,
    ),
]


@pytest.mark.parametrize("case", BAD_INPUT, ids=lambda c: c.id)
def test_bad_input_names_the_problem(case: Case, tmp_path: Path) -> None:
    check(case, tmp_path)
