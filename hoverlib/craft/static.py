"""Chapter 5, static measurements: flow rate, effective area, hover gap.

Units: pressures in kPa (as Table 5.1 prints them), flow rate in m^3/s, lift in
kN, lengths in m unless a name says otherwise. Every function converts kPa to
Pa internally where a velocity ``sqrt(2 dP / rho)`` is formed.

The printed Eq 5.1, ``Q = C_D A_o [2 (P_L - P_c)]^(1/2)``, omits the air
density; it is dimensionally right only as ``Q = C_D A_o [2 (P_L - P_c) / rho]^(1/2)``
with the pressures in Pa and rho in kg/m^3 (Eq 5.3 and Appendix C print the
``/rho``). Because A_o is fitted to Table 5.1, the rebuilt flow rates do not
depend on the value of rho chosen; the fitted A_o scales as ``sqrt(rho)``.

Coefficients and density
------------------------
An argument ``c_d``, ``c_do`` or ``rho`` left as ``None`` takes the thesis's
value from ``data/constants.csv`` (``C_D`` 0.5, §5.1.2; ``C_DO`` 0.61, §5.1.5;
``rho_air_kg_m3`` 1.225, ISA: the thesis states none). A page whose reader may
change them passes its inputs' values (:mod:`hoverlib.chapters.ch5`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import interpolate, optimize, stats

from hoverlib.thesis import constants, data

__all__ = [
    "orifice_velocity",
    "flow_rate",
    "OrificeFit",
    "fit_orifice_area",
    "flow_rate_bounds",
    "flow_rate_check",
    "robust_orifice_fit",
    "EffectiveAreaFit",
    "effective_area",
    "pooled_effective_area",
    "cushion_perimeter",
    "hover_gap",
    "PcMap",
    "printed_q_decimals",
    "consistent_flow_rates",
    "consistent_hover_gaps",
]


def _rho(rho: float | None) -> float:
    # air density where the thesis omits it: data/constants.csv rho_air_kg_m3 (ISA, not a thesis value)
    rho = constants.get("rho_air_kg_m3") if rho is None else rho
    if not (np.isfinite(rho) and rho > 0):
        raise ValueError(f"air density must be positive and finite, got {rho}")
    return float(rho)


def _positive(name: str, value: object) -> float:
    """A positive finite scalar (an area, a length), or ValueError naming it."""
    try:
        v = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a positive number, got {value!r}") from None
    if not (np.isfinite(v) and v > 0):
        raise ValueError(f"{name} must be positive and finite, got {value!r}")
    return v


def _columns(table: pd.DataFrame, required: set[str]) -> None:
    missing = required - set(table.columns)
    if missing:
        raise ValueError(f"table lacks column(s) {sorted(missing)}")


def _coefficient(name: str, value: float | None, constant: str) -> float:
    value = constants.get(constant) if value is None else value
    if not (np.isfinite(value) and 0 < value <= 1):
        raise ValueError(f"discharge coefficient {name} must lie in (0, 1], got {value}")
    return float(value)


def _arr(name: str, x: object) -> np.ndarray:
    a = np.asarray(x, dtype=float)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} contains NaN or inf")
    return a


def orifice_velocity(dp_kpa: object, rho: float | None = None) -> np.ndarray:
    """Bernoulli jet velocity ``sqrt(2 dP / rho)`` in m/s for a pressure drop in kPa.

    ``rho`` in kg/m^3; ``None`` is the ISA value of ``data/constants.csv``.

    Raises
    ------
    ValueError
        if a pressure drop is negative (no real flow; the data must say why) or NaN,
        or the density is not positive.
    """
    dp = _arr("pressure drop", dp_kpa)
    rho = _rho(rho)
    if np.any(dp < 0):
        bad = np.flatnonzero(np.atleast_1d(dp) < 0)
        raise ValueError(f"negative pressure drop at index {bad.tolist()}: Eq 5.1 has no real flow")
    return np.sqrt(2.0 * dp * 1e3 / rho)


def flow_rate(
    p_loop_kpa: object,
    p_cushion_kpa: object,
    orifice_area_m2: float,
    c_d: float | None = None,
    rho: float | None = None,
) -> np.ndarray:
    """Flow rate through the loop-to-cushion feed orifices, Eq 5.1 (with the density restored).

    ``Q = C_D A_o sqrt(2 (P_L - P_c) / rho)``, pressures in kPa, Q in m^3/s.
    ``c_d`` and ``rho`` default to the thesis's C_D and the ISA density (``data/constants.csv``).

    Raises
    ------
    ValueError
        if the orifice area is not positive and finite, the pressures contain NaN,
        have different shapes or give a negative pressure drop, or ``c_d`` lies outside (0, 1].
    """
    c_d = _coefficient("C_D", c_d, "C_D")
    orifice_area_m2 = _positive("orifice area A_o (m^2)", orifice_area_m2)
    pl, pc = _arr("P_L", p_loop_kpa), _arr("P_c", p_cushion_kpa)
    if pl.shape != pc.shape:
        raise ValueError(f"P_L has shape {pl.shape} but P_c has shape {pc.shape}")
    return c_d * orifice_area_m2 * orifice_velocity(pl - pc, rho)


@dataclass(frozen=True)
class OrificeFit:
    """Least-squares estimate of the feed-orifice area A_o from Eq 5.1.

    Attributes
    ----------
    area_m2, stderr_m2 : the estimate and its standard error (from the residual scatter).
    n : number of cells used. residuals_m3_s : printed Q minus fitted Q, cells used.
    """

    area_m2: float
    stderr_m2: float
    n: int
    residuals_m3_s: np.ndarray


def fit_orifice_area(
    p_loop_kpa: object,
    p_cushion_kpa: object,
    q_m3_s: object,
    c_d: float | None = None,
    rho: float | None = None,
) -> OrificeFit:
    """Recover A_o from measured (P_L, P_c, Q) by linear least squares on Eq 5.1.

    Eq 5.1 is linear in A_o: ``Q_i = (C_D v_i) A_o`` with ``v_i = sqrt(2 dP_i / rho)``,
    so the estimate is ``A_o = sum(Q_i v_i) / (C_D sum(v_i^2))`` (``numpy.linalg.lstsq``).
    ``c_d`` and ``rho`` default to the thesis's values (the fit scales as ``sqrt(rho) / C_D``).
    """
    c_d = _coefficient("C_D", c_d, "C_D")
    pl, pc, q = _arr("P_L", p_loop_kpa), _arr("P_c", p_cushion_kpa), _arr("Q", q_m3_s)
    if not (pl.shape == pc.shape == q.shape) or pl.ndim != 1:
        raise ValueError(f"P_L, P_c, Q must be 1-D of one length, got {pl.shape}, {pc.shape}, {q.shape}")
    if pl.size < 2:
        raise ValueError("need at least two cells to estimate A_o and its error")
    x = c_d * orifice_velocity(pl - pc, rho)
    sol, *_ = np.linalg.lstsq(x[:, None], q, rcond=None)
    area = float(sol[0])
    res = q - area * x
    dof = q.size - 1
    se = float(np.sqrt(res @ res / dof / (x @ x)))
    return OrificeFit(area, se, int(q.size), res)


def _half_unit(decimals: object) -> np.ndarray:
    return 0.5 * 10.0 ** (-np.asarray(decimals, dtype=float))


def flow_rate_bounds(
    p_loop_kpa: object,
    p_cushion_kpa: object,
    orifice_area_m2: float,
    pressure_decimals: object = 2,
    c_d: float | None = None,
    rho: float | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Range of Eq 5.1 flow rates compatible with the rounding of the printed pressures.

    Each printed pressure stands for any value within half a unit of its last
    digit (``pressure_decimals`` digits after the point: a scalar or one per cell).
    The pressure drop then lies in ``[dP - 2 u, dP + 2 u]`` (clipped at zero:
    a flow cannot be negative) and Q in the image of that interval.

    Raises
    ------
    ValueError
        if the orifice area is not positive and finite, the pressures contain NaN or
        differ in shape, ``pressure_decimals`` does not broadcast to them, or a
        pressure drop is negative beyond the rounding (``P_L < P_c - 2 u``: the
        data, not the rounding, would be wrong).
    """
    c_d = _coefficient("C_D", c_d, "C_D")
    orifice_area_m2 = _positive("orifice area A_o (m^2)", orifice_area_m2)
    pl, pc = _arr("P_L", p_loop_kpa), _arr("P_c", p_cushion_kpa)
    if pl.shape != pc.shape:
        raise ValueError(f"P_L has shape {pl.shape} but P_c has shape {pc.shape}")
    try:
        u = _half_unit(np.broadcast_to(pressure_decimals, pl.shape))
    except ValueError:
        raise ValueError(
            f"pressure_decimals of shape {np.shape(pressure_decimals)} does not match the pressures' {pl.shape}"
        ) from None
    dp = pl - pc
    if np.any(dp + 2 * u < 0):
        bad = np.flatnonzero(np.atleast_1d(dp + 2 * u < 0))
        raise ValueError(f"negative pressure drop P_L - P_c beyond the rounding at index {bad.tolist()}")
    lo = np.clip(dp - 2 * u, 0.0, None)
    hi = np.clip(dp + 2 * u, 0.0, None)
    k = c_d * orifice_area_m2
    return k * orifice_velocity(lo, rho), k * orifice_velocity(hi, rho)


