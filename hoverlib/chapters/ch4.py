"""Ledger rebuilds of Chapter 4: the metric/imperial pairs the thesis prints, and the full-scale sizes.

§4.1-4.4 print each dimension twice, "1.75m(5.74ft)". Each pair is a row: the
metric value converted with the exact inch (2.54 cm), foot, pound
(0.45359237 kg) and pound-force (4.4482216 N), against the printed imperial
value, within the rounding of both (:mod:`hoverlib.thesis.rounding`); and
the cushion's length times width against its measured area (§4.1.2).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import pandas as pd

from hoverlib.ledger import Chapter
from hoverlib.thesis import constants
from hoverlib.thesis.parameters import Inputs as PageInputs
from hoverlib.thesis.rounding import half_unit, propagate, tolerance

__all__ = ["Inputs", "LEDGER", "compare", "UNITS", "PAIRS", "conversion", "conversion_table", "full_scale",
           "cushion_rectangle"]  # fmt: skip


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


def full_scale(inputs: Inputs) -> pd.DataFrame:
    """The model's dimensions at full scale (Froude: length / scale, mass / scale^3, time / scale^1/2)."""
    k = inputs.model_scale
    rows = {
        "hull length (m)": (constants.get("hull_length_m"), constants.get("hull_length_m") / k),
        "hull beam (m)": (constants.get("hull_beam_m"), constants.get("hull_beam_m") / k),
        "cushion area (m²)": (constants.get("cushion_area_m2"), constants.get("cushion_area_m2") / k**2),
        "total mass (t)": (constants.get("mass_total_kg") / 1e3, constants.get("mass_total_kg") / 1e3 / k**3),
        "time scale (full / model)": (1.0, k**-0.5),
    }
    return pd.DataFrame(rows, index=["model", "full scale"]).T


LEDGER.register("ch4.scale.full_length", lambda inputs: constants.get("hull_length_m") / inputs.model_scale)
LEDGER.register("ch4.scale.full_mass", lambda inputs: constants.get("mass_total_kg") / inputs.model_scale**3 / 1e3)
