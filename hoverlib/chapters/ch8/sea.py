"""Ledger rebuilds of Chapter 8's sea (§8.1.3): Table 8.1 refitted, and the sea page's tables and figures.

* **Table 8.1** is refitted row by row with :func:`hoverlib.craft.sea.fit_sea_filter`.
  Eq 8.17a as printed (the error of the *power* spectrum, ``[S - |D|^2]^2``) does
  not produce the printed coefficients for any frequency range: the printed sets
  have 50-70 % more error than its optimum. The error of the *amplitude*,
  ``[sqrt(S) - |D|]^2``, over a fixed range ``(0, w_max]`` does: the range, which
  the thesis does not state, is inferred as the ``w_max`` that minimises the rms
  log-deviation of all 40 printed coefficients (:func:`inferred_range`), and the
  ledger compares each printed coefficient with the refit at that range.
* **Wave heights**: the significant height each printed filter implies, against
  the row's ``h_w`` (:func:`wave_height_check`).

Equation numbers (8.16a/8.16b, 8.17a/8.17b) follow :mod:`hoverlib.chapters.ch8`. Table
8.1 and its refits depend on none of the page's inputs.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.optimize import minimize_scalar

from hoverlib.chapters.ch8.common import LEDGER, MARKERS, ax_or_current, axes_or_new, fmt, half, mag, printed
from hoverlib.craft import sea
from hoverlib.ledger import report
from hoverlib.thesis import data

__all__ = [
    "COEFFS",
    "RANGE_SCAN",
    "RANGE_POINTS",
    "VALLEY_ERROR_RISE",
    "TABLE_8_1_ROWS",
    "table_8_1",
    "printed_coefficients",
    "wave_height",
    "beaufort_numbers",
    "range_grid",
    "range_scan",
    "range_deviation",
    "RangeReading",
    "inferred_range",
    "RangeDependence",
    "range_dependence",
    "refit_table_8_1",
    "Table81Tolerance",
    "table_8_1_tolerances",
    "Table81Rebuild",
    "table_8_1_rebuilt",
    "wave_height_check",
    "BeaufortSeas",
    "beaufort_seas",
    "FormComparison",
    "form_comparison",
    "default_omega_for",
]

#: Table 8.1's coefficient columns, in order: ``(K_s, a_1, a_2, a_3, a_4)``.
COEFFS = ("K_s", "a_1", "a_2", "a_3", "a_4")
#: Upper ends ``w_max`` (rad/s) of the range scan of Table 8.1's unstated frequency range.
RANGE_SCAN = tuple(float(x) for x in np.round(np.arange(1.6, 3.61, 0.2), 2))
#: Points of each fixed-range grid ``(0, w_max]``.
RANGE_POINTS = 400
#: Rise of the fit error (fraction) that bounds the "valley" of equally good fits used in the
#: Table 8.1 tolerances (:meth:`hoverlib.craft.sea.SeaFilterFit.band` at twice this rise of error^2).
VALLEY_ERROR_RISE = 0.01


# --------------------------------------------------------------------------- Table 8.1


@functools.cache
def _table_8_1() -> pd.DataFrame:
    return data.load_table_8_1()


def table_8_1() -> pd.DataFrame:
    """Table 8.1 as printed (``data/table_8_1.csv``; a copy of the validated table)."""
    return _table_8_1().copy()


@functools.cache
def _rows_8_1() -> dict[int, tuple[float, np.ndarray]]:
    t = _table_8_1()
    return {
        int(r["beaufort"]): (float(r["wave_height_m"]), r[list(COEFFS)].to_numpy(dtype=float)) for _, r in t.iterrows()
    }


def printed_coefficients(beaufort: int) -> np.ndarray:
    """``(K_s, a_1, a_2, a_3, a_4)`` of Table 8.1's Beaufort ``beaufort`` row, as printed."""
    rows = _rows_8_1()
    if beaufort not in rows:
        raise ValueError(f"Table 8.1 has no Beaufort {beaufort!r} row (rows: {list(rows)})")
    return rows[beaufort][1].copy()