def flow_rate_check(
    table: pd.DataFrame,
    orifice_area_m2: float,
    pressure_decimals: object = 2,
    q_decimals: object = None,
    c_d: float | None = None,
    rho: float | None = None,
) -> pd.DataFrame:
    """Compare each printed Q of Table 5.1 with Eq 5.1 at the printed pressures.

    Returns one row per cell with the printed Q, the rebuilt Q, the interval
    ``[Q_low, Q_high]`` of Eq 5.1 over the rounding of the pressures
    (:func:`flow_rate_bounds`), the half unit of the printed Q, the tolerance
    ``tol`` and ``agrees``: whether the printed Q lies in the interval widened
    by the half unit of Q.

    ``tol`` is the distance from the rebuilt Q to the end of the interval on
    the side where the printed Q lies, plus the half unit of Q. So the
    symmetric test ``|Q_printed - Q_rebuilt| <= tol`` of the ledger is exactly
    ``agrees``: one rounding rule, however lopsided the interval (at small
    pressure drops ``sqrt`` makes it so).

    Raises
    ------
    ValueError
        if a column is missing, a value is NaN, or as :func:`flow_rate_bounds`.
    """
    _columns(table, {"h_n_cm", "alpha_deg", "P_L_kPa", "P_c_kPa", "Q_m3_s"})
    q = _arr("Q", table["Q_m3_s"].to_numpy(float))
    q_dec = 2 if q_decimals is None else q_decimals
    q_unit = _half_unit(np.broadcast_to(q_dec, q.shape))
    rebuilt = flow_rate(table["P_L_kPa"], table["P_c_kPa"], orifice_area_m2, c_d, rho)
    lo, hi = flow_rate_bounds(table["P_L_kPa"], table["P_c_kPa"], orifice_area_m2, pressure_decimals, c_d, rho)
    tol = np.where(q >= rebuilt, hi - rebuilt, rebuilt - lo) + q_unit
    agrees = (q >= lo - q_unit) & (q <= hi + q_unit)
    return pd.DataFrame(
        {
            "h_n_cm": table["h_n_cm"].to_numpy(),
            "alpha_deg": table["alpha_deg"].to_numpy(),
            "Q_printed": q,
            "Q_rebuilt": rebuilt,
            "Q_low": lo,
            "Q_high": hi,
            "Q_half_unit": q_unit,
            "tol": tol,
            "agrees": agrees,
        }
    )


