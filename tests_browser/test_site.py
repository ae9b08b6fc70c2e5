"""The built site in a real browser: every page of book/_build/html in headless Chromium.

Run by ``make browser-test`` (after ``make book``; CI runs both). It is not part
of ``make test``: it needs the built site and Debian's ``chromium``
(``/usr/bin/chromium``, or ``$CHROMIUM``), driven by Playwright's Python API.

The site is served on 127.0.0.1 by a thread of this process. Every request
to any other host is blocked, counted and fails the page. For each page:

* no console error, no uncaught exception, no failed request (HTTP >= 400 or aborted);
* every image has loaded (``naturalWidth > 0``);
* MathJax has rendered: a page with math has ``mjx-container`` elements and
  no raw ``$$``, ``\\begin``, ``\\[`` or ``\\(`` is left in its text
  (outside code);
* every internal link resolves: its file exists and its ``#anchor`` is an id
  of the target page;
* a notebook page offers its ``.ipynb`` source for download;
* what a reader sees (``reader.js``), at 1280 x 900 and at 390 x 844: no
  equation cut off or past the column, no MathJax error, no raw TeX in the
  text, the page title or a link text; at 1280 px every table fits the column,
  at 390 px a wider table scrolls in its own box with its first column in view;
  no number or word broken across lines in a table, no ellipsed label, no ASCII
  maths (``s^2``, ``P_c``) in a table cell; at 1280 px no figure below three
  quarters of its declared width or with text below 9 pt as shown; every
  figure linked to its full-size file; the page never scrolls sideways.

Two kinds are reported, never failed (:data:`REPORT_ONLY`): code lines cut at
the right and bare ``{...}`` outputs, which the pages' own code cells decide.

The search page must find a known word and show no raw TeX in its results. A
full-page screenshot of every page at both widths is saved to
``book/_build/browser/`` (``<page>-1280.png``, ``<page>-390.png``), with
``defects.md``, the count of each kind of defect per page and width. A failure
names the page, the width and the problem.
"""

from __future__ import annotations

import csv
import functools
import http.server
import json
import os
import re
import threading
from pathlib import Path
from urllib.parse import unquote, urljoin, urlsplit

import pytest
from bs4 import BeautifulSoup

REPO = Path(__file__).resolve().parents[1]
SITE = Path(os.environ.get("BOOK_SITE", REPO / "book" / "_build" / "html"))  # BOOK_SITE: test another build
ARTIFACTS = Path(os.environ.get("BROWSER_ARTIFACTS", REPO / "book" / "_build" / "browser"))
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
# as /work/.library/env/machines/python.md: without the background-networking flags Chromium
# tries Google's hosts at start and on a closed network logs refused connections
ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
WIDTHS = {1280: 900, 390: 844}  # desktop and phone: width -> height
READER_JS = (Path(__file__).parent / "reader.js").read_text()
#: defects that are counted and reported but do not fail a page: code cells and chapter tables' own labels,
#: which the pages' code decides
REPORT_ONLY = ("code-cut", "bare-output", "ascii-math-other")
#: defects of a page's own figures and tables that wait for a change in the page's code (pending.csv: page,
#: width, kind, allowed, change): up to `allowed` of them are reported, one more fails the page
PENDING = {
    (r["page"], int(r["width"]), r["kind"]): (int(r["allowed"]), r["change"])
    for r in csv.DictReader((Path(__file__).parent / "pending.csv").open(encoding="utf-8"))
}
#: a full-page screenshot is cut at this height (Chromium's limit for one capture is 16384 device px)
MAX_SHOT = 16000
SCREENSHOT_PAGE = "ch07_dynamic_analysis.html"
SEARCH_WORD = "hovercraft"

# index.html is Jupyter Book's redirect to the root page (intro.html); it is checked on its own
PAGES = sorted(p.name for p in SITE.glob("*.html") if p.name != "index.html") if SITE.is_dir() else []


def test_site_is_built() -> None:
    assert (SITE / "index.html").exists(), f"{SITE}/index.html is missing: run `make book` first"
    assert PAGES, f"no pages in {SITE}"


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args) -> None:  # the test reports failures itself
        pass


@pytest.fixture(scope="session")
def server():
    handler = functools.partial(_Quiet, directory=str(SITE))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    httpd.shutdown()
    httpd.server_close()