def wave_height(beaufort: int) -> float:
    """``h_w`` (m) of Table 8.1's Beaufort ``beaufort`` row, as printed."""
    return _rows_8_1()[beaufort][0]


def beaufort_numbers() -> list[int]:
    """The Beaufort numbers of Table 8.1's rows, in printed order (4 to 11)."""
    return list(_rows_8_1())


def range_grid(omega_max: float) -> np.ndarray:
    """The fixed-range grid ``(0, omega_max]``: :data:`RANGE_POINTS` uniform points (rad/s)."""
    if not (omega_max > 0 and math.isfinite(omega_max)):
        raise ValueError(f"omega_max must be positive and finite, got {omega_max!r}")
    return np.linspace(omega_max / RANGE_POINTS, omega_max, RANGE_POINTS)


@functools.cache
def _scan_fits(criterion: str) -> dict[tuple[int, float], np.ndarray]:
    """Refits of every row over each range of :data:`RANGE_SCAN` (continuation in ``w_max``)."""
    out: dict[tuple[int, float], np.ndarray] = {}
    for b in beaufort_numbers():
        prev = None
        for wm in RANGE_SCAN:
            fit = sea.fit_sea_filter(
                wave_height(b), omega=range_grid(wm), criterion=criterion, x0=prev, multistart=prev is None
            )
            out[b, wm] = prev = fit.coefficients
    return out


def range_scan(criterion: str = "amplitude") -> pd.DataFrame:
    """Refitted coefficients of every Table 8.1 row against the range's upper end ``w_max``.

    Columns ``omega_max``, ``beaufort``, the five refitted coefficients and their
    ratios to the printed ones (``K_s/printed`` ...). Fits over ``(0, w_max]`` by
    ``criterion`` (``"amplitude"`` or ``"power"``, Eq 8.17a as printed), each
    continued from the previous ``w_max``.
    """
    fits = _scan_fits(criterion)
    rows = []
    for (b, wm), c in fits.items():
        rec = {"omega_max": wm, "beaufort": b}
        pr = printed_coefficients(b)
        for k, name in enumerate(COEFFS):
            rec[name] = c[k]
            rec[f"{name}/printed"] = c[k] / pr[k]
        rows.append(rec)
    return pd.DataFrame(rows).sort_values(["omega_max", "beaufort"]).reset_index(drop=True)


def _rms_log_deviation(coeffs: dict[int, np.ndarray]) -> float:
    d = [np.log(coeffs[b] / printed_coefficients(b)) for b in coeffs]
    return float(np.sqrt(np.mean(np.square(d))))


def range_deviation(criterion: str = "amplitude") -> pd.Series:
    """RMS log-deviation of the 40 refitted coefficients from the printed ones, per ``w_max``."""
    fits = _scan_fits(criterion)
    return pd.Series(
        {wm: _rms_log_deviation({b: fits[b, wm] for b in beaufort_numbers()}) for wm in RANGE_SCAN},
        name=f"rms log deviation ({criterion})",
    )


def _fits_at(omega_max: float, criterion: str, start: dict[int, np.ndarray]) -> dict[int, sea.SeaFilterFit]:
    return {
        b: sea.fit_sea_filter(
            wave_height(b), omega=range_grid(omega_max), criterion=criterion, x0=start[b], multistart=False
        )
        for b in beaufort_numbers()
    }


@dataclass(frozen=True)
class RangeReading:
    """The inferred upper end of Table 8.1's unstated frequency range (:func:`inferred_range`).

    ``omega_max`` minimises the rms log-deviation ``rms`` of the 40 printed
    coefficients from the amplitude-criterion refits over ``(0, omega_max]``;
    ``half_width`` is where that rms has grown by ``exp(1/16)`` (the
    likelihood-ratio 1-sigma interval, reading the eight rows as independent
    observations of one range with Gaussian log-deviations); ``criterion``
    is the criterion it was inferred for.
    """

    omega_max: float
    half_width: float
    rms: float
    criterion: str


