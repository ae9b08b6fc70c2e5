"""Sphinx extension of the book: captioned figures, equation labels, the generated scope and status pages.

Loaded by ``_config.yml`` (``sphinx.local_extensions``). Everything here runs at
build time and fails the strict build (a warning) on a broken reference.

``hoverlib-figure`` (directive)
    Written by :func:`hoverlib.ledger.plotting.thesis_figure` as a ``text/markdown``
    output right after the figure's PNG. A post-transform wraps the image and
    the caption into one ``figure`` node (caption under the image, the image's
    alt text, the label ``fig-7-12`` on the figure), and the label gets the
    title "Fig. 7.12" so that ``{ref}`fig-7-12``` reads "Fig. 7.12".
Equation labels
    A MyST target ``(eq-7-1)=`` right above a display equation that carries
    ``\\tag{7.1}`` gets the title "Eq. 7.1": ``{ref}`eq-7-1``` then reads
    "Eq. 7.1", from the tag, never from hand-typed text. A labelled ``eq-``
    equation without ``\\tag`` is a warning.
``scope-table`` (directive)
    The scope list (``data/scope.csv``, :mod:`hoverlib.book.scope`) as a table whose
    links are real cross-references, checked by the strict build.
MathJax on every page
    (``set_html_assets_policy("always")``): the units of a thesis-vs-rebuilt
    table are math inside a notebook's HTML output, which Sphinx does not count
    as an equation when it decides which pages load MathJax.
``build-environment`` (directive)
    Python, platform and the installed version of every pin of
    ``environment.txt`` at build time (the status page).
Inline scripts added after the builder starts
    Sphinx 7.4 stores ``app.add_js_file(None, body=...)`` calls made after the
    builder is initialised twice (once as ``None``, once as ``''``), so every
    page declared such a script twice (sphinx-togglebutton's selector, and
    sphinx-thebe's ``const THEBE_JS_URL``, which threw "Identifier
    'THEBE_JS_URL' has already been declared"). :func:`_dedupe_inline_scripts`
    normalises the stored file name so that Sphinx's own de-duplication works.
Tagged multi-line equations
    Sphinx wraps a display equation holding ``\\\\`` in ``split``, and MathJax
    refuses a ``\\tag`` inside ``split``; such an equation is written as
    ``split`` followed by its tag (:func:`_tag_outside_split`).
Plain-text titles (:mod:`hoverbook_text`)
    A page title holding mathematics is shown as Unicode text where nothing can
    typeset it (browser tab, print header, search index); a cross-reference to a
    heading with mathematics shows the heading's mathematics, typeset.
Figures at 2x density
    Every PNG of a notebook output gets the HTML ``width`` of its drawn size
    (pixel width over the density that :mod:`hoverlib.ledger.plotting` saved it
    at), which also makes Sphinx link it to the full-size file; the smallest text
    the drawing recorded in the PNG becomes a ``fontpt-9-0`` class of the figure,
    which the browser test reads to judge the text as shown.
``{row}`` (role) and the scorecard anchors
    ``{row}`` with a ledger id (``ch5.t5_1.Q.h+5.a20``) links to the ledger row on the scorecard, at
    :func:`hoverlib.ledger.markup.row_anchor` of its id; an unknown id fails the build.
Provenance (:mod:`hoverbook_provenance`)
    ``{provenance}`` (directive) and every page's footer: hoverlib's version,
    ``git describe``, the commit, the build date and the repository address.
The whole-book PDF
    Every page's download menu links ``book.pdf`` (``make pdf``) beside "print this page".
"""

from __future__ import annotations

import re
import struct
import sys
from collections import Counter
from importlib import metadata
from pathlib import Path

from docutils import nodes
from docutils.parsers.rst import directives
from sphinx.application import Sphinx
from sphinx.transforms.post_transforms import SphinxPostTransform
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective

logger = logging.getLogger(__name__)