@pytest.fixture(scope="session")
def browser():
    sync_api = pytest.importorskip("playwright.sync_api")
    if not Path(CHROMIUM).exists():
        pytest.fail(f"no Chromium at {CHROMIUM}: `apt-get install -y chromium` (as .ci/run does)", pytrace=False)
    with sync_api.sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
        yield b
        b.close()


@functools.cache
def _ids(page: str) -> frozenset[str]:
    soup = BeautifulSoup((SITE / page).read_text(encoding="utf-8"), "html.parser")
    ids = {t["id"] for t in soup.find_all(id=True)}
    ids |= {t["name"] for t in soup.find_all("a", attrs={"name": True})}
    return frozenset(ids)


class Visit:
    """One page opened in a fresh browser context (a fresh profile), with everything it logged."""

    def __init__(self, browser, base: str, page: str, width: int = 1280) -> None:
        self.base, self.page = base, page
        self.problems: list[str] = []
        self.blocked: list[str] = []
        self.context = browser.new_context(viewport={"width": width, "height": WIDTHS.get(width, 900)})
        self.context.route("**/*", self._route)
        self.tab = self.context.new_page()
        self.tab.on("console", self._console)
        self.tab.on("pageerror", lambda exc: self.problems.append(f"uncaught exception: {exc}"))
        self.tab.on("requestfailed", self._failed)
        self.tab.on("response", self._response)

    def _route(self, route) -> None:
        url = route.request.url
        if url.startswith(self.base) or url.startswith("data:") or url.startswith("blob:"):
            route.continue_()
        else:
            self.blocked.append(url)
            route.abort()

    def _console(self, msg) -> None:
        if msg.type == "error":
            self.problems.append(f"console error: {msg.text}")

    def _failed(self, request) -> None:
        if request.url.startswith(self.base):
            self.problems.append(f"request failed: {request.url[len(self.base) - 1 :]} ({request.failure})")

    def _response(self, response) -> None:
        if response.status >= 400:
            self.problems.append(f"HTTP {response.status} for {response.url[len(self.base) - 1 :]}")

    def open(self, path: str) -> None:
        self.tab.goto(self.base + path, wait_until="load")
        # MathJax is loaded deferred; wait until it has typeset the page (if the page loads it)
        self.tab.wait_for_function(
            "() => !window.MathJax || (window.MathJax.startup && window.MathJax.startup.promise)"
        )
        self.tab.evaluate("() => window.MathJax && window.MathJax.startup ? window.MathJax.startup.promise : null")

    def close(self) -> None:
        self.context.close()


def _check_images(v: Visit) -> None:
    broken = v.tab.evaluate(
        "() => Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0))"
        ".map(i => i.getAttribute('src'))"
    )
    v.problems += [f"image did not load: {src}" for src in broken]
    missing_alt = v.tab.evaluate(
        "() => Array.from(document.querySelectorAll('figure img, .cell_output img'))"
        ".filter(i => !(i.getAttribute('alt') || '').trim()).map(i => i.getAttribute('src'))"
    )
    v.problems += [f"image without alt text: {src}" for src in missing_alt]


def _check_math(v: Visit) -> None:
    has_math = v.tab.evaluate("() => document.querySelectorAll('.math, mjx-container').length")
    rendered = v.tab.evaluate("() => document.querySelectorAll('mjx-container').length")
    if has_math and not rendered:
        v.problems.append("MathJax did not render: the page has math but no mjx-container")
    text = v.tab.evaluate(
        "() => { const m = document.querySelector('main') || document.body; const c = m.cloneNode(true);"
        " c.querySelectorAll('pre, code, .highlight, mjx-container, script, style').forEach(e => e.remove());"
        " return c.innerText; }"
    )
    for raw in ("$$", "\\begin{", "\\[", "\\("):
        if raw in text:
            i = text.index(raw)
            v.problems.append(
                f"raw {raw!r} left in the text (MathJax did not typeset it): ...{text[max(0, i - 40) : i + 40]!r}"
            )


