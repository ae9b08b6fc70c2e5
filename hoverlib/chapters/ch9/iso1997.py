"""Chapter 9 beyond the thesis: the ISO 2631-1:1997 re-assessment of the sea states and of the 10 ft-wave run.

The standard that replaced the 1974 curves (:mod:`hoverlib.ride.iso2631_1997`): weighted rms,
vibration and motion sickness dose values, motion sickness incidence and the comfort
reactions, for every design of :func:`hoverlib.chapters.ch9.ride_index.design_cases` in
the sea states of Table 8.1 (:func:`iso1997_sea_table`) and for the full-scale record of
Fig 9.1 (:func:`iso1997_run_table`).
"""

from __future__ import annotations

import functools

import numpy as np
import pandas as pd

from hoverlib import lti, ride
from hoverlib.chapters.ch9.actuation_lag import LAG_READINGS, lag_pole, lagged_design
from hoverlib.chapters.ch9.common import (
    CASES,
    Inputs,
    beaufort_rows,
    scaling,
    sea_frequency_grid,
    sea_psd_hz,
    transmissibility,
)
from hoverlib.chapters.ch9.iso1974 import wave_run
from hoverlib.chapters.ch9.ride_index import DESIGNS, design_cases
from hoverlib.ledger.report import fmt_sig

__all__ = [
    "iso1997_sea_table",
    "iso1997_msi_table",
    "iso1997_run_table",
]


@functools.cache
def iso1997_sea_table(inputs: Inputs) -> pd.DataFrame:
    """ISO 2631-1:1997 re-assessment per Beaufort number and design, full scale, stationary Gaussian sea.

    ``a_w`` (W_k), VDV over ``exposure_h`` (Gaussian, ``(3 a_w^4 T)^(1/4)``),
    the W_f-weighted rms, MSDV over ``exposure_h``, motion sickness incidence
    (``MSDV/3`` %), and the comfort reactions of Annex C for ``a_w``. Over the
    whole grid (0.01 Hz to ``f_t_hz``): the 1997 weightings carry their own band
    limits. The designs of :func:`design_cases`, the sea-driven response only
    (the Wiener and LQG designs' measurement noise is :func:`noise_table`).
    """
    f = sea_frequency_grid(inputs)
    dur = inputs.exposure_h * 3600.0
    rows = []
    for _, r in beaufort_rows().iterrows():
        s = sea_psd_hz(f, r.wave_height_m)
        for label, sys in design_cases(inputs, int(r.beaufort)).items():
            if sys is None:
                continue
            psd = transmissibility(inputs, sys, f) ** 2 * s
            aw = ride.weighted_rms(f, psd, "vertical")
            awf = ride.weighted_rms(f, psd, "motion sickness")
            m = ride.msdv_stationary(awf, dur)
            rows.append({
                "Beaufort": int(r.beaufort), "design": label,
                "a_w, W_k (m/s²)": aw, "VDV (m/s^1.75)": ride.vdv_gaussian(aw, dur),
                "a_w, W_f (m/s²)": awf, "MSDV_z (m/s^1.5)": m,
                "MSI (%)": ride.motion_sickness_incidence(m),
                "comfort (Annex C)": " / ".join(ride.comfort_reactions(aw)),
            })
    return pd.DataFrame(rows).set_index(["Beaufort", "design"])


@functools.cache
def iso1997_msi_table(inputs: Inputs) -> pd.DataFrame:
    """Motion sickness incidence (%, ISO 2631-1:1997 Annex D) over ``exposure_h``, per Beaufort number and design.

    The columns of :func:`iso1997_sea_table` for no control, the thesis's controller and
    each sea's own Wiener optimum, beside the design sea's (parameter ``beaufort``)
    Wiener optimum with the Froude-scaled actuation lag of Eq 7.12 in its loop
    (:func:`hoverlib.chapters.ch9.actuation_lag.lagged_design`); the sea-driven response only.
    """
    sea = iso1997_sea_table(inputs)["MSI (%)"].unstack("design")
    out = sea[list(DESIGNS[:3])].copy()
    lagged = lagged_design(inputs, "Wiener", inputs.beaufort, LAG_READINGS[0])
    label = f"Wiener, Beaufort-{inputs.beaufort} design, lag {fmt_sig(lag_pole(inputs, LAG_READINGS[0]), 2)} rad/s"
    f = sea_frequency_grid(inputs)
    dur = inputs.exposure_h * 3600.0
    col = []
    for _, r in beaufort_rows().iterrows():
        if not lagged.stable:
            col.append(np.nan)
            continue
        psd = transmissibility(inputs, lagged.heave, f) ** 2 * sea_psd_hz(f, r.wave_height_m)
        awf = ride.weighted_rms(f, psd, "motion sickness")
        col.append(ride.motion_sickness_incidence(ride.msdv_stationary(awf, dur)))
    out[label] = col
    out.columns.name = None
    return out


@functools.cache
def iso1997_run_table(inputs: Inputs) -> pd.DataFrame:
    """ISO 2631-1:1997 measures of the 10 ft-wave run at full scale, off and on.

    The full-scale acceleration record of the passage is filtered by W_k and
    W_f (:func:`hoverlib.ride.wk_tf`, :func:`hoverlib.ride.wf_tf`, simulated by
    :func:`hoverlib.lti.simulate`); the rms values are those of the passage and
    the doses are for a craft running over such waves for ``exposure_h``
    (dose of the passage scaled by ``(T/T_run)^(1/4)`` and ``^(1/2)``).
    """
    sc = scaling(inputs)
    dur = inputs.exposure_h * 3600.0
    rows = []
    for case in CASES:
        run = wave_run(inputs, case)
        t_full = run.t * sc.time
        a_full = run.a * sc.acceleration
        sel = (run.t >= run.t_on) & (run.t < run.t_off)
        aw_k = lti.simulate(ride.wk_tf(), t_full, a_full, "foh")[sel]
        aw_f = lti.simulate(ride.wf_tf(), t_full, a_full, "foh")[sel]
        tt = t_full[sel]
        t_run = tt[-1] - tt[0]
        rms_k = float(np.sqrt(np.mean(aw_k**2)))
        rms_f = float(np.sqrt(np.mean(aw_f**2)))
        v = ride.vdv(tt, aw_k) * (dur / t_run) ** 0.25
        m = ride.msdv(tt, aw_f) * (dur / t_run) ** 0.5
        rows.append({
            "case": case, "passage (s, full scale)": t_run, "a_w, W_k (m/s²)": rms_k,
            "VDV (m/s^1.75)": v, "a_w, W_f (m/s²)": rms_f, "MSDV_z (m/s^1.5)": m,
            "MSI (%)": ride.motion_sickness_incidence(m),
            "comfort (Annex C)": " / ".join(ride.comfort_reactions(rms_k)),
        })
    return pd.DataFrame(rows).set_index("case")
