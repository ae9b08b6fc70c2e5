"""Ledger rebuilds of Appendix B: every derived entry of Table A, the models B11 and B12, C_alpha.

Each derived entry of Table A (``v_1, v_2, K_C, tau_C1, tau_C2, K_S, tau_S, tau_C, Z_c``
and the relation ``R_L1 = R_L + |R_f|``) is rebuilt from the printed entries it
depends on, Table B and the speed of sound of Eq B6
(:mod:`hoverlib.craft.transmission_line`). Its tolerance is the rounding rule of
:mod:`hoverlib.thesis.rounding`: the worst-case effect of the rounding of every printed
input plus half a unit of the printed entry. So a row is *reproduced* exactly
when the printed entry can follow from the printed inputs and the printed formula.

Readings used (each stated on the Appendix B page and in the errata):

* resistances in kgf s/m^5 (times ``g`` for Pa s/m^3) wherever they meet SI
  quantities (``Z_c``, ``tau_S``);
* ``|R_f|`` in B2, B3, B11 and ``K_S`` (printed negative);
* at ``P_c = 1.78`` kPa the printed ``R_f = -2.4`` is replaced by
  ``-(R_L1 - R_L) = -213.9`` (row ``appB.tA.R_f.1.78`` shows why);
* ``tau_C1 = v_1 tau_C``, ``tau_C2 = v_2 tau_C`` (what B11's numbers use);
* air at ``air_temperature_c`` (default 15 degC, ISA) and 101.325 kPa: the thesis
  states neither.

The page's one input, ``air_temperature_c``, is a field of :class:`Inputs`, which each
function that depends on it takes as its first argument.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import pandas as pd

from hoverlib.craft import transmission_line as tl
from hoverlib.craft.lumped_parameter import identified_rise_time, rise_time, table_5_1_resistance
from hoverlib.ledger import Chapter
from hoverlib.ledger.claims import Claim
from hoverlib.thesis import constants, data, models
from hoverlib.thesis.parameters import Inputs as PageInputs
from hoverlib.thesis.rounding import half_unit, propagate, tolerance

__all__ = [
    "Inputs",
    "LEDGER",
    "compare",
    "COLUMNS",
    "ENTRIES",
    "air",
    "column",
    "rebuild_entry",
    "table_a_check",
    "row_id",
    "r_l1_working",
    "k_s_working",
    "z_c_working",
    "model_inputs",
    "b11_model",
    "b12_model",
    "MODEL_ROWS",
    "simple_model",
    "c_alpha_check",
    "k_c_check",
    "time_lag_table",
    "TABLE_A_ROWS",
    "WORKING_ROWS",
    "TABLE_A_EXACT_ROWS",
    "working_precision_table",
    "line_at_heave_frequencies",
    "compliant_walls",
    "CLAIMS",
    "KEY_ROWS",
]

@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Appendix B page's inputs (``data/parameters.csv``, notebook ``appB_transmission_line``)."""

    NOTEBOOK: ClassVar[str] = "appB_transmission_line"
    air_temperature_c: float


LEDGER = Chapter("appB", Inputs)
compare = LEDGER.compare

#: Table A's operating conditions as printed (cushion pressure, kPa), in printed order.
COLUMNS = ("2.24", "1.78", "1.27", "2.55")
#: Table A's derived entries rebuilt here, with the columns they are rebuilt for.
ENTRIES = {
    "R_f": ("1.78",),
    "R_L1": ("2.24", "1.27", "2.55"),
    "v_1": COLUMNS,
    "v_2": COLUMNS,
    "K_C": COLUMNS,
    "tau_C1": COLUMNS,
    "tau_C2": COLUMNS,
    "K_S": COLUMNS,
    "tau_S": COLUMNS,
    "tau_C": COLUMNS,
    "Z_c": COLUMNS,
}
_CSV = {
    "R_f": "R_f_kg_m2_per_m3_s",
    "R_L": "R_L_kg_m2_per_m3_s",
    "R_L1": "R_L1_kg_m2_per_m3_s",
    "R_S": "R_S_kg_m2_per_m3_s",
    "R_C": "R_C_kg_m2_per_m3_s",
    "v_1": "v_1",
    "v_2": "v_2",
    "K_C": "K_C",
    "tau_C1": "tau_C1_s",
    "tau_C2": "tau_C2_s",
    "K_S": "K_S",
    "tau_S": "tau_S_s",
    "C_alpha": "C_alpha",
    "tau_C": "tau_C_s",
    "Z_c": "Z_c",
}
#: The column whose numbers Appendix B's models B11 and B12 print (21.2, 0.0053, 0.0019).
MODEL_COLUMN = "1.78"


