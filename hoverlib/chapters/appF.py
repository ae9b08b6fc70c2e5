"""The Appendix F page (modified heave): Eq 7.10's characteristic equation mapped onto C_B, R, G (Eq 7.9).

Eq 7.9 is F.1 multiplied through by ``C_B A_e / m``; its denominator is
``s^3 - C_B R s^2 + (C_B A_e^2/m) s + C_B A_e G/m`` (with the ``A_e^2`` that F.1
gives; Eq 7.9 prints ``A_e``, errata ``errata-eq-7-9-ae``). Equating it with
Eq 7.10, ``(s + 1000)(s^2 + 9.6 s + 576) = s^3 + 1009.6 s^2 + 10176 s + 576000``,
with ``A_e`` and ``m`` from the thesis gives ``C_B``, ``R`` and ``G``
(:func:`hoverlib.craft.compressible_heave.physical_parameters`); ``C_B = gamma (P_c + P_A)
/ V_c`` then gives the cushion volume the identification implies. The readings:

* ``A_e``: the measured cushion area 1.039 m^2 (§4.1.2, input
  ``effective_area_m2``) or the lift/pressure slope of Table 5.1 (§5.1.4,
  :func:`hoverlib.craft.static.pooled_effective_area`);
* ``m``: the input ``craft_mass_kg``, the 69.4 kg total of §4.1.1;
* the operating cushion pressure 1.78 kPa (Table A's column; ``P_c << P_A``, so
  it hardly matters).

The geometric cushion volume for comparison is ``A_e`` times the 8.89 cm from the
hull bottom to the wall at ``h_n = 0`` (§5.1.3), and that plus the 0.125 m^3 of
plenum box and loop (Table B) that communicate with the cushion. The inputs are the
fields of :class:`Inputs`, which the functions that depend on them take as their first argument.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import pandas as pd

from hoverlib.craft import compressible_heave as chv
from hoverlib.craft import static
from hoverlib.ledger import Chapter
from hoverlib.ledger.claims import Claim
from hoverlib.thesis import constants, data, models
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = ["Inputs", "LEDGER", "compare", "P_C_PA", "parameters_7_10", "volumes", "volume_for_pole",
           "leakage_parameter",
           "readings_table", "flat_plate_limit", "POLE_ROW", "CLAIMS", "KEY_ROWS"]  # fmt: skip


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Appendix F page's inputs (``data/parameters.csv``, notebook ``appF_modified_heave``)."""

    NOTEBOOK: ClassVar[str] = "appF_modified_heave"
    craft_mass_kg: float
    effective_area_m2: float


LEDGER = Chapter("appF", Inputs)
compare = LEDGER.compare

#: Operating cushion pressure (Pa): Table A's 1.78 kPa column, as in Appendix A.
P_C_PA = 1780.0


def _area(inputs: Inputs, reading: str) -> float:
    if reading == "measured":
        return inputs.effective_area_m2
    if reading == "lift slope":
        return static.pooled_effective_area().area_m2
    raise ValueError(f"reading must be 'measured' or 'lift slope', got {reading!r}")


@functools.cache
def parameters_7_10(inputs: Inputs, reading: str = "measured", form: str = "F.1") -> chv.PhysicalParameters:
    """``C_B, R, G`` from Eq 7.10 with ``A_e`` of ``reading`` and the mass ``craft_mass_kg``."""
    return chv.physical_parameters(models.C_7_10, _area(inputs, reading), inputs.craft_mass_kg, form=form)


def _p_atm() -> float:
    return 1e3 * constants.get("p_atm_kPa")


@functools.cache
def volumes(inputs: Inputs) -> dict[str, float]:
    """Cushion volumes (m^3): inferred from Eq 7.10 (three readings) and geometric."""
    gamma = constants.get("gamma")
    inferred = {
        f"Eq 7.10, A_e {r}, {f}": chv.cushion_volume(parameters_7_10(inputs, r, f).C_B, P_C_PA, _p_atm(), gamma)
        for r, f in (("measured", "F.1"), ("lift slope", "F.1"), ("measured", "7.9"))
    }
    depth = constants.get("h_n_zero_cm") / 100
    cushion = inputs.effective_area_m2 * depth
    loop = float(data.load_table_b()["V_m3"].iloc[0])
    return {
        **inferred,
        "geometric: A_e x 8.89 cm": cushion,
        "geometric + plenum and loop (Table B)": cushion + loop,
    }