def robust_orifice_fit(
    table: pd.DataFrame,
    pressure_decimals: object = 2,
    q_decimals: object = None,
    c_d: float | None = None,
    rho: float | None = None,
    max_iter: int = 10,
) -> tuple[OrificeFit, np.ndarray]:
    """Fit A_o, drop the cells that disagree with Eq 5.1 beyond rounding, refit; repeat.

    Starts from the median of the per-cell areas ``Q_i / (C_D v_i)`` (robust to
    a misprinted cell, unlike the least-squares fit to every cell), keeps the
    cells that agree with Eq 5.1 within rounding at that area, refits them by
    least squares (:func:`fit_orifice_area`) and iterates to a fixed point of
    the set of agreeing cells. Returns the final fit and the boolean mask of
    the cells it used.

    Raises
    ------
    ValueError
        if a column is missing, a value is NaN, no cell has a positive pressure
        drop, or fewer than two cells agree with Eq 5.1.
    """
    c_d = _coefficient("C_D", c_d, "C_D")
    _columns(table, {"h_n_cm", "alpha_deg", "P_L_kPa", "P_c_kPa", "Q_m3_s"})
    v = c_d * orifice_velocity(table["P_L_kPa"].to_numpy(float) - table["P_c_kPa"].to_numpy(float), rho)
    q = table["Q_m3_s"].to_numpy(float)
    if not np.any(v > 0):
        raise ValueError("no cell has a positive pressure drop: A_o cannot be estimated")
    area = float(np.median(q[v > 0] / v[v > 0]))
    use = flow_rate_check(table, area, pressure_decimals, q_decimals, c_d, rho)["agrees"].to_numpy()
    for _ in range(max_iter):
        if use.sum() < 2:
            raise ValueError("fewer than two cells agree with Eq 5.1: A_o cannot be estimated")
        sub = table[use]
        fit = fit_orifice_area(sub["P_L_kPa"], sub["P_c_kPa"], sub["Q_m3_s"], c_d, rho)
        chk = flow_rate_check(table, fit.area_m2, pressure_decimals, q_decimals, c_d, rho)
        new = chk["agrees"].to_numpy()
        if np.array_equal(new, use):
            return fit, use
        use = new
    raise RuntimeError(f"the set of agreeing cells did not settle in {max_iter} iterations")


