"""Chapter 7's height-loss mechanism (§§7.1.2, 7.1.4): Eqs 7.6-7.8 over the whirling arm's waves.

Eqs 7.6-7.8 with ``C_rise`` about twice ``C_drop`` lose hover height under sinusoidal
waves (:func:`hoverlib.craft.heave.height_loss`, exact, and
:func:`hoverlib.craft.heave.height_loss_harmonic`, first harmonic): :func:`loss_curves`
against the encounter frequency, open and with the nearest loop of Fig 7.12 closed; and
:func:`zeta_ways` tests the claim that raising the damping ratio minimises the loss, for
each way of raising it (:data:`ZETA_WAYS`). The asymmetry is the page's
``c_rise_over_c_drop`` about Eq 7.11's mean damping (:func:`hoverlib.craft.heave.damping_pair`).
The rows are simulations of the printed equations 7.6-7.8 (*rebuilt only*: the thesis
prints no height loss).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import pandas as pd

from hoverlib.chapters.ch7.inputs import LEDGER, Inputs
from hoverlib.chapters.ch7.loop import encounter_frequency, nearest
from hoverlib.craft import arm_speed, heave
from hoverlib.craft.heave import DAMPING_7_12, WN_7_11, WN_7_12
from hoverlib.thesis import models

__all__ = [
    "LossCurves",
    "OMEGA_EXACT",
    "loss_curves",
    "loss_at",
    "ZETA_WAYS",
    "ZetaWays",
    "zeta_ways",
    "loop_crossover",
    "scalings",
]


@dataclass(frozen=True)
class LossCurves:
    """Loss of hover height over sinusoidal waves against encounter frequency (per unit wave amplitude).

    ``omega``: dense grid (rad/s); ``harmonic``: ``{ratio: first-harmonic loss}`` on it;
    ``omega_exact`` and ``exact``: exact runs (:func:`hoverlib.craft.heave.height_loss`) at the
    page's ratio; ``loop_harmonic`` / ``loop_exact``: the same with the nearest
    acceleration loop closed; ``ratio``: the page's ``C_rise / C_drop``; ``omega_arm``: the
    encounter frequency at the page's arm speed over waves of ``wavelength_ft``.
    """

    omega: np.ndarray
    harmonic: dict[float, np.ndarray]
    omega_exact: np.ndarray
    exact: np.ndarray
    loop_harmonic: np.ndarray
    loop_exact: np.ndarray
    ratio: float
    omega_arm: float
    wavelength_ft: float

    @property
    def harmonic_error(self) -> float:
        """Largest relative difference of the first-harmonic from the exact loss over the exact runs."""
        cr, cd = heave.damping_pair(self.ratio)
        h = heave.height_loss_harmonic(self.omega_exact, wn=WN_7_11, c_rise=cr, c_drop=cd)
        return float(np.max(np.abs(h - self.exact) / self.exact))

    def plot(self, ax=None):
        """Loss against encounter frequency (and arm speed over the waves on the top axis)."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7, 4.5))
        styles = ["--", "-", "-.", ":"]
        for (r, y), ls in zip(sorted(self.harmonic.items()), styles, strict=False):
            ax.plot(self.omega, y, ls, color="0.2", lw=1.2, label=f"open loop, $C_{{rise}}/C_{{drop}}$ = {r:g}")
        ax.plot(self.omega_exact, self.exact, "o", color="C0", ms=6, label=f"exact (solve_ivp), ratio {self.ratio:g}")
        ax.plot(
            self.omega, self.loop_harmonic, "-", color="C3", lw=1.6, label="nearest loop (Fig 7.12), first harmonic"
        )
        ax.plot(self.omega_exact, self.loop_exact, "s", mfc="none", mec="C3", ms=7, label="nearest loop, exact")
        ax.axvline(WN_7_11, color="0.6", lw=0.8)
        ax.axvline(self.omega_arm, color="0.6", lw=0.8, ls=":")
        ax.set(xlabel="encounter frequency $\\omega_e$ (rad/s)", ylabel="mean height loss / wave amplitude",
               xlim=(self.omega[0], self.omega[-1]), ylim=(0, None))  # fmt: skip
        lam = self.wavelength_ft
        top = ax.secondary_xaxis(
            "top", functions=(lambda w: np.asarray(w) * lam / (2 * np.pi), lambda v: 2 * np.pi * np.asarray(v) / lam)
        )
        top.set_xlabel(f"arm speed over {lam:g} ft waves (ft/s)")
        ax.legend(fontsize=7, loc="upper left")
        return ax


#: Encounter frequencies (rad/s) of the exact runs of :func:`loss_curves`.
OMEGA_EXACT = (8.0, 18.0, 26.0, 40.0, 60.0)


