"""The named inputs a reader may change: declared once, and bound to a page as one small inputs object.

Every chapter notebook has one cell tagged ``parameters`` (papermill's
convention) holding its named inputs, with units in a comment. What each of
those names means -- its unit, default, thesis value, physical range and type
-- is declared once, in ``data/parameters.csv``. A parameter that is a thesis
constant names its row of ``data/constants.csv`` in the ``constant`` column, and
takes its default and unit from there, so the value is never typed twice.

A page's functions take their inputs as an argument: one frozen dataclass per
page, a subclass of :class:`Inputs` whose fields are the page's parameters
(``hoverlib.chapters.ch5.Inputs``), built when called from the registry's
defaults and any reader's values, validated against the declared ranges:

>>> from dataclasses import dataclass
>>> from typing import ClassVar
>>> @dataclass(frozen=True)
... class Ch5(Inputs):
...     NOTEBOOK: ClassVar[str] = "ch05_static_measurements"
...     c_d: float
...     rho: float
...     c_do: float
...     cushion_length_m: float
...     cushion_width_m: float
>>> Ch5.build().c_d
0.5
>>> Ch5.build(c_d=0.6).changed()
{'c_d': 0.6}

Nothing is global: a what-if run builds the page's inputs with the reader's
values and passes them to the same functions. Results cached on the inputs
(``functools.cache`` on a function of a frozen :class:`Inputs`) are keyed on
them by construction.

The registry (``data/parameters.csv``)
--------------------------------------
One row per parameter, columns:

``name``
    a Python identifier, the name the ``parameters`` cell assigns;
``notebooks``
    the notebook stems that declare it, ``;``-separated;
``constant``
    the ``data/constants.csv`` row it is linked to, or empty; a linked row
    leaves ``default`` and ``unit`` empty (they come from the constant);
``default``, ``type``, ``unit``
    ``type`` is ``float``, ``int``, ``str`` or ``bool``;
``thesis_value``
    the value the thesis prints, as text (``not stated`` where it gives none);
``min``, ``max``
    the physical range, inclusive; a leading ``>`` or ``<`` makes a bound
    exclusive (``max`` = ``<1`` for a noise fraction that must stay below 1);
    empty for no bound;
``choices``
    for a ``str`` parameter, the allowed values, ``|``-separated;
``source``, ``label``, ``description``
    where the thesis states it, a short label (the comment of its line in the
    ``parameters`` cell, at most :data:`LABEL_CHARS` characters), and what it is.

A notebook's ``parameters`` cell is generated from these rows by
:func:`cell_source` (and checked against them by the test suite), its
documentation table by :func:`table`, and a what-if run
(:mod:`hoverlib.book.whatif`) validates a reader's values with :func:`parse` and
:func:`check`.
"""

from __future__ import annotations

import dataclasses
import difflib
import functools
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar, Self

import pandas as pd

from hoverlib.tables import data_file

__all__ = [
    "PARAMETERS_FILE",
    "Parameter",
    "Inputs",
    "table",
    "names",
    "spec",
    "defaults",
    "check",
    "notebooks",
    "parse",
    "comment",
    "cell_source",
    "read_cell",
    "markdown",
    "main",
]

PARAMETERS_FILE = "parameters.csv"
"""The parameter registry among the shipped tables, ``data/parameters.csv``."""
_COLUMNS = [
    "name",
    "notebooks",
    "constant",
    "default",
    "type",
    "unit",
    "thesis_value",
    "min",
    "max",
    "choices",
    "source",
    "label",
    "description",
]
#: the longest label: with the name, the value and the unit, a parameters-cell line fits a code column
LABEL_CHARS = 44
_TYPES = ("float", "int", "str", "bool")


