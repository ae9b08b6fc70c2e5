"""Time responses of linear models: one exact simulator, realisations, partial fractions, factored forms.

The thesis (Chapter 3, Appendix D) computes the response of a transfer function
by Runge-Kutta integration of its companion realisation (Eq 3.3 / D.9) and by the
inverse Laplace transform of its partial fractions (Eq 3.4 / D.13); this package
does both, plus the exact response of the sampled model under a zero- or
first-order hold, which the identification costs use.

:mod:`hoverlib.lti.response`
    :func:`~hoverlib.lti.simulate`, :func:`~hoverlib.lti.simulate_zpk`, :func:`~hoverlib.lti.step`,
    :func:`~hoverlib.lti.impulse`;
:mod:`hoverlib.lti.discretisation`
    the exact discretisation under a hold (:func:`~hoverlib.lti.discretise`) and its fast path
    (:class:`~hoverlib.lti.SampledInput`);
:mod:`hoverlib.lti.factors`
    the factored form (zeros, poles, gain) and the factors ``(s + a)``, ``(s^2 + b s + c)``;
:mod:`hoverlib.lti.fractions`
    partial fractions, with clusters of near-repeated poles as blocks;
:mod:`hoverlib.lti.realisation`
    companion and modal realisations, Runge-Kutta integration;
:mod:`hoverlib.lti.reference`
    extended-precision reference responses (mpmath).
"""

from hoverlib.lti.checks import HOLDS
from hoverlib.lti.discretisation import Discretisation, SampledInput, discretise, discretise_zpk
from hoverlib.lti.factors import zpk_data
from hoverlib.lti.fractions import CLUSTER_TOL
from hoverlib.lti.realisation import companion, from_companion, modal
from hoverlib.lti.response import (
    METHODS,
    impulse,
    partial_fractions,
    relative_error,
    simulate,
    simulate_zpk,
    step,
)

__all__ = [
    "METHODS",
    "HOLDS",
    "CLUSTER_TOL",
    "companion",
    "from_companion",
    "modal",
    "zpk_data",
    "partial_fractions",
    "Discretisation",
    "discretise",
    "discretise_zpk",
    "SampledInput",
    "step",
    "impulse",
    "simulate",
    "simulate_zpk",
    "relative_error",
]