sys.path.insert(0, str(Path(__file__).resolve().parent))
from hoverbook_provenance import provenance, provenance_text  # noqa: E402
from hoverbook_text import tex_to_text, text_with_math  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
_TAG = re.compile(r"\\tag\*?\{([^}]*)\}")


class hoverlib_figure_caption(nodes.General, nodes.Element):  # noqa: N801 (docutils node naming)
    """The caption of a ``hoverlib-figure``, until the post-transform joins it to its image."""


class HoverlibFigure(SphinxDirective):
    """The caption (content) of the figure output just before it, with its label and alt text."""

    has_content = True
    option_spec = {
        "name": directives.unchanged_required,
        "alt": directives.unchanged,
        "item": directives.unchanged,
        "evidence": directives.unchanged,
        "density": directives.positive_int,
    }

    def run(self) -> list[nodes.Node]:
        node = hoverlib_figure_caption()
        node["alt"] = self.options.get("alt", "")
        node["item"] = self.options.get("item", "")
        node["evidence"] = self.options.get("evidence", "")
        node["density"] = self.options.get("density", 1)
        self.set_source_info(node)
        self.state.nested_parse(self.content, self.content_offset, node)
        if "name" not in self.options:
            raise self.error("hoverlib-figure needs a :name: (the figure's label)")
        self.add_name(node)
        return [node]


def visit_skip(self, node: nodes.Node) -> None:
    """Any builder but HTML: a caption left unjoined renders as nothing (the PNG stays)."""
    raise nodes.SkipNode


class JoinFigureCaptions(SphinxPostTransform):
    """Wrap each ``hoverlib-figure`` caption and the image output before it into one figure node."""

    default_priority = 5  # after myst-nb's SelectMimeType (4), before references are resolved (10)

    def run(self, **kwargs) -> None:
        for cap in list(self.document.findall(hoverlib_figure_caption)):
            cell = cap.parent
            while cell is not None and "cell_output" not in cell.get("classes", []):
                cell = cell.parent
            if cell is None:
                logger.warning("hoverlib-figure: caption outside a notebook cell output", location=cap)
                cap.parent.remove(cap)
                continue
            order = list(cell.findall(lambda n: isinstance(n, (nodes.image, hoverlib_figure_caption))))
            before = order[: order.index(cap)]
            images = [n for n in before if isinstance(n, nodes.image) and not isinstance(n.parent, nodes.figure)]
            if not images:
                logger.warning(
                    f"hoverlib-figure {cap['names'][:1]}: no image output before the caption in this cell",
                    location=cap,
                )
                cap.parent.remove(cap)
                continue
            image = images[-1]
            paragraphs = list(cap.findall(nodes.paragraph))
            caption = nodes.caption("", "", *(paragraphs[0].children if paragraphs else []))
            fig = nodes.figure("", classes=["hoverlib-figure"], ids=list(cap["ids"]), names=list(cap["names"]))
            if cap["evidence"]:
                fig["classes"].append("evidence-" + cap["evidence"].replace(" ", "-"))
            fig["hoverlib_density"] = cap.get("density", 1)

            image["alt"] = cap["alt"] or caption.astext()
            wrapper = image.parent
            index = wrapper.index(image)
            wrapper.remove(image)
            fig += image
            fig += caption
            wrapper.insert(index, fig)
            cap.parent.remove(cap)


def _label_titles(app: Sphinx, doctree: nodes.document) -> None:
    """Give equation and figure labels a title from the tag or thesis figure number."""
    env = app.env
    std = env.get_domain("std")
    docname = env.docname
    for node in doctree.findall(nodes.math_block):
        names = [n for n in node.get("names", []) if n.startswith("eq-")]
        if not names:
            continue
        tags = _TAG.findall(node.astext())
        if not tags:
            logger.warning(
                f"equation {names[0]!r} has a label but no \\tag{{...}}: show the thesis's number", location=node
            )
            continue
        for name in names:
            std.labels[name] = (docname, node["ids"][0], f"Eq. {tags[0]}")
    for cap in doctree.findall(hoverlib_figure_caption):
        item = cap.get("item", "")
        title = item.replace("Fig ", "Fig. ") if item else (cap.astext().split(".")[0] or "figure")
        for name in cap.get("names", []):
            std.labels[name] = (docname, cap["ids"][0], title)


