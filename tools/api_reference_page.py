"""Write book/api_reference.md: the API reference of the general layers, from their docstrings (Sphinx autodoc).

The page lists each layer's public names (its ``__all__``) with autosummary and documents them
with autodoc under the names a user imports (``hoverlib.lti.simulate``), then each sub-module's
other public names under the sub-module. ``python tools/api_reference_page.py`` rewrites the page;
``tests/test_api_reference.py`` checks that it is up to date.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import sys
from pathlib import Path

from sphinx.pycode import ModuleAnalyzer

PAGE = Path(__file__).resolve().parents[1] / "book" / "api_reference.md"

#: the layers documented, with a title; the public module ``hoverlib.sea`` is documented with its package
LAYERS = [
    ("hoverlib.lti", "time responses of linear models"),
    ("hoverlib.ident", "identification with uncertainty"),
    ("hoverlib.wiener", "optimal (Wiener and LQG) feedback design"),
    ("hoverlib.sea", "sea spectra and sea filters"),
    ("hoverlib.ride", "ride quality by ISO 2631 (1974, 1997)"),
]
SUBMODULES = {"hoverlib.sea": ["hoverlib.craft.sea", "hoverlib.craft.sea.spectrum", "hoverlib.craft.sea.filters"]}
EXTRA = """## Errors

```{eval-rst}
.. autoexception:: hoverlib.tables.DataValidationError
```
"""

HEAD = """# API reference: the general layers

The general layers of `hoverlib` take every input as an argument and know nothing of the
thesis's tables: `hoverlib.lti` (time responses), `hoverlib.ident` (identification with
uncertainty), `hoverlib.wiener` (optimal feedback design), `hoverlib.sea` (sea spectra and
filters) and `hoverlib.ride` (ride quality). Import every name from the layer it is listed
under (`from hoverlib import lti`, then `lti.simulate`); {doc}`user_guide` shows them at work.
This page is generated from the docstrings (Sphinx autodoc); the types they name are numpy,
python-control and pandas types.
"""


def data_doc(name: str, layer: object) -> list[str]:
    """The ``#:`` comment of a module-level constant, read from the module that defines it."""
    for mod in [m for m in list(sys.modules.values()) if getattr(m, "__name__", "").startswith("hoverlib.")]:
        defines = getattr(mod, name, None) is getattr(layer, name) and name in getattr(mod, "__all__", [])
        if defines and not hasattr(mod, "__path__"):
            docs = ModuleAnalyzer.for_module(mod.__name__).find_attr_docs()
            if ("", name) in docs:
                return list(docs[("", name)])
    return []


def section(layer_name: str, title: str) -> list[str]:
    """The lines of one layer's section."""
    layer = importlib.import_module(layer_name)
    names = list(layer.__all__)
    subs = SUBMODULES.get(layer_name) or [s.name for s in pkgutil.iter_modules(layer.__path__, layer_name + ".")]
    for s in subs:
        importlib.import_module(s)
    data = [n for n in names if not (inspect.isclass(getattr(layer, n)) or callable(getattr(layer, n)))]
    objs = [n for n in names if n not in data]
    out = [f"## `{layer_name}`: {title}\n", "```{eval-rst}", f".. automodule:: {layer_name}", "   :no-members:", ""]
    out += [".. autosummary::", "   :nosignatures:", ""] + [f"   {n}" for n in objs] + [""]
    for n in objs:
        obj = getattr(layer, n)
        if inspect.isclass(obj):
            kind = "autoexception" if issubclass(obj, BaseException) else "autoclass"
            mixins = [b for b in obj.__mro__[1:] if b.__module__.startswith("hoverlib.")]
            out += [f".. {kind}:: {n}", "   :members:"] + (["   :inherited-members:"] if mixins else []) + [""]
        else:
            out += [f".. autofunction:: {n}", ""]
    for n in data:
        out += [f".. py:data:: {n}", ""] + ["   " + line if line else "" for line in data_doc(n, layer)] + [""]
    out.append("```\n")
    for sub in subs:
        rest = [n for n in getattr(importlib.import_module(sub), "__all__", []) if n not in names]
        members = "   :members: " + ", ".join(rest) if rest else "   :no-members:"
        out += [f"### `{sub}`\n", "```{eval-rst}", f".. automodule:: {sub}", members, "```\n"]
    return out


def page() -> str:
    """The text of book/api_reference.md."""
    out = [HEAD]
    for layer, title in LAYERS:
        out += section(layer, title)
    out.append(EXTRA)
    return "\n".join(out).rstrip() + "\n"


if __name__ == "__main__":
    PAGE.write_text(page(), encoding="utf-8")
    print(f"wrote {PAGE}")
