"""The Chapter 5 page (static measurements): Table 5.1 against Eq 5.1, the effective area, the hover gap of Eq 5.3.

The page, the ledger test, the scorecard and a what-if run
(:mod:`hoverlib.book.whatif`) all call these functions. Every input a reader may
change (C_D, C_DO, the air density, the cushion length and width: the
parameters of ``ch05_static_measurements`` in ``data/parameters.csv``) is a field
of :class:`Inputs`, which each function takes as its first argument; results are
cached on it. The page's claims and key results are :data:`CLAIMS` and
:data:`KEY_ROWS`; :func:`heave_stiffness` reads the static heave stiffness off the
lift of Table 5.1 (§5.1.6).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import pandas as pd

from hoverlib.craft import static, static_stiffness
from hoverlib.ledger import Chapter
from hoverlib.ledger.claims import Claim
from hoverlib.thesis import constants, data
from hoverlib.thesis.parameters import Inputs as PageInputs


@dataclass(frozen=True)
class Inputs(PageInputs):
    """The Chapter 5 page's inputs (``data/parameters.csv``, notebook ``ch05_static_measurements``)."""

    NOTEBOOK: ClassVar[str] = "ch05_static_measurements"
    c_d: float
    rho: float
    c_do: float
    cushion_length_m: float
    cushion_width_m: float


LEDGER = Chapter("ch5", Inputs)
compare = LEDGER.compare

#: How the printed pressures of Table 5.1 are read for the rounding analysis.
#: The table prints most pressures to 0.01 kPa and drops trailing zeros
#: ("2.0", "0.9"); the primary reading is therefore a resolution of 0.01 kPa
#: for every pressure. The alternative reading ("printed") takes each cell's
#: own printed decimals (so "0.2" stands for 0.15-0.25 kPa).
PRESSURE_DECIMALS = 2


def cell_id(h_n_cm: int, alpha_deg: int) -> str:
    """Ledger id of the printed Q of Table 5.1 at (h_n, alpha), e.g. ``ch5.t5_1.Q.h+5.a20``.

    Raises
    ------
    ValueError
        unless ``(h_n_cm, alpha_deg)`` is a cell of Table 5.1 (whole centimetres from -4 to
        +7, blade angles 0, 5, ..., 20 degrees); a fraction is never rounded away.
    """
    t = table()
    for name, v, grid in (("h_n_cm", h_n_cm, t["h_n_cm"]), ("alpha_deg", alpha_deg, t["alpha_deg"])):
        try:
            x = float(v)
        except (TypeError, ValueError):
            raise ValueError(f"{name} must be a number, got {v!r}") from None
        if not (np.isfinite(x) and x in set(grid.astype(float))):
            raise ValueError(f"{name} = {v!r} is not on the grid of Table 5.1: {sorted(set(grid.astype(int)))}")
    return f"ch5.t5_1.Q.h{int(h_n_cm):+d}.a{int(alpha_deg)}"


@functools.cache  # printed data: depends on no parameter
def table() -> pd.DataFrame:
    """Table 5.1 with the printed decimals of each cell."""
    return data.load_table_5_1(with_decimals=True)


def _q_decimals(t: pd.DataFrame) -> np.ndarray:
    # a printed Q of "0" is read at the table's flow resolution, 0.01 m^3/s
    return np.maximum(t["Q_m3_s_decimals"].to_numpy(), 2)


@functools.cache
def orifice_fit_all(inputs: Inputs) -> static.OrificeFit:
    """Eq 5.1: least-squares A_o over all 60 cells of Table 5.1."""
    t = table()
    return static.fit_orifice_area(t["P_L_kPa"], t["P_c_kPa"], t["Q_m3_s"], c_d=inputs.c_d, rho=inputs.rho)


@functools.cache
def orifice_fit_robust(inputs: Inputs) -> tuple[static.OrificeFit, tuple[bool, ...]]:
    """Eq 5.1: A_o refitted on the cells that agree with Eq 5.1 within rounding."""
    t = table()
    fit, use = static.robust_orifice_fit(t, PRESSURE_DECIMALS, _q_decimals(t), c_d=inputs.c_d, rho=inputs.rho)
    return fit, tuple(bool(u) for u in use)