@functools.cache
def inferred_range(criterion: str = "amplitude") -> RangeReading:
    """The range ``(0, w_max]`` over which ``criterion`` best reproduces all of Table 8.1.

    A bounded scalar search about the best point of :func:`range_deviation`,
    each trial continued from the nearest scanned fits; the interval comes from
    a parabola through the rms^2 at ``w_max`` and ``w_max +- 0.1``.
    """
    dev = range_deviation(criterion)
    w0 = float(dev.idxmin())
    fits = _scan_fits(criterion)

    def start(w: float) -> dict[int, np.ndarray]:
        near = min(RANGE_SCAN, key=lambda x: abs(x - w))
        return {b: fits[b, near] for b in beaufort_numbers()}

    def rms(w: float) -> float:
        return _rms_log_deviation({b: f.coefficients for b, f in _fits_at(w, criterion, start(w)).items()})

    res = minimize_scalar(rms, bounds=(w0 - 0.2, w0 + 0.2), method="bounded", options={"xatol": 1e-3})
    w, r0 = float(res.x), float(res.fun)
    h = 0.1
    r_lo, r_hi = rms(w - h), rms(w + h)
    curv = (r_lo**2 + r_hi**2 - 2 * r0**2) / h**2  # d^2 rms^2 / dw^2
    # 8 ln(rms^2 / rms0^2) = 1  ->  rms^2 = rms0^2 exp(1/8) ~ rms0^2 (1 + 1/8)
    half = math.sqrt(2 * r0**2 * (math.exp(1 / 8) - 1) / curv) if curv > 0 else math.inf
    return RangeReading(omega_max=w, half_width=half, rms=r0, criterion=criterion)


@functools.cache
def refit_table_8_1(reading: str = "table", form: str = "s2") -> dict[int, sea.SeaFilterFit]:
    """Every row of Table 8.1 refitted.

    ``reading="table"``: the amplitude criterion over the inferred range
    ``(0, w_max]`` (:func:`inferred_range`), the reading that reproduces the
    table; ``"printed"``: Eq 8.17a as printed (power criterion) on
    :func:`hoverlib.craft.sea.default_omega`, ``(0, 6 w_p]``, where the fit no longer
    depends on the range. ``form``: ``"s2"`` (Eq 8.19) or ``"s3"`` (Eq 8.18).
    """
    if reading == "table":
        rr = inferred_range()
        return {
            b: sea.fit_sea_filter(wave_height(b), omega=range_grid(rr.omega_max), criterion="amplitude", form=form)
            for b in beaufort_numbers()
        }
    if reading == "printed":
        return {b: sea.fit_sea_filter(wave_height(b), form=form) for b in beaufort_numbers()}
    raise ValueError(f"reading must be 'table' or 'printed', got {reading!r}")


@dataclass(frozen=True)
class Table81Tolerance:
    """The tolerance of one printed Table 8.1 coefficient (relative), in its three parts.

    ``valley``: half-width of the coefficient over the filters whose amplitude
    error is within :data:`VALLEY_ERROR_RISE` of the optimum
    (:meth:`hoverlib.craft.sea.SeaFilterFit.band`); ``range``: its change when
    ``w_max`` moves by the half-width of :func:`inferred_range`; ``rounding``:
    half a unit of the printed last digit. ``total`` is their sum.
    """

    valley: float
    range: float
    rounding: float

    @property
    def total(self) -> float:
        """``valley + range + rounding`` (relative)."""
        return self.valley + self.range + self.rounding


@functools.cache
def table_8_1_tolerances() -> dict[tuple[int, str], Table81Tolerance]:
    """:class:`Table81Tolerance` of every printed coefficient, keyed ``(beaufort, name)``."""
    rr = inferred_range()
    fits = refit_table_8_1("table")
    cells = printed("table_8_1")
    out = {}
    for i, b in enumerate(beaufort_numbers()):
        f = fits[b]
        lo, hi = (sea.fit_sea_filter(f.h_w, omega=range_grid(w), criterion="amplitude", x0=f.coefficients,
                                     multistart=False).coefficients
                  for w in (rr.omega_max - rr.half_width, rr.omega_max + rr.half_width))  # fmt: skip
        band = f.band(2 * VALLEY_ERROR_RISE + VALLEY_ERROR_RISE**2)
        pr = printed_coefficients(b)
        for k, name in enumerate(COEFFS):
            out[b, name] = Table81Tolerance(
                valley=float(band[k] / pr[k]),
                range=float(max(abs(lo[k] - f.coefficients[k]), abs(hi[k] - f.coefficients[k])) / pr[k]),
                rounding=half(cells[name].iloc[i]) / pr[k],
            )
    return out


