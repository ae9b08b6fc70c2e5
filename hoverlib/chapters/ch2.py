"""The Chapter 2 page (control philosophy): the rigid-skirt gain of §2.4, the Froude-scaling claim of §2.3.1.

Also the chapter's block diagrams as python-control interconnections of the
identified blocks (:func:`inner_loop`, :func:`craft_cushion`, :func:`system`):
Eqs 7.1-7.3 normalised to unit static gain (as the thesis's traces are), with
the static gains read from Table 5.1 (``dP_L/dalpha``, ``dP_c/dalpha`` at the
heights whose cushion pressure lies in Table A's range), ``G_ch`` the §2.4
rigid-skirt gain (or, ``flexible=True``, times the second-order skirt dynamics of
§7.1.6), ``G_hc`` the cushion pressure per wave height of the compressible model
(Eq 7.9 with Eq 7.10, ``P_c = (m/A_e) h''``). The loop gains are parameters:
the thesis prints none.

The page's claims and key results are :data:`CLAIMS` and :data:`KEY_ROWS`; the
§2.3.1 compressibility error is also evaluated in the arm's field
(:func:`compressibility_factors`, :mod:`hoverlib.craft.scaling`).

Every input a reader may change (the loop gains ``inner_loop_gain`` and
``acceleration_gain``, the cushion area ``effective_area_m2``: the parameters of
``ch02_control_philosophy`` in ``data/parameters.csv``) is a field of
:class:`Inputs`, which the functions that depend on it take as their first argument.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import ClassVar

import control
import numpy as np
import pandas as pd

from hoverlib.craft import compressible_heave as chv
from hoverlib.craft import control_system as cs
from hoverlib.craft import scaling, static
from hoverlib.craft import surrogate as S
from hoverlib.ledger import Chapter
from hoverlib.ledger.claims import Claim
from hoverlib.thesis import constants, data, models
from hoverlib.thesis.parameters import Inputs as PageInputs

__all__ = [
    "Inputs",
    "LEDGER",
    "compare",
    "CLAIMS",
    "KEY_ROWS",
    "AREAS",
    "MASSES",
    "G_CH_IDS",
    "areas",
    "rigid_skirt_table",
    "static_gains",
    "arm_field",
    "compressibility_factors",
    "blocks",
    "block_table",
    "inner_loop",
    "inner_loop_table",
    "craft_cushion",
    "heave_mode",
    "system",
    "sensitivity",
    "equivalent_pressure_gain",
    "blade_angle_characteristics",
    "skirt_sketch",
    "point_mass_sketch",
]


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Chapter 2 page's inputs (``data/parameters.csv``, notebook ``ch02_control_philosophy``)."""

    NOTEBOOK: ClassVar[str] = "ch02_control_philosophy"
    inner_loop_gain: float
    acceleration_gain: float
    effective_area_m2: float


LEDGER = Chapter("ch2", Inputs)
compare = LEDGER.compare

#: The two readings of A_e the thesis allows: the measured cushion area (§4.1.2, the
#: ``effective_area_m2`` input) and the lift/pressure slope of Table 5.1 (§5.1.4, rebuilt in Chapter 5).
AREAS = ("measured 1.039 m²", "lift slope (Table 5.1)")

#: The two readings of ``M_H + M_S`` (§2.4): ``M_S`` is not printed, so the sum is at most the
#: 69.4 kg total (which also holds the mounting tube and fan hub) and at least the 28.8 kg bare hull.
MASSES = {
    "total": ("total 69.4 kg (M_S = 40.6 kg incl. tube, hub)", "mass_total_kg"),
    "hull": ("bare hull 28.8 kg (M_S = 0, upper bound)", "mass_hull_kg"),
}

#: The rigid-skirt rows: ``id: (mass reading of MASSES, area reading of AREAS)``.
G_CH_IDS = {
    "ch2.G_ch.rigid.total.measured_area": ("total", AREAS[0]),
    "ch2.G_ch.rigid.total.lift_slope_area": ("total", AREAS[1]),
    "ch2.G_ch.rigid.hull.measured_area": ("hull", AREAS[0]),
    "ch2.G_ch.rigid.hull.lift_slope_area": ("hull", AREAS[1]),
}