def row_id(entry: str, col: str) -> str:
    """Ledger id of a Table A entry, e.g. ``appB.tA.v_1.1.78``.

    Raises
    ------
    ValueError
        for an entry that is not rebuilt (:data:`ENTRIES` or ``"tau_S_SI"``) or a column not of Table A.
    """
    if entry not in ENTRIES and entry != "tau_S_SI":
        raise ValueError(f"Table A entry {entry!r} is not rebuilt; entries are {sorted(ENTRIES)} and 'tau_S_SI'")
    if col not in COLUMNS:
        raise ValueError(f"Table A has no column {col!r}; columns are {COLUMNS}")
    return f"appB.tA.{entry}.{col}"


def air(inputs: Inputs) -> dict[str, float]:
    """``rho`` (kg/m^3), ``p_atm`` (Pa) and ``gamma`` of the air, at the page's ``air_temperature_c``."""
    p_atm = 1e3 * constants.get("p_atm_kPa")
    return {
        "rho": tl.air_density(inputs.air_temperature_c, p_atm),
        "p_atm": p_atm,
        "gamma": constants.get("gamma"),
    }


def _printed() -> pd.DataFrame:
    return data.load_printed("table_a")


def column(col: str) -> dict[str, tuple[float, float]]:
    """``{entry: (value, half unit)}`` of Table A column ``col`` as printed, with ``R_f`` as a magnitude.

    A printed ``0`` (``R_L`` at 1.27 kPa) is read at the row's resolution, 0.05.
    At 1.78 kPa ``R_f`` is ``R_L1 - R_L`` (the printed -2.4 is a misprint).
    """
    if col not in COLUMNS:
        raise ValueError(f"Table A has no column {col!r}; columns are {COLUMNS}")
    pr = _printed()
    r = pr.iloc[COLUMNS.index(col)]
    out = {}
    for k, c in _CSV.items():
        s = r[c]
        h = 0.05 if s.strip() == "0" else half_unit(s)
        out[k] = (abs(float(s)) if k == "R_f" else float(s), h)
    out["P_c"] = (1e3 * float(r["P_c_kPa"]), 1e3 * half_unit(r["P_c_kPa"]))
    if col == "1.78":
        (rl1, h1), (rl, h2) = out["R_L1"], out["R_L"]
        out["R_f"] = (rl1 - rl, h1 + h2)
    tb = data.load_printed("table_b").iloc[0]
    for k, c in (("V", "V_m3"), ("L", "L_m"), ("A_d", "A_m2")):
        out[k] = (float(tb[c]), half_unit(tb[c]))
    return out