def _pair_7_10() -> np.ndarray:
    """The monic complex pair of Eq 7.10, ``[1, 9.6, 576]``: its characteristic cubic divided by ``(s + 1000)``."""
    return np.polydiv(models.C_7_10, [1.0, 1000.0])[0]


def volume_for_pole(inputs: Inputs, poles: np.ndarray) -> np.ndarray:
    """The cushion volume (m^3) implied through F.1 by Eq 7.10's pair with its real pole moved to each of ``poles``.

    ``(s + p)(s^2 + 9.6 s + 576)`` inverted for ``C_B`` with the measured ``A_e`` (as
    :func:`parameters_7_10`), then ``V_c = gamma (P_c + P_A)/C_B``: the volume scales as
    ``1/(576 + 9.6 p)``, so a pole the records do not determine leaves the volume open.
    """
    pair = _pair_7_10()
    gamma = constants.get("gamma")
    return np.array([
        chv.cushion_volume(chv.physical_parameters(np.polymul([1.0, p], pair), inputs.effective_area_m2,
                                                   inputs.craft_mass_kg).C_B, P_C_PA, _p_atm(), gamma)
        for p in np.asarray(poles, dtype=float)
    ])  # fmt: skip


def leakage_parameter() -> float:
    """``G = C_o V_o L_p`` (m^2/s) of the orifice model: ``C_DO = 0.61``, ``V_o = (2 P_c/rho)^1/2``, perimeter."""
    v_o = math.sqrt(2 * P_C_PA / constants.get("rho_air_kg_m3"))
    perimeter = 2 * (constants.get("cushion_length_m") + constants.get("cushion_width_m"))
    return constants.get("C_DO") * v_o * perimeter


def readings_table(inputs: Inputs) -> pd.DataFrame:
    """``C_B``, ``R``, ``G`` and the implied ``V_c`` for each reading of ``A_e`` and of Eq 7.9's ``s`` term."""
    rows = {}
    gamma = constants.get("gamma")
    for r, f in (("measured", "F.1"), ("lift slope", "F.1"), ("measured", "7.9")):
        p = parameters_7_10(inputs, r, f)
        rows[f"A_e {r} ({p.area_m2:.3f} m²), {f} form"] = {
            "C_B (kPa/m³)": p.C_B / 1e3,
            "R (m³/s per kPa)": 1e3 * p.R,
            "G (m²/s)": p.G,
            "V_c = γ(P_c+P_A)/C_B (m³)": chv.cushion_volume(p.C_B, P_C_PA, _p_atm(), gamma),
        }
    return pd.DataFrame(rows).T


_VOL_IDS = {
    "appF.V_c.measured_area": "Eq 7.10, A_e measured, F.1",
    "appF.V_c.lift_slope_area": "Eq 7.10, A_e lift slope, F.1",
    "appF.V_c.eq7_9_as_printed": "Eq 7.10, A_e measured, 7.9",
    "appF.V_c.geometric": "geometric: A_e x 8.89 cm",
    "appF.V_c.geometric_plus_loop": "geometric + plenum and loop (Table B)",
}
for _rid, _k in _VOL_IDS.items():
    LEDGER.register(_rid, lambda inputs, k=_k: volumes(inputs)[k])
LEDGER.register("appF.eq7_10.C_B", lambda inputs: parameters_7_10(inputs).C_B)
LEDGER.register("appF.eq7_10.R", lambda inputs: parameters_7_10(inputs).R)
LEDGER.register("appF.eq7_10.G", lambda inputs: parameters_7_10(inputs).G)
LEDGER.register("appF.G_orifice", lambda inputs: leakage_parameter())
LEDGER.register(
    "appF.C_B.adiabatic_cushion_only",
    lambda inputs: chv.adiabatic_stiffness(
        volumes(inputs)["geometric: A_e x 8.89 cm"], P_C_PA, _p_atm(), constants.get("gamma")
    ),
)