def _dedupe_inline_scripts(app: Sphinx, env) -> None:
    """Store post-init inline scripts under the name ('') that the builder's de-duplication compares."""
    builder = app.builder
    files = getattr(builder, "_js_files", None)
    if not files:
        return
    from sphinx.builders.html._assets import _JavaScript

    fixed = []
    for js in files:
        if isinstance(js, _JavaScript) and js.filename is None:
            js = _JavaScript("", priority=js.priority, **js.attributes)
        if js not in fixed:
            fixed.append(js)
    files[:] = fixed


def _cell(text: str) -> nodes.entry:
    entry = nodes.entry()
    entry += nodes.paragraph(text=text)
    return entry


def _table(headers: list[str], rows: list[list[nodes.entry]], classes: list[str], widths: list[int]) -> nodes.table:
    table = nodes.table(classes=classes)
    group = nodes.tgroup(cols=len(headers))
    table += group
    for w in widths:
        group += nodes.colspec(colwidth=w)
    head = nodes.thead()
    row = nodes.row()
    for h in headers:
        row += _cell(h)
    head += row
    group += head
    body = nodes.tbody()
    for r in rows:
        tr = nodes.row()
        for c in r:
            tr += c
        body += tr
    group += body
    return table


class ScopeTable(SphinxDirective):
    """The scope list as a table; its page and figure links are cross-references the strict build checks."""

    def run(self) -> list[nodes.Node]:
        from sphinx.addnodes import pending_xref

        from hoverlib.book import scope
        from hoverlib.tables import data_file

        self.env.note_dependency(str(data_file(scope.SCOPE_FILE)))
        df = scope.load_scope()
        counts = Counter(df["status"])
        summary = nodes.paragraph()
        summary += nodes.Text(f"{len(df)} figures and tables: ")
        summary += nodes.Text("; ".join(f"{counts.get(s, 0)} {s}" for s in scope.STATUSES) + ".")
        rows = []
        for r in df.to_dict("records"):
            where = nodes.entry()
            para = nodes.paragraph()
            if r["page"]:
                ref = pending_xref(
                    "",
                    refdomain="std",
                    reftype="doc",
                    reftarget="/" + r["page"],
                    refexplicit=False,
                    refdoc=self.env.docname,
                    refwarn=True,
                )
                ref += nodes.inline("", r["page"])
                para += ref
                if r["anchor"]:
                    para += nodes.Text(", ")
                    fig = pending_xref(
                        "",
                        refdomain="std",
                        reftype="ref",
                        reftarget=r["anchor"],
                        refexplicit=True,
                        refdoc=self.env.docname,
                        refwarn=True,
                    )
                    fig += nodes.inline("", "the figure")
                    para += fig
            if r["note"]:
                if r["page"]:
                    para += nodes.Text(". ")
                para += nodes.emphasis(text=r["note"])
            where += para
            status = nodes.entry(classes=["scope-" + r["status"].split()[0]])
            status += nodes.paragraph(text=r["status"])
            caption = nodes.entry()
            caption_para = nodes.paragraph()
            for i, part in enumerate(re.split(r"\$([^$]+)\$", r["caption"])):
                caption_para += nodes.math(text=part) if i % 2 else nodes.Text(part)
            caption += caption_para
            rows.append([_cell(r["item"].replace(" ", "\u00a0")), caption, status, where])
        table = _table(
            ["Item", "Thesis caption", "Status", "Page, or why not"], rows, ["scope-table"], [10, 33, 17, 40]
        )
        return [summary, table]


def _pins() -> list[tuple[str, str]]:
    pins = []
    for line in (REPO / "environment.txt").read_text().splitlines():
        line = line.split("#")[0].strip()
        if "==" in line:
            name, version = line.split("==", 1)
            pins.append((name.strip(), version.strip()))
    return pins