def _formula(inputs: Inputs, entry: str) -> tuple[Callable[..., float], list[str]]:
    """The formula of ``entry`` and the names of its printed inputs."""
    a = air(inputs)
    g = tl.G_KGF

    def c_of(P_c: float) -> float:
        return tl.speed_of_sound(P_c, a["p_atm"], a["rho"], a["gamma"])

    formulas: dict[str, tuple[Callable[..., float], list[str]]] = {
        "R_L1": (lambda R_L, R_f: R_L + R_f, ["R_L", "R_f"]),
        "R_f": (lambda R_L1, R_L: -(R_L1 - R_L), ["R_L1", "R_L"]),
        "v_1": (lambda Z_c, R_S, R_f, R_L: tl.v1(Z_c, R_S, R_f, R_L), ["Z_c", "R_S", "R_f", "R_L"]),
        "v_2": (lambda Z_c, R_f, R_L: tl.v2(Z_c, R_f, R_L), ["Z_c", "R_f", "R_L"]),
        "K_C": (
            lambda C_alpha, R_S, R_L, R_f: tl.static_gain(C_alpha, R_S, R_L, R_f),
            ["C_alpha", "R_S", "R_L", "R_f"],
        ),
        "K_S": (lambda R_C, C_alpha, R_f: tl.simple_lumped_gain(R_C, C_alpha, R_f), ["R_C", "C_alpha", "R_f"]),
        "tau_C1": (lambda v_1, tau_C: v_1 * tau_C, ["v_1", "tau_C"]),
        "tau_C2": (lambda v_2, tau_C: v_2 * tau_C, ["v_2", "tau_C"]),
        "tau_S": (
            lambda V, R_L1, P_c: tl.simple_lumped_time_constant(V, g * R_L1, a["gamma"] * (P_c + a["p_atm"])),
            ["V", "R_L1", "P_c"],
        ),
        "tau_S_SI": (
            lambda V, R_L1, P_c: tl.simple_lumped_time_constant(V, R_L1, a["gamma"] * (P_c + a["p_atm"])),
            ["V", "R_L1", "P_c"],
        ),
        "tau_C": (lambda L, P_c: tl.line_delay(L, c_of(P_c)), ["L", "P_c"]),
        "Z_c": (lambda A_d, P_c: tl.characteristic_impedance(a["rho"], c_of(P_c), A_d) / g, ["A_d", "P_c"]),
        "B11_num_tau": (
            lambda Z_c, R_S, R_f, R_L, tau_C: tl.v1(Z_c, R_S, R_f, R_L) * tau_C,
            ["Z_c", "R_S", "R_f", "R_L", "tau_C"],
        ),
        "B11_den_tau": (lambda Z_c, R_f, R_L, tau_C: tl.v2(Z_c, R_f, R_L) * tau_C, ["Z_c", "R_f", "R_L", "tau_C"]),
        "B11_num_tau_as_printed": (lambda v_1, tau_C1: v_1 * tau_C1, ["v_1", "tau_C1"]),
        "B12_s2": (lambda tau_C: 4 * tau_C**2 / np.pi**2, ["tau_C"]),
    }
    if entry not in formulas:
        raise ValueError(f"no formula for Table A entry {entry!r}; known: {sorted(formulas)}")
    return formulas[entry]


@functools.cache
def rebuild_entry(inputs: Inputs, entry: str, col: str) -> tuple[float, float]:
    """``(rebuilt value, rounding spread of its printed inputs)`` of Table A ``entry`` in column ``col``.

    ``entry`` is a key of :data:`ENTRIES` or ``"tau_S_SI"`` (``tau_S`` with the
    resistance read in Pa s/m^3, i.e. without ``g``).
    """
    f, names = _formula(inputs, entry)
    c = column(col)
    return propagate(f, {n: c[n][0] for n in names}, {n: c[n][1] for n in names})


def _printed_entry(entry: str, col: str) -> str:
    base = "tau_S" if entry == "tau_S_SI" else entry
    return str(_printed().iloc[COLUMNS.index(col)][_CSV[base]])


def table_a_check(inputs: Inputs) -> pd.DataFrame:
    """Every derived entry of Table A: printed, rebuilt, rounding tolerance and whether they agree."""
    rows = []
    for entry, cols in ENTRIES.items():
        for col in cols:
            value, spread = rebuild_entry(inputs, entry, col)
            printed = _printed_entry(entry, col)
            tol = tolerance(spread, printed)
            rows.append(
                {
                    "id": row_id(entry, col),
                    "entry": entry,
                    "P_c (kPa)": col,
                    "printed": printed,
                    "rebuilt": value,
                    "tolerance": tol,
                    "agrees": abs(value - float(printed)) <= tol,
                }
            )
    return pd.DataFrame(rows).set_index("id")


for _entry, _cols in ENTRIES.items():
    for _col in _cols:
        LEDGER.register(row_id(_entry, _col), lambda inputs, e=_entry, c=_col: rebuild_entry(inputs, e, c)[0])
