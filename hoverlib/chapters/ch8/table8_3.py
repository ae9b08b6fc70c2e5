"""Ledger rebuilds of Chapter 8's Table 8.3 (the controller's spectra, §8.1.4) and Fig 8.2 (C(s) off a Bode plot).

* **Table 8.3** is rebuilt cell by cell from its printed header formulas
  (:func:`table_8_3_formulas`) applied to Table 8.2's ``|D|``, ``|P|`` (its two misprints
  corrected, :func:`table_8_3_inputs`) and ``|M|^2`` (parameter ``noise_power``), and
  column against column from the printed cells (:func:`table_8_3_local_check`).
* **Fig 8.2**: the thesis reads ``C(s) = K s^2 / (s + a)^4`` (Eq 8.17b) off the Bode plot
  of Table 8.3's dB column; :func:`fig_8_2_fit` fits it in dB, to the column as printed
  or as rebuilt.

The figure itself, which also draws the exact design, is
:meth:`hoverlib.chapters.ch8.design.Fig82.plot`.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import control
import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from hoverlib import tables, wiener
from hoverlib.chapters.ch8.common import LEDGER, Inputs, fmt, halves, mag, omega_id, printed
from hoverlib.chapters.ch8.table8_2 import abs_d, abs_d_tolerance, plant_candidates, table_8_2
from hoverlib.ledger import report
from hoverlib.thesis import data

__all__ = [
    "T83_COLUMNS",
    "TABLE_8_3_OMEGAS",
    "TABLE_8_3_ROWS",
    "table_8_3",
    "table_8_3_formulas",
    "table_8_3_inputs",
    "Table83Rebuild",
    "table_8_3_rebuilt",
    "LocalCheck",
    "table_8_3_local_check",
    "t83_id",
    "ControllerFit",
    "controller_db",
    "fig_8_2_fit",
    "NoiseForms",
    "noise_forms",
]


# --------------------------------------------------------------------------- Table 8.3

#: Table 8.3's numeric columns (``data/table_8_3.csv``), in printed order.
T83_COLUMNS = (
    "A", "B_const", "B_lambda", "C_num", "C_den_const", "C_den_lambda",
    "D", "phi_u_num", "phi_u_den_const", "phi_u_den_lambda", "gain_dB",
)  # fmt: skip


@functools.cache
def _table_8_3() -> pd.DataFrame:
    return data.load_table_8_3()


def table_8_3() -> pd.DataFrame:
    """Table 8.3 as printed (``data/table_8_3.csv``; a copy of the validated table)."""
    return _table_8_3().copy()


def table_8_3_formulas(d: object, p: object, m2: float) -> dict[str, np.ndarray]:
    """Every column of Table 8.3 from its printed header formula, for ``|D| = d``, ``|P| = p``, ``|M|^2 = m2``.

    ``A = (p d)^2``; ``B = m2 [1 + lam / p^2]`` (``B_const``, ``B_lambda``);
    ``C = A / (A + B)`` (``C_num``, ``C_den_const``, ``C_den_lambda``);
    ``D = d^2 + m2 / p^2`` (Eq 8.16b's bracket; the header's ``|D|`` is ``|D|^2`` in the
    values); ``phi_u = C D`` (numerator ``C_num D`` over C's denominator); ``gain_dB =
    10 log10(phi_u)`` at ``lam = 0``. At ``lam = 0``, ``phi_u = d^2`` identically.

    Raises
    ------
    ValueError
        If ``d`` and ``p`` differ in shape, are empty or not finite, ``d`` is negative,
        ``p`` not positive, or ``m2`` not finite and non-negative.
    """
    d = np.asarray(d, dtype=float)
    p = np.asarray(p, dtype=float)
    if d.shape != p.shape or d.size == 0:
        raise ValueError(f"d (|D|) and p (|P|) must be non-empty and of one shape, got {d.shape} and {p.shape}")
    if not (np.all(np.isfinite(d)) and np.all(np.isfinite(p))):
        raise ValueError("d (|D|) and p (|P|) must be finite")
    if np.any(d < 0) or np.any(p <= 0):
        raise ValueError("|D| must be non-negative and |P| positive (moduli; |M/P| needs |P| > 0)")
    if not (np.isfinite(m2) and m2 >= 0):
        raise ValueError(f"m2 (|M|^2, a noise power) must be finite and non-negative, got {m2!r}")
    A = (p * d) ** 2
    b1 = m2 / p**2
    D = d**2 + b1
    out = {
        "A": A, "B_const": np.full_like(A, m2), "B_lambda": b1, "C_num": A, "C_den_const": A + m2,
        "C_den_lambda": b1, "D": D, "phi_u_num": A * D, "phi_u_den_const": A + m2, "phi_u_den_lambda": b1,
    }  # fmt: skip
    out["gain_dB"] = 10 * np.log10(out["phi_u_num"] / out["phi_u_den_const"])
    return out


@functools.cache
def table_8_3_inputs(inputs: Inputs) -> pd.DataFrame:
    """The ``|D|``, ``|P|`` that Table 8.3 is rebuilt from: Table 8.2 as printed, its two misprints corrected.

    ``|D(j0.25)|`` is Eq 8.19's (Table 8.3's own ``A`` at 0.25 rad/s uses it) and
    ``|P(j5)|`` is Eq 7.11's (the printed 1.17 repeats the 10 rad/s value). Columns
    ``omega_rad_s``, ``d``, ``p``, ``d_rel_unc``, ``p_rel_unc`` (half a unit of the
    printed digit, or the rounding tolerance of Eq 8.19 for the corrected ``|D|``).
    """
    t = table_8_2()
    tp = printed("table_8_2")
    w = t["omega_rad_s"].to_numpy()
    d = t["abs_D"].to_numpy().copy()
    p = t["abs_P"].to_numpy().copy()
    du = halves(tp["abs_D"]) / d
    pu = halves(tp["abs_P"]) / p
    i25, i5 = int(np.flatnonzero(np.isclose(w, 0.25))[0]), int(np.flatnonzero(np.isclose(w, 5.0))[0])
    d[i25] = abs_d(inputs, [0.25])[0]
    du[i25] = abs_d_tolerance(inputs, 0.25)
    p[i5] = mag(plant_candidates()["Eq 7.11"], np.array([5.0]))[0]
    pu[i5] = 0.0
    return pd.DataFrame({"omega_rad_s": w, "d": d, "p": p, "d_rel_unc": du, "p_rel_unc": pu})


@dataclass(frozen=True)
class Table83Rebuild:
    """Table 8.3 rebuilt cell by cell (:func:`table_8_3_rebuilt`).

    ``frame``, long form: ``omega_rad_s``, ``column``, ``printed`` (the number),
    ``printed_as`` (the CSV text), ``rebuilt``, ``tolerance`` (relative; absolute dB
    for ``gain_dB``): one unit in the last printed digit (the table truncates as often
    as it rounds) plus the linearised effect of the inputs' rounding.
    """

    frame: pd.DataFrame

    def value(self, omega: float, column: str) -> float:
        """The rebuilt cell of ``column`` at ``omega`` (rad/s)."""
        r = self.frame
        sel = r[np.isclose(r["omega_rad_s"], omega) & (r["column"] == column)]
        return float(sel["rebuilt"].iloc[0])

    def table(self) -> pd.DataFrame:
        """Table 8.3 printed and rebuilt, one line per frequency: each cell ``printed | rebuilt`` (3 figures)."""
        out = {}
        for w, grp in self.frame.groupby("omega_rad_s", sort=False):
            cells = zip(grp["column"], grp["printed_as"], grp["rebuilt"], strict=True)
            out[f"{w:g}"] = {c: f"{p} | {fmt(v, 3)}" for c, p, v in cells}
        df = pd.DataFrame(out).T
        df.index.name = "ω (rad/s)"
        return df

    def page_table(self) -> report.WideTable:
        """:meth:`table` as the page shows it: printed and rebuilt on two rows, four columns per group."""
        return report.wide_table(self.table(), pair_sep=" | ", max_columns=4)


@functools.cache
def table_8_3_rebuilt(inputs: Inputs) -> Table83Rebuild:
    """Table 8.3 rebuilt cell by cell from :func:`table_8_3_inputs` and ``|M|^2`` (the page's ``noise_power``)."""
    inp = table_8_3_inputs(inputs)
    m2 = inputs.noise_power
    t, tp = table_8_3(), printed("table_8_3")
    base = table_8_3_formulas(inp["d"], inp["p"], m2)
    h = 1e-6
    dd = table_8_3_formulas(inp["d"] * (1 + h), inp["p"], m2)
    dp = table_8_3_formulas(inp["d"], inp["p"] * (1 + h), m2)
    rows = []
    for i, w in enumerate(inp["omega_rad_s"]):
        for col in T83_COLUMNS:
            printed_value = float(t[col].iloc[i])
            text = str(tp[col].iloc[i])
            unit = 10.0 ** -tables.printed_decimals(text)
            r = float(base[col][i])
            if col == "gain_dB":
                sens = abs(dd[col][i] - r) / h * inp["d_rel_unc"][i] + abs(dp[col][i] - r) / h * inp["p_rel_unc"][i]
                tol = unit + sens
            else:
                sens = (abs(dd[col][i] / r - 1) / h * inp["d_rel_unc"][i]
                        + abs(dp[col][i] / r - 1) / h * inp["p_rel_unc"][i])  # fmt: skip
                tol = unit / abs(printed_value) + sens
            rows.append({"omega_rad_s": float(w), "column": col, "printed": printed_value, "printed_as": text,
                         "rebuilt": r, "tolerance": tol})  # fmt: skip
    return Table83Rebuild(pd.DataFrame(rows))


@dataclass(frozen=True)
class LocalCheck:
    """Table 8.3 column against column (:func:`table_8_3_local_check`).

    ``frame``, wide form: one row per frequency (``omega_rad_s``), one boolean column
    per column of the table, ``True`` where the printed cell follows from the printed
    cells it is computed from (within one unit of its last digit plus their rounding).
    """

    frame: pd.DataFrame

    def table(self) -> pd.DataFrame:
        """The check with ✓ / ✗ marks, indexed by frequency."""
        df = self.frame.set_index("omega_rad_s")
        df.index = [f"{w:g}" for w in df.index]
        df.index.name = "ω (rad/s)"
        return df.replace({True: "✓", False: "✗"})

    def page_table(self) -> report.WideTable:
        """:meth:`table` as the page shows it, in two groups of columns."""
        return report.wide_table(self.table(), max_columns=6)


@functools.cache
def table_8_3_local_check(inputs: Inputs) -> LocalCheck:
    """Column against column: each printed cell of Table 8.3 against its formula applied to the *printed* cells.

    ``A`` and ``D`` from Table 8.2's printed ``|D|``, ``|P|``; ``B`` from ``|M|^2`` (the
    page's ``noise_power``) and the printed ``|P|``; ``C`` from the printed ``A``, ``B``;
    ``phi_u`` from the printed ``C`` numerator and ``D`` over the printed C denominator;
    ``gain_dB`` from the printed ``phi_u``.
    """
    t, tp = table_8_3(), printed("table_8_3")
    t2 = table_8_2()
    m2 = inputs.noise_power
    d, p = t2["abs_D"].to_numpy(), t2["abs_P"].to_numpy()
    local = {
        "A": (p * d) ** 2,
        "B_const": np.full(d.size, m2),
        "B_lambda": m2 / p**2,
        "C_num": t["A"].to_numpy(),
        "C_den_const": t["A"].to_numpy() + t["B_const"].to_numpy(),
        "C_den_lambda": t["B_lambda"].to_numpy(),
        "D": d**2 + m2 / p**2,
        "phi_u_num": t["C_num"].to_numpy() * t["D"].to_numpy(),
        "phi_u_den_const": t["C_den_const"].to_numpy(),
        "phi_u_den_lambda": t["C_den_lambda"].to_numpy(),
        "gain_dB": 10 * np.log10(t["phi_u_num"].to_numpy() / t["phi_u_den_const"].to_numpy()),
    }
    # relative rounding of the printed operands each local value is computed from
    def rel(col: str) -> np.ndarray:
        return halves(tp[col]) / np.abs(t[col].to_numpy())

    rd, rp = (halves(printed("table_8_2")[k]) / v for k, v in (("abs_D", d), ("abs_P", p)))
    operand = {
        "A": 2 * rd + 2 * rp, "B_const": 0 * rd, "B_lambda": 2 * rp, "C_num": rel("A"),
        "C_den_const": rel("A"), "C_den_lambda": rel("B_lambda"), "D": 2 * rd + 2 * rp,
        "phi_u_num": rel("C_num") + rel("D"), "phi_u_den_const": rel("C_den_const"),
        "phi_u_den_lambda": rel("C_den_lambda"), "gain_dB": rel("phi_u_num") + rel("phi_u_den_const"),
    }  # fmt: skip
    out = {"omega_rad_s": t["omega_rad_s"].to_numpy()}
    for col in T83_COLUMNS:
        cells = t[col].to_numpy()
        unit = np.array([10.0 ** -tables.printed_decimals(str(c)) for c in tp[col]])
        if col == "gain_dB":
            ok = np.abs(cells - local[col]) <= unit + 10 / math.log(10) * operand[col]
        else:
            ok = np.abs(cells / local[col] - 1) <= unit / np.abs(cells) + operand[col]
        out[col] = ok
    return LocalCheck(pd.DataFrame(out))


#: The frequencies (rad/s) of Tables 8.2 and 8.3.
TABLE_8_3_OMEGAS = (0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 26.0, 50.0)


def t83_id(w: float, col: str) -> str:
    """Ledger id of Table 8.3's cell of column ``col`` at ``w`` rad/s: ``ch8.t8_3.A.w0p25``."""
    return f"ch8.t8_3.{col}.w{omega_id(w)}"


#: The ledger rows of Table 8.3, in ledger order: every column at each frequency.
TABLE_8_3_ROWS = tuple(t83_id(w, c) for w in TABLE_8_3_OMEGAS for c in T83_COLUMNS)


def _t83_rebuilder(w: float, col: str):
    return lambda inputs: table_8_3_rebuilt(inputs).value(w, col)


for _w in TABLE_8_3_OMEGAS:
    for _c in T83_COLUMNS:
        LEDGER.register(t83_id(_w, _c), _t83_rebuilder(_w, _c))


# --------------------------------------------------------------------------- Fig 8.2: C(s) read off a Bode plot


@dataclass(frozen=True)
class ControllerFit:
    """``C(s) = K s^2 / (s + a)^4`` fitted in dB to a column of Table 8.3 (:func:`fig_8_2_fit`).

    ``K_sd``, ``a_sd``: standard deviations from the residual scatter
    (``rms_db``, with ``n - 2`` degrees of freedom) and the Jacobian;
    ``residual_db``: fit minus column at ``omega``.
    """

    K: float
    a: float
    K_sd: float
    a_sd: float
    rms_db: float
    omega: np.ndarray
    column_db: np.ndarray
    residual_db: np.ndarray

    @property
    def sys(self) -> control.TransferFunction:
        """The fitted ``K s^2 / (s + a)^4``."""
        return wiener.thesis_controller(self.K, self.a)


def controller_db(x: np.ndarray, w: np.ndarray) -> np.ndarray:
    """``20 log10 |K s^2 / (s + a)^4|`` at ``s = jw`` for ``x = (log K, log a)``: Eq 8.17b in dB."""
    K, a = np.exp(x)
    s = 1j * w
    return 20 * np.log10(np.abs(K * s**2 / (s + a) ** 4))


@functools.cache
def fig_8_2_fit(inputs: Inputs, source: str = "printed") -> ControllerFit:
    """Fit Eq 8.17b to Table 8.3's dB column: ``source="printed"`` (as printed, what Fig 8.2 plots) or ``"rebuilt"``.

    Least squares in dB over the nine frequencies, in ``log K`` and ``log a``. The
    printed column depends on no input; the rebuilt one on ``noise_power``.
    """
    w = table_8_3()["omega_rad_s"].to_numpy()
    if source == "printed":
        y = table_8_3()["gain_dB"].to_numpy()
    elif source == "rebuilt":
        r = table_8_3_rebuilt(inputs).frame
        y = r.loc[r["column"] == "gain_dB", "rebuilt"].to_numpy()
    else:
        raise ValueError(f"source must be 'printed' or 'rebuilt', got {source!r}")
    fit = least_squares(lambda x: controller_db(x, w) - y, [0.0, math.log(1.4)])
    dof = w.size - 2
    s2 = float(np.sum(fit.fun**2) / dof)
    cov = s2 * np.linalg.inv(fit.jac.T @ fit.jac)
    K, a = np.exp(fit.x)
    return ControllerFit(
        K=float(K), a=float(a), K_sd=float(K * math.sqrt(cov[0, 0])), a_sd=float(a * math.sqrt(cov[1, 1])),
        rms_db=math.sqrt(s2), omega=w, column_db=y, residual_db=fit.fun.copy(),
    )  # fmt: skip


LEDGER.register("ch8.eq8_17b.a", lambda inputs: fig_8_2_fit(inputs).a)
LEDGER.register("ch8.eq8_17b.K", lambda inputs: fig_8_2_fit(inputs).K)


# --------------------------------------------------------------------------- the noise spectra of §8.1.2


@dataclass(frozen=True)
class NoiseForms:
    """The three noise spectra ``phi_q = a + b lam`` of §8.1.2 / Table 8.3, per frequency (:func:`noise_forms`).

    Eq 8.12 as printed (``a = |M|^2 + |M/P|^2``, ``b = |D|^2``), Eq 8.14 (``a = |M|^2``,
    ``b = |D|^2 + |M/P|^2``) and Table 8.3's column B (``a = |M|^2``,
    ``b = |M|^2/|P|^2``), from ``m2 = |M|^2``, ``d2 = |D|^2`` and ``mp = |M/P|^2`` at
    ``omega``; ``printed_b_const``, ``printed_b_lambda``: the printed column B.
    """

    omega: np.ndarray
    m2: float
    d2: np.ndarray
    mp: np.ndarray
    printed_b_const: np.ndarray
    printed_b_lambda: np.ndarray

    def table(self) -> pd.DataFrame:
        """The ``a`` and ``b`` of each form to three figures, with the printed column B."""
        m2, d2, mp = self.m2, self.d2, self.mp
        return pd.DataFrame(
            {
                "ω (rad/s)": [f"{w:g}" for w in self.omega],
                "Eq 8.12: a": [fmt(x, 3) for x in m2 + mp],
                "Eq 8.12: b": [fmt(x, 3) for x in d2],
                "Eq 8.14: a": [fmt(m2, 3)] * len(self.omega),
                "Eq 8.14: b": [fmt(x, 3) for x in d2 + mp],
                "column B rebuilt: b": [fmt(x, 3) for x in mp],
                "column B printed": [f"{a:g} + {b:g} λ"
                                     for a, b in zip(self.printed_b_const, self.printed_b_lambda, strict=True)],
            }
        ).set_index("ω (rad/s)")


def noise_forms(inputs: Inputs) -> NoiseForms:
    """The noise spectra of Eqs 8.12, 8.14 and Table 8.3's column B at the inputs of :func:`table_8_3_inputs`."""
    inp = table_8_3_inputs(inputs)
    m2 = inputs.noise_power
    t = table_8_3()
    return NoiseForms(inp["omega_rad_s"].to_numpy(), m2, (inp["d"] ** 2).to_numpy(), (m2 / inp["p"] ** 2).to_numpy(),
                      t["B_const"].to_numpy(), t["B_lambda"].to_numpy())  # fmt: skip
