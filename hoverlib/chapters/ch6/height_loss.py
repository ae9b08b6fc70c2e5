"""§6.1.1 (Fig 6.2, Eqs 6.1-6.2): the inner loop's loss of hover height, ``h_L = h_E - h_B``."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import pandas as pd

from hoverlib.chapters.ch6.inputs import LEDGER, Inputs
from hoverlib.craft import static
from hoverlib.thesis import data

__all__ = [
    "pc_map",
    "HeightLossCurve",
    "height_loss_curve",
    "h_loss_mm",
]


# --------------------------------------------------------------------------- §6.1.1: h_L = h_E - h_B


@functools.cache  # printed data: depends on no parameter
def pc_map() -> static.PcMap:
    """``P_c = f(alpha, h_n)``, Eq 6.1: the piecewise-linear interpolant of Table 5.1."""
    return static.PcMap(data.load_table_5_1())


@dataclass(frozen=True)
class HeightLossCurve:
    """Eq 6.2 over the equilibrium height: ``h_E`` (cm), ``P_ce`` (kPa), ``h_B`` (cm), ``h_L`` (mm).

    ``h_E_min``: the lowest ``h_E`` for which the ``alpha_closed`` curve of Table 5.1 still
    reaches ``P_ce`` (below it ``h_B`` lies under the table's lowest height, -4 cm).
    """

    table: pd.DataFrame
    alpha_open: float
    alpha_closed: float
    h_E_min: float

    def plot_map(self, ax=None):
        """Fig 6.2: ``P_c`` against ``h_n`` at both blade angles from Table 5.1, with the points A, E, B.

        A to E with the inner loop open (``alpha_open``), E to B with it closed
        (``alpha_closed``, at the equilibrium cushion pressure). No title: the page's
        caption names the figure.
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7, 4.5))
        m = pc_map()
        h = np.linspace(m.h_n[0], m.h_n[-1], 221)
        ax.plot(h, m(np.full_like(h, self.alpha_open), h), "-", color="C0", label=f"α = {self.alpha_open:g}° (open)")
        ax.plot(h, m(np.full_like(h, self.alpha_closed), h), "--", color="C3",
                label=f"α = {self.alpha_closed:g}° (inner loop closed)")  # fmt: skip
        t = data.load_table_5_1()
        for a, mk in ((5, "v"), (10, "o"), (15, "^")):
            g = t[t.alpha_deg == a]
            ax.plot(g.h_n_cm, g.P_c_kPa, mk, color="0.5", mfc="none", ms=5, label=f"Table 5.1, α = {a}°")
        r = self.table.iloc[int(np.argmin(np.abs(self.table["h_E_cm"] - 4.0)))]
        h_a = r.h_E_cm + 1.0
        pts = {"A": (h_a, float(m(self.alpha_open, h_a))), "E": (r.h_E_cm, r.P_ce_kPa), "B": (r.h_B_cm, r.P_ce_kPa)}
        for name, (x, y) in pts.items():
            ax.plot(x, y, "ks", ms=6)
            ax.annotate(name, (x, y), textcoords="offset points", xytext=(6, 6))
        ax.annotate("", xy=pts["B"], xytext=pts["E"], arrowprops={"arrowstyle": "->", "color": "k"})
        ax.set(xlabel="nominal height $h_n$ (cm)", ylabel="cushion pressure $P_c$ (kPa)")
        ax.legend(fontsize=7)
        return ax

    def plot_loss(self, ax=None):
        """The height loss ``h_L = h_E - h_B`` of Eq 6.2 against the equilibrium height (shaded: undefined)."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7, 4.5))
        m = pc_map()
        ax.plot(self.table["h_E_cm"], self.table["h_L_mm"], "o-", color="C0", ms=3)
        ax.axvspan(m.h_n[0], self.h_E_min, color="0.9", label=f"h_B below the table (h_E < {self.h_E_min:.2g} cm)")
        ax.set(xlabel="equilibrium height $h_E$ (cm)", ylabel="height loss $h_L = h_E - h_B$ (mm)",
               xlim=(m.h_n[0], m.h_n[-1]), ylim=(0, None))  # fmt: skip
        ax.legend(fontsize=8)
        return ax


@functools.cache
def height_loss_curve(inputs: Inputs) -> HeightLossCurve:
    """``h_L`` of Eq 6.2 for ``h_E`` on a 0.25 cm grid over Table 5.1's heights, where it is defined."""
    m = pc_map()
    a_open, a_closed = inputs.alpha_open_deg, inputs.alpha_closed_deg
    rows, undefined = [], []
    for h_e in np.arange(m.h_n[0], m.h_n[-1] + 1e-9, 0.25):
        p_ce = float(m(a_open, h_e))
        try:
            h_b = m.height_for(a_closed, p_ce)
        except ValueError:
            undefined.append(h_e)
            continue
        rows.append({"h_E_cm": h_e, "P_ce_kPa": p_ce, "h_B_cm": h_b, "h_L_mm": 10.0 * (h_e - h_b)})
    h_min = max(undefined) + 0.25 if undefined else float(m.h_n[0])
    return HeightLossCurve(pd.DataFrame(rows), a_open, a_closed, h_min)


def h_loss_mm(inputs: Inputs, h_e_cm: float) -> float:
    """``h_L`` (mm) of Eq 6.2 at the equilibrium height ``h_e_cm``."""
    m = pc_map()
    p_ce = float(m(inputs.alpha_open_deg, h_e_cm))
    return 10.0 * (h_e_cm - m.height_for(inputs.alpha_closed_deg, p_ce))


for _h in (2, 4, 6):
    LEDGER.register(f"ch6.eq6_2.h_L.hE+{_h}", lambda inputs, _h=_h: h_loss_mm(inputs, float(_h)))