LEDGER.register(row_id("tau_S_SI", MODEL_COLUMN), lambda inputs: rebuild_entry(inputs, "tau_S_SI", MODEL_COLUMN)[0])


# --------------------------------------------------------------------------- B11, B12, simple


def model_inputs(inputs: Inputs, col: str = MODEL_COLUMN) -> tuple[float, float, float, float]:
    """``(K_C, v_1, v_2, tau_C)`` of column ``col``, rebuilt from its printed resistances (B2, B3, B11)."""
    return (
        rebuild_entry(inputs, "K_C", col)[0],
        rebuild_entry(inputs, "v_1", col)[0],
        rebuild_entry(inputs, "v_2", col)[0],
        column(col)["tau_C"][0],
    )


def b11_model(inputs: Inputs, col: str = MODEL_COLUMN):  # noqa: ANN201 (control.TransferFunction)
    """Eq B11 at Table A column ``col`` (``K_C (v_1 tau_C s + 1)/(v_2 tau_C s + 1)``), a ``TransferFunction``."""
    return tl.first_order_model(*model_inputs(inputs, col))


def b12_model(inputs: Inputs, col: str = MODEL_COLUMN):  # noqa: ANN201 (control.TransferFunction)
    """Eq B12 at Table A column ``col``, a ``TransferFunction``."""
    return tl.second_order_model(*model_inputs(inputs, col))


def simple_model(inputs: Inputs, col: str = MODEL_COLUMN):  # noqa: ANN201 (control.TransferFunction)
    """The simple lumped model ``K_S/(tau_S s + 1)`` of column ``col``, rebuilt ``K_S`` and ``tau_S``."""
    return tl.simple_lumped_model(rebuild_entry(inputs, "K_S", col)[0], rebuild_entry(inputs, "tau_S", col)[0])


#: The printed numbers of B11 and B12 (1.78 kPa column): ledger id -> (formula of ``_formula``, printed).
MODEL_ROWS = {
    "appB.eq_B11.gain": ("K_C", "21.2"),
    "appB.eq_B11.num_tau": ("B11_num_tau", "0.0053"),
    "appB.eq_B11.den_tau": ("B11_den_tau", "0.0019"),
    "appB.eq_B11.num_tau_as_printed": ("B11_num_tau_as_printed", "0.0053"),
    "appB.eq_B12.s2": ("B12_s2", "7e-6"),
}
for _rid, (_f, _) in MODEL_ROWS.items():
    LEDGER.register(_rid, lambda inputs, f=_f: rebuild_entry(inputs, f, MODEL_COLUMN)[0])


# --------------------------------------------------------------------------- C_alpha and K_C vs Table 5.1


@functools.cache  # printed data: depends on no input
def _slopes() -> pd.DataFrame:
    """Per nominal height of Table 5.1: least-squares slopes of ``P_f`` and ``P_c`` on ``alpha`` (kPa/deg)."""
    t = data.load_table_5_1()
    rows = []
    for h, grp in t.groupby("h_n_cm"):
        rows.append(
            {
                "h_n_cm": int(h),
                "P_c mean (kPa)": float(grp["P_c_kPa"].mean()),
                "dP_f/dalpha (kPa/deg)": float(np.polyfit(grp["alpha_deg"], grp["P_f_kPa"], 1)[0]),
                "dP_c/dalpha (kPa/deg)": float(np.polyfit(grp["alpha_deg"], grp["P_c_kPa"], 1)[0]),
            }
        )
    return pd.DataFrame(rows).set_index("h_n_cm").sort_index(ascending=False)


def c_alpha_check() -> pd.DataFrame:
    """Table 5.1 slopes per height, in kPa/deg and in Table A's unit (kgf/m^2 per degree)."""
    s = _slopes().copy()
    s["dP_f/dalpha (kgf/m²/deg)"] = 1e3 * s["dP_f/dalpha (kPa/deg)"] / tl.G_KGF
    s["dP_c/dalpha (kgf/m²/deg)"] = 1e3 * s["dP_c/dalpha (kPa/deg)"] / tl.G_KGF
    return s


