"""The Appendix A page (lumped parameter model): the lumped inner-loop model evaluated.

The thesis leaves Appendix A unevaluated because the wall bulk modulus
``beta_el`` of Eq A7 "is not solved". It can be evaluated under these
assumptions, each a choice of this book:

1. **Rigid walls** (``beta_el`` infinite, parameter ``wall_compliance_ratio = 0``):
   the plenum, loop and fingers do not change volume with pressure. Any wall
   compliance adds capacitance, so this is the *fastest* the model can be.
2. **Absolute pressure in Eq A8**: the adiabatic bulk modulus of air is
   ``gamma`` times its absolute pressure, ``gamma (P_A + (P_f + P_c)/2)``. Eq A8 as
   printed, ``0.7 (P_f + P_c)`` with the gauge pressures used everywhere else in
   the thesis, is 50 times smaller; it is evaluated too (``*_gauge`` rows).
3. **Flow path of Table B**: ``V = 0.125`` m^3, ``l = 1.43`` m, ``A = 0.087`` m^2
   (the "mean effective value" that A9 says "can be approximated").
4. **R_h from Eq A5**: the slope through the origin of ``P_f - P_c`` against
   ``Q`` over all 60 cells of Table 5.1.
5. **Operating point** of Table A's 1.78 kPa column (the one Appendix B's models
   use): ``P_c = 1.78`` kPa and the mean ``P_f`` of the Table 5.1 cells within
   0.15 kPa of it.
6. Air at ``air_temperature_c`` (15 degC, ISA) and 101.325 kPa.
7. **Time constant** = the 63.2 % rise time of the step response, for the
   model and for the identified ``P_c/alpha = G_alphaL G_LC`` (Eqs 7.2-7.3) alike.

The evaluation is craft (:func:`hoverlib.craft.lumped_parameter.appendix_a_model`), which the
Chapter 7 page also uses for §7.1.1's "10 times" (its rows ``ch7.fig7_4.tau_ratio_appA*``,
at rigid walls and ISA air). Assumptions 1 and 6 are the page's inputs (``wall_compliance_ratio``,
``air_temperature_c``: the fields of :class:`Inputs`), which the functions that depend on them
take as their first argument.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import pandas as pd

from hoverlib.craft import lumped_parameter as lp
from hoverlib.ledger import Chapter
from hoverlib.ledger.claims import Claim
from hoverlib.thesis import data, models
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = [
    "Inputs", "LEDGER", "compare", "model", "beta_el_required", "matched_walls", "readings_table", "dimension_table",
    "eq_a5_exponent", "lag_split", "CLAIMS", "KEY_ROWS", "TEN_TIMES_ROW",
]  # fmt: skip


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Appendix A page's inputs (``data/parameters.csv``, notebook ``appA_lumped_parameter``)."""

    NOTEBOOK: ClassVar[str] = "appA_lumped_parameter"
    air_temperature_c: float
    wall_compliance_ratio: float


LEDGER = Chapter("appA", Inputs)
compare = LEDGER.compare


def model(inputs: Inputs, reading: str = "absolute") -> lp.LumpedModel:
    """The Eq A1 model with Table B's flow path; ``reading`` of Eq A8: ``"absolute"`` or ``"gauge"`` (as printed).

    Air at ``air_temperature_c``; the wall compliance is ``beta_ef / beta_el = wall_compliance_ratio``
    (0: rigid walls). :func:`hoverlib.craft.lumped_parameter.appendix_a_model`.

    Raises
    ------
    ValueError
        for another ``reading``.
    """
    return lp.appendix_a_model(reading, air_temperature_c=inputs.air_temperature_c,
                               wall_compliance_ratio=inputs.wall_compliance_ratio)  # fmt: skip


def beta_el_required(inputs: Inputs) -> float:
    """Wall bulk modulus ``beta_el`` (Pa) that makes the absolute-pressure model as slow as the identified response."""
    return lp.wall_modulus_required(air_temperature_c=inputs.air_temperature_c)


def matched_walls(inputs: Inputs) -> Inputs:
    """``inputs`` with the wall compliance ``beta_ef / beta_el`` that makes the model as slow as the identified one.

    ``beta_ef`` of Eq A8 with absolute pressure at the operating point, ``beta_el`` of :func:`beta_el_required`.
    """
    return inputs.replace(wall_compliance_ratio=lp.operating_air_modulus("absolute") / beta_el_required(inputs))


