"""Optimal feedback design for a disturbed plant (Chapter 8, Appendix G): the realisable Wiener solution and LQG.

The loop of Fig 8.1: a disturbance ``D v`` (``v`` unit white noise) enters at
the input of the plant ``P``, the controller sees the plant output ``g`` plus
measurement noise ``M n`` and feeds back ``u = -C (g + M n)``; the design
minimises ``g^2 + lam u^2`` (Eq 8.2).

:mod:`hoverlib.wiener.spectral_factorisation`
    mean squares as H2 norms (Eq G3), spectral factors (Eqs G6-G7), the causal part;
:mod:`hoverlib.wiener.feedback_system`
    the blocks of Fig 8.1, the loop closed around a controller, its mean squares, white noise;
:mod:`hoverlib.wiener.optimal`
    the realisable Wiener optimum (Eqs 8.11-8.14, G8): :func:`~hoverlib.wiener.optimal_h`,
    :func:`~hoverlib.wiener.controller`, :func:`~hoverlib.wiener.design`;
:mod:`hoverlib.wiener.noise`
    spectral-density conventions and sampled white noise (:func:`~hoverlib.wiener.white_noise`);
:mod:`hoverlib.wiener.lqg`
    the LQG design (Kalman filter and state feedback, §8.0): :func:`~hoverlib.wiener.lqg_design`,
    :func:`~hoverlib.wiener.lqg_controller`;
:mod:`hoverlib.wiener.stability`
    gain and phase margins of a loop (:func:`~hoverlib.wiener.margins`, python-control's ``stability_margins``).
"""

from hoverlib.wiener.feedback_system import Loop, loop
from hoverlib.wiener.lqg import LQGDesign, lqg_controller, lqg_design
from hoverlib.wiener.noise import CONVENTIONS, noise_intensity, white_noise
from hoverlib.wiener.optimal import Design, controller, design, noncausal_h, optimal_h, thesis_controller
from hoverlib.wiener.spectral_factorisation import causal_part, h2_norm2, spectral_factor
from hoverlib.wiener.stability import Margins, margins

__all__ = [
    "optimal_h",
    "noncausal_h",
    "controller",
    "Design",
    "design",
    "thesis_controller",
    "h2_norm2",
    "spectral_factor",
    "causal_part",
    "white_noise",
    "noise_intensity",
    "CONVENTIONS",
    "Loop",
    "loop",
    "lqg_controller",
    "LQGDesign",
    "lqg_design",
    "Margins",
    "margins",
]