@dataclass(frozen=True)
class EffectiveAreaFit:
    """Straight-line fit ``L = A_e P_c + b`` (§5.1.4): slope A_e in m^2 with its standard error."""

    area_m2: float
    stderr_m2: float
    intercept_kn: float
    n: int
    r: float


def effective_area(p_cushion_kpa: object, lift_kn: object) -> EffectiveAreaFit:
    """Effective cushion area as the slope of lift against cushion pressure (§5.1.4).

    kN / kPa = m^2. Ordinary least squares with intercept (``scipy.stats.linregress``).
    """
    pc, lift = _arr("P_c", p_cushion_kpa), _arr("lift", lift_kn)
    if pc.shape != lift.shape or pc.ndim != 1:
        raise ValueError(f"P_c and lift must be 1-D of one length, got {pc.shape}, {lift.shape}")
    if pc.size < 3:
        raise ValueError("need at least three points for a slope and its standard error")
    r = stats.linregress(pc, lift)
    return EffectiveAreaFit(float(r.slope), float(r.stderr), float(r.intercept), int(pc.size), float(r.rvalue))


def pooled_effective_area(table: pd.DataFrame | None = None) -> EffectiveAreaFit:
    """The effective area of §5.1.4 pooled over every cell of Table 5.1 (or of ``table``): :func:`effective_area`.

    The slope of lift against cushion pressure over the 60 cells, 1.16 m^2; the
    measured cushion area is 1.039 m^2 (§4.1.2), which Chapter 6 and Appendix F
    call A_e (the Errata discuss the two readings).
    """
    t = data.load_table_5_1() if table is None else table
    _columns(t, {"P_c_kPa", "L_kN"})
    return effective_area(t["P_c_kPa"], t["L_kN"])


def cushion_perimeter(length_m: float, width_m: float) -> float:
    """Perimeter L_p of a rectangular cushion footprint, ``2 (L + W)`` in m.

    Raises
    ------
    ValueError
        if the length or the width is not positive and finite (NaN included).
    """
    length = _positive("cushion length (m)", length_m)
    width = _positive("cushion width (m)", width_m)
    return 2.0 * (length + width)