def readings_table(inputs: Inputs) -> pd.DataFrame:
    """The model under both readings of Eq A8: coefficients, natural frequency, damping, time constants."""
    ident = lp.identified_rise_time()
    rows = {}
    for reading in ("absolute", "gauge"):
        m = model(inputs, reading)
        rows[f"Eq A8 with {reading} pressure"] = {
            "C_h (m³/Pa)": m.C_h,
            "ω_n (rad/s)": m.wn,
            "ζ": m.zeta,
            "R_h C_h (s)": m.rc_time,
            "63 % rise time (s)": m.rise_time,
            "identified / model": ident / m.rise_time,
        }
    return pd.DataFrame(rows).T


def dimension_table() -> pd.DataFrame:
    """Dimensions of each side of Eqs A1-A9 (sympy), and whether the equation is consistent."""
    import sympy as sp

    from hoverlib.thesis import dimensions as D

    Rh, Lh, Ch, s, w, V, beta, rho, ell, A, Q, dP = sp.symbols("R_h L_h C_h s omega V beta rho ell A Q DeltaP")
    dims = {
        Rh: D.FLOW_RESISTANCE,
        Lh: D.PRESSURE / (D.FLOW / D.TIME),
        Ch: D.VOLUME / D.PRESSURE,
        s: 1 / D.TIME,
        w: 1 / D.TIME,
        V: D.VOLUME,
        beta: D.PRESSURE,
        rho: D.DENSITY,
        ell: D.LENGTH,
        A: D.AREA,
        Q: D.FLOW,
        dP: D.PRESSURE,
    }
    checks = [
        ("A1", "L_h C_h s² + R_h C_h s + 1", Lh * Ch * s**2 + Rh * Ch * s + 1, sp.Integer(1)),
        ("A3", "ω_n² = 1/(L_h C_h)", w**2, 1 / (Lh * Ch)),
        ("A4 as printed", "ζ = R_h C_h / (2 ω_n)", sp.Integer(1), Rh * Ch / (2 * w)),
        ("A4 corrected", "ζ = R_h C_h ω_n / 2", sp.Integer(1), Rh * Ch * w / 2),
        ("A5", "R_h = ΔP / Q", Rh, dP / Q),
        ("A6", "C_h = V / β_e", Ch, V / beta),
        ("A8", "β_ef = γ P_mean", beta, dP),
        ("A9", "L_h = ρ ℓ / A", Lh, rho * ell / A),
    ]
    rows = []
    for eq, text, lhs, rhs in checks:
        dl, dr = D.dimension(lhs, dims), D.dimension(rhs, dims)
        rows.append({"Eq": eq, "form": text, "left": D.fmt(dl), "right": D.fmt(dr), "consistent": dl == dr})
    return pd.DataFrame(rows).set_index("Eq")


LEDGER.register("appA.R_h", lambda inputs: lp.table_5_1_resistance())
LEDGER.register("appA.L_h", lambda inputs: model(inputs).L_h)
LEDGER.register("appA.C_h", lambda inputs: model(inputs).C_h)
LEDGER.register("appA.wn", lambda inputs: model(inputs).wn)
LEDGER.register("appA.zeta", lambda inputs: model(inputs).zeta)
LEDGER.register("appA.tau", lambda inputs: model(inputs).rise_time)
LEDGER.register("appA.tau_gauge", lambda inputs: model(inputs, "gauge").rise_time)
LEDGER.register("appA.tau_identified", lambda inputs: lp.identified_rise_time())
LEDGER.register("appA.beta_el_required", beta_el_required)


def eq_a5_exponent() -> tuple[float, float]:
    """The exponent ``n`` of ``P_f - P_c ~ Q^n`` over Table 5.1, and its standard error: Eq A5 states ``n = 1``.

    Least squares in logarithms over the cells with ``Q > 0`` and ``P_f > P_c``,
    the misprinted flow rate at ``h_n = +5``, ``alpha = 20`` left out (56 cells).
    """
    t = data.load_table_5_1()
    dp = (t["P_f_kPa"] - t["P_c_kPa"]).to_numpy()
    q = t["Q_m3_s"].to_numpy()
    keep = (q > 0) & (dp > 0) & ~((t["h_n_cm"] == 5) & (t["alpha_deg"] == 20)).to_numpy()
    x, y = np.log(q[keep]), np.log(dp[keep])
    b, a = np.polyfit(x, y, 1)
    s2 = float(np.sum((y - a - b * x) ** 2) / (x.size - 2))
    return float(b), math.sqrt(s2 / float(np.sum((x - x.mean()) ** 2)))


LEDGER.register("appA.eq_A5.exponent", lambda inputs: eq_a5_exponent()[0])