def areas(inputs: Inputs) -> dict[str, float]:
    """``A_e`` (m^2) under each reading of :data:`AREAS`: the ``effective_area_m2`` input and the Table 5.1 slope."""
    return {AREAS[0]: inputs.effective_area_m2, AREAS[1]: static.pooled_effective_area().area_m2}


def rigid_skirt_table(inputs: Inputs) -> pd.DataFrame:
    """``G_ch = A_e/(M_H + M_S)`` (m²/kg) for each reading of ``A_e`` (:func:`areas`) and of ``M_H + M_S`` (§2.4)."""
    a = areas(inputs)
    return pd.DataFrame(
        {label: {ak: cs.rigid_skirt_gain(av, constants.get(mass)) for ak, av in a.items()}
         for label, mass in MASSES.values()}  # fmt: skip
    ).T


for _rid, (_m, _a) in G_CH_IDS.items():
    LEDGER.register(
        _rid, lambda inputs, m=_m, a=_a: cs.rigid_skirt_gain(areas(inputs)[a], constants.get(MASSES[m][1]))
    )
LEDGER.register("ch2.froude.C_B_error_exponent", lambda inputs: float(chv.froude_exponents()["error"]))
LEDGER.register("ch2.froude.C_B_required_exponent", lambda inputs: float(chv.froude_exponents()["required"]))


def arm_field(inputs: Inputs) -> float:
    """The field the model hovers in (g): the hover balance at the 2.0 kPa operating pressure of §4.4.2.

    ``P_c A_e / (m g)`` with ``A_e`` the ``effective_area_m2`` input and the 69.4 kg
    total mass (:func:`hoverlib.craft.scaling.hover_field`); the arm's radius and
    speed are not printed, so this is the field the thesis's own numbers imply
    (about 3 g), as Chapter 9 takes it.
    """
    return scaling.hover_field(constants.get("simulator_mean_pressure_kPa"), inputs.effective_area_m2,
                               constants.get("mass_total_kg"), constants.get("g_m_s2"))  # fmt: skip


@LEDGER.rebuilds("ch2.froude.C_B_error_factor")
def compressibility_error_in_field(inputs: Inputs) -> float:
    """The model's ``C_B`` over its Froude-scaled value in the arm's field (:func:`arm_field`), ``P_A`` unscaled."""
    return scaling.adiabatic_stiffness_error(constants.get("model_scale"), arm_field(inputs))


def compressibility_factors(inputs: Inputs) -> pd.DataFrame:
    """§2.3.1 at the 0.19 scale: the model's ``C_B`` over the correctly scaled one, by the field the model is in.

    Rows: earth gravity (the dimensional analysis of :func:`~hoverlib.craft.compressible_heave.froude_exponents`),
    the hover-balance field of :func:`arm_field`, and the field ``l_f/l_m`` g at which ``C_B`` scales correctly.
    """
    k = constants.get("model_scale")
    fields = {"earth gravity": 1.0, "the arm's field (hover balance at 2.0 kPa)": arm_field(inputs),
              "a field of l_f/l_m g": 1.0 / k}  # fmt: skip
    return pd.DataFrame(
        {"field (g)": list(fields.values()),
         "model C_B / scaled C_B": [scaling.adiabatic_stiffness_error(k, g) for g in fields.values()]},
        index=pd.Index(list(fields), name="the model hovers in"),
    )  # fmt: skip


@functools.cache  # printed data: depends on no parameter
def static_gains() -> dict[str, float]:
    """Median Table 5.1 slopes ``dP_L/dalpha`` and ``dP_c/dalpha`` (kPa/deg) over the heights in Table A's range."""
    t = data.load_table_5_1()
    rows = []
    for _, g in t.groupby("h_n_cm"):
        if 1.27 <= g["P_c_kPa"].mean() <= 2.55:
            rows.append(
                (np.polyfit(g["alpha_deg"], g["P_L_kPa"], 1)[0], np.polyfit(g["alpha_deg"], g["P_c_kPa"], 1)[0])
            )
    a = np.array(rows)
    return {"dP_L/dalpha": float(np.median(a[:, 0])), "dP_c/dalpha": float(np.median(a[:, 1]))}


