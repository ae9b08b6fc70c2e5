"""Bad input gets an error that names the problem: the row type and the shared fixtures of every bad-input table.

Each test module keeps, beside its other tests, a table ``BAD_INPUT`` of
:class:`Case` rows for the module it tests: the call, the exception class and
a key phrase the message must contain (a regular expression naming the
argument, the row or the value), so that nothing is silently dropped, clipped
or returned as NaN. ``call`` receives a temporary folder for CSV cases.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import control
import numpy as np
import pandas as pd
import pytest
import sympy as sp
from matplotlib.figure import Figure

from hoverlib.craft import heave, sea
from hoverlib.thesis import data

NAN = math.nan
DATA = Path(__file__).resolve().parents[1] / "data"
X, Y = sp.symbols("x y")
TF1 = control.tf([1.0], [1.0, 1.0])
#: Appendix A's flow path (Table B) and an air bulk modulus, for the lumped-model rows
LUMP = dict(r_h=2e3, rho=1.225, length_m=1.43, area_m2=0.087, volume_m3=0.125, beta_ef_pa=1.4e5)
UNSTABLE = control.tf([1.0], [1.0, -1.0])  # a pole at s = +1
IMPROPER = control.tf([1.0, 0.0, 0.0], [1.0, 1.0])  # numerator degree 2 over degree 1
DISCRETE = control.tf([1.0], [1.0, 0.5], 0.1)  # discrete-time, dt = 0.1 s
PLANT = heave.flat_plate_heave()  # Chapter 8's design plant, Eq 7.11
SEA4 = sea.sea_filter(4)  # the Beaufort-4 filter of Table 8.1
NOISE = math.sqrt(0.001)  # |M| of Table 8.3
F_GRID = np.geomspace(0.1, 10.0, 50)  # a frequency grid (Hz)
T_REC = np.linspace(0.0, 2.0, 2001)  # a record of 2 s at 1 kHz
T51 = data.load_table_5_1()
GOOD_LEDGER = DATA / "thesis_values.csv"
MC_COLUMNS = pd.DataFrame(columns=["system", "method", "start", "success", "nfev", "pole_error"])
MC_ROW = pd.DataFrame(
    {"system": ["x"], "method": ["powell"], "start": ["auto"], "success": [True], "nfev": [10], "pole_error": [0.1]}
)


@dataclass(frozen=True)
class Case:
    """One bad input: ``call(tmp_path)`` must raise ``exc`` with a message matching ``match``."""

    id: str
    call: Callable[[Path], object]
    match: str
    exc: type[BaseException] = ValueError


def check(case: Case, tmp_path: Path) -> None:
    """``case.call`` raises ``case.exc`` and its message names the problem (``case.match``)."""
    with pytest.raises(case.exc, match=case.match):
        case.call(tmp_path)


def csv_copy(tmp: Path, name: str, edit: Callable[[list[str]], list[str]]) -> Path:
    """A copy of data/<name> with its lines edited."""
    lines = (DATA / name).read_text().splitlines()
    out = tmp / name
    edited = edit(lines)
    out.write_text("\n".join(edited) + "\n" if edited else "")
    return out


def with_cell(lines: list[str], row: int, col: int, value: str) -> list[str]:
    """``lines`` of a CSV with cell (``row``, ``col``) replaced by ``value``."""
    cells = lines[row].split(",")
    cells[col] = value
    return lines[:row] + [",".join(cells)] + lines[row + 1 :]


def ledger_copy(tmp: Path, edit: Callable[[pd.DataFrame], pd.DataFrame]) -> Path:
    """A copy of the ledger with its rows edited."""
    df = pd.read_csv(GOOD_LEDGER, dtype=str, keep_default_na=False)
    out = tmp / "thesis_values.csv"
    edit(df).to_csv(out, index=False)
    return out


def fig_lines(colours: list[str], marker: str = "") -> Figure:
    """A figure of one line per colour, each with a legend label."""
    fig = Figure()
    ax = fig.add_subplot()
    for i, c in enumerate(colours):
        ax.plot([0, 1], [i, i + 1], color=c, marker=marker or None, label=f"line {i}")
    return fig


def fig_titled(title: str) -> Figure:
    """A figure with the axes title ``title``."""
    fig = Figure()
    ax = fig.add_subplot()
    ax.plot([0, 1], [0, 1])
    ax.set_title(title)
    return fig


def main_error(argv: list[str]) -> None:
    """Run ``python -m hoverlib.whatif argv``: a non-zero exit raises ValueError with its stderr."""
    import contextlib
    import io

    from hoverlib.book import whatif

    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        rc = whatif.main(argv)
    if rc:
        raise ValueError(f"exit {rc}: {err.getvalue().strip()}")