@dataclass(frozen=True)
class Table81Rebuild:
    """Table 8.1 rebuilt (:func:`table_8_1_rebuilt`): the refits of every row beside the printed ones.

    ``frame``: per Beaufort row, ``beaufort``, ``h_w``, then for each coefficient
    ``<c> printed`` and ``<c> refit`` (the table reading), then the amplitude error
    of the printed set and of the refit on the reading's grid (``error printed``,
    ``error refit``, their ratio ``printed/optimum``), and the same under Eq 8.17a as
    printed (``power error printed``, ``power error refit``, ``power printed/optimum``).
    ``fits`` and ``printed_fits`` are the refits of the two readings
    (:func:`refit_table_8_1`), ``tolerances`` the rows' ledger tolerances
    (:func:`table_8_1_tolerances`), ``omega_max`` the inferred range's upper end.
    """

    frame: pd.DataFrame
    fits: dict[int, sea.SeaFilterFit]
    printed_fits: dict[int, sea.SeaFilterFit]
    tolerances: dict[tuple[int, str], Table81Tolerance]
    omega_max: float

    def table(self) -> pd.DataFrame:
        """Table 8.1 printed and rebuilt side by side (coefficients, errors, conditioning), formatted."""
        rows = []
        for _, r in self.frame.iterrows():
            b = int(r["beaufort"])
            rec: dict[str, str] = {"Beaufort": str(b), "h_w (m)": f"{r['h_w']:g}"}
            cells = printed("table_8_1").set_index("beaufort")
            for name in COEFFS:
                rec[name] = f"{cells.loc[str(b), name]} | {fmt(r[f'{name} refit'])}"
            worst = max(abs(r[f"{n} refit"] / r[f"{n} printed"] - 1) for n in COEFFS)
            rec["refit vs printed (max %)"] = f"{100 * worst:.1f}"
            rec["tolerance (min %)"] = f"{100 * min(self.tolerances[b, n].total for n in COEFFS):.1f}"
            rec["amplitude error: printed/optimum"] = f"{r['printed/optimum']:.3f}"
            rec["Eq 8.17a error: printed/optimum"] = f"{r['power printed/optimum']:.2f}"
            rec["condition"] = f"{self.fits[b].condition:.2g}"
            rows.append(rec)
        return pd.DataFrame(rows).set_index("Beaufort")

    def coefficient_table(self) -> report.WideTable:
        """The five coefficients of :meth:`table`, printed and refitted on two rows per Beaufort number.

        As the page shows it (:func:`hoverlib.ledger.report.wide_table`, so that no cell holds two
        numbers and the table fits the text column).
        """
        return report.wide_table(self.table()[list(COEFFS)], pair_sep=" | ", pair_names=("printed", "refit"))

    def error_table(self) -> report.WideTable:
        """The rest of :meth:`table` (the differences, tolerances, errors and conditioning), in groups that fit."""
        return report.wide_table(self.table().drop(columns=list(COEFFS)), max_columns=3)

    def plot(self, axes=None):  # noqa: ANN001, ANN201 (matplotlib)
        """Each row: Eq 8.15, the printed filter and the two refits, one panel per Beaufort number; the axes."""
        axes = np.ravel(axes_or_new(axes, 4, 2, (7, 9), wspace=0.3, hspace=0.55))
        for ax, b in zip(axes, beaufort_numbers(), strict=True):
            h = wave_height(b)
            w = np.linspace(0.02, 6 * sea.peak_frequency(h), 500)
            ax.plot(w, sea.pierson_moskowitz(w, h), "k-", lw=1.4, label="Eq 8.15")
            ax.plot(w, mag(sea.sea_filter(b), w) ** 2, "o", ms=3, markevery=25, mfc="none",
                    label="Table 8.1 as printed")  # fmt: skip
            ax.plot(w, self.fits[b].magnitude(w) ** 2, "--", label="refit, amplitude")
            ax.plot(w, self.printed_fits[b].magnitude(w) ** 2, ":", lw=1.5, label="refit, Eq 8.17a")
            ax.axvline(self.omega_max, color="0.6", lw=0.8)
            ax.set_title(f"Beaufort {b} (h_w = {h:g} m)", fontsize=9)
            ax.set_xlabel("ω (rad/s)", fontsize=8)
        axes[0].legend(fontsize=7)
        return axes


