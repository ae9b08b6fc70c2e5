"""The one experiment type: an input and the traces it produced, as Chapter 3 fits them.

Section 3.1.2 of the thesis ("Design of experiments") and every identification of
Chapter 7 work on records of the same shape: an input applied to the rig and one
or more output traces recorded at the same instants (blade angle, loop and
cushion pressure after one servo step; heave, cushion pressure and acceleration
over a wave train). :class:`~hoverlib.ident.experiment.Experiment` holds such a record, measured or
**surrogate**; :func:`hoverlib.ident.fit_tf` and :func:`hoverlib.ident.fit_chain`
both take it; a simulated (surrogate) experiment is one whose traces come from a model
with seeded noise.

Like python-control's ``TimeResponseData``, a single-trace experiment unpacks
like a tuple, ``t, u, y = exp``, and an experiment draws itself
(:meth:`~hoverlib.ident.experiment.Experiment.plot`).

Vocabulary used across the library: ``dt`` is the sampling interval (s), ``hold``
the input between samples (``"zoh"`` constant, ``"foh"`` linear), ``rng`` a
random generator or its integer seed.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

__all__ = ["Experiment", "random_binary_input", "as_array"]

_HOLDS = ("zoh", "foh")


def as_array(a: Any, what: str) -> np.ndarray:
    """``a`` as a finite 1-D float array; a ``ValueError`` naming ``what`` otherwise."""
    try:
        arr = np.asarray(a, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{what} must be an array of real numbers: {exc}") from None
    if arr.ndim != 1:
        arr = np.squeeze(arr)
    if arr.ndim != 1:
        raise ValueError(f"{what} must be one-dimensional, got shape {np.shape(a)}")
    if not np.all(np.isfinite(arr)):
        bad = int(np.count_nonzero(~np.isfinite(arr)))
        raise ValueError(f"{what} contains {bad} NaN or infinite value(s)")
    return arr


@dataclass(frozen=True, eq=False)
class Experiment:
    """A recorded (or surrogate) experiment: input ``u`` and output traces at uniform times ``t``.

    Parameters
    ----------
    t : array_like
        Uniformly spaced, increasing sample times (s).
    u : array_like
        The input samples (the default input of every trace).
    traces : array_like or mapping
        One output trace (an array, named ``"y"``) or ``{name: samples}``.
    inputs : mapping, optional
        ``{trace name: input samples}`` for traces driven by another input than ``u``
        (a cushion-pressure trace driven by the wave *acceleration*, say).
    weights : mapping, optional
        ``{trace name: per-sample weights omega_i}`` of Eq 3.12 (default 1).
    hold : {"zoh", "foh"}
        The input between samples: held constant (a step, a D/A drive) or linear.
    name, description : str
        A label, and what was done (a surrogate's description starts with "surrogate").
    clean : mapping, optional
        Surrogate only: the noise-free traces (and noise-free components not recorded).
    true_model : mapping, optional
        Surrogate only: the model each trace was simulated from.
    noise : float, optional
        Surrogate only: the noise standard deviation as a fraction of each clean trace's rms.
    events : mapping, optional
        Named instants (s), e.g. ``"wave_start"``, ``"point_A"``.

    Raises
    ------
    ValueError
        Unequal lengths, NaN or inf samples (naming the array), non-uniform ``t``, fewer
        than 3 samples, negative weights, an unknown hold.
    """

    t: np.ndarray
    u: np.ndarray
    traces: Mapping[str, np.ndarray] | np.ndarray
    inputs: Mapping[str, np.ndarray] = field(default_factory=dict)
    weights: Mapping[str, np.ndarray] = field(default_factory=dict)
    hold: str = "zoh"
    name: str = ""
    description: str = ""
    clean: Mapping[str, np.ndarray] = field(default_factory=dict)
    true_model: Mapping[str, object] = field(default_factory=dict)
    noise: float | None = None
    events: Mapping[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        label = f"experiment {self.name!r}" if self.name else "experiment"
        t = as_array(self.t, f"{label}: t")
        n = t.size
        if n < 3:
            raise ValueError(f"{label}: needs at least 3 samples, got {n}")
        d = np.diff(t)
        dt = float((t[-1] - t[0]) / (n - 1))
        if dt <= 0 or np.max(np.abs(d - dt)) > 1e-6 * dt:
            raise ValueError(
                f"{label}: t must be uniformly spaced and increasing (spacing varies from "
                f"{d.min():.6g} s to {d.max():.6g} s); resample the data first"
            )
        traces = self.traces
        if not isinstance(traces, Mapping):
            traces = {"y": traces}
        if not traces:
            raise ValueError(f"{label}: no trace")

        def sized(a: Any, what: str) -> np.ndarray:
            arr = as_array(a, f"{label}: {what}")
            if arr.size != n:
                raise ValueError(f"{label}: {what} has {arr.size} samples but t has {n}")
            return arr

        tr = {str(k): sized(v, f"trace {k!r}") for k, v in traces.items()}
        ins = {}
        for k, v in dict(self.inputs).items():
            if k not in tr:
                raise ValueError(f"{label}: input given for unknown trace {k!r}; traces are {list(tr)}")
            ins[k] = sized(v, f"input of trace {k!r}")
        ws = {}
        for k, v in dict(self.weights).items():
            if k not in tr:
                raise ValueError(f"{label}: weights given for unknown trace {k!r}; traces are {list(tr)}")
            w = sized(v, f"weights of trace {k!r}")
            if np.any(w < 0):
                raise ValueError(f"{label}: weights of trace {k!r} must be non-negative")
            ws[k] = w
        if self.hold not in _HOLDS:
            raise ValueError(f"{label}: hold must be 'zoh' or 'foh', got {self.hold!r}")
        if self.noise is not None and not self.noise >= 0:
            raise ValueError(f"{label}: noise level must be non-negative, got {self.noise}")
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "u", sized(self.u, "u"))
        object.__setattr__(self, "traces", tr)
        object.__setattr__(self, "inputs", ins)
        object.__setattr__(self, "weights", ws)
        object.__setattr__(self, "clean", {k: np.asarray(v, dtype=float) for k, v in dict(self.clean).items()})
        object.__setattr__(self, "true_model", dict(self.true_model))
        object.__setattr__(self, "events", {k: float(v) for k, v in dict(self.events).items()})

    # -- access
    @property
    def dt(self) -> float:
        """Sampling interval (s)."""
        return float((self.t[-1] - self.t[0]) / (self.t.size - 1))

    @property
    def surrogate(self) -> bool:
        """True for a surrogate (simulated) experiment."""
        return self.description.startswith("surrogate") or "surrogate" in self.name

    @property
    def names(self) -> list[str]:
        """The trace names, in order."""
        return list(self.traces)

    @property
    def y(self) -> np.ndarray:
        """The trace of a single-trace experiment."""
        return self.traces[self._only()]

    def input_of(self, trace: str) -> np.ndarray:
        """The input that drives ``trace``."""
        self._check_name(trace)
        return self.inputs.get(trace, self.u)

    def weights_of(self, trace: str) -> np.ndarray:
        """Per-sample weights of ``trace`` (ones if none were given)."""
        self._check_name(trace)
        w = self.weights.get(trace)
        return np.ones(self.t.size) if w is None else w

    @property
    def noise_sd(self) -> dict[str, float]:
        """Surrogate only: the absolute noise standard deviation of each recorded trace."""
        if self.noise is None:
            raise ValueError(f"experiment {self.name!r} is not a surrogate: its noise level is unknown")
        return {k: self.noise * float(np.sqrt(np.mean(self.clean[k] ** 2))) for k in self.traces}

    def _check_name(self, trace: str) -> None:
        if trace not in self.traces:
            raise KeyError(f"experiment {self.name!r}: no trace {trace!r}; traces are {list(self.traces)}")

    def _only(self) -> str:
        if len(self.traces) != 1:
            raise ValueError(
                f"experiment {self.name!r} has traces {list(self.traces)}: pick one, e.g. exp[{self.names[0]!r}]"
            )
        return next(iter(self.traces))

    def __getitem__(self, trace: str) -> Experiment:
        """The single-trace experiment of ``trace`` (its own input and weights)."""
        self._check_name(trace)
        keep = {trace}
        return replace(
            self,
            u=self.input_of(trace),
            traces={trace: self.traces[trace]},
            inputs={},
            weights={k: v for k, v in self.weights.items() if k in keep},
            clean={k: v for k, v in self.clean.items() if k == trace},
            true_model={k: v for k, v in self.true_model.items() if k == trace},
        )

    def __iter__(self):
        """``t, u, y = exp`` for a single-trace experiment."""
        return iter((self.t, self.input_of(self._only()), self.y))

    def split(self) -> list[Experiment]:
        """One single-trace experiment per trace (the list :func:`hoverlib.ident.fit_tf` fits)."""
        return [self[k] for k in self.traces]

    # -- derived records
    def window(self, start: float | None = None, stop: float | None = None) -> Experiment:
        """The record cut to ``start <= t <= stop``, times shifted to start at 0 (the state at ``start`` is lost)."""
        t = self.t
        keep = np.ones(t.size, bool)
        if start is not None:
            keep &= t >= start - 1e-9 * self.dt
        if stop is not None:
            keep &= t <= stop + 1e-9 * self.dt
        if np.count_nonzero(keep) < 3:
            raise ValueError(f"window [{start}, {stop}] of experiment {self.name!r} keeps fewer than 3 samples")

        def cut(d: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
            return {k: v[keep] for k, v in d.items() if np.shape(v) == t.shape}

        t0 = t[keep][0]
        return replace(
            self,
            t=t[keep] - t0,
            u=self.u[keep],
            traces=cut(self.traces),
            inputs=cut(self.inputs),
            weights=cut(self.weights),
            clean=cut(self.clean),
            events={k: v - t0 for k, v in self.events.items()},
        )

    def weighted_from(self, start: float) -> Experiment:
        """The same record with weights ``omega_i = 0`` before ``start`` (Eq 3.12): the cost counts from there."""
        w = (self.t >= start - 1e-9 * self.dt).astype(float)
        return replace(self, weights={k: self.weights_of(k) * w for k in self.traces})

    # -- drawing
    def plot(self, models: Mapping[str, object] | object | None = None, *, axes=None, normalise: bool = True,
             label: str = "identified model", title: str | None = None):  # fmt: skip
        """Draw each trace as dots (and, if given, each model's output as a line): one axis per trace.

        Parameters
        ----------
        models : control.TransferFunction or mapping, optional
            A model for every trace, or ``{trace: model}``; its output is simulated with
            :func:`hoverlib.lti.simulate` (the experiment's hold, from rest).
        axes : sequence of matplotlib axes, optional
        normalise : bool
            Divide each trace by the largest magnitude of its clean (or recorded) samples.
        label, title : str
            Legend label of the model lines, and the title of the first axis.

        Returns
        -------
        list of matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        from hoverlib import lti

        names = self.names
        if axes is None:
            fig, axes = plt.subplots(len(names), 1, figsize=(8, 2.2 + 1.6 * len(names)), sharex=True, squeeze=False)
            axes = list(axes[:, 0])
        kind = "surrogate record" if self.surrogate else "record"
        for ax, k in zip(axes, names, strict=True):
            ref = self.clean.get(k, self.traces[k])
            scale = float(np.max(np.abs(ref))) if normalise and np.any(ref) else 1.0
            ax.plot(self.t, self.traces[k] / scale, ".", ms=1.8, color="0.45", label=f"{k}, {kind}")
            g = models.get(k) if isinstance(models, Mapping) else models
            if g is not None:
                y = lti.simulate(g, self.t, self.input_of(k), self.hold)
                ax.plot(self.t, y / scale, "-", color="C3", lw=1.2, label=label)
            ax.set_ylabel("normalised" if normalise else k)
            ax.legend(fontsize=7, loc="best")
        axes[-1].set_xlabel("time t (s)")
        if title:
            axes[0].set_title(title)
        return axes


def random_binary_input(n: int, rng: Any, *, samples_per_level: int = 10) -> np.ndarray:
    """A random binary (+1/-1) input of ``n`` samples, each level held ``samples_per_level`` samples.

    A PRBS-like test signal (section 3.1.2), rich over frequencies up to about
    ``1 / (samples_per_level dt)``. ``rng`` is a :class:`numpy.random.Generator` or a seed.
    """
    if int(n) != n or n < 1 or int(samples_per_level) != samples_per_level or samples_per_level < 1:
        raise ValueError(
            f"n and samples_per_level must be positive integers, got n={n}, samples_per_level={samples_per_level}"
        )
    rng = np.random.default_rng(rng)
    levels = rng.choice([-1.0, 1.0], size=-(-int(n) // int(samples_per_level)))
    return np.repeat(levels, int(samples_per_level))[: int(n)]
