"""Chapter 8's sea states (§8.1.4, Fig 8.7a): one design across Beaufort 4-11, the worst-case design, the schedule.

§8.1.4 proposes to "design a controller for a worst-case and then use it for a range of
sea states", or to schedule the controller's gain with the sea. :func:`sea_states`
closes the design sea's Wiener design, the worst-case (Beaufort 11) design, each sea's
own design and the thesis's controller in every sea of Table 8.1;
:func:`minimax_design` finds the design with the smallest worst regret, and
:func:`gain_schedule` repeats the thesis's procedure (Eq 8.17b read off the sea's
spectrum) per sea beside the exact design.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import control
import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from hoverlib import wiener
from hoverlib.chapters.ch8.common import MARKERS, Inputs, ax_or_current, design_problem, fmt, mag
from hoverlib.chapters.ch8.design import design_loop, thesis_c
from hoverlib.chapters.ch8.sea import beaufort_numbers, wave_height
from hoverlib.chapters.ch8.table8_3 import controller_db, table_8_3
from hoverlib.craft import sea
from hoverlib.ledger import report

__all__ = [
    "SeaStates",
    "sea_states",
    "minimax_design",
    "GainSchedule",
    "gain_schedule",
]


def _design_for(inputs: Inputs, beaufort: int, lam: float) -> wiener.Design:
    """The Wiener design of the page's problem in the sea ``beaufort`` at ``lam``."""
    return design_problem(inputs, lam).replace(beaufort=beaufort).design()


@dataclass(frozen=True)
class SeaStates:
    """rms of ``g`` across Beaufort 4-11, open loop and closed by each design (:func:`sea_states`).

    ``frame``, per Beaufort number: ``rms open``; ``rms <design>`` for the design
    Beaufort's Wiener design, the worst-case (Beaufort 11) design, the thesis's
    ``C(s)`` at ``gain_large`` (no lag) and each sea's own design (the gain
    schedule); ``regret <design>`` = its cost over the sea's own optimum (Eq 8.2).
    """

    frame: pd.DataFrame

    def table(self) -> pd.DataFrame:
        """The rms to 3 figures, the regrets (which are >= 1) to two decimals; "unstable" for an unstable loop."""
        ss = self.frame
        out = {}
        for col in ss.columns:
            f = (lambda x: f"{x:.2f}") if col.startswith("regret") else (lambda x: fmt(x, 3))
            out[col] = [f(x) if math.isfinite(x) else "unstable" for x in ss[col]]
        return pd.DataFrame(out, index=ss.index)

    def page_table(self) -> report.WideTable:
        """:meth:`table` as the page shows it: the open loop and one group per design (its rms and regret)."""
        t = self.table()
        designs = [c.removeprefix("regret ") for c in t.columns if c.startswith("regret ")]
        groups = [["rms open", *(f"rms {d}" for d in designs[:1]), *(f"regret {d}" for d in designs[:1])]]
        groups += [[f"rms {d}", f"regret {d}"] for d in designs[1:]]
        groups[-1].append("rms own design (scheduled)")
        return report.wide_table(t, groups=groups)

    def plot(self, ax=None):  # noqa: ANN001, ANN201 (matplotlib)
        """rms of ``g`` against the Beaufort number: open loop and every design; the axes."""
        ax = ax_or_current(ax)
        ss = self.frame
        for i, col in enumerate(c for c in ss.columns if c.startswith("rms")):
            ax.semilogy(ss.index, ss[col], marker=MARKERS[i], ls="-", label=col.removeprefix("rms "))
        ax.set(xlabel="Beaufort number", ylabel="rms g (Eq G3)", title="one design across the sea states")
        ax.legend(fontsize=7)
        return ax