@functools.cache
def loss_curves(inputs: Inputs) -> LossCurves:
    """First-harmonic loss for ``C_rise/C_drop`` of 1.5, 2, 3 and the page's; exact runs at its ratio.

    Eq 7.11's mean damping (10.92 1/s) and ``w_n = 26`` rad/s; the loop is
    :func:`~hoverlib.chapters.ch7.loop.nearest` (acceleration through the fitted lag, in the loop).
    """
    ratio = inputs.c_rise_over_c_drop
    omega = np.linspace(2.0, 70.0, 341)
    curves = {r: heave.height_loss_harmonic(omega, wn=WN_7_11, c_rise=heave.damping_pair(r)[0],
                                            c_drop=heave.damping_pair(r)[1])
              for r in sorted({1.5, 2.0, 3.0, ratio})}  # fmt: skip
    cr, cd = heave.damping_pair(ratio)
    loop = nearest(inputs)
    we = np.array(OMEGA_EXACT)
    exact = np.array([_exact(float(w), WN_7_11, cr, cd, 0.0, None) for w in we])
    loop_h = heave.height_loss_harmonic(omega, wn=WN_7_11, c_rise=cr, c_drop=cd, gain=loop.gain, lag_pole=loop.lag_pole)
    loop_x = np.array([_exact(float(w), WN_7_11, cr, cd, loop.gain, loop.lag_pole) for w in we])
    return LossCurves(omega, curves, we, exact, loop_h, loop_x, ratio, encounter_frequency(inputs),
                      inputs.wavelength_ft)  # fmt: skip


@functools.cache
def _exact(omega_e: float, wn: float, c_rise: float, c_drop: float, gain: float, lag_pole: float | None) -> float:
    """:func:`hoverlib.craft.heave.height_loss` (loss per unit amplitude), one run per distinct argument set."""
    return heave.height_loss(omega_e, wn=wn, c_rise=c_rise, c_drop=c_drop, gain=gain, lag_pole=lag_pole).loss



def loss_at(
    inputs: Inputs, omega_e: float, *, c_mean: float, wn: float, delta_c: float | None = None, loop: bool = False
) -> float:
    """Exact loss per unit amplitude at ``omega_e`` for mean damping ``c_mean``, natural frequency ``wn``.

    The asymmetry is the page's ratio (``c_rise_over_c_drop``) unless ``delta_c``
    (``C_rise - C_drop``) is given; ``loop=True`` closes the :func:`~hoverlib.chapters.ch7.loop.nearest` loop.
    """
    if delta_c is None:
        cr, cd = heave.damping_pair(inputs.c_rise_over_c_drop, c_mean)
    else:
        cr, cd = c_mean + delta_c / 2, c_mean - delta_c / 2
    near = nearest(inputs)
    gain, lag = (near.gain, near.lag_pole) if loop else (0.0, None)
    return _exact(float(omega_e), float(wn), float(cr), float(cd), float(gain), lag)


#: The ways of raising the damping ratio compared by :func:`zeta_ways`.
ZETA_WAYS = {
    "proportional": "both damping factors scaled (C_rise/C_drop fixed)",
    "symmetric": "a symmetric damping added (C_rise - C_drop fixed)",
    "softer": "w_n lowered at fixed damping factors (softer cushion)",
    "loop": "acceleration loop of Fig 7.12, gain raised (nearest structure's lag)",
}


