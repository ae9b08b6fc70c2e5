"""The surrogate experiments of Chapter 7 (sections 7.1.1-7.1.6) and the fits identified from them.

Each identification of Chapter 7 is rebuilt as a surrogate experiment
(:mod:`hoverlib.craft.surrogate`): the experiment the thesis describes is simulated from
the thesis's own identified model, seeded noise is added, and the model is identified
again with :func:`hoverlib.ident.fit_tf` (or :func:`hoverlib.ident.chain.fit_chain`) from
its own data-driven start (``x0=None``). A surrogate fit shows identifiability, never
agreement with the thesis's experiment.

The page's choices are fields of :class:`~hoverlib.chapters.ch7.inputs.Inputs`:
``surrogate_noise`` (s.d. as a fraction of each clean trace's rms), ``surrogate_dt``
(sampling interval; the release tests sample four times faster),
``surrogate_record_scale`` (every free record length relative to its default),
``surrogate_hold`` (the input between samples, for the surrogate and the fit alike) and
``surrogate_seed`` (each experiment adds its fixed offset of :data:`SEED_OFFSETS`). Every
experiment (:func:`experiment`) and fit (:func:`fit`) is cached on the inputs.
"""

from __future__ import annotations

import functools
from collections.abc import Callable

import numpy as np

from hoverlib import ident
from hoverlib.chapters.ch7.inputs import Inputs
from hoverlib.craft import surrogate as S
from hoverlib.ident.chain import fit_chain
from hoverlib.ident.experiment import Experiment
from hoverlib.thesis import models

__all__ = [
    "SEED_OFFSETS",
    "METHOD",
    "CHAIN_TRACES",
    "FIG7_14_READINGS",
    "experiment",
    "fit",
    "release_window",
    "point_a_time",
]


def _free(inputs: Inputs, default_s: float) -> float:
    return default_s * float(inputs.surrogate_record_scale)


def _kw(inputs: Inputs, k: int, *, fast: bool = False) -> dict:
    """The surrogate builders' keyword arguments from ``inputs`` (figure offset ``k``)."""
    dt = float(inputs.surrogate_dt) / (4.0 if fast else 1.0)
    return {"rng": int(inputs.surrogate_seed) + k, "noise": float(inputs.surrogate_noise), "dt": dt,
            "hold": inputs.surrogate_hold}  # fmt: skip


#: Each surrogate experiment's seed is ``surrogate_seed`` plus its fixed offset here (release ``i``
#: of §7.1.2 adds ``i`` as well); the offsets are the experiments' order, not figure numbers.
SEED_OFFSETS = {"fig7_2": 1, "fig7_3": 2, "fig7_4": 3, "release": 5, "fig7_7": 7, "fig7_9": 8, "fig7_14": 9,
                "fig7_11": 10, "fig7_16": 11, "fig7_17": 12}  # fmt: skip


_EXPERIMENTS: dict[str, Callable[[Inputs], Experiment]] = {
    "fig7_2": lambda i: S.surrogate_g_alpha_random(**_kw(i, SEED_OFFSETS["fig7_2"]), duration_s=_free(i, 1.0)),
    "fig7_3": lambda i: S.surrogate_inner_loop_step(**_kw(i, SEED_OFFSETS["fig7_3"]), duration_s=_free(i, 0.6)),
    "fig7_4": lambda i: S.surrogate_cushion_pressure_step(**_kw(i, SEED_OFFSETS["fig7_4"]), duration_s=_free(i, 0.6)),
    "fig7_7": lambda i: S.surrogate_waves_10ft("third_order", **_kw(i, SEED_OFFSETS["fig7_7"]), tail_s=_free(i, 0.8)),
    "fig7_9": lambda i: S.surrogate_waves_10ft("flat_plate", **_kw(i, SEED_OFFSETS["fig7_9"]), tail_s=_free(i, 0.8)),
    "fig7_11": lambda i: S.surrogate_waves_10ft("closed_loop", **_kw(i, SEED_OFFSETS["fig7_11"]),
                                                tail_s=_free(i, 0.8)),
    "fig7_14": lambda i: S.surrogate_waves_3p3ft(**_kw(i, SEED_OFFSETS["fig7_14"]), tail_s=_free(i, 0.6)),
    "fig7_16": lambda i: S.surrogate_cushion_craft_blade(**_kw(i, SEED_OFFSETS["fig7_16"]), duration_s=_free(i, 1.0)),
    "fig7_17": lambda i: S.surrogate_cushion_craft_release(**_kw(i, SEED_OFFSETS["fig7_17"]),
                                                           duration_s=_free(i, 0.6)),
}  # fmt: skip