def lag_split(inputs: Inputs) -> pd.DataFrame:
    """Where the identified lag of ``P_c/alpha`` sits: 63 % rise times of its two factors against Appendix A's model.

    Rows: the model (rigid walls, absolute pressure), ``G_LC`` (loop to cushion, Eq 7.3),
    ``G_alphaL`` (blade angle to loop pressure, Eq 7.2) and their product (the response
    §7.1.1 compares). Columns: the 63 % rise time (s, each normalised to its static
    gain), its ratio to the model's, and the wall bulk modulus ``beta_el`` (Pa) that would
    make the model as slow (:func:`hoverlib.craft.lumped_parameter.wall_modulus_matching`;
    ``nan`` for the model itself). ``G_LC`` lies wholly inside Appendix A's air path;
    ``G_alphaL`` also holds the fan's own pressure response to the blade angle, which
    Appendix A (``P_c/P_f``) does not model.
    """
    base = model(inputs).rise_time
    rows = {"Appendix A, rigid walls (Eq A1)": base}
    rows["G_LC, loop to cushion (Eq 7.3)"] = lp.rise_time(models.G_LC())
    rows["G_alphaL, blade angle to loop (Eq 7.2)"] = lp.rise_time(models.G_alphaL())
    rows["G_alphaL G_LC, blade angle to cushion (Eqs 7.2-7.3)"] = lp.identified_rise_time()
    out = pd.DataFrame({"63 % rise time (s)": rows})
    out["over Appendix A"] = out["63 % rise time (s)"] / base
    out["beta_el to match (Pa)"] = [
        math.nan if t <= base else lp.wall_modulus_matching(t, air_temperature_c=inputs.air_temperature_c)
        for t in out["63 % rise time (s)"]
    ]
    return out


#: Chapter 7's row that judges §7.1.1's "10 times" against this model (a claim of this page, judged there).
TEN_TIMES_ROW = "ch7.fig7_4.tau_ratio_appA"

#: The claims of Appendix A (and of §2.2.1 and §7.1.1 about it), with the rows or the errata entry that judge each.
CLAIMS: tuple[Claim, ...] = (
    Claim(
        "A1-A4: the air path from fan chamber to cushion is one lump, a second-order lag P_c/P_f with "
        "omega_n = (L_h C_h)^-1/2 and zeta = R_h C_h/(2 omega_n)",
        verdict="misprint",
        errata="errata-appA-a4",
        why="A4 as printed has the dimension of a time squared; matching A1 with A2 gives zeta = R_h C_h omega_n/2, "
        "the form used here",
    ),
    Claim(
        "A5: from the pressure-flow characteristics of the model, Delta P = P_f - P_c is proportional to Q",
        rows=("appA.eq_A5.exponent",),
        errata="errata-appA-a5",
        why="over Table 5.1 the exponent of Q is 1.81 ± 0.11, not 1: R_h is a secant slope that depends on the "
        "operating point",
    ),
    Claim(
        "A8: the air's bulk modulus is beta_ef = gamma P_mean = 0.7 (P_f + P_c)",
        verdict="ambiguous",
        errata="errata-appA-a8",
        why="the adiabatic modulus is gamma times the absolute pressure (as Eq B6, C23 and C_B have it); with the "
        "gauge pressures of the tables A8 is 55 times too compliant, and the two readings answer §7.1.1 oppositely",
    ),
    Claim(
        "§2.2.1, A7: applying the model founders on the bulk modulus beta_el of the fabric walls, which is not solved",
        rows=("appA.tau", "appA.beta_el_required"),
        section="appa-evaluated",
        why="with rigid walls, the fastest case, the model evaluates; a wall modulus of about 3 kPa, the order of the "
        "loop's inflation pressure, would make it as slow as the test",
    ),
    Claim(
        "§7.1.1, Fig 7.4: the model's response is too fast; judging from the time constant, by 10 times",
        verdict="not reproduced",
        errata="errata-appA-ten-times",
        why="16 times, judged by Chapter 7's row: the direction and the order of magnitude hold; with A8 as printed "
        "the model is not too fast at all (0.85)",
    ),
    Claim(
        "§7.1.1: the model validates the response of the cushion pressure to step blade-angle changes",
        rows=("appA.tau_identified",),
        section="appa-where-the-lag-is",
        why="A1 is P_c/P_f; half the identified lag of P_c/alpha is in G_alphaL, blade angle to loop pressure, which "
        "holds the fan's own response; the part inside A1's path, G_LC, is still 6 times slower than rigid walls",
    ),
)

#: The rows a reader should remember: the model evaluated, the comparison of §7.1.1, A5.
KEY_ROWS: tuple[str, ...] = (
    "appA.wn",
    "appA.zeta",
    "appA.tau",
    "appA.tau_gauge",
    "appA.tau_identified",
    "appA.beta_el_required",
    "appA.eq_A5.exponent",
)