def _c_alpha_median() -> float:
    """Median over the twelve heights of ``dP_f/dalpha`` (kgf/m^2 per degree): Table 5.1's C_alpha."""
    return float(np.median(c_alpha_check()["dP_f/dalpha (kgf/m²/deg)"]))


def k_c_check() -> float:
    """Median ``dP_c/dalpha`` (kgf/m^2 per degree) over the heights whose cushion pressure lies in Table A's range."""
    s = c_alpha_check()
    pc = s["P_c mean (kPa)"]
    lo, hi = min(float(c) for c in COLUMNS), max(float(c) for c in COLUMNS)
    keep = (pc >= lo) & (pc <= hi)
    return float(np.median(s.loc[keep, "dP_c/dalpha (kgf/m²/deg)"]))


LEDGER.register("appB.C_alpha.table5_1", lambda inputs: _c_alpha_median())
LEDGER.register("appB.K_C.table5_1", lambda inputs: k_c_check())


# --------------------------------------------------------------------------- time lags vs identified


@functools.cache
def time_lag_table(inputs: Inputs) -> pd.DataFrame:
    """63 % rise times (s) of Appendix B's models at 1.78 kPa and of the identified ``G_alphaL G_LC`` (Eqs 7.2-7.3)."""
    ident = rise_time(models.G_alphaL() * models.G_LC())
    rows = {
        "simple lumped K_S/(tau_S s+1)": rise_time(simple_model(inputs)),
        "B11 first order": rise_time(b11_model(inputs)),
        "B12 second order": rise_time(b12_model(inputs)),
        "identified G_alphaL G_LC (Eqs 7.2-7.3)": ident,
    }
    out = pd.DataFrame({"63 % rise time (s)": rows})
    out["identified / model"] = ident / out["63 % rise time (s)"].replace(0.0, np.nan)
    return out


LEDGER.register("appB.time_lag.simple_ratio", lambda inputs: float(time_lag_table(inputs).iloc[0, 1]))


# --------------------------------------------------------------------------- Table A at the thesis's working precision


@LEDGER.working(row_id("R_L1", "2.55"))
def r_l1_working(inputs: Inputs) -> float:
    """``R_L1 = R_L + |R_f|`` at 2.55 kPa as Table A's 0.05-kPa/(m^3/s) steps carry it.

    The resistances are steps of 0.05 kPa/(m^3/s) converted with g = 9.81; here
    0.75 + 3.5 = 4.25 kPa/(m^3/s) is carried as 4.2 (truncated) before the
    conversion: 428.1, as printed.
    """
    c = column("2.55")
    kpa = (c["R_L"][0] + c["R_f"][0]) * 9.81 / 1000
    return math.floor(kpa * 10 + 1e-9) / 10 * 1000 / 9.81


@LEDGER.working(row_id("K_S", "1.27"))
def k_s_working(inputs: Inputs) -> float:
    """``K_S = K_C R_C / (R_S + R_L + |R_f|)`` at 1.27 kPa with the column's printed (rounded) ``K_C``.

    The same route gives 22.21 at 2.24 kPa (printed 22.2) and 19.03 at 2.55 kPa (printed 19).
    """
    c = column("1.27")
    k_c = float(_printed().iloc[COLUMNS.index("1.27")]["K_C"])
    return k_c * c["R_C"][0] / (c["R_S"][0] + c["R_L"][0] + c["R_f"][0])


@LEDGER.working(row_id("Z_c", "2.55"))
def z_c_working(inputs: Inputs) -> float:
    """``Z_c = rho c / A_d`` at 2.55 kPa with one sound speed for the table, ``c = L / tau_C`` (printed 0.0042 s)."""
    c = column("2.55")
    speed = c["L"][0] / c["tau_C"][0]
    return tl.characteristic_impedance(air(inputs)["rho"], speed, c["A_d"][0]) / tl.G_KGF


#: Every ledger row of Table A (the companion page "Table A, cell by cell" compares them all).
TABLE_A_ROWS: tuple[str, ...] = (
    *(row_id(e, c) for e, cols in ENTRIES.items() for c in cols),
    row_id("tau_S_SI", MODEL_COLUMN),
)


