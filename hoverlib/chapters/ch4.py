"""Ledger rebuilds of Chapter 4: the metric/imperial pairs the thesis prints, and the full-scale sizes.

§4.1-4.4 print each dimension twice, "1.75m(5.74ft)". Each pair is a row: the
metric value converted with the exact inch (2.54 cm), foot, pound
(0.45359237 kg) and pound-force (4.4482216 N), against the printed imperial
value, within the rounding of both (:mod:`hoverlib.thesis.rounding`); and
the cushion's length times width against its measured area (§4.1.2). The model
at full scale (:func:`full_scale`) follows Froude scaling in the arm's field, which
the hover balance puts at about 3 g (:func:`arm_field`), and the skirt fabric's
elastic scaling in that field is :func:`fabric_stiffness`. The page's claims and key
results are :data:`CLAIMS` and :data:`KEY_ROWS`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import pandas as pd

from hoverlib.craft import scaling
from hoverlib.ledger import Chapter
from hoverlib.ledger.claims import Claim
from hoverlib.thesis import constants
from hoverlib.thesis.parameters import Inputs as PageInputs
from hoverlib.thesis.rounding import half_unit, propagate, tolerance

__all__ = ["Inputs", "LEDGER", "compare", "CLAIMS", "KEY_ROWS", "UNITS", "PAIRS", "conversion", "conversion_table",
           "arm_field", "full_scale", "fabric_stiffness", "cushion_rectangle"]  # fmt: skip


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Chapter 4 page's inputs (``data/parameters.csv``, notebook ``ch04_model_and_rigs``)."""

    NOTEBOOK: ClassVar[str] = "ch04_model_and_rigs"
    model_scale: float


LEDGER = Chapter("ch4", Inputs)
compare = LEDGER.compare

#: Exact unit definitions: metres per foot, cm per inch, kg per lb, kN per lbf, m^2 per ft^2.
UNITS = {"ft": 0.3048, "in": 2.54, "lb": 0.45359237, "lbf": 4.4482216152605e-3, "ft2": 0.3048**2}

#: ``row id: (section, quantity, metric as printed, metric unit, imperial as printed, imperial unit)``.
PAIRS = {
    "ch4.conv.hull_length": ("§4.1.1", "hull length", "1.75", "m", "5.74", "ft"),
    "ch4.conv.hull_beam": ("§4.1.1", "hull beam", "0.76", "m", "2.5", "ft"),
    "ch4.conv.mass_hull": ("§4.1.1", "bare hull mass", "28.8", "kg", "63.5", "lb"),
    "ch4.conv.mass_total": ("§4.1.1", "total mass (tube, skirt, hub)", "69.4", "kg", "154", "lb"),
    "ch4.conv.cushion_area": ("§4.1.2", "cushion area", "1.039", "m^2", "11.18", "ft2"),
    "ch4.conv.cushion_length": ("§4.1.2", "cushion length", "1.435", "m", "4.7", "ft"),
    "ch4.conv.cushion_width": ("§4.1.2", "cushion width", "0.722", "m", "2.37", "ft"),
    "ch4.conv.end_float": ("§4.3.3", "blade root end float", "0.0076", "cm", "0.003", "in"),
    "ch4.conv.actuator_bore": ("§4.3.3", "actuator bore", "1.78", "cm", "0.7", "in"),
    "ch4.conv.actuator_stroke": ("§4.3.3", "actuator stroke", "5.08", "cm", "2.0", "in"),
    "ch4.conv.ballrace": ("§4.3.3", "ballrace diameter", "12.065", "cm", "4.75", "in"),
    "ch4.conv.hub_travel": ("§4.3.3", "intermediate hub travel", "0.635", "cm", "0.25", "in"),
    "ch4.conv.roller": ("§4.3.3", "roller bearing diameter", "0.0953", "cm", "0.375", "in"),
    "ch4.conv.blade_load": ("§4.3.3", "centrifugal load per blade", "2.86", "kN", "630", "lbf"),
    "ch4.conv.hub_mass": ("§4.4", "equivalent hub mass", "1.039", "kg", "2.29", "lb"),
}


def conversion(row_id: str) -> tuple[float, float]:
    """``(imperial value of the printed metric number, rounding spread of the metric number)``.

    Raises
    ------
    KeyError
        if ``row_id`` is not one of :data:`PAIRS`.
    """
    if row_id not in PAIRS:
        raise KeyError(f"no metric/imperial pair {row_id!r}; the pairs are {sorted(PAIRS)}")
    _, _, metric, _, _, unit = PAIRS[row_id]
    return propagate(lambda x: x / UNITS[unit], {"x": float(metric)}, {"x": half_unit(metric)})


def conversion_table() -> pd.DataFrame:
    """Every pair: printed metric and imperial, the conversion, the rounding tolerance, agreement."""
    rows = []
    for rid, (sec, q, metric, mu, imp, iu) in PAIRS.items():
        v, spread = conversion(rid)
        tol = tolerance(spread, imp)
        rows.append(
            {
                "id": rid,
                "section": sec,
                "quantity": q,
                "printed": f"{metric} {mu} ({imp} {iu.replace('ft2', 'ft²')})",
                "metric converted": v,
                "tolerance": tol,
                "agrees": abs(v - float(imp)) <= tol,
            }
        )
    return pd.DataFrame(rows).set_index("id")