@functools.cache
def table_8_1_rebuilt() -> Table81Rebuild:
    """Table 8.1 rebuilt: per Beaufort row, printed and refitted coefficients and each set's error."""
    rr = inferred_range()
    fits, pfits = refit_table_8_1("table"), refit_table_8_1("printed")
    rows = []
    for b, f in fits.items():
        pr = printed_coefficients(b)
        rec: dict[str, object] = {"beaufort": b, "h_w": f.h_w}
        for k, name in enumerate(COEFFS):
            rec[f"{name} printed"] = pr[k]
            rec[f"{name} refit"] = f.coefficients[k]
        e_pr = sea.fit_error(pr, f.h_w, range_grid(rr.omega_max), criterion="amplitude")
        rec |= {"error printed": e_pr, "error refit": f.error, "printed/optimum": e_pr / f.error}
        pf = pfits[b]
        pe = sea.fit_error(pr, f.h_w, pf.omega, criterion="power")
        rec |= {"power error printed": pe, "power error refit": pf.error, "power printed/optimum": pe / pf.error}
        rows.append(rec)
    return Table81Rebuild(pd.DataFrame(rows), fits, pfits, table_8_1_tolerances(), rr.omega_max)


@functools.cache
def wave_height_check() -> pd.DataFrame:
    """The significant wave height each Table 8.1 filter implies, against its printed ``h_w``.

    ``H_s printed filter``: :func:`hoverlib.craft.sea.significant_wave_height` of the
    printed row's ``D(s)`` (one-sided per hertz, the convention in which Eq
    8.15's ``h_w`` is the significant height); ``H_s refit``: the same of the
    table-reading refit (the criterion does not conserve the spectrum's area,
    so a faithful fit misses ``h_w`` by this much); ``H_s G3``: the printed
    filter under Eq G3's two-sided convention (``sqrt(2)`` larger).
    """
    fits = refit_table_8_1("table")
    rows = []
    for b in beaufort_numbers():
        D = sea.sea_filter(b)
        rows.append(
            {
                "beaufort": b,
                "h_w": wave_height(b),
                "H_s printed filter": sea.significant_wave_height(D),
                "H_s refit": sea.significant_wave_height(fits[b].sys),
                "H_s G3": sea.significant_wave_height(D, "two-sided G3"),
            }
        )
    return pd.DataFrame(rows)


#: The ledger rows of Table 8.1: the five coefficients and the wave height of each Beaufort row.
TABLE_8_1_ROWS = tuple(f"ch8.t8_1.B{b}.{c}" for b in range(4, 12) for c in (*COEFFS, "h_w"))


def _coefficient_rebuilder(b: int, k: int):
    return lambda inputs: float(refit_table_8_1("table")[b].coefficients[k])


def _wave_height_rebuilder(b: int):
    return lambda inputs: float(wave_height_check().set_index("beaufort").loc[b, "H_s printed filter"])


for _b in (4, 5, 6, 7, 8, 9, 10, 11):
    for _k, _name in enumerate(COEFFS):
        LEDGER.register(f"ch8.t8_1.B{_b}.{_name}", _coefficient_rebuilder(_b, _k))
    LEDGER.register(f"ch8.t8_1.B{_b}.h_w", _wave_height_rebuilder(_b))


