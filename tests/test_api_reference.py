"""The API reference of the general layers is generated from their docstrings, covers them, and says no book words."""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import re
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
import api_reference_page as api  # noqa: E402

GENERAL = ["hoverlib.lti", "hoverlib.ident", "hoverlib.wiener", "hoverlib.ride", "hoverlib.craft.sea", "hoverlib.sea"]


def _modules() -> list[str]:
    out = []
    for name in GENERAL:
        mod = importlib.import_module(name)
        out.append(name)
        if hasattr(mod, "__path__"):
            out += [m.name for m in pkgutil.walk_packages(mod.__path__, name + ".")]
    return out


def test_the_page_is_up_to_date() -> None:
    assert api.PAGE.read_text(encoding="utf-8") == api.page(), "run: python tools/api_reference_page.py"


@pytest.mark.parametrize("layer", [name for name, _ in api.LAYERS])
def test_every_public_name_of_a_layer_is_documented(layer: str) -> None:
    text = api.PAGE.read_text(encoding="utf-8")
    for name in importlib.import_module(layer).__all__:
        assert re.search(rf"\.\. (autofunction|autoclass|autoexception|py:data):: {name}\n", text), f"{layer}.{name}"


#: words of the book's own apparatus that general docstrings must not use
BOOK_WORDS = re.compile(r"\bledger\b|\bthe book\b|\bbook's\b|\bpages?\b|\berrata\b|\bscorecard\b", re.IGNORECASE)


@pytest.mark.parametrize("modname", _modules())
def test_general_docstrings_use_no_book_vocabulary(modname: str) -> None:
    mod = importlib.import_module(modname)
    docs = {modname: inspect.getdoc(mod) or ""}
    for name, obj in vars(mod).items():
        if (inspect.isfunction(obj) or inspect.isclass(obj)) and getattr(obj, "__module__", "") == modname:
            docs[name] = inspect.getdoc(obj) or ""
            for attr, member in vars(obj).items() if inspect.isclass(obj) else []:
                if callable(member) or isinstance(member, property):
                    docs[f"{name}.{attr}"] = inspect.getdoc(member) or ""
    bad = {k: BOOK_WORDS.findall(v) for k, v in docs.items() if BOOK_WORDS.search(v)}
    assert not bad, f"{modname}: book vocabulary in docstrings {bad}"


@pytest.mark.parametrize("modname", _modules())
def test_the_examples_in_the_docstrings_run(modname: str) -> None:
    """The docstrings' examples (shown in the API reference) give what they say."""
    import doctest

    import matplotlib

    matplotlib.use("Agg")
    mod = importlib.import_module(modname)
    result = doctest.testmod(mod, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE, report=False)
    assert result.failed == 0, f"{modname}: {result.failed} of {result.attempted} doctest examples failed"