LEDGER.register("ch2.s2_2.dPc_dalpha", lambda inputs: static_gains()["dP_c/dalpha"])


def blocks(inputs: Inputs, flexible: bool = False) -> dict[str, control.TransferFunction]:
    """The identified blocks with physical static gains (deg, kPa, m/s^2, m); see the module docstring.

    ``A_e`` is the ``effective_area_m2`` input; the mass the 69.4 kg total (§4.1.1).
    """
    k = static_gains()
    area, mass = inputs.effective_area_m2, constants.get("mass_total_kg")
    g_ch = control.tf([1e3 * cs.rigid_skirt_gain(area, mass)], [1.0])  # (m/s^2) per kPa
    if flexible:
        g_ch = g_ch * models.G_ch(constants.get("craft_cushion_wn_rad_s"), constants.get("craft_cushion_zeta"))
    h = control.tf(*[np.asarray(v, dtype=float) for v in (models.C_7_10[-2:], models.C_7_10)])
    g_hc = control.tf([1e-3 * mass / area, 0.0, 0.0], [1.0]) * h  # kPa per m of wave: (m/A_e) s^2 h/h_w
    return {
        "G_alpha": S.normalised(models.G_alpha()),
        "G_alphaL": S.normalised(models.G_alphaL()) * k["dP_L/dalpha"],
        "G_LC": S.normalised(models.G_LC()) * (k["dP_c/dalpha"] / k["dP_L/dalpha"]),
        "G_ch": g_ch,
        "G_hc": control.minreal(g_hc, verbose=False),
    }


def _poles(sys, n: int | None = None) -> str:
    """The poles, one of each complex pair, nearest the imaginary axis first (the first ``n``)."""
    p = np.sort_complex(control.poles(sys))[::-1]
    p = p[p.imag >= -1e-9][:n]
    return ", ".join(f"{v.real:.1f}" if abs(v.imag) < 1e-9 else f"{v.real:.1f} ± {abs(v.imag):.1f}j" for v in p)


def block_table(inputs: Inputs) -> pd.DataFrame:
    """Each block of :func:`blocks`: its static gain and poles (one of each pair), nearest the imaginary axis first."""
    rows = {}
    for name, blk in blocks(inputs).items():
        rows[name] = {"static gain": f"{float(np.real(control.dcgain(blk))):.4g}",
                      "poles (rad/s)": _poles(blk) if len(control.poles(blk)) else "none (a gain)"}  # fmt: skip
    out = pd.DataFrame(rows).T
    out.index.name = "block"
    return out


def inner_loop_table(inputs: Inputs) -> pd.DataFrame:
    """The inner loop open (``k_p`` = 0) and closed (the ``inner_loop_gain`` input): static gains, slowest poles.

    The static gains are per unit servo command ``d``; the poles are the three
    nearest the imaginary axis (one of each complex pair).
    """
    rows = {}
    for label, k_p in (("open (k_p = 0)", 0.0), (f"closed (k_p = {inputs.inner_loop_gain:g} deg/kPa)", None)):
        sys = inner_loop(inputs, k_p)
        g = np.real(control.dcgain(sys)).ravel()
        rows[label] = {"alpha per command": f"{g[0]:.3f}", "P_L (kPa per command)": f"{g[1]:.3f}",
                       "P_c (kPa per command)": f"{g[2]:.3f}", "slowest poles (rad/s)": _poles(sys, 3)}  # fmt: skip
    out = pd.DataFrame(rows).T
    out.index.name = "inner loop"
    return out


def inner_loop(inputs: Inputs, k_p: float | None = None):
    """Fig 2.3 closed with pressure gain ``k_p`` (deg/kPa; default the ``inner_loop_gain`` input)."""
    b = blocks(inputs)
    k_p = inputs.inner_loop_gain if k_p is None else k_p
    return cs.inner_loop(b["G_alpha"], b["G_alphaL"], b["G_LC"], k_p=k_p)


