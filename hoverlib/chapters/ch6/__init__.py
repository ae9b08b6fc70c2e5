"""The Chapter 6 page (system performance): the inner-loop height loss, the 40 % and the 22.4 %, and their ledger rows.

* §6.1.1 (Fig 6.2, Eqs 6.1-6.2): with the cushion-pressure loop alone the blade
  angle moves from 12° to 7° at the equilibrium cushion pressure, and the craft
  settles lower by ``h_L = h_E - h_B``. Rebuilt from ``P_c = f(alpha, h)``, the
  Table 5.1 interpolant :class:`hoverlib.craft.static.PcMap` (read-only use): for each
  equilibrium height ``h_E``, ``P_ce = f(12°, h_E)`` and ``h_B`` solves
  ``f(7°, h_B) = P_ce``. The thesis prints no ``h_E`` or ``h_L``, so the rows are
  *rebuilt only*, at three heights.
* §6.1.2 (Figs 6.3-6.4): "up to 40 % rms" attenuation of the heave acceleration over
  the 10 ft waves. The open loop is Eq 7.11 (:func:`hoverlib.craft.heave.wave_acceleration`);
  the closed loop is read three ways (the loops of Fig 7.10 fitted to Eq 7.12 that Chapter 7
  draws in Fig 7.12, :mod:`hoverlib.craft.heave.nearest_loop`): the acceleration loop nearest
  Eq 7.12, the loop that puts Eq 7.12's pair exactly (its real pole then far from 10), and
  Eq 7.12's own poles with the series-lag numerator the Chapter 7 surrogate uses. The arm speed is not
  printed, so the reduction is a curve over speed (:func:`hoverlib.craft.heave.rms_reduction`).
  Fig 6.3's traces are simulated from the same models (:func:`wave_responses`, drawn by
  :meth:`WaveRuns.plot`): no noise, no surrogate identification, the printed models driven by the run.
* both Froude readings of the arm speed (:mod:`hoverlib.craft.arm_speed`): an assumed
  full-scale 30-35 kn in earth gravity (22-26 ft/s, where the surrogates' 25 ft/s lies) and
  in the arm's field from the hover balance (about 3 g, 39-45 ft/s); the reduction and the
  height-loss ratio at each (:func:`scaling_table`, :func:`reduction_in_field`).
* §6.1.3 (Eqs 6.3-6.5): the aerodynamic drag ``D_aero = W C_DC (S_F/A_e) K`` with
  ``K = (rho g / 2) Fr^2 / (P_c / L)``, and what the measured 22.4 % reduction implies.

Every input a reader may change (``alpha_open_deg``, ``alpha_closed_deg``,
``arm_speed_ft_s``, ``arm_speed_min_ft_s``, ``arm_speed_max_ft_s``, ``n_waves``,
``wavelength_ft``, ``lag_pole_rad_s``, ``c_rise_over_c_drop``, ``drag_reduction_pct``: the
parameters of ``ch06_system_performance`` in ``data/parameters.csv``) is a field of
:class:`Inputs`, which the functions that depend on it take as their first argument;
results are cached on it.
"""

from hoverlib.chapters.ch6 import claims, drag, height_loss, inputs, reduction
from hoverlib.chapters.ch6.claims import *  # noqa: F403
from hoverlib.chapters.ch6.drag import *  # noqa: F403
from hoverlib.chapters.ch6.height_loss import *  # noqa: F403
from hoverlib.chapters.ch6.inputs import *  # noqa: F403
from hoverlib.chapters.ch6.reduction import *  # noqa: F403

__all__ = [*inputs.__all__, *height_loss.__all__, *reduction.__all__, *drag.__all__, *claims.__all__]
