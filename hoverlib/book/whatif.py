"""A what-if run: one chapter re-executed with other parameters, never touching ``book/``.

::

    make whatif NB=ch05_static_measurements PARAMS="c_d=0.6 rho=1.2"
    python -m hoverlib.whatif ch05_static_measurements c_d=0.6 rho=1.2

does three things:

1. checks the notebook and every ``name=value`` against the parameter
   registry (``data/parameters.csv``, :mod:`hoverlib.thesis.parameters`): an unknown
   notebook or name is refused with the nearest ones, a value of the wrong type
   or outside its physical range with the range; nothing is written before
   every check has passed;
2. re-executes the notebook with papermill, the values injected after its
   ``parameters`` cell, into ``build/whatif/<notebook>.ipynb`` (git-ignored;
   the stored outputs in ``book/`` that nbval compares are never written);
3. rebuilds that chapter's ledger rows (:func:`ledger_ids`) twice, as the
   scorecard does (:meth:`hoverlib.ledger.Chapter.card`): from the page's inputs
   at their defaults, and from the page's inputs with the reader's values, so
   that the numbers, not only the notebook, see them. It prints, for each
   row, the thesis value, the default rebuilt value, the what-if value, the
   stored status and the status the row would have, marking the rows whose
   status would change (:func:`implied_status`).

Steps 1 and 3 alone (no notebook execution) are :func:`compare`;
``--no-execute`` on the command line.
"""

from __future__ import annotations

import argparse
import difflib
import math
import os
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from hoverlib.ledger import page_prefix, page_rows
from hoverlib.ledger.report import format_card
from hoverlib.thesis import parameters as params

__all__ = [
    "repository",
    "book_dir",
    "chapter_notebooks",
    "notebook_path",
    "ledger_ids",
    "parse_assignments",
    "implied_status",
    "compare",
    "execute",
    "WhatIf",
    "run",
    "main",
]

def repository(start: Path | None = None) -> Path:
    """The checkout of the book at or above ``start`` (default: the working directory): it holds ``book/_toc.yml``.

    A what-if run re-executes a page of the book, so it needs the book's
    sources; the library itself ships none of them.

    Raises
    ------
    FileNotFoundError
        If neither ``start`` nor a folder above it holds ``book/_toc.yml``.
    """
    here = Path.cwd() if start is None else Path(start)
    for folder in (here.resolve(), *here.resolve().parents):
        if (folder / "book" / "_toc.yml").is_file():
            return folder
    raise FileNotFoundError(
        f"no checkout of the book (a folder with book/_toc.yml) at or above {here}: run the what-if from the repository"
    )


def book_dir() -> Path:
    """The ``book/`` folder of :func:`repository`."""
    return repository() / "book"



def chapter_notebooks() -> list[str]:
    """Stems of the chapter and appendix notebooks in ``book/`` (``ch05_...``, ``appD_...``), sorted."""
    return sorted(p.stem for p in book_dir().glob("*.ipynb") if _is_page(p.stem))


def _is_page(stem: str) -> bool:
    try:
        page_prefix(stem)
    except ValueError:
        return False
    return True


def notebook_path(notebook: str) -> Path:
    """``book/<notebook>.ipynb`` for a chapter or appendix stem (a ``.ipynb`` suffix or ``book/`` is accepted).

    Raises
    ------
    ValueError
        If there is no such chapter notebook; the message names the nearest ones.
    """
    stem = Path(notebook).name.removesuffix(".ipynb")
    known = chapter_notebooks()
    if stem not in known:
        close = difflib.get_close_matches(stem, known, n=3, cutoff=0.4)
        hint = f"did you mean {', '.join(close)}?" if close else f"known: {', '.join(known)}"
        raise ValueError(f"no chapter notebook {notebook!r} in book/; {hint}")
    return book_dir() / f"{stem}.ipynb"


def ledger_ids(notebook: str, ledger: pd.DataFrame | None = None) -> list[str]:
    """The ledger rows of ``notebook``, in ledger order (:func:`hoverlib.ledger.page_rows`: the one rule)."""
    return page_rows(page_prefix(notebook), ledger)


def parse_assignments(notebook: str, assignments: Sequence[str]) -> dict[str, Any]:
    """``["c_d=0.6", "rho=1.2"]`` -> ``{"c_d": 0.6, "rho": 1.2}``, checked against ``notebook``'s parameters.

    Raises
    ------
    KeyError
        For a name that ``notebook`` does not declare, with the nearest names
        (and the notebooks that do declare it, if any).
    ValueError
        For a token that is not ``name=value``, a name given twice, a value
        of the wrong type or outside its physical range.
    """
    declared = params.names(notebook)
    if not declared:
        raise KeyError(f"no parameters declared for notebook {notebook!r} in data/parameters.csv")
    out: dict[str, Any] = {}
    for token in assignments:
        name, sep, text = token.partition("=")
        name = name.strip()
        if not sep or not name or not text.strip():
            raise ValueError(f"{token!r} is not name=value (e.g. c_d=0.6)")
        if name in out:
            raise ValueError(f"parameter {name!r} is given twice")
        if name not in declared:
            close = difflib.get_close_matches(name, declared, n=3, cutoff=0.5)
            hint = f"did you mean {', '.join(map(repr, close))}?" if close else f"known: {', '.join(declared)}"
            other = params.spec(name).notebooks if name in params.names() else ()
            elsewhere = f" ({name!r} is a parameter of {', '.join(other)})" if other else ""
            raise KeyError(f"unknown parameter {name!r} for notebook {notebook!r}{elsewhere}; {hint}")
        out[name] = params.parse(name, text)
    return out