@functools.cache
def sea_states(inputs: Inputs) -> SeaStates:
    """rms of ``g`` and the regret of each design across Beaufort 4-11, at ``lam_design``."""
    lam = inputs.lam_design
    b0 = inputs.beaufort
    worst = max(beaufort_numbers())
    designs = {b: _design_for(inputs, b, lam) for b in beaufort_numbers()}
    cands = {
        f"Beaufort-{b0} design": designs[b0].C,
        f"worst-case (Beaufort {worst}) design": designs[worst].C,
        f"Eq 8.17b, K = {inputs.gain_large:g}": thesis_c(inputs, inputs.gain_large),
    }
    rows = []
    for b in beaufort_numbers():
        rec: dict[str, object] = {"beaufort": b, "rms open": math.sqrt(design_loop(inputs, 0.0, beaufort=b).g_var)}
        own = designs[b]
        for name, C in cands.items():
            L = design_loop(inputs, C, beaufort=b) if C is not None else None
            ok = L is not None and L.stable
            rec[f"rms {name}"] = math.sqrt(L.g_var) if ok else math.nan
            rec[f"regret {name}"] = L.cost(lam) / own.cost if ok else math.nan
        rec["rms own design (scheduled)"] = math.sqrt(own.g_var)
        rows.append(rec)
    return SeaStates(pd.DataFrame(rows).set_index("beaufort"))


@functools.cache
def minimax_design(inputs: Inputs) -> tuple[int, float]:
    """The Beaufort number whose Wiener design has the smallest worst regret over Beaufort 4-11, and that regret."""
    lam = inputs.lam_design
    designs = {b: _design_for(inputs, b, lam) for b in beaufort_numbers()}
    worst = {}
    for bd, d in designs.items():
        if d.C is None:
            continue
        costs = [design_loop(inputs, d.C, beaufort=b) for b in beaufort_numbers()]
        worst[bd] = max((L.cost(lam) if L.stable else math.inf) / designs[b].cost
                        for L, b in zip(costs, beaufort_numbers(), strict=True))  # fmt: skip
    best = min(worst, key=worst.get)
    return best, worst[best]


@dataclass(frozen=True)
class GainSchedule:
    """Fig 8.7a as a table (:func:`gain_schedule`): per Beaufort number, the thesis's procedure and the exact design.

    ``frame``: ``K``, ``a (rad/s)``: Eq 8.17b fitted to ``20 log10 sqrt(phi_u)`` at Table
    8.3's frequencies with that sea's filter (at ``lam = 0`` the table's ``phi_u`` is
    ``|D|^2``, so this is the thesis's procedure repeated); ``fit rms (dB)``; then the
    exact Wiener design at ``lam`` (the page's ``lam_design``): its rms of ``g`` over the
    open loop's (``g ratio``), its ``u rms``, and the order of its controller.
    """

    frame: pd.DataFrame
    lam: float

    def table(self) -> pd.DataFrame:
        """The schedule formatted to three figures."""
        g = self.frame
        return pd.DataFrame(
            {
                "K (thesis procedure)": [fmt(x, 3) for x in g["K"]],
                "a (rad/s)": [fmt(x, 3) for x in g["a (rad/s)"]],
                "fit rms (dB)": [f"{x:.1f}" for x in g["fit rms (dB)"]],
                f"Wiener λ = {self.lam:g}: rms g / open": [fmt(x, 3) for x in g["g ratio"]],
                "rms u": [fmt(x, 3) for x in g["u rms"]],
                "controller order": g["controller order"],
            },
            index=g.index,
        )


@functools.cache
def gain_schedule(inputs: Inputs) -> GainSchedule:
    """Per Beaufort number: Eq 8.17b read off the sea's spectrum (the thesis's procedure) and the exact design."""
    lam = inputs.lam_design
    w = table_8_3()["omega_rad_s"].to_numpy()
    rows = []
    for b in beaufort_numbers():
        y = 20 * np.log10(mag(sea.sea_filter(b), w))
        fit = least_squares(lambda x, y=y: controller_db(x, w) - y, [0.0, math.log(sea.peak_frequency(wave_height(b)))])
        K, a = np.exp(fit.x)
        d = _design_for(inputs, b, lam)
        rows.append({
            "beaufort": b, "K": float(K), "a (rad/s)": float(a), "fit rms (dB)": float(np.sqrt(np.mean(fit.fun**2))),
            "g ratio": math.sqrt(d.g_var / design_loop(inputs, 0.0, beaufort=b).g_var), "u rms": math.sqrt(d.u_var),
            "controller order": len(control.poles(d.C)) if d.C is not None else "improper",
        })  # fmt: skip
    return GainSchedule(pd.DataFrame(rows).set_index("beaufort"), lam)