def hover_gap(
    q_m3_s: object,
    p_cushion_kpa: object,
    perimeter_m: float,
    c_do: float | None = None,
    rho: float | None = None,
) -> np.ndarray:
    """Hover gap from the leakage flow, Eq 5.3: ``h = Q_o / (C_DO L_p sqrt(2 P_c / rho))`` in m.

    In the static test the craft is locked, so ``Q_o = Q_i = Q`` (§5.1.5). As printed,
    the square root of Eq 5.3 also covers ``C_DO L_p``; that is not a length (see the
    Errata), and the dimensionally right form above is used. ``c_do`` and ``rho``
    default to the thesis's C_DO and the ISA density (``data/constants.csv``).

    Raises
    ------
    ValueError
        if the perimeter is not positive and finite, Q or P_c contain NaN or differ
        in shape, a cushion pressure is not positive, a flow rate is negative, or
        ``c_do`` lies outside (0, 1].
    """
    c_do = _coefficient("C_DO", c_do, "C_DO")
    perimeter_m = _positive("cushion perimeter L_p (m)", perimeter_m)
    q, pc = _arr("Q", q_m3_s), _arr("P_c", p_cushion_kpa)
    if q.shape != pc.shape:
        raise ValueError(f"Q has shape {q.shape} but P_c has shape {pc.shape}")
    if np.any(pc <= 0):
        raise ValueError("cushion pressure must be positive for Eq 5.3")
    if np.any(q < 0):
        raise ValueError("flow rate must be non-negative for Eq 5.3")
    return q / (c_do * perimeter_m * orifice_velocity(pc, rho))


class PcMap:
    """Cushion pressure as a function of blade angle and height, Eq 6.1 ``P_c = f(alpha, h)``.

    A piecewise-linear interpolant over the regular (alpha, h_n) grid of Table 5.1
    (``scipy.interpolate.RegularGridInterpolator``), plus the inverse in height
    at a fixed blade angle, which Chapter 6 needs for the height loss
    ``h_L = h_E - h_B`` (Eq 6.2). Extrapolation outside the table raises.

    Parameters
    ----------
    table : DataFrame with columns ``h_n_cm``, ``alpha_deg``, ``P_c_kPa`` (Table 5.1).
    """

    def __init__(self, table: pd.DataFrame) -> None:
        _columns(table, {"h_n_cm", "alpha_deg", "P_c_kPa"})
        for col in ("h_n_cm", "alpha_deg", "P_c_kPa"):
            _arr(col, table[col].to_numpy(float))
        dup = table.duplicated(["alpha_deg", "h_n_cm"])
        if dup.any():
            a, h = table.loc[dup, ["alpha_deg", "h_n_cm"]].iloc[0]
            raise ValueError(f"Table 5.1 lists the cell alpha = {a} deg, h_n = {h} cm twice")
        piv = table.pivot(index="alpha_deg", columns="h_n_cm", values="P_c_kPa").sort_index(axis=1)
        if piv.isna().any().any():
            raise ValueError("Table 5.1 grid is incomplete: some (alpha, h_n) cell is missing")
        self.alpha = piv.index.to_numpy(float)
        self.h_n = piv.columns.to_numpy(float)
        self.grid = piv.to_numpy(float)
        self._f = interpolate.RegularGridInterpolator(
            (self.alpha, self.h_n), self.grid, method="linear", bounds_error=True
        )

    def __call__(self, alpha_deg: object, h_n_cm: object) -> np.ndarray:
        """P_c in kPa at blade angle(s) ``alpha_deg`` and nominal height(s) ``h_n_cm``."""
        a, h = np.broadcast_arrays(_arr("alpha", alpha_deg), _arr("h_n", h_n_cm))
        try:
            return self._f(np.stack([a.ravel(), h.ravel()], axis=-1)).reshape(a.shape)
        except ValueError as exc:
            raise ValueError(
                f"(alpha, h_n) outside Table 5.1: alpha in [{self.alpha[0]}, {self.alpha[-1]}] deg, "
                f"h_n in [{self.h_n[0]}, {self.h_n[-1]}] cm"
            ) from exc

    def height_for(self, alpha_deg: float, p_cushion_kpa: float) -> float:
        """Nominal height (cm) at which the cushion pressure at ``alpha_deg`` equals ``p_cushion_kpa``.

        Searches the interpolant by ``scipy.optimize.brentq`` on the highest
        bracketing interval of h_n (the curves are monotone except near the
        bottom of the table).

        Raises
        ------
        ValueError
            if the blade angle or the pressure is NaN, the angle lies outside the
            table, or no height in the table gives that pressure.
        """
        _arr("alpha", alpha_deg)
        _arr("P_c", p_cushion_kpa)
        hs = np.linspace(self.h_n[0], self.h_n[-1], 221)
        vals = self(np.full_like(hs, alpha_deg), hs) - p_cushion_kpa
        sign = np.flatnonzero(np.sign(vals[:-1]) * np.sign(vals[1:]) <= 0)
        if sign.size == 0:
            raise ValueError(f"no height in Table 5.1 gives P_c = {p_cushion_kpa} kPa at {alpha_deg} deg")
        i = sign[-1]
        if vals[i] == 0:
            return float(hs[i])
        return float(optimize.brentq(lambda h: float(self(alpha_deg, h)) - p_cushion_kpa, hs[i], hs[i + 1]))