_PASSING = {"printed data": "reproduced", "arithmetic": "reproduced", "surrogate": "recovered (surrogate)"}


def implied_status(status: str, evidence: str, within: bool, rebuilt: float) -> str:
    """The status a ledger row would carry with this rebuilt value.

    A judged row keeps its status while its check holds, and otherwise takes
    the other side: a ``reproduced`` or ``recovered (surrogate)`` row out of
    tolerance would be ``not reproduced``; a ``misprint`` or ``not reproduced``
    row within tolerance would be ``reproduced`` (``recovered (surrogate)`` for
    surrogate evidence). ``ambiguous``, ``not identifiable`` and ``rebuilt
    only`` rows are not judged and keep their status; a rebuild that gives no
    finite value is ``"no value"``.

    Raises
    ------
    ValueError
        for a status or an evidence class outside the ledger's closed vocabularies
        (:data:`hoverlib.ledger.STATUSES`, :data:`~hoverlib.ledger.EVIDENCE`).
    """
    from hoverlib.ledger import EVIDENCE, STATUSES

    if status not in STATUSES:
        raise ValueError(f"status {status!r} is not one of {STATUSES}")
    if evidence not in EVIDENCE:
        raise ValueError(f"evidence {evidence!r} is not one of {EVIDENCE}")
    if not math.isfinite(rebuilt):
        return "no value"
    if status in ("reproduced", "recovered (surrogate)"):
        return status if within else "not reproduced"
    if status in ("misprint", "not reproduced"):
        return _PASSING[evidence] if within else status
    return status


def _card(ids: list[str], inputs: Any) -> pd.DataFrame:
    """The page's rows ``ids`` rebuilt from ``inputs`` and judged, with the shown value and the implied status."""
    from hoverlib.book.replication import page_of

    card, _ = page_of(ids[0]).card(ids, inputs)
    shown = format_card(card)
    card = card.set_index("id")
    card["shown"] = shown["rebuilt"]
    card["implied"] = [
        implied_status(r.status, r.evidence, bool(r.within), float(r.rebuilt)) for r in card.itertuples()
    ]
    return card


def compare(notebook: str, **values: Any) -> pd.DataFrame:
    """The ledger rows of ``notebook`` at the defaults and with ``values``.

    Columns: ``unit``, ``thesis`` (as printed), ``default`` and ``what-if``
    (the rebuilt values as the scorecard formats them), ``default_value`` and
    ``whatif_value`` (the floats), ``status`` (stored), ``what-if status``
    (:func:`implied_status`) and ``changes`` (``True`` where they differ).
    Index: the row ids (:func:`ledger_ids`).

    Raises
    ------
    ValueError
        for a notebook that is not a chapter notebook of ``book/``, or a value of the
        wrong type or outside its range.
    KeyError
        for a parameter the notebook does not declare.
    """
    from hoverlib.book.replication import page_of

    notebook = notebook_path(notebook).stem
    values = params.check(notebook, **values)
    ids = ledger_ids(notebook)
    columns = ["unit", "thesis", "default", "what-if", "default_value", "whatif_value", "status", "what-if status"]
    if not ids:
        return pd.DataFrame(columns=[*columns, "changes"], index=pd.Index([], name="id"))
    page = page_of(ids[0])
    base = _card(ids, page.inputs.build())
    new = _card(ids, page.inputs.build(**values))
    out = pd.DataFrame(
        {
            "unit": base["unit"],
            "thesis": [p or "—" for p in base["printed"]],
            "default": base["shown"],
            "what-if": new["shown"],
            "default_value": base["rebuilt"],
            "whatif_value": new["rebuilt"],
            "status": base["status"],
            "what-if status": new["implied"],
        }
    )
    out["changes"] = out["status"] != out["what-if status"]
    out.index.name = "id"
    return out


