"""The surrogate ledger rows of Chapter 7: what each reads from its fit, its tolerance, its identifiability.

Each row of :data:`ROWS` names the fit it reads (:func:`hoverlib.chapters.ch7.surrogates.fit`)
and the quantity of the fitted model it is, read from the fit's factored form
(``.zpk``); :func:`quantity` rebuilds it and the ledger compares it with the printed
number. A surrogate row shows identifiability, never agreement with the thesis's
experiment.

Tolerances
----------
A surrogate row's tolerance is ``z s / |thesis value|`` with ``s`` the standard
deviation of the rebuilt quantity from the fit's covariance (Gauss-Newton, noise
from the residuals; :attr:`hoverlib.ident.FitResult.cov`, delta method
:func:`hoverlib.ident.uncertainty.delta_method`) at the ledger seed, and ``z = 2.576``:
**99 % coverage** (two-sided, normal). :func:`tolerance` computes it;
``tests/chapters/test_ch7.py`` checks the stored value against it, and a slow
test (``HOVERLIB_SLOW=1``) cross-checks the covariance against 20 seeds.

A parameter is **identifiable** from the described experiment when its
Cramér-Rao relative standard deviation at the true model (:func:`cramer_rao_sd`)
is at most :data:`IDENTIFIABLE_RSD`; otherwise the row is *not identifiable*, and
:func:`identifiable_noise` gives the noise level at which it would become
identifiable (the bound scales linearly with the noise level). :func:`identifiability`
tabulates and draws the bound for a list of rows (:data:`NOT_IDENTIFIABLE`: the rows the
ledger judges not identifiable).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass

import control
import numpy as np
import pandas as pd

from hoverlib import ident, lti
from hoverlib.chapters.ch7.inputs import LEDGER, Inputs
from hoverlib.chapters.ch7.surrogates import experiment, fit
from hoverlib.craft import surrogate as S
from hoverlib.lti.factors import ZPK, Printed
from hoverlib.thesis import models

__all__ = [
    "COVERAGE",
    "Z_COVERAGE",
    "IDENTIFIABLE_RSD",
    "Row",
    "ROWS",
    "NOT_IDENTIFIABLE",
    "rise_time_63",
    "zeta_of",
    "quantity",
    "rebuilt_sd",
    "tolerance",
    "cramer_rao_sd",
    "true_value",
    "identifiable_noise",
    "Identifiability",
    "identifiability",
]

#: Coverage of every surrogate tolerance (two-sided, normal approximation) and its quantile.
COVERAGE = 0.99
Z_COVERAGE = 2.576
#: Largest Cramér-Rao relative standard deviation of an identifiable parameter.
IDENTIFIABLE_RSD = 0.10


def rise_time_63(sys: control.TransferFunction, t_max: float = 2.0, n: int = 20001) -> float:
    """Time at which the unit-step response of ``sys`` first reaches 63.2 % of its final value.

    Raises
    ------
    ValueError
        if ``sys`` is not asymptotically stable or has a zero static gain (no final value
        to rise to), ``t_max`` is not positive and finite, ``n`` is below 2, or the
        response does not reach 63.2 % within ``t_max``.
    """
    if not (isinstance(t_max, (int, float, np.floating)) and math.isfinite(t_max) and t_max > 0):
        raise ValueError(f"t_max must be positive and finite (s), got {t_max!r}")
    if not (isinstance(n, (int, np.integer)) and n >= 2):
        raise ValueError(f"n must be an integer of at least 2 samples, got {n!r}")
    poles = control.poles(sys)
    if poles.size and not np.all(np.real(poles) < 0):
        raise ValueError(f"sys is not asymptotically stable (poles {np.round(poles, 4).tolist()}): no final value")
    final = float(np.real(control.dcgain(sys)))
    if not (math.isfinite(final) and final != 0):
        raise ValueError(f"sys has static gain {final!r}: a 63 % rise time needs a finite non-zero final value")
    t = np.linspace(0.0, t_max, n)
    y = lti.step(sys, t)
    target = (1 - math.exp(-1)) * final
    above = np.nonzero(y * np.sign(final) >= target * np.sign(final))[0]
    if above.size == 0:
        raise ValueError(f"step response does not reach 63.2 % of {final:g} within {t_max} s")
    i = int(above[0])
    if i == 0:
        return 0.0
    y0, y1 = y[i - 1], y[i]
    return float(t[i - 1] + (t[i] - t[i - 1]) * (target - y0) / (y1 - y0))


@dataclass(frozen=True)
class Row:
    """A surrogate ledger row: the fit it reads, the quantity of the model, and the true model.

    ``quantity`` takes the fitted model (:class:`~hoverlib.lti.factors.ZPK`, or the list of block
    ZPKs of a chain); ``truth`` gives the model the surrogate was simulated from (from the
    page's inputs), in the fit's form, for the Cramér-Rao bound (None where the truth has
    another structure).
    """

    fit: tuple
    quantity: Callable[[object], float]
    truth: Callable[[Inputs], object] | None = None


def _pr(m) -> Printed:
    return m.printed()


def _quads(m, n_real_kept: int) -> list[tuple[float, float]]:
    return _pr(m).pole_quadratics(n_real_kept)


def _zero_mags(m) -> np.ndarray:
    return np.sort(np.abs(np.asarray(m.zeros, dtype=complex)))


def _pair_quad(p: np.ndarray) -> tuple[float, float]:
    return float(np.real(-(p[0] + p[1]))), float(np.real(p[0] * p[1]))


def _poles_by_size(m) -> np.ndarray:
    p = np.asarray(m.poles, dtype=complex)
    return p[np.argsort(np.abs(p))]


def _truth(name: str, trace: str | None = None):
    def get(inputs: Inputs):
        e = experiment(inputs, name)
        return e.true_model[trace or e.names[0]]

    return get


def _chain_truth(inputs: Inputs):
    return [S.normalised(models.G_alpha()), S.normalised(models.G_alphaL()), S.normalised(models.G_LC())]


ROWS: dict[str, Row] = {
    "ch7.eq7_1.zero": Row(("fig7_2",), lambda m: _pr(m).real_zeros[0], _truth("fig7_2")),
    "ch7.eq7_1.pole_real_1": Row(("fig7_2",), lambda m: _pr(m).real_poles[0], _truth("fig7_2")),
    "ch7.eq7_1.pole_real_2": Row(("fig7_2",), lambda m: _pr(m).real_poles[-1], _truth("fig7_2")),
    "ch7.eq7_1.quad_1_s": Row(("fig7_2",), lambda m: _quads(m, 2)[1][0], _truth("fig7_2")),
    "ch7.eq7_1.quad_1_const": Row(("fig7_2",), lambda m: _quads(m, 2)[1][1], _truth("fig7_2")),
    "ch7.eq7_1.quad_2_s": Row(("fig7_2",), lambda m: _quads(m, 2)[0][0], _truth("fig7_2")),
    "ch7.eq7_1.quad_2_const": Row(("fig7_2",), lambda m: _quads(m, 2)[0][1], _truth("fig7_2")),
    # Eqs 7.2-7.3 (chain: m is the list of block ZPKs)
    "ch7.eq7_2.zero_real": Row(("fig7_3",), lambda m: _zero_mags(m[1])[1], _chain_truth),
    "ch7.eq7_2.zero_quad_s": Row(("fig7_3",), lambda m: _zero_mags(m[1])[0] + _zero_mags(m[1])[2], _chain_truth),
    "ch7.eq7_2.zero_quad_const": Row(("fig7_3",), lambda m: _zero_mags(m[1])[0] * _zero_mags(m[1])[2], _chain_truth),
    "ch7.eq7_2.zero_slow": Row(("fig7_3",), lambda m: _zero_mags(m[1])[0], _chain_truth),
    "ch7.eq7_2.pole_real": Row(("fig7_3",), lambda m: abs(_poles_by_size(m[1])[0]), _chain_truth),
    "ch7.eq7_2.pole_quad_s": Row(("fig7_3",), lambda m: _pair_quad(_poles_by_size(m[1])[1:])[0], _chain_truth),
    "ch7.eq7_2.pole_quad_const": Row(("fig7_3",), lambda m: _pair_quad(_poles_by_size(m[1])[1:])[1], _chain_truth),
    "ch7.eq7_3.zero": Row(("fig7_3",), lambda m: float(np.abs(m[2].zeros[0])), _chain_truth),
    "ch7.eq7_3.pole_quad_s": Row(("fig7_3",), lambda m: _pair_quad(np.asarray(m[2].poles))[0], _chain_truth),
    "ch7.eq7_3.pole_quad_const": Row(("fig7_3",), lambda m: _pair_quad(np.asarray(m[2].poles))[1], _chain_truth),
    "ch7.eq7_3.rise_time": Row(("fig7_3",), lambda m: rise_time_63(S.normalised(ZPK(*m[2]).tf())), _chain_truth),
    # Fig 7.4
    "ch7.fig7_4.tau_identified": Row(("fig7_3",), lambda m: rise_time_63(S.normalised(ZPK(*m[1]).tf()
                                                                                      * ZPK(*m[2]).tf()))),
    "ch7.fig7_4.tau_first_order": Row(("fig7_4",), lambda m: 1.0 / _pr(m).real_poles[0]),
    # Eq 7.11, 7.12, 7.15, 7.16, 7.17
    "ch7.eq7_11.quad_s": Row(("fig7_9",), lambda m: _pr(m).pole_quadratics()[0][0], _truth("fig7_9")),
    "ch7.eq7_11.quad_const": Row(("fig7_9",), lambda m: _pr(m).pole_quadratics()[0][1], _truth("fig7_9")),
    # §7.1.3's "same procedure as before" read as the same record: the flat plate fitted to the Fig 7.7a record
    "ch7.eq7_11.same_record.quad_const": Row(("fig7_7_flat", "height"), lambda m: _pr(m).pole_quadratics()[0][1]),
    "ch7.eq7_12.lag_pole": Row(("fig7_11",), lambda m: _pr(m).real_poles[0], _truth("fig7_11")),
    "ch7.eq7_12.quad_s": Row(("fig7_11",), lambda m: _quads(m, 1)[0][0], _truth("fig7_11")),
    "ch7.eq7_12.quad_const": Row(("fig7_11",), lambda m: _quads(m, 1)[0][1], _truth("fig7_11")),
    "ch7.fig7_15.quad_s": Row(("fig7_14", "A"), lambda m: _pr(m).pole_quadratics()[0][0]),
    "ch7.fig7_15.quad_const": Row(("fig7_14", "A"), lambda m: _pr(m).pole_quadratics()[0][1]),
    "ch7.fig7_13.quad_s_start": Row(("fig7_14", "start"), lambda m: _pr(m).pole_quadratics()[0][0]),
    "ch7.fig7_13.quad_const_start": Row(("fig7_14", "start"), lambda m: _pr(m).pole_quadratics()[0][1]),
    "ch7.fig7_16.wn": Row(("fig7_16",), lambda m: math.sqrt(_pr(m).pole_quadratics()[0][1]), _truth("fig7_16")),
    "ch7.fig7_16.zeta": Row(("fig7_16",), lambda m: zeta_of(_pr(m).pole_quadratics()[0]), _truth("fig7_16")),
    "ch7.fig7_17.wn": Row(("fig7_17",), lambda m: math.sqrt(_pr(m).pole_quadratics()[0][1]), _truth("fig7_17")),
    "ch7.fig7_17.zeta": Row(("fig7_17",), lambda m: zeta_of(_pr(m).pole_quadratics()[0]), _truth("fig7_17")),
}


def zeta_of(q: tuple[float, float]) -> float:
    """Damping ratio of the quadratic ``s^2 + b s + c`` given as ``(b, c)``: ``b / (2 sqrt(c))``.

    Raises
    ------
    ValueError
        unless ``q`` is two finite numbers with ``c > 0`` (a pair with a natural frequency).
    """
    b, c = _pair_coefficients(q)
    return b / (2 * math.sqrt(c))


def _pair_coefficients(q: object) -> tuple[float, float]:
    try:
        b, c = (float(v) for v in q)  # type: ignore[union-attr]
    except (TypeError, ValueError):
        raise ValueError(f"a quadratic s^2 + b s + c is given as (b, c), got {q!r}") from None
    if not (math.isfinite(b) and math.isfinite(c) and c > 0):
        raise ValueError(f"the quadratic s^2 + b s + c needs finite b and c > 0, got (b, c) = ({b!r}, {c!r})")
    return b, c


for _trace, _tag in {"height": "fig7_7a", "p_cushion": "fig7_7b", "acceleration": "fig7_7c"}.items():
    ROWS[f"ch7.eq7_10.{_tag}.pole_real"] = Row(("fig7_7", _trace), lambda m: _pr(m).real_poles[-1],
                                               _truth("fig7_7", _trace))  # fmt: skip
    ROWS[f"ch7.eq7_10.{_tag}.quad_s"] = Row(("fig7_7", _trace), lambda m: _quads(m, 1)[0][0], _truth("fig7_7", _trace))
    ROWS[f"ch7.eq7_10.{_tag}.quad_const"] = Row(("fig7_7", _trace), lambda m: _quads(m, 1)[0][1],
                                                _truth("fig7_7", _trace))  # fmt: skip


#: The not-identifiable rows the page tabulates and draws (:func:`identifiability`): the rows of Eqs 7.2,
#: 7.3 and 7.10 whose Cramér-Rao relative s.d. at the page's noise exceeds :data:`IDENTIFIABLE_RSD`, in
#: ledger order; the ledger judges one more so, ``ch7.eq7_2.zero_quad_s``, which the page leaves out.
NOT_IDENTIFIABLE = [
    "ch7.eq7_2.zero_real",
    "ch7.eq7_2.zero_quad_const",
    "ch7.eq7_2.pole_quad_s",
    "ch7.eq7_2.pole_quad_const",
    "ch7.eq7_3.zero",
    "ch7.eq7_3.pole_quad_s",
    "ch7.eq7_3.pole_quad_const",
    "ch7.eq7_10.fig7_7a.pole_real",
    "ch7.eq7_10.fig7_7b.pole_real",
    "ch7.eq7_10.fig7_7c.pole_real",
]


def _model(f) -> object:
    return f.zpk if isinstance(f, ident.FitResult) else f.zpks


def _row(row_id: str) -> Row:
    """The surrogate row ``row_id`` of :data:`ROWS`, or KeyError naming the nearest ids."""
    try:
        return ROWS[row_id]
    except (KeyError, TypeError):
        import difflib

        close = difflib.get_close_matches(str(row_id), list(ROWS), n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise KeyError(f"{row_id!r} is not a Chapter 7 surrogate ledger row{hint}") from None


def quantity(inputs: Inputs, row_id: str) -> float:
    """The rebuilt value of surrogate row ``row_id`` from ``inputs`` (read from ``.zpk``)."""
    row = _row(row_id)
    return float(row.quantity(_model(fit(inputs, *row.fit))))


def rebuilt_sd(inputs: Inputs, row_id: str) -> float:
    """Standard deviation of the rebuilt value from the fit's covariance (delta method)."""
    row = _row(row_id)
    return float(fit(inputs, *row.fit).sd(row.quantity))


def tolerance(inputs: Inputs, row_id: str, thesis_value: float) -> float:
    """The relative tolerance of a surrogate row: ``Z_COVERAGE`` sd over ``|thesis_value|``, 2 figures up.

    Raises
    ------
    KeyError
        for an unknown row.
    ValueError
        if ``thesis_value`` is zero or not finite (no relative tolerance).
    """
    if not (isinstance(thesis_value, (int, float, np.floating)) and math.isfinite(thesis_value) and thesis_value):
        raise ValueError(f"a relative tolerance needs a finite non-zero thesis value, got {thesis_value!r}")
    r = Z_COVERAGE * rebuilt_sd(inputs, row_id) / abs(thesis_value)
    e = math.floor(math.log10(r)) - 1
    return math.ceil(r / 10.0**e) * 10.0**e


@functools.cache
def _cramer_rao(inputs: Inputs, key: tuple, truth_of: str):
    return fit(inputs, *key).cramer_rao(ROWS[truth_of].truth(inputs))


@functools.cache
def cramer_rao_sd(inputs: Inputs, row_id: str) -> float:
    """Cramér-Rao standard deviation of the row's quantity at the true model, at the inputs' noise level."""
    row = _row(row_id)
    if row.truth is None:
        raise ValueError(f"row {row_id!r} has no true model of the fit's structure")
    first = next(r for r, v in ROWS.items() if v.fit == row.fit and v.truth is not None)
    return float(_cramer_rao(inputs, row.fit, first).sd(row.quantity))


def true_value(inputs: Inputs, row_id: str) -> float:
    """The row's quantity of the true model the surrogate was simulated from."""
    row = _row(row_id)
    if row.truth is None:
        raise ValueError(f"row {row_id!r} has no true model of the fit's structure")
    t = row.truth(inputs)
    m = [ZPK.from_tf(b) for b in t] if isinstance(t, list) else ZPK.from_tf(t)
    return float(row.quantity(m))


def identifiable_noise(inputs: Inputs, row_id: str) -> float:
    """Noise level (fraction of rms) at which the Cramér-Rao relative s.d. equals :data:`IDENTIFIABLE_RSD`.

    The Fisher information scales as one over the noise variance, so the bound's
    standard deviation is linear in the noise level.
    """
    rsd = cramer_rao_sd(inputs, row_id) / abs(true_value(inputs, row_id))
    return float(inputs.surrogate_noise) * IDENTIFIABLE_RSD / rsd


def _two_figures(x: float) -> str:
    """``x`` to two significant figures, written out (``2100``, ``0.0094``), never in e-notation."""
    return f"{float(f'{x:.2g}'):f}".rstrip("0").rstrip(".")


@dataclass(frozen=True)
class Identifiability:
    """The Cramér-Rao bound of some surrogate rows at the page's noise (:func:`identifiability`).

    ``true_value`` and ``rsd`` (relative s.d. at ``noise``) per row id, in the order given;
    the bound is linear in the noise level.
    """

    row_ids: tuple[str, ...]
    true_value: dict[str, float]
    rsd: dict[str, float]
    noise: float

    def table(self) -> pd.DataFrame:
        """Per row: true value, Cramér-Rao relative s.d., identifiable?, noise below which it becomes so."""
        out = []
        for rid in self.row_ids:
            rsd = self.rsd[rid]
            below = 100 * self.noise * IDENTIFIABLE_RSD / rsd
            out.append({"id": rid, "true value": float(f"{self.true_value[rid]:.4g}"),
                        "CR relative s.d.": f"{_two_figures(100 * rsd)} %", "identifiable": rsd <= IDENTIFIABLE_RSD,
                        "identifiable below noise": f"{_two_figures(below)} %"})  # fmt: skip
        return pd.DataFrame(out).set_index("id")

    def plot(self, ax=None):
        """Cramér-Rao relative s.d. against noise level for each row (lines), the threshold, the page's noise."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7, 4.5))
        noise = np.geomspace(1e-4, 0.1, 50)
        now = self.noise
        marks = "osd^v<>p*h"
        for i, rid in enumerate(self.row_ids):
            ax.loglog(noise, self.rsd[rid] * noise / now, "-", marker=marks[i % len(marks)], markevery=7, ms=5,
                      label=rid.replace("ch7.", ""))  # fmt: skip
        ax.axhline(IDENTIFIABLE_RSD, color="k", ls="--", lw=1, label=f"identifiable: {IDENTIFIABLE_RSD:.0%}")
        ax.axvline(now, color="0.5", ls=":", lw=1, label=f"this page's noise {now:.0%}")
        ax.set(xlabel="noise s.d. (fraction of rms)", ylabel="Cramér-Rao relative s.d.")
        ax.legend(fontsize=7, ncol=2)
        return ax


def identifiability(inputs: Inputs, row_ids: list[str] | None = None) -> Identifiability:
    """The Cramér-Rao bound of each of ``row_ids`` at the inputs' noise (``.table()``, ``.plot()``).

    Default ``row_ids``: :data:`NOT_IDENTIFIABLE`, the rows the page tabulates.

    Raises
    ------
    ValueError
        if ``row_ids`` is a string or empty.
    KeyError
        for an id that is not a surrogate row.
    """
    if row_ids is None:
        row_ids = NOT_IDENTIFIABLE
    if isinstance(row_ids, str) or not len(row_ids):
        raise ValueError(f"identifiability needs a list of row ids, got {row_ids!r}")
    for rid in row_ids:
        _row(rid)
    tv = {rid: true_value(inputs, rid) for rid in row_ids}
    rsd = {rid: cramer_rao_sd(inputs, rid) / abs(tv[rid]) for rid in row_ids}
    return Identifiability(tuple(row_ids), tv, rsd, float(inputs.surrogate_noise))


for _rid in ROWS:
    LEDGER.register(_rid, lambda inputs, rid=_rid: quantity(inputs, rid))