def craft_cushion(inputs: Inputs, flexible: bool = False):
    """Fig 2.5 with the rigid (default) or flexible skirt."""
    b = blocks(inputs, flexible)
    return cs.craft_cushion(b["G_ch"], b["G_hc"])


def heave_mode(inputs: Inputs) -> float:
    """The natural frequency (rad/s) of the heave mode: the complex pole pair of Fig 2.5's craft-cushion dynamics."""
    poles = control.poles(craft_cushion(inputs))
    return float(np.abs(poles[np.abs(poles.imag) > 0][0]))


def system(inputs: Inputs, k_p: float | None = None, k_a: float | None = None, flexible: bool = False):
    """Fig 2.6 with the inputs ``inner_loop_gain`` and ``acceleration_gain`` (or the given gains)."""
    b = blocks(inputs, flexible)
    k_p = inputs.inner_loop_gain if k_p is None else k_p
    k_a = inputs.acceleration_gain if k_a is None else k_a
    return cs.heave_control_system(b["G_alpha"], b["G_alphaL"], b["G_LC"], b["G_ch"], b["G_hc"], k_p=k_p, k_a=k_a)


def sensitivity(inputs: Inputs, w: np.ndarray) -> np.ndarray:
    """``|h''/h_w|`` with both loops closed over that of the craft-cushion dynamics alone, at ``w`` (rad/s).

    As Fig 2.6 is drawn the wave enters at the summing point of ``P_c``, so the
    ratio is the magnitude of the loops' sensitivity function ``1/(1 + L)``.
    """
    w = np.asarray(w, dtype=float)
    full, passive = system(inputs), craft_cushion(inputs)
    return np.abs(full(1j * w)[3, 1]) / np.abs(passive(1j * w)[1, 1])


def equivalent_pressure_gain(inputs: Inputs) -> float:
    """``k_p + k_a G_ch`` (deg/kPa): with the rigid-skirt gain, acceleration feedback is pressure feedback.

    ``h'' = G_ch P_c`` with ``G_ch`` a gain, so ``u = d - k_p P_c - k_a h''`` is
    ``d - (k_p + k_a G_ch) P_c``: Fig 2.6 with ``(k_p, k_a)`` is the inner loop
    alone with this gain (``tests/chapters/test_ch2.py`` checks the two
    interconnections agree). With the flexible skirt (``blocks(flexible=True)``) they differ.
    """
    g_ch = float(np.real(control.dcgain(blocks(inputs)["G_ch"])))
    return inputs.inner_loop_gain + inputs.acceleration_gain * g_ch


#: marker of each printed blade angle (deg) in :func:`blade_angle_characteristics` (greyscale-readable)
_ALPHA_MARKERS = {0: "o", 5: "s", 10: "D", 15: "^", 20: "v"}


