"""The Chapter 7 page (dynamic analysis): the identifications as surrogate experiments, and the heave loop.

:mod:`hoverlib.chapters.ch7.inputs`
    the page's :class:`Inputs` and its ledger (:data:`LEDGER`, :func:`compare`);
:mod:`hoverlib.chapters.ch7.surrogates`
    the surrogate experiments of Figs 7.2-7.17 and the fits identified from them;
:mod:`hoverlib.chapters.ch7.surrogate_rows`
    the surrogate ledger rows of Eqs 7.1-7.12: their tolerances and identifiability;
:mod:`hoverlib.chapters.ch7.identification`
    what the identifications show, section by section (Fig 7.4's rise times against
    Appendices A and B, the releases of Fig 7.5, the 3.3 ft waves, the hold);
:mod:`hoverlib.chapters.ch7.loop`
    the loop of Fig 7.10 against Eq 7.12 (the root locus of Fig 7.12) and Fig 7.8;
:mod:`hoverlib.chapters.ch7.height_loss`
    the loss of hover height of §§7.1.2 and 7.1.4, and the loop's effect on it at the
    arm speeds of the two Froude scalings;
:mod:`hoverlib.chapters.ch7.figures`
    the page's figures of surrogate records with their fits, drawn for the book's column;
:mod:`hoverlib.chapters.ch7.claims`
    the page's claims and verdicts (:data:`CLAIMS`), key results (:data:`KEY_ROWS`) and
    the rows each section compares (:data:`SECTION_ROWS`).

Every public name of the seven modules is a name of the package: ``ch7.fit(inputs, "fig7_2")``.
"""

from hoverlib.chapters.ch7 import (
    claims,
    figures,
    height_loss,
    identification,
    inputs,
    loop,
    surrogate_rows,
    surrogates,
)
from hoverlib.chapters.ch7.claims import *  # noqa: F403
from hoverlib.chapters.ch7.figures import *  # noqa: F403
from hoverlib.chapters.ch7.height_loss import *  # noqa: F403
from hoverlib.chapters.ch7.identification import *  # noqa: F403
from hoverlib.chapters.ch7.inputs import *  # noqa: F403
from hoverlib.chapters.ch7.loop import *  # noqa: F403
from hoverlib.chapters.ch7.surrogate_rows import *  # noqa: F403
from hoverlib.chapters.ch7.surrogates import *  # noqa: F403

__all__ = [
    *inputs.__all__,
    *surrogates.__all__,
    *surrogate_rows.__all__,
    *identification.__all__,
    *loop.__all__,
    *height_loss.__all__,
    *claims.__all__,
    *figures.__all__,
]
