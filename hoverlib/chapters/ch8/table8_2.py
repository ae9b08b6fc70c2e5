"""Ledger rebuilds of Chapter 8's Table 8.2 (§8.1.4): ``|D(jw)|`` of the design sea and ``|P(jw)|`` of the plant.

* ``|D(jw)|`` is Eq 8.19 with the printed Beaufort-4 row of Table 8.1 (the design
  problem's sea filter, :func:`abs_d`), each cell judged within its rounding
  (:func:`abs_d_tolerance`); no filter of that form reproduces the whole column
  (:func:`table_8_2_d_free_fit`).
* ``|P(jw)|``: §8.1.4 says "Eqn.7.9"; the column is compared with every heave model of
  Chapter 7 that it could mean (:func:`plant_candidates`) and reconstructed as a flat
  plate (:func:`hoverlib.craft.design_problem.plant_reconstruction`).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import control
import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from hoverlib.chapters.ch8.common import (
    LEDGER,
    Inputs,
    design_problem,
    fmt,
    half,
    halves,
    mag,
    omega_id,
    printed,
)
from hoverlib.chapters.ch8.sea import COEFFS, beaufort_numbers, printed_coefficients
from hoverlib.craft import heave, sea
from hoverlib.craft.design_problem import plant_reconstruction
from hoverlib.ledger import report
from hoverlib.thesis import constants, data

__all__ = [
    "TABLE_8_2_ROWS",
    "table_8_2",
    "abs_d",
    "abs_d_tolerance",
    "table_8_2_d_check",
    "table_8_2_d_free_fit",
    "plant_candidates",
    "table_8_2_p_check",
    "Table82Rebuild",
    "table_8_2_rebuilt",
]


@functools.cache
def _table_8_2() -> pd.DataFrame:
    return data.load_table_8_2()


def table_8_2() -> pd.DataFrame:
    """Table 8.2 as printed (``data/table_8_2.csv``; a copy of the validated table)."""
    return _table_8_2().copy()


def abs_d(inputs: Inputs, omega: object) -> np.ndarray:
    """``|D(jw)|`` of Eq 8.19 with the design row of Table 8.1 (the page's ``beaufort``).

    Raises
    ------
    ValueError
        If ``omega`` is empty or not finite and positive (rad/s).
    """
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    if w.size == 0 or not np.all(np.isfinite(w)) or np.any(w <= 0):
        raise ValueError(f"omega must be a non-empty array of finite positive frequencies (rad/s), got {omega!r}")
    D = design_problem(inputs).sea_filter
    return np.array([abs(complex(D(1j * x))) for x in w])


def abs_d_tolerance(inputs: Inputs, omega: float) -> float:
    """Relative tolerance of a printed ``|D(jw)|`` of Table 8.2 from rounding alone.

    The worst case of half a unit in the last printed digit of each of the
    five Table 8.1 coefficients (linearised), plus half a unit of the printed
    ``|D|`` itself (four significant figures, or three where printed so).
    """
    b = inputs.beaufort
    i = beaufort_numbers().index(b)
    cells = printed("table_8_1")
    c = printed_coefficients(b)
    s = 1j * float(omega)
    den = s**4 + c[1] * s**3 + c[2] * s**2 + c[3] * s + c[4]
    # d ln|D| / d c_k
    sens = [1.0 / c[0]] + [-((s ** (4 - k)) / den).real for k in range(1, 5)]
    halfs = [half(cells[name].iloc[i]) for name in COEFFS]
    rows = np.flatnonzero(np.isclose(table_8_2()["omega_rad_s"], float(omega)))
    if rows.size == 0:
        raise ValueError(f"Table 8.2 has no row at omega = {omega!r} rad/s")
    cell = str(printed("table_8_2")["abs_D"].iloc[int(rows[0])])
    rel_print = half(cell) / abs(float(cell))
    return float(sum(abs(x) * h for x, h in zip(sens, halfs, strict=True)) + rel_print)


@functools.cache
def table_8_2_d_check(inputs: Inputs) -> pd.DataFrame:
    """``|D(jw)|`` of Table 8.2 against Eq 8.19 (the page's ``beaufort``, 4), with each cell's rounding tolerance."""
    t = table_8_2()
    rebuilt = abs_d(inputs, t["omega_rad_s"])
    out = pd.DataFrame({"omega_rad_s": t["omega_rad_s"], "printed": t["abs_D"], "Eq 8.19": rebuilt})
    out["error"] = out["printed"] / out["Eq 8.19"] - 1
    out["rounding tolerance"] = [abs_d_tolerance(inputs, w) for w in t["omega_rad_s"]]
    return out


@functools.cache  # printed data: depends on no input
def table_8_2_d_free_fit() -> pd.DataFrame:
    """The best filter of the Eq 8.19 form through Table 8.2's |D| column (all cells but 0.25 rad/s).

    Five free coefficients, least squares in ``log |D|`` from the printed
    Beaufort-4 row: if even this leaves residuals beyond the cells' rounding,
    no coefficient set reproduces the column and the thesis evaluated
    ``|D|`` less precisely than it printed it. Columns ``omega_rad_s``,
    ``printed``, ``free fit``, ``residual`` (relative), ``rounding`` (half a
    unit of the printed cell, relative).
    """
    t = table_8_2()
    keep = ~np.isclose(t["omega_rad_s"], 0.25)
    w, y = t["omega_rad_s"].to_numpy()[keep], t["abs_D"].to_numpy()[keep]
    cells = printed("table_8_2")["abs_D"][keep]
    rounding = halves(cells) / y

    def res(c: np.ndarray) -> np.ndarray:
        return np.log(mag(sea.filter_tf(c, "s2"), w) / y)

    fit = least_squares(res, printed_coefficients(4), x_scale="jac")
    m = mag(sea.filter_tf(fit.x, "s2"), w)
    return pd.DataFrame({"omega_rad_s": w, "printed": y, "free fit": m, "residual": m / y - 1, "rounding": rounding})


def _abs_d_rebuilder(w: float):
    return lambda inputs: float(abs_d(inputs, [w])[0])


def plant_candidates() -> dict[str, control.TransferFunction]:
    """The heave models of Chapter 7 that "Eqn 7.9" could mean in §8.1.4, each with unit static gain.

    ``"Eq 7.9 (Eq 7.10)"``: the third-order model in the F.1 form,
    :func:`hoverlib.craft.heave.third_order_heave`; ``"Eq 7.9 as printed"``: the same
    with the numerator ``(C_B A_e/m)(A_e s + G)`` exactly as printed (``A_e``
    = 1.039 m^2); ``"Eq 7.10 pair"``: the flat-plate form on Eq 7.10's complex
    pair; ``"Eq 7.11"``: the flat-plate model ``(10.92 s + 676)/(s^2 + 10.92 s +
    676)``, :func:`hoverlib.craft.heave.flat_plate_heave`; ``"Eq 7.11 quadratic"``:
    ``676 / (s^2 + 10.92 s + 676)`` (no zero); ``"Eq 7.12"``: the closed loop
    with the actuation lag, read as the series ``p/(s+p)`` times the flat plate on
    Eq 7.12's quadratic (the reading of the Chapter 7 surrogate).
    """
    from hoverlib.thesis import models

    c = models.C_7_10
    a_e = float(constants.get("cushion_area_m2"))
    return {
        "Eq 7.9 (Eq 7.10)": heave.third_order_heave(),
        "Eq 7.9 as printed": control.tf([a_e * c[2], c[3]], c),
        "Eq 7.10 pair": heave.flat_plate_heave([1.0, 9.6, 576.0]),
        "Eq 7.11": heave.flat_plate_heave(),
        "Eq 7.11 quadratic": control.tf([676.0], list(models.C_7_11)),
        "Eq 7.12": control.tf([heave.LAG_7_12], [1.0, heave.LAG_7_12]) * heave.flat_plate_heave(heave.QUADRATIC_7_12),
    }


@functools.cache  # printed data and the thesis's models: depends on no input
def table_8_2_p_check() -> pd.DataFrame:
    """Table 8.2's ``|P(jw)|`` cell by cell against every candidate plant and the reconstruction."""
    t = table_8_2()
    w = t["omega_rad_s"].to_numpy()
    out = pd.DataFrame({"omega_rad_s": w, "printed": t["abs_P"]})
    for name, G in plant_candidates().items():
        out[name] = mag(G, w)
    out["reconstruction"] = mag(plant_reconstruction().sys, w)
    return out


def _abs_p_rebuilder(w: float):
    return lambda inputs: float(mag(plant_candidates()["Eq 7.11"], np.array([w]))[0])


_OMEGAS = (0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 26.0, 50.0)
for _w in _OMEGAS:
    LEDGER.register(f"ch8.t8_2.D.w{omega_id(_w)}", _abs_d_rebuilder(_w))
    LEDGER.register(f"ch8.t8_2.P.w{omega_id(_w)}", _abs_p_rebuilder(_w))

LEDGER.register("ch8.t8_2.P.zeta_reconstructed", lambda inputs: plant_reconstruction().zeta)
LEDGER.register("ch8.t8_2.P.wn_reconstructed", lambda inputs: plant_reconstruction().wn)

#: The ledger rows of Table 8.2, in ledger order: ``|D|`` and ``|P|`` at each frequency, the reconstruction.
TABLE_8_2_ROWS = (
    *(f"ch8.t8_2.D.w{omega_id(w)}" for w in _OMEGAS),
    *(f"ch8.t8_2.P.w{omega_id(w)}" for w in _OMEGAS),
    "ch8.t8_2.P.zeta_reconstructed",
    "ch8.t8_2.P.wn_reconstructed",
)


# --------------------------------------------------------------------------- page table


@dataclass(frozen=True)
class Table82Rebuild:
    """Table 8.2 rebuilt (:func:`table_8_2_rebuilt`): ``d`` and ``p``, :func:`table_8_2_d_check` and ``_p_check``."""

    d: pd.DataFrame
    p: pd.DataFrame

    def table(self) -> pd.DataFrame:
        """Table 8.2 printed and rebuilt: ``|D|`` (Eq 8.19) and ``|P|`` (Eq 7.11 and the reconstruction), formatted."""
        d, p = self.d, self.p
        tp = printed("table_8_2")
        return pd.DataFrame(
            {
                "ω (rad/s)": tp["omega_rad_s"],
                "|D| printed": tp["abs_D"],
                "|D| Eq 8.19": [fmt(x, 4) for x in d["Eq 8.19"]],
                "|D| error (%)": [f"{100 * x:+.2f}" for x in d["error"]],
                "|D| rounding (%)": [f"{100 * x:.2f}" for x in d["rounding tolerance"]],
                "|P| printed": tp["abs_P"],
                "|P| Eq 7.9 (7.10)": [f"{x:.4f}" for x in p["Eq 7.9 (Eq 7.10)"]],
                "|P| Eq 7.11": [f"{x:.4f}" for x in p["Eq 7.11"]],
                "|P| Eq 7.11 quadratic": [f"{x:.4f}" for x in p["Eq 7.11 quadratic"]],
                "|P| Eq 7.12": [f"{x:.4f}" for x in p["Eq 7.12"]],
                "|P| reconstruction": [f"{x:.4f}" for x in p["reconstruction"]],
            }
        ).set_index("ω (rad/s)")

    def page_table(self) -> report.WideTable:
        """:meth:`table` as the page shows it: the ``|D|`` columns, then the ``|P|`` columns in two groups."""
        t = self.table()
        d = [c for c in t.columns if c.startswith("|D|")]
        p = [c for c in t.columns if c.startswith("|P|")]
        return report.wide_table(t, groups=[d, p[:3], p[3:]])


def table_8_2_rebuilt(inputs: Inputs) -> Table82Rebuild:
    """Table 8.2's ``|D|`` column against Eq 8.19 and its ``|P|`` column against the candidate plants."""
    return Table82Rebuild(table_8_2_d_check(inputs), table_8_2_p_check())