def blade_angle_characteristics(ax=None):
    """Fig 2.2 from Table 5.1: cushion pressure against flow rate, one curve per blade angle; returns the axes.

    Each curve joins the twelve nominal heights (+7 to -4 cm) at one printed
    blade angle, so a change of ``alpha`` at a fixed height moves the operating
    point across the curves: §2.2's "shifting the P_c vs Q characteristics
    across according to the action of the blade angle". ``Q`` is Table 5.1's
    Eq 5.1 flow from ``P_L - P_c``, printed to 0.01 kPa.
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(7, 4.2))
    t = data.load_table_5_1()
    for a, g in t.groupby("alpha_deg"):
        g = g.sort_values("h_n_cm")
        ax.plot(g["Q_m3_s"], g["P_c_kPa"], _ALPHA_MARKERS[int(a)] + "-", color="black", lw=0.8, ms=5,
                mfc="white" if int(a) % 10 else "black", label=f"α = {int(a)}°")
    ax.set(xlabel="flow rate Q (m³/s)", ylabel="cushion pressure P_c (kPa)")
    ax.legend(fontsize=8, title="Table 5.1, blade angle", title_fontsize=8)
    return ax


def _dimension(ax, x: float, y0: float, y1: float, label: str) -> None:
    ax.annotate("", xy=(x, y1), xytext=(x, y0), arrowprops=dict(arrowstyle="<->", lw=0.8, color="black"))
    ax.text(x + 0.08, (y0 + y1) / 2, label, va="center", fontsize=10)


def skirt_sketch(ax=None):
    """Fig 2.1 redrawn from §2.1: the pressurised skirted cushion in steady state; returns the axes.

    The fan supplies ``Q_i`` to the cushion; ``Q_o`` escapes through the hover gap
    ``h`` between the skirt and the surface; the cushion pressure ``P_c`` over the
    cushion area ``A_e`` gives the force ``F``. A sketch of the text's elements,
    not a copy of the thesis's drawing (which survives only as its caption).
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import Arc, Rectangle

    if ax is None:
        _, ax = plt.subplots(figsize=(7, 3.75))
    ax.set_xlim(-0.3, 10.3)
    ax.set_ylim(-0.6, 5.4)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.plot([-0.3, 10.3], [0, 0], "k-", lw=1.2)
    ax.fill_between([-0.3, 10.3], -0.25, 0, hatch="////", facecolor="white", edgecolor="0.4", lw=0)
    ax.add_patch(Rectangle((1.5, 2.6), 7.0, 0.5, fc="white", ec="black", lw=1.2))  # hull
    ax.text(2.6, 2.85, "hull", ha="center", va="center", fontsize=9)
    for x0, sign in ((1.5, -1), (8.5, 1)):  # the flexible bag skirts
        ax.add_patch(Arc((x0, 1.65), 1.6, 1.9, theta1=90 if sign < 0 else -90, theta2=270 if sign < 0 else 90, lw=1.2))
        ax.plot([x0, x0 - sign * 0.05], [0.7, 0.45], "k-", lw=1.2)  # finger tip
    ax.add_patch(Rectangle((4.4, 3.1), 1.2, 1.2, fc="white", ec="black", lw=1.0))
    ax.text(5.0, 3.7, "fan", ha="center", va="center", fontsize=9)
    ax.annotate("", xy=(5.0, 1.9), xytext=(5.0, 3.1), arrowprops=dict(arrowstyle="-|>", lw=1.2, color="black"))
    ax.text(5.15, 2.2, r"$Q_i$", fontsize=11)
    ax.text(3.3, 1.3, r"$P_c$", fontsize=12)
    for x0, x1 in ((1.1, -0.2), (8.9, 10.2)):
        ax.annotate("", xy=(x1, 0.25), xytext=(x0, 0.25), arrowprops=dict(arrowstyle="-|>", lw=1.0, color="black"))
    ax.text(-0.2, 0.45, r"$Q_o$", fontsize=11)
    ax.text(9.7, 0.45, r"$Q_o$", fontsize=11)
    _dimension(ax, 8.2, 0.0, 0.45, r"$h$")
    ax.annotate("", xy=(1.5, 2.35), xytext=(8.5, 2.35), arrowprops=dict(arrowstyle="<->", lw=0.8, color="0.3"))
    ax.text(6.6, 2.05, r"$A_e$", fontsize=11, color="0.2")
    ax.annotate("", xy=(7.2, 4.9), xytext=(7.2, 3.1), arrowprops=dict(arrowstyle="-|>", lw=1.5, color="black"))
    ax.text(7.35, 4.3, r"$F = P_c A_e$", fontsize=11)
    return ax