def _release_index(index: object) -> int:
    """``index`` as one of the six releases of §7.1.2 (0 .. 5), or ValueError naming them."""
    n = len(S.RELEASE_OFFSETS_MM)
    ok = isinstance(index, (int, np.integer)) and not isinstance(index, bool) and 0 <= int(index) < n
    if not ok:
        raise ValueError(
            f"release index must be an integer 0..{n - 1} (the releases from {list(S.RELEASE_OFFSETS_MM)} mm), "
            f"got {index!r}"
        )
    return int(index)


@functools.cache
def experiment(inputs: Inputs, name: str, index: int | None = None) -> Experiment:
    """The surrogate experiment of figure ``name`` (``"fig7_2"`` ...; ``"release"`` with ``index``).

    Raises
    ------
    KeyError
        for an unknown ``name``.
    ValueError
        for a release ``index`` that is not one of the six releases (0 .. 5).
    """
    if name == "release":
        index = _release_index(index)
        k = _kw(inputs, SEED_OFFSETS["release"], fast=True)
        off = S.RELEASE_OFFSETS_MM[int(index)]
        return S.surrogate_release_test(off, **{**k, "rng": k["rng"] + int(index)}, duration_s=_free(inputs, 0.6))
    if name not in _EXPERIMENTS:
        raise KeyError(f"no surrogate experiment {name!r}; known: {sorted(_EXPERIMENTS)} and 'release'")
    return _EXPERIMENTS[name](inputs)


def _equal_weights(exps: list[Experiment]) -> np.ndarray:
    """``omega_j`` of Eq 3.13: one over each trace's mean square, so each trace counts equally."""
    return np.array([1.0 / float(np.mean(e.y**2)) for e in exps])


#: The search of every Chapter 7 fit: Levenberg-Marquardt, which reaches the minimum that the
#: thesis's Powell search reaches (the Chapter 3 and Appendix E pages compare them) in a
#: fraction of the evaluations.
METHOD = "least_squares"


def _fit_traces(e: Experiment, n_zeros: int, n_poles: int, traces: tuple[str, ...], **kw) -> ident.FitResult:
    exps = [e[k] for k in traces]
    w = _equal_weights(exps) if len(exps) > 1 else None
    return ident.fit_tf(exps, n_zeros, n_poles, trace_weights=w, method=METHOD, **kw)


#: The three traces of the Fig 7.3 step, one after each block of the chain Eqs 7.1-7.3.
CHAIN_TRACES = ("alpha", "p_loop", "p_cushion")

#: The readings of the 3.3 ft wave fit (§7.1.5) the page compares: its label -> the ``reading`` of :func:`fit`.
FIG7_14_READINGS = {"from the start": "start", "cost from A": "A", "record cut at A, from rest": "A_cut",
                    "record cut at A, initial state estimated": "A_cut_x0"}  # fmt: skip