def flat_plate_limit(inputs: Inputs) -> pd.DataFrame:
    """Eq 7.10's complex pair against F.1 with an incompressible cushion (``C_B`` infinite), the flat plate.

    As ``C_B`` grows, F.1's real pole ``-C_B R`` goes to infinity and its pair tends to
    ``m s^2 + A_e^2/(-R) s + A_e G/(-R)``: the flat plate, whose coefficients depend
    on ``R`` and ``G`` only. With Eq 7.10's ``R`` and ``G`` (``A_e`` measured, F.1 form)
    the columns ``Eq 7.10`` (``9.6``, ``576``) and ``flat plate`` give the ``s`` and
    constant coefficients of the monic pair, and ``ratio``: the pair is the flat plate
    to first order in ``1/p``.
    """
    p = parameters_7_10(inputs)
    pair = _pair_7_10()
    flat = (p.area_m2**2 / (-p.R * p.mass_kg), p.area_m2 * p.G / (-p.R * p.mass_kg))
    out = pd.DataFrame(
        {"Eq 7.10": [float(pair[1]), float(pair[2])], "flat plate": list(flat)},
        index=["s coefficient 2 zeta omega_n (1/s)", "constant omega_n^2 (1/s^2)"],
    )
    out["ratio"] = out["Eq 7.10"] / out["flat plate"]
    return out


#: Chapter 7's row that judges the real pole of Eq 7.10 (a claim of this page, judged there).
POLE_ROW = "ch7.eq7_10.fig7_7a.pole_real"

#: The claims of Appendix F (and of §7.1.3 about F.1), with the rows or the errata entry that judge each.
CLAIMS: tuple[Claim, ...] = (
    Claim(
        "F.1: ref. (26)'s heave model without its pitching, with C_B = (P_c + P_A) gamma/V_c the adiabatic "
        "stiffness, A_e the cushion area, m the mass, G the leakage parameter and R the fan conductance",
        verdict="ambiguous",
        errata="errata-appF-notation",
        why="a line of the notation is lost; by Appendix C, R is the fan conductance less the leakage outflow's "
        "pressure sensitivity, and negative",
    ),
    Claim(
        "Eq 7.9 (Chapter 7) is F.1 multiplied through by C_B A_e/m",
        verdict="misprint",
        errata="errata-eq-7-9-ae",
        why="Eq 7.9's s term prints C_B A_e/m where F.1 gives C_B A_e^2/m; numerically slight (A_e = 1.039 m^2)",
    ),
    Claim(
        "§7.1.3: the pole s = -1000 of Eq 7.10 is the compressibility effect of the cushion, and has no "
        "significant effect",
        verdict="not identifiable",
        errata="errata-eq-7-10-pole-1000",
        why="structurally right: with C_B infinite F.1 is the flat plate, whose pair is Eq 7.10's to first order; "
        "but the 10 ft-wave records do not fix the pole, judged by Chapter 7's rows",
    ),
    Claim(
        "F.1's C_B is the adiabatic stiffness of the cushion volume V_c",
        rows=("appF.V_c.measured_area", "appF.V_c.geometric", "appF.V_c.geometric_plus_loop"),
        section="appf-volume",
        why="Eq 7.10 implies 0.22 m^3, 2.4 times the cushion and within 2 % of cushion plus plenum and loop; but the "
        "volume scales as 1/(576 + 9.6 p), and the real pole p is not determined",
    ),
    Claim(
        "F.1's G is the heave-dependent leakage parameter",
        rows=("appF.eq7_10.G", "appF.G_orifice"),
        section="appf-g-r",
        why="Eq 7.10's G, 59 m^2/s, is 0.4 times the orifice model's over the perimeter (142) and 1.2 times over "
        "the cushion length",
    ),
)

#: The rows a reader should remember: C_B, R, G of Eq 7.10 and the volumes they imply.
KEY_ROWS: tuple[str, ...] = (
    "appF.eq7_10.C_B",
    "appF.eq7_10.R",
    "appF.eq7_10.G",
    "appF.V_c.measured_area",
    "appF.V_c.geometric",
    "appF.V_c.geometric_plus_loop",
    "appF.G_orifice",
)