@dataclass(frozen=True)
class Parameter:
    """One named input: its default, unit, thesis value, range and where it is used."""

    name: str
    notebooks: tuple[str, ...]
    constant: str
    default: Any
    type: str
    unit: str
    thesis_value: str
    min: float | None
    max: float | None
    choices: tuple[str, ...]
    source: str
    label: str
    description: str
    min_open: bool = False
    max_open: bool = False

    def range_text(self) -> str:
        """The physical range as text: ``"[0.05, 1]"``, ``"[0, 1)"``, ``"(0, inf)"``; or the allowed choices."""
        if self.choices:
            return " | ".join(self.choices)
        if self.type == "bool":
            return "True | False"
        lo = "-inf" if self.min is None else f"{self.min:g}"
        hi = "inf" if self.max is None else f"{self.max:g}"
        left = "(" if self.min is None or self.min_open else "["
        right = ")" if self.max is None or self.max_open else "]"
        return f"{left}{lo}, {hi}{right}"

    def validate(self, value: Any) -> Any:
        """``value`` converted to this parameter's type; a clear ``ValueError`` if it is not allowed."""
        where = f"parameter {self.name!r} ({self.description})"
        if self.type == "bool":
            if not isinstance(value, bool):
                raise ValueError(f"{where}: expected True or False, got {value!r}")
            return value
        if self.type == "str":
            if not isinstance(value, str):
                raise ValueError(f"{where}: expected a string, got {value!r}")
            if self.choices and value not in self.choices:
                raise ValueError(f"{where}: {value!r} is not one of {list(self.choices)}")
            return value
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ValueError(f"{where}: expected a number ({self.type}), got {type(value).__name__} {value!r}")
        if self.type == "int":
            if float(value) != int(value):
                raise ValueError(f"{where}: expected an integer, got {value!r}")
            value = int(value)
        else:
            value = float(value)
        if not math.isfinite(value):
            raise ValueError(f"{where}: {value!r} is not finite")
        below = self.min is not None and (value <= self.min if self.min_open else value < self.min)
        above = self.max is not None and (value >= self.max if self.max_open else value > self.max)
        if below or above:
            raise ValueError(
                f"{where}: {value!r} {self.unit} is outside its physical range {self.range_text()} {self.unit}"
            )
        return value


def _convert(text: str, kind: str) -> Any:
    if kind == "int":
        return int(float(text))
    if kind == "float":
        return float(text)
    if kind == "bool":
        if text not in ("True", "False"):
            raise ValueError(f"a bool default is True or False, not {text!r}")
        return text == "True"
    return text


def _bound(text: str, open_mark: str, where: str, column: str) -> tuple[float | None, bool]:
    """A ``min``/``max`` cell: ``""`` (no bound), ``"0.5"`` (inclusive) or ``">0"`` / ``"<1"`` (exclusive)."""
    text = text.strip()
    if text == "":
        return None, False
    is_open = text.startswith(open_mark)
    try:
        value = float(text[1:] if is_open else text)
    except ValueError:
        raise ValueError(
            f"{where}: {column!r} = {text!r} is not a number (optionally after {open_mark!r} for an exclusive bound)"
        ) from None
    if not math.isfinite(value):
        raise ValueError(f"{where}: {column!r} = {text!r} is not finite; leave it empty for no bound")
    return value, is_open