class BuildEnvironment(SphinxDirective):
    """The environment that built this site: Python, platform, and each pin of environment.txt as installed."""

    def run(self) -> list[nodes.Node]:
        import platform
        import sys

        self.env.note_dependency(str(REPO / "environment.txt"))
        info = nodes.paragraph()
        info += nodes.Text(
            f"Python {sys.version.split()[0]} ({platform.python_implementation()}) on "
            f"{platform.system()} {platform.machine()}; hoverlib {_version('hoverlib')}."
        )
        rows, mismatches = [], 0
        for name, pinned in _pins():
            installed = _version(name)
            ok = installed == pinned
            mismatches += not ok
            rows.append([_cell(name), _cell(pinned), _cell(installed if ok else f"{installed} (differs)")])
        verdict = nodes.paragraph(
            text=(
                f"All {len(rows)} pins of environment.txt are installed as pinned."
                if not mismatches
                else f"{mismatches} of {len(rows)} installed versions differ from environment.txt."
            )
        )
        table = _table(["package", "pinned", "installed at build"], rows, ["environment-table"], [40, 30, 30])
        return [info, verdict, table]


def _version(name: str) -> str:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "not installed"


def _tag_outside_split(app: Sphinx, doctree: nodes.document) -> None:
    """A tagged display equation with line breaks: ``split`` for the lines, the ``\\tag`` after it.

    Sphinx's MathJax writer wraps any display holding ``\\\\`` in ``split`` (even a
    matrix's rows), where MathJax reports "\\tag not allowed in split environment".
    """
    for node in doctree.findall(nodes.math_block):
        text = node.astext()
        if node.get("nowrap") or "\\\\" not in text or "\n\n" in text.strip():
            continue
        tags = list(_TAG.finditer(text))
        if len(tags) != 1:
            continue
        body = (text[: tags[0].start()] + text[tags[0].end() :]).strip()
        node.children = [nodes.Text(rf"\[\begin{{split}}{body}\end{{split}}{tags[0].group(0)}\]")]
        node["nowrap"] = True


def _title_parts(title: nodes.Node) -> list[tuple[bool, str]]:
    """A title as (is_math, text) runs."""
    parts = []
    for n in title.findall(lambda n: isinstance(n, (nodes.math, nodes.Text))):
        if isinstance(n, nodes.math):
            parts.append((True, n.astext()))
        elif not isinstance(n.parent, nodes.math):
            parts.append((False, n.astext()))
    return parts


def _plain_title(title: nodes.Node) -> nodes.title:
    return nodes.title("", "".join(tex_to_text(t) if m else t for m, t in _title_parts(title)))


def _math_titles(app: Sphinx, doctree: nodes.document) -> None:
    """Titles with mathematics: plain text for the page title, typeset parts for cross-references."""
    env = app.env
    docname = env.docname
    for key in ("titles", "longtitles"):
        title = getattr(env, key).get(docname)
        if title is not None and any(isinstance(n, nodes.math) for n in title.findall()):
            getattr(env, key)[docname] = _plain_title(title)
    store = env.__dict__.setdefault("hoverbook_math_titles", {})
    for title in doctree.findall(nodes.title):
        if any(isinstance(n, nodes.math) for n in title.findall()):
            store[title.astext()] = (docname, _title_parts(title))


def _merge_math_titles(app: Sphinx, env, docnames, other) -> None:
    env.__dict__.setdefault("hoverbook_math_titles", {}).update(getattr(other, "hoverbook_math_titles", {}))


def _purge_math_titles(app: Sphinx, env, docname: str) -> None:
    store = env.__dict__.setdefault("hoverbook_math_titles", {})
    for key in [k for k, (d, _) in store.items() if d == docname]:
        del store[key]


