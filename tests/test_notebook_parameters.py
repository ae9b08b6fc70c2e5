"""Every chapter and appendix notebook has one ``parameters`` cell, and it is the registry's.

The notebooks are read as they are in ``book/``, against ``data/parameters.csv``
as it is: a notebook with no registry rows fails with a message saying what to add.
"""

from __future__ import annotations

import ast
import re

import nbformat
import pytest

from hoverlib.book.whatif import book_dir, chapter_notebooks
from hoverlib.thesis import parameters as params

BOOK = book_dir()
#: characters of a code line the page shows without cutting it (the book's code column)
CODE_COLUMN = 79

NOTEBOOKS = chapter_notebooks()

#: keyword arguments that only style a figure: a literal there is no hard-coded parameter
STYLE_KEYWORDS = {"lw", "linewidth", "alpha", "ms", "markersize", "mew", "fontsize", "size", "zorder", "pad", "s"}


def _cells(stem: str) -> list:
    return nbformat.read(BOOK / f"{stem}.ipynb", as_version=4).cells


def _tagged(stem: str) -> list[int]:
    return [i for i, c in enumerate(_cells(stem)) if "parameters" in c.get("metadata", {}).get("tags", [])]


def test_there_are_chapter_notebooks() -> None:
    assert NOTEBOOKS, "no chapter or appendix notebooks in book/"


@pytest.mark.parametrize("stem", NOTEBOOKS)
def test_each_notebook_has_one_parameters_cell_and_registry_rows(stem: str) -> None:
    assert stem in params.notebooks(), (
        f"book/{stem}.ipynb has no rows in data/parameters.csv: declare its inputs there (name, unit, thesis value, "
        f"range; CONTRIBUTING.md 'Parameters'), then paste parameters.cell_source({stem!r}) into one cell "
        "tagged 'parameters'"
    )
    tagged = _tagged(stem)
    assert len(tagged) == 1, f"book/{stem}.ipynb has {len(tagged)} cells tagged 'parameters'; it needs exactly one"
    assert _cells(stem)[tagged[0]].cell_type == "code", f"book/{stem}.ipynb: the 'parameters' cell is not code"


def _with_parameters() -> list[str]:
    return [nb for nb in NOTEBOOKS if nb in params.notebooks() and len(_tagged(nb)) == 1]


@pytest.mark.parametrize("stem", _with_parameters())
def test_the_parameters_cell_is_the_registry(stem: str) -> None:
    cell = _cells(stem)[_tagged(stem)[0]]
    hint = f"expected (params.cell_source({stem!r})):\n{params.cell_source(stem)}"
    assigned = params.read_cell(cell.source)
    declared = params.defaults(stem)
    assert set(assigned) == set(declared), (
        f"book/{stem}.ipynb parameters cell assigns {sorted(assigned)}, "
        f"the registry declares {sorted(declared)}; {hint}"
    )
    for name, (value, comment) in assigned.items():
        p = params.spec(name)
        assert type(value) is type(p.default) and value == p.default, (
            f"book/{stem}.ipynb: {name} = {value!r}, but its registry default is {p.default!r}; {hint}"
        )
        assert comment == params.comment(name), (
            f"book/{stem}.ipynb: the comment of {name} is {comment!r}, not its unit and label; {hint}"
        )
    longest = max(len(line) for line in cell.source.splitlines())
    assert longest <= CODE_COLUMN, f"book/{stem}.ipynb: a parameters-cell line of {longest} characters is cut on a page"


@pytest.mark.parametrize("stem", _with_parameters())
def test_a_later_cell_builds_the_page_inputs(stem: str) -> None:
    """The cell after the parameters cell passes every parameter to the page's inputs (``Inputs.build(name=name)``)."""
    cells = _cells(stem)
    later = "\n".join(c.source for c in cells[_tagged(stem)[0] + 1 :] if c.cell_type == "code")
    m = re.search(r"Inputs\.build\(([^)]*)\)", later)
    assert m, (
        f"book/{stem}.ipynb: no cell after the parameters cell builds the page's inputs "
        "(<page>.Inputs.build(name=name, ...)), so its functions would not see a changed value"
    )
    passed = set(re.findall(r"(\w+)\s*=\s*(\w+)", m.group(1)))
    missing = [n for n in params.names(stem) if (n, n) not in passed]
    assert not missing, f"book/{stem}.ipynb: Inputs.build(...) does not pass {missing} from the parameters cell"


def _distinctive(v: object) -> bool:
    if type(v) is int:
        return abs(v) >= 100
    if type(v) is float and v != int(v):
        return len(f"{abs(v):.6e}".split("e")[0].replace(".", "").rstrip("0")) >= 2
    return False


def _literals(tree: ast.AST) -> list[tuple[object, int]]:
    skip: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.keyword) and node.arg in STYLE_KEYWORDS:
            skip |= {id(n) for n in ast.walk(node.value)}
        if isinstance(node, ast.keyword) and node.arg == "figsize":
            skip |= {id(n) for n in ast.walk(node.value)}
    return [
        (n.value, n.lineno)
        for n in ast.walk(tree)
        if isinstance(n, ast.Constant) and id(n) not in skip and type(n.value) in (int, float)
    ]


@pytest.mark.parametrize("stem", _with_parameters())
def test_no_other_cell_hard_codes_a_parameter(stem: str) -> None:
    """A distinctive default (a non-integral float of 2+ significant figures, an int of 3+ digits) is not repeated.

    Round values (0.5, 5.0, 10) are left out: they are as likely a grid or a
    plot setting as a copy of a parameter.
    """
    values = {(type(v), v): n for n, v in params.defaults(stem).items() if _distinctive(v)}
    tagged = _tagged(stem)[0]
    found = []
    for i, c in enumerate(_cells(stem)):
        if c.cell_type != "code" or i == tagged:
            continue
        src = "\n".join(line for line in c.source.splitlines() if not line.lstrip().startswith(("%", "!")))
        for value, line in _literals(ast.parse(src)):
            if (type(value), value) in values:
                found.append(f"cell {i} line {line}: {value!r} (the default of {values[type(value), value]})")
    assert not found, f"book/{stem}.ipynb hard-codes parameter values outside its parameters cell: {found}"


def test_the_hard_code_check_sees_arguments_but_not_styling() -> None:
    found = _literals(ast.parse("static.flow_rate(pl, pc, a, c_do=0.61)\nax.plot(x, y, lw=0.61, figsize=(0.61, 2))"))
    assert [v for v, _ in found if v == 0.61] == [0.61]
    assert [_distinctive(v) for v in (0.61, 1.225, 1.46e-5, 0.5, 5.0, 12, 1000)] == [
        True,
        True,
        True,
        False,
        False,
        False,
        True,
    ]


def test_the_registry_labels_fit_the_code_column() -> None:
    for name in params.names():
        p = params.spec(name)
        line = f"{name} = {p.default!r}  # {params.comment(name)}"
        assert len(line) <= CODE_COLUMN, f"{name}: its parameters-cell line has {len(line)} characters: {line}"