@functools.cache
def flow_check(inputs: Inputs, reading: str = "table") -> pd.DataFrame:
    """Per-cell comparison of printed Q with Eq 5.1 (robust A_o).

    ``reading="table"``: every pressure to 0.01 kPa; ``"printed"``: each cell's own decimals.
    """
    t = table()
    fit, _ = orifice_fit_robust(inputs)
    if reading == "table":
        dec: object = PRESSURE_DECIMALS
    elif reading == "printed":
        dec = np.minimum(t["P_L_kPa_decimals"].to_numpy(), t["P_c_kPa_decimals"].to_numpy())
    else:
        raise ValueError(f"reading must be 'table' or 'printed', got {reading!r}")
    chk = static.flow_rate_check(t, fit.area_m2, dec, _q_decimals(t), c_d=inputs.c_d, rho=inputs.rho)
    chk.insert(0, "id", [cell_id(h, a) for h, a in zip(t["h_n_cm"], t["alpha_deg"], strict=True)])
    return chk


@functools.cache
def _flow_check_table(inputs: Inputs) -> pd.DataFrame:
    return flow_check(inputs, "table").set_index("id")


def _q_rebuilder(rid: str):
    return lambda inputs: float(_flow_check_table(inputs).loc[rid, "Q_rebuilt"])


for _h, _a in zip(table()["h_n_cm"], table()["alpha_deg"], strict=True):
    LEDGER.register(cell_id(_h, _a), _q_rebuilder(cell_id(_h, _a)))


def disagreements(inputs: Inputs) -> pd.DataFrame:
    """The cells whose printed Q disagrees with Eq 5.1 under either reading of the pressures."""
    chk, chk_printed = flow_check(inputs, "table"), flow_check(inputs, "printed")
    bad = ~chk["agrees"] | ~chk_printed["agrees"]
    out = chk.loc[bad, ["id", "Q_printed", "Q_rebuilt", "Q_low", "Q_high"]].copy()
    out["disagrees (0.01 kPa reading)"] = ~chk.loc[bad, "agrees"]
    out["disagrees (printed-precision reading)"] = ~chk_printed.loc[bad, "agrees"]
    return out


#: A flow-rate row whose Eq 5.1 rounding interval is wider than this fraction of its
#: rebuilt value can only catch a gross slip (a misplaced digit): a choice of this book.
WEAK_SPAN = 0.5


def flow_rate_resolution(inputs: Inputs) -> pd.DataFrame:
    """How much each flow-rate row can test: the width of its Eq 5.1 interval against its value.

    One row per cell of Table 5.1 (index: ledger id) with the printed pressure
    drop ``dP_kPa``, the interval ``Q_low``-``Q_high`` (0.01 kPa reading), its
    ``span`` relative to the rebuilt Q (``inf`` where Eq 5.1 gives Q = 0), and
    ``weak``: ``span > WEAK_SPAN``.
    """
    t = table()
    chk = _flow_check_table(inputs)
    out = pd.DataFrame(
        {
            "dP_kPa": np.round(t["P_L_kPa"].to_numpy() - t["P_c_kPa"].to_numpy(), 3),
            "Q_printed": chk["Q_printed"].to_numpy(),
            "Q_rebuilt": chk["Q_rebuilt"].to_numpy(),
            "Q_low": chk["Q_low"].to_numpy(),
            "Q_high": chk["Q_high"].to_numpy(),
        },
        index=chk.index,
    )
    with np.errstate(divide="ignore", invalid="ignore"):
        span = (out["Q_high"] - out["Q_low"]) / out["Q_rebuilt"]
    out["span"] = span.where(out["Q_rebuilt"] > 0, np.inf)
    out["weak"] = out["span"] > WEAK_SPAN
    return out


@functools.cache
def leave_one_out_areas(inputs: Inputs) -> np.ndarray:
    """A_o refitted without each of the cells the robust fit uses, one value per such cell (m^2).

    Shows how much a row's own printed Q pulls the A_o it is judged against:
    Eq 5.1's least squares ``A_o = sum(Q v) / (C_D sum(v^2))`` with cell i removed.
    """
    t = table()
    fit, use = orifice_fit_robust(inputs)
    use = np.asarray(use)
    x = inputs.c_d * static.orifice_velocity(t["P_L_kPa"].to_numpy() - t["P_c_kPa"].to_numpy(), inputs.rho)
    q = t["Q_m3_s"].to_numpy()
    sxy, sxx = float(np.sum((q * x)[use])), float(np.sum((x * x)[use]))
    return ((sxy - q * x) / (sxx - x * x))[use]


