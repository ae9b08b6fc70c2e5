"""Chapter 9, the Output-to-Input criterion and the ride discomfort index (Eqs 9.1-9.3, Fig 9.2).

* **Eqs 9.1-9.2**: the transfer chain of one case at full scale (:func:`transfer_chain`),
  its worked example (:func:`chain_example`) and the design loop of Fig 9.2 redrawn
  (:func:`draw_design_loop`).
* **Eq 9.3 and Chapter 8's designs on the craft**: the exact Wiener optimum and the LQG
  design of Chapter 8's problem (:class:`hoverlib.craft.design_problem.DesignProblem`: the
  plant of ``plant_model``, the Table 8.1 sea filters, the constant noise
  ``|M|^2 = noise_power`` and the multiplier ``lam_design``, all this page's inputs), solved by
  :func:`hoverlib.wiener.optimal_h` with :func:`hoverlib.wiener.controller` and by
  :func:`hoverlib.wiener.lqg_controller` with the plant Froude-scaled to full scale first,
  so that the sea the design sees is the sea the D_i integrates (:func:`ride_design`,
  reading ``"full scale"``). Chapter 8's own design puts the model-scale plant and the
  full-scale sea on one time axis; its controller, put on the model and Froude-scaled
  like Eq 7.12, is the reading ``"Chapter 8 as posed"``. Every closed loop is checked
  for stability (:func:`hoverlib.wiener.loop`) before its transmissibility is used
  (:func:`di_table`, :func:`design_stability`, :func:`di_design_sea_table`). The D_i of
  Eq 9.3 sees only the transmissibility; the acceleration these designs make from the
  measurement noise they feed back is :func:`noise_index` (:func:`noise_table`,
  :func:`lambda_sweep`), and what they ask of the craft :func:`relative_motion_table`.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import control
import numpy as np
import pandas as pd

from hoverlib import ride, wiener
from hoverlib.chapters.ch9.common import (
    CASES,
    LEDGER,
    Inputs,
    beaufort_rows,
    closed_loop,
    cushion_average,
    full_scale_transmissibility,
    model,
    open_loop,
    scaling,
    sea_frequency_grid,
    sea_psd_hz,
    transmissibility,
)
from hoverlib.craft.design_problem import DesignProblem
from hoverlib.ledger.diagrams import Canvas
from hoverlib.thesis import constants, data

__all__ = [
    "transfer_chain",
    "chain_example",
    "DESIGN_LOOP_PARTS",
    "draw_design_loop",
    "DESIGNS",
    "READINGS",
    "design_problem",
    "design_plant_full",
    "RideDesign",
    "ride_design",
    "design_cases",
    "di_table",
    "discomfort_index",
    "design_stability",
    "di_design_sea_table",
    "noise_index",
    "noise_table",
    "relative_motion_table",
    "LAMBDA_SWEEP",
    "LambdaSweep",
    "lambda_sweep",
]


# --------------------------------------------------------------------------- Eqs 9.1-9.2, Fig 9.2


def transfer_chain(inputs: Inputs, case: str) -> ride.TransferChain:
    """Eq 9.2 for ``case`` at full scale: (sea to cushion) x cushion to hull x hull to floor x seat to person.

    * "sea to cushion": the average over the cushion length (:func:`cushion_average`),
      when parameter ``cushion_averaging`` is on;
    * "cushion to hull": wave height to heave acceleration, ``s^2 G(s/k)`` (m/s^2 per m);
    * "hull to floor": 1, a rigid hull (the thesis gives no structural model);
    * "seat to person": ISO 2631-1:1997 W_k, the passenger transfer function
      relating the ride environment to comfort.
    """
    g = ride.scale_frequency(model(case), scaling(inputs).frequency)
    blocks: list[tuple[str, object]] = []
    if inputs.cushion_averaging:
        blocks.append(("sea to cushion (average over L)", cushion_average))
    blocks += [
        ("cushion to hull (a/h_w)", control.tf([1.0, 0.0, 0.0], [1.0]) * g),
        ("hull to floor (rigid)", control.tf([1.0], [1.0])),
        ("seat to person (W_k)", ride.wk_tf()),
    ]
    return ride.TransferChain(blocks)


@functools.cache
def chain_example(inputs: Inputs) -> pd.DataFrame:
    """The worked example of Eqs 9.1-9.2: ``phi_q = |G|^2 S`` at Beaufort ``beaufort_example``, its rms, and D_i.

    The rms of ``phi_q`` over 0.1 Hz to ``f_t_hz`` is the ride discomfort index
    of Eq 9.3 with the W_k weighting: two routes to one number.
    """
    b = inputs.beaufort_example
    t81 = data.load_table_8_1().set_index("beaufort")
    if b not in t81.index:
        raise ValueError(f"beaufort_example = {b}: Table 8.1 covers Beaufort {t81.index.min()}-{t81.index.max()}")
    h_w = float(t81.loc[b, "wave_height_m"])
    f = sea_frequency_grid(inputs)
    s = sea_psd_hz(f, h_w)
    lo = constants.get("ride_index_lower_frequency_hz")
    rows = []
    for case in CASES:
        chain = transfer_chain(inputs, case)
        phi_q = chain.response_psd(f, s)
        rms = ride.weighted_rms(f, phi_q, "none", f_low=lo)  # the same trapezoid as Eq 9.3, unweighted
        di = ride.ride_discomfort_index(f, full_scale_transmissibility(inputs, model(case), f), s, f_low=lo)
        peak = f[int(np.argmax(phi_q))]
        rows.append({"case": case, "Beaufort": b, "h_w (m)": h_w, "peak of φ_q (Hz)": peak,
                     "rms of φ_q (m/s²)": rms, "D_i, Eq 9.3 (m/s²)": di})
    return pd.DataFrame(rows).set_index("case")


#: The two parts of Fig 9.2 (:func:`draw_design_loop`): the design by the Output-to-Input criterion alone (a) and
#: the design completed by the absolute standard (b).
DESIGN_LOOP_PARTS = ("a", "b")


def draw_design_loop(ax=None, part: str = "b"):  # noqa: ANN001, ANN201 (matplotlib)
    """Fig 9.2 redrawn from §9.1.2's text (the figure is lost): the ride-control design loop; returns the axes.

    ``part`` "a" (Fig 9.2a, "Ride control system design"): the Output-to-Input
    criterion alone, the response spectrum of Eq 9.1 against a target for it; "b"
    (Fig 9.2b, "Hovercraft ride control"): the same loop completed by the absolute
    standard, as §9.1.2 requires ("this criteria must be used in conjunction with the
    absolute standard").

    Raises
    ------
    ValueError
        For a ``part`` other than "a" or "b".
    """
    import matplotlib.pyplot as plt

    if part not in DESIGN_LOOP_PARTS:
        raise ValueError(f"part must be one of {DESIGN_LOOP_PARTS}, got {part!r}")
    ax = plt.gca() if ax is None else ax
    ax.set_xlim(0, 10)
    ax.set_ylim(0, 6)
    ax.axis("off")
    check = ("absolute\nstandard:\nISO 2631 or\nD_i, Eq 9.3" if part == "b"
             else "Output-to-\nInput target\nfor φ_q\n(no level set)")  # fmt: skip
    c = Canvas(ax, fontsize=9, lw=1.2, pad=0.05, box_size=(2.1, 1.9))
    # box centres: the lower-left corners of the drawing plus half the box
    c.box(1.15, 4.4, "sea\nspectrum\nS(ω)\nEq 8.15", name="sea")
    c.box(3.75, 4.4, "craft and\ncontroller\nG = G₁…Gₙ\nEq 9.2", name="craft")
    c.box(6.35, 4.4, "response\nspectrum\nφ_q = |G|²S\nEq 9.1", name="resp")
    c.box(8.85, 4.4, check, name="iso")
    c.box(6.0, 1.0, "modify control law\nor craft", w=3.0, h=1.3, name="mod", dashed=True)
    for a, b in (("sea", "craft"), ("craft", "resp"), ("resp", "iso")):
        c.path(c.point(a, "r"), c.point(b, "l"))
    c.path((8.85, 3.45), (8.85, 1.0), c.point("mod", "r"))
    c.text(8.95, 2.3, "not met", ha="left")
    c.path(c.point("mod", "l"), (3.75, 1.0), (3.75, 3.45))
    c.text(8.85, 5.85, "met: design done" if part == "b" else "target met")
    c.path((8.85, 5.35), (8.85, 5.6))
    return ax


# --------------------------------------------------------------------------- the Chapter 8 designs on the craft

#: The four designs of the D_i table, in column order.
DESIGNS = ("no control (Eq 7.11)", "thesis controller (Eq 7.12)", "Wiener optimum", "LQG")

#: The two readings of Chapter 8's design problem (:func:`ride_design`).
READINGS = ("full scale", "Chapter 8 as posed")

_METHODS = ("Wiener", "LQG")


def design_problem(inputs: Inputs, design_beaufort: int) -> DesignProblem:
    """Chapter 8's design problem at the page's plant, noise and ``lam_design``, in the sea ``design_beaufort``.

    Raises
    ------
    ValueError
        If ``design_beaufort`` is not a row of Table 8.1.
    """
    return DesignProblem(inputs.plant_model, design_beaufort, inputs.noise_power, inputs.lam_design)


def design_plant_full(inputs: Inputs) -> control.TransferFunction:
    """Chapter 8's plant (``plant_model``: Eq 7.11 by default) at full scale (Froude)."""
    return ride.scale_frequency(design_problem(inputs, inputs.beaufort).plant, scaling(inputs).frequency)


@dataclass(frozen=True)
class RideDesign:
    """One of Chapter 8's optimal controllers closing the loop of Fig 8.1 on the craft (:func:`ride_design`).

    ``method`` ("Wiener" or "LQG"), ``design_beaufort`` (the Table 8.1 sea it is
    designed for), ``reading`` (one of :data:`READINGS`), ``lam`` (Eq 8.2's
    multiplier), ``plant`` (``P`` on the design's time axis), ``C`` (the
    controller, ``None`` for an improper optimum), ``poles`` (the roots of the
    loop's characteristic polynomial ``d_P d_C + n_P n_C``, nothing cancelled, in
    1/s on the design's time axis) and ``stable`` (those roots, and every pole of
    the whole interconnection of Fig 8.1 with the design sea,
    :func:`hoverlib.wiener.loop`, in the open left half-plane; empty and
    ``False`` without a controller).

    ``heave`` is the closed loop's ``h/h_w = P / (1 + C P)`` at full scale
    (``(1 - H) P`` of Eq 8.4 per unit wave height; Froude-scaled for the reading
    "Chapter 8 as posed"); ``noise`` is ``H m``, the full-scale heave per unit
    white measurement noise ``n`` (Eq 8.7; reading "full scale" only). Both are
    ``None`` when there is no controller or the loop is unstable.
    """

    method: str
    design_beaufort: int
    reading: str
    lam: float
    plant: control.TransferFunction = field(repr=False)
    C: control.TransferFunction | None = field(repr=False)
    poles: np.ndarray = field(repr=False)
    stable: bool
    heave: control.TransferFunction | None = field(repr=False)
    noise: control.TransferFunction | None = field(repr=False)

    @property
    def order(self) -> int | None:
        """Number of poles of the controller (``None`` without one)."""
        return None if self.C is None else len(control.poles(self.C))


def ride_design(inputs: Inputs, method: str, design_beaufort: int, reading: str = "full scale") -> RideDesign:
    """Chapter 8's optimum for the sea of ``design_beaufort``, closed on the craft and checked for stability.

    The design problem is Chapter 8's (:func:`design_problem`): the plant of
    ``plant_model``, the sea filter of Table 8.1 (:func:`hoverlib.craft.sea.sea_filter`),
    the constant noise ``m = sqrt(noise_power)`` and ``lam = lam_design`` (this page's
    inputs). ``method`` "Wiener" is
    :func:`hoverlib.wiener.optimal_h` and :func:`hoverlib.wiener.controller`
    (Appendix G; the controller of :func:`hoverlib.wiener.design`), "LQG" is
    :func:`hoverlib.wiener.lqg_controller` (§8.0; ``lam > 0``, as ``lam_design`` is).

    ``reading`` "full scale": the plant Froude-scaled to full scale
    (:func:`design_plant_full`), so that it meets the Table 8.1 sea on the sea's
    own time axis, the one on which the D_i of Eq 9.3 integrates. "Chapter 8 as
    posed": the model-scale plant against the same filter on one time axis, as
    Chapter 8 (and its page) design; the controller is put on the model and the
    closed loop Froude-scaled like the thesis's Eq 7.12.

    Raises
    ------
    ValueError
        For an unknown ``method`` or ``reading``, or a ``design_beaufort`` not in Table 8.1.
    """
    if method not in _METHODS:
        raise ValueError(f"method must be one of {_METHODS}, got {method!r}")
    if reading not in READINGS:
        raise ValueError(f"reading must be one of {READINGS}, got {reading!r}")
    # one cache key however the caller spells the arguments
    return _ride_design(inputs, method, design_beaufort, reading)


@functools.cache
def _ride_design(inputs: Inputs, method: str, design_beaufort: int, reading: str) -> RideDesign:
    problem = design_problem(inputs, design_beaufort)
    plant = design_plant_full(inputs) if reading == READINGS[0] else problem.plant
    D, m, lam = problem.sea_filter, problem.noise_level, problem.lam
    if method == "Wiener":  # wiener.design without its mean squares, which this page does not need
        H = wiener.optimal_h(plant, D, m, lam)
        try:
            C = wiener.controller(plant, H)
        except ValueError:  # C = H/(P(1-H)) improper: no proper controller realises the optimum (as wiener.design)
            C = None
    else:
        C = wiener.lqg_controller(plant, D, m, lam)
    if C is None:
        return RideDesign(method, int(design_beaufort), reading, lam, plant, None, np.array([]), False, None, None)
    loop = wiener.loop(plant, D, m, C)
    poles = _feedback_poles(plant, C)
    stable = loop.stable and bool(np.all(poles.real < 0))
    heave_tf = noise_tf = None
    if stable:
        heave_tf = control.feedback(plant, C)
        if reading == READINGS[0]:
            noise_tf = m * control.feedback(C * plant, 1)
        else:
            heave_tf = ride.scale_frequency(heave_tf, scaling(inputs).frequency)
    return RideDesign(method, int(design_beaufort), reading, lam, plant, C, poles, stable, heave_tf, noise_tf)


def _feedback_poles(plant: control.TransferFunction, C: control.TransferFunction) -> np.ndarray:
    """Roots of the characteristic polynomial ``d_P d_C + n_P n_C`` of the loop, nothing cancelled."""
    (nP, dP), (nC, dC) = ((np.atleast_1d(np.squeeze(x.num[0][0])), np.atleast_1d(np.squeeze(x.den[0][0])))
                          for x in (control.tf(plant), control.tf(C)))  # fmt: skip
    a, b = np.polymul(dP, dC), np.polymul(nP, nC)
    n = max(a.size, b.size)
    return np.roots(np.pad(a, (n - a.size, 0)) + np.pad(b, (n - b.size, 0)))


def _closed(inputs: Inputs, design: RideDesign, beaufort: int) -> control.TransferFunction | None:
    """``design.heave`` once the loop is checked stable in the sea of ``beaufort`` (``None`` if not usable).

    ``D`` enters outside the loop of Fig 8.1, so the loop is the design's for every
    sea; it is checked again with the sea it is used in all the same.
    """
    if design.C is None or not design.stable:
        return None
    if beaufort == design.design_beaufort:
        return design.heave
    sea_b = design_problem(inputs, beaufort)  # the design's plant (on its own time axis) in another sea
    if not wiener.loop(design.plant, sea_b.sea_filter, sea_b.noise_level, design.C).stable:
        return None
    return design.heave


def design_cases(inputs: Inputs, beaufort: int) -> dict[str, control.TransferFunction | None]:
    """Full-scale ``h/h_w`` of the four designs of :data:`DESIGNS` in the sea of ``beaufort``.

    No control and the thesis's controller are the Froude-scaled Eqs 7.11 and 7.12;
    the Wiener optimum and the LQG design are each sea's own design (reading
    "full scale", :func:`ride_design`). ``None`` marks a design with no proper
    controller or an unstable loop (neither occurs at the default parameters).
    """
    k = scaling(inputs).frequency
    return {
        DESIGNS[0]: ride.scale_frequency(open_loop(), k),
        DESIGNS[1]: ride.scale_frequency(closed_loop(), k),
        DESIGNS[2]: _closed(inputs, ride_design(inputs, "Wiener", beaufort), beaufort),
        DESIGNS[3]: _closed(inputs, ride_design(inputs, "LQG", beaufort), beaufort),
    }


def discomfort_index(
    inputs: Inputs, sys_full: control.TransferFunction | None, f: np.ndarray, s: np.ndarray, averaged: bool | None
) -> float:
    """Eq 9.3's ride discomfort index of the full-scale heave response ``sys_full`` over the sea PSD ``s`` at ``f``.

    NaN for no response (a design that does not exist at these inputs).
    """
    if sys_full is None:
        return math.nan
    g = transmissibility(inputs, sys_full, f, averaged)
    lo = constants.get("ride_index_lower_frequency_hz")
    return ride.ride_discomfort_index(f, g, s, weighting="vertical", f_low=lo)


@functools.cache
def di_table(inputs: Inputs, averaged: bool | None = None) -> pd.DataFrame:
    """D_i (Eq 9.3, corrected form, W_k weighting, 0.1 Hz to ``f_t_hz``) per Beaufort number and design, m/s^2 rms.

    Full scale: the sea of Eq 8.15 at the Table 8.1 wave height, the heave
    models at full scale (:func:`design_cases`, through :func:`transmissibility`,
    cushion-averaged unless ``averaged`` or parameter ``cushion_averaging`` says
    otherwise), encounter frequency = wave frequency (the craft's speed is not
    modelled, as in the thesis's Chapter 8). The Wiener and LQG columns are each
    sea's own design; NaN marks a design not usable (see :func:`design_cases`).
    """
    f = sea_frequency_grid(inputs)
    rows = []
    for _, r in beaufort_rows().iterrows():
        s = sea_psd_hz(f, r.wave_height_m)
        row = {"Beaufort": int(r.beaufort), "h_w (m)": r.wave_height_m}
        for label, sys in design_cases(inputs, int(r.beaufort)).items():
            row[label] = discomfort_index(inputs, sys, f, s, averaged)
        rows.append(row)
    return pd.DataFrame(rows).set_index("Beaufort")


def _register_di() -> None:
    tags = (("off", DESIGNS[0]), ("on", DESIGNS[1]), ("wiener", DESIGNS[2]), ("lqg", DESIGNS[3]))
    for b in range(4, 12):
        for tag, col in tags:
            LEDGER.register(f"ch9.eq9_3.D_i.b{b}.{tag}", lambda inputs, b=b, c=col: float(di_table(inputs).loc[b, c]))


_register_di()


@functools.cache
def design_stability(inputs: Inputs) -> pd.DataFrame:
    """Every Chapter 8 design this page uses: controller order, stability of Fig 8.1's loop, largest Re(pole) (1/s).

    Rows: each sea's own design (reading "full scale"), and the design sea's
    (parameter ``beaufort``) in the reading "Chapter 8 as posed", for both methods.
    The poles are the roots of the loop's characteristic polynomial (the sea
    filter's own poles, outside the loop, are left out), on the design's time axis.
    """
    keys = [(m, b, READINGS[0]) for b in beaufort_rows().beaufort for m in _METHODS]
    keys += [(m, inputs.beaufort, READINGS[1]) for m in _METHODS]
    rows = []
    for method, b, reading in keys:
        d = ride_design(inputs, method, int(b), reading)
        rows.append({"method": method, "design sea (Beaufort)": int(b), "reading": reading,
                     "controller order": d.order if d.order is not None else "improper",
                     "stable": d.stable,
                     "max Re(pole) (1/s)": float(np.max(d.poles.real)) if d.poles.size else math.nan})
    return pd.DataFrame(rows).set_index(["reading", "design sea (Beaufort)", "method"])


@functools.cache
def di_design_sea_table(inputs: Inputs) -> pd.DataFrame:
    """D_i per Beaufort number of the design sea's controller (parameter ``beaufort``, thesis 4) used in every sea.

    Beside each sea's own optimum (the "Wiener optimum" column of :func:`di_table`):
    the design sea's Wiener and LQG controllers, reading "full scale", as the
    thesis proposes ("design a controller for a worst-case and then use it for a
    range of sea states", §8.1.4, here for its Beaufort 4); and the same two
    controllers in the reading "Chapter 8 as posed". m/s^2 rms, as :func:`di_table`.
    """
    b0 = inputs.beaufort
    own = di_table(inputs)
    designs = {
        f"Wiener, Beaufort-{b0} design": ride_design(inputs, "Wiener", b0),
        f"LQG, Beaufort-{b0} design": ride_design(inputs, "LQG", b0),
        f"Wiener, Beaufort-{b0}, Chapter 8 as posed": ride_design(inputs, "Wiener", b0, READINGS[1]),
        f"LQG, Beaufort-{b0}, Chapter 8 as posed": ride_design(inputs, "LQG", b0, READINGS[1]),
    }
    f = sea_frequency_grid(inputs)
    rows = []
    for _, r in beaufort_rows().iterrows():
        b = int(r.beaufort)
        s = sea_psd_hz(f, r.wave_height_m)
        row = {"Beaufort": b, DESIGNS[0]: own.loc[b, DESIGNS[0]], DESIGNS[1]: own.loc[b, DESIGNS[1]],
               "Wiener optimum (own sea)": own.loc[b, DESIGNS[2]]}
        for label, d in designs.items():
            row[label] = discomfort_index(inputs, _closed(inputs, d, b), f, s, None)
        rows.append(row)
    return pd.DataFrame(rows).set_index("Beaufort")


def noise_index(inputs: Inputs, design: RideDesign, weighting: str = "vertical") -> float:
    """Weighted rms (m/s^2, W_k by default) of the heave acceleration that ``design`` makes from its measurement noise.

    The noise part of the loop of Fig 8.1, ``g = ... - H M n`` (Eq 8.8), that the
    transmissibility of Eq 9.3 does not see: ``n`` is unit white noise in the
    convention of Eq G3 (two-sided, per rad/s), a one-sided density of 2 per Hz,
    so the acceleration density is ``2 (2 pi f)^4 |H m|^2``. It is integrated as
    Eq 9.3 integrates the sea, from 0.1 Hz to ``f_t_hz`` (:func:`hoverlib.ride.ride_discomfort_index`,
    same weighting and limits). At the defaults the plant and the controller
    are each of relative degree 1, so ``s^2 H`` tends to a constant: above the
    loop's bandwidth this acceleration is white, and the index keeps growing
    with ``f_t``. ``weighting`` is passed to
    :func:`hoverlib.ride.ride_discomfort_index` (``"motion sickness"`` for W_f).

    Raises
    ------
    ValueError
        If ``design`` has no noise channel (no controller, an unstable loop, or
        the reading "Chapter 8 as posed", whose noise is on the model's time axis).
    """
    if not isinstance(design, RideDesign):
        raise ValueError(f"design must be a RideDesign (from ride_design), got {type(design).__name__}")
    if design.noise is None:
        raise ValueError(f"{design.method}, Beaufort {design.design_beaufort}, {design.reading}: no noise channel "
                         "(no controller, an unstable loop, or a design not at full scale)")  # fmt: skip
    f = sea_frequency_grid(inputs)
    a = (2 * np.pi * f) ** 2 * np.abs(design.noise(2j * np.pi * f))
    return ride.ride_discomfort_index(f, a, np.full_like(f, 2.0), weighting=weighting,
                                      f_low=constants.get("ride_index_lower_frequency_hz"))  # fmt: skip


@functools.cache
def noise_table(inputs: Inputs) -> pd.DataFrame:
    """Per Beaufort number: D_i of each sea's own Wiener design, its noise part (:func:`noise_index`), both combined.

    "combined" is ``sqrt(D_i^2 + noise^2)``: the sea and the measurement noise are
    independent. "noise part, W_f" is the noise part under the motion-sickness
    weighting. The last column is the combined index of the design sea's
    controller (parameter ``beaufort``) in every sea. m/s^2 rms.
    """
    b0 = inputs.beaufort
    own = di_table(inputs)
    f = sea_frequency_grid(inputs)
    d0 = ride_design(inputs, "Wiener", b0)
    n0 = noise_index(inputs, d0)
    rows = []
    for _, r in beaufort_rows().iterrows():
        b = int(r.beaufort)
        d = ride_design(inputs, "Wiener", b)
        sea_part, noise = own.loc[b, DESIGNS[2]], noise_index(inputs, d)
        di0 = discomfort_index(inputs, _closed(inputs, d0, b), f, sea_psd_hz(f, r.wave_height_m), None)
        rows.append({"Beaufort": b, "D_i, sea (Eq 9.3)": sea_part, "noise part": noise,
                     "combined": math.hypot(sea_part, noise),
                     "noise part, W_f": noise_index(inputs, d, "motion sickness"),
                     f"combined, Beaufort-{b0} design": math.hypot(di0, n0)})
    return pd.DataFrame(rows).set_index("Beaufort")


LEDGER.register("ch9.eq9_3.noise.b4.wiener", lambda inputs: noise_index(inputs, ride_design(inputs, "Wiener", 4)))


@functools.cache
def relative_motion_table(inputs: Inputs) -> pd.DataFrame:
    """What each design asks of the craft, per Beaufort number, full scale: hull-to-sea motion and control effort.

    One column per design of :func:`design_cases`: the rms (m) of the heave
    relative to the sea elevation under the cushion, ``h - h_w`` (the elevation
    cushion-averaged with parameter ``cushion_averaging``),
    ``[integral |G - 1|^2 S df]^(1/2)`` over the whole grid; ``rms h_w`` (m) the
    same for the elevation itself. A
    craft that follows the sea has a small relative motion; one that stays level
    has ``rms h - h_w`` close to ``rms h_w``. ``u / h_w, Wiener`` is the rms of the
    Wiener optimum's control signal ``u`` (an equivalent wave height at the plant
    input, Fig 8.1) over the rms of the sea ``D v``, both mean squares of Eq G3
    (:class:`hoverlib.wiener.Loop`), measurement noise included.
    """
    f = sea_frequency_grid(inputs)
    w = 2 * np.pi * f
    avg = cushion_average(f) if inputs.cushion_averaging else np.ones_like(f)
    rows = []
    for _, r in beaufort_rows().iterrows():
        b = int(r.beaufort)
        s = sea_psd_hz(f, r.wave_height_m) * avg**2
        row: dict[str, object] = {"Beaufort": b, "rms h_w": math.sqrt(float(np.trapezoid(s, f)))}
        for label, sys in design_cases(inputs, b).items():
            row[label] = (
                math.nan if sys is None else math.sqrt(float(np.trapezoid(np.abs(sys(1j * w) - 1) ** 2 * s, f))))
        d = ride_design(inputs, "Wiener", b)
        if d.stable:
            problem = design_problem(inputs, b)
            D = problem.sea_filter
            loop = wiener.loop(d.plant, D, problem.noise_level, d.C)
            row["u / h_w, Wiener"] = math.sqrt(loop.u_var / wiener.h2_norm2(D))
        else:
            row["u / h_w, Wiener"] = math.nan
        rows.append(row)
    return pd.DataFrame(rows).set_index("Beaufort")

#: Lagrange multipliers of :func:`lambda_sweep` (Eq 8.2), from Chapter 8's 0.01 to where control fades out.
LAMBDA_SWEEP = tuple(float(x) for x in np.logspace(-2, 4, 13))


@dataclass(frozen=True)
class LambdaSweep:
    """The design sea's full-scale Wiener optimum against ``lam`` (:func:`lambda_sweep`), in the design sea.

    ``sea``: D_i of Eq 9.3 (transmissibility only); ``noise``: :func:`noise_index`;
    ``no_control`` and ``thesis``: the D_i of Eqs 7.11 and 7.12 in the same sea; m/s^2 rms.
    """

    beaufort: int
    lam: np.ndarray
    sea: np.ndarray
    noise: np.ndarray
    no_control: float
    thesis: float

    @property
    def combined(self) -> np.ndarray:
        """``sqrt(sea^2 + noise^2)``."""
        return np.hypot(self.sea, self.noise)

    def plot(self, ax=None):  # noqa: ANN001, ANN201 (matplotlib)
        """Draw the three indices against ``lam`` with the two reference designs; returns the axes."""
        import matplotlib.pyplot as plt

        ax = plt.gca() if ax is None else ax
        ax.loglog(self.lam, self.sea, "o-", color="C0", label="Wiener optimum: D_i of Eq 9.3 (sea only)")
        ax.loglog(self.lam, self.noise, "s--", color="C1", label="its measurement-noise part (W_k rms)")
        ax.loglog(self.lam, self.combined, "^-", color="k", label="combined")
        ax.axhline(self.no_control, color="0.5", ls=":", label="no control (Eq 7.11)")
        ax.axhline(self.thesis, color="C2", ls="-.", label="thesis controller (Eq 7.12)")
        ax.set(xlabel="Lagrange multiplier λ of Eq 8.2", ylabel="W_k-weighted rms (m/s²)",
               title=f"Wiener optimum against λ, Beaufort {self.beaufort}, full scale")
        ax.legend(fontsize=7)
        return ax


@functools.cache
def lambda_sweep(inputs: Inputs) -> LambdaSweep:
    """D_i and noise part of the design sea's full-scale Wiener optimum, ``lam_design`` over :data:`LAMBDA_SWEEP`."""
    b0 = inputs.beaufort
    f = sea_frequency_grid(inputs)
    s = sea_psd_hz(f, float(beaufort_rows().set_index("beaufort").loc[b0, "wave_height_m"]))
    sea_di, noise = [], []
    for lam in LAMBDA_SWEEP:
        at_lam = inputs.replace(lam_design=lam)
        d = ride_design(at_lam, "Wiener", b0)
        sea_di.append(discomfort_index(at_lam, _closed(at_lam, d, b0), f, s, None))
        noise.append(noise_index(at_lam, d) if d.noise is not None else math.nan)
    cases = design_cases(inputs, b0)
    off, on = (discomfort_index(inputs, cases[k], f, s, None) for k in DESIGNS[:2])
    return LambdaSweep(b0, np.array(LAMBDA_SWEEP), np.array(sea_di), np.array(noise), off, on)
