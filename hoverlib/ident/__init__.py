"""Parameter identification by output-error minimisation (Chapter 3, Appendix E), with uncertainty.

A linear transfer function (Eq 3.1) is fitted to recorded responses by
minimising the sum of squared output errors (Eqs 3.12-3.14) with Powell's
conjugate directions, the Davidon-Fletcher-Powell search, or least squares;
the start model comes from the data (SRIVC), and the covariance of the estimate
from the Jacobian at the optimum.

:mod:`hoverlib.ident.experiment`
    the one experiment type: an input, traces, a hold, measured or surrogate;
:mod:`hoverlib.ident.parametrisation`
    coefficients (Eq 3.1) or poles and zeros;
:mod:`hoverlib.ident.start_estimate`
    a start model from the data (SRIVC);
:mod:`hoverlib.ident.search`
    the thesis's Powell with its Coggins line search, and DFP;
:mod:`hoverlib.ident.fit`
    the costs (Eqs 3.12-3.14), :func:`~hoverlib.ident.fit_tf` and its :class:`~hoverlib.ident.FitResult`;
:mod:`hoverlib.ident.chain`
    :func:`~hoverlib.ident.fit_chain`, a chain of blocks with a trace after each (Eqs 7.1-7.3);
:mod:`hoverlib.ident.uncertainty`
    covariance, Cramér-Rao bound, delta method.
"""

from hoverlib.ident.chain import ChainFitResult, fit_chain
from hoverlib.ident.costs import cost, multi_trace_cost
from hoverlib.ident.fit import FitResult, fit_tf
from hoverlib.ident.problem import METHODS, UnstableDataWarning
from hoverlib.ident.summary import FitSummary
from hoverlib.ident.uncertainty import Estimate, delta_method

__all__ = [
    "METHODS",
    "UnstableDataWarning",
    "cost",
    "multi_trace_cost",
    "Estimate",
    "delta_method",
    "FitResult",
    "fit_tf",
    "FitSummary",
    "ChainFitResult",
    "fit_chain",
]
