"""The replication ledger: every thesis number the book reproduces, as code.

``data/thesis_values.csv`` lists one row per thesis number: where it is printed,
its value, unit, tolerance and why that tolerance, and a status. This module
loads and validates the file and judges one row against its rebuilt value
(:func:`check_row`); :mod:`hoverlib.ledger.registry` maps each row ``id`` to the
function that rebuilds it.

Evidence classes
----------------
Every row says what kind of evidence it is (column ``evidence``):

``printed data``
    rebuilt from the thesis's printed tables (a Table 5.1 flow rate from the
    printed pressures);
``arithmetic``
    computed from printed results (the damping ratio of a printed polynomial);
``surrogate``
    recovered from a *surrogate experiment*: a trace simulated from the
    thesis's own model with seeded noise, then identified back. Such a row
    shows that the printed model is identifiable from the described
    experiment, never that the thesis agrees with a measurement.

Statuses (a closed vocabulary, :data:`STATUSES`)
------------------------------------------------
``reproduced``
    printed-data or arithmetic row: the rebuilt value lies within the row's
    tolerance of the thesis value.
``recovered (surrogate)``
    surrogate row within its tolerance (never plain ``reproduced``).

    A *reproduced* or *recovered* row must be able to fail: its tolerance is
    below half its printed value (a printed 0 aside). A print too coarse for
    that is *too coarse to check*.
``explained (working precision)``
    printed-data or arithmetic row whose exact rebuilt value misses the print,
    while the same arithmetic carried at the thesis's own working precision (its
    rounded or truncated intermediates, registered as the row's *working* value)
    reproduces it. The row is judged on the working value (within tolerance)
    and the exact value (outside it); ``note`` names the reading and the other
    cell that corroborates it, and the errata entry shows the mechanism.
``too coarse to check``
    a print that cannot tell the number from its neighbours (half a unit of its
    last digit is half the value or more): the rebuilt value must lie within the
    tolerance, but the row checks nothing and no count of checks includes it.
``restated input``
    the cell restates an input of the computation (or copies one): shown, must
    agree, never counted as a check; ``note`` names the input.
``not identifiable``
    surrogate row: the described experiment cannot determine the parameter;
    ``note`` says why (its Cramer-Rao bound, say) and the row names its
    errata entry. The rebuilt value must be finite and is not judged.
``misprint``
    the thesis value disagrees with the thesis's own formula or data; the row
    points at its errata entry. The rebuilt value must lie *outside* the
    tolerance: if it agrees, the status is stale and the check fails.
``ambiguous``
    only for a thesis text that admits two readings; the rebuilt value is
    shown against the thesis value with the reading used in ``note`` (errata
    entry required), and is not judged.
``not reproduced``
    an honest failure with its cause in ``note``; must lie outside tolerance.
    Its errata entry lists the readings tried.
``rebuilt only``
    a quantity the thesis uses but never prints (e.g. the orifice area A_o);
    there is no thesis value and the rebuilt value must be finite.

One slip, one count
-------------------
A row whose mismatch follows from another row's (a knock-on: a product of a
wrong cell) names that row in ``follows_from``; :func:`independent` counts the
distinct slips behind a set of rows.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib.resources.abc import Traversable
from pathlib import Path

import numpy as np
import pandas as pd

from hoverlib.tables import data_file

__all__ = [
    "LEDGER_FILE",
    "LEDGER_COLUMNS",
    "STATUSES",
    "EVIDENCE",
    "ALLOWED",
    "Check",
    "check_row",
    "load_ledger",
    "record",
    "CHECKS",
    "independent",
]

#: the ledger's file among the shipped tables (``data/thesis_values.csv``)
LEDGER_FILE = "thesis_values.csv"

STATUSES = (
    "reproduced",
    "recovered (surrogate)",
    "explained (working precision)",
    "too coarse to check",
    "restated input",
    "not identifiable",
    "misprint",
    "ambiguous",
    "not reproduced",
    "rebuilt only",
)
"""The closed status vocabulary (see the module docstring); every issue and page uses these strings."""

EVIDENCE = ("printed data", "arithmetic", "surrogate")
"""The evidence classes (see the module docstring)."""

#: statuses allowed for each evidence class
_PRINTED = (
    "reproduced",
    "explained (working precision)",
    "too coarse to check",
    "restated input",
    "misprint",
    "ambiguous",
    "not reproduced",
    "rebuilt only",
)
ALLOWED = {
    "printed data": _PRINTED,
    "arithmetic": _PRINTED,
    "surrogate": (
        "recovered (surrogate)",
        "too coarse to check",
        "not identifiable",
        "ambiguous",
        "not reproduced",
        "rebuilt only",
    ),
}

#: the statuses of rows that check a number the thesis prints (judged against it, able to fail)
CHECKS = (
    "reproduced",
    "recovered (surrogate)",
    "explained (working precision)",
    "misprint",
    "not reproduced",
)
#: the statuses whose rows are thesis slips or unexplained misses, the roots ``follows_from`` may name
_ROOTS = ("misprint", "not reproduced", "explained (working precision)")

LEDGER_COLUMNS = [
    "id",
    "chapter",
    "source",
    "quantity",
    "thesis_value",
    "printed_as",
    "unit",
    "rel_tol",
    "abs_tol",
    "tolerance_reason",
    "evidence",
    "status",
    "errata",
    "note",
    "follows_from",
]

def load_ledger(path: str | Path | Traversable | None = None) -> pd.DataFrame:
    """Load and validate the ledger (default: the shipped ``data/thesis_values.csv``).

    Raises
    ------
    ValueError
        naming the file, row and column of a malformed entry: a missing column,
        a duplicate id, an unknown status, a non-numeric value or tolerance,
        both or neither tolerance on a judged row, or a missing reason.
    """
    path = data_file(LEDGER_FILE) if path is None else Path(path) if isinstance(path, str) else path
    with path.open(encoding="utf-8") as fh:
        df = pd.read_csv(fh, dtype=str, keep_default_na=False)
    missing = [c for c in LEDGER_COLUMNS if c not in df.columns]
    if missing:
        raise ValueError(f"{path.name}: missing column(s) {missing}")
    df = df[LEDGER_COLUMNS].copy()
    for col in ("id", "chapter", "source", "quantity", "evidence", "status"):
        for i, v in df[col].items():
            if not v.strip():
                raise ValueError(f"{path.name} row {i + 2}: column {col!r} is empty")
    dup = df["id"][df["id"].duplicated()]
    if not dup.empty:
        raise ValueError(f"{path.name}: duplicate id(s) {sorted(set(dup))}")
    for i, row in df.iterrows():
        where = f"{path.name} row {i + 2} (id {row['id']})"
        if row["status"] not in STATUSES:
            raise ValueError(f"{where}: status {row['status']!r} is not one of {STATUSES}")
        if row["evidence"] not in EVIDENCE:
            raise ValueError(f"{where}: evidence {row['evidence']!r} is not one of {EVIDENCE}")
        if row["status"] not in ALLOWED[row["evidence"]]:
            raise ValueError(
                f"{where}: status {row['status']!r} is not allowed for evidence {row['evidence']!r} "
                f"(allowed: {ALLOWED[row['evidence']]})"
            )
        for col in ("thesis_value", "rel_tol", "abs_tol"):
            if row[col] != "":
                try:
                    x = float(row[col])
                except ValueError:
                    raise ValueError(f"{where}: column {col!r} = {row[col]!r} is not a number") from None
                if not math.isfinite(x):
                    raise ValueError(f"{where}: column {col!r} is not finite")
                if col != "thesis_value" and x < 0:
                    raise ValueError(f"{where}: column {col!r} is negative")
        if row["status"] == "rebuilt only":
            if row["thesis_value"] != "":
                raise ValueError(f"{where}: a 'rebuilt only' row has no thesis value")
            continue
        if row["thesis_value"] == "":
            raise ValueError(f"{where}: column 'thesis_value' is empty")
        has_rel, has_abs = row["rel_tol"] != "", row["abs_tol"] != ""
        if has_rel == has_abs:
            raise ValueError(f"{where}: give exactly one of rel_tol and abs_tol")
        if not row["tolerance_reason"].strip():
            raise ValueError(f"{where}: column 'tolerance_reason' is empty")
        if row["status"] in ("misprint", "ambiguous", "not identifiable") and not row["errata"].strip():
            raise ValueError(f"{where}: a {row['status']!r} row must name its errata entry")
        if row["status"] in ("not reproduced", "not identifiable") and not row["note"].strip():
            raise ValueError(f"{where}: a {row['status']!r} row must say why in 'note'")
        if row["status"] == "explained (working precision)" and not (row["errata"].strip() and row["note"].strip()):
            raise ValueError(f"{where}: an 'explained (working precision)' row names its errata entry and reading")
        if row["status"] == "restated input" and not row["note"].strip():
            raise ValueError(f"{where}: a 'restated input' row names the input it restates in 'note'")
        thesis = float(row["thesis_value"])
        half = abs(thesis) / 2
        tol = float(row["abs_tol"]) if has_abs else float(row["rel_tol"]) * abs(thesis)
        if row["status"] in ("reproduced", "recovered (surrogate)") and thesis != 0 and tol >= half:
            raise ValueError(
                f"{where}: a {row['status']!r} row must be able to fail, but its tolerance {tol:g} is half its "
                f"value {thesis:g} or more (a print that coarse is 'too coarse to check')"
            )
        if row["status"] == "too coarse to check" and tol < half:
            raise ValueError(f"{where}: tolerance {tol:g} is below half the value {thesis:g}: the row can be judged")
    _check_follows_from(df, path.name)
    return df


def _check_follows_from(df: pd.DataFrame, fname: str) -> None:
    status = dict(zip(df["id"], df["status"], strict=True))
    parent = {r: f for r, f in zip(df["id"], df["follows_from"], strict=True) if f}
    for rid, root in parent.items():
        where = f"{fname} (id {rid}), column 'follows_from'"
        if root not in status:
            raise ValueError(f"{where}: {root!r} is not a ledger row")
        if status[root] not in _ROOTS:
            raise ValueError(f"{where}: {root!r} is {status[root]!r}, not a slip or a miss ({_ROOTS})")
        seen = {rid}
        while root in parent:
            if root in seen:
                raise ValueError(f"{where}: the chain of follows_from from {rid!r} loops")
            seen.add(root)
            root = parent[root]


def independent(rows: pd.DataFrame, table: pd.DataFrame | None = None) -> int:
    """How many distinct slips lie behind ``rows``: each row's root through ``follows_from``, counted once.

    The chain is followed through ``table`` (default ``rows``), so that a root outside ``rows`` counts.
    """
    table = rows if table is None else table
    parent = dict(zip(table["id"], table["follows_from"], strict=True))
    roots = set()
    for rid in rows["id"]:
        root = rid
        while parent.get(root):
            root = parent[root]
        roots.add(root)
    return len(roots)


@dataclass(frozen=True)
class Check:
    """The outcome of checking one ledger row."""

    id: str
    thesis: float
    rebuilt: float
    error: float  # relative error when the row has rel_tol, absolute otherwise (of the judged value)
    tol: float
    within: bool
    ok: bool
    message: str
    working: float = math.nan  # the value at the thesis's working precision, where the row has one


def _error(row: pd.Series, value: float, thesis: float) -> float:
    if row["abs_tol"] != "":
        return abs(value - thesis)
    return abs(value - thesis) / abs(thesis) if thesis != 0 else abs(value)


def check_row(row: pd.Series, rebuilt: float, working: float = math.nan) -> Check:
    """Judge one ledger row against its rebuilt value (and working-precision value), according to its status."""
    rid, status = row["id"], row["status"]
    if status == "rebuilt only":
        ok = bool(np.isfinite(rebuilt))
        msg = "" if ok else f"ledger row {rid}: rebuilt value is {rebuilt}"
        return Check(rid, math.nan, rebuilt, math.nan, math.nan, ok, ok, msg)
    thesis = float(row["thesis_value"])
    tol = float(row["abs_tol"]) if row["abs_tol"] != "" else float(row["rel_tol"])
    err = _error(row, rebuilt, thesis)
    within = bool(np.isfinite(rebuilt) and err <= tol)
    kind = "abs" if row["abs_tol"] != "" else "rel"
    desc = (
        f"ledger row {rid} ({row['source']}, {row['quantity']}): thesis {thesis:g} {row['unit']}, "
        f"rebuilt {rebuilt:.6g}, {kind} error {err:.3g} vs tolerance {tol:g}"
    )
    if status in ("reproduced", "recovered (surrogate)", "too coarse to check", "restated input"):
        ok = within
        msg = "" if ok else f"{desc}: status {status!r} but out of tolerance"
    elif status == "explained (working precision)":
        w_err = _error(row, working, thesis)
        w_within = bool(np.isfinite(working) and w_err <= tol)
        ok = w_within and bool(np.isfinite(rebuilt)) and not within
        if not np.isfinite(working):
            msg = f"{desc}: status {status!r} but no working-precision value is registered"
        elif not w_within:
            msg = f"{desc}: working-precision value {working:.6g} is out of tolerance ({w_err:.3g})"
        elif within:
            msg = f"{desc}: status {status!r} but the exact value agrees (the row is reproduced)"
        else:
            msg = ""
        return Check(rid, thesis, rebuilt, w_err, tol, w_within, ok, msg, working)
    elif status in ("misprint", "not reproduced"):
        ok = bool(np.isfinite(rebuilt)) and not within
        msg = "" if ok else f"{desc}: status {status!r} but the values agree (update the ledger)"
    else:  # ambiguous, not identifiable: shown, not judged
        ok = bool(np.isfinite(rebuilt))
        msg = "" if ok else f"{desc}: rebuilt value is not finite"
    return Check(rid, thesis, rebuilt, err, tol, within, ok, msg, working)


def record(row: pd.Series, chk: Check) -> dict[str, object]:
    """One scorecard row: the ledger row's columns beside its :class:`Check`."""
    return {
        "id": row["id"],
        "chapter": row["chapter"],
        "source": row["source"],
        "quantity": row["quantity"],
        "unit": row["unit"],
        "printed": row["thesis_value"],
        "thesis": chk.thesis,
        "rebuilt": chk.rebuilt,
        "working": chk.working,
        "error": chk.error,
        "tolerance": chk.tol,
        "tol_kind": "abs" if row["abs_tol"] != "" else ("rel" if row["rel_tol"] != "" else ""),
        "evidence": row["evidence"],
        "status": row["status"],
        "within": chk.within,
        "ok": chk.ok,
        "errata": row["errata"],
        "follows_from": row.get("follows_from", ""),
    }