for _rid in PAIRS:
    LEDGER.register(_rid, lambda inputs, r=_rid: conversion(r)[0])


@LEDGER.rebuilds("ch4.cushion_area.L_times_W")
def cushion_rectangle(inputs: Inputs) -> float:
    """Cushion length times width (m^2), against the measured area 1.039 m^2 (§4.1.2)."""
    return constants.get("cushion_length_m") * constants.get("cushion_width_m")


def arm_field() -> float:
    """The field the model hovers in (g): the hover balance at the 2.0 kPa operating pressure of §4.4.2.

    ``P_c A_e / (m g)`` with the measured cushion area 1.039 m^2 and the 69.4 kg
    total mass (:func:`hoverlib.craft.scaling.hover_field`): about 3 g. The arm's
    radius and speed are not printed, so the field is inferred, as Chapter 9 takes it.
    """
    return scaling.hover_field(constants.get("simulator_mean_pressure_kPa"), constants.get("cushion_area_m2"),
                               constants.get("mass_total_kg"), constants.get("g_m_s2"))  # fmt: skip


def full_scale(inputs: Inputs) -> pd.DataFrame:
    """The model's dimensions at full scale: Froude scaling, the same air density, in the arm's field.

    Lengths ``/ scale``, areas ``/ scale^2``, masses ``/ scale^3`` (in any field); times
    ``sqrt(g_model / (scale g))``: shown at earth gravity and in :func:`arm_field`.
    """
    k, g = inputs.model_scale, arm_field()
    rows = {
        "hull length (m)": (constants.get("hull_length_m"), constants.get("hull_length_m") / k),
        "hull beam (m)": (constants.get("hull_beam_m"), constants.get("hull_beam_m") / k),
        "cushion area (m²)": (constants.get("cushion_area_m2"), constants.get("cushion_area_m2") / k**2),
        "total mass (t)": (constants.get("mass_total_kg") / 1e3, constants.get("mass_total_kg") / 1e3 / k**3),
        "time, model at earth gravity": (1.0, k**-0.5),
        f"time, model in the arm's field ({g:.2f} g)": (1.0, (g / k) ** 0.5),
    }
    return pd.DataFrame(rows, index=["model", "full scale"]).T


LEDGER.register("ch4.scale.full_length", lambda inputs: constants.get("hull_length_m") / inputs.model_scale)
LEDGER.register("ch4.scale.full_mass", lambda inputs: constants.get("mass_total_kg") / inputs.model_scale**3 / 1e3)
LEDGER.register("ch4.scale.time_factor", lambda inputs: (arm_field() / inputs.model_scale) ** 0.5)


@LEDGER.rebuilds("ch4.s4_1_2.fabric_stiffness")
def fabric_stiffness(inputs: Inputs) -> float:
    """How many times too stiff the full-scale skirt fabric is on the model in the arm's field (§4.1.2).

    The same fabric strains alike only in a field of ``1/scale^2`` g (28 g at 0.19,
    :func:`hoverlib.craft.scaling.elastic_field`); in :func:`arm_field` it is
    ``1/(scale^2 g_ratio)`` times too stiff.
    """
    return scaling.fabric_stiffness_error(inputs.model_scale, arm_field())


#: The pairs that disagree (the errata's three misprints).
MISPRINTED_PAIRS = ("ch4.conv.mass_total", "ch4.conv.roller", "ch4.conv.blade_load")

#: The chapter's claims (the page's claims-and-verdicts table): verdicts from the rows, or argued on the page.
CLAIMS = (
    Claim(
        "§4.1-4.4: each dimension is printed in metric and imperial units, '1.75m(5.74ft)'",
        rows=tuple(PAIRS),
        errata="errata-ch4-conversions",
        why="twelve of the fifteen pairs agree within the rounding of both numbers; the total mass (154 lb for "
        "153.0), the roller (a factor of ten) and the blade load (630 lbf for 643) do not",
    ),
    Claim(
        "§4.1.2: the cushion area is measured as 1.039 m², with a length of 1.435 m and a width of 0.722 m",
        rows=("ch4.cushion_area.L_times_W",),
        why="length x width is 1.036 m², 0.3 % less: the footprint is not quite a rectangle, so Eq 5.3's "
        "perimeter 2(L + W) is an approximation",
    ),
    Claim(
        "§4.1.1: the model is the HD2 craft at a scale of 0.19",
        rows=("ch4.scale.full_length", "ch4.scale.full_mass", "ch4.scale.time_factor"),
        why="9.2 m and 10.1 t at full scale; model times are 4.0 times faster in the arm's field of about 3 g, "
        "not the 2.3 times of earth-gravity Froude scaling",
    ),
    Claim(
        "§4.1.2 (ref. 59): with the Froude number kept through the arm's field, the skirt can be scaled elastically "
        "with a full-scale fabric",
        rows=("ch4.s4_1_2.fabric_stiffness",),
        section="ch4-skirt-scaling",
        why="the same fabric strains alike only in a field of (l_f/l_m)^2 = 28 g; in the 3 g the hover balance "
        "implies, the fabric is about 9 times too stiff for the cushion pressure",
    ),
)

#: The rows of the page's key-results box.
KEY_ROWS = (*MISPRINTED_PAIRS, "ch4.cushion_area.L_times_W", "ch4.scale.full_mass", "ch4.scale.time_factor",
            "ch4.s4_1_2.fabric_stiffness")  # fmt: skip