def execute(notebook: str, values: dict[str, Any], out_dir: Path | None = None, timeout: int = 600) -> Path:
    """Re-execute ``notebook`` with papermill and ``values`` into ``out_dir``; return the output path.

    The kernel runs in ``book/`` (as nbval and Jupyter Book run it) and is the
    ``python3`` kernel of this environment. ``out_dir`` must lie outside
    ``book/``.
    """
    import papermill

    src = notebook_path(notebook)
    book = book_dir()
    out_dir = (repository() / "build" / "whatif" if out_dir is None else Path(out_dir)).resolve()
    if out_dir == book or book in out_dir.parents:
        raise ValueError(f"a what-if run never writes into book/: choose another output folder than {out_dir}")
    _check_parameters_cell(src)
    out_dir.mkdir(parents=True, exist_ok=True)
    dst = out_dir / src.name
    # the environment's own kernelspec first, before any user-level "python3" kernel
    share = str(Path(sys.prefix) / "share" / "jupyter")
    saved = os.environ.get("JUPYTER_PATH")
    os.environ["JUPYTER_PATH"] = os.pathsep.join([share, saved] if saved else [share])
    try:
        papermill.execute_notebook(
            str(src),
            str(dst),
            parameters=values,
            kernel_name="python3",
            cwd=str(book),
            progress_bar=False,
            execution_timeout=timeout,
        )
    finally:
        if saved is None:
            del os.environ["JUPYTER_PATH"]
        else:
            os.environ["JUPYTER_PATH"] = saved
    return dst


def _check_parameters_cell(path: Path) -> None:
    import nbformat

    nb = nbformat.read(path, as_version=4)
    tagged = [i for i, c in enumerate(nb.cells) if "parameters" in c.get("metadata", {}).get("tags", [])]
    if len(tagged) != 1:
        raise ValueError(f"{path.name} has {len(tagged)} cells tagged 'parameters'; a what-if run needs exactly one")


@dataclass(frozen=True)
class WhatIf:
    """The outcome of :func:`run`: the notebook, the values, the ledger comparison and the executed copy."""

    notebook: str
    values: dict[str, Any]
    rows: pd.DataFrame
    output: Path | None

    def report(self) -> str:
        """The comparison as the command line prints it."""
        shown = ", ".join(f"{k}={v!r}" for k, v in self.values.items()) or "the defaults"
        t = self.rows[["unit", "thesis", "default", "what-if", "status", "what-if status"]].copy()
        t[""] = ["<- status changes" if c else "" for c in self.rows["changes"]]
        moved = int((self.rows["default"] != self.rows["what-if"]).sum())
        lines = [
            f"what-if {self.notebook} with {shown}",
            "",
            t.to_string(),
            "",
            f"{len(t)} ledger rows; {moved} rebuilt values moved; "
            f"{int(self.rows['changes'].sum())} statuses would change",
        ]
        if self.output is not None:
            lines.append(f"executed notebook: {_shown_path(self.output)}")
        if self.rows.empty:
            lines[2] = f"(the ledger has no rows with ids starting {page_prefix(self.notebook)}.)"
        return "\n".join(lines)


def _shown_path(p: Path) -> str:
    try:
        return str(p.resolve().relative_to(repository()))
    except ValueError:
        return str(p)


def run(
    notebook: str, assignments: Sequence[str], out_dir: Path | None = None, execute_notebook: bool = True
) -> WhatIf:
    """Check ``assignments`` (``"name=value"``), execute the notebook (unless told not to) and compare the ledger."""
    stem = notebook_path(notebook).stem
    values = parse_assignments(stem, assignments)
    output = execute(stem, values, out_dir) if execute_notebook else None
    return WhatIf(stem, values, compare(stem, **values), output)


def main(argv: list[str] | None = None) -> int:
    """Command line: ``python -m hoverlib.whatif NOTEBOOK [name=value ...] [--out DIR] [--no-execute]``."""
    ap = argparse.ArgumentParser(
        prog="python -m hoverlib.whatif",
        description="Re-execute one chapter with other parameters into build/whatif/ and compare its ledger rows.",
    )
    ap.add_argument("notebook", help="chapter notebook stem, e.g. ch05_static_measurements")
    ap.add_argument("assignments", nargs="*", metavar="name=value", help="parameters, e.g. c_d=0.6 rho=1.2")
    ap.add_argument("--out", type=Path, default=None, help="output folder (default build/whatif/ of the repository)")
    ap.add_argument("--no-execute", action="store_true", help="compare the ledger rows only")
    ap.add_argument("--list", action="store_true", help="list the notebook's parameters and exit")
    args = ap.parse_args(argv)
    try:
        if args.list:
            print(params.markdown(notebook_path(args.notebook).stem))
            return 0
        result = run(args.notebook, args.assignments, args.out, execute_notebook=not args.no_execute)
    except (KeyError, ValueError) as exc:
        print(f"whatif: error: {exc.args[0] if exc.args else exc}", file=sys.stderr)
        return 2
    except Exception as exc:  # a cell of the re-executed notebook failed: say where, keep the copy
        from papermill.exceptions import PapermillExecutionError

        if not isinstance(exc, PapermillExecutionError):
            raise
        print(
            f"whatif: the notebook failed in cell {exc.exec_count} ({exc.ename}: {exc.evalue}); "
            f"the partial run is in {_shown_path(Path(args.out))}",
            file=sys.stderr,
        )
        return 1
    print(result.report())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
