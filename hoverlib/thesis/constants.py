"""Named physical constants stated in the thesis, loaded from ``data/constants.csv``.

Each constant has a unit and the thesis section that states it (``§4.1.2``);
the few conventions the computations need but the thesis never states (air
density, gravity, atmospheric pressure) are marked ``not stated in the thesis
(ISA)`` in the ``source`` column so they are never mistaken for thesis values.

Look a constant up with :func:`get` (``get("cushion_area_m2")``), or use the
module-level names below. Every constant is also reachable as an upper-case
attribute of its CSV name (``constants.ACTUATOR_BORE_CM``).

Examples
--------
>>> from hoverlib import constants
>>> constants.CUSHION_AREA_M2
1.039
>>> constants.get("C_DO")
0.61
>>> constants.source("rho_air_kg_m3")
'not stated in the thesis (ISA)'
"""

from __future__ import annotations

import difflib

import pandas as pd

from hoverlib.thesis.data import load_constants

__all__ = [
    "get",
    "unit",
    "source",
    "names",
    "table",
    "CUSHION_AREA_M2",
    "CUSHION_LENGTH_M",
    "CUSHION_WIDTH_M",
    "C_D",
    "C_DO",
    "FAN_SPEED_RPM",
    "RHO_AIR_KG_M3",
    "H_N_ZERO_CM",
    "MASS_TOTAL_KG",
    "MASS_HULL_KG",
    "GAMMA",
    "P_ATM_KPA",
    "G_M_S2",
]

_TABLE = load_constants()
_ROWS = {str(r.name): r for r in _TABLE.itertuples(index=False)}
_UPPER = {n.upper(): n for n in _ROWS}


def _row(name: str):
    try:
        return _ROWS[name]
    except KeyError:
        close = difflib.get_close_matches(name, list(_ROWS), n=5, cutoff=0.5)
        if not close:  # try case-insensitively, e.g. "CUSHION_AREA_M2"
            close = [_UPPER[u] for u in difflib.get_close_matches(name.upper(), list(_UPPER), n=5)]
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise KeyError(f"no constant named {name!r} in data/constants.csv{hint}") from None


def get(name: str) -> float:
    """Value of a named constant, in the unit of its ``unit`` column, as ``data/constants.csv`` states it.

    A page whose reader may change a constant (a parameter linked to it in
    ``data/parameters.csv``) reads the page's inputs instead
    (:class:`hoverlib.thesis.parameters.Inputs`); this value never changes.

    Parameters
    ----------
    name : str
        Name as in ``data/constants.csv`` (e.g. ``"cushion_area_m2"``).

    Returns
    -------
    float

    Raises
    ------
    KeyError
        If there is no such constant; the message lists close matches.
    """
    return float(_row(name).value)


def unit(name: str) -> str:
    """Unit of a named constant (``"-"`` if dimensionless)."""
    return str(_row(name).unit)


def source(name: str) -> str:
    """Where the thesis states the constant (``"§4.1.2"``), or ``"not stated in the thesis (ISA)"``."""
    return str(_row(name).source)


def names() -> list[str]:
    """All constant names, in file order."""
    return list(_ROWS)


def table() -> pd.DataFrame:
    """A copy of the validated ``constants.csv`` as a DataFrame."""
    return _TABLE.copy()


CUSHION_AREA_M2: float = get("cushion_area_m2")
"""Measured cushion area, 1.039 m^2 (§4.1.2). §6.1.3 and App F call it A_e; Table 5.1's slope differs (Errata)."""
CUSHION_LENGTH_M: float = get("cushion_length_m")
"""Cushion length, 1.435 m (§4.1.2)."""
CUSHION_WIDTH_M: float = get("cushion_width_m")
"""Cushion width, 0.722 m (§4.1.2)."""
C_D: float = get("C_D")
"""Discharge coefficient of the feed orifices, 0.5 (§5.1.2, Eq 5.1)."""
C_DO: float = get("C_DO")
"""Equivalent discharge coefficient of the leakage orifice, 0.61 (§5.1.5, Eq 5.3)."""
FAN_SPEED_RPM: float = get("fan_speed_rpm")
"""Fan speed of all tests, 5200 rpm (§4.3.2, §5.1.1)."""
RHO_AIR_KG_M3: float = get("rho_air_kg_m3")
"""Air density 1.225 kg/m^3 -- ISA, not stated in the thesis."""
H_N_ZERO_CM: float = get("h_n_zero_cm")
"""h_n = 0 lies 8.89 cm from the bottom of the hull to the surface (§5.1.3)."""
MASS_TOTAL_KG: float = get("mass_total_kg")
"""Total craft mass, 69.4 kg (§4.1.1)."""
MASS_HULL_KG: float = get("mass_hull_kg")
"""Bare hull mass, 28.8 kg (§4.1.1)."""
GAMMA: float = get("gamma")
"""Ratio of specific heats, 1.4 (Appendix B)."""
P_ATM_KPA: float = get("p_atm_kPa")
"""Atmospheric pressure 101.325 kPa -- ISA, not stated in the thesis."""
G_M_S2: float = get("g_m_s2")
"""Gravity 9.80665 m/s^2 -- standard value, not stated in the thesis."""


def __getattr__(attr: str) -> float:
    """Any constant as an upper-case attribute of its CSV name (``ACTUATOR_BORE_CM``)."""
    if attr in _UPPER:
        return get(_UPPER[attr])
    raise AttributeError(f"module 'hoverlib.thesis.constants' has no attribute {attr!r}")
