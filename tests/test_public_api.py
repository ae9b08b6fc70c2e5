# ruff: noqa: E501  (the signatures are compared as one string each)
"""The public API keeps its names and signatures, whatever the layout behind it.

Users (and the tests of other parts of the book) call these; a moved module
keeps them importable from the same place with the same signature.
"""

from __future__ import annotations

import dataclasses
import importlib
import inspect

import pytest

SIGNATURES = [
    ("lti", "simulate", "(sys: 'object', t: 'object', u: 'object', hold: 'str' = 'zoh', *, method: 'str' = 'exact', rtol: 'float' = 1e-12, realisation: 'str' = 'modal', x0: 'object | None' = None) -> 'np.ndarray'"),
    ("lti", "simulate_zpk", "(z: 'object', p: 'object', k: 'float', t: 'object', u: 'object', hold: 'str' = 'zoh', *, method: 'str' = 'exact', rtol: 'float' = 1e-12, realisation: 'str' = 'modal') -> 'np.ndarray'"),
    ("lti", "step", "(sys: 'object', t: 'object', method: 'str' = 'ilt', *, rtol: 'float' = 1e-12, realisation: 'str' = 'modal') -> 'np.ndarray'"),
    ("lti", "impulse", "(sys: 'object', t: 'object', method: 'str' = 'ilt', *, rtol: 'float' = 1e-13, realisation: 'str' = 'modal') -> 'np.ndarray'"),
    ("ident", "fit_tf", "(experiments: 'Any', n_zeros: 'int', n_poles: 'int', *, method: 'str' = 'powell', x0: 'Any' = None, parametrisation: 'str' = 'poles_zeros', trace_weights: 'Any' = None, hold: 'str | None' = None, initial_state: 'bool' = False, options: 'dict | None' = None) -> 'FitResult'"),
    ("ident", "cost", "(y_e: 'Any', y_m: 'Any', weights: 'Any' = None) -> 'float'"),
    ("heave", "closed_loop", "(plant: 'object', *, feedback: 'str' = 'acceleration', gain: 'float', lag_pole: 'float | None' = None, lag_in_loop: 'bool' = True, disturbance: 'object | None' = None) -> 'control.TransferFunction'"),
    ("heave", "nearest_gain", "(plant: 'object', target_poles: 'object', *, feedback: 'str' = 'acceleration', lag_pole: 'float | None' = None, lag_in_loop: 'bool' = True, fit_lag: 'bool' = False, gain_range: 'tuple[float, float]' = (0.0, 1000.0), lag_range: 'tuple[float, float]' = (0.1, 1000.0)) -> 'NearestGain'"),
    ("sea", "pierson_moskowitz", "(omega: 'object', h_w: 'float', *, convention: 'str' = 'one-sided Hz') -> 'np.ndarray'"),
    ("sea", "sea_filter", "(beaufort: 'int') -> 'control.TransferFunction'"),
    ("sea", "fit_sea_filter", "(h_w: 'float | None' = None, *, form: 'str' = 's2', omega: 'object | None' = None, criterion: 'str' = 'power', x0: 'object | None' = None, multistart: 'bool' = True, spectrum: 'object | None' = None, convention: 'str' = 'one-sided Hz') -> 'SeaFilterFit'"),
    ("wiener", "optimal_h", "(P: 'object', D: 'object', M: 'object', lam: 'float' = 0.0) -> 'control.TransferFunction'"),
    ("wiener", "controller", "(P: 'object', H: 'object') -> 'control.TransferFunction'"),
    ("wiener", "lqg_controller", "(P: 'object', D: 'object', M: 'object', lam: 'float' = 0.0) -> 'control.TransferFunction'"),
    ("ride", "iso2631_1974_fdp", "(f_hz: 'object', exposure_h: 'object') -> 'np.ndarray'"),
    ("ride", "ride_discomfort_index", "(f_hz: 'object', transmissibility: 'object', sea_psd: 'object', *, weighting: 'object' = 'vertical', f_low: 'float' = 0.1, f_t: 'float | None' = None) -> 'float'"),
    ("ride", "wk", "(f_hz: 'object') -> 'np.ndarray'"),
    ("ride", "wf", "(f_hz: 'object') -> 'np.ndarray'"),
    ("ride", "wk_tf", "() -> 'control.TransferFunction'"),
    ("ride", "wf_tf", "() -> 'control.TransferFunction'"),
    ("replication", "summary", "(card: 'pd.DataFrame | None' = None) -> 'pd.DataFrame'"),
    ("replication", "scorecard", "(ids: 'Iterable[str] | None' = None) -> 'pd.DataFrame'"),
    ("replication", "check_all", "(ledger: 'pd.DataFrame | None' = None) -> 'tuple[pd.DataFrame, list[str]]'"),
]  # fmt: skip


@pytest.mark.parametrize(("module", "name", "signature"), SIGNATURES, ids=[f"{m}.{n}" for m, n, _ in SIGNATURES])
def test_public_name_keeps_its_signature(module: str, name: str, signature: str) -> None:
    mod = importlib.import_module(f"hoverlib.{module}")
    assert name in mod.__all__, f"hoverlib.{module}.__all__ lacks {name}"
    assert str(inspect.signature(getattr(mod, name))) == signature


def test_fit_result_keeps_its_fields() -> None:
    from hoverlib.ident import FitResult

    fields = {f.name for f in dataclasses.fields(FitResult)}
    assert {"sys", "cost", "nfev", "success", "method", "x", "cov"} <= fields
    assert isinstance(inspect.getattr_static(FitResult, "zpk"), property)


@pytest.mark.parametrize("module", ["heave", "sea", "replication"])
def test_top_level_module_re_exports_explicitly(module: str) -> None:
    """``hoverlib.heave``, ``sea`` and ``replication`` name their layer's objects, not copies."""
    import ast
    from pathlib import Path

    mod = importlib.import_module(f"hoverlib.{module}")
    tree = ast.parse(Path(mod.__file__).read_text(encoding="utf-8"))
    stars = [n for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and any(a.name == "*" for a in n.names)]
    assert not stars, f"hoverlib.{module} uses a star import"
    for name in mod.__all__:
        obj = getattr(mod, name)
        home = getattr(obj, "__module__", "")
        if inspect.isfunction(obj) or inspect.isclass(obj):
            assert home.startswith(("hoverlib.craft.", "hoverlib.book.")), f"{module}.{name} is defined in {home}"


def test_no_module_imports_another_modules_private_name() -> None:
    """A name with a leading underscore stays in its module: no ``from hoverlib.x import _name``."""
    import ast
    from pathlib import Path

    root = Path(importlib.import_module("hoverlib").__file__).parent
    crossing = [
        f"{p.relative_to(root.parent)}: {n.module}.{a.name}"
        for p in sorted(root.rglob("*.py"))
        for n in ast.walk(ast.parse(p.read_text(encoding="utf-8")))
        if isinstance(n, ast.ImportFrom) and (n.module or "").startswith("hoverlib")
        for a in n.names
        if a.name.startswith("_") and not a.name.startswith("__")
    ]
    assert not crossing, f"private names imported across modules: {crossing}"