# --------------------------------------------------------------------------- Table 5.1 read through Eqs 5.1 and 5.3


def printed_q_decimals(table: pd.DataFrame) -> np.ndarray:
    """The decimals of each printed Q of Table 5.1 (column ``Q_m3_s_decimals``), at least 2.

    A printed Q of "0" is read at the table's flow resolution, 0.01 m^3/s.

    Raises
    ------
    ValueError
        if ``table`` lacks ``Q_m3_s_decimals`` (load it with ``with_decimals=True``).
    """
    _columns(table, {"Q_m3_s_decimals"})
    return np.maximum(table["Q_m3_s_decimals"].to_numpy(), 2)


def consistent_flow_rates(
    table: pd.DataFrame,
    pressure_decimals: object = 2,
    c_d: float | None = None,
    rho: float | None = None,
) -> np.ndarray:
    """Eq 5.1's flow rate of every cell of Table 5.1 at the A_o of the cells consistent with it (m^3/s).

    The A_o of :func:`robust_orifice_fit` (pressures read to ``pressure_decimals``,
    the printed Q to :func:`printed_q_decimals`), put back into Eq 5.1
    (:func:`flow_rate`) at every cell's printed pressures: the flow rate a
    misprinted Q should have been. ``c_d`` and ``rho`` default to the thesis's C_D and
    the ISA density.

    Raises
    ------
    ValueError
        as :func:`robust_orifice_fit` and :func:`printed_q_decimals`.
    """
    q_dec = printed_q_decimals(table)
    fit, _ = robust_orifice_fit(table, pressure_decimals, q_dec, c_d=c_d, rho=rho)
    return flow_rate(table["P_L_kPa"], table["P_c_kPa"], fit.area_m2, c_d, rho)


def consistent_hover_gaps(
    table: pd.DataFrame,
    perimeter_m: float,
    pressure_decimals: object = 2,
    c_d: float | None = None,
    c_do: float | None = None,
    rho: float | None = None,
) -> pd.DataFrame:
    """Eq 5.3 hover gap of every cell of Table 5.1 with the flow rate of Eq 5.1 (:func:`consistent_flow_rates`).

    A misprinted Q (the cell h_n = +5, alpha = 20 prints 0.185 for about
    0.48 m^3/s) would give a false gap; Eq 5.1's Q does not. Columns
    ``h_n_cm``, ``alpha_deg``, ``P_c_kPa`` and the gap ``h_cm`` (cm).

    Raises
    ------
    ValueError
        as :func:`consistent_flow_rates` and :func:`hover_gap`.
    """
    q = consistent_flow_rates(table, pressure_decimals, c_d, rho)
    out = table[["h_n_cm", "alpha_deg", "P_c_kPa"]].copy()
    out["h_cm"] = 100 * hover_gap(q, table["P_c_kPa"].to_numpy(), perimeter_m, c_do, rho)
    return out