def within_q_rounding_alone(inputs: Inputs) -> int:
    """How many printed Q lie within half a unit of their last digit of Eq 5.1 at the printed pressures as exact."""
    chk = _flow_check_table(inputs)
    return int(np.sum(np.abs(chk["Q_printed"] - chk["Q_rebuilt"]) <= chk["Q_half_unit"] + 1e-12))


@LEDGER.rebuilds("ch5.eq5_1.A_o_all")
def area_all(inputs: Inputs) -> float:
    """A_o (m^2), least squares over all 60 cells."""
    return orifice_fit_all(inputs).area_m2


@LEDGER.rebuilds("ch5.eq5_1.A_o")
def area_robust(inputs: Inputs) -> float:
    """A_o (m^2), least squares over the cells consistent with Eq 5.1."""
    return orifice_fit_robust(inputs)[0].area_m2


#: Split between "lower" and the rest of the cushion pressures of Fig 5.3b. The thesis
#: gives no number; 1 kPa is where the lift/pressure points of every blade angle start
#: to fall below the straight line (rows h_n >= +4). A choice of this book.
LOW_PRESSURE_KPA = 1.0

#: The other reading of §5.1.4's "at the lower pressure (lower heave heights)": the lowest
#: nominal heights, h_n <= -2 cm, which in Table 5.1 carry the *highest* cushion pressures.
LOW_HEIGHT_CM = -2


@functools.cache  # printed data: depends on no parameter
def effective_area_fits() -> dict[str, static.EffectiveAreaFit]:
    """A_e as the lift/pressure slope, per blade angle and pooled (§5.1.4)."""
    t = table()
    fits = {f"a{a}": static.effective_area(g["P_c_kPa"], g["L_kN"]) for a, g in t.groupby("alpha_deg")}
    fits["pooled"] = static.pooled_effective_area(t)
    low = t["P_c_kPa"] < LOW_PRESSURE_KPA
    fits["pooled_high"] = static.effective_area(t.loc[~low, "P_c_kPa"], t.loc[~low, "L_kN"])
    fits["pooled_low"] = static.effective_area(t.loc[low, "P_c_kPa"], t.loc[low, "L_kN"])
    down = t["h_n_cm"] <= LOW_HEIGHT_CM
    fits["low_heights"] = static.effective_area(t.loc[down, "P_c_kPa"], t.loc[down, "L_kN"])
    fits["other_heights"] = static.effective_area(t.loc[~down, "P_c_kPa"], t.loc[~down, "L_kN"])
    return fits


def effective_area_table() -> pd.DataFrame:
    """The fits of :func:`effective_area_fits` as a page table (m^2, kN)."""
    fits = effective_area_fits()
    labels = {f"a{a}": f"α = {a}°" for a in (0, 5, 10, 15, 20)}
    labels |= {
        "pooled": "pooled, all 60",
        "pooled_high": f"pooled, P_c ≥ {LOW_PRESSURE_KPA} kPa",
        "pooled_low": f"pooled, P_c < {LOW_PRESSURE_KPA} kPa",
        "low_heights": f"pooled, h_n ≤ {LOW_HEIGHT_CM:+d} cm",
        "other_heights": f"pooled, h_n > {LOW_HEIGHT_CM:+d} cm",
    }
    return pd.DataFrame(
        {
            "A_e (m²)": [f"{fits[k].area_m2:.3f}" for k in labels],
            "± std err (m²)": [f"{fits[k].stderr_m2:.3f}" for k in labels],
            "intercept (kN)": [f"{fits[k].intercept_kn:+.2f}" for k in labels],
            "points": [fits[k].n for k in labels],
        },
        index=list(labels.values()),
    )


def _ae(key: str):
    return lambda inputs: effective_area_fits()[key].area_m2


