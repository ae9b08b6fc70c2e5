"""Every module of hoverlib has a bad-input table beside its tests (tests/bad_input.py says what a row is).

A module's tests live where the module lives (``hoverlib/craft/static.py`` ->
``tests/craft/test_static.py``; a page's modules -> ``tests/chapters/test_<page>.py``;
the general sub-packages ``lti``, ``ident``, ``wiener``, ``ride`` and the sea keep one
folder or file each), and that test module holds a table of bad inputs that must
raise an error naming the problem. A new module without one fails here.
"""

from __future__ import annotations

import pkgutil
import re
from pathlib import Path

import pytest

import hoverlib

TESTS = Path(__file__).resolve().parent
#: the public re-exports and command lines: their objects are tested where they are defined
FACADES = {"hoverlib.heave", "hoverlib.sea", "hoverlib.replication", "hoverlib.whatif", "hoverlib.parameters"}
#: general sub-packages whose tests are one folder (or file) for the whole package
WHOLE = {
    "hoverlib.lti": "lti",
    "hoverlib.ident": "ident",
    "hoverlib.wiener": "wiener",
    "hoverlib.ride": "ride",
    "hoverlib.craft.sea": "craft/test_sea.py",
}
TABLE = re.compile(r"^BAD_INPUT\s*=|^def test_\w*bad_input", re.M)


def where_tested(module: str) -> list[Path]:
    """The test files of ``module`` by the layout's rule."""
    for pkg, where in WHOLE.items():
        if module.startswith(pkg + "."):
            p = TESTS / where
            return sorted(p.glob("test_*.py")) if p.is_dir() else [p]
    parts = module.split(".")[1:]
    if parts[0] == "chapters":
        return [TESTS / "chapters" / f"test_{parts[1]}.py"]
    if parts[:3] == ["craft", "heave", "models"]:
        return [TESTS / "craft" / "heave" / "test_heave_models.py"]
    return [TESTS.joinpath(*parts[:-1]) / f"test_{parts[-1]}.py"]


MODULES = [
    m.name
    for m in pkgutil.walk_packages(hoverlib.__path__, "hoverlib.")
    if not m.ispkg and m.name not in FACADES
]


@pytest.mark.parametrize("module", MODULES)
def test_every_module_has_a_bad_input_table_beside_its_tests(module: str) -> None:
    files = where_tested(module)
    existing = [f for f in files if f.is_file()]
    assert existing, f"{module}: no test module {[str(f.relative_to(TESTS)) for f in files]}"
    assert any(TABLE.search(f.read_text(encoding="utf-8")) for f in existing), (
        f"{module}: {[str(f.relative_to(TESTS)) for f in existing]} has no bad-input table (tests/bad_input.py)"
    )
