"""The thesis's own spectral ride criteria (Ch. 9): the transfer chain (Eqs 9.1-9.2), the discomfort index (Eq 9.3).

:class:`~hoverlib.ride.TransferChain` is the product ``G = G_1 G_2 ... G_n`` and the response
spectral density ``phi_q = |G|^2 S`` (Eqs 9.1-9.2); :func:`~hoverlib.ride.ride_discomfort_index`
is Eq 9.3 in the form the equation must have (the square root outside the
integral). Frequencies in Hz, spectral densities one-sided per Hz.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import control
import numpy as np
import pandas as pd

from hoverlib.ride.checks import check_array, check_grid, check_on_grid, check_positive
from hoverlib.ride.iso2631_1997 import integrate_psd, weight_values

__all__ = ["ride_discomfort_index", "TransferChain"]


# --------------------------------------------------------------------------- Eq 9.3


def ride_discomfort_index(
    f_hz: object,
    transmissibility: object,
    sea_psd: object,
    *,
    weighting: object = "vertical",
    f_low: float = 0.1,
    f_t: float | None = None,
) -> float:
    """Ride discomfort index: the weighted rms response to a sea, ``D_i = [integral |W|^2 |G|^2 phi_u df]^(1/2)``.

    The integral runs from ``f_low`` to ``f_t`` (Eq 9.3). Eq 9.3 as the thesis writes it
    puts the square root *inside* the integral and writes the upper limit ``f`` for the
    truncation frequency ``f_t``; an rms index must be the root of the integrated
    spectral density, which is what this function evaluates.

    Parameters
    ----------
    f_hz : array_like
        Strictly increasing positive frequency grid (Hz).
    transmissibility : array_like
        ``|G(f)|`` on ``f_hz``: vertical acceleration at the crew station per
        unit wave height, (m/s^2)/m.
    sea_psd : array_like
        The sea spectral density ``phi_u(f)`` on ``f_hz``: one-sided wave-height
        spectrum in m^2/Hz.
    weighting
        ``"vertical"`` uses ISO 2631-1:1997 W_k (the thesis's Fig 9.3 weighting,
        after its ref. 82, is lost with the figures); also ``"motion sickness"``
        (W_f), ``"lateral"`` (W_d), ``"none"``, a callable or an array on the grid.
    f_low : float
        Lower limit (Hz); the thesis's 0.1 Hz.
    f_t : float, optional
        Truncation frequency (Hz); default the top of the grid.

    Returns
    -------
    float
        D_i in m/s^2 rms (divide by g for the aircraft index in g).

    Raises
    ------
    ValueError
        On mismatched grids, negative or non-finite spectra, a non-increasing or
        non-positive ``f_hz``, or limits outside the grid (``f_low < f_t``).
    """
    f = check_grid("f_hz", f_hz)
    g = check_array("transmissibility", transmissibility)
    s = check_array("sea_psd", sea_psd)
    for name, arr in (("transmissibility", g), ("sea_psd", s)):
        if arr.shape != f.shape:
            raise ValueError(f"{name} has shape {arr.shape} but f_hz has {f.shape}: the grids must match")
        if np.any(arr < 0):
            raise ValueError(f"{name} must not be negative (|G| is a modulus, phi_u a spectral density)")
    hi = f[-1] if f_t is None else float(f_t)
    lo = float(f_low)
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise ValueError("f_low and f_t must be finite")
    if not (f[0] <= lo < hi <= f[-1]):
        raise ValueError(
            f"limits f_low = {lo:g} Hz, f_t = {hi:g} Hz must satisfy {f[0]:g} <= f_low < f_t <= {f[-1]:g} "
            "(inside the frequency grid)"
        )
    integrand = weight_values(f, weighting) ** 2 * g**2 * s
    return math.sqrt(integrate_psd(f, integrand, lo, hi))


# --------------------------------------------------------------------------- Eqs 9.1-9.2


def _freqresp(sys: control.TransferFunction, f_hz: np.ndarray) -> np.ndarray:
    num = np.atleast_1d(np.squeeze(sys.num[0][0])).astype(float)
    den = np.atleast_1d(np.squeeze(sys.den[0][0])).astype(float)
    s = 2j * np.pi * f_hz
    return np.polyval(num, s) / np.polyval(den, s)


@dataclass
class TransferChain:
    """A transfer chain, ``G`` the product of its blocks' transfer functions (Eq 9.2, craft to passenger).

    Parameters
    ----------
    blocks : sequence of (name, block)
        In order from the input (the sea) to the output (the passenger), e.g.
        "cushion to hull", "hull to floor", ..., "seat to person". A block is a
        SISO continuous-time ``control.TransferFunction`` (it may be improper:
        a wave-height-to-acceleration block is ``s^2`` times a displacement
        transfer function; only frequency responses are taken), or a callable
        returning the modulus ``|G_i|`` at an array of frequencies in Hz (for a
        non-rational factor such as the averaging of the sea over the cushion).

    Examples
    --------
    >>> import control
    >>> from hoverlib.ride import TransferChain
    >>> c = TransferChain([("a", control.tf([2.0], [1.0])), ("b", lambda f: 3.0 + 0 * f)])
    >>> float(c.magnitude([1.0])[0])
    6.0
    """

    blocks: Sequence[tuple[str, object]]

    def __post_init__(self) -> None:
        if not self.blocks:
            raise ValueError("a transfer chain needs at least one block")
        for name, sys in self.blocks:
            if isinstance(sys, control.TransferFunction):
                if sys.ninputs != 1 or sys.noutputs != 1:
                    raise ValueError(f"block {name!r} must be SISO")
                if not sys.isctime():
                    raise ValueError(f"block {name!r} must be continuous-time")
            elif not callable(sys):
                raise ValueError(f"block {name!r} must be a control.TransferFunction or a callable |G_i|(f_hz)")

    @property
    def names(self) -> list[str]:
        """Block names, input to output."""
        return [n for n, _ in self.blocks]

    def total(self) -> control.TransferFunction:
        """``G(s)``, the product of the blocks (Eq 9.2), when every block is a transfer function.

        Raises
        ------
        ValueError
            If a block is a modulus function (non-rational), which has no transfer function.
        """
        tfs = [sys for _, sys in self.blocks]
        bad = [n for n, sys in self.blocks if not isinstance(sys, control.TransferFunction)]
        if bad:
            raise ValueError(f"block(s) {bad} are modulus functions: the chain has no rational G(s)")
        out = tfs[0]
        for sys in tfs[1:]:
            out = out * sys
        return out

    def block_magnitudes(self, f_hz: object) -> pd.DataFrame:
        """``|G_i(j 2 pi f)|`` of every block and of the product, one column each, indexed by ``f_hz``."""
        f = check_positive("f_hz", f_hz).ravel()
        cols = {}
        for name, sys in self.blocks:
            if isinstance(sys, control.TransferFunction):
                cols[name] = np.abs(_freqresp(sys, f))
            else:
                m = check_array(f"|G| of block {name!r}", sys(f))
                if m.shape != f.shape or np.any(m < 0):
                    raise ValueError(f"block {name!r} must return one non-negative modulus per frequency")
                cols[name] = m
        cols["G (product)"] = np.prod(np.vstack(list(cols.values())), axis=0)
        return pd.DataFrame(cols, index=pd.Index(f, name="f_hz"))

    def magnitude(self, f_hz: object) -> np.ndarray:
        """``|G(j 2 pi f)|`` of the whole chain."""
        return self.block_magnitudes(f_hz)["G (product)"].to_numpy()

    def response_psd(self, f_hz: object, input_psd: object) -> np.ndarray:
        """Eq 9.1, ``phi_q(f) = |G(j 2 pi f)|^2 S(f)``, for an input spectral density on the grid ``f_hz``.

        Raises
        ------
        ValueError
            On a bad grid, or a mismatched or negative input spectrum.
        """
        f = check_grid("f_hz", f_hz)
        s = check_on_grid("input_psd", input_psd, f)
        return self.magnitude(f) ** 2 * s

    def plot(self, f_hz: object, ax=None):  # noqa: ANN001, ANN201 (matplotlib)
        """Bode magnitude of each block (dashed) and of the product (solid, markers); returns the axes."""
        import matplotlib.pyplot as plt

        ax = plt.gca() if ax is None else ax
        mags = self.block_magnitudes(f_hz)
        markers = "sv^<>dph"
        for i, name in enumerate(self.names):
            ax.loglog(mags.index, mags[name], "--", marker=markers[i % len(markers)], markevery=0.1, ms=4, label=name)
        ax.loglog(mags.index, mags["G (product)"], "k-", marker="o", markevery=0.1, ms=4, label="G = product (Eq 9.2)")
        ax.set(xlabel="frequency (Hz)", ylabel="|G_i(j2πf)|")
        ax.legend(fontsize=8)
        return ax