#: The Table A entries judged at the table's own working precision (``explained (working precision)``).
WORKING_ROWS: tuple[str, ...] = (row_id("R_L1", "2.55"), row_id("K_S", "1.27"), row_id("Z_c", "2.55"))
#: The Table A rows judged on the exact formula (every row but :data:`WORKING_ROWS`).
TABLE_A_EXACT_ROWS: tuple[str, ...] = tuple(r for r in TABLE_A_ROWS if r not in WORKING_ROWS)


def working_precision_table(inputs: Inputs) -> pd.DataFrame:
    """The entries of :data:`WORKING_ROWS`: printed, the exact formula, the table's working precision, tolerance.

    Indexed by entry and column (``R_L1, 2.55 kPa``); the numbers as text to four
    figures, with the row's ``status`` (from the checked card).
    """
    card, _ = LEDGER.card(list(WORKING_ROWS), inputs)
    rows = {}
    for _, r in card.iterrows():
        entry, col = r["id"].removeprefix("appB.tA.").rsplit(".", 2)[0], ".".join(r["id"].rsplit(".", 2)[1:])
        rows[f"{entry}, {col} kPa"] = {
            "printed": str(r["printed"]),
            "exact formula": f"{r['rebuilt']:.4g}",
            "working precision": f"{r['working']:.4g}",
            "tolerance": f"± {r['tolerance']:.2g}",
            "status": r["status"],
        }
    return pd.DataFrame(rows).T


# --------------------------------------------------------------------------- the line at heave frequencies


def line_at_heave_frequencies(inputs: Inputs, omega: float = 25.0, col: str = MODEL_COLUMN) -> dict[str, float]:
    """How far the line is from a static gain at ``omega`` (rad/s, default 25: the heave pair of Eqs 7.10-7.11).

    ``omega tau_C`` (the line's electrical length), the first resonance of B12,
    ``pi/(2 tau_C)`` (rad/s), and ``|B1(j omega)| / K_C``, the exact line's magnitude
    relative to its static gain, at Table A column ``col``.
    """
    k, v1, v2, tau = model_inputs(inputs, col)
    mag = float(np.abs(tl.exact_response(np.array([omega]), k, v1, v2, tau))[0]) / k
    return {"omega tau_C": omega * tau, "B12 resonance (rad/s)": math.pi / (2 * tau), "|B1| / K_C": mag}


def compliant_walls(inputs: Inputs, col: str = MODEL_COLUMN) -> pd.DataFrame:
    """The line with rigid walls (Eq B6) and with the effective bulk modulus that gives ``tau_S`` the identified lag.

    ``tau_S = V R_L1 / beta_e`` (section 4, with ``rho c^2 = beta_e``): the ``beta_e``
    that makes it the 63 % rise time of the identified ``G_alphaL G_LC`` (Eqs 7.2-7.3)
    is ``V R_L1 g / t_63``. At that modulus the wave speed is ``(beta_e/rho)^1/2``, and
    with it the line delay ``L/c`` and B12's first resonance ``pi/(2 tau_C)``. The
    resistance of the simple lumped model, ``R_L1 g``, is shown beside Appendix A's
    ``R_h`` (Table 5.1's secant slope): ``tau_S`` is Appendix A's ``R_h C_h``.
    Columns ``rigid walls`` and ``matching the identified lag``.
    """
    a = air(inputs)
    c = column(col)
    v, r_l1, l_line = c["V"][0], tl.G_KGF * c["R_L1"][0], c["L"][0]
    rigid = a["gamma"] * (c["P_c"][0] + a["p_atm"])
    matched = v * r_l1 / identified_rise_time()
    rows = {}
    for name, beta in (("rigid walls", rigid), ("matching the identified lag", matched)):
        speed = math.sqrt(beta / a["rho"])
        tau_c = tl.line_delay(l_line, speed)
        rows[name] = {
            "beta_e (kPa)": beta / 1e3,
            "c (m/s)": speed,
            "tau_C = L/c (ms)": 1e3 * tau_c,
            "pi/(2 tau_C) (rad/s)": math.pi / (2 * tau_c),
            "tau_S (ms)": 1e3 * tl.simple_lumped_time_constant(v, r_l1, beta),
        }
    out = pd.DataFrame(rows)
    out.loc["R_L1 g (Pa s/m³)"] = r_l1
    out.loc["R_h of Appendix A (Pa s/m³)"] = table_5_1_resistance()
    return out