@functools.cache
def _load(path: Path | None = None) -> dict[str, Parameter]:
    from hoverlib.thesis import constants

    source = data_file(PARAMETERS_FILE) if path is None else Path(path)
    with source.open(encoding="utf-8") as fh:
        df = pd.read_csv(fh, dtype=str, keep_default_na=False)
    missing = [c for c in _COLUMNS if c not in df.columns]
    if missing:
        raise ValueError(f"{source.name}: missing column(s) {missing}")
    out: dict[str, Parameter] = {}
    for i, r in df.iterrows():
        where = f"{source.name} row {i + 2} ({r['name'] or 'no name'})"
        name = r["name"].strip()
        if not name.isidentifier():
            raise ValueError(f"{where}: name {name!r} is not a Python identifier")
        if name in out:
            raise ValueError(f"{where}: duplicate parameter {name!r}")
        if r["type"] not in _TYPES:
            raise ValueError(f"{where}: type {r['type']!r} is not one of {_TYPES}")
        if not r["notebooks"].strip():
            raise ValueError(f"{where}: column 'notebooks' is empty")
        if not r["description"].strip() or not r["source"].strip() or not r["label"].strip():
            raise ValueError(f"{where}: 'label', 'description' and 'source' are required")
        if len(r["label"]) > LABEL_CHARS:
            raise ValueError(f"{where}: label {r['label']!r} is longer than {LABEL_CHARS} characters")
        if r["constant"]:
            if r["default"] or r["unit"]:
                raise ValueError(
                    f"{where}: a parameter linked to constant {r['constant']!r} takes its default and unit "
                    "from data/constants.csv; leave 'default' and 'unit' empty"
                )
            default: Any = constants.get(r["constant"])
            unit = constants.unit(r["constant"])
            if r["type"] == "int":
                default = int(default)
        else:
            if r["default"] == "":
                raise ValueError(f"{where}: column 'default' is empty")
            try:
                default = _convert(r["default"], r["type"])
            except ValueError as exc:
                raise ValueError(f"{where}: default {r['default']!r}: {exc}") from None
            unit = r["unit"] or "-"
        lo, lo_open = _bound(r["min"], ">", where, "min")
        hi, hi_open = _bound(r["max"], "<", where, "max")
        if lo is not None and hi is not None and lo >= hi:
            raise ValueError(f"{where}: min {r['min']!r} is not below max {r['max']!r}")
        p = Parameter(
            name=name,
            notebooks=tuple(n.strip() for n in r["notebooks"].split(";") if n.strip()),
            constant=r["constant"],
            default=default,
            type=r["type"],
            unit=unit,
            thesis_value=r["thesis_value"],
            min=lo,
            max=hi,
            choices=tuple(c.strip() for c in r["choices"].split("|") if c.strip()),
            source=r["source"],
            label=r["label"],
            description=r["description"],
            min_open=lo_open,
            max_open=hi_open,
        )
        try:
            p.validate(default)
        except ValueError as exc:
            raise ValueError(f"{where}: its default is not allowed: {exc}") from None
        out[name] = p
    return out


def table(notebook: str | None = None, values: dict[str, Any] | None = None) -> pd.DataFrame:
    """Every parameter (of ``notebook`` only, if given): notebooks, value, default, unit, thesis value, range.

    Also ``source`` and ``description``; indexed by name. ``value`` is the one in
    ``values`` (``{name: value}``, e.g. :meth:`Inputs.values`), else the default.
    """
    values = values or {}
    rows = [
        {
            "name": p.name,
            "notebooks": "; ".join(p.notebooks),
            "value": values.get(p.name, p.default),
            "default": p.default,
            "unit": p.unit,
            "thesis value": p.thesis_value or "—",
            "range": p.range_text(),
            "source": p.source,
            "description": p.description,
        }
        for p in _load().values()
        if notebook is None or notebook in p.notebooks
    ]
    if notebook is not None and not rows:
        raise KeyError(f"no parameters declared for notebook {notebook!r} in data/parameters.csv")
    return pd.DataFrame(rows).set_index("name")


def names(notebook: str | None = None) -> list[str]:
    """All parameter names (of ``notebook`` only, if given), in file order."""
    return [n for n, p in _load().items() if notebook is None or notebook in p.notebooks]


def _unknown(name: str, pool: list[str], what: str) -> KeyError:
    close = difflib.get_close_matches(name, pool, n=3, cutoff=0.5)
    hint = f"; did you mean {', '.join(repr(c) for c in close)}?" if close else f"; known: {', '.join(pool)}"
    return KeyError(f"unknown parameter {name!r}{what}{hint}")


def spec(name: str) -> Parameter:
    """The declaration of parameter ``name``; a ``KeyError`` suggesting the nearest names if unknown."""
    params = _load()
    try:
        return params[name]
    except KeyError:
        raise _unknown(name, list(params), "") from None