def _check_links(v: Visit) -> None:
    hrefs = v.tab.evaluate("() => Array.from(document.querySelectorAll('a[href]')).map(a => a.getAttribute('href'))")
    here = v.tab.url.split("#")[0]  # after a redirect (index.html -> intro.html), the page actually shown
    for href in sorted(set(hrefs)):
        if href.startswith(("mailto:", "javascript:")):
            continue
        url = urljoin(here, href)
        if not url.startswith(v.base):
            continue  # an external link is fine to show; it is never fetched (and would be blocked)
        parts = urlsplit(url)
        path = unquote(parts.path[len(urlsplit(v.base).path) :]) or "index.html"
        target = SITE / path
        if path.endswith("/"):
            target = target / "index.html"
        if not target.exists():
            if path == PDF and not os.environ.get("CI"):
                continue  # `make pdf` not run here; test_pdf_is_built_and_linked says so, and CI requires it
            v.problems.append(f"link {href!r}: {path} does not exist")
            continue
        if parts.fragment and target.suffix == ".html":
            if unquote(parts.fragment) not in _ids(str(target.relative_to(SITE))):
                v.problems.append(f"link {href!r}: no anchor #{parts.fragment} in {path}")


def _check_download(v: Visit) -> None:
    stem = v.page[: -len(".html")]
    if (REPO / "book" / f"{stem}.ipynb").exists():
        ok = v.tab.evaluate(
            "(name) => Array.from(document.querySelectorAll('a[href]'))"
            ".some(a => a.getAttribute('href').endsWith(name))",
            f"_sources/{stem}.ipynb",
        )
        if not ok:
            v.problems.append(f"no download link to the notebook source _sources/{stem}.ipynb")


PDF = "book.pdf"  # the whole book (make pdf), linked from every page's download menu
DEFECTS: dict[tuple[str, int], dict[str, list[str]]] = {}


def _reader_defects(v: Visit, width: int) -> dict[str, list[str]]:
    return v.tab.evaluate(READER_JS, width)


def _screenshot(v: Visit, page: str, width: int) -> None:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    height = v.tab.evaluate("() => document.documentElement.scrollHeight")
    path = ARTIFACTS / f"{page.removesuffix('.html')}-{width}.png"
    if height <= MAX_SHOT:
        v.tab.screenshot(path=str(path), full_page=True)
    else:
        v.tab.screenshot(path=str(path), full_page=True, clip={"x": 0, "y": 0, "width": width, "height": MAX_SHOT})


@pytest.mark.parametrize("width", sorted(WIDTHS, reverse=True))
@pytest.mark.parametrize("page", PAGES)
def test_page(browser, server, page: str, width: int) -> None:
    v = Visit(browser, server, page, width)
    try:
        v.open(page)
        _check_images(v)
        _check_math(v)
        if width == 1280:  # the same links and buttons at every width
            _check_links(v)
            _check_download(v)
        defects = _reader_defects(v, width)
        DEFECTS[(page, width)] = defects
        _screenshot(v, page, width)
        if page == SCREENSHOT_PAGE and width == 1280:
            # the first figure and thesis-vs-rebuilt table in view (the README shows this screenshot)
            v.tab.evaluate(
                "() => { const t = document.querySelector('table.hoverlib-card');"
                " if (t) { t.scrollIntoView(); window.scrollBy(0, -420); } }"
            )
            v.tab.screenshot(path=str(ARTIFACTS / page.replace(".html", ".png")), full_page=False)
    finally:
        v.close()
    if v.blocked:
        v.problems.append(f"{len(v.blocked)} request(s) to other hosts blocked: {sorted(set(v.blocked))[:5]}")
    for kind, found in sorted(defects.items()):
        allowed, change = PENDING.get((page, width, kind), (0, ""))
        if kind in REPORT_ONLY or len(found) <= allowed:
            continue
        if allowed:
            v.problems.append(f"{kind}: {len(found)} found, {allowed} pending ({change}):")
        v.problems += [f"{kind}: {msg}" for msg in found[:12]]
        if len(found) > 12:
            v.problems.append(f"{kind}: ... {len(found) - 12} more")
    assert not v.problems, f"{page} at {width} px:\n  " + "\n  ".join(v.problems)


def test_index_redirects_to_the_landing_page(browser, server) -> None:
    v = Visit(browser, server, "index.html")
    try:
        v.tab.goto(server + "index.html")
        v.tab.wait_for_url("**/intro.html", timeout=10_000)
    finally:
        v.close()
    assert not v.problems, "index.html:\n  " + "\n  ".join(v.problems)


