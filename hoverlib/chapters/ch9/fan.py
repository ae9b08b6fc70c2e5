"""Chapter 9, §9.2.1: the fan as control input (Fig 9.6 rebuilt from Table 5.1) and the blade-section test.

Cushion pressure against blade angle at a fixed nominal height and at a fixed hover gap
(:func:`fan_curves`), the asymmetry of the fan's pressure authority about the operating
point (:func:`fan_authority`, ledger rows ``ch9.s9_2_1.asymmetry.*``), what moving the
operating point would buy (:func:`operating_point_move`) and the Reynolds number of the
wind-tunnel test (:func:`reynolds_number`, ledger row ``ch9.s9_2_1.reynolds``).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from hoverlib.chapters.ch9.common import LEDGER, Inputs
from hoverlib.craft import static
from hoverlib.thesis import constants, data

__all__ = [
    "fan_law_ratios",
    "FanCurves",
    "fan_curves",
    "fan_authority",
    "fan_authority_by_height",
    "operating_point_move",
    "reynolds_number",
]


@dataclass(frozen=True)
class FanCurves:
    """Fig 9.6 rebuilt from Table 5.1: cushion pressure against blade angle at 5200 rpm.

    ``alpha_deg`` the Table 5.1 angles; ``at_height`` P_c (kPa) at the nominal
    height ``h_n_cm``; ``at_gap`` P_c (kPa) at the Eq 5.3 hover gap ``gap_cm``.
    """

    alpha_deg: np.ndarray
    at_height: np.ndarray
    at_gap: np.ndarray
    h_n_cm: float
    gap_cm: float

    def pc(self, alpha: object, which: str = "height") -> np.ndarray:
        """P_c (kPa) at blade angle(s) ``alpha`` by linear interpolation of ``which`` ("height" or "gap")."""
        y = {"height": self.at_height, "gap": self.at_gap}.get(which)
        if y is None:
            raise ValueError(f"which must be 'height' or 'gap', got {which!r}")
        a = np.asarray(alpha, dtype=float)
        if a.size == 0 or not np.all(np.isfinite(a)):
            raise ValueError(f"alpha must be finite blade angles (deg), got {alpha!r}")
        if np.any(a < self.alpha_deg[0]) or np.any(a > self.alpha_deg[-1]):
            raise ValueError(f"alpha outside Table 5.1 ({self.alpha_deg[0]:g}-{self.alpha_deg[-1]:g} deg)")
        return np.interp(a, self.alpha_deg, y)

    def plot(self, ax=None, alpha_op: float | None = None, delta: float | None = None):  # noqa: ANN001, ANN201
        """Draw both curves with the operating point and its +-delta window; returns the axes."""
        import matplotlib.pyplot as plt

        ax = plt.gca() if ax is None else ax
        ax.plot(self.alpha_deg, self.at_height, "o-", color="C0",
                label=f"fixed nominal height h_n = {self.h_n_cm:+g} cm")
        ax.plot(self.alpha_deg, self.at_gap, "s--", color="C1",
                label=f"fixed hover gap h = {self.gap_cm:g} cm (Eq 5.3)")
        if alpha_op is not None and delta is not None:
            for which, mk, col in (("height", "o", "C0"), ("gap", "s", "C1")):
                a = np.array([alpha_op - delta, alpha_op, alpha_op + delta])
                ax.plot(a, self.pc(a, which), mk, ms=9, mfc="none", mec=col)
            ax.axvspan(alpha_op - delta, alpha_op + delta, color="0.9", zorder=0)
            ax.axvline(alpha_op, color="0.4", lw=0.8)
        ax.axvspan(0, constants.get("blade_oscillation_threshold_deg"), color="C3", alpha=0.08, zorder=0)
        ax.text(0.3, ax.get_ylim()[1] * 0.95 if ax.get_ylim()[1] > 0 else 1, "blade oscillation\n(< 5°, §9.2.1)",
                fontsize=7, va="top", color="C3")
        ax.set(xlabel="blade angle α (deg)", ylabel="cushion pressure P_c (kPa)",
               title="P_c against blade angle at 5200 rpm (Table 5.1)")
        ax.legend(fontsize=8, loc="lower right")
        return ax


def _pc_at_gap(gaps: pd.DataFrame, alpha: int, gap_cm: float) -> float:
    """P_c at the Eq 5.3 gap ``gap_cm`` for blade angle ``alpha``: the highest bracketing pair of heights.

    The gaps of Table 5.1 are not monotone in h_n at the lowest heights, so the
    interpolation uses the first pair of adjacent heights, scanning down from
    the top, whose gaps bracket ``gap_cm`` (as :meth:`hoverlib.craft.static.PcMap.height_for`).
    """
    g = gaps[gaps.alpha_deg == alpha].sort_values("h_n_cm", ascending=False)
    h, p = g["h_cm"].to_numpy(), g["P_c_kPa"].to_numpy()
    for i in range(len(h) - 1):
        lo, hi = sorted((h[i], h[i + 1]))
        if lo <= gap_cm <= hi and hi > lo:
            return float(np.interp(gap_cm, [h[i + 1], h[i]] if h[i + 1] < h[i] else [h[i], h[i + 1]],
                                   [p[i + 1], p[i]] if h[i + 1] < h[i] else [p[i], p[i + 1]]))
    raise ValueError(f"no pair of heights in Table 5.1 brackets the gap {gap_cm:g} cm at alpha = {alpha} deg")


@functools.cache
def fan_curves(inputs: Inputs) -> FanCurves:
    """Both Fig 9.6 curves at the page's ``fan_h_n_cm`` and ``fan_gap_cm`` (Table 5.1)."""
    t = _table_5_1()
    pc_map = static.PcMap(t)
    alphas = pc_map.alpha
    h_n = inputs.fan_h_n_cm
    gap = inputs.fan_gap_cm
    at_h = pc_map(alphas, np.full_like(alphas, h_n))
    at_g = np.array([_pc_at_gap(_gaps_eq5_1(), int(a), gap) for a in alphas])
    return FanCurves(alphas, at_h, at_g, h_n, gap)