def defaults(notebook: str) -> dict[str, Any]:
    """``{name: default}`` of the parameters of ``notebook`` (file stem, e.g. ``"ch05_static_measurements"``)."""
    out = {n: _load()[n].default for n in names(notebook)}
    if not out:
        raise KeyError(f"no parameters declared for notebook {notebook!r} in data/parameters.csv")
    return out


def check(notebook: str | None = None, **values: Any) -> dict[str, Any]:
    """Validate ``values`` (of ``notebook``'s parameters, if given); return them converted.

    Raises
    ------
    KeyError
        For an unknown name (or one that ``notebook`` does not declare), with the nearest names.
    ValueError
        For a value of the wrong type, not finite, or outside its physical range.
    """
    pool = names(notebook)
    out = {}
    for k, v in values.items():
        if k not in pool:
            raise _unknown(k, pool, f" for notebook {notebook!r}" if notebook else "") from None
        out[k] = _load()[k].validate(v)
    return out


@dataclass(frozen=True)
class Inputs:
    """The named inputs of one page, as values: a frozen dataclass, one field per parameter.

    A page declares a subclass with ``NOTEBOOK`` (its notebook stem) and one
    field per parameter that ``data/parameters.csv`` declares for it, in any
    order; :meth:`build` makes one from the registry's defaults and any
    reader's values, validated. Being frozen and comparable, an instance is a
    cache key: ``functools.cache`` on a function of it recomputes for other
    values and shares the result for equal ones.
    """

    NOTEBOOK: ClassVar[str] = ""

    @classmethod
    def build(cls, **values: Any) -> Self:
        """The page's inputs: every parameter at its default, but for ``values`` (validated).

        Raises
        ------
        KeyError
            For a name the page does not declare (with the nearest names).
        ValueError
            For a value of the wrong type, not finite, or outside its physical range.
        TypeError
            When the class's fields are not exactly the page's declared parameters.
        """
        declared = names(cls.NOTEBOOK)
        fields = [f.name for f in dataclasses.fields(cls)]
        if sorted(fields) != sorted(declared):
            raise TypeError(
                f"{cls.__module__}.{cls.__qualname__} has the fields {sorted(fields)}, but data/parameters.csv "
                f"declares {sorted(declared)} for notebook {cls.NOTEBOOK!r}"
            )
        return cls(**(defaults(cls.NOTEBOOK) | check(cls.NOTEBOOK, **values)))

    def values(self) -> dict[str, Any]:
        """``{name: value}`` of every parameter, in the registry's order."""
        return {n: getattr(self, n) for n in names(self.NOTEBOOK)}

    def replace(self, **values: Any) -> Self:
        """These inputs with ``values`` changed (validated, as :meth:`build`)."""
        return type(self).build(**(self.values() | values))

    def changed(self) -> dict[str, Any]:
        """``{name: value}`` of the parameters that differ from their defaults (empty at the thesis's values)."""
        base = defaults(self.NOTEBOOK)
        return {n: v for n, v in self.values().items() if v != base[n]}

    def table(self) -> pd.DataFrame:
        """The page's parameters with these values (:func:`table` of ``NOTEBOOK``)."""
        return table(self.NOTEBOOK, self.values())


def notebooks() -> list[str]:
    """Every notebook stem that declares at least one parameter, in order of first appearance."""
    out: list[str] = []
    for p in _load().values():
        out += [n for n in p.notebooks if n not in out]
    return out


_TRUE = {"true": True, "false": False}