# --------------------------------------------------------------------------- the sea states and the range


@dataclass(frozen=True)
class BeaufortSeas:
    """Table 8.1's eight sea states (:func:`beaufort_seas`): Eq 8.15 and the printed filters, and their heights.

    ``spectra``: :func:`hoverlib.craft.sea.beaufort_table` (Eq 8.15's peak and
    significant heights in each convention); ``filters``: :func:`wave_height_check`
    (the heights the printed filters imply).
    """

    spectra: pd.DataFrame
    filters: pd.DataFrame

    def table(self) -> pd.DataFrame:
        """The sea states with the significant height Eq 8.15 and each printed filter imply (m), formatted.

        Eq 8.15 in the per-hertz convention (``4 sqrt(m0) = 1.001 h_w``), per rad/s
        and under Eq G3; the printed filter's ``|D|^2`` per hertz and under Eq G3.
        """
        bt, wh = self.spectra, self.filters
        return pd.DataFrame(
            {
                "Beaufort": bt["beaufort"],
                "h_w printed (m)": [f"{h:g}" for h in bt["wave_height_m"]],
                "peak ω_p (rad/s)": [fmt(x, 3) for x in bt["peak_rad_s"]],
                "Eq 8.15 H_s per Hz": [fmt(x, 4) for x in bt["H_s one-sided Hz"]],
                "Eq 8.15 H_s per rad/s": [fmt(x, 4) for x in bt["H_s one-sided rad/s"]],
                "Eq 8.15 H_s, G3": [fmt(x, 4) for x in bt["H_s two-sided G3"]],
                "filter H_s per Hz": [fmt(x, 4) for x in wh["H_s printed filter"]],
                "filter H_s, G3": [fmt(x, 4) for x in wh["H_s G3"]],
            }
        ).set_index("Beaufort")

    def plot(self, ax=None):  # noqa: ANN001, ANN201 (matplotlib)
        """Eq 8.15 for the eight sea states with each printed filter's ``|D(jw)|^2`` (dashed); the axes."""
        ax = ax_or_current(ax)
        w = np.linspace(0.05, 3.0, 600)
        for i, (b, h) in enumerate(zip(self.filters["beaufort"], self.filters["h_w"], strict=True)):
            line = ax.semilogy(w, sea.pierson_moskowitz(w, h), "-", marker=MARKERS[i], markevery=60, ms=4,
                               label=f"B{b}, h_w = {h:g} m")[0]  # fmt: skip
            ax.semilogy(w, mag(sea.sea_filter(int(b)), w) ** 2, "--", color=line.get_color(), lw=0.9)
        ax.set(xlabel="ω (rad/s)", ylabel="S(ω) (m² s, per Hz)", ylim=(1e-3, 1e3),
               title="Eq 8.15 (solid) and the Table 8.1 filters |D(jω)|² (dashed)")  # fmt: skip
        ax.legend(fontsize=7, ncol=2)
        return ax


def beaufort_seas() -> BeaufortSeas:
    """Table 8.1's sea states: Eq 8.15's heights in each convention and the heights of the printed filters."""
    return BeaufortSeas(sea.beaufort_table(), wave_height_check())


