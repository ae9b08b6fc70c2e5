"""The Appendix C page (heave motion): the wave factors of C17/C20 and the static heave stiffness check.

The symbolic derivation itself is :func:`hoverlib.craft.compressible_heave.derive` (no
ledger numbers: Appendix C prints none); its misprints are errata entries.

Static heave stiffness (cross-check of the heave natural frequency): the slope
of lift against nominal height in Table 5.1 (the heave characteristic of Fig
5.8a), least squares over the twelve heights at the blade angle
``static_blade_angle_deg`` (default 12 deg, the mean over the 10 ft waves,
§6.1.2; the lift is interpolated linearly between the printed 10 and 15 deg),
with the craft mass ``craft_mass_kg`` (69.4 kg, §4.1.1): ``omega = (k/m)^1/2``. The blade
angle and the mass are the page's inputs (the fields of :class:`Inputs`), which the
functions that depend on them take as their first argument.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import pandas as pd

from hoverlib.craft import compressible_heave as chv
from hoverlib.craft import static_stiffness as static_stiffness_fit
from hoverlib.craft.heave.waves import FT_M
from hoverlib.ledger import Chapter
from hoverlib.ledger.claims import Claim
from hoverlib.thesis import constants, data, models
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = ["Inputs", "LEDGER", "compare", "wave_factor_table", "lift_at", "static_stiffness", "static_wn",
           "static_table", "local_static_wn", "stiffness_table", "locked_cushion_lag",
           "CLAIMS", "KEY_ROWS"]  # fmt: skip


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Appendix C page's inputs (``data/parameters.csv``, notebook ``appC_heave_motion``)."""

    NOTEBOOK: ClassVar[str] = "appC_heave_motion"
    static_blade_angle_deg: float
    craft_mass_kg: float


LEDGER = Chapter("appC", Inputs)
compare = LEDGER.compare


def wave_factor_table() -> pd.DataFrame:
    """``C_hw1 / L_p`` and ``C_hw2 / A`` (C17, C20) for the 10 ft and 3.3 ft wave trains (1 for long waves)."""
    length, width = constants.get("cushion_length_m"), constants.get("cushion_width_m")
    rows = {}
    for name in ("wave_length_long_ft", "wave_length_short_ft"):
        lam = constants.get(name) * FT_M
        c1, c2 = chv.wave_factors(length, width, lam)
        rows[f"λ = {constants.get(name):g} ft"] = {
            "λ (m)": lam,
            "C_hw1 (m)": c1,
            "C_hw1 / perimeter": c1 / (2 * (length + width)),
            "C_hw2 (m²)": c2,
            "C_hw2 / (L B_c)": c2 / (length * width),
        }
    return pd.DataFrame(rows).T


def _factor(name: str, which: int) -> float:
    length, width = constants.get("cushion_length_m"), constants.get("cushion_width_m")
    c = chv.wave_factors(length, width, constants.get(name) * FT_M)
    return c[0] / (2 * (length + width)) if which == 1 else c[1] / (length * width)


LEDGER.register("appC.C_hw1_ratio.10ft", lambda inputs: _factor("wave_length_long_ft", 1))
LEDGER.register("appC.C_hw2_ratio.10ft", lambda inputs: _factor("wave_length_long_ft", 2))
LEDGER.register("appC.C_hw1_ratio.3_3ft", lambda inputs: _factor("wave_length_short_ft", 1))
LEDGER.register("appC.C_hw2_ratio.3_3ft", lambda inputs: _factor("wave_length_short_ft", 2))


def lift_at(alpha_deg: float) -> pd.DataFrame:
    """Lift (kN) of Table 5.1 against ``h_n`` at ``alpha_deg``, interpolated linearly between printed angles."""
    if not (0 <= alpha_deg <= 20) or not math.isfinite(alpha_deg):
        raise ValueError(f"alpha_deg must lie in [0, 20], got {alpha_deg!r}")
    d = static_stiffness_fit.at_blade_angle(data.load_table_5_1(), alpha_deg)
    return pd.DataFrame({"h_n_cm": d.index.to_numpy(), "L_kN": d["L_kN"].to_numpy()})