for _k in ("a0", "a5", "a10", "a15", "a20", "pooled_high", "pooled_low"):
    LEDGER.register(f"ch5.A_e.{_k}", _ae(_k))


@LEDGER.rebuilds("ch5.A_e.pooled")
def area_effective_pooled(inputs: Inputs) -> float:
    """A_e (m^2) from all 60 cells; the ledger shows it against the measured 1.039 m^2 (status *ambiguous*)."""
    return effective_area_fits()["pooled"].area_m2


def effective_area_readings() -> dict[str, float]:
    """The arithmetic of the two readings of A_e (§5.1.4 slope vs §4.1.2 / §6.1.3 / App F cushion area).

    Returns the pooled slope and its standard error, the measured cushion area,
    the slope's excess over that area and the area's shortfall below the slope
    (fractions), the thesis's +-10 % variation of A_e about its mean (§5.1.4),
    the band that variation spans about the slope, and the distance of the
    cushion area from the slope in standard errors.
    """
    f = effective_area_fits()["pooled"]
    area = constants.CUSHION_AREA_M2
    var = constants.get("effective_area_variation_percent") / 100
    return {
        "slope_m2": f.area_m2,
        "stderr_m2": f.stderr_m2,
        "cushion_area_m2": area,
        "excess": f.area_m2 / area - 1,
        "shortfall": 1 - area / f.area_m2,
        "variation": var,
        "band_low_m2": f.area_m2 * (1 - var),
        "band_high_m2": f.area_m2 * (1 + var),
        "z": (f.area_m2 - area) / f.stderr_m2,
    }


@LEDGER.rebuilds("ch5.eq5_3.L_p")
def perimeter(inputs: Inputs) -> float:
    """Cushion perimeter L_p (m) of Eq 5.3, ``2 (L + B_c)`` of the cushion length and width (§4.1.2)."""
    return static.cushion_perimeter(inputs.cushion_length_m, inputs.cushion_width_m)


@functools.cache
def hover_gaps(inputs: Inputs) -> pd.DataFrame:
    """Eq 5.3 hover gap (cm) of every cell of Table 5.1."""
    t = table()
    h = static.hover_gap(t["Q_m3_s"], t["P_c_kPa"], perimeter(inputs), c_do=inputs.c_do, rho=inputs.rho)
    out = t[["h_n_cm", "alpha_deg", "P_c_kPa", "Q_m3_s", "L_kN"]].copy()
    out["h_cm"] = 100 * h
    return out


@LEDGER.rebuilds("ch5.eq5_3.h_max")
def hover_gap_max(inputs: Inputs) -> float:
    """Largest Eq 5.3 hover gap over Table 5.1 (cm)."""
    return float(hover_gaps(inputs)["h_cm"].max())


#: The straight-line range of §5.1.4 over which the per-height slopes are compared (P_c >= 0.52 kPa there).
AE_VARIATION_MAX_HEIGHT_CM = 3


def effective_area_variation(max_height_cm: int = AE_VARIATION_MAX_HEIGHT_CM) -> tuple[float, float]:
    """§5.1.4's "+-10 %" on A_e: half-range (%) of the per-height slopes about their mean, and its standard error.

    One slope of lift on cushion pressure per nominal height (its five blade
    angles) up to ``max_height_cm``; the standard error from the two extreme
    slopes'. Over every height the half-range is 45 %: the row is *ambiguous*.
    """
    t = table()
    fits = {int(h): static.effective_area(g["P_c_kPa"], g["L_kN"]) for h, g in t.groupby("h_n_cm")}
    sel = [f for h, f in fits.items() if h <= max_height_cm]
    a = np.array([f.area_m2 for f in sel])
    se = np.array([f.stderr_m2 for f in sel])
    i, j = int(np.argmax(a)), int(np.argmin(a))
    mean = float(a.mean())
    return 100 * (a[i] - a[j]) / 2 / mean, 100 * math.hypot(se[i], se[j]) / 2 / mean


LEDGER.register("ch5.s5_1_4.A_e_variation", lambda inputs: effective_area_variation()[0])