@dataclass(frozen=True)
class RangeDependence:
    """How the refit depends on Table 8.1's unstated range (:func:`range_dependence`).

    ``reading``: the inferred range (:func:`inferred_range`); ``deviation`` and
    ``scan``: :func:`range_deviation` and :func:`range_scan` of each criterion
    (``"amplitude"``, ``"power"``).
    """

    reading: RangeReading
    deviation: dict[str, pd.Series]
    scan: dict[str, pd.DataFrame]

    def plot(self, axes=None):  # noqa: ANN001, ANN201 (matplotlib)
        """The rms deviation and two rows' coefficients against ``w_max``, three panels; the axes."""
        axes = axes_or_new(axes, 3, 1, (7, 9.6), hspace=0.45)
        rr = self.reading
        for crit, mk in (("amplitude", "o-"), ("power", "s--")):
            dev = self.deviation[crit]
            axes[0].plot(dev.index, dev.values, mk,
                         label=f"{crit} criterion" + (" (Eq 8.17a)" if crit == "power" else ""))  # fmt: skip
        axes[0].axvspan(rr.omega_max - rr.half_width, rr.omega_max + rr.half_width, color="0.85")
        axes[0].axvline(rr.omega_max, color="k", lw=0.8)
        axes[0].set(xlabel="upper end of the range ω_max (rad/s)", ylabel="rms log-deviation of 40 coefficients",
                    title="Table 8.1 vs refits over (0, ω_max]")  # fmt: skip
        axes[0].legend(fontsize=8)
        for ax, b in zip(axes[1:], (4, 8), strict=True):
            for crit, ls in (("amplitude", "-"), ("power", "--")):
                sc = self.scan[crit]
                sc = sc[sc["beaufort"] == b]
                for k, name in enumerate(COEFFS):
                    ax.plot(sc["omega_max"], sc[f"{name}/printed"], ls, marker=MARKERS[k], ms=4, color=f"C{k}",
                            label=name if crit == "amplitude" else None)  # fmt: skip
            ax.axhline(1.0, color="k", lw=0.8)
            ax.axvline(rr.omega_max, color="k", lw=0.8)
            ax.set(xlabel="ω_max (rad/s)", ylabel="refit / printed",
                   title=f"Beaufort {b}: amplitude (—), Eq 8.17a (--)")  # fmt: skip
            ax.legend(fontsize=7)
        return axes


def range_dependence() -> RangeDependence:
    """The inferred range with the deviation and the scan of both criteria that it is read from."""
    crits = ("amplitude", "power")
    return RangeDependence(inferred_range(), {c: range_deviation(c) for c in crits}, {c: range_scan(c) for c in crits})


@dataclass(frozen=True)
class FormComparison:
    """Both forms refitted per Beaufort row (:func:`form_comparison`): relative errors in %, per reading.

    ``percent``: index Beaufort; for each reading (``Eq 8.17a``: as printed on
    ``(0, 6 w_p]``; ``amplitude``: the table's reading on ``(0, w_max]``) the
    relative error of the Eq 8.19 (s^2) and Eq 8.18 (s^3) refits and of the
    printed Table 8.1 row scored by that criterion, in %.
    """

    percent: pd.DataFrame

    def table(self) -> pd.DataFrame:
        """The relative errors to two decimals."""
        return self.percent.map(lambda x: f"{x:.2f}")


def form_comparison() -> FormComparison:
    """Both forms refitted per Beaufort row: relative errors of Eq 8.19 (s^2) and Eq 8.18 (s^3), and of Table 8.1.

    Under Eq 8.17a as printed (``(0, 6 w_p]``) and under the table's reading
    (amplitude, ``(0, w_max]``).
    """
    rr = inferred_range()
    out = []
    for b in beaufort_numbers():
        h = wave_height(b)
        rec: dict[str, float] = {"Beaufort": b}
        for reading, label in (("printed", "Eq 8.17a"), ("table", "amplitude")):
            for form, eq in (("s2", "8.19"), ("s3", "8.18")):
                f = refit_table_8_1(reading, form)[b]
                rec[f"{label}: Eq {eq} refit (%)"] = 100 * f.relative_error
            om = default_omega_for(h) if reading == "printed" else range_grid(rr.omega_max)
            crit = "power" if reading == "printed" else "amplitude"
            err = sea.fit_error(printed_coefficients(b), h, om, criterion=crit)
            norm = refit_table_8_1(reading, "s2")[b].error / refit_table_8_1(reading, "s2")[b].relative_error
            rec[f"{label}: Table 8.1 (%)"] = 100 * err / norm
        out.append(rec)
    return FormComparison(pd.DataFrame(out).set_index("Beaufort"))


def default_omega_for(h_w: float) -> np.ndarray:
    """:func:`hoverlib.craft.sea.default_omega` (the grid of Eq 8.17a as printed on this page)."""
    return sea.default_omega(h_w)