@functools.cache  # printed data: depends on no input
def _table_5_1() -> pd.DataFrame:
    return data.load_table_5_1(with_decimals=True)


@functools.cache  # printed data at the thesis's coefficients and cushion (Chapter 5's defaults)
def _gaps_eq5_1() -> pd.DataFrame:
    """Eq 5.3 hover gaps of Table 5.1 with the flow rate of Eq 5.1 at the printed pressures.

    The printed Q of the cell h_n = +5, alpha = 20 is a misprint (0.185 for
    about 0.48 m^3/s, errata of Chapter 5); the gap from it would put a false
    dip into the fixed-gap curve, so every cell uses Eq 5.1's Q (the others
    agree with their printed Q within rounding, as the Chapter 5 page shows):
    :func:`hoverlib.craft.static.consistent_hover_gaps` at the thesis's C_D, C_DO,
    air density and cushion perimeter.
    """
    perimeter = static.cushion_perimeter(constants.get("cushion_length_m"), constants.get("cushion_width_m"))
    return static.consistent_hover_gaps(_table_5_1(), perimeter)


def fan_authority(
    inputs: Inputs, which: str = "height", alpha_op: float | None = None, delta: float | None = None
) -> dict:
    """Pressure authority either side of the operating point on curve ``which``.

    Returns the slopes (kPa/deg) over ``[alpha_op - delta, alpha_op]`` and
    ``[alpha_op, alpha_op + delta]``, the pressure changes ``dP_down`` and
    ``dP_up`` for ``-delta`` and ``+delta``, and their ratio ``dP_down/dP_up``
    (above 1: more capability to decrease than to increase the pressure, the
    thesis's claim).

    Raises
    ------
    ValueError
        For an unknown curve ``which``, a non-finite ``alpha_op``, a ``delta`` that
        is not positive and finite, or a window outside Table 5.1's 0-20 deg.
    """
    a0 = inputs.fan_alpha_op_deg if alpha_op is None else float(alpha_op)
    d = inputs.fan_delta_alpha_deg if delta is None else float(delta)
    if not math.isfinite(a0):
        raise ValueError(f"alpha_op must be a finite blade angle (deg), got {alpha_op!r}")
    if not (math.isfinite(d) and d > 0):
        raise ValueError(f"delta must be a positive, finite blade-angle step (deg), got {delta!r}")
    c = fan_curves(inputs)
    p_lo, p0, p_hi = c.pc([a0 - d, a0, a0 + d], which)
    return {
        "curve": which, "alpha_op_deg": a0, "delta_deg": d, "P_c at alpha_op (kPa)": p0,
        "slope below (kPa/deg)": (p0 - p_lo) / d, "slope above (kPa/deg)": (p_hi - p0) / d,
        "dP_down (kPa)": p0 - p_lo, "dP_up (kPa)": p_hi - p0, "dP_down / dP_up": (p0 - p_lo) / (p_hi - p0),
    }