#: The nominal heights (cm) over which the static heave stiffness is fitted: the five about the height where
#: the 12 deg craft's lift equals its weight in the arm's field of about 3 g (2.1 kN near h_n = +1.7 cm; the
#: lift there spans 1.2-2.6 kN, P_c 0.9-2.4 kPa). A choice of this book; 0 to +5 cm or +1 to +4 cm moves the
#: frequency by under 1 rad/s.
STIFFNESS_HEIGHTS_CM = (0, 4)


@functools.cache
def heave_stiffness(inputs: Inputs, coordinate: str = "h_n_cm") -> static_stiffness.HeaveStiffness:
    """§5.1.6: ``-dL/dh`` at the 12 deg mean blade angle of §6.1.2, against the hull height or the hover gap.

    ``coordinate="h_n_cm"``: the nominal (hull) height, the stiffness the hull's
    heave rides on; ``"h_cm"``: the Eq 5.3 hover gap, Fig 5.8b's abscissa. The
    mass is the 69.4 kg total (§4.1.1); the heights :data:`STIFFNESS_HEIGHTS_CM`.
    """
    tab = table() if coordinate == "h_n_cm" else hover_gaps(inputs)
    return static_stiffness.heave_stiffness(
        tab, constants.get("blade_angle_mean_deg"), constants.get("mass_total_kg"), STIFFNESS_HEIGHTS_CM, coordinate
    )


LEDGER.register("ch5.s5_1_6.wn_hull", lambda inputs: heave_stiffness(inputs, "h_n_cm").natural_frequency)
LEDGER.register("ch5.s5_1_6.wn_gap", lambda inputs: heave_stiffness(inputs, "h_cm").natural_frequency)


def stiffness_table(inputs: Inputs) -> pd.DataFrame:
    """The two readings of the static heave stiffness at 12 deg: stiffness and ``sqrt(k/m)``, with standard errors."""
    rows = {}
    for coord, label in (("h_n_cm", "lift against hull height h_n (Fig 5.8a)"),
                         ("h_cm", "lift against hover gap h (Fig 5.8b)")):  # fmt: skip
        k = heave_stiffness(inputs, coord)
        rows[label] = {"k (kN/m)": f"{k.stiffness_n_m / 1e3:.0f} ± {k.stderr_n_m / 1e3:.0f}",
                       "sqrt(k/m) (rad/s)": f"{k.natural_frequency:.0f} ± {k.frequency_stderr:.0f}"}  # fmt: skip
    out = pd.DataFrame(rows).T
    out.index.name = f"12°, h_n {STIFFNESS_HEIGHTS_CM[0]:+d} to {STIFFNESS_HEIGHTS_CM[1]:+d} cm, m = 69.4 kg"
    return out


#: Every printed flow rate of Table 5.1, as ledger ids.
FLOW_IDS = tuple(cell_id(h, a) for h, a in zip(table()["h_n_cm"], table()["alpha_deg"], strict=True))

