"""What the Chapter 7 identifications show, section by section (7.1.1-7.1.6), on the surrogate fits.

The surrogate experiments and their fits are :mod:`hoverlib.chapters.ch7.surrogates`; the
rows read from them, with their tolerances, :mod:`hoverlib.chapters.ch7.surrogate_rows`.
Here are the analyses of the page built on them and the rows they give:

* §7.1.1, Fig 7.4: the identified rise time against the lumped models of Appendices A
  and B (``tau_ratio``; ``tau_ratio_appA`` against Appendix A's model with rigid walls
  and ISA air, :func:`hoverlib.craft.lumped_parameter.appendix_a_model`);
* §7.1.2, Figs 7.5-7.6: the six release tests, the rise-over-drop ratios of the damping
  and natural frequency;
* §7.1.3: the cost profile of Eq 7.10's real pole, and Eqs 7.11-7.12 as printed;
* §7.1.5, Figs 7.13-7.15: the 3.3 ft wave fits and the distance ``L``;
* the input hold the fits assume.
"""

from __future__ import annotations

import functools
import math

import control
import numpy as np
import pandas as pd

from hoverlib import ident, lti
from hoverlib.chapters.ch7.inputs import LEDGER, Inputs
from hoverlib.chapters.ch7.surrogate_rows import ROWS, quantity, true_value, zeta_of
from hoverlib.chapters.ch7.surrogates import CHAIN_TRACES, FIG7_14_READINGS, METHOD, experiment, fit, point_a_time
from hoverlib.craft import heave
from hoverlib.craft import lumped_parameter as lp
from hoverlib.craft import surrogate as S
from hoverlib.craft.heave.waves import FT_M
from hoverlib.ledger.report import fmt_unc
from hoverlib.thesis import constants, data, models

__all__ = [
    "g_ch_at_encounter",
    "eq_7_1_order",
    "lumped_time_constants",
    "appendix_a_rise_time",
    "release_table",
    "release_ratio_sd",
    "release_prediction",
    "release_fits",
    "cost_profile_real_pole",
    "profile_table",
    "quadratic_3p3ft",
    "readings_3p3ft",
    "pitch_distance_checks",
    "hold_sensitivity",
    "hold_table",
    "hold_phase_lag",
    "chain_traces",
]


# --------------------------------------------------------------------------- 7.1.1: Fig 7.4


def lumped_time_constants() -> dict[str, np.ndarray]:
    """Time constants (s) of Appendix B at the four operating conditions of Table A."""
    ta = data.load_table_a()
    return {
        "P_c_kPa": ta["P_c_kPa"].to_numpy(dtype=float),
        "tau_S": ta["tau_S_s"].to_numpy(dtype=float),
        "tau_C1": ta["tau_C1_s"].to_numpy(dtype=float),
        "tau_C2": ta["tau_C2_s"].to_numpy(dtype=float),
    }


@LEDGER.rebuilds("ch7.fig7_4.tau_ratio")
def _tau_ratio(inputs: Inputs) -> float:
    """Identified 63 % rise time over ``tau_S`` of Table A at ``P_c = 1.78`` kPa (App. B column)."""
    lt = lumped_time_constants()
    i = int(np.argmin(np.abs(lt["P_c_kPa"] - 1.78)))
    return quantity(inputs, "ch7.fig7_4.tau_identified") / float(lt["tau_S"][i])


def appendix_a_rise_time(reading: str = "absolute") -> float:
    """63 % rise time (s) of Appendix A's model as this book evaluates it: rigid walls, ISA air (15 degC).

    ``reading`` of Eq A8: ``"absolute"`` or ``"gauge"`` (as printed); the Appendix A page
    varies the walls and the air (:func:`hoverlib.craft.lumped_parameter.appendix_a_model`).
    """
    m = lp.appendix_a_model(reading, air_temperature_c=lp.ISA_TEMPERATURE_C, wall_compliance_ratio=0.0)
    return m.rise_time


