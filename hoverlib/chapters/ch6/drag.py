"""§6.1.3 (Eqs 6.3-6.5): the aerodynamic drag and the 22.4 % reduction."""

from __future__ import annotations

import numpy as np

from hoverlib.chapters.ch6.inputs import LEDGER
from hoverlib.thesis import constants

__all__ = [
    "aero_drag",
    "pc_ratio_for_drag_reduction",
    "drag_reduction_at_equilibrium",
]


# --------------------------------------------------------------------------- §6.1.3: drag, Eqs 6.3-6.5


def aero_drag(
    weight_n: float, c_dc: float, s_f_m2: float, a_e_m2: float, froude: float, p_c_pa: float, length_m: float,
    *, rho: float | None = None, g: float | None = None,
) -> float:  # fmt: skip
    """Aerodynamic profile drag, Eqs 6.4-6.5: ``D_aero = W C_DC (S_F / A_e) K``, ``K = (rho g/2) Fr^2 / (P_c/L)``.

    SI units (N, m^2, Pa, m); ``rho`` and ``g`` default to ``data/constants.csv``
    (not stated in the thesis). ``K`` is dimensionless: with ``Fr = V / sqrt(g L)`` it is
    ``rho V^2 / (2 P_c)``, the dynamic pressure over the cushion pressure.
    """
    rho = constants.get("rho_air_kg_m3") if rho is None else rho
    g = constants.get("g_m_s2") if g is None else g
    vals = {"weight_n": weight_n, "c_dc": c_dc, "s_f_m2": s_f_m2, "a_e_m2": a_e_m2, "froude": froude,
            "p_c_pa": p_c_pa, "length_m": length_m, "rho": rho, "g": g}  # fmt: skip
    bad = [k for k, x in vals.items() if not (np.isfinite(x) and x > 0)]
    if bad:
        raise ValueError(f"Eqs 6.4-6.5 need positive finite inputs; bad: {', '.join(f'{k}={vals[k]!r}' for k in bad)}")
    k = 0.5 * rho * g * froude**2 / (p_c_pa / length_m)
    return weight_n * c_dc * (s_f_m2 / a_e_m2) * k


def pc_ratio_for_drag_reduction(reduction_pct: float) -> float:
    """``P_c(on) / P_c(off)`` that gives ``reduction_pct`` of D_aero at fixed W and Fr: ``1 / (1 - r)``.

    Reading (a) of Eqs 6.4-6.5: the weight held fixed and ``P_c`` free, so ``D_aero`` is
    proportional to ``1 / P_c``. The page's reduction is the ``drag_reduction_pct`` input
    (22.4 %, §6.1.3).
    """
    r = reduction_pct
    if not (np.isfinite(r) and 0 <= r < 100):
        raise ValueError(f"reduction must be in [0, 100) %, got {r!r}")
    base = dict(c_dc=1.0, s_f_m2=1.0, a_e_m2=1.0, froude=1.0, length_m=1.0, weight_n=1.0)
    d_off = aero_drag(p_c_pa=1.0, **base)
    # D_aero(P_c) = d_off / P_c: solve d_off / x = (1 - r) d_off
    return float(d_off / ((1 - r / 100.0) * d_off))


def drag_reduction_at_equilibrium(pc_ratio: float) -> float:
    """D_aero reduction (%) when ``P_c`` changes by ``pc_ratio`` with the weight carried: ``W = P_c A_e``.

    Reading (b): in the steady state the cushion carries the craft (§5.1.4), so ``W`` and
    ``P_c`` change together and ``D_aero = C_DC S_F rho V^2 / 2`` at constant Fr, whatever
    ``P_c`` is: the reduction is zero. The page's ratio is that of reading (a),
    :func:`pc_ratio_for_drag_reduction`.
    """
    ratio = pc_ratio
    a_e, length, fr = constants.get("cushion_area_m2"), constants.get("cushion_length_m"), 1.0
    p_off = 1000.0
    d = [aero_drag(p * a_e, 1.0, 1.0, a_e, fr, p, length) for p in (p_off, ratio * p_off)]
    return float(100.0 * (1.0 - d[1] / d[0]))


LEDGER.register("ch6.eq6_5.pc_ratio", lambda inputs: pc_ratio_for_drag_reduction(inputs.drag_reduction_pct))
LEDGER.register(
    "ch6.eq6_4.drag_reduction",
    lambda inputs: drag_reduction_at_equilibrium(pc_ratio_for_drag_reduction(inputs.drag_reduction_pct)),
)
