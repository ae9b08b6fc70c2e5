"""Ride quality of a vehicle in heave (Chapter 9): ISO 2631 (1974, 1997), one-third octaves, spectral criteria.

The thesis (§9.1) judges its controlled craft against three kinds of ride criterion
(Table 9.1): the *Not-to-Exceed* curves of ISO 2631 (1974, Fig 9.1), the
*Output-to-Input* spectral criterion (Eqs 9.1-9.2) and the aircraft ride discomfort
index of MIL-A-8892 and its ref. (82) (Eq 9.3, Table 9.2). The modules:

Transfer chain, Eqs 9.1-9.2 (:mod:`hoverlib.ride.discomfort`)
    :class:`~hoverlib.ride.TransferChain`, the product ``G = G_1 G_2 ... G_n`` and the response
    spectral density ``phi_q = |G|^2 S``.
Ride discomfort index, Eq 9.3 (:mod:`hoverlib.ride.discomfort`)
    :func:`~hoverlib.ride.ride_discomfort_index`, in the form the equation must have (the square root
    outside the integral).
ISO 2631 (1974), vertical ``a_z`` (:mod:`hoverlib.ride.iso2631_1974`)
    :func:`~hoverlib.ride.iso2631_1974_fdp` (the fatigue-decreased proficiency boundary),
    :func:`~hoverlib.ride.iso2631_1974_exposure_limit` (twice it), :func:`~hoverlib.ride.iso2631_1974_reduced_comfort`
    (it divided by 3.15) and :func:`~hoverlib.ride.allowable_exposure_1974`, the exposure time a
    one-third-octave spectrum allows. **Provenance:** the 1974 levels are a
    transcription of the standard's table, unverified except where their
    ``public_check`` column cites a document that states the level (see that module).
ISO 2631-1:1997 (:mod:`hoverlib.ride.iso2631_1997`)
    the frequency weightings from the standard's Annex A (:func:`~hoverlib.ride.wk`, :func:`~hoverlib.ride.wf`,
    :func:`~hoverlib.ride.wd` and :func:`~hoverlib.ride.wk_tf`, :func:`~hoverlib.ride.wf_tf`,
    :func:`~hoverlib.ride.wd_tf`), :func:`~hoverlib.ride.weighted_rms`,
    the vibration and motion sickness dose values (:func:`~hoverlib.ride.vdv`, :func:`~hoverlib.ride.vdv_gaussian`,
    :func:`~hoverlib.ride.msdv`, :func:`~hoverlib.ride.msdv_stationary`), the motion sickness incidence
    (:func:`~hoverlib.ride.motion_sickness_incidence`) and the comfort reactions of Annex C
    (:func:`~hoverlib.ride.comfort_reactions`).
One-third octaves (:mod:`hoverlib.ride.third_octave`)
    :func:`~hoverlib.ride.third_octave_bands` and the band rms of a record,
    :func:`~hoverlib.ride.third_octave_spectrum`.
Model to full scale (:mod:`hoverlib.ride.froude_scaling`)
    :class:`~hoverlib.ride.FroudeScaling`: time, frequency and acceleration factors of a Froude-scaled
    model in an effective gravity field (the whirling-arm model hovers in the arm's
    centrifugal field, §4.1.2); :func:`~hoverlib.ride.scale_frequency`.

Units: frequencies in Hz (``f_hz``) unless a name says rad/s; accelerations in m/s^2
(rms where stated); durations in hours (``exposure_h``) or seconds (``duration_s``);
spectral densities one-sided per Hz.
"""

from hoverlib.ride import discomfort, froude_scaling, iso2631_1974, iso2631_1997, third_octave
from hoverlib.ride.discomfort import *  # noqa: F403
from hoverlib.ride.froude_scaling import *  # noqa: F403
from hoverlib.ride.iso2631_1974 import *  # noqa: F403
from hoverlib.ride.iso2631_1997 import *  # noqa: F403
from hoverlib.ride.third_octave import *  # noqa: F403

__all__ = [
    *discomfort.__all__,
    *iso2631_1974.__all__,
    *iso2631_1997.__all__,
    *third_octave.__all__,
    *froude_scaling.__all__,
]