def _stiffness(inputs: Inputs, alpha_deg: float) -> static_stiffness_fit.HeaveStiffness:
    """Minus the least-squares slope of lift on ``h_n`` at ``alpha_deg`` over every printed height, with the mass.

    Over every printed height (Chapter 5's :func:`hoverlib.chapters.ch5.heave_stiffness`
    fits only the heights about the hover point, and so reads a stiffer craft).
    """
    t = data.load_table_5_1()
    heights = (float(t["h_n_cm"].min()), float(t["h_n_cm"].max()))
    return static_stiffness_fit.heave_stiffness(t, alpha_deg, inputs.craft_mass_kg, heights)


@functools.cache
def static_stiffness(inputs: Inputs) -> tuple[float, float]:
    """``(k, standard error)`` (N/m) at ``static_blade_angle_deg``, over every printed height (:func:`_stiffness`)."""
    k = _stiffness(inputs, inputs.static_blade_angle_deg)
    return k.stiffness_n_m, k.stderr_n_m


def static_wn(inputs: Inputs) -> tuple[float, float]:
    """``(omega, standard error)`` (rad/s) of ``(k/m)^1/2`` with the mass ``craft_mass_kg``."""
    k = _stiffness(inputs, inputs.static_blade_angle_deg)
    return k.natural_frequency, k.frequency_stderr


def static_table(inputs: Inputs) -> pd.DataFrame:
    """Static stiffness over every printed height and its natural frequency, at every printed blade angle."""
    rows = {}
    for a in sorted(data.load_table_5_1()["alpha_deg"].unique()):
        k = _stiffness(inputs, a)
        rows[f"α = {a}°"] = {
            "k (kN/m)": k.stiffness_n_m / 1e3,
            "± (kN/m)": k.stderr_n_m / 1e3,
            "ω = (k/m)^½ (rad/s)": k.natural_frequency,
        }
    return pd.DataFrame(rows).T


def local_static_wn(inputs: Inputs) -> pd.DataFrame:
    """Local ``(k/m)^1/2`` (rad/s) at every printed blade angle (columns) and height ``h_n`` (rows).

    ``k = -dL/dh`` from Table 5.1's lift by central differences in ``h_n`` (one-sided at
    the ends, :func:`numpy.gradient`), with the mass ``craft_mass_kg``; ``nan`` where the lift
    does not fall with height (``k <= 0``), which a frequency cannot describe.
    """
    t = data.load_table_5_1()
    piv = t.pivot(index="h_n_cm", columns="alpha_deg", values="L_kN").sort_index()
    h = piv.index.to_numpy(dtype=float) / 100
    m = inputs.craft_mass_kg
    out = {}
    for a in piv.columns:
        k = -np.gradient(1e3 * piv[a].to_numpy(dtype=float), h)
        out[f"α = {a}°"] = np.where(k > 0, np.sqrt(np.where(k > 0, k, 1.0) / m), np.nan)
    return pd.DataFrame(out, index=pd.Index(piv.index, name="h_n (cm)"))


LEDGER.register("appC.static_stiffness", lambda inputs: static_stiffness(inputs)[0])
LEDGER.register("appC.static_wn", lambda inputs: static_wn(inputs)[0])


def _pair_7_10() -> np.ndarray:
    """The complex pair of Eq 7.10, ``s^2 + 9.6 s + 576``: its characteristic equation over the real pole."""
    pair, rem = np.polydiv(models.C_7_10, [1.0, 1000.0])
    if np.max(np.abs(rem)) > 1e-6:
        raise ValueError("Eq 7.10 has no factor s + 1000")
    return pair