# §7.1.1's "10 times": the identified P_c/alpha of Eqs 7.2-7.3 (as printed) against Appendix A's model
LEDGER.register("ch7.fig7_4.tau_ratio_appA", lambda inputs: lp.identified_rise_time() / appendix_a_rise_time())
LEDGER.register(
    "ch7.fig7_4.tau_ratio_appA_gauge", lambda inputs: lp.identified_rise_time() / appendix_a_rise_time("gauge")
)


# --------------------------------------------------------------------------- 7.1.2: Figs 7.5-7.6


def release_table(inputs: Inputs, whole: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """``(zeta, w_n)`` identified from each of the six surrogate release tests (first swing, or whole record)."""
    zw = []
    for i in range(len(S.RELEASE_OFFSETS_MM)):
        q = fit(inputs, "release", i, whole).zpk.printed().pole_quadratics()[0]
        zw.append((zeta_of(q), math.sqrt(q[1])))
    return np.array([z for z, _ in zw]), np.array([w for _, w in zw])


_RISING = np.array(S.RELEASE_OFFSETS_MM) < 0


def _rise_over_drop(v: np.ndarray) -> float:
    return float(np.mean(v[_RISING]) / np.mean(v[~_RISING]))


def release_ratio_sd(inputs: Inputs, which: str = "wn") -> float:
    """Standard deviation of the rise-over-drop ratio of ``"zeta"`` or ``"wn"`` (first swing fits).

    ``R = mean(a_rise) / mean(a_drop)`` with independent releases:
    ``sd_R = R sqrt(var(mean a_rise)/mean(a_rise)^2 + var(mean a_drop)/mean(a_drop)^2)``.
    """
    if which not in ("zeta", "wn"):
        raise ValueError(f"which must be 'zeta' or 'wn', got {which!r}")

    def q(m) -> float:
        quad = m.printed().pole_quadratics()[0]
        return zeta_of(quad) if which == "zeta" else math.sqrt(quad[1])

    vals = np.array([q(fit(inputs, "release", i).zpk) for i in range(len(S.RELEASE_OFFSETS_MM))])
    sds = np.array([fit(inputs, "release", i).sd(q) for i in range(len(S.RELEASE_OFFSETS_MM))])
    a, b = vals[_RISING], vals[~_RISING]
    va, vb = np.sum(sds[_RISING] ** 2) / a.size**2, np.sum(sds[~_RISING] ** 2) / b.size**2
    r = a.mean() / b.mean()
    return float(r * math.sqrt(va / a.mean() ** 2 + vb / b.mean() ** 2))


LEDGER.register("ch7.fig7_5.zeta_ratio", lambda inputs: _rise_over_drop(release_table(inputs)[0]))
LEDGER.register("ch7.fig7_5.wn_ratio", lambda inputs: _rise_over_drop(release_table(inputs)[1]))
LEDGER.register("ch7.fig7_5.zeta_ratio_whole", lambda inputs: _rise_over_drop(release_table(inputs, whole=True)[0]))


def release_prediction(inputs: Inputs, index: int) -> np.ndarray:
    """Cushion-pressure trace (normalised as the record) predicted by the first-swing fit of release ``index``."""
    e = experiment(inputs, "release", index)
    z, p, k = fit(inputs, "release", index).zpk
    wn2 = float(np.prod(np.abs(p)))
    return lti.simulate_zpk(np.concatenate([z, [0.0, 0.0]]), p, k / wn2, e.t, e.u)


def release_fits(inputs: Inputs) -> pd.DataFrame:
    """The six releases of Fig 7.5 as a page table: first-swing ``zeta``, ``w_n`` (with s.d.), whole-record ``zeta``."""
    zeta, wn = release_table(inputs)
    zeta_w, _ = release_table(inputs, whole=True)
    rows = []
    for i, off in enumerate(S.RELEASE_OFFSETS_MM):
        f = fit(inputs, "release", i)
        sz = f.sd(lambda m: zeta_of(m.printed().pole_quadratics()[0]))
        sw = f.sd(lambda m: m.printed().pole_quadratics()[0][1] ** 0.5)
        rows.append({"release from (mm)": f"{off:+g}", "first swing: ζ": fmt_unc(zeta[i], sz, digits=1),
                     "first swing: ω_n (rad/s)": fmt_unc(wn[i], sw, digits=1),
                     "whole record: ζ": f"{zeta_w[i]:.2f}"})  # fmt: skip
    return pd.DataFrame(rows).set_index("release from (mm)")


# --------------------------------------------------------------------------- 7.1.3: Eqs 7.9-7.11


def cost_profile_real_pole(
    inputs: Inputs, trace: str = "height", poles: tuple[float, ...] = (200, 500, 1000, 2000, 5000, 1e5)
) -> dict[float, float]:
    """Cost of the Fig 7.7 fit with its real pole held at each of ``poles``, over the free fit's.

    The other parameters (static gain, zero, quadratic) are re-optimised for each held pole
    by :func:`scipy.optimize.least_squares` on the residuals of the same simulator the fit
    uses. A ratio near 1 means the data do not determine the pole.

    Raises
    ------
    KeyError
        for a trace the Fig 7.7 experiment does not record.
    ValueError
        if ``poles`` is empty or holds a pole magnitude that is not positive and finite.
    """
    from scipy.optimize import least_squares

    held = np.asarray(poles, dtype=float)
    if held.ndim != 1 or held.size == 0 or not np.all(np.isfinite(held) & (held > 0)):
        raise ValueError(f"poles must be a non-empty sequence of positive finite magnitudes (rad/s), got {poles!r}")
    e = experiment(inputs, "fig7_7")[trace]
    rec = lti.SampledInput(e.t, e.u, e.hold)
    free = fit(inputs, "fig7_7", trace)
    pr = free.zpk.printed()
    b0, c0 = pr.pole_quadratics(1)[0]

    def resid(q: np.ndarray, p: float) -> np.ndarray:
        k, z, b, c = q
        poles = [complex(-p)] + [complex(r) for r in np.roots([1.0, b, c])]
        return rec.response([complex(-z)], poles, k * p * c / z) - e.y

    out = {}
    for p in poles:
        r = least_squares(resid, [pr.static_gain, pr.real_zeros[0], b0, c0], args=(p,), x_scale="jac")
        out[float(p)] = float(2 * r.cost / free.cost)
    return out


def profile_table(inputs: Inputs, trace: str = "height") -> pd.DataFrame:
    """:func:`cost_profile_real_pole` as a small table for the page (cost ratio to 3 decimals)."""
    prof = cost_profile_real_pole(inputs, trace)
    return pd.DataFrame({"real pole held at (rad/s)": [f"{p:g}" for p in prof],
                         "cost / free-fit cost": [f"{v:.3f}" for v in prof.values()]}
                        ).set_index("real pole held at (rad/s)")  # fmt: skip


@LEDGER.rebuilds("ch7.eq7_11.zeta")
def _zeta_7_11(inputs: Inputs) -> float:
    """Damping ratio of the printed Eq 7.11, ``10.92 / (2 sqrt(676))``."""
    return models.zeta_wn(models.C_7_11)[0]


@LEDGER.rebuilds("ch7.eq7_11.wn")
def _wn_7_11(inputs: Inputs) -> float:
    """Natural frequency of the printed Eq 7.11, ``sqrt(676)``."""
    return models.zeta_wn(models.C_7_11)[1]


@LEDGER.rebuilds("ch7.eq7_12.zeta")
def _zeta_7_12(inputs: Inputs) -> float:
    """Damping ratio of the quadratic of the printed Eq 7.12, ``14 / (2 sqrt(380))``."""
    return models.zeta_wn(heave.QUADRATIC_7_12)[0]


@LEDGER.rebuilds("ch7.eq7_12.wn")
def _wn_7_12(inputs: Inputs) -> float:
    """Natural frequency of the quadratic of the printed Eq 7.12, ``sqrt(380)``."""
    return models.zeta_wn(heave.QUADRATIC_7_12)[1]


# --------------------------------------------------------------------------- 7.1.5: Figs 7.13-7.15


def quadratic_3p3ft(inputs: Inputs, reading: str = "A") -> tuple[float, float]:
    """``(b, c)`` of the characteristic equation ``s^2 + b s + c`` of a 3.3 ft-wave fit (:func:`fit`)."""
    q = fit(inputs, "fig7_14", reading).zpk.printed().pole_quadratics()[0]
    return float(q[0]), float(q[1])


def readings_3p3ft(inputs: Inputs) -> pd.DataFrame:
    """The readings of "sampling from A" (§7.1.5) as a page table: each fit's ``s^2 + b s + c``, or that it fails.

    A fit fails when its ``c`` is off Eq 7.11's 676 by more than a factor 1.5 (then its
    standard deviations mean nothing).
    """
    c_711 = float(models.C_7_11[-1])
    rows = []
    for name, r in FIG7_14_READINGS.items():
        b, c = quadratic_3p3ft(inputs, r)
        if abs(c / c_711 - 1) > 0.5:
            rows.append({"reading": name, "b": "fails", "c": "fails"})
            continue
        f = fit(inputs, "fig7_14", r)
        sb = f.sd(lambda m: m.printed().pole_quadratics()[0][0])
        sc = f.sd(lambda m: m.printed().pole_quadratics()[0][1])
        rows.append({"reading": name, "b": fmt_unc(b, sb, digits=1), "c": fmt_unc(c, sc, digits=1)})
    return pd.DataFrame(rows).set_index("reading")


def _rms_after_a(inputs: Inputs, reading: str) -> float:
    """rms misfit of a 3.3 ft fit over the samples after point A, against the noisy trace."""
    e = experiment(inputs, "fig7_14")["acceleration"]
    keep = e.t >= point_a_time(inputs) - 1e-12
    ym = fit(inputs, "fig7_14", reading).outputs()[0]
    return float(np.sqrt(np.mean((e.y - ym)[keep] ** 2)))


LEDGER.register("ch7.fig7_13.misfit_ratio", lambda inputs: _rms_after_a(inputs, "start") / _rms_after_a(inputs, "A"))


def pitch_distance_checks() -> dict[str, float]:
    """§7.1.5's distance ``L`` (printed 4.125 ft) against the lengths it could be.

    ``cushion_length_ft``: the cushion length of §4.1.2 (1.435 m) in feet, which the
    text says ``L`` "approximates"; ``wavelengths``: ``L`` in wavelengths of the 3.3 ft
    train (printed numbers only).
    """
    length_ft = constants.get("cushion_length_m") / FT_M
    waves = constants.get("pitch_transient_distance_ft") / constants.get("wave_length_short_ft")
    return {"cushion_length_ft": length_ft, "wavelengths": waves}


LEDGER.register("ch7.s7_1_5.L_vs_cushion_length", lambda inputs: pitch_distance_checks()["cushion_length_ft"])
LEDGER.register("ch7.s7_1_5.L_wavelengths", lambda inputs: pitch_distance_checks()["wavelengths"])


# --------------------------------------------------------------------------- the hold


@functools.cache
def hold_sensitivity(inputs: Inputs) -> dict[str, float]:
    """Largest relative change of Eq 7.1's fitted factors when the fit assumes the other hold.

    The Fig 7.2 surrogate (input held as the page's ``surrogate_hold``) is fitted once with
    the matching hold and once with the other; returns ``{quantity: relative change}`` for
    the seven Eq 7.1 rows.
    """
    e = experiment(inputs, "fig7_2")["alpha"]
    other = "foh" if e.hold == "zoh" else "zoh"
    f_other = ident.fit_tf(e, 1, 6, hold=other, method=METHOD)
    out = {}
    for rid in [r for r in ROWS if r.startswith("ch7.eq7_1.")]:
        q0 = quantity(inputs, rid)
        q1 = float(ROWS[rid].quantity(f_other.zpk))
        out[rid] = (q1 - q0) / q0
    return out


def hold_table(inputs: Inputs) -> pd.DataFrame:
    """:func:`hold_sensitivity` as a page table: each Eq 7.1 factor and how far the other hold moves it (%)."""
    sens = hold_sensitivity(inputs)
    return pd.DataFrame(
        {"factor of Eq 7.1": [r.removeprefix("ch7.eq7_1.") for r in sens],
         "printed": [f"{true_value(inputs, r):.6g}" for r in sens],
         "moved by the other hold": [f"{100 * v:+.0f} %" for v in sens.values()]}
    ).set_index("factor of Eq 7.1")  # fmt: skip


def hold_phase_lag(inputs: Inputs, omegas: tuple[float, ...] = (50.0, 100.0, 212.0, 368.0)) -> pd.DataFrame:
    """The half-sample lag a fit with the wrong hold absorbs: extra phase of the other-hold fit of Fig 7.2 (deg).

    A staircase input (zero-order hold) lags the line through its samples (first-order
    hold) by half a sample, ``dt / 2``. A fit that assumes the other hold sees the input
    shifted by that much and moves its poles and zeros to supply (or remove) the phase
    ``w dt / 2``. Per frequency ``w`` (rad/s; 212 and 368 are the two pairs of Eq 7.1): the
    phase of the other-hold fit minus that of the true model (Eq 7.1 normalised), and
    ``w dt / 2``.
    """
    e = experiment(inputs, "fig7_2")["alpha"]
    other = "foh" if e.hold == "zoh" else "zoh"
    f_other = ident.fit_tf(e, 1, 6, hold=other, method=METHOD)
    true = S.normalised(models.G_alpha())
    dt = float(inputs.surrogate_dt)
    rows = []
    for w in omegas:
        p_true = float(np.angle(control.evalfr(true, 1j * w)))
        p_fit = float(np.angle(control.evalfr(f_other.sys, 1j * w)))
        extra = (p_fit - p_true + math.pi) % (2 * math.pi) - math.pi
        rows.append({"ω (rad/s)": f"{w:g}", f"{other} fit's extra phase (deg)": f"{math.degrees(extra):.1f}",
                     "half-sample lag ω dt/2 (deg)": f"{math.degrees(w * dt / 2):.1f}"})  # fmt: skip
    return pd.DataFrame(rows).set_index("ω (rad/s)")


# --------------------------------------------------------------------------- page helpers


def chain_traces(inputs: Inputs) -> dict[str, np.ndarray]:
    """Model traces of Fig 7.3: the identified chain's output after each block."""
    f = fit(inputs, "fig7_3")
    return dict(zip(CHAIN_TRACES, f.outputs(), strict=True))


# ------------------------------------------------------------------------- §7.1.4: the cushion-craft dynamics left out


def g_ch_at_encounter(inputs: Inputs) -> complex:
    """``G_ch(j w_e)``: the identified cushion-craft dynamics (75 rad/s, 0.7; §7.1.6) at the 10 ft waves' encounter.

    §7.1.4 calls ``G_ch`` insignificant and leaves it out of the loop; ``w_e = 2 pi V / lambda``
    at the page's arm speed and wavelength (the thesis prints no arm speed).
    """
    w_e = heave.encounter_frequency(inputs.arm_speed_ft_s, inputs.wavelength_ft)
    g = models.G_ch(constants.get("craft_cushion_wn_rad_s"), constants.get("craft_cushion_zeta"))
    return complex(control.evalfr(g, 1j * w_e))


def eq_7_1_order() -> int:
    """The order of Eq 7.1's denominator as printed (§7.1.1 calls it a 6th order model)."""
    return len(np.trim_zeros(np.asarray(models.G_alpha().den[0][0], dtype=float), "f")) - 1


LEDGER.register("ch7.s7_1_4.G_ch.gain_10ft", lambda inputs: abs(g_ch_at_encounter(inputs)))
LEDGER.register("ch7.s7_1_4.G_ch.phase_10ft", lambda inputs: math.degrees(float(np.angle(g_ch_at_encounter(inputs)))))
LEDGER.register("ch7.eq7_1.order", lambda inputs: float(eq_7_1_order()))