class MathInReferences(SphinxPostTransform):
    """A cross-reference to a heading with mathematics shows that mathematics typeset, not its TeX."""

    default_priority = 20  # after the references are resolved (10)

    def run(self, **kwargs) -> None:
        store = getattr(self.env, "hoverbook_math_titles", {})
        if not store:
            return
        for inline in list(self.document.findall(nodes.inline)):
            if "std-ref" not in inline.get("classes", []) or inline.astext() not in store:
                continue
            _, parts = store[inline.astext()]
            inline.children = []
            for is_math, text in parts:
                inline += nodes.math(text, text) if is_math else nodes.Text(text)


FONT_KEY = b"hoverlib:min-font-pt"  # as hoverlib.ledger.plotting.FONT_KEY


def _png_info(path: Path) -> tuple[int, str] | None:
    """A PNG's pixel width and the smallest text its drawing recorded (a tEXt chunk), or None."""
    try:
        data = path.read_bytes()
    except OSError:
        return None
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    width, fontpt, i = struct.unpack(">I", data[16:20])[0], "", 8
    while i + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[i : i + 8])
        if kind == b"tEXt":
            key, _, value = data[i + 8 : i + 8 + length].partition(b"\0")
            if key == FONT_KEY:
                fontpt = value.decode("latin-1")
        if kind in (b"IDAT", b"IEND"):
            break
        i += 12 + length
    return width, fontpt


class ImageSizes(SphinxPostTransform):
    """Each notebook PNG declares its drawn width (pixels over density), so Sphinx links it to full size."""

    default_priority = 6  # after the figures are joined (5)

    def run(self, **kwargs) -> None:
        srcdir = Path(self.env.srcdir)
        for image in self.document.findall(nodes.image):
            if "width" in image or "scale" in image:
                continue
            uri = image.get("uri", "")
            if uri.startswith(("http:", "https:", "data:")):
                continue
            info = _png_info(srcdir / uri)
            if not info:
                continue
            px, fontpt = info
            fig = image.parent if isinstance(image.parent, nodes.figure) else None
            density = float(fig.get("hoverlib_density", 1)) if fig is not None else 1.0
            if fig is not None and fontpt:
                # the smallest text of the drawing, in points at its drawn size (the browser test reads it)
                fig["classes"].append("fontpt-" + fontpt.replace(".", "-"))
            image["width"] = f"{round(px / density)}px"
            image["classes"].append("hoverlib-image")


def _row_role(name, rawtext, text, lineno, inliner, options=None, content=None):
    """``{row}`ch5.t5_1.Q.h+5.a20``` -> the id as code, linked to its row on the scorecard."""
    from sphinx.addnodes import pending_xref

    from hoverlib.ledger.markup import row_anchor

    row_id = text.strip()
    env = inliner.document.settings.env
    if row_id not in _ledger_ids():
        msg = inliner.reporter.warning(
            f"{{row}}: {row_id!r} is not a ledger row id (data/thesis_values.csv)", line=lineno
        )
        return [nodes.literal(rawtext, row_id)], [msg]
    ref = pending_xref(
        "",
        refdomain="std",
        reftype="ref",
        reftarget=row_anchor(row_id),
        refexplicit=True,
        refdoc=env.docname,
        refwarn=True,
    )
    ref += nodes.literal(row_id, row_id, classes=["ledger-row"])
    return [ref], []


def _ledger_ids() -> frozenset[str]:
    from hoverlib import ledger

    return frozenset(ledger.load_ledger()["id"])


def _row_labels(app: Sphinx, doctree: nodes.document) -> None:
    """The scorecard's row anchors as labels, so that ``{row}`` references are checked by the build."""
    if app.env.docname != "scorecard":
        return
    from hoverlib.ledger.markup import row_anchor

    std = app.env.get_domain("std")
    for row_id in sorted(_ledger_ids()):
        anchor = row_anchor(row_id)
        std.anonlabels[anchor] = ("scorecard", anchor)
        std.labels[anchor] = ("scorecard", anchor, row_id)


def _provenance(app: Sphinx) -> dict[str, str]:
    if not hasattr(app, "hoverbook_provenance"):
        url = (app.config.html_theme_options or {}).get("repository_url", "") or ""
        app.hoverbook_provenance = provenance(REPO, url)
    return app.hoverbook_provenance