def parse(name: str, text: str) -> Any:
    """Parameter ``name``'s value from the text a reader typed (``"0.6"``, ``"1e-3"``, ``"True"``, ``"zoh"``).

    The text is converted to the parameter's declared type, then validated
    (:meth:`Parameter.validate`). ``"12"`` is accepted for a float, ``"12.0"``
    for an int; ``"true"``/``"false"`` (any case) for a bool.

    Raises
    ------
    KeyError
        For an unknown name, with the nearest names.
    ValueError
        For text that is not of the parameter's type, or a value outside its range.
    """
    p = spec(name)
    where = f"parameter {name!r} ({p.description})"
    raw = text.strip()
    value: Any
    if p.type == "str":
        value = raw
    elif p.type == "bool":
        if raw.lower() not in _TRUE:
            raise ValueError(f"{where}: expected True or False, got {text!r}")
        value = _TRUE[raw.lower()]
    else:
        try:
            value = float(raw)
        except ValueError:
            raise ValueError(f"{where}: expected a number ({p.type}), got {text!r}") from None
        if p.type == "int":
            if not math.isfinite(value) or value != int(value):
                raise ValueError(f"{where}: expected an integer, got {text!r}")
            value = int(value)
    return p.validate(value)


def comment(name: str) -> str:
    """The comment of ``name``'s line in a ``parameters`` cell: its unit and its label (the table gives the rest)."""
    p = spec(name)
    return f"[{p.unit}] {p.label}"


def cell_source(notebook: str) -> str:
    """The ``parameters`` cell of ``notebook`` as the registry declares it, one assignment a line.

    >>> print(cell_source("ch05_static_measurements").splitlines()[0])
    c_d = 0.5  # [-] feed-orifice discharge coefficient (Eq 5.1)
    """
    return "\n".join(f"{n} = {v!r}  # {comment(n)}" for n, v in defaults(notebook).items())


def read_cell(source: str) -> dict[str, tuple[Any, str]]:
    """The assignments of a ``parameters`` cell: ``{name: (value, comment)}``.

    Every non-blank line must be ``name = <literal>  # comment`` (papermill
    overrides a parameters cell by appending assignments, so the cell must
    hold nothing else). Blank lines and lines that are only a comment are
    allowed.

    Raises
    ------
    ValueError
        Naming the line that is not a literal assignment to one name, or a
        name assigned twice.
    """
    import ast
    import io
    import tokenize

    comments: dict[int, str] = {}
    for tok in tokenize.generate_tokens(io.StringIO(source).readline):
        if tok.type == tokenize.COMMENT:
            comments[tok.start[0]] = tok.string.lstrip("#").strip()
    out: dict[str, tuple[Any, str]] = {}
    for stmt in ast.parse(source).body:
        line = stmt.lineno
        text = ast.get_source_segment(source, stmt)
        if not (isinstance(stmt, ast.Assign) and len(stmt.targets) == 1 and isinstance(stmt.targets[0], ast.Name)):
            raise ValueError(f"parameters cell line {line}: {text!r} is not an assignment to one name")
        if stmt.end_lineno != line:
            raise ValueError(f"parameters cell line {line}: an assignment must fit on one line")
        try:
            value = ast.literal_eval(stmt.value)
        except ValueError:
            raise ValueError(f"parameters cell line {line}: {text!r} does not assign a literal") from None
        name = stmt.targets[0].id
        if name in out:
            raise ValueError(f"parameters cell line {line}: {name!r} is assigned twice")
        out[name] = (value, comments.get(line, ""))
    return out


def markdown(notebook: str | None = None) -> str:
    """The declarations of :func:`table` (of ``notebook`` only, if given) as a Markdown table, for docs."""
    t = table(notebook).drop(columns="value")
    if notebook is not None:
        t = t.drop(columns="notebooks")
    return t.reset_index().to_markdown(index=False)


def main(argv: list[str] | None = None) -> int:
    """``python -m hoverlib.parameters [NOTEBOOK]``: print the registry (of one notebook) as Markdown."""
    import argparse
    import sys

    ap = argparse.ArgumentParser(prog="python -m hoverlib.parameters", description=main.__doc__)
    ap.add_argument("notebook", nargs="?", help="notebook stem, e.g. ch05_static_measurements")
    args = ap.parse_args(argv)
    try:
        print(markdown(args.notebook))
    except KeyError as exc:
        print(f"error: {exc.args[0]}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