# --------------------------------------------------------------------------- claims and key results

#: The claims of Appendix B (and of §2.2.1 about it), with the rows or the errata entry that judge each.
CLAIMS: tuple[Claim, ...] = (
    Claim(
        "B4: the line delay is tau_c = (I_d C_d)^1/2, equivalently L/C",
        verdict="misprint",
        errata="errata-appB-b4",
        why="(I_d C_d)^1/2 is a delay per unit length, 1/c; Table A's tau_C = 0.0042 s is L/c with Table B's L",
    ),
    Claim(
        "Table A: the resistances, v_1, v_2, gains and time constants of the line at four operating conditions",
        rows=tuple(r for r in TABLE_A_ROWS if "tau_S_SI" not in r),
        section="appb-table-a",
        why="34 of the 40 derived entries follow from the printed inputs within rounding; three are misprints, three "
        "follow from the table's own rounded intermediates",
    ),
    Claim(
        "Table A prints the resistances in Kg/m^2/m^3/sec",
        rows=(row_id("tau_S_SI", MODEL_COLUMN),),
        errata="errata-appB-units",
        why="read as kilogram-force (mm of water per m^3/s) every entry follows; read as SI, tau_S comes out ten "
        "times short",
    ),
    Claim(
        "B8: R_f = -Delta P_f/Delta Q_s, equivalently Delta P_f/Delta Q_f (printed negative in Table A)",
        verdict="ambiguous",
        errata="errata-appB-rf-sign",
        why="the two forms differ in sign; B2, B3 and B11 reproduce the table only with the magnitude |R_f|",
    ),
    Claim(
        "B7, Table A: C_alpha = Delta P_f/Delta alpha = 9.48 kgf/m^2 per degree, from the experiment of Chapter 5",
        rows=("appB.C_alpha.table5_1",),
        why="the median slope of fan pressure on blade angle over Table 5.1's twelve heights is 8.8",
    ),
    Claim(
        "B1, B11: the static gain of Delta P_c/Delta alpha is K_C = C_alpha (R_s + R_L + R_f)/R_f = 21.2",
        rows=("appB.K_C.table5_1",),
        errata="errata-appB-kc-static",
        why="Table 5.1's cushion-pressure slope is 9.0; a gain of 2.2 times the fan's is more than a passive duct "
        "fed by the fan can give",
    ),
    Claim(
        "B11: the first-order model from Table A is 21.2(0.0053 s + 1)/(0.0019 s + 1)",
        rows=("appB.eq_B11.gain", "appB.eq_B11.num_tau", "appB.eq_B11.den_tau", "appB.eq_B11.num_tau_as_printed"),
        errata="errata-appB-b11",
        why="the numbers follow from Table A with tau_C1 = v_1 tau_C; B11's printed symbols v_1 tau_C1 would give "
        "0.0067 s",
    ),
    Claim(
        "B12: the second-order model from Table A has the s^2 coefficient 7 x 10^-6 s^2",
        rows=("appB.eq_B12.s2",),
        why="4 tau_C^2/pi^2 with tau_C = 0.0042 s",
    ),
    Claim(
        "§2.2.1: the time lags of these models are under-estimated against the experiment",
        rows=("appB.time_lag.simple_ratio",),
        section="appb-time-lags",
        why="B11 and B12 are leads with no lag at all; the simple lumped model's tau_S = 1.9 ms is 47 times shorter "
        "than the identified response",
    ),
)

#: The rows a reader should remember: the printed models, the static gain against Table 5.1, the lag.
KEY_ROWS: tuple[str, ...] = (
    "appB.eq_B11.gain",
    "appB.eq_B11.num_tau",
    "appB.eq_B11.den_tau",
    "appB.C_alpha.table5_1",
    "appB.K_C.table5_1",
    row_id("tau_S", MODEL_COLUMN),
)
