"""The whole book as one PDF: Chromium prints the single-page HTML build (``make pdf``).

Usage: ``python tools/print_pdf.py SINGLEHTML_DIR OUT.pdf``

The single-page build (``jupyter-book build book --builder singlehtml``) holds
every page of the table of contents, from the same executed notebooks as the
site. This script serves it on 127.0.0.1 (every other host is blocked), lets
MathJax typeset it, puts a title page with the provenance line and a table of
contents in front, starts each chapter on a new page, checks what will be
printed and prints it with Playwright's ``page.pdf`` (A4, page numbers in the
footer, the headings as PDF bookmarks, a tagged PDF). The checks fail the
build, naming what is wrong:

* every page of ``book/_toc.yml`` is present with its heading;
* no MathJax error and no display equation left as raw TeX;
* every image has loaded.

Then :func:`check_pdf` reads the PDF back with poppler's ``pdftotext``: every
chapter and appendix title, the provenance line and the page-number footer are in it.
"""

from __future__ import annotations

import functools
import http.server
import re
import shutil
import subprocess
import sys
import threading
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests_browser"))
from test_site import ARGS, CHROMIUM  # noqa: E402  (the browser test's Chromium and its flags)

FOOTER = (
    '<div style="font-size:8px; width:100%; padding:0 15mm; display:flex; justify-content:space-between;'
    ' color:#444;"><span>{provenance}</span><span>page <span class="pageNumber"></span> of'
    ' <span class="totalPages"></span></span></div>'
)
HEADER = '<div style="font-size:8px; width:100%; padding:0 15mm; color:#444;"><span class="title"></span></div>'

PREPARE_JS = (Path(__file__).parent / "print_pdf.js").read_text()

TITLE_CSS = """
#jb-print-docs-body h1 { font-size: 2em; margin-top: 15%; }
#jb-print-docs-body .hoverlib-book-prov { font-size: 0.85em; margin: 1em 0 3em 0; }
#jb-print-toc a .hoverlib-toc-page { float: right; }
#jb-print-toc li { list-style: none; border-bottom: 1px dotted #bbb; }
"""

PAGE_NUMBERS_JS = r"""
(numbers) => {
  for (const [page, n] of Object.entries(numbers)) {
    const a = document.querySelector(`#jb-print-toc a[href="#document-${page}"]`);
    if (!a) continue;
    const span = document.createElement('span');
    span.className = 'hoverlib-toc-page';
    span.textContent = String(n);
    a.appendChild(span);
  }
}
"""


def toc_pages() -> list[str]:
    """The pages of the table of contents, in order (the root first)."""
    from hoverlib.book.scope import toc_pages as pages

    return list(pages(REPO / "book"))


def serve(directory: Path) -> tuple[http.server.ThreadingHTTPServer, str]:
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args) -> None:
            pass

    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(directory)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    return httpd, f"http://127.0.0.1:{httpd.server_address[1]}/"


def print_book(site: Path, out: Path) -> dict:
    """Print ``site``/index.html to ``out``; return what was checked. Raises SystemExit naming each problem."""
    from playwright.sync_api import sync_playwright

    pages = toc_pages()
    httpd, base = serve(site)
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
            context = browser.new_context(viewport={"width": 1000, "height": 1400})
            blocked = []

            def route(r) -> None:
                if r.request.url.startswith(base):
                    r.continue_()
                else:
                    blocked.append(r.request.url)
                    r.abort()

            context.route("**/*", route)
            tab = context.new_page()
            tab.emulate_media(media="print")
            tab.goto(base + pages[0] + ".html", wait_until="load", timeout=300_000)
            tab.evaluate("() => window.MathJax && MathJax.startup ? MathJax.startup.promise : null")
            info = tab.evaluate(PREPARE_JS, pages)
            tab.add_style_tag(content=TITLE_CSS)
            prov = info["titles"] and tab.evaluate(
                "() => (document.querySelector('.hoverlib-provenance') || {}).innerText || ''"
            )
            if blocked:
                info["problems"].append(f"{len(blocked)} request(s) to other hosts blocked: {blocked[:3]}")
            if info["problems"]:
                raise SystemExit(
                    "make pdf: the single-page build is not fit to print:\n  " + "\n  ".join(info["problems"])
                )  # noqa: E501
            out.parent.mkdir(parents=True, exist_ok=True)
            options = {
                "format": "A4",
                "scale": 0.8,
                "margin": {"top": "18mm", "bottom": "18mm", "left": "15mm", "right": "15mm"},
                "display_header_footer": True,
                "header_template": HEADER,
                "footer_template": FOOTER.format(provenance=_html_escape(_short_provenance(prov))),
                "print_background": False,
                "outline": True,
                "tagged": True,
            }
            # twice: the first print tells on which page each chapter starts, the contents then say so
            tab.pdf(path=str(out), **options)
            info["start_pages"] = start_pages(out, info["titles"])
            tab.evaluate(PAGE_NUMBERS_JS, info["start_pages"])
            tab.pdf(path=str(out), **options)
            browser.close()
    finally:
        httpd.shutdown()
    return info


def _pages_text(pdf: Path) -> list[str]:
    """The text of each page of ``pdf`` (poppler's ``pdftotext``; pages are separated by form feeds)."""
    text = subprocess.run(["pdftotext", "-layout", str(pdf), "-"], capture_output=True, text=True, check=True).stdout
    return [" ".join(page.split()) for page in text.split("\f")]


def start_pages(pdf: Path, titles: list[list[str]]) -> dict[str, int]:
    """The page (1-based) on which each book page's heading first appears, in order, after the contents."""
    pages = _pages_text(pdf)
    found, at = {}, 1
    for page, _, title in titles[1:]:
        key = " ".join(title.split())[:40]
        for i in range(at, len(pages)):
            if key in pages[i]:
                found[page] = at = i + 1
                break
    return found


def _short_provenance(text: str) -> str:
    text = re.sub(r"^This copy:\s*", "", text.strip()).rstrip(".")
    return re.sub(r" · repository.*$", "", text)


def _html_escape(text: str) -> str:
    import html

    return html.escape(text)


def check_pdf(pdf: Path, titles: list[str]) -> list[str]:
    """What is missing from ``pdf``: each title, the provenance line, the page-number footers."""
    if not shutil.which("pdftotext"):
        return ["pdftotext (poppler-utils) is not installed: `make pdf` installs it"]
    flat = " ".join(_pages_text(pdf))
    problems = [f"title {t!r} not in the PDF's text" for t in titles if " ".join(t.split())[:40] not in flat]
    if "hoverlib " not in flat or "built " not in flat:
        problems.append("no provenance line in the PDF")
    pages = len(re.findall(r"page \d+ of \d+", flat))
    if pages < 2:
        problems.append("no page-number footers in the PDF")
    return problems


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    site, out = Path(argv[0]), Path(argv[1])
    if not (site / f"{toc_pages()[0]}.html").exists():
        print(f"make pdf: no single-page build in {site}", file=sys.stderr)
        return 1
    info = print_book(site, out)
    problems = check_pdf(out, [t for _, _, t in info["titles"]])
    missing = [p for p, _, _ in info["titles"][1:] if p not in info["start_pages"]]
    if missing:
        problems.append(f"no page found where {missing} start")
    if problems:
        print("make pdf: the PDF is incomplete:\n  " + "\n  ".join(problems), file=sys.stderr)
        return 1
    size = out.stat().st_size / 1e6
    print(
        f"make pdf: {out} ({size:.1f} MB): {len(info['titles'])} pages of the book, {info['equations']} display "
        f"equations, {info['images']} images; every chapter present, no MathJax error, no image missing"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