@functools.cache
def fit(inputs: Inputs, name: str, *args) -> ident.FitResult:
    """The cached fit behind ledger rows: ``fit(inputs, "fig7_2")``, ``fit(inputs, "fig7_7", trace)``, ...

    ``fit(inputs, "fig7_3")`` is the chain fit (:func:`hoverlib.ident.chain.fit_chain`) of Eqs 7.2-7.3:
    ``G_alpha`` held at Eq 7.1 (normalised), ``G_alphaL`` 3 zeros and 3 poles, ``G_LC`` 1
    zero and 2 poles, each trace weighted by one over its mean square, searched by
    Levenberg-Marquardt (Powell reaches the same cost but runs to its evaluation limit
    along the flat valley of the fast factors). ``fit(inputs, "release", i)``: the first
    swing of release ``i`` (``fit(inputs, "release", i, True)``: its whole record).
    ``fit(inputs, "fig7_14", reading)``: the 3.3 ft wave fit with ``reading`` ``"start"``
    (whole record), ``"A"`` (cost summed from point A, model driven from the start),
    ``"A_cut"`` (record cut at A, zero initial state) or ``"A_cut_x0"`` (record cut at A,
    initial state estimated; started from the biased ``"start"`` fit, since the data-driven
    start cannot represent an initial state). ``fit(inputs, "fig7_7_flat", trace)``: the
    flat plate (1 zero, 2 poles, as Fig 7.9) fitted to the Fig 7.7 record of ``trace``, which
    was simulated from Eq 7.10: §7.1.3's "applying the same procedure as before" read as the
    same record.

    Raises
    ------
    KeyError
        for an unknown fit ``name``, or a trace the experiment does not record.
    ValueError
        for a missing argument (the trace of ``"fig7_7"``, the release index, the reading
        of ``"fig7_14"``), a release index out of range or an unknown reading.
    """
    trace = "the trace ('height', 'p_cushion' or 'acceleration')"
    needs = {"release": "the release index (0..5)", "fig7_7": trace, "fig7_7_flat": trace,
             "fig7_14": "the reading ('start', 'A', 'A_cut' or 'A_cut_x0')"}  # fmt: skip
    if name in needs and not args:
        raise ValueError(f"fit({name!r}) needs {needs[name]}")
    if name == "fig7_2":
        return _fit_traces(experiment(inputs, "fig7_2"), 1, 6, ("alpha",))
    if name == "fig7_3":
        e = experiment(inputs, "fig7_3")
        w = _equal_weights([e[k] for k in CHAIN_TRACES])
        return fit_chain(e, [None, (3, 3), (1, 2)], known={0: S.normalised(models.G_alpha())},
                         trace_weights=w, method=METHOD)  # fmt: skip
    if name == "fig7_4":
        return _fit_traces(experiment(inputs, "fig7_4"), 0, 1, ("p_cushion",))
    if name == "release":
        e = experiment(inputs, "release", args[0])["height"]
        whole = len(args) > 1 and args[1]
        if not whole:
            e = e.window(stop=release_window(inputs, args[0]))
        return ident.fit_tf(e, 0, 2, method=METHOD)
    if name == "fig7_7":
        return _fit_traces(experiment(inputs, "fig7_7"), 1, 3, (args[0],))
    if name == "fig7_7_flat":
        return _fit_traces(experiment(inputs, "fig7_7"), 1, 2, (args[0],))
    if name == "fig7_9":
        return _fit_traces(experiment(inputs, "fig7_9"), 1, 2, ("height", "p_cushion", "acceleration"))
    if name == "fig7_11":
        return _fit_traces(experiment(inputs, "fig7_11"), 1, 3, ("height", "acceleration"))
    if name == "fig7_14":
        e = experiment(inputs, "fig7_14")["acceleration"]
        ta = point_a_time(inputs)
        reading = args[0]
        if reading == "start":
            return ident.fit_tf(e, 1, 2, method=METHOD)
        if reading == "A":
            return ident.fit_tf(e.weighted_from(ta), 1, 2, method=METHOD)
        if reading == "A_cut":
            return ident.fit_tf(e.window(start=ta), 1, 2, method=METHOD)
        if reading == "A_cut_x0":  # SRIVC ignores the initial state: start from the (biased) whole-record fit
            return ident.fit_tf(e.window(start=ta), 1, 2, initial_state=True, x0=fit(inputs, "fig7_14", "start").sys,
                                method=METHOD)  # fmt: skip
        raise ValueError(f"reading must be 'start', 'A', 'A_cut' or 'A_cut_x0', got {reading!r}")
    if name in ("fig7_16", "fig7_17"):
        return _fit_traces(experiment(inputs, name), 0, 2, ("acceleration",))
    raise KeyError(f"no Chapter 7 fit {name!r}")


def release_window(inputs: Inputs, index: int) -> float:
    """End of the first swing of release ``index``: the instant of the largest recorded height change (s)."""
    e = experiment(inputs, "release", _release_index(index))
    return float(e.t[int(np.argmax(np.abs(e.traces["height"])))])


def point_a_time(inputs: Inputs) -> float:
    """Instant of point A (Fig 7.14): one cushion length ``L`` after meeting the waves."""
    return float(experiment(inputs, "fig7_14").events["point_A"])