def point_mass_sketch(ax=None):
    """Fig 2.4 redrawn from §2.3: a point mass floating on a heaving surface (the flat-plate model); returns the axes.

    The craft of mass ``m`` rides on the cushion pressure ``P_c`` over the area
    ``A_e`` above a surface that heaves by ``h_w``; ``h`` is the craft's heave. A
    sketch of the text's elements, not a copy of the thesis's drawing.
    """
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.patches import Rectangle

    if ax is None:
        _, ax = plt.subplots(figsize=(6.5, 3.6))
    ax.set_xlim(-0.5, 8.5)
    ax.set_ylim(-1.2, 4.6)
    ax.set_aspect("equal")
    ax.axis("off")
    x = np.linspace(-0.5, 8.5, 400)
    xw = 7.3  # a crest, where h_w is marked
    surface = 0.45 * np.cos(2 * np.pi * (x - xw) / 4.5)
    ax.plot(x, surface, "k-", lw=1.2)
    ax.plot([-0.5, 8.5], [0, 0], ":", color="0.5", lw=0.8)
    ax.fill_between(x, surface - 0.25, surface, hatch="////", facecolor="white", edgecolor="0.4", lw=0)
    ax.add_patch(Rectangle((2.0, 2.0), 4.0, 0.6, fc="white", ec="black", lw=1.2))
    ax.text(4.0, 2.3, r"$m$", ha="center", va="center", fontsize=12)
    ax.plot([2.0, 6.0], [1.6, 1.6], ":", color="0.5", lw=0.8)  # equilibrium of the craft
    for xa in (2.6, 3.6, 4.4, 5.4):
        ax.annotate("", xy=(xa, 2.0), xytext=(xa, 0.9), arrowprops=dict(arrowstyle="-|>", lw=0.8, color="0.3"))
    ax.text(4.0, 1.2, r"$P_c$ over $A_e$", ha="center", fontsize=10, color="0.2")
    _dimension(ax, 6.4, 1.6, 2.0, r"$h$")
    _dimension(ax, xw, 0.0, 0.45, r"$h_w$")
    ax.annotate("", xy=(4.0, 4.3), xytext=(4.0, 2.6), arrowprops=dict(arrowstyle="-|>", lw=1.2, color="black"))
    ax.text(4.15, 3.6, r"$\ddot h = A_e \Delta P_c / m$", fontsize=10)
    return ax


#: The chapter's claims (the page's claims-and-verdicts table): verdicts from the rows, or argued on the page.
CLAIMS = (
    Claim(
        "§2.2: changing the blade angle shifts the fan's pressure-flow characteristic, so the blade angle controls "
        "the cushion pressure (Fig 2.2)",
        rows=("ch2.s2_2.dPc_dalpha",),
        why="Table 5.1: about 0.09 kPa per degree at the mid heights, so the 20 deg stroke moves P_c by about "
        "1.8 kPa, nearly the whole operating pressure",
    ),
    Claim(
        "§2.2: the inner loop works if the static gain P_c/alpha is large enough and its time constant small enough",
        verdict="rebuilt only",
        section="ch2-bandwidth",
        why="the gain is ample, the time constant is not: the slowest poles of the identified blocks (12.3 and "
        "13.2 rad/s, Eqs 7.1-7.2) lie below the heave mode (24-26 rad/s, Eqs 7.10-7.11)",
    ),
    Claim(
        "§2.3.1: when P_A is not scaled, the model's adiabatic stiffness C_B is (l_f/l_m)^-2 in error",
        rows=("ch2.froude.C_B_error_exponent", "ch2.froude.C_B_required_exponent", "ch2.froude.C_B_error_factor"),
        errata="errata-ch2-froude",
        why="the error has the exponent +1: the model's cushion is 5.3 times too stiff at earth gravity, 1.7 times in "
        "the arm's field of about 3 g; -2 is the exponent of the law C_B must follow",
    ),
    Claim(
        "§2.4: for a rigid skirt the craft-cushion dynamics G_ch is merely the gain A_e/(M_H + M_S)",
        rows=tuple(G_CH_IDS),
        why="M_S is not printed and A_e has two readings: 1.5-1.7 g per kPa with everything that heaves, up to "
        "4.1 g per kPa on the bare hull",
    ),
    Claim(
        "§2.5: a cushion-pressure loop alone is inadequate; feeding back the heave acceleration completes the "
        "control (Fig 2.6)",
        verdict="rebuilt only",
        section="ch2-overall",
        why="with the rigid-skirt G_ch the acceleration is G_ch times P_c, so its loop is more pressure feedback; "
        "as drawn the loops attenuate the acceleration below the heave mode and amplify it above, and cannot "
        "move the heave mode, since the drawing has no path from the craft's motion to its gap",
    ),
)

#: The rows of the page's key-results box.
KEY_ROWS = (
    "ch2.s2_2.dPc_dalpha",
    "ch2.G_ch.rigid.total.measured_area",
    "ch2.G_ch.rigid.total.lift_slope_area",
    "ch2.froude.C_B_error_exponent",
    "ch2.froude.C_B_error_factor",
)