def stiffness_table(inputs: Inputs) -> pd.DataFrame:
    """Heave stiffness ``k = m omega_n^2`` (kN/m) and ``omega_n`` (rad/s): Table 5.1's against the identified pairs.

    Rows: the static stiffness at ``static_blade_angle_deg`` (:func:`static_stiffness`),
    the pair of Eq 7.10 (``s^2 + 9.6 s + 576``) and Eq 7.11 (``s^2 + 10.92 s + 676``),
    each with the mass ``craft_mass_kg``. Columns ``k (kN/m)``, ``omega_n (rad/s)`` and
    ``k / static``.
    """
    m = inputs.craft_mass_kg
    k_static = static_stiffness(inputs)[0]
    rows = {
        f"static, Table 5.1 at {inputs.static_blade_angle_deg:g}°": k_static,
        "Eq 7.10's pair (9.6, 576)": m * float(_pair_7_10()[2]),
        "Eq 7.11 (10.92, 676)": m * float(models.C_7_11[2]),
    }
    out = pd.DataFrame({"k (kN/m)": {k: v / 1e3 for k, v in rows.items()}})
    out["omega_n (rad/s)"] = np.sqrt(1e3 * out["k (kN/m)"] / m)
    out["k / static"] = out["k (kN/m)"] / (k_static / 1e3)
    return out


def locked_cushion_lag(real_poles: tuple[float, ...] = (200.0, 1000.0)) -> pd.DataFrame:
    """The cushion's own lag with the craft held: ``Delta P_c / Delta alpha = q_alpha C_B / (s - C_B R)`` (F.1 terms).

    The pole ``C_B R`` of the locked cushion (:func:`hoverlib.craft.compressible_heave.blade_angle_channel`)
    is minus the ``s^2`` coefficient of the monic characteristic equation, ``p + 9.6``
    for Eq 7.10's ``(s + p)(s^2 + 9.6 s + 576)``. For each real pole ``p`` (default: the
    thesis's 1000 rad/s and 200 rad/s, the slowest the 10 ft-wave records fit about as well):
    ``-C_B R`` (rad/s) and the time constant ``1/(-C_B R)`` (ms).

    Raises
    ------
    ValueError
        for a real pole that is not positive and finite.
    """
    a = float(_pair_7_10()[1])
    rows = {}
    for p in real_poles:
        if not (math.isfinite(p) and p > 0):
            raise ValueError(f"a real pole p of (s + p) must be positive and finite, got {p!r}")
        rows[f"p = {p:g} rad/s"] = {"-C_B R (rad/s)": p + a, "time constant (ms)": 1e3 / (p + a)}
    return pd.DataFrame(rows).T


#: The claims of Appendix C, with the rows or the errata entry that judge each.
CLAIMS: tuple[Claim, ...] = (
    Claim(
        "C1-C26: the heave transfer function Delta h/Delta h_w follows from the cushion's mass balance with a "
        "Bernoulli inflow, an orifice leakage and adiabatic compression",
        verdict="misprint",
        errata="errata-appC-misprints",
        why="repeated step by step with sympy, the chain reaches the right structure; C13, C15-C18, C21, C23-C25 "
        "and C26's s^2 term (printed squared) are misprinted",
    ),
    Claim(
        "Notation, C14: L is the cushion length",
        verdict="ambiguous",
        errata="errata-appC-perimeter",
        why="the leakage gap runs round the skirt, and the static gain is 1 in the long-wave limit only if L is the "
        "perimeter",
    ),
    Claim(
        "C26 is very similar to that given in ref. (26), the model Appendix F modifies",
        verdict="rebuilt only",
        section="appc-c26-f1",
        why="the derived C26 is Eq F.1 exactly in the long-wave limit (sympy: the difference is 0)",
    ),
    Claim(
        "C15-C20: the waves enter through C_hw1 (leakage gap) and C_hw2 (cushion volume); F.1 and Eq 7.9 take "
        "their long-wave limits",
        rows=("appC.C_hw1_ratio.10ft", "appC.C_hw2_ratio.10ft", "appC.C_hw1_ratio.3_3ft", "appC.C_hw2_ratio.3_3ft"),
        section="appc-wave-factors",
        why="the 1.435 m cushion spans half a 10 ft wave: the factors are 0.48 and 0.67 of their limits there, and "
        "negative over the 3.3 ft waves",
    ),
)

#: The rows a reader should remember: the wave factors over the arm's waves, the static stiffness.
KEY_ROWS: tuple[str, ...] = (
    "appC.C_hw1_ratio.10ft",
    "appC.C_hw2_ratio.10ft",
    "appC.C_hw1_ratio.3_3ft",
    "appC.C_hw2_ratio.3_3ft",
    "appC.static_stiffness",
    "appC.static_wn",
)
