"""Appendices C and F, Eq 7.9: the compressible heave model, derived symbolically with sympy.

Appendix C linearises the cushion's mass balance (C1-C3) with the Bernoulli
inflow from the loop (C4-C9), the leakage outflow under the skirt (C10-C18), the
cushion volume over the wave (C19-C21) and the adiabatic density change
(C22-C23), and with ``A_e Delta P_c = m Delta h''`` arrives at the heave transfer
function ``Delta h / Delta h_w`` (C26). :func:`derive` repeats every step with
sympy, from the definitions rather than from the printed intermediate results,
so each printed equation can be compared with what its own definitions give
(:func:`misprints`). :func:`f1_from_c26` shows that Appendix F's Eq F.1 (and
hence Eq 7.9) is the derived C26 in the long-wave limit with

* ``C_B = rho c^2 / V_c = gamma (P_c + P_A) / V_c`` (adiabatic stiffness),
* ``R = 1/(C_PL - C_qi) - C_Pc`` (fan conductance less the outflow's pressure sensitivity),
* ``G = C_o V_o L_p`` (leakage parameter; ``L`` of C14-C26 must be the cushion
  *perimeter* for the static gain to be one).

:func:`physical_parameters` maps a printed characteristic equation (Eq 7.10)
back onto ``C_B, R, G`` and :func:`cushion_volume` turns ``C_B`` into a volume.
:func:`froude_exponents` does §2.3.1's scaling argument by dimensional analysis.
:func:`blade_angle_channel` adds the control input that Appendix C leaves out, a blade
angle that shifts the fan characteristic, and gives its transfer functions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

import numpy as np
import pandas as pd
import sympy as sp

__all__ = [
    "SYMBOLS",
    "Derivation",
    "derive",
    "c26_as_printed",
    "f1",
    "eq_7_9_as_printed",
    "f1_from_c26",
    "misprints",
    "wave_factors",
    "PhysicalParameters",
    "physical_parameters",
    "cushion_volume",
    "adiabatic_stiffness",
    "froude_exponents",
    "blade_angle_channel",
]

_names = (
    "s m A_e V_c rho c gamma P_c P_A C_PL C_qi C_Pc C_o V_o L L_p B_c lam C_hw1 C_hw2 "
    "A_i C_i Q_i A_o C_B R G K_D A_d B C"
)
SYMBOLS: dict[str, sp.Symbol] = {n: sp.Symbol("lambda" if n == "lam" else n, positive=True) for n in _names.split()}
"""The symbols of Appendix C and F by name (all positive reals; ``C_PL`` enters only through ``C_PL - C_qi``)."""
_S = SYMBOLS


@dataclass(frozen=True)
class Derivation:
    """The steps of Appendix C as sympy expressions (Laplace domain, perturbations)."""

    dV_o_dP_c: sp.Expr
    """C13: ``dV_o/dP_c`` from ``V_o = (2 P_c/rho)^1/2`` (C12)."""
    C_Pc: sp.Expr
    """C18: outflow sensitivity to cushion pressure, ``C_o A_o dV_o/dP_c``."""
    C_qi: sp.Expr
    """C4: ``d(P_L - P_c)/dQ_i`` of the Bernoulli inflow."""
    C_PL: sp.Expr
    """C7: slope of the fan/loop characteristic C5, ``dP_L/dQ_i``."""
    drho_dP: sp.Expr
    """C23: ``d rho / d P`` of the adiabatic law C22 (``1/c^2``), at absolute pressure ``P_c + P_A``."""
    c_squared: sp.Expr
    """``c^2`` that C23 implies: ``gamma (P_c + P_A) / rho``."""
    C_hw1: sp.Expr
    """C15-C17: the wave factor of the leakage area, perimeter integral of ``cos(2 pi x / lambda)``."""
    C_hw2: sp.Expr
    """C20: the wave factor of the cushion volume, ``B_c`` times the length integral."""
    mass_balance: sp.Expr
    """C25 rearranged: ``Delta P_c (...) - Delta h_w (...) + (...) Delta h`` (= 0)."""
    transfer_function: sp.Expr
    """C26 derived: ``Delta h / Delta h_w (s)``."""


@cache
def derive() -> Derivation:
    """Appendix C from its definitions (C1-C25) to the heave transfer function C26, with sympy."""
    s, m, A_e, V_c, rho, gamma = (_S[k] for k in ("s", "m", "A_e", "V_c", "rho", "gamma"))
    P_c, P_A, C_o, V_o, L, B_c, lam = (_S[k] for k in ("P_c", "P_A", "C_o", "V_o", "L", "B_c", "lam"))
    C_PL, C_qi, C_Pc, A_o = (_S[k] for k in ("C_PL", "C_qi", "C_Pc", "A_o"))
    A_i, C_i, Q_i, K_D, A_d, B, C = (_S[k] for k in ("A_i", "C_i", "Q_i", "K_D", "A_d", "B", "C"))
    Pc, Q, P = sp.symbols("P_c_var Q_var P_var", positive=True)
    x = sp.Symbol("x", real=True)

    # C12-C13: leakage velocity and its pressure sensitivity
    dVo = sp.diff(sp.sqrt(2 * Pc / rho), Pc).subs(Pc, P_c)
    # C4: Bernoulli inflow, P_L - P_c = rho Q^2 / (2 (A_i C_i)^2)
    cqi = sp.diff(rho * Q**2 / (2 * (A_i * C_i) ** 2), Q).subs(Q, Q_i)
    # C5-C7: fan characteristic at the loop
    cpl = sp.diff(sp.Symbol("A_fan") + B * Q + (C - K_D * rho / (2 * A_d**2)) * Q**2, Q).subs(Q, Q_i)
    # C22-C23: P / rho^gamma = const through the operating point (P_c + P_A, rho)
    rho_of_P = rho * (P / (P_c + P_A)) ** (1 / gamma)
    drho = sp.simplify(sp.diff(rho_of_P, P).subs(P, P_c + P_A))
    c2 = sp.simplify(1 / drho)
    # C15-C17: perimeter of an L x B_c rectangle; wave xi = dh_w cos(2 pi x/lambda) (the part that survives)
    wave = sp.cos(2 * sp.pi * x / lam)
    sides = 2 * sp.integrate(wave, (x, -L / 2, L / 2))
    ends = 2 * B_c * wave.subs(x, L / 2)
    chw1 = sp.simplify(sides + ends)
    # C19-C20: cushion volume over the wave
    chw2 = sp.simplify(B_c * sp.integrate(wave, (x, -L / 2, L / 2)))

    dPc, dh, dhw = sp.symbols("DeltaP_c Deltah Deltah_w")
    C_hw1, C_hw2 = _S["C_hw1"], _S["C_hw2"]
    dQi = dPc / (C_PL - C_qi)  # C9
    dQo = C_o * V_o * (L * dh - C_hw1 * dhw) + C_Pc * dPc  # C18 (L: the perimeter of A_o = L h)
    dVc_dot = s * (A_e * dh - C_hw2 * dhw)  # C21
    drho_dot = s * dPc * drho  # C23: Delta rho' = Delta P_c' / c^2
    balance = sp.expand(dQi - dQo - dVc_dot - V_c / rho * drho_dot)  # C3 = 0
    force = sp.Eq(A_e * dPc, m * s**2 * dh)  # A_e Delta P_c = m Delta h''
    sol = sp.solve([balance, force], [dPc, dh], dict=True)[0]
    tf = sp.simplify(sol[dh] / dhw)
    return Derivation(
        dV_o_dP_c=dVo,
        C_Pc=C_o * A_o * dVo,
        C_qi=cqi,
        C_PL=cpl,
        drho_dP=drho,
        c_squared=c2,
        C_hw1=chw1,
        C_hw2=chw2,
        mass_balance=balance,
        transfer_function=tf,
    )


def _poly_ratio(num: sp.Expr, den: sp.Expr) -> sp.Expr:
    return num / den


def c26_as_printed() -> sp.Expr:
    """Eq C26 exactly as printed (its left side, printed ``Delta h_w/Delta h_w``, read as ``Delta h/Delta h_w``)."""
    s, m, A_e, V, rho, c = (_S[k] for k in ("s", "m", "A_e", "V_c", "rho", "c"))
    C_Pc, C_PL, C_qi, C_o, V_o, L, C_hw1, C_hw2 = (
        _S[k] for k in ("C_Pc", "C_PL", "C_qi", "C_o", "V_o", "L", "C_hw1", "C_hw2")
    )
    num = C_hw2 * s + C_o * V_o * C_hw1
    den = m * V / (rho * A_e * c**2) * s**3 + m / A_e * (C_Pc - 1 / (C_PL - C_qi)) ** 2 * s**2 + A_e * s + C_o * V_o * L
    return _poly_ratio(num, den)


def f1() -> sp.Expr:
    """Eq F.1: ``(A_e s + G) / (m/(C_B A_e) s^3 - m R/A_e s^2 + A_e s + G)``."""
    s, m, A_e, C_B, R, G = (_S[k] for k in ("s", "m", "A_e", "C_B", "R", "G"))
    return _poly_ratio(A_e * s + G, m / (C_B * A_e) * s**3 - m * R / A_e * s**2 + A_e * s + G)


def eq_7_9_as_printed() -> sp.Expr:
    """Eq 7.9 as printed: ``C_B A_e/m (A_e s + G) / (s^3 - C_B R s^2 + C_B A_e/m s + C_B A_e G/m)``."""
    s, m, A_e, C_B, R, G = (_S[k] for k in ("s", "m", "A_e", "C_B", "R", "G"))
    k = C_B * A_e / m
    return _poly_ratio(k * (A_e * s + G), s**3 - C_B * R * s**2 + k * s + k * G)


def f1_from_c26() -> dict[str, object]:
    """The substitutions that turn the derived C26 into F.1, and the check that they do.

    Returns
    -------
    dict
        ``"C_B"``, ``"R"``, ``"G"``: the F.1 parameters in Appendix C's terms;
        ``"C_hw1_long_wave"``, ``"C_hw2_long_wave"``: the wave factors as
        ``lambda -> infinity`` (the perimeter ``2(L + B_c)`` and the area ``L B_c``);
        ``"difference"``: derived C26 with ``C_hw2 = A_e``, ``C_hw1 = L`` and the
        three substitutions, minus F.1, simplified (0: they agree).
    """
    d = derive()
    rho, V_c, C_PL, C_qi, C_Pc, C_o, V_o, L = (_S[k] for k in ("rho", "V_c", "C_PL", "C_qi", "C_Pc", "C_o", "V_o", "L"))
    A_e, C_B, R, G, lam = (_S[k] for k in ("A_e", "C_B", "R", "G", "lam"))
    C_hw1, C_hw2 = _S["C_hw1"], _S["C_hw2"]
    subs = {C_B: d.c_squared * rho / V_c, R: 1 / (C_PL - C_qi) - C_Pc, G: C_o * V_o * L}
    tf = d.transfer_function.subs({C_hw2: A_e, C_hw1: L})
    diff = sp.simplify(sp.together(tf - f1().subs(subs)))
    return {
        "C_B": subs[C_B],
        "R": subs[R],
        "G": subs[G],
        "C_hw1_long_wave": sp.limit(d.C_hw1, lam, sp.oo),
        "C_hw2_long_wave": sp.limit(d.C_hw2, lam, sp.oo),
        "difference": diff,
    }


def misprints() -> pd.DataFrame:
    """Printed equations of Appendix C against what their own definitions give (sympy).

    Columns: ``printed``, ``derived`` (LaTeX), ``agree`` (``simplify(printed - derived) == 0``),
    ``note``. The derived C26 coefficients are normalised like the printed C26
    (its ``s`` coefficient is ``A_e``), with ``c^2 = gamma (P_c + P_A)/rho``.
    """
    d = derive()
    P_c, rho, gamma, P_A = _S["P_c"], _S["rho"], _S["gamma"], _S["P_A"]
    s, m, A_e, V, c, L, B_c, lam = (_S[k] for k in ("s", "m", "A_e", "V_c", "c", "L", "B_c", "lam"))
    C_Pc, C_PL, C_qi = _S["C_Pc"], _S["C_PL"], _S["C_qi"]
    x = sp.Symbol("x", real=True)
    poly = sp.Poly(sp.expand(sp.fraction(sp.together(d.transfer_function))[1]), s)
    norm = poly.coeff_monomial(s) / A_e
    on_c = {c: sp.sqrt(d.c_squared)}
    rows = [
        (
            "C13",
            1 / (rho * sp.sqrt(2 * P_c)),
            d.dV_o_dP_c,
            "dV_o/dP_c of V_o = (2 P_c/rho)^1/2: rho belongs under the root, (2 rho P_c)^-1/2 (also in C_Pc)",
        ),
        (
            "C23",
            (gamma * sp.sqrt((P_c + P_A) / rho)) ** 2,
            d.c_squared,
            "c^2 of the adiabatic law C22: gamma belongs under the root, c = [gamma (P_c + P_A)/rho]^1/2",
        ),
        (
            "C15-C17",
            sp.integrate(sp.cos(2 * sp.pi * x / lam), (x, -L / 2, L / 2)) + 2 * B_c * sp.cos(sp.pi * L / lam),
            d.C_hw1,
            "wave factor of the leakage area over the perimeter: both long sides count (factor 2 on the integral)",
        ),
        ("C20", d.C_hw2, B_c * lam / sp.pi * sp.sin(sp.pi * L / lam), "wave factor of the cushion volume: agrees"),
        (
            "C26, s^3",
            (m * V / (rho * A_e * c**2)).subs(on_c),
            sp.simplify(poly.coeff_monomial(s**3) / norm),
            "agrees (C24 prints V/rho_c for V_c/(rho c^2), C25 prints s^2 for s)",
        ),
        (
            "C26, s^2",
            m / A_e * (C_Pc - 1 / (C_PL - C_qi)) ** 2,
            sp.simplify(poly.coeff_monomial(s**2) / norm),
            "the bracket is not squared: C25 has it to the first power",
        ),
        ("C26, s^0", _S["C_o"] * _S["V_o"] * L, sp.simplify(poly.coeff_monomial(1) / norm), "agrees"),
    ]
    out = []
    for eq, pr, de, note in rows:
        agree = sp.simplify(pr - de) == 0
        out.append(
            {"equation": eq, "printed": sp.latex(pr), "derived": sp.latex(de), "agree": bool(agree), "note": note}
        )
    return pd.DataFrame(out).set_index("equation")


def wave_factors(length_m: float, width_m: float, wavelength_m: float) -> tuple[float, float]:
    """``(C_hw1, C_hw2)`` of C17 and C20 for an ``L x B_c`` rectangular cushion on a sine wave of ``lambda``.

    ``C_hw1 = 2 (lambda/pi) sin(pi L/lambda) + 2 B_c cos(pi L/lambda)`` (m; tends to the
    perimeter ``2(L + B_c)`` for long waves) and ``C_hw2 = B_c (lambda/pi) sin(pi L/lambda)``
    (m^2; tends to the area ``L B_c``).
    """
    for n, v in (("length_m", length_m), ("width_m", width_m), ("wavelength_m", wavelength_m)):
        if not math.isfinite(v) or v <= 0:
            raise ValueError(f"{n} must be finite and positive, got {v!r}")
    k = math.pi * length_m / wavelength_m
    side = wavelength_m / math.pi * math.sin(k)
    return 2 * side + 2 * width_m * math.cos(k), width_m * side


@dataclass(frozen=True)
class PhysicalParameters:
    """``C_B`` (Pa/m^3), ``R`` (m^3/(s Pa)) and ``G`` (m^2/s) of Eq 7.9 / F.1 that give a characteristic equation."""

    C_B: float
    R: float
    G: float
    area_m2: float
    mass_kg: float
    form: str


def physical_parameters(char_poly: object, area_m2: float, mass_kg: float, *, form: str = "F.1") -> PhysicalParameters:
    """Invert the denominator of Eq 7.9 for ``C_B, R, G``, given ``A_e`` and ``m``.

    ``form="F.1"``: ``s^3 - C_B R s^2 + C_B A_e^2/m s + C_B A_e G/m`` (F.1 times
    ``C_B A_e/m``); ``form="7.9"``: Eq 7.9 as printed, whose ``s`` coefficient is
    ``C_B A_e/m``.

    Raises
    ------
    ValueError
        for a polynomial that is not a monic-normalisable cubic with positive
        ``s`` and constant coefficients, a non-positive area or mass, or an unknown form.
    """
    try:
        c = np.asarray(char_poly, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"char_poly must be a cubic's four finite coefficients, got {char_poly!r}") from None
    if c.shape != (4,) or not np.all(np.isfinite(c)) or c[0] == 0:
        raise ValueError(f"char_poly must be a cubic's four finite coefficients, got {c.tolist()}")
    c = c / c[0]
    if c[2] <= 0 or c[3] <= 0:
        raise ValueError(f"the s and constant coefficients must be positive, got {c.tolist()}")
    a = _pos("area_m2", area_m2)
    mm = _pos("mass_kg", mass_kg)
    if form == "F.1":
        cb = c[2] * mm / a**2
    elif form == "7.9":
        cb = c[2] * mm / a
    else:
        raise ValueError(f"form must be 'F.1' or '7.9', got {form!r}")
    return PhysicalParameters(C_B=cb, R=-c[1] / cb, G=c[3] * mm / (cb * a), area_m2=a, mass_kg=mm, form=form)


def _pos(name: str, v: float) -> float:
    v = float(v)
    if not math.isfinite(v) or v <= 0:
        raise ValueError(f"{name} must be finite and positive, got {v!r}")
    return v


def adiabatic_stiffness(volume_m3: float, p_c_pa: float, p_atm_pa: float, gamma: float = 1.4) -> float:
    """``C_B = gamma (P_c + P_A) / V_c`` (Pa/m^3), §2.3.1 and Appendix F."""
    return _pos("gamma", gamma) * _pos("P_c + P_A", p_c_pa + p_atm_pa) / _pos("volume_m3", volume_m3)


def cushion_volume(c_b: float, p_c_pa: float, p_atm_pa: float, gamma: float = 1.4) -> float:
    """The cushion volume ``V_c = gamma (P_c + P_A) / C_B`` (m^3) that an adiabatic stiffness implies."""
    return adiabatic_stiffness(1.0, p_c_pa, p_atm_pa, gamma) / _pos("c_b", c_b)


def froude_exponents(atmosphere_scaled: bool = False) -> dict[str, sp.Rational]:
    """§2.3.1 by dimensional analysis: how ``C_B`` must and does scale with the length scale.

    Under Froude scaling (same ``g``, same air density) a length scales as
    ``n = l_f/l_m``, a time as ``n^1/2``, a pressure as ``n`` and a mass as ``n^3``.
    The ``s^3`` and ``s`` terms of F.1 balance only if ``C_B`` scales as ``n^-2``
    (``"required"``); ``C_B = gamma (P_c + P_A)/V_c`` with an unscaled atmosphere
    (``P_A >> P_c``) scales as ``n^-3`` (``"actual"``). ``"error"`` is the
    exponent of ``n`` in (model's actual ``C_B``)/(correctly scaled ``C_B``).

    Raises
    ------
    ValueError
        if ``atmosphere_scaled`` is not a bool.
    """
    if not isinstance(atmosphere_scaled, bool | np.bool_):
        raise ValueError(f"atmosphere_scaled must be True or False, got {atmosphere_scaled!r}")
    e = sp.Symbol("e_CB")
    e_m, e_A, e_s, e_V = sp.Integer(3), sp.Integer(2), sp.Rational(-1, 2), sp.Integer(3)
    # [m/(C_B A_e) s^3] = [A_e s]  (exponents of n)
    required = sp.solve(sp.Eq(e_m - e - e_A + 3 * e_s, e_A + e_s), e)[0]
    e_p = sp.Integer(1) if atmosphere_scaled else sp.Integer(0)
    actual = e_p - e_V
    # going from full scale down to the model multiplies C_B by n^-(exponent)
    error = -(actual - required)
    return {"required": required, "actual": actual, "error": error}


@cache
def blade_angle_channel() -> dict[str, object]:
    """The control channel of the heave model: a blade angle that shifts the fan characteristic C5.

    Appendix C's derivation has the waves as its only input. A change of blade
    angle moves the fan characteristic at fixed flow by ``C_alpha`` per unit angle
    (Eq B7's ``Delta P_f / Delta alpha``), so C6 becomes
    ``Delta P_L = C_PL Delta Q_i + C_alpha Delta alpha`` and C9
    ``Delta Q_i = (Delta P_c - C_alpha Delta alpha)/(C_PL - C_qi)``. The mass balance is
    otherwise that of :func:`derive`.

    Returns
    -------
    dict
        ``"heave"``: ``Delta h / Delta alpha`` (free craft, no waves); ``"locked"``:
        ``Delta P_c / Delta alpha`` with the craft held (``Delta h = Delta h_w = 0``);
        ``"heave_f1"``, ``"locked_f1"``: the same in Eq F.1's parameters with
        ``q_alpha = C_alpha / (C_qi - C_PL)``, the inflow per unit angle,
        ``q_alpha / (m/(C_B A_e) s^3 - m R/A_e s^2 + A_e s + G)`` and
        ``q_alpha C_B / (s - C_B R)``; ``"same_denominator"``: whether ``"heave"``
        has the denominator of C26 (the characteristic equation is the plant's, whichever
        the input); ``"difference"``: ``"heave"`` and ``"locked"`` minus their F.1 forms
        with :func:`f1_from_c26`'s substitutions, simplified (both 0).
    """
    d = derive()
    s, m, A_e, rho, V_c = (_S[k] for k in ("s", "m", "A_e", "rho", "V_c"))
    C_PL, C_qi, C_Pc, C_o, V_o, L = (_S[k] for k in ("C_PL", "C_qi", "C_Pc", "C_o", "V_o", "L"))
    C_B, R, G = (_S[k] for k in ("C_B", "R", "G"))
    c_alpha, q_alpha = sp.symbols("C_alpha q_alpha", positive=True)
    dPc, dh, dhw, dalpha = sp.symbols("DeltaP_c Deltah Deltah_w Deltaalpha")
    balance = (d.mass_balance - c_alpha * dalpha / (C_PL - C_qi)).subs(dhw, 0)
    sol = sp.solve([balance, sp.Eq(A_e * dPc, m * s**2 * dh)], [dPc, dh], dict=True)[0]
    heave = sp.simplify(sol[dh] / dalpha)
    locked = sp.simplify(sp.solve(balance.subs(dh, 0), dPc)[0] / dalpha)
    heave_f1 = q_alpha / (m / (C_B * A_e) * s**3 - m * R / A_e * s**2 + A_e * s + G)
    locked_f1 = q_alpha * C_B / (s - C_B * R)
    subs = {C_B: d.c_squared * rho / V_c, R: 1 / (C_PL - C_qi) - C_Pc, G: C_o * V_o * L}
    subs[q_alpha] = c_alpha / (C_qi - C_PL)
    c26_den = sp.fraction(sp.together(d.transfer_function))[1]
    heave_den = sp.fraction(sp.together(heave))[1]
    return {
        "heave": heave,
        "locked": locked,
        "heave_f1": heave_f1,
        "locked_f1": locked_f1,
        "same_denominator": sp.simplify(sp.cancel(heave_den / c26_den)).free_symbols.isdisjoint({s}),
        "difference": (
            sp.simplify(sp.together(heave - heave_f1.subs(subs))),
            sp.simplify(sp.together(locked - locked_f1.subs(subs))),
        ),
    }