class Provenance(SphinxDirective):
    """The provenance of this build in one paragraph (version, describe, commit, date, repository)."""

    def run(self) -> list[nodes.Node]:
        p = _provenance(self.env.app)
        para = nodes.paragraph(classes=["hoverlib-provenance"])
        para += nodes.strong(text="This copy: ")
        para += nodes.Text(provenance_text(p) + ".")
        return [para]


PDF_NAME = "book.pdf"


def _page_context(app: Sphinx, pagename: str, templatename: str, context: dict, doctree) -> None:
    """Plain-text <title>, provenance in the footer, the whole-book PDF in the download menu."""
    if context.get("title"):
        context["title"] = text_with_math(context["title"])
    p = _provenance(app)
    footer = context.get("theme_extra_footer", "") or ""
    context["theme_extra_footer"] = footer + f'<p class="hoverlib-provenance">{provenance_text(p)}.</p>'
    pathto = context.get("pathto")
    for group in context.get("header_buttons", []):
        if group.get("label") != "download-buttons" or pathto is None:
            continue
        for button in group["buttons"]:
            if button.get("label") == "download-pdf-button":
                button["text"] = "print this page"
        group["buttons"].append(
            {
                "type": "link",
                "url": pathto(PDF_NAME, 1),
                "text": "whole book (.pdf)",
                "tooltip": "The whole book as one PDF (make pdf)",
                "icon": "fas fa-book",
                "label": "download-book-pdf-button",
            }
        )


def _plain_search_titles(app: Sphinx, exc) -> None:
    """The search index's page and section titles as plain text (search results cannot typeset TeX)."""
    if exc is not None or app.builder.name != "html":
        return
    import json

    path = Path(app.outdir) / "searchindex.js"
    if not path.exists():
        return
    text = path.read_text(encoding="utf-8")
    head, _, rest = text.partition("(")
    data = json.loads(rest.rstrip().rstrip(";").rstrip(")"))
    data["titles"] = [text_with_math(t) for t in data["titles"]]
    data["alltitles"] = {_plain_if_tex(k): v for k, v in data["alltitles"].items()}
    path.write_text(head + "(" + json.dumps(data, ensure_ascii=False, separators=(",", ":")) + ")", encoding="utf-8")


def _plain_if_tex(title: str) -> str:
    return tex_to_text(title) if re.search(r"\\[A-Za-z]|[_^]", title) else title


def setup(app: Sphinx) -> dict[str, object]:
    """Register the directives, the figure post-transform, the label titles and the script fix."""
    # MathJax on every page: thesis-vs-rebuilt tables carry math (units) in notebook HTML outputs,
    # which Sphinx does not see when it decides which pages have equations
    app.set_html_assets_policy("always")
    app.add_node(
        hoverlib_figure_caption,
        html=(visit_skip, None),
        latex=(visit_skip, None),
        text=(visit_skip, None),
    )
    app.add_directive("hoverlib-figure", HoverlibFigure)
    app.add_directive("scope-table", ScopeTable)
    app.add_directive("build-environment", BuildEnvironment)
    app.add_directive("provenance", Provenance)
    app.add_role("row", _row_role)
    app.add_post_transform(JoinFigureCaptions)
    app.add_post_transform(ImageSizes)
    app.add_post_transform(MathInReferences)
    app.connect("doctree-read", _tag_outside_split)
    app.connect("doctree-read", _label_titles)
    app.connect("doctree-read", _math_titles, priority=900)  # after Sphinx's title collector
    app.connect("doctree-read", _row_labels)
    app.connect("env-merge-info", _merge_math_titles)
    app.connect("env-purge-doc", _purge_math_titles)
    app.connect("html-page-context", _page_context, priority=600)  # after the theme's header buttons (501)
    app.connect("build-finished", _plain_search_titles)

    app.connect("env-updated", _dedupe_inline_scripts)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
