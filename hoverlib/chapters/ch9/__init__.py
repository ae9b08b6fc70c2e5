"""The Chapter 9 page (system synthesis): Fig 9.1, the ride discomfort index, ISO 2631-1:1997, the fan.

The page ``book/ch09_system_synthesis.ipynb`` uses this one module; it gathers the
public names of the modules that rebuild the chapter, one section each:

:mod:`hoverlib.chapters.ch9.iso1974`
    the Not-to-Exceed criterion (§9.1.2): the heave acceleration over the 10 ft waves,
    its one-third-octave spectra at model and full scale against ISO 2631 (1974)
    (Fig 9.1) and the exposure each allows;
:mod:`hoverlib.chapters.ch9.ride_index`
    the Output-to-Input criterion (Eqs 9.1-9.2, Fig 9.2) and the ride discomfort index
    (Eq 9.3, §9.1.3) of four designs per Beaufort number: no control, the thesis's
    controller and Chapter 8's exact Wiener and LQG designs on the craft, with their
    stability, their measurement-noise part, a sweep of ``lam`` and the relative motion;
:mod:`hoverlib.chapters.ch9.actuation_lag`
    those designs with the actuation lag of Eq 7.12 in their loop (Froude-scaled, as the
    thesis-controller column has it, or unscaled): stability, margins, D_i, noise part;
:mod:`hoverlib.chapters.ch9.iso1997`
    the re-assessment under ISO 2631-1:1997 of the sea states and the 10 ft-wave run;
:mod:`hoverlib.chapters.ch9.fan`
    the fan as control input (§9.2.1): Fig 9.6 from Table 5.1, the asymmetry of the
    pressure authority, moving the operating point, the blade-section Reynolds number;
:mod:`hoverlib.chapters.ch9.page_claims`
    the chapter's claims and their verdicts (:data:`CLAIMS`) and the page's key results (:data:`KEY_ROWS`);
:mod:`hoverlib.chapters.ch9.common`
    what they share: the page's inputs (:class:`Inputs`) and ledger rows (:data:`LEDGER`,
    :func:`compare`), the two cases and their heave models, the model-to-full-scale
    Froude scaling, the full-scale sea of Eq 8.15 and the transmissibility of a heave
    model, and the page's table formatter.

Every result that depends on a reader's parameter (``data/parameters.csv``, notebook
``ch09_system_synthesis``; Chapter 8's design problem, :mod:`hoverlib.craft.design_problem`,
at the page's own ``plant_model``, ``noise_power``, ``lam_design`` and ``beaufort``) takes
the page's :class:`Inputs` as its first argument and is cached on it.
"""

from __future__ import annotations

from hoverlib.chapters.ch9 import actuation_lag as ch9_actuation_lag
from hoverlib.chapters.ch9 import common as ch9_common
from hoverlib.chapters.ch9 import fan as ch9_fan
from hoverlib.chapters.ch9 import iso1974 as ch9_iso1974
from hoverlib.chapters.ch9 import iso1997 as ch9_iso1997
from hoverlib.chapters.ch9 import page_claims as ch9_page_claims
from hoverlib.chapters.ch9 import ride_index as ch9_ride_index
from hoverlib.chapters.ch9.actuation_lag import *  # noqa: F403
from hoverlib.chapters.ch9.common import *  # noqa: F403
from hoverlib.chapters.ch9.fan import *  # noqa: F403
from hoverlib.chapters.ch9.iso1974 import *  # noqa: F403
from hoverlib.chapters.ch9.iso1997 import *  # noqa: F403
from hoverlib.chapters.ch9.page_claims import *  # noqa: F403
from hoverlib.chapters.ch9.ride_index import *  # noqa: F403

#: every public name of the modules (each module's own ``__all__``)
__all__ = [
    *ch9_common.__all__,
    *ch9_iso1974.__all__,
    *ch9_ride_index.__all__,
    *ch9_actuation_lag.__all__,
    *ch9_iso1997.__all__,
    *ch9_fan.__all__,
    *ch9_page_claims.__all__,
]
