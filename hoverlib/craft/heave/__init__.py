"""The heave of Chapter 7 and Appendices C and F, in one import: models, the loop of Fig 7.10, damping, waves.

This package gathers the public names of five modules, one idea each, so that
``from hoverlib.craft import heave`` gives the whole Chapter 7 heave analysis:

:mod:`hoverlib.craft.heave.models`
    the identified heave models with the numerators their structures imply
    (Eq 7.9 in the F.1 form, :func:`third_order_heave`; the flat plate of Eqs 7.4 /
    7.11, :func:`flat_plate_heave`), the split of Eq 7.12 (:data:`LAG_7_12`,
    :data:`QUADRATIC_7_12`, the series reading :func:`series_lag_7_12`), the pairs of
    Eqs 7.11-7.12 (:data:`WN_7_11`, :data:`DAMPING_7_12`, :data:`WN_7_12`), and the plant and disturbance of Fig 7.10
    (:func:`flat_plate_plant`, :func:`wave_acceleration`);
:mod:`hoverlib.craft.heave.loop`
    the loop of Fig 7.10, the book's one loop builder (:func:`closed_loop`), its loop
    transfer function (:func:`loop_transfer`, whose root locus is Fig 7.12), its
    closed-loop poles and the gain nearest Eq 7.12's poles (:func:`nearest_gain`);
:mod:`hoverlib.craft.heave.nearest_loop`
    that loop around the flat plate fitted to Eq 7.12: every structure searched
    (:func:`structure_search`), the nearest (:func:`nearest_structure`), the lag at its
    pole (:func:`acceleration_at_lag`), the pair placed (:func:`pair_only`);
:mod:`hoverlib.craft.heave.damping`
    the direction-dependent damping of Eqs 7.6-7.8 (:func:`nonlinear_heave`) and the
    loss of hover height it causes over waves (:func:`height_loss`,
    :func:`height_loss_harmonic`);
:mod:`hoverlib.craft.heave.waves`
    the whirling arm's solid waves (:func:`wave_train`, :func:`pitching_transient`,
    :func:`sinusoidal_ground`), runs over them (:func:`wave_run`) and the rms
    reduction of §6.1.2 (:func:`rms_reduction`).

The models have unit static gain, so traces are "normalised" as the thesis's figures
are. Cushion pressure is proportional to heave acceleration in all of them
(``A_e dP_c = m h''``, Appendix C section 6), so a cushion-pressure or an
acceleration trace is modelled as the response to the wave *acceleration* ``h_w''``
through the same transfer function (Eq 7.5 written for ``h''``).

Distances are in feet where the thesis gives feet (the wave trains, ``L``); times in
seconds, frequencies in rad/s.
"""

from __future__ import annotations

from hoverlib.craft.heave import damping, loop, models, nearest_loop, waves
from hoverlib.craft.heave.damping import *  # noqa: F403
from hoverlib.craft.heave.loop import *  # noqa: F403
from hoverlib.craft.heave.models import *  # noqa: F403
from hoverlib.craft.heave.nearest_loop import *  # noqa: F403
from hoverlib.craft.heave.waves import *  # noqa: F403

#: every public name of the five modules (each module's own ``__all__``)
__all__ = [*models.__all__, *loop.__all__, *nearest_loop.__all__, *damping.__all__, *waves.__all__]
