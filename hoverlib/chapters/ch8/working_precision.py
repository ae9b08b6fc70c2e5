"""Table 8.3 at the thesis's working precision: the cells its own rounded intermediates reproduce.

Where a Table 8.3 cell misses the exact arithmetic of its header formulas but
the same arithmetic carried with the thesis's own rounded numbers gives the
print, the cell's mechanism is found: the ledger row is *explained (working
precision)* and is judged on the value below (the exact value stays its
rebuild). A reading counts only where it also reproduces a cell it was not
chosen to fit; each function names that corroboration.

- at 2.5 and 5 rad/s the table takes ``|P| = 1`` (its value at 0.1-1 rad/s):
  ``A = |D|^2`` (0.166^2 = 0.02756 -> 0.0275; 0.02568^2 = 6.595e-4 -> 6.59e-4),
  corroborated at 5 rad/s by ``B_lambda = |M|^2 / |P|^2 = 0.001``;
- at 2.5 rad/s the denominators are the row's printed ``A`` plus ``|M|^2`` and
  ``phi_u``'s numerator the printed ``C`` times ``D`` without ``D``'s factor-10 slip;
- at 50 rad/s the table takes ``|P| = 0.42`` and ``|D| = 2.20e-4`` (Table 8.2's
  0.421 and 2.204e-4 carried to two and three figures), truncated: the row's
  ``D`` and ``B_lambda`` (0.001 / 0.42^2 = 5.669e-3 -> 5.66e-3) confirm it;
  ``phi_u``'s numerator is the printed ``C`` times ``D``;
- the dB column at 26 and 50 rad/s is ``20 log10 |D|`` in whole dB toward zero
  (as at 0.1 rad/s, -56.58 -> -56, and 1 rad/s, -5.07 -> -5.0).
"""

from __future__ import annotations

import math

from hoverlib.chapters.ch8.common import LEDGER, Inputs
from hoverlib.chapters.ch8.table8_3 import t83_id, table_8_3_formulas
from hoverlib.thesis import data

__all__ = ["M2_PRINTED", "printed_cell", "area_at_unit_plant", "gain_db_whole"]

#: ``|M|^2`` as Table 8.3 uses it (its ``B_const`` column, §8.1.4's "0.001")
M2_PRINTED = 0.001


def printed_cell(table: str, omega: float, column: str) -> float:
    """A printed cell of Table 8.2 (``"8.2"``) or 8.3 (``"8.3"``) at frequency ``omega`` (rad/s)."""
    t = data.load_table_8_2() if table == "8.2" else data.load_table_8_3()
    rows = t.loc[(t["omega_rad_s"] - omega).abs() < 1e-9, column]
    if rows.empty:
        raise KeyError(f"Table {table} has no row at omega = {omega:g} rad/s")
    return float(rows.iloc[0])


def area_at_unit_plant(omega: float) -> float:
    """``A = |P D|^2`` with ``|P| = 1`` and Table 8.2's printed ``|D|`` at ``omega``."""
    return float(table_8_3_formulas([printed_cell("8.2", omega, "abs_D")], [1.0], M2_PRINTED)["A"][0])


def gain_db_whole(omega: float) -> float:
    """The dB column at ``lambda = 0``, ``20 log10 |D|``, in whole dB toward zero (Table 8.2's ``|D|``)."""
    return float(math.trunc(20 * math.log10(printed_cell("8.2", omega, "abs_D"))))


@LEDGER.working(t83_id(2.5, "A"), t83_id(2.5, "C_num"))
def _a_w2p5(inputs: Inputs) -> float:
    return area_at_unit_plant(2.5)


@LEDGER.working(t83_id(2.5, "C_den_const"), t83_id(2.5, "phi_u_den_const"))
def _c_den_w2p5(inputs: Inputs) -> float:
    return printed_cell("8.3", 2.5, "A") + M2_PRINTED


@LEDGER.working(t83_id(2.5, "phi_u_num"))
def _phi_num_w2p5(inputs: Inputs) -> float:
    return printed_cell("8.3", 2.5, "C_num") * printed_cell("8.3", 2.5, "D") / 10


@LEDGER.working(t83_id(5, "A"), t83_id(5, "C_num"))
def _a_w5(inputs: Inputs) -> float:
    return area_at_unit_plant(5.0)


@LEDGER.working(t83_id(50, "A"), t83_id(50, "C_num"))
def _a_w50(inputs: Inputs) -> float:
    return float(table_8_3_formulas([2.20e-4], [0.42], M2_PRINTED)["A"][0])


@LEDGER.working(t83_id(50, "phi_u_num"))
def _phi_num_w50(inputs: Inputs) -> float:
    return printed_cell("8.3", 50.0, "C_num") * printed_cell("8.3", 50.0, "D")


@LEDGER.working(t83_id(26, "gain_dB"))
def _gain_w26(inputs: Inputs) -> float:
    return gain_db_whole(26.0)


@LEDGER.working(t83_id(50, "gain_dB"))
def _gain_w50(inputs: Inputs) -> float:
    return gain_db_whole(50.0)