#: The chapter's claims (the page's claims-and-verdicts table): verdicts from the rows, or argued in the errata.
CLAIMS = (
    Claim(
        "§5.1.2: the flow rates of Table 5.1 follow from the loop-to-cushion pressure drop by Eq 5.1 with C_D = 0.5",
        rows=FLOW_IDS,
        errata="errata-t5-1-q-h5-a20",
        why="one orifice area (A_o = 240 cm², fitted) gives every printed Q within the rounding of its pressures "
        "but two; a check of the thesis's arithmetic, not of Eq 5.1 as physics",
    ),
    Claim(
        "Eq 5.1 as printed: Q is C_D A_o times the square root of 2 (P_L - P_c)",
        verdict="misprint",
        errata="errata-ch5-eq5-1-density",
        why="the air density is missing: only the root of 2 (P_L - P_c)/rho makes a flow rate, the form of Eq 5.3 "
        "and Appendix C",
    ),
    Claim(
        "§5.1.4: lift against cushion pressure is a straight line whose slope is the effective area A_e",
        rows=("ch5.A_e.pooled",),
        errata="errata-ch5-effective-area",
        why="the line holds (slope 1.161 ± 0.016 m², the five blade angles alike), but it is 12 % above the "
        "measured cushion area 1.039 m² that the thesis also calls A_e",
    ),
    Claim(
        "§5.1.4: A_e tends to decrease at the lower pressures (lower heave heights)",
        verdict="ambiguous",
        errata="errata-ch5-low-pressure-heights",
        why="the lowest pressures are at the highest heights; below 1 kPa the slope is lower by only 1.3 standard "
        "errors, at the lowest heights it is higher",
    ),
    Claim(
        "§5.1.4 (ref. 60): A_e varies by ±10 % from the mean over the heave travel",
        rows=("ch5.s5_1_4.A_e_variation",),
        why="5.7 ± 3.2 % over the heights where the straight line holds, 45 % over all twelve: the range the thesis "
        "means is not stated",
    ),
    Claim(
        "§5.1.5, Eq 5.3: the hover gap follows from the leakage flow by the orifice law, with C_DO = 0.61",
        rows=("ch5.eq5_3.L_p", "ch5.eq5_3.h_max"),
        errata="errata-ch5-eq5-3-root",
        why="as printed the root also covers C_DO L_p and gives no length; with it outside, the gaps are 0-1.35 cm, "
        "so the skirt takes up almost all of the nominal height",
    ),
    Claim(
        "§5.1.6: the heave characteristic is lift against the hover gap (Fig 5.8b), not against nominal height",
        rows=("ch5.s5_1_6.wn_hull", "ch5.s5_1_6.wn_gap"),
        section="ch5-heave-stiffness",
        why="for the hull's heave the stiffness is the slope against the hull's height: 36 kN/m at the 12 deg trim, "
        "a heave frequency of 23 rad/s with the 69.4 kg, where Eq 7.10 puts the heave mode (24.0); against the gap "
        "it is ten times stiffer",
    ),
)

#: The rows of the page's key-results box.
KEY_ROWS = (
    "ch5.eq5_1.A_o",
    "ch5.t5_1.Q.h+5.a20",
    "ch5.t5_1.Q.h+6.a5",
    "ch5.A_e.pooled",
    "ch5.s5_1_4.A_e_variation",
    "ch5.eq5_3.h_max",
    "ch5.s5_1_6.wn_hull",
)


# --------------------------------------------------------------------------- figures

#: The blade angles of Table 5.1 (deg), each drawn with its own marker so that the curves read in greyscale.
ALPHAS = (0, 5, 10, 15, 20)
_MARKERS = dict(zip(ALPHAS, "osv^D", strict=True))


def _colors() -> dict[int, object]:
    import matplotlib.pyplot as plt

    return dict(zip(ALPHAS, plt.cm.viridis(np.linspace(0, 0.9, len(ALPHAS))), strict=True))


def _axes(width: float, height: float):
    import matplotlib.pyplot as plt

    return plt.subplots(figsize=(width, height))


def pressure_flow_figure(inputs: Inputs, alphas: tuple[int, ...]):
    """Figs 5.1-5.2: fan, loop and cushion pressure of Table 5.1 against Q, one marker per blade angle.

    With 20 deg among ``alphas``, the misprinted cell (h_n = +5 cm) is marked at its printed
    Q and at the Q of Eq 5.1 (:func:`flow_check`).
    """
    t, colors = table(), _colors()
    fig, ax = _axes(7, 4.8)
    for alpha in alphas:
        g = t[t.alpha_deg == alpha].sort_values("h_n_cm")  # joined in order of height
        for col, ls, name in [("P_f_kPa", "-", "$P_f$ fan"), ("P_L_kPa", "--", "$P_L$ loop"),
                              ("P_c_kPa", ":", "$P_c$ cushion")]:  # fmt: skip
            ax.plot(g.Q_m3_s, g[col], _MARKERS[alpha] + ls, color=colors[alpha], ms=4, lw=0.8,
                    label=f"{name}, α={alpha}°")  # fmt: skip
        if alpha == 20:
            c = flow_check(inputs, "table").set_index("id").loc[cell_id(5, 20)]
            row = t[(t.h_n_cm == 5) & (t.alpha_deg == 20)].iloc[0]
            for col in ("P_f_kPa", "P_L_kPa", "P_c_kPa"):
                ax.plot(c.Q_printed, row[col], "o", mfc="none", mec="C3", ms=9)
                ax.plot(c.Q_rebuilt, row[col], "x", color="C3", ms=8)
            ax.text(0.02, 0.97, "red: cell h_n=+5, α=20° at its printed Q (○) and at Eq 5.1 (×)",
                    transform=ax.transAxes, fontsize=8, color="C3", va="top")  # above the legend, clear of the data
    ax.set(xlabel="flow rate Q (m$^3$/s)", ylabel="pressure (kPa)")
    if 20 in alphas:
        ax.set_ylim(top=1.12 * ax.get_ylim()[1])  # room for the red note above the data
    ax.legend(fontsize=7, ncol=2)
    return fig


