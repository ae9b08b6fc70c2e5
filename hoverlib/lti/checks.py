"""Argument checks of the time responses: sample times, input samples, the hold, a finite output.

Each raises a ``ValueError`` that names the argument and the problem; they are shared by
:mod:`hoverlib.lti.response` and :mod:`hoverlib.lti.discretisation`.
"""

from __future__ import annotations

import numpy as np

__all__ = ["HOLDS", "UNIFORM_RTOL", "check_hold", "check_t", "check_u", "check_finite_output"]

#: The input holds: constant (``"zoh"``) or linear (``"foh"``) between samples.
HOLDS = ("zoh", "foh")

#: Relative tolerance on the sample spacing for the methods that need uniform ``t``.
UNIFORM_RTOL = 1e-8


def check_hold(hold: object) -> str:
    """``hold`` if it is ``"zoh"`` or ``"foh"``; a ``ValueError`` otherwise."""
    if hold not in HOLDS:
        raise ValueError(f"hold must be 'zoh' or 'foh', got {hold!r}")
    return str(hold)


def check_t(
    t: object, *, uniform: bool, nonneg: bool = False, method: str = "", hint: str = ""
) -> tuple[np.ndarray, float]:
    """``(t, dt)``: strictly increasing finite times, uniform when ``uniform`` (then ``dt`` is their spacing).

    ``hint`` ends the message for a non-uniform grid: what the caller can do instead
    (default: resample the record onto a uniform grid).
    """
    try:
        t = np.asarray(t, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"t must be a 1-D array of times in seconds: {exc}") from exc
    if t.ndim != 1 or t.size == 0:
        raise ValueError(f"t must be a non-empty 1-D array of times, got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise ValueError("t contains NaN or inf")
    step_ = np.diff(t)
    if step_.size and step_.min() <= 0:
        i = int(np.argmax(step_ <= 0))
        raise ValueError(f"t must be strictly increasing; t[{i}]={t[i]} >= t[{i + 1}]={t[i + 1]}")
    if nonneg and t[0] < 0:
        raise ValueError(f"t must start at or after the step/impulse at t=0; t[0]={t[0]}")
    dt = float("nan")
    if uniform:
        if t.size < 2:
            raise ValueError(f"method {method!r} needs at least two samples in t")
        dt = float(t[-1] - t[0]) / (t.size - 1)
        dev = float(np.max(np.abs(step_ - dt)))
        if dev > UNIFORM_RTOL * dt:
            raise ValueError(
                f"method {method!r} needs uniformly spaced t: the spacing varies by {dev:.3g} s "
                f"about dt={dt:.6g} s; {hint or 'resample the record onto a uniform grid'}"
            )
    return t, dt


def check_u(u: object, t: np.ndarray) -> np.ndarray:
    """``u`` as finite real samples, one per time of ``t``; a ``ValueError`` naming the problem otherwise."""
    try:
        u = np.asarray(u, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"u must be a 1-D array of real input samples: {exc}") from exc
    if u.ndim != 1:
        raise ValueError(f"u must be 1-D, got shape {u.shape}")
    if u.size != t.size:
        raise ValueError(f"u and t must have the same length; len(u)={u.size}, len(t)={t.size}")
    if not np.all(np.isfinite(u)):
        raise ValueError("u contains NaN or inf")
    return u


def check_finite_output(y: np.ndarray, p: np.ndarray) -> np.ndarray:
    """``y``, or a ``ValueError`` saying where it overflowed and which poles ``p`` are unstable."""
    if not np.all(np.isfinite(y)):
        i = int(np.argmax(~np.isfinite(y)))
        unstable = p[p.real > 0]
        raise ValueError(
            f"the response overflowed double precision at sample {i}; the model is "
            f"{'unstable, poles ' + str(unstable) if unstable.size else 'ill-scaled'}: "
            "shorten t or rescale the model"
        )
    return y