def test_search_finds_a_known_word(browser, server) -> None:
    v = Visit(browser, server, "search.html")
    try:
        v.open(f"search.html?q={SEARCH_WORD}")
        v.tab.wait_for_function(
            "() => document.querySelectorAll('#search-results li').length > 0"
            " || /did not match|no results/i.test((document.querySelector('#search-results') || {}).innerText || '')",
            timeout=20_000,
        )
        hits = v.tab.evaluate(
            "() => Array.from(document.querySelectorAll('#search-results li a')).map(a => a.getAttribute('href'))"
        )
    finally:
        v.close()
    assert hits, f"search.html: searching {SEARCH_WORD!r} found nothing"
    assert not v.problems, "search.html:\n  " + "\n  ".join(v.problems)


@pytest.mark.parametrize("word", ["transmission", "bulk modulus"])
def test_search_results_show_no_raw_tex(browser, server, word: str) -> None:
    """Result titles and snippets are plain text: a heading's or a paragraph's TeX reads as Unicode."""
    v = Visit(browser, server, "search.html")
    try:
        v.open(f"search.html?q={word}")
        v.tab.wait_for_function("() => document.querySelectorAll('#search-results li p').length > 0", timeout=30_000)
        v.tab.wait_for_timeout(1500)  # snippets arrive one by one
        texts = v.tab.evaluate(
            "() => Array.from(document.querySelectorAll('#search-results li')).map(li => li.innerText)"
        )
    finally:
        v.close()
    raw = [t for t in texts if re.search(r"\\[A-Za-z]{2,}|\\[()]|\$[^$\s]", t)]
    assert not raw, f"search {word!r}: raw TeX in {len(raw)} result(s): {[t[:160] for t in raw[:3]]}"


def test_pdf_is_built_and_linked() -> None:
    """The whole-book PDF beside the site (make pdf), linked from the download menu of every page."""
    if not (SITE / PDF).exists():
        if os.environ.get("CI"):
            pytest.fail(f"{SITE / PDF} is missing: CI runs `make pdf` before the browser test", pytrace=False)
        pytest.skip(f"{PDF} not built here (make pdf)")
    book = [p for p in PAGES if any((REPO / "book" / p.replace(".html", ext)).exists() for ext in (".md", ".ipynb"))]
    unlinked = [p for p in book if f'href="{PDF}"' not in (SITE / p).read_text(encoding="utf-8")]
    assert book and not unlinked, f"pages whose download menu does not link {PDF}: {unlinked[:5]}"


def test_screenshot_saved() -> None:
    shot = ARTIFACTS / SCREENSHOT_PAGE.replace(".html", ".png")
    if SCREENSHOT_PAGE not in PAGES:
        pytest.skip(f"{SCREENSHOT_PAGE} is not built")
    assert shot.exists() and shot.stat().st_size > 10_000, f"no screenshot of {SCREENSHOT_PAGE} at {shot}"
    missing = [
        f"{p}-{w}" for p in PAGES for w in WIDTHS if not (ARTIFACTS / f"{p.removesuffix('.html')}-{w}.png").exists()
    ]
    assert not missing, f"no screenshot of {missing[:5]} in {ARTIFACTS}"


def test_defect_summary_written() -> None:
    """``defects.md``: per page and width, the count of each kind (the review's table); the run's last test."""
    if not DEFECTS:
        pytest.skip("no page was visited in this run")
    kinds = sorted({k for d in DEFECTS.values() for k in d})
    lines = ["| page | width | " + " | ".join(kinds) + " |", "|---|---|" + "---|" * len(kinds)]
    for (page, width), d in sorted(DEFECTS.items()):
        lines.append(
            f"| {page.removesuffix('.html')} | {width} | " + " | ".join(str(len(d.get(k, []))) for k in kinds) + " |"
        )
    totals = {k: sum(len(d.get(k, [])) for d in DEFECTS.values()) for k in kinds}
    lines.append("| all | | " + " | ".join(str(totals[k]) for k in kinds) + " |")
    lines += ["", f"Reported, not failed: {', '.join(REPORT_ONLY)}; pending a change in a page's code:", ""]
    for (page, width, kind), (allowed, change) in sorted(PENDING.items()):
        found = len(DEFECTS.get((page, width), {}).get(kind, []))
        lines.append(f"- {page} at {width} px, {kind}: {found} of {allowed} allowed ({change})")
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    (ARTIFACTS / "defects.md").write_text("\n".join(lines) + "\n")
    (ARTIFACTS / "defects.json").write_text(json.dumps({f"{p}@{w}": d for (p, w), d in DEFECTS.items()}, indent=1))
    print("\n" + "\n".join(lines))
    assert (ARTIFACTS / "defects.md").exists()