def lift_pressure_figure(enlarged: bool = False):
    """Fig 5.3a (or, ``enlarged``, 5.3b): lift against cushion pressure, each blade angle's straight-line fit.

    Beside them the measured cushion area and the fit pooled over the higher pressures
    (:func:`effective_area_fits`); the enlarged view shows the lower pressures without the fits.
    """
    t, colors, fits = table(), _colors(), effective_area_fits()
    fp, pc = fits["pooled_high"], np.linspace(0, 3.2, 2)
    fig, ax = _axes(6.5, 4.8)
    for a in ALPHAS:
        g, f = t[t.alpha_deg == a], fits[f"a{a}"]
        ax.plot(g.P_c_kPa, g.L_kN, _MARKERS[a], color=colors[a], ms=4, label=f"α={a}°: A_e={f.area_m2:.2f} m²")
        if not enlarged:
            ax.plot(pc, f.intercept_kn + f.area_m2 * pc, "-", color=colors[a], lw=0.8)
    ax.plot(pc, constants.CUSHION_AREA_M2 * pc, "k--", lw=1, label="L = 1.039 m² × P_c (measured cushion area)")
    ax.plot(pc, fp.intercept_kn + fp.area_m2 * pc, "r-", lw=1, label=f"pooled fit P_c ≥ 1 kPa: {fp.area_m2:.2f} m²")
    ax.set(xlabel="cushion pressure P_c (kPa)", ylabel="lift L (kN)")
    if enlarged:
        ax.set(xlim=(0, 1.3), ylim=(0, 1.6))
    ax.legend(fontsize=7)
    return fig


def gap_figure(inputs: Inputs, x: str, y: str, *, joined: bool, xlabel: str, ylabel: str):
    """One of Figs 5.4-5.8: columns ``x`` and ``y`` of :func:`hover_gaps` (Table 5.1 with the Eq 5.3 gap).

    One marker per blade angle; ``joined`` draws each angle's points joined in order of height.
    """
    gaps, colors = hover_gaps(inputs), _colors()
    fig, ax = _axes(6.5, 4.2)
    for a in ALPHAS:
        g = gaps[gaps.alpha_deg == a].sort_values("h_n_cm")
        ax.plot(g[x], g[y], _MARKERS[a] + ("-" if joined else ""), color=colors[a], ms=4, label=f"α={a}°")
    ax.set(xlabel=xlabel, ylabel=ylabel)
    ax.legend(fontsize=7)
    return fig


def pc_map_figure(pc_map: static.PcMap, change: tuple[tuple[float, float], tuple[float, float]]):
    """Eq 6.1 as a map: ``pc_map`` over blade angle and nominal height, the table's cells, and a ``change``.

    ``change`` is ``((alpha_from, h_from), (alpha_to, h_to))``, drawn as a line of triangles.
    """
    t = table()
    aa, hh = np.meshgrid(np.linspace(0, 20, 81), np.linspace(-4, 7, 89))
    fig, ax = _axes(6.5, 4.5)
    cs = ax.contourf(aa, hh, pc_map(aa, hh), levels=np.arange(0, 3.3, 0.25), cmap="viridis")
    fig.colorbar(cs, label="cushion pressure P_c (kPa)")
    ax.plot(t.alpha_deg, t.h_n_cm, "k.", ms=3, label="Table 5.1 cells")
    (a0, h0), (a1, h1) = change
    ax.plot([a0, a1], [h0, h1], "r^-", label=f"{a0:g}° → {a1:g}° at constant P_c")
    ax.set(xlabel="blade angle α (deg)", ylabel="nominal height h_n (cm)")
    ax.legend(fontsize=8, loc="lower right")
    return fig