@LEDGER.rebuilds("ch9.s9_2_1.asymmetry.height")
def _asym_height(inputs: Inputs) -> float:
    """dP_down/dP_up for +-delta about the operating point, fixed nominal height."""
    return float(fan_authority(inputs, "height")["dP_down / dP_up"])


@LEDGER.rebuilds("ch9.s9_2_1.asymmetry.gap")
def _asym_gap(inputs: Inputs) -> float:
    """dP_down/dP_up for +-delta about the operating point, fixed hover gap."""
    return float(fan_authority(inputs, "gap")["dP_down / dP_up"])


@functools.cache
def fan_authority_by_height(inputs: Inputs) -> pd.DataFrame:
    """The asymmetry at every nominal height of Table 5.1 (fixed-height curves), for robustness."""
    t = _table_5_1()
    pc_map = static.PcMap(t)
    a0, d = inputs.fan_alpha_op_deg, inputs.fan_delta_alpha_deg
    rows = []
    for h in pc_map.h_n[::-1]:
        p_lo, p0, p_hi = pc_map([a0 - d, a0, a0 + d], [h, h, h])
        rows.append({"h_n (cm)": int(h), "P_c (kPa)": p0, "dP_down (kPa)": p0 - p_lo, "dP_up (kPa)": p_hi - p0,
                     "dP_down / dP_up": (p0 - p_lo) / (p_hi - p0) if p_hi != p0 else math.inf})
    return pd.DataFrame(rows).set_index("h_n (cm)")


@functools.cache
def operating_point_move(inputs: Inputs, which: str = "height") -> pd.DataFrame:
    """What moving the operating point would buy: symmetric authority ``min(dP_down, dP_up)`` against alpha_op.

    At each candidate operating point the fan speed is raised so that the
    cushion pressure stays at its value at the present operating point
    (the thesis's "maintaining the same cushion pressure threshold level"),
    with the fan law ``P ∝ N^2`` at fixed blade angle (an assumption: the
    thesis's speed-varied characteristic, Fig 9.4, is not printed); the
    authority scales by the same ``(N'/N)^2``. Rows whose window reaches below
    the blade-oscillation angle (5°) or whose speed exceeds the 7000 rpm design
    speed are flagged.
    """
    a_now, d = inputs.fan_alpha_op_deg, inputs.fan_delta_alpha_deg
    c = fan_curves(inputs)
    p_now = float(c.pc(a_now, which))
    n0 = constants.get("fan_speed_rpm")
    rows = []
    for a0 in np.arange(d, 20.0 - d + 1e-9, 0.5):
        p_lo, p0, p_hi = c.pc([a0 - d, a0, a0 + d], which)
        ratio = p_now / p0  # (N'/N)^2
        rows.append({
            "alpha_op (deg)": a0, "fan speed for the same P_c (rpm)": n0 * math.sqrt(ratio),
            "dP_down (kPa)": ratio * (p0 - p_lo), "dP_up (kPa)": ratio * (p_hi - p0),
            "symmetric authority (kPa)": ratio * min(p0 - p_lo, p_hi - p0),
            "window clear of oscillation": a0 - d >= constants.get("blade_oscillation_threshold_deg"),
            "within design speed": n0 * math.sqrt(ratio) <= constants.get("fan_top_speed_rpm"),
        })
    return pd.DataFrame(rows).set_index("alpha_op (deg)")


@LEDGER.rebuilds("ch9.s9_2_1.reynolds")
def reynolds_number(inputs: Inputs) -> float:
    """Blade-section Reynolds number ``V c / nu`` at the §9.2.1 wind-tunnel speed and chord (``nu_air_m2_s``)."""
    return constants.get("wind_tunnel_speed_m_s") * constants.get("blade_chord_m") / inputs.nu_air_m2_s


def fan_law_ratios() -> dict[str, float]:
    """§9.2.1's 5200 against 7000 rpm "much less than planned" by the fan laws: ``Q ~ N``, ``P ~ N^2``."""
    r = constants.get("fan_speed_rpm") / constants.get("fan_top_speed_rpm")
    return {"flow": r, "pressure": r**2}


LEDGER.register("ch9.s9_2_1.flow_ratio", lambda inputs: fan_law_ratios()["flow"])
LEDGER.register("ch9.s9_2_1.pressure_ratio", lambda inputs: fan_law_ratios()["pressure"])
