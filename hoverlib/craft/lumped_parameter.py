"""Appendix A: the multi-lumped-parameter model of the inner loop, ``P_c / P_f`` (Eqs A1-A9).

The air passage from the fan chamber to the cushion (plenum box, loop, fingers)
is one lump of flow impedance: a resistance ``R_h`` (A5), a capacitance
``C_h = V / beta_e`` (A6) and an inertance ``L_h = rho l / A`` (A9), so that

.. math:: \\frac{\\Delta P_c}{\\Delta P_f}(s) = \\frac{1}{L_h C_h s^2 + R_h C_h s + 1}
   \\qquad (A1)

with ``omega_n^2 = 1/(L_h C_h)`` (A3) and ``zeta = R_h C_h omega_n / 2``. (The thesis
prints A4 as ``zeta = R_h C_h / (2 omega_n)``, which has the dimension of a time
squared; see the errata.)

The thesis stops at the wall bulk modulus ``beta_el`` of Eq A7, "which is not
solved". :func:`effective_bulk_modulus` accepts ``beta_el = inf`` (the rigid-wall
limit: the walls of plenum, loop and fingers do not move) and any finite value;
:func:`wall_modulus_for` solves A7 for the ``beta_el`` that gives a stated
response time. Eq A8 prints the air's bulk modulus as ``gamma (P_f + P_c) / 2``;
the adiabatic bulk modulus of a gas is ``gamma`` times its *absolute* pressure,
so :func:`air_bulk_modulus` takes the atmospheric pressure as an argument and
reproduces the printed (gauge) form only when it is told ``p_atm_pa=0``.

All quantities are SI: Pa, m^3/s, Pa s/m^3, kg/m^4, m^3/Pa, s.

Appendix A evaluated
--------------------
:func:`appendix_a_model` evaluates the model with the thesis's data, under the
assumptions of this book (the thesis leaves it unevaluated): the flow path of
Table B (``V = 0.125`` m^3, ``l = 1.43`` m, ``A = 0.087`` m^2), ``R_h`` of Eq A5 as
the slope through the origin of ``P_f - P_c`` on ``Q`` over Table 5.1
(:func:`table_5_1_resistance`), the operating point of Table A's 1.78 kPa column
(:func:`operating_point`), air at a given temperature and 101.325 kPa, Eq A8 with
absolute or gauge pressure, and a wall compliance ``beta_ef / beta_el`` (0: rigid
walls). :func:`identified_rise_time` is the response it is compared with (§7.1.1).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import control
import numpy as np
from scipy.optimize import brentq

from hoverlib import lti
from hoverlib.craft.transmission_line import air_density
from hoverlib.thesis import constants, data, models

__all__ = [
    "inertance",
    "capacitance",
    "air_bulk_modulus",
    "effective_bulk_modulus",
    "flow_resistance",
    "rise_time",
    "LumpedModel",
    "lumped_model",
    "wall_modulus_for",
    "OPERATING_P_C_KPA",
    "NEAR_KPA",
    "ISA_TEMPERATURE_C",
    "operating_point",
    "operating_air_modulus",
    "table_5_1_resistance",
    "appendix_a_model",
    "identified_rise_time",
    "wall_modulus_required",
    "wall_modulus_matching",
]


def _positive(name: str, x: float) -> float:
    x = float(x)
    if not math.isfinite(x) or x <= 0:
        raise ValueError(f"{name} must be finite and positive, got {x!r}")
    return x


def inertance(rho: float, length_m: float, area_m2: float) -> float:
    """``L_h = rho l / A`` (kg/m^4), Eq A9: the inertance of air in a duct of length ``l`` and area ``A``."""
    return _positive("rho", rho) * _positive("length_m", length_m) / _positive("area_m2", area_m2)


def capacitance(volume_m3: float, beta_pa: float) -> float:
    """``C_h = V / beta_e`` (m^3/Pa), Eq A6: the compliance of a volume ``V`` of bulk modulus ``beta_e``."""
    return _positive("volume_m3", volume_m3) / _positive("beta_pa", beta_pa)


def air_bulk_modulus(p_f_pa: float, p_c_pa: float, *, gamma: float = 1.4, p_atm_pa: float) -> float:
    """Adiabatic bulk modulus of the air in the passage, Eq A8, at the mean of fan and cushion pressure.

    ``beta_ef = gamma (p_atm + (P_f + P_c)/2)`` with gauge ``P_f``, ``P_c``. Eq A8 as
    printed, ``gamma (P_f + P_c)/2 = 0.7 (P_f + P_c)``, is this with ``p_atm_pa = 0``
    (or with ``P_f``, ``P_c`` read as absolute pressures).

    Raises
    ------
    ValueError
        if a pressure is not finite, ``p_atm_pa`` is negative, or the result is not positive.
    """
    for n, v in (("p_f_pa", p_f_pa), ("p_c_pa", p_c_pa), ("p_atm_pa", p_atm_pa)):
        if not math.isfinite(v):
            raise ValueError(f"{n} must be finite, got {v!r}")
    if p_atm_pa < 0:
        raise ValueError(f"p_atm_pa must be non-negative, got {p_atm_pa!r}")
    beta = _positive("gamma", gamma) * (p_atm_pa + 0.5 * (p_f_pa + p_c_pa))
    return _positive("bulk modulus gamma (p_atm + (P_f + P_c)/2)", beta)


def effective_bulk_modulus(beta_ef_pa: float, beta_el_pa: float = math.inf) -> float:
    """``1/beta_e = 1/beta_ef + 1/beta_el``, Eq A7; ``beta_el = inf`` is the rigid-wall limit."""
    beta_ef = _positive("beta_ef_pa", beta_ef_pa)
    beta_el = float(beta_el_pa)
    if math.isnan(beta_el) or beta_el <= 0:
        raise ValueError(f"beta_el_pa must be positive (inf for rigid walls), got {beta_el_pa!r}")
    return 1.0 / (1.0 / beta_ef + 1.0 / beta_el)


def flow_resistance(dp_pa: object, q_m3_s: object) -> float:
    """``R_h`` (Pa s/m^3), Eq A5: the least-squares slope through the origin of ``Delta P = P_f - P_c`` on ``Q``.

    A5 states ``Delta P`` proportional to ``Q``; the fit is ``sum(dp q) / sum(q^2)``.

    Raises
    ------
    ValueError
        for arrays of different shapes, non-finite entries or an all-zero flow.
    """
    try:
        dp = np.asarray(dp_pa, dtype=float)
        q = np.asarray(q_m3_s, dtype=float)
    except (TypeError, ValueError) as e:
        raise ValueError(f"dp_pa and q_m3_s must be arrays of numbers: {e}") from None
    if dp.shape != q.shape or dp.ndim != 1:
        raise ValueError(f"dp_pa and q_m3_s must be 1-D of one length, got shapes {dp.shape} and {q.shape}")
    if dp.size == 0:
        raise ValueError("dp_pa and q_m3_s are empty: need at least one (pressure drop, flow) pair")
    if not (np.all(np.isfinite(dp)) and np.all(np.isfinite(q))):
        raise ValueError("dp_pa and q_m3_s must be finite")
    qq = float(np.sum(q * q))
    if qq == 0:
        raise ValueError("every flow rate is zero: no slope")
    return float(np.sum(dp * q) / qq)


def rise_time(sys: control.TransferFunction, fraction: float = 1 - math.exp(-1), n: int = 400) -> float:
    """Time at which the unit-step response of a stable ``sys`` first reaches ``fraction`` of its final value.

    The default fraction 63.2 % makes this the time constant of a first-order
    system, and the "time constant" compared in §7.1.1 for any other. The step
    response is the book's closed form, the partial fractions of ``G(s)/s``
    (:func:`hoverlib.lti.partial_fractions`, Eqs D.14-D.27): evaluated on ``n``
    points over ten times the slowest pole's time constant to find the first
    crossing, which :func:`scipy.optimize.brentq` then refines on the same
    closed form.

    Raises
    ------
    ValueError
        if ``sys`` is not SISO and stable with a non-zero static gain, the
        fraction is outside (0, 1), or the response does not reach the fraction.
    """
    if not (0 < fraction < 1):
        raise ValueError(f"fraction must lie in (0, 1), got {fraction!r}")
    if not isinstance(sys, control.TransferFunction | control.StateSpace):
        raise ValueError(f"rise_time needs a python-control system, got {type(sys).__name__}")
    if sys.ninputs != 1 or sys.noutputs != 1:
        raise ValueError("rise_time needs a SISO system")
    if n < 2:
        raise ValueError(f"n must be at least 2 grid points, got {n!r}")
    coefficients = (
        [np.asarray(sys.num[0][0], float), np.asarray(sys.den[0][0], float)]
        if isinstance(sys, control.TransferFunction)
        else [np.asarray(m, float) for m in (sys.A, sys.B, sys.C, sys.D)]
    )
    if not all(np.all(np.isfinite(c)) for c in coefficients):
        raise ValueError("rise_time: the system has non-finite (NaN or infinite) coefficients")
    p = control.poles(sys)
    if p.size == 0 or not np.all(np.isfinite(p)) or np.any(np.real(p) >= 0):
        raise ValueError(f"rise_time needs a stable system with poles, got poles {p}")
    final = float(np.real(control.dcgain(sys)))
    if final == 0 or not math.isfinite(final):
        raise ValueError(f"static gain is {final}: no final value to rise to")
    step = lti.partial_fractions(sys, "step")

    def y(t: float) -> float:
        return float(step(np.array([t]))[0]) / final - fraction

    if y(0.0) >= 0:
        return 0.0
    grid = np.linspace(0.0, 10.0 / float(np.min(-np.real(p))), n)
    above = np.flatnonzero(step(grid) / final - fraction >= 0)
    if above.size == 0:
        raise ValueError("step response does not reach the fraction within ten slowest time constants")
    k = int(above[0])
    return float(brentq(y, grid[k - 1], grid[k], xtol=1e-12))


@dataclass(frozen=True)
class LumpedModel:
    """The lumped inner-loop model of Eq A1 with its three coefficients (SI units).

    Raises
    ------
    ValueError
        if a coefficient is not finite and positive.
    """

    R_h: float
    """flow resistance, Pa s/m^3 (A5)"""
    L_h: float
    """inertance, kg/m^4 (A9)"""
    C_h: float
    """capacitance, m^3/Pa (A6)"""

    def __post_init__(self) -> None:
        for name in ("R_h", "L_h", "C_h"):
            _positive(name, getattr(self, name))

    @property
    def wn(self) -> float:
        """Natural frequency ``(L_h C_h)^-1/2`` (rad/s), Eq A3."""
        return 1.0 / math.sqrt(self.L_h * self.C_h)

    @property
    def zeta(self) -> float:
        """Damping ratio ``R_h C_h omega_n / 2`` (the dimensionally consistent form of Eq A4)."""
        return 0.5 * self.R_h * self.C_h * self.wn

    @property
    def zeta_as_printed(self) -> float:
        """Eq A4 as printed, ``R_h C_h / (2 omega_n)`` (units of s^2: not a damping ratio)."""
        return self.R_h * self.C_h / (2 * self.wn)

    @property
    def rc_time(self) -> float:
        """``R_h C_h`` (s): the time constant of the model without inertance."""
        return self.R_h * self.C_h

    def tf(self) -> control.TransferFunction:
        """``1 / (L_h C_h s^2 + R_h C_h s + 1)``, Eq A1, as a python-control transfer function."""
        return control.tf([1.0], [self.L_h * self.C_h, self.R_h * self.C_h, 1.0])

    @property
    def rise_time(self) -> float:
        """63.2 % rise time of the step response (s), see :func:`rise_time`."""
        return rise_time(self.tf())


def lumped_model(
    *,
    r_h: float,
    rho: float,
    length_m: float,
    area_m2: float,
    volume_m3: float,
    beta_ef_pa: float,
    beta_el_pa: float = math.inf,
) -> LumpedModel:
    """Eqs A5-A9 assembled: ``R_h`` given, ``L_h`` from the duct (A9), ``C_h`` from the volume (A6, A7)."""
    return LumpedModel(
        R_h=_positive("r_h", r_h),
        L_h=inertance(rho, length_m, area_m2),
        C_h=capacitance(volume_m3, effective_bulk_modulus(beta_ef_pa, beta_el_pa)),
    )


def wall_modulus_for(
    target_rise_time_s: float,
    *,
    r_h: float,
    rho: float,
    length_m: float,
    area_m2: float,
    volume_m3: float,
    beta_ef_pa: float,
) -> float:
    """The wall bulk modulus ``beta_el`` (Pa) of Eq A7 that gives the model the 63 % rise time ``target``.

    A compliant wall (small ``beta_el``) adds capacitance and slows the model;
    the rigid wall (``beta_el = inf``) is the fastest case.

    Raises
    ------
    ValueError
        if the target is not slower than the rigid-wall model (no positive
        ``beta_el`` reaches it) or not finite.
    """
    target = _positive("target_rise_time_s", target_rise_time_s)
    kw = dict(r_h=r_h, rho=rho, length_m=length_m, area_m2=area_m2, volume_m3=volume_m3, beta_ef_pa=beta_ef_pa)
    rigid = lumped_model(**kw).rise_time
    if target <= rigid:
        raise ValueError(f"target {target:g} s is not slower than the rigid-wall model ({rigid:g} s)")

    def gap(log_ratio: float) -> float:
        # beta_el = beta_ef * 10**(-log_ratio): wall compliance 10**log_ratio times the air's
        return lumped_model(**kw, beta_el_pa=beta_ef_pa * 10.0 ** (-log_ratio)).rise_time - target

    lo, hi = -6.0, 6.0
    if gap(hi) < 0:
        raise ValueError(f"target {target:g} s needs a wall more than 1e6 times as compliant as the air")
    x = brentq(gap, lo, hi, xtol=1e-10)
    return beta_ef_pa * 10.0 ** (-x)


# --------------------------------------------------------------------------- Appendix A evaluated

#: Cushion pressure of the operating point (kPa): Table A's column used by B11/B12.
OPERATING_P_C_KPA = 1.78
#: Table 5.1 cells within this distance of the operating cushion pressure give the mean P_f (kPa).
NEAR_KPA = 0.15
#: ISA sea-level air temperature (degC): the thesis states none.
ISA_TEMPERATURE_C = 15.0


def operating_point() -> tuple[float, float]:
    """``(P_f, P_c)`` in Pa: the operating cushion pressure and the mean fan pressure of nearby Table 5.1 cells."""
    t = data.load_table_5_1()
    near = (t["P_c_kPa"] - OPERATING_P_C_KPA).abs() <= NEAR_KPA
    return 1e3 * float(t.loc[near, "P_f_kPa"].mean()), 1e3 * OPERATING_P_C_KPA


def table_5_1_resistance() -> float:
    """``R_h`` (Pa s/m^3) of Eq A5 from Table 5.1: slope through the origin of ``P_f - P_c`` on ``Q``."""
    t = data.load_table_5_1()
    return flow_resistance(1e3 * (t["P_f_kPa"] - t["P_c_kPa"]), t["Q_m3_s"])


def _flow_path(air_temperature_c: float) -> dict[str, float]:
    """Table B's flow path, ``R_h`` of Table 5.1 and the air's density at ``air_temperature_c``."""
    tb = data.load_table_b().iloc[0]
    rho = air_density(air_temperature_c, 1e3 * constants.get("p_atm_kPa"))
    return {"r_h": table_5_1_resistance(), "rho": rho, "length_m": float(tb["L_m"]), "area_m2": float(tb["A_m2"]),
            "volume_m3": float(tb["V_m3"])}  # fmt: skip


def operating_air_modulus(reading: str = "absolute") -> float:
    """The air's bulk modulus ``beta_ef`` (Pa) of Eq A8 at :func:`operating_point`, absolute or (as printed) gauge.

    Raises
    ------
    ValueError
        for another ``reading``.
    """
    if reading not in ("absolute", "gauge"):
        raise ValueError(f"reading must be 'absolute' or 'gauge', got {reading!r}")
    p_f, p_c = operating_point()
    p_atm = 1e3 * constants.get("p_atm_kPa")
    return air_bulk_modulus(p_f, p_c, gamma=constants.get("gamma"), p_atm_pa=p_atm if reading == "absolute" else 0.0)


@functools.cache
def appendix_a_model(reading: str = "absolute", *, air_temperature_c: float, wall_compliance_ratio: float
                     ) -> LumpedModel:  # fmt: skip
    """The Eq A1 model with Table B's flow path; ``reading`` of Eq A8: ``"absolute"`` or ``"gauge"`` (as printed).

    Air at ``air_temperature_c`` (degC) and 101.325 kPa; the wall compliance is
    ``beta_ef / beta_el = wall_compliance_ratio`` (0: rigid walls, the fastest the model can be).

    Raises
    ------
    ValueError
        for another ``reading``, a negative or non-finite ``wall_compliance_ratio``, or an
        air temperature below absolute zero.
    """
    beta_ef = operating_air_modulus(reading)
    if not (math.isfinite(wall_compliance_ratio) and wall_compliance_ratio >= 0):
        raise ValueError(f"wall_compliance_ratio must be finite and >= 0, got {wall_compliance_ratio!r}")
    beta_el = math.inf if wall_compliance_ratio == 0 else beta_ef / wall_compliance_ratio
    return lumped_model(**_flow_path(air_temperature_c), beta_ef_pa=beta_ef, beta_el_pa=beta_el)


@functools.cache
def identified_rise_time() -> float:
    """63.2 % rise time (s) of the identified ``P_c / alpha = G_alphaL G_LC``, Eqs 7.2-7.3 as printed."""
    return rise_time(models.G_alphaL() * models.G_LC())


@functools.cache
def wall_modulus_required(*, air_temperature_c: float) -> float:
    """Wall bulk modulus ``beta_el`` (Pa) that makes the absolute-pressure model as slow as the identified response."""
    return wall_modulus_for(identified_rise_time(), **_flow_path(air_temperature_c),
                            beta_ef_pa=operating_air_modulus("absolute"))  # fmt: skip


def wall_modulus_matching(target_rise_time_s: float, *, air_temperature_c: float) -> float:
    """Wall bulk modulus ``beta_el`` (Pa) that gives Appendix A's model (absolute pressure) a stated 63 % rise time.

    :func:`wall_modulus_for` on the flow path of :func:`appendix_a_model` (Table B,
    ``R_h`` of Table 5.1, air at ``air_temperature_c``), so that any response, not only
    :func:`identified_rise_time`, can be matched (a part of the identified path, say).

    Raises
    ------
    ValueError
        if the target is not slower than the rigid-wall model, or not finite and positive.
    """
    beta_ef = operating_air_modulus("absolute")
    return wall_modulus_for(target_rise_time_s, **_flow_path(air_temperature_c), beta_ef_pa=beta_ef)