@dataclass(frozen=True)
class ZetaWays:
    """Loss at one encounter frequency against the damping ratio, for each way of raising it.

    ``zeta[way]`` and ``harmonic[way]`` are the dense first-harmonic curves (for ``"loop"``
    ``zeta`` is the closed-loop pair's damping ratio over a gain sweep); ``exact[way]`` are
    ``(zeta, loss)`` exact runs; ``eq_7_12`` the exact loss with Eq 7.12's pair (14, 380) as
    the heave equation's mean damping and stiffness (a craft whose cushion itself were that
    soft: no loop does this, because feedback does not change the cushion's stiffness
    ``omega_n^2``, which the mean-height identity uses); ``open`` the open-loop loss (Eq 7.11).
    """

    omega_e: float
    zeta: dict[str, np.ndarray]
    harmonic: dict[str, np.ndarray]
    exact: dict[str, tuple[np.ndarray, np.ndarray]]
    eq_7_12: float
    open: float

    def plot(self, ax=None):
        """Loss / open-loop loss against the damping ratio, one curve per way (markers: exact runs)."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7, 4.5))
        marks = {"proportional": ("-", "o"), "symmetric": ("--", "s"), "softer": ("-.", "^"), "loop": (":", "D")}
        for way, desc in ZETA_WAYS.items():
            ls, mk = marks[way]
            (line,) = ax.plot(self.zeta[way], self.harmonic[way] / self.open, ls, lw=1.4, label=desc)
            z, y = self.exact[way]
            ax.plot(z, y / self.open, mk, color=line.get_color(), mfc="none", ms=7)
        z0 = float(models.C_7_11[1]) / (2 * WN_7_11)
        ax.plot([z0], [1.0], "kx", ms=10, mew=2, label="Eq 7.11 (open loop)")
        ax.plot([DAMPING_7_12 / (2 * WN_7_12)], [self.eq_7_12 / self.open], "k*", ms=13,
                label="a cushion as soft as Eq 7.12's pair (no loop does this)")  # fmt: skip
        ax.axhline(1.0, color="0.6", lw=0.8)
        ax.set_yscale("log")
        top = max(float(np.max(h / self.open)) for h in self.harmonic.values())
        ax.set_ylim(top=40 * top)  # room above the curves for the legend
        ax.set(xlabel="damping ratio ζ (mean of rise and drop)", ylabel="height loss / open-loop loss (log scale)",
               title=f"$\\omega_e$ = {self.omega_e:.3g} rad/s")  # fmt: skip
        ax.legend(fontsize=8, loc="upper left")
        return ax


@functools.cache
def zeta_ways(inputs: Inputs, omega_e: float | None = None) -> ZetaWays:
    """Height loss against the damping ratio for each of :data:`ZETA_WAYS`, at ``omega_e``.

    Default ``omega_e``: :func:`~hoverlib.chapters.ch7.loop.encounter_frequency` (the page's
    arm speed). Starts from Eq 7.11 (``zeta = 0.21``, ``w_n = 26``) with the page's
    ``c_rise_over_c_drop``.
    """
    we = encounter_frequency(inputs) if omega_e is None else float(omega_e)
    ratio = inputs.c_rise_over_c_drop
    c0 = float(models.C_7_11[1])
    cr0, cd0 = heave.damping_pair(ratio)
    dc0 = cr0 - cd0
    z0 = c0 / (2 * WN_7_11)
    zs = np.linspace(z0, 0.6, 40)
    zx = np.array([z0, 0.36])

    def harm(cm: np.ndarray, wn: np.ndarray, dc: np.ndarray) -> np.ndarray:
        return np.array([float(heave.height_loss_harmonic(we, wn=w, c_rise=c + d / 2, c_drop=c - d / 2))
                         for c, w, d in zip(cm, wn, dc, strict=True)])  # fmt: skip

    zeta, h, ex = {}, {}, {}
    cm = 2 * zs * WN_7_11
    zeta["proportional"], h["proportional"] = zs, harm(cm, np.full_like(zs, WN_7_11), cm * dc0 / c0)
    zeta["symmetric"], h["symmetric"] = zs, harm(cm, np.full_like(zs, WN_7_11), np.full_like(zs, dc0))
    wn_soft = c0 / (2 * zs)
    zeta["softer"], h["softer"] = zs, harm(np.full_like(zs, c0), wn_soft, np.full_like(zs, dc0))
    ex["proportional"] = (zx, np.array([loss_at(inputs, we, c_mean=2 * z * WN_7_11, wn=WN_7_11) for z in zx]))
    ex["symmetric"] = (
        zx, np.array([loss_at(inputs, we, c_mean=2 * z * WN_7_11, wn=WN_7_11, delta_c=dc0) for z in zx])
    )  # fmt: skip
    ex["softer"] = (zx, np.array([loss_at(inputs, we, c_mean=c0, wn=c0 / (2 * z), delta_c=dc0) for z in zx]))
    loop = nearest(inputs)
    plant = heave.flat_plate_plant()
    gains = np.linspace(0.0, 3.0, 31)
    zl = np.array([heave.pair_zeta_wn(heave.closed_loop_poles(plant, gain=k, lag_pole=loop.lag_pole))[0]
                   for k in gains])  # fmt: skip
    hl = np.array([float(heave.height_loss_harmonic(we, wn=WN_7_11, c_rise=cr0, c_drop=cd0, gain=k,
                                                    lag_pole=loop.lag_pole)) for k in gains])  # fmt: skip
    zeta["loop"], h["loop"] = zl, hl
    kx = np.array([0.0, loop.gain])
    zlx = np.array([heave.pair_zeta_wn(heave.closed_loop_poles(plant, gain=k, lag_pole=loop.lag_pole))[0]
                    for k in kx])  # fmt: skip
    ex["loop"] = (zlx, np.array([loss_at(inputs, we, c_mean=c0, wn=WN_7_11),
                                 loss_at(inputs, we, c_mean=c0, wn=WN_7_11, loop=True)]))  # fmt: skip
    eq712 = loss_at(inputs, we, c_mean=DAMPING_7_12, wn=WN_7_12)
    return ZetaWays(we, zeta, h, ex, eq712, float(ex["proportional"][1][0]))


def _ratio_at_036(inputs: Inputs, way: str) -> float:
    zw = zeta_ways(inputs)
    z, y = zw.exact[way]
    i = int(np.argmin(np.abs(z - 0.36)))
    return float(y[i] / zw.open)


LEDGER.register("ch7.height_loss.open_arm", lambda inputs: zeta_ways(inputs).open)
LEDGER.register(
    "ch7.height_loss.open_resonance", lambda inputs: float(loss_curves(inputs).exact[list(OMEGA_EXACT).index(26.0)])
)
LEDGER.register("ch7.height_loss.harmonic_error", lambda inputs: loss_curves(inputs).harmonic_error)
LEDGER.register("ch7.height_loss.proportional_ratio", lambda inputs: _ratio_at_036(inputs, "proportional"))
LEDGER.register("ch7.height_loss.symmetric_ratio", lambda inputs: _ratio_at_036(inputs, "symmetric"))
LEDGER.register("ch7.height_loss.softer_ratio", lambda inputs: _ratio_at_036(inputs, "softer"))
LEDGER.register("ch7.height_loss.eq7_12_ratio", lambda inputs: zeta_ways(inputs).eq_7_12 / zeta_ways(inputs).open)
LEDGER.register(
    "ch7.height_loss.loop_ratio", lambda inputs: float(zeta_ways(inputs).exact["loop"][1][1] / zeta_ways(inputs).open)
)


def loop_crossover(inputs: Inputs) -> float:
    """Encounter frequency (rad/s) above which the nearest loop of Fig 7.12 lowers the height loss.

    Where the first-harmonic loss with the loop closed equals the open-loop loss, on the
    grid of :func:`loss_curves` (linear interpolation of the ratio); below it the loop
    raises the loss, above it lowers it.

    Raises
    ------
    ValueError
        if the ratio does not cross one on the grid.
    """
    lc = loss_curves(inputs)
    ratio = lc.loop_harmonic / lc.harmonic[lc.ratio] - 1.0
    i = np.nonzero(np.diff(np.sign(ratio)) != 0)[0]
    if i.size == 0:
        raise ValueError("the nearest loop's height loss does not cross the open loop's on the grid")
    k = int(i[0])
    w0, w1, r0, r1 = lc.omega[k], lc.omega[k + 1], ratio[k], ratio[k + 1]
    return float(w0 - r0 * (w1 - w0) / (r1 - r0))


@functools.cache
def scalings(inputs: Inputs) -> pd.DataFrame:
    """The loop's effect on the height loss at the arm speeds of the two Froude readings (page table).

    :func:`hoverlib.craft.arm_speed.arm_speeds` maps the assumed full-scale 30-35 kn to the
    model in earth gravity (the surrogates' 25 ft/s lies in that range) and in the arm's
    field from the hover balance (about 3 g). At each end the exact loss with the nearest
    loop closed over the open-loop loss (``c_rise_over_c_drop``, waves of ``wavelength_ft``).
    """
    t = arm_speed.arm_speeds(wavelength_ft=inputs.wavelength_ft)
    lo, hi = (f"{v:g}" for v in arm_speed.FULL_SCALE_SPEEDS_KN)
    cr, cd = heave.damping_pair(inputs.c_rise_over_c_drop)
    c_mean = (cr + cd) / 2
    rows = []
    for name, r in t.iterrows():
        w = (float(r[f"w_e_{lo}"]), float(r[f"w_e_{hi}"]))
        ratio = [loss_at(inputs, x, c_mean=c_mean, wn=WN_7_11, loop=True) / loss_at(inputs, x, c_mean=c_mean,
                                                                                   wn=WN_7_11) for x in w]  # fmt: skip
        rows.append({
            "Froude scaling": {"earth g": "earth gravity", "hover balance": "the arm's field (hover balance)"}[name],
            "field (g)": f"{r['g_ratio']:.2g}",
            f"arm speed at {lo}-{hi} kn (ft/s)": f"{r[f'V_{lo}']:.0f}-{r[f'V_{hi}']:.0f}",
            "ω_e (rad/s)": f"{w[0]:.0f}-{w[1]:.0f}",
            "loss with the loop / without": f"{ratio[0]:.2f}-{ratio[1]:.2f}",
        })  # fmt: skip
    return pd.DataFrame(rows).set_index("Froude scaling")
