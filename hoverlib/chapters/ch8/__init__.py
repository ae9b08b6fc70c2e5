"""The Chapter 8 page (future design of the heave control system): every rebuild of Tables 8.1-8.3 and Figs 8.1-8.7.

The page ``book/ch08_future_design.ipynb`` uses this one module; it gathers the public
names of the modules that rebuild the chapter, one section each:

:mod:`hoverlib.chapters.ch8.common`
    the page's inputs (:class:`Inputs`), its ledger rows (:data:`LEDGER`, :func:`compare`),
    its design problem (:func:`design_problem`) and the helpers the others share;
:mod:`hoverlib.chapters.ch8.sea`
    the sea (§8.1.3): Table 8.1 refitted over its inferred frequency range, the wave
    heights its filters imply;
:mod:`hoverlib.chapters.ch8.table8_2`
    Table 8.2 (§8.1.4): ``|D(jw)|`` of the design sea and ``|P(jw)|`` against the
    heave models of Chapter 7;
:mod:`hoverlib.chapters.ch8.table8_3`
    Table 8.3 cell by cell and column against column, and Fig 8.2's controller read
    off its dB column;
:mod:`hoverlib.chapters.ch8.design`
    the thesis's controller against its gain, the exact Wiener and LQG designs and
    their trade-off, Figs 8.1 and 8.2;
:mod:`hoverlib.chapters.ch8.simulation`
    the simulations of Figs 8.3-8.6;
:mod:`hoverlib.chapters.ch8.sea_states`
    one design across the sea states, the worst-case design and the gain schedule;
:mod:`hoverlib.chapters.ch8.assumptions`
    what the optimum assumes, tested: the output ``g``, the control channel, the noise
    floor and the actuation lag (margins and cost with the lag in the loop);
:mod:`hoverlib.chapters.ch8.claims`
    the page's claims and verdicts (:data:`CLAIMS`) and its key results (:data:`KEY_ROWS`).

The thesis numbers two equations 8.16 and two 8.17; this book calls them
8.16a/8.16b and 8.17a/8.17b in order of appearance (8.16a ``S = |D|^2 s_1``,
8.17a the fit error, 8.16b ``phi_u = |H|^2 {|D|^2 + |M/P|^2}``, 8.17b the controller
``C(s) = K s^2 / (s + 1.4)^4``).

Every result that depends on a reader's parameter (``data/parameters.csv``,
notebook ``ch08_future_design``) takes the page's :class:`Inputs` as its first argument
and is cached on it; results on the printed tables alone take none.
"""

from __future__ import annotations

from hoverlib.chapters.ch8 import assumptions as ch8_assumptions
from hoverlib.chapters.ch8 import claims as ch8_claims
from hoverlib.chapters.ch8 import common as ch8_common
from hoverlib.chapters.ch8 import design as ch8_design
from hoverlib.chapters.ch8 import sea as ch8_sea
from hoverlib.chapters.ch8 import sea_states as ch8_sea_states
from hoverlib.chapters.ch8 import simulation as ch8_simulation
from hoverlib.chapters.ch8 import spectrum_checks as ch8_spectrum_checks
from hoverlib.chapters.ch8 import table8_2 as ch8_table8_2
from hoverlib.chapters.ch8 import table8_3 as ch8_table8_3
from hoverlib.chapters.ch8 import working_precision as ch8_working_precision
from hoverlib.chapters.ch8.assumptions import *  # noqa: F403
from hoverlib.chapters.ch8.claims import *  # noqa: F403
from hoverlib.chapters.ch8.common import *  # noqa: F403
from hoverlib.chapters.ch8.design import *  # noqa: F403
from hoverlib.chapters.ch8.sea import *  # noqa: F403
from hoverlib.chapters.ch8.sea_states import *  # noqa: F403
from hoverlib.chapters.ch8.simulation import *  # noqa: F403
from hoverlib.chapters.ch8.spectrum_checks import *  # noqa: F403
from hoverlib.chapters.ch8.table8_2 import *  # noqa: F403
from hoverlib.chapters.ch8.table8_3 import *  # noqa: F403
from hoverlib.chapters.ch8.working_precision import *  # noqa: F403

#: every public name of the eleven modules (each module's own ``__all__``)
__all__ = [
    *ch8_common.__all__,
    *ch8_sea.__all__,
    *ch8_table8_2.__all__,
    *ch8_table8_3.__all__,
    *ch8_design.__all__,
    *ch8_simulation.__all__,
    *ch8_sea_states.__all__,
    *ch8_working_precision.__all__,
    *ch8_spectrum_checks.__all__,
    *ch8_assumptions.__all__,
    *ch8_claims.__all__,
]
